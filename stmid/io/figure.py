"""Writing a figure: one draw per save (the commands' PNG and SVG outputs).

Drawing is :mod:`stmid.plot`'s job; writing the result next to a command's
other outputs is :mod:`stmid.io`'s, like every other file.
"""

from __future__ import annotations

import os
from typing import IO, TYPE_CHECKING

if TYPE_CHECKING:  # pragma: no cover
    from matplotlib.figure import Figure

__all__ = ["save_figure"]


def save_figure(
    fig: Figure, target: str | os.PathLike[str] | IO[bytes], *, dpi: float = 110, format: str | None = None
) -> None:
    """Write ``fig`` with one draw.

    A figure that still carries a layout engine (constrained or tight) has
    the layout run once and the engine detached for the save (and attached
    again afterwards), so that ``savefig`` does not draw the figure a second
    time to run the engine; a figure from :func:`stmid.plot.figure.new_figure` is saved as it is.
    """
    engine = fig.get_layout_engine()
    if engine is None:
        fig.savefig(target, dpi=dpi, format=format)
        return
    screen_dpi = fig.dpi
    fig.set_dpi(dpi)  # lay out at the saving resolution, as savefig's own pass does
    try:
        engine.execute(fig)
    finally:
        fig.set_dpi(screen_dpi)
    fig.set_layout_engine(None)
    try:
        fig.savefig(target, dpi=dpi, format=format)
    finally:
        fig.set_layout_engine(engine)
