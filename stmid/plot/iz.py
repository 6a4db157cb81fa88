"""ln|I| against z with the least-squares lines of an I(z) barrier-height fit."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:  # pragma: no cover
    from matplotlib.figure import Figure

    from ..lbh.iz import IzSummary

__all__ = ["plot_iz"]


def plot_iz(summary: IzSummary, *, title: str = "") -> Figure:
    """One panel per direction: ln|I - I_off| (dots; fitted points filled) and the fit lines."""
    from matplotlib.figure import Figure

    dirs = [d for d in (False, True) if any(f.curve.backward == d for f in summary.fits)]
    fig = Figure(figsize=(8, 3.6 * len(dirs) + 0.4), layout="constrained")
    axes = np.atleast_1d(fig.subplots(len(dirs), 1, sharex=True))
    for ax, backward in zip(axes, dirs):
        for k, f in enumerate(x for x in summary.fits if x.curve.backward == backward):
            color = f"C{k % 10}"
            z_a = f.curve.z_m / 1e-10
            with np.errstate(divide="ignore"):
                ln = np.log(np.abs(f.curve.current_a - f.offset_a))
            ax.plot(z_a[~f.used], ln[~f.used], ".", ms=3, color=color, alpha=0.3)
            ax.plot(z_a[f.used], ln[f.used], ".", ms=3, color=color)
            zz = np.array(f.z_fit_m) / 1e-10
            ax.plot(zz, f.intercept + f.slope_per_a * zz, "-", lw=1.2, color=color,
                    label=f"{f.curve.label}: φ = {f.phi_ev:.3f} ± {f.phi_se_ev:.3f} eV")
            ax.axhline(np.log(f.floor_a), color=color, lw=0.6, ls=":")
        ax.set_ylabel("ln |I − I_off| (I in A)")
        ax.set_title("backward" if backward else "forward", fontsize=9)
        ax.grid(True, alpha=0.3)
        ax.legend(loc="best", fontsize=7)
    axes[-1].set_xlabel("z (Å)")
    fig.suptitle(title or "I(z) apparent barrier height")
    return fig
