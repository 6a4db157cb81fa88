"""``stmid convert``: any supported export -> stmid FRF CSV.

Reads ``IN`` with :func:`stmid.read_frf` (same hints as the library) and
writes ``OUT`` with :func:`stmid.write_frf`, atomically; ``OUT`` must not be
the input file.
"""

from __future__ import annotations

import argparse
import os
from pathlib import Path

from ..errors import InputError

__all__ = ["register", "run"]


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "convert",
        help="normalise an analyzer export to stmid FRF CSV",
        description=(
            "Read a frequency-response export (delimited text, Touchstone .sNp, stmid CSV) "
            "and write it as stmid FRF CSV (f_hz,re,im[,variance][,coherence])."
        ),
    )
    p.add_argument("input", metavar="IN", help="export to read")
    p.add_argument("--out", required=True, metavar="OUT.csv", help="stmid FRF CSV to write")
    p.add_argument(
        "--columns",
        nargs="+",
        metavar="NAME",
        help="meaning of each column, SPEC 7 names (freq_hz mag_db phase_deg ...; "
        "space- or comma-separated); required for headerless files",
    )
    p.add_argument(
        "--channel",
        help="trace to take when several qualify (substring of a column name), "
        "or the Touchstone parameter (S21)",
    )
    add_phase_options(p)
    p.set_defaults(run=run)


def add_phase_options(p: argparse.ArgumentParser) -> None:
    """``--phase-sign`` / ``--phase-offset-deg``: the file's phase convention (stmid.io.phase)."""
    p.add_argument("--phase-sign", type=int, choices=(1, -1), default=1,
                   help="phase convention of the file: use phase_sign * phase + offset (-1 for an "
                   "Asylum AFM tune, whose phase rises through the resonance; default 1)")
    p.add_argument("--phase-offset-deg", type=float, default=0.0, metavar="DEG",
                   help="degrees added to the file's phase after --phase-sign (default 0)")


def _same_file(a: Path, b: Path) -> bool:
    if not b.exists():
        return False
    try:
        return os.path.samefile(a, b)
    except OSError:
        return a.resolve() == b.resolve()


def run(args: argparse.Namespace) -> int:
    from ..io.read import read_frf, write_frf

    if not args.out.strip():
        raise InputError("--out is empty", expected="--out a file name")
    src, out = Path(args.input), Path(args.out)
    if _same_file(src, out):
        raise InputError(
            "refusing to overwrite the input file", path=out, expected="--out another file"
        )
    if out.is_dir():
        raise InputError("output is a directory", path=out, expected="--out a file name")
    columns = ",".join(args.columns) if args.columns else None
    fr = read_frf(src, columns=columns, channel=args.channel, phase_sign=args.phase_sign,
                  phase_offset_deg=args.phase_offset_deg)
    write_frf(fr, out)  # an unwritable --out is an OutputError (io.atomic)
    extras = [k for k in ("variance", "coherence") if getattr(fr, k) is not None]
    what = fr.meta.get("trace") or fr.meta.get("channel") or ""
    detail = f", trace {what!r}" if what else ""
    detail += f", with {'+'.join(extras)}" if extras else ""
    print(
        f"wrote {out}: {len(fr)} points, {fr.f_hz[0]:g}-{fr.f_hz[-1]:g} Hz "
        f"from {src} ({fr.meta.get('format', '?')}{detail})"
    )
    return 0
