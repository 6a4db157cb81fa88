"""Delimited text exports: decoding, dialect, preamble, header and data rows.

This module turns the text of an analyzer export into a :class:`~stmid.io.table.Table`
(numbers plus the header cells and their line numbers); what the columns mean
is decided later (:mod:`stmid.io.columns`, :mod:`stmid.io.table`). Nothing here
is keyed to a vendor: the same rules read every dialect.

Detection rules
---------------
* Text: UTF-8 (with or without BOM), UTF-16 with BOM, else Latin-1; CRLF, CR
  or LF line ends.
* Comment lines start with ``#``, ``%``, ``!`` or ``*`` (after blanks).
* Data rows: the first run of lines in which every cell is a number under one
  dialect, with the same number (>= 2) of cells, lasting to the end of the file
  (blank and comment lines may interleave). Dialects, in order of preference:
  tab, semicolon, comma (blanks after it allowed, so ``", "`` too) and runs of
  whitespace, each with decimal point or decimal comma (not comma/comma).
  Numbers may carry a ``+`` sign, a Unicode minus, and Fortran exponents
  (``+3.0000000e+001``, ``1.0D+03``).
* Header: the nearest non-blank line above the data, also when it is a
  comment line (``% Frequency (Hz), ...``), if it splits into as many fields
  as the data has columns. A line of units only (``Hz, dB, deg``) joins the
  names line above it.
* Everything above the header is the preamble: kept as text in ``meta``;
  ``Key: Value`` lines also as a dict. Preamble values are never parsed as
  numbers, so SI suffixes (``1M``) there are harmless.
"""

from __future__ import annotations

import codecs
import csv
import os
import re
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..errors import FormatError, InputError
from .columns import classify, is_unit_cell
from .limits import (
    LINE_END,
    check_file_size,
    check_line_lengths,
    check_points,
    clip,
    line_of,
    read_limited,
)
from .table import Table

__all__ = ["read_text", "split_lines", "parse_number", "parse_table", "COMMENT_CHARS"]

#: Characters that start a comment/preamble line.
COMMENT_CHARS = "#%!*"

_NUMBER = re.compile(r"[+-]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eEdD][+-]?\d+)?")
_NONFINITE = re.compile(r"[+-]?(?:nan|inf|infinity|1\.#inf|1\.#qnan|1\.#ind)", re.IGNORECASE)
#: Longest preamble key kept in ``meta["setup"]``.
_MAX_KEY_CHARS = 80
#: A cell longer than this is never a polar ``(dB, deg)`` cell (those are ~30 characters).
_MAX_POLAR_CELL = 200


@dataclass(frozen=True)
class Dialect:
    """How the data rows are written: field delimiter and decimal mark."""

    name: str
    delimiter: str | None  # None: runs of whitespace
    decimal: str


DIALECTS: tuple[Dialect, ...] = (
    Dialect("tab", "\t", "."),
    Dialect("tab", "\t", ","),
    Dialect("semicolon", ";", "."),
    Dialect("semicolon", ";", ","),
    Dialect("comma", ",", "."),
    Dialect("whitespace", None, "."),
    Dialect("whitespace", None, ","),
)


def read_text(path: str | os.PathLike[str]) -> str:
    """Read a text file as ``str`` (BOM-aware UTF-8/UTF-16, else Latin-1).

    Raises
    ------
    InputError
        If the file does not exist, cannot be read or is larger than
        :data:`~stmid.io.limits.MAX_FILE_BYTES`.
    FormatError
        If it is binary (contains NUL characters), starts with a UTF-16 byte
        order mark but is not UTF-16 (e.g. truncated), or has a line longer
        than :data:`~stmid.io.limits.MAX_LINE_CHARS`; each names its line.
    """
    p = Path(path)
    check_file_size(p)
    try:
        raw = read_limited(p)
    except FileNotFoundError:
        raise InputError("file not found", path=p, expected="an existing file") from None
    except OSError as err:
        raise InputError(f"cannot read file: {err.strerror}", path=p) from None
    if raw.startswith((codecs.BOM_UTF16_LE, codecs.BOM_UTF16_BE)):
        text = decode_or_raise(raw, "utf-16", p)
    else:
        try:
            text = raw.decode("utf-8-sig")
        except UnicodeDecodeError:
            text = raw.decode("latin-1")
    if "\x00" in text:
        line = line_of(text[: text.index("\x00")])
        raise FormatError("binary data in file", path=p, line=line, expected="a text export")
    check_line_lengths(text, p)
    return text


def decode_or_raise(raw: bytes, encoding: str, path: Path, error: type[InputError] = FormatError) -> str:
    """``raw.decode(encoding)``; undecodable bytes are ``error`` naming the line they are on."""
    try:
        return raw.decode(encoding)
    except UnicodeDecodeError as exc:
        line = line_of(raw[: exc.start].decode(encoding, errors="replace"))
        what = "the file ends in the middle of a character" if exc.reason.startswith("truncated") else exc.reason
        raise error(
            f"file is marked {encoding.upper()} (byte order mark) but cannot be decoded at byte {exc.start}: {what}",
            path=path, line=line, expected=f"a complete {encoding.upper()} text file",
        ) from None


def split_lines(text: str) -> list[str]:
    """Split on CRLF, CR or LF; a final line end does not make an extra line."""
    lines = LINE_END.split(text)
    if lines and lines[-1] == "":
        lines.pop()
    return lines


def parse_number(cell: str, decimal: str = ".") -> float | None:
    """Parse one cell as a float, or return None when it is not a number.

    ``nan``/``inf`` spellings return ``nan``/``inf`` (they are numbers of the
    row; whether they are allowed is checked where the column is used).
    """
    c = cell.replace("\u2212", "-")
    if decimal == ",":
        if "." in c:
            return None
        c = c.replace(",", ".")
    if _NUMBER.fullmatch(c):
        return float(c.replace("d", "e").replace("D", "e"))
    if _NONFINITE.fullmatch(c):
        low = c.lower()
        if "nan" in low or "ind" in low.replace("inf", ""):
            return float("nan")
        return float("-inf") if low.startswith("-") else float("inf")
    return None


def _is_comment(line: str) -> bool:
    s = line.lstrip()
    return bool(s) and s[0] in COMMENT_CHARS


def _strip_comment(line: str) -> str:
    s = line.strip()
    if s and s[0] in COMMENT_CHARS:
        s = s.lstrip(s[0]).strip()
    return s


def _cells(line: str, dialect: Dialect) -> list[str]:
    """Split a line into stripped, unquoted cells under ``dialect``."""
    s = line.strip()
    if dialect.delimiter is None:
        return s.split()
    d = dialect.delimiter
    if s.endswith(d):
        s = s[: -len(d)].rstrip()
    if '"' in s:
        cells = next(csv.reader([s], delimiter=d, skipinitialspace=True))
    else:
        cells = s.split(d)
    return [c.strip().strip('"').strip() for c in cells]


def _header_cells(line: str, dialect: Dialect, n: int) -> list[str]:
    """Split a header line; whitespace headers try tab/2+ blanks before single blanks."""
    s = _strip_comment(line)
    if dialect.delimiter is not None:
        return _cells(s, dialect)
    wide = [c.strip().strip('"') for c in re.split(r"\t|\s{2,}", s.strip()) if c.strip()]
    if len(wide) == n:
        return wide
    words = [c.strip('"') for c in s.split()]
    if len(words) == n:
        return words
    # "Frequency (Hz) Magnitude (dB) Phase (deg)": a bracketed unit closes a name.
    names: list[str] = []
    current: list[str] = []
    for w in words:
        current.append(w)
        if re.fullmatch(r"[(\[{].*[)\]}]", w) or _ends_in_unit(w):
            names.append(" ".join(current))
            current = []
    if current:
        names.append(" ".join(current))
    return names if len(names) == n else words


def _ends_in_unit(word: str) -> bool:
    """True when ``word`` ends in a bracketed unit glued to a name: ``Freq(Hz)``.

    That is: a closing bracket last, and an opening bracket after a word
    character with no parenthesis between the two (linear time).
    """
    if len(word) < 3 or word[-1] not in ")]}":
        return False
    inner = word[:-1]
    start = max(inner.rfind("("), inner.rfind(")"))
    if start >= 0 and inner[start] == ")":
        start += 1
    for j in range(max(start, 1), len(inner)):
        if inner[j] in "([{" and (inner[j - 1].isalnum() or inner[j - 1] == "_"):
            return True
    return False


def _row(line: str, dialect: Dialect) -> list[float] | None:
    """Numbers of a data row, or None when some cell is not a number or < 2 cells."""
    cells = _cells(line, dialect)
    if len(cells) < 2:
        return None
    out = []
    for c in cells:
        v = parse_number(c, dialect.decimal)
        if v is None:
            return None
        out.append(v)
    return out


def _bad_row(
    path: Path, lineno: int, line: str, dialect: Dialect, n: int, first: int
) -> FormatError:
    """Explain why a line inside the data block is not a data row."""
    cells = _cells(line, dialect)
    if len(cells) != n:
        return FormatError(
            f"found {len(cells)} column(s) where the data rows have {n}",
            path=path,
            line=lineno,
            expected=f"{n} {dialect.name}-separated numbers as on line {first}",
        )
    for j, c in enumerate(cells, start=1):
        if parse_number(c, dialect.decimal) is None:
            what = "empty cell" if c == "" else f"non-numeric cell {clip(c, 80)!r}"
            mark = "decimal comma" if dialect.decimal == "," else "decimal point"
            return FormatError(
                f"{what} in column {j}", path=path, line=lineno, expected=f"a number ({mark})"
            )
    raise AssertionError("row parsed after all")  # pragma: no cover


def _key_value(line: str) -> tuple[str, str] | None:
    """``Key: Value`` or ``Key = Value`` (key of 1-80 characters before the first
    ``:`` or ``=``, value not empty), blanks around both stripped; linear time."""
    cut = min((i for i in (line.find(":"), line.find("=")) if i >= 0), default=-1)
    if cut < 0:
        return None
    key, value = line[:cut].strip(), line[cut + 1:].strip()
    if not key or len(key) > _MAX_KEY_CHARS or not value:
        return None
    return key, value


def _preamble(lines: Sequence[str]) -> dict[str, object]:
    """Preamble text lines and their ``Key: Value`` pairs."""
    text = tuple(s for s in (_strip_comment(x) for x in lines) if s)
    pairs: dict[str, object] = {}
    for s in text:
        kv = _key_value(s)
        if kv is None:
            continue
        key, value = kv
        if key in pairs:
            prev = pairs[key]
            pairs[key] = (*prev, value) if isinstance(prev, tuple) else (prev, value)
        else:
            pairs[key] = value
    return {"preamble": text, "setup": pairs}


_POLAR_CELL = re.compile(
    r"\(\s*(?P<mag>[^,()]+?)\s*dB\s*,\s*(?P<phase>[^,()]+?)\s*(?:°|deg)?\s*\)"
)


def _expand_polar_cells(lines: list[str]) -> list[str]:
    """Split tab-separated cells like ``(-6.02e+000dB,-9.0e+001°)`` in two.

    SPICE-style AC exports (LTspice: ``Freq.<TAB>V(out)``) write magnitude in
    dB and phase in degrees inside one cell. Each such cell becomes two cells
    and its header name ``X`` becomes ``X Magnitude (dB)`` and ``X Phase (deg)``.
    Line numbers are unchanged; files without such cells are returned as they are.
    """
    def polar(cell: str) -> re.Match[str] | None:
        c = cell.strip()
        return _POLAR_CELL.fullmatch(c) if len(c) <= _MAX_POLAR_CELL else None

    def has_polar(x: str) -> bool:
        return "dB" in x and "\t" in x and any(polar(c) for c in x.split("\t"))

    first = next((i for i, x in enumerate(lines) if has_polar(x)), None)
    if first is None:
        return lines
    is_polar_col = [bool(polar(c)) for c in lines[first].split("\t")]
    out = list(lines)
    for i in range(first, len(lines)):
        cells = lines[i].split("\t")
        if len(cells) != len(is_polar_col):
            continue
        for j, is_polar in enumerate(is_polar_col):
            m = polar(cells[j]) if is_polar else None
            if m:
                cells[j] = f"{m['mag']}\t{m['phase']}"
        out[i] = "\t".join(cells)
    above = [i for i in range(first) if lines[i].strip()]
    if above:
        names = lines[above[-1]].split("\t")
        if len(names) == len(is_polar_col):
            out[above[-1]] = "\t".join(
                f"{n.strip()} Magnitude (dB)\t{n.strip()} Phase (deg)" if is_polar else n
                for n, is_polar in zip(names, is_polar_col)
            )
    return out


def _mentions_frequency(line: str) -> bool:
    """True when some field of ``line`` reads as a frequency column name."""
    fields = re.split(r"[,;\t]|\s{2,}", _strip_comment(line))
    return any(classify(j, c).meaning.startswith("freq") for j, c in enumerate(fields))


def _find_data(lines: list[str]) -> tuple[int, Dialect, int] | None:
    """(index of first data line, dialect, number of columns), or None."""
    content = [i for i, x in enumerate(lines) if x.strip() and not _is_comment(x)]
    parsed: dict[tuple[int, int], int | None] = {}

    def ncols(i: int, k: int) -> int | None:
        key = (i, k)
        if key not in parsed:
            r = _row(lines[i], DIALECTS[k])
            parsed[key] = None if r is None else len(r)
        return parsed[key]

    for strict in (True, False):
        found = _first_run(content, ncols, strict)
        if found is not None:
            return found
    return None


def _first_run(
    content: list[int], ncols: Callable[[int, int], int | None], strict: bool
) -> tuple[int, Dialect, int] | None:
    """First numeric line that starts a run of >= 2 such lines or reaches the end.

    With ``strict=False`` any numeric line will do: used only when no proper
    data block exists, so that the error points at the first broken data row.
    """
    for pos, i in enumerate(content):
        best: tuple[int, int, int] | None = None  # (run, -k, n)
        for k in range(len(DIALECTS)):
            n = ncols(i, k)
            if n is None:
                continue
            run = 1
            while pos + run < len(content) and ncols(content[pos + run], k) == n:
                run += 1
            if best is None or (run, -k) > best[:2]:
                best = (run, -k, n)
        if best is None:
            continue
        run, negk, n = best
        if run >= 2 or pos + run == len(content) or not strict:
            return i, DIALECTS[-negk], n
    return None


def _is_text_cell(cell: str, dialect: Dialect) -> bool:
    """True when a header candidate's cell is clearly text, not a mistyped number.

    Text: not a number, and it starts with a letter or holds two letters in a
    row (``Frequency (Hz)``, ``f``, ``S21``, ``TR1: Gain``), or it is a unit
    (``°``, ``-``). ``+3.0e+0O1`` or a number behind a stray BOM is not text.
    """
    c = cell.strip().strip('"').strip()
    if not c or parse_number(c, dialect.decimal) is not None:
        return False
    if c[0].isalpha() or re.search(r"[^\W\d_]{2}", c):
        return True
    return is_unit_cell(c) and not any(ch.isdigit() for ch in c)


def _header(
    lines: list[str], start: int, dialect: Dialect, n: int, p: Path
) -> tuple[list[str] | None, int | None, int]:
    """Header cells, their 1-based line and where the preamble ends (index).

    The header is the nearest non-blank line above the data row ``start``
    when it has ``n`` fields (a comment line only if some field has a known
    meaning); a row of units joins the names row above it.
    """
    above = [i for i in range(start) if lines[i].strip()]
    if not above:
        return None, None, start
    h = above[-1]
    cells = _header_cells(lines[h], dialect, n)
    if not _is_comment(lines[h]):
        as_row = _cells(lines[h], dialect)
        bad_cell = len(as_row) == n and not all(_is_text_cell(c, dialect) for c in as_row)
        if bad_cell or _row(lines[h], dialect) is not None:
            # A data row with a bad cell (a header is text in every cell), or all
            # numbers but a different count, right above the first good row:
            # never take it for a header and drop it silently.
            raise _bad_row(p, h + 1, lines[h], dialect, n, start + 1)
    if len(cells) == n and all(is_unit_cell(c) for c in cells) and len(above) >= 2:
        names = _header_cells(lines[above[-2]], dialect, n)
        if len(names) == n:
            units = [u.strip("()[]{} ") for u in cells]
            cells = [f"{a} ({u})" if u else a for a, u in zip(names, units)]
            h = above[-2]
    known = any(classify(j, c).meaning != "ignore" for j, c in enumerate(cells))
    if len(cells) == n and (known or not _is_comment(lines[h])):
        return cells, h + 1, h
    if not _is_comment(lines[h]) and _mentions_frequency(lines[h]):
        raise FormatError(
            f"header has {len(cells)} field(s) but the data rows have {n} columns",
            path=p,
            line=h + 1,
            expected=f"one header field per column ({dialect.name}-separated)",
        )
    return None, None, start


def parse_table(text: str, *, path: str | os.PathLike[str]) -> Table:
    """Parse a delimited text export into a :class:`Table`.

    Parameters
    ----------
    text
        Whole file content.
    path
        The file, for error messages and ``meta``.

    Raises
    ------
    FormatError
        Empty file, no data rows, a header without data, a row that is not
        numeric or has the wrong number of cells (each with its 1-based line).
    """
    p = Path(path)
    lines = _expand_polar_cells(split_lines(text))
    if not any(x.strip() for x in lines):
        raise FormatError(
            "file is empty", path=p, line=1, expected="a header line and rows of numbers"
        )
    found = _find_data(lines)
    if found is None:
        last = max(i for i, x in enumerate(lines) if x.strip())
        header_like = [i for i, x in enumerate(lines) if _mentions_frequency(x)]
        if header_like:
            h = header_like[-1]
            raise FormatError(
                "header but no data rows after it",
                path=p,
                line=h + 1,
                expected="rows of numbers below the header",
            )
        raise FormatError(
            "no rows of numbers found",
            path=p,
            line=last + 1,
            expected="data rows of at least 2 numbers each",
        )
    start, dialect, n = found
    check_points(sum(1 for x in lines[start:] if x.strip() and not _is_comment(x)), p, start + 1)

    rows: list[list[float]] = []
    linenos: list[int] = []
    for i in range(start, len(lines)):
        x = lines[i]
        if not x.strip() or _is_comment(x):
            continue
        r = _row(x, dialect)
        if r is None or len(r) != n:
            raise _bad_row(p, i + 1, x, dialect, n, start + 1)
        rows.append(r)
        linenos.append(i + 1)

    header, header_line, preamble_end = _header(lines, start, dialect, n, p)

    meta: dict[str, object] = {
        "source": str(p),
        "format": "text",
        "delimiter": dialect.name,
        "decimal": dialect.decimal,
    }
    meta.update(_preamble(lines[:preamble_end]))
    return Table(
        path=str(p),
        values=np.array(rows, dtype=float),
        lines=np.array(linenos, dtype=int),
        header=None if header is None else tuple(header),
        header_line=header_line,
        meta=meta,
        column_text=lambda j: [_cells(lines[k - 1], dialect)[j] for k in linenos],
    )
