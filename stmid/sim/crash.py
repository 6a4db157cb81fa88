"""Tip crash: the simulated gap fell below its floor (SPEC §6, §7 exit code 3)."""

from __future__ import annotations

from ..errors import TipCrash

__all__ = ["TipCrash"]
