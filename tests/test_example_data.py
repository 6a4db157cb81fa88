"""The example campaigns in data/ (made by the simulator, scripts/make_example_data.py).

* They are what the script makes: a fresh simulation of Pyadkin with the
  script's seed and dialects equals the committed files (rtol 1e-8: the
  files carry 11 significant digits).
* ``stmid fit`` recovers each one's ``truth_model.json`` (the small-signal
  plant the simulator was built from) within the fitting issue's tolerances,
  with chi2/dof near 1 (the stated variances are the simulated scatter).
"""

from __future__ import annotations

import importlib.util
import warnings
from pathlib import Path

import numpy as np
import pytest
from _fit_data import assert_recovers

from stmid.fit import FitWarning, fit_plant
from stmid.io.campaign import load_campaign
from stmid.io.modelfile import read_model

ROOT = Path(__file__).resolve().parents[1]
DATA = ROOT / "data"


def _script():
    spec = importlib.util.spec_from_file_location("make_example_data", ROOT / "scripts" / "make_example_data.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_dialects_differ_between_campaigns():
    """Three analyzer styles: comma CSV, German CSV for Pyadkin's u sweep,
    tab-separated real/imag in kHz for Omicron."""
    assert "Frequency (Hz),Magnitude (dB),Phase (deg),Coherence" in (DATA / "lyding" / "u2y.csv").read_text()
    assert "Frequenz (Hz);Betrag (dB);Phase (°);Kohärenz" in (DATA / "pyadkin" / "u2y.csv").read_text("utf-8")
    assert "Frequency (kHz)\tReal\tImag\tCoherence" in (DATA / "omicron" / "u2y.txt").read_text()


def test_pyadkin_is_what_the_script_makes(tmp_path):
    script = _script()
    from stmid.sim.campaign import simulate_campaign

    simulate_campaign(tmp_path / "p", scanner="pyadkin", seed=script.SEED, dialect=script.DIALECTS["pyadkin"])
    fresh, kept = load_campaign(tmp_path / "p"), load_campaign(DATA / "pyadkin")
    for key in ("r2y", "r2w", "u2y", "u2w"):
        a, b = fresh.frf(key), kept.frf(key)
        np.testing.assert_allclose(a.f_hz, b.f_hz, rtol=1e-10, atol=0)
        np.testing.assert_allclose(a.h, b.h, rtol=1e-8, atol=0, err_msg=key)
    manifest = (DATA / "pyadkin" / "campaign.toml").read_text()
    assert (tmp_path / "p" / "campaign.toml").read_text() == manifest
    assert 'noise = "output"' in manifest and "enabled = false" in manifest


@pytest.mark.slow
@pytest.mark.parametrize("name", ["lyding", "pyadkin", "omicron"])
def test_fit_recovers_the_simulated_plant(name):
    """Measured on the committed files: chi2/dof 1.21 (Lyding), 1.19
    (Pyadkin), 1.12 (Omicron); asserted in [0.8, 1.5]."""
    est = load_campaign(DATA / name).plant()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", FitWarning)  # isolated disagreeing points down-weighted
        res = fit_plant(est.g, g1=est.g1, g2=est.g2)
    assert res.converged
    assert_recovers(res.model, res.uncertainty, read_model(DATA / name / "truth_model.json"))
    assert 0.8 <= res.chi2_per_dof <= 1.5


@pytest.mark.parametrize("name", ["lyding", "pyadkin", "omicron"])
def test_k1_k2_match_the_declared_digital_pi(name):
    # The simulator runs a Tustin PI (stmid.sim.controller) and declares it ([controller]
    # integrator = "tustin"): K1, K2 then match it to the noise. Measured median |dev|
    # 0.042 / 0.036 / 0.011 deg (Lyding / Pyadkin / Omicron); against the continuous K(s)
    # the same data give 0.19 / 0.69 / 0.09 deg.
    from dataclasses import replace

    from stmid.quality import controller_check

    camp = load_campaign(DATA / name)
    assert camp.declared_pi.integrator == "tustin" and camp.declared_pi.fs_hz == 50_000.0
    chk = controller_check(camp.controller())
    assert chk.median_deg < 0.08 and chk.median_db < 0.01
    assert "tustin integrator at 50000 Hz" in chk.describe()
    continuous = replace(camp.declared_pi, integrator="continuous", fs_hz=None)
    cont = controller_check(replace(camp, declared_pi=continuous).controller())
    assert cont.median_deg > 1.5 * chk.median_deg


def test_low_snr_z_flags_are_not_counted():
    # data/omicron: G1 and G2 differ by z = 3.0-3.3 at 12.6 kHz, where G2's SNR is 11 dB (first-order
    # propagation of a ratio understates its tails there); the agreement summary counts flags only
    # over the points with SNR >= 20 dB in both, as its dB statistics do
    from stmid.quality import SNR_MIN_DB, Z_SCORE_LIMIT, agreement

    est = load_campaign(DATA / "omicron").plant()
    k = int(np.argmin(np.abs(est.g.f_hz - 12_600.0)))
    assert est.z_score[k] > Z_SCORE_LIMIT
    snr_g2_db = 10 * np.log10(np.abs(est.g2.h[k]) ** 2 / est.g2.variance[k])
    assert snr_g2_db < SNR_MIN_DB
    a = agreement(est)
    assert a.n_beyond == 0 and a.n_used < a.n_points
    assert "all these points agree within 3 sigma" in a.describe()
