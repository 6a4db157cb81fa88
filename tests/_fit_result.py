"""A `FitResult` built by hand from one structured refinement (no order
search, so the report and uncertainty tests stay fast)."""

from __future__ import annotations

import functools
from dataclasses import replace

import numpy as np
from _fit_data import log_grid, noisy_response

from stmid.fit.result import FitResult, fit_figures
from stmid.fit.structured import refine_structured
from stmid.fit.uncertainty import bound_parameters, fit_covariance, model_uncertainty
from stmid.frd import FrequencyResponse
from stmid.model import ResonantModel

#: One real pole, one pole pair, one zero pair and a delay (as in test_fit_uncertainty).
SMALL = ResonantModel(-300.0, 50e-6, (800.0,), (), ((2000.0, 0.02),), ((2600.0, 0.03),), name="small")


def small_result(
    *,
    with_variance: bool = True,
    band: tuple[float, float] | None = None,
    fit_delay: bool = True,
    seed: int = 7,
    **fields,
) -> FitResult:
    """Refine SMALL (started at the truth) on noisy data and wrap it as the
    pipeline does; ``band`` keeps only the points inside it for the fit;
    ``fields`` replace FitResult fields. The refinement is cached."""
    return replace(_refined(with_variance, band, fit_delay, seed), **fields)


@functools.lru_cache(maxsize=8)
def _refined(with_variance: bool, band: tuple[float, float] | None, fit_delay: bool, seed: int) -> FitResult:
    full = noisy_response(SMALL, f_hz=log_grid(300, 10, 10000), seed=seed, rel_hi=0.01, rel_lo=0.03, with_variance=with_variance)
    keep = np.ones(len(full), dtype=bool) if band is None else (full.f_hz >= band[0]) & (full.f_hz <= band[1])
    data = FrequencyResponse(
        full.f_hz[keep], full.h[keep], None if full.variance is None else full.variance[keep], name=full.name
    )
    sf = refine_structured(data, SMALL, fit_delay=fit_delay)
    cov = fit_covariance(sf)
    figs = fit_figures(data, sf.model.response(data.f_hz).h, chi2=sf.chi2 if with_variance else None, dof=sf.dof)
    args = {
        "model": sf.model,
        "uncertainty": model_uncertainty(sf, cov),
        "fit": figs,
        "converged": sf.converged,
        "iterations": sf.nfev,
        "warnings": (),
        "method": "structured",
        "modes": len(sf.model.pole_pairs),
        "data": data,
        "full": full,
        "keep": keep,
        "covariance": cov,
        "at_bound": bound_parameters(sf),
    }
    return FitResult(**args)
