"""Band selection, masking and the low-frequency guard (SPEC §3, §4).

Below ~40 Hz an unstable tip makes ``|G|`` wander (1.8 dB variance after a
crash against 0.02 dB before, seed Fig. 3.8). The two plant estimates of the
joint input-output division, ``G1 = u2y/u2w`` and ``G2 = r2y/r2w`` (eqs.
3.9-3.10), then disagree far beyond their variance. :func:`g1_g2_guard`
measures the disagreement per point,

.. math::

    z_k = \\frac{|G_{1,k} - G_{2,k}|^2}{\\operatorname{var}_{1,k} + \\operatorname{var}_{2,k}}

(mean 1 when both are unbiased; ``P(z > t) = e^{-t}`` for circular Gaussian
noise), or with no variances the relative disagreement
``|G1 - G2| / |(G1 + G2)/2|`` against ``rel_tol``. Every low-frequency point up to the
highest frequency below ``search_max_hz`` where a 5-point running median of
the statistic exceeds the threshold is masked; isolated disagreeing points
above it are down-weighted by inflating their variance to ``|G1 - G2|^2 / 4``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..errors import GridError, InputError
from ..frd import FrequencyResponse
from ..running import running_median

__all__ = ["GuardResult", "g1_g2_guard", "repeated_points", "select_band"]


@dataclass(frozen=True)
class GuardResult:
    """Outcome of :func:`g1_g2_guard` on the grid of G1/G2.

    Attributes
    ----------
    masked
        Points dropped (all at or below ``cutoff_hz``), bool shape (N,).
    downweighted
        Isolated disagreeing points above the cutoff, bool shape (N,).
    variance
        Variance to use for the fit (inflated at ``downweighted`` points), or
        None when G1/G2 have no variances.
    cutoff_hz
        Highest masked frequency in Hz, or None if nothing was masked.
    statistic
        Per-point disagreement statistic (see module docstring).
    threshold
        Threshold the statistic was compared with.
    """

    masked: NDArray[np.bool_]
    downweighted: NDArray[np.bool_]
    variance: NDArray[np.float64] | None
    cutoff_hz: float | None
    statistic: NDArray[np.float64]
    threshold: float

    def message(self) -> str | None:
        """One-line report, or None if the guard changed nothing."""
        parts = []
        if self.cutoff_hz is not None:
            parts.append(
                f"G1 and G2 disagree beyond their variance up to {self.cutoff_hz:.4g} Hz "
                f"(unstable-tip wander?): {int(self.masked.sum())} points at or below it masked"
            )
        if self.downweighted.any():
            parts.append(f"{int(self.downweighted.sum())} isolated disagreeing points down-weighted")
        return "; ".join(parts) if parts else None


def g1_g2_guard(
    g1: FrequencyResponse,
    g2: FrequencyResponse,
    *,
    variance: ArrayLike | None = None,
    threshold: float = 9.0,
    rel_tol: float = 0.1,
    search_max_hz: float = 200.0,
) -> GuardResult:
    """Low-frequency guard from the disagreement of G1 and G2.

    Parameters
    ----------
    g1, g2
        The two plant estimates on the same grid.
    variance
        Variance of the combined estimate the fit will use (default: that of
        ``(G1 + G2)/2``, i.e. ``(var1 + var2)/4``); returned inflated at
        down-weighted points.
    threshold
        Threshold of ``z`` (variances known); 9 means a chance of ``e^-9``
        (1.2e-4) per point.
    rel_tol
        Threshold of the relative disagreement when variances are missing
        (0.1 is about 0.8 dB).
    search_max_hz
        Only disagreement below this frequency can start the low-frequency mask.

    Returns
    -------
    GuardResult
    """
    if not g1.same_grid(g2):
        raise GridError("G1 and G2 must be on the same frequency grid for the guard")
    d = g1.h - g2.h
    known = g1.variance is not None and g2.variance is not None
    if known:
        v = g1.variance + g2.variance
        stat = np.abs(d) ** 2 / np.maximum(v, 1e-300)
        thr = float(threshold)
    else:
        stat = np.abs(d) / np.maximum(np.abs(0.5 * (g1.h + g2.h)), 1e-300)
        thr = float(rel_tol)
    smooth = running_median(stat, min(5, len(g1)))
    f = g1.f_hz
    bad_low = (smooth > thr) & (f <= search_max_hz)
    if bad_low.any():
        cutoff = float(f[np.nonzero(bad_low)[0].max()])
        masked = f <= cutoff
    else:
        cutoff = None
        masked = np.zeros(len(g1), dtype=bool)
    down = (stat > thr) & ~masked
    if variance is not None:
        var = np.asarray(variance, dtype=float).copy()
        if var.shape != f.shape:
            raise InputError(f"variance has shape {var.shape}, expected {f.shape}")
    elif known:
        var = (g1.variance + g2.variance) / 4.0
    else:
        var = None
    if var is not None:
        var[down] = np.maximum(var[down], np.abs(d[down]) ** 2 / 4.0)
    return GuardResult(masked, down, var, cutoff, stat, thr)


def select_band(
    g: FrequencyResponse,
    band: tuple[float, float] | None,
    *,
    exclude: ArrayLike | None = None,
) -> tuple[FrequencyResponse, NDArray[np.bool_]]:
    """Points of ``g`` inside ``band = (f_min_hz, f_max_hz)`` and not excluded.

    Parameters
    ----------
    g
        Response.
    band
        Inclusive band in Hz, or None for all.
    exclude
        Optional bool mask over ``g`` (True drops the point).

    Returns
    -------
    (FrequencyResponse, ndarray of bool)
        The kept response and the keep mask over ``g``.

    Raises
    ------
    InputError
        For an inverted or empty band, or when nothing is left.
    """
    keep = np.ones(len(g), dtype=bool)
    if band is not None:
        try:
            lo, hi = (float(v) for v in band)
        except (TypeError, ValueError):
            raise InputError(f"band must be (f_min_hz, f_max_hz), got {band!r}", expected="two numbers in Hz") from None
        if not (np.isfinite(lo) and np.isfinite(hi)) or lo >= hi or lo < 0:
            raise InputError(f"band {lo:g}:{hi:g} Hz is empty", expected="0 <= FMIN < FMAX")
        keep &= (g.f_hz >= lo) & (g.f_hz <= hi)
        if not keep.any():
            raise InputError(
                f"band {lo:g}:{hi:g} Hz contains no point of {g.name or 'the response'} "
                f"({g.f_hz[0]:g}-{g.f_hz[-1]:g} Hz)"
            )
    if exclude is not None:
        ex = np.asarray(exclude, dtype=bool)
        if ex.shape != keep.shape:
            raise InputError(f"exclude mask has shape {ex.shape}, expected {keep.shape}")
        keep &= ~ex
    if not keep.any():
        raise InputError(f"all points of {g.name or 'the response'} are masked")
    return g.select(keep), keep


#: More repeated points than this share of the response (and more than one)
#: are the print's resolution, not copied rows.
MAX_REPEATED_SHARE = 0.05


def repeated_indices(fr: FrequencyResponse) -> list[tuple[int, int]]:
    """``(k, j)`` for every point ``k`` whose complex value repeats, bit for
    bit, that of an earlier point ``j``.

    A measured response rarely repeats every digit of both parts at another
    frequency; an isolated repeat is a copied row (the SR785 GPIB dump in
    ``shared/data/real`` ends with the first point's values at 108.5 kHz). A
    fit chases such a point with a resonance at the band edge. Not copies:
    a repeat of a neighbour (a flat response, or one printed with few digits,
    holds runs of equal values) and repeats of more than
    :data:`MAX_REPEATED_SHARE` of the points (the print's resolution).
    """
    h = np.asarray(fr.h)
    _, first, inverse, counts = np.unique(h, return_index=True, return_inverse=True, return_counts=True)
    out = []
    for k in np.flatnonzero(counts[inverse] > 1):
        j = int(first[inverse[k]])
        in_run = (k > 0 and h[k - 1] == h[k]) or (k + 1 < h.size and h[k + 1] == h[k])
        if j < k and h[k] != 0 and not in_run:
            out.append((int(k), j))
    return [] if len(out) > max(1, MAX_REPEATED_SHARE * h.size) else out


def repeated_points(fr: FrequencyResponse, *, dropped: bool = False) -> list[str]:
    """One message per repeated point (:func:`repeated_indices`), naming both
    frequencies; ``dropped`` says the copy was left out of the fit."""
    what = "left out of the fit" if dropped else "exclude it, e.g. with a band"
    return [
        f"the response at {fr.f_hz[k]:g} Hz repeats the one at {fr.f_hz[j]:g} Hz exactly (a copied row?); {what}"
        for k, j in repeated_indices(fr)
    ]


#: An isolated outlier: its complex residual over sigma above OUTLIER_Z and
#: OUTLIER_FACTOR times the median of its OUTLIER_HALF_WINDOW neighbours on
#: each side (a model error moves neighbours alike; a glitch does not).
OUTLIER_Z = 6.0
OUTLIER_FACTOR = 4.0
OUTLIER_HALF_WINDOW = 5


def isolated_outliers(model_h: ArrayLike, data: FrequencyResponse) -> list[tuple[float, float, float]]:
    """``(f_hz, z, neighbours' median z)`` of the points far off the fitted
    model while their neighbours are not (see the constants); ``z`` is
    ``|model - h| / sqrt(variance / 2) / sqrt(2)``, the complex residual in
    units of one component's sigma. Empty without variances. A single such
    point can change the order the search chooses; the fit names it."""
    if data.variance is None:
        return []
    z = np.abs(np.asarray(model_h) - data.h) / np.sqrt(np.maximum(data.variance, 1e-300))
    out = []
    for k in np.flatnonzero(z > OUTLIER_Z):
        lo, hi = max(0, k - OUTLIER_HALF_WINDOW), min(z.size, k + OUTLIER_HALF_WINDOW + 1)
        around = float(np.median(np.r_[z[lo:k], z[k + 1:hi]])) if hi - lo > 1 else 0.0
        if z[k] > OUTLIER_FACTOR * around:
            out.append((float(data.f_hz[k]), float(z[k]), around))
    return out

