"""Noise level of a response that carries no variances, from its own scatter.

For a smooth response sampled densely, the second difference of
``u_k = ln h_k`` along the grid,
``d_k = u_{k-1} - 2 u_k + u_{k+1}``, is dominated by the noise: with
independent circular noise of complex variance ``var_k`` (so each part of
``ln h`` has variance ``var_k / (2 |h_k|^2)``), ``E|d_k|^2 = 6 var_k / |h_k|^2``.
``|d_k|^2`` is then exponentially distributed, whose median is ``ln 2`` times
its mean; a running median over ``window`` points keeps the estimate from
following resonances that the grid resolves coarsely.
"""

from __future__ import annotations

import numpy as np
import scipy.ndimage
from numpy.typing import NDArray

from ..errors import InputError
from ..frd import FrequencyResponse

__all__ = ["scatter_variance", "residual_variance", "point_leverage"]


def scatter_variance(g: FrequencyResponse, *, window: int = 15) -> NDArray[np.float64]:
    """Complex-value variance per point estimated from the scatter of ``g``.

    Parameters
    ----------
    g
        Response, at least 5 points.
    window
        Running-median window in points (odd, >= 3).

    Returns
    -------
    ndarray, shape (N,)
        ``var_k`` in the units of ``|h|^2`` (see module docstring).
    """
    if len(g) < 5:
        raise InputError(f"need >= 5 points to estimate the noise from the scatter, got {len(g)}")
    if window < 3:
        raise InputError(f"window must be >= 3, got {window}")
    u = np.log(np.abs(g.h)) + 1j * np.unwrap(np.angle(g.h))
    d2 = np.abs(u[:-2] - 2.0 * u[1:-1] + u[2:]) ** 2
    d2 = np.concatenate([[d2[0]], d2, [d2[-1]]])
    med = scipy.ndimage.median_filter(d2, size=min(window | 1, len(d2) - (1 - len(d2) % 2)), mode="nearest")
    rel = med / np.log(2.0) / 6.0
    rel = np.maximum(rel, 1e-16)
    return rel * np.abs(g.h) ** 2


def residual_variance(
    g: FrequencyResponse,
    model_h: NDArray[np.complex128],
    *,
    window: int = 15,
    leverage: NDArray[np.float64] | None = None,
) -> NDArray[np.float64]:
    """Complex-value variance per point from the residual of a fitted model.

    The relative residual ``e_k = |h_k - G_k|^2 / |h_k|^2`` of a least-squares
    fit has mean ``(1 - l_k) var_k / |h_k|^2`` with the leverage ``l_k`` of the
    point (the diagonal of the hat matrix; points near a resonance, which fix
    its parameters, have residuals shrunk by the fit). ``e_k / (1 - l_k)`` is
    exponentially distributed; its running median over ``window`` points
    divided by ``ln 2``, times ``|h_k|^2``, estimates ``var_k``.

    Parameters
    ----------
    g
        Data.
    model_h
        Fitted response on ``g.f_hz``.
    window
        Running-median window (points).
    leverage
        Per-point leverage in [0, 1), shape (N,); None means 0.
    """
    if window < 3:
        raise InputError(f"window must be >= 3, got {window}")
    mag2 = np.abs(g.h) ** 2
    e = np.abs(np.asarray(model_h) - g.h) ** 2 / mag2
    if leverage is not None:
        lev = np.clip(np.asarray(leverage, dtype=float), 0.0, 0.95)
        e = e / (1.0 - lev)
    n = len(g)
    size = min(window | 1, n if n % 2 else n - 1)
    med = scipy.ndimage.median_filter(e, size=max(size, 1), mode="nearest") / np.log(2.0)
    return np.maximum(med, 1e-16) * mag2


def point_leverage(jacobian: NDArray[np.float64]) -> NDArray[np.float64]:
    """Leverage per complex point from a weighted residual Jacobian whose
    rows are the N real parts then the N imaginary parts: the mean of the two
    diagonal entries of the hat matrix ``J (J^T J)^+ J^T``."""
    j = np.asarray(jacobian, dtype=float)
    u, sv, _ = np.linalg.svd(j, full_matrices=False)
    keep = sv > sv[0] * 1e-12 if sv.size else sv > 0
    h = np.sum(u[:, keep] ** 2, axis=1)
    n = j.shape[0] // 2
    return 0.5 * (h[:n] + h[n:])
