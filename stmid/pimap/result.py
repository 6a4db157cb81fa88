"""`PIMap`: the curves of one or several maps on a common ``wc`` grid (SPEC §5, §7)."""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..errors import InputError
from .controller import ControllerShape, Notch

__all__ = ["BestPI", "PICurves", "PIMap", "PIMAP_SCHEMA_VERSION"]

PIMAP_SCHEMA_VERSION = 1


def _ro(a: ArrayLike) -> NDArray[np.float64]:
    out = np.array(a, dtype=float)
    out.setflags(write=False)
    return out


def _json_list(a: NDArray[np.float64]) -> list[float | None]:
    return [float(v) if math.isfinite(v) else None for v in np.asarray(a, dtype=float)]


def _from_json_list(v: Any, n: int, key: str) -> NDArray[np.float64]:
    if not isinstance(v, list) or len(v) != n:
        raise InputError(f"pimap key {key!r} must be a list of {n} numbers or nulls")
    try:
        return np.array([np.nan if x is None else float(x) for x in v])
    except (TypeError, ValueError):
        raise InputError(f"pimap key {key!r} holds a value that is not a number or null") from None


@dataclass(frozen=True)
class BestPI:
    """The largest admissible integrator gain of a map (:meth:`PIMap.best`).

    Attributes
    ----------
    ki
        Largest admissible ``ki`` on the grid, 1/s (inf when that ``wc`` has no upper limit).
    wc_rad_s
        The ``wc`` where it is reached, rad/s.
    ki_bandwidth
        The bandwidth limit there, 1/s.
    wc_min_rad_s, wc_max_rad_s
        The range of ``wc`` that admits any ``ki``.
    """

    ki: float
    wc_rad_s: float
    ki_bandwidth: float
    wc_min_rad_s: float
    wc_max_rad_s: float


@dataclass(frozen=True, eq=False)
class PICurves:
    """The curves of one plant at one DC gain, each shape (M,) over ``wc``.

    Attributes
    ----------
    dc_gain_db
        ``20 log10 |C|`` the map was computed for.
    ki_stability, ki_bandwidth, ki_ringing, ki_conventional
        Curves in 1/s; NaN where the value does not exist in the searched
        frequency range (null in JSON).
    plant
        Plant label.
    sign_absorbed
        ``-1`` when the plant's DC gain is negative and ``-G`` with ``-K`` was
        analysed; ``+1`` otherwise.
    f_crossing_hz
        Frequency of the -180 deg crossing that sets ``ki_stability``.
    f_peak_hz
        Frequency where ``|G_img|`` reaches the ringing threshold at ``ki_ringing``.
    stability_unknown
        True where ``ki_stability`` could not be determined: a measured FRD
        that ends before the crossing that would set it. There the stability
        limit is unknown, not absent, and no ``ki`` is admissible (a safety
        map never errs on the optimistic side). None for model plants, whose
        missing crossing means no limit.
    """

    dc_gain_db: float
    ki_stability: NDArray[np.float64]
    ki_bandwidth: NDArray[np.float64]
    ki_ringing: NDArray[np.float64]
    ki_conventional: NDArray[np.float64]
    plant: str = ""
    sign_absorbed: int = 1
    f_crossing_hz: NDArray[np.float64] | None = None
    f_peak_hz: NDArray[np.float64] | None = None
    stability_unknown: NDArray[np.bool_] | None = None

    def __post_init__(self) -> None:
        for name in ("ki_stability", "ki_bandwidth", "ki_ringing", "ki_conventional", "f_crossing_hz", "f_peak_hz"):
            v = getattr(self, name)
            if v is not None:
                object.__setattr__(self, name, _ro(v))
        if self.stability_unknown is not None:
            unknown = np.array(self.stability_unknown, dtype=bool)
            if unknown.shape != self.ki_stability.shape:
                raise InputError(f"stability_unknown has shape {unknown.shape}, expected {self.ki_stability.shape}")
            unknown.setflags(write=False)
            object.__setattr__(self, "stability_unknown", unknown)
        object.__setattr__(self, "dc_gain_db", float(self.dc_gain_db))

    @property
    def upper(self) -> NDArray[np.float64]:
        """``min(ki_stability, ki_ringing)``; a missing curve sets no limit
        (inf), an unknown stability limit (``stability_unknown``) admits nothing (NaN)."""
        st = np.where(np.isnan(self.ki_stability), np.inf, self.ki_stability)
        if self.stability_unknown is not None:
            st = np.where(self.stability_unknown, np.nan, st)
        rg = np.where(np.isnan(self.ki_ringing), np.inf, self.ki_ringing)
        return np.minimum(st, rg)

    @property
    def lower(self) -> NDArray[np.float64]:
        """``ki_bandwidth``; missing (bandwidth unreachable) becomes inf (nothing admissible)."""
        return np.where(np.isnan(self.ki_bandwidth), np.inf, self.ki_bandwidth)

    def to_dict(self) -> dict[str, Any]:
        d: dict[str, Any] = {
            "dc_gain_db": self.dc_gain_db,
            "ki_stability": _json_list(self.ki_stability),
            "ki_bandwidth": _json_list(self.ki_bandwidth),
            "ki_ringing": _json_list(self.ki_ringing),
            "ki_conventional": _json_list(self.ki_conventional),
            "plant": self.plant,
            "sign_absorbed": self.sign_absorbed,
        }
        if self.stability_unknown is not None:
            d["ki_stability_unknown"] = [bool(x) for x in self.stability_unknown]
        if self.f_crossing_hz is not None:
            d["f_crossing_hz"] = _json_list(self.f_crossing_hz)
        if self.f_peak_hz is not None:
            d["f_peak_hz"] = _json_list(self.f_peak_hz)
        return d


def _interp_loglog(x: NDArray[np.float64], y: NDArray[np.float64], xq: NDArray[np.float64]) -> NDArray[np.float64]:
    """Interpolate ``y(x)`` linearly in log-log at ``xq``; inf stays inf, NaN outside ``x``."""
    lx = np.log(x)
    with np.errstate(divide="ignore", invalid="ignore"):
        ly = np.log(y)
    lq = np.log(xq)
    if x.size == 1:
        return np.where(np.isclose(xq, x[0], rtol=1e-12), y[0], np.nan)
    i = np.clip(np.searchsorted(lx, lq) - 1, 0, x.size - 2)
    t = (lq - lx[i]) / (lx[i + 1] - lx[i])
    y0, y1 = ly[i], ly[i + 1]
    with np.errstate(invalid="ignore"):
        v = np.where(t <= 0, y0, np.where(t >= 1, y1, y0 + t * (y1 - y0)))
        both_inf = np.isposinf(y0) & np.isposinf(y1)
        v = np.where(both_inf, np.inf, v)
    out = np.exp(v)
    inside = (lq >= lx[0] - 1e-12) & (lq <= lx[-1] + 1e-12)
    return np.where(inside, out, np.nan)


@dataclass(frozen=True, eq=False)
class PIMap:
    """PI parameter-space maps on a common ``wc`` grid (SPEC §5).

    Attributes
    ----------
    wc_rad_s
        Corner frequencies, shape (M,), rad/s, strictly increasing.
    bandwidth_hz
        Requested closed-loop bandwidth (first -3 dB crossing of ``G_img``), Hz.
    ringing_db
        Ringing threshold on ``||G_img||_inf`` above its DC value, dB.
    tuning_db, back_off
        Conventional tuning model: ``ki_conv = back_off * ki_ring(tuning_db)``.
    controller
        Controller shape (continuous or sampled, notches).
    maps
        One :class:`PICurves` per plant and DC gain.
    """

    wc_rad_s: NDArray[np.float64]
    bandwidth_hz: float
    ringing_db: float
    tuning_db: float
    back_off: float
    controller: ControllerShape = field(default_factory=ControllerShape)
    maps: tuple[PICurves, ...] = ()

    def __post_init__(self) -> None:
        wc = _ro(self.wc_rad_s)
        object.__setattr__(self, "wc_rad_s", wc)
        object.__setattr__(self, "maps", tuple(self.maps))
        for m in self.maps:
            if m.ki_stability.shape != wc.shape:
                raise InputError(f"map at {m.dc_gain_db:g} dB has {m.ki_stability.size} points, wc grid {wc.size}")

    def __len__(self) -> int:
        return len(self.maps)

    def _select(self, index: int | None) -> Sequence[PICurves]:
        if not self.maps:
            raise InputError("PI map holds no curves")
        return self.maps if index is None else [self.maps[index]]

    def upper(self, index: int | None = None) -> NDArray[np.float64]:
        """Upper admissible ``ki`` per ``wc``: of map ``index``, or the minimum
        over all maps (robust region) when ``index`` is None."""
        return np.min([m.upper for m in self._select(index)], axis=0)

    def lower(self, index: int | None = None) -> NDArray[np.float64]:
        """Lower admissible ``ki`` per ``wc`` (``ki_bandwidth``; max over maps when None)."""
        return np.max([m.lower for m in self._select(index)], axis=0)

    def admissible(self, ki: ArrayLike, wc_rad_s: ArrayLike, *, index: int | None = None) -> NDArray[np.bool_]:
        """Whether ``(ki, wc)`` lies in the admissible region (SPEC §5).

        Admissible means ``ki_bandwidth < ki < min(ki_stability, ki_ringing)``
        for map ``index``, or for every map (robust) when ``index`` is None.
        Between grid points the curves are interpolated linearly in log-log;
        outside the ``wc`` grid the answer is False. A missing stability or
        ringing value of a model sets no limit; a stability limit a measured
        FRD cannot determine (``stability_unknown``) and a missing bandwidth
        value (bandwidth unreachable) admit nothing.

        Parameters
        ----------
        ki
            Integrator gains, 1/s (broadcast against ``wc_rad_s``).
        wc_rad_s
            Corner frequencies, rad/s.
        """
        ki_a, wc_a = np.broadcast_arrays(np.asarray(ki, dtype=float), np.asarray(wc_rad_s, dtype=float))
        ok = np.ones(ki_a.shape, dtype=bool)
        for m in self._select(index):
            up = _interp_loglog(self.wc_rad_s, m.upper, wc_a)
            lo = _interp_loglog(self.wc_rad_s, m.lower, wc_a)
            with np.errstate(invalid="ignore"):
                ok &= (ki_a > lo) & (ki_a < up) & np.isfinite(lo) & (ki_a > 0)
        return ok

    def best(self, index: int | None = None) -> BestPI | None:
        """The largest admissible ``ki`` on the ``wc`` grid and where (of map
        ``index``, or robust over all maps when None), with the ``wc`` range
        that admits anything; None when nothing is admissible. A ``wc`` whose
        upper limit is absent (inf) admits ``ki`` but has no largest one."""
        up, lo = self.upper(index), self.lower(index)
        with np.errstate(invalid="ignore"):
            ok = np.isfinite(lo) & (lo < up)
        if not ok.any():
            return None
        finite = ok & np.isfinite(up)
        k = int(np.argmax(np.where(finite, up, -np.inf))) if finite.any() else int(np.argmax(ok))
        wc_ok = self.wc_rad_s[ok]
        return BestPI(float(up[k]), float(self.wc_rad_s[k]), float(lo[k]), float(wc_ok[0]), float(wc_ok[-1]))

    def region_area(self, index: int | None = None) -> float:
        """Area of the admissible region in (log10 wc, linear ki), in 1/s per decade.

        Integrated with the trapezoidal rule over the ``wc`` grid; a ``wc``
        where the upper limit is missing (inf) contributes nothing.
        """
        up, lo = self.upper(index), self.lower(index)
        width = np.where(np.isfinite(up) & np.isfinite(lo), np.maximum(up - lo, 0.0), 0.0)
        x = np.log10(self.wc_rad_s)
        if x.size < 2:
            return 0.0
        return float(np.sum(0.5 * (width[1:] + width[:-1]) * np.diff(x)))

    # ------------------------------------------------------------------ JSON
    def to_dict(self) -> dict[str, Any]:
        """The ``pimap.json`` contract of SPEC §7 plus extra keys (settings,
        plant labels, robust region, crossing and peak frequencies)."""
        c = self.controller
        return {
            "stmid_pimap": PIMAP_SCHEMA_VERSION,
            "bandwidth_hz": self.bandwidth_hz,
            "ringing_db": self.ringing_db,
            "tuning_db": self.tuning_db,
            "back_off": self.back_off,
            "controller": {
                "analysis": c.analysis,
                "fs_hz": c.fs_hz,
                "discretisation": c.discretisation,
                "extra_delay_samples": c.extra_delay_samples,
                "notches": [{"hz": n.hz, "damping": n.damping, "depth_db": n.depth_db} for n in c.notches],
            },
            "wc_rad_s": [float(v) for v in self.wc_rad_s],
            "maps": [m.to_dict() for m in self.maps],
            "robust": {
                "ki_lower": _json_list(self.lower()) if self.maps else [],
                "ki_upper": _json_list(self.upper()) if self.maps else [],
            },
        }

    @classmethod
    def from_dict(cls, d: Mapping[str, Any]) -> PIMap:
        """Inverse of :meth:`to_dict` (extra keys optional)."""
        if d.get("stmid_pimap") != PIMAP_SCHEMA_VERSION:
            raise InputError(
                f"not an stmid PI map (stmid_pimap = {d.get('stmid_pimap')!r})",
                expected=f"stmid_pimap = {PIMAP_SCHEMA_VERSION}",
            )
        for k in ("bandwidth_hz", "ringing_db", "wc_rad_s", "maps"):
            if k not in d:
                raise InputError(f"pimap lacks key {k!r}")
        wc = _from_json_list(d["wc_rad_s"], len(d["wc_rad_s"]) if isinstance(d["wc_rad_s"], list) else -1, "wc_rad_s")
        n = wc.size
        maps = []
        for i, m in enumerate(d["maps"]):
            try:
                dc = float(m["dc_gain_db"])
            except (KeyError, TypeError, ValueError):
                raise InputError(f"pimap maps[{i}] lacks a numeric 'dc_gain_db'") from None
            curves = {
                k: _from_json_list(m.get(k), n, f"maps[{i}].{k}")
                for k in ("ki_stability", "ki_bandwidth", "ki_ringing", "ki_conventional")
            }
            extra = {
                k: _from_json_list(m[k], n, f"maps[{i}].{k}") for k in ("f_crossing_hz", "f_peak_hz") if k in m
            }
            unknown = m.get("ki_stability_unknown")
            if unknown is not None and not (
                isinstance(unknown, list) and len(unknown) == n and all(isinstance(x, bool) for x in unknown)
            ):
                raise InputError(f"pimap maps[{i}].ki_stability_unknown must be {n} booleans")
            maps.append(
                PICurves(dc, **curves, plant=str(m.get("plant", "")), sign_absorbed=int(m.get("sign_absorbed", 1)),
                         stability_unknown=None if unknown is None else np.array(unknown, bool), **extra)
            )
        cd = d.get("controller") or {}
        shape = ControllerShape(
            cd.get("analysis", "continuous"),
            cd.get("fs_hz"),
            cd.get("discretisation", "backward_euler"),
            int(cd.get("extra_delay_samples", 0)),
            tuple(Notch(float(x["hz"]), float(x["damping"]), float(x["depth_db"])) for x in cd.get("notches", [])),
        )
        return cls(
            wc,
            float(d["bandwidth_hz"]),
            float(d["ringing_db"]),
            float(d.get("tuning_db", d["ringing_db"])),
            float(d.get("back_off", 0.5)),
            shape,
            tuple(maps),
        )
