"""Plots of lithography event analysis (Figs. 5.2-5.5, 5.12)."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike

if TYPE_CHECKING:  # pragma: no cover
    from matplotlib.figure import Figure

    from ..litho.events import EventAnalysis

__all__ = ["plot_events"]


def plot_events(t_s: ArrayLike, y: ArrayLike, res: EventAnalysis, *, title: str = "",
                y_label: str = "y = ln(R i)") -> Figure:
    """Log current with the detected spikes and saturations (top), the error
    histogram without its zero bin (Fig. 5.3, bottom left) and the spike
    spacing against the lattice constant (bottom right). ``y`` is what
    ``res`` analysed; ``y_label`` names it in the legend and on the axis (a
    CSV recording's y is ln of the pre-amplifier output, a Nanonis one's ln|I|
    in A: the axis says ln units, not which)."""
    from matplotlib.figure import Figure

    t = np.asarray(t_s, float)
    y = np.asarray(y, float)
    fig = Figure(figsize=(11, 7), layout="constrained")
    gs = fig.add_gridspec(2, 2, height_ratios=[1.4, 1])
    ax = fig.add_subplot(gs[0, :])
    ax.plot(t, y, lw=0.6, color="0.3", label=y_label)
    ax.plot(t, res.baseline_y, lw=1.0, color="C0", label="baseline")
    if res.spikes:
        ts = np.array([s.t_s for s in res.spikes])
        ax.plot(ts, np.interp(ts, t, y), "v", color="C3", ms=5, label=f"{res.count} spikes")
    for k, s in enumerate(res.saturations):
        ax.axvspan(s.t_start_s, s.t_end_s, color="C1", alpha=0.4, lw=0, label="saturation" if k == 0 else None)
        if s.undershoot_t_s is not None:
            ax.plot([s.undershoot_t_s], [np.interp(s.undershoot_t_s, t, y)], "^", color="C1", ms=5)
    ax.set_xlabel("Time (s)")
    ax.set_ylabel(f"{y_label} (ln units)")
    ax.legend(loc="upper right", fontsize=8)
    ax.grid(True, alpha=0.3)

    ax_h = fig.add_subplot(gs[1, 0])
    err = y - res.baseline_y
    counts, edges = np.histogram(err, bins=10)
    zero = int(np.clip(np.searchsorted(edges, 0.0) - 1, 0, 9))
    centres = 0.5 * (edges[:-1] + edges[1:])
    keep = np.arange(10) != zero
    ax_h.bar(centres[keep], counts[keep], width=np.diff(edges)[keep] * 0.9, color="C0")
    ax_h.set_xlabel("error above the baseline (ln units)")
    ax_h.set_ylabel("samples (zero bin omitted)")
    # the statistics of what the histogram shows (y's own m and SD are in summary.json)
    ax_h.set_title(f"error: m = {float(np.mean(err)):.3f}, SD = {float(np.std(err)):.3f}", fontsize=9)

    ax_s = fig.add_subplot(gs[1, 1])
    nm = res.spacing_nm
    if nm is not None and nm.size:
        ax_s.hist(nm, bins=20, color="C2")
        ax_s.axvline(res.lattice_nm, color="k", ls="--", label=f"lattice {res.lattice_nm:g} nm")
        ax_s.set_xlabel("spike spacing along the path (nm)")
        ax_s.legend(fontsize=8)
    else:
        ax_s.hist(res.spacing_s * 1e3, bins=20, color="C2")
        ax_s.set_xlabel("spike spacing (ms); give the tip speed for nm")
    ax_s.set_ylabel("count")
    fig.suptitle(title or "Depassivation events")
    return fig
