"""Synthetic measured plant responses for the fit tests (generated here, from
the reference models of stmid.reference, never from the fitter)."""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from stmid.frd import FrequencyResponse
from stmid.model import Pair, ResonantModel


def log_grid(n_points: int = 600, f_min_hz: float = 10.0, f_max_hz: float = 20000.0) -> np.ndarray:
    """Plain log-spaced grid (no knowledge of the resonances)."""
    return np.geomspace(f_min_hz, f_max_hz, n_points)


def relative_std(f_hz: np.ndarray, *, rel_hi: float = 0.005, rel_lo: float = 0.02, f_knee_hz: float = 40.0) -> np.ndarray:
    """Closed-loop-like noise: relative std ``rel_lo`` at low frequency falling
    to ``rel_hi`` well above ``f_knee_hz``."""
    return rel_hi + (rel_lo - rel_hi) * f_knee_hz / (f_knee_hz + f_hz)


def noisy_response(
    model: ResonantModel,
    *,
    f_hz: np.ndarray | None = None,
    seed: int = 0,
    rel_hi: float = 0.005,
    rel_lo: float = 0.02,
    with_variance: bool = True,
) -> FrequencyResponse:
    """``model`` on ``f_hz`` plus circular complex Gaussian noise of known
    complex variance ``(rel |h|)^2``."""
    f = log_grid() if f_hz is None else f_hz
    h = model.response(f).h
    var = (relative_std(f, rel_hi=rel_hi, rel_lo=rel_lo) * np.abs(h)) ** 2
    rng = np.random.default_rng(seed)
    noise = np.sqrt(var / 2.0) * (rng.standard_normal(f.size) + 1j * rng.standard_normal(f.size))
    return FrequencyResponse(f, h + noise, var if with_variance else None, name=model.name)


def moved(model: ResonantModel, factor: float, dc_gain_db: float) -> ResonantModel:
    """Every pole/zero frequency scaled by ``factor`` and |C| set to ``dc_gain_db``
    (the day-to-day variation of SPEC §3: +-10 %, 48-60 dB)."""
    m = replace(
        model,
        real_poles_hz=tuple(p * factor for p in model.real_poles_hz),
        real_zeros_hz=tuple(z * factor for z in model.real_zeros_hz),
        pole_pairs=tuple(Pair(p.hz * factor, p.damping) for p in model.pole_pairs),
        zero_pairs=tuple(Pair(p.hz * factor, p.damping) for p in model.zero_pairs),
    )
    return m.with_dc_gain_db(dc_gain_db)
