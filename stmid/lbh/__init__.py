"""LBH estimation from a dither (seed chapter 4): filters and estimates."""

from .estimate import (
    A_H_DEFAULT,
    K_TUNNEL,
    AmplitudeTracker,
    DitherEstimate,
    ctilde,
    estimate_dither,
    g0_magnitude,
    gap_modulation_lbh,
    lbh_from_ctilde,
)
from .filters import BandPass, LockIn, LyapunovFilter, check_dither

__all__ = [
    "A_H_DEFAULT",
    "K_TUNNEL",
    "AmplitudeTracker",
    "DitherEstimate",
    "ctilde",
    "estimate_dither",
    "g0_magnitude",
    "gap_modulation_lbh",
    "lbh_from_ctilde",
    "BandPass",
    "LockIn",
    "LyapunovFilter",
    "check_dither",
]
