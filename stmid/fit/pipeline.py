"""`fit_plant`: from a measured plant response to a structured model (SPEC §4).

Steps, each a function of its own module:

1. band selection and masking, and the G1/G2 low-frequency guard
   (:mod:`stmid.fit.guard`);
2. for each candidate number of pole pairs ("modes"): the delay, jointly with
   a vector fit (:mod:`stmid.fit.delay`) or carried over from the refined
   model with one mode less, then vector fits (:mod:`stmid.fit.vectfit`)
   with 0-3 extra real poles on the delay-free data. Each is grouped into
   the structured form - poles and zeros into real factors and pairs; roots
   beyond ``2 f_max`` dropped with their first-order phase moved into the
   delay (they cannot be told from it); pole/zero doublets that cancel
   dropped - and the seed with the lowest BIC wins;
3. nonlinear refinement of every parameter (:mod:`stmid.fit.structured`),
   first with complex residuals (robust far from the optimum), then with the
   requested ones; doubtful factors (outside the band, or with a frequency
   uncertain by > 20 %) are dropped while the fit does not get
   significantly worse;
4. order selection: modes are added while the refined fit improves
   significantly (:mod:`stmid.fit.order`: chi-square drop with variances,
   F-test without, level ``alpha``), looking one order ahead; without
   variances also stopping once the residual is down at the noise level
   estimated from the data's scatter (:mod:`stmid.fit.noise`);
   ``modes=N`` forces N;
5. uncertainty from the Jacobian (:mod:`stmid.fit.uncertainty`);
6. checks that become :class:`~stmid.fit.FitWarning` s and
   ``FitResult.warnings``: non-convergence, parameters on bounds,
   chi2/dof outside 0.5-2, points masked by the guard.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass, replace
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike

from ..errors import InputError
from ..frd import FrequencyResponse
from ..model import ResonantModel
from ..units import DB_PER_NEPER, TWO_PI
from .delay import default_max_delay_s, default_weights, estimate_delay
from .guard import g1_g2_guard, repeated_points, select_band
from .noise import scatter_variance
from .order import OrderStep, bic, improvement_p_value
from .result import FitResult, FitWarning, fit_figures
from .structured import PAIR_MAX_FACTOR, ParameterLayout, ResidualKind, StructuredFit, refine_structured
from .uncertainty import model_uncertainty, parameter_covariance
from .vectfit import VectorFitResult, vector_fit

__all__ = ["fit_plant", "select_order", "OrderSelection", "FitMethod", "model_is_stable"]

FitMethod = Literal["structured", "vectfit"]

#: Extra real poles tried next to the 2N poles of N pairs.
_EXTRA_REAL_POLES = (0, 1, 2, 3)
#: Zeros beyond this multiple of f_max are dropped from the seed.
_ZERO_KEEP_FACTOR = 2.0
#: Poles beyond this multiple of f_max (or below f_min / it) are dropped.
_POLE_KEEP_FACTOR = 10.0
#: Relative residual drop required without variances (on top of the F-test).
_MIN_REL_DROP = 0.02
#: A zero pair with |damping| above this is tried as a double real zero.
_DOUBLE_REAL_DAMPING = 0.98
#: Without variances, stop adding modes once the residual rms is below this
#: multiple of the scatter noise estimate.
_NOISE_STOP = 1.2
#: A previous fit with chi2/dof below this (times the noise variance when
#: variances are unknown) passes its delay on without a new joint search.
_GOOD_HINT_CHI2 = 10.0
#: Restarts of a refinement that exhausted its evaluation budget.
_RESTARTS = 2
#: Evaluation budget of each trial refinement while pruning.
_PRUNE_NFEV = 100
#: A pole and a zero closer than this (relative distance of the roots) cancel.
_CANCEL_RTOL = 1e-3
#: A real pole and a real zero within this relative distance cancel (their
#: ratio differs from 1 by at most this much anywhere).
_CANCEL_REAL_RTOL = 0.05


@dataclass(frozen=True)
class _Options:
    t_max: float
    residual: ResidualKind
    method: FitMethod
    max_nfev: int
    alpha: float


@dataclass(frozen=True)
class _Candidate:
    modes: int
    seed: ResonantModel
    vf: VectorFitResult
    fit: StructuredFit | None


def fit_plant(
    g: FrequencyResponse,
    *,
    modes: int | Literal["auto"] = "auto",
    band: tuple[float, float] | None = None,
    method: FitMethod = "structured",
    g1: FrequencyResponse | None = None,
    g2: FrequencyResponse | None = None,
    exclude: ArrayLike | None = None,
    residual: ResidualKind = "log",
    max_modes: int = 10,
    alpha: float = 1e-3,
    max_delay_s: float | None = None,
    guard: bool = True,
    max_iterations: int = 400,
) -> FitResult:
    """Fit the structured plant model of SPEC §3 to ``g``.

    Parameters
    ----------
    g
        Plant response (z de-embedded), with ``variance`` if known.
    modes
        Number of pole pairs, or ``"auto"`` (order selection).
    band
        ``(f_min_hz, f_max_hz)`` to fit, inclusive; None for all points.
    method
        ``"structured"`` (vector fit then nonlinear refinement, with
        uncertainties) or ``"vectfit"`` (the vector fit grouped into the
        structured form, no refinement, no uncertainties).
    g1, g2
        The two plant estimates (eqs. 3.9-3.10) on ``g``'s grid; with
        ``guard`` they drive the low-frequency guard.
    exclude
        Bool mask over ``g``: True drops a point.
    residual
        ``"log"`` or ``"complex"`` residuals of the refinement.
    max_modes
        Upper limit of the automatic order search.
    alpha
        Significance level for adding a mode, and for keeping a doubtful
        real factor or zero pair (one outside the band or with a frequency
        uncertain by more than 20 %).
    max_delay_s
        Upper bound of the delay (default ten periods of the top frequency).
    guard
        Apply the G1/G2 guard when ``g1`` and ``g2`` are given.
    max_iterations
        Function-evaluation budget of each structured refinement (a fit that
        exhausts it is flagged not converged).

    Returns
    -------
    FitResult

    Raises
    ------
    InputError
        Empty band, everything masked, too few points for the order, bad options.

    Warns
    -----
    FitWarning
        Non-convergence, parameters on bounds, chi2/dof far from 1, masked
        points (each also listed in ``FitResult.warnings``).
    """
    if method not in ("structured", "vectfit"):
        raise InputError(f"unknown fit method {method!r}", expected="structured | vectfit")
    if residual not in ("log", "complex"):
        raise InputError(f"unknown residual {residual!r}", expected="log | complex")
    if modes != "auto" and (not isinstance(modes, (int, np.integer)) or isinstance(modes, bool) or modes < 0):
        raise InputError(f"modes must be 'auto' or an integer >= 0, got {modes!r}")
    if max_modes < 0:
        raise InputError(f"max_modes must be >= 0, got {max_modes}")
    notes: list[str] = []
    found: list[str] = []
    work = g
    if g1 is not None and g2 is not None and guard:
        for other, label in ((g1, "G1"), (g2, "G2")):
            if not other.same_grid(g):
                raise InputError(f"{label} is not on the grid of the plant response")
        gr = g1_g2_guard(g1, g2, variance=g.variance)
        if gr.variance is not None:
            work = g.with_(variance=gr.variance)
        exclude = gr.masked if exclude is None else (np.asarray(exclude, bool) | gr.masked)
        if gr.message():
            found.append(gr.message())
    data, keep = select_band(work, band, exclude=exclude)
    found.extend(repeated_points(data))
    zero = np.abs(data.h) == 0
    if zero.any():
        raise InputError(
            f"response is exactly zero at {data.f_hz[np.argmax(zero)]:g} Hz; the fit needs non-zero values "
            "(exclude such points)"
        )
    f_min, f_max = float(data.f_hz[0]), float(data.f_hz[-1])
    if f_max <= f_min:
        raise InputError("the fit band holds a single frequency; need a range")
    t_max = default_max_delay_s(f_max) if max_delay_s is None else float(max_delay_s)
    n_obs = 2 * len(data)
    if max_iterations < 1:
        raise InputError(f"max_iterations must be >= 1, got {max_iterations}")
    opts = _Options(t_max, residual, method, int(max_iterations), float(alpha))
    if modes != "auto" and _params_for(int(modes)) >= n_obs:
        raise InputError(
            f"{len(data)} points are too few for {modes} modes "
            f"(about {_params_for(int(modes))} parameters)"
        )
    known = data.variance is not None
    if known:
        chosen, steps = _select(data, modes, max_modes, alpha, opts, noise_rms=None)
    else:
        # No variances: uniform weights in log-magnitude and phase, the
        # F-test for orders, and the noise level from the data's own
        # point-to-point scatter to stop adding modes once the residual is
        # down at it (SPEC §4 "stop before fitting noise").
        noise_rel = float(np.median(np.sqrt(scatter_variance(data) / 2.0) / np.abs(data.h)))
        chosen, steps = _select(data, modes, max_modes, alpha, opts, noise_rms=noise_rel)
        notes.append(
            "no variances given: noise estimated from the point-to-point scatter "
            f"(second differences, 15-point running median): {DB_PER_NEPER * noise_rel:.3g} dB / "
            f"{np.degrees(noise_rel):.3g} deg rms"
        )
    data_used = data

    if method == "structured":
        sf = chosen.fit
        assert sf is not None
        model = sf.model
        cov = parameter_covariance(sf.jacobian, chi2=sf.chi2, dof=sf.dof, known_variance=sf.known_variance)
        unc = model_uncertainty(sf, cov)
        chi2 = sf.chi2 if known else None
        dof = sf.dof
        converged = sf.converged
        iterations = sf.nfev
        if not sf.converged:
            found.append(f"structured refinement did not converge: {sf.message}")
        if sf.at_bound:
            found.append("parameters on their bounds: " + ", ".join(sf.at_bound))
    else:
        model = chosen.seed
        unc = None
        vf = chosen.vf
        err = vf.response_h(data.f_hz) - data.h
        if known:
            chi2 = float(np.sum(np.abs(err) ** 2 / np.maximum(data.variance / 2.0, 1e-300)))
        else:
            chi2 = None
        dof = n_obs - (2 * vf.n_poles + 2)
        converged = vf.converged
        iterations = vf.iterations
        if not vf.converged:
            found.append(f"vector fitting did not converge in {vf.iterations} iterations")
    model = replace(model, name=g.name or model.name)
    figs = fit_figures(data, model.response(data.f_hz).h, chi2=chi2, dof=dof)
    c = figs["chi2_per_dof"]
    if c is not None and not (0.5 <= c <= 2.0):
        found.append(
            f"chi2/dof = {c:.3g}: the residual is {'above' if c > 1 else 'below'} the stated noise "
            "(model structure or variances suspect)"
        )
    if not model_is_stable(model):  # pragma: no cover - bounds keep poles stable
        found.append("the fitted model has unstable poles")
    for msg in found:
        warnings.warn(msg, FitWarning, stacklevel=2)
    return FitResult(
        model=model,
        uncertainty=unc,
        fit=figs,
        converged=converged,
        iterations=iterations,
        warnings=tuple(found),
        method=method,
        modes=len(model.pole_pairs),
        data=data_used,
        full=g,
        keep=keep,
        g1=g1,
        g2=g2,
        order_steps=tuple(steps),
        residual=residual,
        notes=tuple(notes),
    )


def _select(
    data: FrequencyResponse,
    modes: int | str,
    max_modes: int,
    alpha: float,
    opts: _Options,
    *,
    noise_rms: float | None,
) -> tuple[_Candidate, tuple[OrderStep, ...]]:
    """Automatic or forced order on ``data``; ``noise_rms`` is the per-component
    noise of ``ln h`` when ``data`` has no variances."""
    weights = default_weights(data)
    if modes == "auto":
        limit = min(max_modes, _max_modes_for(len(data)))
        chosen, steps = _auto_order(data, weights, limit, alpha, opts, noise_rms=noise_rms)
        return chosen, tuple(steps)
    return _forced_order(data, weights, int(modes), opts), ()


@dataclass(frozen=True)
class OrderSelection:
    """Result of :func:`select_order`.

    Attributes
    ----------
    modes
        Number of pole pairs chosen.
    steps
        Every candidate tried, with its chi2, dof, p-value and verdict.
    model
        The chosen model (refined for ``method="structured"``, else the
        vector-fit seed).
    fit
        The structured fit of the chosen order, or None for ``"vectfit"``.
    vector_fit
        The vector fit that seeded it.
    noise_rms
        Without variances: the per-component noise of ``ln h`` estimated from
        the scatter (nepers = radians), else None.
    """

    modes: int
    steps: tuple[OrderStep, ...]
    model: ResonantModel
    fit: StructuredFit | None
    vector_fit: VectorFitResult
    noise_rms: float | None


def select_order(
    g: FrequencyResponse,
    *,
    max_modes: int = 10,
    alpha: float = 1e-3,
    residual: ResidualKind = "log",
    method: FitMethod = "structured",
    max_delay_s: float | None = None,
    max_iterations: int = 400,
) -> OrderSelection:
    """Automatic order selection on ``g`` (already band-limited and masked).

    Modes are added while the fit improves significantly (chi-square drop
    against ``chi2(dp)`` with variances, F-test without, level ``alpha``),
    with one order of look-ahead; without variances the search also stops
    once the rms residual is within 1.2 times the noise estimated from the
    data's point-to-point scatter (:func:`stmid.fit.noise.scatter_variance`).
    """
    if max_modes < 0:
        raise InputError(f"max_modes must be >= 0, got {max_modes}")
    t_max = default_max_delay_s(float(g.f_hz[-1])) if max_delay_s is None else float(max_delay_s)
    opts = _Options(t_max, residual, method, int(max_iterations), float(alpha))
    noise = None
    if g.variance is None:
        noise = float(np.median(np.sqrt(scatter_variance(g) / 2.0) / np.abs(g.h)))
    chosen, steps = _select(g, "auto", max_modes, alpha, opts, noise_rms=noise)
    model = chosen.fit.model if chosen.fit is not None else chosen.seed
    return OrderSelection(chosen.modes, steps, model, chosen.fit, chosen.vf, noise)


def model_is_stable(model: ResonantModel) -> bool:
    """All poles in the open left half-plane."""
    return all(p > 0 for p in model.real_poles_hz) and all(p.damping > 0 for p in model.pole_pairs)


def _params_for(modes: int) -> int:
    """Rough parameter count of a model with ``modes`` pole and zero pairs."""
    return 4 * modes + 4


def _max_modes_for(n_points: int) -> int:
    return max(0, (2 * n_points - 8) // 12)


def _count_pairs(model: ResonantModel) -> int:
    return len(model.pole_pairs)


def _seed_from_vf(vf: VectorFitResult, f_min: float, f_max: float) -> ResonantModel | None:
    try:
        m = vf.to_resonant(f_keep_max_hz=_POLE_KEEP_FACTOR * f_max, f_keep_min_hz=f_min / _POLE_KEEP_FACTOR)
    except InputError:
        return None
    real_zeros = [z for z in m.real_zeros_hz if abs(z) <= _ZERO_KEEP_FACTOR * f_max]
    zero_pairs = [p for p in m.zero_pairs if p.hz <= _ZERO_KEEP_FACTOR * f_max]
    pole_pairs = [p for p in m.pole_pairs if p.hz <= PAIR_MAX_FACTOR * f_max]
    real_poles = list(m.real_poles_hz)
    # A pole and a zero closer than _CANCEL_RTOL (relative, in the s-plane)
    # cancel: noise fitted by a doublet, not a mode.
    for pp in list(pole_pairs):
        r = pp.roots_rad_s()[0]
        near = [zp for zp in zero_pairs if abs(zp.roots_rad_s()[0] - r) < _CANCEL_RTOL * abs(r)]
        if near:
            pole_pairs.remove(pp)
            zero_pairs.remove(near[0])
    for p in list(real_poles):
        near = [z for z in real_zeros if abs(z - p) < _CANCEL_REAL_RTOL * abs(p)]
        if near:
            real_poles.remove(p)
            real_zeros.remove(near[0])
    # Far roots dropped above the band act like delay: (1 - s/z) ~ e^{-s/z},
    # 1/(1 - s/p) ~ e^{s/p}; move their first-order phase into the delay.
    f_cut = _ZERO_KEEP_FACTOR * f_max
    zeros = vf.zeros_rad_s()
    far_z = zeros[np.abs(zeros) / TWO_PI > f_cut]
    poles = vf.poles_rad_s
    far_p = poles[
        ((np.abs(poles) / TWO_PI > PAIR_MAX_FACTOR * f_max) & (poles.imag != 0))
        | ((np.abs(poles) / TWO_PI > _POLE_KEEP_FACTOR * f_max) & (poles.imag == 0))
    ]
    delay = m.delay_s + float(np.sum(np.real(1.0 / far_z))) - float(np.sum(np.real(1.0 / far_p)))
    return ResonantModel(
        m.dc_gain, max(delay, 0.0), tuple(real_poles), tuple(real_zeros), tuple(pole_pairs), tuple(zero_pairs)
    )


def _candidate(
    data: FrequencyResponse,
    weights: np.ndarray,
    modes: int,
    opts: _Options,
    *,
    delay_hint_s: float | None,
    hint_is_good: bool = False,
) -> _Candidate | None:
    """Best seed with ``modes`` pole pairs (BIC over 0-3 extra real poles),
    refined if ``method == "structured"``."""
    f_min, f_max = float(data.f_hz[0]), float(data.f_hz[-1])
    n_obs = 2 * len(data)
    known = data.variance is not None
    best: tuple[float, ResonantModel, VectorFitResult] | None = None
    orders = [2 * modes + e for e in _EXTRA_REAL_POLES if 0 < 2 * modes + e and 2 * (2 * modes + e) + 3 < n_obs]
    if not orders:
        return None
    # The delay: from the previous (smaller) refined model when it fits well
    # (hint_is_good), else also jointly with a vector fit at the order with one
    # real pole. A joint search at a high order is flat (extra poles and zeros
    # mimic delay), so the ladder carries the refined delay upwards.
    vfs: list[tuple[int, VectorFitResult]] = []
    delays: list[float] = []
    if delay_hint_s is None or not hint_is_good:
        # joint searches at one and two extra real poles: too low an order
        # biases the delay, too high flattens its minimum
        extras = (1, 2) if delay_hint_s is None or modes <= 1 else (1,)
        for n_delay in sorted({min(orders, key=lambda n: abs(n - (2 * modes + e))) for e in extras}):
            try:
                de = estimate_delay(data, n_poles=n_delay, weights=weights, max_delay_s=opts.t_max, n_grid=11)
            except InputError:
                continue
            delays.append(de.delay_s)
            if de.vector_fit is not None:
                vfs.append((n_delay, de.vector_fit))
    if delay_hint_s is not None:
        delays.append(float(delay_hint_s))
    for delay_s in delays:
        for n in orders:
            if any(k == n and v.delay_s == delay_s for k, v in vfs):
                continue
            try:
                vfs.append((n, vector_fit(data.f_hz, data.h, n_poles=n, weights=weights, delay_s=delay_s)))
            except InputError:
                continue
    for _, vf in vfs:
        seed = _seed_from_vf(vf, f_min, f_max)
        if seed is None or _count_pairs(seed) != modes:
            continue
        # Score the seed itself (what the refinement starts from), with its
        # own parameter count, so that dropped factors count against it.
        err = seed.response(data.f_hz).h - data.h
        chi2 = float(np.sum((weights * np.abs(err)) ** 2)) * (2.0 if known else 1.0)
        n_seed = ParameterLayout.of(seed, f_ref_hz=f_max).size
        score = bic(chi2, n_seed, n_obs, known_variance=known)
        if best is None or score < best[0]:
            best = (score, seed, vf)
    if best is None:
        return None
    _, seed, vf = best
    fit = None
    if opts.method == "structured":
        fit = _prune(data, _refine(data, seed, opts), opts)
    return _Candidate(modes, seed, vf, fit)


def _removal_candidates(fit: StructuredFit, f_min: float, f_max: float) -> list[ResonantModel]:
    """Models with one doubtful factor removed: a real pole/zero or zero pair
    outside the band, or one whose frequency is uncertain by more than 20 %.
    Pole pairs are the order search's business and are never removed here."""
    m = fit.model
    cov = parameter_covariance(fit.jacobian, chi2=fit.chi2, dof=fit.dof, known_variance=fit.known_variance)
    unc = model_uncertainty(fit, cov)

    def doubtful(f_hz: float, sd: float) -> bool:
        return not (f_min <= abs(f_hz) <= f_max) or sd > 0.2 * abs(f_hz)

    out: list[ResonantModel] = []
    for k, (z, sd) in enumerate(zip(m.real_zeros_hz, unc["real_zeros_hz"])):
        if doubtful(z, sd):
            out.append(replace(m, real_zeros_hz=m.real_zeros_hz[:k] + m.real_zeros_hz[k + 1 :]))
    for k, (p, sd) in enumerate(zip(m.real_poles_hz, unc["real_poles_hz"])):
        if doubtful(p, sd):
            out.append(replace(m, real_poles_hz=m.real_poles_hz[:k] + m.real_poles_hz[k + 1 :]))
    for k, (p, sd) in enumerate(zip(m.zero_pairs, unc["zero_pairs"])):
        if doubtful(p.hz, sd["hz"]):
            out.append(replace(m, zero_pairs=m.zero_pairs[:k] + m.zero_pairs[k + 1 :]))
    for k, p in enumerate(m.zero_pairs):
        # A zero pair at |damping| -> 1 is a double real zero (same parameter count).
        if abs(p.damping) >= _DOUBLE_REAL_DAMPING:
            z = math.copysign(p.hz, p.damping)
            out.append(
                replace(m, zero_pairs=m.zero_pairs[:k] + m.zero_pairs[k + 1 :], real_zeros_hz=m.real_zeros_hz + (z, z))
            )
    for i, p in enumerate(m.real_poles_hz):
        for k, z in enumerate(m.real_zeros_hz):
            if abs(z - p) < 0.2 * abs(p):
                out.append(
                    replace(
                        m,
                        real_poles_hz=m.real_poles_hz[:i] + m.real_poles_hz[i + 1 :],
                        real_zeros_hz=m.real_zeros_hz[:k] + m.real_zeros_hz[k + 1 :],
                    )
                )
    return out


def _prune(data: FrequencyResponse, fit: StructuredFit, opts: _Options) -> StructuredFit:
    """Drop doubtful real factors and zero pairs while the fit does not get
    significantly worse (p-value of the chi-square rise >= ``opts.alpha``, the
    order search's level: a doubtful factor must earn its place as a pole
    pair does).

    Trials are short complex-residual refinements (``_PRUNE_NFEV``
    evaluations); the pruned model, if any, is refined fully at the end."""
    f_min, f_max = float(data.f_hz[0]), float(data.f_hz[-1])
    if not _removal_candidates(fit, f_min, f_max):
        return fit

    def quick(m: ResonantModel) -> StructuredFit:
        return refine_structured(
            data, m, residual="complex", max_delay_s=opts.t_max, max_nfev=min(opts.max_nfev, _PRUNE_NFEV)
        )

    cur = quick(fit.model)
    pruned = False
    while True:
        trials = []
        for m in _removal_candidates(cur, f_min, f_max):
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
    return _refine(data, cur.model, opts) if pruned else fit


def _refine(data: FrequencyResponse, seed: ResonantModel, opts: _Options) -> StructuredFit:
    """Refine in complex residuals first (bounded, no phase wrapping, robust
    far from the optimum), then, for ``residual="log"``, polish in log
    residuals from there."""
    first = refine_structured(data, seed, residual="complex", max_delay_s=opts.t_max, max_nfev=opts.max_nfev)
    if opts.residual == "complex":
        return first
    second = refine_structured(data, first.model, residual="log", max_delay_s=opts.t_max, max_nfev=opts.max_nfev)
    # A budget exhausted on a long, curved valley: restart the trust region
    # from where it stopped, at most _RESTARTS times.
    for _ in range(_RESTARTS):
        if second.converged:
            break
        second = refine_structured(data, second.model, residual="log", max_delay_s=opts.t_max, max_nfev=opts.max_nfev)
    if not first.converged and not second.converged:
        return replace(second, converged=False, message=first.message)
    return second


def _score(c: _Candidate, data: FrequencyResponse, weights: np.ndarray) -> tuple[float, int, int]:
    """(chi2, n_params, dof) of a candidate."""
    if c.fit is not None:
        return c.fit.chi2, c.fit.layout.size, c.fit.dof
    vf = c.vf
    err = vf.response_h(data.f_hz) - data.h
    known = data.variance is not None
    chi2 = float(np.sum((weights * np.abs(err)) ** 2)) * (2.0 if known else 1.0)
    n_par = 2 * vf.n_poles + 2
    return chi2, n_par, 2 * len(data) - n_par


def _rms_of(c: _Candidate) -> float:
    """rms of the log residual per component (nepers / radians), unweighted fits."""
    if c.fit is not None:
        return math.sqrt(c.fit.chi2 / max(c.fit.jacobian.shape[0], 1))
    return c.vf.rms_rel / math.sqrt(2.0)


def _delay_of(c: _Candidate) -> float:
    """Best delay estimate a candidate offers (refined if available)."""
    return c.fit.model.delay_s if c.fit is not None else c.seed.delay_s


def _forced_order(
    data: FrequencyResponse,
    weights: np.ndarray,
    modes: int,
    opts: _Options,
) -> _Candidate:
    """Exactly ``modes`` pole pairs; smaller orders are fitted first only to
    carry their refined delay upwards (see :func:`_candidate`)."""
    hint: float | None = None
    last: _Candidate | None = None
    for n_modes in range(min(1, modes), modes + 1):
        cand = _candidate(data, weights, n_modes, opts, delay_hint_s=hint)
        if cand is not None:
            hint, last = _delay_of(cand), cand
        elif n_modes == modes:
            last = None
    if last is None or len(last.seed.pole_pairs) != modes:
        f_min, f_max = float(data.f_hz[0]), float(data.f_hz[-1])
        raise InputError(
            f"no vector fit of the data has {modes} resonant pole pairs in "
            f"{f_min:g}-{f_max:g} Hz; try fewer modes or a wider band"
        )
    return last


def _auto_order(
    data: FrequencyResponse,
    weights: np.ndarray,
    limit: int,
    alpha: float,
    opts: _Options,
    *,
    noise_rms: float | None = None,
) -> tuple[_Candidate, list[OrderStep]]:
    """Add modes while the improvement is significant (one order look-ahead)."""
    known = data.variance is not None
    steps: list[OrderStep] = []
    best: _Candidate | None = None
    best_score: tuple[float, int, int] | None = None
    misses = 0
    for n_modes in range(0, limit + 1):
        hint = None if best is None else _delay_of(best)
        good = best_score is not None and best_score[0] / max(best_score[2], 1) < _GOOD_HINT_CHI2 * (
            1.0 if known else (noise_rms or 0.0) ** 2
        )
        cand = _candidate(data, weights, n_modes, opts, delay_hint_s=hint, hint_is_good=good)
        if cand is None:
            # no vector fit gave a seed with this many in-band pole pairs
            steps.append(OrderStep(n_modes, 0, math.inf, 0, None, False))
            misses += 1
            if best is not None and misses >= 2:
                break
            continue
        chi2, n_par, dof = _score(cand, data, weights)
        if best is None or best_score is None:
            best, best_score = cand, (chi2, n_par, dof)
            steps.append(OrderStep(n_modes, n_par, chi2, dof, None, True))
            continue
        p = improvement_p_value(
            best_score[0], best_score[1], chi2, n_par, dof_large=dof, known_variance=known
        )
        rel_drop = (best_score[0] - chi2) / max(best_score[0], 1e-300)
        ok = p < alpha and (known or rel_drop >= _MIN_REL_DROP)
        steps.append(OrderStep(n_modes, n_par, chi2, dof, p, ok))
        if ok:
            best, best_score = cand, (chi2, n_par, dof)
            misses = 0
        else:
            misses += 1
            if misses >= 2:
                break
        if known and best_score[0] / max(best_score[2], 1) < 1.0 and misses >= 1:
            break
        if noise_rms is not None and ok and _rms_of(best) <= _NOISE_STOP * noise_rms:
            break
    if best is None:
        raise InputError(
            f"no model could be fitted to the {len(data)} points "
            f"({data.f_hz[0]:g}-{data.f_hz[-1]:g} Hz)"
        )
    return best, steps
