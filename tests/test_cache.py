"""Where the compiled simulator is cached, and the commands' BLAS thread defaults.

Truth: the environment and numba's own configuration in a fresh interpreter.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest


def _probe(code: str, env_changes: dict[str, str | None]) -> dict:
    env = dict(os.environ)
    for k, v in env_changes.items():
        if v is None:
            env.pop(k, None)
        else:
            env[k] = v
    out = subprocess.run([sys.executable, "-c", code], check=True, capture_output=True, text=True, env=env)
    return json.loads(out.stdout.strip().splitlines()[-1])


# stmid.sim.engine is what compiles the simulator (stmid.sim.kernel loads its cached machine code)
_NUMBA = "import json, stmid.sim.engine, numba; print(json.dumps({'dir': numba.config.CACHE_DIR}))"


@pytest.mark.skipif(sys.platform in ("win32", "darwin"), reason="XDG layout is the Linux convention")
def test_kernel_cache_defaults_to_the_user_cache_directory(tmp_path):
    got = _probe(_NUMBA, {"NUMBA_CACHE_DIR": None, "XDG_CACHE_HOME": str(tmp_path)})
    assert Path(got["dir"]) == tmp_path / "stmid" / "numba"


def test_a_chosen_numba_cache_directory_is_kept(tmp_path):
    got = _probe(_NUMBA, {"NUMBA_CACHE_DIR": str(tmp_path / "mine")})
    assert Path(got["dir"]) == tmp_path / "mine"


@pytest.mark.skipif(sys.platform in ("win32", "darwin"), reason="XDG layout is the Linux convention")
def test_numba_imported_first_is_pointed_at_the_cache_too(tmp_path):
    code = "import numba\n" + _NUMBA
    got = _probe(code, {"NUMBA_CACHE_DIR": None, "XDG_CACHE_HOME": str(tmp_path)})
    assert Path(got["dir"]) == tmp_path / "stmid" / "numba"


def test_commands_default_blas_to_one_thread_and_keep_a_user_choice():
    code = ("import json, os, stmid.cli; "
            "print(json.dumps({k: os.environ.get(k) for k in stmid.cli.BLAS_THREAD_VARIABLES}))")
    unset = {k: None for k in ("OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "BLIS_NUM_THREADS")}
    assert _probe(code, unset) == {k: "1" for k in unset}
    got = _probe(code, {**unset, "OPENBLAS_NUM_THREADS": "3"})
    assert got["OPENBLAS_NUM_THREADS"] == "3" and got["MKL_NUM_THREADS"] == "1"


def test_compiled_vector_fit_is_found_where_it_is_kept(tmp_path, monkeypatch):
    # the native object: <numba cache>/native/vectfit-<key>.o with its record
    # beside it (stmid.native); where that cannot be kept, numba's own cache of
    # the C function: <keyed dir>/<module folder tag>/<module>.<function>-<line>.py3x.nbi
    from dataclasses import replace

    from stmid import native, shipped_ir
    from stmid.cache import keyed_cache_dir
    from stmid.fit import vectfit, vf_native

    monkeypatch.setenv("NUMBA_CACHE_DIR", str(tmp_path))
    # an empty cache needs no compile when the shipped IR is current (the object is built from it)
    current = shipped_ir.is_current(vf_native.IR_FILE, vf_native.SOURCES)
    assert vf_native.KERNEL.compiled_somewhere() == current
    kernel = replace(vf_native.KERNEL, shipped_ir=None)  # without it: where compiled code is kept
    assert not kernel.compiled_somewhere()
    key = native.kernel_key("vectfit", kernel.key_files())
    stem = f"vectfit.{native.environment_tag()}-{key}"  # the object's and record's names
    obj, meta = tmp_path / "native" / f"{stem}.o", tmp_path / "native" / f"{stem}.json"
    obj.parent.mkdir()
    obj.write_bytes(b"")
    assert not kernel.compiled_somewhere()  # the object without its record is not usable
    meta.write_text("{}")
    assert kernel.compiled_somewhere()
    obj.unlink()
    meta.unlink()
    keyed = keyed_cache_dir(vf_native.SOURCES, str(tmp_path))
    assert keyed.parent == tmp_path and keyed.name.startswith("src-")
    (keyed / "fit_0123").mkdir(parents=True)
    (keyed / "fit_0123" / "vf_entry._entry-54.py311.nbi").write_bytes(b"")
    assert kernel.compiled_somewhere()
    # another version's sources have another key
    other = keyed_cache_dir([Path(vectfit.__file__)], str(tmp_path))
    assert other != keyed


def test_keyed_directories_keep_the_most_recently_used_of_each_group(tmp_path, monkeypatch):
    """Entering a keyed block marks its directory used and removes its
    group's older directories beyond KEEP_VERSIONS (another version of the
    same sources); other groups' directories and other folders stay."""
    from stmid.cache import KEEP_VERSIONS, keyed_cache_dir, numba_cache_keyed_by

    src = tmp_path / "kern.py"
    other_src = tmp_path / "other.py"
    other_src.write_text("other group\n")
    versions = []
    for k in range(KEEP_VERSIONS + 2):  # older versions of kern.py, used at t = 1000, 2000, ...
        src.write_text(f"version {k}\n")
        d = keyed_cache_dir([src], str(tmp_path))
        (d / "mod_0123").mkdir(parents=True)
        os.utime(d, (1000.0 * (k + 1), 1000.0 * (k + 1)))
        versions.append(d)
    assert len({d.name for d in versions}) == len(versions)
    assert len({d.name.split("-")[1] for d in versions}) == 1  # one group
    other = keyed_cache_dir([other_src], str(tmp_path))
    other.mkdir()
    os.utime(other, (1.0, 1.0))
    stray = tmp_path / "kern_0123abcd"
    stray.mkdir()
    src.write_text("the version in use\n")
    import numba.core.config

    monkeypatch.setenv("NUMBA_CACHE_DIR", str(tmp_path))
    monkeypatch.setattr(numba.core.config, "CACHE_DIR", str(tmp_path))  # the base of the keyed block
    with numba_cache_keyed_by([src]) as keyed:
        pass
    kept = sorted(p for p in tmp_path.iterdir() if p.name.startswith("src-") and p != other)
    assert kept == sorted([Path(keyed), *versions[-(KEEP_VERSIONS - 1):]])
    assert Path(keyed).stat().st_mtime > 1e9
    assert other.is_dir() and stray.is_dir()
