"""Fit outputs (stmid.fit.report): model.json contract, report.md, fit.png,
written whole or not at all."""

from __future__ import annotations

import json

import matplotlib

matplotlib.use("Agg")

from dataclasses import replace

import numpy as np
import pytest
from _fit_data import noisy_response
from _fit_result import small_result

from stmid.cli.fit import write_fit_outputs
from stmid.covariance import ParameterCovariance
from stmid.fit import advice_for, fit_plant
from stmid.fit.advice import summary_warnings
from stmid.fit.order import OrderStep
from stmid.fit.report import format_report_md, model_json_text, report_text
from stmid.io.modelfile import read_model
from stmid.model import ResonantModel
from stmid.reference import omicron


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
    assert d["fit"]["n_points"] == 600 and d["fit"]["chi2_per_dof"] == pytest.approx(result.chi2_per_dof, rel=1e-12)
    assert len(d["uncertainty"]["pole_pairs"]) == len(d["pole_pairs"])
    assert (tmp_path / "out" / "fit.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    md = (tmp_path / "out" / "report.md").read_text()
    assert "synthetic omicron" in md and "pole pair " in md and "![data, model and residuals](fit.png)" in md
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


# ---------------------------------------------------------------------------
# The report tells the truth, on a hand-built result from
# one structured refinement (tests/_fit_result.py: no order search, fast).

STEPS = (
    OrderStep(modes=0, n_params=4, chi2=5000.0, dof=596, p_value=None, accepted=True),
    OrderStep(modes=1, n_params=7, chi2=590.0, dof=593, p_value=1e-30, accepted=True),
)


def _order_header(md):
    return next(line for line in md.splitlines() if line.startswith("| modes |"))


def test_without_variances_the_order_column_is_rss_without_p_values():
    r = small_result(with_variance=False, order_steps=STEPS)
    md = format_report_md(r)
    assert _order_header(md) == "| modes | parameters | RSS | dof | accepted |"
    assert "| 1 | 7 | 590 | 593 | yes |" in md
    assert "| chi2" not in md and "| p-value" not in md
    assert "not a chi-square, so no p-values" in md
    assert "* variances: none; residuals unweighted" in md and "scaled by RSS/dof" in md
    assert "variances: none;" in report_text(r)


def test_with_estimated_variances_the_p_values_say_what_they_rest_on():
    src = "estimated from the data (local polynomial, 8 dof)"
    r = small_result(order_steps=STEPS, variance_source=src)
    md = format_report_md(r)
    assert _order_header(md) == "| modes | parameters | chi2 (estimated noise) | dof | p-value | accepted |"
    assert f"chi2 and p-values rest on the noise estimated from the data ({src})." in md
    assert "| 1 | 7 | 590 | 593 | 1e-30 | yes |" in md
    assert f"* variances: {src}; chi2, its p-values and the ± values rest on this estimated noise" in md
    assert "(against the estimated noise)" in md
    assert json.loads(model_json_text(r))["fit"]["variance_source"] == src


def test_a_refused_significant_order_says_why():
    """The note of a significant improvement that the admissibility rules
    refused (stmid.fit.search) is in its row; a plainly insignificant order
    is just "no"."""
    why = "pole damping at its bounds (an undamped spike or two real poles) at 5.739e+09 Hz"
    steps = (*STEPS, OrderStep(modes=2, n_params=10, chi2=580.0, dof=590, p_value=0.4, accepted=False),
             OrderStep(modes=3, n_params=13, chi2=300.0, dof=587, p_value=1e-20, accepted=False, note=why))
    md = format_report_md(small_result(order_steps=steps, variance_source="measured (coherence)"))
    assert "| 2 | 10 | 580 | 590 | 0.4 | no |" in md
    assert f"| 3 | 13 | 300 | 587 | 1e-20 | no: {why} |" in md


def test_a_better_order_refused_is_said_beside_a_residual_above_the_noise():
    """Why the search stopped, when the residual says the model is short:
    the refused order's chi2 against the chosen one's and the rule that
    refused it (stmid.fit.support), with what to try. Not said at the noise
    level, nor for a refused order that fits worse."""
    m = small_result().modes
    why = "pole damping at its bounds (an undamped spike or two real poles) at 2.051e+04 Hz"
    steps = (OrderStep(modes=m, n_params=7, chi2=5000.0, dof=593, p_value=None, accepted=True),
             OrderStep(modes=m + 1, n_params=11, chi2=800.0, dof=589, p_value=1e-40, accepted=False, note=why))
    above = ("chi2/dof = 8.4: the residual is above the estimated noise (model structure or variances suspect)",)
    said = dict(summary_warnings(small_result(order_steps=steps, warnings=above)))
    expected = f"the order search refused {m + 1} modes, which fit better (chi2 800 against 5000 with {m}): {why}"
    assert expected in said
    assert "--modes N" in said[expected] and "--band" in said[expected]
    assert not any("order search refused" in w for w, _ in summary_warnings(small_result(order_steps=steps)))
    worse = (steps[0], replace(steps[1], chi2=6000.0))
    assert not any("order search refused" in w
                   for w, _ in summary_warnings(small_result(order_steps=worse, warnings=above)))


def test_with_measured_variances_chi2_and_p_values():
    r = small_result(order_steps=STEPS, variance_source="measured (coherence)")
    md = format_report_md(r)
    assert _order_header(md) == "| modes | parameters | chi2 | dof | p-value | accepted |"
    assert "* variances: measured (coherence); chi2 and the ± values rest on them" in md


def test_each_warning_once_with_what_to_try_next():
    warn = (
        "structured refinement did not converge: max_nfev reached",
        "parameters on their bounds: pole_pair_0_damping",
        "structured refinement did not converge: max_nfev reached",
    )
    r = small_result(warnings=warn, converged=False, at_bound=("pole_pair_0_damping",))
    for text in (format_report_md(r), report_text(r)):
        assert text.count("did not converge: max_nfev reached") == 1
        assert text.count("parameters on their bounds") == 1  # at_bound does not add it again
        assert "NOT CONVERGED" in text or "**NO**" in text
        for option in ("--band", "--modes", "--integrators"):
            assert option in text
    bare = format_report_md(small_result(converged=False, iterations=400))
    assert bare.count("NOT CONVERGED after 400 iterations") == 1 and "--integrators" in bare
    assert advice_for("structured refinement did not converge") is not None
    assert advice_for("parameters on their bounds: delay_s") is not None
    assert advice_for("3 points repeat another point exactly") is None


def test_on_bound_flagged_in_table_model_json_and_report():
    r = small_result(at_bound=("pole_pair_0_damping",))
    md = format_report_md(r)
    row = next(line for line in md.splitlines() if line.startswith("pole damping"))
    assert row.split()[-2:] == ["(on", "bound)"] and "±" not in row
    assert "* parameters on their bounds: pole_pair_0_damping" in md
    assert '"(on bound)": the optimiser stopped' in md
    d = json.loads(model_json_text(r))
    assert d["uncertainty"]["at_bound"] == ["pole_pair_0_damping"]


def test_residual_far_above_the_estimated_noise_is_a_warning():
    r = small_result(with_variance=False)
    # rms per component from the fit figures (independent of advice.py)
    per_component = np.sqrt(((r.rms_db / (20 / np.log(10))) ** 2 + np.radians(r.rms_deg) ** 2) / 2)
    quiet = replace(r, noise_rms=per_component / 2.9)
    assert "above the estimated noise" not in format_report_md(quiet)
    loud = replace(r, noise_rms=per_component / 10.0)
    md = format_report_md(loud)
    assert md.count("above the estimated noise") == 1
    assert f"is {10.0:.3g}x the estimated noise" in md
    assert "* estimated noise:" in md
    assert json.loads(model_json_text(loud))["fit"]["noise_rms_np"] == pytest.approx(per_component / 10, rel=1e-12)


def test_undetermined_parameter_is_null_in_model_json_with_the_reason(tmp_path):
    r = small_result()
    pc = r.covariance
    mat = np.array(pc.matrix)
    k = pc.names.index("zero_pair_0_damping")
    mat[k, :] = np.nan
    mat[:, k] = np.nan
    mat[k, k] = np.inf
    cov = ParameterCovariance(pc.names, pc.coordinates, mat, undetermined=("zero_pair_0_damping",))
    unc = dict(r.uncertainty)
    unc["zero_pairs"] = [{"hz": unc["zero_pairs"][0]["hz"], "damping": float("inf")}]
    bad = replace(r, covariance=cov, uncertainty=unc)
    text = model_json_text(bad)  # allow_nan=False: would raise on inf
    d = json.loads(text)
    u = d["uncertainty"]
    assert u["zero_pairs"][0]["damping"] is None and "not determined" in u["null_means"]
    assert u["undetermined"] == ["zero_pair_0_damping"]
    assert u["covariance"]["names"] == list(pc.names)
    assert u["covariance"]["matrix"][k] == [None] * len(pc.names)
    back = ParameterCovariance.from_dict(u["covariance"])
    np.testing.assert_array_equal(back.matrix, mat)
    # the model file still loads with the extra keys
    (tmp_path / "model.json").write_text(text)
    m = read_model(tmp_path / "model.json")
    f = np.geomspace(10, 10000, 20)
    np.testing.assert_allclose(m.response(f).h, r.model.response(f).h, rtol=1e-12)
    md = format_report_md(bad)
    assert "(undetermined)" in md and md.count("not determined by the data") == 1


def test_correlation_property_matches_the_covariance():
    r = small_result()
    corr = r.correlation
    mat = np.asarray(r.covariance.matrix)
    sd = np.sqrt(np.diag(mat))
    np.testing.assert_allclose(corr, mat / np.outer(sd, sd), rtol=1e-12)
    assert small_result(covariance=None).correlation is None


def _continuous_phase_deg(model, f_hz):
    """Phase of the model as the sum of its factors' continuous phases (no
    unwrapping): delay, real factors (atan), pairs (atan2 of Q(j w))."""
    ph = (180.0 if model.dc_gain < 0 else 0.0) - 360.0 * f_hz * model.delay_s
    ph = ph - sum(np.degrees(np.arctan(f_hz / p)) for p in model.real_poles_hz)
    ph = ph + sum(np.degrees(np.arctan(f_hz / z)) for z in model.real_zeros_hz)
    for sign, pairs in ((-1.0, model.pole_pairs), (1.0, model.zero_pairs)):
        for p in pairs:
            x = f_hz / p.hz
            ph = ph + sign * np.degrees(np.arctan2(2 * p.damping * x, 1 - x * x))
    return ph


def test_fit_png_phase_on_the_data_branch_and_band_greyed():
    from stmid.plot.fit import plot_fit, plot_grid_hz

    # a long delay on a coarse grid: the data's own unwrapping loses turns, so
    # the model's branch must be moved onto the data's
    model = ResonantModel(-300.0, 2e-3, (800.0,), (), ((2000.0, 0.02),), ((2600.0, 0.03),), name="delayed")
    f = np.geomspace(10, 10000, 60)
    full = model.response(f)
    keep = (f >= 300) & (f <= 6000)
    data = full.select(keep)
    r = small_result()
    r = replace(r, model=model, data=data, full=full, keep=keep, uncertainty=None, covariance=None)
    fig = plot_fit(r)
    ax_p = fig.axes[1]
    line = next(ln for ln in ax_p.lines if ln.get_gid() == "model-phase")
    f_plot = plot_grid_hz(f)
    np.testing.assert_array_equal(line.get_xdata(), f_plot)
    truth = _continuous_phase_deg(model, f_plot)
    at = np.searchsorted(f_plot, f[keep])
    k = np.round(np.mean(full.phase_deg_unwrapped[keep] - truth[at]) / 360.0)
    assert k != 0  # the test means something: the branches differ
    np.testing.assert_allclose(line.get_ydata(), truth + 360.0 * k, rtol=0, atol=1e-9)
    # points outside the band grey, the band shaded, axes labelled with units
    grey = [ln for ln in ax_p.lines if ln.get_color() == "0.65"]
    assert len(grey) == 1
    np.testing.assert_array_equal(grey[0].get_xdata(), f[~keep])
    assert len(ax_p.patches) == 1
    span = ax_p.patches[0]  # a Rectangle in data x, axes y
    xs = np.array([span.get_x(), span.get_x() + span.get_width()])
    assert xs.min() == pytest.approx(f[keep][0], rel=1e-12) and xs.max() == pytest.approx(f[keep][-1], rel=1e-12)
    assert [ax.get_ylabel() for ax in fig.axes] == ["Magnitude (dB)", "Phase (deg)", "Residual (dB)", "Residual (deg)"]
    assert fig.axes[3].get_xlabel() == "Frequency (Hz)"


def test_strong_correlations_listed_in_the_report():
    r = small_result()
    names = r.covariance.names
    mat = np.eye(len(names))
    a, b = names.index("pole_pair_0_hz"), names.index("zero_pair_0_hz")
    mat[a, b] = mat[b, a] = -0.99
    cov = ParameterCovariance(names, r.covariance.coordinates, mat)
    md = format_report_md(replace(r, covariance=cov))
    assert "Correlations above 0.95 in magnitude: pole_pair_0_hz / zero_pair_0_hz -0.990." in md
    assert "Correlations above" not in format_report_md(replace(r, covariance=ParameterCovariance(names, cov.coordinates, np.eye(len(names)))))
