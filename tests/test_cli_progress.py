"""The CLI progress line (stmid.cli.progress) and the HDL simulator's progress calls."""

import io

import numpy as np

from stmid.cli.progress import progress_printer
from stmid.reference import pyadkin
from stmid.sim.hdl import HdlSettings, hdl_loop, simulate_hdl
from stmid.sim.selftune import SelfTuning


class _Tty(io.StringIO):
    def isatty(self):
        return True


def test_progress_line_redraws_per_percent_and_ends_the_line():
    out = _Tty()
    show = progress_printer("writing", stream=out)
    for frac in (0.0, 0.004, 0.5, 0.5049, 1.0):
        show(frac)
    # 0.004 and 0.5049 round down to an already drawn percentage: no redraw
    assert out.getvalue() == (
        "\rwriting [                         ]   0%"
        "\rwriting [############             ]  50%"
        "\rwriting [#########################] 100%\n"
    )


def test_no_progress_line_off_a_terminal():
    assert progress_printer(stream=io.StringIO()) is None


def test_simulate_hdl_reports_each_percent():
    # 0.002 s at 50 kHz = 100 samples: one call per sample (0, 0.01, ..., 0.99), then 1
    seen = []
    simulate_hdl(hdl_loop(pyadkin()), duration_s=0.002, settings=HdlSettings(tuning=SelfTuning(enabled=False)),
                 seed=1, progress=seen.append)
    np.testing.assert_allclose(seen, [*(np.arange(100) / 100), 1.0], rtol=0, atol=1e-15)


def test_a_line_an_error_stopped_is_ended_before_the_message(monkeypatch, capsys):
    """A command that fails mid-way left its bar open, and "stmid: error: ..."
    was drawn onto it; the CLI now ends the line first (and a crashed campaign
    no longer draws its bar to 100 %: stmid.sim.sweep)."""
    import stmid.cli.convert
    from stmid.cli import main
    from stmid.errors import InputError

    out = _Tty()

    def failing(args):
        show = progress_printer("simulating", stream=out)
        show(0.4)
        raise InputError("stopped")

    monkeypatch.setattr(stmid.cli.convert, "run", failing)
    assert main(["convert", "x.csv", "--out", "y.csv"]) == 2
    assert out.getvalue() == "\rsimulating [##########               ]  40%\n"
    assert capsys.readouterr().err == "stmid: error: stopped\n"
