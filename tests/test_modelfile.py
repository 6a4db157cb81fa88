"""model.json reading and writing (SPEC §7)."""

from __future__ import annotations

import json

import pytest

from stmid.errors import InputError
from stmid.io.modelfile import read_model, write_model
from stmid.reference import omicron, pyadkin


def test_roundtrip_keeps_every_parameter(tmp_path):
    for m in (pyadkin(), omicron()):
        path = tmp_path / f"{m.name}.json"
        write_model(m, path, fit={"rms_db": 0.1, "chi2_per_dof": float("nan")})
        back = read_model(path)
        assert back == m  # dataclass equality: every parameter identical
        d = json.loads(path.read_text())
        assert d["stmid_model"] == 1 and d["form"] == "resonant"
        assert d["fit"]["chi2_per_dof"] is None  # NaN is written as null
        assert d["dc_gain_db"] == pytest.approx(20 * __import__("math").log10(abs(m.dc_gain)), rel=1e-12)


def test_malformed_json_names_file_and_line(tmp_path):
    path = tmp_path / "bad.json"
    path.write_text('{\n  "stmid_model": 1,\n  "dc_gain": 12,,\n}\n')
    with pytest.raises(InputError) as ei:
        read_model(path)
    assert ei.value.path == str(path) and ei.value.line == 3
    assert f"{path}:3:" in str(ei.value)


def test_not_a_model_and_missing_file(tmp_path):
    path = tmp_path / "x.json"
    path.write_text('{"stmid_pimap": 1}')
    with pytest.raises(InputError, match="not an stmid model") as ei:
        read_model(path)
    assert str(path) in str(ei.value)
    path.write_text("[1, 2]")
    with pytest.raises(InputError, match="must be an object"):
        read_model(path)
    with pytest.raises(InputError, match="no such file"):
        read_model(tmp_path / "absent.json")
