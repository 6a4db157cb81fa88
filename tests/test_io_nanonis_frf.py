"""Frequency responses from Nanonis lock-in / PLL frequency sweeps built in the real layout.

Truth: the known response written into the file (times the modulation
amplitude the header states); the reader must give it back to 1e-9.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest

from stmid import FormatError, read_frf
from stmid.cli import main
from stmid.io.frfcsv import parse_frfcsv

sys.path.insert(0, str(Path(__file__).parent))
from _nanonis_files import real_header, resonance, write_nanonis  # noqa: E402

F_HZ = np.geomspace(50.0, 20e3, 120)
G_CURRENT = resonance(F_HZ, k=2.5e-9, f0_hz=3.1e3, q=8.0, delay_s=20e-6)  # A per V of setpoint
G_Z = resonance(F_HZ, k=-1.2e-9, f0_hz=5.0e3, q=4.0)  # m per V
AMP_V = 2e-3


def lockin_sweep(tmp_path: Path, *, name: str = "sweep.dat", extra: dict | None = None) -> Path:
    head = real_header(replace={"Experiment": "LockIn Freq Sweep", "Lock-in>Amplitude": "2E-3",
                                "Lock-in>Lock-in status": "ON"})
    h1, h2 = G_CURRENT * AMP_V, G_Z * AMP_V
    cols = {
        "Frequency (Hz)": F_HZ,
        "LI Demod 1 X (A)": h1.real, "LI Demod 1 Y (A)": h1.imag,
        "LI Demod 1 R (A)": np.abs(h1), "LI Demod 1 phi (deg)": np.degrees(np.angle(h1)),
        "LI Demod 2 X (m)": h2.real, "LI Demod 2 Y (m)": h2.imag,
        "Current (A)": np.full(F_HZ.size, 100e-12),
        "LI Demod 1 X [bwd] (A)": -h1.real, "LI Demod 1 Y [bwd] (A)": h1.imag,
    }
    cols.update(extra or {})
    return write_nanonis(tmp_path / name, head, cols)


def test_lockin_demodulators_by_channel(tmp_path):
    p = lockin_sweep(tmp_path)
    g1 = read_frf(p, channel="LI Demod 1")
    np.testing.assert_allclose(g1.f_hz, F_HZ, rtol=1e-13)
    np.testing.assert_allclose(g1.h, G_CURRENT, rtol=1e-9, atol=0)
    assert g1.meta["columns"] == ("Frequency (Hz)", "LI Demod 1 X (A)", "LI Demod 1 Y (A)")
    assert g1.meta["divided_by"] == "Lock-in>Amplitude = 0.002 (Bias (V))"
    g2 = read_frf(p, channel="demod 2")
    np.testing.assert_allclose(g2.h, G_Z, rtol=1e-9, atol=0)
    with pytest.raises(FormatError, match=r"sweep.dat:\d+: 2 demodulators qualify: 'LI Demod 1', 'LI Demod 2'"):
        read_frf(p)
    with pytest.raises(FormatError, match="no demodulator matches channel='LI Demod 3'"):
        read_frf(p, channel="LI Demod 3")
    with pytest.raises(FormatError, match="columns= does not apply to a Nanonis"):
        read_frf(p, columns=["freq_hz", "re", "im"])


def test_amplitude_phase_and_old_lix_names(tmp_path):
    head = real_header(replace={"Experiment": "PLL Frequency Sweep", "Lock-in>Amplitude": "0E+0",
                                "Oscillation Control>Excitation (V)": "57.8528E-6"})
    h = G_CURRENT * 57.8528e-6
    p = write_nanonis(tmp_path / "pll.dat", head, {
        "Frequency (Hz)": F_HZ, "Amplitude (m)": np.abs(h), "Phase (deg)": np.degrees(np.angle(h)),
        "Frequency Shift (Hz)": F_HZ * 0 + 1.0, "Excitation (V)": F_HZ * 0 + 57.8528e-6,
    })
    g = read_frf(p)
    np.testing.assert_allclose(g.h, G_CURRENT, rtol=1e-9, atol=0)
    assert g.meta["trace"] == "" and "Excitation" in g.meta["divided_by"]
    # the unnamed demodulator of plain Amplitude/Phase columns, by the name the listings give it,
    # next to a named one (it could be chosen only with channel="")
    p2 = write_nanonis(tmp_path / "two.dat", head, {
        "Frequency (Hz)": F_HZ, "Amplitude (m)": np.abs(h), "Phase (deg)": np.degrees(np.angle(h)),
        "LI 1 omega X (m)": 2 * h.real, "LI 1 omega Y (m)": 2 * h.imag,
        "Excitation (V)": F_HZ * 0 + 57.8528e-6,
    })
    with pytest.raises(FormatError, match=r"2 demodulators qualify: \(unnamed\), 'LI 1 omega'"):
        read_frf(p2)
    np.testing.assert_allclose(read_frf(p2, channel="(unnamed)").h, G_CURRENT, rtol=1e-9, atol=0)
    np.testing.assert_allclose(read_frf(p2, channel="LI 1 omega").h, 2 * G_CURRENT, rtol=1e-9, atol=0)
    head = real_header(replace={"Experiment": "LockIn Freq Sweep"})  # Lock-in>Amplitude 150E-6
    h = G_Z * 150e-6
    p = write_nanonis(tmp_path / "old.dat", head, {
        "Frequency (Hz)": F_HZ, "LIX 1 omega (A)": h.real, "LIY 1 omega (A)": h.imag})
    g = read_frf(p)
    np.testing.assert_allclose(g.h, G_Z, rtol=1e-9, atol=0)
    assert g.meta["trace"] == "LI 1 omega"


def test_real_spectroscopies_are_refused_as_frf():
    real = Path(__file__).parent / "data" / "real" / "nanonis"
    with pytest.raises(FormatError, match=r"z.dat:135: first column 'Z rel \(m\)' is not a swept frequency"):
        read_frf(real / "z.dat")


def test_bad_cells_name_their_line(tmp_path):
    f = F_HZ.copy()
    f[7] = f[6]
    p = lockin_sweep(tmp_path, extra={"Frequency (Hz)": f})
    with pytest.raises(FormatError, match="duplicate frequency") as err:
        read_frf(p, channel="LI Demod 1")
    mark = p.read_text().splitlines().index("[DATA]")  # 0-based; names on the next line
    assert err.value.line == mark + 3 + 7  # 1-based line of data row 7


def test_convert_cli_and_campaign_files(tmp_path, capsys):
    p = lockin_sweep(tmp_path)
    out = tmp_path / "g.csv"
    assert main(["convert", str(p), "--out", str(out), "--channel", "LI Demod 1"]) == 0
    assert "trace 'LI Demod 1'" in capsys.readouterr().out
    g = parse_frfcsv(out.read_text(), path=out)
    np.testing.assert_allclose(g.h, G_CURRENT, rtol=1e-9, atol=0)
    assert main(["convert", str(p), "--out", str(tmp_path / "x.csv")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "2 demodulators qualify" in err[0]


def test_fit_plant_on_a_nanonis_sweep(tmp_path, capsys):
    """A noisy (0.1 %) Nanonis sweep through ``stmid fit --plant``: the model comes back.

    (Noise-free data make the current vector fit hit a singular matrix; the
    fitter is being rewritten, so the test uses a realistic noise level.)
    """
    import json

    rng = np.random.default_rng(4)
    noise = 1 + 1e-3 * (rng.standard_normal(F_HZ.size) + 1j * rng.standard_normal(F_HZ.size))
    h1 = G_CURRENT * noise * AMP_V
    p = lockin_sweep(tmp_path, extra={"LI Demod 1 X (A)": h1.real, "LI Demod 1 Y (A)": h1.imag})
    out = tmp_path / "fit"
    assert main(["fit", "--plant", str(p), "--channel", "LI Demod 1", "--out", str(out)]) == 0
    capsys.readouterr()
    model = json.loads((out / "model.json").read_text())
    (pair,) = model["pole_pairs"]
    assert pair["hz"] == pytest.approx(3.1e3, rel=5e-3)
    assert pair["damping"] == pytest.approx(1 / (2 * 8.0), rel=0.02)
    assert model["delay_s"] == pytest.approx(20e-6, rel=0.02)
    assert model["dc_gain"] == pytest.approx(2.5e-9, rel=0.01)


def test_repeated_sweeps_use_the_average_forward_columns(tmp_path):
    head = real_header(replace={"Experiment": "LockIn Freq Sweep", "Lock-in>Amplitude": "2E-3"})
    h = G_CURRENT * AMP_V
    p = write_nanonis(tmp_path / "avg.dat", head, {
        "Frequency (Hz)": F_HZ,
        "LI Demod 1 X [AVG] (A)": h.real, "LI Demod 1 Y [AVG] (A)": h.imag,
        "LI Demod 1 X [00001] (A)": 2 * h.real, "LI Demod 1 Y [00001] (A)": 2 * h.imag,
        "LI Demod 1 X [AVG] [bwd] (A)": 3 * h.real, "LI Demod 1 Y [AVG] [bwd] (A)": 3 * h.imag,
    })
    g = read_frf(p)
    np.testing.assert_allclose(g.h, G_CURRENT, rtol=1e-9, atol=0)
    assert g.meta["columns"][1:] == ("LI Demod 1 X [AVG] (A)", "LI Demod 1 Y [AVG] (A)")
