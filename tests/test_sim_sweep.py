"""Simulated swept-sine experiment: lock-in, averaging, scheduling, crashes."""

from __future__ import annotations

import numpy as np
import pytest

from stmid.errors import TipCrash
from stmid.frd import variance_from_coherence
from stmid.loop import Campaign, Hold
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
    """Same seed, one run per batch vs one large batch: identical FRFs to
    1e-9; another seed differs."""
    loop = StmLoop.from_model(pyadkin())
    plan = SweepPlan(PLAN.bands[1:4], averages=2)
    a = run_sweep(loop, plan, seed=7, batch_samples=1)
    b = run_sweep(loop, plan, seed=7, batch_samples=10**7)
    for k in a.frfs:
        np.testing.assert_allclose(a.frfs[k].h, b.frfs[k].h, rtol=1e-9, atol=0)
        np.testing.assert_allclose(a.frfs[k].variance, b.frfs[k].variance, rtol=1e-6, atol=0)
    c = run_sweep(loop, plan, seed=8)
    assert not np.allclose(a.frfs["u2y"].h, c.frfs["u2y"].h, rtol=1e-9, atol=0)


def test_sine_fit_basis_recovers_a_sine_on_a_ramp():
    """Closed form: c cos + s sin + offset + ramp over whole periods gives the
    phasor c - j s exactly (rtol 1e-12), for short and long windows; without
    a ramp it is the plain lock-in (2/N) sum x exp(-j arg)."""
    from stmid.sim.sweep import _sine_fit_basis

    for n, periods, n0 in ((40, 4, 0), (1000, 20, 37), (12345, 7, 5)):
        arg = 2 * np.pi * periods / n * (n0 + np.arange(n))
        b = _sine_fit_basis(arg)
        x = 0.3 * np.cos(arg) - 0.7 * np.sin(arg) + 5.0 + 0.01 * np.arange(n)
        p = x @ b
        np.testing.assert_allclose(p[0] + 1j * p[1], 0.3 + 0.7j, rtol=1e-12, atol=0)
        x0 = 0.3 * np.cos(arg) - 0.7 * np.sin(arg) + 5.0
        plain = x0 @ np.exp(-1j * arg) * 2 / n
        q = x0 @ b
        np.testing.assert_allclose(q[0] + 1j * q[1], plain, rtol=1e-12, atol=1e-12)


def test_reported_variance_matches_the_errors():
    """With pre-amplifier noise (200 fA/sqrt(Hz)) the errors against the linear
    truth are consistent with the reported variance of the mean: the rms of
    |h - truth| / sqrt(variance) over 4 FRFs x 24 points is sqrt(10/8) = 1.118
    in expectation (the variance is estimated from 6 averages, so each
    |error|^2 / variance is F(2, 10), of mean 10/8). One sweep's rms scatters
    by 0.094 (seeds 0-11), so 8 sweeps are pooled: sd about 0.033, and
    [1.0, 1.235] is +-3.5 sd -- a variance off by a factor of 2 either way
    (rms 0.79 or 1.58 expected) falls 6 sd or more outside."""
    loop = StmLoop.from_model(pyadkin(), preamp_noise_a_per_rthz=200e-15, drift_a_per_s=0.0)
    plan = SweepPlan(
        (Band(f_start_hz=300.0, f_stop_hz=3000.0, points=24, amplitude_r=0.05, amplitude_u=3e-5, periods=10,
              settle_min_s=0.03),),
        averages=6,
    )
    z = []
    for seed in range(3, 11):
        res = run_sweep(loop, plan, seed=seed)
        for name, fr in res.frfs.items():
            truth = loop.linear_frfs(fr.f_hz, record="analog")[name]
            z.append(np.abs(fr.h - truth) ** 2 / fr.variance)
            # the written coherence gives the variance back by Bendat-Piersol's rule
            np.testing.assert_allclose(fr.variance, variance_from_coherence(fr.h, fr.coherence, 6), rtol=1e-9, atol=0)
    rms = float(np.sqrt(np.mean(np.concatenate(z))))
    assert 1.0 < rms < 1.235
    res = run_sweep(loop, plan, seed=3)
    # G1 = u2y/u2w and G2 = r2y/r2w: the pre-amplifier noise is in the recorded
    # (analog) y, so the division's stated variance matches G's actual error
    # under both noise models (an analog y without that noise made G1 and G2
    # 20x more accurate than stated); over seeds 0-11 these rms were 1.07 +- 0.15,
    # so [0.6, 1.6] is about +-3.5 sd
    g = loop.plant_model.response(res.frfs["u2y"].f_hz).h
    for noise in ("independent", "output"):
        est = Campaign(**res.frfs, hold=Hold(loop.fs_hz, enabled=False), noise_model=noise).plant()
        for gi in (est.g1, est.g2):
            rms = float(np.sqrt(np.mean(np.abs(gi.h - g) ** 2 / gi.variance)))
            assert 0.6 < rms < 1.6, (noise, gi.name, rms)


def test_drift_ramp_does_not_leak_into_low_frequencies():
    """0.05 A/s drift (25x the default): w ramps to hold the gap, and a plain
    lock-in over 4 periods at 10-40 Hz would pick the ramp up (rms error 2.3
    sigma); the trend-removing fit keeps the errors at the stated variance
    (rms of |h - truth| / sqrt(variance) over 4 FRFs x 12 points in [0.6, 1.6]:
    over seeds 0-11 it was 1.08 +- 0.15, so that is about +-3.5 sd)."""
    loop = StmLoop.from_model(pyadkin(), preamp_noise_a_per_rthz=200e-15, drift_a_per_s=0.05)
    plan = SweepPlan((Band(f_start_hz=10.0, f_stop_hz=40.0, points=12, amplitude_r=0.05, amplitude_u=2e-4,
                           periods=4, settle_min_s=0.05),), averages=6)
    res = run_sweep(loop, plan, seed=3)
    z = [np.abs(fr.h - loop.linear_frfs(fr.f_hz, record="analog")[k]) ** 2 / fr.variance for k, fr in res.frfs.items()]
    rms = float(np.sqrt(np.mean(np.concatenate(z))))
    assert 0.6 < rms < 1.6


def test_analog_recording_has_no_quantisation():
    """The analyzer records the pre-amplifier output before the A/D: with a
    swing of about one LSB (u = 0.2 uV, 20-bit A/D, no noise) u2y/u2w and
    r2y/r2w still equal G within 1e-4, while the controller's own quantised
    sequences (digital recording) are off by several percent."""
    loop = StmLoop.from_model(pyadkin(), preamp_noise_a_per_rthz=0.0, drift_a_per_s=0.0)
    plan = SweepPlan((_point(2000.0, 1e-3, 2e-7, periods=20, settle_min_s=0.05),
                      _point(12000.0, 1e-3, 2e-7, periods=20, settle_min_s=0.05)), averages=2)
    fr = run_sweep(loop, plan, seed=None).frfs
    g = loop.plant_model.response(fr["u2y"].f_hz).h
    np.testing.assert_allclose(fr["u2y"].h / fr["u2w"].h, g, rtol=1e-4, atol=0)
    np.testing.assert_allclose(fr["r2y"].h / fr["r2w"].h, g, rtol=1e-4, atol=0)
    fd = run_sweep(loop, plan, seed=None, record="digital").frfs
    g_d = loop.plant_discrete_response(fd["u2y"].f_hz)
    assert np.all(np.abs(fd["u2y"].h / fd["u2w"].h / g_d - 1) > 0.02)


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


def test_progress_runs_from_zero_to_one():
    """The progress callback sees 0 before the first batch, then the fraction
    of samples done after each batch, ending at exactly 1."""
    loop = StmLoop.from_model(pyadkin())
    plan = SweepPlan(PLAN.bands[1:4], averages=2)
    seen = []
    res = run_sweep(loop, plan, seed=1, batch_samples=1, progress=seen.append)  # one run per batch
    assert seen[0] == 0.0 and seen[-1] == 1.0 and len(seen) == len(res.jobs) + 1
    assert np.all(np.diff(seen) > 0)
    assert res.samples == sum(j.n_total for j in res.jobs)
