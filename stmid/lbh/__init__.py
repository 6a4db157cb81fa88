"""LBH estimation from a dither (seed chapter 4): filters and estimates.

The names below are imported from their sub-modules on first use (PEP 562,
:mod:`stmid._lazy`): the I(z) spectroscopy path (:mod:`stmid.lbh.iz`,
``stmid lbh --iz``) loads no filter. Of the filters only the lock-in loads
``scipy.signal`` (0.85 CPU-s to import), for its design and its filtering;
the band-pass and the Lyapunov filter need none (:mod:`stmid.lbh.sections`,
:mod:`stmid.lbh.tracker_kernel`).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from .._lazy import lazy_attributes

#: Public name -> the sub-module (relative to this package) that defines it.
_LAZY: dict[str, str] = {
    "A_H_DEFAULT": "..physics",  # defined there: the constants alone load no filter
    "K_TUNNEL": "..physics",
    "AmplitudeTracker": ".estimate",
    "DitherEstimate": ".estimate",
    "ctilde": ".estimate",
    "estimate_dither": ".estimate",
    "g0_magnitude": ".estimate",
    "gap_modulation_lbh": ".estimate",
    "lbh_from_ctilde": ".estimate",
    "BandPass": ".filters",
    "LockIn": ".filters",
    "LyapunovFilter": ".filters",
    "check_dither": ".filters",
}

if TYPE_CHECKING:  # pragma: no cover - for type checkers and IDEs only
    from ..physics import A_H_DEFAULT, K_TUNNEL
    from .estimate import (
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

__getattr__, __dir__ = lazy_attributes(__name__, globals(), _LAZY)
