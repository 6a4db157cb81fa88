"""Nanonis-layout test files built from a known response (helper of the tests).

The header is the real ``i_v.dat`` header (tests/data/real/nanonis/, MIT,
Angelo Peronio) with ``Experiment`` and ``Lock-in>Amplitude`` replaced, so the
files carry every key a real export has; numbers are written in Nanonis's
engineering notation (``-10.0117E-12``) with 14 significant digits.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from pathlib import Path

import numpy as np

REAL = Path(__file__).parent / "data" / "real" / "nanonis"


def eng(x: float) -> str:
    """``x`` as Nanonis writes numbers (mantissa in [1, 1000), exponent a multiple of 3)."""
    if math.isnan(x):
        return "NaN"
    if x == 0 or math.isinf(x):
        return "0E+0" if x == 0 else ("Inf" if x > 0 else "-Inf")
    e = int(math.floor(math.log10(abs(x)) / 3) * 3)
    m = x / 10.0**e
    if abs(m) >= 1000:  # rounding at the edge
        e += 3
        m /= 1000
    return f"{m:.14g}E{e:+d}"


def real_header(*, replace: Mapping[str, str]) -> list[str]:
    """The header lines of the real i_v.dat with some values replaced (keys must exist)."""
    lines = (REAL / "i_v.dat").read_text(encoding="latin-1").splitlines()
    head = lines[: lines.index("[DATA]") - 1]
    out, seen = [], set()
    for line in head:
        key = line.split("\t")[0]
        if key in replace:
            line = f"{key}\t{replace[key]}\t"
            seen.add(key)
        out.append(line)
    missing = set(replace) - seen
    assert not missing, missing
    return out


def write_nanonis(path: Path, header: Sequence[str], columns: Mapping[str, np.ndarray]) -> Path:
    """A ``.dat`` file: header lines, blank line, ``[DATA]``, names, tab-separated rows."""
    names = list(columns)
    cols = [np.asarray(columns[n], float) for n in names]
    rows = ["\t".join(eng(float(c[k])) for c in cols) for k in range(cols[0].size)]
    path.write_text("\n".join([*header, "", "[DATA]", "\t".join(names), *rows]) + "\n", encoding="latin-1")
    return path


def resonance(f_hz: np.ndarray, *, k: float, f0_hz: float, q: float, delay_s: float = 0.0) -> np.ndarray:
    """``k / (1 - (f/f0)^2 + j f/(Q f0)) exp(-j 2 pi f delay)``: the known response."""
    x = f_hz / f0_hz
    return k / (1 - x**2 + 1j * x / q) * np.exp(-2j * np.pi * f_hz * delay_s)
