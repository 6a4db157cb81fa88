"""`stmid litho analyze` and `stmid litho program` through the CLI."""

import json
import sys
from pathlib import Path

import numpy as np
import pytest

from stmid.cli import main
from stmid.io.recording import write_columns
from stmid.physics import LATTICE_NM

sys.path.insert(0, str(Path(__file__).parent))
from test_litho_events import FS, SPEED, hdl_line  # noqa: E402


def test_analyze_writes_events_and_summary(tmp_path, capsys):
    t, y, t_ev, h_ev, clipped = hdl_line(seed=2, heights=(0.3, 1.4), sat=-1.0)
    rec = tmp_path / "hdl.csv"
    write_columns(rec, {"t_s": t, "y": y, "w": np.zeros_like(y)})
    out = tmp_path / "out"
    assert main(["litho", "analyze", str(rec), "--speed-nm-s", str(SPEED), "--out", str(out)]) == 0
    summ = json.loads((out / "summary.json").read_text())
    assert summ["count"] == len(t_ev)
    assert summ["saturations"] == len(clipped)
    assert summ["spacing_nm_mean"] == pytest.approx(LATTICE_NM, rel=0.03)
    lines = [ln for ln in (out / "events.csv").read_text().splitlines() if not ln.startswith("#")]
    assert lines[0] == "t_s,height,width_s,saturated"
    rows = np.array([[float(c) for c in ln.split(",")] for ln in lines[1:]])
    np.testing.assert_allclose(rows[:, 0], t_ev, atol=2e-4)  # 10 samples; spacing is 256
    assert int(rows[:, 3].sum()) == len(clipped)
    assert (out / "events.png").exists()
    assert f"{len(t_ev)} spikes" in capsys.readouterr().out


def test_program_cli(tmp_path):
    out = tmp_path / "p.csv"
    assert main(["litho", "program", "write", "--dimers", "3", "--speed-nm-s", "75", "--slope-per-s", "5",
                 "--out", str(out)]) == 0
    lines = [ln for ln in out.read_text().splitlines() if not ln.startswith("#")]
    assert lines[0] == "t_s,setpoint_factor"
    f = np.array([float(ln.split(",")[1]) for ln in lines[1:]])
    assert (f >= 1 - 1e-12).sum() / FS == pytest.approx(3 * LATTICE_NM / 75, abs=2 / FS)


@pytest.mark.parametrize("args, match", [
    (["litho", "program", "pause", "--slope-per-s", "0", "--hold-s", "0.1"], "slope"),
    (["litho", "program", "pause", "--slope-per-s", "1"], "--hold-s"),
    (["litho", "program", "write", "--slope-per-s", "1", "--dimers", "0", "--speed-nm-s", "75"], ">= 1"),
])
def test_program_cli_errors(tmp_path, capsys, args, match):
    out = tmp_path / "p.csv"
    assert main(args + ["--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert match in err and err.count("\n") == 1
    assert not out.exists()


def test_analyze_errors(tmp_path, capsys):
    rec = tmp_path / "short.csv"
    t = np.arange(50) / FS
    write_columns(rec, {"t_s": t, "y": np.zeros(50), "w": np.zeros(50)})
    assert main(["litho", "analyze", str(rec), "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err
    assert "short.csv" in err and "too short" in err
    t2, y2, *_ = hdl_line(n_events=10)
    rec2 = tmp_path / "ok.csv"
    write_columns(rec2, {"t_s": t2, "y": y2, "w": y2})
    assert main(["litho", "analyze", str(rec2), "--speed-nm-s", "-1", "--out", str(tmp_path / "o")]) == 2
    assert "speed" in capsys.readouterr().err
    assert not (tmp_path / "o").exists()


@pytest.mark.parametrize("argv, needle", [
    (["write", "--slope-per-s", "5", "--write-s", "0.01", "--start-s", "1"], "--start-s do(es) not apply to a write"),
    (["write", "--slope-per-s", "5", "--write-s", "0.01", "--hold-s", "1"], "--hold-s do(es) not apply to a write"),
    (["pause", "--slope-per-s", "5", "--hold-s", "0.1", "--dimers", "4"], "--dimers do(es) not apply to a pause"),
    (["pause", "--slope-per-s", "501", "--hold-s", "0.1"], "ramp slope 501/s rises 0.01002 per sample"),
])
def test_program_refuses_what_it_would_ignore_or_step_up(tmp_path, capsys, argv, needle):
    """Options of the other kind of program were silently ignored; a slope over
    0.01 per sample wrote a program litho simulate then refused."""
    out = tmp_path / "p.csv"
    assert main(["litho", "program", *argv, "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert needle in err and err.count("\n") == 1 and not out.exists()


def test_analyze_two_spikes_prints_one_spacing(tmp_path, capsys):
    """One spacing has no SD: the summary line was an internal error (formatting None)."""
    t = np.arange(int(0.06 * FS)) / FS
    y = np.full(t.size, -2.0) + np.random.default_rng(0).normal(0, 0.02, t.size)
    for te in (0.02, 0.02 + LATTICE_NM / SPEED):
        k = t >= te
        y[k] += 1.0 * np.exp(-(t[k] - te) / 3e-4)
    rec = tmp_path / "two.csv"
    write_columns(rec, {"t_s": t, "y": y, "w": np.zeros_like(y)})
    assert main(["litho", "analyze", str(rec), "--speed-nm-s", str(SPEED), "--out", str(tmp_path / "o")]) == 0
    out = capsys.readouterr().out
    assert out.startswith(f"2 spikes in 0.06 s, spacing {LATTICE_NM:.4g} nm, 0 saturations")
