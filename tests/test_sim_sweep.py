"""Simulated swept-sine experiment: lock-in, averaging, scheduling, crashes."""

from __future__ import annotations

import numpy as np
import pytest

from stmid.errors import TipCrash
from stmid.reference import pyadkin
from stmid.sim.junction import Adc
from stmid.sim.loop import StmLoop
from stmid.sim.plan import Band, SweepPlan
from stmid.sim.sweep import build_jobs, run_sweep


def _point(f, a_r, a_u, **kw):
    return Band(f_start_hz=f, f_stop_hz=f, points=1, amplitude_r=a_r, amplitude_u=a_u, **kw)


PLAN = SweepPlan(
    (
        _point(20.0, 0.05, 2e-4, periods=3, settle_periods=2.0, settle_min_s=0.05),
        _point(200.0, 0.05, 1e-4, periods=5, settle_min_s=0.05),
        _point(2000.0, 0.05, 2e-5, periods=20, settle_min_s=0.05),
        _point(8250.0, 0.02, 5e-6, periods=20, settle_min_s=0.05),
        _point(12000.0, 0.05, 1e-5, periods=20, settle_min_s=0.05),
    ),
    averages=3,
)


def test_noise_free_sweep_equals_linear_truth():
    """Without noise, drift or quantisation the lock-in over whole periods gives
    the linear closed-loop FRFs (SPEC §2, sampled-data form, analog and
    digital recording) within 0.3 % and 0.2 deg; the 20 Hz point is
    simulated as several runs (split averages)."""
    loop = StmLoop.from_model(pyadkin(), preamp_noise_a_per_rthz=0.0, drift_a_per_s=0.0, adc=Adc(bits=None))
    jobs = build_jobs(PLAN, loop.fs_hz)
    # 20 Hz: 0.1 s settling + 3 windows of 0.15 s is longer than the plan's
    # longest run (0.25 s): simulated as 3 runs of one window each
    assert [j.blocks for j in jobs if j.injection == "r" and j.point == 0] == [1, 1, 1]
    for record in ("analog", "digital"):
        res = run_sweep(loop, PLAN, seed=None, record=record)
        _check_truth(loop, res, record)


def _check_truth(loop, res, record):
    assert res.record == record
    for name, fr in res.frfs.items():
        truth = loop.linear_frfs(fr.f_hz, record=record)[name]
        ratio = fr.h / truth
        np.testing.assert_allclose(np.abs(ratio), 1.0, rtol=0, atol=3e-3, err_msg=name)
        np.testing.assert_allclose(np.degrees(np.angle(ratio)), 0.0, rtol=0, atol=0.2, err_msg=name)
        np.testing.assert_allclose(fr.coherence, 1.0, rtol=0, atol=1e-6)


def test_results_do_not_depend_on_scheduling():
    """Same seed, 1 lane (strictly sequential, per point) vs 8 lanes and other
    block sizes: identical FRFs to 1e-9."""
    loop = StmLoop.from_model(pyadkin())
    plan = SweepPlan(PLAN.bands[1:4], averages=2)
    a = run_sweep(loop, plan, seed=7, max_lanes=1, chunk=512)
    b = run_sweep(loop, plan, seed=7, max_lanes=8, chunk=3000)
    for k in a.frfs:
        np.testing.assert_allclose(a.frfs[k].h, b.frfs[k].h, rtol=1e-9, atol=0)
        np.testing.assert_allclose(a.frfs[k].variance, b.frfs[k].variance, rtol=1e-6, atol=0)
    c = run_sweep(loop, plan, seed=8, max_lanes=8)
    assert not np.allclose(a.frfs["u2y"].h, c.frfs["u2y"].h, rtol=1e-9, atol=0)


def test_reported_variance_matches_the_errors():
    """With pre-amplifier noise (200 fA/sqrt(Hz)) the errors against the linear
    truth are consistent with the reported variance of the mean: the rms of
    |h - truth| / sqrt(variance) over 4 FRFs x 24 points lies in [0.6, 1.6]."""
    loop = StmLoop.from_model(pyadkin(), preamp_noise_a_per_rthz=200e-15, drift_a_per_s=0.0)
    plan = SweepPlan(
        (Band(f_start_hz=300.0, f_stop_hz=3000.0, points=24, amplitude_r=0.05, amplitude_u=3e-5, periods=10,
              settle_min_s=0.03),),
        averages=6,
    )
    res = run_sweep(loop, plan, seed=3)
    z = []
    for name, fr in res.frfs.items():
        truth = loop.linear_frfs(fr.f_hz, record="analog")[name]
        z.append(np.abs(fr.h - truth) ** 2 / fr.variance)
        # coherence and variance describe the same scatter: var ~ |h|^2 (1-g2)/(g2 n) * n/(n-1)
        n = 6
        from_coh = np.abs(fr.h) ** 2 * (1 - fr.coherence) / (fr.coherence * n) * n / (n - 1)
        np.testing.assert_allclose(fr.variance, from_coh, rtol=1e-4)
    rms = float(np.sqrt(np.mean(np.concatenate(z))))
    assert 0.6 < rms < 1.6


def test_earliest_crash_on_the_timeline_is_reported():
    """Two bands would crash during the u sweep; the instrument reaches the
    100 Hz point first, so that one is reported (not the quicker 8.2 kHz one)."""
    loop = StmLoop.from_model(pyadkin())
    plan = SweepPlan(
        (
            _point(100.0, 0.05, 0.05, periods=4, label="low"),
            _point(8200.0, 0.05, 0.05, periods=20, label="resonance"),
        ),
        averages=2,
    )
    jobs = build_jobs(plan, loop.fs_hz)
    u_low = next(j for j in jobs if j.injection == "u" and j.f_hz == 100.0)
    with pytest.raises(TipCrash) as info:
        run_sweep(loop, plan, seed=0)
    err = info.value
    assert "band low" in err.where and "u sweep" in err.where
    assert u_low.t_start_s <= err.t_s < u_low.t_start_s + u_low.n_total / loop.fs_hz
    assert err.gap_a < 2.0
    assert "amplitude_u of band low" in err.why
