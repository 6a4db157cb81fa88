"""FrequencyResponse: validation, derived quantities, interpolation, arithmetic."""

import numpy as np
import pandas as pd
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from stmid import DivisionError, FrequencyResponse, GridError, InputError
from stmid.frd import variance_from_coherence


def first_order(f_hz, fc_hz=100.0, gain=2.0):
    """Closed form of gain / (1 + j f / fc)."""
    return gain / (1 + 1j * np.asarray(f_hz) / fc_hz)


def make(f=None, **kw):
    f = np.geomspace(1, 1e4, 200) if f is None else f
    return FrequencyResponse(f, first_order(f), **kw)


@pytest.mark.parametrize(
    "f, h, match",
    [
        ([], [], "no points"),
        ([1, 2, 2], [1, 1, 1], "strictly increasing"),
        ([1, 3, 2], [1, 1, 1], "strictly increasing"),
        ([0, 1, 2], [1, 1, 1], "> 0"),
        ([-1, 1, 2], [1, 1, 1], "> 0"),
        ([1, np.inf, 3], [1, 1, 1], "not finite"),
        ([1, 2, 3], [1, np.nan, 1], "not finite at 2 Hz"),
        ([1, 2, 3], [1, 1], "equal length"),
    ],
)
def test_validation_rejects(f, h, match):
    with pytest.raises(InputError, match=match):
        FrequencyResponse(np.array(f, float), np.array(h, complex))


def test_variance_and_coherence_validated():
    f = [1.0, 2.0]
    with pytest.raises(InputError, match="variance"):
        FrequencyResponse(f, [1, 1], variance=[-1.0, 0.0])
    with pytest.raises(InputError, match="coherence"):
        FrequencyResponse(f, [1, 1], coherence=[0.5, 1.5])


def test_immutable_arrays_are_copies():
    f = np.array([1.0, 2.0, 3.0])
    fr = FrequencyResponse(f, np.ones(3))
    f[0] = 99.0
    assert fr.f_hz[0] == 1.0
    with pytest.raises(ValueError):
        fr.h[0] = 2.0
    with pytest.raises(AttributeError):
        fr.name = "x"  # type: ignore[misc]


def test_mag_phase_closed_form():
    fr = make()
    f = fr.f_hz
    np.testing.assert_allclose(fr.mag_db, 20 * np.log10(2 / np.sqrt(1 + (f / 100) ** 2)), rtol=0, atol=1e-12)
    np.testing.assert_allclose(fr.phase_deg, -np.degrees(np.arctan(f / 100)), rtol=0, atol=1e-10)
    np.testing.assert_allclose(fr.omega, 2 * np.pi * f, rtol=1e-15)


def test_unwrapped_phase_of_a_delay():
    f = np.linspace(10, 5000, 500)
    fr = FrequencyResponse(f, np.exp(-2j * np.pi * f * 1e-3))  # 1 ms delay: -1800 deg at 5 kHz
    np.testing.assert_allclose(fr.phase_deg_unwrapped, -360 * f * 1e-3, rtol=0, atol=1e-9)
    assert np.all(fr.phase_deg <= 180) and np.all(fr.phase_deg > -180)


def test_std_from_variance():
    f = np.array([1.0, 2.0])
    fr = FrequencyResponse(f, [10.0, 1j], variance=[2.0, 0.02])
    # circular noise: radial std = sqrt(var/2) -> relative 0.1 at both points
    np.testing.assert_allclose(fr.mag_db_std, 20 / np.log(10) * 0.1, rtol=1e-12)
    np.testing.assert_allclose(fr.phase_deg_std, np.degrees(0.1), rtol=1e-12)


def test_crop_and_select():
    fr = make()
    c = fr.crop(10, 100)
    assert c.f_hz[0] >= 10 and c.f_hz[-1] <= 100
    assert len(c) == int(np.sum((fr.f_hz >= 10) & (fr.f_hz <= 100)))
    with pytest.raises(GridError):
        fr.crop(2e4, 3e4)
    with pytest.raises(InputError):
        fr.crop(100, 10)


def test_interpolate_matches_closed_form():
    fr = make(np.geomspace(1, 1e4, 400))
    f_new = np.geomspace(1.5, 9e3, 137)
    out = fr.interpolate(f_new)
    truth = first_order(f_new)
    np.testing.assert_allclose(np.abs(out.h), np.abs(truth), rtol=2e-4)
    np.testing.assert_allclose(np.angle(out.h), np.angle(truth), rtol=0, atol=2e-4)


def test_interpolate_copies_exact_points_and_refuses_outside():
    fr = make()
    out = fr.interpolate(fr.f_hz[10:20])
    np.testing.assert_array_equal(out.h, fr.h[10:20])
    with pytest.raises(GridError, match="0.5 Hz"):
        fr.interpolate([0.5, 2.0])


def test_interpolate_refuses_gap_and_phase_step():
    f = np.concatenate([np.geomspace(1, 10, 50), np.geomspace(100, 1000, 50)])
    fr = FrequencyResponse(f, np.ones(f.size))
    with pytest.raises(GridError, match="30 Hz"):
        fr.interpolate([5.0, 30.0])
    mask = fr.interpolation_mask([5.0, 30.0, 500.0])
    assert mask.tolist() == [True, False, True]
    # a sign flip between neighbours (an unresolved resonance) is not bridgeable
    f2 = np.geomspace(1, 10, 20)
    h2 = np.where(f2 < 5, 1.0, -1.0) * np.exp(1e-3j * f2)
    with pytest.raises(GridError):
        FrequencyResponse(f2, h2).interpolate([np.sqrt(f2[13] * f2[14])])


def test_arithmetic_variance_first_order():
    f = np.array([1.0, 2.0, 3.0])
    a = FrequencyResponse(f, [1 + 1j, 2.0, 3j], variance=[0.01, 0.02, 0.03])
    b = FrequencyResponse(f, [2.0, 1j, -1.0], variance=[0.04, 0.0, 0.01])
    q = a / b
    np.testing.assert_allclose(q.h, a.h / b.h, rtol=1e-15)
    # var(a/b) = va/|b|^2 + |a|^2 vb / |b|^4
    expect = a.variance / np.abs(b.h) ** 2 + np.abs(a.h) ** 2 * b.variance / np.abs(b.h) ** 4
    np.testing.assert_allclose(q.variance, expect, rtol=1e-14)
    p = a * b
    np.testing.assert_allclose(p.variance, np.abs(b.h) ** 2 * a.variance + np.abs(a.h) ** 2 * b.variance, rtol=1e-14)
    s = a + b
    np.testing.assert_allclose(s.variance, a.variance + b.variance, rtol=1e-15)
    # scalars and arrays are exact
    np.testing.assert_allclose((a * 2).variance, 4 * a.variance, rtol=1e-15)
    np.testing.assert_allclose((1 / b).h, 1 / b.h, rtol=1e-15)


def test_variance_propagation_matches_monte_carlo():
    rng = np.random.default_rng(7)
    a0, b0, va, vb = 1 + 0.5j, 2 - 1j, 1e-4, 4e-4
    n = 200_000
    na = (rng.normal(size=n) + 1j * rng.normal(size=n)) * np.sqrt(va / 2)
    nb = (rng.normal(size=n) + 1j * rng.normal(size=n)) * np.sqrt(vb / 2)
    mc = np.var((a0 + na) / (b0 + nb))
    fr = FrequencyResponse([1.0], [a0], variance=[va]) / FrequencyResponse([1.0], [b0], variance=[vb])
    np.testing.assert_allclose(fr.variance[0], mc, rtol=0.02)


def test_division_by_zero_names_frequency():
    f = np.array([1.0, 2.0, 3.0])
    a = FrequencyResponse(f, np.ones(3), name="u2y")
    b = FrequencyResponse(f, [1.0, 0.0, 1.0], name="u2w")
    with pytest.raises(DivisionError, match="2 Hz"):
        a / b


def test_arithmetic_refuses_different_grids():
    with pytest.raises(GridError):
        make(np.geomspace(1, 10, 5)) + make(np.geomspace(1, 10, 6))


def test_control_round_trip():
    import control

    fr = make(name="g")
    sys = fr.to_control()
    assert isinstance(sys, control.FrequencyResponseData)
    np.testing.assert_allclose(sys.omega, 2 * np.pi * fr.f_hz, rtol=1e-15)
    back = FrequencyResponse.from_control(sys)
    np.testing.assert_allclose(back.f_hz, fr.f_hz, rtol=1e-14)
    np.testing.assert_array_equal(back.h, fr.h)
    # python-control evaluates the same data: check against the closed form
    tf = control.tf([200.0 * np.pi * 2], [1.0, 2 * np.pi * 100.0])
    np.testing.assert_allclose(tf(1j * sys.omega), fr.h, rtol=1e-12)


def test_dataframe_round_trip():
    fr = make(variance=np.full(200, 1e-4), coherence=np.full(200, 0.9))
    df = fr.to_dataframe()
    assert list(df.columns) == ["f_hz", "re", "im", "mag_db", "phase_deg", "variance", "coherence"]
    back = FrequencyResponse.from_dataframe(df)
    np.testing.assert_array_equal(back.h, fr.h)
    np.testing.assert_array_equal(back.variance, fr.variance)
    polar = FrequencyResponse.from_dataframe(df[["f_hz", "mag_db", "phase_deg"]])
    np.testing.assert_allclose(polar.h, fr.h, rtol=1e-12)
    with pytest.raises(InputError, match="re"):
        FrequencyResponse.from_dataframe(pd.DataFrame({"f_hz": [1.0], "mag_db": [0.0]}))


def test_variance_from_coherence_closed_form():
    # |H|^2 (1 - g2) / (g2 n): g2 = 0.8, n = 10, |H| = 2 -> 4 * 0.2 / 8 = 0.1
    np.testing.assert_allclose(variance_from_coherence([2.0], [0.8], 10), [0.1], rtol=1e-14)
    with pytest.raises(InputError):
        variance_from_coherence([1.0], [0.0], 10)


@settings(max_examples=50, deadline=None)
@given(st.floats(-3.1, 3.1), st.lists(st.floats(-3.0, 3.0), min_size=1, max_size=29))
def test_phase_unwrap_property(start_rad, steps_rad):
    # a phase that moves by less than 180 deg between points but wraps many times:
    # the unwrapped phase is its running sum, from the first point's wrapped value
    phi = start_rad + np.concatenate([[0.0], np.cumsum(steps_rad)])
    fr = FrequencyResponse(np.arange(1.0, phi.size + 1.0), np.exp(1j * phi))
    np.testing.assert_allclose(fr.phase_deg_unwrapped, np.degrees(phi), rtol=0, atol=1e-9)


def test_noise_explained_phase_step_is_bridgeable():
    f = np.geomspace(10, 20, 11)
    h = np.where(np.arange(11) == 5, -1.0, 1.0) + 0j
    quiet = FrequencyResponse(f, h, variance=np.full(11, 1e-6))
    noisy = FrequencyResponse(f, h, variance=np.full(11, 2.0))  # phase std ~ 57 deg each
    target = [np.sqrt(f[4] * f[5])]
    assert not quiet.interpolation_mask(target)[0]
    assert noisy.interpolation_mask(target)[0]


def test_variance_from_coherence_at_print_resolution():
    # A coherence printed as 1.0000 (step 1e-4) says 1 - g2 < 5e-5: 1 - g2 is taken as 5e-5,
    # |H| = 2, n = 10 -> 4 * 5e-5 / (0.99995 * 10); 0.9990 is 1e-3 away from 1, above the floor.
    v = variance_from_coherence([2.0, 2.0], [1.0, 0.999], 10, coherence_step=1e-4)
    np.testing.assert_allclose(v, [4 * 5e-5 / (0.99995 * 10), 4 * 1e-3 / (0.999 * 10)], rtol=1e-12)
    assert variance_from_coherence([2.0], [1.0], 10)[0] == 0.0  # exact coherence: no floor
    with pytest.raises(InputError, match="coherence_step"):
        variance_from_coherence([1.0], [0.5], 10, coherence_step=0.0)


def test_bad_operands_and_arguments_are_input_errors():
    """Python's and numpy's own errors before (broadcast, item assignment on a
    scalar, NaN variances from a NaN coherence), or a misleading message
    ("response not finite" for g * None)."""
    from stmid.errors import InputError
    from stmid.frd import variance_from_coherence

    g = FrequencyResponse(np.geomspace(10.0, 100.0, 5), np.full(5, 1 + 1j), name="g")
    for other in (np.ones(3), None, "2"):
        with pytest.raises(InputError, match=r"cannot combine g \(5 points\) with"):
            g * other
    one = g.interpolate(15.0)  # one frequency: a grid of one
    assert len(one) == 1 and one.h[0] == pytest.approx(1 + 1j, rel=1e-12)
    with pytest.raises(InputError, match=r"coherence has shape \(2,\), expected \(3,\)"):
        variance_from_coherence([1, 2, 3], [0.5, 0.5], 8)
    with pytest.raises(InputError, match=r"coherence must lie in \(0, 1\]"):
        variance_from_coherence([1, 1], [np.nan, 0.5], 8)
    with pytest.raises(InputError, match="n_averages must be an integer >= 1, got nan"):
        variance_from_coherence([1, 1], [0.5, 0.5], float("nan"))


def test_from_control_of_a_transfer_function_says_what_to_do():
    """A transfer function has no frequencies: AttributeError 'fresp' before."""
    import control

    from stmid.errors import InputError

    with pytest.raises(InputError, match=r"needs a control.FrequencyResponseData, got TransferFunction .*control.frd"):
        FrequencyResponse.from_control(control.tf([1.0], [1.0, 1.0]))
    w = np.array([1.0, 10.0])
    fr = FrequencyResponse.from_control(control.frd(control.tf([1.0], [1.0, 1.0]), w))
    np.testing.assert_allclose(fr.h, 1.0 / (1.0 + 1j * w), rtol=1e-12, atol=0)
