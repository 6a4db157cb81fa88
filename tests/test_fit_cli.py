"""``stmid fit`` parametric stage through the CLI entry point: model.json,
fit.png, report.md and the printed table; options --modes, --band, --method."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from stmid.cli import main
from stmid.io import write_frf
from stmid.model import ResonantModel
from stmid.reference import omicron, scanner

from _fit_data import noisy_response

DATA = Path(__file__).resolve().parent / "data" / "campaigns"  # scripts/make_test_campaigns.py


@pytest.mark.parametrize("name", ["omicron", "pyadkin"])
def test_fit_campaign_writes_model_and_prints_table(name, tmp_path, capsys):
    if not (DATA / name / "campaign.toml").exists():
        pytest.skip("example campaign missing")
    out = tmp_path / "out"
    assert main(["fit", str(DATA / name), "--out", str(out)]) == 0
    printed = capsys.readouterr().out
    assert "\npole pair " in printed and "zero damping" in printed
    for fname in ("plant_frf.csv", "bode.png", "model.json", "fit.png", "report.md"):
        assert (out / fname).exists(), fname
    d = json.loads((out / "model.json").read_text())
    m, truth = ResonantModel.from_dict(d), scanner(name)
    assert d["fit"]["chi2_per_dof"] == pytest.approx(1.0, abs=0.5)
    assert abs(m.dc_gain_db - truth.dc_gain_db) < 0.2 and np.sign(m.dc_gain) == np.sign(truth.dc_gain)
    for p, q in zip(m.pole_pairs, truth.pole_pairs, strict=True):
        assert p.hz == pytest.approx(q.hz, rel=0.005)
    assert "## Parameters" in (out / "report.md").read_text()


def test_fit_plant_file_with_modes_band_and_method(tmp_path, capsys):
    g = noisy_response(omicron(), seed=4)
    path = write_frf(g, tmp_path / "plant.csv")
    out = tmp_path / "out"
    args = ["fit", "--plant", str(path), "--out", str(out), "--modes", "1", "--band", "20:15000"]
    assert main(args + ["--method", "vectfit"]) == 0
    d = json.loads((out / "model.json").read_text())
    assert d["method"] == "vectfit" and d["uncertainty"] is None and d["modes"] == 1
    assert d["fit"]["f_min_hz"] >= 20 and d["fit"]["f_max_hz"] <= 15000
    assert main(args) == 0
    d = json.loads((out / "model.json").read_text())
    assert d["method"] == "structured" and d["uncertainty"]["pole_pairs"][0]["hz"] > 0
    assert d["zero_pairs"][0]["damping"] < -0.8  # the right-half-plane pair of eq. 3.15
    assert "\npole pair " in capsys.readouterr().out


@pytest.mark.parametrize(
    "extra,message",
    [
        (["--band", "5000:100"], "FMIN < FMAX"),
        (["--band", "abc"], "FMIN:FMAX"),
        (["--modes", "many"], "N >= 0 or auto"),
        (["--method", "magic"], "invalid choice"),
        (["--band", "30000:40000"], "no point"),
        (["--modes", "400"], "too few"),
    ],
)
def test_bad_options_exit_2_with_one_line_and_write_nothing(extra, message, tmp_path, capsys):
    g = noisy_response(omicron(), seed=4)
    path = write_frf(g, tmp_path / "plant.csv")
    out = tmp_path / "out"
    try:
        code = main(["fit", "--plant", str(path), "--out", str(out), *extra])
    except SystemExit as exc:  # argparse usage errors
        code = exc.code
    assert code == 2
    err = capsys.readouterr().err.strip()
    assert message in err and len(err.splitlines()) == 1
    assert not out.exists() or not any(out.iterdir())
