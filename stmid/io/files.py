"""Opening small text inputs (manifests, plans, models, recordings, programs).

One place for the error handling every reader needs: a missing or unreadable
file, TOML with the line of its syntax error, and headered numeric CSV
columns with the line of the first bad cell.
"""

from __future__ import annotations

import math
import operator
import os
import re
import tomllib
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ..errors import FormatError, InputError
from .limits import check_file_size, check_line_lengths, clip, line_of, read_limited

__all__ = ["read_text_file", "read_file_bytes", "decode_text", "parse_toml", "CsvColumns", "read_csv_columns"]


def as_path(path: object, what: str = "file") -> Path:
    """``path`` as a :class:`~pathlib.Path`; a non-path (a number, None, a
    list) is an InputError naming what was expected (it was Path's TypeError)."""
    if isinstance(path, (str, os.PathLike)):
        return Path(path)
    raise InputError(f"a {what} path must be a string or a path, got {type(path).__name__} {path!r:.60}")


def read_text_file(
    path: str | os.PathLike[str], *, what: str, error: type[InputError] = InputError, encoding: str = "utf-8"
) -> str:
    """The text of ``path``; ``error`` names the file when it is missing or unreadable."""
    p = Path(path)
    return decode_text(read_file_bytes(p, what=what, error=error), p, what=what, error=error, encoding=encoding)


def read_file_bytes(path: str | os.PathLike[str], *, what: str, error: type[InputError] = InputError) -> bytes:
    """The bytes of ``path``, read once (a pipe gives its data once) and at most
    :data:`~stmid.io.limits.MAX_FILE_BYTES` of them (a pipe has no size to check first)."""
    p = Path(path)
    check_file_size(p, error)
    try:
        return read_limited(p, error)
    except FileNotFoundError:
        raise error(f"no such file ({what})", path=p) from None
    except OSError as exc:
        raise error(f"cannot read {what}: {exc.strerror or exc}", path=p) from None


def decode_text(
    raw: bytes, path: Path, *, what: str, error: type[InputError] = InputError, encoding: str = "utf-8",
    check_lines: bool = True,
) -> str:
    """``raw`` decoded, with ``\n`` line ends and (``check_lines``) no line beyond
    the limit; errors name ``path`` and the line."""
    try:
        text = raw.decode(encoding)
    except UnicodeDecodeError as exc:
        line = line_of(raw[: exc.start].decode(encoding, errors="replace"))
        raise error(f"cannot read {what}: byte {exc.start} is not {encoding.upper()} ({exc.reason})",
                    path=path, line=line, expected=f"a {encoding.upper()} text file") from None
    text = text.replace("\r\n", "\n").replace("\r", "\n")  # universal newlines, as read_text did
    if check_lines:
        check_line_lengths(text, path, error)
    return text


def parse_toml(
    text: str,
    *,
    path: str | os.PathLike[str] | None,
    error: type[InputError] = InputError,
    prefix: str = "invalid TOML",
) -> dict[str, Any]:
    """Parse TOML; a syntax error names the file and its line."""
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        # Python < 3.14 puts the position only in the message: "... (at line 7, column 12)".
        msg = str(exc)
        m = re.search(r"\s*\(at line (\d+), column \d+\)$", msg)
        line = getattr(exc, "lineno", None) or (int(m.group(1)) if m else None)
        if m:
            msg = msg[: m.start()]
        raise error(f"{prefix}: {clip(msg, 200)}", path=path, line=line) from None
    except (RecursionError, ValueError) as exc:  # deep nesting; an integer of more than 4300 digits
        raise error(f"{prefix}: {clip(str(exc) or type(exc).__name__, 120)}", path=path) from None


class CsvColumns:
    """Named float columns of a headered CSV, with the file line of every row."""

    def __init__(self, columns: dict[str, NDArray[np.float64]], lines: list[int], header_line: int) -> None:
        self.columns = columns
        self.lines = lines
        self.header_line = header_line

    def get(self, name: str) -> NDArray[np.float64] | None:
        """Column ``name`` or None if the file has no such column."""
        return self.columns.get(name)

    def __getitem__(self, name: str) -> NDArray[np.float64]:
        return self.columns[name]


def read_csv_columns(
    path: str | os.PathLike[str],
    *,
    required: tuple[str, ...],
    optional: tuple[str, ...] = (),
    what: str,
    text: str | None = None,
) -> CsvColumns:
    """Read comma-separated numeric columns below one header row.

    ``#`` and blank lines are skipped anywhere; other columns are ignored.
    Every value must be a finite number. Errors are :class:`FormatError`
    naming the file and line: missing file, no header, missing columns, short
    rows, non-numeric or non-finite cells, fewer than two rows. ``text``: the
    file's text if already read (:func:`decode_text` with ``"utf-8-sig"``, so
    that a byte-order mark is not part of the header), else it is read.
    """
    p = Path(path)
    if text is None:
        text = read_text_file(p, what=what, error=FormatError, encoding="utf-8-sig")
    lines = text.splitlines()
    k = 0
    while k < len(lines) and (not lines[k].strip() or lines[k].lstrip().startswith("#")):
        k += 1
    wanted = ",".join(required) + (f" (optional {', '.join(optional)})" if optional else "")
    if k == len(lines):
        raise FormatError(f"{what} is empty", path=p, expected=f"a header row {wanted}")
    header = [c.strip() for c in lines[k].split(",")]
    missing = [c for c in required if c not in header]
    if missing:
        raise FormatError(
            f"header lacks column(s) {', '.join(missing)}; found {clip(', '.join(header), 120)}",
            path=p,
            line=k + 1,
            expected=f"columns {wanted}",
        )
    idx = {c: header.index(c) for c in required + optional if c in header}
    body = [j for j, raw in enumerate(map(str.strip, lines[k + 1:]), k + 1) if raw and raw[0] != "#"]
    # numpy reads the unit separator \x1f as white space, float() does not (\x1c-\x1e end lines)
    data = None if "\x1f" in text else _parse_fast(lines, body, len(header), list(idx.values()))
    if data is None:  # something to report: the checking loop finds it and names its line
        data = _parse_checked(lines, body, header, idx, p)
    if not np.isfinite(data).all():
        j = int(np.flatnonzero(~np.isfinite(data).all(axis=1))[0])
        raise FormatError("NaN or infinite value", path=p, line=body[j] + 1, expected="finite numbers")
    if len(body) < 2:
        raise FormatError(f"{what} needs at least two rows of numbers", path=p, line=k + 1)
    return CsvColumns({c: data[:, n] for n, c in enumerate(idx)}, [j + 1 for j in body], k + 1)


def _parse_fast(lines: list[str], body: list[int], n_header: int, cols: list[int]) -> NDArray[np.float64] | None:
    """The cells ``cols`` of rows ``body`` parsed by numpy's C reader
    (:func:`numpy.loadtxt`, 10-20x the Python loop on a long recording), or
    None when a row is short or a cell is not a number as numpy reads it.

    numpy parses a number to the same double as Python's ``float`` (both call
    ``PyOS_string_to_double``). What it refuses and ``float`` takes (digit
    separators ``1_000``, non-ASCII digits) goes to :func:`_parse_checked`, as
    do real errors, so the result and every message are the checking loop's.
    The one cell numpy takes and ``float`` refuses, a number next to the unit
    separator ``\x1f`` (white space to numpy), never comes here: the caller
    sends a text holding one to the checking loop.
    """
    if not body:
        return np.empty((0, len(cols)))
    rows = [lines[j] for j in body]
    if min(map(operator.methodcaller("count", ","), rows)) < n_header - 1:
        return None
    try:
        return np.loadtxt(rows, delimiter=",", usecols=cols, comments=None, dtype=float, ndmin=2, encoding=None)
    except ValueError:
        return None


def _parse_checked(lines: list[str], body: list[int], header: list[str], idx: dict[str, int], p: Path) -> NDArray[np.float64]:
    """Rows ``body`` cell by cell with ``float``: raises at the first short
    row, non-numeric or non-finite cell, naming its line."""
    rows: list[list[float]] = []
    for j in body:
        cells = lines[j].strip().split(",")
        if len(cells) < len(header):
            raise FormatError(f"row has {len(cells)} cells, header has {len(header)}", path=p, line=j + 1)
        vals = []
        for name, i in idx.items():
            try:
                vals.append(float(cells[i]))
            except ValueError:
                raise FormatError(
                    f"non-numeric cell {clip(cells[i].strip(), 80)!r} in column {name}", path=p, line=j + 1,
                    expected="a number",
                ) from None
        if not all(map(math.isfinite, vals)):
            raise FormatError("NaN or infinite value", path=p, line=j + 1, expected="finite numbers")
        rows.append(vals)
    return np.array(rows, dtype=float).reshape(len(rows), len(idx))
