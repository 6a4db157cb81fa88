"""Command-line interface: ``stmid <command> ...``.

Each sub-command lives in its own module of this package with two functions,
``register(subparsers)`` (adds its argparse parser) and ``run(args) -> int``.
The CLI only parses, calls the library and formats (STYLE rule 9). Any
:class:`~stmid.errors.StmidError` becomes one line on stderr and its exit code
(2 for bad input, 3 for a simulated tip crash); nothing else is caught, so an
internal error shows its traceback and exits 1.
"""

from __future__ import annotations

import argparse
import importlib
import os
import sys
from collections.abc import Sequence

#: BLAS thread pools, set to one thread for the commands unless the user chose.
#: stmid's linear algebra is small (matrices of a few to a few thousand rows by
#: tens of columns): a multi-threaded OpenBLAS gains nothing there, and when the
#: cores are busy its threads spin: measured on a shared 2-core machine, an 8x8
#: scipy.linalg.expm took 8 ms of CPU instead of 0.02 ms and a 1000x40 lstsq
#: 46 ms instead of 0.6 ms (issue 13). The variables are read when numpy and
#: scipy load their BLAS, which the commands import later; a library user keeps
#: whatever the process has.
BLAS_THREAD_VARIABLES = ("OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "BLIS_NUM_THREADS")
for _name in BLAS_THREAD_VARIABLES:
    os.environ.setdefault(_name, "1")

from .. import __version__  # noqa: E402
from ..errors import StmidError  # noqa: E402

__all__ = ["main"]

#: Modules of this package that provide a sub-command, in help order.
COMMANDS = ["convert", "fit", "pimap", "design", "simulate", "lbh", "litho", "scan"]


class _Parser(argparse.ArgumentParser):
    """ArgumentParser whose usage errors are one line and exit code 2."""

    def error(self, message: str) -> None:  # type: ignore[override]
        self.exit(2, f"{self.prog}: error: {message}\n")


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(
        prog="stmid",
        description="Closed-loop identification and PI tuning for STM Z-axis control loops.",
    )
    parser.add_argument("--version", action="version", version=f"stmid {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    sub.required = True
    for name in COMMANDS:
        importlib.import_module(f"{__name__}.{name}").register(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``stmid`` console script; returns the exit code."""
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return int(args.run(args))
    except StmidError as err:
        print(f"stmid: error: {err}", file=sys.stderr)
        return err.exit_code


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
