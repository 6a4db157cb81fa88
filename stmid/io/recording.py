"""Time-series recordings for LBH processing (SPEC §7).

A CSV file with one header row naming the columns ``t_s`` (seconds), ``y``
(natural log of the current) and ``w`` (command, V), optionally ``r`` and ``u``
(the injected signals) and ``setpoint_factor`` (the factor a setpoint program
multiplied the current setpoint by, > 0; ``stmid litho simulate`` writes it);
other columns are ignored. ``#`` lines before the header are comments.
Sampling must be uniform.

A Nanonis ``.dat`` time series is read too (:mod:`stmid.io.nanonis_recording`:
``y = ln|Current|``, ``w`` = Z over the piezo calibration); the column mapping
is kept in :attr:`Recording.mapping`.
"""

from __future__ import annotations

import os
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ..errors import FormatError
from .column_csv import format_columns, write_columns
from .files import as_path, decode_text, read_csv_columns, read_file_bytes
from .limits import check_line_lengths
from .nanonis import is_nanonis, nanonis_first_line, parse_nanonis
from .nanonis_recording import nanonis_series

__all__ = ["Recording", "read_recording", "format_columns", "write_columns", "UNIFORM_RTOL"]

REQUIRED = ("t_s", "y", "w")
OPTIONAL = ("r", "u", "setpoint_factor")
#: Largest relative deviation of a time step from the median step.
UNIFORM_RTOL = 1e-3
#: Largest relative difference between a given ``fs_hz`` and ``1 / median step`` of ``t_s``
#: (the same slack as the steps' own uniformity).
FS_RTOL = UNIFORM_RTOL


@dataclass(frozen=True, eq=False)
class Recording:
    """A uniformly sampled recording: ``t_s``, ``y``, ``w`` (+ ``r``, ``u``)."""

    t_s: NDArray[np.float64]
    y: NDArray[np.float64]
    w: NDArray[np.float64]
    fs_hz: float
    r: NDArray[np.float64] | None = None
    u: NDArray[np.float64] | None = None
    path: str | None = None
    setpoint_factor: NDArray[np.float64] | None = None
    mapping: str = ""

    def __len__(self) -> int:
        return int(self.t_s.size)

    @property
    def duration_s(self) -> float:
        """Time span covered, ``N / fs`` seconds."""
        return len(self) / self.fs_hz


def read_recording(
    path: str | os.PathLike[str],
    *,
    fs_hz: float | None = None,
    current_column: str = "Current",
    z_column: str = "Z",
    z_m_per_v: float | None = None,
) -> Recording:
    """Read and validate a recording.

    Parameters
    ----------
    path
        CSV file (SPEC §7 time-series format).
    fs_hz
        Expected sampling frequency; if given, ``1 / median(diff(t_s))`` must
        agree with it to 0.1 %.
    current_column, z_column, z_m_per_v
        For a Nanonis ``.dat`` only: the quantity names of the current (A) and
        Z (m) columns and the Z calibration (m per volt of command; default
        from the header's piezo calibration).

    Raises
    ------
    FormatError
        Missing file or columns, non-numeric or non-finite cells, fewer than two
        samples, non-increasing or non-uniform time (naming the line).
    """
    p = as_path(path, "recording")
    mapping = ""
    # the bytes once (a pipe gives them once); decoded as Latin-1 when they may hold a
    # Nanonis header, else (or when they do not) as the CSV's UTF-8; the line lengths are
    # checked on the text that is parsed
    raw = read_file_bytes(p, what="recording", error=FormatError)
    text = ""
    if nanonis_first_line(raw[:200].decode("latin-1")):
        text = decode_text(raw, p, what="recording", error=FormatError, encoding="latin-1", check_lines=False)
    if is_nanonis(text):
        del raw
        check_line_lengths(text, p, FormatError)
        series = nanonis_series(parse_nanonis(text, path=p), current_column=current_column,
                                z_column=z_column, z_m_per_v=z_m_per_v)
        cols = {"t_s": series.t_s, "y": series.y, "w": series.w}
        line_no = [int(k) for k in series.lines]
        mapping = series.mapping
    else:
        text = decode_text(raw, p, what="recording", error=FormatError, encoding="utf-8-sig")
        del raw
        csv = read_csv_columns(p, required=REQUIRED, optional=OPTIONAL, what="recording", text=text)
        del text
        cols, line_no = csv.columns, csv.lines
    t = cols["t_s"]
    dt = np.diff(t)
    if np.any(dt <= 0):
        j = int(np.argmax(dt <= 0)) + 1
        raise FormatError(
            f"time must increase: t_s = {float(t[j])!r} after {float(t[j - 1])!r}", path=p, line=line_no[j]
        )
    med = float(np.median(dt))
    off = np.abs(dt - med) > UNIFORM_RTOL * med
    if off.any():
        j = int(np.argmax(off)) + 1
        raise FormatError(
            f"non-uniform sampling: step {dt[j - 1]:.6g} s, the median step is {med:.6g} s",
            path=p,
            line=line_no[j],
            expected=f"uniform time steps (within {UNIFORM_RTOL:g} relative)",
        )
    factor = cols.get("setpoint_factor")
    if factor is not None and np.any(factor <= 0):
        j = int(np.argmax(factor <= 0))
        raise FormatError(f"setpoint_factor must be > 0, got {float(factor[j])!r}", path=p, line=line_no[j],
                          expected="the factor on the setpoint current, e.g. 0.1 to 1")
    fs = 1.0 / med
    if fs_hz is not None and abs(fs - fs_hz) > FS_RTOL * fs_hz:
        raise FormatError(
            f"sampling frequency from t_s is {fs:.6g} Hz, not the {fs_hz:g} Hz given", path=p
        )
    return Recording(
        t_s=t,
        y=cols["y"],
        w=cols["w"],
        fs_hz=float(fs_hz) if fs_hz is not None else fs,
        r=cols.get("r"),
        u=cols.get("u"),
        path=os.fspath(p),
        setpoint_factor=factor,
        mapping=mapping,
    )
