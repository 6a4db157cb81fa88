"""Physical constants of the STM loop shared by the simulator and the estimators.

* :data:`K_TUNNEL` — eq. (3.1): ``i = sigma V_b exp(-1.025 sqrt(phi) delta)``
  with ``phi`` in eV and ``delta`` in Å, so ``d ln i / d delta =
  -K_TUNNEL sqrt(phi)`` (1/Å per sqrt(eV)); (3.3)'s 0.952 is ``1/1.025^2``.
* :data:`A_H_DEFAULT` — the seed's high-voltage amplifier gain (3.16).
* :data:`DEFAULT_FS_HZ` — the loop's sampling frequency in the seed's set-up
  (50 kHz, SPEC §1), the default wherever a sampled loop is built.
* :data:`LATTICE_NM` — dimer spacing along a row of H:Si(100)-2x1 (seed §5.3),
  the site pitch of lithography.
"""

from __future__ import annotations

__all__ = ["K_TUNNEL", "A_H_DEFAULT", "DEFAULT_FS_HZ", "LATTICE_NM"]

K_TUNNEL = 1.025
A_H_DEFAULT = 13.5
DEFAULT_FS_HZ = 50_000.0
LATTICE_NM = 0.384
