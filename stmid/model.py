"""`ResonantModel`: the structured plant form of SPEC §3 (seed eqs. 3.13-3.15).

.. math::

    G(s) = C e^{-sT} \\frac{\\prod_j (1 + s/(2\\pi z_j))}{\\prod_k (1 + s/(2\\pi p_k))}
           \\frac{\\prod_m Q(s; f_{z,m}, \\zeta_{z,m})}{\\prod_n Q(s; f_{p,n}, \\zeta_{p,n})},
    \\qquad Q(s; f, \\zeta) = (s/2\\pi f)^2 + 2\\zeta s/(2\\pi f) + 1

``C = G(0)`` keeps its physical (negative) sign. A negative real zero
frequency is a right-half-plane zero; a negative damping of a zero pair is a
right-half-plane pair (the Omicron model, eq. 3.15).
"""

from __future__ import annotations

import math
from collections.abc import Collection, Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .errors import InputError
from .numfmt import format_pm, format_value
from .units import TWO_PI
from .validate import is_integer, is_real

if TYPE_CHECKING:  # pragma: no cover
    import control

__all__ = ["Pair", "ResonantModel", "MODEL_SCHEMA_VERSION"]

MODEL_SCHEMA_VERSION = 1
#: Most poles at the origin a model may carry.
MAX_INTEGRATORS = 4


@dataclass(frozen=True)
class Pair:
    """A complex pole or zero pair: natural frequency in Hz and damping ratio."""

    hz: float
    damping: float

    def __post_init__(self) -> None:
        object.__setattr__(self, "hz", float(self.hz))
        object.__setattr__(self, "damping", float(self.damping))
        if not (math.isfinite(self.hz) and self.hz > 0):
            raise InputError(f"pair frequency must be finite and > 0 Hz, got {self.hz!r}")
        if not math.isfinite(self.damping) or abs(self.damping) >= 1.0 + 1e-12:
            raise InputError(
                f"pair damping must satisfy |damping| < 1 (else it is two real roots), "
                f"got {self.damping!r} at {self.hz:g} Hz"
            )

    def q(self, s: NDArray[np.complex128]) -> NDArray[np.complex128]:
        """Normalised quadratic ``Q(s; f, zeta)`` of SPEC §3."""
        x = s / (TWO_PI * self.hz)
        return x * x + 2.0 * self.damping * x + 1.0

    def roots_rad_s(self) -> NDArray[np.complex128]:
        """The two roots of Q in rad/s (upper half-plane first)."""
        wn, z = TWO_PI * self.hz, self.damping
        wd = wn * math.sqrt(max(0.0, 1.0 - z * z))
        return np.array([-z * wn + 1j * wd, -z * wn - 1j * wd])


def _number(v: Any, what: str) -> float:
    """``float(v)`` for a real number (not a string or bool), else InputError."""
    if not is_real(v):
        raise InputError(f"{what} must be a number, got {v!r}")
    return float(v)


def _sequence(items: Any, what: str) -> list[Any]:
    """``items`` as a list; a scalar or a string is refused (``real_poles_hz=1000.``
    was numpy's or Python's TypeError)."""
    if isinstance(items, (str, bytes, Mapping)) or not isinstance(items, Iterable):
        raise InputError(f"{what} must be a sequence, got {items!r}", expected="e.g. (1100.0,) or []")
    return list(items)


def _pairs(items: Iterable[Any]) -> tuple[Pair, ...]:
    out = []
    for it in _sequence(items, "pole_pairs / zero_pairs"):
        if isinstance(it, Pair):
            out.append(it)
        elif isinstance(it, Mapping):
            try:
                out.append(Pair(_number(it["hz"], "pair hz"), _number(it["damping"], "pair damping")))
            except KeyError as exc:
                raise InputError(f"pair {dict(it)!r} lacks key {exc}", expected="keys 'hz' and 'damping'") from None
        else:
            parts = _sequence(it, "a pair")
            if len(parts) != 2:
                raise InputError(f"a pair is (hz, damping), got {it!r}")
            out.append(Pair(_number(parts[0], "pair hz"), _number(parts[1], "pair damping")))
    return tuple(sorted(out, key=lambda p: p.hz))


def _reals(items: Iterable[float], what: str) -> tuple[float, ...]:
    vals = tuple(_number(v, what) for v in _sequence(items, what + "s"))
    for v in vals:
        if not math.isfinite(v) or v == 0:
            raise InputError(f"{what} must be finite and non-zero Hz, got {v!r}")
    return tuple(sorted(vals, key=abs))


@dataclass(frozen=True)
class ResonantModel:
    """Structured resonant plant model (SPEC §3).

    Parameters
    ----------
    dc_gain
        Signed DC gain ``C = G(0)`` (linear).
    delay_s
        Pure delay ``T`` in seconds (>= 0).
    real_poles_hz, real_zeros_hz
        Corner frequencies ``p_k``, ``z_j`` in Hz of the first-order factors
        ``1 + s/(2 pi f)``; negative means right-half-plane.
    pole_pairs, zero_pairs
        Complex pairs ``(hz, damping)``; sorted by frequency on construction.
    integrators
        Number ``k`` of poles at the origin (0-4): ``G(s) = C s^-k ...``. For
        ``k > 0``, ``C`` is the gain of ``s^k G(s)`` at ``s = 0`` (units of
        ``(rad/s)^k``); loops measured with their integrator(s) need it, an STM
        scanner plant has none.
    """

    dc_gain: float
    delay_s: float = 0.0
    real_poles_hz: tuple[float, ...] = ()
    real_zeros_hz: tuple[float, ...] = ()
    pole_pairs: tuple[Pair, ...] = ()
    zero_pairs: tuple[Pair, ...] = ()
    name: str = field(default="", compare=False)
    integrators: int = 0

    def __post_init__(self) -> None:
        object.__setattr__(self, "dc_gain", _number(self.dc_gain, "dc_gain"))
        object.__setattr__(self, "delay_s", _number(self.delay_s, "delay_s"))
        if not math.isfinite(self.dc_gain) or self.dc_gain == 0:
            raise InputError(f"dc_gain must be finite and non-zero, got {self.dc_gain!r}")
        if not math.isfinite(self.delay_s) or self.delay_s < 0:
            raise InputError(f"delay_s must be finite and >= 0, got {self.delay_s!r}")
        object.__setattr__(self, "dc_gain", float(self.dc_gain))
        object.__setattr__(self, "delay_s", float(self.delay_s))
        object.__setattr__(self, "real_poles_hz", _reals(self.real_poles_hz, "real pole"))
        object.__setattr__(self, "real_zeros_hz", _reals(self.real_zeros_hz, "real zero"))
        object.__setattr__(self, "pole_pairs", _pairs(self.pole_pairs))
        object.__setattr__(self, "zero_pairs", _pairs(self.zero_pairs))
        k = self.integrators
        if not is_integer(k) or not 0 <= k <= MAX_INTEGRATORS:
            raise InputError(f"integrators must be an integer 0-{MAX_INTEGRATORS}, got {k!r}")
        object.__setattr__(self, "integrators", int(k))

    # ---------------------------------------------------------------- evaluate
    @property
    def rhp_poles_hz(self) -> tuple[float, ...]:
        """``|f|`` in Hz of the right-half-plane poles: negative real poles and
        pole pairs of negative damping (integrators aside: at the origin)."""
        return tuple(abs(p) for p in self.real_poles_hz if p < 0) + tuple(
            p.hz for p in self.pole_pairs if p.damping < 0
        )

    @property
    def dc_gain_db(self) -> float:
        """``20 log10 |C|``."""
        return 20.0 * math.log10(abs(self.dc_gain))

    def with_dc_gain_db(self, dc_gain_db: float) -> ResonantModel:
        """Same dynamics, ``|C|`` set to ``dc_gain_db`` (sign kept)."""
        c = math.copysign(10.0 ** (dc_gain_db / 20.0), self.dc_gain)
        return _replace(self, dc_gain=c)

    def rational_s(self, s: ArrayLike) -> NDArray[np.complex128]:
        """The delay-free part ``G(s) e^{sT}`` at complex ``s`` (rad/s)."""
        s = np.asarray(s, dtype=complex)
        out = np.full(s.shape, self.dc_gain, dtype=complex)
        if self.integrators:
            with np.errstate(divide="ignore", invalid="ignore"):
                out = out / s**self.integrators
        for z in self.real_zeros_hz:
            out *= 1.0 + s / (TWO_PI * z)
        for p in self.real_poles_hz:
            out /= 1.0 + s / (TWO_PI * p)
        for pz in self.zero_pairs:
            out *= pz.q(s)
        for pp in self.pole_pairs:
            out /= pp.q(s)
        return out

    def evaluate_s(self, s: ArrayLike) -> NDArray[np.complex128]:
        """``G(s)`` at complex ``s`` in rad/s, delay included."""
        s = np.asarray(s, dtype=complex)
        return self.rational_s(s) * np.exp(-s * self.delay_s)

    def response(self, f_hz: ArrayLike, *, name: str | None = None):
        """Frequency response on ``f_hz`` (Hz) as a :class:`~stmid.FrequencyResponse`."""
        from .frd import FrequencyResponse

        f = np.asarray(f_hz, dtype=float)
        return FrequencyResponse(f, self.evaluate_s(1j * TWO_PI * f), name=name or self.name or "model")

    # ----------------------------------------------------------- other forms
    def zpk(self) -> tuple[NDArray[np.complex128], NDArray[np.complex128], float]:
        """Zeros, poles (rad/s) and gain ``k`` with ``G = k prod(s-z)/prod(s-p)``.

        The delay is not included.
        """
        zeros = [-TWO_PI * z for z in self.real_zeros_hz]
        poles = [-TWO_PI * p for p in self.real_poles_hz]
        for pz in self.zero_pairs:
            zeros.extend(pz.roots_rad_s())
        for pp in self.pole_pairs:
            poles.extend(pp.roots_rad_s())
        z = np.array(zeros, dtype=complex)
        p = np.array(poles, dtype=complex)
        # Each normalised factor (1 - s/r) equals (-1/r)(s - r).
        k = self.dc_gain * np.prod(-1.0 / z).real / np.prod(-1.0 / p).real
        p = np.concatenate([p, np.zeros(self.integrators, dtype=complex)])
        return z, p, float(k)

    def polynomials(self) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """Numerator and denominator coefficients in ``s`` (highest power first),
        as in eq. (3.15); the delay is not included."""
        z, p, k = self.zpk()
        num = k * np.real(np.poly(z)) if z.size else np.array([k])
        den = np.real(np.poly(p)) if p.size else np.array([1.0])
        return np.atleast_1d(num), np.atleast_1d(den)

    def to_control(self, *, pade_order: int = 4) -> control.TransferFunction:
        """A ``control.TransferFunction``; the delay as a Padé approximant of
        ``pade_order`` (ignored when the model has no delay)."""
        import control

        num, den = self.polynomials()
        tf = control.tf(num, den)
        if self.delay_s > 0:
            if pade_order < 1:
                raise InputError(
                    f"model has a {self.delay_s * 1e6:g} us delay; pade_order must be >= 1"
                )
            pn, pd = control.pade(self.delay_s, pade_order)
            tf = tf * control.tf(pn, pd)
        return tf

    @classmethod
    def from_polynomials(
        cls,
        num: Sequence[float],
        den: Sequence[float],
        *,
        delay_s: float = 0.0,
        name: str = "",
        imag_tol: float = 1e-9,
    ) -> ResonantModel:
        """Structured form of a rational ``num(s)/den(s)`` (coefficients highest
        power first), e.g. eq. (3.15). Roots at the origin are refused."""
        num = np.trim_zeros(np.asarray(num, dtype=float), "f")
        den = np.trim_zeros(np.asarray(den, dtype=float), "f")
        if num.size == 0 or den.size == 0:
            raise InputError("numerator and denominator must not be zero polynomials")
        c = num[-1] / den[-1] if den[-1] != 0 else np.inf
        if not np.isfinite(c) or c == 0:
            raise InputError("model has a root at s = 0; the resonant form needs a finite non-zero DC gain")
        rz, pz = _split_roots(np.roots(num), imag_tol)
        rp, pp = _split_roots(np.roots(den), imag_tol)
        return cls(c, delay_s, tuple(rp), tuple(rz), tuple(pp), tuple(pz), name=name)

    # ----------------------------------------------------------------- table
    def format_table(
        self,
        *,
        uncertainty: Mapping[str, Any] | None = None,
        at_bound: Collection[str] = (),
    ) -> str:
        """Parameter table in the layout of the seed's Tables 3.1/3.2.

        A header line with C (linear and dB) and the delay, the real poles and
        zeros, then one column per pair index ``i`` and rows: pole-pair
        frequency, pole damping, zero-pair frequency, zero damping.

        Numbers follow :mod:`stmid.numfmt`: frequencies and the delay with an
        SI prefix, and with ``uncertainty`` (standard deviations keyed and
        ordered like :meth:`to_dict`) ``value ± std`` with two significant
        digits of the std, e.g. ``8.249997 kHz ± 50 mHz``. A std of 0 prints
        ``(fixed)``, an infinite or NaN one ``(undetermined)``. Parameters
        named in ``at_bound`` (names of
        :func:`stmid.fit.structured.parameter_names`, index ``k`` in the
        sorted order of this model: ``ln_abs_dc_gain``, ``delay_s``,
        ``real_pole_k``, ``real_zero_k``, ``pole_pair_k_hz``,
        ``pole_pair_k_damping``, ``zero_pair_k_hz``, ``zero_pair_k_damping``)
        print ``value (on bound)`` instead of an error bar. A model with
        poles at the origin (an ``integrators`` count) says so in the header.
        """
        u = uncertainty or {}
        bound = set(at_bound)

        def sd(key: str, idx: int | None = None, sub: str | None = None) -> float | None:
            v = u.get(key)
            if v is None:
                return None
            if idx is not None:
                v = v[idx] if idx < len(v) else None
                if v is not None and sub is not None:
                    v = v.get(sub)
            return None if v is None else float(v)

        def cell(value: float, std: float | None, unit: str, name: str) -> str:
            return _cell(value, std, unit, on_bound=name in bound)

        title = self.name or "model"
        head = (
            f"{title}: C = {cell(self.dc_gain, sd('dc_gain'), '', 'ln_abs_dc_gain')} "
            f"({cell(self.dc_gain_db, sd('dc_gain_db'), 'dB', 'ln_abs_dc_gain')}), "
            f"T = {cell(self.delay_s, sd('delay_s'), 's', 'delay_s')}"
        )
        if self.integrators:
            k_int = self.integrators
            head += (
                f", {k_int} integrator{'s' if k_int > 1 else ''} (1/s{'^' + str(k_int) if k_int > 1 else ''}; "
                f"C is the gain of s{'^' + str(k_int) if k_int > 1 else ''} G at s = 0)"
            )
        lines = [head]
        for label, key, vals, stem in (
            ("real poles", "real_poles_hz", self.real_poles_hz, "real_pole"),
            ("real zeros", "real_zeros_hz", self.real_zeros_hz, "real_zero"),
        ):
            text = ", ".join(cell(v, sd(key, k), "Hz", f"{stem}_{k}") for k, v in enumerate(vals)) or "-"
            lines.append(f"{label}: {text}")
        n = max(len(self.pole_pairs), len(self.zero_pairs))
        if n:
            rows = [["i"] + [str(k + 1) for k in range(n)]]
            for label, key, pairs, attr in (
                ("pole pair", "pole_pairs", self.pole_pairs, "hz"),
                ("pole damping", "pole_pairs", self.pole_pairs, "damping"),
                ("zero pair", "zero_pairs", self.zero_pairs, "hz"),
                ("zero damping", "zero_pairs", self.zero_pairs, "damping"),
            ):
                row = [label]
                unit = "Hz" if attr == "hz" else ""
                stem = key[:-1]  # pole_pair / zero_pair
                for k in range(n):
                    if k < len(pairs):
                        row.append(cell(getattr(pairs[k], attr), sd(key, k, attr), unit, f"{stem}_{k}_{attr}"))
                    else:
                        row.append("-")
                rows.append(row)
            widths = [max(len(r[c]) for r in rows) for c in range(n + 1)]
            for r in rows:
                lines.append("  ".join(t.rjust(w) if c else t.ljust(w) for c, (t, w) in enumerate(zip(r, widths))))
        return "\n".join(lines)

    # ------------------------------------------------------------------ JSON
    def to_dict(
        self,
        *,
        fit: Mapping[str, Any] | None = None,
        uncertainty: Mapping[str, Any] | None = None,
    ) -> dict[str, Any]:
        """The model JSON contract of SPEC §7 (``fit``/``uncertainty`` null if not given)."""
        return {
            "stmid_model": MODEL_SCHEMA_VERSION,
            "form": "resonant",
            "name": self.name,
            "dc_gain": self.dc_gain,
            "dc_gain_db": self.dc_gain_db,
            "delay_s": self.delay_s,
            "real_poles_hz": list(self.real_poles_hz),
            "real_zeros_hz": list(self.real_zeros_hz),
            "pole_pairs": [{"hz": p.hz, "damping": p.damping} for p in self.pole_pairs],
            "zero_pairs": [{"hz": p.hz, "damping": p.damping} for p in self.zero_pairs],
            "integrators": self.integrators,
            "fit": None if fit is None else dict(fit),
            "uncertainty": None if uncertainty is None else dict(uncertainty),
        }

    @classmethod
    def from_dict(cls, d: Mapping[str, Any]) -> ResonantModel:
        """Inverse of :meth:`to_dict`; validates the contract's required keys."""
        if not isinstance(d, Mapping):
            raise InputError(f"a model is a mapping (model.json's object), got {type(d).__name__}",
                             expected='{"stmid_model": 1, "form": "resonant", ...}')
        if d.get("stmid_model") != MODEL_SCHEMA_VERSION:
            raise InputError(
                f"not an stmid model (stmid_model = {d.get('stmid_model')!r})",
                expected=f"stmid_model = {MODEL_SCHEMA_VERSION}",
            )
        if d.get("form") != "resonant":
            raise InputError(f"unsupported model form {d.get('form')!r}", expected="form = 'resonant'")
        missing = [k for k in ("dc_gain", "delay_s", "real_poles_hz", "real_zeros_hz", "pole_pairs", "zero_pairs") if k not in d]
        if missing:
            raise InputError(f"model lacks key(s) {', '.join(missing)}")
        try:
            return cls(
                float(d["dc_gain"]),
                float(d["delay_s"]),
                tuple(d["real_poles_hz"]),
                tuple(d["real_zeros_hz"]),
                _pairs(d["pole_pairs"]),
                _pairs(d["zero_pairs"]),
                name=str(d.get("name", "")),
                integrators=_integrator_count(d.get("integrators", 0)),
            )
        except (TypeError, ValueError) as exc:
            if isinstance(exc, InputError):
                raise
            raise InputError(f"model has a malformed value: {exc}") from None


def _integrator_count(value: Any) -> int:
    """The model JSON's optional ``integrators`` (an integer; 2.0 is accepted as 2)."""
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value) or value != int(value):
        raise InputError(f"integrators must be an integer 0-{MAX_INTEGRATORS}, got {value!r}")
    return int(value)


def _replace(m: ResonantModel, **changes: Any) -> ResonantModel:
    from dataclasses import replace

    return replace(m, **changes)


def _split_roots(roots: NDArray[np.complex128], imag_tol: float) -> tuple[list[float], list[Pair]]:
    """Roots (rad/s) into real corner frequencies (Hz) and complex pairs."""
    reals: list[float] = []
    pairs: list[Pair] = []
    for r in roots:
        if abs(r) == 0:
            raise InputError("root at s = 0 cannot be written in the resonant form")
        if abs(r.imag) <= imag_tol * abs(r):
            reals.append(-r.real / TWO_PI)
        elif r.imag > 0:
            wn = abs(r)
            pairs.append(Pair(wn / TWO_PI, -r.real / wn))
    return reals, pairs


def _cell(value: float, std: float | None, unit: str, *, on_bound: bool = False) -> str:
    """One table entry: ``value (on bound)``, ``value`` without a std,
    ``value (fixed)`` for a std of 0, ``value (undetermined)`` for an infinite
    or NaN std, else ``value ± std`` (:func:`stmid.numfmt.format_pm`)."""
    if on_bound:
        return f"{format_value(value, unit)} (on bound)"
    if std is None:
        return format_value(value, unit)
    if not math.isfinite(std):
        return f"{format_value(value, unit)} (undetermined)"
    if std <= 0:
        return f"{format_value(value, unit)} (fixed)"
    return format_pm(value, std, unit)
