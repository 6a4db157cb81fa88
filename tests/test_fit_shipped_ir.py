"""The fit's compiled kernels built from the LLVM IR shipped with the package
(stmid/fit/vectfit.ll.gz, stmid/fit/structured_fit.ll.gz; stmid.shipped_ir).

Truth: numba's own compile of the same kernels in the same process (the
vector fit's compiled functions, the structured refinement's ``cfunc``), bit
for bit; the digests of the sources the files were
made from; a fresh interpreter's ``sys.modules``; the files in a fresh cache
directory.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys

import pytest

from stmid import shipped_ir
from stmid.fit.kernels import fit_kernels

KERNELS = {kernel.name: kernel for kernel in fit_kernels()}

# A vector fit and a structured refinement of pyadkin data; with --numba the
# same through numba's own machine code (compiled here, or from numba's
# cache); as JSON, with whether numba was imported before that and whether
# both shipped files are current for this numba.
_RUN = r"""
import ctypes, json, sys
from pathlib import Path
import numpy as np
from stmid import native, shipped_ir
native.cache_dir = lambda: Path(sys.argv[1])  # an empty object cache (numba's own cache is the usual one)
from stmid.fit import sf_native, vectfit, vf_native
from stmid.fit.kernels import fit_kernels
from stmid.fit.structured import refine_structured
from stmid.frd import FrequencyResponse
from stmid.reference import pyadkin
m = pyadkin()
f = np.geomspace(10.0, 20000.0, 150)
rng = np.random.default_rng(3)
h = m.response(f).h * (1.0 + 0.01 * (rng.normal(size=f.size) + 1j * rng.normal(size=f.size)))
g = FrequencyResponse(f, h, (0.01 * np.abs(h)) ** 2)
def run():
    vf = vectfit.vector_fit(f, h, n_poles=9, delay_s=m.delay_s)
    sf = refine_structured(g, m, residual="log")
    return [x.hex() for p in vf.poles_rad_s for x in (p.real, p.imag)] + [vf.rms.hex()] + \
        [x.hex() for x in sf.jacobian.ravel()[:50]] + [sf.chi2.hex(), str(sf.nfev)]
got = {"shipped": run(), "numba": "numba" in sys.modules,
       "current": all(shipped_ir.is_current(k.shipped_ir, k.sources) for k in fit_kernels())}
if "--numba" in sys.argv:
    # the vector fit through numba's own compiled functions (those the C
    # function wraps; numba's cache of them is the rest of the suite's), the
    # structured refinement through numba's compile of its C function
    vectfit._code = vf_native.numba_code
    cfunc = sf_native.KERNEL.build(cache=False)
    sfun = ctypes.CFUNCTYPE(None, *[ctypes.c_void_p] * len(sf_native.ARGS))(cfunc.address)
    sf_native.native_residual = lambda: sf_native.NativeResidual(sfun)
    got["numbas"] = run()
print(json.dumps(got))
"""


@pytest.mark.parametrize("name", sorted(KERNELS))
def test_the_shipped_ir_is_made_from_the_kernels_sources_as_they_are(name):
    kernel = KERNELS[name]
    rec = shipped_ir.record(kernel.shipped_ir)
    assert rec["sources"] == shipped_ir.source_digests(kernel.sources), "run python scripts/make_kernel_ir.py"
    assert set(rec["made_by"]) == {"numba", "llvmlite"}
    with pytest.raises(ValueError, match="line 1"):
        shipped_ir.record(kernel.sources[0])  # a file without the record line


def test_a_cold_fit_builds_both_kernels_from_the_shipped_ir_without_numba_bit_for_bit(tmp_path):
    env = {**os.environ, "OPENBLAS_NUM_THREADS": "1"}
    out = subprocess.run([sys.executable, "-c", _RUN, str(tmp_path / "native"), "--numba"], check=True,
                         capture_output=True, text=True, env=env)
    cold = json.loads(out.stdout.strip().splitlines()[-1])
    # the same machine code as numba's compile of the sources now, to the last bit
    assert cold["shipped"] == cold["numbas"]
    # built without numba whenever the files are current for the installed numba
    # (another numba version compiles, as before the files existed)
    assert cold["numba"] is not cold["current"]
    for name in KERNELS:
        assert len(list((tmp_path / "native").glob(f"{name}.*-*.o"))) == 1


def test_ir_that_calls_numbas_runtime_is_used_only_with_the_numba_that_made_it(tmp_path):
    kernel = KERNELS["vectfit"]
    rec = shipped_ir.record(kernel.shipped_ir)
    text = shipped_ir._text(kernel.shipped_ir)
    ir = text.split("\n", 1)[1]
    copy = tmp_path / "k.ll.gz"
    shipped_ir.write(copy, ir=ir, symbol=rec["symbol"], sources=kernel.sources, made_by=rec["made_by"])
    assert shipped_ir._text(copy) == text  # gzip round trip
    assert shipped_ir.is_current(copy, kernel.sources) == (rec["made_by"]["numba"] == _numba_version())
    shipped_ir.write(copy, ir=ir, symbol=rec["symbol"], sources=kernel.sources,
                     made_by={**rec["made_by"], "numba": "0.0.1"})
    assert not shipped_ir.is_current(copy, kernel.sources)
    # without NRT calls the numba version does not matter
    plain = tmp_path / "plain.ll"
    shipped_ir.write(plain, ir='target triple = "x86_64-unknown-linux-gnu"\n', symbol="f", sources=kernel.sources,
                     made_by={"numba": "0.0.1", "llvmlite": "0.0.1"})
    assert shipped_ir.is_current(plain, kernel.sources)
    assert not shipped_ir.is_current(plain, kernel.sources, triple="aarch64-unknown-linux-gnu")


def test_a_damaged_shipped_ir_is_not_current_and_is_not_read(tmp_path):
    # corrupt deflate data raises zlib.error (not an OSError) and a header whose
    # JSON is not an object has no fields: both mean "compile", never a traceback
    import zlib

    import llvmlite.binding as llvm

    kernel = KERNELS["vectfit"]
    data = bytearray(kernel.shipped_ir.read_bytes())
    data[20] ^= 0xFF  # within the deflate stream, after gzip's 10-byte header
    bad = tmp_path / "bad.ll.gz"
    bad.write_bytes(bytes(data))
    with pytest.raises(zlib.error):
        shipped_ir._text(bad)  # the damage this test is about
    plain = tmp_path / "list.ll"
    plain.write_text(shipped_ir.HEADER + "[]\n" + 'target triple = "x86_64-unknown-linux-gnu"\n')
    for path in (bad, plain):
        assert shipped_ir.is_current(path, kernel.sources) is False
        assert shipped_ir.read(path, kernel.sources, llvm, "e-m:e") is None


def _numba_version() -> str:
    import importlib.metadata

    return importlib.metadata.version("numba")
