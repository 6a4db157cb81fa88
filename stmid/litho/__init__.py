"""Lithography tools (seed chapter 5): event analysis, setpoint programs, real-time counting."""

from .events import LATTICE_NM, EventAnalysis, Saturation, Spike, analyze_events, baseline
from .online import ExactCount, SpikeCounter
from .program import SetpointProgram, check_program, pause_program, write_program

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
