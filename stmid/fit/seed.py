"""Start models for the structured refinement, from vector fits (SPEC §4).

A vector fit (:mod:`stmid.fit.vectfit`) of the delay-free data is grouped into
the structured form (:func:`seed_from_vector_fit`): poles and zeros into real
factors and pairs; roots beyond ``2 f_max`` dropped with their first-order
phase moved into the delay (they cannot be told from it); pole/zero doublets
that cancel dropped. :func:`best_seed` tries a few orders with ``modes`` pole
pairs and 0-3 extra real poles and keeps the seed with the lowest BIC.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ..errors import InputError
from ..frd import FrequencyResponse
from ..model import Pair, ResonantModel
from ..noise import clip_relative_variance
from ..units import TWO_PI
from .order import bic
from .structured import PAIR_MAX_FACTOR, ParameterLayout
from .vectfit import VectorFitResult, vector_fit

__all__ = ["Seed", "seed_from_vector_fit", "best_seed", "seed_chi2", "weighted_chi2", "seed_weights", "grown_seeds", "EXTRA_REAL_POLES"]

#: Relocations of each seed's vector fit when the seed is refined afterwards:
#: it needs the structure right, the refinement does the rest (30, the vector
#: fit's default and what ``method="vectfit"`` keeps, gives the same final fits
#: on the example campaigns and the tests' real exports).
SEED_VF_ITERATIONS = 10
#: Extra real poles tried next to the 2N poles of N pairs.
EXTRA_REAL_POLES = (0, 1, 2, 3)
#: Zeros beyond this multiple of f_max are dropped from the seed.
ZERO_KEEP_FACTOR = 2.0
#: Poles beyond this multiple of f_max (or below f_min / it) are dropped.
POLE_KEEP_FACTOR = 10.0
#: A pole and a zero closer than this (relative distance of the roots) cancel.
CANCEL_RTOL = 1e-3
#: A real pole and a real zero within this relative distance cancel (their
#: ratio differs from 1 by at most this much anywhere).
CANCEL_REAL_RTOL = 0.05


@dataclass(frozen=True)
class Seed:
    """A start model and the vector fit it came from."""

    model: ResonantModel
    vector_fit: VectorFitResult
    bic: float


def seed_from_vector_fit(vf: VectorFitResult, f_min: float, f_max: float) -> ResonantModel | None:
    """The structured form of ``vf`` (see module docstring), or None when the
    vector fit has no finite non-zero DC gain."""
    try:
        m = vf.to_resonant(f_keep_max_hz=POLE_KEEP_FACTOR * f_max, f_keep_min_hz=f_min / POLE_KEEP_FACTOR)
    except InputError:
        return None
    real_zeros = [z for z in m.real_zeros_hz if abs(z) <= ZERO_KEEP_FACTOR * f_max]
    zero_pairs = [p for p in m.zero_pairs if p.hz <= ZERO_KEEP_FACTOR * f_max]
    pole_pairs = [p for p in m.pole_pairs if p.hz <= PAIR_MAX_FACTOR * f_max]
    real_poles = list(m.real_poles_hz)
    # A pole and a zero closer than CANCEL_RTOL (relative, in the s-plane)
    # cancel: noise fitted by a doublet, not a mode.
    for pp in list(pole_pairs):
        r = pp.roots_rad_s()[0]
        near = [zp for zp in zero_pairs if abs(zp.roots_rad_s()[0] - r) < CANCEL_RTOL * abs(r)]
        if near:
            pole_pairs.remove(pp)
            zero_pairs.remove(near[0])
    for p in list(real_poles):
        near = [z for z in real_zeros if abs(z - p) < CANCEL_REAL_RTOL * abs(p)]
        if near:
            real_poles.remove(p)
            real_zeros.remove(near[0])
    delay = m.delay_s + _far_root_delay_s(vf, f_max)
    return ResonantModel(
        m.dc_gain, max(delay, 0.0), tuple(real_poles), tuple(real_zeros), tuple(pole_pairs), tuple(zero_pairs)
    )


def _far_root_delay_s(vf: VectorFitResult, f_max: float) -> float:
    """Far roots dropped above the band act like delay: ``(1 - s/z) ~ e^{-s/z}``,
    ``1/(1 - s/p) ~ e^{s/p}``; their first-order phase as a delay (s)."""
    zeros = vf.zeros_rad_s()
    far_z = zeros[np.abs(zeros) / TWO_PI > ZERO_KEEP_FACTOR * f_max]
    poles = vf.poles_rad_s
    far_p = poles[
        ((np.abs(poles) / TWO_PI > PAIR_MAX_FACTOR * f_max) & (poles.imag != 0))
        | ((np.abs(poles) / TWO_PI > POLE_KEEP_FACTOR * f_max) & (poles.imag == 0))
    ]
    return float(np.sum(np.real(1.0 / far_z))) - float(np.sum(np.real(1.0 / far_p)))


def weighted_chi2(model_h: NDArray[np.complex128], data: FrequencyResponse, weights: NDArray[np.float64]) -> float:
    """Weighted sum of squared complex residuals of a model response on
    ``data`` (a chi-square when ``weights = 1/sigma`` of known complex
    variances: each real part then has variance ``sigma^2 / 2``)."""
    scale = 2.0 if data.variance is not None else 1.0
    return float(np.sum((weights * np.abs(model_h - data.h)) ** 2)) * scale


def seed_chi2(model: ResonantModel, data: FrequencyResponse, weights: NDArray[np.float64]) -> float:
    """:func:`weighted_chi2` of a structured ``model``."""
    return weighted_chi2(model.evaluate_s(1j * TWO_PI * data.f_hz), data, weights)


#: Range of the seeds' relative noise, in multiples of its median.
SEED_SIGMA_RANGE = (0.5, 4.0)


def seed_weights(data: FrequencyResponse) -> NDArray[np.float64]:
    """Vector-fitting weights of the seeds: ``1/sigma``, with the relative
    noise ``sigma/|h|`` clipped to :data:`SEED_SIGMA_RANGE` times its median
    (:func:`stmid.noise.clip_relative_variance`; ``1/|h|``, relative error,
    without variances). The seeds only need the structure right: neither a
    few points with a tiny variance (very high SNR) nor the points near a
    resonance, where a variance estimated from the data also holds the local
    model's bias, may decide it alone."""
    if data.variance is None:
        return 1.0 / np.maximum(np.abs(data.h), 1e-300)
    lo, hi = SEED_SIGMA_RANGE
    return 1.0 / np.sqrt(clip_relative_variance(data.h, data.variance, lo=lo, hi=hi))


def vf_orders(modes: int, n_points: int) -> list[int]:
    """Vector-fitting orders with ``modes`` pairs and the extra real poles of
    :data:`EXTRA_REAL_POLES` that the points can carry."""
    return [2 * modes + e for e in EXTRA_REAL_POLES if 0 < 2 * modes + e and 2 * (2 * modes + e) + 3 < 2 * n_points]


def best_seed(
    data: FrequencyResponse,
    weights: NDArray[np.float64],
    modes: int,
    delays_s: list[float],
    *,
    fitted: list[VectorFitResult] = (),
    robust: bool = True,
) -> Seed | None:
    """The lowest-BIC seed with exactly ``modes`` pole pairs among vector fits
    of :func:`vf_orders` at each delay of ``delays_s`` (plus the already
    ``fitted`` ones), or None if no vector fit gives that many pairs. The
    vector fits use :func:`seed_weights` and :data:`SEED_VF_ITERATIONS` when
    ``robust`` (the seed is refined afterwards), else ``weights`` like the BIC
    and the vector fit's own iteration limit."""
    f_min, f_max = float(data.f_hz[0]), float(data.f_hz[-1])
    n_obs = 2 * len(data)
    vfs = list(fitted)
    w_vf = seed_weights(data) if robust else weights
    iterations = {"max_iterations": SEED_VF_ITERATIONS} if robust else {}
    for delay_s in delays_s:
        for n in vf_orders(modes, len(data)):
            if any(v.n_poles == n and v.delay_s == delay_s for v in vfs):
                continue
            try:
                vfs.append(vector_fit(data.f_hz, data.h, n_poles=n, weights=w_vf, delay_s=delay_s, **iterations))
            except InputError:
                # an order the data cannot carry: the other orders still seed
                continue
    best: Seed | None = None
    for vf in vfs:
        seed = seed_from_vector_fit(vf, f_min, f_max)
        if seed is None or len(seed.pole_pairs) != modes:
            continue
        # Score the seed itself (what the refinement starts from), with its
        # own parameter count, so that dropped factors count against it.
        n_seed = ParameterLayout.of(seed, f_ref_hz=f_max).size
        score = bic(seed_chi2(seed, data, weights), n_seed, n_obs, known_variance=data.variance is not None)
        if best is None or score < best.bic:
            best = Seed(seed, vf, score)
    return best


#: Damping of the pole and zero pair a grown seed adds, and their spacing
#: (relative frequency offset from the residual's peak).
GROWN_DAMPING = 0.05
GROWN_SPACING = 0.03
#: Running-mean width (points) of the residual whose peak places a new pair.
GROWN_SMOOTH_POINTS = 5


def grown_seeds(model: ResonantModel, data: FrequencyResponse, weights: NDArray[np.float64]) -> list[ResonantModel]:
    """``model`` with one more pole pair and zero pair, placed where its
    weighted residual on ``data`` peaks: the pole pair just above and the zero
    pair just below that frequency, and the other way round (a peak-dip or a
    dip-peak; the refinement moves them). Incremental growth of the order,
    where a fresh vector fit may not give exactly one more pair."""
    err = weights * np.abs(model.evaluate_s(1j * TWO_PI * data.f_hz) - data.h)
    k = min(GROWN_SMOOTH_POINTS, err.size)
    smooth = np.convolve(err**2, np.ones(k) / k, mode="same")
    f_peak = float(data.f_hz[int(np.argmax(smooth))])
    up, down = f_peak * (1.0 + GROWN_SPACING), f_peak * (1.0 - GROWN_SPACING)
    out = []
    for f_pole, f_zero in ((up, down), (down, up)):
        out.append(
            ResonantModel(
                model.dc_gain,
                model.delay_s,
                model.real_poles_hz,
                model.real_zeros_hz,
                model.pole_pairs + (Pair(f_pole, GROWN_DAMPING),),
                model.zero_pairs + (Pair(f_zero, GROWN_DAMPING),),
            )
        )
    return out
