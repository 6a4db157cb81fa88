"""Setpoint-program files: CSV ``t_s,setpoint_factor`` as ``stmid litho program`` writes them.

``#`` lines before the header are comments; other columns are ignored. The
program itself (uniform time, factor > 0, never a step up) is checked by
:func:`stmid.litho.program.check_program`, with errors naming the file.
"""

from __future__ import annotations

import os
from pathlib import Path

from ..errors import InputError
from ..litho.program import SetpointProgram, check_program
from .files import read_csv_columns

__all__ = ["read_program", "PROGRAM_COLUMNS"]

PROGRAM_COLUMNS = ("t_s", "setpoint_factor")


def read_program(path: str | os.PathLike[str]) -> SetpointProgram:
    """Read and validate a setpoint program.

    Raises
    ------
    FormatError
        Missing file or columns, non-numeric or non-finite cells, fewer than
        two rows (naming the line; see :func:`.files.read_csv_columns`).
    InputError
        A program that is not uniform, has a factor <= 0 or steps up (naming the file).
    """
    p = Path(path)
    csv = read_csv_columns(p, required=PROGRAM_COLUMNS, what="program")
    t, f = csv["t_s"], csv["setpoint_factor"]
    try:
        return check_program(t, f)
    except InputError as exc:
        raise InputError(exc.message, path=p, expected=exc.expected) from None
