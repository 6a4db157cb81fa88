"""The amplitude tracker's compiled loop (stmid.lbh.tracker_kernel).

Truths: ``scipy.signal.lfilter`` for the band-pass and the Python loop of
``LyapunovFilter._loop`` (what ``step`` runs) for the Lyapunov filter, to the
last bit; numba's own machine code of the same source; a fresh interpreter's
``sys.modules``; the digests of the sources the shipped IR was made from.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from scipy import signal

from stmid import InputError, shipped_ir
from stmid.lbh import AmplitudeTracker, BandPass, LyapunovFilter
from stmid.lbh.sections import steady_state

FS = 50_000.0


def _signal(n, seed=0):
    rng = np.random.default_rng(seed)
    t = np.arange(n) / FS
    return 0.3 * np.sin(2 * np.pi * 1000.0 * t + 0.4) + 0.05 * rng.normal(size=n) + 0.2


def test_bandpass_process_is_lfilter_bit_for_bit_across_chunks():
    x = _signal(20_000)
    bp = BandPass(FS, 1000.0, 300.0)
    b, a = bp.ba
    # primed as BandPass primes (its closed form, tests/test_lbh_sections.py checks it against lfilter_zi)
    ref, _ = signal.lfilter(b, a, x, zi=steady_state(b, a) * x[0])
    got = np.concatenate([bp.process(x[:7]), bp.process(x[7:12_345]), bp.process(x[12_345:])])
    assert got.tobytes() == ref.tobytes()
    with pytest.raises(InputError, match=r"1-D"):
        bp.process(np.zeros((2, 3)))


def test_lyapunov_process_is_the_python_loop_bit_for_bit_across_chunks():
    x = _signal(30_000, seed=1)
    ref = LyapunovFilter(FS, 1000.0, 300.0)
    want = np.concatenate([ref._loop(x[:10_001]), ref._loop(x[10_001:])])
    lf = LyapunovFilter(FS, 1000.0, 300.0)
    got = np.concatenate([lf.process(x[:5]), lf.process(x[5:20_000]), lf.process(x[20_000:])])
    assert got.tobytes() == want.tobytes()
    assert lf.n == ref.n == x.size and lf.theta.tobytes() == ref.theta.tobytes()
    # and it tracks: the band-passed 0.3 amplitude after 10 time constants (2 / gamma each)
    tr = AmplitudeTracker(fs_hz=FS, dither_hz=1000.0, gamma=300.0)
    est = tr.process(_signal(int(FS * 10 * 2 / 300.0) + 2000, seed=2))
    assert est[-1] == pytest.approx(0.3, rel=0.02)


def test_tracker_process_equals_step_bit_for_bit():
    x = _signal(3000, seed=3)
    a, b = AmplitudeTracker(fs_hz=FS, dither_hz=1000.0, gamma=200.0), AmplitudeTracker(fs_hz=FS, dither_hz=1000.0, gamma=200.0)
    assert a.process(x).tobytes() == np.array([b.step(v) for v in x]).tobytes()


def test_the_shipped_tracker_ir_is_made_from_the_sources_as_they_are():
    from stmid.lbh.tracker_kernel import IR_FILE, IR_SOURCES

    rec = shipped_ir.record(IR_FILE)
    assert rec["sources"] == shipped_ir.source_digests(IR_SOURCES), "run python scripts/make_kernel_ir.py"
    assert rec["symbol"] in IR_FILE.read_text(encoding="utf-8")


_RUN = r"""
import ctypes, json, sys
import numpy as np
from stmid.lbh import AmplitudeTracker
from stmid.lbh import tracker_kernel
rng = np.random.default_rng(7)
x = 0.2 * np.sin(2 * np.pi * 900.0 * np.arange(20000) / 50000.0) + 0.01 * rng.normal(size=20000)
def run():
    return AmplitudeTracker(fs_hz=50000.0, dither_hz=900.0, gamma=150.0).process(x).tolist()
got = {"amp": run(), "numba": "numba" in sys.modules, "scipy.signal": "scipy.signal" in sys.modules}
if "--numba" in sys.argv:
    from stmid.lbh.tracker_engine import compile_tracker
    cfunc = compile_tracker()
    numbas = ctypes.CFUNCTYPE(None, *[ctypes.c_void_p] * 6)(cfunc.address)
    tracker_kernel.KERNEL = type("K", (), {"load": staticmethod(lambda argtypes: numbas)})()
    got["numbas"] = run()
print(json.dumps(got))
"""


def _run(cache: Path, *args: str) -> dict:
    env = {**os.environ, "NUMBA_CACHE_DIR": str(cache)}
    out = subprocess.run([sys.executable, "-c", _RUN, *args], check=True, capture_output=True, text=True, env=env)
    return json.loads(out.stdout.strip().splitlines()[-1])


def test_cold_start_builds_from_the_shipped_ir_and_warm_start_loads_without_numba(tmp_path):
    cold = _run(tmp_path, "--numba")
    # built from stmid/lbh/tracker.ll without numba; = numba's machine code of the source now, bit for bit
    assert not cold["numba"] and not cold["scipy.signal"] and cold["amp"] == cold["numbas"]
    assert len(sorted((tmp_path / "native").glob("lbh-tracker.*-*.o"))) == 1
    warm = _run(tmp_path)
    assert not warm["numba"] and warm["amp"] == cold["amp"]
