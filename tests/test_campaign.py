"""Campaign loading and the division on the formula-made test campaigns in tests/data/campaigns/.

The truth is the generating model (stmid.reference) and the noise model of
scripts/make_test_campaigns.py: every point of G is checked against the model
within its own stated uncertainty, and the best-measured points against
absolute 1 % / 1 deg bounds.
"""

from pathlib import Path

import numpy as np
import pytest

from stmid import CampaignError, load_campaign
from stmid.quality import agreement, controller_check
from stmid.reference import scanner

DATA = Path(__file__).resolve().parent / "data" / "campaigns"  # scripts/make_test_campaigns.py


@pytest.fixture(scope="module", params=["lyding", "pyadkin", "omicron"])
def loaded(request):
    camp = load_campaign(DATA / request.param)
    return request.param, camp, camp.plant(), camp.controller()


def _valid(name, fr, f_min_lyding=60.0):
    """Points where first-order statistics apply: SNR > 20 dB and, for Lyding,
    above its documented low-frequency tip wander (not contained in the
    variance; see scripts/make_test_campaigns.py)."""
    ok = np.abs(fr.h) ** 2 / fr.variance > 100.0
    return ok & (fr.f_hz > f_min_lyding) if name == "lyding" else ok


def test_g_agrees_with_model_within_noise(loaded):
    name, camp, est, _ = loaded
    g = est.g
    truth = scanner(name).evaluate_s(2j * np.pi * g.f_hz)
    ok = _valid(name, g)
    # |G - G_true|^2 / var is chi2 with 2 dof / 2: mean 1. Checks the variance too.
    r = np.abs(g.h - truth) ** 2 / g.variance
    assert np.mean(r[ok]) == pytest.approx(1.0, abs=0.15)
    # every point within 4.5 sigma (P(exceed) = exp(-20.25) per point)
    assert np.all(r[ok] < 4.5**2)
    # absolute bounds: the median point with SNR > 40 dB is within 0.3 %, and every
    # point with SNR > 52 dB (where 1 % is 4 sigma) within 1 % and 1 deg
    snr_db = 10 * np.log10(np.abs(g.h) ** 2 / g.variance)
    hi = ok & (snr_db > 40)
    assert hi.sum() > 0.4 * len(g)
    assert np.median(np.abs(g.h[hi] / truth[hi] - 1)) < 0.003
    best = ok & (snr_db > 52)
    assert best.sum() > 10
    ratio = g.h[best] / truth[best]
    assert np.all(np.abs(np.abs(ratio) - 1) < 0.01)
    assert np.all(np.abs(np.degrees(np.angle(ratio))) < 1.0)


def test_g1_g2_individually_consistent(loaded):
    name, camp, est, _ = loaded
    truth = scanner(name).evaluate_s(2j * np.pi * est.g.f_hz)
    for fr in (est.g1, est.g2):
        ok = _valid(name, fr)
        r = np.abs(fr.h - truth) ** 2 / fr.variance
        assert np.mean(r[ok]) == pytest.approx(1.0, abs=0.2)


def test_controller_matches_declared_pi(loaded):
    name, camp, _, ctl = loaded
    assert camp.declared_pi is not None
    kd = camp.declared_pi.response(ctl.k1.f_hz)
    for k in (ctl.k1, ctl.k2):
        # K1 = r2w/u2w also sees the plant change between the two sweeps where the
        # loop gain is high, so Lyding's wander reaches it up to ~100 Hz.
        ok = _valid(name, k, f_min_lyding=100.0)
        r = np.abs(k.h - kd) ** 2 / k.variance
        assert np.mean(r[ok]) == pytest.approx(1.0, abs=0.2)
    chk = controller_check(ctl)
    assert chk.median_db < 0.05 and chk.median_deg < 0.5


def test_alignment_reported(loaded):
    name, camp, est, _ = loaded
    if name == "omicron":  # r-sweep generated on its own grid, 12 Hz - 20 kHz
        assert not est.alignment.identical_grids
        assert set(est.alignment.interpolated) == {"r2y", "r2w"}
        assert est.g.f_hz[0] >= 12.0
    else:
        assert est.alignment.identical_grids
    assert "inverse-variance" in est.rule


def test_lyding_low_frequency_disagreement_flagged():
    est = load_campaign(DATA / "lyding").plant()
    a = agreement(est)
    assert a.n_beyond and a.n_beyond > 5
    lo, hi = a.beyond_hz
    assert lo < 15.0 and hi < 60.0
    # the other campaigns have no wander: disagreement beyond 3 sigma is rare (noise only)
    for other in ("pyadkin", "omicron"):
        b = agreement(load_campaign(DATA / other).plant())
        assert b.n_beyond <= 0.02 * b.n_points


def test_coherence_turns_into_variance_with_declared_averages():
    camp = load_campaign(DATA / "pyadkin")
    assert camp.n_averages == 20
    assert "coherence with 20 averages" in camp.variance_basis
    fr = camp.frf("u2y")
    g2 = fr.coherence
    np.testing.assert_allclose(fr.variance, np.abs(fr.h) ** 2 * (1 - g2) / (g2 * 20), rtol=1e-12)


# --------------------------------------------------------------- bad input
def _write_campaign(tmp_path, toml_text, files=("r2y", "r2w", "u2y", "u2w")):
    src = DATA / "pyadkin"
    for f in files:
        (tmp_path / f"{f}.csv").write_bytes((src / f"{f}.csv").read_bytes())
    (tmp_path / "campaign.toml").write_text(toml_text)
    return tmp_path


GOOD = 'fs_hz = 50000.0\n[files]\nr2y = "r2y.csv"\nr2w = "r2w.csv"\nu2y = "u2y.csv"\nu2w = "u2w.csv"\n'


@pytest.mark.parametrize(
    "text, match",
    [
        (GOOD.replace('u2w = "u2w.csv"\n', ""), r"missing key \[files\] u2w"),
        (GOOD.replace("fs_hz = 50000.0\n", ""), "missing key fs_hz"),
        (GOOD.replace("50000.0", "-1.0"), "fs_hz must be a finite number, 1e-06 <= x <= 1e[+]12 Hz, got -1.0"),
        (GOOD + "[zoh]\nenabled = 1\n", "enabled must be true or false"),
        (GOOD + "[controller]\nki = 1.0\n", r"missing key \[controller\] wc_rad_s"),
        (GOOD + '[controller]\nki = 1.0\nwc_rad_s = 1e4\nintegrator = "trapez"\n', r"\[controller\] integrator must be one of .*got 'trapez'"),
        (GOOD + "[experiment]\naverages = 0\n", "averages must be an integer"),
        (GOOD + "fsz = 3\n", "unknown key"),
        (GOOD.replace('"u2w.csv"', '"nope.csv"'), "file not found"),
        # passed the schema, and the reader's error then named r2w.csv
        (GOOD + "[format]\nphase_sign = 0\n", r"campaign.toml: \[format\] phase_sign must be -1 or 1, got 0"),
    ],
)
def test_bad_manifest(tmp_path, text, match):
    d = _write_campaign(tmp_path, text)
    with pytest.raises(CampaignError, match=match) as exc:
        load_campaign(d)
    assert "campaign.toml" in str(exc.value)


def test_unreadable_toml_names_line(tmp_path):
    d = _write_campaign(tmp_path, GOOD + "[controller\nki = 2\n")
    with pytest.raises(CampaignError, match=r"campaign.toml:7: invalid TOML"):
        load_campaign(d)


def test_missing_directory(tmp_path):
    with pytest.raises(CampaignError, match="does not exist"):
        load_campaign(tmp_path / "nothing")


def test_coherence_printed_as_one_keeps_a_variance(tmp_path):
    # The pyadkin campaign rewritten as an analyzer printing 4 decimals of coherence, all four
    # paths at 1.0000 on point 10: each FRF's variance there is |H|^2 * 5e-5 / (0.99995 * 20)
    # (half the last printed digit, not 0), so G keeps a finite, non-zero variance.
    from stmid.io.table import printed_step

    src = load_campaign(DATA / "pyadkin")
    for p in ("r2y", "r2w", "u2y", "u2w"):
        fr = src.frf(p)
        g2 = np.round(fr.coherence, 4)
        g2[10] = 1.0
        rows = [f"{f:.6f},{m:.8f},{ph:.6f},{c:.4f}" for f, m, ph, c in zip(fr.f_hz, fr.mag_db, fr.phase_deg, g2)]
        (tmp_path / f"{p}.csv").write_text("Frequency (Hz),Magnitude (dB),Phase (deg),Coherence\n" + "\n".join(rows) + "\n")
    (tmp_path / "campaign.toml").write_text(GOOD + "[experiment]\naverages = 20\n")
    camp = load_campaign(tmp_path)
    assert printed_step("1.0000") == pytest.approx(1e-4, rel=1e-12)
    for p in ("r2y", "r2w", "u2y", "u2w"):
        fr = camp.frf(p)
        assert fr.meta["coherence_step"] == pytest.approx(1e-4, rel=1e-12)
        np.testing.assert_allclose(fr.variance[10], abs(fr.h[10]) ** 2 * 5e-5 / (0.99995 * 20), rtol=1e-12)
        g2 = fr.coherence
        rest = g2 < 1 - 5e-5
        np.testing.assert_allclose(fr.variance[rest], np.abs(fr.h[rest]) ** 2 * (1 - g2[rest]) / (g2[rest] * 20),
                                   rtol=1e-12)
    g = camp.plant().g
    assert np.isfinite(g.variance[10]) and g.variance[10] > 0


def _copy_campaign(src: Path, dst: Path, *, r2y_db: float = 0.0, ki: float | None = None) -> Path:
    """``src`` copied to ``dst`` with ``r2y_db`` added to r2y's magnitude
    column and, if given, the declared ki replaced."""
    import shutil

    shutil.copytree(src, dst)
    if r2y_db:
        out = []
        for line in (dst / "r2y.csv").read_text().splitlines():
            cells = line.split(",")
            try:
                float(cells[0])
                cells[1] = repr(float(cells[1]) + r2y_db)
            except (ValueError, IndexError):
                pass
            out.append(",".join(cells))
        (dst / "r2y.csv").write_text("\n".join(out) + "\n")
    if ki is not None:
        toml = dst / "campaign.toml"
        toml.write_text(toml.read_text().replace("ki = 1.5\n", f"ki = {ki!r}\n"))
    return dst


def test_no_data_warning_on_the_test_campaigns(loaded):
    """No false alarm: Lyding's low-frequency wander is no gain offset."""
    _, _, est, ctl = loaded
    assert agreement(est).warning == "" and controller_check(ctl).warning == ""


def test_a_gain_offset_between_g1_and_g2_is_named(tmp_path):
    """r2y 6 dB too high makes G2 = r2y/r2w twice G1: 20 log10|G1/G2| = -6 dB
    at every point (truth: the added constant), which is a calibration, not noise."""
    est = load_campaign(_copy_campaign(DATA / "pyadkin", tmp_path / "c", r2y_db=6.0)).plant()
    a = agreement(est)
    assert a.offset_db == pytest.approx(-6.0, abs=0.02) and a.offset_share == 1.0
    assert a.warning.startswith("G1 and G2 differ by a constant -6.00 dB")
    # a quarter of the offset on the same data: below OFFSET_MIN_DB, no warning
    small = agreement(load_campaign(_copy_campaign(DATA / "pyadkin", tmp_path / "d", r2y_db=0.3)).plant())
    assert small.offset_db == pytest.approx(-0.3, abs=0.02) and small.warning == ""


@pytest.mark.parametrize("ki, needle", [
    (-1.5, "K1, K2 have the opposite sign of the declared PI (median phase deviation 180 deg)"),
    (3.0, "K1, K2 differ from the declared PI by a median 6.02 dB / "),  # 20 log10(2): K = ki (1/s + 1/wc) doubles
])
def test_a_wrong_declared_controller_is_named(tmp_path, ki, needle):
    ctl = load_campaign(_copy_campaign(DATA / "pyadkin", tmp_path / "c", ki=ki)).controller()
    assert controller_check(ctl).warning.startswith(needle)


def test_a_truncated_export_is_not_called_interpolated(tmp_path):
    """r2y cut 40 points short (an export that stopped early): its points are
    the u-sweep grid's, so nothing is interpolated; the 40 top frequencies
    the other FRFs have are dropped, and the line says which."""
    import shutil

    dst = tmp_path / "c"
    shutil.copytree(DATA / "pyadkin", dst)
    lines = (dst / "r2y.csv").read_text().splitlines()
    (dst / "r2y.csv").write_text("\n".join(lines[:-40]) + "\n")
    full = load_campaign(DATA / "pyadkin").plant().g.f_hz
    est = load_campaign(dst).plant()
    text = est.alignment.describe()
    assert est.alignment.subset == ("r2y",) and len(est.g) == full.size - 40
    assert text == (f"r2y measured at every common point of the u-sweep grid (nothing interpolated): "
                    f"{full.size - 40} common points, 40 outside the common range dropped "
                    f"({full[-40]:g}-{full[-1]:g} Hz)")


def _without_coherence(dst: Path) -> None:
    """Drop the Coherence column of the four FRFs of the campaign copy ``dst``."""
    for name in ("r2y", "r2w", "u2y", "u2w"):
        path = dst / f"{name}.csv"
        out = []
        for line in path.read_text().splitlines():
            cells = line.split(",")
            out.append(",".join(cells[:3]) if len(cells) == 4 else line)
        path.write_text("\n".join(out) + "\n")


@pytest.mark.parametrize("case", ["no coherence", "averages not declared"])
def test_the_fit_says_when_the_campaigns_variances_are_not_measured(tmp_path, case):
    """Variances the campaign estimated from the data were reported "given with
    the data", with chi2 and the ± values said to rest on them; coherence
    without declared averages (taken as 1 of the 20 the data were made with)
    gave variances 20x too large, chi2/dof 0.05 and "below the noise". Both
    are now estimates: their scale from the data, chi2/dof near 1 (the
    campaign's noise is exactly of the stated size, so 1 is the truth)."""
    import warnings

    from stmid.fit import FitWarning, fit_plant
    from stmid.fit.advice import variance_kind

    dst = _copy_campaign(DATA / "pyadkin", tmp_path / "c")
    if case == "no coherence":
        _without_coherence(dst)
        want = "estimated from the data by the campaign's division"
    else:
        toml = dst / "campaign.toml"
        toml.write_text(toml.read_text().replace("averages = 20\n", ""))
        want = "relative (from the coherence, averages not declared), scaled by "
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", FitWarning)
        r = fit_plant(load_campaign(dst).plant().g)
    assert r.variance_source.startswith(want) and variance_kind(r) == "estimated"
    assert 0.7 <= r.chi2_per_dof <= 1.5


@pytest.mark.parametrize("rows", ["all", "one"])
def test_a_zero_response_is_refused_naming_the_file(tmp_path, rows):
    """r2y of 0 (a re/im export without a measurement there): the division gave
    0 and infinity, a flood of numpy and matplotlib warnings and an internal
    error (LinAlgError in a figure). Now one line naming the file and frequency."""
    import shutil

    from stmid.errors import DivisionError

    dst = tmp_path / "c"
    shutil.copytree(Path(__file__).resolve().parents[1] / "data" / "omicron", dst)
    path = dst / "r2y.txt"
    out, n = [], 0
    for line in path.read_text().splitlines():
        cells = line.split("\t")
        try:
            float(cells[0])
        except (ValueError, IndexError):
            out.append(line)
            continue
        if rows == "all" or n == 3:
            cells[1] = cells[2] = "0"
        n += 1
        out.append("\t".join(cells))
    path.write_text("\n".join(out) + "\n")
    with pytest.raises(DivisionError, match=r"r2y\.txt: r2y is exactly 0 at [0-9.e+]+ Hz \((84|1) of 84 points\)"):
        load_campaign(dst)


def test_manifest_plan_and_model_with_a_byte_order_mark(tmp_path):
    """Windows editors start UTF-8 files with a BOM: campaign.toml failed with
    "invalid TOML: Invalid statement" at line 1; the FRF readers accepted it."""
    import shutil

    from stmid.io.modelfile import read_model, write_model
    from stmid.sim.plan import read_plan

    dst = tmp_path / "c"
    shutil.copytree(DATA / "pyadkin", dst)
    toml = dst / "campaign.toml"
    toml.write_bytes(b"\xef\xbb\xbf" + toml.read_bytes())
    np.testing.assert_array_equal(load_campaign(dst).plant().g.h, load_campaign(DATA / "pyadkin").plant().g.h)
    plan = Path(__file__).resolve().parents[1] / "data" / "pyadkin" / "plan.toml"
    (tmp_path / "plan.toml").write_bytes(b"\xef\xbb\xbf" + plan.read_bytes())
    assert read_plan(tmp_path / "plan.toml") == read_plan(plan)
    write_model(scanner("pyadkin"), tmp_path / "m.json")
    (tmp_path / "bom.json").write_bytes(b"\xef\xbb\xbf" + (tmp_path / "m.json").read_bytes())
    assert read_model(tmp_path / "bom.json") == scanner("pyadkin")


def test_the_dropped_ends_are_named_apart(tmp_path):
    """The r-sweep cropped at both ends: "9 outside the common range dropped
    (10-20000 Hz)" read as if the whole band went; each end is named now."""
    import shutil

    dst = tmp_path / "c"
    shutil.copytree(DATA / "pyadkin", dst)
    full = load_campaign(DATA / "pyadkin").plant().g.f_hz
    for name in ("r2y", "r2w"):
        path = dst / f"{name}.csv"
        lines = path.read_text().splitlines()
        head = next(k for k, ln in enumerate(lines) if ln.startswith("Frequency"))
        path.write_text("\n".join(lines[: head + 1] + lines[head + 1 + 3 : -5]) + "\n")
    text = load_campaign(dst).plant().alignment.describe()
    assert text.endswith(f", 8 outside the common range dropped ({full[0]:g}-{full[2]:g} Hz and "
                         f"{full[-5]:g}-{full[-1]:g} Hz)")


def test_an_unknown_reference_sweep_is_refused():
    """reference='x' was taken for the r-sweep, and reported as "the x-sweep grid"."""
    from stmid.errors import InputError

    camp = load_campaign(DATA / "omicron")
    for call in (camp.plant, camp.controller, camp.aligned):
        with pytest.raises(InputError, match=r"reference must be 'u' or 'r' .*, got 'x'"):
            call(reference="x")


def test_hold_and_campaign_arguments_are_checked():
    """A fractional sample delay and n_averages = 0 (taken as 1) were accepted."""
    from stmid.errors import InputError
    from stmid.loop import Campaign, Hold

    with pytest.raises(InputError, match="extra_delay_samples must be a whole number of samples >= 0, got 1.5"):
        Hold(5e4, True, 1.5)
    with pytest.raises(InputError, match="fs_hz must be finite and > 0, got '5e4'"):
        Hold("5e4")
    camp = load_campaign(DATA / "pyadkin")
    frs = {p: getattr(camp, p) for p in ("r2y", "r2w", "u2y", "u2w")}
    with pytest.raises(InputError, match="n_averages must be an integer >= 1 or None, got 0"):
        Campaign(**frs, hold=camp.hold, n_averages=0)
    with pytest.raises(InputError, match="r2y must be a FrequencyResponse, got list"):
        Campaign(**{**frs, "r2y": [1.0]}, hold=camp.hold)


def test_a_controller_of_strings_is_refused():
    from stmid.errors import InputError
    from stmid.loop import PIController

    with pytest.raises(InputError, match="controller ki must be a number, got '1'"):
        PIController("1", 1e4)


def test_format_columns_as_a_comma_separated_string(tmp_path):
    """formats.md allows a column hint as a list or a comma-separated string;
    campaign.toml refused the string ("must be a list of strings")."""
    import shutil

    dst = tmp_path / "c"
    shutil.copytree(DATA / "pyadkin", dst)
    base = (dst / "campaign.toml").read_text()
    as_list = base + '[format]\ncolumns = ["freq_hz", "mag_db", "phase_deg", "coherence"]\n'
    (dst / "campaign.toml").write_text(as_list)
    h_list = load_campaign(dst).plant().g.h
    (dst / "campaign.toml").write_text(base + '[format]\ncolumns = "freq_hz, mag_db, phase_deg, coherence"\n')
    np.testing.assert_array_equal(load_campaign(dst).plant().g.h, h_list)
