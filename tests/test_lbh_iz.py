"""I(z) apparent barrier height: synthetic curves with a known phi, and the real z.dat.

Truths: phi of the synthetic curves (i = i0 exp(-1.025 sqrt(phi) z) + offset +
noise); for the real file an independent ``np.polyfit`` of ln|I - I_off| on
the same points, read from the raw text with ``str.split``.
"""

from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np
import pytest

from stmid.cli import main
from stmid.errors import InputError
from stmid.io.nanonis import read_nanonis
from stmid.io.nanonis_iz import iz_curves
from stmid.lbh.iz import FLOOR_SIGMAS, IzCurve, combine_fits, fit_iz, noise_sigma, summarize_iz

Z_DAT = Path(__file__).parent / "data" / "real" / "nanonis" / "z.dat"


def _curve(phi_ev, *, sigma_a=10e-15, offset_a=30e-15, seed=0, n=200, i0_a=1e-9):
    rng = np.random.default_rng(seed)
    z_m = np.linspace(-2e-10, 5e-10, n)
    z_a = z_m / 1e-10
    i = i0_a * np.exp(-1.025 * math.sqrt(phi_ev) * (z_a + 2.0)) + offset_a + sigma_a * rng.standard_normal(n)
    return IzCurve("synthetic", z_m, i)


@pytest.mark.parametrize("phi_ev, seed", [(1.0, 1), (4.0, 2), (4.8, 3)])
def test_synthetic_phi_within_one_percent(phi_ev, seed):
    fit = fit_iz(_curve(phi_ev, seed=seed))
    assert fit.phi_ev == pytest.approx(phi_ev, rel=0.01)
    if phi_ev == 1.0:
        # 1 nA * exp(-1.025 * 7) = 0.77 pA at the end: the floor is never reached,
        # so no offset is subtracted (the 30 fA left bias phi by < 1 %)
        assert fit.offset_a == 0.0
    else:
        # the stated standard error is the right size: the truth lies within 4 of them
        assert abs(fit.phi_ev - phi_ev) < 4 * fit.phi_se_ev
        assert fit.offset_a == pytest.approx(30e-15, abs=10e-15)
    # only points above the floor are fitted
    assert np.all(np.abs(fit.curve.current_a[fit.used] - fit.offset_a) > fit.floor_a)


def test_negative_current_and_decreasing_z_give_the_same_phi():
    c = _curve(3.0, seed=5)
    flipped = IzCurve("flipped", c.z_m[::-1].copy(), -c.current_a[::-1])
    a, b = fit_iz(c), fit_iz(flipped)
    assert b.phi_ev == pytest.approx(a.phi_ev, rel=1e-12)


def test_noise_sigma_of_white_noise_on_an_exponential():
    c = _curve(4.0, sigma_a=20e-15, seed=7, n=2000)
    assert noise_sigma(c.current_a) == pytest.approx(20e-15, rel=0.1)


def test_flat_noise_is_refused():
    rng = np.random.default_rng(0)
    c = IzCurve("noise", np.linspace(0, 5e-10, 100), 1e-14 * rng.standard_normal(100))
    with pytest.raises(InputError, match="above the noise floor"):
        fit_iz(c)


def test_combination_is_mean_and_standard_error():
    fits = [fit_iz(_curve(4.0, seed=s)) for s in range(4)]
    phis = np.array([f.phi_ev for f in fits])
    comb = combine_fits(fits)
    assert comb.phi_ev == pytest.approx(phis.mean(), rel=1e-14)
    assert comb.phi_se_ev == pytest.approx(phis.std(ddof=1) / 2.0, rel=1e-12)
    assert combine_fits(fits[:1]).phi_se_ev == fits[0].phi_se_ev


def _raw_columns(path: Path) -> tuple[list[str], np.ndarray]:
    lines = path.read_text(encoding="latin-1").splitlines()
    k = lines.index("[DATA]")
    names = lines[k + 1].split("\t")
    rows = [[float(c) for c in x.split("\t")] for x in lines[k + 2:] if x.strip()]
    return names, np.array(rows)


def test_real_z_dat_matches_an_independent_least_squares():
    names, table = _raw_columns(Z_DAT)
    summary = summarize_iz(iz_curves(read_nanonis(Z_DAT)))
    labels = [n for n in names if n.startswith("Current ")]
    assert [f.curve.label for f in summary.fits] == labels
    z_a = table[:, 0] / 1e-10
    for f in summary.fits:
        i = table[:, names.index(f.curve.label)]
        # independent floor: the same rule, written out here
        d2 = i[2:] - 2 * i[1:-1] + i[:-2]
        sigma = 1.4826 * np.median(np.abs(d2 - np.median(d2))) / math.sqrt(6)
        tail = np.sort(i[-20:])  # z rises: the small currents are at the end, 10 % of 200
        off = 0.5 * (tail[9] + tail[10])
        keep = np.abs(i - off) > FLOOR_SIGMAS * sigma
        np.testing.assert_array_equal(f.used, keep)
        (slope, _), cov = np.polyfit(z_a[keep], np.log(np.abs(i[keep] - off)), 1, cov=True)
        phi = (slope / 1.025) ** 2
        assert f.phi_ev == pytest.approx(phi, rel=1e-9)
        assert f.slope_se_per_a == pytest.approx(math.sqrt(cov[0, 0]), rel=1e-6)
        assert f.phi_se_ev == pytest.approx(2 * phi * math.sqrt(cov[0, 0]) / abs(slope), rel=1e-6)
    fwd = [f.phi_ev for f in summary.fits if not f.curve.backward and not f.curve.averaged]
    bwd = [f.phi_ev for f in summary.fits if f.curve.backward and not f.curve.averaged]
    assert summary.forward.phi_ev == pytest.approx(np.mean(fwd), rel=1e-14)
    assert summary.backward.phi_ev == pytest.approx(np.mean(bwd), rel=1e-14)
    assert summary.overall.phi_ev == pytest.approx(np.mean(fwd + bwd), rel=1e-14)
    assert summary.overall.phi_se_ev == pytest.approx(np.std(fwd + bwd, ddof=1) / math.sqrt(6), rel=1e-12)


def test_z_range_restricts_the_fit():
    curves = iz_curves(read_nanonis(Z_DAT))
    fit = fit_iz(curves[1], z_range_m=(-100e-12, 100e-12))
    z = curves[1].z_m
    inside = (z >= -100e-12) & (z <= 100e-12)
    assert fit.n_points == int(inside.sum())  # all of them are far above the floor


def test_cli_iz_on_real_file(tmp_path, capsys):
    out = tmp_path / "iz"
    assert main(["lbh", "--iz", str(Z_DAT), "--out", str(out)]) == 0
    text = capsys.readouterr().out
    summary = summarize_iz(iz_curves(read_nanonis(Z_DAT)))
    assert f"average: phi = {summary.overall.phi_ev:.4g}" in text
    lines = [x for x in (out / "iz_fits.csv").read_text().splitlines() if not x.startswith("#")]
    head = lines[0].split(",")
    phi = [float(r.split(",")[head.index("phi_ev")]) for r in lines[1:]]
    assert phi == [f.phi_ev for f in summary.fits]
    assert (out / "iz.png").stat().st_size > 10_000
    # --z-range in pm
    assert main(["lbh", "--iz", str(Z_DAT), "--z-range=-100:100", "--out", str(tmp_path / "r")]) == 0
    assert "57 points, z -97.44..99.55 pm" in capsys.readouterr().out
    # the same without "=" (argparse alone would take -100:100 for an option)
    assert main(["lbh", "--iz", str(Z_DAT), "--z-range", "-100:100", "--out", str(tmp_path / "r2")]) == 0
    assert "57 points, z -97.44..99.55 pm" in capsys.readouterr().out


@pytest.mark.parametrize("extra, needle", [(["--dither-hz", "1000"], "--dither-hz applies to a recording"),
                                           (["--model", "m.json", "--every", "3"], "--model, --every apply to a recording"),
                                           (["--z-m-per-v", "1e-9", "--z-column", "Foo"],
                                            "--z-column, --z-m-per-v apply to a recording")])
def test_cli_iz_refuses_the_recordings_options(tmp_path, capsys, extra, needle):
    """They were ignored with --iz."""
    assert main(["lbh", "--iz", str(Z_DAT), *extra, "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err
    assert needle in err and err.count("\n") == 1 and not (tmp_path / "o").exists()


def test_cli_iz_range_without_points_names_the_file_and_pm(tmp_path, capsys):
    """The range was quoted in m (1e-09..2e-09 m for 1000:2000 pm) and the file was not named."""
    assert main(["lbh", "--iz", str(Z_DAT), "--z-range=1000:2000", "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith(f"stmid: error: {Z_DAT}: ") and "in z 1000..2000 pm" in err and err.count("\n") == 0


def test_cli_iz_refuses_a_bias_spectroscopy(tmp_path, capsys):
    bad = Z_DAT.with_name("i_v.dat")
    assert main(["lbh", "--iz", str(bad), "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "i_v.dat:121" in err[0] and "not a height in m" in err[0]
    assert not (tmp_path / "o").exists()


def test_single_sweep_file_forward_and_backward(tmp_path):
    sys.path.insert(0, str(Path(__file__).parent))
    from _nanonis_files import real_header, write_nanonis

    fwd, bwd = _curve(3.0, seed=8), _curve(3.3, seed=9)
    head = real_header(replace={"Experiment": "Z spectroscopy"})
    p = write_nanonis(tmp_path / "iz.dat", head, {"Z rel (m)": fwd.z_m, "Current (A)": fwd.current_a,
                                                  "Current [bwd] (A)": bwd.current_a})
    s = summarize_iz(iz_curves(read_nanonis(p)))
    assert s.forward.n == 1 and s.backward.n == 1 and s.overall.n == 2
    assert s.forward.phi_ev == pytest.approx(3.0, rel=0.01)
    assert s.backward.phi_ev == pytest.approx(3.3, rel=0.01)
    assert s.forward.phi_se_ev == s.fits[0].phi_se_ev  # one curve: its least-squares error
