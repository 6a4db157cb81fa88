"""Lithography tools (seed chapter 5): event analysis and setpoint programs."""

from .events import LATTICE_NM, EventAnalysis, Saturation, Spike, analyze_events, baseline
from .program import SetpointProgram, check_program, pause_program, write_program

__all__ = [
    "LATTICE_NM",
    "EventAnalysis",
    "Saturation",
    "Spike",
    "analyze_events",
    "baseline",
    "SetpointProgram",
    "check_program",
    "pause_program",
    "write_program",
]
