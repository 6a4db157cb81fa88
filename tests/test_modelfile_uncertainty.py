"""model.json with the uncertainty keys beyond SPEC §7 (covariance, at_bound,
undetermined): still read by read_model, and the covariance read back."""

from __future__ import annotations

import json

import numpy as np
import pytest

from stmid.errors import InputError
from stmid.io.modelfile import read_model, read_model_covariance, write_model
from stmid.reference import pyadkin


def _doc(cov_block):
    m = pyadkin()
    d = m.to_dict(fit=None, uncertainty={"dc_gain": 0.1, "at_bound": ["pole_pair_0_damping"], "covariance": cov_block})
    return m, d


def test_extra_keys_load_and_covariance_round_trips(tmp_path):
    block = {
        "names": ["ln_abs_dc_gain", "delay_s", "real_pole_0"],
        "coordinates": ["ln|C|", "T (µs)", "ln(p/Hz)"],
        "matrix": [[4.0, 0.0, None], [0.0, 0.0, None], [None, None, None]],
        "undetermined": ["real_pole_0"],
        "fixed": ["delay_s"],
        "null_means": "null: not determined",
    }
    m, d = _doc(block)
    path = tmp_path / "model.json"
    path.write_text(json.dumps(d, allow_nan=False))
    assert read_model(path) == m  # the SPEC reader ignores the extra keys
    pc = read_model_covariance(path)
    assert pc.names == tuple(block["names"]) and pc.fixed == ("delay_s",)
    expected = np.array([[4.0, 0.0, np.nan], [0.0, 0.0, np.nan], [np.nan, np.nan, np.inf]])
    np.testing.assert_array_equal(pc.matrix, expected)
    np.testing.assert_array_equal(pc.sd, [2.0, 0.0, np.inf])


def test_file_without_covariance_gives_none(tmp_path):
    path = tmp_path / "model.json"
    write_model(pyadkin(), path)
    assert read_model_covariance(path) is None


def test_malformed_covariance_names_the_file(tmp_path):
    _, d = _doc({"names": ["a", "b"], "matrix": [[1.0]]})
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(d))
    with pytest.raises(InputError, match=r"bad\.json: .*shape \(1, 1\) for 2 names"):
        read_model_covariance(path)
