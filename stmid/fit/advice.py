"""What a fit report says about its own reliability.

* :func:`variance_kind` / :func:`variance_statement`: where the variances that
  weight the fit came from — measured (coherence, variance columns),
  estimated from the data (the pipeline's ``variance_source``), or none (then
  the residual sum is an RSS, not a chi-square, and carries no p-values).
* :func:`figures_text`: band, rms residual and chi2/dof as report text.
* :func:`noise_warning`: an rms residual more than :data:`NOISE_FACTOR` times
  the estimated noise says the model does not follow the data.
* :func:`advice_for`: what to try next after a warning (``--band``,
  ``--modes``, ``--integrators``).
* :func:`refused_better_order`: an order the search refused although it fitted
  better, and why (said beside a residual above the noise).
* :func:`summary_warnings`: the warnings of a result, each once, with those
  derived from its covariance, bounds, noise level and order search, each with
  its advice.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, Literal

from ..numfmt import format_value
from ..units import DB_PER_NEPER

if TYPE_CHECKING:  # pragma: no cover
    from .result import FitResult

__all__ = [
    "VarianceKind",
    "variance_kind",
    "variance_statement",
    "figures_text",
    "noise_warning",
    "advice_for",
    "summary_warnings",
    "refused_better_order",
    "NOISE_FACTOR",
]

VarianceKind = Literal["measured", "estimated", "none"]

#: What the warnings that the residual is above the noise say (the pipeline's
#: chi2/dof one and :func:`noise_warning`'s), as the advice and the order
#: search's note look for it.
_ABOVE_NOISE = ("above the estimated noise", "above the stated noise")

#: rms residual / estimated noise above which the residual is a warning.
NOISE_FACTOR = 3.0

_ADVICE: tuple[tuple[tuple[str, ...], str], ...] = (
    (
        ("did not converge", "not converged"),
        (
            "try a band that holds the resonances and leaves out the drifting or noisy ends "
            "(--band FMIN:FMAX), a fixed, smaller order (--modes N), or --integrators K when the "
            "low-frequency end falls at -20*K dB/decade with a phase near -90*K deg"
        ),
    ),
    (
        ("on their bound", "on bound", "on a bound"),
        (
            "a damping on its lower bound is a pair the points do not resolve: try fewer modes "
            "(--modes N) or a band that holds the resonance (--band FMIN:FMAX); a real pole or gain "
            "driven to the edge of its range at the low end usually means integrators (--integrators K)"
        ),
    ),
    (
        ("not determined by the data",),
        (
            "the data cannot tell these parameters apart or do not see them: fit fewer modes "
            "(--modes N) or a band that covers the feature (--band FMIN:FMAX)"
        ),
    ),
    (
        ("order search refused",),
        (
            "the reason says which rule turned the pair down; most often the points do not resolve it "
            "(it sits between two points or beyond an edge of the band, where the data cannot show its "
            "damping) and the fit uses it to bend the response; if fit.png shows a resonance there, "
            "measure it with a denser or wider sweep; --modes N takes that order anyway, "
            "--band FMIN:FMAX leaves the region out"
        ),
    ),
    (
        _ABOVE_NOISE,
        (
            "the model does not follow the data: look at fit.png for the frequencies where the "
            "residual is large; try more modes (--modes N), a narrower band (--band FMIN:FMAX) or "
            "--integrators K for a loop with integrators"
        ),
    ),
)


def variance_kind(result: FitResult) -> VarianceKind:
    """``"none"`` without variances, ``"estimated"`` when the pipeline says it
    estimated them from the data (``variance_source`` mentions "estimated"),
    else ``"measured"``."""
    if result.data.variance is None:
        return "none"
    return "estimated" if "estimated" in result.variance_source.lower() else "measured"


def variance_statement(result: FitResult) -> str:
    """Where the variances came from and what chi2 and the ± values rest on,
    to follow ``"variances: "``."""
    kind = variance_kind(result)
    if kind == "none":
        return (
            "none; residuals unweighted (log-magnitude in nepers and phase in radians), "
            "the order search compares residual sums of squares (RSS), and the ± values are scaled "
            "by RSS/dof"
        )
    source = result.variance_source or "given with the data"
    if kind == "estimated":
        return f"{source}; chi2, its p-values and the ± values rest on this estimated noise"
    return f"{source}; chi2 and the ± values rest on them"


def figures_text(result: FitResult) -> tuple[str, str, str]:
    """The fit band, the rms residual and chi2/dof as report text:
    ``("10 Hz - 20 kHz", "0.0695 dB, 0.604 deg", "1.194")``; chi2/dof is
    ``n/a (no variances)`` without variances and says so when it is against
    estimated noise."""
    fig = result.fit
    band = f"{format_value(fig['f_min_hz'], 'Hz')} - {format_value(fig['f_max_hz'], 'Hz')}"
    rms = f"{format_value(fig['rms_db'], 'dB', digits=3)}, {format_value(fig['rms_deg'], 'deg', digits=3)}"
    c = fig["chi2_per_dof"]
    chi = "n/a (no variances)" if c is None else f"{c:.3f}"
    if c is not None and variance_kind(result) == "estimated":
        chi += " (against the estimated noise)"
    return band, rms, chi


def noise_warning(rms_db: float, rms_deg: float, noise_rms: float | None) -> str | None:
    """Warning when the rms residual per component (nepers/radians, the mean
    of the magnitude and phase parts) exceeds :data:`NOISE_FACTOR` times the
    estimated relative noise ``noise_rms`` (nepers per component); else None."""
    if noise_rms is None or not (math.isfinite(noise_rms) and noise_rms > 0):
        return None
    rms_np = math.sqrt(((rms_db / DB_PER_NEPER) ** 2 + math.radians(rms_deg) ** 2) / 2.0)
    ratio = rms_np / noise_rms
    if ratio <= NOISE_FACTOR:
        return None
    return (
        f"rms residual {format_value(rms_db, 'dB', digits=3)} / {format_value(rms_deg, 'deg', digits=3)} is "
        f"{ratio:.3g}x the estimated noise ({format_value(DB_PER_NEPER * noise_rms, 'dB', digits=2)} / "
        f"{format_value(math.degrees(noise_rms), 'deg', digits=2)} rms): the residual is far above the "
        "estimated noise"
    )


def refused_better_order(result: FitResult) -> str | None:
    """The order the search refused although it fitted significantly better
    than the chosen one (a pair the admissibility rules turn down, see
    :func:`stmid.fit.support.inadmissible`), as a warning naming it and why;
    None when there is none. Said beside a warning that the residual is above
    the noise: then it answers why the search did not go on."""
    chosen = [s for s in result.order_steps if s.accepted and s.modes == result.modes]
    refused = [s for s in result.order_steps if not s.accepted and s.note and math.isfinite(s.chi2)]
    if not chosen or not refused:
        return None
    best = min(refused, key=lambda s: s.chi2)
    if not best.chi2 < chosen[0].chi2:
        return None
    return (
        f"the order search refused {best.modes} modes, which fit better (chi2 {best.chi2:.4g} against "
        f"{chosen[0].chi2:.4g} with {result.modes}): {best.note}"
    )


def advice_for(warning: str) -> str | None:
    """What to try next after ``warning`` (None when there is nothing to add)."""
    text = warning.lower()
    for keys, advice in _ADVICE:
        if any(k in text for k in keys):
            return advice
    return None


def summary_warnings(result: FitResult) -> list[tuple[str, str | None]]:
    """The result's warnings, each once and in order, followed by those its
    fields imply and the pipeline did not list (not converged, undetermined
    parameters, parameters on bounds, residual far above the estimated noise,
    and beside any residual above the noise a better order the search
    refused); each with :func:`advice_for`."""
    found = list(result.warnings)
    text = " ".join(found).lower()
    if not result.converged and "converge" not in text:
        found.append(f"the fit did not converge (NOT CONVERGED after {result.iterations} iterations)")
    cov = result.covariance
    if cov is not None and cov.undetermined and "not determined by the data" not in text:
        found.append("parameters not determined by the data (infinite standard deviation): " + ", ".join(cov.undetermined))
    if result.at_bound and "bound" not in text:
        found.append("parameters on their bounds: " + ", ".join(result.at_bound))
    noisy = noise_warning(result.rms_db, result.rms_deg, result.noise_rms)
    if noisy is not None and _ABOVE_NOISE[0] not in text:
        found.append(noisy)
    if noisy is not None or any(key in text for key in _ABOVE_NOISE):
        refused = refused_better_order(result)
        if refused is not None:
            found.append(refused)
    out: list[tuple[str, str | None]] = []
    seen: set[str] = set()
    for w in found:
        key = " ".join(w.split())
        if key in seen:
            continue
        seen.add(key)
        out.append((w, advice_for(w)))
    return out
