"""Exception hierarchy of stmid.

Every error that bad input can cause is a :class:`StmidError`. Subclasses also
derive from the matching built-in exception (``ValueError``, ``KeyError``...)
so that generic ``except ValueError`` code keeps working, as python-control's
``ControlArgument`` does.

Errors raised while reading a file name the file, the 1-based line and what was
expected; the CLI prints ``str(err)`` as its single line on stderr and exits 2.
"""

from __future__ import annotations

import os

__all__ = [
    "StmidError",
    "InputError",
    "FormatError",
    "FitError",
    "CampaignError",
    "GridError",
    "DivisionError",
    "OutputError",
    "TipCrash",
    "StmidWarning",
    "FitWarning",
]


class StmidError(Exception):
    """Base class of every error stmid raises on purpose."""

    exit_code: int = 2


class InputError(StmidError, ValueError):
    """Invalid input data or arguments.

    Parameters
    ----------
    message
        What is wrong, phrased for the user.
    path
        File the problem was found in, if any.
    line
        1-based line number inside ``path``, if known.
    expected
        What would have been accepted, if it helps the user.
    """

    def __init__(
        self,
        message: str,
        *,
        path: str | os.PathLike[str] | None = None,
        line: int | None = None,
        expected: str | None = None,
    ) -> None:
        self.message = message
        self.path = None if path is None else os.fspath(path)
        self.line = line
        self.expected = expected
        super().__init__(self._format())

    def _format(self) -> str:
        where = ""
        if self.path is not None:
            where = self.path if self.line is None else f"{self.path}:{self.line}"
            where += ": "
        text = where + _one_line(self.message)
        if self.expected:
            text += f" (expected {_one_line(self.expected)})"
        return text


#: Longest message or "expected" text kept (a backstop: readers quote at most
#: ~200 characters of a file line themselves).
_MAX_TEXT = 400


def _one_line(text: str) -> str:
    """``text`` on one line (line ends shown as ``\\n``) and at most ``_MAX_TEXT`` characters."""
    flat = text.replace("\r", "\\r").replace("\n", "\\n")
    if len(flat) > _MAX_TEXT:
        flat = f"{flat[:_MAX_TEXT]}... ({len(flat) - _MAX_TEXT} more characters)"
    return flat


class FormatError(InputError):
    """A file could not be parsed as a supported frequency-response export."""


class CampaignError(InputError):
    """A campaign directory or its ``campaign.toml`` is incomplete or invalid."""


class GridError(InputError):
    """Frequency grids that do not match, overlap or cannot be bridged."""


class DivisionError(InputError, ArithmeticError):
    """Division by a response that is zero or not finite at some frequency."""


class OutputError(InputError, OSError):
    """An output cannot be written (missing or read-only folder, disk full...);
    nothing was written."""


class FitError(InputError, ArithmeticError):
    """The fit met a numerical failure it could not work around (a singular
    system, non-finite residuals); the message says what to try instead."""


class StmidWarning(UserWarning):
    """Base of stmid's warnings: a result to look at twice (the CLI prints each
    as one ``stmid: warning: ...`` line on stderr)."""


class FitWarning(StmidWarning):
    """A fit result is suspect: not converged, parameters on bounds, residual
    far above the noise, data masked by the guard."""


class TipCrash(StmidError):
    """A simulated tip crash: the tip-sample gap fell below its floor.

    Parameters
    ----------
    t_s
        When: time (s) on the experiment's timeline at which the gap first
        fell below the floor.
    gap_a, floor_a
        The gap reached and the floor (Å).
    where
        What the experiment was doing (e.g. the sweep point and injection).
    why
        The likely cause, phrased for the user.
    """

    exit_code = 3

    def __init__(self, *, t_s: float, gap_a: float, floor_a: float, where: str, why: str) -> None:
        self.t_s = float(t_s)
        self.gap_a = float(gap_a)
        self.floor_a = float(floor_a)
        self.where = where
        self.why = why
        super().__init__(
            f"tip crash at t = {self.t_s:.6g} s ({where}): gap {self.gap_a:.3g} Å below the "
            f"{self.floor_a:.3g} Å floor; {why}"
        )

    def __reduce__(self):
        """Pickle by its fields (the keyword-only constructor defeats the default,
        and a process pool's worker that raised one broke the pool)."""
        return (_tip_crash, (self.t_s, self.gap_a, self.floor_a, self.where, self.why))


def _tip_crash(t_s: float, gap_a: float, floor_a: float, where: str, why: str) -> TipCrash:
    """:class:`TipCrash` from its fields (for pickle)."""
    return TipCrash(t_s=t_s, gap_a=gap_a, floor_a=floor_a, where=where, why=why)
