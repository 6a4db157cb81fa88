"""Lane-vectorised amplitude tracker: band-pass + Lyapunov filter on ``L`` signals at once.

The simulator steps many independent runs (*lanes*) together, one sample at a
time (:mod:`stmid.sim.loop`). :class:`LaneTracker` is the Fig. 4.3 chain of
:class:`~stmid.lbh.estimate.AmplitudeTracker` (``method="lyapunov"``) for an
array of lanes: the same 2nd-order Butterworth band-pass
(:class:`~stmid.lbh.filters.BandPass`, primed with the first sample) and the
same forward-Euler Lyapunov update (:class:`~stmid.lbh.filters.LyapunovFilter`,
eqs. 4.6-4.9), with one shared time index. Lane ``j`` of :meth:`LaneTracker.step`
equals a scalar tracker fed lane ``j`` alone (tested to rounding).
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .filters import BandPass, LyapunovFilter
from .sections import steady_state

__all__ = ["LaneTracker"]


class LaneTracker:
    """Band-pass + Lyapunov amplitude tracker over ``n_lanes`` signals.

    Parameters
    ----------
    n_lanes
        Number of independent signals (lanes).
    fs_hz, dither_hz
        Sampling and dither frequencies (Hz).
    gamma
        Lyapunov adaptive gain (1/s).
    bandpass_width_hz
        -3 dB width of the band-pass (Hz).
    """

    def __init__(
        self,
        *,
        n_lanes: int,
        fs_hz: float,
        dither_hz: float,
        gamma: float = 100.0,
        bandpass_width_hz: float = 300.0,
    ) -> None:
        bpf = BandPass(fs_hz, dither_hz, bandpass_width_hz)  # validates the band
        lyap = LyapunovFilter(fs_hz, dither_hz, gamma)  # validates gamma
        self.b, self.a = bpf.ba
        self._zi = steady_state(self.b, self.a)
        self._scale = 1.0 / bpf.gain_at_center
        self.mu, self.dphi = lyap.mu, lyap.dphi
        self.n_lanes = int(n_lanes)
        self.z = np.zeros((2, self.n_lanes))
        self.theta = np.zeros((2, self.n_lanes))
        self.n = 0
        self._fresh = True

    def step(self, x: ArrayLike, hold: NDArray[np.bool_] | None = None) -> NDArray[np.float64]:
        """One sample of every lane (shape (L,)); returns the amplitude estimates (L,).

        ``hold`` (L,) marks lanes whose sample is not a valid measurement (e.g.
        the pre-amplifier at its rail): their band-pass still filters ``x``
        (its state stays continuous) but the Lyapunov update is skipped, so
        their estimate keeps its last value.
        """
        x = np.asarray(x, dtype=float)
        b, a, z = self.b, self.a, self.z
        if self._fresh:
            z[0] = self._zi[0] * x
            z[1] = self._zi[1] * x
            self._fresh = False
        v = b[0] * x + z[0]
        z[0] = b[1] * x + z[1] - a[1] * v
        z[1] = b[2] * x - a[2] * v
        ph = self.dphi * self.n
        s, c = math.sin(ph), math.cos(ph)
        th = self.theta
        e = v - (th[0] * s + th[1] * c)
        e *= self.mu
        if hold is not None:
            e[np.asarray(hold, dtype=bool)] = 0.0
        th[0] += e * s
        th[1] += e * c
        self.n += 1
        return self._scale * np.hypot(th[0], th[1])

    def process(self, x: ArrayLike) -> NDArray[np.float64]:
        """Samples (N, L) in, estimates (N, L) out, continuing the state."""
        x = np.asarray(x, dtype=float)
        return np.stack([self.step(row) for row in x]) if len(x) else np.zeros((0, self.n_lanes))
