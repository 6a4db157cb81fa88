"""PI maps for plants, DC-gain families and robust regions (SPEC §5, Figs. 3.9-3.11)."""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, replace

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..errors import InputError
from ..frd import FrequencyResponse
from ..model import Pair, ResonantModel
from ..units import TWO_PI, mag_from_db
from ..validate import is_real
from .controller import ControllerShape
from .curves import map_rows
from .plant import DEFAULT_POINTS_PER_BANDWIDTH, PlantGrid, plant_grid
from .result import PICurves, PIMap
from .stability import warn_unknown_stability, warn_unresolved

__all__ = [
    "pi_map",
    "map_curves",
    "wc_grid",
    "required_grid_hz",
    "dc_gain_grid",
    "ki_crit_vs_dc_gain",
    "KiCritCurve",
    "resonance_variants",
    "DEFAULT_WC_RAD_S",
]

#: Default corner-frequency grid: 1e2 to 1e6 rad/s, 40 points per decade.
DEFAULT_WC_RAD_S = (1e2, 1e6, 161)

Plant = ResonantModel | FrequencyResponse


#: Most corner frequencies in one map (far beyond what a plot or a table resolves).
MAX_WC_POINTS = 100_000


def wc_grid(wc_min_rad_s: float, wc_max_rad_s: float, n_wc: int) -> NDArray[np.float64]:
    """Log-spaced corner frequencies (rad/s); refuses empty or inverted ranges."""
    if not 1 <= n_wc <= MAX_WC_POINTS:
        raise InputError(f"n_wc must be from 1 to {MAX_WC_POINTS}, got {n_wc}")
    if not (math.isfinite(wc_min_rad_s) and math.isfinite(wc_max_rad_s) and wc_min_rad_s > 0):
        raise InputError(f"wc range must be finite and > 0 rad/s, got {wc_min_rad_s!r}:{wc_max_rad_s!r}")
    if n_wc == 1:
        if wc_max_rad_s != wc_min_rad_s:
            raise InputError("n_wc = 1 needs wc_min = wc_max")
        return np.array([float(wc_min_rad_s)])
    if not wc_max_rad_s > wc_min_rad_s:
        raise InputError(
            f"wc range is empty or inverted: {wc_min_rad_s:g} to {wc_max_rad_s:g} rad/s",
            expected="wc_min < wc_max",
        )
    return np.geomspace(wc_min_rad_s, wc_max_rad_s, n_wc)


def dc_gain_grid(lo_db: float, hi_db: float, *, n: int = 5) -> NDArray[np.float64]:
    """``n`` DC gains from ``lo_db`` to ``hi_db`` inclusive (dB)."""
    if not (math.isfinite(lo_db) and math.isfinite(hi_db)) or hi_db < lo_db:
        raise InputError(f"DC-gain range {lo_db!r}:{hi_db!r} dB is empty or inverted", expected="A <= B")
    if n < 2 and hi_db != lo_db:
        raise InputError("a DC-gain range needs n >= 2")
    return np.linspace(lo_db, hi_db, n) if hi_db > lo_db else np.array([float(lo_db)])


def _check_settings(bandwidth_hz: float, ringing_db: float, tuning_db: float, back_off: float) -> None:
    for name, v in (("bandwidth_hz", bandwidth_hz), ("ringing_db", ringing_db), ("tuning_db", tuning_db)):
        if not (math.isfinite(v) and v > 0):
            raise InputError(f"{name} must be > 0, got {v!r}")
    if not (math.isfinite(back_off) and 0 < back_off <= 1):
        raise InputError(f"back_off must be in (0, 1], got {back_off!r}")


def _check_wc(wc: NDArray[np.float64]) -> None:
    if wc.ndim != 1 or wc.size == 0:
        raise InputError("wc_rad_s must be a non-empty 1-D grid")
    if not np.all(np.isfinite(wc)) or np.any(wc <= 0):
        raise InputError("wc_rad_s must be finite and > 0 rad/s")
    if np.any(np.diff(wc) <= 0):
        raise InputError("wc_rad_s must be strictly increasing", expected="wc_min < wc_max")


def map_curves(
    plant: PlantGrid,
    shape: ControllerShape,
    wc_rad_s: NDArray[np.float64],
    *,
    bandwidth_hz: float,
    ringing_db: float,
    tuning_db: float,
    back_off: float,
    stacklevel: int = 2,
) -> PICurves:
    """The four curves of one plant grid (already at its DC gain).

    The grid is cut below the Nyquist frequency for sampled analysis and the
    bandwidth frequency is inserted as a grid point; see
    :mod:`stmid.pimap.curves` for the definitions.
    """
    if bandwidth_hz >= shape.nyquist_hz:
        raise InputError(
            f"bandwidth {bandwidth_hz:g} Hz is at or above the Nyquist frequency "
            f"{shape.nyquist_hz:g} Hz of fs = {shape.fs_hz:g} Hz"
        )
    if not plant.f_hz[0] < bandwidth_hz < plant.f_hz[-1]:
        raise InputError(
            f"bandwidth {bandwidth_hz:g} Hz is outside the data range of {plant.name} "
            f"({plant.f_hz[0]:g}-{plant.f_hz[-1]:g} Hz)"
        )
    pg = plant.below(shape.nyquist_hz) if math.isfinite(shape.nyquist_hz) else plant
    pg = pg.with_point(bandwidth_hz)
    gammas = (float(mag_from_db(ringing_db)),) if tuning_db == ringing_db else (
        float(mag_from_db(ringing_db)), float(mag_from_db(tuning_db)))
    st, rings, bw = map_rows(pg, shape, wc_rad_s, gammas=gammas, bandwidth_hz=bandwidth_hz)
    warn_unresolved(pg.name, st.unresolved_hz, stacklevel=stacklevel)
    rg = rings[0]
    conv = back_off * rings[-1].ki
    unknown = None
    if pg.model is None:
        # a measured FRD that ends before the crossing: the limit is unknown
        unknown = np.isnan(st.ki)
        warn_unknown_stability(pg.name, float(pg.f_hz[-1]), wc_rad_s[unknown], wc_rad_s.size, stacklevel=stacklevel)
    return PICurves(
        pg.dc_gain_db, st.ki, bw, rg.ki, conv,
        plant=pg.name, sign_absorbed=pg.sign, f_crossing_hz=st.f_crossing_hz, f_peak_hz=rg.f_peak_hz,
        stability_unknown=unknown,
    )


def gain_list(dc_gain_db: float | Sequence[float]) -> list[float]:
    """DC gains in dB as a list: one number or a non-empty sequence of them
    (a number was "not iterable"; an empty list gave a map of no curves)."""
    if is_real(dc_gain_db):
        return [float(dc_gain_db)]
    try:
        gains = [float(g) for g in dc_gain_db]
    except (TypeError, ValueError):
        raise InputError(f"dc_gain_db must be a number or a sequence of numbers (dB), got {dc_gain_db!r}") from None
    if not gains:
        raise InputError("dc_gain_db is empty: give at least one DC gain (dB), or None for the plant's own")
    return gains


def check_sampled_curves(
    model: ResonantModel, shape: ControllerShape, maps: Sequence[PICurves], bandwidth_hz: float, *, stacklevel: int
) -> None:
    """:func:`stmid.pimap.aliasing.warn_aliasing` at the frequencies that set
    the sampled ``maps`` of ``model``: their -180 deg crossings and ringing
    peaks, the bandwidth; where a map found no crossing below Nyquist (an
    infinite ki_stability) also the band up to half the Nyquist frequency,
    where the images may put one."""
    from .aliasing import warn_aliasing

    fs = float(shape.fs_hz)
    parts = [np.array([bandwidth_hz])]
    for c in maps:
        parts += [x for x in (c.f_crossing_hz, c.f_peak_hz) if x is not None]
        if c.f_crossing_hz is None or not np.isfinite(c.f_crossing_hz).all():
            parts.append(np.geomspace(min(bandwidth_hz, 0.25 * fs) / 10.0, 0.25 * fs, 40))
    warn_aliasing(model, fs, np.concatenate(parts), stacklevel=stacklevel + 1)


def plant_list(plant) -> list:
    """One plant or a sequence of them (models or measured responses)."""
    if isinstance(plant, ResonantModel | FrequencyResponse):
        return [plant]
    if isinstance(plant, Mapping):
        raise InputError("a plant is a ResonantModel or a FrequencyResponse, got a dict",
                         expected="ResonantModel.from_dict(d) for a model's dict")
    try:
        plants = list(plant)
    except TypeError:
        raise InputError(f"a plant is a ResonantModel or a FrequencyResponse, got {type(plant).__name__}") from None
    if not plants:
        raise InputError("no plant given")
    bad = [type(p).__name__ for p in plants if not isinstance(p, ResonantModel | FrequencyResponse)]
    if bad:
        raise InputError(f"a plant is a ResonantModel or a FrequencyResponse, got {bad[0]}",
                         expected="read_model(path) or read_frf(path)")
    return plants


def required_grid_hz(bandwidth_hz: float, wc_rad_s: NDArray[np.float64], shape: ControllerShape) -> tuple[float, ...]:
    """Frequencies (Hz) a model's grid must hold exactly: the bandwidth
    threshold, the ends of the corner-frequency range and the notches."""
    return (bandwidth_hz, wc_rad_s[0] / TWO_PI, wc_rad_s[-1] / TWO_PI, *(n.hz for n in shape.notches))


def pi_map(
    plant: Plant | Sequence[Plant],
    *,
    wc_rad_s: ArrayLike | None = None,
    dc_gain_db: Sequence[float] | None = None,
    bandwidth_hz: float = 200.0,
    ringing_db: float = 5.0,
    tuning_db: float = 5.0,
    back_off: float = 0.5,
    controller: ControllerShape | None = None,
    f_hz: ArrayLike | None = None,
    frd_dc_gain: float | None = None,
    points_per_bandwidth: int = DEFAULT_POINTS_PER_BANDWIDTH,
) -> PIMap:
    """PI parameter-space map(s) for ``K = ki (1/s + 1/wc)`` (SPEC §5, seed §3.4).

    Parameters
    ----------
    plant
        A :class:`~stmid.ResonantModel`, a measured
        :class:`~stmid.FrequencyResponse` of ``G``, or a sequence of them (a
        plant set, e.g. :func:`resonance_variants`).
    wc_rad_s
        Corner frequencies (rad/s), strictly increasing; default
        :data:`DEFAULT_WC_RAD_S` (1e2-1e6 rad/s, 161 points).
    dc_gain_db
        DC gains ``20 log10 |C|`` to map each plant at (dynamics fixed, sign
        kept); default: each plant's own. Use :func:`dc_gain_grid` for a range.
    bandwidth_hz
        Requested closed-loop bandwidth (default 200 Hz, Table 4.1).
    ringing_db
        Ringing threshold above the DC value of ``G_img`` (default 5 dB, Fig. 3.9).
    tuning_db, back_off
        Conventional tuning ``ki_conv = back_off * ki_ring(tuning_db)``
        (defaults 5 dB and 0.5).
    controller
        The controller around the PI as one
        :class:`~stmid.pimap.controller.ControllerShape`: continuous analysis
        or sampled-data at ``fs_hz`` (discretisation, extra delay samples),
        and fixed notch filters in series (maps of ``K = ki (1/s + 1/wc) N(s)``,
        :class:`~stmid.pimap.Notch`), e.g. ``ControllerShape.make(analysis=
        "sampled", fs_hz=50e3, notch_hz=(8250.0,))``. Default: continuous, no
        notch (the seed's maps).
    f_hz
        Analysis grid for models (Hz); default an automatic grid
        (:func:`~stmid.pimap.plant.model_grid`).
    frd_dc_gain
        Signed DC gain of measured plants (default: their lowest-frequency point).
    points_per_bandwidth
        Automatic model grid density at complex pairs.

    Returns
    -------
    PIMap
        One :class:`PICurves` per (plant, DC gain), plants outermost.

    Warns
    -----
    SparseGridWarning
        Measured data too sparse at a crossing that sets ``ki_stability``.
    """
    _check_settings(bandwidth_hz, ringing_db, tuning_db, back_off)
    shape = ControllerShape.resolve(controller)
    wc = np.asarray(wc_grid(*DEFAULT_WC_RAD_S) if wc_rad_s is None else wc_rad_s, dtype=float)
    wc = np.atleast_1d(wc)
    _check_wc(wc)
    plants = plant_list(plant)
    if frd_dc_gain is not None and not any(isinstance(p, FrequencyResponse) for p in plants):
        raise InputError("frd_dc_gain applies to measured responses; every plant given is a model",
                         expected="ResonantModel.with_dc_gain_db to rescale a model")
    extra = required_grid_hz(bandwidth_hz, wc, shape)
    maps = []
    for p in plants:
        grid = plant_grid(
            p, f_hz=f_hz, dc_gain=frd_dc_gain if isinstance(p, FrequencyResponse) else None,
            extra_hz=extra, points_per_bandwidth=points_per_bandwidth,
        )
        if math.isfinite(shape.nyquist_hz) and grid.model is not None and f_hz is None:
            grid = grid.below(shape.nyquist_hz)
        gains = [grid.dc_gain_db] if dc_gain_db is None else gain_list(dc_gain_db)
        first = len(maps)
        for gdb in gains:
            g = grid if gdb == grid.dc_gain_db else grid.with_dc_gain_db(gdb)
            maps.append(
                map_curves(
                    g, shape, wc, bandwidth_hz=bandwidth_hz, ringing_db=ringing_db,
                    tuning_db=tuning_db, back_off=back_off, stacklevel=3,
                )
            )
        if shape.analysis == "sampled" and isinstance(p, ResonantModel):
            check_sampled_curves(p, shape, maps[first:], bandwidth_hz, stacklevel=3)
    return PIMap(wc, float(bandwidth_hz), float(ringing_db), float(tuning_db), float(back_off), shape, tuple(maps))


@dataclass(frozen=True, eq=False)
class KiCritCurve:
    """Critical ``ki`` versus DC gain at a fixed ``wc`` (Fig. 3.11).

    Attributes
    ----------
    dc_gain_db
        DC gains, dB, shape (K,).
    ki_ringing, ki_stability
        Critical integrator gains (1/s), shape (K,), NaN where missing.
    wc_rad_s, ringing_db
        The fixed corner frequency and the ringing threshold.
    plant
        Plant label.
    """

    dc_gain_db: NDArray[np.float64]
    ki_ringing: NDArray[np.float64]
    ki_stability: NDArray[np.float64]
    wc_rad_s: float
    ringing_db: float
    plant: str = ""


def ki_crit_vs_dc_gain(
    plant: Plant,
    *,
    dc_gain_db: ArrayLike,
    wc_rad_s: float = 1e4,
    ringing_db: float = 10.0,
    controller: ControllerShape | None = None,
) -> KiCritCurve:
    """``ki_ring`` and ``ki_stab`` at one ``wc`` for several DC gains (Fig. 3.11:
    ``wc = 10 krad/s``, 10 dB threshold), with the controller of :func:`pi_map`."""
    gains = np.atleast_1d(np.asarray(dc_gain_db, dtype=float))
    shape = ControllerShape.resolve(controller)
    m = pi_map(
        plant, wc_rad_s=[float(wc_rad_s)], dc_gain_db=list(gains), ringing_db=ringing_db,
        tuning_db=ringing_db, controller=shape, bandwidth_hz=_safe_bandwidth(plant, shape.fs_hz),
    )
    return KiCritCurve(
        gains,
        np.array([c.ki_ringing[0] for c in m.maps]),
        np.array([c.ki_stability[0] for c in m.maps]),
        float(wc_rad_s),
        float(ringing_db),
        m.maps[0].plant,
    )


def _safe_bandwidth(plant: Plant, fs_hz: float | None) -> float:
    """A bandwidth inside the data range (the Fig. 3.11 curve does not use it)."""
    if isinstance(plant, FrequencyResponse):
        return float(math.sqrt(plant.f_hz[0] * plant.f_hz[min(2, len(plant) - 1)]))
    return 200.0 if fs_hz is None else min(200.0, 0.1 * fs_hz)


def resonance_variants(
    model: ResonantModel, *, spread: float = 0.1, n: int = 3
) -> tuple[ResonantModel, ...]:
    """Copies of ``model`` with every complex pair's frequency scaled together
    by factors ``linspace(1 - spread, 1 + spread, n)`` (SPEC §3: resonances move
    up to +-10 %); a one-parameter family, not every combination."""
    if not (0 < spread < 1) or n < 2:  # spread 0 or one variant: copies of the model
        raise InputError(f"need 0 < spread < 1 and n >= 2, got {spread!r}, {n!r}")
    out = []
    for k in np.linspace(1 - spread, 1 + spread, n):
        out.append(
            replace(
                model,
                pole_pairs=tuple(Pair(p.hz * k, p.damping) for p in model.pole_pairs),
                zero_pairs=tuple(Pair(p.hz * k, p.damping) for p in model.zero_pairs),
                name=f"{model.name or 'model'} x{k:.3g}",
            )
        )
    return tuple(out)
