"""Poles at the origin: detect them from the low-frequency end of a response,
and take them out of the data before the structured fit (SPEC §3 extended:
``G(s) = C s^-k ...``, model JSON ``integrators``).

A loop with ``k`` integrators has, below its lowest corner, magnitude slope
``-20 k`` dB/decade and phase ``-90 k`` degrees (plus 180 for a negative
``C``). The resonant form without them has to imitate ``1/s`` with a real pole
far below the band, whose frequency and the DC gain are then undetermined
(a pole at 0 +- 650 Hz, C = 113 +- 1.9e4 dB on a servo measured from 30 Hz).
Multiplying the data by ``s^k`` leaves a response with a finite low-frequency
gain, which the usual model fits; the integrators go back into the model.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..frd import FrequencyResponse
from ..model import MAX_INTEGRATORS
from ..units import TWO_PI

__all__ = ["IntegratorEvidence", "detect_integrators", "remove_integrators"]

#: The low-frequency end examined: the points in the lowest this many decades.
LOW_END_DECADES = 0.3
#: Fewest points the low end must hold for a verdict.
LOW_END_MIN_POINTS = 5
#: Slope and phase tolerances of the verdict (dB/decade, degrees).
SLOPE_TOL_DB_DEC = 5.0
PHASE_TOL_DEG = 25.0


@dataclass(frozen=True)
class IntegratorEvidence:
    """What the low-frequency end of a response says about poles at the origin.

    Attributes
    ----------
    count
        Integrators detected (0 when the evidence is not conclusive).
    slope_db_per_decade
        Least-squares slope of ``20 log10|h|`` against ``log10 f`` over the low end.
    phase_deg
        Median phase over the low end, wrapped to (-180, 180].
    n_points
        Points of the low end.
    """

    count: int
    slope_db_per_decade: float
    phase_deg: float
    n_points: int

    def describe(self) -> str:
        """One line for the report."""
        return (
            f"low-frequency end ({self.n_points} points): slope {self.slope_db_per_decade:.1f} dB/decade, "
            f"phase {self.phase_deg:.0f} deg -> {self.count} integrator(s)"
        )


def detect_integrators(g: FrequencyResponse) -> IntegratorEvidence:
    """Integrators the low-frequency end of ``g`` shows (see module docstring).

    The count is ``k = round(-slope / 20)`` when the slope is within
    :data:`SLOPE_TOL_DB_DEC` of ``-20 k`` *and* the phase within
    :data:`PHASE_TOL_DEG` of ``-90 k`` or ``-90 k + 180``; otherwise 0.
    """
    f = g.f_hz
    low = f <= f[0] * 10.0**LOW_END_DECADES
    if np.count_nonzero(low) < LOW_END_MIN_POINTS:
        low = np.arange(f.size) < min(LOW_END_MIN_POINTS, f.size)
    x = np.log10(f[low])
    y = 20.0 * np.log10(np.abs(g.h[low]))
    slope = float(np.polyfit(x, y, 1)[0]) if x.size >= 2 and np.ptp(x) > 0 else 0.0
    phase = np.unwrap(np.angle(g.h))[low]
    phase_deg = float(np.degrees(np.median(phase)))
    k = int(round(-slope / 20.0))
    count = 0
    if 1 <= k <= MAX_INTEGRATORS and abs(slope + 20.0 * k) <= SLOPE_TOL_DB_DEC:
        # distance of phase + 90 k to the nearest multiple of 180 (the sign of C)
        off = (phase_deg + 90.0 * k) % 180.0
        if min(off, 180.0 - off) <= PHASE_TOL_DEG:
            count = k
    wrapped = float(np.degrees(np.angle(np.exp(1j * np.radians(phase_deg)))))
    return IntegratorEvidence(count, slope, wrapped, int(np.count_nonzero(low)))


def remove_integrators(g: FrequencyResponse, count: int) -> FrequencyResponse:
    """``g`` times ``s^count`` (variance times ``|s|^(2 count)``): the response
    the model without its integrators must fit."""
    if count == 0:
        return g
    s = 1j * TWO_PI * g.f_hz
    factor = s**count
    var = None if g.variance is None else g.variance * np.abs(factor) ** 2
    return g.with_(h=g.h * factor, variance=var)
