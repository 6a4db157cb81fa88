"""Tunneling junction, pre-amplifier and A/D converter of the STM Z loop.

* Junction, eq. (3.1): ``i = sigma V_b exp(-1.025 sqrt(phi) delta)`` with
  ``phi`` in eV and the gap ``delta`` in Å; ``delta = delta_home - d0 - h - d_tp``
  (eq. 3.4). ``sigma`` is fixed by the operating point: the set-point current
  flows at the set-point gap.
* Pre-amplifier: transimpedance ``R`` (V/A) with a first-order bandwidth,
  output saturation (the filter state is clipped, as an op-amp's output and
  feedback capacitor are) and white input current noise.
* A/D: ``bits`` over ``+-full_scale_v``; codes below one LSB read as one LSB
  (the logarithm of the current needs a positive value).

Defaults follow Table 4.1 of the seed where it gives them (0.2 nA set-point,
2.5 V bias); the rest are typical STM values stated here: 1 V/nA gain, 10 V
saturation, 7 Å set-point gap, 2 Å crash floor, 5 fA/sqrt(Hz) input noise (a
commercial 1 V/nA current amplifier has 4.3 fA/sqrt(Hz) and 1.1 kHz bandwidth).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from ..errors import InputError
from ..physics import K_TUNNEL
from ..validate import positive as _positive

__all__ = ["K_TUNNEL", "Junction", "PreAmp", "Adc"]





@dataclass(frozen=True)
class Junction:
    """Tunneling junction (eq. 3.1) at an operating point.

    Parameters
    ----------
    phi_ev
        Local barrier height ``phi`` (eV).
    bias_v
        Bias voltage ``V_b`` (V).
    current_setpoint_a
        Set-point current ``i_d`` (A).
    gap_setpoint_a
        Gap ``delta`` (Å) at which the set-point current flows; it is also the
        gap with the tip at home and no disturbance.
    crash_gap_a
        Floor (Å): a gap below it is a tip crash.
    """

    phi_ev: float = 4.0
    bias_v: float = 2.5
    current_setpoint_a: float = 0.2e-9
    gap_setpoint_a: float = 7.0
    crash_gap_a: float = 2.0

    def __post_init__(self) -> None:
        for name in ("phi_ev", "bias_v", "current_setpoint_a", "gap_setpoint_a", "crash_gap_a"):
            object.__setattr__(self, name, _positive(name, getattr(self, name)))
        if self.crash_gap_a >= self.gap_setpoint_a:
            raise InputError(
                f"crash gap {self.crash_gap_a:g} Å must be below the set-point gap {self.gap_setpoint_a:g} Å"
            )

    @property
    def k_per_a(self) -> float:
        """``1.025 sqrt(phi)`` (1/Å): small-signal gain of ``ln i`` per Å (eq. 3.2)."""
        return K_TUNNEL * math.sqrt(self.phi_ev)

    @property
    def sigma_s(self) -> float:
        """``sigma`` of eq. (3.1) (A/V) that puts ``i_d`` at the set-point gap."""
        return self.current_setpoint_a / self.bias_v * math.exp(self.k_per_a * self.gap_setpoint_a)

    def current_a(self, gap_a: float) -> float:
        """Tunneling current (A) at gap ``gap_a`` (Å), eq. (3.1)."""
        return self.sigma_s * self.bias_v * math.exp(-self.k_per_a * gap_a)

    @property
    def crash_log_ratio(self) -> float:
        """``ln(i / i_d)`` at the crash floor: ``k (delta_set - delta_floor)``."""
        return self.k_per_a * (self.gap_setpoint_a - self.crash_gap_a)


@dataclass(frozen=True)
class PreAmp:
    """Transimpedance pre-amplifier.

    Parameters
    ----------
    gain_v_per_a
        Transimpedance ``R`` (V/A).
    pole_hz
        First-order bandwidth (Hz); ``None`` for a flat amplifier.
    saturation_v
        Output limit (V), symmetric.
    noise_a_per_rthz
        White input current noise density (A/sqrt(Hz), one-sided); 0 for none.
    """

    gain_v_per_a: float = 1e9
    pole_hz: float | None = None
    saturation_v: float = 10.0
    noise_a_per_rthz: float = 5e-15

    def __post_init__(self) -> None:
        _positive("pre-amplifier gain", self.gain_v_per_a)
        _positive("pre-amplifier saturation", self.saturation_v)
        if self.pole_hz is not None:
            _positive("pre-amplifier pole", self.pole_hz)
        if not (math.isfinite(self.noise_a_per_rthz) and self.noise_a_per_rthz >= 0):
            raise InputError(f"pre-amplifier noise must be >= 0, got {self.noise_a_per_rthz!r}")


@dataclass(frozen=True)
class Adc:
    """A/D converter: ``bits`` over ``+-full_scale_v``; ``bits=None`` is ideal."""

    bits: int | None = 20
    full_scale_v: float = 10.24

    def __post_init__(self) -> None:
        _positive("A/D full scale", self.full_scale_v)
        if self.bits is not None and not (4 <= int(self.bits) <= 32):
            raise InputError(f"A/D bits must be in 4..32, got {self.bits!r}")

    @property
    def lsb_v(self) -> float:
        """Code step (V); for an ideal converter the floor used for ``ln``."""
        bits = 32 if self.bits is None else int(self.bits)
        return 2.0 * self.full_scale_v / 2.0**bits

    @property
    def max_code(self) -> float:
        bits = 32 if self.bits is None else int(self.bits)
        return 2.0 ** (bits - 1) - 1.0
