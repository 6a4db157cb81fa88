"""Fixed-seed mutation fuzzing of read_frf, load_campaign and read_model (tests/_fuzz.py).

Every mutant of the real exports (tests/data/real), of an stmid FRF CSV, of the
test campaigns and of the reference models must end in a one-line
StmidError or in a result that passes independent sanity checks (finite,
increasing frequencies; finite response; physical model ranges). The harness
is checked too: the unmutated seeds are sane and a corrupt result is caught.
"""

from __future__ import annotations

import collections
import warnings

import numpy as np
import pytest

import _fuzz
from stmid.frd import FrequencyResponse
from stmid.io.read import read_frf

SEED = 20261217
N_FRF, N_CAMPAIGN, N_MODEL = 260, 40, 120


@pytest.fixture(scope="module")
def verdicts(tmp_path_factory):
    out = collections.defaultdict(list)
    root = tmp_path_factory.mktemp("fuzz")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # suspect-result warnings are fine here; exceptions are the subject
        for i, case in enumerate(_fuzz.corpus(SEED, N_FRF, N_CAMPAIGN, N_MODEL)):
            folder = root / str(i)
            folder.mkdir()
            out[case.target].append((case.label, case.run(folder)))
    return out


@pytest.mark.parametrize("target, n", [("frf", N_FRF), ("campaign", N_CAMPAIGN), ("model", N_MODEL)])
def test_every_mutant_is_a_clean_error_or_a_sane_result(verdicts, target, n):
    got = verdicts[target]
    defects = [(label, v) for label, v in got if v not in ("error", "sane")]
    assert len(got) == n
    assert defects == []
    kinds = collections.Counter(v for _, v in got)
    assert kinds["error"] > 0 and kinds["sane"] > 0  # the corpus exercises both outcomes


def test_the_unmutated_seeds_are_sane():
    for name, kwargs in _fuzz.REAL_FILES.items():
        assert _fuzz.frf_insanity(read_frf(_fuzz.REAL / name, **kwargs)) is None, name
    for name, d in _fuzz._model_seeds():
        from stmid.model import ResonantModel

        assert _fuzz.model_insanity(ResonantModel.from_dict(d)) is None, name


def test_the_sanity_checks_catch_absurd_results():
    fr = FrequencyResponse(np.array([1.0, 2.0]), np.array([1.0 + 0j, 2.0 + 0j]))
    assert _fuzz.frf_insanity(fr) is None

    class Fake:  # what a reader that let 1e308 or a decreasing grid through would return
        f_hz = np.array([1.0, 2.0])
        h = np.array([1.0, np.inf])
        variance = coherence = None

    assert _fuzz.frf_insanity(Fake()) == "non-finite response"
    Fake.h, Fake.f_hz = np.array([1.0, 1.0]), np.array([2.0, 1.0])
    assert _fuzz.frf_insanity(Fake()) == "frequencies not strictly increasing"
    from stmid.reference import scanner

    big = scanner("lyding").with_dc_gain_db(300.0)
    assert _fuzz.model_insanity(big).startswith("DC gain")
