"""`fit_plant`: from a measured plant response to a structured model (SPEC §4).

Steps, each a function of its own module:

1. band selection and masking, the G1/G2 low-frequency guard and copied rows
   (:mod:`stmid.fit.guard`);
2. the noise: the variances the data carry, else variances estimated from
   the data themselves (local polynomial / rational method,
   :func:`stmid.noise.local_noise`), so that weights, chi2/dof and the order
   tests mean the same on a bare analyzer export as on a campaign with
   coherence;
3. poles at the origin, when the low-frequency end shows them
   (:mod:`stmid.fit.integrators`), taken out of the data;
4. the order search (:mod:`stmid.fit.search`): for each number of pole
   pairs a vector-fit seed (:mod:`stmid.fit.seed`), refined and pruned
   (:mod:`stmid.fit.prune`); pairs are added while the fit improves
   significantly and every pair has support in the data
   (:mod:`stmid.fit.support`); ``modes=N`` forces N; above
   :data:`SEARCH_POINTS` points the search runs on a thinned grid; the chosen
   model is then refined with the full budget on every point, and a real pole
   left on its lower bound far below the band is tried as one more integrator;
5. uncertainty from the Jacobian (:mod:`stmid.fit.uncertainty`);
6. checks that become :class:`~stmid.fit.FitWarning` s and
   ``FitResult.warnings``: non-convergence, parameters on bounds, a residual
   far from the noise, points masked by the guard.
"""

from __future__ import annotations

import warnings
from collections.abc import Callable
from dataclasses import dataclass, replace
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike

from ..errors import FitError, InputError
from ..frd import FrequencyResponse
from ..model import MAX_INTEGRATORS, ResonantModel
from ..noise import NoiseEstimate, clip_relative_variance, local_noise
from ..threads import single_blas_thread
from ..units import TWO_PI
from ..validate import is_integer
from .advice import advice_for
from .delay import default_weights
from .guard import (
    g1_g2_guard,
    isolated_outliers,
    repeated_indices,
    repeated_points,
    select_band,
)
from .integrators import detect_integrators, remove_integrators
from .options import FitMethod, FitOptions
from .prune import refine
from .result import FitResult, FitWarning, fit_figures
from .search import Candidate, OrderSelection, auto_order, forced_order, max_modes_for
from .seed import seed_chi2
from .structured import ParameterLayout, ResidualKind
from .support import edge_pairs, unsupported_pairs
from .uncertainty import bound_parameters, fit_covariance, model_uncertainty

__all__ = ["fit_plant", "select_order", "OrderSelection", "FitMethod", "model_is_stable"]

#: Most pole pairs a forced order may ask for (the ladder fits every order below).
MAX_FORCED_MODES = 20
#: A real pole below f_min / this is a candidate integrator (its bound is
#: f_min / structured.REAL_MIN_DIVISOR = f_min / 100).
LOW_POLE_FACTOR = 50.0
#: chi2 rise allowed when a parameter fewer fits (the 95 % point of chi2(1) is 3.84).
CHI2_ONE_FEWER = 3.84
#: Above this many points the order search runs on an evenly thinned subset
#: (the chosen model is then refined on every point).
SEARCH_POINTS = 2000
#: A residual rms above this multiple of the noise is warned about.
RMS_NOISE_WARN = 3.0
#: chi2/dof outside this range is warned about (model structure or variances suspect).
CHI2_DOF_RANGE = (0.5, 2.0)
#: Estimated variances are floored at this fraction of the median relative
#: noise: an export whose scatter is far below its typical one at some points
#: (a Bode 100 at low frequencies: 5e-6 relative, -106 dB) is smooth there
#: because its errors are systematic (calibration, drift), not because it is
#: that accurate; unfloored, those points alone decide the fit.
ESTIMATE_FLOOR = 0.5


@dataclass(frozen=True)
class _Noise:
    """Where the weights of the fit come from."""

    source: str
    estimate: NoiseEstimate | None
    rel_rms: float | None
    #: the covariance takes the variances' scale from the residual (variances
    #: estimated here from the data give the weights' shape only)
    scaled: bool = False
    #: the variances are estimates (here, by the campaign's division, or a
    #: relative coherence scaled to the data's noise): the report says chi2 and
    #: the +- values rest on an estimate
    estimated: bool = False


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
    integrators: int | Literal["auto"] = "auto",
    progress: Callable[[float], None] | None = None,
) -> FitResult:
    """Fit the structured plant model of SPEC §3 to ``g``.

    Parameters
    ----------
    g
        Plant response (z de-embedded), with ``variance`` if known; without,
        the variance is estimated from the data (:func:`stmid.noise.local_noise`).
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
        real factor or zero pair.
    max_delay_s
        Upper bound of the delay (default ten periods of the top frequency).
    guard
        Apply the G1/G2 guard when ``g1`` and ``g2`` are given.
    max_iterations
        Function-evaluation budget of each structured refinement (a fit that
        exhausts it is flagged not converged).
    integrators
        Poles at the origin: ``"auto"`` (from the low-frequency end,
        :func:`stmid.fit.integrators.detect_integrators`) or a count 0-4.
    progress
        Called with the fraction done (0-1) as the order search goes on, e.g.
        :func:`stmid.cli.progress.progress_printer`.

    Returns
    -------
    FitResult

    Raises
    ------
    InputError
        Empty band, everything masked, too few points for the order, bad options.
    FitError
        A numerical failure the fit could not work around.

    Warns
    -----
    FitWarning
        Non-convergence, parameters on bounds, a residual far from the noise,
        masked points (each also listed in ``FitResult.warnings``).
    """
    with single_blas_thread():
        return _fit_plant(
            g, modes=modes, band=band, method=method, g1=g1, g2=g2, exclude=exclude, residual=residual,
            max_modes=max_modes, alpha=alpha, max_delay_s=max_delay_s, guard=guard,
            max_iterations=max_iterations, integrators=integrators, progress=progress,
        )


def _fit_plant(g, *, modes, band, method, g1, g2, exclude, residual, max_modes, alpha, max_delay_s, guard,
               max_iterations, integrators, progress) -> FitResult:
    for label, fr in (("g", g), ("g1", g1), ("g2", g2)):
        if fr is not None and not isinstance(fr, FrequencyResponse):
            raise InputError(f"{label} must be a FrequencyResponse, got {type(fr).__name__}",
                             expected="stmid.FrequencyResponse(f_hz, h), or read_frf(path)")
    if not 0 < alpha < 1:
        raise InputError(f"alpha must be a level in (0, 1), got {alpha!r}")
    _check_options(method, residual, modes, max_modes, max_iterations, integrators)
    data, keep, found = _prepare(g, band=band, g1=g1, g2=g2, exclude=exclude, guard=guard)
    opts = FitOptions.for_band(data.f_hz[-1], max_delay_s, residual, method, max_iterations, alpha)
    if modes != "auto" and 4 * int(modes) + 4 >= 2 * len(data):
        raise InputError(f"{len(data)} points are too few for {modes} modes (about {4 * int(modes) + 4} parameters)")
    if modes != "auto" and int(modes) > MAX_FORCED_MODES:
        raise InputError(
            f"modes = {modes} is more than {MAX_FORCED_MODES} pole pairs: a forced order fits every order up to it; "
            "fit a band at a time (--band) for more"
        )
    data, noise = _with_noise(data)
    evidence = detect_integrators(data) if integrators == "auto" else None
    n_int = evidence.count if evidence is not None else int(integrators)
    work = remove_integrators(data, n_int)
    notes = []
    if evidence is not None and evidence.count:
        notes.append(evidence.describe())
    if evidence is None:
        # a forced count the low-frequency end contradicts: the fit cancels the
        # extra integrators with zeros on their bound (Pyadkin with 4: three real
        # zeros at f_min/100, C of the wrong sign)
        seen = detect_integrators(data)
        if seen.count != n_int:
            found.append(
                f"integrators = {n_int} was asked, but the low-frequency end shows {seen.count} "
                f"(slope {seen.slope_db_per_decade:.1f} dB/decade, phase {seen.phase_deg:.0f} deg): the fit may "
                "cancel the difference with zeros or poles on their bounds"
            )
    search, stride = _search_points(work)
    if progress is not None:
        progress(0.0)  # the input is valid: the search starts (and may compile the vector fit first)
    if stride > 1:
        notes.append(f"order search on every {stride}th point ({len(search)} of {len(work)}); the chosen model "
                     "refined on all of them")
    try:
        if modes == "auto":
            chosen, steps = auto_order(search, min(max_modes, max_modes_for(len(search))), opts, progress)
        else:
            chosen, steps = forced_order(search, int(modes), opts, progress), []
        if chosen.fit is not None:
            # the search refines with a short budget, on a thinned grid above
            # SEARCH_POINTS: the chosen model gets the full one on every point
            chosen = replace(chosen, fit=refine(work, chosen.fit.model, opts))
            if integrators == "auto":
                chosen, n_int, work = _low_pole_as_integrator(data, chosen, n_int, work, opts, notes)
    except (np.linalg.LinAlgError, FloatingPointError, ValueError) as exc:
        if isinstance(exc, InputError):
            raise
        raise FitError(f"the fit failed numerically ({exc}); {advice_for('not converged')}") from None
    if progress is not None:
        progress(1.0)
    return _result(g, data, keep, chosen, steps, n_int, noise, opts, notes, found, g1=g1, g2=g2)


def _low_pole_as_integrator(data, chosen: Candidate, n_int: int, work, opts: FitOptions, notes: list[str]):
    """A real pole driven to its lower bound (far below the band) acts there
    as one more integrator, ``1/(1 + s/w_p) ~ w_p/s``, and leaves C
    undetermined: refit with it as an integrator (C times ``w_p``) and keep
    that when it fits no worse than chance allows (one parameter fewer)."""
    sf = chosen.fit
    f_low = float(data.f_hz[0]) / LOW_POLE_FACTOR
    low = [p for p in sf.model.real_poles_hz if p <= f_low]
    if not low or n_int >= MAX_INTEGRATORS:
        return chosen, n_int, work
    pole = min(low)
    poles = list(sf.model.real_poles_hz)
    poles.remove(pole)
    start = replace(sf.model, dc_gain=sf.model.dc_gain * TWO_PI * pole, real_poles_hz=tuple(poles))
    work_up = remove_integrators(data, n_int + 1)
    trial = refine(work_up, start, opts)
    if trial.chi2 > sf.chi2 + CHI2_ONE_FEWER:
        return chosen, n_int, work
    notes.append(f"a real pole at {pole:.3g} Hz (on its lower bound, far below the band) taken as integrator {n_int + 1}")
    return replace(chosen, fit=trial), n_int + 1, work_up


def _search_points(data: FrequencyResponse) -> tuple[FrequencyResponse, int]:
    """Every ``stride``-th point (and the last) when ``data`` has more than
    :data:`SEARCH_POINTS`: the order search costs in proportion to the points,
    and the grid's density pattern (zoom windows) is kept."""
    stride = max(1, -(-len(data) // SEARCH_POINTS))
    if stride == 1:
        return data, 1
    keep = np.zeros(len(data), bool)
    keep[::stride] = True
    keep[-1] = True
    return data.select(keep), stride


def _check_options(method, residual, modes, max_modes, max_iterations, integrators) -> None:
    if method not in ("structured", "vectfit"):
        raise InputError(f"unknown fit method {method!r}", expected="structured | vectfit")
    if residual not in ("log", "complex"):
        raise InputError(f"unknown residual {residual!r}", expected="log | complex")
    if modes != "auto" and (not is_integer(modes) or modes < 0):
        raise InputError(f"modes must be 'auto' or an integer >= 0, got {modes!r}")
    if max_modes < 0:
        raise InputError(f"max_modes must be >= 0, got {max_modes}")
    if max_iterations < 1:
        raise InputError(f"max_iterations must be >= 1, got {max_iterations}")
    if integrators != "auto" and (
        not is_integer(integrators) or not 0 <= integrators <= MAX_INTEGRATORS
    ):
        raise InputError(f"integrators must be 'auto' or an integer 0-{MAX_INTEGRATORS}, got {integrators!r}")


def _prepare(g, *, band, g1, g2, exclude, guard) -> tuple[FrequencyResponse, np.ndarray, list[str]]:
    """Guard, band and mask: the points to fit, their mask over ``g`` and the
    warnings found on the way."""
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
    copies = [k for k, _ in repeated_indices(data)]
    if copies:
        found.extend(repeated_points(data, dropped=True))
        keep_idx = np.flatnonzero(keep)
        keep = keep.copy()
        keep[keep_idx[copies]] = False
        data = data.select(np.isin(np.arange(len(data)), copies, invert=True))
    zero = np.abs(data.h) == 0
    if zero.any():
        raise InputError(
            f"response is exactly zero at {data.f_hz[np.argmax(zero)]:g} Hz; the fit needs non-zero values "
            "(exclude such points)"
        )
    if data.f_hz[-1] <= data.f_hz[0]:
        raise InputError("the fit band holds a single frequency; need a range")
    return data, keep, found


def _with_noise(data: FrequencyResponse) -> tuple[FrequencyResponse, _Noise]:
    """The data with the variances the fit weights by, and where they came from."""
    if data.variance is not None:
        # a campaign's G says where its variances came from (stmid.loop.Campaign.plant)
        kind = data.meta.get("variance_kind", "measured")
        if kind == "estimated":
            # weights with their absolute size, as measured ones (the Monte Carlo of
            # tests/test_fit_campaigns.py holds the stated sigmas to the spread)
            return data, _Noise(f"estimated from the data by the campaign's division: {data.meta['variance_source']}",
                                None, None, estimated=True)
        if kind == "relative":
            # the coherence's shape, the scale of the data's own noise estimate (the
            # chi-square tests of the order search need one: at 8 averages taken as 1
            # the variances were 8x too large, chi2/dof 0.15)
            try:
                est = local_noise(data.with_(variance=None))
            except InputError:
                return data, _Noise("relative (from the coherence, averages not declared): their shape weights the "
                                    "fit, their scale is estimated from the residual", None, None, scaled=True,
                                    estimated=True)
            scale = float(np.median(est.variance / np.maximum(data.variance, 1e-300)))
            return data.with_(variance=data.variance * scale), _Noise(
                f"relative (from the coherence, averages not declared), scaled by {scale:.3g} to the data's own noise, "
                f"{est.describe()}", None, None, estimated=True)  # rms against the median noise:
            # not for a band whose noise the coherence says varies (chi2/dof is the check)
        return data, _Noise("given with the data (measured, or from the coherence)", None, None)
    try:
        est = local_noise(data)
    except InputError:
        return data, _Noise(
            "none: too few points to estimate them from the data; uniform weights, F-test for the order",
            None,
            None,
        )
    rel = est.relative_rms(data)
    var = clip_relative_variance(data.h, est.variance, lo=ESTIMATE_FLOOR)
    n_floor = int(np.count_nonzero(var > est.variance))
    source = f"{est.describe()}: median {20 / np.log(10) * rel:.3g} dB / {np.degrees(rel):.3g} deg rms"
    if n_floor:
        source += f"; {n_floor} point(s) raised to {ESTIMATE_FLOOR:g}x that (their smoothness is systematic, not accuracy)"
    return data.with_(variance=var), _Noise(source, est, rel, scaled=True, estimated=True)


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
    """Automatic order selection on ``g`` (already band-limited and masked),
    as :func:`fit_plant` does it (:mod:`stmid.fit.search`); without variances
    they are estimated from the data first."""
    if max_modes < 0:
        raise InputError(f"max_modes must be >= 0, got {max_modes}")
    opts = FitOptions.for_band(g.f_hz[-1], max_delay_s, residual, method, max_iterations, alpha)
    data, noise = _with_noise(g)
    with single_blas_thread():
        chosen, steps = auto_order(data, min(max_modes, max_modes_for(len(data))), opts)
    vf = chosen.seed.vector_fit
    return OrderSelection(chosen.modes, tuple(steps), chosen.model, chosen.fit, vf, noise.rel_rms)


def model_is_stable(model: ResonantModel) -> bool:
    """All poles in the open left half-plane (integrators aside: they sit at
    the origin by construction)."""
    return not model.rhp_poles_hz and all(p.damping != 0 for p in model.pole_pairs)


def _result(
    g: FrequencyResponse,
    data: FrequencyResponse,
    keep: np.ndarray,
    chosen: Candidate,
    steps: list,
    n_int: int,
    noise: _Noise,
    opts: FitOptions,
    notes: list[str],
    found: list[str],
    *,
    g1: FrequencyResponse | None,
    g2: FrequencyResponse | None,
) -> FitResult:
    """Assemble the :class:`FitResult`: uncertainty, figures and warnings."""
    known = data.variance is not None
    n_obs = 2 * len(data)
    if opts.method == "structured":
        sf = chosen.fit
        assert sf is not None
        with warnings.catch_warnings(record=True) as undetermined:
            warnings.simplefilter("always", FitWarning)
            # estimated variances give the weights' shape; their scale comes
            # from the residual (chi2/dof), as for unknown variances
            cov = fit_covariance(replace(sf, known_variance=False) if noise.scaled else sf)
        found.extend(str(w.message) for w in undetermined)
        unc = model_uncertainty(sf, cov)
        at_bound = bound_parameters(sf)
        chi2, dof, converged, iterations = (sf.chi2 if known else None), sf.dof, sf.converged, sf.nfev
        if not sf.converged:
            found.append(f"structured refinement did not converge: {sf.message}")
        if at_bound:
            found.append("parameters on their bounds: " + ", ".join(at_bound))
    else:
        unc, cov, at_bound = None, None, ()
        vf = chosen.seed.vector_fit
        # the figures of the model that is returned, the vector fit grouped into
        # resonant factors (SPEC §4), not of the vector fit's own rational function
        # (the order search's score): e.g. 1.53 per dof against 1.19 on data/pyadkin
        seed_model = replace(chosen.seed.model, integrators=n_int)  # fitted with the integrators divided out
        chi2 = seed_chi2(seed_model, data, default_weights(data)) if known else None
        dof = n_obs - ParameterLayout.of(seed_model, f_ref_hz=float(data.f_hz[0])).size
        converged, iterations = vf.converged, vf.iterations
        if not vf.converged:
            found.append(f"vector fitting did not converge in {vf.iterations} iterations")
    model = replace(chosen.model, integrators=n_int, name=g.name or chosen.model.name)
    model_h = model.response(data.f_hz).h
    figs = fit_figures(data, model_h, chi2=chi2, dof=dof)
    found.extend(_residual_warnings(figs, noise))
    poles, zeros = unsupported_pairs(model, data)
    if poles or zeros:
        where = [f"{model.pole_pairs[k].hz:.4g} Hz (pole)" for k in poles]
        where += [f"{model.zero_pairs[k].hz:.4g} Hz (zero)" for k in zeros]
        found.append("pair(s) without support in the data (between grid points): " + ", ".join(where))
    far = isolated_outliers(model_h, data)
    if far:
        shown = ", ".join(f"{f:.6g} Hz ({z:.3g} sigma; neighbours {nb:.2g})" for f, z, nb in far[:3])
        more = f" and {len(far) - 3} more" if len(far) > 3 else ""
        found.append(
            f"isolated point(s) far off the model while their neighbours are not: {shown}{more}: a glitch in the "
            "data or a feature narrower than the grid; one such point can change the chosen order (--band, or "
            "fit_plant(exclude=...), leaves it out)"
        )
    edge = edge_pairs(model, data)
    if edge:
        found.append(
            f"{', '.join(edge)}: at an edge of the band, fewer than two points in the half-power band; frequency "
            "and damping rest on the edge points (a first or last point off the others moves them; --band can "
            "leave the edge out)"
        )
    if not model_is_stable(model):  # pragma: no cover - bounds keep poles stable
        found.append("the fitted model has unstable poles")
    found = list(dict.fromkeys(found))
    for msg in found:
        warnings.warn(msg, FitWarning, stacklevel=3)
    return FitResult(
        model=model,
        uncertainty=unc,
        fit=figs,
        converged=converged,
        iterations=iterations,
        warnings=tuple(found),
        method=opts.method,
        modes=len(model.pole_pairs),
        data=data,
        full=g,
        keep=keep,
        g1=g1,
        g2=g2,
        order_steps=tuple(steps),
        residual=opts.residual,
        notes=tuple(notes),
        covariance=cov,
        at_bound=at_bound,
        variance_source=noise.source,
        noise_rms=noise.rel_rms,
    )


def _residual_warnings(figs: dict, noise: _Noise) -> list[str]:
    """chi2/dof far from 1 against the stated or estimated noise."""
    c = figs["chi2_per_dof"]
    if c is None:
        return []
    what = "estimated" if noise.estimated else "stated"
    lo, hi = CHI2_DOF_RANGE
    if c > RMS_NOISE_WARN**2:
        return [
            f"the residual rms is {np.sqrt(c):.3g}x the {what} noise (chi2/dof = {c:.3g}): the residual is far "
            f"above the {what} noise, the model does not represent the data at their noise level"
        ]
    if not lo <= c <= hi:
        return [
            f"chi2/dof = {c:.3g}: the residual is {'above' if c > 1 else 'below'} the {what} noise "
            "(model structure or variances suspect)"
        ]
    return []
