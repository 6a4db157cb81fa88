"""`FrequencyResponse`: one measured or computed complex frequency response.

Variance convention
-------------------
``variance[k]`` is the variance of the complex value ``h[k]``,
``E|h_k - E h_k|^2`` (real plus imaginary part), assuming circular noise.
Then the standard deviation of the magnitude and of the phase (radians) are
both ``sqrt(variance / 2)`` relative to ``|h|``; :attr:`mag_db_std` and
:attr:`phase_deg_std` apply this. Arithmetic propagates variance to first
order assuming independent operands (SPEC §2: "propagate them through the
division (first order)").
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field, replace
from types import MappingProxyType
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .errors import DivisionError, GridError, InputError
from .units import (
    DB_PER_NEPER,
    complex_from_polar_db,
    db_from_mag,
    deg_from_rad,
    hz_to_rad_s,
    rad_from_deg,
    rad_s_to_hz,
    unwrap_deg,
    wrap_deg,
)
from .validate import is_integer

if TYPE_CHECKING:  # pragma: no cover
    import control
    import pandas as pd

__all__ = ["FrequencyResponse", "variance_from_coherence"]

#: Two grids are "the same" when every frequency agrees to this relative tolerance.
GRID_RTOL = 1e-9


def _readonly(a: NDArray[Any]) -> NDArray[Any]:
    a = np.array(a, copy=True)
    a.setflags(write=False)
    return a


def variance_from_coherence(
    h: ArrayLike, coherence: ArrayLike, n_averages: int, *, coherence_step: float | None = None
) -> NDArray[np.float64]:
    """Complex-value variance of an H1 estimate from its coherence.

    Bendat & Piersol's normalised random error of ``|H|`` is
    ``eps = sqrt(1 - g2) / (sqrt(g2) * sqrt(2 n))`` for ``n`` averages and
    coherence ``g2``; with circular noise the complex variance is
    ``2 (eps |H|)^2 = |H|^2 (1 - g2) / (g2 n)``.

    Parameters
    ----------
    h
        Complex response, shape (N,).
    coherence
        Magnitude-squared coherence in (0, 1], shape (N,).
    n_averages
        Number of independent averages behind each point (>= 1).
    coherence_step
        Print resolution of the coherence values (e.g. 1e-4 for ``0.9987``);
        ``1 - g2`` is taken as at least half of it. A coherence printed as
        ``1.0000`` says ``1 - g2 < 5e-5``, not that the point is noise-free: a
        zero variance would give it all the weight in a fit. ``None``: exact.
    """
    if not is_integer(n_averages) or n_averages < 1:
        raise InputError(f"n_averages must be an integer >= 1, got {n_averages!r}")
    g2 = np.asarray(coherence, dtype=float)
    if g2.shape != np.shape(h):
        raise InputError(f"coherence has shape {g2.shape}, expected {np.shape(h)} (one per point of h)")
    if not np.all((g2 > 0) & (g2 <= 1 + 1e-12)):  # NaN too: it gave a NaN variance
        raise InputError("coherence must lie in (0, 1] to give a variance")
    one_minus = 1.0 - np.minimum(g2, 1.0)
    if coherence_step is not None:
        if not (np.isfinite(coherence_step) and 0 < coherence_step < 1):
            raise InputError(f"coherence_step must lie in (0, 1), got {coherence_step!r}")
        one_minus = np.maximum(one_minus, 0.5 * coherence_step)
    return np.abs(np.asarray(h)) ** 2 * one_minus / ((1.0 - one_minus) * n_averages)


@dataclass(frozen=True, eq=False)
class FrequencyResponse:
    """A complex frequency response on a strictly increasing grid in Hz.

    Parameters
    ----------
    f_hz
        Frequencies in Hz, shape (N,), finite, > 0 and strictly increasing.
    h
        Complex response values, shape (N,), finite.
    variance
        Optional variance of each complex value (see module docstring), >= 0.
    coherence
        Optional magnitude-squared coherence in [0, 1].
    name
        Free label (e.g. ``"u2y"``) used in plots and messages.
    meta
        Free, read-only metadata (source file, instrument, ...).

    Instances are immutable: arrays are read-only copies and every operation
    returns a new object.
    """

    f_hz: NDArray[np.float64]
    h: NDArray[np.complex128]
    variance: NDArray[np.float64] | None = None
    coherence: NDArray[np.float64] | None = None
    name: str = ""
    meta: Mapping[str, Any] = field(default_factory=dict)

    def __post_init__(self) -> None:
        f = np.asarray(self.f_hz, dtype=float)
        h = np.asarray(self.h, dtype=complex)
        label = f" of {self.name!r}" if self.name else ""
        if f.ndim != 1 or h.shape != f.shape:
            raise InputError(
                f"f_hz and h{label} must be 1-D of equal length, got {f.shape} and {h.shape}"
            )
        if f.size == 0:
            raise InputError(f"frequency response{label} has no points")
        bad = ~np.isfinite(f)
        if bad.any():
            raise InputError(f"frequency{label} not finite at index {int(np.argmax(bad))}")
        if np.any(f <= 0):
            k = int(np.argmax(f <= 0))
            raise InputError(
                f"frequency{label} must be > 0, got {f[k]:g} Hz at index {k}"
            )
        d = np.diff(f)
        if np.any(d <= 0):
            k = int(np.argmax(d <= 0)) + 1
            raise InputError(
                f"frequencies{label} must be strictly increasing: {f[k]:g} Hz at index {k} "
                f"follows {f[k - 1]:g} Hz"
            )
        bad = ~np.isfinite(h)
        if bad.any():
            k = int(np.argmax(bad))
            raise InputError(f"response{label} not finite at {f[k]:g} Hz (index {k})")
        object.__setattr__(self, "f_hz", _readonly(f))
        object.__setattr__(self, "h", _readonly(h))
        for attr, lo, hi in (("variance", 0.0, np.inf), ("coherence", 0.0, 1.0 + 1e-12)):
            v = getattr(self, attr)
            if v is None:
                continue
            v = np.asarray(v, dtype=float)
            if v.shape != f.shape:
                raise InputError(f"{attr}{label} has shape {v.shape}, expected {f.shape}")
            ok = np.isfinite(v) & (v >= lo) & (v <= hi)
            if not ok.all():
                k = int(np.argmax(~ok))
                raise InputError(
                    f"{attr}{label} out of range at {f[k]:g} Hz: {v[k]!r}",
                    expected=f"a finite value in [{lo:g}, {hi:g}]" if hi < np.inf else "finite >= 0",
                )
            object.__setattr__(self, attr, _readonly(np.minimum(v, hi) if hi < np.inf else v))
        object.__setattr__(self, "meta", MappingProxyType(dict(self.meta)))

    def __reduce__(self):
        """Pickle (and ``copy.deepcopy``) through the constructor: ``meta`` is a
        read-only view, which pickle cannot store (multiprocessing, joblib and
        caches need this)."""
        return (FrequencyResponse, (self.f_hz, self.h, self.variance, self.coherence, self.name, dict(self.meta)))

    # ------------------------------------------------------------------ derived
    def __len__(self) -> int:
        return int(self.f_hz.size)

    def __repr__(self) -> str:
        extras = [k for k in ("variance", "coherence") if getattr(self, k) is not None]
        ex = f", with {'+'.join(extras)}" if extras else ""
        return (
            f"FrequencyResponse({self.name!r}, {len(self)} points, "
            f"{self.f_hz[0]:g}-{self.f_hz[-1]:g} Hz{ex})"
        )

    @property
    def omega(self) -> NDArray[np.float64]:
        """Angular frequency in rad/s."""
        return hz_to_rad_s(self.f_hz)

    @property
    def mag(self) -> NDArray[np.float64]:
        """Linear magnitude ``|h|``."""
        return np.abs(self.h)

    @property
    def mag_db(self) -> NDArray[np.float64]:
        """Magnitude in dB, ``20 log10 |h|``."""
        with np.errstate(divide="ignore"):
            return db_from_mag(self.h)

    @property
    def phase_deg(self) -> NDArray[np.float64]:
        """Phase in degrees, wrapped to (-180, 180]."""
        return wrap_deg(deg_from_rad(np.angle(self.h)))

    @property
    def phase_deg_unwrapped(self) -> NDArray[np.float64]:
        """Phase in degrees, unwrapped along frequency, first point in (-180, 180]."""
        return unwrap_deg(self.phase_deg)

    @property
    def std(self) -> NDArray[np.float64] | None:
        """Standard deviation of the complex value, ``sqrt(variance)``, or None."""
        return None if self.variance is None else np.sqrt(self.variance)

    @property
    def mag_db_std(self) -> NDArray[np.float64] | None:
        """First-order standard deviation of :attr:`mag_db` in dB, or None."""
        if self.variance is None:
            return None
        return DB_PER_NEPER * np.sqrt(self.variance / 2.0) / np.abs(self.h)

    @property
    def phase_deg_std(self) -> NDArray[np.float64] | None:
        """First-order standard deviation of the phase in degrees, or None."""
        if self.variance is None:
            return None
        return deg_from_rad(np.sqrt(self.variance / 2.0) / np.abs(self.h))

    # --------------------------------------------------------------- selection
    def with_(self, **changes: Any) -> FrequencyResponse:
        """Return a copy with some fields replaced (validated again)."""
        return replace(self, **changes)

    def select(self, keep: ArrayLike) -> FrequencyResponse:
        """Keep the points where the boolean mask ``keep`` is True."""
        k = np.asarray(keep, dtype=bool)
        if k.shape != self.f_hz.shape:
            raise InputError(f"mask has shape {k.shape}, expected {self.f_hz.shape}")
        if not k.any():
            raise InputError(f"selection leaves no points of {self.name or 'response'}")
        return replace(
            self,
            f_hz=self.f_hz[k],
            h=self.h[k],
            variance=None if self.variance is None else self.variance[k],
            coherence=None if self.coherence is None else self.coherence[k],
        )

    def crop(
        self, f_min_hz: float | None = None, f_max_hz: float | None = None
    ) -> FrequencyResponse:
        """Points with ``f_min_hz <= f <= f_max_hz`` (either bound optional)."""
        try:
            lo = -np.inf if f_min_hz is None else float(f_min_hz)
            hi = np.inf if f_max_hz is None else float(f_max_hz)
        except (TypeError, ValueError):
            raise InputError(f"crop needs numbers in Hz, got {f_min_hz!r}, {f_max_hz!r}") from None
        if lo > hi:
            raise InputError(f"crop band is empty: {f_min_hz:g} Hz > {f_max_hz:g} Hz")
        keep = (self.f_hz >= lo) & (self.f_hz <= hi)
        if not keep.any():
            raise GridError(
                f"no point of {self.name or 'response'} "
                f"({self.f_hz[0]:g}-{self.f_hz[-1]:g} Hz) lies in {lo:g}-{hi:g} Hz"
            )
        return self.select(keep)

    def same_grid(self, other: FrequencyResponse) -> bool:
        """True when both responses are on the same frequencies (rtol 1e-9)."""
        return self.f_hz.shape == other.f_hz.shape and bool(
            np.allclose(self.f_hz, other.f_hz, rtol=GRID_RTOL, atol=0.0)
        )

    # ------------------------------------------------------------ interpolation
    def bridgeable(self, *, max_gap_factor: float = 4.0, max_phase_step_deg: float = 90.0):
        """Which intervals between neighbouring points interpolation may cross.

        An interval ``[f_k, f_k+1]`` is bridgeable when its width in log
        frequency is at most ``max_gap_factor`` times the median log spacing
        and the unwrapped phase changes by at most ``max_phase_step_deg``
        across it (a larger step makes the unwrap ambiguous, e.g. across a
        lightly damped resonance sampled too coarsely) or, where the variance
        is known, by no more than three standard deviations of the phase
        difference (a step the noise explains).

        Returns
        -------
        ndarray of bool, shape (N-1,)
        """
        if len(self) < 2:
            return np.zeros(0, dtype=bool)
        dlog = np.diff(np.log(self.f_hz))
        med = float(np.median(dlog))
        dph = np.abs(np.diff(self.phase_deg_unwrapped))
        smooth = dph <= max_phase_step_deg
        if self.variance is not None:
            # A step that the phase noise of the two points explains (3 sigma) is
            # not a structural ambiguity: the interpolated value stays within the
            # variance it carries.
            sd = np.minimum(self.phase_deg_std, 180.0)
            smooth |= 3.0 * np.hypot(sd[:-1], sd[1:]) >= dph
        return (dlog <= max_gap_factor * med * (1 + 1e-9)) & smooth

    def interpolate(
        self,
        f_hz: ArrayLike,
        *,
        max_gap_factor: float = 4.0,
        max_phase_step_deg: float = 90.0,
    ) -> FrequencyResponse:
        """Interpolate onto another grid, linear in log-frequency.

        Log-magnitude and unwrapped phase are interpolated separately (SPEC §2),
        coherence linearly. The variance is propagated to first order assuming
        independent neighbours: with weights ``1 - t`` and ``t`` the relative
        variance is ``(1 - t)^2 v_k + t^2 v_{k+1}``. Target points
        equal to source points (rtol 1e-9) are copied. Points outside the
        source range, or inside an interval that :meth:`bridgeable` rejects,
        raise :class:`GridError` naming the first such frequency; use
        :meth:`interpolation_mask` to find them beforehand.
        """
        f_new = np.atleast_1d(np.asarray(f_hz, dtype=float))  # one frequency as a grid of one
        if f_new.ndim != 1:
            raise InputError(f"interpolate needs a 1-D grid of frequencies, got shape {f_new.shape}")
        ok = self.interpolation_mask(
            f_new, max_gap_factor=max_gap_factor, max_phase_step_deg=max_phase_step_deg
        )
        if not ok.all():
            k = int(np.argmax(~ok))
            raise GridError(
                f"cannot interpolate {self.name or 'response'} "
                f"({self.f_hz[0]:g}-{self.f_hz[-1]:g} Hz, {len(self)} points) to {f_new[k]:g} Hz: "
                "outside its range or across a gap too wide or a phase step too large"
            )
        x, xn = np.log(self.f_hz), np.log(f_new)
        logmag = np.interp(xn, x, np.log(np.abs(self.h)))
        ph = np.interp(xn, x, rad_from_deg(self.phase_deg_unwrapped))
        h_new = np.exp(logmag + 1j * ph)
        var = None
        if self.variance is not None:
            # Independent neighbours weighted (1 - t) and t: relative variance
            # (1 - t)^2 rel_k + t^2 rel_k+1 (first order, in log-magnitude/phase).
            rel = self.variance / np.abs(self.h) ** 2
            k = np.clip(np.searchsorted(x, xn, side="right") - 1, 0, len(self) - 2)
            t = np.clip((xn - x[k]) / (x[k + 1] - x[k]), 0.0, 1.0)
            var = ((1 - t) ** 2 * rel[k] + t**2 * rel[k + 1]) * np.abs(h_new) ** 2
        coh = None if self.coherence is None else np.interp(xn, x, self.coherence)
        # Copy exact values where the grids coincide (no rounding through log/exp).
        idx = np.searchsorted(self.f_hz, f_new)
        for side in (idx, idx - 1):
            s = np.clip(side, 0, len(self) - 1)
            hit = np.isclose(self.f_hz[s], f_new, rtol=GRID_RTOL, atol=0.0)
            h_new[hit] = self.h[s[hit]]
            if var is not None:
                var[hit] = self.variance[s[hit]]
            if coh is not None:
                coh[hit] = self.coherence[s[hit]]
        return FrequencyResponse(f_new, h_new, var, coh, self.name, self.meta)

    def interpolation_mask(
        self,
        f_hz: ArrayLike,
        *,
        max_gap_factor: float = 4.0,
        max_phase_step_deg: float = 90.0,
    ) -> NDArray[np.bool_]:
        """Boolean mask of the target frequencies :meth:`interpolate` can reach."""
        f_new = np.asarray(f_hz, dtype=float)
        lo, hi = self.f_hz[0] * (1 - GRID_RTOL), self.f_hz[-1] * (1 + GRID_RTOL)
        inside = (f_new >= lo) & (f_new <= hi)
        if len(self) == 1:
            return inside & np.isclose(f_new, self.f_hz[0], rtol=GRID_RTOL, atol=0.0)
        br = self.bridgeable(max_gap_factor=max_gap_factor, max_phase_step_deg=max_phase_step_deg)
        idx = np.clip(np.searchsorted(self.f_hz, f_new, side="left"), 1, len(self) - 1)
        on_point = np.isclose(self.f_hz[idx], f_new, rtol=GRID_RTOL, atol=0.0) | np.isclose(
            self.f_hz[idx - 1], f_new, rtol=GRID_RTOL, atol=0.0
        )
        return inside & (on_point | br[idx - 1])

    # --------------------------------------------------------------- arithmetic
    def _operand(self, other: Any) -> tuple[NDArray[np.complex128], NDArray[np.float64], str]:
        """Values and variance of the other operand (scalars/arrays are exact)."""
        if isinstance(other, FrequencyResponse):
            if not self.same_grid(other):
                raise GridError(
                    f"grids of {self.name or 'left operand'} and {other.name or 'right operand'} "
                    "differ; interpolate one onto the other first"
                )
            var = np.zeros(len(other)) if other.variance is None else other.variance
            return other.h, var, other.name
        try:
            if other is None or isinstance(other, (str, bytes)):  # None became NaN: "response not finite"
                raise TypeError
            arr = np.broadcast_to(np.asarray(other, dtype=complex), self.h.shape)
        except (TypeError, ValueError):
            raise InputError(
                f"cannot combine {self.name or 'a response'} ({len(self)} points) with {type(other).__name__} "
                f"of shape {np.shape(other)}", expected="a number, an array of one value per point, or a response "
                "on the same grid") from None
        return arr, np.zeros(self.h.shape), ""

    def _combine(self, h: NDArray[np.complex128], var: NDArray[np.float64] | None, name: str):
        return FrequencyResponse(self.f_hz, h, var, None, name, self.meta)

    def _var_self(self) -> NDArray[np.float64]:
        return np.zeros(len(self)) if self.variance is None else self.variance

    def _has_var(self, other: Any) -> bool:
        return self.variance is not None or (
            isinstance(other, FrequencyResponse) and other.variance is not None
        )

    def __add__(self, other: Any) -> FrequencyResponse:
        b, vb, nb = self._operand(other)
        var = self._var_self() + vb if self._has_var(other) else None
        return self._combine(self.h + b, var, f"({self.name}+{nb})" if nb else self.name)

    __radd__ = __add__

    def __sub__(self, other: Any) -> FrequencyResponse:
        b, vb, nb = self._operand(other)
        var = self._var_self() + vb if self._has_var(other) else None
        return self._combine(self.h - b, var, f"({self.name}-{nb})" if nb else self.name)

    def __rsub__(self, other: Any) -> FrequencyResponse:
        return (-self) + other

    def __neg__(self) -> FrequencyResponse:
        return replace(self, h=-self.h, coherence=None)

    def __mul__(self, other: Any) -> FrequencyResponse:
        b, vb, nb = self._operand(other)
        var = None
        if self._has_var(other):
            var = np.abs(b) ** 2 * self._var_self() + np.abs(self.h) ** 2 * vb
        return self._combine(self.h * b, var, f"{self.name}*{nb}" if nb else self.name)

    __rmul__ = __mul__

    def __truediv__(self, other: Any) -> FrequencyResponse:
        b, vb, nb = self._operand(other)
        bad = ~np.isfinite(b) | (b == 0)
        if bad.any():
            k = int(np.argmax(bad))
            raise DivisionError(
                f"cannot divide {self.name or 'response'} by {nb or 'divisor'}: "
                f"divisor is {b[k]} at {self.f_hz[k]:g} Hz"
            )
        q = self.h / b
        var = None
        if self._has_var(other):
            var = self._var_self() / np.abs(b) ** 2 + np.abs(q) ** 2 * vb / np.abs(b) ** 2
        return self._combine(q, var, f"{self.name}/{nb}" if nb else self.name)

    def __rtruediv__(self, other: Any) -> FrequencyResponse:
        num = FrequencyResponse(self.f_hz, np.broadcast_to(np.asarray(other, complex), self.h.shape))
        return num / self

    # ------------------------------------------------------------- conversions
    def to_control(self) -> control.FrequencyResponseData:
        """A SISO ``control.FrequencyResponseData`` on ``omega`` (rad/s)."""
        import control

        return control.FrequencyResponseData(self.h.copy(), self.omega.copy(), name=self.name or None)

    @classmethod
    def from_control(
        cls, sys: control.FrequencyResponseData, *, name: str | None = None
    ) -> FrequencyResponse:
        """From a SISO ``control.FrequencyResponseData`` (omega in rad/s); a
        transfer function or state space has no frequencies of its own:
        evaluate it first (``control.frd(sys, omega)``)."""
        if not (hasattr(sys, "omega") and (hasattr(sys, "frdata") or hasattr(sys, "fresp"))):
            raise InputError(f"from_control needs a control.FrequencyResponseData, got {type(sys).__name__}",
                             expected="control.frd(sys, omega_rad_s) for a transfer function or state space")
        fresp = np.asarray(sys.frdata if hasattr(sys, "frdata") else sys.fresp)
        if fresp.ndim == 3:
            if fresp.shape[:2] != (1, 1):
                raise InputError(f"only SISO FRD can be converted, got shape {fresp.shape[:2]}")
            fresp = fresp[0, 0]
        omega = np.asarray(sys.omega, dtype=float)
        return cls(rad_s_to_hz(omega), fresp, name=name if name is not None else (sys.name or ""))

    def to_dataframe(self) -> pd.DataFrame:
        """DataFrame with columns f_hz, re, im, mag_db, phase_deg (+ variance, coherence)."""
        import pandas as pd

        cols: dict[str, NDArray[Any]] = {
            "f_hz": self.f_hz,
            "re": self.h.real,
            "im": self.h.imag,
            "mag_db": self.mag_db,
            "phase_deg": self.phase_deg_unwrapped,
        }
        if self.variance is not None:
            cols["variance"] = self.variance
        if self.coherence is not None:
            cols["coherence"] = self.coherence
        return pd.DataFrame(cols)

    @classmethod
    def from_dataframe(cls, df: pd.DataFrame, *, name: str = "") -> FrequencyResponse:
        """Inverse of :meth:`to_dataframe`; needs ``f_hz`` and ``re``/``im`` or
        ``mag_db``/``phase_deg``."""
        cols = set(df.columns)
        if "f_hz" not in cols:
            raise InputError("DataFrame has no 'f_hz' column", expected="columns f_hz and re/im")
        if {"re", "im"} <= cols:
            h = df["re"].to_numpy(float) + 1j * df["im"].to_numpy(float)
        elif {"mag_db", "phase_deg"} <= cols:
            h = complex_from_polar_db(df["mag_db"].to_numpy(float), df["phase_deg"].to_numpy(float))
        else:
            raise InputError(
                "DataFrame needs 're' and 'im' or 'mag_db' and 'phase_deg' columns",
                expected=f"one of these pairs; got {sorted(cols)}",
            )
        return cls(
            df["f_hz"].to_numpy(float),
            h,
            df["variance"].to_numpy(float) if "variance" in cols else None,
            df["coherence"].to_numpy(float) if "coherence" in cols else None,
            name,
        )
