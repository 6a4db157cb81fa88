"""Nanonis ``.dat`` text exports: header, ``[DATA]`` table, channel names.

The layout (SPECS Nanonis controller; the five real files in
tests/data/real/nanonis/ show it):

* header lines ``key<TAB>value<TAB>``; keys are ``Module>Parameter (unit)``
  (``Bias>Bias (V)``, ``Lock-in>Amplitude``) or plain (``Experiment``,
  ``Z offset (m)``); values are SI numbers (``-20E-3``, ``Inf``), ``TRUE`` /
  ``FALSE`` or text (``Current (A);Bias (V)`` lists, paths);
* a blank line, then ``[DATA]``;
* one tab-separated row of column names whose last ``(...)`` is the unit and
  whose ``[...]`` tags say which sweep (``[AVG]``, ``[00001]``), the backward
  direction (``[bwd]``) and a filtered copy (``[filt]``): ``Current [00002]
  [bwd] (A)``, ``Current (A) [filt]``;
* rows of tab-separated numbers (``NaN`` allowed; checked where a column is used).

:func:`read_nanonis` returns a :class:`NanonisData`; what stmid takes from it
(a frequency response, a recording, an I(z) curve) is built elsewhere.
"""

from __future__ import annotations

import os
import re
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from ..errors import FormatError
from .files import as_path
from .text import parse_number, read_text, split_lines

__all__ = [
    "DATA_MARK",
    "NanonisChannel",
    "NanonisData",
    "HeaderValue",
    "is_nanonis",
    "parse_header_value",
    "parse_channel_name",
    "parse_nanonis",
    "read_nanonis",
]

#: The line that separates the header from the table.
DATA_MARK = "[DATA]"

HeaderValue = float | bool | str

_TAG = re.compile(r"\[([^\[\]]*)\]")
_UNIT = re.compile(r"\(([^()]*)\)")
_SWEEP = re.compile(r"\d{1,6}")


@dataclass(frozen=True)
class NanonisChannel:
    """One column of the ``[DATA]`` table.

    Attributes
    ----------
    index
        0-based column position.
    name
        The column name as written (``Current [00001] [bwd] (A)``).
    quantity
        The name without unit and tags (``Current``, ``Z rel``, ``LIX 1 omega``).
    unit
        The unit inside the last ``(...)`` (``A``, ``m``, ``deg``), ``""`` if none.
    sweep
        ``"avg"`` for ``[AVG]``, the sweep number for ``[00001]``, None otherwise.
    backward
        True for a ``[bwd]`` column.
    filtered
        True for a ``[filt]`` column.
    """

    index: int
    name: str
    quantity: str
    unit: str
    sweep: int | str | None
    backward: bool
    filtered: bool


@dataclass(frozen=True)
class NanonisData:
    """A parsed Nanonis ``.dat`` file.

    Attributes
    ----------
    path
        Source file (for messages).
    header
        ``key -> value`` in file order: floats for SI numbers (``Inf`` too),
        booleans for ``TRUE``/``FALSE``, otherwise the text; an empty value is ``""``.
    header_lines
        1-based line of every header key.
    channels
        The table's columns.
    values
        Numbers, shape (rows, columns); ``NaN`` cells are kept as nan.
    lines
        1-based file line of each row.
    columns_line
        1-based line of the column-name row.
    """

    path: str
    header: Mapping[str, HeaderValue]
    header_lines: Mapping[str, int]
    channels: tuple[NanonisChannel, ...]
    values: NDArray[np.float64]
    lines: NDArray[np.int_]
    columns_line: int
    header_repeats: Mapping[str, tuple[HeaderValue, ...]] = field(default_factory=dict)
    meta: Mapping[str, object] = field(default_factory=dict)

    @property
    def experiment(self) -> str:
        """The ``Experiment`` header value (``Z spectroscopy``, ``bias spectroscopy``)."""
        return str(self.header.get("Experiment", ""))

    def module(self, name: str) -> dict[str, HeaderValue]:
        """Parameters of one module: ``module("Lock-in")["Amplitude"]``."""
        prefix = name + ">"
        return {k[len(prefix):]: v for k, v in self.header.items() if k.startswith(prefix)}

    def number(self, key: str) -> float | None:
        """Header value ``key`` as a float, or None when absent or not a number."""
        v = self.header.get(key)
        return float(v) if isinstance(v, float) else None

    def find(
        self,
        quantity: str,
        *,
        sweep: int | str | None = None,
        backward: bool = False,
        filtered: bool = False,
    ) -> NanonisChannel | None:
        """The channel with this quantity (case-insensitive), sweep tag and direction."""
        key = quantity.strip().lower()
        for c in self.channels:
            if (c.quantity.lower(), c.sweep, c.backward, c.filtered) == (key, sweep, backward, filtered):
                return c
        return None

    def column(self, channel: NanonisChannel) -> NDArray[np.float64]:
        """Values of ``channel``, shape (rows,)."""
        return self.values[:, channel.index]


def is_nanonis(text: str) -> bool:
    """True when ``text`` looks like a Nanonis ``.dat``: a tab header and a ``[DATA]`` line.

    The first line must be ``key<TAB>...`` and a line must be exactly ``[DATA]``.
    """
    return nanonis_first_line(text[:200]) and re.search(r"(?m)^\[DATA\]\s*$", text) is not None


def nanonis_first_line(head: str) -> bool:
    """Whether the first line of ``head`` (a file's first 200 characters) could
    open a Nanonis ``.dat``: it holds a tab (``key<TAB>value``). When it does
    not, :func:`is_nanonis` is False whatever follows."""
    return "\t" in (split_lines(head)[0] if head else "")


def parse_header_value(text: str) -> HeaderValue:
    """``"-20E-3"`` -> -0.02, ``"Inf"`` -> inf, ``"TRUE"`` -> True, otherwise the text."""
    s = text.strip()
    if s.upper() in ("TRUE", "FALSE"):
        return s.upper() == "TRUE"
    v = parse_number(s)
    return s if v is None else v


def parse_channel_name(index: int, name: str) -> NanonisChannel:
    """Split a column name into quantity, unit and the sweep/direction/filter tags."""
    text = name.strip()
    sweep: int | str | None = None
    backward = filtered = False
    for tag in _TAG.findall(text):
        t = tag.strip().lower()
        if t == "avg":
            sweep = "avg"
        elif t == "bwd":
            backward = True
        elif t == "filt":
            filtered = True
        elif _SWEEP.fullmatch(t):
            sweep = int(t)
    units = _UNIT.findall(text)
    unit = units[-1].strip() if units else ""
    rest = _TAG.sub(" ", text)
    if units:
        k = rest.rfind("(" + units[-1] + ")")
        rest = rest[:k] + rest[k + len(units[-1]) + 2:]
    quantity = re.sub(r"\s+", " ", rest).strip()
    return NanonisChannel(index, text, quantity, unit, sweep, backward, filtered)


def _header(
    lines: list[str], end: int, p: Path
) -> tuple[dict[str, HeaderValue], dict[str, int], dict[str, tuple[HeaderValue, ...]]]:
    header: dict[str, HeaderValue] = {}
    where: dict[str, int] = {}
    repeats: dict[str, tuple[HeaderValue, ...]] = {}
    for i in range(end):
        raw = lines[i]
        if not raw.strip():
            continue
        if "\t" not in raw:
            raise FormatError(
                f"header line {raw.strip()[:60]!r} has no tab",
                path=p, line=i + 1, expected="'key<TAB>value' lines above [DATA] (Nanonis .dat)",
            )
        key, value = raw.split("\t", 2)[:2]
        key = key.strip()
        if not key:
            raise FormatError("header line with an empty key", path=p, line=i + 1,
                              expected="'key<TAB>value' (Nanonis .dat)")
        v = parse_header_value(value)
        if key in header:
            repeats[key] = (*repeats.get(key, ()), v)
        else:
            header[key] = v
            where[key] = i + 1
    return header, where, repeats


def parse_nanonis(text: str, *, path: str | os.PathLike[str]) -> NanonisData:
    """Parse the text of a Nanonis ``.dat`` export.

    Raises
    ------
    FormatError
        No ``[DATA]`` line, a header line without a tab, no column names or
        no rows below ``[DATA]``, duplicate column names, a row with the wrong
        number of cells or a non-numeric cell (each naming its 1-based line).
    """
    p = as_path(path, "Nanonis")
    lines = split_lines(text)
    mark = next((i for i, x in enumerate(lines) if x.strip() == DATA_MARK), None)
    if mark is None:
        raise FormatError("no [DATA] line", path=p, line=len(lines) or 1,
                          expected="a Nanonis .dat: header lines, then [DATA], column names and rows")
    header, where, repeats = _header(lines, mark, p)
    k = mark + 1
    while k < len(lines) and not lines[k].strip():
        k += 1
    if k == len(lines):
        raise FormatError("no column names after [DATA]", path=p, line=mark + 1,
                          expected="a tab-separated row of column names below [DATA]")
    names = [c for c in lines[k].rstrip("\r\n").split("\t")]
    while names and not names[-1].strip():
        names.pop()
    channels = tuple(parse_channel_name(j, n) for j, n in enumerate(names))
    seen: dict[str, int] = {}
    for c in channels:
        if c.name in seen:
            raise FormatError(f"column name {c.name!r} appears twice (columns {seen[c.name] + 1} and {c.index + 1})",
                              path=p, line=k + 1, expected="distinct column names")
        seen[c.name] = c.index
    n = len(channels)
    rows: list[list[float]] = []
    linenos: list[int] = []
    for i in range(k + 1, len(lines)):
        raw = lines[i]
        if not raw.strip():
            continue
        cells = raw.split("\t")
        while len(cells) > n and not cells[-1].strip():
            cells.pop()
        if len(cells) != n:
            raise FormatError(f"found {len(cells)} cell(s) where the column names have {n}", path=p,
                              line=i + 1, expected=f"{n} tab-separated numbers as named on line {k + 1}")
        row = []
        for j, cell in enumerate(cells):
            v = parse_number(cell.strip())
            if v is None:
                what = "empty cell" if not cell.strip() else f"non-numeric cell {cell.strip()[:40]!r}"
                raise FormatError(f"{what} in column {j + 1} ({names[j]!r})", path=p, line=i + 1,
                                  expected="a number")
            row.append(v)
        rows.append(row)
        linenos.append(i + 1)
    if not rows:
        raise FormatError("column names but no data rows after them", path=p, line=k + 1,
                          expected="rows of tab-separated numbers below the column names")
    return NanonisData(
        path=str(p),
        header=header,
        header_lines=where,
        channels=channels,
        values=np.array(rows, dtype=float),
        lines=np.array(linenos, dtype=int),
        columns_line=k + 1,
        header_repeats=repeats,
        meta={"source": str(p), "format": "nanonis"},
    )


def read_nanonis(path: str | os.PathLike[str]) -> NanonisData:
    """Read a Nanonis ``.dat`` file (see the module docstring and docs/formats.md)."""
    p = as_path(path, "Nanonis")
    return parse_nanonis(read_text(p), path=p)
