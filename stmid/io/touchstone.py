"""Touchstone ``.sNp`` files (version 1, and version 2 keyword files).

One network parameter is read as a :class:`FrequencyResponse`:
``channel="S21"`` (or ``"21"``, ``"S2,1"``; case-insensitive) picks it. Without
``channel`` a 1-port file gives S11 and a 2-port file gives S21 (the forward
transmission, what a network analyzer "frequency response" means); files with
more ports require ``channel``.

Rules followed (Touchstone 1.1 / 2.0): ``!`` starts a comment anywhere; the
first option line ``# <unit> <parameter> <format> R <z0>`` holds, in any order
and case, the frequency unit (Hz, kHz, MHz, GHz; default GHz), the parameter
(S, Y, Z, H, G; default S), the format (RI, MA, DB; default MA) and the
reference resistance (default 50). A record is the frequency followed by
``N**2`` value pairs and may wrap over lines. Two-port v1 data are ordered
11, 21, 12, 22; larger ones row by row. In 2-port v1 files a line whose
frequency is not above the previous one and that has 5 numbers starts the
noise parameters, which are not read. Angles are in degrees; DB is
``20 log10 |value|``.
"""

from __future__ import annotations

import os
import re
from pathlib import Path

import numpy as np

from ..errors import FormatError
from ..frd import FrequencyResponse
from ..units import mag_from_db, rad_from_deg
from .table import check_finite, check_frequencies
from .text import split_lines

__all__ = ["TOUCHSTONE_SUFFIX", "touchstone_ports", "parse_touchstone"]

#: File suffixes read as Touchstone, any case: .s1p, .s2p, ..., .ts (v2).
TOUCHSTONE_SUFFIX = re.compile(r"\.(?:s(?P<n>\d+)p|ts)$", re.IGNORECASE)

_FREQ_UNITS = {"hz": 1.0, "khz": 1e3, "mhz": 1e6, "ghz": 1e9}
_PARAMS = ("S", "Y", "Z", "H", "G")
_FORMATS = ("RI", "MA", "DB")
_CHANNEL = re.compile(r"^(?P<p>[SYZHG])?\s*(?P<i>\d+)(?:\s*[,_ ]\s*(?P<j>\d+))?$", re.IGNORECASE)


def touchstone_ports(path: str | os.PathLike[str]) -> int | None:
    """Number of ports from a ``.sNp`` suffix, 0 for ``.ts``, None if not Touchstone."""
    m = TOUCHSTONE_SUFFIX.search(os.fspath(path))
    if m is None:
        return None
    return int(m["n"]) if m["n"] else 0


def _option_line(text: str, path: Path, line: int) -> tuple[float, str, str, float]:
    unit, param, fmt, z0 = "ghz", "S", "MA", 50.0
    tokens = text[1:].split()
    k = 0
    while k < len(tokens):
        t = tokens[k]
        u = t.upper()
        if t.lower() in _FREQ_UNITS:
            unit = t.lower()
        elif u in _PARAMS:
            param = u
        elif u in _FORMATS:
            fmt = u
        elif u == "R" and k + 1 < len(tokens):
            try:
                z0 = float(tokens[k + 1])
            except ValueError:
                raise FormatError(
                    f"reference resistance {tokens[k + 1]!r} is not a number",
                    path=path,
                    line=line,
                    expected="'R <ohms>' in the option line",
                ) from None
            k += 1
        else:
            raise FormatError(
                f"unknown option {t!r} in the option line",
                path=path,
                line=line,
                expected="'# <Hz|kHz|MHz|GHz> <S|Y|Z|H|G> <RI|MA|DB> R <z0>'",
            )
        k += 1
    return _FREQ_UNITS[unit], param, fmt, z0


def _channel_index(
    channel: str | None, param: str, n: int, path: Path, line: int
) -> tuple[int, int]:
    if channel is None:
        if n == 1:
            return 0, 0
        if n == 2:
            return 1, 0
        raise FormatError(
            f"{n}-port file: which parameter to read is not defined",
            path=path,
            line=line,
            expected=f"channel= such as '{param}21'",
        )
    m = _CHANNEL.match(channel.strip())
    if m is None:
        raise FormatError(
            f"channel={channel!r} does not name a Touchstone parameter",
            path=path,
            line=line,
            expected=f"e.g. '{param}21' or '{param}11'",
        )
    if m["p"] and m["p"].upper() != param:
        raise FormatError(
            f"channel={channel!r} asks for {m['p'].upper()}-parameters but the file holds "
            f"{param}-parameters",
            path=path,
            line=line,
            expected=f"'{param}ij'",
        )
    if m["j"] is not None:
        i, j = int(m["i"]), int(m["j"])
    elif len(m["i"]) == 2:
        i, j = int(m["i"][0]), int(m["i"][1])
    else:
        i, j = -1, -1
    if not (1 <= i <= n and 1 <= j <= n):
        raise FormatError(
            f"channel={channel!r} is not a parameter of this {n}-port file",
            path=path,
            line=line,
            expected=f"{param}ij with i, j in 1..{n}",
        )
    return i - 1, j - 1


def parse_touchstone(
    text: str, *, path: str | os.PathLike[str], n_ports: int, channel: str | None, name: str
) -> FrequencyResponse:
    """Read one parameter of a Touchstone file.

    Parameters
    ----------
    text
        File content.
    path
        The file (messages and ``meta``).
    n_ports
        Ports from the suffix (``.s2p`` -> 2); 0 for ``.ts`` (then
        ``[Number of Ports]`` must say).
    channel
        Parameter to read, e.g. ``"S21"``; default S11 (1-port) / S21 (2-port).
    name
        Name of the response.

    Returns
    -------
    FrequencyResponse
        ``f_hz`` in Hz and the complex parameter; ``meta`` has ``z0_ohm``,
        ``parameter``, ``data_format`` and ``channel``.
    """
    p = Path(path)
    lines = split_lines(text)
    if not any(x.strip() for x in lines):
        raise FormatError(
            "file is empty", path=p, line=1, expected="a Touchstone option line and data"
        )
    option: tuple[float, str, str, float] | None = None
    option_line = 0
    v2 = False
    in_data = True
    order21 = True
    comments: list[str] = []
    tokens: list[str] = []  # every number of the data lines, in order
    data_lines: list[int] = []  # 1-based line of each data line
    counts: list[int] = []  # how many numbers each data line holds
    for lineno, raw in enumerate(lines, start=1):
        body, _, comment = raw.partition("!")
        if comment.strip():
            comments.append(comment.strip())
        s = body.strip()
        if not s:
            continue
        if s.startswith("#"):
            if option is None:
                option, option_line = _option_line(s, p, lineno), lineno
            continue
        if s.startswith("["):
            key, _, value = s[1:].partition("]")
            key = key.strip().lower()
            value = value.strip()
            if key == "version":
                v2, in_data = True, False
            elif key == "number of ports":
                n_ports = int(value) if value.isdigit() else -1
            elif key == "two-port data order":
                order21 = value.replace(" ", "") != "12_21"
            elif key == "matrix format" and value.lower() != "full":
                raise FormatError(
                    f"matrix format {value!r} is not supported",
                    path=p,
                    line=lineno,
                    expected="[Matrix Format] Full",
                )
            elif key == "network data":
                in_data = True
            elif key in ("noise data", "end"):
                break
            continue
        if not in_data:
            continue
        cells = s.split()
        tokens += cells
        data_lines.append(lineno)
        counts.append(len(cells))
    if option is None:
        raise FormatError(
            "no option line", path=p, line=1, expected="a line '# <unit> <param> <format> R <z0>'"
        )
    scale, param, fmt, z0 = option
    if n_ports < 1:
        raise FormatError(
            "number of ports unknown", path=p, line=option_line,
            expected="a .sNp suffix or '[Number of Ports] N'",
        )
    i, j = _channel_index(channel, param, n_ports, p, option_line)
    if not tokens:
        raise FormatError(
            "option line but no data rows", path=p, line=option_line,
            expected="rows: frequency and value pairs",
        )
    width = 1 + 2 * n_ports * n_ports
    # Two-port v1 (and v2 21_12) order is 11, 21, 12, 22: column-major.
    if n_ports == 2 and order21:
        pair = j * 2 + i
    else:
        pair = i * n_ports + j

    token_line = np.repeat(np.array(data_lines, dtype=int), counts)
    try:
        if "_" in " ".join(tokens):  # float() would accept "1_0"
            raise ValueError
        values = np.array(list(map(float, tokens)), dtype=float)
    except ValueError:
        k = next(k for k, t in enumerate(tokens) if "_" in t or not _is_float(t))
        raise FormatError(
            f"non-numeric value {tokens[k]!r}", path=p, line=int(token_line[k]),
            expected="a number",
        ) from None
    # Cut off v1 two-port noise parameters: a line starting at a record boundary
    # whose frequency does not increase and that holds 5 numbers.
    end = len(tokens)
    if n_ports == 2 and not v2:
        starts = np.cumsum([0] + counts[:-1])
        for start, count in zip(starts.tolist(), counts):
            if start % width or start == 0:
                continue
            if count == 5 and values[start] <= values[start - width]:
                end = start
                break
    if end % width:
        last = int(token_line[end - 1])
        raise FormatError(
            f"incomplete record: {end % width} of {width} numbers",
            path=p,
            line=last,
            expected=f"frequency plus {n_ports * n_ports} value pairs per record",
        )
    rec = values[:end].reshape(-1, width)
    rec_lines = token_line[0:end:width]
    f_raw = rec[:, 0]
    check_finite(f_raw, rec_lines, str(p), "frequency")
    f_hz = f_raw * scale
    check_frequencies(f_hz, rec_lines, str(p))
    a_raw, b_raw = rec[:, 1 + 2 * pair], rec[:, 2 + 2 * pair]
    label = f"{param}{i + 1}{j + 1}"
    check_finite(a_raw, rec_lines, str(p), label)
    check_finite(b_raw, rec_lines, str(p), label)
    if fmt == "RI":
        h = a_raw + 1j * b_raw
    else:
        mag = a_raw if fmt == "MA" else mag_from_db(a_raw)
        h = mag * np.exp(1j * rad_from_deg(b_raw))
    meta = {
        "source": str(p),
        "format": "touchstone",
        "version": 2 if v2 else 1,
        "ports": n_ports,
        "parameter": param,
        "data_format": fmt,
        "z0_ohm": z0,
        "channel": label,
        "comments": tuple(comments),
        "first_data_line": int(rec_lines[0]),
    }
    return FrequencyResponse(f_hz, h, name=name, meta=meta)


def _is_float(token: str) -> bool:
    try:
        float(token)
    except ValueError:
        return False
    return True
