"""Weighted linear least squares for rational models: Levy and
Sanathanan-Koerner iterations (SPEC §4).

Model ``G(s) = N(s) / D(s)`` with ``N(s) = sum_i b_i x^i`` and
``D(s) = 1 + sum_{i>=1} a_i x^i`` in the scaled variable ``x = s / omega_ref``
(``omega_ref = 2 pi f_max``), so ``D(0) = 1`` (finite DC gain).

* Levy (1959): minimise ``sum_k |w_k (N(s_k) - h_k D(s_k))|^2``, linear in
  ``a, b``.
* Sanathanan & Koerner (1963): repeat with ``w_k / |D_{prev}(s_k)|``, which
  makes the criterion approach the output error ``|w_k (N/D - h_k)|^2`` as the
  iterations converge.

The delay, if known, is removed first (``h e^{sT}``). Monomial bases are
ill-conditioned at high order; use vector fitting beyond about 10 poles.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..errors import InputError
from ..model import ResonantModel
from ..units import TWO_PI

__all__ = ["RationalFitResult", "levy_sk_fit"]


@dataclass(frozen=True)
class RationalFitResult:
    """Result of :func:`levy_sk_fit`.

    Attributes
    ----------
    num, den
        Polynomial coefficients in ``s`` (rad/s), highest power first;
        ``den[-1] == 1``.
    delay_s
        Delay removed before the fit.
    rms_rel
        rms of ``|G - h| / |h|`` over the points (delay included).
    iterations
        SK iterations done (0 = plain Levy).
    converged
        The relative change of the coefficients fell below the tolerance.
    """

    num: NDArray[np.float64]
    den: NDArray[np.float64]
    delay_s: float
    rms_rel: float
    iterations: int
    converged: bool

    def response_h(self, f_hz: ArrayLike) -> NDArray[np.complex128]:
        """Complex response on ``f_hz`` (Hz), delay included."""
        s = 1j * TWO_PI * np.asarray(f_hz, dtype=float)
        return np.polyval(self.num, s) / np.polyval(self.den, s) * np.exp(-s * self.delay_s)

    def to_resonant(self, *, name: str = "") -> ResonantModel:
        """Structured form via :meth:`ResonantModel.from_polynomials`."""
        return ResonantModel.from_polynomials(self.num, self.den, delay_s=self.delay_s, name=name)


def levy_sk_fit(
    f_hz: ArrayLike,
    h: ArrayLike,
    *,
    n_num: int,
    n_den: int,
    weights: ArrayLike | None = None,
    delay_s: float = 0.0,
    sk_iterations: int = 20,
    tol: float = 1e-8,
) -> RationalFitResult:
    """Fit ``N(s)/D(s)`` of degrees ``n_num``/``n_den`` (see module docstring).

    Parameters
    ----------
    f_hz
        Frequencies in Hz, shape (N,).
    h
        Complex response, shape (N,).
    n_num, n_den
        Numerator and denominator degrees (``>= 0``, ``n_den >= 1``).
    weights
        Per-point weights ``w_k`` (default ``1/|h|``, relative error).
    delay_s
        Delay removed first.
    sk_iterations
        Sanathanan-Koerner re-weightings (0 gives Levy's estimate).
    tol
        Convergence on the relative coefficient change.

    Returns
    -------
    RationalFitResult
    """
    f = np.asarray(f_hz, dtype=float)
    hh = np.asarray(h, dtype=complex)
    if f.ndim != 1 or hh.shape != f.shape:
        raise InputError(f"f_hz and h must be 1-D of equal length, got {f.shape} and {hh.shape}")
    if n_num < 0 or n_den < 1:
        raise InputError(f"need n_num >= 0 and n_den >= 1, got {n_num}, {n_den}")
    n_unk = n_num + 1 + n_den
    if 2 * f.size < n_unk:
        raise InputError(f"{f.size} points are too few for {n_unk} coefficients")
    if not (np.all(np.isfinite(hh)) and np.all(np.isfinite(f)) and np.all(f > 0)):
        raise InputError("Levy/SK fitting needs finite data at frequencies > 0")
    w0 = np.ones(f.size) / np.abs(hh) if weights is None else np.asarray(weights, dtype=float)
    if w0.shape != f.shape:
        raise InputError("weights must have one entry per frequency")
    w_ref = TWO_PI * float(f.max())
    x = 1j * f / float(f.max())
    hd = hh * np.exp(1j * TWO_PI * f * delay_s)
    vn = x[:, None] ** np.arange(n_num + 1)
    vd = x[:, None] ** np.arange(1, n_den + 1)
    a_c = np.hstack([vn, -hd[:, None] * vd])
    den_prev = np.ones(f.size, dtype=complex)
    coef = np.zeros(n_unk)
    converged = False
    it = 0
    for it in range(0, sk_iterations + 1):
        w = w0 / np.abs(den_prev)
        a = np.vstack([(w[:, None] * a_c).real, (w[:, None] * a_c).imag])
        b = np.concatenate([(w * hd).real, (w * hd).imag])
        scale = np.linalg.norm(a, axis=0)
        scale[scale == 0] = 1.0
        new, *_ = np.linalg.lstsq(a / scale, b, rcond=None)
        new = new / scale
        change = np.linalg.norm(new - coef) / max(np.linalg.norm(new), 1e-300)
        coef = new
        den_prev = 1.0 + vd @ coef[n_num + 1 :]
        if it > 0 and change < tol:
            converged = True
            break
    if sk_iterations == 0:
        converged = True
    bn = coef[: n_num + 1] / w_ref ** np.arange(n_num + 1)
    ad = np.concatenate([[1.0], coef[n_num + 1 :] / w_ref ** np.arange(1, n_den + 1)])
    res = RationalFitResult(
        num=bn[::-1].copy(),
        den=ad[::-1].copy(),
        delay_s=float(delay_s),
        rms_rel=0.0,
        iterations=it,
        converged=converged,
    )
    err = res.response_h(f) - hh
    return RationalFitResult(res.num, res.den, res.delay_s, float(np.sqrt(np.mean(np.abs(err / hh) ** 2))), it, converged)
