"""One staging folder per command: outputs appear together or not at all.

Truth: directory listings and file contents before and after, written by the
test itself; the process id of a finished child process as a dead run's id.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from stmid.cli import main
from stmid.errors import OutputError
from stmid.io import atomic
from stmid.io.atomic import atomic_output_dir, atomic_outputs, clean_stale_staging

DATA = Path(__file__).resolve().parents[1] / "data"


def _dead_pid() -> int:
    child = subprocess.run([sys.executable, "-c", "import os; print(os.getpid())"], capture_output=True, text=True,
                           check=True)
    return int(child.stdout)


def _write(stage: Path, files: dict[str, str]) -> None:
    for name, text in files.items():
        (stage / name).write_text(text)


@pytest.mark.parametrize("exchange", [True, False], ids=["exchange", "two-renames"])
def test_an_earlier_runs_folder_is_replaced_whole(tmp_path, monkeypatch, exchange):
    if not exchange:
        monkeypatch.setattr(atomic, "_exchange", lambda a, b: False)
    out = tmp_path / "out"
    with atomic_output_dir(out) as st:
        _write(st, {"a.txt": "run 1", "b.txt": "run 1"})
    with atomic_output_dir(out) as st:
        _write(st, {"a.txt": "run 2", "b.txt": "run 2", "c.txt": "run 2"})
    assert {p.name: p.read_text() for p in out.iterdir()} == {"a.txt": "run 2", "b.txt": "run 2", "c.txt": "run 2"}
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out"]  # no staging or old folder left


def test_a_failing_run_leaves_the_earlier_output_exactly_as_it_was(tmp_path):
    out = tmp_path / "out"
    with atomic_output_dir(out) as st:
        _write(st, {"a.txt": "run 1", "b.txt": "run 1"})
    with pytest.raises(RuntimeError), atomic_output_dir(out) as st:
        _write(st, {"a.txt": "run 2"})
        raise RuntimeError("the fit failed half-way")
    assert {p.name: p.read_text() for p in out.iterdir()} == {"a.txt": "run 1", "b.txt": "run 1"}
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out"]


def test_a_folder_holding_other_files_is_not_replaced(tmp_path):
    out = tmp_path / "mydata"
    out.mkdir()
    (out / "precious.csv").write_text("mine")
    with pytest.raises(OutputError, match=r"mydata: output folder holds files this command does not write "
                                          r"\(precious\.csv\); not replacing it"), atomic_output_dir(out) as st:
        _write(st, {"a.txt": "new"})
    assert [p.name for p in out.iterdir()] == ["precious.csv"] and (out / "precious.csv").read_text() == "mine"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["mydata"]


def test_stale_staging_of_a_killed_run_is_cleaned_and_a_live_ones_kept(tmp_path):
    dead = tmp_path / f".out.{_dead_pid()}.0badc0de.part"
    dead.mkdir()
    (dead / "model.json").write_text("{half")
    live = tmp_path / f".out.{os.getppid()}.0badcafe.part"  # the test runner's parent: alive
    live.mkdir()
    other = tmp_path / ".other.1.00000000.part"  # another output's staging: not ours to touch
    other.mkdir()
    with atomic_output_dir(tmp_path / "out") as st:
        _write(st, {"a.txt": "x"})
    assert not dead.exists() and live.is_dir() and other.is_dir()
    assert [p.name for p in (tmp_path / "out").iterdir()] == ["a.txt"]
    assert clean_stale_staging(tmp_path / "out") == []


def test_empty_and_file_targets_are_refused(tmp_path, capsys):
    for name in ("", ".", "out/.."):
        with pytest.raises(OutputError, match=r"output name .* is empty or not a name"), atomic_output_dir(name):
            pass
    (tmp_path / "f").write_text("x")
    with pytest.raises(OutputError, match=r"f: output folder is an existing file"), atomic_output_dir(tmp_path / "f"):
        pass
    code = main(["fit", str(DATA / "pyadkin"), "--out", ""])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and err == ["stmid: error: output name '' is empty or not a name (expected --out NAME (a folder or file to create))"]


def test_several_files_are_published_together_or_rolled_back(tmp_path, monkeypatch):
    a, b = tmp_path / "map.png", tmp_path / "sub" / "map.json"
    with atomic_outputs(a, b) as (ta, tb):
        ta.write_text("png 1")
        tb.write_text("json 1")
    assert a.read_text() == "png 1" and b.read_text() == "json 1"
    real_replace = os.replace
    calls = []

    def second_fails(src, dst):
        calls.append(dst)
        if len(calls) == 2:
            raise PermissionError(13, "Permission denied", os.fspath(dst))
        return real_replace(src, dst)

    monkeypatch.setattr(atomic.os, "replace", second_fails)
    with pytest.raises(OutputError, match=r"map\.json: cannot write output: Permission denied"), \
            atomic_outputs(a, b) as (ta, tb):
        ta.write_text("png 2")
        tb.write_text("json 2")
    monkeypatch.setattr(atomic.os, "replace", real_replace)
    assert a.read_text() == "png 1" and b.read_text() == "json 1"  # the first one was rolled back
    assert sorted(p.name for p in tmp_path.rglob("*")) == ["map.json", "map.png", "sub"]


def test_pimap_writes_neither_output_when_the_json_cannot_be_written(tmp_path, capsys):
    blocker = tmp_path / "file"
    blocker.write_text("x")
    png = tmp_path / "map.png"
    code = main(["pimap", str(DATA / "pyadkin" / "truth_model.json"), "--n-wc", "9",
                 "--out", str(png), "--json", str(blocker / "map.json")])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and len(err) == 1 and "cannot write output" in err[0]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["file"]  # no PNG without its JSON
