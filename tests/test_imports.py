"""Importing is cheap (STYLE rule 11).

Truth: ``sys.modules`` of a fresh interpreter. ``import stmid``, ``import
stmid.cli`` and building every sub-command's parser must not load the heavy
dependencies; the public names still resolve (PEP 562) to the objects their
defining modules hold. No timing here: the CPU cost is printed by
benchmarks/bench_startup.py.
"""

from __future__ import annotations

import importlib
import json
import subprocess
import sys
from pathlib import Path

import pytest

import stmid
import stmid.io
import stmid.lbh

HEAVY = ("cvxpy", "numba", "matplotlib", "scipy.stats", "scipy.optimize", "scipy.ndimage", "control", "pandas")


def _loaded_after(code: str, modules: tuple[str, ...] = HEAVY) -> list[str]:
    """Those of ``modules`` (default the heavy ones) present in ``sys.modules`` after
    running ``code`` in a fresh interpreter."""
    probe = f"{code}\nimport json, sys\nprint(json.dumps([m for m in {modules!r} if m in sys.modules]))"
    out = subprocess.run([sys.executable, "-c", probe], check=True, capture_output=True, text=True)
    return json.loads(out.stdout.strip().splitlines()[-1])


def test_import_stmid_and_cli_load_no_heavy_module():
    assert _loaded_after("import stmid\nimport stmid.cli") == []


def test_building_every_parser_loads_no_heavy_module_nor_numpy():
    code = "import stmid.cli\nstmid.cli.build_parser()"
    assert _loaded_after(code) == []
    probe = code + "\nimport sys\nprint('numpy' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", probe], check=True, capture_output=True, text=True)
    assert out.stdout.strip() == "False"


def test_probe_sees_a_heavy_import():
    # The probe itself can fail: a command's run-time import is visible to it.
    assert "matplotlib" in _loaded_after("import stmid\nfrom stmid.plot.figure import new_figure\nnew_figure(4, 3)")


def test_a_fit_loads_neither_scipy_optimize_nor_the_statistics():
    # the refinement and the delay search are stmid's own (bounded_lm, delay.bounded_minimum),
    # the order tests' distributions too (fit.survival); that no SciPy module at all is
    # loaded where SciPy's LAPACK is found bundled is tests/test_scipy_lapack.py's
    code = ("import numpy as np\nimport stmid\nfrom stmid.reference import pyadkin\n"
            "f = np.geomspace(10, 20000, 60)\nstmid.fit_plant(pyadkin().response(f), modes=1)")
    loaded = _loaded_after(code)
    assert "scipy.optimize" not in loaded and "scipy.stats" not in loaded


def test_the_iz_spectroscopy_command_does_not_load_the_dither_filters_scipy_signal(tmp_path):
    # stmid.lbh's names are lazy: `stmid lbh --iz` on a real Nanonis file needs no filter
    iz = Path(__file__).parent / "data" / "real" / "nanonis" / "z.dat"
    code = f"from stmid.cli import main\nassert main(['lbh', '--iz', {str(iz)!r}, '--out', {str(tmp_path)!r}]) == 0"
    assert _loaded_after(code, ("scipy.signal",)) == []
    assert (tmp_path / "iz_fits.csv").is_file()
    # nor do the package's constants (they live in stmid.physics); the probe sees it where
    # the filters are used
    assert _loaded_after("import stmid.lbh\nstmid.lbh.K_TUNNEL, stmid.lbh.A_H_DEFAULT", ("scipy.signal",)) == []
    # the band-pass and the Lyapunov filter are designed and run without it (stmid.lbh.sections,
    # stmid.lbh.tracker_kernel); the lock-in's Butterworth design loads it
    code = ("import stmid.lbh\nbp = stmid.lbh.BandPass(50000.0, 1000.0)\nbp.step(0.3)\nbp.process([0.1, 0.2])\n"
            "stmid.lbh.LyapunovFilter(50000.0, 1000.0).process([0.1, 0.2])")
    assert _loaded_after(code, ("scipy.signal",)) == []
    assert _loaded_after(code + "\nstmid.lbh.LockIn(50000.0, 1000.0)", ("scipy.signal",)) == ["scipy.signal"]


def test_the_self_tuned_scan_does_not_load_scipy_signal(tmp_path):
    # the simulator's trackers step the band-pass by hand: its coefficients, primed
    # state and centre gain are closed forms (stmid.lbh.sections), 0.85 CPU-s of import saved
    code = ("from stmid.cli import main\nassert main(['scan', '--scanner', 'pyadkin', '--surface', 'litho-lines', "
            f"'--selftune', 'on', '--pixels', '4', '--lines', '2', '--size-nm', '2', '--out', {str(tmp_path / 'o')!r}]) == 0")
    assert _loaded_after(code, ("scipy.signal", "scipy.stats")) == []
    assert (tmp_path / "o" / "series.csv").is_file()


@pytest.mark.parametrize("name", stmid.lbh.__all__)
def test_lbh_lazy_name_is_the_defining_modules_object(name):
    assert set(stmid.lbh.__all__) == set(stmid.lbh._LAZY)
    value = getattr(stmid.lbh, name)
    home = importlib.import_module(stmid.lbh._LAZY[name], "stmid.lbh")
    assert getattr(home, name) is value
    assert name in dir(stmid.lbh)


@pytest.mark.parametrize("name", [n for n in stmid.__all__ if not n.startswith("__")])
def test_lazy_name_is_the_defining_modules_object(name):
    value = getattr(stmid, name)
    home = importlib.import_module(value.__module__)
    assert getattr(home, name) is value
    assert name in dir(stmid)


def test_unknown_name_is_an_attribute_error():
    with pytest.raises(AttributeError, match="no_such_name"):
        stmid.no_such_name  # noqa: B018
    with pytest.raises(AttributeError, match="no_such_name"):
        stmid.io.no_such_name  # noqa: B018
