"""Convex robust PI (and PI + notch) design from models or measured FRDs (SPEC §5).

Controller (linear in the parameters ``x = (ki, kp)``)::

    K(jw) = (ki I(jw) + kp) H(jw),   wc = ki / kp,

with ``I = 1/s`` (continuous) or the digital integrator, and ``H`` the fixed
part: optional notch filters of fixed shape at chosen frequencies
(:class:`~stmid.pimap.Notch`: the notch frequencies, depth and width are
set by the user, only ``ki`` and ``kp`` are designed) and, for sampled-data
analysis, the hold and sample delays. A fixed notch shape keeps the
controller inside the family ``ki P(jw; wc)`` of the PI maps, so every design
is verified with the exact curves of :mod:`stmid.pimap`.

Problem, for every plant ``G_i`` (DC gain ``C_i``) and every frequency of the
design grid::

    maximise ki
    s.t.  |1 + L_i| >= 1 / S_max            (modulus margin, ||S||_inf <= S_max)
          |C_i K| <= gamma |1 + L_i|        (||G_img||_inf <= gamma)

Both constraints are non-convex; they are replaced by the standard inner
convex approximation around the previous iterate ``L0`` (the frequency-domain
data-driven approach of A. Karimi and G. Galdos, "Fixed-order H-infinity
controller design for nonparametric models by convex optimization",
Automatica 2010; A. Karimi and Y. Zhu, "Robust H-infinity controller design
using frequency-domain data", IFAC 2014; A. Karimi and C. Kammer, Automatica
2017), using
``|z| >= Re{conj(z0) z} / |z0|``::

    Re{conj(1 + L0)(1 + L)} / |1 + L0| >= 1 / S_max              (linear)
    |C_i K| <= gamma Re{conj(1 + L0)(1 + L)} / |1 + L0|           (second-order cone)

Each convex problem (solved with cvxpy) contains the previous iterate, so the
objective never decreases, and its constraint keeps ``1 + L`` in a half-plane
at every grid frequency along the way, so the Nyquist winding (stability) of
the stabilising initial controller is kept. Maximising ``ki`` maximises the
low-frequency loop gain ``|L| ~ ki |C| / w`` and, through ``ki_bandwidth``,
the closed-loop bandwidth; the achieved -3 dB bandwidth is reported per plant.

The design grid is coarser than the analysis grid; after convergence the
design is verified on the full analysis grid with the exact curves. Where
verification fails, the frequencies of the violations are added to the design
grid and the iteration resumes (at most ``max_rounds`` times). Constraints use
thresholds tightened by ``margin_db`` so that the verified design is strictly
inside the requested ones.
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Sequence
from dataclasses import dataclass, replace
from typing import Any

import numpy as np
from numpy.typing import NDArray

from .errors import InputError, StmidError, StmidWarning
from .frd import FrequencyResponse
from .model import ResonantModel
from .pimap.controller import ControllerShape
from .pimap.curves import map_rows
from .pimap.family import (
    DEFAULT_WC_RAD_S,
    check_sampled_curves,
    gain_list,
    map_curves,
    plant_list,
    required_grid_hz,
    wc_grid,
)
from .pimap.plant import PlantGrid, plant_grid
from .pimap.result import PICurves, PIMap
from .units import TWO_PI, mag_from_db

__all__ = ["robust_pi_design", "RobustDesign", "PlantCheck", "DesignError", "DesignWarning", "loop_figures"]

Plant = ResonantModel | FrequencyResponse


class DesignError(StmidError, ArithmeticError):
    """The convex design could not start or a convex step failed."""


class DesignWarning(StmidWarning):
    """The final design is not admissible for every plant (see its checks)."""


@dataclass(frozen=True)
class PlantCheck:
    """Exact verification of a design on one plant (analysis grid).

    Attributes
    ----------
    plant, dc_gain_db
        Plant label and ``20 log10 |C|``.
    ki_stability, ki_ringing, ki_bandwidth
        Exact curves of :mod:`stmid.pimap` at the design ``wc`` (1/s; NaN missing).
    admissible
        ``ki_bandwidth < ki < min(ki_stability, ki_ringing)`` (:meth:`PIMap.admissible`).
    sensitivity_ok
        ``||S||_inf <= S_max`` on the analysis grid.
    bandwidth_hz
        First -3 dB crossing of ``|G_img|`` (Hz, log-interpolated; NaN if none).
    peak_db
        ``||G_img||_inf`` on the analysis grid, dB above DC.
    gain_margin_db
        ``20 log10(ki_stability / ki)``.
    phase_margin_deg
        Smallest ``|180 deg + angle L|`` (wrapped) over all gain crossovers
        ``|L| = 1``: the least phase rotation, either way, that puts a
        crossover on -1 (deg).
    max_sensitivity_db
        ``||S||_inf`` in dB (its inverse is the modulus margin).
    """

    plant: str
    dc_gain_db: float
    ki_stability: float
    ki_ringing: float
    ki_bandwidth: float
    admissible: bool
    sensitivity_ok: bool
    bandwidth_hz: float
    peak_db: float
    gain_margin_db: float
    phase_margin_deg: float
    max_sensitivity_db: float

    def to_dict(self) -> dict[str, Any]:
        return {k: _num(v) for k, v in self.__dict__.items()}


def _num(v: Any) -> Any:
    if isinstance(v, float | np.floating):
        return float(v) if math.isfinite(v) else None
    if isinstance(v, np.bool_):
        return bool(v)
    return v


@dataclass(frozen=True)
class RobustDesign:
    """Result of :func:`robust_pi_design`.

    Attributes
    ----------
    ki, kp, wc_rad_s
        The controller ``K = (ki I + kp) H = ki (I + 1/wc) H``; ``ki`` in 1/s,
        ``kp`` dimensionless (times the plant input/output units), ``wc`` rad/s.
        Signs: applied to ``sign(C) G`` (see ``sign_absorbed`` per plant).
    controller
        The fixed part ``H`` (analysis, notches).
    checks
        One exact :class:`PlantCheck` per plant.
    iterations, converged, history_ki
        Convex iterations run, whether ``ki`` settled to ``tol``, ``ki`` per iteration.
    rounds
        Verification rounds (design grid refinements + 1).
    ringing_db, max_sensitivity_db, bandwidth_hz, margin_db
        The requested thresholds and the tightening used inside the design.
    """

    ki: float
    kp: float
    wc_rad_s: float
    controller: ControllerShape
    checks: tuple[PlantCheck, ...]
    iterations: int
    converged: bool
    history_ki: tuple[float, ...]
    rounds: int
    ringing_db: float
    max_sensitivity_db: float
    bandwidth_hz: float
    margin_db: float
    sign_absorbed: tuple[int, ...] = ()

    @property
    def admissible(self) -> bool:
        """Admissible and within the sensitivity bound for every plant."""
        return all(c.admissible and c.sensitivity_ok for c in self.checks)

    def to_dict(self) -> dict[str, Any]:
        """JSON form (``design.json``)."""
        c = self.controller
        return {
            "stmid_design": 1,
            "controller": {
                "form": "ki*(I(s) + 1/wc)*H(s)",
                "ki": self.ki,
                "kp": self.kp,
                "wc_rad_s": self.wc_rad_s,
                "analysis": c.analysis,
                "fs_hz": c.fs_hz,
                "discretisation": c.discretisation,
                "extra_delay_samples": c.extra_delay_samples,
                "notches": [{"hz": n.hz, "damping": n.damping, "depth_db": n.depth_db} for n in c.notches],
                "sign_absorbed": list(self.sign_absorbed),
            },
            "requirements": {
                "ringing_db": self.ringing_db,
                "max_sensitivity_db": self.max_sensitivity_db,
                "bandwidth_hz": self.bandwidth_hz,
                "design_margin_db": self.margin_db,
            },
            "admissible": self.admissible,
            "iterations": self.iterations,
            "converged": self.converged,
            "rounds": self.rounds,
            "history_ki": list(self.history_ki),
            "plants": [ch.to_dict() for ch in self.checks],
        }

    def _sign_line(self) -> str:
        """Which sign of C the design absorbed (SPEC §1: every report says so)."""
        if self.sign_absorbed and all(sg < 0 for sg in self.sign_absorbed):
            return (f"sign: C < 0, absorbed (the design acts on -G): the physical PI has ki = {-self.ki:.5g} 1/s, "
                    f"kp = {-self.kp:.5g}")
        return "sign: C > 0, none absorbed"

    def report(self) -> str:
        """Human-readable table, one row per plant."""
        head = (
            f"robust PI design: ki = {self.ki:.5g} 1/s, kp = {self.kp:.5g}, wc = {self.wc_rad_s:.5g} rad/s "
            f"({self.controller.describe()}); {self.iterations} iterations, "
            f"{'converged' if self.converged else 'NOT converged'}, {self.rounds} verification round(s)\n"
            f"requirements: ||G_img|| <= {self.ringing_db:g} dB, ||S|| <= {self.max_sensitivity_db:g} dB; "
            f"bandwidth reported against {self.bandwidth_hz:g} Hz\n"
            f"{self._sign_line()}\n"
        )
        rows = [
            f"{'plant':<22} {'C dB':>7} {'bw Hz':>8} {'peak dB':>8} {'GM dB':>7} {'PM deg':>7} "
            f"{'|S| dB':>7} {'ki_stab':>8} {'ki_ring':>8} {'ki_bw':>8}  ok"
        ]
        for c in self.checks:
            rows.append(
                f"{c.plant[:22]:<22} {c.dc_gain_db:7.2f} {c.bandwidth_hz:8.1f} {c.peak_db:8.2f} "
                f"{c.gain_margin_db:7.2f} {c.phase_margin_deg:7.1f} {c.max_sensitivity_db:7.2f} "
                f"{c.ki_stability:8.4g} {c.ki_ringing:8.4g} {c.ki_bandwidth:8.4g}  "
                f"{'yes' if c.admissible and c.sensitivity_ok else 'NO'}"
            )
        return head + "\n".join(rows)


# ---------------------------------------------------------------- loop figures
def loop_figures(
    plant: PlantGrid, shape: ControllerShape, ki: float, wc_rad_s: float
) -> dict[str, float]:
    """Bandwidth (Hz), ``||G_img||_inf`` (dB), ``||S||_inf`` (dB) and phase
    margin (deg) of ``K = ki P(.; wc)`` on the plant's grid."""
    w = plant.w_rad_s
    p, php = shape.response(w, wc_rad_s)
    k = ki * p
    loop = k * plant.g
    gi = np.abs(plant.dc_gain * k / (1.0 + loop))
    s = np.abs(1.0 / (1.0 + loop))
    below = np.nonzero(gi < 1.0 / math.sqrt(2.0))[0]
    if below.size and below[0] > 0:
        j = below[0]
        x0, x1 = math.log(w[j - 1]), math.log(w[j])
        y0, y1 = math.log(gi[j - 1]), math.log(gi[j])
        t = (math.log(1.0 / math.sqrt(2.0)) - y0) / (y1 - y0)
        bw = math.exp(x0 + t * (x1 - x0)) / TWO_PI
    else:
        bw = math.nan
    lm = np.log(np.abs(loop))
    ph = plant.phase_rad + php
    idx = np.nonzero(np.sign(lm[:-1]) != np.sign(lm[1:]))[0]
    pms = []
    for j in idx:
        t = -lm[j] / (lm[j + 1] - lm[j])
        phase = ph[j] + t * (ph[j + 1] - ph[j])
        pms.append(abs((math.degrees(phase) + 180.0 + 180.0) % 360.0 - 180.0))
    return {
        "bandwidth_hz": bw,
        "peak_db": 20.0 * math.log10(gi.max()),
        "max_sensitivity_db": 20.0 * math.log10(s.max()),
        "phase_margin_deg": min(pms) if pms else math.nan,
    }


def _check(
    plant: PlantGrid, shape: ControllerShape, ki: float, wc: float, *,
    ringing_db: float, bandwidth_hz: float, s_max_db: float,
) -> tuple[PlantCheck, PICurves]:
    """The exact verification of ``ki``, ``wc`` on ``plant``, and the curves it rests on."""
    curves = map_curves(
        plant, shape, np.array([wc]), bandwidth_hz=bandwidth_hz, ringing_db=ringing_db,
        tuning_db=ringing_db, back_off=1.0, stacklevel=4,
    )
    pm = PIMap(np.array([wc]), bandwidth_hz, ringing_db, ringing_db, 1.0, shape, (curves,))
    fig = loop_figures(plant, shape, ki, wc)
    check = PlantCheck(
        plant=plant.name,
        dc_gain_db=plant.dc_gain_db,
        ki_stability=float(curves.ki_stability[0]),
        ki_ringing=float(curves.ki_ringing[0]),
        ki_bandwidth=float(curves.ki_bandwidth[0]),
        admissible=bool(pm.admissible(ki, wc)[()]),
        sensitivity_ok=fig["max_sensitivity_db"] <= s_max_db,
        bandwidth_hz=fig["bandwidth_hz"],
        peak_db=fig["peak_db"],
        gain_margin_db=20.0 * math.log10(curves.ki_stability[0] / ki) if math.isfinite(curves.ki_stability[0]) else math.inf,
        phase_margin_deg=fig["phase_margin_deg"],
        max_sensitivity_db=fig["max_sensitivity_db"],
    )
    return check, curves


# ---------------------------------------------------------------- convex core
@dataclass
class _Block:
    """Design-grid data of one plant: the regressors of L and C K."""

    phi_g: NDArray[np.complex128]  # (n, 2): [I H g, H g]
    c_phi: NDArray[np.complex128]  # (n, 2): C [I H, H]
    f_hz: NDArray[np.float64]


def _block(plant: PlantGrid, shape: ControllerShape) -> _Block:
    w = plant.w_rad_s
    # P(w; wc) = I(w) H(w) + H(w)/wc: two evaluations separate I H and H.
    p1, _ = shape.response(w, 1.0)
    p2, _ = shape.response(w, 0.5)
    h = p2 - p1  # = H (1/0.5 - 1/1)
    ih = p1 - h
    phi = np.stack([ih, h], axis=1)
    return _Block(phi * plant.g[:, None], plant.dc_gain * phi, plant.f_hz)


def _worst(blocks: Sequence[_Block], x: NDArray[np.float64], gamma: float) -> tuple[float, float]:
    """Largest ``|S|`` and ``|G_img| / gamma`` over the design grids at ``x``."""
    s_max, r_max = 0.0, 0.0
    for b in blocks:
        one_l = 1.0 + b.phi_g @ x
        s_max = max(s_max, float(np.max(1.0 / np.abs(one_l))))
        r_max = max(r_max, float(np.max(np.abs(b.c_phi @ x) / np.abs(one_l))) / gamma)
    return s_max, r_max


class _Convex:
    """The parameterised cvxpy problem of one design round (compiled once)."""

    def __init__(self, blocks: Sequence[_Block], scale: NDArray[np.float64], gamma: float, s_max: float):
        import cvxpy as cp

        self.blocks = blocks
        self.scale = scale
        n = sum(b.f_hz.size for b in blocks)
        self.n = n
        self.y = cp.Variable(2, nonneg=True)
        self.a = cp.Parameter((n, 2))
        self.b = cp.Parameter(n)
        ck = np.concatenate([b.c_phi for b in blocks]) * scale[None, :]
        lin = self.a @ self.y + self.b
        cons = [
            lin >= 1.0 / s_max,
            cp.SOC(gamma * lin, cp.vstack([ck.real @ self.y, ck.imag @ self.y]), axis=0),
        ]
        self.problem = cp.Problem(cp.Maximize(self.y[0]), cons)
        self.phi_g = np.concatenate([b.phi_g for b in blocks]) * scale[None, :]

    def step(self, y0: NDArray[np.float64]) -> NDArray[np.float64]:
        import cvxpy as cp

        one_l0 = 1.0 + self.phi_g @ y0
        u = np.conj(one_l0) / np.abs(one_l0)
        self.a.value = np.real(u[:, None] * self.phi_g)
        self.b.value = np.real(u)
        try:
            self.problem.solve(solver=cp.CLARABEL)
        except cp.error.SolverError as exc:
            raise DesignError(f"convex solver failed: {exc}") from None
        if self.problem.status not in ("optimal", "optimal_inaccurate") or self.y.value is None:
            raise DesignError(f"convex step ended with status {self.problem.status!r}")
        return np.maximum(np.asarray(self.y.value, dtype=float), 0.0)


def _start(
    blocks: Sequence[_Block], grids: Sequence[PlantGrid], shape: ControllerShape,
    wc: NDArray[np.float64], gamma: float, s_max: float,
) -> NDArray[np.float64]:
    """A feasible initial (ki, kp): half the robust ringing/stability limit at
    the best wc of the map, scaled down until ||S|| and ||G_img|| hold."""
    up = np.full(wc.shape, np.inf)
    for g in grids:
        stab, (ring,), _ = map_rows(g, shape, wc, gammas=(gamma,))  # P and G_lp once for both
        st, rg = stab.ki, ring.ki
        up = np.minimum(up, np.fmin(np.where(np.isnan(st), np.inf, st), np.where(np.isnan(rg), np.inf, rg)))
    if not np.any(np.isfinite(up)):
        raise DesignError("no finite stability or ringing limit on the wc grid: cannot pick a starting PI")
    k = int(np.argmax(np.where(np.isfinite(up), up, -np.inf)))
    x = np.array([0.5 * up[k], 0.5 * up[k] / wc[k]])
    for _ in range(60):
        s_w, r_w = _worst(blocks, x, gamma)
        if s_w <= s_max and r_w <= 1.0:
            return x
        x = 0.7 * x
    raise DesignError("could not find a starting PI meeting the sensitivity bound (is S_max > 1?)")


def robust_pi_design(
    plants: Plant | Sequence[Plant],
    *,
    dc_gain_db: Sequence[float] | None = None,
    ringing_db: float = 5.0,
    max_sensitivity_db: float = 6.0,
    bandwidth_hz: float = 200.0,
    controller: ControllerShape | None = None,
    frd_dc_gain: float | None = None,
    wc_rad_s: NDArray[np.float64] | None = None,
    design_points_per_decade: int = 60,
    design_points_per_bandwidth: int = 8,
    design_max_points: int = 1500,
    margin_db: float = 0.05,
    max_iter: int = 40,
    tol: float = 1e-5,
    max_rounds: int = 4,
) -> RobustDesign:
    """Robust PI (+ fixed notches) maximising ``ki`` for a set of plants (module doc).

    Parameters
    ----------
    plants
        Models and/or measured FRDs of ``G`` (one or several).
    dc_gain_db
        DC gains (dB) at which every plant is included (e.g. the ends and middle
        of 48-60 dB); default each plant's own.
    ringing_db
        Bound on ``||G_img||_inf`` above DC (dB, > 0).
    max_sensitivity_db
        Bound on ``||S||_inf`` (dB, > 0; 6 dB is a modulus margin of 0.5).
    bandwidth_hz
        Bandwidth used to report ``ki_bandwidth`` and admissibility (Hz).
    controller
        The controller around the PI, as for :func:`~stmid.pimap.pi_map`:
        continuous or sampled-data loop and fixed notch filters in series
        (:class:`~stmid.pimap.ControllerShape`, :class:`~stmid.pimap.Notch`);
        default continuous, no notch.
    frd_dc_gain
        Signed DC gain of measured plants (default: lowest-frequency point).
    wc_rad_s
        ``wc`` grid used to choose the starting controller (default 1e2-1e6 rad/s).
    design_points_per_decade, design_points_per_bandwidth
        Density of the (coarser) design grid for models.
    design_max_points
        Measured plants with more points start from a subset of this size
        (evenly spread indices plus every local extremum of ``|G|`` and its
        neighbours); verification rounds add the points where bounds fail.
    margin_db
        Tightening of both bounds inside the convex problem (dB, > 0: at 0 the
        design lies on the bound it is verified against).
    max_iter, tol
        Convex iterations per round and the relative change of ``ki`` that ends them.
    max_rounds
        Verification rounds (each adds the frequencies of violations).

    Returns
    -------
    RobustDesign
        With one exact :class:`PlantCheck` per plant and DC gain.

    Raises
    ------
    DesignError
        No stabilising start or a solver failure.
    InputError
        Bad thresholds, no plant, or plants whose DC gains have opposite signs.

    Warns
    -----
    DesignWarning
        The design is still not admissible for every plant after ``max_rounds``
        (e.g. the bandwidth is unreachable at the lowest DC gain); the result
        says which plants fail.
    """
    for name, v in (("ringing_db", ringing_db), ("max_sensitivity_db", max_sensitivity_db), ("bandwidth_hz", bandwidth_hz)):
        if not (math.isfinite(v) and v > 0):
            raise InputError(f"{name} must be > 0, got {v!r}")
    if not (0 < margin_db < min(ringing_db, max_sensitivity_db)):
        # 0 puts the design on the bound it is verified against, where rounding
        # decides (ki 1e-6 above ki_ring: "NOT admissible" after 4 rounds)
        raise InputError(f"margin_db must be in (0, {min(ringing_db, max_sensitivity_db):g}), got {margin_db!r}",
                         expected="a small tightening such as the default 0.05 dB")
    shape = ControllerShape.resolve(controller)
    wc = wc_grid(*DEFAULT_WC_RAD_S) if wc_rad_s is None else np.asarray(wc_rad_s, dtype=float)
    items = plant_list(plants)
    extra = required_grid_hz(bandwidth_hz, wc, shape)
    full: list[PlantGrid] = []
    coarse: list[PlantGrid] = []
    for p in items:
        kw: dict[str, Any] = {"dc_gain": frd_dc_gain} if isinstance(p, FrequencyResponse) else {"extra_hz": extra}
        g_full = plant_grid(p, **kw)
        g_coarse = (
            plant_grid(p, extra_hz=extra, points_per_decade=design_points_per_decade,
                       points_per_bandwidth=design_points_per_bandwidth)
            if isinstance(p, ResonantModel) else _thinned(g_full, design_max_points)
        )
        if math.isfinite(shape.nyquist_hz):
            g_full, g_coarse = g_full.below(shape.nyquist_hz), g_coarse.below(shape.nyquist_hz)
        gains = [g_full.dc_gain_db] if dc_gain_db is None else gain_list(dc_gain_db)
        for gdb in gains:
            full.append(g_full.with_dc_gain_db(gdb))
            coarse.append(g_coarse.with_dc_gain_db(gdb))
    if len({g.sign for g in full}) > 1:
        by_sign = {sg: sorted({g.name for g in full if g.sign == sg}) for sg in (1, -1)}
        raise InputError(
            f"the plants' DC gains have opposite signs (C > 0: {', '.join(by_sign[1])}; C < 0: "
            f"{', '.join(by_sign[-1])}): one PI cannot serve both, it is negative feedback for one sign only",
            expected="plants whose C has one sign",
        )
    gamma = float(mag_from_db(ringing_db - margin_db))
    s_max = float(mag_from_db(max_sensitivity_db - margin_db))
    s_max_db = max_sensitivity_db

    x = _start([_block(g, shape) for g in coarse], coarse, shape, wc, gamma, s_max)
    history = [float(x[0])]
    iterations, converged = 0, False
    for rnd in range(1, max_rounds + 1):
        blocks = [_block(g, shape) for g in coarse]
        s_w, r_w = _worst(blocks, x, gamma)
        while s_w > s_max or r_w > 1.0:  # added grid points may cut the previous design
            x = 0.9 * x
            s_w, r_w = _worst(blocks, x, gamma)
        scale = np.maximum(x, 1e-300)
        convex = _Convex(blocks, scale, gamma, s_max)
        y = np.ones(2)
        converged = False
        for _ in range(max_iter):
            y_new = convex.step(y)
            iterations += 1
            history.append(float(y_new[0] * scale[0]))
            change = abs(y_new[0] - y[0]) / max(y[0], 1e-300)
            y = y_new
            if change <= tol:
                converged = True
                break
        x = y * scale
        if x[1] <= 0:
            raise DesignError("design converged to kp = 0 (a pure integrator); wc = ki/kp is undefined")
        wc_d = float(x[0] / x[1])
        verified = [
            _check(g, shape, float(x[0]), wc_d, ringing_db=ringing_db, bandwidth_hz=bandwidth_hz, s_max_db=s_max_db)
            for g in full
        ]
        checks = [c for c, _ in verified]
        bad = [i for i, c in enumerate(checks) if not (c.ki_ringing > x[0] and c.ki_stability > x[0] and c.sensitivity_ok)]
        if not bad:
            break
        if rnd == max_rounds:
            break
        coarse = [_refined(coarse[i], full[i], shape, x, wc_d) if i in bad else coarse[i] for i in range(len(coarse))]
    if shape.analysis == "sampled":  # the sampled loop's images (stmid.pimap.aliasing), on the final curves
        for g, (_, curves) in zip(full, verified):
            if g.model is not None:
                check_sampled_curves(g.model, shape, [curves], bandwidth_hz, stacklevel=2)
    result = RobustDesign(
        ki=float(x[0]), kp=float(x[1]), wc_rad_s=float(x[0] / x[1]), controller=shape,
        checks=tuple(checks), iterations=iterations, converged=converged, history_ki=tuple(history),
        rounds=rnd, ringing_db=float(ringing_db), max_sensitivity_db=float(max_sensitivity_db),
        bandwidth_hz=float(bandwidth_hz), margin_db=float(margin_db),
        sign_absorbed=tuple(g.sign for g in full),
    )
    if not result.admissible:
        failed = ", ".join(f"{c.plant} at {c.dc_gain_db:.1f} dB" for c in result.checks if not (c.admissible and c.sensitivity_ok))
        warnings.warn(
            f"robust design is not admissible for {failed} after {rnd} verification round(s)",
            DesignWarning,
            stacklevel=2,
        )
    return result


def _thinned(plant: PlantGrid, n_max: int) -> PlantGrid:
    """Subset of a measured grid: evenly spread indices plus local extrema of |G|."""
    n = plant.f_hz.size
    if n <= n_max:
        return plant
    mag = np.abs(plant.g)
    ext = np.nonzero(((mag[1:-1] > mag[:-2]) & (mag[1:-1] > mag[2:])) | ((mag[1:-1] < mag[:-2]) & (mag[1:-1] < mag[2:])))[0] + 1
    idx = np.unique(np.concatenate([np.linspace(0, n - 1, n_max).round().astype(int), ext - 1, ext, ext + 1]))
    return replace(plant, f_hz=plant.f_hz[idx], g=plant.g[idx], phase_rad=plant.phase_rad[idx])


def _refined(coarse: PlantGrid, full: PlantGrid, shape: ControllerShape, x: NDArray[np.float64], wc: float) -> PlantGrid:
    """Add to the design grid the full-grid points where |S| or |G_img| is
    largest (and their neighbours)."""
    w = full.w_rad_s
    p, _ = shape.response(w, wc)
    loop = x[0] * p * full.g
    gi = np.abs(full.dc_gain * x[0] * p / (1 + loop))
    s = np.abs(1 / (1 + loop))
    picks = set()
    for v in (gi, s):
        for j in np.argsort(v)[-8:]:
            picks.update({max(j - 1, 0), int(j), min(j + 1, w.size - 1)})
    idx = np.array(sorted(picks))
    f = np.concatenate([coarse.f_hz, full.f_hz[idx]])
    g = np.concatenate([coarse.g, full.g[idx]])
    ph = np.concatenate([coarse.phase_rad, full.phase_rad[idx]])
    order = np.argsort(f, kind="stable")
    f, g, ph = f[order], g[order], ph[order]
    keep = np.concatenate([[True], np.diff(f) > 0])
    return replace(coarse, f_hz=f[keep], g=g[keep], phase_rad=ph[keep])
