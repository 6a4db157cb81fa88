"""Results cross process boundaries (multiprocessing, joblib, caches): each
pickles and deep-copies to an equal object. FrequencyResponse and FitResult
hold read-only mapping views, which pickle refused; TipCrash's keyword-only
constructor made unpickling fail, and a process pool whose worker raised one broke."""

from __future__ import annotations

import copy
import pickle
import warnings
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np
import pytest

from stmid import FrequencyResponse
from stmid.errors import TipCrash
from stmid.fit import FitWarning, fit_plant
from stmid.io.campaign import load_campaign

DATA = Path(__file__).resolve().parent / "data" / "campaigns"


def _crash(_: int) -> None:
    raise TipCrash(t_s=0.1, gap_a=1.0, floor_a=2.0, where="band x", why="lower the amplitude")


def test_frequency_response_and_campaign_objects_pickle():
    fr = FrequencyResponse([1.0, 2.0], [1 + 1j, 2.0], variance=[0.1, 0.2], name="G", meta={"source": "a.csv"})
    for back in (pickle.loads(pickle.dumps(fr)), copy.deepcopy(fr)):
        np.testing.assert_array_equal(back.h, fr.h)
        np.testing.assert_array_equal(back.variance, fr.variance)
        assert back.name == "G" and dict(back.meta) == {"source": "a.csv"}
        with pytest.raises(TypeError):
            back.meta["x"] = 1  # still read-only
    est = load_campaign(DATA / "pyadkin").plant()
    back = pickle.loads(pickle.dumps(est))
    np.testing.assert_array_equal(back.g.h, est.g.h)


def test_fit_result_pickles_to_the_same_model_json():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", FitWarning)
        r = fit_plant(load_campaign(DATA / "omicron").plant().g)
    back = pickle.loads(pickle.dumps(r))
    assert back.model == r.model and back.to_dict() == r.to_dict()
    assert copy.deepcopy(r).to_dict() == r.to_dict()


def test_tip_crash_crosses_a_process_pool():
    e = pickle.loads(pickle.dumps(TipCrash(t_s=0.1, gap_a=1.0, floor_a=2.0, where="x", why="y")))
    assert (e.t_s, e.gap_a, e.floor_a, e.where, e.why, e.exit_code) == (0.1, 1.0, 2.0, "x", "y", 3)
    with ProcessPoolExecutor(max_workers=1) as pool:
        with pytest.raises(TipCrash, match=r"tip crash at t = 0\.1 s \(band x\)"):
            pool.submit(_crash, 0).result(timeout=60)
