"""Depassivation-event detection on synthetic HDL recordings with known events."""

import math

import numpy as np
import pytest

from stmid import InputError
from stmid.litho import LATTICE_NM, analyze_events

FS = 50_000.0
SPEED = 75.0  # nm/s: 0.384 nm dimers -> 5.12 ms apart
TAU = 0.8e-3  # recovery time constant of the loop (s)


def hdl_line(n_events=40, *, seed=0, noise=0.02, drift=0.0, sat=None, heights=(0.3, 1.2)):
    """y = ln current with spikes at dimer crossings (with jitter), exponential recovery,
    optional clipping at `sat` followed by an undershoot proportional to the clip time."""
    rng = np.random.default_rng(seed)
    period = LATTICE_NM / SPEED
    t_ev = 0.01 + period * np.arange(n_events) + rng.normal(0, 0.05 * period, n_events)
    h_ev = rng.uniform(*heights, n_events)
    t = np.arange(int((t_ev[-1] + 0.02) * FS)) / FS
    y = np.full(t.size, -2.0) + drift * t / t[-1] + 0.05 * drift * np.sin(2 * np.pi * 3 * t)
    clipped = []  # events that sit on the limit for >= 3 samples (a flat top)
    noise_v = rng.normal(0, noise, t.size)
    for te, he in zip(t_ev, h_ev):
        k = t >= te
        bump = np.zeros(t.size)
        bump[k] = he * np.exp(-(t[k] - te) / TAU)
        win = k & (t < te + 3 * TAU)
        over = np.flatnonzero(win & (y + bump + noise_v > sat)) if sat is not None else []
        if len(over):
            end = over[-1] + 1
            # the integrator wound up while clipped: after release the tip is too far
            # away and the current undershoots (Fig. 5.4)
            depth = 0.3 + 2000.0 * over.size / FS
            bump[end:] = -depth * np.exp(-(t[end:] - t[end]) / TAU)
            if over.size >= 3:
                clipped.append(te)
        y += bump
    y += noise_v
    if sat is not None:
        y = np.minimum(y, sat)
    return t, y, t_ev, h_ev, clipped


def test_count_times_heights_and_spacing():
    t, y, t_ev, h_ev, _ = hdl_line()
    res = analyze_events(t, y, fs_hz=FS, speed_nm_s=SPEED)
    assert res.count == len(t_ev)
    t_det = np.array([s.t_s for s in res.spikes])
    np.testing.assert_allclose(t_det, t_ev, rtol=0, atol=1e-4)  # noise moves the peak a few samples
    np.testing.assert_allclose([s.height for s in res.spikes], h_ev, rtol=0.1, atol=3 * 0.02)
    summ = res.summary()
    assert summ["spacing_nm_mean"] == pytest.approx(LATTICE_NM, rel=0.03)
    assert summ["spacing_over_lattice"] == pytest.approx(1.0, rel=0.03)
    assert summ["saturations"] == 0
    # exponential recovery with an instant rise: full width at half height = tau ln 2
    w = np.median([s.width_s for s in res.spikes])
    assert w == pytest.approx(TAU * math.log(2), rel=0.2)


def test_robust_to_drift():
    t, y, t_ev, *_ = hdl_line(seed=1, drift=1.5)
    res = analyze_events(t, y, fs_hz=FS, speed_nm_s=SPEED)
    assert res.count == len(t_ev)


def test_noise_only_gives_no_events():
    rng = np.random.default_rng(5)
    t = np.arange(int(0.3 * FS)) / FS
    res = analyze_events(t, -2.0 + 0.02 * rng.normal(size=t.size), fs_hz=FS)
    assert res.count == 0


def test_saturation_episodes_and_undershoots():
    t, y, t_ev, h_ev, clipped = hdl_line(seed=2, heights=(0.3, 1.4), sat=-1.0)
    assert 3 <= len(clipped) < len(t_ev)
    res = analyze_events(t, y, fs_hz=FS, speed_nm_s=SPEED)
    assert res.saturation_y == pytest.approx(-1.0, abs=1e-12)  # found as the flat top
    assert len(res.saturations) == len(clipped)
    starts = np.array([s.t_start_s for s in res.saturations])
    np.testing.assert_allclose(starts, clipped, atol=1e-3)
    assert all(s.undershoot_t_s is not None and s.undershoot_depth < 0 for s in res.saturations)
    sat_spikes = [s for s in res.spikes if s.saturated]
    assert len(sat_spikes) == len(clipped)
    assert res.count == len(t_ev)


def test_given_saturation_level():
    t, y, t_ev, _, clipped = hdl_line(seed=2, heights=(0.3, 1.4), sat=-1.0)
    res = analyze_events(t, y, fs_hz=FS, saturation_y=-1.0)
    assert len(res.saturations) == len(clipped)


@pytest.mark.parametrize("kw, match", [
    ({"speed_nm_s": 0.0}, "speed"),
    ({"speed_nm_s": -5.0}, "speed"),
    ({"lattice_nm": 0.0}, "lattice"),
])
def test_bad_settings(kw, match):
    t, y, *_ = hdl_line(n_events=10)
    with pytest.raises(InputError, match=match):
        analyze_events(t, y, fs_hz=FS, **kw)


def test_too_short():
    t = np.arange(100) / FS
    with pytest.raises(InputError, match="too short"):
        analyze_events(t, np.zeros(100), fs_hz=FS)


def test_events_figure_states_what_its_histogram_shows():
    """The histogram is of y - baseline; its title gave y's own mean and SD
    (-2.0 here, not about 0), and the axis said ln A whatever y was."""
    import matplotlib

    matplotlib.use("Agg")
    from stmid.plot.litho import plot_events

    t, y, *_ = hdl_line()
    res = analyze_events(t, y, fs_hz=FS, speed_nm_s=SPEED)
    fig = plot_events(t, y, res, y_label="y = ln(R i)")
    top, hist = fig.axes[0], fig.axes[1]
    err = y - res.baseline_y
    assert hist.get_title() == f"error: m = {err.mean():.3f}, SD = {err.std():.3f}"
    assert abs(err.mean()) < 0.1 and res.y_mean == pytest.approx(np.mean(y), abs=1e-9) and res.y_mean < -1.5
    assert top.get_ylabel() == "y = ln(R i) (ln units)"


def test_the_loops_answer_to_a_setpoint_step_is_not_a_spike():
    """Read against the program, a step down of the setpoint is a jump of
    y - ln factor that decays as the loop settles (the seed-3 pause run counted
    it as a 35th spike); a spike already on its way up when the step comes (the
    exact-count procedure steps down on the spike it counts) stays a spike."""
    from stmid.litho.events import setpoint_step_mask

    t = np.arange(int(0.12 * FS)) / FS
    rng = np.random.default_rng(4)
    y = -2.0 + rng.normal(0, 0.02, t.size)
    spikes = [0.015, 0.03, 0.09]
    for te in spikes:
        k = t >= te
        y[k] += 1.0 * np.exp(-(t[k] - te) / 3e-4)
    factor = np.where(t < 0.05, 1.0, 0.1)  # a quiet step down at 50 ms...
    factor[t >= 0.1] = 0.05  # ...and one at 100 ms, a spike rising since 99.9 ms
    k = t >= 0.0999
    y[k] += 1.0 * np.exp(-(t[k] - 0.0999) / 3e-4)
    for t0 in (0.05, 0.1):  # the loop's answer: a decaying jump
        k = t >= t0
        y[k] += 0.8 * np.exp(-(t[k] - t0) / 1.5e-3)
    mask = setpoint_step_mask(factor, fs_hz=FS)
    assert mask.sum() == 2 * int(round(5e-3 * FS)) and mask[int(0.05 * FS)] and not mask[int(0.05 * FS) - 1]
    plain = analyze_events(t, y, fs_hz=FS)
    masked = analyze_events(t, y, fs_hz=FS, exclude=mask)
    found = np.array([s.t_s for s in masked.spikes])
    assert plain.count == masked.count + 1  # the quiet step's answer, gone
    np.testing.assert_allclose(found, spikes[:2] + [0.09, 0.0999], rtol=0, atol=2e-4)


def test_a_ramp_recorded_at_a_low_rate_is_no_step():
    """A write program's 300/s ramp recorded at 10 kHz rises 0.03 a sample,
    more than the step threshold: only falls are steps (programs never step
    up), so the writing after the ramp is not masked."""
    from stmid.litho.events import setpoint_step_mask
    from stmid.litho.program import write_program

    prog = write_program(fs_hz=50_000.0, slope_per_s=300.0, write_s=0.02)
    f = prog.factor[::5]  # at 10 kHz
    assert np.max(np.diff(f)) > 0.02
    mask = setpoint_step_mask(f, fs_hz=10_000.0)
    down = int(np.flatnonzero(np.diff(f) < -0.02)[0]) + 1  # the step down after writing
    np.testing.assert_array_equal(np.flatnonzero(mask), np.arange(down, min(f.size, down + 50)))
