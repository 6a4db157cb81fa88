#!/usr/bin/env python3
"""Generate the example campaigns in data/ with the time-domain simulator (SPEC §6).

For each reference scanner of SPEC §3 (Lyding, Pyadkin, Omicron) this runs
:func:`stmid.simulate_campaign` -- the nonlinear STM loop (junction,
pre-amplifier with noise and saturation, 20-bit A/D, digital PI at 50 kHz,
drift) under the scanner's default swept-sine plan, lock-in over whole
periods, 8 averages per point -- with noise seed ``SEED`` and writes
``data/<scanner>/`` exactly as

    stmid simulate --scanner <scanner> --seed 7 --out data/<scanner> [--dialect ...]

does (``campaign.toml``, the four FRFs, ``plan.toml``, ``truth_model.json``).
The runs are deterministic for a seed; the files agree with a fresh run to
rounding (``tests/test_example_data.py`` checks it for Pyadkin).

Each scanner's files are written in a different analyzer style (readers are
never keyed to file names):

* Lyding: ``setup-block`` (comma CSV, measurement-setup preamble);
* Pyadkin: r sweep ``setup-block``, u sweep ``german`` (semicolons, decimal
  commas, German column names);
* Omicron: ``tab-reim-khz`` (tab-separated real/imag, frequency in kHz).

Usage: ``python scripts/make_example_data.py [OUT_DIR]`` (default ``data``).
"""

from __future__ import annotations

import sys
from pathlib import Path

from stmid.sim.campaign import simulate_campaign

SEED = 7
DIALECTS = {
    "lyding": {"r": "setup-block", "u": "setup-block"},
    "pyadkin": {"r": "setup-block", "u": "german"},
    "omicron": {"r": "tab-reim-khz", "u": "tab-reim-khz"},
}


def main(argv: list[str]) -> int:
    root = Path(argv[1]) if len(argv) > 1 else Path(__file__).resolve().parents[1] / "data"
    for name, dialects in DIALECTS.items():
        res = simulate_campaign(root / name, scanner=name, seed=SEED, dialect=dialects)
        print(
            f"{name}: {len(res.frfs['u2y'])} points, {res.simulated_time_s:.1f} s of experiment "
            f"in {res.wall_time_s:.1f} s -> {root / name}"
        )
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
