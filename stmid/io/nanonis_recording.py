"""A recording (``t_s``, ``y`` = ln|current|, ``w`` = Z command in V) from a Nanonis time series.

Column mapping (stated in the result's ``mapping`` and printed by the CLI):

* time: the ``Time`` column in s, else ``Timestamp`` in s or ms;
* ``y = ln|I|`` from the current column (default quantity ``Current``, in A);
* ``w = Z / z_m_per_v`` from the height column (default quantity ``Z``, in m),
  with ``z_m_per_v`` = ``Piezo Calibration>Calib. Z (m/V)`` x
  ``Piezo Calibration>HV Gain Z`` from the header (Nanonis's piezo
  calibration: Z = output voltage x HV gain x calibration), unless given.

Forward columns without sweep tags are used; ``[bwd]``/``[filt]`` copies are not.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ..errors import FormatError, InputError
from .nanonis import NanonisChannel, NanonisData

__all__ = ["NanonisSeries", "nanonis_series"]

_TIME_SCALE = {"s": 1.0, "ms": 1e-3, "us": 1e-6, "µs": 1e-6}


@dataclass(frozen=True)
class NanonisSeries:
    """``t_s``, ``y``, ``w`` and the file lines of the rows; ``mapping`` says which column gave what."""

    t_s: NDArray[np.float64]
    y: NDArray[np.float64]
    w: NDArray[np.float64]
    lines: NDArray[np.int_]
    mapping: str


def _pick(data: NanonisData, quantity: str, units: tuple[str, ...], role: str, option: str) -> NanonisChannel:
    c = data.find(quantity)
    if c is None:
        names = ", ".join(repr(x.name) for x in data.channels)
        raise FormatError(f"no {quantity!r} column for {role}", path=data.path, line=data.columns_line,
                          expected=f"{option} naming one of {names}")
    if c.unit not in units:
        raise FormatError(f"{role} column {c.name!r} is in {c.unit or 'no unit'!s}", path=data.path,
                          line=data.columns_line, expected=f"a unit among {', '.join(units)}")
    return c


def _finite(data: NanonisData, c: NanonisChannel, x: NDArray[np.float64]) -> None:
    bad = np.flatnonzero(~np.isfinite(x))
    if bad.size:
        raise FormatError(f"{c.name!r} is {x[bad[0]]!r}", path=data.path, line=int(data.lines[bad[0]]),
                          expected="a finite number")


def nanonis_series(
    data: NanonisData,
    *,
    current_column: str = "Current",
    z_column: str = "Z",
    z_m_per_v: float | None = None,
) -> NanonisSeries:
    """Map a Nanonis time series onto stmid's recording columns (module docstring).

    Raises
    ------
    FormatError
        No time column, missing/unit-less current or Z column, a zero or
        non-finite current, no piezo calibration in the header and no
        ``z_m_per_v``.
    """
    tc = data.find("Time") or data.find("Timestamp")
    if tc is None or tc.unit not in _TIME_SCALE:
        raise FormatError("no time column ('Time (s)' or 'Timestamp (ms)')", path=data.path,
                          line=data.columns_line, expected="a Nanonis time series with a time column")
    ic = _pick(data, current_column, ("A",), "the current", "--current-column")
    zc = _pick(data, z_column, ("m",), "the Z command", "--z-column")
    if z_m_per_v is None:
        calib = data.number("Piezo Calibration>Calib. Z (m/V)")
        gain = data.number("Piezo Calibration>HV Gain Z")
        if calib is None or gain is None or not calib * gain > 0:
            raise FormatError(
                "the header has no Z piezo calibration (Piezo Calibration>Calib. Z (m/V), HV Gain Z)",
                path=data.path, line=1, expected="--z-m-per-v: metres of Z per volt of command",
            )
        z_m_per_v = calib * gain
        how = f"w = Z / ({calib:g} m/V x HV gain {gain:g})"
    else:
        if not (math.isfinite(z_m_per_v) and z_m_per_v > 0):  # as the header's calibration must be
            raise InputError(f"z_m_per_v = {z_m_per_v!r} m/V", path=data.path,
                             expected="--z-m-per-v > 0: metres of Z per volt of command")
        how = f"w = Z / {z_m_per_v:g} m/V (given)"
    t = data.column(tc) * _TIME_SCALE[tc.unit]
    i = data.column(ic)
    z = data.column(zc)
    for c, x in ((tc, t), (ic, i), (zc, z)):
        _finite(data, c, x)
    zero = np.flatnonzero(i == 0)
    if zero.size:
        raise FormatError(f"{ic.name!r} is 0, so ln|I| is undefined", path=data.path,
                          line=int(data.lines[zero[0]]), expected="a nonzero current")
    mapping = f"t_s from {tc.name!r}; y = ln|{ic.name}|; {how} from {zc.name!r}"
    return NanonisSeries(t_s=t, y=np.log(np.abs(i)), w=z / z_m_per_v, lines=data.lines, mapping=mapping)
