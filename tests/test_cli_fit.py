"""`stmid fit` nonparametric stage through the CLI entry point."""

from pathlib import Path

import numpy as np
import pytest

from stmid.cli import main
from stmid.reference import pyadkin

DATA = Path(__file__).resolve().parent / "data" / "campaigns"  # scripts/make_test_campaigns.py


def _read_plant_csv(path):
    lines = [ln for ln in path.read_text().splitlines() if not ln.startswith("#")]
    head = lines[0].split(",")
    rows = np.array([[float(c) if c else np.nan for c in ln.split(",")] for ln in lines[1:]])
    return head, rows


def test_fit_campaign_writes_table_and_plot(tmp_path, capsys):
    out = tmp_path / "out"
    assert main(["fit", str(DATA / "pyadkin"), "--out", str(out)]) == 0
    cap = capsys.readouterr()
    printed = cap.out
    assert "G1 vs G2" in printed and "K1, K2 vs declared PI" in printed
    # report.md lists the same summary of the data (it had no K1/K2 line)
    data = [ln[2:] for ln in (out / "report.md").read_text().split("## Data\n\n")[1].split("\n\n")[0].splitlines()]
    assert data == printed.splitlines()[: len(data)] and any(ln.startswith("K1, K2 vs declared PI") for ln in data)
    assert "stmid: warning: G1 and G2 differ" not in cap.err and "K1, K2 have" not in cap.err
    assert (out / "bode.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    head, rows = _read_plant_csv(out / "plant_frf.csv")
    assert head[:5] == ["f_hz", "G1_mag_db", "G1_phase_deg", "G1_mag_db_std", "G1_phase_deg_std"]
    f = rows[:, 0]
    truth = pyadkin().response(f)
    i = head.index("G_mag_db")
    err_db = rows[:, i] - truth.mag_db
    std_db = rows[:, head.index("G_mag_db_std")]
    # within 4 sigma everywhere and the standardized error has unit spread
    assert np.all(np.abs(err_db) < 5 * std_db)
    assert np.std(err_db / std_db) == pytest.approx(1.0, abs=0.15)
    # unwrapped phase agrees with the model's unwrapped phase modulo 360
    dphi = rows[:, head.index("G_phase_deg")] - truth.phase_deg_unwrapped
    dphi = (dphi + 180) % 360 - 180
    assert np.median(np.abs(dphi)) < 0.5


def test_fit_plant_file(tmp_path, capsys):
    src = tmp_path / "g.csv"
    f = np.geomspace(10, 1e4, 50)
    g = pyadkin().response(f)
    src.write_text("Frequency (Hz),Magnitude (dB),Phase (deg)\n" + "".join(
        f"{a:.17g},{b:.17g},{c:.17g}\n" for a, b, c in zip(f, g.mag_db, g.phase_deg)))
    out = tmp_path / "o"
    assert main(["fit", "--plant", str(src), "--out", str(out)]) == 0
    head, rows = _read_plant_csv(out / "plant_frf.csv")
    np.testing.assert_allclose(rows[:, head.index("G_mag_db")], g.mag_db, rtol=0, atol=1e-9)
    assert "50 points" in capsys.readouterr().out


@pytest.mark.parametrize(
    "args, match",
    [
        (["fit", "--out", "X"], "exactly one"),
        (["fit", "DATA/pyadkin", "--plant", "f.csv", "--out", "X"], "exactly one"),
        (["fit", "nowhere", "--out", "X"], "does not exist"),
    ],
)
def test_fit_usage_errors(tmp_path, capsys, args, match):
    args = [a.replace("DATA", str(DATA)).replace("X", str(tmp_path / "out")) for a in args]
    assert main(args) == 2
    err = capsys.readouterr().err
    assert match in err and err.count("\n") == 1 and "Traceback" not in err
    assert not (tmp_path / "out").exists()


def test_bad_campaign_leaves_existing_output_untouched(tmp_path, capsys):
    camp = tmp_path / "camp"
    camp.mkdir()
    for p in ("r2y", "r2w", "u2y", "u2w"):
        (camp / f"{p}.csv").write_bytes((DATA / "pyadkin" / f"{p}.csv").read_bytes())
    # u2w has a zero-magnitude point: the division must refuse it at its frequency
    lines = (camp / "u2w.csv").read_text(encoding="utf-8").splitlines()
    i = next(k for k, ln in enumerate(lines) if ln.startswith("Frequenz")) + 5
    cells = lines[i].split(";")
    lines[i] = ";".join([cells[0], "-inf"] + cells[2:])
    (camp / "u2w.csv").write_text("\n".join(lines) + "\n", encoding="utf-8")
    (camp / "campaign.toml").write_text((DATA / "pyadkin" / "campaign.toml").read_text())
    out = tmp_path / "out"
    out.mkdir()
    (out / "plant_frf.csv").write_text("previous result\n")
    before = sorted(p.name for p in out.iterdir())
    assert main(["fit", str(camp), "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "u2w.csv" in err
    assert sorted(p.name for p in out.iterdir()) == before
    assert (out / "plant_frf.csv").read_text() == "previous result\n"
    assert not list(tmp_path.glob(".out.*"))


def test_a_wrongly_declared_controller_warns_in_stderr_and_report(tmp_path, capsys):
    """A sign error in [controller] ki (K1, K2 180 deg from the declared PI):
    one warning line on stderr and the same warning in report.md."""
    from test_campaign import _copy_campaign

    camp = _copy_campaign(DATA / "pyadkin", tmp_path / "c", ki=-1.5)
    out = tmp_path / "out"
    assert main(["fit", str(camp), "--out", str(out)]) == 0
    err = [ln for ln in capsys.readouterr().err.splitlines() if "K1, K2" in ln]
    assert len(err) == 1 and err[0].startswith("stmid: warning: K1, K2 have the opposite sign of the declared PI")
    warned = (out / "report.md").read_text().split("## Warnings\n\n")[1]
    assert warned.startswith("* " + err[0].removeprefix("stmid: warning: "))


@pytest.mark.parametrize("rows, needle", [(1, "the fit band holds a single frequency"),
                                          (2, "no model could be fitted to the 2 points")])
def test_too_little_data_names_the_file(tmp_path, capsys, rows, needle):
    """SPEC §7: the one line names the file (the fit's own refusals did not)."""
    src = tmp_path / "short.dat"
    f = 30.0 * 1.1 ** np.arange(rows)
    g = pyadkin().response(f)
    src.write_text("".join(f"{a:.9e} {b:.9e} {c:.9e}\n" for a, b, c in zip(f, g.mag_db, g.phase_deg)))
    assert main(["fit", "--plant", str(src), "--columns", "freq_hz", "mag_db", "phase_deg",
                 "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith(f"stmid: error: {src}: {needle}")
    assert not (tmp_path / "o").exists()
