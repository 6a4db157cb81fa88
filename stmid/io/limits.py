"""Limits every reader enforces, and the helpers that enforce them.

The numbers are stated in docs/formats.md ("Limits"). They keep every read
linear in the file size and bounded in time and memory: a file beyond them is
an :class:`~stmid.errors.InputError` naming the file (and line) and saying what
to do, never minutes of silence, a ``RecursionError`` or an error message that
echoes a megabyte of the file.
"""

from __future__ import annotations

import json
import os
import re
from pathlib import Path
from typing import Any

import numpy as np

from ..errors import FormatError, InputError

__all__ = [
    "MAX_FILE_BYTES",
    "MAX_POINTS",
    "MAX_LINE_CHARS",
    "MAX_JSON_BYTES",
    "MAX_JSON_DEPTH",
    "MAX_QUOTE_CHARS",
    "clip",
    "check_file_size",
    "read_limited",
    "too_large",
    "check_line_lengths",
    "LINE_END",
    "line_of",
    "check_points",
    "load_json",
]

#: Largest input file read (bytes): 200 MB.
MAX_FILE_BYTES = 200_000_000
#: Most frequency points (data rows) in one frequency-response file.
MAX_POINTS = 2_000_000
#: Longest line of a text input (characters); exports write < 1 kB per line.
MAX_LINE_CHARS = 1_000_000
#: Largest JSON document read (model.json) or JSON header line (bytes/characters).
MAX_JSON_BYTES = 1_000_000
#: Deepest nesting of JSON arrays/objects accepted (stmid writes at most 4).
MAX_JSON_DEPTH = 32
#: Characters of a file line an error message quotes at most.
MAX_QUOTE_CHARS = 200


def clip(text: str, limit: int = MAX_QUOTE_CHARS) -> str:
    """``text`` cut to ``limit`` characters, with the length of what was cut."""
    if len(text) <= limit:
        return text
    return f"{text[:limit]}... ({len(text) - limit} more characters)"


def check_file_size(path: Path, error: type[InputError] = InputError) -> None:
    """Refuse a file larger than :data:`MAX_FILE_BYTES` before reading it."""
    try:
        size = path.stat().st_size
    except OSError:
        return  # the read that follows reports a missing or unreadable file
    if size > MAX_FILE_BYTES:
        raise too_large(path, size, error)


def read_limited(path: Path, error: type[InputError] = InputError) -> bytes:
    """The bytes of ``path``, read once and at most :data:`MAX_FILE_BYTES` of
    them (a pipe has no size for :func:`check_file_size` to look at); more is
    ``error``. ``OSError`` (missing, unreadable) is the caller's to word."""
    with open(path, "rb") as fh:
        raw = fh.read(MAX_FILE_BYTES + 1)
    if len(raw) > MAX_FILE_BYTES:
        raise too_large(path, None, error)
    return raw


def too_large(path: Path, size: int | None, error: type[InputError] = InputError) -> InputError:
    """The error for a file of ``size`` bytes beyond :data:`MAX_FILE_BYTES`
    (``None``: of unknown size, a pipe whose read stopped there)."""
    limit = f"the {MAX_FILE_BYTES / 1e6:.0f} MB stmid reads"
    what = f"input is longer than {limit}" if size is None else f"file is {size / 1e6:.0f} MB, more than {limit}"
    return error(what, path=path, expected=_SHRINK)


_SHRINK = (
    "a smaller file: decimate it (keep every k-th row, e.g. awk 'NR % 10 == 1') or band-limit it "
    "to the band of interest before reading"
)


def check_points(n: int, path: str | os.PathLike[str], line: int | None = None) -> None:
    """Refuse more than :data:`MAX_POINTS` frequency points."""
    if n > MAX_POINTS:
        raise FormatError(
            f"file has {n} frequency points, more than the {MAX_POINTS} stmid reads",
            path=path,
            line=line,
            expected=_SHRINK,
        )


#: A line end as the readers count lines: CRLF, CR or LF.
LINE_END = re.compile(r"\r\n|\r|\n")


def line_of(before: str) -> int:
    """1-based number of the line the character after ``before`` stands on
    (an error's line, from the text that precedes it), whatever the line ends."""
    return len(LINE_END.split(before))


def check_line_lengths(text: str, path: str | os.PathLike[str], error: type[InputError] = FormatError) -> None:
    """Refuse a line longer than :data:`MAX_LINE_CHARS` (error names its line).

    Linear in ``len(text)``: only line-end positions are looked at (a text
    without ``\r``, as :func:`~stmid.io.files.read_text_file` leaves it, is
    measured by one split at ``\n`` first: a third of the cost on a
    500 000-line recording).
    """
    if len(text) <= MAX_LINE_CHARS:
        return
    if "\r" not in text and max(map(len, text.split("\n"))) <= MAX_LINE_CHARS:
        return
    breaks = list(LINE_END.finditer(text))
    starts = np.array([0, *(m.end() for m in breaks)])
    lengths = np.array([*(m.start() for m in breaks), len(text)]) - starts  # a "\r\n" ends its line once
    long = np.flatnonzero(lengths > MAX_LINE_CHARS)
    if long.size:
        k = int(long[0])
        raise error(
            f"line is {int(lengths[k])} characters long, more than the {MAX_LINE_CHARS} stmid reads",
            path=path,
            line=k + 1,
            expected="a text export with one record per line",
        )


_JSON_TOKEN = re.compile(r'\\.|["\[\]{}]', re.S)


def _json_depth(text: str) -> int:
    """Deepest ``[``/``{`` nesting of ``text`` outside strings.

    One left-to-right pass over the escapes, quotes and brackets (linear time;
    a regex for whole strings would rescan an unterminated one from every quote).
    """
    depth = deepest = 0
    in_string = False
    for m in _JSON_TOKEN.finditer(text):
        tok = m.group()
        if tok == '"':
            in_string = not in_string
        elif in_string or len(tok) == 2:
            continue
        elif tok in "[{":
            depth += 1
            deepest = max(deepest, depth)
        else:
            depth -= 1
    return deepest


def load_json(
    text: str,
    *,
    what: str,
    path: str | os.PathLike[str] | None,
    line: int | None = None,
    error: type[InputError] = InputError,
    syntax: str | None = None,
) -> Any:
    """``json.loads`` within :data:`MAX_JSON_BYTES` and :data:`MAX_JSON_DEPTH`.

    Every failure (syntax, size, nesting, an integer too long to convert) is
    ``error`` naming ``path`` and the line: ``line`` for a one-line JSON
    header, else the line of the syntax error in ``text``. ``syntax`` replaces
    the ``malformed <what>`` opening of a syntax error's message.
    """
    if len(text) > MAX_JSON_BYTES:
        raise error(
            f"{what} is {len(text)} characters, more than the {MAX_JSON_BYTES} stmid reads",
            path=path, line=line,
        )
    depth = _json_depth(text)
    if depth > MAX_JSON_DEPTH:
        raise error(
            f"{what} is nested {depth} levels deep, more than the {MAX_JSON_DEPTH} stmid reads",
            path=path, line=line,
        )
    try:
        return json.loads(text)
    except json.JSONDecodeError as exc:
        at = line if line is not None else exc.lineno
        opening = syntax or f"malformed {what}"
        raise error(f"{opening}: {exc.msg} (column {exc.colno})", path=path, line=at) from None
    except (ValueError, RecursionError) as exc:  # e.g. an integer of more than 4300 digits
        raise error(f"malformed {what}: {clip(str(exc), 120)}", path=path, line=line) from None
