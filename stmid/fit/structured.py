"""Nonlinear refinement of the structured resonant model (SPEC §3-4).

All parameters of :class:`~stmid.ResonantModel` are refined together by
bounded Levenberg-Marquardt (:mod:`stmid.fit.bounded_lm`, compiled with the
residual in :mod:`stmid.fit.sf_kernel`):

* ``ln|C|`` (the sign of C is kept from the start model),
* the delay ``T`` in units of :data:`DELAY_UNIT_S` (microseconds: the
  other parameters are of order one, so is a delay of a few µs;
  ``0 <= T <= max_delay``),
* real poles as ``ln p`` (stable, ``p > 0``),
* real zeros as ``nu = f_ref / z`` (either sign, so a zero may cross to the
  right half-plane through infinity),
* pole pairs as ``(ln f, zeta)`` with ``0 < zeta < 1``, zero pairs as
  ``(ln f, zeta)`` with ``-1 < zeta < 1`` (right-half-plane pairs allowed).

Residuals (each real and imaginary part is one residual):

* ``"log"``: ``ln(G(s_k)/h_k) / sigma_ln,k`` with ``sigma_ln = sqrt(var/2)/|h|``
  (log-magnitude in nepers and phase in radians);
* ``"complex"``: ``(G(s_k) - h_k) / sqrt(var_k/2)``.

With no variances ``sigma_ln = 1`` (log) or ``sqrt(var/2) = |h|`` (complex,
i.e. relative error).

The log residual is the better metric where the point is well measured (it
weighs a 60 dB range of magnitudes evenly), but ``ln`` of a value whose noise
is comparable to itself is biased and its phase wraps. So with known
variances, ``"log"`` uses the complex residual at the points whose relative
standard deviation ``sqrt(var)/|h|`` exceeds :data:`LOG_MAX_REL_STD` (SNR
below 20 dB); both are normalised by the point's noise, so the sum of
squares stays a chi-square. With known variances the weighted sum of squares is the
chi-square of the fit. The Jacobian is analytic (derivatives of ``ln G``).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..errors import InputError
from ..frd import FrequencyResponse
from ..model import Pair, ResonantModel
from ..units import TWO_PI
from . import sf_native
from .bounded_lm import BoundedFit, active_mask
from .delay import default_max_delay_s
from .sf_interface import DELAY_UNIT_S

__all__ = ["ResidualKind", "ParameterLayout", "StructuredFit", "refine_structured", "residual_sigma"]

ResidualKind = Literal["log", "complex"]
#: Relative standard deviation above which a ``"log"`` fit takes the complex
#: residual at that point (SNR 20 dB; see the module docstring).
LOG_MAX_REL_STD = 0.1

#: Pair frequencies are bounded to ``[f_min / PAIR_MIN_DIVISOR, PAIR_MAX_FACTOR * f_max]``:
#: a pair far above the band is indistinguishable from delay and gain.
PAIR_MAX_FACTOR = 2.0
PAIR_MIN_DIVISOR = 10.0
#: Real pole and zero corners are bounded to ``[f_min / REAL_MIN_DIVISOR,
#: REAL_MAX_FACTOR * f_max]`` (a real zero's ``|z|``, through ``nu = f_ref/z``).
REAL_MIN_DIVISOR = 100.0
REAL_MAX_FACTOR = 10.0
#: A parameter within this of a bound (relative to max(1, |bound|), in the
#: parameter vector's units) is reported on it (the solver's ``ON_BOUND_RTOL``
#: is what it holds there, a much tighter test).
BOUND_REPORT_RTOL = 1e-6
#: Bounds of the damping ratios.
POLE_DAMPING_BOUNDS = (1e-6, 0.999)
ZERO_DAMPING_BOUNDS = (-0.999, 0.999)
#: A delay parameter below this (in :data:`DELAY_UNIT_S`) is zero.
DELAY_ZERO = 1e-9
#: Half-width of the bounds that pin the delay parameter when it is not fitted.
PINNED_DELAY_HALF_WIDTH = 1e-12


@dataclass(frozen=True)
class ParameterLayout:
    """How a parameter vector maps onto a :class:`~stmid.ResonantModel`.

    Vector order: ``ln|C|, T / DELAY_UNIT_S, ln p_k..., nu_j..., (ln f, zeta)
    per pole pair..., (ln f, zeta) per zero pair...``.
    """

    sign: float
    f_ref_hz: float
    n_real_poles: int
    n_real_zeros: int
    n_pole_pairs: int
    n_zero_pairs: int
    fit_delay: bool = True

    @property
    def size(self) -> int:
        """Length of the parameter vector."""
        return 2 + self.n_real_poles + self.n_real_zeros + 2 * (self.n_pole_pairs + self.n_zero_pairs)

    def slices(self) -> dict[str, slice]:
        """Slices of the groups ``lnc``, ``delay``, ``rp``, ``rz``, ``pp``, ``zp``."""
        return dict(self._slices)

    @cached_property
    def _slices(self) -> dict[str, slice]:
        i = 2
        out = {"lnc": slice(0, 1), "delay": slice(1, 2)}
        out["rp"] = slice(i, i + self.n_real_poles)
        i += self.n_real_poles
        out["rz"] = slice(i, i + self.n_real_zeros)
        i += self.n_real_zeros
        out["pp"] = slice(i, i + 2 * self.n_pole_pairs)
        i += 2 * self.n_pole_pairs
        out["zp"] = slice(i, i + 2 * self.n_zero_pairs)
        return out

    @classmethod
    def of(cls, model: ResonantModel, *, f_ref_hz: float, fit_delay: bool = True) -> ParameterLayout:
        """Layout with the structure of ``model`` (its counts and the sign of C)."""
        return cls(
            sign=float(np.sign(model.dc_gain)),
            f_ref_hz=float(f_ref_hz),
            n_real_poles=len(model.real_poles_hz),
            n_real_zeros=len(model.real_zeros_hz),
            n_pole_pairs=len(model.pole_pairs),
            n_zero_pairs=len(model.zero_pairs),
            fit_delay=fit_delay,
        )

    def pack(self, model: ResonantModel) -> NDArray[np.float64]:
        """Parameter vector of ``model``."""
        x = [np.log(abs(model.dc_gain)), model.delay_s * (1.0 / DELAY_UNIT_S)]
        x += [np.log(p) for p in model.real_poles_hz]
        x += [self.f_ref_hz / z for z in model.real_zeros_hz]
        for p in model.pole_pairs:
            x += [np.log(p.hz), p.damping]
        for p in model.zero_pairs:
            x += [np.log(p.hz), p.damping]
        return np.array(x, dtype=float)

    def unpack(self, x: NDArray[np.float64], *, name: str = "") -> ResonantModel:
        """Model of a parameter vector (lists sorted as the model sorts them)."""
        sl = self.slices()
        pp = x[sl["pp"]].reshape(-1, 2)
        zp = x[sl["zp"]].reshape(-1, 2)
        return ResonantModel(
            dc_gain=self.sign * float(np.exp(x[0])),
            delay_s=float(x[1]) * DELAY_UNIT_S if x[1] > DELAY_ZERO else 0.0,
            real_poles_hz=tuple(float(np.exp(v)) for v in x[sl["rp"]]),
            real_zeros_hz=tuple(self.f_ref_hz / float(v) for v in x[sl["rz"]]),
            pole_pairs=tuple(Pair(float(np.exp(a)), float(b)) for a, b in pp),
            zero_pairs=tuple(Pair(float(np.exp(a)), float(b)) for a, b in zp),
            name=name,
        )

    def bounds(self, f_min_hz: float, f_max_hz: float, max_delay_s: float) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """Lower and upper bounds: real pole corners within ``[f_min /
        REAL_MIN_DIVISOR, REAL_MAX_FACTOR f_max]``, real zeros above ``f_min /
        REAL_MIN_DIVISOR`` in magnitude, pairs within ``[f_min /
        PAIR_MIN_DIVISOR, PAIR_MAX_FACTOR f_max]``, dampings as in the module
        docstring, ``0 <= T <= max_delay_s``."""
        sl = self.slices()
        lo = np.full(self.size, -np.inf)
        hi = np.full(self.size, np.inf)
        lo[1], hi[1] = 0.0, max(max_delay_s * (1.0 / DELAY_UNIT_S), DELAY_ZERO)
        if not self.fit_delay:
            lo[1], hi[1] = -PINNED_DELAY_HALF_WIDTH, PINNED_DELAY_HALF_WIDTH
        f_lo, f_hi = np.log(f_min_hz / PAIR_MIN_DIVISOR), np.log(f_max_hz * PAIR_MAX_FACTOR)
        lo[sl["rp"]], hi[sl["rp"]] = np.log(f_min_hz / REAL_MIN_DIVISOR), np.log(f_max_hz * REAL_MAX_FACTOR)
        nu_max = self.f_ref_hz / (f_min_hz / REAL_MIN_DIVISOR)
        lo[sl["rz"]], hi[sl["rz"]] = -nu_max, nu_max
        for key, (dlo, dhi) in (("pp", POLE_DAMPING_BOUNDS), ("zp", ZERO_DAMPING_BOUNDS)):
            idx = np.arange(sl[key].start, sl[key].stop)
            lo[idx[0::2]], hi[idx[0::2]] = f_lo, f_hi
            lo[idx[1::2]], hi[idx[1::2]] = dlo, dhi
        return lo, hi


@dataclass(frozen=True)
class StructuredFit:
    """Result of :func:`refine_structured`.

    Attributes
    ----------
    model
        Refined model.
    layout, x
        Parameter layout and optimal vector (see :class:`ParameterLayout`).
    jacobian
        Weighted residual Jacobian at the optimum, shape (2N, size).
    chi2
        Weighted sum of squared residuals (a chi-square when variances are known).
    dof
        ``2 N_used - P_free``: two real residuals per point with a non-zero
        weight, less the free parameters (``size``, less one when the delay
        is held fixed).
    known_variance
        Whether the weights came from measured variances.
    residual
        ``"log"`` or ``"complex"``.
    nfev
        Function evaluations.
    converged
        A tolerance of the optimiser was met within its evaluation budget.
    message
        Optimiser message.
    at_bound
        Names of parameters that ended on a bound.
    """

    model: ResonantModel
    layout: ParameterLayout
    x: NDArray[np.float64]
    jacobian: NDArray[np.float64]
    chi2: float
    dof: int
    known_variance: bool
    residual: ResidualKind
    nfev: int
    converged: bool
    message: str
    at_bound: tuple[str, ...]

    @property
    def chi2_per_dof(self) -> float:
        """``chi2 / dof``."""
        return self.chi2 / max(self.dof, 1)


def residual_sigma(g: FrequencyResponse, kind: ResidualKind) -> NDArray[np.float64]:
    """Per-point standard deviation of each real residual component of ``kind``
    (before weighting): see the module docstring."""
    mag = np.abs(g.h)
    if g.variance is None:
        return np.ones(len(g)) if kind == "log" else mag
    sig = np.sqrt(g.variance / 2.0)
    sig = np.maximum(sig, 1e-9 * mag)
    return sig / mag if kind == "log" else sig


def refinement_bounds(
    layout: ParameterLayout, f_hz: NDArray[np.float64], initial: ResonantModel, max_delay_s: float | None = None
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """The bounds :func:`refine_structured` refines within on the grid
    ``f_hz``: :meth:`ParameterLayout.bounds` with the delay up to
    ``max_delay_s`` (default :func:`~stmid.fit.delay.default_max_delay_s`),
    or the start's delay if that is larger."""
    t_max = default_max_delay_s(float(f_hz[-1])) if max_delay_s is None else float(max_delay_s)
    return layout.bounds(float(f_hz[0]), float(f_hz[-1]), max(t_max, initial.delay_s))


def strictly_inside(x: NDArray[np.float64], lo: NDArray[np.float64], hi: NDArray[np.float64]) -> NDArray[np.float64]:
    """``x`` clipped 1e-9 of each finite span inside ``(lo, hi)``: where a
    refinement may start (the solver takes only strictly feasible starts)."""
    span = hi - lo
    eps = np.where(np.isfinite(span), 1e-9 * np.maximum(span, 1e-12), 0.0)
    return np.clip(x, lo + eps, hi - eps)


def refine_structured(
    g: FrequencyResponse,
    initial: ResonantModel,
    *,
    residual: ResidualKind = "log",
    weights: ArrayLike | None = None,
    fit_delay: bool = True,
    max_delay_s: float | None = None,
    max_nfev: int = 400,
    f_ref_hz: float | None = None,
    tol: float = 1e-10,
) -> StructuredFit:
    """Refine every parameter of ``initial`` against ``g``.

    Parameters
    ----------
    g
        Measured response (its ``variance``, if any, weights the residuals).
    initial
        Start model, e.g. a vector fit grouped into pairs; fixes the structure
        (numbers of real poles/zeros and pairs) and the sign of C.
    residual
        ``"log"`` (log-magnitude and phase) or ``"complex"`` (complex error
        relative to the noise), see module docstring.
    weights
        Extra per-point multipliers of the residuals (e.g. 0 to mask), shape (N,).
    fit_delay
        Refine the delay (else it stays at ``initial.delay_s``).
    max_delay_s
        Upper bound of the delay; default
        :func:`~stmid.fit.delay.default_max_delay_s` (ten periods of ``f_max``).
    max_nfev
        Function-evaluation budget of the optimiser.
    f_ref_hz
        Scale of the real-zero parameter ``nu = f_ref/z``; default ``f_max``.
    tol
        ``xtol``, ``ftol`` and ``gtol`` of the optimiser.

    Returns
    -------
    StructuredFit
    """
    f = g.f_hz
    f_ref = float(f[-1]) if f_ref_hz is None else float(f_ref_hz)
    layout = ParameterLayout.of(initial, f_ref_hz=f_ref, fit_delay=fit_delay)
    if 2 * len(g) <= layout.size:
        raise InputError(
            f"{len(g)} points are too few for a model with {layout.size} parameters "
            f"(need more than {layout.size // 2})"
        )
    lo, hi = refinement_bounds(layout, f, initial, max_delay_s)
    x0 = layout.pack(initial)
    if not fit_delay:
        x0[1] = 0.0
        fixed_delay = initial.delay_s
    else:
        fixed_delay = 0.0
    x0 = strictly_inside(x0, lo, hi)
    res = _Residual(g, layout, residual, weights, fixed_delay)
    sol = res.solve(x0, lo, hi, max_nfev=max_nfev, tol=tol)
    r, jac = sol.r, sol.jac
    names = parameter_names(layout)
    # A delay on its lower bound (zero) is physical, not a symptom. Reported on
    # a bound: the solver's own mask, or within BOUND_REPORT_RTOL of it (a last
    # step toward a bound stops a fraction short of it: a real zero 6e-10 inside
    # -f_min/100 was reported as an ordinary value, "-10 +- 72 MHz").
    on_bound = np.where(sol.active_mask != 0, sol.active_mask, active_mask(sol.x, lo, hi, BOUND_REPORT_RTOL))
    at_bound = tuple(
        n for n, a in zip(names, on_bound) if a != 0 and not (n == "delay_s" and (a < 0 or not fit_delay))
    )
    model = layout.unpack(sol.x, name=initial.name)
    if not fit_delay:
        model = _with_delay(model, fixed_delay)
    n_free = layout.size - (0 if fit_delay else 1)
    n_used = int(np.count_nonzero(res.wt > 0))
    # (a fixed delay's Jacobian column is zero: the kernel writes it so)
    return StructuredFit(
        model=model,
        layout=layout,
        x=sol.x,
        jacobian=jac,
        chi2=float(r @ r),
        dof=2 * n_used - n_free,
        known_variance=g.variance is not None,
        residual=residual,
        nfev=int(sol.nfev),
        converged=sol.converged,
        message=str(sol.message),
        at_bound=at_bound,
    )


class _Residual:
    """The weighted residual vector of :func:`refine_structured` and its
    Jacobian (module docstring): real parts then imaginary parts, ``"log"``
    with the complex residual at the ``noisy`` points, computed by the
    compiled kernel of :mod:`stmid.fit.sf_kernel`, which also runs the whole
    refinement."""

    def __init__(self, g: FrequencyResponse, layout: ParameterLayout, kind: ResidualKind,
                 weights: ArrayLike | None, fixed_delay_s: float) -> None:
        """Weights ``1/sigma`` of :func:`residual_sigma` (complex ones at the
        points a log fit measures poorly), times the extra ``weights``."""
        f = g.f_hz
        wt = 1.0 / residual_sigma(g, kind)
        noisy = np.zeros(f.shape, dtype=bool)
        if kind == "log" and g.variance is not None:
            noisy = np.sqrt(g.variance) > LOG_MAX_REL_STD * np.abs(g.h)
            wt[noisy] = 1.0 / residual_sigma(g, "complex")[noisy]
        if weights is not None:
            extra = np.asarray(weights, dtype=float)
            if extra.shape != f.shape or np.any(extra < 0) or not np.all(np.isfinite(extra)):
                raise InputError("weights must be finite, >= 0 and one per frequency")
            wt = wt * extra
        om = TWO_PI * f
        self.wt = wt
        self._kernel = sf_native.native_residual().bind(
            (layout.n_real_poles, layout.n_real_zeros, layout.n_pole_pairs, layout.n_zero_pairs),
            f_ref_hz=layout.f_ref_hz, sign=layout.sign, fit_delay=layout.fit_delay, log_kind=kind == "log",
            om=om, ln_h=np.log(g.h.astype(complex)), h=g.h, wt=wt, noisy=noisy, delay=-1j * om * fixed_delay_s,
        )

    def evaluate(self, x: NDArray[np.float64]) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """Residual vector (2N,) and Jacobian (2N, size) at ``x``."""
        return self._kernel.evaluate(x)

    def solve(self, x0: NDArray[np.float64], lo: NDArray[np.float64], hi: NDArray[np.float64], *, max_nfev: int,
              tol: float) -> BoundedFit:
        """The bounded Levenberg-Marquardt refinement of
        :func:`stmid.fit.bounded_lm.least_squares_bounded` on this residual,
        compiled (:func:`stmid.fit.sf_kernel.solve`)."""
        return self._kernel.solve(x0, lo, hi, max_nfev=max_nfev, tol=tol)


def _with_delay(model: ResonantModel, delay_s: float) -> ResonantModel:
    from dataclasses import replace

    return replace(model, delay_s=delay_s)


def parameter_names(layout: ParameterLayout) -> list[str]:
    """Readable names of the parameter vector entries, in layout order."""
    names = ["ln_abs_dc_gain", "delay_s"]
    names += [f"real_pole_{k}" for k in range(layout.n_real_poles)]
    names += [f"real_zero_{k}" for k in range(layout.n_real_zeros)]
    for k in range(layout.n_pole_pairs):
        names += [f"pole_pair_{k}_hz", f"pole_pair_{k}_damping"]
    for k in range(layout.n_zero_pairs):
        names += [f"zero_pair_{k}_hz", f"zero_pair_{k}_damping"]
    return names
