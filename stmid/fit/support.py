"""Does the data support a fitted pair? (SPEC §4: a model of the data, not of
the gaps between its points.)

A lightly damped pair whose half-power band ``f_n (1 +- zeta)`` falls between
two grid points changes the model only where nothing was measured: an
undamped spike between the points of a converter loop's export created false
0 dB crossings at 25.3 and 25.6 kHz. A pair is *supported* when

* at least two points lie within its half-power band, or
* the points just outside that band differ by a resonance-sized step, magnitude and
  phase together (``|ln(h_2/h_1)| >=`` :data:`MIN_LOG_STEP`, and well above
  the noise): the data themselves change there, or
* it lies above the measured band (it then only shapes the band's top end,
  like delay and gain, and the order test alone judges it).

A pair entirely below the band is never supported: the band sees only its
``f^-2`` asymptote, which integrators or real poles give as well. A pair
whose half-power band reaches past an edge of the data counts as supported
(refusing it would leave the edge's feature to the other factors), but with
fewer than two points inside it the data hold little of its frequency and
damping: :func:`edge_pairs` names those for a warning (the SR785 servo's
30 Hz pair rests on the file's first point alone).
"""

from __future__ import annotations

import numpy as np

from ..frd import FrequencyResponse
from ..model import Pair, ResonantModel
from ..noise import clip_relative_variance
from .structured import POLE_DAMPING_BOUNDS

__all__ = ["pair_is_supported", "unsupported_pairs", "edge_pairs", "inadmissible", "cancelled_pairs", "doublet_effect",
           "MIN_LOG_STEP"]

#: Points within the half-power band that support a pair by themselves.
MIN_POINTS_IN_BAND = 2
#: Change ``|ln(h_2/h_1)|`` between the two points around a pair that counts
#: as support: 0.7 is a 6 dB step or a 40 degree turn.
MIN_LOG_STEP = 0.7
#: ... and it must exceed the noise of that change this many times.
STEP_NOISE_FACTOR = 4.0
#: The relative noise that test uses is capped at this multiple of the median one.
NOISE_CAP = 3.0
#: A pole/zero pair doublet changing the response by less than this many
#: times the median relative noise (nepers), and at most by
#: DOUBLET_MIN_EFFECT (0.1: 0.9 dB, 5.7 deg), is noise fitted by a doublet.
DOUBLET_NOISE_FACTOR = 20.0
DOUBLET_MIN_EFFECT = 0.1
#: A pole damping within this factor of its lower bound is an undamped spike.
SPIKE_FACTOR = 10.0
#: A pole pair damped more than this is two real poles, not a mode.
OVERDAMPED = 0.98


def half_power_band(pair: Pair) -> tuple[float, float]:
    """``f_n (1 -+ |zeta|)`` in Hz, ``|zeta|`` capped at 1."""
    zeta = min(abs(pair.damping), 1.0)
    return pair.hz * (1.0 - zeta), pair.hz * (1.0 + zeta)


def pair_is_supported(pair: Pair, g: FrequencyResponse) -> bool:
    """True when ``pair`` has support in ``g`` (see module docstring)."""
    f = g.f_hz
    lo, hi = half_power_band(pair)
    if hi < f[0]:
        # entirely below the band: the points see only its asymptote, which
        # two integrators or real poles give as well
        return False
    if lo > f[-1]:
        return True
    inside = np.flatnonzero((f >= lo) & (f <= hi))
    if inside.size >= MIN_POINTS_IN_BAND:
        return True
    i = int(np.searchsorted(f, lo)) - 1
    j = int(np.searchsorted(f, hi, side="right"))
    if i < 0 or j >= f.size:
        return True
    # the change between the points just outside the band: |ln(h_j/h_i)|
    # holds the magnitude step (nepers) and the phase turn (radians); a single
    # point inside the band does not count (an outlier is fitted that way)
    step = abs(np.log(g.h[j] / g.h[i]))
    noise = 0.0
    if g.variance is not None:
        # capped at a few times the typical noise: where resonances crowd a
        # sparse grid, a variance estimated from the data holds the local
        # model's bias and would hide the very steps that show them
        pts = [i, j]
        capped = clip_relative_variance(g.h, g.variance, hi=NOISE_CAP)[pts]
        noise = float(np.sqrt(np.sum(capped / np.abs(g.h[pts]) ** 2)))
    return bool(step >= max(MIN_LOG_STEP, STEP_NOISE_FACTOR * noise))


def _on_edge(pair: Pair, f: np.ndarray) -> bool:
    """Half-power band across the first or last point, fewer than
    :data:`MIN_POINTS_IN_BAND` points inside it."""
    lo, hi = half_power_band(pair)
    across = lo < f[0] <= hi or lo <= f[-1] < hi
    return across and int(np.count_nonzero((f >= lo) & (f <= hi))) < MIN_POINTS_IN_BAND


def edge_pairs(model: ResonantModel, g: FrequencyResponse) -> list[str]:
    """``"pole pair at 30.23 Hz"``... for the pairs whose half-power band crosses
    an edge of ``g`` with fewer than :data:`MIN_POINTS_IN_BAND` points inside
    (see module docstring)."""
    f = g.f_hz
    return [f"{kind} pair at {p.hz:.4g} Hz" for kind, pairs in (("pole", model.pole_pairs), ("zero", model.zero_pairs))
            for p in pairs if _on_edge(p, f)]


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
    weak = cancelled_pairs(model, g)
    if weak:
        return "pole pair(s) at " + ", ".join(f"{model.pole_pairs[k].hz:.4g} Hz" for k in weak) + " cancelled by a zero pair"
    return ""


def doublet_effect(pole: Pair, zero: Pair) -> float:
    """Largest ``|ln(q_zero(s) / q_pole(s))|`` over frequency (nepers and
    radians together): how much a pole pair and a zero pair change the
    response between them, on a fine grid spanning both and ten bandwidths."""
    f_lo = min(pole.hz, zero.hz) * (1.0 - 10.0 * max(pole.damping, abs(zero.damping), 1e-4))
    f_hi = max(pole.hz, zero.hz) * (1.0 + 10.0 * max(pole.damping, abs(zero.damping), 1e-4))
    s = 2j * np.pi * np.linspace(max(f_lo, 0.0), f_hi, 2001)
    return float(np.max(np.abs(np.log(zero.q(s) / pole.q(s)))))


def cancelled_pairs(model: ResonantModel, g: FrequencyResponse) -> list[int]:
    """Pole pairs that, with the nearest zero pair, change the response by
    less than :data:`DOUBLET_NOISE_FACTOR` times the data's median relative
    noise (at most :data:`DOUBLET_MIN_EFFECT`): a doublet fitted to noise, not
    a mode."""
    if not model.zero_pairs:
        return []
    limit = DOUBLET_MIN_EFFECT
    if g.variance is not None:
        rel = float(np.median(np.sqrt(g.variance / 2.0) / np.abs(g.h)))
        limit = min(limit, DOUBLET_NOISE_FACTOR * rel)
    out = []
    for k, p in enumerate(model.pole_pairs):
        z = min(model.zero_pairs, key=lambda q: abs(np.log(q.hz / p.hz)))
        if doublet_effect(p, z) < limit:
            out.append(k)
    return out
