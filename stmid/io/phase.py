"""Phase conventions of exports: a sign and an offset, and a check for a rising resonance.

Instruments differ in the sign of the phase they write (an Asylum AFM tune's
phase rises through the cantilever resonance, reading about +90° at the peak,
where a driven oscillator's phase falls through -90°). Reading with
``phase_sign = -1`` and/or ``phase_offset_deg`` gives

    phase_used = phase_sign * phase_file + phase_offset_deg,

i.e. ``h -> conj(h)`` for the sign and ``h -> h exp(j offset)`` for the offset;
``|h|`` and the complex variance (circular noise) are unchanged.

:func:`check_phase_convention` warns (:class:`PhaseConventionWarning`) when a
lightly damped peak (half-power bandwidth below 20 % of its frequency, at
least 3 points inside it) has a
phase that rises by more than 45° across its half-power band: a pole pair
gives about -90° there, so a rise is a sign convention, not a plant.
"""

from __future__ import annotations

import math
import warnings

import numpy as np

from ..errors import InputError, StmidWarning
from ..frd import FrequencyResponse

__all__ = ["PhaseConventionWarning", "apply_phase_convention", "check_phase_convention", "rising_peak"]

#: A peak counts as lightly damped below this relative half-power bandwidth.
LIGHT_DAMPING_BANDWIDTH = 0.2
#: Phase rise (deg) across the half-power band that triggers the warning.
RISE_DEG = 45.0


class PhaseConventionWarning(StmidWarning):
    """The phase of a read response rises through a lightly damped peak."""


def apply_phase_convention(
    fr: FrequencyResponse, *, phase_sign: int = 1, phase_offset_deg: float = 0.0
) -> FrequencyResponse:
    """``phase -> phase_sign * phase + phase_offset_deg`` (module docstring).

    Raises
    ------
    InputError
        ``phase_sign`` other than +1/-1 or a non-finite offset.
    """
    if isinstance(phase_sign, bool) or phase_sign not in (1, -1):
        raise InputError(f"phase_sign must be 1 or -1, got {phase_sign!r}", path=fr.meta.get("source"))
    if not math.isfinite(phase_offset_deg):
        raise InputError(f"phase_offset_deg must be finite, got {phase_offset_deg!r}")
    if phase_sign == 1 and phase_offset_deg == 0.0:
        return fr
    h = np.conj(fr.h) if phase_sign == -1 else fr.h
    if phase_offset_deg != 0.0:
        h = h * np.exp(1j * math.radians(phase_offset_deg))
    meta = dict(fr.meta)
    meta.update({"phase_sign": phase_sign, "phase_offset_deg": float(phase_offset_deg)})
    return fr.with_(h=h, meta=meta)


def rising_peak(fr: FrequencyResponse) -> tuple[float, float, float] | None:
    """``(f_peak_hz, relative bandwidth, phase rise in deg)`` of a lightly damped
    peak whose phase rises by more than :data:`RISE_DEG`, else None."""
    mag = np.abs(fr.h)
    k = int(np.argmax(mag))
    half = mag[k] / math.sqrt(2.0)
    left = np.flatnonzero(mag[:k] <= half)
    right = np.flatnonzero(mag[k + 1:] <= half)
    if not left.size or not right.size:
        return None  # the peak is not resolved on both sides
    a, b = int(left[-1]), k + 1 + int(right[0])
    if b - a < 4:
        return None  # fewer than 3 points inside the half-power band: not a resolved peak
    with np.errstate(all="ignore"):  # any finite grid, down to subnormal frequencies
        width = float((fr.f_hz[b] - fr.f_hz[a]) / fr.f_hz[k])
    if not width < LIGHT_DAMPING_BANDWIDTH:
        return None
    ph = fr.phase_deg_unwrapped
    rise = float(ph[b] - ph[a])
    return (float(fr.f_hz[k]), float(width), rise) if rise > RISE_DEG else None


def check_phase_convention(fr: FrequencyResponse) -> None:
    """Warn when :func:`rising_peak` finds a rising lightly damped peak."""
    found = rising_peak(fr)
    if found is None:
        return
    f_hz, width, rise = found
    src = fr.meta.get("source", fr.name)
    # the advice is the other sign than the one the response was read with
    if fr.meta.get("phase_sign", 1) == -1:
        advice = "read with phase_sign=+1, the default (CLI: without --phase-sign -1)"
    else:
        advice = "read with phase_sign=-1 (CLI: --phase-sign -1)"
    warnings.warn(
        f"{src}: the phase rises by {rise:.0f} deg through the peak at {f_hz:.6g} Hz "
        f"(half-power bandwidth {100 * width:.2g} % of it); a resonance's phase falls, so this is "
        f"a sign convention, not a plant: {advice}",
        PhaseConventionWarning,
        stacklevel=3,
    )
