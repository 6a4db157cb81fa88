"""Convex robust PI (+ notch) design, verified independently by brute force."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from stmid.cli import main
from stmid.design import DesignWarning, robust_pi_design
from stmid.errors import InputError
from stmid.io import write_frf
from stmid.io.modelfile import write_model
from stmid.pimap import ControllerShape, pi_map, resonance_variants
from stmid.reference import lyding, pyadkin
from test_pimap import truth_grid

TWO_PI = 2 * math.pi


class Loop:
    """Direct evaluation of K = (ki/s + kp) N(s) with a plant on a dense grid."""

    def __init__(self, model, f, ki, kp, notches=()):
        s = 1j * TWO_PI * f
        self.f = f
        self.c = abs(model.dc_gain)
        self.g = np.sign(model.dc_gain) * model.evaluate_s(s)
        k = ki / s + kp
        for hz, zp, depth in notches:
            wn, zz = TWO_PI * hz, zp * 10 ** (-depth / 20)
            k = k * (s**2 + 2 * zz * wn * s + wn**2) / (s**2 + 2 * zp * wn * s + wn**2)
        self.k = k
        self.loop = k * self.g

    def stable(self):
        ang = np.unwrap(np.angle(1 + self.loop))
        return (ang[-1] - ang[0]) > -math.pi / 2

    def peak_db(self):
        return 20 * math.log10(np.max(np.abs(self.c * self.k / (1 + self.loop))))

    def s_db(self):
        return 20 * math.log10(np.max(np.abs(1 / (1 + self.loop))))

    def bandwidth_hz(self):
        gi = np.abs(self.c * self.k / (1 + self.loop))
        j = int(np.argmax(gi < 1 / math.sqrt(2)))
        return math.exp(np.interp(math.log(1 / math.sqrt(2)), np.log(gi[[j, j - 1]]), np.log(self.f[[j, j - 1]])))


@pytest.fixture(scope="module")
def dc_range_design():
    return robust_pi_design(pyadkin(), dc_gain_db=[48.0, 54.0, 60.0])


def test_dc_gain_range_design_verified_by_brute_force(dc_range_design):
    """48-60 dB: stable, ||G_img|| <= 5 dB and ||S|| <= 6 dB for every C in the
    range (7 gains, more than the 3 designed for), on an independent grid; the
    reported figures agree with the brute-force ones."""
    d = dc_range_design
    assert d.admissible and d.converged
    assert all(s == 1 for s in d.sign_absorbed)
    base = pyadkin()
    f = truth_grid(base)
    for gdb in np.arange(48.0, 60.1, 2.0):
        lp = Loop(base.with_dc_gain_db(gdb), f, d.ki, d.kp)
        assert lp.stable()
        assert lp.peak_db() <= 5.0 + 1e-3
        assert lp.s_db() <= 6.0 + 1e-3
    for check in d.checks:
        lp = Loop(base.with_dc_gain_db(check.dc_gain_db), f, d.ki, d.kp)
        assert check.peak_db == pytest.approx(lp.peak_db(), abs=0.01)
        assert check.max_sensitivity_db == pytest.approx(lp.s_db(), abs=0.01)
        assert check.bandwidth_hz == pytest.approx(lp.bandwidth_hz(), rel=2e-3)
        assert check.bandwidth_hz >= 200.0 and check.admissible
        # Gain margin: ki_stab / ki; beyond it the brute-force loop is unstable.
        gm = 10 ** (check.gain_margin_db / 20)
        assert Loop(base.with_dc_gain_db(check.dc_gain_db), f, 0.99 * gm * d.ki, 0.99 * gm * d.kp).stable()
        assert not Loop(base.with_dc_gain_db(check.dc_gain_db), f, 1.01 * gm * d.ki, 1.01 * gm * d.kp).stable()
    # The iteration never decreases the objective.
    assert np.all(np.diff(d.history_ki) >= -1e-9 * d.ki)


def test_design_reaches_the_map_optimum():
    """With the sensitivity bound inactive, the best PI is the tip of the robust
    region of the PI map (max over wc of min(ki_stab, ki_ring) at 60 dB), less
    the 0.05 dB design margin."""
    d = robust_pi_design(pyadkin(), dc_gain_db=[48.0, 60.0], max_sensitivity_db=20.0)
    m = pi_map(pyadkin(), wc_rad_s=np.geomspace(3e3, 5e4, 600), dc_gain_db=[60.0])
    best = float(np.max(m.upper()))
    assert d.admissible
    assert d.ki <= best * (1 + 1e-6)
    assert d.ki >= best * 10 ** (-0.06 / 20) * (1 - 2e-3)
    assert d.wc_rad_s == pytest.approx(m.wc_rad_s[int(np.argmax(m.upper()))], rel=0.02)


def test_notch_design_verified_by_brute_force():
    """PI + fixed notch (456 Hz, 10 dB deep) on the Lyding model."""
    d = robust_pi_design(lyding(), controller=ControllerShape.make(notch_hz=[456.0], notch_depth_db=10.0))
    assert d.admissible and d.controller.notches[0].hz == 456.0
    lp = Loop(lyding(), truth_grid(lyding()), d.ki, d.kp, notches=[(456.0, 0.1, 10.0)])
    assert lp.stable()
    assert lp.peak_db() <= 5.0 + 1e-3 and lp.s_db() <= 6.0 + 1e-3
    assert d.checks[0].peak_db == pytest.approx(lp.peak_db(), abs=0.01)


def test_measured_plant_set_resonances_plus_minus_10_percent(tmp_path):
    """Three FRDs (resonances x0.9, x1, x1.1), designed from data only."""
    variants = resonance_variants(pyadkin().with_dc_gain_db(56.0), spread=0.1, n=3)
    frds = [v.response(truth_grid(v, f_min=1.0, f_max=2e5)) for v in variants]
    d = robust_pi_design(frds)
    assert d.admissible and len(d.checks) == 3
    for v, frd in zip(variants, frds):
        lp = Loop(v, truth_grid(v), d.ki, d.kp)
        assert lp.stable() and lp.peak_db() <= 5.0 + 0.01 and lp.s_db() <= 6.0 + 0.01


def test_sampled_design_verified_with_discrete_pi():
    """Sampled-data design at 50 kHz, checked with python-control's digital PI
    (backward Euler) times the hold on an independent grid below Nyquist."""
    control = pytest.importorskip("control")
    fs = 50_000.0
    d = robust_pi_design(pyadkin(), dc_gain_db=[48.0, 60.0], controller=ControllerShape.make(analysis="sampled", fs_hz=fs))
    assert d.admissible
    f = np.geomspace(1.0, 0.4999 * fs, 20_000)
    s = 1j * TWO_PI * f
    kd = control.tf([d.ki / fs + d.kp, -d.kp], [1.0, -1.0], 1 / fs)  # ki Ts z/(z-1) + kp
    k = kd(np.exp(s / fs)) * (1 - np.exp(-s / fs)) / (s / fs)
    for gdb in (48.0, 54.0, 60.0):
        m = pyadkin().with_dc_gain_db(gdb)
        loop = k * m.evaluate_s(s)
        assert 20 * np.log10(np.max(np.abs(m.dc_gain * k / (1 + loop)))) <= 5.0 + 1e-3
        assert 20 * np.log10(np.max(np.abs(1 / (1 + loop)))) <= 6.0 + 1e-3


def test_unreachable_bandwidth_warns():
    """Asking 3 kHz of bandwidth at 48 dB: the best robust PI cannot give it;
    the result says so per plant and a DesignWarning is raised."""
    with pytest.warns(DesignWarning, match="not admissible for pyadkin at 48.0 dB"):
        d = robust_pi_design(pyadkin(), dc_gain_db=[48.0, 60.0], bandwidth_hz=3000.0)
    low, high = d.checks
    assert not low.admissible and low.bandwidth_hz < 3000.0 and low.ki_bandwidth > d.ki
    assert high.admissible and high.bandwidth_hz >= 3000.0


def test_design_bad_input():
    with pytest.raises(InputError, match="ringing_db"):
        robust_pi_design(pyadkin(), ringing_db=0.0)
    with pytest.raises(InputError, match="max_sensitivity_db"):
        robust_pi_design(pyadkin(), max_sensitivity_db=-1.0)
    with pytest.raises(InputError, match="no plant"):
        robust_pi_design([])
    # margin 0 lands the design on the bound it is verified against (rounding then decides)
    with pytest.raises(InputError, match=r"margin_db must be in \(0, 5\), got 0\.0"):
        robust_pi_design(pyadkin(), margin_db=0.0)


def test_cli_design(tmp_path, capsys):
    model = tmp_path / "pyadkin.json"
    write_model(pyadkin(), model)
    frf = tmp_path / "lyding.csv"
    write_frf(lyding().response(truth_grid(lyding(), f_min=1.0, f_max=2e5), name="G"), frf)
    js, png = tmp_path / "design.json", tmp_path / "design.png"
    rc = main(["design", str(model), str(frf), "--json", str(js), "--out", str(png)])
    out = capsys.readouterr().out
    assert rc == 0 and "ADMISSIBLE for every plant" in out
    d = json.loads(js.read_text())
    assert d["stmid_design"] == 1 and d["admissible"] is True
    assert [p["plant"] for p in d["plants"]] == ["pyadkin", "G"]
    assert d["controller"]["wc_rad_s"] == pytest.approx(d["controller"]["ki"] / d["controller"]["kp"], rel=1e-12)
    assert png.read_bytes()[:4] == b"\x89PNG"
    bad = tmp_path / "bad.json"
    bad.write_text("{\n\n  oops\n}")
    rc = main(["design", str(bad), "--json", str(tmp_path / "x.json")])
    assert rc == 2 and f"{bad}:3:" in capsys.readouterr().err
    assert not (tmp_path / "x.json").exists()
    # --fs without --sampled was ignored (a continuous design)
    rc = main(["design", str(model), "--json", str(tmp_path / "x.json"), "--fs", "20000"])
    assert rc == 2 and "--fs applies to the sampled-data analysis" in capsys.readouterr().err
    assert not (tmp_path / "x.json").exists()
    rc = main(["design", str(model), "--json", str(tmp_path / "x.json"), "--frf-dc-gain", "100"])
    assert rc == 2 and "--frf-dc-gain applies to measured FRF files" in capsys.readouterr().err
    assert not (tmp_path / "x.json").exists()


def test_cli_design_sign_and_plant_names(tmp_path, capsys):
    """SPEC §1: the report says which sign was absorbed, and the physical PI
    of a C < 0 plant has the opposite sign; plants of both signs are refused
    (one PI is positive feedback for one of them); plants whose models share a
    name ("G", as `stmid fit` writes) are labelled by their files."""
    from dataclasses import replace

    from stmid.reference import omicron

    neg, pos_a, pos_b = tmp_path / "omicron.json", tmp_path / "a.json", tmp_path / "b.json"
    write_model(omicron(), neg)
    write_model(replace(pyadkin(), name="G"), pos_a)
    write_model(replace(lyding(), name="G"), pos_b)
    js = tmp_path / "d.json"
    assert main(["design", str(neg), "--json", str(js)]) == 0
    out = capsys.readouterr().out
    d = json.loads(js.read_text())
    ki, kp = d["controller"]["ki"], d["controller"]["kp"]
    assert d["controller"]["sign_absorbed"] == [-1] and ki > 0
    assert f"sign: C < 0, absorbed (the design acts on -G): the physical PI has ki = {-ki:.5g} 1/s, kp = {-kp:.5g}" in out
    assert main(["design", str(pos_a), str(pos_b), "--json", str(js)]) == 0
    out = capsys.readouterr().out
    assert "sign: C > 0, none absorbed" in out
    assert [p["plant"] for p in json.loads(js.read_text())["plants"]] == [str(pos_a), str(pos_b)]
    assert main(["design", str(pos_a), str(neg), "--json", str(tmp_path / "x.json")]) == 2
    err = capsys.readouterr().err
    assert "opposite signs (C > 0: G; C < 0: omicron)" in err and err.count("\n") == 1
    assert not (tmp_path / "x.json").exists()
