"""Plot of a simulated HDL line (:func:`stmid.sim.hdl.simulate_hdl`), like Figs. 5.9 and 5.12."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:  # pragma: no cover
    from matplotlib.figure import Figure

    from ..sim.hdl import HdlRun

__all__ = ["plot_hdl_run"]


def plot_hdl_run(run: HdlRun, *, lane: int = 0, title: str = "") -> Figure:
    """Log current with the true depassivations, setpoint and gain factors,
    and the command, against time (ms) for one lane."""
    from .figure import fixed_margins, new_figure

    t_ms = run.t_s * 1e3
    fig = new_figure(11, 7)
    ax = fig.subplots(3, 1, sharex=True, height_ratios=[2, 1, 1])
    ax[0].plot(t_ms, run.y[:, lane], lw=0.6, color="0.25", label="y = ln V")
    ax[0].axhline(run.saturation_y, color="C1", ls=":", lw=1, label="pre-amplifier limit")
    td = run.depassivation_times_s(lane) * 1e3
    ax[0].plot(td, np.interp(td, t_ms, run.y[:, lane]), "v", color="C3", ms=5,
               label=f"{td.size} depassivations (truth)")
    ax[0].set_ylabel("ln V")
    ax[0].legend(loc="upper right", fontsize=8)
    ax[1].plot(t_ms, run.setpoint_factor[:, lane], color="C0", label="setpoint factor")
    ax[1].plot(t_ms, run.gain_factor[:, lane], color="C2", label="gain factor (4.16)")
    if run.settings.tuning.enabled:
        ax[1].axhline(run.factor_limits[0], color="C2", ls=":", lw=1,
                      label=f"gain-factor floor {run.factor_limits[0]:.3g} (intact W-H)")
    ax[1].set_ylabel("factor (1)")
    ax[1].legend(loc="upper right", fontsize=8)
    ax[2].plot(t_ms, run.w[:, lane] * 1e3, color="C4", lw=0.8)
    ax[2].set_ylabel("command (mV)")
    ax[2].set_xlabel("Time (ms)")
    for a in ax:
        a.grid(True, alpha=0.3)
    s = run.settings
    fig.suptitle(title or f"Simulated HDL: {run.site_x_nm.size} sites at {s.lattice_nm:g} nm, {s.speed_nm_s:g} nm/s")
    return fixed_margins(fig)
