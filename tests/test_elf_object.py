"""Relocatable x86-64 ELF objects linked without LLVM (stmid.elf_object).

Truth: the closed form of what the test kernels compute; llvmlite's MCJIT
linking the same object; objects with what the loader must refuse (another
relocation model, a missing symbol, not ELF at all).
"""

from __future__ import annotations

import ctypes
import platform
import sys

import numpy as np
import pytest

from stmid import elf_object, native

pytestmark = pytest.mark.skipif(not (sys.platform.startswith("linux") and platform.machine() == "x86_64"),
                                reason="the loader links x86-64 ELF objects")

# y[i] = a * exp(x[i]) + c, with c a global the kernel reads and a counter it increments
_IR = r"""
@c = global double 0.5
@calls = common global i64 0
declare double @exp(double)
define void @kernel(ptr %x, ptr %y, i64 %n, double %a) {
entry:
  %k0 = load i64, ptr @calls
  %k1 = add i64 %k0, 1
  store i64 %k1, ptr @calls
  %empty = icmp sle i64 %n, 0
  br i1 %empty, label %done, label %loop
loop:
  %i = phi i64 [0, %entry], [%next, %loop]
  %px = getelementptr double, ptr %x, i64 %i
  %xi = load double, ptr %px
  %e = call double @exp(double %xi)
  %ae = fmul double %a, %e
  %cv = load double, ptr @c
  %r = fadd double %ae, %cv
  %py = getelementptr double, ptr %y, i64 %i
  store double %r, ptr %py
  %next = add i64 %i, 1
  %more = icmp slt i64 %next, %n
  br i1 %more, label %loop, label %done
done:
  ret void
}
"""
_ARGTYPES = [ctypes.c_void_p, ctypes.c_void_p, ctypes.c_int64, ctypes.c_double]


def _object(ir: str = _IR, codemodel: str = "jitdefault") -> bytes:
    llvm = native._llvm()
    target = llvm.Target.from_triple(llvm.get_process_triple())
    tm = target.create_target_machine(opt=2, codemodel=codemodel)
    return tm.emit_object(llvm.parse_assembly(ir))


def _call(address: int, x: np.ndarray) -> np.ndarray:
    y = np.zeros_like(x)
    ctypes.CFUNCTYPE(None, *_ARGTYPES)(address)(x.ctypes.data, y.ctypes.data, x.size, 3.0)
    return y


def test_the_loaded_kernel_computes_what_its_ir_says_and_what_mcjit_links():
    data = _object()
    obj = elf_object.load(data)
    x = np.array([0.0, 1.0, -2.5, 0.125])
    got = _call(obj.address("kernel"), x)
    np.testing.assert_allclose(got, 3.0 * np.exp(x) + 0.5, rtol=1e-15, atol=0)
    llvm = native._llvm()
    engine = llvm.create_mcjit_compiler(llvm.parse_assembly(""), native._target_machine(llvm))
    engine.add_object_file(llvm.ObjectFileRef.from_data(data))
    engine.finalize_object()
    assert np.array_equal(got, _call(engine.get_function_address("kernel"), x))  # the same code, bit for bit
    # its data is its own and writable: the COMMON counter counts the calls, the global is read in place
    calls = ctypes.c_int64.from_address(obj.address("calls"))
    _call(obj.address("kernel"), x)
    assert calls.value == 2
    ctypes.c_double.from_address(obj.address("c")).value = -1.0
    np.testing.assert_allclose(_call(obj.address("kernel"), x), 3.0 * np.exp(x) - 1.0, rtol=1e-15, atol=0)


def test_externals_given_by_the_caller_come_first():
    twice = ctypes.CFUNCTYPE(ctypes.c_double, ctypes.c_double)(lambda v: 2.0 * v)
    obj = elf_object.load(_object(), {"exp": ctypes.cast(twice, ctypes.c_void_p).value})
    x = np.array([1.0, -4.0])
    np.testing.assert_allclose(_call(obj.address("kernel"), x), 3.0 * 2.0 * x + 0.5, rtol=1e-15, atol=0)


def test_what_the_loader_cannot_link_is_refused():
    with pytest.raises(elf_object.UnsupportedObject, match="relocation type"):
        elf_object.load(_object(codemodel="small"))  # PC-relative relocations (R_X86_64_PC32, PLT32)
    with pytest.raises(elf_object.UnsupportedObject, match="undefined symbol 'no_such_function_anywhere'"):
        elf_object.load(_object(_IR.replace("@exp", "@no_such_function_anywhere")))
    ctor = ("define void @init() {\n  ret void\n}\n@llvm.global_ctors = appending global [1 x { i32, ptr, ptr }] "
            "[{ i32, ptr, ptr } { i32 65535, ptr @init, ptr null }]\n")
    with pytest.raises(elf_object.UnsupportedObject, match="constructors"):
        elf_object.load(_object(_IR + ctor))  # its constructor would never run
    with pytest.raises(elf_object.UnsupportedObject, match="not a 64-bit little-endian ELF"):
        elf_object.load(b"\x00" * 64)
    with pytest.raises(elf_object.UnsupportedObject, match="malformed"):
        elf_object.load(_object()[:200])
