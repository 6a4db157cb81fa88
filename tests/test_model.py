"""ResonantModel: evaluation against closed forms, conversions, JSON contract."""

import json

import numpy as np
import pytest

from stmid import InputError, Pair, ResonantModel
from stmid.reference import lyding, omicron, pyadkin, scanner
from stmid.units import TWO_PI

F_HZ = np.array([1.0, 37.0, 468.0, 1000.0, 1880.0, 4100.0, 9110.0, 15000.0])


def test_pyadkin_matches_eq_3_14_written_out():
    m = pyadkin()
    s = 2j * np.pi * F_HZ
    c = 10 ** (56.9 / 20)

    def q(f, z):
        x = s / (2 * np.pi * f)
        return x**2 + 2 * z * x + 1

    truth = (
        c * np.exp(-s * 70e-6) * (s / (2 * np.pi * 11e3) + 1) / (s / (2 * np.pi * 1.1e3) + 1)
        * q(8.65e3, 0.0085) * q(9.69e3, 0.015) / (q(8.25e3, 0.005) * q(9.11e3, 0.0035) * q(12.2e3, 0.025))
    )
    np.testing.assert_allclose(m.evaluate_s(s), truth, rtol=1e-12)
    assert m.dc_gain_db == pytest.approx(56.9, abs=1e-12)


def test_omicron_from_eq_3_15():
    m = omicron()
    s = 2j * np.pi * F_HZ
    truth = -7.57e8 * (s**2 - 64550 * s + 1.35e9) / ((s + 13270) * (s + 3135) * (s**2 + 2853 * s + 2.418e7))
    np.testing.assert_allclose(m.evaluate_s(s), truth, rtol=1e-10)
    assert m.dc_gain == pytest.approx(-7.57e8 * 1.35e9 / (13270 * 3135 * 2.418e7), rel=1e-10)
    # right-half-plane zero pair: negative damping, omega_n = sqrt(1.35e9)
    (zp,) = m.zero_pairs
    assert zp.damping == pytest.approx(-64550 / (2 * np.sqrt(1.35e9)), rel=1e-10)
    assert zp.hz == pytest.approx(np.sqrt(1.35e9) / (2 * np.pi), rel=1e-10)
    assert m.delay_s == 0.0


def test_lyding_table_3_1_values():
    m = lyding()
    assert [p.hz for p in m.pole_pairs] == [468, 1520, 1880, 2780, 4010]
    assert [p.damping for p in m.zero_pairs] == [0.003, 0.010, 0.002, 0.001, 0.001]
    assert m.response([1e-6]).h[0] == pytest.approx(213.0, rel=1e-6)


@pytest.mark.parametrize("make", [lyding, pyadkin, omicron])
def test_zpk_and_polynomials_reproduce_response(make):
    m = make()
    s = 2j * np.pi * F_HZ
    z, p, k = m.zpk()
    zpk_val = k * np.prod(s[:, None] - z[None, :], axis=1) / np.prod(s[:, None] - p[None, :], axis=1)
    rational = m.rational_s(s)
    np.testing.assert_allclose(zpk_val, rational, rtol=1e-9)
    num, den = m.polynomials()
    np.testing.assert_allclose(np.polyval(num, s) / np.polyval(den, s), rational, rtol=1e-7)


@pytest.mark.parametrize("make", [lyding, pyadkin])
def test_to_control_with_pade(make):
    m = make()
    tf = m.to_control(pade_order=8)
    f = np.array([10.0, 100.0, 1000.0, 3000.0])
    # a Pade of order 8 matches e^{-sT} closely while omega*T < ~6
    np.testing.assert_allclose(tf(2j * np.pi * f), m.evaluate_s(2j * np.pi * f), rtol=1e-6)
    with pytest.raises(InputError, match="pade_order"):
        m.to_control(pade_order=0)


def test_from_polynomials_round_trip():
    m = pyadkin()
    num, den = m.polynomials()
    back = ResonantModel.from_polynomials(num, den, delay_s=m.delay_s)
    for a, b in zip(back.pole_pairs, m.pole_pairs):
        assert a.hz == pytest.approx(b.hz, rel=1e-9)
        assert a.damping == pytest.approx(b.damping, rel=1e-6)
    assert back.real_zeros_hz[0] == pytest.approx(11e3, rel=1e-9)
    with pytest.raises(InputError, match="s = 0"):
        ResonantModel.from_polynomials([1.0], [1.0, 0.0])


@pytest.mark.parametrize("make", [lyding, pyadkin, omicron])
def test_json_round_trip(make):
    m = make()
    d = json.loads(json.dumps(m.to_dict(fit={"n_points": 3})))
    for key in ("stmid_model", "form", "dc_gain", "dc_gain_db", "delay_s", "real_poles_hz",
                "real_zeros_hz", "pole_pairs", "zero_pairs", "fit", "uncertainty"):
        assert key in d
    assert d["uncertainty"] is None
    assert [p["hz"] for p in d["pole_pairs"]] == sorted(p["hz"] for p in d["pole_pairs"])
    assert ResonantModel.from_dict(d) == m


def test_from_dict_errors():
    d = pyadkin().to_dict()
    with pytest.raises(InputError, match="stmid_model"):
        ResonantModel.from_dict({**d, "stmid_model": 7})
    bad = dict(d)
    del bad["zero_pairs"]
    with pytest.raises(InputError, match="zero_pairs"):
        ResonantModel.from_dict(bad)
    with pytest.raises(InputError, match="damping"):
        ResonantModel.from_dict({**d, "pole_pairs": [{"hz": 10.0}]})
    with pytest.raises(InputError, match="damping"):
        Pair(100.0, 1.5)


def test_with_dc_gain_db_keeps_sign_and_dynamics():
    m = omicron().with_dc_gain_db(60.0)
    assert m.dc_gain == pytest.approx(-1000.0, rel=1e-12)
    ratio = m.evaluate_s(2j * np.pi * F_HZ) / omicron().evaluate_s(2j * np.pi * F_HZ)
    np.testing.assert_allclose(ratio, 1000.0 / abs(omicron().dc_gain), rtol=1e-12)


def test_scanner_lookup():
    assert scanner("Pyadkin") == pyadkin()
    with pytest.raises(InputError, match="lyding"):
        scanner("binnig")


def test_rhp_poles_hz_against_the_characteristic_roots():
    """The right-half-plane poles are the roots of the denominator with a
    positive real part (numpy's polynomial roots as the truth)."""
    m = ResonantModel(2.0, real_poles_hz=(-300.0, 50.0), pole_pairs=((8000.0, -0.01), (1200.0, 0.05)),
                      zero_pairs=((900.0, -0.3),))
    den = np.polymul(np.polymul([1 / (TWO_PI * -300.0), 1], [1 / (TWO_PI * 50.0), 1]),
                     np.polymul([1 / (TWO_PI * 8000.0) ** 2, 2 * -0.01 / (TWO_PI * 8000.0), 1],
                                [1 / (TWO_PI * 1200.0) ** 2, 2 * 0.05 / (TWO_PI * 1200.0), 1]))
    rhp = sorted({round(abs(r) / TWO_PI, 6) for r in np.roots(den) if r.real > 0})
    assert sorted(m.rhp_poles_hz) == pytest.approx(rhp, rel=1e-9)  # 300 Hz and |s| of the 8 kHz pair
    assert pyadkin().rhp_poles_hz == () and omicron().rhp_poles_hz == ()  # a RHP zero pair is no pole


def test_write_model_writes_only_what_read_model_reads(tmp_path):
    """A file stmid writes reads back: a delay over 1 s was written and then
    refused by read_model; it is refused when writing now, and nothing is
    written. A four-integrator loop's C (in (rad/s)^4) is no longer out of range."""
    from stmid.io.modelfile import read_model, write_model

    path = tmp_path / "m.json"
    with pytest.raises(InputError, match=r"cannot write this model as model.json: delay_s must be .* 0 <= x <= 1 s"):
        write_model(ResonantModel(1.0, 2.0), path)
    assert not path.exists()
    m = ResonantModel(1e23, integrators=4, pole_pairs=((5e4, 0.1),))
    write_model(m, path)
    assert read_model(path) == m


@pytest.mark.parametrize("make, needle", [
    (lambda: ResonantModel("213"), "dc_gain must be a number, got '213'"),
    (lambda: ResonantModel(1.0, real_poles_hz=1000.0), "real poles must be a sequence, got 1000.0"),
    (lambda: ResonantModel(1.0, pole_pairs=[(1.0, 0.1, 3.0)]), r"a pair is \(hz, damping\), got \(1\.0, 0\.1, 3\.0\)"),
    (lambda: ResonantModel(1.0, zero_pairs=[{"hz": "9 kHz", "damping": 0.1}]), "pair hz must be a number"),
    (lambda: ResonantModel.from_dict([1, 2]), "a model is a mapping .*, got list"),
    (lambda: ResonantModel.from_dict(None), "a model is a mapping .*, got NoneType"),
])
def test_wrong_types_are_input_errors(make, needle):
    """They were Python's TypeError, ValueError (unpacking) or AttributeError."""
    with pytest.raises(InputError, match=needle):
        make()


def test_numpy_numbers_are_numbers():
    m = ResonantModel(np.float32(2.0), np.float64(1e-5), real_poles_hz=np.array([500.0]),
                      pole_pairs=[(np.float64(3000.0), np.float32(0.05))])
    assert m.dc_gain == 2.0 and m.real_poles_hz == (500.0,) and m.pole_pairs[0].hz == 3000.0


def test_the_kind_predicates():
    """stmid.validate.is_integer / is_real: numpy's numbers count, bools and strings do not."""
    from stmid.validate import is_integer, is_real

    assert [is_integer(v) for v in (3, np.int64(3), True, 3.0, "3", None)] == [True, True, False, False, False, False]
    assert [is_real(v) for v in (3, 2.5, np.float32(2.5), np.int8(1), False, "2.5", None, 1j)] == [
        True, True, True, True, False, False, False, False]
