"""Scalar argument checks shared by the library (the checks raise InputError;
the predicates say whether a value is of a kind)."""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from .errors import InputError

__all__ = ["positive", "nonnegative", "is_integer", "is_real"]


def is_integer(value: Any) -> bool:
    """An integer, Python's or numpy's, and not a bool (``True`` is an int)."""
    return isinstance(value, (int, np.integer)) and not isinstance(value, bool)


def is_real(value: Any) -> bool:
    """A real number, Python's or numpy's (an integer or a float), not a bool
    or a string (``float("213")`` would take the string)."""
    return isinstance(value, (int, float, np.integer, np.floating)) and not isinstance(value, bool)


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
