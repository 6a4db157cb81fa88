"""Images of a simulated scan (Figs. 4.10-4.12 style): topography, current error, C~, LBH."""

from __future__ import annotations

from typing import TYPE_CHECKING

from .figure import Margins, fixed_margins, new_figure, pull_in_right_edge

if TYPE_CHECKING:  # pragma: no cover
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

    from ..sim.scan import ScanResult

__all__ = ["IMAGE_LABELS", "IMAGE_MARGINS", "plot_scan_image"]

#: Around the image and its colour bar (which takes its room from the image's
#: right side): the right margin holds the bar's tick labels and label when
#: they are 4 characters wide (wider ones narrow the image, :func:`plot_scan_image`).
IMAGE_MARGINS = Margins(left_in=0.7, right_in=0.25, bottom_in=0.55, top_in=0.35)

#: Colour-bar label (with units) of each image of :class:`~stmid.sim.scan.ScanResult`.
IMAGE_LABELS = {
    "topography_a": "topography (Å)",
    "current_error": "rms current error ln(i/i_d) (nepers)",
    "ctilde": "C~ = RY/RW (1/V)",
    "lbh_ev": "LBH φ from C~ (eV)",
    "phi_true_ev": "true LBH φ (eV)",
}


def plot_scan_image(result: ScanResult, key: str, *, ax: Axes | None = None, title: str = "") -> Figure:
    """Draw image ``key`` of ``result``: x in nm, line index down, colour bar with units.

    A new figure is laid out with fixed margins (:mod:`stmid.plot.figure`): a
    command saves four of these, and a layout engine doubled each save's cost.
    The colour bar's labels, whose width depends on the values, are then
    measured and the image narrowed until they fit.
    """
    own = ax is None
    if own:
        fig = new_figure(5.2, 4.2)
        ax = fig.add_subplot()
        fixed_margins(fig, IMAGE_MARGINS)
    else:
        fig = ax.figure
    img = result.images[key]
    lines = img.shape[0]
    im = ax.imshow(img, origin="upper", aspect="auto", interpolation="nearest",
                   extent=(0.0, result.width_nm, lines - 0.5, -0.5), cmap="viridis" if key != "topography_a" else "afmhot")
    ax.set_xlabel("x (nm)")
    ax.set_ylabel("line index")
    from matplotlib.ticker import MaxNLocator

    ax.yaxis.set_major_locator(MaxNLocator(integer=True))  # lines are whole (4 lines gave 0.5 steps)
    ax.set_title(title or f"{IMAGE_LABELS[key].split(' (')[0]}, self-tuning {'on' if result.selftune else 'off'}",
                 fontsize="medium")  # over an image narrowed for wide colour-bar labels too
    bar = fig.colorbar(im, ax=ax, label=IMAGE_LABELS[key])
    # an offset or scale factor ("+1e3", "1e-5") starts at the bar instead of ending
    # there, off the image's title
    bar.ax.yaxis.get_offset_text().set_horizontalalignment("left")
    if own:
        pull_in_right_edge(fig, bar.ax)
    return fig

