"""``stmid pimap`` end to end: files in, plot and SPEC §7 JSON out, bad input exits 2."""

from __future__ import annotations

import json

import numpy as np
import pytest

from stmid.cli import main
from stmid.io import write_frf
from stmid.io.modelfile import write_model
from stmid.reference import lyding, pyadkin
from test_pimap import Brute, sampled_ki_stability_brute, truth_grid


@pytest.fixture()
def model_file(tmp_path):
    path = tmp_path / "model.json"
    write_model(pyadkin(), path)
    return path


def test_model_family_json_and_plot(tmp_path, model_file, capsys):
    out, js = tmp_path / "pimap.png", tmp_path / "pimap.json"
    rc = main([
        "pimap", str(model_file), "--out", str(out), "--json", str(js),
        "--wc-min", "1e3", "--wc-max", "1e5", "--n-wc", "5", "--dc-gain-range", "48:60", "--n-dc-gains", "3",
    ])
    assert rc == 0
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    d = json.loads(js.read_text())
    assert d["stmid_pimap"] == 1 and d["bandwidth_hz"] == 200.0 and d["ringing_db"] == 5.0
    assert [m["dc_gain_db"] for m in d["maps"]] == pytest.approx([48.0, 54.0, 60.0], rel=1e-12)
    np.testing.assert_allclose(d["wc_rad_s"], np.geomspace(1e3, 1e5, 5), rtol=1e-12)
    # Values against brute force at C = 48 dB, wc = 1e4 rad/s.
    m48 = pyadkin().with_dc_gain_db(48.0)
    f = np.unique(np.concatenate([np.geomspace(0.01, 1e6, 4000), *[
        np.linspace(p.hz * (1 - min(0.3, 15 * p.damping)), p.hz * (1 + min(0.3, 15 * p.damping)), 3200)
        for p in m48.pole_pairs + m48.zero_pairs]]))
    ring = Brute(m48, f).ring(1e4, 10 ** 0.25)
    assert d["maps"][0]["ki_ringing"][2] == pytest.approx(ring, rel=1e-3)
    # Robust region: lower from the lowest gain, upper from the highest (1/C scaling).
    assert d["robust"]["ki_lower"] == d["maps"][0]["ki_bandwidth"]
    up60 = [min(a, b) for a, b in zip(d["maps"][2]["ki_stability"], d["maps"][2]["ki_ringing"])]
    assert d["robust"]["ki_upper"] == pytest.approx(up60, rel=1e-12)
    assert "robust (all maps)" in capsys.readouterr().out


def test_negative_dc_gain_range_without_equals(tmp_path, model_file):
    """``--dc-gain-range -6:6`` (argparse alone takes ``-6:6`` for an option)
    gives the maps of the gains -6, 0, 6 dB, as ``--dc-gain-range=-6:6`` does."""
    common = ["--wc-min", "1e3", "--wc-max", "1e5", "--n-wc", "3", "--n-dc-gains", "3"]
    js_sep, js_eq = tmp_path / "sep.json", tmp_path / "eq.json"
    assert main(["pimap", str(model_file), "--json", str(js_sep), "--dc-gain-range", "-6:6", *common]) == 0
    assert main(["pimap", str(model_file), "--json", str(js_eq), "--dc-gain-range=-6:6", *common]) == 0
    d = json.loads(js_sep.read_text())
    assert [m["dc_gain_db"] for m in d["maps"]] == pytest.approx([-6.0, 0.0, 6.0], rel=0, abs=1e-12)
    assert d == json.loads(js_eq.read_text())


def test_negative_value_join_leaves_other_arguments():
    from stmid.cli import _join_negative_values, build_parser

    parser = build_parser()
    argv = ["pimap", "m.json", "--dc-gain-db", "-6", "-3", "--dc-gain-range", "-1e1:-2.5", "--", "--band", "-1:2"]
    # --dc-gain-db takes several values: argparse reads -6 and -3 itself
    assert _join_negative_values(parser, argv) == [
        "pimap", "m.json", "--dc-gain-db", "-6", "-3", "--dc-gain-range=-1e1:-2.5", "--", "--band", "-1:2"]
    # every single-value option of every command (and litho's actions) is known
    fit = ["fit", "--plant", "g.csv", "--band", "-1:2"]
    assert _join_negative_values(parser, fit)[-1] == "--band=-1:2"
    iz = ["lbh", "--iz", "z.dat", "--z-range", "-100:100", "--z-range-pm", "-5:5"]
    assert _join_negative_values(parser, iz)[3:] == ["--z-range=-100:100", "--z-range-pm=-5:5"]
    # negative numbers argparse would take for an option: exponents, a leading point
    rec = ["litho", "analyze", "r.dat", "--z-m-per-v", "-1e-9", "--speed-nm-s", "-.5", "--out", "-x"]
    assert _join_negative_values(parser, rec)[3:] == ["--z-m-per-v=-1e-9", "--speed-nm-s=-.5", "--out", "-x"]
    args = parser.parse_args(_join_negative_values(parser, rec[:5] + ["--out", "o"]))
    assert args.z_m_per_v == -1e-9
    # several values: exponent forms written out in plain decimals, the same doubles
    many = ["pimap", "m.json", "--json", "j", "--dc-gain-db", "-1e1", "-2.5E-3", "4e1", "-6"]
    joined = _join_negative_values(parser, many)
    assert joined[-4:] == ["-10", "-0.0025", "4e1", "-6"]
    assert parser.parse_args(joined).dc_gain_db == [-1e1, -2.5e-3, 4e1, -6.0]


def test_resonance_spread_plant_set(tmp_path, model_file):
    js = tmp_path / "p.json"
    rc = main(["pimap", str(model_file), "--json", str(js), "--n-wc", "3", "--wc-min", "1e3", "--wc-max", "1e5",
               "--resonance-spread", "0.1", "--dc-gain-db", "53.1"])
    assert rc == 0
    d = json.loads(js.read_text())
    assert [m["plant"] for m in d["maps"]] == ["pyadkin x0.9", "pyadkin x1", "pyadkin x1.1"]
    ups = np.array([[min(a, b) for a, b in zip(m["ki_stability"], m["ki_ringing"])] for m in d["maps"]])
    np.testing.assert_allclose(d["robust"]["ki_upper"], ups.min(axis=0), rtol=1e-12)


def test_frf_input(tmp_path):
    f = truth_grid(lyding(), f_min=5.0, f_max=40_000.0)
    frf = tmp_path / "plant.csv"
    write_frf(lyding().response(f, name="G"), frf)
    js = tmp_path / "p.json"
    rc = main(["pimap", "--frf", str(frf), "--json", str(js), "--wc-min", "1e3", "--wc-max", "1e5", "--n-wc", "3"])
    assert rc == 0
    d = json.loads(js.read_text())
    assert d["maps"][0]["dc_gain_db"] == pytest.approx(lyding().dc_gain_db, abs=1e-3)
    ref = Brute(lyding(), f)
    assert d["maps"][0]["ki_ringing"][1] == pytest.approx(ref.ring(1e4, 10 ** 0.25), rel=1e-3)


def test_sampled_option(tmp_path, model_file):
    js = tmp_path / "s.json"
    rc = main(["pimap", str(model_file), "--json", str(js), "--n-wc", "3", "--wc-min", "1e3", "--wc-max", "1e5",
               "--sampled", "--fs", "50000"])
    assert rc == 0
    d = json.loads(js.read_text())
    assert d["controller"]["analysis"] == "sampled" and d["controller"]["fs_hz"] == 50000.0
    # the sampled loop's gain margin by brute force (python-control's discrete PI x hold);
    # the plain continuous PI differs from it by up to 15 % on these three wc
    want = [sampled_ki_stability_brute(pyadkin(), wc, 50_000.0) for wc in (1e3, 1e4, 1e5)]
    np.testing.assert_allclose(d["maps"][0]["ki_stability"], want, rtol=1e-4)


@pytest.mark.parametrize(
    "argv, needle",
    [
        (["--wc-min", "1e5", "--wc-max", "1e3"], "inverted"),
        (["--ringing-db", "0"], "ringing_db must be > 0"),
        (["--bandwidth-hz", "-5"], "bandwidth_hz must be > 0"),
        (["--sampled", "--fs", "300"], "Nyquist"),
        (["--dc-gain-range", "60:48"], "inverted"),
        (["--dc-gain-range", "abc"], "not a range"),
        # a negative start reaches the range parser, not argparse's "expected one argument"
        (["--dc-gain-range", "-6:x"], "'-6:x' is not a range"),
        (["--dc-gain-range", "6:-6"], "inverted"),
        # sampled-data settings without --sampled were ignored (a continuous map)
        (["--fs", "20000"], "--fs applies to the sampled-data analysis"),
        (["--discretisation", "tustin"], "--discretisation applies to the sampled-data analysis"),
        (["--n-variants", "4"], "--n-variants applies to --resonance-spread"),
        (["--n-dc-gains", "9"], "--n-dc-gains applies to --dc-gain-range"),
        (["--resonance-spread", "0"], "need 0 < spread < 1"),
    ],
)
def test_bad_arguments_exit_2_and_write_nothing(tmp_path, model_file, capsys, argv, needle):
    js = tmp_path / "p.json"
    rc = main(["pimap", str(model_file), "--json", str(js), *argv])
    err = capsys.readouterr().err
    assert rc == 2 and needle in err and len(err.strip().splitlines()) == 1
    assert not js.exists()


def test_malformed_model_json(tmp_path, capsys):
    bad = tmp_path / "m.json"
    bad.write_text('{"stmid_model": 1,\n "dc_gain": }\n')
    js = tmp_path / "p.json"
    rc = main(["pimap", str(bad), "--json", str(js)])
    err = capsys.readouterr().err
    assert rc == 2 and f"{bad}:2:" in err and "malformed model JSON" in err
    assert not js.exists()
    assert bad.read_text() == '{"stmid_model": 1,\n "dc_gain": }\n'  # input untouched


def test_sparse_frf_warns_on_stderr(tmp_path, capsys):
    frf = tmp_path / "sparse.csv"
    write_frf(lyding().response(np.geomspace(5.0, 40_000.0, 3000), name="G"), frf)
    rc = main(["pimap", "--frf", str(frf), "--json", str(tmp_path / "p.json"), "--n-wc", "3",
               "--wc-min", "1e3", "--wc-max", "1e5"])
    assert rc == 0
    err = capsys.readouterr().err.splitlines()
    assert err and all(t.startswith("stmid: warning: ") for t in err)  # one line each, no Python source lines
    msgs = [t.removeprefix("stmid: warning: ") for t in err]
    assert any("too sparse to resolve the -180 deg crossing near 1877 Hz" in t for t in msgs)
    # Lyding's 1880 Hz pair (damping 0.001, half-power band +-1.9 Hz) falls between points 6 Hz apart
    import re

    feature = [t for t in msgs if "phase turns by more than 45 deg" in t]
    intervals = [(float(a), float(b)) for a, b in re.findall(r"([0-9.e+]+)-([0-9.e+]+) Hz", feature[0])]
    pair = next(p for p in lyding().pole_pairs if p.hz == 1880.0)
    assert any(lo < pair.hz < hi and hi - lo > 2 * pair.damping * pair.hz for lo, hi in intervals)


def test_bandwidth_above_data_range(tmp_path, capsys):
    frf = tmp_path / "short.csv"
    write_frf(pyadkin().response(np.geomspace(1.0, 150.0, 100), name="G"), frf)
    rc = main(["pimap", "--frf", str(frf), "--json", str(tmp_path / "p.json")])
    assert rc == 2 and "outside the data range" in capsys.readouterr().err


@pytest.mark.parametrize("scanner_name", ["pyadkin", "omicron"])
def test_example_campaign_end_to_end(tmp_path, scanner_name):
    """tests/data/campaigns/<scanner> campaign -> stmid fit -> plant_frf.csv -> stmid pimap --frf:
    the curves from the measured (formula-made, noisy, 400-600 point) plant agree with
    the generating model's: stability within 1 %, ringing and bandwidth within 7 %
    (the measured grid samples the resonance peaks coarsely)."""
    from pathlib import Path

    from stmid.reference import scanner

    root = Path(__file__).resolve().parents[1]
    fit_dir = tmp_path / "fit"
    assert main(["fit", str(root / "tests" / "data" / "campaigns" / scanner_name), "--out", str(fit_dir)]) == 0
    js, png = tmp_path / "p.json", tmp_path / "p.png"
    assert main(["pimap", "--frf", str(fit_dir / "plant_frf.csv"), "--channel", "G", "--json", str(js),
                 "--out", str(png), "--wc-min", "1e3", "--wc-max", "1e5", "--n-wc", "3"]) == 0
    d = json.loads(js.read_text())["maps"][0]
    model = scanner(scanner_name)
    from stmid.pimap import pi_map

    ref = pi_map(model, wc_rad_s=np.geomspace(1e3, 1e5, 3)).maps[0]
    assert d["sign_absorbed"] == (1 if model.dc_gain > 0 else -1)
    np.testing.assert_allclose(d["ki_stability"], ref.ki_stability, rtol=0.01)
    np.testing.assert_allclose(d["ki_ringing"], ref.ki_ringing, rtol=0.07)
    np.testing.assert_allclose(d["ki_bandwidth"], ref.ki_bandwidth, rtol=0.07)
    assert png.stat().st_size > 10_000
