"""Command-line interface: ``stmid <command> ...``.

Each sub-command lives in its own module of this package with two functions,
``register(subparsers)`` (adds its argparse parser) and ``run(args) -> int``.
The CLI only parses, calls the library and formats (STYLE rule 9).

Exit codes (SPEC §7), each with one line on stderr:

* an :class:`~stmid.errors.StmidError` -> its code (2 bad input, 3 tip crash);
* a NaN or infinite number given to an option -> 2;
* stmid's own warnings (:class:`~stmid.errors.StmidWarning`) do not change the
  code: each is one ``stmid: warning: ...`` line on stderr (a command run in
  the main thread; elsewhere they follow the process's warning settings);
* any other exception -> ``stmid: internal error: ...; rerun with --debug for
  the traceback`` and 1 (``--debug`` or ``STMID_DEBUG=1`` shows the traceback);
* standard output closed by its reader (``stmid ... | head -1``) -> 141 (as
  SIGPIPE's), no message;
* SIGINT (Ctrl-C) -> ``stmid: interrupted`` and 130, SIGTERM -> the same and 143; the
  command's staging folder is removed on the way out (:mod:`stmid.io.atomic`). Also
  when the signal's exception reached the guard as another one: raised while an
  extension module was initialising (matplotlib's Agg renderer, say), it comes out
  as ``ImportError: initialization failed``; and :func:`console_main` then ends
  the process without the interpreter's teardown, which such a half-initialised
  module can crash (seen: a fatal error and SIGABRT instead of exit 143).
"""

from __future__ import annotations

import argparse
import contextlib
import gc
import importlib
import math
import os
import re
import signal
import sys
import threading
import traceback
import warnings
from collections.abc import Sequence

#: BLAS thread pools, set to one thread for the commands unless the user chose.
#: stmid's linear algebra is small (matrices of a few to a few thousand rows by
#: tens of columns): a multi-threaded OpenBLAS gains nothing there, and when the
#: cores are busy its threads spin: measured on a shared 2-core machine, an 8x8
#: scipy.linalg.expm took 8 ms of CPU instead of 0.02 ms and a 1000x40 lstsq
#: 46 ms instead of 0.6 ms. The variables are read when numpy and
#: scipy load their BLAS, which the commands import later; a library user keeps
#: whatever the process has.
BLAS_THREAD_VARIABLES = ("OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "BLIS_NUM_THREADS")
for _name in BLAS_THREAD_VARIABLES:
    os.environ.setdefault(_name, "1")

from .. import __version__  # noqa: E402
from ..errors import StmidError, StmidWarning  # noqa: E402
from .progress import end_open_line  # noqa: E402

__all__ = ["console_main", "main"]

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
    parser.add_argument("--debug", action="store_true",
                        help="show the traceback of an internal error (also STMID_DEBUG=1)")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    sub.required = True
    for name in COMMANDS:
        importlib.import_module(f"{__name__}.{name}").register(sub)
    return parser


class _Terminated(BaseException):
    """Raised in the main thread by the SIGTERM handler (unwinds like Ctrl-C)."""


#: Exit code of the signal that interrupted the running command (130, 143), else None.
_interrupted: int | None = None


def _on_sigterm(signum: int, frame: object) -> None:
    global _interrupted
    _interrupted = 143
    raise _Terminated


def _on_sigint(signum: int, frame: object) -> None:
    global _interrupted
    _interrupted = 130
    raise KeyboardInterrupt


def _non_finite_option(args: argparse.Namespace) -> str | None:
    """The first option holding a NaN or infinite float, as ``--name value``."""
    for dest, value in vars(args).items():
        values = value if isinstance(value, list | tuple) else [value]
        for v in values:
            if isinstance(v, float) and not math.isfinite(v):
                return f"--{dest.replace('_', '-')} {v!r}"
    return None


def _debug_requested(argv: Sequence[str]) -> tuple[bool, list[str]]:
    """``--debug`` anywhere before ``--`` (removed from argv) or ``STMID_DEBUG=1``."""
    args = list(argv)
    cut = args.index("--") if "--" in args else len(args)
    flag = "--debug" in args[:cut]
    if flag:
        args = [a for a in args[:cut] if a != "--debug"] + args[cut:]
    return flag or os.environ.get("STMID_DEBUG", "") not in ("", "0"), args


#: A value that starts with a minus and is not an option: a negative number
#: argparse does not take for one (``-1e-9``, ``-.5e3``; it knows ``-6`` and ``-0.5``
#: only) or a range ``A:B`` with a negative start (``-6:6``; also a malformed one
#: such as ``-6:x``, which the option's parser then names).
_NEGATIVE_VALUE = re.compile(r"-(?:[0-9.][^:]*:.*|(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:[eE][-+]?[0-9]+)?)")


def _single_value_options(parser: argparse.ArgumentParser) -> set[str]:
    """Option strings, in ``parser`` and its sub-commands, that take exactly one value."""
    out: set[str] = set()
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            for sub in action.choices.values():
                out |= _single_value_options(sub)
        elif action.option_strings and action.nargs is None:
            out.update(action.option_strings)
    return out


#: A negative number in exponent form (``-1e1``, ``-2.5E-3``), which argparse
#: takes for an option (it knows ``-6`` and ``-0.5`` only).
_NEGATIVE_EXPONENT = re.compile(r"-(?:[0-9]+\.?[0-9]*|\.[0-9]+)[eE][-+]?[0-9]+")


def _join_negative_values(parser: argparse.ArgumentParser, argv: list[str]) -> list[str]:
    """``--z-m-per-v -1e-9`` as ``--z-m-per-v=-1e-9``, ``--dc-gain-range -6:6`` as
    ``--dc-gain-range=-6:6``: argparse takes such a value for an option and
    stops with "expected one argument". Any other negative number in
    exponent form (a value of ``--dc-gain-db X [X ...]``, say) is written out
    in plain decimals, ``-1e1`` as ``-10``, the same double. Before ``--``
    only; an option given by an abbreviation of its name is not recognised."""
    from decimal import Decimal

    options = _single_value_options(parser)
    cut = argv.index("--") if "--" in argv else len(argv)
    out: list[str] = []
    for k, arg in enumerate(argv):
        if k > cut:
            out.append(arg)
        elif out and out[-1] in options and _NEGATIVE_VALUE.fullmatch(arg):
            out[-1] = f"{out[-1]}={arg}"
        elif _NEGATIVE_EXPONENT.fullmatch(arg):
            out.append(format(Decimal(arg), "f"))
        else:
            out.append(arg)
    return out


#: Exit code when the reader of standard output went away (``stmid ... | head``):
#: 128 + SIGPIPE, as a process the signal ends; no message, as for such a process.
EXIT_BROKEN_PIPE = 141


def _reader_went_away() -> int:
    """Standard output to ``/dev/null`` (the interpreter's last flush would
    fail again and print "Exception ignored") and :data:`EXIT_BROKEN_PIPE`.
    The command's files are written whole or not at all as after any
    other error (:mod:`stmid.io.atomic`)."""
    with contextlib.suppress(OSError, ValueError, AttributeError):
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        os.close(devnull)
    return EXIT_BROKEN_PIPE


@contextlib.contextmanager
def _warnings_as_lines():
    """stmid's own warnings (:class:`~stmid.errors.StmidWarning`) as one line
    ``stmid: warning: <message>`` on stderr, each message once, whatever the
    process's warning filters say (``-W error`` included: a warning is not a
    failure of the command); any other warning as Python shows it. The state
    it swaps (filters, ``showwarning``) is the process's: :func:`main` uses it
    in the main thread only, as it does its signal handlers."""
    with warnings.catch_warnings():
        shown = warnings.showwarning
        warnings.simplefilter("default", StmidWarning)

        def show(message, category, filename, lineno, file=None, line=None):  # noqa: ANN001
            if issubclass(category, StmidWarning):
                print(f"stmid: warning: {' '.join(str(message).split())}", file=sys.stderr)
            else:
                shown(message, category, filename, lineno, file, line)

        warnings.showwarning = show
        yield


def main(argv: Sequence[str] | None = None) -> int:
    """Run one ``stmid`` command line (``argv``, default ``sys.argv[1:]``) and
    return its exit code; the console script runs it through :func:`console_main`."""
    debug, args_list = _debug_requested(sys.argv[1:] if argv is None else argv)
    parser = build_parser()
    args = parser.parse_args(_join_negative_values(parser, args_list))
    bad = _non_finite_option(args)
    if bad is not None:
        print(f"stmid: error: {bad}: expected a finite number", file=sys.stderr)
        return 2
    global _interrupted
    in_main = threading.current_thread() is threading.main_thread()
    if in_main:  # the handlers below are the main thread's; another thread's command leaves the flag alone
        _interrupted = None
    previous = signal.signal(signal.SIGTERM, _on_sigterm) if in_main else None
    previous_int = signal.signal(signal.SIGINT, _on_sigint) if in_main else None
    try:
        try:
            # the printer swaps process-wide warning state: the main thread's command only
            with _warnings_as_lines() if in_main else contextlib.nullcontext():
                return int(args.run(args))
        finally:
            end_open_line()  # a progress bar the error stopped: the message below on a line of its own
    except StmidError as err:
        print(f"stmid: error: {err}", file=sys.stderr)
        return err.exit_code
    except KeyboardInterrupt:
        print("stmid: interrupted", file=sys.stderr)
        return 130
    except _Terminated:
        print("stmid: interrupted", file=sys.stderr)
        return 143
    except BrokenPipeError:
        return _reader_went_away()
    except Exception as exc:  # the top-level guard: one line, exit 1
        if in_main and _interrupted is not None:  # the signal's exception, turned into another on its way up
            if debug:
                traceback.print_exc()
            print("stmid: interrupted", file=sys.stderr)
            return _interrupted
        if debug:
            traceback.print_exc()
        what = " ".join(str(exc).split())[:200] or "(no message)"
        print(f"stmid: internal error: {type(exc).__name__}: {what}; rerun with --debug for the traceback",
              file=sys.stderr)
        return 1
    finally:
        if previous is not None:
            signal.signal(signal.SIGTERM, previous)
            signal.signal(signal.SIGINT, previous_int)


def console_main(argv: Sequence[str] | None = None) -> int:
    """The ``stmid`` console script and ``python -m stmid``: :func:`main`, then
    :func:`gc.freeze` of all the command left behind, so that the
    interpreter's exit does not traverse those objects again in its last
    collections: about 0.11-0.14 CPU-s of ``stmid fit data/pyadkin`` as a
    whole process (matplotlib's and the fit's objects; measured at 1.4-1.6
    CPU-s in all, and at 1.0-1.1 once the fit no longer imported SciPy). A process
    that goes on after a command (the tests, a notebook) calls :func:`main`,
    whose garbage stays collectable.

    An interrupted command (exit 130 or 143) ends the process here, after
    flushing the standard streams, without the interpreter's teardown: the
    signal may have cut an extension module's initialisation short, and
    finalising such a module can crash the process."""
    code = main(argv)
    try:
        sys.stdout.flush()
    except BrokenPipeError:
        code = _reader_went_away()
    except (OSError, ValueError, AttributeError):  # pragma: no cover - a closed or missing stream
        pass
    if _interrupted is not None and code == _interrupted:
        for stream in (sys.stdout, sys.stderr):
            with contextlib.suppress(OSError, ValueError, AttributeError):  # a closed pipe, no stream
                stream.flush()
        os._exit(code)
    gc.freeze()
    return code


if __name__ == "__main__":  # pragma: no cover
    sys.exit(console_main())
