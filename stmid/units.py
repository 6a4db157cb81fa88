"""Unit conversions: the one place for Hz <-> rad/s, dB and degrees.

All stmid objects store frequency in Hz (``f_hz``); angular frequency is derived.
Magnitudes in dB are amplitude ratios, ``20 log10 |h|``.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = [
    "TWO_PI",
    "DB_PER_NEPER",
    "hz_to_rad_s",
    "rad_s_to_hz",
    "db_from_mag",
    "mag_from_db",
    "deg_from_rad",
    "rad_from_deg",
    "wrap_deg",
    "unwrap_deg",
    "complex_from_polar_db",
]

TWO_PI = 2.0 * np.pi
#: dB per neper of amplitude: ``d(20 log10 |h|) / d(ln |h|)``.
DB_PER_NEPER = 20.0 / np.log(10.0)


def hz_to_rad_s(f_hz: ArrayLike) -> NDArray[np.float64]:
    """Convert Hz to rad/s (``omega = 2 pi f``)."""
    return TWO_PI * np.asarray(f_hz, dtype=float)


def rad_s_to_hz(w_rad_s: ArrayLike) -> NDArray[np.float64]:
    """Convert rad/s to Hz."""
    return np.asarray(w_rad_s, dtype=float) / TWO_PI


def db_from_mag(mag: ArrayLike) -> NDArray[np.float64]:
    """Amplitude ratio to dB, ``20 log10 |mag|``."""
    return 20.0 * np.log10(np.abs(np.asarray(mag)))


def mag_from_db(mag_db: ArrayLike) -> NDArray[np.float64]:
    """dB to amplitude ratio, ``10 ** (mag_db / 20)``."""
    return 10.0 ** (np.asarray(mag_db, dtype=float) / 20.0)


def deg_from_rad(x_rad: ArrayLike) -> NDArray[np.float64]:
    """Radians to degrees."""
    return np.degrees(np.asarray(x_rad, dtype=float))


def rad_from_deg(x_deg: ArrayLike) -> NDArray[np.float64]:
    """Degrees to radians."""
    return np.radians(np.asarray(x_deg, dtype=float))


def wrap_deg(x_deg: ArrayLike) -> NDArray[np.float64]:
    """Wrap angles to the interval (-180, 180] degrees."""
    x = np.asarray(x_deg, dtype=float)
    y = np.mod(x + 180.0, 360.0) - 180.0
    return np.where(y == -180.0, 180.0, y)


def unwrap_deg(x_deg: ArrayLike) -> NDArray[np.float64]:
    """Unwrap a phase sequence in degrees (jumps > 180 deg become continuous)."""
    return np.unwrap(np.asarray(x_deg, dtype=float), period=360.0)


def complex_from_polar_db(mag_db: ArrayLike, phase_deg: ArrayLike) -> NDArray[np.complex128]:
    """Complex response from magnitude in dB and phase in degrees."""
    return mag_from_db(mag_db) * np.exp(1j * rad_from_deg(phase_deg))
