#!/usr/bin/env python3
"""Write the simulator engine's LLVM IR shipped with the package (stmid/sim/engine.ll).

numba compiles :func:`stmid.sim.engine.compile_engine` (the C function of the
sweep engine) and the IR it produces is written with the digests of the
sources it was made from (:mod:`stmid.shipped_ir`). A cold ``stmid simulate``
then builds the engine's machine code from this file without numba (about
0.1 CPU-s instead of 1.4). Run it after editing ``stmid/sim/engine.py`` or
``stmid/sim/engine_layout.py`` (``tests/test_native.py`` fails until then;
meanwhile the engine is compiled by numba, as it was before the file existed):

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
    from stmid.sim.engine import compile_engine
    from stmid.sim.kernel import IR_FILE, IR_SOURCES

    cfunc = compile_engine()
    shipped_ir.write(IR_FILE, ir=cfunc.inspect_llvm(), symbol=cfunc.native_name, sources=IR_SOURCES,
                     made_by={"numba": numba.__version__, "llvmlite": llvmlite.__version__})
    print(f"wrote {IR_FILE} ({IR_FILE.stat().st_size} bytes)")


if __name__ == "__main__":
    main()
