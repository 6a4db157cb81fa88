"""The plant on a frequency grid: the one internal input of the PI maps.

A PI map needs the plant's complex response on a frequency grid, its
*unwrapped* phase (to find every -180 deg crossing, SPEC §5) and its DC gain
``C`` (to normalise ``G_img = C K / (1 + K G)``, eq. 3.19). Both a
:class:`~stmid.ResonantModel` and a measured
:class:`~stmid.FrequencyResponse` are turned into a :class:`PlantGrid`:

* model: a dense log grid chosen automatically (:func:`model_grid`) that
  resolves every lightly damped pair with ``points_per_bandwidth`` points per
  half-power bandwidth ``2 |zeta| f``; the phase is the exact analytic sum of
  the factors' phases (no unwrapping ambiguity), and the model stays attached
  so that phase crossings can be refined off the grid;
* FRD: its own grid; the phase is unwrapped from the lowest frequency and
  ``C`` is taken as the lowest-frequency point (overridable).

The sign of ``C`` is absorbed (SPEC §1): the grid holds ``sign(C) G`` and the
map is for ``sign(C) K``; :attr:`PlantGrid.sign` reports which sign was absorbed.
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Sequence
from dataclasses import dataclass, replace

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..errors import InputError, StmidWarning
from ..frd import FrequencyResponse
from ..model import ResonantModel
from ..running import running_median
from ..units import TWO_PI, mag_from_db

__all__ = [
    "PIMapWarning",
    "SparseGridWarning",
    "PlantGrid",
    "plant_grid",
    "model_grid",
    "model_phase_rad",
    "DEFAULT_POINTS_PER_DECADE",
    "DEFAULT_POINTS_PER_BANDWIDTH",
]

class PIMapWarning(StmidWarning):
    """A PI-map input or result is suspect (see the message)."""


class SparseGridWarning(PIMapWarning):
    """Measured data too sparse to resolve a -180 deg crossing."""


#: Lowest-frequency phase (deg) beyond which the sign of an FRD's DC gain is doubtful.
MAX_DC_PHASE_DEG = 45.0

#: Base density of the automatic model grid (log-spaced points per decade).
DEFAULT_POINTS_PER_DECADE = 200
#: Points per half-power bandwidth ``2 |zeta| f`` around every complex pair.
DEFAULT_POINTS_PER_BANDWIDTH = 40
#: Half-width of the densified window around a pair, in half-power bandwidths.
_WINDOW_BANDWIDTHS = 10.0


#: A phase change (deg) between neighbouring FRD points beyond which a resonance
#: (or anti-resonance) between them is taken as unresolved: a lightly damped pair
#: turns the phase by 180 deg within about two half-power bandwidths.
MAX_NEIGHBOUR_PHASE_STEP_DEG = 45.0


def some(items: Sequence[str], limit: int) -> str:
    """``"a, b, c and 4 more"``: the first ``limit`` items of a warning's list."""
    more = f" and {len(items) - limit} more" if len(items) > limit else ""
    return ", ".join(items[:limit]) + more


def _warn_unresolved_features(
    name: str, f_hz: NDArray[np.float64], phase_rad: NDArray[np.float64], phase_sd_rad: NDArray[np.float64] | None
) -> None:
    """One :class:`SparseGridWarning` for the intervals of a measured response
    across which the phase turns by more than :data:`MAX_NEIGHBOUR_PHASE_STEP_DEG`
    beyond the local trend (the median step of the 11 intervals around it, which
    is a delay's or a smooth roll-off's share) and, with variances, beyond four
    standard deviations of the step's noise: a resonance there is narrower than
    the grid, its peak may lie between the points and be higher than measured,
    so maps from these data can be optimistic."""
    step = np.diff(phase_rad)
    if step.size < 3:
        return
    trend = running_median(step, min(11, step.size))
    excess = np.degrees(np.abs(step - trend))
    bad = excess > MAX_NEIGHBOUR_PHASE_STEP_DEG
    if phase_sd_rad is not None:
        noise = np.degrees(np.hypot(phase_sd_rad[:-1], phase_sd_rad[1:]))
        bad &= excess > 4.0 * noise
    bad = np.flatnonzero(bad)
    step = np.degrees(np.abs(step))
    if bad.size == 0:
        return
    shown = some([f"{f_hz[k]:.4g}-{f_hz[k + 1]:.4g} Hz ({step[k]:.0f} deg)" for k in bad], 4)
    warnings.warn(
        f"{name}: the phase turns by more than {MAX_NEIGHBOUR_PHASE_STEP_DEG:g} deg between neighbouring "
        f"points at {shown}: a resonance there is narrower than the grid and its peak may be "
        "higher than measured, so ki_stability / ki_ringing from these data can be too high; measure "
        "more points there or map a fitted model",
        SparseGridWarning,
        stacklevel=4,
    )


def model_phase_rad(model: ResonantModel, w_rad_s: ArrayLike) -> NDArray[np.float64]:
    """Exact continuous phase (rad) of ``sign(C) G(j w)`` for a model.

    Sum of the factors' phases: ``-w T`` for the delay, ``+-atan(w / 2 pi f)``
    for real zeros/poles and ``+-atan2(2 zeta x, 1 - x^2)`` (``x = w / 2 pi f``)
    for complex pairs, each continuous in ``w``; the result is 0 at ``w = 0``.
    """
    w = np.asarray(w_rad_s, dtype=float)
    ph = -w * model.delay_s
    for z in model.real_zeros_hz:
        ph = ph + np.arctan(w / (TWO_PI * z))
    for p in model.real_poles_hz:
        ph = ph - np.arctan(w / (TWO_PI * p))
    for pz in model.zero_pairs:
        x = w / (TWO_PI * pz.hz)
        ph = ph + np.arctan2(2.0 * pz.damping * x, 1.0 - x * x)
    for pp in model.pole_pairs:
        x = w / (TWO_PI * pp.hz)
        ph = ph - np.arctan2(2.0 * pp.damping * x, 1.0 - x * x)
    return ph


def _features_hz(model: ResonantModel) -> list[float]:
    feats = [abs(f) for f in model.real_poles_hz + model.real_zeros_hz]
    feats += [p.hz for p in model.pole_pairs + model.zero_pairs]
    if model.delay_s > 0:
        feats.append(1.0 / (TWO_PI * model.delay_s))
    return feats


def model_grid(
    model: ResonantModel,
    *,
    f_min_hz: float | None = None,
    f_max_hz: float | None = None,
    points_per_decade: int = DEFAULT_POINTS_PER_DECADE,
    points_per_bandwidth: int = DEFAULT_POINTS_PER_BANDWIDTH,
    extra_hz: Sequence[float] = (),
) -> NDArray[np.float64]:
    """Automatic analysis grid (Hz) for a model.

    A log grid of ``points_per_decade`` from ``f_min_hz`` to ``f_max_hz``
    (defaults: 1/100 of the lowest and 100 times the highest pole, zero or
    ``1/(2 pi T)`` frequency, also covering ``extra_hz``), merged with, for
    each complex pair of frequency ``f`` and damping ``zeta``, uniformly spaced
    points ``2 |zeta| f / points_per_bandwidth`` apart over ``f (1 +- 20 |zeta|)``
    (ten half-power bandwidths either side, at most ``f (1 +- 0.5)``), so that
    ``zeta = 0.001`` resonances and anti-resonances are resolved.

    Returns
    -------
    ndarray, shape (N,)
        Strictly increasing frequencies in Hz.
    """
    if points_per_decade < 2 or points_per_bandwidth < 2:
        raise InputError("points_per_decade and points_per_bandwidth must be >= 2")
    feats = _features_hz(model) + [abs(float(f)) for f in extra_hz if f]
    lo = f_min_hz if f_min_hz is not None else (0.01 * min(feats) if feats else 0.1)
    hi = f_max_hz if f_max_hz is not None else (100.0 * max(feats) if feats else 1e5)
    if not (math.isfinite(lo) and math.isfinite(hi) and 0 < lo < hi):
        raise InputError(f"model grid needs 0 < f_min_hz < f_max_hz, got {lo!r} and {hi!r}")
    n = max(2, int(math.ceil(points_per_decade * math.log10(hi / lo))) + 1)
    parts = [np.geomspace(lo, hi, n)]
    for pair in model.pole_pairs + model.zero_pairs:
        bw = 2.0 * abs(pair.damping) * pair.hz
        half = min(_WINDOW_BANDWIDTHS * bw, 0.5 * pair.hz)
        step = bw / points_per_bandwidth
        if step <= 0:
            continue
        k = int(math.ceil(half / step))
        parts.append(pair.hz + step * np.arange(-k, k + 1))
    f = np.unique(np.concatenate(parts))
    f = f[(f >= lo) & (f <= hi)]
    # Drop near-duplicates so that log spacing stays well defined.
    keep = np.concatenate([[True], np.diff(np.log(f)) > 1e-12])
    return f[keep]


@dataclass(frozen=True, eq=False)
class PlantGrid:
    """A plant sampled on a grid, sign absorbed (internal representation).

    Attributes
    ----------
    f_hz
        Frequencies in Hz, shape (N,), strictly increasing.
    g
        ``sign * G(j 2 pi f)``, shape (N,), complex.
    phase_rad
        Unwrapped phase of ``g`` in rad, shape (N,), near 0 at low frequency.
    dc_gain
        ``|C|`` (linear, > 0) used in ``G_img = C K / (1 + K G)``.
    sign
        ``+1`` or ``-1``: the sign of ``C`` absorbed into the controller.
    name
        Label for plots and reports.
    model
        The model the grid was sampled from, or None for measured data; with
        a model, phase crossings are refined off the grid.
    """

    f_hz: NDArray[np.float64]
    g: NDArray[np.complex128]
    phase_rad: NDArray[np.float64]
    dc_gain: float
    sign: int
    name: str = ""
    model: ResonantModel | None = None

    @property
    def w_rad_s(self) -> NDArray[np.float64]:
        """Angular frequencies in rad/s, shape (N,)."""
        return TWO_PI * self.f_hz

    @property
    def dc_gain_db(self) -> float:
        """``20 log10 |C|``."""
        return 20.0 * math.log10(self.dc_gain)

    def with_dc_gain_db(self, dc_gain_db: float) -> PlantGrid:
        """Same dynamics with ``|C|`` set to ``dc_gain_db`` (``g`` rescaled)."""
        c = float(mag_from_db(dc_gain_db))
        if not (math.isfinite(c) and c > 0):
            raise InputError(f"DC gain must be finite, got {dc_gain_db!r} dB")
        k = c / self.dc_gain
        model = None if self.model is None else self.model.with_dc_gain_db(dc_gain_db)
        return replace(self, g=self.g * k, dc_gain=c, model=model)

    def exact(self, w_rad_s: NDArray[np.float64]) -> tuple[NDArray[np.complex128], NDArray[np.float64]]:
        """``(g, phase_rad)`` at arbitrary ``w_rad_s`` (models only)."""
        return self.exact_value(w_rad_s), model_phase_rad(self.model, w_rad_s)

    def exact_value(self, w_rad_s: NDArray[np.float64]) -> NDArray[np.complex128]:
        """``g`` at arbitrary ``w_rad_s`` (models only), without the phase."""
        if self.model is None:
            raise InputError("exact evaluation needs a model, this plant is measured data")
        return self.sign * self.model.evaluate_s(1j * w_rad_s)

    def below(self, f_max_hz: float) -> PlantGrid:
        """The part of the grid strictly below ``f_max_hz``."""
        keep = self.f_hz < f_max_hz
        if keep.sum() < 2:
            raise InputError(
                f"plant {self.name!r} has fewer than 2 points below {f_max_hz:g} Hz "
                f"(data {self.f_hz[0]:g}-{self.f_hz[-1]:g} Hz)"
            )
        return replace(self, f_hz=self.f_hz[keep], g=self.g[keep], phase_rad=self.phase_rad[keep])

    def with_point(self, f_hz: float) -> PlantGrid:
        """The grid with ``f_hz`` inserted (exact for a model; for data,
        interpolated in log-magnitude and unwrapped phase, linear in log f)."""
        if np.any(np.isclose(self.f_hz, f_hz, rtol=1e-12, atol=0.0)):
            return self
        if not (self.f_hz[0] < f_hz < self.f_hz[-1]):
            raise InputError(
                f"{f_hz:g} Hz is outside the data range of {self.name or 'the plant'} "
                f"({self.f_hz[0]:g}-{self.f_hz[-1]:g} Hz)"
            )
        if self.model is not None:
            g1, ph1 = self.exact(np.array([TWO_PI * f_hz]))
        else:
            x = np.log(self.f_hz)
            xn = math.log(f_hz)
            lm = np.interp(xn, x, np.log(np.abs(self.g)))
            ph = np.interp(xn, x, self.phase_rad)
            ph1 = np.array([ph])
            g1 = np.array([np.exp(lm + 1j * ph)])
        k = int(np.searchsorted(self.f_hz, f_hz))
        return replace(
            self,
            f_hz=np.insert(self.f_hz, k, f_hz),
            g=np.insert(self.g, k, g1[0]),
            phase_rad=np.insert(self.phase_rad, k, ph1[0]),
        )


def _check_stable(model: ResonantModel) -> None:
    if model.integrators:
        # the phase would start at -90 deg per integrator and K G have a double
        # integrator: no gain-margin map of the kind SPEC §5 draws
        raise InputError(
            f"model {model.name or ''} has {model.integrators} integrator(s): the PI maps of SPEC §5 "
            "are for a plant with a finite DC gain C (an STM scanner's); fit the plant without "
            "--integrators, or map the measured FRF",
            expected="a model with integrators = 0",
        )
    rhp = model.rhp_poles_hz
    if rhp:
        raise InputError(
            f"model {model.name or ''} has right-half-plane pole(s) at "
            f"{', '.join(f'{f:g} Hz' for f in rhp)}: the PI loop is unstable for "
            "every small ki and the gain-margin map of SPEC §5 does not apply",
            expected="an open-loop stable plant",
        )


def plant_grid(
    plant: ResonantModel | FrequencyResponse,
    *,
    f_hz: ArrayLike | None = None,
    dc_gain: float | None = None,
    extra_hz: Sequence[float] = (),
    points_per_decade: int = DEFAULT_POINTS_PER_DECADE,
    points_per_bandwidth: int = DEFAULT_POINTS_PER_BANDWIDTH,
) -> PlantGrid:
    """Sample a plant for the PI maps.

    Parameters
    ----------
    plant
        A :class:`~stmid.ResonantModel` or a measured
        :class:`~stmid.FrequencyResponse` of ``G`` (z de-embedded).
    f_hz
        Grid in Hz for a model (default :func:`model_grid`); must be None for
        an FRD, whose own grid is used.
    dc_gain
        Signed DC gain ``C`` of an FRD (default: the value at its lowest
        frequency, ``|h[0]|`` with the sign of ``Re h[0]``). Not allowed for a
        model (use ``ResonantModel.with_dc_gain_db``).
    extra_hz
        Frequencies the automatic model grid must also cover (bandwidth, corner
        frequencies).
    points_per_decade, points_per_bandwidth
        Density of the automatic model grid (:func:`model_grid`).
    """
    if isinstance(plant, ResonantModel):
        if dc_gain is not None:
            raise InputError("dc_gain is only for measured data; rescale a model with with_dc_gain_db")
        _check_stable(plant)
        if f_hz is None:
            f = model_grid(
                plant,
                points_per_decade=points_per_decade,
                points_per_bandwidth=points_per_bandwidth,
                extra_hz=extra_hz,
            )
        else:
            f = np.asarray(f_hz, dtype=float)
            FrequencyResponse(f, np.ones(f.shape, complex))  # validates the grid
        sign = 1 if plant.dc_gain > 0 else -1
        g = sign * plant.evaluate_s(1j * TWO_PI * f)
        return PlantGrid(
            f, g, model_phase_rad(plant, TWO_PI * f), abs(plant.dc_gain), sign,
            plant.name or "model", plant,
        )
    if isinstance(plant, FrequencyResponse):
        if f_hz is not None:
            raise InputError("f_hz is only for models; crop or interpolate the FRD instead")
        if len(plant) < 3:
            raise InputError(f"FRD {plant.name!r} has {len(plant)} points; a PI map needs at least 3")
        h0 = complex(plant.h[0])
        if dc_gain is None:
            c = abs(h0)
            sign = 1 if h0.real >= 0 else -1
            ph0 = math.degrees(math.atan2(sign * h0.imag, sign * h0.real))
            if abs(ph0) > MAX_DC_PHASE_DEG:
                warnings.warn(
                    f"{plant.name or 'FRD'}: phase at the lowest frequency {plant.f_hz[0]:g} Hz is "
                    f"{ph0:.0f} deg from the real axis, so the DC gain taken from it "
                    f"({sign * c:.4g}) is doubtful; give the DC gain explicitly (frd_dc_gain)",
                    PIMapWarning,
                    stacklevel=3,
                )
        else:
            if not (math.isfinite(dc_gain) and dc_gain != 0):
                raise InputError(f"dc_gain must be finite and non-zero, got {dc_gain!r}")
            c = abs(float(dc_gain))
            sign = 1 if dc_gain > 0 else -1
        g = sign * np.asarray(plant.h)
        phase = np.unwrap(np.angle(g))
        sd = None if plant.variance is None else np.sqrt(np.asarray(plant.variance) / 2.0) / np.abs(plant.h)
        _warn_unresolved_features(plant.name or "FRD", np.asarray(plant.f_hz, dtype=float), phase, sd)
        return PlantGrid(
            np.asarray(plant.f_hz, dtype=float), g, phase, c, sign,
            plant.name or "frd", None,
        )
    raise InputError(
        f"plant must be a ResonantModel or a FrequencyResponse, got {type(plant).__name__}"
    )
