"""Campaign: the four closed-loop FRFs and the joint input-output division.

SPEC §2, seed eqs. (3.5)-(3.12)::

    G1 = u2y / u2w = z G      (3.9)        K1 = r2w / u2w = K   (3.11)
    G2 = r2y / r2w = z G      (3.10)       K2 = r2y / u2y = K   (3.12)

``z(s) = (1 - e^{-s Ts}) / (s Ts) * e^{-s n Ts}`` is the hold model of the
A/D-D/A path with ``n`` extra samples of delay (SPEC §1); G1 and G2 are divided
by it. The r-sweep (r2y, r2w) and the u-sweep (u2y, u2w) may come on different
grids: :meth:`Campaign.aligned` brings all four onto one reference grid by
interpolation in log-magnitude and unwrapped phase and says what it did.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .errors import DivisionError, GridError, InputError
from .frd import FrequencyResponse, variance_from_coherence
from .units import TWO_PI, db_from_mag, deg_from_rad, hz_to_rad_s
from .validate import is_integer, is_real

__all__ = [
    "PATHS",
    "Hold",
    "PIController",
    "INTEGRATORS",
    "integrator_response",
    "Campaign",
    "Alignment",
    "PlantEstimate",
    "ControllerEstimate",
    "combine_responses",
    "closed_loop_responses",
]

#: The four closed-loop paths, in the order of SPEC §2.
PATHS = ("r2w", "r2y", "u2w", "u2y")

Reference = Literal["u", "r"]
#: How the errors of the four FRFs relate (SPEC §2 propagation):
#: ``"independent"`` — each FRF's error independent of the others (the plain
#: first-order rule, conservative when the errors are in fact correlated);
#: ``"output"`` — noise and disturbances enter at the plant output y (current
#: noise, drift), as in an STM: they reach w through the loop, so within one
#: sweep the errors of the y and w FRFs are fully correlated.
NoiseModel = Literal["independent", "output"]
NOISE_MODELS: tuple[NoiseModel, ...] = ("independent", "output")


@dataclass(frozen=True)
class Hold:
    """Sample-and-hold model of the A/D-D/A path (SPEC §1).

    Parameters
    ----------
    fs_hz
        Sampling frequency in Hz.
    enabled
        If False, ``z = 1`` (the analyzer already de-embedded it).
    extra_delay_samples
        Additional integer delay in samples, ``e^{-s n Ts}``.
    """

    fs_hz: float
    enabled: bool = True
    extra_delay_samples: int = 0

    def __post_init__(self) -> None:
        if not is_real(self.fs_hz) or not (np.isfinite(self.fs_hz) and self.fs_hz > 0):
            raise InputError(f"fs_hz must be finite and > 0, got {self.fs_hz!r}")
        k = self.extra_delay_samples
        if not is_integer(k) or k < 0:  # 1.5 was accepted
            raise InputError(f"extra_delay_samples must be a whole number of samples >= 0, got {k!r}")

    def response(self, f_hz: ArrayLike) -> NDArray[np.complex128]:
        """``z(j 2 pi f)``; exactly 1 when disabled."""
        f = np.asarray(f_hz, dtype=float)
        if not self.enabled:
            return np.ones(f.shape, dtype=complex)
        ts = 1.0 / self.fs_hz
        s = 1j * TWO_PI * f
        x = s * ts
        # (1 - e^{-x}) / x, with the x -> 0 limit 1 handled by expm1.
        with np.errstate(invalid="ignore", divide="ignore"):
            zoh = np.where(np.abs(x) > 0, -np.expm1(-x) / np.where(x == 0, 1, x), 1.0)
        return zoh * np.exp(-s * self.extra_delay_samples * ts)


#: How the PI's integrator is realised: the continuous ``1/s`` of eq. (3.17),
#: or a digital integrator at ``fs``.
INTEGRATORS = ("continuous", "tustin", "backward_euler")


def _check_integrator(integrator: str, fs_hz: float | None) -> None:
    """A known integrator, and ``fs_hz > 0`` for a digital one."""
    if integrator not in INTEGRATORS:
        raise InputError(f"unknown integrator {integrator!r}", expected=" or ".join(INTEGRATORS))
    if integrator != "continuous" and (fs_hz is None or not (np.isfinite(fs_hz) and fs_hz > 0)):
        raise InputError(f"a {integrator} integrator needs fs_hz > 0, got {fs_hz!r}")


def integrator_response(w_rad_s: ArrayLike, integrator: str = "continuous",
                        fs_hz: float | None = None) -> NDArray[np.complex128]:
    """Frequency response of the PI's integrator at ``w_rad_s`` (rad/s).

    ``continuous``: ``1/(j w)``. Digital, ``z = exp(j w Ts)``: Tustin
    ``Ts/2 (z + 1)/(z - 1) = -j Ts/2 cot(w Ts/2)``; backward Euler
    ``Ts z/(z - 1) = Ts/2 - j Ts/2 cot(w Ts/2)``.
    """
    w = np.asarray(w_rad_s, dtype=float)
    _check_integrator(integrator, fs_hz)
    if integrator == "continuous":
        return 1.0 / (1j * w)
    ts = 1.0 / fs_hz
    half = 0.5 * w * ts
    integ = -0.5j * ts * np.cos(half) / np.sin(half)
    return integ + 0.5 * ts if integrator == "backward_euler" else integ


@dataclass(frozen=True)
class PIController:
    """The PI of eq. (3.17), ``K = ki (I + 1/wc)`` with ``I`` the integrator.

    ``ki`` is signed (1/s); ``wc_rad_s`` is the corner frequency (rad/s, > 0).
    ``integrator`` is ``"continuous"`` (``I = 1/s``, the seed's form) or the
    digital integrator the loop runs at ``fs_hz`` (``"tustin"``,
    ``"backward_euler"``; :func:`integrator_response`), so that K1 and K2 can
    be checked against the controller actually running.
    """

    ki: float
    wc_rad_s: float
    integrator: str = "continuous"
    fs_hz: float | None = None

    def __post_init__(self) -> None:
        for name in ("ki", "wc_rad_s"):
            v = getattr(self, name)
            if not is_real(v):
                raise InputError(f"controller {name} must be a number, got {v!r}")
        if not np.isfinite(self.ki) or self.ki == 0:
            raise InputError(f"controller ki must be finite and non-zero, got {self.ki!r}")
        if not (np.isfinite(self.wc_rad_s) and self.wc_rad_s > 0):
            raise InputError(f"controller wc_rad_s must be finite and > 0, got {self.wc_rad_s!r}")
        _check_integrator(self.integrator, self.fs_hz)

    def response(self, f_hz: ArrayLike) -> NDArray[np.complex128]:
        """``K`` at ``f_hz`` (Hz): ``K(j 2 pi f)``, or ``K_d(exp(j 2 pi f Ts))``."""
        w = hz_to_rad_s(f_hz)
        return self.ki * (integrator_response(w, self.integrator, self.fs_hz) + 1.0 / self.wc_rad_s)

    def describe(self) -> str:
        """``ki = .. 1/s, wc = .. rad/s`` and, when digital, the integrator."""
        text = f"ki = {self.ki:.4g} 1/s, wc = {self.wc_rad_s:.4g} rad/s"
        if self.integrator != "continuous":
            text += f", {self.integrator.replace('_', ' ')} integrator at {self.fs_hz:g} Hz"
        return text


@dataclass(frozen=True)
class Alignment:
    """How the four FRFs were put on one grid.

    Attributes
    ----------
    reference
        Which sweep's grid is the common one (``"u"`` or ``"r"``).
    identical_grids
        True when all four FRFs already shared the grid (nothing interpolated).
    interpolated
        Names of the FRFs that were interpolated onto the reference grid.
    n_points
        Points on the common grid.
    outside_hz
        Reference-grid frequencies dropped because they lie outside the range
        of another FRF.
    unbridged_hz
        Reference-grid frequencies dropped inside the common range because
        another FRF has a gap or phase step there that interpolation cannot
        bridge (see :meth:`FrequencyResponse.bridgeable`).
    subset
        The ``interpolated`` FRFs measured at every common frequency (their
        values taken as they are).
    common_hz
        First and last common frequency (Hz).
    """

    reference: Reference
    identical_grids: bool
    interpolated: tuple[str, ...]
    n_points: int
    outside_hz: tuple[float, ...] = ()
    unbridged_hz: tuple[float, ...] = ()
    subset: tuple[str, ...] = ()
    common_hz: tuple[float, float] | None = None

    def describe(self) -> str:
        """One line for reports."""
        if self.identical_grids:
            return f"all four FRFs on one grid ({self.n_points} points); no interpolation"
        moved = [p for p in self.interpolated if p not in self.subset]
        parts = []
        if moved:
            parts.append(f"{', '.join(moved)} interpolated onto the {self.reference}-sweep grid "
                         "(log-magnitude and unwrapped phase)")
        if self.subset:
            parts.append(f"{', '.join(self.subset)} measured at every common point of the {self.reference}-sweep grid "
                         "(nothing interpolated)")
        text = "; ".join(parts) + f": {self.n_points} common points"
        if self.outside_hz:
            lo, hi = self.common_hz if self.common_hz is not None else (np.inf, -np.inf)
            ends = [(f"{min(part):g}-{max(part):g} Hz" if len(part) > 1 else f"{part[0]:g} Hz")
                    for part in ([f for f in self.outside_hz if f < lo], [f for f in self.outside_hz if f > hi]) if part]
            where = " and ".join(ends) or f"{min(self.outside_hz):g}-{max(self.outside_hz):g} Hz"
            text += f", {len(self.outside_hz)} outside the common range dropped ({where})"
        if self.unbridged_hz:
            text += (
                f", {len(self.unbridged_hz)} dropped where a gap or phase step could not be bridged "
                f"({min(self.unbridged_hz):g}-{max(self.unbridged_hz):g} Hz)"
            )
        return text


@dataclass(frozen=True)
class PlantEstimate:
    """Open-loop plant from the joint input-output division.

    ``g1`` (3.9) and ``g2`` (3.10) are divided by the hold model; ``g`` is
    their combination by ``rule``. ``delta_db``/``delta_deg`` are
    ``G1/G2`` in dB and degrees; ``z_score`` is ``|G1 - G2| / sqrt(var1 + var2)``
    where both variances are known (else None).
    """

    g: FrequencyResponse
    g1: FrequencyResponse
    g2: FrequencyResponse
    rule: str
    alignment: Alignment
    delta_db: NDArray[np.float64]
    delta_deg: NDArray[np.float64]
    z_score: NDArray[np.float64] | None


@dataclass(frozen=True)
class ControllerEstimate:
    """Controller from (3.11)-(3.12), with its deviation from the declared PI.

    ``dev_db``/``dev_deg`` are ``K1/K_declared`` and ``K2/K_declared`` (rows 0
    and 1) in dB and degrees, or None when the campaign declares no PI.
    """

    k1: FrequencyResponse
    k2: FrequencyResponse
    declared: PIController | None
    dev_db: NDArray[np.float64] | None
    dev_deg: NDArray[np.float64] | None


def combine_responses(
    a: FrequencyResponse, b: FrequencyResponse, *, name: str = "G"
) -> tuple[FrequencyResponse, str]:
    """Combine two estimates of the same response on one grid.

    With both variances known: inverse-variance weighted mean, variance
    ``1 / (1/va + 1/vb)``. Otherwise the unweighted mean ``(a + b) / 2``
    without variance. Returns the combination and the rule used.
    """
    if not a.same_grid(b):
        raise GridError(f"cannot combine {a.name} and {b.name}: different grids")
    if a.variance is not None and b.variance is not None:
        va = np.maximum(a.variance, np.finfo(float).tiny)
        vb = np.maximum(b.variance, np.finfo(float).tiny)
        wa, wb = 1.0 / va, 1.0 / vb
        h = (wa * a.h + wb * b.h) / (wa + wb)
        return (
            FrequencyResponse(a.f_hz, h, 1.0 / (wa + wb), name=name),
            f"inverse-variance weighted mean of {a.name} and {b.name}",
        )
    return (
        FrequencyResponse(a.f_hz, 0.5 * (a.h + b.h), name=name),
        f"unweighted mean of {a.name} and {b.name} (no variance or coherence known)",
    )


def _with_estimated_variance(fr: FrequencyResponse) -> FrequencyResponse:
    """``fr`` with the variance estimated from its own scatter (local
    polynomial / rational method, :func:`stmid.noise.local_noise`) and the
    method in ``meta["variance_source"]``; unchanged when it has too few points."""
    from .noise import local_noise

    try:
        est = local_noise(fr)
    except InputError:
        return fr
    return fr.with_(variance=est.variance, meta={**fr.meta, "variance_source": est.describe()})


@dataclass(frozen=True)
class Campaign:
    """Four closed-loop FRFs of a swept-sine experiment (SPEC §2, §7).

    Parameters
    ----------
    r2w, r2y, u2w, u2y
        Closed-loop FRFs (W/r, Y/r, W/u, Y/u).
    hold
        The hold model (sampling frequency and ZOH settings).
    declared_pi
        The PI that was in the loop while measuring, if the campaign says.
    n_averages
        Averages behind each point, used to turn coherence into variance.
    noise_model
        How the FRF errors relate (:data:`NoiseModel`); decides how variance
        propagates into G1 and G2.
    source
        Directory the campaign was read from, for messages.
    """

    r2w: FrequencyResponse
    r2y: FrequencyResponse
    u2w: FrequencyResponse
    u2y: FrequencyResponse
    hold: Hold
    declared_pi: PIController | None = None
    n_averages: int | None = None
    noise_model: NoiseModel = "independent"
    source: str | None = None
    meta: dict = field(default_factory=dict, compare=False)
    #: FRFs with variances estimated from the data, by path (filled on first use)
    _estimated: dict = field(default_factory=dict, init=False, compare=False, repr=False)

    def __post_init__(self) -> None:
        if self.noise_model not in NOISE_MODELS:
            raise InputError(f"unknown noise model {self.noise_model!r}", expected=" or ".join(NOISE_MODELS))
        n = self.n_averages
        if n is not None and (not is_integer(n) or n < 1):
            raise InputError(f"n_averages must be an integer >= 1 or None, got {n!r}")  # 0 was taken as 1
        for p in PATHS:
            fr = getattr(self, p)
            if not isinstance(fr, FrequencyResponse):
                raise InputError(f"{p} must be a FrequencyResponse, got {type(fr).__name__}")
            zero = np.flatnonzero(fr.h == 0)
            if zero.size:
                # a running loop's closed-loop response is never exactly 0: an export
                # without a measurement there (the division would give 0 and infinity)
                k = int(zero[0])
                raise DivisionError(
                    f"{p} is exactly 0 at {fr.f_hz[k]:g} Hz ({zero.size} of {len(fr)} points)",
                    path=fr.meta.get("source") or self.source,
                    expected="a measured, nonzero response at every frequency (leave such rows out of the export)",
                )

    @property
    def fs_hz(self) -> float:
        """Sampling frequency of the loop in Hz."""
        return self.hold.fs_hz

    def frf(self, path: str) -> FrequencyResponse:
        """One closed-loop FRF by name, with variance derived from coherence
        (:func:`~stmid.frd.variance_from_coherence`, at the print resolution the
        reader found, ``meta["coherence_step"]``) when it has only that."""
        fr: FrequencyResponse = getattr(self, path)
        if fr.variance is None and fr.coherence is not None:
            ok = fr.coherence > 0
            if ok.all():
                step = fr.meta.get("coherence_step")
                var = variance_from_coherence(fr.h, fr.coherence, self.n_averages or 1,
                                              coherence_step=step if step is not None and step < 1 else None)
                fr = fr.with_(variance=var)
        if fr.variance is None and fr.coherence is None:
            # the estimate is the same every time the FRF is asked for
            if path not in self._estimated:
                self._estimated[path] = _with_estimated_variance(fr)
            fr = self._estimated[path]
        return fr.with_(name=path)

    @property
    def variances_relative(self) -> bool:
        """True when some variance comes from coherence without declared averages
        (taken as 1 average: right relative to each other, not in absolute size)."""
        return self.n_averages is None and any(
            getattr(self, p).variance is None and getattr(self, p).coherence is not None for p in PATHS
        )

    @property
    def variance_basis(self) -> str:
        """Where the per-point variances come from, for reports."""
        frs = [getattr(self, p) for p in PATHS]
        if all(f.variance is not None for f in frs):
            return "variance columns"
        if all(f.variance is not None or f.coherence is not None for f in frs):
            if self.n_averages:
                return f"coherence with {self.n_averages} averages (Bendat-Piersol)"
            return "coherence with averages not declared (taken as 1: variances are relative)"
        return "the data themselves where a file has neither (local polynomial / rational, stmid.noise)"

    # ------------------------------------------------------------ alignment
    def aligned(self, *, reference: Reference = "u") -> tuple[dict[str, FrequencyResponse], Alignment]:
        """The four FRFs on the grid of the ``reference`` sweep (``u2w``'s or
        ``r2w``'s grid), cropped to where every FRF can be interpolated."""
        if reference not in ("u", "r"):  # any other string was taken for "r"
            raise InputError(f"reference must be 'u' or 'r' (the sweep whose grid is the common one), got {reference!r}")
        frs = {p: self.frf(p) for p in PATHS}
        ref_name = "u2w" if reference == "u" else "r2w"
        f_ref = frs[ref_name].f_hz
        if all(frs[p].same_grid(frs[ref_name]) for p in PATHS):
            return frs, Alignment(reference, True, (), len(f_ref))
        for p in PATHS:
            fr = frs[p]
            if fr.f_hz[-1] < f_ref[0] or fr.f_hz[0] > f_ref[-1]:
                raise GridError(
                    f"{p} ({fr.f_hz[0]:g}-{fr.f_hz[-1]:g} Hz) does not overlap "
                    f"{ref_name} ({f_ref[0]:g}-{f_ref[-1]:g} Hz)",
                    path=self.source,
                )
        keep = np.ones(f_ref.shape, dtype=bool)
        inside = np.ones(f_ref.shape, dtype=bool)
        moved = []
        for p in PATHS:
            if frs[p].same_grid(frs[ref_name]):
                continue
            moved.append(p)
            keep &= frs[p].interpolation_mask(f_ref)
            inside &= frs[p].interpolation_mask(f_ref, max_gap_factor=np.inf, max_phase_step_deg=np.inf)
        if not keep.any():
            raise GridError(
                "the r-sweep and u-sweep grids share no interpolable frequency range",
                path=self.source,
            )
        f_common = f_ref[keep]
        out = {}
        for p in PATHS:
            out[p] = frs[p].interpolate(f_common) if p in moved else frs[p].select(keep)
        # an FRF whose own grid holds every common frequency (a truncated export of the
        # same sweep): its "interpolation" returns its own values
        subset = tuple(p for p in moved if np.isin(f_common, frs[p].f_hz).all())
        return out, Alignment(
            reference,
            False,
            tuple(moved),
            int(keep.sum()),
            tuple(f_ref[~inside]),
            tuple(f_ref[inside & ~keep]),
            subset,
            (float(f_common[0]), float(f_common[-1])),
        )

    # -------------------------------------------------------------- division
    def plant(self, *, reference: Reference = "u") -> PlantEstimate:
        """G1 (3.9) and G2 (3.10) divided by the hold, and their combination.

        Variance propagation depends on :attr:`noise_model`. ``"independent"``:
        first order with independent FRF errors. ``"output"``: a noise ``v``
        at y acts like a set-point injection ``-v``, so within a sweep
        ``dY = (1 - r2y) v`` and ``dW = -r2w v``; to first order
        ``dG1 = v / u2w`` and ``dG2 = v / r2w`` exactly, giving::

            var(G1) = var(u2y) / (|1 - r2y|^2 |u2w|^2)
            var(G2) = var(r2y) / (|1 - r2y|^2 |r2w|^2)

        (each divided by ``|z|^2`` with the hold).
        """
        frs, al = self.aligned(reference=reference)
        z = self.hold.response(frs["u2w"].f_hz)
        g1 = ((frs["u2y"] / frs["u2w"]) / z).with_(name="G1")
        g2 = ((frs["r2y"] / frs["r2w"]) / z).with_(name="G2")
        if self.noise_model == "output":
            g1, g2 = self._output_noise_variances(frs, z, g1, g2)
        g, rule = combine_responses(g1, g2, name="G")
        estimated = sorted({frs[p].meta["variance_source"] for p in frs if "variance_source" in frs[p].meta})
        if estimated and g1.variance is not None:
            rule += " (variances " + "; ".join(estimated) + ")"
        if self.noise_model == "output":
            rule += " (G1, G2 variances for noise entering at the output y)"
        if g1.variance is not None and self.variances_relative:
            rule += "; variances relative (averages not declared)"
        if g.variance is not None:
            # for the fit: what the variances' scale rests on (stmid.fit.pipeline)
            kind = "estimated" if estimated else "relative" if self.variances_relative else "measured"
            source = "; ".join(estimated) if estimated else self.variance_basis
            g = g.with_(meta={**g.meta, "variance_kind": kind, "variance_source": source})
        ratio = g1.h / g2.h
        z_score = None
        if g1.variance is not None and g2.variance is not None:
            z_score = np.abs(g1.h - g2.h) / np.sqrt(g1.variance + g2.variance + np.finfo(float).tiny)
        return PlantEstimate(
            g=g,
            g1=g1,
            g2=g2,
            rule=rule,
            alignment=al,
            delta_db=db_from_mag(ratio),
            delta_deg=deg_from_rad(np.angle(ratio)),
            z_score=z_score,
        )

    @staticmethod
    def _output_noise_variances(
        frs: dict[str, FrequencyResponse],
        z: NDArray[np.complex128],
        g1: FrequencyResponse,
        g2: FrequencyResponse,
    ) -> tuple[FrequencyResponse, FrequencyResponse]:
        """G1, G2 with the variances of the output-noise model (see :meth:`plant`)."""
        u2y, u2w, r2y, r2w = frs["u2y"], frs["u2w"], frs["r2y"], frs["r2w"]
        if u2y.variance is None or r2y.variance is None:
            return g1, g2
        sens2 = np.abs(1.0 - r2y.h) ** 2 * np.abs(z) ** 2
        v1 = u2y.variance / (sens2 * np.abs(u2w.h) ** 2)
        v2 = r2y.variance / (sens2 * np.abs(r2w.h) ** 2)
        return g1.with_(variance=v1), g2.with_(variance=v2)

    def controller(self, *, reference: Reference = "u") -> ControllerEstimate:
        """K1 (3.11), K2 (3.12) and their deviation from the declared PI."""
        frs, _ = self.aligned(reference=reference)
        k1 = (frs["r2w"] / frs["u2w"]).with_(name="K1")
        k2 = (frs["r2y"] / frs["u2y"]).with_(name="K2")
        dev_db = dev_deg = None
        if self.declared_pi is not None:
            kd = self.declared_pi.response(k1.f_hz)
            r = np.vstack([k1.h / kd, k2.h / kd])
            dev_db = db_from_mag(r)
            dev_deg = deg_from_rad(np.angle(r))
        return ControllerEstimate(k1, k2, self.declared_pi, dev_db, dev_deg)


def closed_loop_responses(
    g: ArrayLike, k: ArrayLike, z: ArrayLike
) -> dict[str, NDArray[np.complex128]]:
    """The four closed-loop FRFs of SPEC §2 (eqs. 3.5-3.8) from G, K and z.

    ``r2w = zKz/(1+KzG)``, ``r2y = zKzGz/(1+KzG)``, ``u2w = zz/(1+KzG)``,
    ``u2y = zzGz/(1+KzG)``; arrays of equal shape, complex.
    """
    g, k, z = (np.asarray(a, dtype=complex) for a in (g, k, z))
    den = 1.0 + k * z * g
    return {
        "r2w": z * k * z / den,
        "r2y": z * k * z * g * z / den,
        "u2w": z * z / den,
        "u2y": z * z * g * z / den,
    }
