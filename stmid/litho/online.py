"""Causal (real-time) depassivation-spike counting and the exact-count procedure (seed §5.4).

:func:`stmid.litho.events.analyze_events` looks at a whole recording; an
instrument that must stop writing after ``N`` dimers has to decide sample by
sample. :class:`SpikeCounter` does that on the log-current error
``e[n] = y[n] - ln(R i_d f[n])`` (``f`` the setpoint factor the instrument
itself applies, so the reference is known without a baseline fit): a spike is
counted when ``e`` rises above ``on_nepers`` while the counter is armed; it
re-arms once ``e`` has fallen below ``off_nepers`` and at least
``refractory_samples`` samples have passed since the count (hysteresis and a
dead time, so a saturated flat top, its downward spike and the rebound count
once).

:class:`ExactCount` is the seed's single-dimer proposal (the inverse program of
Fig. 5.14 with the writing time replaced by a count): hold the factor at
``low``, ramp it up at ``slope_per_s`` (never a step up), and step it down to
``low`` at the sample after the ``N``-th spike is counted (or after
``max_write_s`` at the top, whichever comes first).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..errors import InputError
from ..validate import positive as _positive

__all__ = ["SpikeCounter", "ExactCount", "ExactCountState"]




class SpikeCounter:
    """Causal spike counter over ``n_lanes`` independent signals.

    Parameters
    ----------
    n_lanes
        Number of signals counted in parallel.
    on_nepers
        Count when the error rises above this (ln units; 0.5 = +65 % current).
    off_nepers
        Re-arm once the error is back below this (``< on_nepers``).
    refractory_samples
        Samples after a count during which no new count is made.
    """

    def __init__(self, *, n_lanes: int = 1, on_nepers: float = 0.5, off_nepers: float = 0.2,
                 refractory_samples: int = 50) -> None:
        if int(n_lanes) != n_lanes or n_lanes < 1:
            raise InputError(f"n_lanes must be an integer >= 1, got {n_lanes!r}")
        self.on = _positive("spike threshold on_nepers", on_nepers)
        if not (math.isfinite(off_nepers) and off_nepers < self.on):
            raise InputError(f"re-arm level off_nepers {off_nepers!r} must be below on_nepers {self.on:g}")
        self.off = float(off_nepers)
        if int(refractory_samples) != refractory_samples or refractory_samples < 0:
            raise InputError(f"refractory_samples must be an integer >= 0, got {refractory_samples!r}")
        self.refractory = int(refractory_samples)
        self.count = np.zeros(int(n_lanes), dtype=np.intp)
        self._armed = np.ones(int(n_lanes), dtype=bool)
        self._since = np.full(int(n_lanes), self.refractory, dtype=np.intp)

    def update(self, error: ArrayLike) -> NDArray[np.bool_]:
        """Feed one sample of the error (L,) (ln units); returns the lanes that counted a spike now."""
        e = np.asarray(error, dtype=float)
        self._since += 1
        rearm = (~self._armed) & (e < self.off) & (self._since >= self.refractory)
        self._armed |= rearm
        hit = self._armed & (e > self.on)
        self._armed &= ~hit
        self._since[hit] = 0
        self.count += hit
        return hit


@dataclass(frozen=True)
class ExactCount:
    """Exact-count writing procedure: low -> ramp up -> write ``n_dimers`` spikes -> step down.

    Parameters
    ----------
    n_dimers
        Number of depassivation spikes to write (``N >= 1``).
    low
        Factor of the setpoint while not writing (0 < low < 1; seed: 10 %).
    slope_per_s
        Ramp-up slope of the factor (1/s, > 0).
    before_s
        Time at ``low`` before the ramp (s).
    max_write_s
        Safety: step down after this long at the top even if fewer spikes came (s).
    on_nepers, off_nepers, refractory_s
        :class:`SpikeCounter` settings (the dead time in seconds).
    """

    n_dimers: int = 3
    low: float = 0.1
    slope_per_s: float = 100.0
    before_s: float = 0.005
    max_write_s: float = 0.1
    on_nepers: float = 0.5
    off_nepers: float = 0.2
    refractory_s: float = 1e-3

    def __post_init__(self) -> None:
        n = self.n_dimers
        if isinstance(n, bool) or int(n) != n or n < 1:
            raise InputError(f"the number of dimers to write must be an integer >= 1, got {n!r}",
                             expected="the exact count N (CLI: --exact-count N)")
        if not (math.isfinite(self.low) and 0 < self.low < 1):
            raise InputError(f"low level must lie in (0, 1), got {self.low!r}", expected="e.g. 0.1 (10 %)")
        _positive("ramp slope", self.slope_per_s)
        _positive("max_write_s", self.max_write_s)
        if not (math.isfinite(self.before_s) and self.before_s >= 0):
            raise InputError(f"before_s must be finite and >= 0, got {self.before_s!r}")
        if not (math.isfinite(self.refractory_s) and self.refractory_s >= 0):
            raise InputError(f"refractory_s must be finite and >= 0, got {self.refractory_s!r}")

    def start(self, *, n_lanes: int, fs_hz: float) -> ExactCountState:
        """Fresh real-time state for ``n_lanes`` lanes at ``fs_hz``."""
        return ExactCountState(self, n_lanes=n_lanes, fs_hz=fs_hz)


class ExactCountState:
    """Running state of an :class:`ExactCount` procedure (one per run).

    ``factor`` (L,) is the setpoint factor to apply at the current sample; call
    :meth:`update` with that sample's log-current error to get the next one.
    ``stopped_at`` (L,) is the sample index of the step down (-1: not yet).
    """

    def __init__(self, proc: ExactCount, *, n_lanes: int, fs_hz: float) -> None:
        from .program import check_ramp

        check_ramp(proc.slope_per_s, fs_hz)  # faster than MAX_STEP_UP per sample is a step up
        self.proc = proc
        self.ts = 1.0 / float(fs_hz)
        self.counter = SpikeCounter(n_lanes=n_lanes, on_nepers=proc.on_nepers, off_nepers=proc.off_nepers,
                                    refractory_samples=int(round(proc.refractory_s * fs_hz)))
        self.n = 0
        self.factor = np.full(int(n_lanes), proc.low)
        self.stopped_at = np.full(int(n_lanes), -1, dtype=np.intp)
        self._top_since = np.full(int(n_lanes), -1, dtype=np.intp)

    def update(self, error: ArrayLike) -> NDArray[np.float64]:
        """Feed sample ``n``'s error ``y - ln(R i_d factor[n])`` (L,); returns the factor for ``n + 1``."""
        p = self.proc
        self.counter.update(error)
        self.n += 1
        t_next = self.n * self.ts
        running = self.stopped_at < 0
        ramp = np.minimum(1.0, p.low + p.slope_per_s * max(0.0, t_next - p.before_s))
        at_top = running & (ramp >= 1.0)
        self._top_since[at_top & (self._top_since < 0)] = self.n
        timeout = at_top & ((self.n - self._top_since) * self.ts >= p.max_write_s)
        stop = running & ((self.counter.count >= p.n_dimers) | timeout)
        self.stopped_at[stop] = self.n
        self.factor = np.where(self.stopped_at >= 0, p.low, ramp)
        return self.factor
