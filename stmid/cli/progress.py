"""One-line progress display for long CLI runs (stderr, terminals only)."""

from __future__ import annotations

import sys
from collections.abc import Callable
from typing import TextIO


def progress_printer(label: str = "simulating", stream: TextIO | None = None) -> Callable[[float], None] | None:
    """A callback ``show(fraction)`` drawing ``label [#####     ]  40%`` on ``stream``.

    ``stream`` defaults to stderr; when it is not a terminal there is nothing to
    redraw and None is returned (callers pass it on as "no progress"). The line
    is redrawn only when the whole percentage changes and ends with a newline at
    100 %.
    """
    out = sys.stderr if stream is None else stream
    if not out.isatty():
        return None
    last = [-1]

    def show(fraction: float) -> None:
        pct = min(100, max(0, int(fraction * 100)))
        if pct != last[0]:
            last[0] = pct
            bar = "#" * (pct // 4)
            print(f"\r{label} [{bar:<25}] {pct:3d}%", end="" if pct < 100 else "\n", file=out, flush=True)
            _OPEN[0] = out if pct < 100 else None

    return show


#: The stream whose progress line is drawn but not ended (below 100 %), or None.
_OPEN: list[TextIO | None] = [None]


def end_open_line() -> None:
    """End a progress line left below 100 % (a command stopped by an error or
    an interruption), so that the message that follows starts a line of its own."""
    out, _OPEN[0] = _OPEN[0], None
    if out is not None:
        try:
            print(file=out, flush=True)
        except (OSError, ValueError):  # pragma: no cover - a closed stream
            pass
