"""Images of a simulated scan (Figs. 4.10-4.12 style): topography, current error, C~, LBH."""

from __future__ import annotations

from typing import TYPE_CHECKING

if TYPE_CHECKING:  # pragma: no cover
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

    from ..sim.scan import ScanResult

__all__ = ["IMAGE_LABELS", "plot_scan_image"]

#: Colour-bar label (with units) of each image of :class:`~stmid.sim.scan.ScanResult`.
IMAGE_LABELS = {
    "topography_a": "topography (Å)",
    "current_error": "rms current error ln(i/i_d) (nepers)",
    "ctilde": "C~ = RY/RW (1/V)",
    "lbh_ev": "LBH φ from C~ (eV)",
    "phi_true_ev": "true LBH φ (eV)",
}


def plot_scan_image(result: ScanResult, key: str, *, ax: Axes | None = None, title: str = "") -> Figure:
    """Draw image ``key`` of ``result``: x in nm, line index down, colour bar with units."""
    from matplotlib.figure import Figure

    if ax is None:
        fig = Figure(figsize=(5.2, 4.2), layout="constrained")
        ax = fig.add_subplot()
    else:
        fig = ax.figure
    img = result.images[key]
    lines = img.shape[0]
    im = ax.imshow(img, origin="upper", aspect="auto", interpolation="nearest",
                   extent=(0.0, result.width_nm, lines - 0.5, -0.5), cmap="viridis" if key != "topography_a" else "afmhot")
    ax.set_xlabel("x (nm)")
    ax.set_ylabel("line index")
    ax.set_title(title or f"{IMAGE_LABELS[key].split(' (')[0]}, self-tuning {'on' if result.selftune else 'off'}")
    fig.colorbar(im, ax=ax, label=IMAGE_LABELS[key])
    return fig

