"""The batched lane engine against the straightforward per-sample loop."""

from __future__ import annotations

import numpy as np
import pytest

from stmid.reference import lyding, omicron, pyadkin
from stmid.sim.loop import StmLoop
from stmid.sim.plan import Band, SweepPlan
from stmid.sim.scalar import run_sweep_scalar
from stmid.sim.sweep import run_sweep


@pytest.mark.parametrize("make", [pyadkin, lyding, omicron])
@pytest.mark.parametrize("record", ["analog", "digital"])
def test_batched_equals_per_sample_loop(make, record):
    """Same plan, seed and noise: the compiled engine (fused matrix, runs in
    batches over threads) equals the per-sample loop built from the sampled
    path's own matrices to 1e-9 (measured ~1e-14): checks the fused matrix,
    delay line, initial states and batching."""
    loop = StmLoop.from_model(make())
    plan = SweepPlan(
        (Band(f_start_hz=300.0, f_stop_hz=9000.0, points=3, amplitude_r=0.05, amplitude_u=1e-5, periods=10,
              settle_min_s=0.02),),
        averages=2,
    )
    a = run_sweep(loop, plan, seed=3, record=record, batch_samples=3000)
    b = run_sweep_scalar(loop, plan, seed=3, record=record)
    for key in a.frfs:
        np.testing.assert_allclose(a.frfs[key].h, b.frfs[key].h, rtol=1e-9, atol=0, err_msg=key)
    assert a.simulated_time_s == b.simulated_time_s


@pytest.mark.parametrize("record", ["analog", "digital"])
def test_without_a_preamplifier_pole_every_node_weighs(record):
    """A model with no real pole: no pre-amplifier bandwidth, so ``V`` is the
    end-of-interval current (the engine takes the exponential of that node
    too); same comparison as above (measured 4e-14)."""
    from dataclasses import replace

    loop = StmLoop.from_model(replace(omicron(), real_poles_hz=()))
    assert loop.preamp.pole_hz is None and loop._engine["w_r"][-1] != 0.0
    plan = SweepPlan(
        (Band(f_start_hz=300.0, f_stop_hz=9000.0, points=3, amplitude_r=0.05, amplitude_u=1e-5, periods=10,
              settle_min_s=0.02),),
        averages=2,
    )
    a = run_sweep(loop, plan, seed=3, record=record)
    b = run_sweep_scalar(loop, plan, seed=3, record=record)
    for key in a.frfs:
        np.testing.assert_allclose(a.frfs[key].h, b.frfs[key].h, rtol=1e-9, atol=0, err_msg=key)
