"""I(z) curves from a Nanonis Z spectroscopy ``.dat`` (for :mod:`stmid.lbh.iz`).

The z axis is the first column (``Z rel (m)``: the sweep signal); the currents
are the ``Current`` columns in A: ``[AVG]`` and per-sweep ``[00001]`` ...,
forward and ``[bwd]``, or a single ``Current (A)``. ``[filt]`` copies are skipped.
"""

from __future__ import annotations

import numpy as np

from ..errors import FormatError
from ..lbh.iz import IzCurve
from .nanonis import NanonisData

__all__ = ["iz_curves"]


def iz_curves(data: NanonisData, *, current: str = "Current") -> list[IzCurve]:
    """The I(z) curves of ``data``.

    Parameters
    ----------
    data
        A parsed Nanonis file whose first column is a height in m.
    current
        Quantity name of the current columns (default ``Current``).

    Raises
    ------
    FormatError
        The first column is not in metres, no current column in A, or a
        non-finite z (naming the file line).
    """
    where = {"path": data.path, "line": data.columns_line}
    zc = data.channels[0]
    if zc.unit != "m":
        raise FormatError(
            f"first column {zc.name!r} is not a height in m (experiment {data.experiment!r})",
            expected="a Z spectroscopy file whose first column is 'Z rel (m)'", **where,
        )
    z = data.column(zc)
    bad = np.flatnonzero(~np.isfinite(z))
    if bad.size:
        raise FormatError(f"{zc.name!r} is not finite", path=data.path, line=int(data.lines[bad[0]]),
                          expected="a finite height")
    key = current.strip().lower()
    chans = [c for c in data.channels[1:] if c.quantity.lower() == key and not c.filtered]
    if not chans:
        names = ", ".join(repr(c.name) for c in data.channels)
        raise FormatError(f"no {current!r} column", expected=f"a current column in A among {names}", **where)
    out = []
    for c in chans:
        if c.unit != "A":
            raise FormatError(f"current column {c.name!r} is not in A", expected="a current in A", **where)
        out.append(IzCurve(
            label=c.name, z_m=z, current_a=data.column(c),
            sweep=c.sweep if isinstance(c.sweep, int) else None,
            backward=c.backward, averaged=c.sweep == "avg",
        ))
    return out
