"""Reference scanner models of the seed (SPEC §3, eqs. 3.13-3.15).

These are the published identified models; tests, example data and the
simulator start from them.
"""

from __future__ import annotations

from .errors import InputError
from .model import ResonantModel

__all__ = ["lyding", "pyadkin", "omicron", "scanner", "SCANNERS"]


def lyding() -> ResonantModel:
    """Lyding scanner, eq. (3.13) and Table 3.1 (C = 213, positive as printed)."""
    return ResonantModel(
        dc_gain=213.0,
        delay_s=80e-6,
        real_poles_hz=(1000.0,),
        pole_pairs=((468, 0.004), (1520, 0.011), (1880, 0.001), (2780, 0.002), (4010, 0.002)),
        zero_pairs=((456, 0.003), (1490, 0.010), (1890, 0.002), (3810, 0.001), (4100, 0.001)),
        name="lyding",
    )


def pyadkin() -> ResonantModel:
    """Pyadkin scanner, eq. (3.14) and Table 3.2 (C = 56.9 dB)."""
    return ResonantModel(
        dc_gain=10.0 ** (56.9 / 20.0),
        delay_s=70e-6,
        real_poles_hz=(1100.0,),
        real_zeros_hz=(11000.0,),
        pole_pairs=((8250, 0.0050), (9110, 0.0035), (12200, 0.025)),
        zero_pairs=((8650, 0.0085), (9690, 0.015)),
        name="pyadkin",
    )


def omicron() -> ResonantModel:
    """Omicron scanner, eq. (3.15): negative DC gain, right-half-plane zero pair."""
    return ResonantModel.from_polynomials(
        [-7.57e8, -7.57e8 * -64550.0, -7.57e8 * 1.35e9],
        _poly_mul([1.0, 13270.0], [1.0, 3135.0], [1.0, 2853.0, 2.418e7]),
        name="omicron",
    )


def _poly_mul(*polys: list[float]) -> list[float]:
    import numpy as np

    out = np.array([1.0])
    for p in polys:
        out = np.convolve(out, p)
    return list(out)


SCANNERS = {"lyding": lyding, "pyadkin": pyadkin, "omicron": omicron}


def scanner(name: str) -> ResonantModel:
    """Reference model by name (``lyding``, ``pyadkin``, ``omicron``)."""
    try:
        return SCANNERS[name.lower()]()
    except KeyError:
        raise InputError(f"unknown scanner {name!r}", expected=" | ".join(SCANNERS)) from None
