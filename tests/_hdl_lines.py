"""Seeded HDL lines, law off against on, shared by tests/test_sim_hdl.py and
scripts/hdl_selftune_spread.py (which sets the tests' thresholds from their spread
over seeds). Truth is the simulator's own record; the detector is only used for
widths and saturation episodes."""

from __future__ import annotations

import collections
from dataclasses import replace

import numpy as np

from stmid.litho.events import analyze_events
from stmid.sim.hdl import HDL_TUNING, HdlRun, HdlSettings, simulate_hdl
from stmid.sim.loop import StmLoop

#: Samples after a depassivation searched for the spike's peak (1.2 ms at 50 kHz).
PEAK_WINDOW = 60
#: Dimers per line.
DIMERS = 40


def line(loop: StmLoop, *, on: bool, drop_ev: float, seed: int = 1, lanes: int = 8):
    """``lanes`` lines x 40 dimers at ``drop_ev``, law on or off.

    Returns the run, the mean half-height width (s), the saturation episodes and the
    (L,) spike counts the detector found (to compare with ``run.count``).
    """
    s = HdlSettings(tuning=replace(HDL_TUNING, enabled=on), phi_drop_ev=drop_ev)
    run = simulate_hdl(loop, duration_s=DIMERS * s.dimer_time_s, settings=s, n_lanes=lanes, seed=seed)
    widths, sats, detected = [], 0, []
    for lane in range(lanes):
        res = analyze_events(run.t_s, run.y[:, lane], fs_hz=loop.fs_hz, speed_nm_s=s.speed_nm_s,
                             saturation_y=run.saturation_y)
        detected.append(res.count)
        widths += [sp.width_s for sp in res.spikes]
        sats += len(res.saturations)
    return run, float(np.mean(widths)), sats, np.array(detected)


def onset_and_peak(run: HdlRun):
    """(L, S) ``y - ln(R i_d)`` at each depassivation and its peak over the next
    :data:`PEAK_WINDOW` samples (NaN: the site kept its H)."""
    y0 = np.full(run.depassivated_at.shape, np.nan)
    peak = np.full(run.depassivated_at.shape, np.nan)
    for lane, site in zip(*np.nonzero(run.depassivated_at >= 0)):
        k = run.depassivated_at[lane, site]
        y0[lane, site] = run.y[k, lane] - run.log_setpoint
        peak[lane, site] = np.max(run.y[k : k + PEAK_WINDOW, lane]) - run.log_setpoint
    return y0, peak


#: A sample within this of ``saturation_y`` (ln V) is at the rail (round-off of a clipped value).
RAIL_SLACK = 1e-9


def samples_at_rail(run: HdlRun) -> int:
    """Samples of all lanes at the rail of ``y``."""
    return int(np.sum(run.y >= run.saturation_y - RAIL_SLACK))


def spike_changes(off: HdlRun, on: HdlRun) -> tuple[float, float, float]:
    """Law on against off, the depassivations paired by site (:func:`onset_and_peak`):
    the mean changes (nepers) of the onset, of the rise above it, and of the peak."""
    (y0_off, pk_off), (y0_on, pk_on) = onset_and_peak(off), onset_and_peak(on)
    return (float(np.nanmean(y0_on - y0_off)), float(np.nanmean((pk_on - y0_on) - (pk_off - y0_off))),
            float(np.nanmean(pk_on - pk_off)))


def perfect_after(step, delay: int):
    """A ``run_tuned_block`` wrapping ``step`` that imposes the gain factor ``sqrt(phi_H / phi)``
    of the true LBH under the tip (C~ proportional to sqrt(phi), eq. 4.15) ``delay`` samples
    late (1 before that)."""
    past: collections.deque = collections.deque(maxlen=delay + 1)

    def perfect(lp, st, **kw):
        past.append(1.0 / kw["k_ratio"][0])
        kw["factor"] = (past[0] if len(past) > delay else np.ones_like(past[-1]))[None, :]
        return step(lp, st, **kw)

    return perfect
