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


#: The fitting tolerances: pair frequencies 0.5 %, dampings 15 % (or 3 sigma of the
#: stated uncertainty), DC gain 0.2 dB, delay 3 us; real corners 2 %.
F_RTOL = 0.005
DAMPING_RTOL = 0.15
DC_DB_ATOL = 0.2
DELAY_ATOL_S = 3e-6
REAL_RTOL = 0.02


def assert_recovers(model: ResonantModel, uncertainty, truth: ResonantModel) -> None:
    """The fitted ``model`` has ``truth``'s structure and its parameters within
    the fitting tolerances (``uncertainty``: the model-shaped sigma dict or None)."""
    import pytest

    m = model
    assert (len(m.pole_pairs), len(m.zero_pairs)) == (len(truth.pole_pairs), len(truth.zero_pairs))
    assert (len(m.real_poles_hz), len(m.real_zeros_hz)) == (len(truth.real_poles_hz), len(truth.real_zeros_hz))
    assert np.sign(m.dc_gain) == np.sign(truth.dc_gain)
    assert abs(m.dc_gain_db - truth.dc_gain_db) <= DC_DB_ATOL
    assert abs(m.delay_s - truth.delay_s) <= DELAY_ATOL_S
    for key in ("pole_pairs", "zero_pairs"):
        for k, (p, q) in enumerate(zip(getattr(m, key), getattr(truth, key))):
            assert p.hz == pytest.approx(q.hz, rel=F_RTOL), (key, k)
            sd = uncertainty[key][k]["damping"] if uncertainty is not None else 0.0
            assert abs(p.damping - q.damping) <= max(DAMPING_RTOL * abs(q.damping), 3 * sd), (key, k)
            assert np.sign(p.damping) == np.sign(q.damping), (key, k)
    for key in ("real_poles_hz", "real_zeros_hz"):
        for p, q in zip(getattr(m, key), getattr(truth, key)):
            assert p == pytest.approx(q, rel=REAL_RTOL), key
