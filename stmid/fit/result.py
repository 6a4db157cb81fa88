"""`FitResult`: what a plant fit returns (SPEC §4, §7), and `FitWarning`."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ..frd import FrequencyResponse
from ..model import ResonantModel
from ..units import DB_PER_NEPER
from .order import OrderStep

__all__ = ["FitWarning", "FitResult", "fit_figures"]


class FitWarning(UserWarning):
    """A fit result is suspect: not converged, parameters on bounds, residual
    far above the noise, data masked by the guard."""


def fit_figures(
    g: FrequencyResponse, model_h: NDArray[np.complex128], *, chi2: float | None, dof: int | None
) -> dict[str, Any]:
    """The ``fit`` block of the model JSON (SPEC §7).

    ``rms_db`` is the rms of ``20 log10 |G_model / h|``, ``rms_deg`` that of the
    wrapped phase difference in degrees, over the fitted points;
    ``chi2_per_dof`` is ``chi2 / dof`` or None without variances.
    """
    ratio = np.asarray(model_h) / g.h
    db = DB_PER_NEPER * np.log(np.abs(ratio))
    deg = np.degrees(np.angle(ratio))
    return {
        "f_min_hz": float(g.f_hz[0]),
        "f_max_hz": float(g.f_hz[-1]),
        "n_points": int(len(g)),
        "rms_db": float(np.sqrt(np.mean(db**2))),
        "rms_deg": float(np.sqrt(np.mean(deg**2))),
        "chi2_per_dof": None if chi2 is None or dof is None else float(chi2 / max(dof, 1)),
    }


@dataclass(frozen=True)
class FitResult:
    """Result of :func:`~stmid.fit.fit_plant`.

    Attributes
    ----------
    model
        The fitted :class:`~stmid.ResonantModel`.
    uncertainty
        Standard deviations with the keys and order of the model JSON
        (``dc_gain``, ``dc_gain_db``, ``delay_s``, ``real_poles_hz``, ...), or
        None when not computed (``method="vectfit"``).
    fit
        Fit figures: ``f_min_hz``, ``f_max_hz``, ``n_points``, ``rms_db``,
        ``rms_deg``, ``chi2_per_dof`` (None without variances).
    converged
        False when the optimiser did not converge (a :class:`FitWarning` was
        issued too).
    iterations
        Optimiser function evaluations of the final fit (structured) or
        pole-relocation iterations (vector fitting).
    warnings
        Messages of every suspect condition found (also issued as FitWarning).
    method
        ``"structured"`` or ``"vectfit"``.
    modes
        Number of pole pairs.
    data
        The fitted points (after band, mask and guard; variance as used).
    full
        The response before band selection and masking (for plots).
    keep
        Bool mask over ``full`` of the fitted points.
    g1, g2
        The two plant estimates if given (for plots and the guard).
    order_steps
        Candidates the order search tried.
    residual
        Residual kind of the structured fit (``"log"`` / ``"complex"``).
    """

    model: ResonantModel
    uncertainty: dict[str, Any] | None
    fit: dict[str, Any]
    converged: bool
    iterations: int
    warnings: tuple[str, ...]
    method: str
    modes: int
    data: FrequencyResponse
    full: FrequencyResponse
    keep: NDArray[np.bool_]
    g1: FrequencyResponse | None = None
    g2: FrequencyResponse | None = None
    order_steps: tuple[OrderStep, ...] = ()
    residual: str = "log"
    notes: tuple[str, ...] = field(default=())

    @property
    def chi2_per_dof(self) -> float | None:
        """Weighted residual per degree of freedom, or None without variances."""
        return self.fit["chi2_per_dof"]

    @property
    def rms_db(self) -> float:
        """rms of the magnitude residual in dB over the fitted points."""
        return float(self.fit["rms_db"])

    @property
    def rms_deg(self) -> float:
        """rms of the phase residual in degrees over the fitted points."""
        return float(self.fit["rms_deg"])

    def to_dict(self) -> dict[str, Any]:
        """Model JSON of SPEC §7 with ``fit`` and ``uncertainty`` filled, plus
        the extra keys ``method``, ``modes``, ``converged``, ``warnings``."""
        d = self.model.to_dict(fit=self.fit, uncertainty=self.uncertainty)
        d["method"] = self.method
        d["modes"] = self.modes
        d["converged"] = self.converged
        d["warnings"] = list(self.warnings)
        return d

    def report(self) -> str:
        """Plain-text report: the parameter table (Tables 3.1/3.2 layout),
        fit figures and warnings."""
        fig = self.fit
        chi = "n/a (no variances)" if fig["chi2_per_dof"] is None else f"{fig['chi2_per_dof']:.3f}"
        lines = [
            self.model.format_table(uncertainty=self.uncertainty),
            "",
            f"method {self.method}, {self.modes} mode(s), residual {self.residual}, "
            f"{'converged' if self.converged else 'NOT CONVERGED'} after {self.iterations} iterations",
            f"band {fig['f_min_hz']:.6g}-{fig['f_max_hz']:.6g} Hz, {fig['n_points']} points; "
            f"rms {fig['rms_db']:.3g} dB, {fig['rms_deg']:.3g} deg; chi2/dof {chi}",
        ]
        lines += [f"note: {n}" for n in self.notes]
        lines += [f"warning: {w}" for w in self.warnings]
        return "\n".join(lines)
