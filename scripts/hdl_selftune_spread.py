"""Seed-to-seed spread of the HDL self-tuning comparisons that tests/test_sim_hdl.py makes.

The tests run one seed; their thresholds are set from the spread printed here
(mean and sample standard deviation over seeds of each statistic, off against on
with the same draws), so that a threshold sits a stated number of standard
deviations from the mean while still stating the physical claim (e.g. a width
ratio below 1: the law shortens the spikes).

    PYTHONPATH=. python scripts/hdl_selftune_spread.py [--seeds 1-16] [--cases matched,elsewhere,instant]

(the tests' numbers: seeds 1-16 for ``matched`` and ``elsewhere``, 1-12 for ``instant``;
about 90 + 40 CPU-s).

Three set-ups (module docstring of stmid.sim.hdl):

* ``matched``: PI designed at the writing junction (4 eV), drops 1.2 and 1.4 eV;
* ``elsewhere``: PI and C~_d designed at 6 eV, written at 4 eV, drop 1.4 eV;
* ``instant``: matched PI, 1.4 eV, law off, with the gain factor imposed from the
  true LBH under the tip, ``sqrt(phi_H / phi)``, at once or 12 samples late.

Per seed it prints the mean half-height width ratio on/off, the saturation
episodes off and on and their ratio, the samples at the rail ratio, and (matched)
the mean onset, rise and peak differences on - off over the depassivations of
both runs (nepers); for ``instant``, the saturation episodes off, instant and late.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

from stmid.reference import pyadkin
from stmid.sim import hdl
from stmid.sim.hdl import hdl_loop

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
from _hdl_lines import DIMERS, perfect_after, samples_at_rail, spike_changes  # the tests' own helpers
from _hdl_lines import line as _line
#: The simulator's own step, which :func:`perfect_after` wraps.
_STEP = hdl.run_tuned_block


def line(loop, *, on: bool, drop_ev: float, seed: int, lanes: int):
    """The run, mean half-height width (s) and saturation episodes of :func:`_hdl_lines.line`."""
    run, width_s, sats, _ = _line(loop, on=on, drop_ev=drop_ev, seed=seed, lanes=lanes)
    return run, width_s, sats


def compare(loop, *, drop_ev: float, seed: int, lanes: int) -> dict[str, float]:
    (off, w_off, n_off), (on, w_on, n_on) = (line(loop, on=x, drop_ev=drop_ev, seed=seed, lanes=lanes)
                                             for x in (False, True))
    rail_off, rail_on = samples_at_rail(off), samples_at_rail(on)
    onset, rise, peak = spike_changes(off, on)
    return {
        "width_ratio": w_on / w_off,
        "sat_off": n_off,
        "sat_on": n_on,
        "sat_ratio": n_on / n_off if n_off else np.nan,
        "rail_ratio": rail_on / rail_off if rail_off else np.nan,
        "count_diff": int(on.count.sum()) - int(off.count.sum()),
        "onset_diff": onset,
        "rise_diff": rise,
        "peak_diff": peak,
    }


def instant(loop, *, seed: int, lanes: int, late: int = 12) -> dict[str, float]:
    """Saturation episodes, 1.4 eV: law off, the true-LBH factor at once and ``late`` samples late."""
    out = {"sat_off": line(loop, on=False, drop_ev=1.4, seed=seed, lanes=lanes)[2]}
    try:
        for key, delay in (("sat_instant", 0), ("sat_late", late)):
            hdl.run_tuned_block = perfect_after(_STEP, delay)
            out[key] = line(loop, on=False, drop_ev=1.4, seed=seed, lanes=lanes)[2]
    finally:
        hdl.run_tuned_block = _STEP
    out["instant_ratio"] = out["sat_instant"] / out["sat_off"]
    out["late_ratio"] = out["sat_late"] / out["sat_off"]
    return out


def seeds_arg(text: str) -> list[int]:
    a, _, b = text.partition("-")
    return list(range(int(a), int(b or a) + 1))


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--seeds", type=seeds_arg, default=seeds_arg("1-16"))
    p.add_argument("--lanes", type=int, default=8, help="lines per run, matched set-up (default 8)")
    p.add_argument("--lanes-elsewhere", type=int, default=24, help="lines per run, PI from 6 eV (default 24)")
    p.add_argument("--lanes-instant", type=int, default=48, help="lines per run, true-LBH factor (default 48)")
    p.add_argument("--cases", default="matched,elsewhere,instant", help="comma-separated (default all three)")
    args = p.parse_args()
    cases = [("matched", hdl_loop(pyadkin()), 1.2, args.lanes), ("matched", hdl_loop(pyadkin()), 1.4, args.lanes),
             ("elsewhere", hdl_loop(pyadkin(), design_phi_ev=6.0), 1.4, args.lanes_elsewhere),
             ("instant", hdl_loop(pyadkin()), 1.4, args.lanes_instant)]
    chosen = args.cases.split(",")
    t0 = time.process_time()
    for name, loop, drop, lanes in cases:
        if name not in chosen:
            continue
        if name == "instant":
            rows = [instant(loop, seed=s, lanes=lanes) for s in args.seeds]
        else:
            rows = [compare(loop, drop_ev=drop, seed=s, lanes=lanes) for s in args.seeds]
        keys = list(rows[0])
        print(f"\n{name}, drop {drop} eV, {lanes} lines x {DIMERS} dimers, seeds {args.seeds[0]}-{args.seeds[-1]}")
        print("seed " + " ".join(f"{k:>11}" for k in keys))
        for s, r in zip(args.seeds, rows):
            print(f"{s:4d} " + " ".join(f"{r[k]:11.4g}" for k in keys))
        vals = {k: np.array([r[k] for r in rows], float) for k in keys}
        print("mean " + " ".join(f"{np.nanmean(vals[k]):11.4g}" for k in keys))
        print("sd   " + " ".join(f"{np.nanstd(vals[k], ddof=1):11.4g}" for k in keys))
        print("min  " + " ".join(f"{np.nanmin(vals[k]):11.4g}" for k in keys))
        print("max  " + " ".join(f"{np.nanmax(vals[k]):11.4g}" for k in keys))
    print(f"\n{time.process_time() - t0:.1f} CPU s")


if __name__ == "__main__":
    main()
