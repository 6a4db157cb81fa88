"""Parametric fitting of plant responses (SPEC §4).

One job per module: :mod:`.delay` (delay estimation), :mod:`.vectfit`
(vector fitting), :mod:`.lstsq` (Levy / Sanathanan-Koerner least squares),
:mod:`.structured` (nonlinear refinement of the resonant model),
:mod:`.order` (order-selection statistics), :mod:`.uncertainty` (covariance
from the Jacobian), :mod:`.guard` (band, masks, G1/G2 low-frequency guard),
:mod:`.result` (:class:`FitResult`, :class:`FitWarning`), :mod:`.advice`
(what a report says about its reliability, what to try next), :mod:`.pipeline`
(:func:`fit_plant`, all steps together) and :mod:`.report` (model.json,
fit.png, report.md).
"""

from __future__ import annotations

from .delay import DelayEstimate, delay_from_phase_slope, estimate_delay
from .guard import GuardResult, g1_g2_guard, select_band
from .pipeline import fit_plant, select_order
from .search import OrderSelection
from .result import FitResult, FitWarning
from .structured import StructuredFit, refine_structured
from .advice import advice_for, summary_warnings
from .uncertainty import ParameterCovariance, bound_parameters, fit_covariance, model_uncertainty, parameter_covariance
from .vectfit import VectorFitResult, vector_fit

__all__ = [
    "DelayEstimate",
    "delay_from_phase_slope",
    "estimate_delay",
    "GuardResult",
    "g1_g2_guard",
    "select_band",
    "fit_plant",
    "select_order",
    "OrderSelection",
    "FitResult",
    "FitWarning",
    "StructuredFit",
    "refine_structured",
    "model_uncertainty",
    "parameter_covariance",
    "ParameterCovariance",
    "fit_covariance",
    "bound_parameters",
    "advice_for",
    "summary_warnings",
    "VectorFitResult",
    "vector_fit",
]
