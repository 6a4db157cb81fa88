"""Order selection statistics (SPEC §4: "add pairs while the residual drops
significantly against the noise level").

* Known variances: the chi-square drop ``chi2_a - chi2_b`` of a nested larger
  model is chi-square distributed with ``p_b - p_a`` degrees of freedom when
  the extra parameters are not needed; ``p = chi2.sf(drop, dp)``.
* Unknown variances: the F statistic
  ``F = ((RSS_a - RSS_b)/dp) / (RSS_b/nu_b)`` against ``F(dp, nu_b)``.

A larger model is accepted when its p-value is below ``alpha``. When it has
no more parameters than the smaller one, it is accepted whenever it fits
better.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .survival import chi2_sf, f_sf

__all__ = ["OrderStep", "improvement_p_value", "bic"]


@dataclass(frozen=True)
class OrderStep:
    """One candidate of the order search, for the report.

    Attributes
    ----------
    modes
        Number of pole pairs.
    n_params
        Free parameters.
    chi2
        Weighted sum of squares (chi-square with known variances); ``inf``
        when no vector fit gave a seed with this many in-band pole pairs.
    dof
        Degrees of freedom.
    p_value
        p-value of the improvement over the previously accepted model (None
        for the first).
    accepted
        Whether the search accepted this order.
    note
        Why a significant improvement was still refused (a pair without
        support in the data, a damping on its bound), else empty.
    """

    modes: int
    n_params: int
    chi2: float
    dof: int
    p_value: float | None
    accepted: bool
    note: str = ""


def improvement_p_value(
    chi2_small: float,
    n_small: int,
    chi2_large: float,
    n_large: int,
    *,
    dof_large: int,
    known_variance: bool,
) -> float:
    """p-value that the larger model's lower residual is chance (see module
    docstring); 0.0 if it fits better with no more parameters, 1.0 if worse."""
    drop = chi2_small - chi2_large
    if drop <= 0:
        return 1.0
    dp = n_large - n_small
    if dp <= 0:
        return 0.0
    if known_variance:
        return chi2_sf(drop, dp)
    if dof_large <= 0 or chi2_large <= 0:
        return 0.0
    f_stat = (drop / dp) / (chi2_large / dof_large)
    return f_sf(f_stat, dp, dof_large)


def bic(chi2: float, n_params: int, n_obs: int, *, known_variance: bool) -> float:
    """Bayesian information criterion of a least-squares fit with ``n_obs``
    real residuals: ``chi2 + k ln n`` (known variances) or
    ``n ln(RSS/n) + k ln n``."""
    n = max(n_obs, 1)
    if known_variance:
        return float(chi2 + n_params * np.log(n))
    return float(n * np.log(max(chi2, 1e-300) / n) + n_params * np.log(n))
