#!/usr/bin/env python3
"""Write the compiled kernels' LLVM IR shipped with the package.

numba compiles each kernel's C function and the IR it produces is written with
the digests of the sources it was made from (:mod:`stmid.shipped_ir`):

* ``stmid/sim/engine.ll``, the sweep engine (:func:`stmid.sim.engine.compile_engine`):
  a cold ``stmid simulate`` builds its machine code without numba in about
  0.1 CPU-s instead of 1.4;
* ``stmid/lbh/tracker.ll``, the amplitude tracker's loop (:mod:`stmid.lbh.tracker_kernel`);
* ``stmid/fit/vectfit.ll.gz`` and ``stmid/fit/structured_fit.ll.gz``, the
  vector fit and the structured refinement (:mod:`stmid.fit.vf_native`,
  :mod:`stmid.fit.sf_native`): the first fit builds them in about a second
  instead of compiling for 20 and 7 CPU-s. They call numba's runtime, so
  they are used only with the numba version that made them.

Run it after editing a kernel's sources (``tests/test_native.py`` and
``tests/test_fit_shipped_ir.py`` fail until then; meanwhile numba compiles that
kernel, as it did before the files existed), with the newest numba release
(what a fresh install gets):

    python scripts/make_kernel_ir.py
"""

from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))


def main() -> None:
    import llvmlite
    import numba

    from stmid import shipped_ir
    from stmid.fit.kernels import fit_kernels
    from stmid.lbh.tracker_kernel import KERNEL as TRACKER
    from stmid.sim.kernel import KERNEL as ENGINE

    made_by = {"numba": numba.__version__, "llvmlite": llvmlite.__version__}
    for kernel in (ENGINE, TRACKER, *fit_kernels()):
        cfunc = kernel.build(cache=False)
        shipped_ir.write(kernel.shipped_ir, ir=cfunc.inspect_llvm(), symbol=cfunc.native_name, sources=kernel.sources,
                         made_by=made_by)
        print(f"wrote {kernel.shipped_ir} ({kernel.shipped_ir.stat().st_size} bytes)")


if __name__ == "__main__":
    main()
