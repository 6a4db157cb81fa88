"""The vector fit run from cached machine code (stmid.fit.vf_native).

Truth: numba's own compiled functions (``vf_relocation.order_paired_poles``
and ``fit_scaled``) on the same arguments, bit for bit; the addresses numba
itself registers (``c_helpers``); a fresh
interpreter's ``sys.modules``.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys

import numpy as np
import pytest
from _fit_data import log_grid, noisy_response

from stmid import native
from stmid.errors import InputError
from stmid.fit import vectfit, vf_native
from stmid.reference import lyding, omicron, pyadkin


class _Both:
    """The fit's compiled code, called twice on copies of each call's
    arguments (native object, then numba); both results are kept."""

    def __init__(self):
        self.native = vf_native.native_fit()
        self.numba = vf_native.numba_code()
        self.calls: list[tuple[str, object, object]] = []

    def order_paired_poles(self, p):
        a = self.native.order_paired_poles(p.copy())
        b = self.numba.order_paired_poles(p.copy())
        self.calls.append(("order", (a,), (b,)))
        return b

    def fit_scaled(self, *args):
        def copies():  # the buffers filled in place start equal (NaN) in both runs
            out = [a.copy() if isinstance(a, np.ndarray) else a for a in args]
            out[8].fill(np.nan)
            out[9].fill(-7)
            out[10].fill(np.nan)
            return out

        a_args, b_args = copies(), copies()
        a = self.native.fit_scaled(*a_args)
        b = self.numba.fit_scaled(*b_args)
        self.calls.append(("fit", (*a, *a_args[8:]), (*b, *b_args[8:])))
        return b


def _assert_same_bits(x, y):
    if isinstance(x, np.ndarray):
        assert x.dtype == y.dtype and x.shape == y.shape
        assert x.tobytes() == y.tobytes()  # bit for bit (NaN payloads and signed zeros included)
    else:
        assert type(x) is type(y)
        assert np.asarray(x).tobytes() == np.asarray(y).tobytes()  # floats bit for bit, NaN included


def _overflow_data():
    # h = K s / (s + a) with the pole far above the band: |h| <= 1e307 on the
    # grid, but d = K ~ 1e310 does not fit in a double
    f = log_grid(200)
    s = 2j * np.pi * f
    g = s / (s + 2 * np.pi * 2e6)
    return f, 1e307 * g / np.abs(g).max()


def _cases():
    f = log_grid(400)
    m_o, m_p, m_l = omicron(), pyadkin(), lyding()
    h_p = m_p.response(f).h
    noisy = noisy_response(m_l, seed=5)
    pairs_off = np.array([-50 + 3000j, -60 - 3100j, -400.0])  # not closed under conjugation
    return {
        "exact omicron": (f, m_o.response(f).h, {"n_poles": 4, "delay_s": m_o.delay_s}),
        "rank-deficient pyadkin + 3": (f, h_p, {"n_poles": 10, "weights": 1 / np.abs(h_p), "delay_s": m_p.delay_s}),
        "noisy lyding, not relaxed": (noisy.f_hz, noisy.h, {"n_poles": 11, "weights": 1 / np.abs(noisy.h),
                                                                  "relaxed": False, "delay_s": m_l.delay_s}),
        "linear asymptote, one step": (f, h_p, {"n_poles": 6, "asymptote": "linear", "max_iterations": 1}),
        "no asymptote": (f, h_p, {"n_poles": 7, "asymptote": "none", "delay_s": m_p.delay_s}),
        "zero response": (f, np.zeros(f.size, complex), {"n_poles": 4}),
        "scaled by 1e300": (f, h_p * 1e300, {"n_poles": 7, "weights": np.full(f.size, 1e-300), "delay_s": m_p.delay_s}),
        "unpaired starting poles": (f, h_p, {"initial_poles_rad_s": pairs_off}),
        "overflow": (*_overflow_data(), {"n_poles": 2}),
    }


@pytest.mark.parametrize("case", sorted(_cases()))
def test_the_cached_machine_code_gives_numbas_results_bit_for_bit(case, monkeypatch):
    f, h, options = _cases()[case]
    both = _Both()
    monkeypatch.setattr(vectfit, "_code", lambda: both)
    try:
        vectfit.vector_fit(f, h, **options)
    except InputError:
        assert case == "overflow"
    else:
        assert case != "overflow"
    kinds = [kind for kind, _, _ in both.calls]
    assert kinds.count("fit") == 1 and kinds[0] == "order"
    for _, got, want in both.calls:
        assert len(got) == len(want)
        for x, y in zip(got, want):
            _assert_same_bits(x, y)
    if case == "overflow":
        assert both.calls[-1][1][7] is False  # fit_scaled's "finite"
    assert vf_native.KERNEL.is_cached() and vf_native.KERNEL.compiled_somewhere()


_WARM = r"""
import json, sys
import numpy as np
from stmid.fit.vectfit import vector_fit
from stmid.reference import pyadkin
f = np.geomspace(10.0, 20000.0, 300)
m = pyadkin()
vf = vector_fit(f, m.response(f).h, n_poles=9, delay_s=m.delay_s)
print(json.dumps({"numba": "numba" in sys.modules, "poles": [z.hex() for p in vf.poles_rad_s for z in (p.real, p.imag)],
                  "residues": [z.hex() for c in vf.residues for z in (c.real, c.imag)], "rms": vf.rms.hex(),
                  "ranks": vf.ranks, "cond": [c.hex() for c in vf.condition_numbers]}))
"""


def test_a_warm_process_fits_without_importing_numba_and_agrees_with_numba(monkeypatch):
    vf_native.native_fit()  # the object is in the cache (built here on a cold start)
    env = {**os.environ, "OPENBLAS_NUM_THREADS": "1"}
    out = subprocess.run([sys.executable, "-c", _WARM], check=True, capture_output=True, text=True, env=env)
    warm = json.loads(out.stdout.strip().splitlines()[-1])
    assert warm["numba"] is False
    monkeypatch.setattr(vectfit, "_code", vf_native.numba_code)  # numba's own code, in this process
    f = np.geomspace(10.0, 20000.0, 300)
    m = pyadkin()
    vf = vectfit.vector_fit(f, m.response(f).h, n_poles=9, delay_s=m.delay_s)
    assert warm["poles"] == [z.hex() for p in vf.poles_rad_s for z in (p.real, p.imag)]
    assert warm["residues"] == [z.hex() for c in vf.residues for z in (c.real, c.imag)]
    assert warm["rms"] == vf.rms.hex() and tuple(warm["ranks"]) == vf.ranks
    assert warm["cond"] == [c.hex() for c in vf.condition_numbers]


_RUNTIME = r"""
import json, sys
from stmid.native import numba_c_runtime
got = numba_c_runtime()
before = "numba" in sys.modules
from numba import _helperlib
from numba.core.runtime import _nrt_python
want = {**{"numba_" + k: v for k, v in _helperlib.c_helpers.items()},
        **{(k if k.startswith("_") else "NRT_" + k): v for k, v in _nrt_python.c_helpers.items()}}
print(json.dumps({"before": before, "same": got == want, "n": len(got),
                  "has": [k in got for k in ("NRT_MemInfo_alloc_aligned", "NRT_MemInfo_call_dtor",
                                             "numba_attempt_nocopy_reshape", "numba_gil_ensure")]}))
"""


def test_numbas_c_runtime_is_loaded_without_numba_at_numbas_addresses():
    out = subprocess.run([sys.executable, "-c", _RUNTIME], check=True, capture_output=True, text=True)
    got = json.loads(out.stdout.strip().splitlines()[-1])
    assert got["before"] is False  # loaded without the numba package
    assert got["same"] and got["n"] > 100 and all(got["has"])  # numba, imported later, has the same functions


def test_the_object_may_call_only_lapack_and_numbas_runtime():
    ir = (
        "declare void @stmid_cython_lapack_dgeev(ptr)\n"
        "declare ptr @NRT_MemInfo_alloc_aligned(i64, i32)\n"
        "declare void @dgemm_(ptr)\n"
    )
    assert native.undeclared_externals(ir) == ["NRT_MemInfo_alloc_aligned", "dgemm_", "stmid_cython_lapack_dgeev"]
    allowed = vf_native.kernel_symbols()
    assert native.undeclared_externals(ir, allowed) == ["dgemm_"]


@pytest.mark.filterwarnings("ignore::pytest.PytestUnraisableExceptionWarning")
def test_an_exception_inside_the_compiled_code_is_raised_by_numbas_code():
    # no frequencies: numba's fit_scaled raises ValueError (np.max of an empty
    # array); the C function cannot raise, reports that it did not finish (the
    # error written as unraisable), and numba's code runs and raises
    poles = np.array([-0.01 + 0.3j, -0.01 - 0.3j], complex)

    def args():
        return (np.empty(0), np.empty(0), np.empty(0, complex), poles, 1, True, 3, 1e-6, np.empty(3),
                np.empty(3, np.int64), np.empty((3, 3, 3)))

    with pytest.raises(ValueError) as numba_error:
        vf_native.numba_code().fit_scaled(*args())
    with pytest.raises(ValueError) as native_error:
        vf_native.native_fit().fit_scaled(*args())
    assert str(native_error.value) == str(numba_error.value)
