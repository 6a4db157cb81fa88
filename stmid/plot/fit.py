"""Figure of a plant fit: data (G, and G1/G2 if given), model, residuals.

Compute and draw are separate: :func:`plot_fit` only draws a
:class:`~stmid.fit.FitResult`. matplotlib is imported inside the function and
the figure is a ``matplotlib.figure.Figure`` (no pyplot state).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from ..units import DB_PER_NEPER
from .figure import fixed_margins, log_frequency_axis, new_figure

if TYPE_CHECKING:  # pragma: no cover
    from matplotlib.figure import Figure

    from ..fit.result import FitResult

__all__ = ["plot_fit", "model_phase_on_branch", "plot_grid_hz"]


def model_phase_on_branch(
    model_phase_deg: NDArray[np.float64], at_fit: NDArray[np.intp], data_phase_fit_deg: NDArray[np.float64]
) -> NDArray[np.float64]:
    """The model phase unwrapped and moved onto the data's 360° branch.

    ``model_phase_deg`` (any branch, on a grid fine enough to unwrap) is
    unwrapped, then shifted by the whole number of turns ``360 k`` that
    minimises ``sum (phi_model[at_fit] + 360 k - phi_data)^2`` over the
    fitted points: ``k = round(mean(phi_data - phi_model[at_fit]) / 360)``
    (the integer closest to the real least-squares minimiser of a parabola).

    Parameters
    ----------
    model_phase_deg
        Model phase (deg) on the plotting grid.
    at_fit
        Indices into that grid of the fitted frequencies.
    data_phase_fit_deg
        The data's unwrapped phase (deg) at the fitted frequencies.
    """
    ph = np.degrees(np.unwrap(np.radians(np.asarray(model_phase_deg, dtype=float))))
    diff = np.asarray(data_phase_fit_deg, dtype=float) - ph[np.asarray(at_fit)]
    return ph + 360.0 * np.round(np.mean(diff) / 360.0)


def plot_grid_hz(f_hz: NDArray[np.float64], *, n_dense: int | None = None) -> NDArray[np.float64]:
    """Plotting grid: a log grid over ``f_hz`` (``max(4000, 8 len(f_hz))``
    points) merged with ``f_hz`` itself, so the model is drawn through every
    measured frequency."""
    f = np.asarray(f_hz, dtype=float)
    n = max(4000, 8 * f.size) if n_dense is None else int(n_dense)
    return np.union1d(np.geomspace(f[0], f[-1], n), f)


def plot_fit(result: FitResult, *, title: str = "") -> Figure:
    """Four panels: magnitude and phase of data and model (G1, G2 and the
    points outside the fit shown too), and the residuals
    ``20 log10|G_model/h|`` (dB) and ``arg(G_model/h)`` (deg) of the fitted
    points with the +-2 sigma noise band where variances are known.

    The model phase is drawn on the data's 360° branch
    (:func:`model_phase_on_branch`, line gid ``"model-phase"``; the magnitude
    line has gid ``"model-mag"``). When points were left out (``--band``,
    masks), the fitted band is shaded and the points outside it are grey.
    """
    fig = new_figure(9, 8)
    axs = fig.subplots(4, 1, sharex=True, gridspec_kw={"height_ratios": [3, 3, 1.4, 1.4]})
    ax_m, ax_p, ax_rm, ax_rp = axs
    full, data, keep = result.full, result.data, np.asarray(result.keep, dtype=bool)
    f_plot = plot_grid_hz(full.f_hz)
    model_plot = result.model.response(f_plot)
    for fr, label, kw in (
        (result.g1, "G1", {"color": "tab:green", "alpha": 0.5, "lw": 0.8}),
        (result.g2, "G2", {"color": "tab:purple", "alpha": 0.5, "lw": 0.8}),
    ):
        if fr is not None:
            ax_m.plot(fr.f_hz, fr.mag_db, label=label, **kw)
            ax_p.plot(fr.f_hz, fr.phase_deg_unwrapped, **kw)
    ph_full = full.phase_deg_unwrapped
    ax_m.plot(full.f_hz[keep], full.mag_db[keep], ".", ms=2.5, color="tab:blue", label="G (fitted)")
    ax_p.plot(full.f_hz[keep], ph_full[keep], ".", ms=2.5, color="tab:blue")
    if (~keep).any():
        ax_m.plot(full.f_hz[~keep], full.mag_db[~keep], ".", ms=2.5, color="0.65", label="not fitted")
        ax_p.plot(full.f_hz[~keep], ph_full[~keep], ".", ms=2.5, color="0.65")
        for ax in (ax_m, ax_p):
            ax.axvspan(data.f_hz[0], data.f_hz[-1], color="tab:blue", alpha=0.07, lw=0, label="fitted band" if ax is ax_m else None)
    at_fit = np.searchsorted(f_plot, full.f_hz[keep])
    ph_model = model_phase_on_branch(model_plot.phase_deg, at_fit, ph_full[keep])
    ax_m.plot(f_plot, model_plot.mag_db, color="tab:red", lw=1.2, label="model", gid="model-mag")
    ax_p.plot(f_plot, ph_model, color="tab:red", lw=1.2, gid="model-phase")
    ratio = result.model.response(data.f_hz).h / data.h
    r_db = DB_PER_NEPER * np.log(np.abs(ratio))
    r_deg = np.degrees(np.angle(ratio))
    ax_rm.plot(data.f_hz, r_db, ".", ms=2.5, color="tab:blue")
    ax_rp.plot(data.f_hz, r_deg, ".", ms=2.5, color="tab:blue")
    if data.variance is not None:
        ax_rm.fill_between(data.f_hz, -2 * data.mag_db_std, 2 * data.mag_db_std, color="0.8", lw=0, label="±2σ noise")
        ax_rp.fill_between(data.f_hz, -2 * data.phase_deg_std, 2 * data.phase_deg_std, color="0.8", lw=0)
        ax_rm.legend(loc="upper right", fontsize=7)
    for ax in (ax_rm, ax_rp):
        ax.axhline(0.0, color="k", lw=0.6)
    log_frequency_axis(ax_m)
    ax_m.set_ylabel("Magnitude (dB)")
    ax_p.set_ylabel("Phase (deg)")
    ax_rm.set_ylabel("Residual (dB)")
    ax_rp.set_ylabel("Residual (deg)")
    ax_rp.set_xlabel("Frequency (Hz)")
    for ax in axs:
        ax.grid(True, which="both", alpha=0.3)
    ax_m.legend(loc="best", fontsize=8)
    fig_title = title or f"{result.model.name or 'plant'}: {result.method} fit, {result.modes} mode(s)"
    fig.suptitle(fig_title, fontsize=10)
    return fixed_margins(fig)
