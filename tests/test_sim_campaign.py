"""Simulated campaigns written to disk and read back (SPEC §7, issue 5 item 4-5)."""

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
from stmid.units import TWO_PI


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
    assert camp.hold.enabled and camp.hold.extra_delay_samples == 0
    loop = StmLoop.from_model(pyadkin())
    assert camp.declared_pi.ki == pytest.approx(loop.pi.ki, rel=1e-15)
    assert camp.meta["simulated_time_s"] == pytest.approx(res.simulated_time_s, rel=1e-15)
    for key in ("r2y", "r2w", "u2y", "u2w"):
        fr = read_frf(out / f"{key}.csv")
        np.testing.assert_allclose(fr.f_hz, res.frfs[key].f_hz, rtol=1e-10)
        np.testing.assert_allclose(fr.h, res.frfs[key].h, rtol=1e-8)
        np.testing.assert_allclose(fr.coherence, res.frfs[key].coherence, rtol=0, atol=1e-10)


def test_joint_division_reproduces_the_model(pyadkin_campaign):
    """G1 = u2y/u2w from the written files, divided by z, against the truth:
    above 40 Hz it equals the exact sampled-data plant G_d / z within the
    reported noise (rms z-score < 2; below 40 Hz the default 0.005 Å/s drift
    biases w by up to 2 %, deterministic in every window, as drift does on the
    instrument: the seed masks < 40 Hz), and the model G of eq. (3.14) within 1 % (median)
    and 5 % (90th percentile) up to 12.5 kHz, where aliasing is < 0.2 %."""
    out, _ = pyadkin_campaign
    u2y, u2w = read_frf(out / "u2y.csv"), read_frf(out / "u2w.csv")
    f = u2y.f_hz
    s = 1j * TWO_PI * f
    z = (1 - np.exp(-s / 50e3)) / (s / 50e3)
    g1 = u2y.h / u2w.h / z
    loop = StmLoop.from_model(pyadkin())
    gd_over_z = loop.plant_discrete_response(f) / z
    camp = load_campaign(out)
    g1_var = camp.plant().g1.variance
    zscore = np.abs(g1 - gd_over_z) / np.sqrt(g1_var)
    assert np.sqrt(np.mean(zscore[f > 40.0] ** 2)) < 2.0
    band = f <= 12500.0
    rel = np.abs(g1[band] / pyadkin().response(f[band]).h - 1)
    assert np.median(rel) < 0.01
    assert np.quantile(rel, 0.9) < 0.05
    # the lead's division gives the same G1
    np.testing.assert_allclose(camp.plant().g1.h, g1, rtol=1e-9)


def test_simulated_time_is_the_plan_duration(pyadkin_campaign):
    """[experiment] simulated_time_s = sum over points of settling + windows."""
    _, res = pyadkin_campaign
    expect = sum(j.n_settle for j in res.jobs if j.block0 == 0) + sum(j.blocks * j.n_block for j in res.jobs)
    assert res.simulated_time_s == pytest.approx(expect / 50e3, rel=1e-12)
    assert 30.0 < res.simulated_time_s < 300.0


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
