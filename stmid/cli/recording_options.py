"""Options that map a Nanonis ``.dat`` time series onto a recording (``stmid lbh``, ``stmid litho analyze``)."""

from __future__ import annotations

import argparse
import os

__all__ = ["add_recording_options", "read_recording_args"]


def add_recording_options(p: argparse.ArgumentParser) -> None:
    """``--current-column``, ``--z-column``, ``--z-m-per-v`` (used for Nanonis files only)."""
    p.add_argument("--current-column", default="Current",
                   help="Nanonis recording: quantity name of the current column in A (default Current; y = ln|I|)")
    p.add_argument("--z-column", help="Nanonis recording: quantity name of the Z column in m (default Z)")
    p.add_argument("--z-m-per-v", type=float,
                   help="Nanonis recording: Z metres per volt of command, w = Z / this (default: the header's "
                   "Piezo Calibration Calib. Z x HV Gain Z)")


def read_recording_args(path: str | os.PathLike[str], args: argparse.Namespace, *, fs_hz: float | None = None):
    """:func:`stmid.io.recording.read_recording` with the options above; prints the Nanonis column mapping."""
    from ..io.recording import read_recording

    rec = read_recording(path, fs_hz=fs_hz, current_column=args.current_column,
                         z_column="Z" if args.z_column is None else args.z_column, z_m_per_v=args.z_m_per_v)
    if rec.mapping:
        print(f"{path}: {rec.mapping}")
    return rec
