"""Digital PI controller of the STM Z loop.

Continuous law (eq. 3.17): ``K(s) = ki (1/s + 1/wc)``. The simulator runs it at
``fs`` with the integrator discretised by the trapezoidal (Tustin) rule:

``K_d(z) = ki (Ts/2 (z + 1)/(z - 1) + 1/wc)``

so that ``K_d(exp(j w Ts)) = ki (1/(j w) * (w Ts/2)/tan(w Ts/2) + 1/wc)``: no
phase error and a magnitude error of the integral part below
``(w Ts)^2/12`` (0.13 % at 1 kHz and 50 kHz). State form, with ``e`` the error
(log set-point minus ``y``):

``v[n] = ki (s[n] + (Ts/2 + 1/wc) e[n])``, ``s[n+1] = s[n] + Ts e[n]``.

``ki`` is signed: it carries the sign of the plant's DC gain so that the loop
is negative feedback (SPEC §1).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..errors import InputError
from ..physics import DEFAULT_FS_HZ
from ..units import TWO_PI

__all__ = ["DigitalPI"]


@dataclass(frozen=True)
class DigitalPI:
    """Digital PI ``ki (1/s + 1/wc)`` at ``fs_hz`` (Tustin integrator).

    Parameters
    ----------
    ki
        Integral gain (1/s), signed, non-zero.
    wc_rad_s
        Corner ``wc`` (rad/s) where the proportional part equals the integral one.
    fs_hz
        Sampling frequency (Hz).
    """

    ki: float
    wc_rad_s: float
    fs_hz: float = DEFAULT_FS_HZ

    def __post_init__(self) -> None:
        for name in ("ki", "wc_rad_s", "fs_hz"):
            v = float(getattr(self, name))
            if not math.isfinite(v) or v == 0 or (name != "ki" and v < 0):
                raise InputError(f"PI {name} must be finite and {'non-zero' if name == 'ki' else '> 0'}, got {v!r}")
            object.__setattr__(self, name, v)

    @property
    def ts_s(self) -> float:
        return 1.0 / self.fs_hz

    @property
    def direct_gain(self) -> float:
        """``Ts/2 + 1/wc`` (s): coefficient of ``e[n]`` inside the bracket."""
        return self.ts_s / 2.0 + 1.0 / self.wc_rad_s

    def response(self, f_hz: ArrayLike) -> NDArray[np.complex128]:
        """``K_d(exp(j 2 pi f Ts))`` at ``f_hz`` (Hz)."""
        z = np.exp(1j * TWO_PI * np.asarray(f_hz, dtype=float) * self.ts_s)
        return self.ki * (self.ts_s / 2.0 * (z + 1.0) / (z - 1.0) + 1.0 / self.wc_rad_s)

    def continuous_response(self, f_hz: ArrayLike) -> NDArray[np.complex128]:
        """``K(j 2 pi f)`` of eq. (3.17)."""
        s = 1j * TWO_PI * np.asarray(f_hz, dtype=float)
        return self.ki * (1.0 / s + 1.0 / self.wc_rad_s)
