"""Fit outputs (stmid.fit.report): model.json contract, report.md, fit.png,
written whole or not at all."""

from __future__ import annotations

import json

import matplotlib

matplotlib.use("Agg")

import numpy as np
import pytest

from stmid.fit import fit_plant
from stmid.fit.report import format_report_md, write_fit_outputs
from stmid.model import ResonantModel
from stmid.reference import omicron

from _fit_data import noisy_response


@pytest.fixture(scope="module")
def result():
    return fit_plant(noisy_response(omicron(), seed=3))


def test_outputs_written_and_model_json_round_trips(result, tmp_path):
    paths = write_fit_outputs(result, tmp_path / "out", source="synthetic omicron")
    assert [p.name for p in paths] == ["model.json", "fit.png", "report.md"]
    d = json.loads((tmp_path / "out" / "model.json").read_text())
    assert d["stmid_model"] == 1 and d["form"] == "resonant"
    m = ResonantModel.from_dict(d)
    f = np.geomspace(10, 20000, 50)
    np.testing.assert_allclose(m.response(f).h, result.model.response(f).h, rtol=1e-12)
    assert d["dc_gain_db"] == pytest.approx(20 * np.log10(abs(d["dc_gain"])), rel=1e-12)
    assert d["fit"]["n_points"] == 600 and d["fit"]["chi2_per_dof"] == pytest.approx(result.chi2_per_dof)
    assert len(d["uncertainty"]["pole_pairs"]) == len(d["pole_pairs"])
    assert (tmp_path / "out" / "fit.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    md = (tmp_path / "out" / "report.md").read_text()
    assert "synthetic omicron" in md and "pole pair (Hz)" in md and "![data, model and residuals](fit.png)" in md
    assert "## Warnings" in md and "none" in md


def test_report_lists_warnings_and_order_search(result):
    from dataclasses import replace

    md = format_report_md(replace(result, warnings=("something suspect",)))
    assert "* something suspect" in md
    assert "| modes | parameters |" in md


def test_nothing_written_when_plotting_fails(result, tmp_path, monkeypatch):
    import stmid.plot.fit as plot_fit_module

    def boom(*args, **kwargs):
        raise RuntimeError("plot failed")

    monkeypatch.setattr(plot_fit_module, "plot_fit", boom)
    with pytest.raises(RuntimeError):
        write_fit_outputs(result, tmp_path / "out")
    assert not any((tmp_path / "out").glob("*")) if (tmp_path / "out").exists() else True
