"""Scalar argument checks shared by the library (each raises InputError)."""

from __future__ import annotations

import math

from .errors import InputError

__all__ = ["positive", "nonnegative"]


def positive(name: str, value: float) -> float:
    """``value`` as a float, which must be finite and > 0."""
    v = float(value)
    if not (math.isfinite(v) and v > 0):
        raise InputError(f"{name} must be finite and > 0, got {value!r}")
    return v


def nonnegative(name: str, value: float) -> float:
    """``value`` as a float, which must be finite and >= 0."""
    v = float(value)
    if not (math.isfinite(v) and v >= 0):
        raise InputError(f"{name} must be finite and >= 0, got {value!r}")
    return v
