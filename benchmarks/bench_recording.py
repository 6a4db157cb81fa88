"""Benchmark: reading a long recording (SPEC §7 time-series CSV) with stmid
against pandas and a line-by-line Python reader, on the same file.

Writes a 10 s dithered recording at 50 kHz (500 000 rows of ``t_s, y, w``, as
``stmid litho simulate`` and the recording writers format them) to a
temporary folder, then, in one run, reads it with:

* ``stmid.io.recording.read_recording`` (validation included: header, every
  cell finite, uniform increasing time, each error naming its line);
* ``pandas.read_csv(comment="#")``, the standard C reader, with no checks;
* the line-by-line ``float()`` loop that stmid used before (what a
  straightforward validating reader does).

Prints the best-of-N CPU seconds (``time.process_time``) of each, checks that
all three read the same numbers, and the ratios.

Usage: ``python benchmarks/bench_recording.py [--repeat 3] [--samples 500000]``.
"""

from __future__ import annotations

import argparse
import tempfile
from pathlib import Path

import numpy as np
from _cpu import cpu_min_s

from stmid.io.column_csv import write_columns
from stmid.io.recording import read_recording


def _line_by_line(path: Path) -> dict[str, np.ndarray]:
    """The straightforward validating reader: one ``float()`` per cell, a finite check per row."""
    lines = path.read_text().splitlines()
    k = next(i for i, ln in enumerate(lines) if ln.strip() and not ln.lstrip().startswith("#"))
    header = [c.strip() for c in lines[k].split(",")]
    rows = []
    for ln in lines[k + 1:]:
        raw = ln.strip()
        if not raw or raw.startswith("#"):
            continue
        vals = [float(c) for c in raw.split(",")]
        if not all(np.isfinite(vals)):
            raise ValueError("not finite")
        rows.append(vals)
    data = np.array(rows)
    return {c: data[:, i] for i, c in enumerate(header)}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--samples", type=int, default=500_000)
    args = ap.parse_args()
    import pandas as pd

    fs = 50_000.0
    n = args.samples
    rng = np.random.default_rng(0)
    t = np.arange(n) / fs
    y = 0.4 + 0.008 * np.sin(2 * np.pi * 1000.0 * t) + 1e-4 * rng.normal(size=n)
    w = 1.5e-5 * np.sin(2 * np.pi * 1000.0 * t + 0.3) + 1e-6 * rng.normal(size=n)
    with tempfile.TemporaryDirectory() as d:
        path = Path(d) / "rec.csv"
        write_columns(path, {"t_s": t, "y": y, "w": w}, comments=("benchmark recording, 1 kHz dither",))
        size_mb = path.stat().st_size / 1e6
        ours = cpu_min_s(lambda: read_recording(path), repeat=args.repeat)
        peer = cpu_min_s(lambda: pd.read_csv(path, comment="#"), repeat=args.repeat)
        naive = cpu_min_s(lambda: _line_by_line(path), repeat=args.repeat)
        rec, df, ref = read_recording(path), pd.read_csv(path, comment="#"), _line_by_line(path)
    for name in ("t_s", "y", "w"):
        ours_col = getattr(rec, name)
        if not (np.array_equal(ours_col, df[name].to_numpy()) and np.array_equal(ours_col, ref[name])):
            raise SystemExit(f"the readers disagree on column {name}")
    print(f"recording: {n} rows x 3 columns, {size_mb:.1f} MB; best of {args.repeat}, CPU seconds")
    print(f"  stmid read_recording (validated)   {ours:7.3f}")
    print(f"  pandas.read_csv (no checks)        {peer:7.3f}   stmid / pandas = {ours / peer:.2f}")
    print(f"  line-by-line float() (validated)   {naive:7.3f}   line-by-line / stmid = {naive / ours:.1f}x")


if __name__ == "__main__":
    main()
