"""Figures that are cheap to save: fixed margins instead of a layout engine.

Why (profiled on ``stmid fit data/pyadkin``): with
``layout="constrained"`` every ``savefig`` draws the figure twice (matplotlib
draws once to run the layout engine, then again to render) and the engine asks
every axis for its tight bounding box several times, generating all tick
labels on each pass; that was 0.55-0.65 CPU-s for the 4-axes Bode figure,
most of the cost of a save. A figure laid out once with margins in inches
(:func:`fixed_margins`) is drawn once: 0.25-0.3 CPU-s for the same figure.
Log-frequency axes (:func:`log_frequency_axis`) carry minor ticks at 2 and 5
of each decade instead of at 2..9, which halves the tick objects matplotlib
creates and draws; the minor grid stays readable.

Every stmid figure is a ``matplotlib.figure.Figure`` (no pyplot state); the
functions here import matplotlib lazily like the plot modules do. Saving one
with a single draw is :func:`stmid.io.figure.save_figure`.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

if TYPE_CHECKING:  # pragma: no cover
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

__all__ = ["Margins", "new_figure", "fixed_margins", "pull_in_right_edge", "log_frequency_axis", "short_path"]

#: A log-frequency axis spanning less than this ratio labels its minor ticks too.
MINOR_LABEL_SPAN = 10.0


@dataclass(frozen=True)
class Margins:
    """Space around and between a figure's grid of axes, in inches.

    The defaults suit axes with a y label and 4-5 character tick labels on
    the left, an x label at the bottom, and rows that share their x axis
    (inner x tick labels hidden). ``title_in`` is added above the axes when
    the figure has a suptitle; ``hgap_in`` must hold the x tick labels and
    titles of the inner rows when those are shown.
    """

    left_in: float = 0.85
    right_in: float = 0.25
    bottom_in: float = 0.6
    top_in: float = 0.2
    hgap_in: float = 0.15
    wgap_in: float = 0.95
    title_in: float = 0.35


def short_path(path: object, max_chars: int = 70) -> str:
    """``path`` for a title: whole when it has at most ``max_chars``
    characters, else its end (the campaign's own folder and parents, from a
    separator where one falls in reach) after an ellipsis; a title is laid out
    on one line and a long path ran off both sides of the figure."""
    text = str(path)
    if len(text) <= max_chars:
        return text
    tail = text[-(max_chars - 1):]
    cuts = [c for c in (tail.find("/"), tail.find("\\")) if c >= 0]  # POSIX or Windows separators
    if cuts and min(cuts) < len(tail) - 1:
        tail = tail[min(cuts):]
    return "…" + tail


def new_figure(width_in: float, height_in: float) -> Figure:
    """A ``Figure`` of the given size without a layout engine (see :func:`fixed_margins`)."""
    from matplotlib.figure import Figure

    return Figure(figsize=(width_in, height_in), layout=None)


def fixed_margins(fig: Figure, margins: Margins = Margins()) -> Figure:
    """Place the axes grid of ``fig`` with ``margins`` (inches); returns ``fig``.

    Call it once the figure is drawn (it reads the suptitle and the grid's
    rows and columns). Gaps are converted to matplotlib's ``hspace`` /
    ``wspace``, which are fractions of the mean axes height / width:
    for ``n`` rows in an available height ``H``, a gap ``g`` needs
    ``hspace = g n / (H - g (n - 1))``.
    """
    w_in, h_in = fig.get_size_inches()
    top_in = margins.top_in + (margins.title_in if fig.get_suptitle() else 0.0)
    nrows, ncols = _grid_shape(fig)
    avail_h = h_in - margins.bottom_in - top_in
    avail_w = w_in - margins.left_in - margins.right_in
    if avail_h <= 0 or avail_w <= 0:
        raise ValueError(f"margins {margins} leave no room in a {w_in:g} x {h_in:g} in figure")
    fig.subplots_adjust(
        left=margins.left_in / w_in,
        right=1.0 - margins.right_in / w_in,
        bottom=margins.bottom_in / h_in,
        top=1.0 - top_in / h_in,
        hspace=_space(margins.hgap_in, nrows, avail_h),
        wspace=_space(margins.wgap_in, ncols, avail_w),
    )
    return fig


def pull_in_right_edge(fig: Figure, ax: Axes, pad_in: float = 0.05) -> Figure:
    """Narrow the subplot grid of ``fig`` (laid out by :func:`fixed_margins`)
    until ``ax`` with its labels ends ``pad_in`` inside the right edge; returns ``fig``.

    For the axes whose label widths the margins cannot know beforehand, a
    colour bar's ticks (``-0.08``, ``-20000``) and offset text: only ``ax`` is
    measured (its tight box, a few milliseconds), not the figure drawn. The
    box moves by less than the grid's edge (a colour bar is a fraction of the
    grid), so the move is scaled by what the last one did: two or three
    measurements reach the target to half a pixel. ``fig.canvas`` is kept.
    """
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    canvas = fig.canvas
    renderer = FigureCanvasAgg(fig).get_renderer()  # attaches itself to fig: put back below
    fig.set_canvas(canvas)
    width_px = fig.bbox.width
    target_px = width_px - pad_in * fig.dpi
    over_px = ax.get_tightbbox(renderer).x1 - target_px
    gain = 1.0  # pixels the box moves per pixel the grid's right edge moves
    for _ in range(4):
        if over_px <= 0.5:
            break
        step_px = over_px / gain
        fig.subplots_adjust(right=fig.subplotpars.right - step_px / width_px)
        now_px = ax.get_tightbbox(renderer).x1 - target_px
        if now_px < over_px:
            gain = max((over_px - now_px) / step_px, 0.1)
        over_px = now_px
    return fig


def _grid_shape(fig: Figure) -> tuple[int, int]:
    """(rows, columns) of the grid the figure's subplots were placed on (1, 1 if none)."""
    for ax in fig.axes:
        spec = ax.get_subplotspec()
        if spec is not None:
            return spec.get_gridspec().get_geometry()
    return 1, 1


def _space(gap_in: float, n: int, avail_in: float) -> float:
    """``hspace``/``wspace`` giving gaps of ``gap_in`` between ``n`` axes in ``avail_in``."""
    if n <= 1:
        return 0.0
    return gap_in * n / (avail_in - gap_in * (n - 1))


def log_frequency_axis(ax: Axes) -> None:
    """Logarithmic x axis with minor ticks (and minor grid) at 2 and 5 of each
    decade, labelled in plain text with SI prefixes (``100``, ``1k``, ``10k``;
    the unit is in the axis label): the decades always, the minor ticks too
    when the axis spans less than a decade. matplotlib's default log labels
    are mathtext (``10^3``), whose parser costs about 0.1 CPU-s to build on a
    command's first save."""
    from matplotlib.ticker import EngFormatter, FuncFormatter, LogLocator

    eng = EngFormatter(places=0, sep="")

    def minor(x: float, pos: int | None = None) -> str:
        lo, hi = sorted(ax.get_xlim())
        return eng(x) if lo > 0 and hi < MINOR_LABEL_SPAN * lo else ""

    ax.set_xscale("log")
    ax.xaxis.set_minor_locator(LogLocator(base=10.0, subs=(2.0, 5.0)))
    ax.xaxis.set_major_formatter(eng)
    ax.xaxis.set_minor_formatter(FuncFormatter(minor))
