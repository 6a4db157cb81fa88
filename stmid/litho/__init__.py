"""Lithography tools (seed chapter 5): event analysis, setpoint programs, real-time counting."""

from __future__ import annotations

from typing import TYPE_CHECKING

from .._lazy import lazy_attributes

#: Public name -> defining module, imported on first use (PEP 562): the real-time
#: counter (:mod:`.online`, used by the simulator) does not load :mod:`.events`
#: (scipy.signal).
_LAZY: dict[str, str] = {
    "LATTICE_NM": "..physics",  # defined there: the constant alone loads no scipy
    "EventAnalysis": ".events",
    "Saturation": ".events",
    "Spike": ".events",
    "analyze_events": ".events",
    "baseline": ".events",
    "ExactCount": ".online",
    "SpikeCounter": ".online",
    "SetpointProgram": ".program",
    "check_program": ".program",
    "pause_program": ".program",
    "write_program": ".program",
}

if TYPE_CHECKING:  # pragma: no cover
    from ..physics import LATTICE_NM
    from .events import EventAnalysis, Saturation, Spike, analyze_events, baseline
    from .online import ExactCount, SpikeCounter
    from .program import SetpointProgram, check_program, pause_program, write_program

__getattr__, __dir__ = lazy_attributes(__name__, globals(), _LAZY)

__all__ = [
    "LATTICE_NM",
    "EventAnalysis",
    "Saturation",
    "Spike",
    "analyze_events",
    "baseline",
    "ExactCount",
    "SpikeCounter",
    "SetpointProgram",
    "check_program",
    "pause_program",
    "write_program",
]
