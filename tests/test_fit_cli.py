"""``stmid fit`` parametric stage through the CLI entry point: model.json,
fit.png, report.md and the printed table; options --modes, --band, --method."""

from __future__ import annotations

import json
import math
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
    # the test campaigns' variances are exact (scripts/make_test_campaigns.py), so chi2/dof is 1
    # with sd sqrt(2 / 2N) for N complex points: Pyadkin within 4 sd. Omicron's r2y has a dip at
    # 4.2-4.8 kHz with an SNR near 0 dB, where the first-order variance of r2y/r2w (interpolated
    # onto the u grid) understates the error: at 4.24 kHz |G - G_true|^2 / variance is 46, the
    # other 410 points average 1.07. So chi2/dof is 1.17 there, held to 1.25
    n, chi2_dof = d["fit"]["n_points"], d["fit"]["chi2_per_dof"]
    if name == "pyadkin":
        assert abs(chi2_dof - 1) < 4 * math.sqrt(1 / n)
    else:
        assert 1 - 4 * math.sqrt(1 / n) < chi2_dof < 1.25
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
    assert d["method"] == "structured"
    # the truth, eq. 3.15 (stmid.reference.omicron), within 4 of the stated standard deviations
    truth, u = omicron(), d["uncertainty"]
    for key, fitted, sd, want in (
        ("pole", d["pole_pairs"][0], u["pole_pairs"][0], truth.pole_pairs[0]),
        ("zero", d["zero_pairs"][0], u["zero_pairs"][0], truth.zero_pairs[0]),  # right half-plane
    ):
        assert abs(fitted["hz"] - want.hz) < 4 * sd["hz"], key
        assert abs(fitted["damping"] - want.damping) < 4 * sd["damping"], key
    assert abs(d["dc_gain"] - truth.dc_gain) < 4 * u["dc_gain"]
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
