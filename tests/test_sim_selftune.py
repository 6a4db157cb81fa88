"""Self-tuning PI (4.16) and a varying LBH in the simulated loop; Fig. 4.4 demonstration."""

import math
from dataclasses import replace

import numpy as np
import pytest

from stmid.cli import main
from stmid.errors import InputError
from stmid.io.recording import write_columns
from stmid.lbh import gap_modulation_lbh
from stmid.lbh.lanes import LaneTracker
from stmid.reference import pyadkin
from stmid.sim.junction import Junction
from stmid.sim.loop import StmLoop, run_block
from stmid.sim.selftune import (
    Dither,
    LaneTuner,
    SelfTuning,
    ctilde_truth,
    dither_amplitude,
    rail_log_v,
    run_tuned,
    run_tuned_block,
)

FS = 50_000.0


@pytest.fixture(scope="module")
def loop():
    return StmLoop.from_model(pyadkin(), fs_hz=FS)


def test_inverted_or_bad_saturation_limits_are_refused():
    with pytest.raises(InputError, match="inverted"):
        SelfTuning(factor_min=2.0, factor_max=0.5)
    with pytest.raises(InputError, match="inverted"):
        SelfTuning(factor_min=1.0, factor_max=1.0)
    with pytest.raises(InputError):
        SelfTuning(factor_min=0.0)
    with pytest.raises(InputError):
        SelfTuning(gamma=0.0)


def test_unit_factor_and_constant_lbh_reproduce_run_block(loop):
    n, lanes = 600, 2
    rng = np.random.default_rng(0)
    sp = loop.log_setpoint + 0.02 * np.sin(2 * np.pi * 1000 * np.arange(n) / FS)[:, None] * np.ones(lanes)
    u = np.zeros((n, lanes))
    d = np.zeros((n, lanes))
    noise = rng.standard_normal((n, lanes)) * 1e-4
    a = run_block(loop, loop.new_lanes(np.zeros(lanes)), setpoint=sp, command=u, disturbance_log=d, noise_v=noise)
    b = run_tuned_block(loop, loop.new_lanes(np.zeros(lanes)), setpoint=sp, command=u, disturbance_log=d,
                        k_ratio=None, noise_v=noise)
    np.testing.assert_allclose(b.w, a.w, rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(b.y, a.y, rtol=1e-12, atol=1e-15)


def test_per_sample_lbh_equals_a_junction_built_at_that_lbh(loop):
    # phi = 9 eV through k_ratio must equal a loop whose junction has phi = 9 eV
    # (its engine has k = 1.025 * 3 built in); same mechanics (phi_nominal 4 eV).
    other = StmLoop.from_model(pyadkin(), fs_hz=FS, junction=Junction(phi_ev=9.0))
    n = 800
    t = np.arange(n) / FS
    r = 0.02 * np.sin(2 * np.pi * 1000 * t)
    dist = 0.3 * np.sin(2 * np.pi * 50 * t)
    a = run_tuned(other, n_steps=n, r=r, disturbance_a=dist, seed=4)
    b = run_tuned(loop, n_steps=n, r=r, disturbance_a=dist, phi_ev=np.full(n, 9.0), seed=4)
    np.testing.assert_allclose(b.w, a.w, rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(b.gap_min_a, a.gap_min_a, rtol=1e-9)


def test_a_factor_step_moves_w_by_the_proportional_part_only(loop):
    # g steps 1 -> 2.5 at sample n0: w[n0] differs from the run without the step by
    # exactly (g1 - g0) ki c1 e[n0]; the integrator state is not rescaled.
    n, n0 = 400, 250
    t = np.arange(n) / FS
    r = 0.05 * np.sin(2 * np.pi * 700 * t)
    g_a = np.ones(n)
    g_b = np.where(np.arange(n) >= n0, 2.5, 1.0)
    held = np.full(n, 2.0)  # a 2 Å offset: the integrator holds a sizeable command
    a = run_tuned(loop, n_steps=n, r=r, disturbance_a=held, factor=g_a, seed=9)
    b = run_tuned(loop, n_steps=n, r=r, disturbance_a=held, factor=g_b, seed=9)
    np.testing.assert_array_equal(a.w[:n0], b.w[:n0])
    e = loop.log_setpoint + r[n0] - a.y[n0, 0]
    expected = (2.5 - 1.0) * loop.pi.ki * loop.pi.direct_gain * e
    assert abs(e) > 1e-3
    assert b.w[n0, 0] - a.w[n0, 0] == pytest.approx(expected, rel=1e-9, abs=1e-15)
    # a bumped integrator (ki s rescaled by 2.5) would jump by 1.5 * w[n0], far larger
    assert abs(expected) < 0.05 * abs(1.5 * a.w[n0, 0])


def test_self_tuning_factor_converges_to_ctilde_d_over_ctilde(loop):
    # phi = 9 eV: C~ = 1.5 x its value at 4 eV, so the factor -> 1/1.5
    n = 15000
    t = np.arange(n) / FS
    tun = SelfTuning()
    r0 = dither_amplitude(loop, Dither(), width_hz=tun.bandpass_width_hz)
    rec = run_tuned(loop, n_steps=n, n_lanes=4, r=r0 * np.sin(2 * np.pi * 4000 * t),
                    phi_ev=np.full(n, 9.0), tuning=tun, dither_hz=4000.0, seed=2)
    c0 = ctilde_truth(loop, 4000.0)
    assert np.all(rec.factor[: int(tun.hold_s * FS)] == 1.0)
    late = slice(n // 2, n)
    assert np.nanmean(rec.ctilde[late]) == pytest.approx(1.5 * c0, rel=0.03)
    assert np.mean(rec.factor[late]) == pytest.approx(1 / 1.5, rel=0.03)
    # a tighter saturation clips it
    tight = replace(tun, factor_min=0.9)
    rec2 = run_tuned(loop, n_steps=4000, r=r0 * np.sin(2 * np.pi * 4000 * t[:4000]),
                     phi_ev=np.full(4000, 9.0), tuning=tight, dither_hz=4000.0, seed=2)
    assert rec2.factor[-1000:].min() >= 0.9 and np.mean(rec2.factor[-1000:] == 0.9) > 0.9


def test_fig_4_4_ki_step_moves_ry_rw_not_ctilde_but_moves_gap_modulation(loop):
    # Fig. 4.4 setting of seed §4.3/4.6.1: Omega = 1 kHz, 300 Hz band-pass, gamma = 100.
    # ki doubles at mid-run (applied bumplessly as a factor 2 on both gains).
    om, n, lanes = 1000.0, 40_000, 8
    tun = SelfTuning(enabled=False, gamma=100.0, bandpass_width_hz=300.0)
    r0 = dither_amplitude(loop, Dither(hz=om), width_hz=300.0)
    t = np.arange(n) / FS
    fac = np.where(np.arange(n) < n // 2, 1.0, 2.0)
    rec = run_tuned(loop, n_steps=n, n_lanes=lanes, r=r0 * np.sin(2 * np.pi * om * t),
                    tuning=tun, dither_hz=om, factor=fac, seed=5)

    def amps(x):
        return LaneTracker(n_lanes=lanes, fs_hz=FS, dither_hz=om, gamma=100.0, bandpass_width_hz=300.0).process(x)

    before, after = slice(n // 2 - 8000, n // 2), slice(n - 8000, n)

    def change(q):
        return q[after].mean() / q[before].mean() - 1.0

    ry, rw = amps(rec.y), amps(rec.w)
    assert change(ry) > 0.20 and change(rw) > 0.20
    assert abs(change(rec.ctilde)) < 0.02
    assert rec.ctilde[before].mean() == pytest.approx(ctilde_truth(loop, om), rel=0.02)
    # conventional gap modulation: dither on the piezo command, commanded gap amplitude
    u0 = 2e-4
    rec_u = run_tuned(loop, n_steps=n, n_lanes=lanes, u=u0 * np.sin(2 * np.pi * om * t), factor=fac, seed=6)
    phi_gm = gap_modulation_lbh(amps(rec_u.y), gap_amplitude_a=u0 * abs(loop.mech_gain_a_per_v))
    assert abs(change(phi_gm)) > 0.10


def _read_csv(path):
    lines = [ln for ln in path.read_text().splitlines() if not ln.startswith("#")]
    return lines[0].split(","), np.array([[float(c) for c in ln.split(",")] for ln in lines[1:]])


@pytest.mark.parametrize("om, gamma, width, n", [(1000.0, 100.0, 300.0, 75_000), (4000.0, 300.0, 400.0, 150_000)])
def test_stmid_lbh_on_a_simulated_recording_returns_the_plant_gain(loop, tmp_path, om, gamma, width, n):
    # seed §4.3 setting (1 kHz) and Table 4.1's (4 kHz, 400 Hz band-pass), 10 dB SNR; at 4 kHz
    # the mean over a 1.2 s recording scatters by ~0.9 % (1 sigma) over noise seeds, hence 3 s
    t = np.arange(n) / FS
    r0 = dither_amplitude(loop, Dither(hz=om), width_hz=width)
    rec = run_tuned(loop, n_steps=n, r=r0 * np.sin(2 * np.pi * om * t), seed=8)
    path = tmp_path / "sim.csv"
    write_columns(path, {"t_s": rec.t_s, "y": rec.y[:, 0], "w": rec.w[:, 0]}, comments=("simulated pyadkin loop",))
    out = tmp_path / "out"
    argv = ["lbh", str(path), "--fs", "50000", "--dither-hz", str(om), "--gamma", str(gamma),
            "--bandpass-width-hz", str(width), "--out", str(out)]
    assert main(argv) == 0
    head, data = _read_csv(out / "lbh.csv")
    c = data[:, head.index("ctilde")]
    ts = data[:, head.index("t_s")]
    truth = ctilde_truth(loop, om)  # |G_d(j Omega)| of the simulated (sampled) plant
    assert np.mean(c[ts > 0.3]) == pytest.approx(truth, rel=0.02)
    # and the continuous |G(j Omega)| differs from it by the hold's sinc (0.07 % at 1 kHz, 1 % at 4 kHz)
    g_cont = abs(loop.plant_model.response(np.array([om])).h[0])
    assert truth == pytest.approx(g_cont * math.sin(math.pi * om / FS) / (math.pi * om / FS), rel=5e-3)


def test_a_crash_is_raised_or_recorded(loop):
    from stmid.errors import TipCrash

    n = 600
    cliff = np.where(np.arange(n) >= 200, 6.0, 0.0)  # 6 Å step: set-point gap 7 Å, floor 2 Å
    with pytest.raises(TipCrash):
        run_tuned(loop, n_steps=n, disturbance_a=cliff)
    rec = run_tuned(loop, n_steps=n, n_lanes=2, disturbance_a=np.stack([cliff, np.zeros(n)], axis=1),
                    on_crash="record")
    assert rec.crash_index[1] == -1 and 200 <= rec.crash_index[0] <= 202
    assert np.all(np.isnan(rec.w[rec.crash_index[0]:, 0])) and np.all(np.isfinite(rec.w[:, 1]))


def test_dither_amplitude_gives_the_requested_snr_in_y(loop):
    # measured: noise power of y at the band-pass output (no dither) vs (|T_d| r0)^2 / 2
    from stmid.lbh import BandPass

    r0 = dither_amplitude(loop, Dither(hz=4000.0, snr_db=10.0), width_hz=400.0)
    rec = run_tuned(loop, n_steps=30_000, n_lanes=4, seed=1)
    noise = np.var(np.stack([BandPass(FS, 4000.0, 400.0).process(rec.y[:, j]) for j in range(4)])[:, 3000:])
    f = np.array([4000.0])
    lg = loop.pi.response(f) * loop.plant_discrete_response(f)
    t_abs = abs(lg / (1 + lg))[0]
    snr_db = 10 * math.log10((t_abs * r0) ** 2 / 2 / noise)
    assert snr_db == pytest.approx(10.0, abs=0.5)
    assert dither_amplitude(loop, Dither(amplitude_nepers=0.01), width_hz=400.0) == 0.01


def test_rail_level_is_ln_of_the_saturation_voltage(loop):
    # 10 V pre-amplifier limit through a 20-bit +-10.24 V ADC: ln(10) within half an LSB (1e-6 relative)
    assert rail_log_v(loop) == pytest.approx(math.log(10.0), abs=1e-6)


def test_tuner_holds_ctilde_and_factor_while_y_is_at_the_rail():
    # RY/RW of pure tones with ratio 200 1/V, C~_d 250 1/V: C~ -> 200, factor -> 1.25. Lane 0's y is
    # clipped flat at the rail for 10 ms: there its C~ and factor must stay exactly at their last
    # values; lane 1 (no rail given) swallows the flat top and its C~ collapses.
    fs, om, n = 50_000.0, 4000.0, 20_000
    t = np.arange(n) / fs
    rail = 1.0
    y = 0.02 * np.sin(2 * np.pi * om * t)
    w = 1e-4 * np.sin(2 * np.pi * om * t + 0.3)
    clip = (t >= 0.2) & (t < 0.21)
    y_clipped = np.where(clip, rail, y)
    tun = SelfTuning(hold_s=0.0)
    held = LaneTuner(tun, n_lanes=1, fs_hz=fs, dither_hz=om, ctilde_d=250.0, rail_y=rail)
    free = LaneTuner(tun, n_lanes=1, fs_hz=fs, dither_hz=om, ctilde_d=250.0)
    c_h, g_h, c_f = np.empty(n), np.empty(n), np.empty(n)
    for i in range(n):
        held.update(y_clipped[i : i + 1], w[i : i + 1])
        free.update(y_clipped[i : i + 1], w[i : i + 1])
        c_h[i], g_h[i], c_f[i] = held.ctilde[0], held.factor[0], free.ctilde[0]
    k0 = int(np.argmax(clip))
    assert c_h[k0 - 1] == pytest.approx(200.0, rel=0.01) and g_h[k0 - 1] == pytest.approx(1.25, rel=0.01)
    assert np.all(c_h[clip] == c_h[k0 - 1]) and np.all(g_h[clip] == g_h[k0 - 1])
    assert np.min(c_f[clip]) < 0.5 * 200.0


def test_dither_amplitude_is_capped_at_the_junctions_linear_range():
    """r0 grows as 10^(SNR/20) (the SNR is a power ratio); above
    MAX_DITHER_NEPERS it is refused: 100 dB on Pyadkin asked for hundreds of Np and
    crashed the tip with a message blaming the loop (here 10^4.5 times the 10 dB one)."""
    from stmid.errors import InputError
    from stmid.reference import pyadkin
    from stmid.sim.loop import StmLoop
    from stmid.sim.selftune import MAX_DITHER_NEPERS, Dither, dither_amplitude

    loop = StmLoop.from_model(pyadkin())
    r10 = dither_amplitude(loop, Dither(hz=4000.0, snr_db=10.0), width_hz=300.0)
    r30 = dither_amplitude(loop, Dither(hz=4000.0, snr_db=30.0), width_hz=300.0)
    assert r30 / r10 == pytest.approx(10.0, rel=1e-12) and r30 < MAX_DITHER_NEPERS
    with pytest.raises(InputError, match=rf"an SNR of 100 dB in y needs a dither of {r10 * 10**4.5:.3g} Np"):
        dither_amplitude(loop, Dither(hz=4000.0, snr_db=100.0), width_hz=300.0)
    with pytest.raises(InputError, match=r"a dither of 2 Np on the log set-point"):
        dither_amplitude(loop, Dither(hz=4000.0, amplitude_nepers=2.0), width_hz=300.0)
