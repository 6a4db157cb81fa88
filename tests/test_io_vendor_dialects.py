"""Vendor dialects and what a new user hit.

Truths: closed forms of the numbers written into each file (dB -> 10**(x/20),
deg -> rad), the known cantilever responses of tests/_asylum_tune.py, and the
files' own descriptions of their columns.
"""

from __future__ import annotations

import sys
import warnings
from pathlib import Path

import numpy as np
import pytest

from stmid import CampaignError, FormatError, load_campaign, read_frf
from stmid.cli import main
from stmid.frd import FrequencyResponse
from stmid.io.campaign import campaign_toml
from stmid.io.phase import PhaseConventionWarning
from stmid.io.plantfile import format_traces

sys.path.insert(0, str(Path(__file__).parent))
from _asylum_tune import N_TUNES, grid, response, tune, write_tune_file  # noqa: E402
from _nanonis_files import real_header, resonance, write_nanonis  # noqa: E402

RIGOL_ROWS = [(10.0, -0.02, -0.5), (100.0, -0.5, -10.2), (1000.0, -3.01, -45.0), (1e4, -20.0, -84.3)]
RIGOL_PREAMBLE = "RIGOL Bode Data\nPara Set\nStartFreq:,10\nStopFreq:,10000\n"


def _rigol(tmp_path, preamble: str, header: str = "Freq(Hz),Gain(dB),Phase", name="bode.csv") -> Path:
    body = "".join(f"{f!r},{g!r},{p!r}\n" for f, g, p in RIGOL_ROWS)
    path = tmp_path / name
    path.write_text(preamble + header + "\n" + body)
    return path


@pytest.mark.parametrize("preamble", [RIGOL_PREAMBLE, ""])
def test_rigol_bode_reads_degrees(tmp_path, preamble):
    fr = read_frf(_rigol(tmp_path, preamble))
    f, g, p = (np.array(c) for c in zip(*RIGOL_ROWS))
    np.testing.assert_allclose(fr.f_hz, f, rtol=0, atol=0)
    np.testing.assert_allclose(fr.h, 10 ** (g / 20) * np.exp(1j * np.radians(p)), rtol=1e-14, atol=0)
    assert fr.meta["dialect"] == "rigol-bode"
    assert fr.meta["header_line"] == (5 if preamble else 1)


@pytest.mark.parametrize("header", ["Frequency (Hz),Gain (dB),Phase", "Freq(Hz),Gain(dB),Phase,Extra"])
def test_other_unitless_phase_headers_stay_refused(tmp_path, header):
    path = _rigol(tmp_path, "", header=header)
    if header.endswith("Extra"):
        body = "".join(f"{f!r},{g!r},{p!r},0\n" for f, g, p in RIGOL_ROWS)
        path.write_text(header + "\n" + body)
    with pytest.raises(FormatError, match="does not state its unit") as err:
        read_frf(path)
    assert "columns=['freq_hz', 'mag_db', 'phase_deg'" in str(err.value)
    assert "--columns freq_hz mag_db phase_deg" in str(err.value)


# --------------------------------------------------------------- Asylum tune


@pytest.fixture(scope="module")
def tune_file(tmp_path_factory):
    return write_tune_file(tmp_path_factory.mktemp("tune") / "tune.txt")


def test_tune_channel_by_trace_name(tune_file):
    raw = [ln.split("\t") for ln in tune_file.read_text().splitlines()]
    assert len(raw[0]) == 3 * N_TUNES  # as wide as a real export: the traces far right are read too
    for k in (1, 11, 17):
        fr = read_frf(tune_file, channel=f"Tune{k:02d}", phase_sign=-1)
        j = 3 * (k - 1)
        f = np.array([float(r[j]) for r in raw[1:]])
        amp = np.array([float(r[j + 1]) for r in raw[1:]])
        ph = np.array([float(r[j + 2]) for r in raw[1:]])
        np.testing.assert_array_equal(fr.f_hz, f)
        # Asylum's phase rises: the sign flips it back, h = amp exp(-j phase)
        np.testing.assert_allclose(fr.h, amp * np.exp(-1j * np.radians(ph)), rtol=1e-14, atol=0)
        np.testing.assert_allclose(fr.h, response(k, grid(k)), rtol=0.02, atol=0)
        assert fr.meta["dialect"] == "asylum-tune" and fr.meta["trace"] == f"Tune{k:02d}"


def test_tune_errors_list_traces_one_per_line(tune_file):
    with pytest.raises(FormatError, match="17 traces qualify") as err:
        read_frf(tune_file)
    # one line (the CLI prints errors on one line), each trace by its label,
    # not its 51 column names (2.6 kB before)
    text = str(err.value)
    assert "\n" not in text and len(text) < 400
    assert ", ".join(f"'Tune{k:02d}'" for k in range(1, 18)) in text
    with pytest.raises(FormatError, match="channel='Tune9' matches no|no column matches channel='Tune9'"):
        read_frf(tune_file, channel="Tune9")
    # 'Tune1' is a substring of Tune10..Tune17 but names no trace exactly
    with pytest.raises(FormatError, match="channel='Tune1' matches several traces") as err:
        read_frf(tune_file, channel="Tune1")
    assert "'Tune10', 'Tune11'" in str(err.value)


def test_rising_phase_warns_and_the_sign_fixes_it(tune_file):
    with pytest.warns(PhaseConventionWarning, match=r"rises by \d+ deg through the peak at 72\d{3}"):
        read_frf(tune_file, channel="Tune03")
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        read_frf(tune_file, channel="Tune03", phase_sign=-1)


def test_rising_phase_advice_is_the_other_sign(tune_file, tmp_path, capsys):
    """Read with --phase-sign -1, a falling peak rises: the advice is +1, not
    the -1 the user gave; and the CLI prints it as one "stmid: warning:" line."""
    fr = read_frf(tune_file, channel="Tune03", phase_sign=-1)
    falling = tmp_path / "falling.csv"  # a plain CSV (stmid's own FRF files are not checked)
    np.savetxt(falling, np.column_stack([fr.f_hz, fr.h.real, fr.h.imag]), delimiter=",", header="f,re,im",
               comments="")
    advice = r"phase_sign=\+1, the default \(CLI: without --phase-sign -1\)"
    with pytest.warns(PhaseConventionWarning, match=advice):
        read_frf(falling, columns="freq_hz,re,im", phase_sign=-1)
    rc = main(["convert", str(falling), "--columns", "freq_hz,re,im", "--phase-sign", "-1",
               "--out", str(tmp_path / "o.csv")])
    err = capsys.readouterr().err.strip().splitlines()
    assert rc == 0 and len(err) == 1 and err[0].startswith(f"stmid: warning: {falling}: the phase rises by ")


def test_tune_fits_a_cantilever_pair(tune_file):
    """Through ``stmid.fit.fit_plant`` (0.15-0.5 CPU s)."""
    from stmid.fit import fit_plant

    fr = read_frf(tune_file, channel="Tune03", phase_sign=-1).with_(name="G")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        result = fit_plant(fr, modes=1)
    f0, q, a = tune(3)
    (pair,) = result.model.pole_pairs
    assert pair.hz == pytest.approx(f0, rel=1e-4)
    assert pair.damping == pytest.approx(1 / (2 * q), rel=0.02)
    assert result.model.dc_gain == pytest.approx(a, rel=0.01)


def test_cli_fit_plant_with_phase_sign(tune_file, tmp_path, capsys):
    import json

    out = tmp_path / "fit"
    assert main(["fit", "--plant", str(tune_file), "--channel", "Tune05", "--phase-sign", "-1",
                 "--modes", "1", "--out", str(out)]) == 0
    capsys.readouterr()
    model = json.loads((out / "model.json").read_text())
    assert model["pole_pairs"][0]["hz"] == pytest.approx(tune(5)[0], rel=1e-4)
    # plant_frf.csv reads back (no variance: no std columns, no empty cells)
    g = read_frf(out / "plant_frf.csv", channel="G")
    np.testing.assert_allclose(g.h, read_frf(tune_file, channel="Tune05", phase_sign=-1).h, rtol=1e-12, atol=0)


def test_phase_offset_is_added_after_the_sign(tmp_path):
    path = _rigol(tmp_path, RIGOL_PREAMBLE)
    fr = read_frf(path, phase_sign=-1, phase_offset_deg=90.0)
    _, g, p = (np.array(c) for c in zip(*RIGOL_ROWS))
    np.testing.assert_allclose(fr.h, 10 ** (g / 20) * np.exp(1j * np.radians(90.0 - p)), rtol=1e-14, atol=1e-16)
    assert (fr.meta["phase_sign"], fr.meta["phase_offset_deg"]) == (-1, 90.0)
    out = tmp_path / "c.csv"
    assert main(["convert", str(path), "--out", str(out), "--phase-offset-deg", "-30"]) == 0
    np.testing.assert_allclose(read_frf(out).phase_deg, p - 30.0, rtol=0, atol=1e-12)


def test_campaign_format_phase_sign(tmp_path):
    f = np.geomspace(10, 1e4, 40)
    truth = {k: resonance(f, k=1.0 + i, f0_hz=2e3, q=3.0) for i, k in enumerate(("r2y", "r2w", "u2y", "u2w"))}
    for k, h in truth.items():
        rows = "".join(f"{float(a)!r},{float(b)!r},{float(c)!r}\n" for a, b, c in
                       zip(f, 20 * np.log10(np.abs(h)), -np.degrees(np.angle(h))))
        (tmp_path / f"{k}.csv").write_text("Frequency (Hz),Magnitude (dB),Phase (deg)\n" + rows)
    files = {k: f"{k}.csv" for k in truth}
    (tmp_path / "campaign.toml").write_text(campaign_toml(fs_hz=5e4, files=files, format={"phase_sign": -1}))
    camp = load_campaign(tmp_path)
    for k, h in truth.items():
        np.testing.assert_allclose(getattr(camp, k).h, h, rtol=1e-12, atol=0)
    (tmp_path / "campaign.toml").write_text(campaign_toml(fs_hz=5e4, files=files, format={"phase_sign": 2}))
    with pytest.raises(CampaignError, match=r"phase_sign must be -1 or 1, got 2"):
        load_campaign(tmp_path)


def test_campaign_of_nanonis_sweeps(tmp_path):
    f = np.geomspace(50, 2e4, 60)
    files = {}
    for i, k in enumerate(("r2y", "r2w", "u2y", "u2w")):
        h = resonance(f, k=1e-9 * (1 + i), f0_hz=3e3, q=5.0) * 2e-3
        head = real_header(replace={"Experiment": "LockIn Freq Sweep", "Lock-in>Amplitude": "2E-3"})
        write_nanonis(tmp_path / f"{k}.dat", head, {"Frequency (Hz)": f, "LI Demod 1 X (A)": h.real,
                                                    "LI Demod 1 Y (A)": h.imag})
        files[k] = f"{k}.dat"
    (tmp_path / "campaign.toml").write_text(campaign_toml(fs_hz=5e4, files=files))
    camp = load_campaign(tmp_path)
    np.testing.assert_allclose(camp.u2w.h, resonance(f, k=4e-9, f0_hz=3e3, q=5.0), rtol=1e-9, atol=0)


# ------------------------------------------------------- headerless advice


def test_zma_suggestion_reads_ohms_linear(tmp_path):
    rows = [(10.0, 7.1179, 25.2241), (10.199, 7.1646, 25.5729), (10.402, 7.2131, 25.9286)]
    text = ("*" * 52 + "\n* FILE:L16.zma\n* INFO: Arb1\n* Data: Impedance (ohms), Phase (degrees)\n"
            + "*" * 52 + "\n" + "".join(f"   {f:.3f}    {z:+.4f}   {p:+.4f}\n" for f, z, p in rows))
    path = tmp_path / "drv.zma"
    path.write_text(text)
    with pytest.raises(FormatError) as err:
        read_frf(path)
    msg = str(err.value)
    assert "the file's line 'Data: Impedance (ohms), Phase (degrees)' says" in msg
    assert "--columns freq_hz mag_lin phase_deg" in msg and "mag_db" not in msg
    fr = read_frf(path, columns="freq_hz mag_lin phase_deg")
    z, p = np.array([r[1] for r in rows]), np.array([r[2] for r in rows])
    np.testing.assert_allclose(fr.h, z * np.exp(1j * np.radians(p)), rtol=1e-14, atol=0)


@pytest.mark.parametrize(
    "par, hint",
    [
        ("Title: X\nData format: Freq, Real Part(), Imaginary Part()\n", "freq_hz re im"),
        ('#SR785 parameter file\nView:  "Log Magnitude" "Phase"\nUnit:  "dB" "deg"\n', "freq_hz mag_db phase_deg"),
        ('View:  "Linear Magnitude" "Phase"\nUnit:  "" "rad"\n', "freq_hz mag_lin phase_rad"),
    ],
)
def test_sidecar_par_gives_the_suggestion(tmp_path, par, hint):
    path = tmp_path / "dump.dat"
    path.write_text("+1.0000000e+001 +3.5e-001 -1.2e-001\n+2.0000000e+001 +3.4e-001 -1.3e-001\n")
    (tmp_path / "dump.par").write_text(par)
    with pytest.raises(FormatError, match="the sidecar dump.par says") as err:
        read_frf(path)
    assert f"--columns {hint})" in str(err.value)
    (tmp_path / "dump.par").unlink()
    with pytest.raises(FormatError, match="one of: freq_hz mag_db phase_deg; freq_hz mag_lin phase_deg; freq_hz re im"):
        read_frf(path)


# ------------------------------------------------------------ read-back


def test_plant_table_reads_back_with_and_without_variance(tmp_path):
    f = np.geomspace(10, 1e4, 30)
    h = resonance(f, k=2.0, f0_hz=800.0, q=4.0)
    g = FrequencyResponse(f, h, name="G")
    g1 = FrequencyResponse(f, 2 * h, variance=np.full(f.size, 1e-4) * np.abs(h) ** 2, name="G1")
    path = tmp_path / "plant_frf.csv"
    path.write_text(format_traces([g1, g], ["test"]))
    assert ",," not in path.read_text()
    back = read_frf(path, channel="G")
    np.testing.assert_allclose(back.h, h, rtol=1e-13, atol=0)
    assert back.variance is None
    back1 = read_frf(path, channel="G1")
    np.testing.assert_allclose(back1.h, 2 * h, rtol=1e-13, atol=0)
    np.testing.assert_allclose(back1.variance, g1.variance, rtol=1e-12, atol=0)


def test_traces_with_their_own_frequency_columns(tmp_path):
    path = tmp_path / "two.csv"
    path.write_text("A Freq (Hz),A Mag (dB),A Phase (deg),B Freq (Hz),B Mag (dB),B Phase (deg)\n"
                    "1,0,0,2,20,10\n2,0,-1,3,20,20\n3,0,-2,4,20,30\n")
    b = read_frf(path, channel="B")
    np.testing.assert_array_equal(b.f_hz, [2.0, 3.0, 4.0])
    np.testing.assert_allclose(b.h, 10 * np.exp(1j * np.radians([10.0, 20.0, 30.0])), rtol=1e-15, atol=0)
    with pytest.raises(FormatError, match="2 traces qualify: 'A', 'B'"):
        read_frf(path)


def test_lbh_needs_one_input(tmp_path, capsys):
    assert main(["lbh", "--out", str(tmp_path / "o")]) == 2
    assert "give either a RECORDING or --iz FILE" in capsys.readouterr().err
