"""The sweep engine's currents from the middle node (``engine.expm1_near``).

With many quadrature nodes the engine takes each node's current as
``e_m (1 + q(l_k - l_m))`` from the middle node's ``e_m = exp(l_m)`` while the
nodes' log currents lie within ``NEAR_SPREAD`` of it, and one libm exp per
node otherwise. The truths: libm's ``exp`` and ``expm1``, and the per-sample
loop of :mod:`stmid.sim.scalar` (numpy's exp at every node) on a plan whose
samples take both paths.
"""

from __future__ import annotations

import math

import numpy as np

from stmid.reference import pyadkin
from stmid.sim import scalar
from stmid.sim.engine import NEAR_MIN_NODES, NEAR_SPREAD, expm1_near
from stmid.sim.loop import StmLoop
from stmid.sim.plan import Band, SweepPlan
from stmid.sim.scalar import run_sweep_scalar
from stmid.sim.sweep import run_sweep

EPS = np.finfo(float).eps


def test_polynomial_is_expm1_to_an_eighth_of_an_ulp_of_one():
    """What ``e (1 + q)`` needs: ``q`` within a fraction of ``eps`` of
    ``expm1`` in absolute terms (its truncation, below 2.2e-17, is not small
    relative to ``q`` itself). Measured: largest error 0.125 eps."""
    rng = np.random.default_rng(11)
    ts = [*rng.uniform(-NEAR_SPREAD, NEAR_SPREAD, 100_000), NEAR_SPREAD, -NEAR_SPREAD]
    worst = max(abs(expm1_near.py_func(t) - math.expm1(t)) for t in ts)
    assert worst <= 0.25 * EPS
    assert expm1_near.py_func(0.0) == 0.0
    assert expm1_near.py_func(1e-300) == 1e-300


def test_current_from_the_middle_node_is_libms_exp_within_two_ulp():
    """``e_m + e_m q(l_k - l_m)`` as the engine forms it (the difference
    rounded, libm's exp of the middle node) against libm's ``exp(l_k)``, for
    log currents of -40..40 nepers. Measured: largest error 1.0 eps."""
    rng = np.random.default_rng(12)
    lm = rng.uniform(-40.0, 40.0, 50_000)
    lk = lm + rng.uniform(-NEAR_SPREAD, NEAR_SPREAD, lm.size)
    worst = 0.0
    for a, b in zip(lk, lm):
        em = math.exp(b)
        near = em + em * expm1_near.py_func(a - b)
        worst = max(worst, abs(near - math.exp(a)) / math.exp(a))
    assert worst <= 2.0 * EPS


def test_both_paths_equal_the_per_sample_loop(monkeypatch):
    """Pyadkin has enough nodes for the near path; a 0.2 Np injection around
    its resonance spreads the nodes' log currents beyond ``NEAR_SPREAD`` in
    part of the samples (measured 10 %; asserted 1-90 %), so both paths run.
    The engine equals the per-sample loop to 1e-9 (measured 8e-15)."""
    loop = StmLoop.from_model(pyadkin())
    n_nodes = loop.path.sigma_s.size + 1
    n_exp = n_nodes if loop._engine["w_r"][-1] != 0.0 else n_nodes - 1
    assert n_exp >= NEAR_MIN_NODES
    plan = SweepPlan(
        (Band(f_start_hz=3000.0, f_stop_hz=9000.0, points=3, amplitude_r=0.2, amplitude_u=1e-5, periods=10,
              settle_min_s=0.02),),
        averages=2,
    )
    spreads = []
    numpy_exp = np.exp

    def recording_exp(x, *args, **kwargs):  # the per-sample loop's node exponentials
        x = np.asarray(x)
        if x.shape == (n_nodes,):
            lk = x[:n_exp]
            spreads.append(float(np.max(np.abs(lk - lk[n_exp // 2]))))
        return numpy_exp(x, *args, **kwargs)

    monkeypatch.setattr(scalar.np, "exp", recording_exp)
    b = run_sweep_scalar(loop, plan, seed=3)
    monkeypatch.undo()
    wide = np.mean(np.array(spreads) > NEAR_SPREAD)
    assert 0.01 <= wide <= 0.9
    a = run_sweep(loop, plan, seed=3, batch_samples=3000)
    for key in a.frfs:
        np.testing.assert_allclose(a.frfs[key].h, b.frfs[key].h, rtol=1e-9, atol=0, err_msg=key)
