"""The CLI's top-level guard: internal errors, --debug, NaN options, SIGINT and SIGTERM.

Signals are sent to real ``stmid`` subprocesses (started and
stopped by the test, by their own pid) while a fit runs inside its staging
folder; the truth is the exit code, stderr and the folder listing afterwards.
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

import stmid.cli.convert
from stmid.cli import main

ROOT = Path(__file__).resolve().parents[1]
CAMPAIGN = ROOT / "tests" / "data" / "campaigns" / "pyadkin"
SR785 = ROOT / "tests" / "data" / "real" / "sr785_ligo40m_cm_servo_olg.dat"


def _boom(args):
    raise ZeroDivisionError("float division by zero\nsecond line")


def test_an_internal_error_is_one_line_and_exit_1(monkeypatch, capsys):
    monkeypatch.setattr(stmid.cli.convert, "run", _boom)
    code = main(["convert", str(SR785), "--out", "x.csv"])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 1
    assert err == ["stmid: internal error: ZeroDivisionError: float division by zero second line; "
                   "rerun with --debug for the traceback"]


@pytest.mark.parametrize("how", ["flag", "env"])
def test_debug_shows_the_traceback(monkeypatch, capsys, how):
    monkeypatch.setattr(stmid.cli.convert, "run", _boom)
    argv = ["convert", str(SR785), "--out", "x.csv"]
    if how == "flag":
        argv.insert(0, "--debug")
    else:
        monkeypatch.setenv("STMID_DEBUG", "1")
    code = main(argv)
    err = capsys.readouterr().err
    assert code == 1 and "Traceback (most recent call last)" in err and "in _boom" in err
    assert err.strip().splitlines()[-1].startswith("stmid: internal error: ZeroDivisionError")


@pytest.mark.parametrize("argv, option", [
    (["litho", "analyze", "rec.csv", "--threshold-sigma", "nan", "--out", "o"], "--threshold-sigma nan"),
    (["lbh", "rec.csv", "--dither-hz", "inf", "--out", "o"], "--dither-hz inf"),
    (["design", "m.json", "--json", "d.json", "--margin-db=-inf"], "--margin-db -inf"),
    (["design", "m.json", "--json", "d.json", "--dc-gain-db", "50", "nan"], "--dc-gain-db nan"),
])
def test_a_non_finite_option_is_a_usage_error(capsys, argv, option):
    code = main(argv)
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and err == [f"stmid: error: {option}: expected a finite number"]


@pytest.mark.parametrize("sig, code", [(signal.SIGINT, 130), (signal.SIGTERM, 143)], ids=["SIGINT", "SIGTERM"])
def test_a_signal_whose_exception_turns_into_another_is_still_an_interruption(monkeypatch, capsys, sig, code):
    # what an extension module's initialisation does with the handler's exception
    # (matplotlib's Agg renderer: "ImportError: initialization failed"); the signal
    # is sent to this process while main's handlers are installed
    def run(args):
        try:
            os.kill(os.getpid(), sig)
            time.sleep(5)  # the handler raises within the sleep
        except BaseException as exc:
            raise ImportError("initialization failed") from exc
        raise AssertionError("the signal did not arrive")

    monkeypatch.setattr(stmid.cli.convert, "run", run)
    before = signal.getsignal(sig)
    assert main(["convert", str(SR785), "--out", "x.csv"]) == code
    assert capsys.readouterr().err.strip().splitlines() == ["stmid: interrupted"]
    assert signal.getsignal(sig) is before  # main put the previous handler back
    # and an ImportError of a command that no signal interrupted stays an internal error
    monkeypatch.setattr(stmid.cli.convert, "run", lambda args: (_ for _ in ()).throw(ImportError("no module x")))
    assert main(["convert", str(SR785), "--out", "x.csv"]) == 1


def test_a_worker_threads_internal_error_is_not_taken_for_an_earlier_interruption(monkeypatch, capsys):
    # the flag an interrupted command left (main resets it only where its handlers run)
    import threading

    monkeypatch.setattr(stmid.cli, "_interrupted", 130)
    monkeypatch.setattr(stmid.cli.convert, "run", _boom)
    codes = []
    worker = threading.Thread(target=lambda: codes.append(main(["convert", str(SR785), "--out", "x.csv"])))
    worker.start()
    worker.join()
    assert codes == [1]
    assert capsys.readouterr().err.startswith("stmid: internal error: ZeroDivisionError")


def _start_fit(tmp_path: Path) -> tuple[subprocess.Popen, Path]:
    out = tmp_path / "fit"
    env = dict(os.environ, PYTHONPATH=str(ROOT), MPLBACKEND="Agg")
    proc = subprocess.Popen(
        [sys.executable, "-c", "import sys; from stmid.cli import console_main; sys.exit(console_main())",
         # a forced 10-mode ladder: seconds of fitting, so the signal lands inside it
         # however fast the machine (the automatic order ends in about a second)
         "fit", str(CAMPAIGN), "--modes", "10", "--out", str(out)],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env,
    )
    return proc, out


def _wait_for_staging(tmp_path: Path, proc: subprocess.Popen, limit_s: float = 60.0) -> None:
    t0 = time.monotonic()
    while not any(p.name.startswith(".fit.") for p in tmp_path.iterdir()):
        if proc.poll() is not None or time.monotonic() - t0 > limit_s:
            proc.kill()
            _, err = proc.communicate()
            pytest.fail(f"the fit did not open its staging folder (exit {proc.returncode}): {err[-300:]}")
        time.sleep(0.02)
    time.sleep(0.1)  # inside the campaign/fit stage (a PNG and a fit follow)


@pytest.mark.parametrize("sig, code", [(signal.SIGINT, 130), (signal.SIGTERM, 143)], ids=["SIGINT", "SIGTERM"])
def test_a_signal_during_a_fit_exits_cleanly_and_removes_the_staging_folder(tmp_path, sig, code):
    proc, out = _start_fit(tmp_path)
    try:
        _wait_for_staging(tmp_path, proc)
        proc.send_signal(sig)
        _, err = proc.communicate(timeout=60)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    assert proc.returncode == code
    assert err.strip().splitlines() == ["stmid: interrupted"]
    assert list(tmp_path.iterdir()) == []  # no output, no staging folder
    assert not out.exists()


def test_the_console_script_freezes_what_the_command_left_and_keeps_its_exit_code(tmp_path):
    """``stmid`` (the console script) and ``python -m stmid`` run
    ``console_main``: the command's exit code, then ``gc.freeze`` (so the
    interpreter's exit does not collect the command's objects again); the
    in-process ``main`` leaves the collector alone. In a child process: a
    freeze here would keep the test session's garbage."""
    import tomllib

    # the declaration in pyproject.toml, not an installed copy's (possibly older) metadata
    scripts = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))["project"]["scripts"]
    assert scripts["stmid"] == "stmid.cli:console_main"
    assert "console_main()" in (Path(stmid.cli.__file__).parent.parent / "__main__.py").read_text()
    code = (
        "import gc, sys\n"
        "from stmid.cli import main, console_main\n"
        f"rc = main(['fit', {str(tmp_path / 'missing')!r}, '--out', {str(tmp_path / 'a')!r}])\n"
        "before = gc.get_freeze_count()\n"
        f"rc2 = console_main(['fit', {str(tmp_path / 'missing')!r}, '--out', {str(tmp_path / 'b')!r}])\n"
        "print(rc, rc2, before, gc.get_freeze_count())\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    rc, rc2, before, after = (int(v) for v in out.stdout.split())
    assert rc == rc2 == 2  # a missing input: the same exit code either way
    assert before == 0 and after > 1000


def test_a_reader_that_went_away_is_exit_141_without_a_message(tmp_path):
    """``stmid convert ... | head -0``: standard output's reader is gone
    before the summary line; the command ends with 141 (128 + SIGPIPE) and no
    message - not "internal error: BrokenPipeError" - and the file it wrote
    before is whole."""
    read_end, write_end = os.pipe()
    os.close(read_end)  # writes to write_end now fail with EPIPE (Python ignores SIGPIPE)
    out = tmp_path / "g.csv"
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    try:
        proc = subprocess.run(
            [sys.executable, "-m", "stmid", "convert", str(SR785), "--columns", "freq_hz,mag_db,phase_deg",
             "--out", str(out)],
            stdout=write_end, stderr=subprocess.PIPE, text=True, env=env, timeout=120,
        )
    finally:
        os.close(write_end)
    assert proc.returncode == 141 and proc.stderr == ""
    from stmid.io import read_frf

    assert len(read_frf(out)) == 101  # the SR785 export's 101 points, whole


@pytest.mark.parametrize("argv", [
    ["simulate", "--scanner", "pyadkin", "--seed", "-1"],
    ["scan", "--seed", "-3"],
    ["litho", "simulate", "--scanner", "pyadkin", "--seed", "-1"],
])
def test_a_negative_seed_is_a_usage_error(tmp_path, capsys, argv):
    """numpy's generators refuse negative seeds: exit 2 with one line (was an internal error, exit 1)."""
    with pytest.raises(SystemExit) as stop:
        main([*argv, "--out", str(tmp_path / "o")])
    err = capsys.readouterr().err.strip().splitlines()
    assert stop.value.code == 2 and len(err) == 1
    assert err[0].endswith("argument --seed: " + argv[-1] + " is negative (expected an integer >= 0)")
    assert list(tmp_path.iterdir()) == []


def test_a_command_in_another_thread_leaves_the_warning_state_alone(tmp_path, monkeypatch):
    """The warning printer swaps process-wide state (filters, showwarning):
    two overlapping commands in threads, entering and leaving it out of order,
    left it swapped. Off the main thread a command does not install it; in
    the main thread it does (its effect: test_io_vendor_dialects)."""
    import contextlib
    import threading

    import stmid.cli as cli

    entered = []

    @contextlib.contextmanager
    def spy():
        entered.append(threading.current_thread() is threading.main_thread())
        yield

    monkeypatch.setattr(cli, "_warnings_as_lines", spy)
    codes = []
    t = threading.Thread(target=lambda: codes.append(main(["fit", str(tmp_path / "none"), "--out", str(tmp_path / "o")])))
    t.start()
    t.join()
    assert main(["fit", str(tmp_path / "none"), "--out", str(tmp_path / "o")]) == 2
    assert codes == [2] and entered == [True]  # the main thread's command only
