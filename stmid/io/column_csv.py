"""stmid's column CSV, written: ``#`` comment lines, one header row, one row of
shortest round-trip floats per sample.

One job: the text of named 1-D columns (:func:`format_columns`) and its atomic
write (:func:`write_columns`), shared by the recordings and the outputs built
on them (:mod:`stmid.io.recording`, ``lbh.csv``, ``series.csv``), stmid FRF CSV
(:mod:`stmid.io.frfcsv`) and ``plant_frf.csv`` (:mod:`stmid.io.plantfile`).
"""

from __future__ import annotations

import os
from collections.abc import Mapping

import numpy as np
from numpy.typing import NDArray

from .atomic import atomic_write_text

__all__ = ["format_columns", "write_columns"]


def format_columns(columns: Mapping[str, NDArray[np.float64]], *, comments: tuple[str, ...] = ()) -> str:
    """CSV text with ``#`` comments, one header row and ``repr`` floats
    (shortest round-trip text); the columns must be 1-D and of one length."""
    names = list(columns)
    arrays = [np.asarray(columns[n], float) for n in names]
    if any(a.ndim != 1 for a in arrays):
        raise ValueError(f"columns must be 1-D: shapes {dict(zip(names, (a.shape for a in arrays)))}")
    texts = [list(map(repr, a.tolist())) for a in arrays]
    if len({len(t) for t in texts}) > 1:
        raise ValueError(f"columns of unequal length: {dict(zip(names, map(len, texts)))}")
    out = [f"# {c}" for c in comments]
    out.append(",".join(names))
    out.extend(map(",".join, zip(*texts)))
    return "\n".join(out) + "\n"


def write_columns(
    path: str | os.PathLike[str],
    columns: Mapping[str, NDArray[np.float64]],
    *,
    comments: tuple[str, ...] = (),
) -> None:
    """Write :func:`format_columns` atomically (recordings, lbh.csv, ...)."""
    atomic_write_text(path, format_columns(columns, comments=comments))
