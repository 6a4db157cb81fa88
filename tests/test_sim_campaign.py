"""Simulated campaigns written to disk and read back (SPEC §7)."""

from __future__ import annotations

import numpy as np
import pytest

from stmid.errors import TipCrash
from stmid.io.campaign import load_campaign
from stmid.io.read import read_frf
from stmid.reference import pyadkin
from stmid.sim.campaign import simulate_campaign
from stmid.sim.loop import StmLoop
from stmid.sim.plan import Band, SweepPlan


@pytest.fixture(scope="module")
def pyadkin_campaign(tmp_path_factory):
    out = tmp_path_factory.mktemp("sim") / "pyadkin"
    res = simulate_campaign(out, scanner="pyadkin", seed=11)
    return out, res


def test_campaign_reads_back_unchanged(pyadkin_campaign):
    out, res = pyadkin_campaign
    camp = load_campaign(out)
    assert camp.fs_hz == 50_000.0
    assert camp.n_averages == res.averages == 8
    assert camp.hold.enabled is False and camp.hold.extra_delay_samples == 0
    loop = StmLoop.from_model(pyadkin())
    assert camp.declared_pi.ki == pytest.approx(loop.pi.ki, rel=1e-15)
    assert camp.meta["simulated_time_s"] == pytest.approx(res.simulated_time_s, rel=1e-15)
    for key in ("r2y", "r2w", "u2y", "u2w"):
        fr = read_frf(out / f"{key}.csv")
        np.testing.assert_allclose(fr.f_hz, res.frfs[key].f_hz, rtol=1e-10)
        np.testing.assert_allclose(fr.h, res.frfs[key].h, rtol=1e-8)
        np.testing.assert_allclose(fr.coherence, res.frfs[key].coherence, rtol=0, atol=1e-10)


def test_joint_division_reproduces_the_model(pyadkin_campaign):
    """G1 = u2y/u2w computed here from the written files against the truth.

    The default campaign is recorded as an analyzer would (D/A output and
    pre-amplifier output), so G1 is G itself ([zoh] disabled). Above 40 Hz
    it equals G of eq. (3.14) within the reported noise (rms z-score < 2;
    below 40 Hz the default 0.002 Å/s drift biases w by up to 1 %, the same
    in every window, as drift does on the instrument: the seed masks
    < 40 Hz); median error < 1 %, 90th percentile < 5 %."""
    out, _ = pyadkin_campaign
    u2y, u2w = read_frf(out / "u2y.csv"), read_frf(out / "u2w.csv")
    f = u2y.f_hz
    g1 = u2y.h / u2w.h
    truth = pyadkin().response(f).h
    camp = load_campaign(out)
    assert camp.hold.enabled is False
    est = camp.plant()
    np.testing.assert_allclose(est.g1.h, g1, rtol=1e-9)  # the workbench's division agrees
    zscore = np.abs(g1 - truth) / np.sqrt(est.g1.variance)
    assert np.sqrt(np.mean(zscore[f > 40.0] ** 2)) < 2.0
    rel = np.abs(g1 / truth - 1)
    assert np.median(rel) < 0.01
    assert np.quantile(rel, 0.9) < 0.05


def test_digital_recording_gives_g_d(tmp_path):
    """Recording the controller's sequences: u2y/u2w = G_d (exact ZOH
    discretisation, ~ z G), and the campaign enables the hold."""
    plan = SweepPlan((Band(f_start_hz=500.0, f_stop_hz=12000.0, points=6, amplitude_r=0.05, amplitude_u=2e-5,
                           periods=20),), averages=6)
    simulate_campaign(tmp_path / "d", scanner="pyadkin", plan=plan, record="digital", seed=2)
    camp = load_campaign(tmp_path / "d")
    assert camp.hold.enabled is True
    g1 = camp.u2y.h / camp.u2w.h
    gd = StmLoop.from_model(pyadkin()).plant_discrete_response(camp.u2y.f_hz)
    est = camp.plant()  # divides by z: compare on that scale with its variance
    sd = np.sqrt(est.g1.variance) * np.abs(g1 / est.g1.h)
    assert np.all(np.abs(g1 - gd) < 5 * sd + 1e-3 * np.abs(gd)), (np.abs(g1 - gd) / sd)


def test_simulated_time_is_the_plan_duration(tmp_path):
    """[experiment] simulated_time_s = settling + windows of every point, settling once per
    point even where a point's windows run as several jobs. By hand, per sweep (r and u):
    1 kHz, 10 periods, 5 settling periods: 0.005 + 4 x 0.01 s; 20 Hz, 3 periods, 2 settling
    periods (0.1 s > settle_min_s): 0.1 + 4 x 0.15 s; both sweeps: 2 x 0.745 = 1.49 s (counting
    the settling again in each job of the split 20 Hz point would give more)."""
    bands = (
        Band(f_start_hz=1000.0, f_stop_hz=1000.0, points=1, amplitude_r=0.05, amplitude_u=2e-5, periods=10,
             settle_periods=5.0, settle_min_s=0.0),
        Band(f_start_hz=20.0, f_stop_hz=20.0, points=1, amplitude_r=0.05, amplitude_u=2e-4, periods=3,
             settle_periods=2.0, settle_min_s=0.05),
    )
    res = simulate_campaign(tmp_path / "c", scanner="pyadkin", plan=SweepPlan(bands, averages=4), seed=1)
    assert any(j.block0 > 0 for j in res.jobs)  # the 20 Hz point is split: the case the rule is about
    assert res.simulated_time_s == pytest.approx(1.49, rel=1e-12)


def test_crash_writes_nothing(tmp_path):
    plan = SweepPlan(
        (Band(f_start_hz=8200.0, f_stop_hz=8200.0, points=1, amplitude_r=0.05, amplitude_u=0.05, periods=20),),
        averages=2,
    )
    fresh = tmp_path / "new"
    with pytest.raises(TipCrash):
        simulate_campaign(fresh, scanner="pyadkin", plan=plan)
    assert not fresh.exists()
    old = tmp_path / "old"
    old.mkdir()
    (old / "campaign.toml").write_text("keep me\n")
    with pytest.raises(TipCrash):
        simulate_campaign(old, scanner="pyadkin", plan=plan)
    assert sorted(p.name for p in old.iterdir()) == ["campaign.toml"]
    assert (old / "campaign.toml").read_text() == "keep me\n"


def test_too_large_amplitude_is_flagged_as_g1_not_g2(tmp_path):
    """At 2 mV on the command (gap excursion ~1 Np at
    1-3 kHz) the junction is nonlinear; r and u sweeps see it differently, so
    the workbench's G1/G2 comparison flags every point (z > 3), while at
    20 uV all points agree."""
    from stmid.quality import agreement

    out = {}
    for a_u in (2e-5, 2e-3):
        plan = SweepPlan((Band(f_start_hz=1000.0, f_stop_hz=3000.0, points=8, amplitude_r=0.05, amplitude_u=a_u,
                               periods=20),), averages=8)
        simulate_campaign(tmp_path / str(a_u), scanner="pyadkin", plan=plan, seed=1)
        out[a_u] = agreement(load_campaign(tmp_path / str(a_u)).plant())
    assert out[2e-5].n_beyond == 0 and out[2e-5].median_db < 0.1  # noise level: 0.04 dB
    assert out[2e-3].n_beyond == 8 and out[2e-3].median_db > 1.0


@pytest.mark.parametrize("dialect", [{"x": "german"}, {"u": "excel"}])
def test_unknown_dialect_is_an_input_error(tmp_path, dialect):
    from stmid.errors import InputError

    plan = SweepPlan((Band(f_start_hz=500.0, f_stop_hz=600.0, points=2, amplitude_r=0.05, amplitude_u=2e-5),),
                     averages=2)
    with pytest.raises(InputError, match="dialect for sweep"):
        simulate_campaign(tmp_path / "c", scanner="pyadkin", plan=plan, dialect=dialect)
    assert not (tmp_path / "c").exists()
