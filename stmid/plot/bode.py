"""Bode plots of the joint input-output division (compute and draw separate).

matplotlib is imported inside the functions; figures are built with
``matplotlib.figure.Figure`` (no pyplot state), so they work under any backend,
and laid out with fixed margins (:mod:`stmid.plot.figure`: one draw per save).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from ..frd import FrequencyResponse
from ..loop import ControllerEstimate, PlantEstimate
from .figure import Margins, fixed_margins, log_frequency_axis, new_figure

if TYPE_CHECKING:  # pragma: no cover
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

__all__ = ["bode_axes", "plot_bode", "plot_division", "BODE_MARGINS"]

#: Margins of a figure of Bode columns whose magnitude axes carry a title.
BODE_MARGINS = Margins(top_in=0.45)


def bode_axes(fig: Figure, col: int = 0, ncols: int = 1) -> tuple[Axes, Axes]:
    """Magnitude (top) and phase (bottom) axes sharing a log frequency axis
    (frequency tick labels on the phase axes only)."""
    ax_m = fig.add_subplot(2, ncols, 1 + col)
    ax_p = fig.add_subplot(2, ncols, 1 + ncols + col, sharex=ax_m)
    log_frequency_axis(ax_m)
    ax_m.tick_params(which="both", labelbottom=False)
    ax_m.set_ylabel("Magnitude (dB)")
    ax_p.set_ylabel("Phase (deg)")
    ax_p.set_xlabel("Frequency (Hz)")
    for ax in (ax_m, ax_p):
        ax.grid(True, which="both", alpha=0.3)
    return ax_m, ax_p


def plot_bode(
    axes: tuple[Axes, Axes],
    fr: FrequencyResponse,
    *,
    label: str | None = None,
    band_sigma: float | None = None,
    **line_kw: object,
) -> None:
    """Draw ``fr`` on (magnitude, phase) axes; optionally a +-``band_sigma`` band."""
    ax_m, ax_p = axes
    f = fr.f_hz
    (line,) = ax_m.plot(f, fr.mag_db, label=label or fr.name, **line_kw)
    phase_kw = {k: v for k, v in line_kw.items() if k != "color"}
    ax_p.plot(f, fr.phase_deg_unwrapped, color=line.get_color(), **phase_kw)
    if band_sigma and fr.mag_db_std is not None:
        s_db, s_deg = band_sigma * fr.mag_db_std, band_sigma * fr.phase_deg_std
        ax_m.fill_between(f, fr.mag_db - s_db, fr.mag_db + s_db, color=line.get_color(), alpha=0.2, lw=0)
        ph = fr.phase_deg_unwrapped
        ax_p.fill_between(f, ph - s_deg, ph + s_deg, color=line.get_color(), alpha=0.2, lw=0)


def plot_division(est: PlantEstimate, ctl: ControllerEstimate, *, title: str = "") -> Figure:
    """G1, G2 and G (left) and K1, K2 against the declared PI (right)."""
    fig = new_figure(12, 7)
    g_axes = bode_axes(fig, 0, 2)
    plot_bode(g_axes, est.g1, label="G1 = u2y/u2w/z", lw=0.8, alpha=0.8)
    plot_bode(g_axes, est.g2, label="G2 = r2y/r2w/z", lw=0.8, alpha=0.8)
    plot_bode(g_axes, est.g, label="G (combined, ±2σ)", band_sigma=2.0, lw=1.2, color="k")
    g_axes[0].set_title("Plant G (z de-embedded)")
    g_axes[0].legend(loc="best", fontsize=8)
    k_axes = bode_axes(fig, 1, 2)
    plot_bode(k_axes, ctl.k1, label="K1 = r2w/u2w", lw=0.8)
    plot_bode(k_axes, ctl.k2, label="K2 = r2y/u2y", lw=0.8)
    if ctl.declared is not None:
        kd = FrequencyResponse(ctl.k1.f_hz, ctl.declared.response(ctl.k1.f_hz))
        plot_bode(
            k_axes,
            kd,
            label=f"declared PI: ki = {ctl.declared.ki:g} 1/s, ωc = {ctl.declared.wc_rad_s:g} rad/s",
            color="k",
            ls="--",
            lw=1.2,
        )
    k_axes[0].set_title("Controller K")
    k_axes[0].legend(loc="best", fontsize=8)
    if title:
        fig.suptitle(title)
    # keep phase axes readable when a trace wraps many times
    for ax in (g_axes[1], k_axes[1]):
        ax.yaxis.set_major_locator(_deg_locator())
    return fixed_margins(fig, BODE_MARGINS)


def _deg_locator():
    from matplotlib.ticker import MaxNLocator

    return MaxNLocator(nbins=8, steps=[1, 1.5, 3, 4.5, 9, 10])
