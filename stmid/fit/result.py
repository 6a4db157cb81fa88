"""`FitResult`: what a plant fit returns (SPEC §4, §7).

Its text forms live above it: :mod:`stmid.fit.advice` (what it says about its
own reliability) and :mod:`stmid.fit.report` (report.md, the console report,
model.json text). :class:`~stmid.errors.FitWarning` is re-exported here.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ..covariance import NULL_MEANS, ParameterCovariance
from ..errors import FitWarning
from ..frd import FrequencyResponse
from ..io.jsontext import json_finite
from ..model import ResonantModel
from ..units import DB_PER_NEPER
from .order import OrderStep

__all__ = ["FitWarning", "FitResult", "fit_figures"]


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
    notes
        Remarks for the report (e.g. how the noise was estimated).
    covariance
        :class:`~stmid.fit.uncertainty.ParameterCovariance` of the free
        parameters (from :func:`~stmid.fit.uncertainty.fit_covariance`), or None.
    at_bound
        Parameters that ended on a bound, named as in ``covariance``
        (:func:`~stmid.fit.uncertainty.bound_parameters`).
    variance_source
        Where the variances weighting the fit came from, for the report, e.g.
        ``"measured (coherence)"`` or ``"estimated from the data (local
        polynomial, 8 dof)"`` (the word "estimated" marks an estimate).
    noise_rms
        rms of the estimated relative noise per real component (nepers, the
        same in radians of phase), or None.

    The result is immutable: ``uncertainty`` and ``fit`` are read-only
    mappings (their lists become tuples); :meth:`to_dict` gives plain JSON
    types.
    """

    model: ResonantModel
    uncertainty: Mapping[str, Any] | None
    fit: Mapping[str, Any]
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
    covariance: ParameterCovariance | None = None
    at_bound: tuple[str, ...] = ()
    variance_source: str = ""
    noise_rms: float | None = None

    def __post_init__(self) -> None:
        object.__setattr__(self, "fit", _frozen(self.fit))
        if self.uncertainty is not None:
            object.__setattr__(self, "uncertainty", _frozen(self.uncertainty))

    def __reduce__(self):
        """Pickle (and ``copy.deepcopy``) through the constructor: the
        read-only views of ``fit`` and ``uncertainty`` cannot be pickled."""
        fields = {f.name: _thawed(getattr(self, f.name)) for f in dataclasses.fields(self)}
        return (_rebuilt, (type(self), fields))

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

    @property
    def correlation(self) -> NDArray[np.float64] | None:
        """Correlation matrix of the parameters (``covariance.correlation()``,
        NaN where undefined), or None without a covariance."""
        return None if self.covariance is None else self.covariance.correlation()

    def to_dict(self) -> dict[str, Any]:
        """Model JSON of SPEC §7 with ``fit`` and ``uncertainty`` filled, plus
        the extra keys ``method``, ``modes``, ``converged``, ``warnings``.

        Extra keys inside the blocks (SPEC §7 allows them): ``fit.variance_source``
        and ``fit.noise_rms_np`` when known; ``uncertainty.at_bound`` (names of
        parameters on a bound), ``uncertainty.undetermined`` and
        ``uncertainty.covariance`` (``{"names", "coordinates", "matrix",
        "undetermined", "fixed", "null_means"}``) when a covariance is known,
        and ``uncertainty.null_means`` when a standard deviation is null. The
        result is valid JSON: non-finite numbers become null.
        """
        fit = dict(self.fit)
        if self.variance_source:
            fit["variance_source"] = self.variance_source
        if self.noise_rms is not None:
            fit["noise_rms_np"] = float(self.noise_rms)
        d = self.model.to_dict(fit=fit, uncertainty=self._uncertainty_block())
        d["method"] = self.method
        d["modes"] = self.modes
        d["converged"] = self.converged
        d["warnings"] = list(self.warnings)
        return json_finite(d)

    def _uncertainty_block(self) -> dict[str, Any] | None:
        """``uncertainty`` of model.json: the standard deviations plus the
        keys listed in :meth:`to_dict` (before null replacement)."""
        if self.uncertainty is None:
            return None
        u = dict(self.uncertainty)
        u["at_bound"] = list(self.at_bound)
        if self.covariance is not None:
            u["undetermined"] = list(self.covariance.undetermined)
            u["covariance"] = self.covariance.to_dict()
        if not _all_finite(self.uncertainty):
            u["null_means"] = NULL_MEANS
        return u


def _all_finite(d: Any) -> bool:
    """Whether every number in a nested mapping/list is finite."""
    if isinstance(d, Mapping):
        return all(_all_finite(v) for v in d.values())
    if isinstance(d, list | tuple):
        return all(_all_finite(v) for v in d)
    return d is None or np.isfinite(float(d))


def _thawed(d: Any) -> Any:
    """:func:`_frozen` undone for pickling: read-only mappings as dicts."""
    if isinstance(d, MappingProxyType):
        return {k: _thawed(v) for k, v in d.items()}
    if isinstance(d, tuple):
        return tuple(_thawed(v) for v in d)
    return d


def _rebuilt(cls: type, fields: dict[str, Any]) -> Any:
    """``cls(**fields)`` (for pickle)."""
    return cls(**fields)


def _frozen(d: Any) -> Any:
    """A read-only copy of nested mappings and lists (mappings become
    ``MappingProxyType`` views of new dicts, lists and tuples tuples)."""
    if isinstance(d, Mapping):
        return MappingProxyType({k: _frozen(v) for k, v in d.items()})
    if isinstance(d, list | tuple):
        return tuple(_frozen(v) for v in d)
    return d
