"""Does the data support a fitted pair? (SPEC §4: a model of the data, not of
the gaps between its points.)

A lightly damped pair whose half-power band ``f_n (1 +- zeta)`` falls between
two grid points changes the model only where nothing was measured: an
undamped spike between the points of a converter loop's export created false
0 dB crossings at 25.3 and 25.6 kHz. A pair is *supported* when

* a point lies within its half-power band, or
* the points around it show a phase turn of at least :data:`MIN_PHASE_TURN_DEG`
  (the data themselves change there), or
* it lies above the measured band (it then only shapes the band's top end,
  like delay and gain, and the order test alone judges it).

A pair entirely below the band is never supported: the band sees only its
``f^-2`` asymptote, which integrators or real poles give as well.
"""

from __future__ import annotations

import numpy as np

from ..frd import FrequencyResponse
from ..model import Pair, ResonantModel
from .structured import POLE_DAMPING_BOUNDS

__all__ = ["pair_is_supported", "unsupported_pairs", "inadmissible", "MIN_PHASE_TURN_DEG"]

#: Phase change between the two points around a pair that counts as support.
MIN_PHASE_TURN_DEG = 60.0
#: A pole damping within this factor of its lower bound is an undamped spike.
SPIKE_FACTOR = 10.0
#: A pole pair damped more than this is two real poles, not a mode.
OVERDAMPED = 0.98


def pair_is_supported(pair: Pair, g: FrequencyResponse) -> bool:
    """True when ``pair`` has support in ``g`` (see module docstring)."""
    f = g.f_hz
    zeta = min(abs(pair.damping), 1.0)
    lo, hi = pair.hz * (1.0 - zeta), pair.hz * (1.0 + zeta)
    if hi < f[0]:
        # entirely below the band: the points see only its asymptote, which
        # two integrators or real poles give as well
        return False
    if lo > f[-1]:
        return True
    if np.any((f >= lo) & (f <= hi)):
        return True
    i = int(np.searchsorted(f, lo)) - 1
    if i < 0 or i + 1 >= f.size:
        return True
    turn = np.degrees(abs(np.angle(g.h[i + 1] / g.h[i])))
    return bool(turn >= MIN_PHASE_TURN_DEG)


def unsupported_pairs(model: ResonantModel, g: FrequencyResponse) -> tuple[list[int], list[int]]:
    """Indices of the pole pairs and of the zero pairs of ``model`` without
    support in ``g``."""
    poles = [k for k, p in enumerate(model.pole_pairs) if not pair_is_supported(p, g)]
    zeros = [k for k, p in enumerate(model.zero_pairs) if not pair_is_supported(p, g)]
    return poles, zeros


def inadmissible(model: ResonantModel, g: FrequencyResponse) -> str:
    """Why ``model`` is not a model of the modes ``g`` shows, or "" if it is:
    a pole pair without support, or a pole damping at its bounds (an undamped
    spike, or an overdamped pair, which is two real poles)."""
    poles, _ = unsupported_pairs(model, g)
    if poles:
        return "pole pair(s) at " + ", ".join(f"{model.pole_pairs[k].hz:.4g} Hz" for k in poles) + " without support in the data"
    lo, _ = POLE_DAMPING_BOUNDS
    edge = [p for p in model.pole_pairs if p.damping <= SPIKE_FACTOR * lo or p.damping >= OVERDAMPED]
    if edge:
        return "pole damping at its bounds (an undamped spike or two real poles) at " + ", ".join(f"{p.hz:.4g} Hz" for p in edge)
    return ""
