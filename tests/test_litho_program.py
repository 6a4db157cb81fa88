"""Setpoint-modulation programs (Figs. 5.7, 5.14) against their definitions."""

import numpy as np
import pytest

from stmid import InputError
from stmid.litho import LATTICE_NM, check_program, pause_program, write_program

FS = 50_000.0


def test_pause_program_shape():
    p = pause_program(fs_hz=FS, start_s=0.2, hold_s=0.6, slope_per_s=3.0, low=0.1, after_s=0.1)
    t, f = p.t_s, p.factor
    assert np.all(f[t < 0.2 - 1e-9] == 1.0)
    hold = (t >= 0.2) & (t <= 0.8)
    np.testing.assert_allclose(f[hold], 0.1, rtol=0, atol=1e-12)
    ramp_end = 0.8 + 0.9 / 3.0
    ramp = (t > 0.8) & (t < ramp_end)
    slope = np.diff(f[ramp]) * FS
    np.testing.assert_allclose(slope, 3.0, rtol=1e-6)
    assert np.all(f[t >= ramp_end] == pytest.approx(1.0, abs=1e-12))
    assert t[-1] == pytest.approx(ramp_end + 0.1, abs=1 / FS)
    # never steps up: the largest increase per sample is the ramp's
    assert np.max(np.diff(f)) <= 3.0 / FS * (1 + 1e-9)
    check_program(t, f)  # valid by the general rule too


def test_write_program_for_n_dimers():
    n, v = 3, 75.0
    p = write_program(fs_hz=FS, slope_per_s=5.0, n_dimers=n, speed_nm_s=v)
    high = p.factor >= 1.0 - 1e-12
    write_s = n * LATTICE_NM / v
    assert high.sum() / FS == pytest.approx(write_s, abs=2 / FS)
    # one step down, at the end of writing
    d = np.diff(p.factor)
    assert np.sum(d < -0.5) == 1
    assert np.max(d) <= 5.0 / FS * (1 + 1e-9)
    assert p.factor[0] == pytest.approx(0.1, rel=1e-12) and p.factor[-1] == pytest.approx(0.1, rel=1e-12)


def test_write_program_for_time():
    p = write_program(fs_hz=FS, slope_per_s=5.0, write_s=0.05)
    assert (p.factor >= 1 - 1e-12).sum() / FS == pytest.approx(0.05, abs=2 / FS)


@pytest.mark.parametrize("make, match", [
    (lambda: pause_program(fs_hz=FS, start_s=0.1, hold_s=0.1, slope_per_s=0.0), "slope"),
    (lambda: pause_program(fs_hz=FS, start_s=0.1, hold_s=0.1, slope_per_s=-1.0), "slope"),
    (lambda: pause_program(fs_hz=FS, start_s=0.1, hold_s=0.1, slope_per_s=1.0, low=1.5), "low level"),
    (lambda: write_program(fs_hz=FS, slope_per_s=1.0, n_dimers=0, speed_nm_s=75.0), "integer >= 1"),
    (lambda: write_program(fs_hz=FS, slope_per_s=1.0, n_dimers=3), "speed"),
    (lambda: write_program(fs_hz=FS, slope_per_s=1.0, n_dimers=3, speed_nm_s=0.0, write_s=None), "speed"),
    (lambda: write_program(fs_hz=FS, slope_per_s=1.0), "exactly one"),
])
def test_bad_programs(make, match):
    with pytest.raises(InputError, match=match):
        make()


def test_check_program_refuses_step_up():
    t = np.arange(100) / FS
    f = np.where(t < 50 / FS, 0.1, 1.0)
    with pytest.raises(InputError, match=r"steps the setpoint up by 0.9 at t = 0.001 s"):
        check_program(t, f)


def test_the_steepest_ramp_a_program_may_have_passes_its_own_check():
    """MAX_STEP_UP per sample, 500/s at 50 kHz: the write program it makes
    rises by 0.01 per sample up to rounding (0.01000000000000001), which
    check_program (run by litho simulate on a program file) refused; one
    more per second is a step up, refused where the program is made."""
    from stmid.litho.program import MAX_STEP_UP

    p = write_program(fs_hz=FS, slope_per_s=MAX_STEP_UP * FS, write_s=0.01)
    up = np.diff(p.factor)
    assert up.max() == pytest.approx(MAX_STEP_UP, rel=1e-12) and up.max() > MAX_STEP_UP  # the rounding
    assert check_program(p.t_s, p.factor).factor is not None
    for make in (lambda s: write_program(fs_hz=FS, slope_per_s=s, write_s=0.01),
                 lambda s: pause_program(fs_hz=FS, start_s=0.1, hold_s=0.1, slope_per_s=s)):
        with pytest.raises(InputError, match=r"ramp slope 501/s rises 0.01002 per sample at fs = 50000 Hz: a step up"):
            make(MAX_STEP_UP * FS + 1.0)


def test_exact_count_refuses_a_step_up_ramp():
    from stmid.litho.online import ExactCount, ExactCountState

    with pytest.raises(InputError, match=r"ramp slope 1e\+09/s .* a step up"):
        ExactCountState(ExactCount(n_dimers=5, slope_per_s=1e9), n_lanes=1, fs_hz=FS)
