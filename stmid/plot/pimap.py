"""PI parameter-space plots like the seed's Figs. 3.9-3.11 (compute and draw separate).

Layout follows the seed: integrator gain ``ki`` on the horizontal axis (the
stability and ringing curves bound the admissible region on the left, the
bandwidth curve on the right) and the corner frequency ``wc`` vertically,
both logarithmic. matplotlib is imported inside the functions and figures are
built with ``matplotlib.figure.Figure`` (no pyplot state), laid out with fixed
margins (:mod:`stmid.plot.figure`) that make room for the title and for the
legend outside the axes, so that a save draws the figure once.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np

from ..pimap import KiCritCurve, PIMap
from .figure import Margins, fixed_margins, new_figure

if TYPE_CHECKING:  # pragma: no cover
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

__all__ = ["plot_pi_map", "plot_ki_crit"]

_COLORS = ["tab:blue", "tab:red", "tab:green", "tab:purple", "tab:orange", "tab:brown", "tab:cyan", "tab:olive"]


def _new_axes(ax: Axes | None, size: tuple[float, float] = (10.0, 5.5)) -> tuple[Figure, Axes]:
    if ax is not None:
        return ax.figure, ax
    fig = new_figure(*size)
    return fig, fig.add_subplot(1, 1, 1)


def _place(fig: Figure, ax: Axes, *, legend_outside: bool) -> Figure:
    """Fixed margins for a one-axes figure made here: the title's lines on top
    and, for a legend right of the axes, its measured width on the right."""
    title = ax.title
    lines = title.get_text().count("\n") + 1 if title.get_text() else 0
    top_in = 0.15 + 1.3 * lines * title.get_fontsize() / 72.0
    right_in = 0.25
    if legend_outside:
        right_in += ax.get_legend().get_window_extent().width / fig.dpi + 0.1
    return fixed_margins(fig, Margins(top_in=top_in, right_in=right_in))


def _ki_limits(m: PIMap, indices: Sequence[int]) -> tuple[float, float]:
    vals = np.concatenate(
        [np.concatenate([c.ki_stability, c.ki_bandwidth, c.ki_ringing, c.ki_conventional]) for c in (m.maps[i] for i in indices)]
    )
    vals = vals[np.isfinite(vals) & (vals > 0)]
    if vals.size == 0:
        return 1e-3, 1e3
    return float(vals.min()) / 2.0, float(vals.max()) * 2.0


def plot_pi_map(
    m: PIMap,
    *,
    ax: Axes | None = None,
    index: int | None = None,
    shade: bool = True,
    title: str | None = None,
    mark: tuple[float, float] | None = None,
    mark_label: str = "design",
) -> Figure:
    """Draw the stability, bandwidth, ringing and conventional-tuning curves.

    Parameters
    ----------
    m
        The map (:func:`stmid.pimap.pi_map`).
    ax
        Axes to draw into (default: a new figure).
    index
        Draw only map ``index``; None overlays every map (DC-gain family,
        Fig. 3.9a/b and 3.10), one colour per map.
    shade
        Shade the admissible region: of map ``index``, or the robust region
        (admissible for every drawn map) when overlaying.
    title
        Title; default states the plant, DC gain(s), bandwidth, ringing
        threshold, conventional-tuning settings and the analysis.
    mark
        Optional ``(ki, wc_rad_s)`` point to mark (e.g. a designed PI).
    mark_label
        Legend label of the marked point.

    Returns
    -------
    matplotlib.figure.Figure
    """
    own = ax is None
    fig, ax = _new_axes(ax)
    indices = list(range(len(m.maps))) if index is None else [index]
    lo_lim, hi_lim = _ki_limits(m, indices)
    wc = m.wc_rad_s
    several = len(indices) > 1
    named = len({m.maps[i].plant for i in indices}) > 1
    colors = _map_colors(len(indices))
    extras: list = []  # region, unknown band and mark: the compact legend lists them after the maps
    for n, i in enumerate(indices):
        c = m.maps[i]
        col = colors[n] if several else "tab:blue"
        tag = f" ({_map_name(c, named)})" if several else ""
        ax.plot(c.ki_stability, wc, "-", color=col, lw=1.8, label="stability $k_{i,stab}$" + tag)
        ax.plot(c.ki_ringing, wc, "--", color=col, lw=1.5, label=f"ringing {m.ringing_db:g} dB" + tag)
        ax.plot(c.ki_bandwidth, wc, ":", color=col, lw=1.8, label=f"bandwidth {m.bandwidth_hz:g} Hz" + tag)
        ax.plot(
            c.ki_conventional, wc, "-.", color="black" if not several else col, lw=1.2,
            label=f"conventional ({m.back_off:g} x ring {m.tuning_db:g} dB)" + tag,
        )
    if shade:
        sel = None if several else indices[0]
        up = np.minimum(m.upper(sel), hi_lim)
        lo = np.maximum(np.where(np.isfinite(m.lower(sel)), m.lower(sel), np.nan), lo_lim)
        ok = np.isfinite(lo) & (lo < up)
        extras.append(ax.fill_betweenx(
            wc, lo, up, where=ok, color="gold", alpha=0.35, lw=0,
            label="robust admissible region" if several else "admissible region",
        ))
    unknown = np.zeros(wc.shape, bool)
    for i in indices:
        if m.maps[i].stability_unknown is not None:
            unknown |= m.maps[i].stability_unknown
    if unknown.any():
        # wc rows where a measured FRD ends before the crossing that would
        # set ki_stability: the limit is unknown, nothing there is admissible
        extras.append(ax.fill_betweenx(wc, lo_lim, hi_lim, where=unknown, color="0.6", alpha=0.25, hatch="//", lw=0,
                                       label=r"$k_{i,stab}$ unknown (beyond the measured band)"))
    if mark is not None:
        extras += ax.plot([mark[0]], [mark[1]], "k*", ms=12,
                          label=f"{mark_label}: ki = {mark[0]:.4g} 1/s, wc = {mark[1]:.4g} rad/s")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlim(lo_lim, hi_lim)
    if wc.size > 1:
        ax.set_ylim(wc[0], wc[-1])
    ax.set_xlabel(r"integrator gain $k_i$ (1/s)")
    ax.set_ylabel(r"PI corner frequency $\omega_c$ (rad/s)")
    ax.grid(True, which="both", alpha=0.3)
    # Outside the axes: inside, the legend would hide part of the region.
    if len(indices) > COMPACT_LEGEND_MAPS:
        _compact_legend(ax, m, indices, colors, named, extras)
    else:
        ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0)
    if title is None:
        sign = " (sign of C absorbed)" if any(m.maps[i].sign_absorbed < 0 for i in indices) else ""
        title = (
            f"{_gains_by_plant(m, indices)}{sign}\n"
            f"bandwidth {m.bandwidth_hz:g} Hz, ringing {m.ringing_db:g} dB, conventional "
            f"{m.back_off:g} x ki_ring({m.tuning_db:g} dB); {m.controller.describe()}"
        )
    ax.set_title(title, fontsize=9)
    return _place(fig, ax, legend_outside=True) if own else fig


#: More maps than this in one plot: the legend names each curve kind once (in
#: black) and each map once (its colour), not every curve of every map (4 a
#: map: twelve maps ran off the bottom of the figure).
COMPACT_LEGEND_MAPS = 3


def _map_colors(n: int) -> list:
    """``n`` distinct colours: the qualitative set, or a sequential colour map
    when there are more maps than it has colours (no colour twice)."""
    if n <= len(_COLORS):
        return _COLORS[:n]
    from matplotlib import colormaps

    return [colormaps["viridis"](x) for x in np.linspace(0.0, 0.92, n)]


def _map_name(c, named: bool) -> str:
    """A map's legend tag: plant (when several) and DC gain."""
    return f"{c.plant}, {c.dc_gain_db:.1f} dB" if named else f"{c.dc_gain_db:.1f} dB"


def _gains_by_plant(m: PIMap, indices: Sequence[int]) -> str:
    """``"pyadkin: C = 48.0, 54.0 dB; lyding: C = 46.6 dB"``, plants in map
    order, wrapped onto lines of at most about 110 characters."""
    import textwrap

    groups: dict[str, list[str]] = {}
    for i in indices:
        groups.setdefault(m.maps[i].plant, []).append(f"{m.maps[i].dc_gain_db:.1f}")
    text = "; ".join(f"{plant}: C = {', '.join(gains)} dB" for plant, gains in groups.items())
    return "\n".join(textwrap.wrap(text, 110, break_long_words=False, break_on_hyphens=False))


def _compact_legend(ax: Axes, m: PIMap, indices: Sequence[int], colors: list, named: bool, extras: list) -> None:
    """The legend of :data:`COMPACT_LEGEND_MAPS`+ maps: the four curve kinds
    in black, then one colour swatch a map, then the region and the mark."""
    from matplotlib.lines import Line2D

    kinds = [("-", 1.8, "stability $k_{i,stab}$"), ("--", 1.5, f"ringing {m.ringing_db:g} dB"),
             (":", 1.8, f"bandwidth {m.bandwidth_hz:g} Hz"),
             ("-.", 1.2, f"conventional ({m.back_off:g} x ring {m.tuning_db:g} dB)")]
    handles = [Line2D([], [], color="black", ls=ls, lw=lw, label=text) for ls, lw, text in kinds]
    handles += [Line2D([], [], color=col, lw=4.0, label=_map_name(m.maps[i], named)) for col, i in zip(colors, indices)]
    ax.legend(handles=handles + extras, fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0)


def plot_ki_crit(
    curves: KiCritCurve | Sequence[KiCritCurve],
    *,
    ax: Axes | None = None,
    stability: bool = True,
) -> Figure:
    """Critical ``ki`` versus DC gain at fixed ``wc`` (Fig. 3.11).

    Parameters
    ----------
    curves
        One or several :class:`~stmid.pimap.KiCritCurve`.
    ax
        Axes to draw into (default: a new figure).
    stability
        Also draw ``ki_stab`` (marginal stability).
    """
    own = ax is None
    fig, ax = _new_axes(ax, (6.0, 4.5))
    items = [curves] if isinstance(curves, KiCritCurve) else list(curves)
    for n, c in enumerate(items):
        col = _COLORS[n % len(_COLORS)]
        ax.plot(c.dc_gain_db, c.ki_ringing, "-o", color=col, ms=3,
                label=f"{c.plant}: ringing {c.ringing_db:g} dB at wc = {c.wc_rad_s:g} rad/s")
        if stability:
            ax.plot(c.dc_gain_db, c.ki_stability, "--", color=col, label=f"{c.plant}: stability")
    ax.set_yscale("log")
    ax.set_xlabel("DC gain C (dB)")
    ax.set_ylabel(r"critical integrator gain $k_i$ (1/s)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title("Critical integrator gain versus DC gain", fontsize=10)
    return _place(fig, ax, legend_outside=False) if own else fig
