"""Unwritable outputs: an OutputError naming the output, one line and exit 2 from every command, nothing written."""

from pathlib import Path

import pytest

from stmid import OutputError, StmidError
from stmid.cli import main
from stmid.io.atomic import atomic_output_dir, atomic_write_text

DATA = Path(__file__).resolve().parents[1] / "data"


def test_atomic_writers_raise_output_error_naming_the_output(tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("x")
    with pytest.raises(OutputError, match=r"file/out\.txt: cannot write output: .* \(.*file\)") as exc:
        atomic_write_text(blocker / "out.txt", "text")
    assert isinstance(exc.value, OSError) and isinstance(exc.value, StmidError)
    with pytest.raises(OutputError, match=r"file/dir: cannot write output"), atomic_output_dir(blocker / "dir") as st:
        (st / "a.txt").write_text("never")
    assert blocker.read_text() == "x" and sorted(p.name for p in tmp_path.iterdir()) == ["file"]


def test_errors_of_the_block_itself_pass_through(tmp_path):
    # an OSError that is not about the output (here: reading a missing input) is not relabelled
    with pytest.raises(FileNotFoundError), atomic_output_dir(tmp_path / "out"):
        (tmp_path / "missing.csv").read_text()
    assert not (tmp_path / "out").exists()


@pytest.mark.parametrize("argv", [
    ["fit", str(DATA / "pyadkin"), "--out", "{blocked}/fit"],
    ["litho", "simulate", "--scanner", "pyadkin", "--dimers", "2", "--out", "{blocked}/hdl"],
    ["simulate", "--scanner", "omicron", "--plan", str(DATA / "omicron" / "plan.toml"), "--out", "{blocked}/camp"],
])
def test_commands_report_an_unwritable_output_in_one_line(tmp_path, capsys, argv):
    blocker = tmp_path / "file"
    blocker.write_text("x")
    code = main([a.replace("{blocked}", str(blocker)) for a in argv])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and len(err) == 1 and "cannot write output" in err[0] and str(blocker) in err[0]
    assert blocker.read_text() == "x" and sorted(p.name for p in tmp_path.iterdir()) == ["file"]


def test_a_full_disk_while_writing_is_an_output_error(tmp_path):
    import errno

    with pytest.raises(OutputError, match=r"out: cannot write output: No space left on device"), \
            atomic_output_dir(tmp_path / "out"):
        raise OSError(errno.ENOSPC, "No space left on device")
    assert sorted(p.name for p in tmp_path.iterdir()) == []
