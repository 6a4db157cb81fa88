"""HDL in the simulator (seed ch. 5): detector count and spacing, pause gap, exact count.

Truth is the simulator's own record of which site lost its H and when
(``HdlRun.depassivated_at``), independent of the detectors under test.
"""

import numpy as np
import pytest

from stmid.errors import InputError
from stmid.litho.events import LATTICE_NM, analyze_events
from stmid.litho.online import ExactCount, SpikeCounter
from stmid.litho.program import pause_program
from stmid.reference import pyadkin
from stmid.sim.hdl import HdlSettings, hdl_loop, simulate_hdl
from stmid.sim.selftune import SelfTuning

OFF = HdlSettings(tuning=SelfTuning(enabled=False))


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


@pytest.mark.parametrize("kwargs", [{"n_dimers": 0}, {"slope_per_s": 0.0}, {"low": 1.0}])
def test_exact_count_bad_input(kwargs):
    with pytest.raises(InputError):
        ExactCount(**kwargs)


def test_bad_program(loop):
    with pytest.raises(InputError, match="shape"):
        simulate_hdl(loop, duration_s=0.01, settings=OFF, setpoint_factor=np.ones(3))


def test_selftune_shortens_spikes(loop):
    # same seeded lines (noise, thresholds, drops identical), law off and on.
    # Measured: mean half-height width 1.248 ms off, 1.184 ms on (-5 %); saturation episodes
    # 6 off, 5 on — not asserted: with a 1.4 eV drop they are 30 vs 33 (see stmid.sim.hdl).
    widths, written = {}, {}
    for on in (False, True):
        s = HdlSettings(tuning=SelfTuning(enabled=on))
        run = simulate_hdl(loop, duration_s=40 * s.dimer_time_s, settings=s, n_lanes=8, seed=1)
        w = []
        for lane in range(8):
            res = analyze_events(run.t_s, run.y[:, lane], fs_hz=loop.fs_hz, speed_nm_s=s.speed_nm_s,
                                 saturation_y=run.saturation_y)
            assert abs(res.count - int(run.count[lane])) <= 1
            w += [sp.width_s for sp in res.spikes]
        widths[on], written[on] = float(np.mean(w)), int(run.count.sum())
        if on:
            assert np.nanmedian(run.gain_factor[2000:]) > 1.0  # the lowered LBH raises the gains
    assert written[True] >= written[False] - 2
    assert widths[True] < 0.97 * widths[False]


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
