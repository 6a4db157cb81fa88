"""Touchstone reading on synthetic files: formats, units, port order, v2, noise, errors.

Truth: the complex numbers written into each file, converted per the
Touchstone rules (MA: linear magnitude and degrees; DB: 20 log10 and degrees).
"""

from __future__ import annotations

import numpy as np
import pytest

from stmid import FormatError, read_frf

F_HZ = [1.0e6, 2.0e6, 5.0e6]
# 2x2 matrix per frequency; distinct values so a wrong index is caught.
S = np.array([[[0.1 + 0.2j, 0.3 - 0.4j], [0.5 + 0.6j, -0.7 + 0.8j]]]) * np.array(
    [1.0, 0.5, 0.25]
)[:, None, None]


def _pairs(z, fmt):
    if fmt == "RI":
        return f"{z.real!r} {z.imag!r}"
    ang = float(np.degrees(np.angle(z)))
    if fmt == "MA":
        return f"{abs(z)!r} {ang!r}"
    return f"{float(20 * np.log10(abs(z)))!r} {ang!r}"


def _s2p(fmt, unit="MHz", scale=1e6):
    lines = ["! synthetic 2-port", f"# {unit} S {fmt} R 75"]
    for f, m in zip(F_HZ, S):
        # v1 two-port order: 11 21 12 22
        vals = [m[0, 0], m[1, 0], m[0, 1], m[1, 1]]
        lines.append(f"{f / scale!r} " + " ".join(_pairs(complex(z), fmt) for z in vals))
    return "\n".join(lines) + "\n"


@pytest.mark.parametrize("fmt", ["RI", "MA", "DB"])
@pytest.mark.parametrize(("unit", "scale"), [("Hz", 1.0), ("kHz", 1e3), ("mhz", 1e6), ("GHZ", 1e9)])
def test_two_port_formats_units_and_order(tmp_path, fmt, unit, scale):
    path = tmp_path / "dut.s2p"
    path.write_text(_s2p(fmt, unit, scale))
    default = read_frf(path)
    np.testing.assert_allclose(default.f_hz, F_HZ, rtol=1e-15)
    np.testing.assert_allclose(default.h, S[:, 1, 0], rtol=1e-12)  # S21 by default
    for name, (i, j) in {"S11": (0, 0), "s12": (0, 1), "21": (1, 0), "S2,2": (1, 1)}.items():
        np.testing.assert_allclose(read_frf(path, channel=name).h, S[:, i, j], rtol=1e-12)
    assert default.meta["z0_ohm"] == 75.0 and default.meta["data_format"] == fmt
    assert default.meta["channel"] == "S21"


def test_one_port_default_s11_and_option_defaults(tmp_path):
    # No option values: GHz, S, MA, R 50 by default; comments after data.
    path = tmp_path / "PROBE.S1P"
    path.write_text("#\n1.5 0.5 90 ! first\n2.5 0.25 -90\n")
    fr = read_frf(path)
    np.testing.assert_allclose(fr.f_hz, [1.5e9, 2.5e9], rtol=1e-15)
    np.testing.assert_allclose(fr.h, [0.5j, -0.25j], atol=1e-15)
    assert fr.meta["z0_ohm"] == 50.0 and fr.meta["channel"] == "S11"


def test_four_port_row_major_wrapped_lines_needs_channel(tmp_path):
    rng = np.random.default_rng(3)
    m = rng.normal(size=(2, 4, 4)) + 1j * rng.normal(size=(2, 4, 4))
    lines = ["# Hz Z RI R 50"]
    for f, mat in zip([10.0, 20.0], m):
        for r in range(4):  # one matrix row per line, frequency on the first
            head = f"{f!r} " if r == 0 else "    "
            lines.append(head + " ".join(f"{z.real!r} {z.imag!r}" for z in mat[r].tolist()))
    path = tmp_path / "net.s4p"
    path.write_text("\n".join(lines) + "\n")
    np.testing.assert_allclose(read_frf(path, channel="Z34").h, m[:, 2, 3], rtol=1e-15)
    np.testing.assert_allclose(read_frf(path, channel="41").h, m[:, 3, 0], rtol=1e-15)
    with pytest.raises(FormatError, match=r"net.s4p:1: 4-port file.*channel= such as 'Z21'"):
        read_frf(path)
    with pytest.raises(FormatError, match="asks for S-parameters but the file holds Z"):
        read_frf(path, channel="S21")
    with pytest.raises(FormatError, match="is not a parameter of this 4-port file"):
        read_frf(path, channel="Z51")


def test_two_port_noise_block_is_skipped(tmp_path):
    text = _s2p("RI") + "! noise parameters\n1.0 1.2 0.5 45 0.3\n3.0 1.4 0.4 60 0.35\n"
    path = tmp_path / "amp.s2p"
    path.write_text(text)
    fr = read_frf(path)
    assert len(fr) == 3
    np.testing.assert_allclose(fr.h, S[:, 1, 0], rtol=1e-12)


def test_version2_keywords_and_12_21_order(tmp_path):
    body = [
        "[Version] 2.0",
        "# MHz S RI R 50",
        "[Number of Ports] 2",
        "[Two-Port Data Order] 12_21",
        "[Number of Frequencies] 3",
        "[Reference] 50 50",
        "[Network Data]",
    ]
    for f, m in zip(F_HZ, S):
        vals = [m[0, 0], m[0, 1], m[1, 0], m[1, 1]]  # row-major
        body.append(f"{f / 1e6!r} " + " ".join(_pairs(complex(z), "RI") for z in vals))
    body.append("[End]")
    path = tmp_path / "v2.ts"
    path.write_text("\n".join(body) + "\n")
    fr = read_frf(path)
    np.testing.assert_allclose(fr.h, S[:, 1, 0], rtol=1e-12)
    np.testing.assert_allclose(read_frf(path, channel="S12").h, S[:, 0, 1], rtol=1e-12)
    assert fr.meta["version"] == 2


def test_touchstone_errors_name_file_and_line(tmp_path):
    p = tmp_path / "bad.s2p"
    p.write_text("# MHz S RI R 50\n1 0 0 0 0 0 0 0 0\n2 0 0 0 0 0 0 0\n")
    with pytest.raises(FormatError, match=r"bad.s2p:3: incomplete record: 8 of 9 numbers"):
        read_frf(p)
    p.write_text("# MHz S RI R 50\n1 0 0 0 0 0 0 0 0\n1 0 0 0 0 0 0 0 0\n")
    with pytest.raises(FormatError, match=r"bad.s2p:3: duplicate frequency 1000000 Hz"):
        read_frf(p)
    p.write_text("# MHz S RI R 50\n1 0 0 abc 0 0 0 0 0\n")
    with pytest.raises(FormatError, match=r"bad.s2p:2: non-numeric value 'abc'"):
        read_frf(p)
    p.write_text("# MHz S RI R 50\n1 0 0 nan 0 0 0 0 0\n")
    with pytest.raises(FormatError, match=r"bad.s2p:2: S21 is nan"):
        read_frf(p)
    p.write_text("# MHz Q RI\n1 0 0 0 0 0 0 0 0\n")
    with pytest.raises(FormatError, match=r"bad.s2p:1: unknown option 'Q'"):
        read_frf(p)
    p.write_text("! only comments\n")
    with pytest.raises(FormatError, match=r"bad.s2p:1: no option line"):
        read_frf(p)
    p.write_text("# MHz S RI R 50\n")
    with pytest.raises(FormatError, match=r"bad.s2p:1: option line but no data rows"):
        read_frf(p)
    with pytest.raises(FormatError, match="columns= does not apply to a Touchstone file"):
        read_frf(p, columns=["freq_hz", "re", "im"])
