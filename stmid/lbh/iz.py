"""Apparent barrier height from an I(z) spectroscopy (seed eq. 3.1/3.3 physics).

With ``i = sigma V_b exp(-1.025 sqrt(phi) delta)`` (phi in eV, delta in Å,
stmid/physics.py), ``d ln|i| / dz = -K sqrt(phi)`` and

    phi = (slope / K)^2 = 0.952 (d ln|i| / dz [1/Å])^2,    K = 1.025,

the quickest LBH number an STM user has. Each current curve of the file is
fitted separately (the slope of ``ln|i - i_off|`` against z by ordinary least
squares) over the points above the noise floor, and the sweeps are combined:

* noise ``sigma_i`` of a curve: robust standard deviation of its second
  differences, ``1.4826 MAD(d2 i) / sqrt(6)`` (a smooth exponential barely
  enters d2 where it is small, white noise does with variance 6 sigma^2);
* offset ``i_off``: median of the 10 % of points (at least 10) at the
  low-current end of the z axis, when that tail is flat (the medians of its
  two halves differ by less than ``3 sigma_i``: the exponential has died out);
  otherwise the curve never reaches its floor and ``i_off = 0``;
* floor ``FLOOR_SIGMAS * sigma_i``: only points with ``|i - i_off|`` above it
  are fitted (and inside ``z_range_m`` when given);
* standard error of the slope from the residuals, ``se_phi = 2 phi se/|slope|``;
  a combination of several sweeps is their mean with ``std / sqrt(n)``.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..errors import InputError
from ..physics import K_TUNNEL

__all__ = [
    "FLOOR_SIGMAS",
    "IzCurve",
    "IzFit",
    "IzSummary",
    "noise_sigma",
    "fit_iz",
    "combine_fits",
    "summarize_iz",
]

#: Points are fitted where ``|i - i_off|`` exceeds this many noise sigmas.
FLOOR_SIGMAS = 10.0
#: Fraction of the points at the low-current end that give the offset.
TAIL_FRACTION = 0.1
_M_PER_A = 1e-10


@dataclass(frozen=True)
class IzCurve:
    """One measured current curve: ``z_m`` (m) and ``current_a`` (A).

    ``label`` names it (the file column), ``sweep`` is the sweep number (None
    for an averaged or single curve), ``backward`` the direction.
    """

    label: str
    z_m: NDArray[np.float64]
    current_a: NDArray[np.float64]
    sweep: int | None = None
    backward: bool = False
    averaged: bool = False


@dataclass(frozen=True)
class IzFit:
    """Least-squares fit of one curve.

    Attributes
    ----------
    slope_per_a, slope_se_per_a
        ``d ln|i - i_off| / dz`` in 1/Å and its standard error.
    intercept
        ``ln|i - i_off|`` at z = 0.
    phi_ev, phi_se_ev
        Apparent barrier height ``(slope / K)^2`` (eV) and its standard error.
    noise_a, offset_a, floor_a
        The curve's noise sigma, offset and fitting floor (A).
    used
        Mask of the fitted points, shape (N,).
    """

    curve: IzCurve
    slope_per_a: float
    slope_se_per_a: float
    intercept: float
    phi_ev: float
    phi_se_ev: float
    noise_a: float
    offset_a: float
    floor_a: float
    used: NDArray[np.bool_]

    @property
    def n_points(self) -> int:
        return int(self.used.sum())

    @property
    def z_fit_m(self) -> tuple[float, float]:
        """Smallest and largest fitted z (m)."""
        z = self.curve.z_m[self.used]
        return float(z.min()), float(z.max())


@dataclass(frozen=True)
class Combined:
    """Mean of several fits: ``phi_ev`` with standard error ``phi_se_ev`` over ``n`` curves."""

    phi_ev: float
    phi_se_ev: float
    n: int
    how: str


@dataclass(frozen=True)
class IzSummary:
    """Every curve's fit and the forward, backward and overall combinations."""

    fits: tuple[IzFit, ...]
    forward: Combined | None
    backward: Combined | None
    overall: Combined


def noise_sigma(current_a: ArrayLike) -> float:
    """Robust white-noise sigma from second differences: ``1.4826 MAD(d2) / sqrt(6)``."""
    i = np.asarray(current_a, float)
    if i.size < 5:
        raise InputError(f"an I(z) curve needs at least 5 points, got {i.size}")
    d2 = np.diff(i, 2)
    return float(1.4826 * np.median(np.abs(d2 - np.median(d2))) / math.sqrt(6.0))


def _offset(z_m: NDArray[np.float64], i: NDArray[np.float64], sigma: float) -> float:
    """Median current of the tail at the low-current end of z if it is flat, else 0."""
    n_tail = min(i.size, max(10, math.ceil(TAIL_FRACTION * i.size)))
    order = np.argsort(z_m, kind="stable")
    lo, hi = order[:n_tail], order[::-1][:n_tail]
    tail = lo if np.median(np.abs(i[lo])) < np.median(np.abs(i[hi])) else hi
    half = n_tail // 2
    # tail runs from the inside towards the end of the z axis
    inner, outer = i[tail[::-1][:half]], i[tail[::-1][half:]]
    if abs(float(np.median(inner) - np.median(outer))) >= 3.0 * sigma:
        return 0.0
    return float(np.median(i[tail]))


def fit_iz(curve: IzCurve, *, z_range_m: tuple[float, float] | None = None) -> IzFit:
    """Fit ``ln|i - i_off| = a + slope z`` over the points above the noise floor.

    Parameters
    ----------
    curve
        The curve (z in m, current in A).
    z_range_m
        Optional ``(z_min, z_max)`` in m restricting the fit further.

    Raises
    ------
    InputError
        Fewer than 3 points above the floor (and in the range), or a zero slope.
    """
    z = np.asarray(curve.z_m, float)
    i = np.asarray(curve.current_a, float)
    good = np.isfinite(z) & np.isfinite(i)
    if good.sum() < 5:
        raise InputError(f"{curve.label}: fewer than 5 finite points")
    sigma = noise_sigma(i[good])
    off = _offset(z[good], i[good], sigma)
    floor = FLOOR_SIGMAS * sigma
    amp = np.abs(i - off)
    used = good & (amp > floor)
    if z_range_m is not None:
        used &= (z >= z_range_m[0]) & (z <= z_range_m[1])
    n = int(used.sum())
    if n < 3:
        where = "" if z_range_m is None else f" in z {z_range_m[0] * 1e12:.4g}..{z_range_m[1] * 1e12:.4g} pm"
        raise InputError(
            f"{curve.label}: only {n} point(s) above the noise floor ({FLOOR_SIGMAS:g} x {sigma:.3g} A "
            f"around the offset {off:.3g} A){where}",
            expected="an I(z) curve that rises well above its noise (or a wider --z-range)",
        )
    za = z[used] / _M_PER_A
    ln = np.log(amp[used])
    zm = za.mean()
    sxx = float(np.sum((za - zm) ** 2))
    slope = float(np.sum((za - zm) * (ln - ln.mean())) / sxx)
    intercept = float(ln.mean() - slope * zm)
    resid = ln - (intercept + slope * za)
    se = math.sqrt(float(np.sum(resid**2)) / (n - 2) / sxx) if n > 2 else math.inf
    if slope == 0.0:
        raise InputError(f"{curve.label}: ln|I| does not change with z (slope 0)")
    phi = (slope / K_TUNNEL) ** 2
    return IzFit(curve, slope, se, intercept, phi, 2.0 * phi * se / abs(slope), sigma, off, floor, used)


def combine_fits(fits: Sequence[IzFit]) -> Combined:
    """Mean barrier height of several curves; standard error ``std/sqrt(n)`` (n >= 2)
    or the single fit's own standard error."""
    if not fits:
        raise InputError("no I(z) fits to combine")
    phis = np.array([f.phi_ev for f in fits])
    if len(fits) == 1:
        return Combined(float(phis[0]), fits[0].phi_se_ev, 1, "least-squares standard error")
    return Combined(float(phis.mean()), float(phis.std(ddof=1) / math.sqrt(len(fits))), len(fits),
                    "mean of the sweeps, standard error std/sqrt(n)")


def summarize_iz(curves: Sequence[IzCurve], *, z_range_m: tuple[float, float] | None = None) -> IzSummary:
    """Fit every curve; combine the single sweeps forward, backward and overall.

    Averaged curves (``[AVG]``) are fitted and reported but not combined when
    the single sweeps are present (they are the same data).
    """
    fits = tuple(fit_iz(c, z_range_m=z_range_m) for c in curves)
    singles = [f for f in fits if not f.curve.averaged] or list(fits)
    fwd = [f for f in singles if not f.curve.backward]
    bwd = [f for f in singles if f.curve.backward]
    return IzSummary(
        fits=fits,
        forward=combine_fits(fwd) if fwd else None,
        backward=combine_fits(bwd) if bwd else None,
        overall=combine_fits(singles),
    )
