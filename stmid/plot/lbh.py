"""Time plots of the dither estimates (Fig. 4.4 style)."""

from __future__ import annotations

from typing import TYPE_CHECKING

if TYPE_CHECKING:  # pragma: no cover
    from matplotlib.figure import Figure

    from ..lbh.estimate import DitherEstimate

__all__ = ["plot_dither_estimate"]


def plot_dither_estimate(est: DitherEstimate, *, title: str = "") -> Figure:
    """RY, RW, C~ (and the LBH if known) against time; the settling time shaded."""
    from .figure import Margins, fixed_margins, new_figure

    panels = [
        (est.ry, "RY (ln units)"),
        (est.rw, "RW (V)"),
        (est.ctilde, "C~ = RY/RW (1/V)"),
    ]
    if est.lbh_ev is not None:
        panels.append((est.lbh_ev, "LBH φ (eV)"))
    fig = new_figure(9, 2.2 * len(panels) + 0.6)
    axes = fig.subplots(len(panels), 1, sharex=True)
    t0 = est.t_s[0]
    for ax, (v, label) in zip(axes, panels):
        ax.plot(est.t_s, v, lw=0.8)
        ax.set_ylabel(label)
        # short tick labels (the fixed left margin holds 4-5 characters): RW's
        # 0.00010 V as 1.0 with a x10^-4 offset above the axes
        ax.ticklabel_format(axis="y", style="sci", scilimits=(-3, 4), useMathText=True)
        ax.axvspan(t0, t0 + est.settle_s, color="0.85", lw=0, label="estimator settling")
        ax.grid(True, alpha=0.3)
    axes[0].legend(loc="best", fontsize=8)
    axes[-1].set_xlabel("Time (s)")
    fig.suptitle(title or f"Dither estimates ({est.method})")
    return fixed_margins(fig, Margins(hgap_in=0.3))  # room for an offset text above an inner panel
