"""Figure of a plant fit: data (G, and G1/G2 if given), model, residuals.

Compute and draw are separate: :func:`plot_fit` only draws a
:class:`~stmid.fit.FitResult`. matplotlib is imported inside the function and
the figure is a ``matplotlib.figure.Figure`` (no pyplot state).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from ..units import DB_PER_NEPER
from .figure import fixed_margins, log_frequency_axis, new_figure

if TYPE_CHECKING:  # pragma: no cover
    from matplotlib.figure import Figure

    from ..fit.result import FitResult

__all__ = ["plot_fit"]


def plot_fit(result: FitResult, *, title: str = "") -> Figure:
    """Four panels: magnitude and phase of data and model (G1, G2 and the
    points excluded from the fit shown too), and the residuals
    ``20 log10|G_model/h|`` (dB) and ``arg(G_model/h)`` (deg) of the fitted
    points with the +-2 sigma noise band where variances are known."""
    fig = new_figure(9, 8)
    axs = fig.subplots(4, 1, sharex=True, gridspec_kw={"height_ratios": [3, 3, 1.4, 1.4]})
    ax_m, ax_p, ax_rm, ax_rp = axs
    full, data = result.full, result.data
    f_dense = np.geomspace(full.f_hz[0], full.f_hz[-1], max(2000, 4 * len(full)))
    model_dense = result.model.response(f_dense)
    for fr, label, kw in (
        (result.g1, "G1", {"color": "tab:green", "alpha": 0.5, "lw": 0.8}),
        (result.g2, "G2", {"color": "tab:purple", "alpha": 0.5, "lw": 0.8}),
    ):
        if fr is not None:
            ax_m.plot(fr.f_hz, fr.mag_db, label=label, **kw)
            ax_p.plot(fr.f_hz, fr.phase_deg_unwrapped, **kw)
    ph_full = full.phase_deg_unwrapped
    ax_m.plot(full.f_hz[result.keep], full.mag_db[result.keep], ".", ms=2.5, color="tab:blue", label="G (fitted)")
    ax_p.plot(full.f_hz[result.keep], ph_full[result.keep], ".", ms=2.5, color="tab:blue")
    if (~result.keep).any():
        ax_m.plot(full.f_hz[~result.keep], full.mag_db[~result.keep], "x", ms=3, color="0.5", label="excluded")
        ax_p.plot(full.f_hz[~result.keep], ph_full[~result.keep], "x", ms=3, color="0.5")
    # Model phase unwrapped and shifted by whole turns to sit on the data.
    ph_model = model_dense.phase_deg_unwrapped
    ref = np.interp(np.log(f_dense[0]), np.log(full.f_hz), ph_full)
    ph_model = ph_model + 360.0 * np.round((ref - ph_model[0]) / 360.0)
    ax_m.plot(f_dense, model_dense.mag_db, color="tab:red", lw=1.2, label="model")
    ax_p.plot(f_dense, ph_model, color="tab:red", lw=1.2)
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
    ax_rm.set_ylabel("res. (dB)")
    ax_rp.set_ylabel("res. (deg)")
    ax_rp.set_xlabel("Frequency (Hz)")
    for ax in axs:
        ax.grid(True, which="both", alpha=0.3)
    ax_m.legend(loc="best", fontsize=8)
    fig_title = title or f"{result.model.name or 'plant'}: {result.method} fit, {result.modes} mode(s)"
    fig.suptitle(fig_title, fontsize=10)
    return fixed_margins(fig)
