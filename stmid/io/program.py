"""Setpoint-program files: CSV ``t_s,setpoint_factor`` as ``stmid litho program`` writes them.

``#`` lines before the header are comments; other columns are ignored. The
program itself (uniform time, factor > 0, never a step up) is checked by
:func:`stmid.litho.program.check_program`, with errors naming the file.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from ..errors import FormatError, InputError
from ..litho.program import SetpointProgram, check_program

__all__ = ["read_program", "PROGRAM_COLUMNS"]

PROGRAM_COLUMNS = ("t_s", "setpoint_factor")


def read_program(path: str | os.PathLike[str]) -> SetpointProgram:
    """Read and validate a setpoint program.

    Raises
    ------
    FormatError
        Missing file or columns, non-numeric cells (naming the line).
    InputError
        A program that is not uniform, has a factor <= 0 or steps up (naming the file).
    """
    p = Path(path)
    try:
        lines = p.read_text(encoding="utf-8-sig").splitlines()
    except FileNotFoundError:
        raise FormatError("program not found", path=p) from None
    except (OSError, UnicodeDecodeError) as exc:
        raise FormatError(f"cannot read program: {exc}", path=p) from None
    k = 0
    while k < len(lines) and (not lines[k].strip() or lines[k].lstrip().startswith("#")):
        k += 1
    if k == len(lines):
        raise FormatError("program is empty", path=p, expected="a header row t_s,setpoint_factor")
    header = [c.strip() for c in lines[k].split(",")]
    if any(c not in header for c in PROGRAM_COLUMNS):
        raise FormatError(f"header is {','.join(header)}", path=p, line=k + 1, expected="columns t_s,setpoint_factor")
    it, jf = header.index("t_s"), header.index("setpoint_factor")
    t, f = [], []
    for j in range(k + 1, len(lines)):
        raw = lines[j].strip()
        if not raw or raw.startswith("#"):
            continue
        cells = raw.split(",")
        try:
            t.append(float(cells[it]))
            f.append(float(cells[jf]))
        except (ValueError, IndexError):
            raise FormatError(f"bad row {raw[:40]!r}", path=p, line=j + 1, expected="two numbers t_s,setpoint_factor") from None
    try:
        return check_program(np.array(t), np.array(f))
    except InputError as exc:
        raise InputError(exc.message, path=p, expected=exc.expected) from None
