"""fit_plant on real third-party analyzer exports (tests/data/real, MANIFEST.md there).

None of them carries variances: the fit estimates them from the data
(stmid.noise.local_noise) and is judged against that estimate. Independent
truth: the values the MANIFEST states for each measurement (a peak, a level
at a frequency), and the data's own points.
"""

from __future__ import annotations

import warnings
from pathlib import Path

import numpy as np
import pytest

from stmid.fit import FitWarning, fit_plant
from stmid.fit.pipeline import model_is_stable
from stmid.fit.support import OVERDAMPED, SPIKE_FACTOR, unsupported_pairs
from stmid.fit.structured import POLE_DAMPING_BOUNDS
from stmid.io.read import read_frf

REAL = Path(__file__).parent / "data" / "real"

#: Each file with only the hints its format needs (a headerless dump's columns).
CASES = {
    "lc_filter": ("bode100_lc_filter_gain.csv", {}),
    "converter": ("waveforms_ad2_converter_openloop.csv", {"channel": "Channel 2"}),
    "sr785_servo": ("sr785_ligo40m_cm_servo_olg.dat", {"columns": ["freq_hz", "mag_db", "phase_deg"]}),
    "loudspeaker": ("speakerbench_L16RNX_0g_impedance.zma", {"columns": ["freq_hz", "mag_lin", "phase_deg"]}),
}

_FITS: dict[str, object] = {}


def _read(name):
    fname, kw = CASES[name]
    return read_frf(REAL / fname, **kw)


def _fit(name):
    if name not in _FITS:
        with warnings.catch_warnings():
            # the honest warnings (residual above the noise where the model
            # class cannot follow the data) are checked below, not errors here
            warnings.simplefilter("ignore", FitWarning)
            _FITS[name] = fit_plant(_read(name))
    return _FITS[name]


@pytest.mark.parametrize("name", sorted(CASES))
def test_real_export_fit_is_stable_converged_and_no_damping_on_a_bound(name):
    r = _fit(name)
    g = r.data
    assert model_is_stable(r.model)
    assert r.converged or name == "loudspeaker"  # see the test below
    lo, hi = POLE_DAMPING_BOUNDS
    for p in r.model.pole_pairs:
        assert SPIKE_FACTOR * lo < p.damping < OVERDAMPED, p
    assert not [n for n in r.at_bound if n.endswith("_damping")]
    poles, zeros = unsupported_pairs(r.model, g)
    assert poles == [] and zeros == []
    # chi2/dof is against the variance estimated from the data
    assert "estimated from the data" in r.variance_source
    assert r.chi2_per_dof is not None


def test_lc_filter_resonance_where_the_manifest_says_and_at_the_noise():
    # MANIFEST: resonant peak +9.9 dB at about 994 Hz; a passive LC low-pass has unit DC gain
    r = _fit("lc_filter")
    f = np.geomspace(500, 2000, 3001)
    h = r.model.response(f)
    k = int(np.argmax(h.mag_db))
    assert f[k] == pytest.approx(994.0, rel=0.02)
    assert h.mag_db[k] == pytest.approx(9.9, abs=0.2)
    assert abs(r.model.dc_gain_db) < 0.1
    # within 0.5 dB / 3 deg rms, and the residual not more than 3x the
    # estimated noise (the level at which the fit itself warns)
    assert r.rms_db < 0.5 and r.rms_deg < 3.0
    assert r.chi2_per_dof < 3.0**2
    assert not any("far above the estimated noise" in w for w in r.warnings)
    # every parameter determined by the data: no two coincident real poles
    # and two coincident real zeros (a pole and a zero too many, which the
    # pruning's joint removal takes out; before it, 4 of 14 parameters here
    # had infinite standard deviations)
    assert not any("not determined" in w for w in r.warnings)
    for roots in (r.model.real_poles_hz, r.model.real_zeros_hz):
        x = np.sort(np.abs(roots))
        assert np.all(np.diff(x) > 0.01 * x[1:]), roots
    assert np.all(np.isfinite(r.uncertainty["real_poles_hz"])) and np.all(np.isfinite(r.uncertainty["real_zeros_hz"]))


def test_servo_levels_where_the_manifest_says_and_its_integrators():
    # MANIFEST: +35 dB at the bottom (30 Hz) down to -28 dB at the top; the
    # copied last row (the 30 Hz values at 108.5 kHz) is left out
    r = _fit("sr785_servo")
    g = _read("sr785_servo")
    assert not r.keep[-1]
    at = r.model.response(g.f_hz[[0, -2]]).mag_db
    np.testing.assert_allclose(at, g.mag_db[[0, -2]], atol=1.0)
    assert at[0] == pytest.approx(35.0, abs=1.0) and at[1] == pytest.approx(-28.0, abs=1.5)
    # the low-frequency end falls at -40 dB/decade: the model carries
    # integrators (not a real pole at 0 +- 650 Hz) and its gain is determined
    assert r.model.integrators >= 2
    assert r.uncertainty["dc_gain_db"] < 3.0
    assert not [n for n in r.at_bound if n.startswith("real_pole")]
    # its slope over the lowest 0.3 decades is the data's (straight-line fits
    # of the file's dB against log f, over the same points)
    low = g.f_hz[:-1] <= 30.0 * 10**0.3
    slope = lambda db: np.polyfit(np.log10(g.f_hz[:-1][low]), db, 1)[0]
    assert slope(r.model.response(g.f_hz[:-1][low]).mag_db) == pytest.approx(slope(g.mag_db[:-1][low]), abs=2.0)
    assert 0.7 <= r.chi2_per_dof <= 1.5


def test_converter_loop_has_its_integrator_and_no_spikes_between_points():
    # MANIFEST: +33.6 dB at 100 Hz; an open-loop gain with an integrator (-20 dB/dec, -90 deg)
    r = _fit("converter")
    g = _read("converter")
    assert r.model.integrators == 1
    assert r.model.response([100.0]).mag_db[0] == pytest.approx(33.6, abs=0.5)
    # no model excursion between the points: on a 20x finer grid the model's
    # magnitude stays within 3 dB of the interpolated data below 20 kHz
    # (above, the export's own scatter is 1-10 dB)
    f = np.geomspace(g.f_hz[0], 20_000.0, 2000)
    data_db = np.interp(np.log(f), np.log(g.f_hz), g.mag_db)
    assert np.max(np.abs(r.model.response(f).mag_db - data_db)) < 3.0


def test_loudspeaker_rms_far_above_its_noise_is_a_warning():
    # a voice coil's impedance rises as f^0.7 (semi-inductance), which no
    # rational model follows to the file's 4-digit print resolution: the fit
    # says so instead of staying silent. MANIFEST: peak of 29.0 ohm at 45 Hz.
    r = _fit("loudspeaker")
    assert any("far above the estimated noise" in w for w in r.warnings)
    f = np.geomspace(20, 100, 2001)
    mag = np.abs(r.model.response(f).h)
    assert f[int(np.argmax(mag))] == pytest.approx(45.0, rel=0.05)
    assert mag.max() == pytest.approx(29.0, rel=0.02)


@pytest.mark.parametrize("seed", [0, 1])
def test_servo_fit_does_not_hang_on_rounding(seed):
    # the 6-mode servo loop once fell to 1 mode when a rounding-level change of a
    # delay seed made its best 2-mode start prune to an inadmissible model (see
    # stmid.fit.search.next_admissible); the data perturbed by 1e-11 relative
    # (the copied last row kept a copy of the first) must give the same order and residual
    base = _fit("sr785_servo")
    g = _read("sr785_servo")
    rng = np.random.default_rng(seed)
    h = g.h * (1 + 1e-11 * rng.standard_normal(len(g)))
    h[-1] = h[0]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", FitWarning)
        r = fit_plant(g.with_(h=h))
    # the order is the search's own answer (6 today), so it is held to the data's noise
    # instead: the regression's 1 mode left chi2/dof 63 against the noise estimated from
    # the data; the order found must bring it below 2
    assert r.modes == base.modes > 1 and base.chi2_per_dof < 2
    assert r.chi2_per_dof == pytest.approx(base.chi2_per_dof, rel=1e-6, abs=0)


def test_servo_pairs_on_the_first_point_are_named():
    """The 6-mode servo fit keeps a pole/zero pair at 30.2/30.5 Hz whose
    half-power bands hold only the file's first point (30 Hz, 26 deg off the
    next one): supported by the edge rule, and now named in a warning. The
    truth: the pairs' bands f(1 +- zeta) and the file's grid."""
    from stmid.fit.support import MIN_POINTS_IN_BAND, edge_pairs, half_power_band

    r = _fit("sr785_servo")
    f = r.data.f_hz
    named = edge_pairs(r.model, r.data)
    by_hand = []
    for kind, pairs in (("pole", r.model.pole_pairs), ("zero", r.model.zero_pairs)):
        for p in pairs:
            lo, hi = p.hz * (1 - abs(p.damping)), p.hz * (1 + abs(p.damping))
            if (lo < f[0] or hi > f[-1]) and np.count_nonzero((f >= lo) & (f <= hi)) < MIN_POINTS_IN_BAND:
                by_hand.append(f"{kind} pair at {p.hz:.4g} Hz")
    assert named == by_hand and len(named) == 2
    # the truth of "rests on the first point": each named pair's band holds the file's first point, and no other
    pairs = [p for p in r.model.pole_pairs + r.model.zero_pairs if f"pair at {p.hz:.4g} Hz" in " ".join(named)]
    for lo, hi in (half_power_band(p) for p in pairs):
        assert lo < f[0] <= hi and np.count_nonzero((f >= lo) & (f <= hi)) == 1
    assert any(w.startswith(", ".join(named) + ": at an edge of the band") for w in r.warnings)
    # the other real exports have none
    for name in ("lc_filter", "converter", "loudspeaker"):
        assert edge_pairs(_fit(name).model, _fit(name).data) == []


def test_sr785_copied_last_row_is_reported():
    # the GPIB dump's last line (108538.7 Hz) carries the first point's values (30 Hz) digit for digit
    from stmid.fit.guard import repeated_points

    g = _read("sr785_servo")
    msgs = repeated_points(g)
    assert len(msgs) == 1 and "108539 Hz repeats the one at 30 Hz" in msgs[0]
    np.testing.assert_array_equal(g.h[-1], g.h[0])


@pytest.mark.parametrize("fname,channel", [("keysight_n5242a_resonator_36mm.s2p", "S21"),
                                           ("mokugo_fra_47R_100R_shunt.csv", "Math")])
def test_the_order_after_a_refused_one_is_not_the_refused_model_again(fname, channel):
    # On both files an order is refused (a pole pair overdamped: two real
    # poles, not a mode). The next order used to grow the last accepted model
    # (one pair fewer) by a single pair: the refused order's model again,
    # refitted and reported a second time under the higher order (same chi2,
    # same parameter count). Each reported fit is now of its own order.
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", FitWarning)
        r = fit_plant(read_frf(REAL / fname, channel=channel))
    refused = [s for s in r.order_steps if not s.accepted and np.isfinite(s.chi2)]
    assert refused, "the premise: an order is refused on this file"
    finite = [(round(s.chi2, 6), s.n_params) for s in r.order_steps if np.isfinite(s.chi2)]
    assert len(set(finite)) == len(finite), r.order_steps
    if fname.startswith("keysight"):
        # its real zero ends 6e-10 inside the bound -f_min/100 (1 GHz / 100): on
        # the bound, and said so (it was reported as an ordinary "-10 +- 72 MHz")
        from stmid.fit.structured import REAL_MIN_DIVISOR

        assert r.model.real_zeros_hz == pytest.approx((-r.data.f_hz[0] / REAL_MIN_DIVISOR,), rel=1e-8)
        assert r.at_bound == ("real_zero_0",)
        assert "parameters on their bounds: real_zero_0" in r.warnings
