"""Parametric fitting of plant responses (SPEC §4).

One job per module (docs/architecture.md and docs/fitting.md draw the flow):

* numerics: :mod:`.vectfit` (vector fitting; its compiled core is
  :mod:`.vf_relocation` with :mod:`.vf_linalg`, :mod:`.vf_kernel` and
  :mod:`.vf_lapack`, run from a cached native object by :mod:`.vf_native`,
  :mod:`.vf_entry`, :mod:`.vf_interface` and :mod:`.vf_symbols`, the addresses they
  call from :mod:`.externals`), :mod:`.delay` (delay
  estimation), :mod:`.structured` (nonlinear refinement of the resonant
  model; its residual, Jacobian and bounded Levenberg-Marquardt run compiled,
  :mod:`.sf_kernel` loaded by :mod:`.sf_native` through :mod:`.sf_interface`,
  with the numpy reference of the method in :mod:`.bounded_lm` and the
  parameters both share in :mod:`.lm_parameters`; :mod:`.kernels` lists the two
  compiled kernels, :class:`stmid.cached_kernel.CachedKernel` describes each), :mod:`.order`
  (order-selection statistics; their survival functions in :mod:`.survival`), :mod:`.uncertainty` (covariance from the
  Jacobian);
* the pipeline's steps: :mod:`.guard` (band, masks, G1/G2 low-frequency
  guard), :mod:`.integrators`, :mod:`.seed` (start models from vector fits),
  :mod:`.support` (does the data carry a pair), :mod:`.prune`, :mod:`.search`
  (the order search), :mod:`.options`, and :mod:`.pipeline`
  (:func:`fit_plant`, all steps together);
* the result and its texts: :mod:`.result` (:class:`FitResult`),
  :mod:`.advice` (what a report says about its reliability, what to try
  next), :mod:`.report` (model.json, report.md and console text). Writing the
  files is the command's job (:mod:`stmid.cli.fit`), drawing them
  :mod:`stmid.plot.fit`'s.
"""

from __future__ import annotations

from ..errors import FitWarning
from .advice import advice_for, summary_warnings
from .delay import DelayEstimate, delay_from_phase_slope, estimate_delay
from .guard import GuardResult, g1_g2_guard, select_band
from .pipeline import fit_plant, select_order
from .report import report_text
from .result import FitResult
from .search import OrderSelection
from .structured import StructuredFit, refine_structured
from .uncertainty import (
    ParameterCovariance,
    bound_parameters,
    fit_covariance,
    model_uncertainty,
    parameter_covariance,
)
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
    "report_text",
    "VectorFitResult",
    "vector_fit",
]
