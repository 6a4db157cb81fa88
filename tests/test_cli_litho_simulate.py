"""`stmid litho simulate`, and `stmid litho analyze` on what it writes."""

import json

import numpy as np
import pandas as pd
import pytest

from stmid.cli import main
from stmid.errors import TipCrash
from stmid.io.recording import read_recording, write_columns
from stmid.physics import LATTICE_NM


def test_simulate_then_analyze(tmp_path, capsys):
    sim = tmp_path / "sim"
    assert main(["litho", "simulate", "--scanner", "pyadkin", "--dimers", "30", "--seed", "1", "--out", str(sim)]) == 0
    truth = json.loads((sim / "truth.json").read_text())
    assert truth["n_sites"] == 30 and truth["count"] >= 28
    # the sites, independently: the one under the tip (x_nm column of the recording) at each true
    # time, site j covering [j a, (j + 1) a); distinct, one per time, in time order
    csv = pd.read_csv(sim / "recording.csv", comment="#")
    k = np.searchsorted(csv["t_s"].to_numpy(), truth["times_s"])
    np.testing.assert_allclose(csv["t_s"].to_numpy()[k], truth["times_s"], rtol=0, atol=1e-12)
    assert truth["sites"] == np.floor(csv["x_nm"].to_numpy()[k] / LATTICE_NM).astype(int).tolist()
    assert truth["count"] == len(truth["times_s"]) == len(set(truth["sites"]))
    assert np.all(np.diff(truth["times_s"]) > 0)
    # the settings: the command's defaults and the HDL operating point (+4 V, 1.5 nA, W-H 4 eV; the
    # 1 V/nA pre-amplifier clips at 10 V, y = ln 10)
    expect = {"lattice_nm": LATTICE_NM, "speed_nm_s": 75.0, "selftune": "off", "seed": 1, "threshold_a": 0.8e-9,
              "phi_h_ev": 4.0, "design_phi_ev": 4.0, "exact_count": None, "phi_drop_ev": 1.2,
              "bias_v": 4.0, "setpoint_a": 1.5e-9, "saturation_y": np.log(10.0), "gain_factor_limits": [1.0, 4.0]}
    assert set(truth) == set(expect) | {"count", "times_s", "sites", "n_sites"}
    for key, value in expect.items():
        assert truth[key] == (pytest.approx(value, rel=1e-12) if isinstance(value, float) else value), key
    rec = read_recording(sim / "recording.csv")
    assert rec.fs_hz == pytest.approx(50_000.0, rel=1e-9)
    assert rec.duration_s == pytest.approx(30 * LATTICE_NM / 75.0, abs=2e-5)
    assert (sim / "hdl.png").stat().st_size > 0
    out = tmp_path / "ev"
    assert main(["litho", "analyze", str(sim / "recording.csv"), "--speed-nm-s", "75", "--out", str(out)]) == 0
    summ = json.loads((out / "summary.json").read_text())
    assert abs(summ["count"] - truth["count"]) <= 1
    assert summ["spacing_nm_mean"] == pytest.approx(LATTICE_NM, rel=0.03)
    assert "dimers depassivated" in capsys.readouterr().out


def test_simulate_selftune_on(tmp_path):
    # the HDL law (stmid.sim.hdl.HDL_TUNING): the factor never drops below 1 (the LBH only falls from
    # the W-H value). C~ = RY/RW follows |G|, which goes as sqrt(phi), averaged along the line (the
    # estimator's time constant spans several sites), so the factor settles at sqrt(phi_H) / mean
    # sqrt(phi) over the samples, phi = phi_H - drop over a depassivated site (truth.json's times and
    # sites, x_nm) and phi_H over an intact one. Seed 1: 1.155 against 1.134. The 4 % is an
    # empirical margin (twice that offset, no statistic behind it); it rejects a quarter-power
    # law (1.065) and no tuning (1), not the mean of sqrt(phi_H / phi) (1.142)
    sim = tmp_path / "sim"
    assert main(["litho", "simulate", "--scanner", "pyadkin", "--dimers", "40", "--seed", "1", "--selftune", "on",
                 "--out", str(sim)]) == 0
    truth = json.loads((sim / "truth.json").read_text())
    assert truth["selftune"] == "on" and truth["gain_factor_limits"] == [1.0, 4.0]
    assert truth["count"] >= 38
    rec = pd.read_csv(sim / "recording.csv", comment="#")
    g = rec["gain_factor"].to_numpy()
    assert g.min() >= 1.0
    written_at = np.full(truth["n_sites"] + 1, np.inf)
    written_at[truth["sites"]] = truth["times_s"]
    site = np.minimum(np.floor(rec["x_nm"].to_numpy() / truth["lattice_nm"]).astype(int), truth["n_sites"])
    phi = np.where(rec["t_s"].to_numpy() >= written_at[site], truth["phi_h_ev"] - truth["phi_drop_ev"],
                   truth["phi_h_ev"])
    settled = slice(1000, None)
    law = np.sqrt(truth["phi_h_ev"]) / np.mean(np.sqrt(phi[settled]))
    assert np.median(g[settled]) == pytest.approx(law, rel=0.04)


def test_simulate_pi_tuned_elsewhere(tmp_path, capsys):
    # --design-phi-ev 6: the gains and C~_d hold at 6 eV, the line is written at 4 eV, so over an
    # intact W-H site the law's factor is sqrt(6/4) and the saturation block is [1, 4] times that
    sim = tmp_path / "sim"
    assert main(["litho", "simulate", "--scanner", "pyadkin", "--dimers", "20", "--seed", "1", "--selftune", "on",
                 "--design-phi-ev", "6", "--out", str(sim)]) == 0
    truth = json.loads((sim / "truth.json").read_text())
    assert truth["design_phi_ev"] == 6.0 and truth["phi_h_ev"] == 4.0
    np.testing.assert_allclose(truth["gain_factor_limits"], [1.5 ** 0.5, 4 * 1.5 ** 0.5], rtol=1e-12)
    g = pd.read_csv(sim / "recording.csv", comment="#")["gain_factor"].to_numpy()
    assert g[1001:].min() >= 1.5 ** 0.5 * (1 - 1e-9)  # after the 20 ms hold at 1
    capsys.readouterr()
    assert main(["litho", "simulate", "--scanner", "pyadkin", "--dimers", "5", "--design-phi-ev", "-1",
                 "--out", str(tmp_path / "bad")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "--design-phi-ev" in err[0] and not (tmp_path / "bad").exists()


def test_simulate_with_pause_program(tmp_path, capsys):
    # then analyze: y - ln(setpoint_factor) keeps the program's step and ramp out of the spike
    # detector, and the loop's answer to the step down (y - ln factor jumps by ln 10 and decays)
    # is not a spike: 34 detected, each within 0.4 ms of one of the 34 true depassivations (seed 3;
    # the step's answer was counted as a 35th)
    prog = tmp_path / "p.csv"
    assert main(["litho", "program", "pause", "--start-s", "0.04", "--hold-s", "0.03", "--slope-per-s", "300",
                 "--out", str(prog)]) == 0
    sim = tmp_path / "sim"
    assert main(["litho", "simulate", "--scanner", "pyadkin", "--dimers", "40", "--seed", "3", "--program", str(prog),
                 "--out", str(sim)]) == 0
    t = np.array(json.loads((sim / "truth.json").read_text())["times_s"])
    assert not np.any((t > 0.041) & (t <= 0.07))  # nothing while the factor is at 10 %
    assert np.sum(t > 0.07) >= 10
    out = tmp_path / "ev"
    assert main(["litho", "analyze", str(sim / "recording.csv"), "--speed-nm-s", "75", "--out", str(out)]) == 0
    summary = json.loads((out / "summary.json").read_text())
    truth = json.loads((sim / "truth.json").read_text())
    assert summary["relative_to_setpoint"] is True and summary["count"] == truth["count"] == 34
    rows = [ln for ln in (out / "events.csv").read_text().splitlines() if not ln.startswith("#")][1:]
    det = np.array([float(r.split(",")[0]) for r in rows])
    assert np.max(np.abs(det - np.array(truth["times_s"]))) < 0.4e-3  # paired in time order
    assert "against the recorded setpoint program" in capsys.readouterr().out


def test_simulate_bad_program(tmp_path, capsys):
    prog = tmp_path / "up.csv"
    t = np.arange(100) / 50_000.0
    write_columns(prog, {"t_s": t, "setpoint_factor": np.where(t < 1e-3, 0.1, 1.0)})
    out = tmp_path / "o"
    assert main(["litho", "simulate", "--scanner", "pyadkin", "--dimers", "5", "--program", str(prog),
                 "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert "up.csv" in err and "steps the setpoint up" in err and err.count("\n") == 1
    assert main(["litho", "simulate", "--scanner", "pyadkin", "--dimers", "0", "--out", str(out)]) == 2
    assert ">= 1" in capsys.readouterr().err
    assert not out.exists()


def test_simulate_crash_exit_3(tmp_path, capsys, monkeypatch):
    import stmid.sim.hdl as hdl

    def crash(*args, **kwargs):
        raise TipCrash(t_s=0.01, gap_a=1.5, floor_a=2.0, where="lane 0", why="test")

    monkeypatch.setattr(hdl, "simulate_hdl", crash)
    out = tmp_path / "o"
    assert main(["litho", "simulate", "--scanner", "pyadkin", "--dimers", "5", "--out", str(out)]) == 3
    err = capsys.readouterr().err
    assert "tip crash" in err and err.count("\n") == 1
    assert not out.exists()


def test_simulate_exact_count_from_the_cli(tmp_path, capsys):
    # --exact-count 3: setpoint at 10 %, ramp, step down after the third spike: 3 written, on
    # neighbouring sites (one short line); the factor starts and ends at 0.1 and analyze finds the 3
    sim = tmp_path / "sim"
    assert main(["litho", "simulate", "--scanner", "pyadkin", "--dimers", "10", "--exact-count", "3", "--seed", "7",
                 "--out", str(sim)]) == 0
    truth = json.loads((sim / "truth.json").read_text())
    assert truth["count"] == 3 and truth["exact_count"] == 3
    assert np.diff(truth["sites"]).tolist() == [1, 1]
    f = pd.read_csv(sim / "recording.csv", comment="#")["setpoint_factor"].to_numpy()
    assert f[0] == pytest.approx(0.1, abs=1e-12) and f[-1] == pytest.approx(0.1, abs=1e-12) and f.max() > 0.9
    assert "3 asked by the exact-count procedure" in capsys.readouterr().out
    out = tmp_path / "ev"
    assert main(["litho", "analyze", str(sim / "recording.csv"), "--speed-nm-s", "75", "--out", str(out)]) == 0
    assert json.loads((out / "summary.json").read_text())["count"] == 3
    prog = tmp_path / "p.csv"
    assert main(["litho", "program", "pause", "--hold-s", "0.01", "--slope-per-s", "300", "--out", str(prog)]) == 0
    capsys.readouterr()
    assert main(["litho", "simulate", "--scanner", "pyadkin", "--dimers", "10", "--exact-count", "3",
                 "--program", str(prog), "--out", str(tmp_path / "bad")]) == 2
    assert "not both" in capsys.readouterr().err


def test_recording_setpoint_factor_must_be_positive(tmp_path):
    from stmid.errors import FormatError

    rec = tmp_path / "r.csv"
    rec.write_text("t_s,y,w,setpoint_factor\n0.0,0.1,0.0,1.0\n2e-5,0.1,0.0,0.0\n4e-5,0.1,0.0,1.0\n")
    with pytest.raises(FormatError, match=r"r\.csv:3: setpoint_factor must be > 0, got 0\.0"):
        read_recording(rec)
