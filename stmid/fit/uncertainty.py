"""Parameter uncertainty from the Jacobian at the optimum (SPEC §4).

For weighted residuals ``r(x)`` with Jacobian ``J`` at the optimum the
linearised covariance of the parameters is

.. math::

    \\operatorname{cov}(x) = (J^T J)^{-1}                 \\quad\\text{(known variances)},\\qquad
    \\operatorname{cov}(x) = \\frac{\\chi^2}{\\nu}(J^T J)^{-1} \\quad\\text{(otherwise)},

with ``nu = 2N - n_params`` degrees of freedom (each point gives a real and an
imaginary residual); Pintelon & Schoukens, *System Identification: A
Frequency Domain Approach*, 2nd ed., §7.

When ``J`` has a null space (two columns that are copies of each other, a
column of zeros: the data do not tell those parameters apart, or do not see
one at all) ``J^T J`` has no inverse. A parameter with a component along a
null-space direction is *undetermined*: its variance is infinite and its
covariances with the others are undefined (NaN), and a :class:`FitWarning`
names it. A pseudo-inverse would instead give it a finite — often small —
variance, which is a claim the data do not support. A parameter that has no
component along the null space is estimable (its row of the design lies in
the row space of ``J``) and its variance is ``e_i^T (J^T J)^+ e_i``; that is
what the pseudo-inverse restricted to those parameters gives.

A *fixed* parameter (not fitted, e.g. the delay of
``refine_structured(fit_delay=False)``, whose column is zeroed) is left out of
the problem: variance and covariances 0, and no warning.

The null space is found on the column-normalised Jacobian (so that the
parameters' units do not matter): singular values below
``max(M, P) * eps * s_max`` (the rank rule of ``numpy.linalg.matrix_rank``).

Standard deviations are then propagated to the physical parameters of the
model JSON (SPEC §7) to first order (:func:`model_uncertainty`).
"""

from __future__ import annotations

import warnings
from collections.abc import Collection, Sequence
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..covariance import NULL_MEANS, ParameterCovariance
from ..errors import FitWarning, InputError
from ..units import DB_PER_NEPER
from .structured import DELAY_UNIT_S, ParameterLayout, StructuredFit, parameter_names

__all__ = [
    "parameter_covariance",
    "ParameterCovariance",
    "fit_covariance",
    "bound_parameters",
    "model_uncertainty",
    "NULL_MEANS",
]

#: A parameter whose weight in the null-space basis exceeds this is undetermined.
_NULL_WEIGHT = 1e-8

def _fixed_mask(fixed: ArrayLike | Collection[str] | None, names: Sequence[str], p: int) -> NDArray[np.bool_]:
    """Bool mask of length ``p`` from a bool mask, indices or names."""
    if fixed is None:
        return np.zeros(p, dtype=bool)
    items = list(np.asarray(fixed).ravel()) if isinstance(fixed, np.ndarray) else list(fixed)
    if any(isinstance(v, bool | np.bool_) for v in items):
        mask = np.asarray(items, dtype=bool)
        if mask.shape != (p,) or not all(isinstance(v, bool | np.bool_) for v in items):
            raise InputError(f"fixed mask of {len(items)} entries for {p} parameters", expected=f"{p} bools")
        return mask
    mask = np.zeros(p, dtype=bool)
    for v in items:
        if isinstance(v, str):
            if v not in names:
                raise InputError(f"fixed parameter {v!r} is not a parameter", expected=", ".join(names))
            mask[list(names).index(v)] = True
        else:
            k = int(v)
            if not 0 <= k < p:
                raise InputError(f"fixed parameter index {k} out of range", expected=f"0..{p - 1}")
            mask[k] = True
    return mask


def parameter_covariance(
    jacobian: ArrayLike,
    *,
    chi2: float,
    dof: int,
    known_variance: bool,
    names: Sequence[str] | None = None,
    fixed: ArrayLike | Collection[str] | None = None,
    warn: bool = True,
) -> NDArray[np.float64]:
    """Covariance of the fitted parameter vector (see module docstring).

    Parameters
    ----------
    jacobian
        Weighted residual Jacobian, shape (M, P).
    chi2
        Weighted sum of squared residuals at the optimum.
    dof
        Degrees of freedom ``M - P_free``.
    known_variance
        True when the weights are ``1/sigma`` of measured (or estimated) noise;
        otherwise the covariance is scaled by ``chi2 / dof``.
    names
        Parameter names for the warning (default ``"parameter k"``).
    fixed
        Parameters that were not fitted: a bool mask of length P, indices or
        names. Their rows and columns are 0 and they are never warned about.
    warn
        Issue a :class:`FitWarning` naming the undetermined parameters.

    Returns
    -------
    ndarray, shape (P, P)
        Undetermined parameters: ``inf`` on the diagonal, NaN elsewhere in
        their row and column.
    """
    j = np.asarray(jacobian, dtype=float)
    if j.ndim != 2:
        raise InputError(f"Jacobian must be 2-D, got shape {j.shape}")
    m, p = j.shape
    labels = list(names) if names is not None else [f"parameter {k}" for k in range(p)]
    if len(labels) != p:
        raise InputError(f"{len(labels)} names for {p} Jacobian columns")
    free = ~_fixed_mask(fixed, labels, p)
    cov = np.zeros((p, p))
    undetermined = np.zeros(p, dtype=bool)
    idx = np.flatnonzero(free)
    norms = np.sqrt(np.sum(j[:, idx] ** 2, axis=0))
    bad = ~np.isfinite(norms)
    if bad.any():
        raise InputError("Jacobian has non-finite entries in column(s) " + ", ".join(labels[k] for k in idx[bad]))
    undetermined[idx[norms == 0]] = True
    live = idx[norms > 0]
    if live.size:
        js = j[:, live] / norms[norms > 0]
        # the right singular vectors and values of js are those of its
        # triangular factor: a P x P SVD, not one with an M x M left factor
        small = np.linalg.qr(js, mode="r") if m > live.size else js
        _, sv, vt = np.linalg.svd(small, full_matrices=True)
        tol = max(m, live.size) * np.finfo(float).eps * (sv[0] if sv.size else 0.0)
        rank = int(np.count_nonzero(sv > tol))
        null = vt[rank:]  # rows: basis of the null space (also when M < P)
        if null.size:
            weight = np.sqrt(np.sum(null**2, axis=0))
            undetermined[live[weight > _NULL_WEIGHT]] = True
        inv = (vt[:rank].T / sv[:rank] ** 2) @ vt[:rank]
        inv = inv / np.outer(norms[norms > 0], norms[norms > 0])
        cov[np.ix_(live, live)] = inv
    if not known_variance:
        cov *= chi2 / max(dof, 1)
    if undetermined.any():
        cov[undetermined, :] = np.nan
        cov[:, undetermined] = np.nan
        cov[undetermined, undetermined] = np.inf
        cov[~free, :] = 0.0
        cov[:, ~free] = 0.0
        if warn:
            warnings.warn(
                "parameters not determined by the data (infinite standard deviation): "
                + ", ".join(labels[k] for k in np.flatnonzero(undetermined)),
                FitWarning,
                stacklevel=2,
            )
    return cov


def _coordinates(layout: ParameterLayout) -> list[str]:
    """Meaning and unit of each entry of the layout's parameter vector."""
    out = ["ln|C|", "T (µs)"]
    out += ["ln(p/Hz)"] * layout.n_real_poles
    out += [f"f_ref/z (f_ref = {layout.f_ref_hz:g} Hz)"] * layout.n_real_zeros
    out += ["ln(f/Hz)", "zeta"] * (layout.n_pole_pairs + layout.n_zero_pairs)
    return out


def _sorted_order(fit: StructuredFit) -> NDArray[np.intp]:
    """Permutation ``perm`` with ``x[perm]`` in the model's sorted order: real
    factors by ``|f|``, pairs by frequency (the sort of :class:`ResonantModel`)."""
    lay, x = fit.layout, fit.x
    sl = lay.slices()
    perm = [0, 1]
    rp = np.arange(sl["rp"].start, sl["rp"].stop)
    perm += [int(i) for i in sorted(rp, key=lambda i: abs(float(np.exp(x[i]))))]
    rz = np.arange(sl["rz"].start, sl["rz"].stop)
    perm += [int(i) for i in sorted(rz, key=lambda i: abs(lay.f_ref_hz / float(x[i])))]
    for key in ("pp", "zp"):
        first = np.arange(sl[key].start, sl[key].stop, 2)
        for i in sorted(first, key=lambda i: float(np.exp(x[i]))):
            perm += [int(i), int(i) + 1]
    return np.array(perm, dtype=np.intp)


def fit_covariance(fit: StructuredFit, *, fixed: Collection[str] = (), warn: bool = True) -> ParameterCovariance:
    """Covariance of a structured fit's parameters in the model's sorted order.

    Parameters
    ----------
    fit
        Result of :func:`~stmid.fit.refine_structured`.
    fixed
        Names (:func:`~stmid.fit.structured.parameter_names`) of parameters
        that were not fitted; ``"delay_s"`` is added when the fit did not
        refine the delay.
    warn
        Issue a :class:`FitWarning` naming undetermined parameters.

    Returns
    -------
    ParameterCovariance
        Rows in the model's sorted order (``pole_pair_k_*`` is
        ``fit.model.pole_pairs[k]``).
    """
    perm = _sorted_order(fit)
    names = parameter_names(fit.layout)
    fixed_names = set(fixed) | ({"delay_s"} if not fit.layout.fit_delay else set())
    mask = _fixed_mask(sorted(fixed_names), names, len(names))
    cov = parameter_covariance(
        np.asarray(fit.jacobian)[:, perm],
        chi2=fit.chi2,
        dof=fit.dof,
        known_variance=fit.known_variance,
        names=names,
        fixed=mask,
        warn=warn,
    )
    undetermined = tuple(n for n, v in zip(names, np.diag(cov)) if np.isinf(v))
    return ParameterCovariance(
        names=tuple(names),
        coordinates=tuple(_coordinates(fit.layout)),
        matrix=cov,
        undetermined=undetermined,
        fixed=tuple(n for n, f in zip(names, mask) if f),
    )


def bound_parameters(fit: StructuredFit) -> tuple[str, ...]:
    """``fit.at_bound`` renamed to the model's sorted order (the names of
    :class:`ParameterCovariance`): ``pole_pair_k_damping`` is then the damping
    of ``model.pole_pairs[k]``."""
    names = parameter_names(fit.layout)
    rank = {int(i_layout): k for k, i_layout in enumerate(_sorted_order(fit))}
    return tuple(names[rank[names.index(n)]] for n in fit.at_bound if n in names)


def model_uncertainty(fit: StructuredFit, cov: NDArray[np.float64] | ParameterCovariance) -> dict[str, Any]:
    """Standard deviations with the keys and list order of the model JSON.

    Keys: ``dc_gain``, ``dc_gain_db``, ``delay_s``, ``real_poles_hz``,
    ``real_zeros_hz``, ``pole_pairs`` (``[{"hz", "damping"}]``), ``zero_pairs``.
    Lists are in the order the model sorts them (real factors by ``|f|``,
    pairs by frequency), so entry ``k`` belongs to the model's entry ``k``.
    ``cov`` is a :class:`ParameterCovariance` (sorted order) or a matrix in
    the layout order of ``fit.x``. Undetermined parameters get ``inf``, fixed
    ones 0.
    """
    lay: ParameterLayout = fit.layout
    perm = _sorted_order(fit)
    x = np.asarray(fit.x)[perm]
    if isinstance(cov, ParameterCovariance):
        sd = np.asarray(cov.sd)
    else:
        mat = np.asarray(cov, dtype=float)
        sd = np.sqrt(np.clip(np.diag(mat), 0.0, None))[perm]
    sl = lay.slices()
    out: dict[str, Any] = {
        "dc_gain": float(np.exp(x[0])) * sd[0],
        "dc_gain_db": DB_PER_NEPER * sd[0],
        "delay_s": sd[1] * DELAY_UNIT_S,
    }
    out["real_poles_hz"] = [float(np.exp(v)) * s for v, s in zip(x[sl["rp"]], sd[sl["rp"]])]
    out["real_zeros_hz"] = [lay.f_ref_hz * s / v**2 for v, s in zip(x[sl["rz"]], sd[sl["rz"]])]
    for key, name in (("pp", "pole_pairs"), ("zp", "zero_pairs")):
        vals = x[sl[key]].reshape(-1, 2)
        sds = sd[sl[key]].reshape(-1, 2)
        out[name] = [{"hz": float(np.exp(u)) * su, "damping": sz} for (u, _), (su, sz) in zip(vals, sds)]
    return _plain(out)


def _plain(d: Any) -> Any:
    """Floats instead of numpy scalars, for JSON."""
    if isinstance(d, dict):
        return {k: _plain(v) for k, v in d.items()}
    if isinstance(d, list):
        return [_plain(v) for v in d]
    return float(d)
