"""stmid's own FRF CSV: the normalised form ``stmid convert`` writes.

Layout (UTF-8, LF line ends)::

    # stmid-frf 1
    # name: "u2y"
    # meta: {"source": "lab/u2y.csv", "trace": "Channel 2"}
    f_hz,re,im,variance,coherence
    100.0,0.51,-0.25,1e-06,0.998
    ...

* Line 1 identifies the format and its version (``1``).
* ``# name:`` and ``# meta:`` hold JSON (a string and an object) on one line;
  meta values that JSON cannot hold are written as their ``str()``.
* The header is ``f_hz,re,im`` followed by ``variance`` and/or ``coherence``
  when the response has them (the complex-value variance ``E|dh|^2`` of
  stmid/frd.py and the magnitude-squared coherence).
* Each value is ``repr(float)``, the shortest text that reads back to the
  same double, so ``f_hz``, ``h``, ``variance``, ``coherence`` and ``name``
  round-trip bit for bit.
"""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Any

import numpy as np

from ..errors import FormatError
from ..frd import FrequencyResponse
from .column_csv import format_columns
from .limits import MAX_JSON_BYTES, check_points, clip, load_json
from .schema import Number, Table, validate
from .table import check_finite, check_frequencies, check_range, complex_from_parts
from .text import split_lines

__all__ = ["MAGIC", "VERSION", "is_frfcsv", "format_frfcsv", "parse_frfcsv"]

#: First line of every stmid FRF CSV, followed by a blank and the version.
MAGIC = "# stmid-frf"
VERSION = 1
_OPTIONAL = ("variance", "coherence")
#: Meta keys stmid itself uses after reading, checked (others are kept as they are).
META_SCHEMA = Table({"coherence_step": Number(1e-300, 1.0)}, open=True)


def is_frfcsv(text: str) -> bool:
    """True when ``text`` starts with the stmid FRF CSV magic line."""
    return text.lstrip("\ufeff").startswith(MAGIC)


def _json_safe(value: Any) -> Any:
    if isinstance(value, dict) or hasattr(value, "items"):
        return {str(k): _json_safe(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_json_safe(v) for v in value]
    if isinstance(value, np.ndarray):
        return _json_safe(value.tolist())
    if isinstance(value, np.generic):
        return value.item()
    if value is None or isinstance(value, (str, int, float, bool)):
        if isinstance(value, float) and not np.isfinite(value):
            return str(value)
        return value
    return str(value)


def _meta_line(meta: Any) -> str:
    """JSON of ``meta`` on one line; a preamble too long for the reader's
    :data:`~stmid.io.limits.MAX_JSON_BYTES` is left out (and said so)."""
    safe = _json_safe(dict(meta))
    text = json.dumps(safe, ensure_ascii=False, allow_nan=False)
    if len(text) > MAX_JSON_BYTES:
        kept = {k: v for k, v in safe.items() if k not in ("preamble", "setup")}
        kept["preamble_omitted"] = "longer than the one-line JSON limit of stmid FRF CSV"
        text = json.dumps(kept, ensure_ascii=False, allow_nan=False)
    return text


def format_frfcsv(fr: FrequencyResponse) -> str:
    """Text of ``fr`` in stmid FRF CSV (see module docstring)."""
    columns = {"f_hz": fr.f_hz, "re": fr.h.real, "im": fr.h.imag}
    columns.update((attr, getattr(fr, attr)) for attr in _OPTIONAL if getattr(fr, attr) is not None)
    comments = (f"{MAGIC.removeprefix('# ')} {VERSION}", "name: " + json.dumps(fr.name, ensure_ascii=False),
                "meta: " + _meta_line(fr.meta))
    return format_columns(columns, comments=comments)


def parse_frfcsv(text: str, *, path: str | os.PathLike[str]) -> FrequencyResponse:
    """Read stmid FRF CSV text written by :func:`format_frfcsv`.

    Raises
    ------
    FormatError
        Wrong version, bad JSON, unknown header, non-numeric or non-finite
        values, bad frequencies, each with its 1-based line.
    """
    p = Path(path)
    lines = split_lines(text.lstrip("\ufeff"))
    first = lines[0].split() if lines else []
    if len(first) != 3 or f"{first[0]} {first[1]}" != MAGIC or first[2] != str(VERSION):
        raise FormatError(
            f"unsupported stmid FRF CSV version line {clip(lines[0], 80)!r}" if lines else "file is empty",
            path=p,
            line=1,
            expected=f"'{MAGIC} {VERSION}'",
        )
    name = ""
    meta: dict[str, Any] = {}
    k = 1
    while k < len(lines) and lines[k].startswith("#"):
        key, sep, value = lines[k][1:].partition(":")
        key = key.strip()
        if sep and key in ("name", "meta"):
            parsed = load_json(value, what=f"JSON after '# {key}:'", path=p, line=k + 1, error=FormatError,
                               syntax=f"bad JSON after '# {key}:'")
            if key == "name" and isinstance(parsed, str):
                name = parsed
            elif key == "meta" and isinstance(parsed, dict):
                try:
                    validate(parsed, META_SCHEMA, path=p, error=FormatError)
                except FormatError as exc:
                    raise FormatError(f"'# meta:' {exc.message}", path=p, line=k + 1, expected=exc.expected) from None
                meta = parsed
            else:
                raise FormatError(
                    f"'# {key}:' holds {type(parsed).__name__}",
                    path=p, line=k + 1,
                    expected="a JSON string" if key == "name" else "a JSON object",
                )
        k += 1
    if k >= len(lines):
        raise FormatError(
            "no header line", path=p, line=k, expected="'f_hz,re,im[,variance][,coherence]'"
        )
    header = [c.strip() for c in lines[k].split(",")]
    extras = header[3:]
    if header[:3] != ["f_hz", "re", "im"] or any(
        c not in _OPTIONAL or extras.count(c) > 1 for c in extras
    ):
        raise FormatError(
            f"unexpected header {clip(lines[k], 120)!r}", path=p, line=k + 1,
            expected="'f_hz,re,im[,variance][,coherence]'",
        )
    header_line = k + 1
    check_points(sum(1 for x in lines[k + 1:] if x.strip()), p, header_line + 1)
    rows: list[list[float]] = []
    linenos: list[int] = []
    for i in range(k + 1, len(lines)):
        if not lines[i].strip():
            continue
        cells = lines[i].split(",")
        if len(cells) != len(header):
            raise FormatError(
                f"found {len(cells)} value(s) where the header has {len(header)}",
                path=p, line=i + 1, expected=",".join(header),
            )
        try:
            if "_" in lines[i]:
                raise ValueError
            rows.append([float(c) for c in cells])
        except ValueError:
            bad = next(c for c in cells if not _is_float(c))
            raise FormatError(
                f"non-numeric cell {clip(bad.strip(), 80)!r}", path=p, line=i + 1, expected="a number"
            ) from None
        linenos.append(i + 1)
    if not rows:
        raise FormatError(
            "header but no data rows after it", path=p, line=header_line,
            expected="rows of numbers below the header",
        )
    v = np.array(rows, dtype=float)
    at = np.array(linenos, dtype=int)
    for j, col in enumerate(header):
        check_finite(v[:, j], at, str(p), col)
    check_frequencies(v[:, 0], at, str(p))
    extra = {c: v[:, 3 + n] for n, c in enumerate(extras)}
    if "origin" not in meta and "source" in meta:
        meta["origin"] = meta["source"]
    meta.update({"source": str(p), "format": "stmid-frf", "header_line": header_line})
    for c, x in extra.items():
        check_range(x, at, str(p), c, 0.0, 1.0 if c == "coherence" else np.inf)
    return FrequencyResponse(
        v[:, 0],
        complex_from_parts(v[:, 1], v[:, 2]),
        extra.get("variance"),
        extra.get("coherence"),
        name=name,
        meta=meta,
    )


def _is_float(cell: str) -> bool:
    if "_" in cell:
        return False
    try:
        float(cell)
    except ValueError:
        return False
    return True
