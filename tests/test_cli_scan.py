"""`stmid scan`: outputs, bad input (exit 2, nothing written) and a tip crash (exit 3)."""

import numpy as np
import pytest

from stmid.cli import main
from stmid.sim.scan import SERIES_COLUMNS

SMALL = ["--lines", "3", "--pixels", "16", "--size-nm", "5"]


def test_scan_writes_images_and_series(tmp_path, capsys):
    out = tmp_path / "out"
    rc = main(["scan", "--scanner", "pyadkin", "--surface", "litho-lines", "--selftune", "on", "--lines", "3",
               "--pixels", "16", "--seed", "2", "--out", str(out)])
    assert rc == 0
    for f in ("topography.png", "current_error.png", "ctilde.png", "lbh.png", "series.csv", "images.npz"):
        assert (out / f).stat().st_size > 0
    lines = [ln for ln in (out / "series.csv").read_text().splitlines() if not ln.startswith("#")]
    assert lines[0] == ",".join(SERIES_COLUMNS) == "t_s,x_nm,y_line,y_err,w,ctilde,gain_factor"
    data = np.array([[float(c) for c in ln.split(",")] for ln in lines[1:]])
    assert set(data[:, 2]) == {0.0, 1.0, 2.0}
    assert data[:, 1].max() == pytest.approx(20.0, abs=0.01)
    # the gain factor follows 1/1.5 on the 6-10 nm litho line (LBH x 2.25), away from its edges
    on_line = (data[:, 1] > 7.0) & (data[:, 1] < 9.5)
    assert np.mean(data[on_line, 6]) == pytest.approx(1 / 1.5, rel=0.05)
    with np.load(out / "images.npz") as z:
        assert z["lbh_ev"].shape == (3, 16) and float(z["width_nm"]) == 20.0
        images = {k: z[k] for k in z.files}
    # the Gwyddion file holds the same maps in SI units with the physical size, read back by gwyfile
    import gwyfile

    gwy = gwyfile.load(str(out / "images.gwy"))
    fields = gwyfile.util.get_datafields(gwy)
    assert sorted(fields) == sorted(["Topography", "Current error rms (nepers)", "C~ = RY/RW", "LBH estimate",
                                     "LBH of the surface (truth)"])
    for title, key, scale, unit in (("Topography", "topography_a", 1e-10, "m"), ("LBH estimate", "lbh_ev", 1.0, "eV"),
                                    ("C~ = RY/RW", "ctilde", 1.0, "V^-1")):
        field = fields[title]
        np.testing.assert_allclose(field.data, images[key] * scale, rtol=1e-15, atol=0)
        assert (field.xreal, field.yreal) == (pytest.approx(20e-9, rel=1e-15), pytest.approx(20e-9, rel=1e-15))
        assert field["si_unit_xy"]["unitstr"] == "m" and field["si_unit_z"]["unitstr"] == unit
    assert "instrument time" in capsys.readouterr().out


@pytest.mark.parametrize(
    "extra, match",
    [
        (["--factor-min", "3", "--factor-max", "0.5"], "inverted"),
        (["--surface", "no-such-surface"], "unknown surface"),
        (["--scanner", "nosuch"], "unknown scanner"),
        (["--speed-nm-s", "0"], "speed"),
        (["--dither-hz", "30000"], "Nyquist"),
        (["--tip-time-s", "1"], "--tip-time-s applies to --surface tip-change"),  # was ignored
        (["--surface", "tip-change", "--tip-time-s", "-1"], "the tip change must come at t >= 0 s"),
        (["--ki", "-1"], "has the opposite sign of the plant's DC gain"),  # ran away, exit 0
        (["--snr-db", "100"], "beyond the junction's linear range"),  # ~500 Np, a crash blamed on the loop
    ],
)
def test_bad_input_is_one_line_exit_2_and_writes_nothing(tmp_path, capsys, extra, match):
    out = tmp_path / "out"
    base = {"--scanner": "pyadkin", "--surface": "litho-lines", "--selftune": "off"}
    for k, v in zip(extra[::2], extra[1::2]):
        base[k] = v
    argv = ["scan", *[a for kv in base.items() for a in kv], *SMALL, "--out", str(out)]
    assert main(argv) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and match in err[0]
    assert not out.exists()


def test_bad_surface_file_names_the_file(tmp_path, capsys):
    f = tmp_path / "surf.npz"
    np.savez(f, height_a=np.zeros((3, 3)), size_nm=np.array([5.0, 5.0]))
    assert main(["scan", "--scanner", "pyadkin", "--surface", str(f), "--selftune", "off", *SMALL,
                 "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err
    assert str(f) in err and "phi_ev" in err


def test_a_cliff_in_the_topography_is_a_tip_crash_exit_3(tmp_path, capsys):
    # a 6 Å step (set-point gap 7 Å, crash floor 2 Å) arriving faster than the loop can retract
    nx = 200
    h = np.where(np.arange(nx) >= nx // 2, 6.0, 0.0)[None, :].repeat(4, axis=0)
    f = tmp_path / "cliff.npz"
    np.savez(f, height_a=h, phi_ev=np.full(h.shape, 4.0), size_nm=np.array([5.0, 5.0]))
    out = tmp_path / "o"
    assert main(["scan", "--scanner", "pyadkin", "--surface", str(f), "--selftune", "on", *SMALL,
                 "--out", str(out)]) == 3
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "tip crash" in err[0]
    assert not out.exists()
