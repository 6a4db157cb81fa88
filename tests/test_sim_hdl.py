"""HDL in the simulator (seed ch. 5): detector count and spacing, pause gap, exact count.

Truth is the simulator's own record of which site lost its H and when
(``HdlRun.depassivated_at``), independent of the detectors under test.
"""

import math

import numpy as np
import pytest
from _hdl_lines import line, perfect_after, samples_at_rail, spike_changes

from stmid.errors import InputError
from stmid.litho.events import LATTICE_NM, analyze_events
from stmid.litho.online import ExactCount, SpikeCounter
from stmid.litho.program import pause_program
from stmid.reference import pyadkin
from stmid.sim.hdl import HDL_TUNING, HdlSettings, design_ctilde, hdl_loop, simulate_hdl
from stmid.sim.selftune import SelfTuning, ctilde_truth

OFF = HdlSettings(tuning=SelfTuning(enabled=False))

# Thresholds of the self-tuning comparisons (law off against on, same draws). Each states the
# physical claim (a ratio below 1, a difference of one sign) and sits 4 standard deviations of
# its seed-to-seed spread beyond the mean over seeds 1-16 (1-12 for the 48-line runs), as
# scripts/hdl_selftune_spread.py prints them (rounded outwards), so they hold for any seed,
# not just above seed 1's output;
# for a normal statistic a 4-sd band is crossed by chance once in ~30000 seeds.
# PI designed at the writing junction, 8 lines x 40 dimers (1.2 eV | 1.4 eV drop):
#   width ratio on/off      mean 0.902 | 0.897, sd 0.013 | 0.014 -> < 0.955 (max seen 0.921)
#   onset difference (Np)   mean 0.049 | 0.064, sd 0.0055 | 0.0072 -> > 0.025
#   rise difference (Np)    mean -0.033 | -0.049, sd 0.0038 | 0.0060 -> < -0.015
#   peak difference (Np)    mean 0.016 | 0.015, sd 0.0021 | 0.0026 -> > 0 (5.8 sd below)
#   saturations on - off    mean 0.06 | 0.69, sd 1.0 | 2.4 -> |diff| <= 4 | 10
MATCHED_WIDTH_RATIO_MAX = 0.955
MATCHED_ONSET_CHANGE_MIN_NP = 0.025
MATCHED_RISE_CHANGE_MAX_NP = -0.015
MATCHED_SATURATION_DIFF_MAX = {1.2: 4, 1.4: 10}
# PI designed at 6 eV, written at 4 eV, 24 lines x 40 dimers, 1.4 eV drop:
#   width ratio mean 0.844 sd 0.0071 -> < 0.875; saturation episodes ratio mean 0.787 sd 0.040
#   -> <= 0.95 (max seen 0.858: the former 0.85 failed seed 4); samples at the rail ratio mean
#   0.681 sd 0.028 -> <= 0.795
ELSEWHERE_WIDTH_RATIO_MAX = 0.875
ELSEWHERE_SATURATION_RATIO_MAX = 0.95
ELSEWHERE_RAIL_RATIO_MAX = 0.795
# True-LBH factor imposed at once / 12 samples late, 48 lines x 40 dimers, 1.4 eV: instant/off
#   mean 0.769 sd 0.039 -> <= 0.925; late/off mean 0.967 sd 0.024 -> >= 0.87 (seeds 1-12)
INSTANT_SATURATION_RATIO_MAX = 0.925
LATE_SATURATION_RATIO_MIN = 0.87
# A dimer or two more or fewer on 320 or 960 sites (a site skipped after a saturated spike):
# measured on - off between -1 and +1 over seeds 1-16.
COUNT_SLACK = 2


@pytest.fixture(scope="module")
def loop():
    return hdl_loop(pyadkin())


def test_line_count_and_spacing(loop):
    # 20 independent 30-dimer lines (own noise, thresholds and drops); measured: 20 of 20 pass
    run = simulate_hdl(loop, duration_s=30 * OFF.dimer_time_s, settings=OFF, n_lanes=20, seed=11)
    passed = 0
    for lane in range(20):
        true = int(run.count[lane])
        assert true >= 28  # of 30 sites
        res = analyze_events(run.t_s, run.y[:, lane], fs_hz=loop.fs_hz, speed_nm_s=OFF.speed_nm_s)
        spacing = res.summary()["spacing_nm_mean"]
        passed += abs(res.count - true) <= 1 and abs(spacing / LATTICE_NM - 1) <= 0.03
        if lane == 0:
            # detected times lag the true depassivations by the pre-amplifier (0.14 ms time
            # constant) and the rise to the detector's onset: within 0.5 ms (a tenth of the spacing)
            t_true = run.depassivation_times_s(0)
            t_det = np.array([s.t_s for s in res.spikes])
            assert np.max(np.min(np.abs(t_det[:, None] - t_true[None, :]), axis=1)) < 5e-4
    assert passed >= 19


def test_truth_record_lists_the_bare_sites_in_time_order(loop):
    # independent of HdlRun.truth: a plain walk over the per-site record, and the physics of a bare
    # site: the H leaves within reach (0.1 nm) of the site's centre, and at the site's far edge, half
    # way to the next centre, the LBH under the tip is at least half that site's drop below phi_H
    # (linear between centres; drop 1.2 eV with sd 0.15 eV, so half of it, mean 0.6 eV and sd 0.075 eV,
    # exceeds 0.4 eV by 2.7 sd: 0.4 % of bare sites fall short; seed 5 draws drops of 1.00-1.37 eV)
    run = simulate_hdl(loop, duration_s=6 * OFF.dimer_time_s, settings=OFF, seed=5)
    events = sorted((int(at), site) for site, at in enumerate(run.depassivated_at[0]) if at >= 0)
    truth = run.truth(0)
    assert truth["sites"] == [site for _, site in events] and truth["count"] == len(events) >= 5
    assert truth["times_s"] == [k * loop.ts_s for k, _ in events]
    assert truth["n_sites"] == 6 and truth["seed"] == 5 and truth["selftune"] == "off"
    checked = 0
    for k, site in events:
        assert abs(run.x_nm[k] - (site + 0.5) * OFF.lattice_nm) <= OFF.reach_nm + 1e-12
        edge = np.flatnonzero(run.x_nm < (site + 1) * OFF.lattice_nm)[-1]
        if edge > k and edge < run.t_s.size - 1:
            assert run.phi_ev[edge, 0] < loop.junction.phi_ev - 0.4
            checked += 1
    assert checked >= len(events) - 1  # all but a site the run ends on


def test_pause_gap(loop):
    start, hold, v = 0.04, 0.03, OFF.speed_nm_s
    prog = pause_program(fs_hz=loop.fs_hz, start_s=start, hold_s=hold, slope_per_s=300.0, after_s=0.04)
    run = simulate_hdl(loop, duration_s=prog.t_s.size / loop.fs_hz, settings=OFF, setpoint_factor=prog.factor,
                       n_lanes=20, seed=3)
    low = prog.factor <= 0.1 + 1e-12
    t_low0, t_low1 = prog.t_s[low][0], prog.t_s[low][-1]
    for lane in range(20):
        t = run.depassivation_times_s(lane)
        assert not np.any((t > t_low0 + 1e-3) & (t <= t_low1))  # none once the current has fallen (1 ms)
        before, after = t[t <= t_low0 + 1e-3], t[t > t_low1]
        assert before.size >= 6 and after.size >= 6  # writing resumes after the ramp
        gap_nm = (after[0] - before[-1]) * v - LATTICE_NM  # unwritten length between the two spikes
        # measured: 0.00-0.08 nm longer than hold x speed (the ramp to the threshold)
        assert gap_nm == pytest.approx(hold * v, abs=LATTICE_NM)


def test_exact_count_three(loop):
    run = simulate_hdl(loop, duration_s=0.045, settings=OFF, n_lanes=100, procedure=ExactCount(n_dimers=3),
                       seed=7, on_crash="record")
    assert np.all(run.crash_index < 0)
    assert int(np.sum(run.count == 3)) >= 95


def test_spike_counter_hysteresis():
    c = SpikeCounter(n_lanes=1, on_nepers=0.5, off_nepers=0.2, refractory_samples=2)
    e = [0, 0.6, 0.7, 0.4, 0.6, 0.1, 0.1, 0.6, 0.0]  # one spike with a bump, then a second spike
    hits = [bool(c.update([x])[0]) for x in e]
    assert hits == [False, True, False, False, False, False, False, True, False]
    assert int(c.count[0]) == 2


@pytest.mark.parametrize(
    "kwargs, match",
    [
        ({"n_dimers": 0}, r"the number of dimers to write must be an integer >= 1, got 0 \(expected the exact count N \(CLI: --exact-count N\)\)"),
        ({"slope_per_s": 0.0}, r"ramp slope must be finite and > 0, got 0\.0"),
        ({"low": 1.0}, r"low level must lie in \(0, 1\), got 1\.0"),
    ],
)
def test_exact_count_bad_input(kwargs, match):
    with pytest.raises(InputError, match=match):
        ExactCount(**kwargs)


def test_bad_program(loop):
    with pytest.raises(InputError, match="shape"):
        simulate_hdl(loop, duration_s=0.01, settings=OFF, setpoint_factor=np.ones(3))


def _line(loop, *, on, drop_ev, seed=1, lanes=8):
    """:func:`_hdl_lines.line` with the detector's count within 1 of the truth in every lane:
    the run, mean half-height width (s), saturations."""
    run, width_s, sats, detected = line(loop, on=on, drop_ev=drop_ev, seed=seed, lanes=lanes)
    assert np.all(np.abs(detected - run.count) <= 1)
    return run, width_s, sats


@pytest.fixture(scope="module")
def lines(loop):
    cache = {}

    def get(on, drop_ev):
        if (on, drop_ev) not in cache:
            cache[on, drop_ev] = _line(loop, on=on, drop_ev=drop_ev)
        return cache[on, drop_ev]

    return get


@pytest.mark.parametrize("drop_ev", [1.2, 1.4])
def test_selftune_matched_pi_shortens_spikes_but_not_saturations(lines, drop_ev):
    # Same seeded lines (noise, thresholds, drops identical), law off and on (HDL_TUNING).
    # Measured, seed 1: mean half-height width 1.248 -> 1.141 ms (1.2 eV), 1.260 -> 1.135 ms
    # (1.4 eV); saturation episodes 6 -> 5 and 30 -> 29. Seeds 1-16 together: 56 -> 57 episodes
    # (1.2 eV) and 540 -> 551 (1.4 eV): the law does NOT reduce saturations here (docs/hdl.md).
    # Thresholds: module constants (4 sd of the seed-to-seed spread beyond the 16-seed mean).
    (off, w_off, n_off), (on, w_on, n_on) = lines(False, drop_ev), lines(True, drop_ev)
    assert int(on.count.sum()) >= int(off.count.sum()) - COUNT_SLACK
    assert np.nanmedian(on.gain_factor[2000:]) > 1.0  # the lowered LBH raises the gains
    assert w_on < MATCHED_WIDTH_RATIO_MAX * w_off  # shorter spikes
    # equal within the count's noise; at 8 lines this band only excludes a large change, the
    # 16-seed sums above are the evidence that there is none
    assert abs(n_on - n_off) <= MATCHED_SATURATION_DIFF_MAX[drop_ev]
    # Why, spike by spike (the 320 depassivations of both runs, paired by site): with the higher
    # gain the loop holds the current nearer the set-point as the LBH recovers between dimers, so
    # the H leaves from a higher onset; the rise above the onset is smaller, but the peak, which
    # is what meets the rail, is not lower. Measured (nepers) onset -0.394 -> -0.352, rise
    # 1.658 -> 1.627, peak 1.263 -> 1.275 (1.2 eV); -0.474 -> -0.414, 2.014 -> 1.965,
    # 1.539 -> 1.551 (1.4 eV); seeds 2-3 the same signs.
    onset, rise, peak = spike_changes(off, on)
    assert onset > MATCHED_ONSET_CHANGE_MIN_NP
    assert rise < MATCHED_RISE_CHANGE_MAX_NP
    assert peak > 0.0


def test_design_barrier_scales_the_loop_and_ctilde_d():
    # A PI designed at 6 eV writing at 4 eV: the plant's gain is sqrt(4/6) of the model's (eq. 3.16)
    # and C~_d is the C~ a loop at the 6 eV junction reads (independent loop, no scaling formula).
    model = pyadkin()
    tuned_elsewhere = hdl_loop(model, design_phi_ev=6.0)
    at_design = hdl_loop(model, phi_ev=6.0)
    f = np.array([10.0, 4000.0])
    np.testing.assert_allclose(
        np.abs(tuned_elsewhere.plant_discrete_response(f)),
        math.sqrt(4.0 / 6.0) * np.abs(at_design.plant_discrete_response(f)), rtol=1e-12)
    np.testing.assert_allclose(design_ctilde(tuned_elsewhere, 4000.0), ctilde_truth(at_design, 4000.0), rtol=1e-12)
    np.testing.assert_allclose(design_ctilde(hdl_loop(model), 4000.0), ctilde_truth(hdl_loop(model), 4000.0),
                               rtol=1e-12)


def test_selftune_cuts_saturations_when_the_pi_was_tuned_elsewhere():
    # A case the seed's set-up allows (§5.4): the fixed gains and C~_d come from elsewhere (e.g. imaging,
    # before the switch to +4 V; the LBH moves with bias, Fig. 4.7), here where the LBH was 6 eV, and the
    # W-H junction being written has 4 eV. Off, the loop gain is sqrt(4/6) = 0.82 of the design;
    # on, the law restores it (factor >= sqrt(6/4) = 1.22 over intact W-H, more over the written
    # sites). 24 lines x 40 dimers, 1.4 eV drop, same draws. Measured, seed 1: saturation episodes
    # 127 -> 98, samples at the rail 1477 -> 988, half-height width 1.368 -> 1.157 ms; seeds 1-12
    # of 8 lines: 549 -> 435 episodes, fewer in 12 of 12 (docs/hdl.md). With the PI tuned at the
    # writing junction the counts are equal (test above).
    loop6 = hdl_loop(pyadkin(), design_phi_ev=6.0)
    (off, w_off, n_off), (on, w_on, n_on) = (_line(loop6, on=x, drop_ev=1.4, lanes=24) for x in (False, True))
    rail_off, rail_on = samples_at_rail(off), samples_at_rail(on)
    np.testing.assert_allclose(on.factor_limits, (math.sqrt(1.5), 4.0 * math.sqrt(1.5)), rtol=1e-12)
    hold = round(HDL_TUNING.hold_s * loop6.fs_hz)
    assert np.nanmin(on.gain_factor[hold + 1:]) >= math.sqrt(1.5) * (1 - 1e-12)
    # thresholds: module constants (4 sd of the seed-to-seed spread beyond the 16-seed mean)
    assert int(on.count.sum()) >= int(off.count.sum()) - COUNT_SLACK
    assert w_on < ELSEWHERE_WIDTH_RATIO_MAX * w_off  # measured 0.846
    assert n_on <= ELSEWHERE_SATURATION_RATIO_MAX * n_off  # measured 0.772
    assert rail_on <= ELSEWHERE_RAIL_RATIO_MAX * rail_off  # measured 0.669


def test_only_an_instant_lbh_estimate_would_cut_saturations(loop, monkeypatch):
    # The best (4.16) can do: the factor sqrt(phi_H / phi) from the true LBH under the tip
    # (C~ proportional to sqrt(phi), eq. 4.15), imposed with a latency of 0 or 12 samples
    # (0.24 ms, one period of the 4 kHz dither, the least a C~ estimate needs to see the change).
    # The spike peaks 0.26 ms after the H leaves. 48 lines x 40 dimers at 1.4 eV, law off, same
    # draws (48 lanes cost about what 8 do; 8 lines scatter too much: instant/off 0.68-0.92 over
    # seeds 1-16). Seeds 1-12 (scripts/hdl_selftune_spread.py --cases instant):
    # instant/off mean 0.769 sd 0.039, late/off mean 0.967 sd 0.024; seed 1: 219 off, 171
    # instant, 209 late. Thresholds 4 sd beyond the means: instant <= 0.925 off (fewer), late
    # >= 0.87 off (most of the cut lost); an instant estimate that did not help, or a latency
    # that did not matter, fails one of them.
    import stmid.sim.hdl as hdl

    lanes = 48
    step = hdl.run_tuned_block
    _, _, n_off = _line(loop, on=False, drop_ev=1.4, lanes=lanes)
    sats = {}
    for delay in (0, 12):
        monkeypatch.setattr(hdl, "run_tuned_block", perfect_after(step, delay))
        _, _, sats[delay] = _line(loop, on=False, drop_ev=1.4, lanes=lanes)
    assert sats[0] <= INSTANT_SATURATION_RATIO_MAX * n_off
    assert sats[12] >= LATE_SATURATION_RATIO_MIN * n_off


def test_crash_floor():
    from stmid.errors import TipCrash
    from stmid.sim.junction import Junction
    from stmid.sim.loop import StmLoop

    # a floor 0.01 Å below the 7 Å set-point gap: the noise alone crosses it within a few samples
    tight = StmLoop.from_model(pyadkin(), phi_nominal_ev=4.0,
                               junction=Junction(phi_ev=4.0, bias_v=4.0, current_setpoint_a=1.5e-9, crash_gap_a=6.99))
    with pytest.raises(TipCrash, match="6.99 Å floor"):
        simulate_hdl(tight, duration_s=0.01, settings=OFF, seed=1)
    run = simulate_hdl(tight, duration_s=0.01, settings=OFF, n_lanes=2, seed=1, on_crash="record")
    k = int(run.crash_index[0])
    assert 0 <= k < 50 and np.all(np.isnan(run.y[k:, 0])) and np.all(np.isfinite(run.y[:k, 0]))
