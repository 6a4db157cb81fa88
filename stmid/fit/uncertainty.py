"""Parameter uncertainty from the Jacobian at the optimum (SPEC §4).

For weighted residuals ``r(x)`` with Jacobian ``J`` at the optimum the
linearised covariance of the parameters is

.. math::

    \\operatorname{cov}(x) = (J^T J)^{-1}                 \\quad\\text{(known variances)},\\qquad
    \\operatorname{cov}(x) = \\frac{\\chi^2}{\\nu}(J^T J)^{-1} \\quad\\text{(otherwise)},

with ``nu = 2N - n_params`` degrees of freedom (each point gives a real and an
imaginary residual). The inverse is an SVD pseudo-inverse, so a parameter the
data do not determine gets a large, not a fake small, standard deviation.
Standard deviations are then propagated to the physical parameters of the
model JSON (SPEC §7) to first order.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import NDArray

from ..units import DB_PER_NEPER
from .structured import ParameterLayout, StructuredFit

__all__ = ["parameter_covariance", "model_uncertainty"]


def parameter_covariance(
    jacobian: NDArray[np.float64], *, chi2: float, dof: int, known_variance: bool
) -> NDArray[np.float64]:
    """Covariance of the fitted parameter vector (see module docstring).

    Parameters
    ----------
    jacobian
        Weighted residual Jacobian, shape (M, P).
    chi2
        Weighted sum of squared residuals at the optimum.
    dof
        Degrees of freedom ``M - P``.
    known_variance
        True when the weights are ``1/sigma`` of measured noise.

    Returns
    -------
    ndarray, shape (P, P)
    """
    j = np.asarray(jacobian, dtype=float)
    _, sv, vt = np.linalg.svd(j, full_matrices=False)
    keep = sv > sv[0] * np.finfo(float).eps * max(j.shape) if sv.size else sv > 0
    inv = np.where(keep, 1.0 / np.where(keep, sv, 1.0) ** 2, 0.0)
    cov = (vt.T * inv) @ vt
    # A column with no information (all zeros, e.g. a fixed delay) stays exactly 0.
    if not known_variance:
        cov = cov * (chi2 / max(dof, 1))
    return cov


def model_uncertainty(fit: StructuredFit, cov: NDArray[np.float64]) -> dict[str, Any]:
    """Standard deviations with the keys and list order of the model JSON.

    Keys: ``dc_gain``, ``dc_gain_db``, ``delay_s``, ``real_poles_hz``,
    ``real_zeros_hz``, ``pole_pairs`` (``[{"hz", "damping"}]``), ``zero_pairs``.
    Lists are in the order the model sorts them (real factors by ``|f|``,
    pairs by frequency), so entry ``k`` belongs to the model's entry ``k``.
    """
    lay: ParameterLayout = fit.layout
    x = fit.x
    sd = np.sqrt(np.clip(np.diag(cov), 0.0, None))
    sl = lay.slices()
    c = float(np.exp(x[0]))
    out: dict[str, Any] = {
        "dc_gain": c * sd[0],
        "dc_gain_db": DB_PER_NEPER * sd[0],
        "delay_s": sd[1] * 1e-6,
    }
    rp = [(float(np.exp(v)), float(np.exp(v)) * s) for v, s in zip(x[sl["rp"]], sd[sl["rp"]])]
    rz = [(lay.f_ref_hz / v, lay.f_ref_hz * s / v**2) for v, s in zip(x[sl["rz"]], sd[sl["rz"]])]
    out["real_poles_hz"] = [s for _, s in sorted(rp, key=lambda t: abs(t[0]))]
    out["real_zeros_hz"] = [s for _, s in sorted(rz, key=lambda t: abs(t[0]))]
    for key, name in (("pp", "pole_pairs"), ("zp", "zero_pairs")):
        vals = x[sl[key]].reshape(-1, 2)
        sds = sd[sl[key]].reshape(-1, 2)
        items = [(float(np.exp(u)), float(np.exp(u)) * su, sz) for (u, _), (su, sz) in zip(vals, sds)]
        out[name] = [{"hz": a, "damping": b} for _, a, b in sorted(items, key=lambda t: t[0])]
    return _plain(out)


def _plain(d: Any) -> Any:
    """Floats instead of numpy scalars, for JSON."""
    if isinstance(d, dict):
        return {k: _plain(v) for k, v in d.items()}
    if isinstance(d, list):
        return [_plain(v) for v in d]
    return float(d)
