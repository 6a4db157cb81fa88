"""Order search of the plant fit (SPEC §4: "add pairs while the residual
drops significantly against the noise level").

For each number of pole pairs ("modes") a candidate is built: the delay
(jointly with a vector fit, :func:`stmid.fit.delay.estimate_delay`, at the
first order and again while the previous order does not fit well; otherwise
carried over from the refined model with one mode less, since a joint search
at a high order is flat: extra poles and zeros mimic delay), the lowest-BIC
vector-fit seed (:mod:`stmid.fit.seed`) or the previous model grown by a
pair, its refinement with a short budget and its pruning
(:mod:`stmid.fit.prune`).

A larger candidate is accepted when its improvement is significant
(:mod:`stmid.fit.order`: chi-square drop with variances - measured or
estimated from the data -, level ``alpha``; the F-test and a 2 % relative
drop without variances, and where the larger model's residual is still far
above the noise, so that it is model error the test must weigh) *and* it is
admissible (:func:`stmid.fit.support.inadmissible`): every pole pair has
support in the data, no pole damping ends near its bounds (an undamped spike
or an overdamped pair - two real poles - is not a mode the data show), no
pole/zero doublet merely fits noise; a significant candidate that is not
admissible is tried from the order's other starts (:func:`next_admissible`)
before the order is refused. The search looks one order ahead, and
stops once the residual is down at the noise (chi2/dof <= :data:`AT_NOISE`)
and the next order brought nothing.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, replace

import numpy as np
from numpy.typing import NDArray

from ..errors import InputError
from ..frd import FrequencyResponse
from ..model import ResonantModel
from .delay import default_weights, estimate_delay
from .options import FitOptions
from .order import OrderStep, bic, improvement_p_value
from .prune import polish, prune, refine_step
from .seed import Seed, best_seed, grown_seeds, seed_weights, vf_orders, weighted_chi2
from .structured import StructuredFit
from .support import inadmissible
from .vectfit import VectorFitResult

__all__ = ["Candidate", "OrderSelection", "auto_order", "forced_order", "max_modes_for", "next_admissible", "AT_NOISE"]

#: chi2/dof at or below which the residual is at the noise level.
AT_NOISE = 1.2
#: Without variances: relative residual drop required on top of the F-test.
MIN_REL_DROP = 0.02
#: A previous fit with chi2/dof below this passes its delay on without a new
#: joint search.
GOOD_HINT_CHI2_DOF = 10.0
#: Evaluation budget and tolerance of a candidate's refinements during the
#: search (the chosen model is refined with the full budget and tolerance
#: afterwards). The search compares chi-squares whose significant differences
#: are many percent; it needs them to about 1e-6, not 1e-10. On the example
#: campaigns and the real exports of the tests these settings choose the same
#: orders, and give the same final fits, as 150 evaluations at 1e-10.
SEARCH_NFEV = 40
SEARCH_TOL = 1e-6
#: Relocations at each delay of the joint delay scan (every grid point starts
#: from the poles of the previous one, see :func:`stmid.fit.delay.estimate_delay`),
#: when the seeds are refined afterwards; ``method="vectfit"`` keeps
#: :func:`~stmid.fit.delay.estimate_delay`'s default, as its result is a vector fit.
DELAY_SCAN_ITERATIONS = 3
#: Consecutive refused orders that end the search.
MAX_MISSES = 2
#: Above this chi2/dof of the larger model the residual is model error, not
#: noise: the chi-square test (which assumes the larger model right) gives way
#: to the F-test and the relative-drop rule, as without variances.
MODEL_ERROR_CHI2_DOF = 2.0


@dataclass(frozen=True)
class Candidate:
    """The best model found with ``modes`` pole pairs; ``alternatives`` are
    the other starts' complex-residual refinements, lowest BIC first, not yet
    polished or pruned (:func:`next_admissible` turns to them)."""

    modes: int
    seed: Seed
    fit: StructuredFit | None
    alternatives: tuple[StructuredFit, ...] = ()

    @property
    def model(self) -> ResonantModel:
        """The refined model, or the seed for ``method="vectfit"``."""
        return self.fit.model if self.fit is not None else self.seed.model

    def score(self, data: FrequencyResponse, weights: NDArray[np.float64]) -> tuple[float, int, int]:
        """(chi2, free parameters, dof)."""
        if self.fit is not None:
            return self.fit.chi2, self.fit.layout.size, self.fit.dof
        vf = self.seed.vector_fit
        n_par = 2 * vf.n_poles + 2
        return weighted_chi2(vf.response_h(data.f_hz), data, weights), n_par, 2 * len(data) - n_par

    def rejection(self, data: FrequencyResponse) -> str:
        """Why this candidate is not admissible (empty if it is)."""
        return inadmissible(self.model, data)


@dataclass(frozen=True)
class OrderSelection:
    """Result of an order search.

    Attributes
    ----------
    modes
        Number of pole pairs chosen.
    steps
        Every candidate tried, with its chi2, dof, p-value and verdict.
    model
        The chosen model (refined for ``method="structured"``, else the seed).
    fit
        The structured fit of the chosen order, or None for ``"vectfit"``.
    vector_fit
        The vector fit that seeded it.
    noise_rms
        Without any variance (too few points to estimate one): None; else
        the median relative noise per component of ``ln h`` (nepers = radians)
        the search ran against.
    """

    modes: int
    steps: tuple[OrderStep, ...]
    model: ResonantModel
    fit: StructuredFit | None
    vector_fit: VectorFitResult
    noise_rms: float | None = None


def max_modes_for(n_points: int) -> int:
    """Most pole pairs ``n_points`` points can carry (about 12 real residuals a pair)."""
    return max(0, (2 * n_points - 8) // 12)


def _candidate(
    data: FrequencyResponse,
    weights: NDArray[np.float64],
    modes: int,
    opts: FitOptions,
    delays_s: list[float],
    previous: Candidate | None = None,
    *,
    admissible_only: bool = True,
) -> Candidate | None:
    """Best seed with ``modes`` pole pairs at the given delays, refined and
    pruned for ``method="structured"``; when the ``previous`` candidate has
    one pair less, also that model grown by a pair where its residual peaks
    (:func:`stmid.fit.seed.grown_seeds`); the starts are ranked by BIC, the
    best polished and pruned, the others kept as the candidate's
    ``alternatives`` (:func:`next_admissible`). With no delay
    given, or when the previous candidate does not fit well (its delay may
    absorb the modes it lacks), the delay is also estimated jointly with vector
    fits of one and two extra real poles (too low an order biases the delay,
    too high flattens its minimum)."""
    fitted: list[VectorFitResult] = []
    delays = list(delays_s)
    if opts.max_delay_s == 0:  # a model without delay (the refinement keeps it at 0)
        delays = [0.0]
    elif not delays or not _fits_well(previous):
        orders = vf_orders(modes, len(data))
        if not orders:
            return None
        refined = opts.method == "structured"
        w_delay = seed_weights(data) if refined else weights
        iterations = {"max_iterations": DELAY_SCAN_ITERATIONS} if refined else {}
        extras = (1, 2) if not delays or modes <= 1 else (1,)
        for n_delay in sorted({min(orders, key=lambda n: abs(n - (2 * modes + e))) for e in extras}):
            try:
                de = estimate_delay(data, n_poles=n_delay, weights=w_delay, max_delay_s=opts.max_delay_s, n_grid=11,
                                    **iterations)
            except InputError:
                continue
            delays.append(de.delay_s)
            if de.vector_fit is not None:
                fitted.append(de.vector_fit)
    seed = best_seed(data, weights, modes, delays, fitted=fitted, robust=opts.method == "structured")
    # growth only from one pair less: after a refused order, grown from the
    # last accepted model it would be the refused order's model once more
    grows = previous is not None and opts.method == "structured" and len(previous.model.pole_pairs) == modes - 1
    grown = grown_seeds(previous.model, data, weights) if grows else []
    if seed is None and not grown:
        return None
    if opts.method != "structured":
        return Candidate(modes, seed, None)
    quick = search_options(opts)
    ranked = _ranked_starts(data, ([seed.model] if seed is not None else []) + grown, quick, admissible_only)
    if not ranked:
        return None
    # the best start's complex-residual refinement is refine()'s first step: polish it
    fit = prune(data, polish(data, ranked[0], quick), quick)
    return Candidate(modes, seed if seed is not None else previous.seed, fit, tuple(ranked[1:]))


def next_admissible(cand: Candidate, data: FrequencyResponse, opts: FitOptions) -> Candidate | None:
    """``cand`` from its next start whose polished and pruned model is
    admissible (:func:`stmid.fit.support.inadmissible`), with the starts after
    that one as its ``alternatives``, or None. ``data`` and ``opts`` must be
    those ``cand`` was made with (:func:`_candidate`). For a
    significant improvement that pruning left inadmissible (a damping driven
    to its bound, say): another start of the same order may not be, and
    refusing the order on its best start alone ended searches too early
    (the SR785 export: 1 mode instead of 6 after a rounding-level change of
    its delay seed)."""
    quick = search_options(opts)
    rest = list(cand.alternatives)
    while rest:
        fit = prune(data, polish(data, rest.pop(0), quick), quick)
        if not inadmissible(fit.model, data):
            return replace(cand, fit=fit, alternatives=tuple(rest))
    return None


def search_options(opts: FitOptions) -> FitOptions:
    """``opts`` with the search's budget and tolerance (:data:`SEARCH_NFEV`,
    :data:`SEARCH_TOL`), never above the caller's."""
    return replace(opts, max_nfev=min(opts.max_nfev, SEARCH_NFEV), tol=max(opts.tol, SEARCH_TOL))


def _ranked_starts(
    data: FrequencyResponse, starts: list[ResonantModel], opts: FitOptions, admissible_only: bool
) -> list[StructuredFit]:
    """The complex-residual refinements (with the budget of ``opts``, the
    search's short one) of the start models, lowest BIC first; only the
    admissible ones if ``admissible_only``."""
    scored: list[tuple[float, StructuredFit]] = []
    n_obs = 2 * len(data)
    for m in starts:
        try:
            trial = refine_step(data, m, "complex", opts)
        except (np.linalg.LinAlgError, ValueError):  # InputError is a ValueError
            continue
        if admissible_only and inadmissible(trial.model, data):
            continue
        scored.append((bic(trial.chi2, trial.layout.size, n_obs, known_variance=trial.known_variance), trial))
    return [trial for _, trial in sorted(scored, key=lambda t: t[0])]  # a stable sort: ties keep the starts' order


def _fits_well(c: Candidate | None) -> bool:
    """chi2/dof below :data:`GOOD_HINT_CHI2_DOF` (a refined fit with variances)."""
    if c is None or c.fit is None or not c.fit.known_variance:
        return False
    return c.fit.chi2_per_dof < GOOD_HINT_CHI2_DOF


def forced_order(
    data: FrequencyResponse, modes: int, opts: FitOptions, progress: Callable[[float], None] | None = None
) -> Candidate:
    """Exactly ``modes`` pole pairs, admissible or not (the caller asked for
    them; the result warns about pairs without support); smaller orders are
    fitted first to carry their refined delay and their model upwards."""
    weights = default_weights(data)
    delays: list[float] = []
    last: Candidate | None = None
    for n_modes in range(0, modes + 1):
        cand = _candidate(data, weights, n_modes, opts, delays, last, admissible_only=False)
        if progress is not None:
            # the cost grows with the order: report the share of sum(k^2)
            progress(0.9 * sum(k * k for k in range(n_modes + 2)) / sum(k * k for k in range(modes + 2)))
        if cand is not None:
            delays, last = [cand.model.delay_s], cand
        elif n_modes == modes:
            last = None
    if last is None or len(last.model.pole_pairs) != modes:
        raise InputError(
            f"no vector fit of the data has {modes} resonant pole pairs in "
            f"{data.f_hz[0]:g}-{data.f_hz[-1]:g} Hz; try fewer modes or a wider band"
        )
    return last


def _improvement(
    best_score: tuple[float, int, int], chi2: float, n_par: int, dof: int, known: bool, alpha: float
) -> tuple[float, bool]:
    """(p-value, significant) of a larger candidate's chi2 against the accepted
    model's (see the module docstring)."""
    noise_test = known and chi2 / max(dof, 1) <= MODEL_ERROR_CHI2_DOF
    p = improvement_p_value(best_score[0], best_score[1], chi2, n_par, dof_large=dof, known_variance=noise_test)
    rel_drop = (best_score[0] - chi2) / max(best_score[0], 1e-300)
    return p, p < alpha and (noise_test or rel_drop >= MIN_REL_DROP)


def auto_order(
    data: FrequencyResponse, limit: int, opts: FitOptions, progress: Callable[[float], None] | None = None
) -> tuple[Candidate, list[OrderStep]]:
    """Add modes while the improvement is significant and admissible (see
    module docstring); one order of look-ahead. ``progress(fraction)`` is
    called after each order (the fraction of the largest order tried)."""
    weights = default_weights(data)
    known = data.variance is not None
    steps: list[OrderStep] = []
    best: Candidate | None = None
    best_score: tuple[float, int, int] | None = None
    misses = 0
    first_delay: list[float] = []
    for n_modes in range(0, limit + 1):
        delays = [] if best is None else sorted({best.model.delay_s, *first_delay})
        cand = _candidate(data, weights, n_modes, opts, delays, best)
        if progress is not None:
            progress(0.9 * (n_modes + 1) / (limit + 1))
        if cand is None:
            steps.append(OrderStep(n_modes, 0, math.inf, 0, None, False, "no admissible start with this many pole pairs"))
            misses += 1
            if best is not None and misses >= MAX_MISSES:
                break
            continue
        if not first_delay:
            first_delay = [cand.seed.model.delay_s]
        chi2, n_par, dof = cand.score(data, weights)
        if best is None or best_score is None:
            best, best_score = cand, (chi2, n_par, dof)
            steps.append(OrderStep(n_modes, n_par, chi2, dof, None, True))
            continue
        p, significant = _improvement(best_score, chi2, n_par, dof, known, opts.alpha)
        why = cand.rejection(data) if significant else ""
        other = cand
        # significant but inadmissible: the order's other admissible starts, in BIC order,
        # until one is significant too, before the order is refused
        while why and (other := next_admissible(other, data, opts)) is not None:
            score_o = other.score(data, weights)
            p_o, significant_o = _improvement(best_score, *score_o, known, opts.alpha)
            if significant_o:
                cand, (chi2, n_par, dof), p, why = other, score_o, p_o, ""
        ok = significant and not why
        steps.append(OrderStep(n_modes, n_par, chi2, dof, p, ok, why))
        if ok:
            best, best_score, misses = cand, (chi2, n_par, dof), 0
        else:
            misses += 1
            if misses >= MAX_MISSES:
                break
        at_noise = known and best_score[0] / max(best_score[2], 1) <= AT_NOISE
        if at_noise and misses >= 1:
            break
    if best is None:
        raise InputError(
            f"no model could be fitted to the {len(data)} points ({data.f_hz[0]:g}-{data.f_hz[-1]:g} Hz)"
        )
    return best, steps
