"""`stmid lbh` on recordings written to disk (SPEC §7 time-series format)."""

import math
import sys
from pathlib import Path

import numpy as np
import pytest

from stmid.cli import main
from stmid.io.modelfile import write_model
from stmid.io.recording import write_columns
from stmid.reference import pyadkin

sys.path.insert(0, str(Path(__file__).parent))
from test_lbh_estimate import FS, OMEGA_HZ, dithered_loop  # noqa: E402


@pytest.fixture(scope="module")
def recording(tmp_path_factory):
    d = tmp_path_factory.mktemp("rec")
    t, y, w, g_abs, *_ = dithered_loop(1.5, snr_db=30.0, seconds=1.0, seed=11)
    path = d / "rec.csv"
    write_columns(path, {"t_s": t, "y": y, "w": w}, comments=("synthetic dithered loop",))
    return path, g_abs


def _read_csv(path):
    lines = [ln for ln in path.read_text().splitlines() if not ln.startswith("#")]
    head = lines[0].split(",")
    return head, np.array([[float(c) for c in ln.split(",")] for ln in lines[1:]])


def test_lbh_cli_recovers_plant_gain_and_lbh(tmp_path, recording, capsys):
    path, g_abs = recording
    m = pyadkin()
    model_path = tmp_path / "model.json"
    write_model(m, model_path)
    phi = 4.0
    piezo = abs(m.dc_gain) / (1.025 * math.sqrt(phi) * 13.5)  # eq. 3.16 at 4 eV
    out = tmp_path / "out"
    code = main(["lbh", str(path), "--fs", "50000", "--dither-hz", "1000", "--model", str(model_path),
                 "--piezo-a-per-v", repr(piezo), "--out", str(out)])
    assert code == 0
    head, rows = _read_csv(out / "lbh.csv")
    assert head == ["t_s", "ry", "rw", "ctilde", "lbh_ev"]
    assert rows.shape[0] == math.ceil(50_000 / 25)  # every 25th sample: 2 kHz output
    late = rows[:, 0] > 0.2
    assert np.mean(rows[late, 3]) == pytest.approx(g_abs, rel=0.02)
    assert np.mean(rows[late, 4]) == pytest.approx(phi, rel=0.04)
    assert (out / "lbh.png").read_bytes()[:4] == b"\x89PNG"
    assert "C~ =" in capsys.readouterr().out


def test_lbh_cli_lockin(tmp_path, recording):
    path, g_abs = recording
    out = tmp_path / "o"
    assert main(["lbh", str(path), "--dither-hz", "1000", "--lockin-bw-hz", "20", "--every", "1", "--out", str(out)]) == 0
    head, rows = _read_csv(out / "lbh.csv")
    assert head == ["t_s", "ry", "rw", "ctilde"] and rows.shape[0] == 50_000
    assert np.mean(rows[rows[:, 0] > 0.2, 3]) == pytest.approx(g_abs, rel=0.02)


def _bad_rec(tmp_path, kind):
    t = np.arange(2000) / FS
    y = np.sin(2 * np.pi * OMEGA_HZ * t)
    cols = {"t_s": t, "y": y, "w": 0.01 * y}
    if kind == "nonuniform":
        cols["t_s"] = np.concatenate([t[:1000], t[1001:] , [t[-1] + 2 / FS]])
    if kind == "missing":
        del cols["w"]
    p = tmp_path / f"{kind}.csv"
    write_columns(p, cols)
    return p


@pytest.mark.parametrize("kind, extra, match", [
    ("nonuniform", [], "non-uniform sampling"),
    ("missing", [], "lacks column(s) w"),
    ("ok", ["--dither-hz", "25000"], "Nyquist"),
    ("ok", ["--gamma", "0"], "gamma must be > 0"),
    ("ok", ["--gamma", "-5"], "gamma must be > 0"),
    ("ok", ["--model", "m.json"], "--piezo-a-per-v"),
    ("ok", ["--fs", "40000"], "not the 40000 Hz"),
])
def test_lbh_cli_bad_input(tmp_path, capsys, kind, extra, match):
    p = _bad_rec(tmp_path, kind)
    args = ["lbh", str(p), "--out", str(tmp_path / "out")]
    if "--dither-hz" not in extra:
        args += ["--dither-hz", "1000"]
    assert main(args + extra) == 2
    err = capsys.readouterr().err
    assert match in err and err.count("\n") == 1
    assert not (tmp_path / "out").exists()


def test_nonuniform_error_names_line(tmp_path):
    from stmid import FormatError
    from stmid.io.recording import read_recording

    p = _bad_rec(tmp_path, "nonuniform")
    with pytest.raises(FormatError, match=r"nonuniform.csv:1002: non-uniform"):
        read_recording(p)
