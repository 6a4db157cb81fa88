"""An Asylum-AFM-tune-layout test file (helper of the tests).

17 tunes side by side, each a triplet ``TuneNNFreq_Towd`` (Hz),
``TuneNNAmpV_Towd`` (V) and ``TuneNNPhase_Towd`` (deg), tab-separated below
one header row, as the tune export names its columns. Each tune is a known
cantilever response ``a / (1 - x^2 + j x / Q)``, ``x = f / f0``, written with
Asylum's convention: the phase rises through the resonance (``-angle``),
with 0.3 % complex noise (seeded) as a real tune has.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

N_TUNES = 17


def tune(k: int) -> tuple[float, float, float]:
    """(f0_hz, Q, amplitude_v) of tune k (1-based)."""
    return 72_000.0 + 150.0 * k, 180.0 + 10.0 * k, 0.05 * (1 + 0.1 * k)


def response(k: int, f_hz: np.ndarray) -> np.ndarray:
    f0, q, a = tune(k)
    x = f_hz / f0
    return a / (1 - x**2 + 1j * x / q)


def grid(k: int, n: int = 160) -> np.ndarray:
    f0, _, _ = tune(k)
    return np.linspace(f0 - 2500.0, f0 + 2500.0, n)


NOISE = 3e-3


def write_tune_file(path: Path, *, seed: int = 0) -> Path:
    rng = np.random.default_rng(seed)
    names, cols = [], []
    for k in range(1, N_TUNES + 1):
        f = grid(k)
        h = response(k, f) * (1 + NOISE * (rng.standard_normal(f.size) + 1j * rng.standard_normal(f.size)))
        names += [f"Tune{k:02d}Freq_Towd", f"Tune{k:02d}AmpV_Towd", f"Tune{k:02d}Phase_Towd"]
        cols += [f, np.abs(h), -np.degrees(np.angle(h))]
    rows = ["\t".join(repr(float(c[i])) for c in cols) for i in range(cols[0].size)]
    path.write_text("\t".join(names) + "\n" + "\n".join(rows) + "\n")
    return path
