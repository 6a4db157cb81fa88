"""Setpoint-modulation programs for lithography (seed §5.4, Figs. 5.7 and 5.14).

A program is the factor that multiplies the current setpoint, sampled at fs.
The seed's rule: the factor may step *down* (stopping depassivation at once)
but only ramps *up*, with a user slope, so the tip never lunges at the surface.

* :func:`pause_program` (Fig. 5.7): 1 -> step down to ``low`` -> hold -> ramp
  back to 1.
* :func:`write_program` (Fig. 5.14): the inverse, writing for a chosen time or
  a chosen number of dimers: low -> ramp up to 1 -> hold while writing ->
  step down to ``low``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..errors import InputError
from ..physics import LATTICE_NM
from ..validate import nonnegative as _nonneg
from ..validate import positive as _positive

__all__ = ["SetpointProgram", "pause_program", "write_program", "check_program", "check_ramp", "MAX_STEP_UP"]

#: Largest increase of the factor allowed between two samples of a program
#: not made here (anything larger is a step up).
MAX_STEP_UP = 0.01
#: Relative slack of the step-up test: a ramp of exactly MAX_STEP_UP per sample
#: (500/s at 50 kHz) differs from it by rounding between samples (0.01000000000000001).
_STEP_UP_SLACK = 1e-9
#: Largest relative deviation of a program's time step from its first (uniform sampling).
UNIFORM_RTOL = 1e-6
#: Slack (in samples) when counting the samples of a duration: ``total_s * fs_hz`` a hair
#: below an integer is that integer.
_SAMPLE_COUNT_SLACK = 1e-9


@dataclass(frozen=True, eq=False)
class SetpointProgram:
    """A setpoint factor ``factor`` (dimensionless, > 0) at times ``t_s``."""

    t_s: NDArray[np.float64]
    factor: NDArray[np.float64]
    description: str = ""

    @property
    def fs_hz(self) -> float:
        """Sampling frequency of the program."""
        return 1.0 / float(self.t_s[1] - self.t_s[0])


def check_ramp(slope_per_s: float, fs_hz: float) -> None:
    """Refuse a ramp-up slope (factor per second) that rises more than
    :data:`MAX_STEP_UP` per sample at ``fs_hz``: a step up, which the
    programs' check (:func:`check_program`) and the seed's procedure forbid."""
    _positive("ramp slope", slope_per_s)
    _positive("fs_hz", fs_hz)
    if slope_per_s / fs_hz > MAX_STEP_UP * (1.0 + _STEP_UP_SLACK):
        raise InputError(
            f"ramp slope {slope_per_s:g}/s rises {slope_per_s / fs_hz:.4g} per sample at fs = {fs_hz:g} Hz: a step up",
            expected=f"at most {MAX_STEP_UP:g} per sample, a slope of at most {MAX_STEP_UP * fs_hz:g}/s",
        )


def _ramp_s(low: float, slope_per_s: float) -> float:
    return (1.0 - low) / slope_per_s


#: Most samples a setpoint program may have (400 s at 50 kHz; 160 MB per column).
MAX_PROGRAM_SAMPLES = 20_000_000


def _check_low(low: float) -> float:
    if not (math.isfinite(low) and 0 < low < 1):
        raise InputError(f"low level must lie in (0, 1), got {low!r}", expected="e.g. 0.1 (10 %)")
    return float(low)


def _piecewise(fs_hz: float, knots: list[tuple[float, float]], total_s: float) -> tuple[NDArray, NDArray]:
    """Sample a piecewise-linear factor given (time, value) knots; a repeated
    time is a step (to the later value)."""
    n = int(math.floor(total_s * fs_hz + _SAMPLE_COUNT_SLACK)) + 1
    if n > MAX_PROGRAM_SAMPLES:
        raise InputError(
            f"program of {total_s:.6g} s at {fs_hz:g} Hz has {n} samples, more than the {MAX_PROGRAM_SAMPLES} "
            "stmid writes", expected="a shorter program or a lower --fs",
        )
    t = np.arange(n) / fs_hz
    times = np.array([k[0] for k in knots])
    vals = np.array([k[1] for k in knots])
    j = np.clip(np.searchsorted(times, t, side="right") - 1, 0, len(knots) - 2)
    t0, t1 = times[j], times[j + 1]
    span = np.where(t1 > t0, t1 - t0, 1.0)
    frac = np.clip(np.where(t1 > t0, (t - t0) / span, 0.0), 0.0, 1.0)
    f = vals[j] + (vals[j + 1] - vals[j]) * frac
    f[t >= times[-1]] = vals[-1]
    return t, f


def pause_program(
    *,
    fs_hz: float,
    start_s: float,
    hold_s: float,
    slope_per_s: float,
    low: float = 0.1,
    after_s: float = 0.1,
) -> SetpointProgram:
    """Fig. 5.7: 1 until ``start_s``, step to ``low``, hold ``hold_s``, ramp to 1
    at ``slope_per_s`` (factor per second), then 1 for ``after_s``."""
    _positive("fs_hz", fs_hz)
    _nonneg("start_s", start_s)
    _positive("hold_s", hold_s)
    check_ramp(slope_per_s, fs_hz)
    _nonneg("after_s", after_s)
    low = _check_low(low)
    t1 = start_s + hold_s
    t2 = t1 + _ramp_s(low, slope_per_s)
    knots = [(0.0, 1.0), (start_s, 1.0), (start_s, low), (t1, low), (t2, 1.0), (t2 + after_s, 1.0)]
    t, f = _piecewise(fs_hz, knots, t2 + after_s)
    return SetpointProgram(
        t, f, f"pause: step to {low:g} at {start_s:g} s, hold {hold_s:g} s, ramp {slope_per_s:g}/s"
    )


def write_program(
    *,
    fs_hz: float,
    slope_per_s: float,
    write_s: float | None = None,
    n_dimers: int | None = None,
    speed_nm_s: float | None = None,
    lattice_nm: float = LATTICE_NM,
    low: float = 0.1,
    before_s: float = 0.1,
    after_s: float = 0.1,
) -> SetpointProgram:
    """Fig. 5.14: ``low`` for ``before_s``, ramp to 1, hold for the writing
    time, step down to ``low``, hold ``after_s``.

    The writing time is ``write_s`` or ``n_dimers * lattice_nm / speed_nm_s``
    (exactly one of the two).
    """
    check_ramp(slope_per_s, fs_hz)
    _nonneg("before_s", before_s)
    _nonneg("after_s", after_s)
    low = _check_low(low)
    if (write_s is None) == (n_dimers is None):
        raise InputError("give either a writing time or a number of dimers (exactly one)")
    if n_dimers is not None:
        if isinstance(n_dimers, bool) or int(n_dimers) != n_dimers or n_dimers < 1:
            raise InputError(f"number of dimers must be an integer >= 1, got {n_dimers!r}")
        if speed_nm_s is None:
            raise InputError("a number of dimers needs the tip speed (nm/s)")
        _positive("tip speed", speed_nm_s)
        _positive("lattice constant", lattice_nm)
        write_s = n_dimers * lattice_nm / speed_nm_s
    _positive("writing time", write_s)  # type: ignore[arg-type]
    t1 = before_s + _ramp_s(low, slope_per_s)
    t2 = t1 + float(write_s)  # type: ignore[arg-type]
    knots = [(0.0, low), (before_s, low), (t1, 1.0), (t2, 1.0), (t2, low), (t2 + after_s, low)]
    t, f = _piecewise(fs_hz, knots, t2 + after_s)
    what = f"{n_dimers} dimers" if n_dimers is not None else f"{write_s:g} s"
    return SetpointProgram(t, f, f"write {what}: ramp {slope_per_s:g}/s from {low:g}, then step down")


def check_program(t_s: ArrayLike, factor: ArrayLike, *, max_step_up: float = MAX_STEP_UP) -> SetpointProgram:
    """Validate a program made elsewhere: uniform time, factor finite and > 0,
    and no increase larger than ``max_step_up`` between samples (no step up)."""
    t = np.asarray(t_s, float)
    f = np.asarray(factor, float)
    if t.ndim != 1 or t.shape != f.shape or t.size < 2:
        raise InputError("a program needs at least two samples of t_s and factor")
    dt = np.diff(t)
    if np.any(dt <= 0) or np.any(np.abs(dt - dt[0]) > UNIFORM_RTOL * dt[0]):
        raise InputError("program time must be uniformly sampled and increasing")
    if not np.all(np.isfinite(f)) or np.any(f <= 0):
        raise InputError("program factor must be finite and > 0 everywhere")
    up = np.diff(f)
    steps = up > max_step_up * (1.0 + _STEP_UP_SLACK)
    if np.any(steps):
        k = int(np.argmax(steps)) + 1
        raise InputError(
            f"program steps the setpoint up by {up[k - 1]:.3g} at t = {t[k]:.6g} s",
            expected=f"increases of at most {max_step_up:g} per sample (ramp up, never step up)",
        )
    return SetpointProgram(t, f, "user program")
