"""fit_plant on real third-party analyzer exports (../shared/data/real).

None of them carries variances; the noise level is estimated from each
file's point-to-point scatter (stmid.fit.noise.scatter_variance). The issue's
criterion: a stable model whose residual is at the data's noise level or
below 0.5 dB / 3 deg rms.
"""

from __future__ import annotations

import warnings
from pathlib import Path

import numpy as np
import pytest

from stmid.fit import FitWarning, fit_plant
from stmid.fit.noise import scatter_variance
from stmid.fit.pipeline import model_is_stable
from stmid.units import DB_PER_NEPER

REAL = Path(__file__).resolve().parents[2] / "shared" / "data" / "real"

CASES = {
    "lc_filter": ("bode100_lc_filter_gain.csv", {}),
    "converter": ("waveforms_ad2_converter_openloop.csv", {"channel": "Channel 2"}),
    "sr785_servo": ("sr785_ligo40m_cm_servo_olg.dat", {"columns": ["freq_hz", "mag_db", "phase_deg"]}),
    "loudspeaker": ("speakerbench_L16RNX_0g_impedance.zma", {"columns": ["freq_hz", "mag_lin", "phase_deg"]}),
}


def _read(name):
    from stmid.io.read import read_frf

    fname, kw = CASES[name]
    path = REAL / fname
    if not path.exists():
        pytest.skip(f"{path} not present")
    return read_frf(path, **kw)


@pytest.mark.parametrize(
    "name",
    [
        "lc_filter",
        "loudspeaker",
        pytest.param("converter", marks=pytest.mark.slow),
        pytest.param("sr785_servo", marks=pytest.mark.slow),
    ],
)
def test_real_export_fit_is_stable_and_at_noise_or_below_half_db_three_deg(name):
    g = _read(name)
    with warnings.catch_warnings():
        # suspect-parameter warnings (dampings on bounds) are expected on real data
        warnings.simplefilter("ignore", FitWarning)
        r = fit_plant(g)
    assert model_is_stable(r.model)
    assert r.converged
    noise = np.median(np.sqrt(scatter_variance(g) / 2.0) / np.abs(g.h))
    noise_db, noise_deg = DB_PER_NEPER * noise, np.degrees(noise)
    at_noise = r.rms_db <= 1.5 * noise_db and r.rms_deg <= 1.5 * noise_deg
    assert at_noise or (r.rms_db < 0.5 and r.rms_deg < 3.0), (r.rms_db, r.rms_deg, noise_db, noise_deg)
    # the stated noise estimate is in the notes
    assert any("scatter" in n for n in r.notes)


def test_lc_filter_resonance_where_the_manifest_says():
    # MANIFEST: resonant peak +9.9 dB at about 994 Hz
    g = _read("lc_filter")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", FitWarning)
        r = fit_plant(g)
    f = np.geomspace(500, 2000, 3001)
    h = r.model.response(f)
    k = int(np.argmax(h.mag_db))
    assert f[k] == pytest.approx(994.0, rel=0.02)
    assert h.mag_db[k] == pytest.approx(9.9, abs=0.5)
    assert abs(r.model.dc_gain_db) < 0.1  # a passive LC low-pass has unit DC gain


def test_sr785_copied_last_row_is_reported():
    # the GPIB dump's last line (108538.7 Hz) carries the first point's values (30 Hz) digit for digit
    from stmid.fit.guard import repeated_points

    g = _read("sr785_servo")
    msgs = repeated_points(g)
    assert len(msgs) == 1 and "108539 Hz repeats the one at 30 Hz" in msgs[0]
    np.testing.assert_array_equal(g.h[-1], g.h[0])
