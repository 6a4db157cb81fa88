"""Refinement of a seed, and removal of the factors the data do not need
(SPEC §4).

:func:`refine` runs the structured least squares (:mod:`stmid.fit.structured`)
first with complex residuals (bounded, no phase wrapping, robust far from the
optimum), then polishes in log residuals. :func:`prune` drops doubtful real
factors and zero pairs - outside the band, with a frequency uncertain by more
than 20 %, or a zero pair without support in the data
(:mod:`stmid.fit.support`); a doubtful real pole and a doubtful real zero
also together - while the fit does not get significantly worse.
"""

from __future__ import annotations

import math
from dataclasses import replace

from ..errors import InputError
from ..frd import FrequencyResponse
from ..model import ResonantModel
from .options import FitOptions
from .order import improvement_p_value
from .structured import StructuredFit, refine_structured
from .support import pair_is_supported
from .uncertainty import model_uncertainty, parameter_covariance

__all__ = ["polish", "refine", "refine_step", "prune", "removal_candidates"]

#: Restarts of a refinement that exhausted its evaluation budget.
RESTARTS = 2
#: A zero pair with |damping| above this is tried as a double real zero.
DOUBLE_REAL_DAMPING = 0.98
#: A real factor whose frequency is uncertain by more than this fraction is doubtful.
DOUBTFUL_REL_SD = 0.2


def refine(data: FrequencyResponse, seed: ResonantModel, opts: FitOptions) -> StructuredFit:
    """Complex-residual refinement, then (``residual="log"``) a log-residual
    polish from there, restarted at most :data:`RESTARTS` times when the
    evaluation budget runs out on a long curved valley."""
    return polish(data, refine_step(data, seed, "complex", opts), opts)


def polish(data: FrequencyResponse, first: StructuredFit, opts: FitOptions) -> StructuredFit:
    """:func:`refine` after its complex-residual step ``first`` (done with
    ``opts``, e.g. when a search compared starts by it)."""
    if opts.residual == "complex":
        return first
    second = refine_step(data, first.model, "log", opts)
    for _ in range(RESTARTS):
        if second.converged:
            break
        second = refine_step(data, second.model, "log", opts)
    if not first.converged and not second.converged:
        return replace(second, converged=False, message=first.message)
    return second


def refine_step(data: FrequencyResponse, model: ResonantModel, residual: str, opts: FitOptions) -> StructuredFit:
    """:func:`~stmid.fit.structured.refine_structured` with the delay bound,
    budget and tolerance of ``opts``."""
    return refine_structured(data, model, residual=residual, max_delay_s=opts.max_delay_s, max_nfev=opts.max_nfev,
                             tol=opts.tol, fit_delay=opts.max_delay_s > 0)


def _without(items: tuple, k: int) -> tuple:
    return items[:k] + items[k + 1 :]


def removal_candidates(fit: StructuredFit, data: FrequencyResponse) -> list[ResonantModel]:
    """Models with one doubtful factor removed (see module docstring), or a
    doubtful real pole and a doubtful real zero, a zero pair at
    ``|damping| -> 1`` turned into a double real zero, or a close real
    pole/zero couple removed. Pole pairs are the order search's business."""
    f_min, f_max = float(data.f_hz[0]), float(data.f_hz[-1])
    m = fit.model
    cov = parameter_covariance(fit.jacobian, chi2=fit.chi2, dof=fit.dof, known_variance=fit.known_variance, warn=False)
    unc = model_uncertainty(fit, cov)

    def doubtful(f_hz: float, sd: float) -> bool:
        return not (f_min <= abs(f_hz) <= f_max) or not sd <= DOUBTFUL_REL_SD * abs(f_hz)

    out: list[ResonantModel] = []
    zeros = [k for k, (z, sd) in enumerate(zip(m.real_zeros_hz, unc["real_zeros_hz"])) if doubtful(z, sd)]
    poles = [k for k, (p, sd) in enumerate(zip(m.real_poles_hz, unc["real_poles_hz"])) if doubtful(p, sd)]
    out.extend(replace(m, real_zeros_hz=_without(m.real_zeros_hz, k)) for k in zeros)
    out.extend(replace(m, real_poles_hz=_without(m.real_poles_hz, k)) for k in poles)
    # a doubtful real pole and a doubtful real zero together (the slope above
    # both unchanged): e.g. two coincident real poles and two coincident real
    # zeros, each couple undetermined, where one of each is one too many
    out.extend(replace(m, real_poles_hz=_without(m.real_poles_hz, i), real_zeros_hz=_without(m.real_zeros_hz, k))
               for i in poles for k in zeros)
    for k, (p, sd) in enumerate(zip(m.zero_pairs, unc["zero_pairs"])):
        if doubtful(p.hz, sd["hz"]) or not pair_is_supported(p, data):
            out.append(replace(m, zero_pairs=_without(m.zero_pairs, k)))
    above = [k for k, z in enumerate(m.real_zeros_hz) if abs(z) > f_max]
    above_pairs = [k for k, p in enumerate(m.zero_pairs) if p.hz > f_max]
    if len(above) + len(above_pairs) >= 2:
        # zeros above the band together mimic delay: take them out at once
        out.append(
            replace(
                m,
                real_zeros_hz=tuple(z for k, z in enumerate(m.real_zeros_hz) if k not in above),
                zero_pairs=tuple(p for k, p in enumerate(m.zero_pairs) if k not in above_pairs),
            )
        )
    for k, p in enumerate(m.zero_pairs):
        if abs(p.damping) >= DOUBLE_REAL_DAMPING:
            z = math.copysign(p.hz, p.damping)
            out.append(replace(m, zero_pairs=_without(m.zero_pairs, k), real_zeros_hz=m.real_zeros_hz + (z, z)))
    for i, p in enumerate(m.real_poles_hz):
        for k, z in enumerate(m.real_zeros_hz):
            if abs(z - p) < DOUBTFUL_REL_SD * abs(p):
                out.append(replace(m, real_poles_hz=_without(m.real_poles_hz, i), real_zeros_hz=_without(m.real_zeros_hz, k)))
    # each model once (removing either of two equal zeros gives the same model,
    # and the rules above overlap): every candidate costs a refinement
    return list(dict.fromkeys(out))


def prune(data: FrequencyResponse, fit: StructuredFit, opts: FitOptions) -> StructuredFit:
    """Drop doubtful factors while the chi-square rise is not significant
    (p >= ``opts.alpha``, the order search's level: a doubtful factor must
    earn its place as a pole pair does). Trials are complex-residual
    refinements with the budget of ``opts`` (the order search's short one);
    the pruned model, if any, is refined with :func:`refine` at the end."""
    if not removal_candidates(fit, data):
        return fit

    def quick(m: ResonantModel) -> StructuredFit:
        return refine_step(data, m, "complex", opts)

    cur = quick(fit.model)
    pruned = False
    while True:
        trials = []
        for m in removal_candidates(cur, data):
            try:
                trials.append(quick(m))
            except InputError:
                continue
        if not trials:
            break
        best = min(trials, key=lambda r: r.chi2)
        if best.layout.size >= cur.layout.size:
            # same parameter count (a pair turned into two real zeros): take it
            # unless it fits worse by more than chance
            if best.chi2 > cur.chi2 + 2.0:
                break
        else:
            p = improvement_p_value(
                best.chi2, best.layout.size, cur.chi2, cur.layout.size, dof_large=cur.dof, known_variance=cur.known_variance
            )
            if p < opts.alpha:
                break
        cur, pruned = best, True
    return refine(data, cur.model, opts) if pruned else fit
