"""Swept-sine plan parsing and validation (stmid.sim.plan, sweep.build_jobs)."""

from __future__ import annotations

import pytest

from stmid.errors import InputError
from stmid.sim.plan import Band, SweepPlan, parse_plan, plan_to_toml
from stmid.sim.sweep import build_jobs, experiment_time_s

GOOD = """\
averages = 4
name = "test"

[defaults]
periods = 10
settle_periods = 5

[[band]]
f_start_hz = 10.0
f_stop_hz = 100.0
points = 5
amplitude_r = 0.1
amplitude_u = 0.001

[[band]]
label = "res"
f_start_hz = 8000.0
f_stop_hz = 8400.0
points = 3
spacing = "lin"
amplitude_r = 0.02
amplitude_u = 1e-5
periods = 20
"""


def test_parse_good_plan_and_defaults():
    p = parse_plan(GOOD, path="p.toml")
    assert p.averages == 4 and p.name == "test"
    assert p.bands[0].periods == 10 and p.bands[1].periods == 20
    assert p.bands[0].settle_periods == 5.0 and p.bands[0].spacing == "log"
    assert list(p.bands[1].frequencies_hz()) == [8000.0, 8200.0, 8400.0]
    assert p.bands[0].frequencies_hz()[2] == pytest.approx(10**1.5, rel=1e-12)


def test_plan_toml_round_trip():
    p = parse_plan(GOOD)
    q = parse_plan(plan_to_toml(p))
    assert q.bands == p.bands and q.averages == p.averages


@pytest.mark.parametrize(
    "change, line, match",
    [
        (("amplitude_u = 1e-5", "amplitude_u = -1e-5"), 22, "amplitude_u must be a finite number > 0"),
        (("periods = 20", "periods = 0"), 23, "periods must be an integer >= 1"),
        (("periods = 20", "periods = 2.5"), 23, "periods must be an integer"),
        (("points = 3", "pts = 3"), 19, "unknown key 'pts'"),
        (("averages = 4", "averages = 1"), 1, "averages must be an integer >= 2"),
        (('spacing = "lin"', 'spacing = "octave"'), 20, "spacing must be 'log' or 'lin'"),
        (("f_stop_hz = 8400.0", "f_stop_hz = 7000.0"), 18, "below f_start_hz"),
        # the array left open on line 10 fails on line 11, where a key stands instead of a value
        (("f_stop_hz = 100.0", "f_stop_hz = [100.0"), 11, "malformed TOML"),
    ],
)
def test_bad_plans_name_file_line_and_problem(change, line, match):
    text = GOOD.replace(*change)
    with pytest.raises(InputError, match=match) as info:
        parse_plan(text, path="plan.toml")
    assert info.value.path == "plan.toml"
    assert info.value.line == line


def test_missing_keys_and_no_band():
    with pytest.raises(InputError, match="missing amplitude_r"):
        parse_plan("[[band]]\nf_start_hz = 1.0\nf_stop_hz = 2.0\npoints = 2\namplitude_u = 1.0\n")
    with pytest.raises(InputError, match="no \\[\\[band\\]\\]"):
        parse_plan("averages = 3\n")


def _band(**kw):
    base = dict(f_start_hz=1000.0, f_stop_hz=1000.0, points=1, amplitude_r=0.1, amplitude_u=1e-4)
    return Band(**{**base, **kw})


def test_nyquist_refused():
    plan = SweepPlan((_band(f_start_hz=20000.0, f_stop_hz=25000.0, points=3),), 4)
    with pytest.raises(InputError, match="at or above Nyquist"):
        build_jobs(plan, 50_000.0)


def test_coinciding_points_refused():
    plan = SweepPlan((_band(), _band(label="again")), 4)
    with pytest.raises(InputError, match="both land on 1000 Hz"):
        build_jobs(plan, 50_000.0)


def test_whole_periods_and_experiment_time():
    """1 kHz, 10 periods -> 500-sample windows; 5 settling periods = 250
    samples; 4 averages: (250 + 4*500)/50 kHz = 45 ms per sweep, 90 ms for r and u."""
    plan = SweepPlan((_band(periods=10, settle_periods=5.0, settle_min_s=0.0),), 4)
    jobs = build_jobs(plan, 50_000.0)
    assert [j.injection for j in jobs] == ["r", "u"]
    assert jobs[0].n_block == 500 and jobs[0].n_settle == 250 and jobs[0].periods == 10
    assert experiment_time_s(jobs, 50_000.0) == pytest.approx(0.09, rel=1e-12)
    assert jobs[1].t_start_s == pytest.approx(0.045, rel=1e-12)


def test_frequency_moved_at_most_1e_4():
    plan = SweepPlan((_band(f_start_hz=1234.567, f_stop_hz=23456.7, points=40, periods=3),), 2)
    for j in build_jobs(plan, 50_000.0)[:40]:
        assert (j.periods * 50_000.0 / j.n_block) == pytest.approx(j.f_hz, rel=1e-15)
    fs = [j.f_hz for j in build_jobs(plan, 50_000.0)[:40]]
    nominal = plan.bands[0].frequencies_hz()
    for f, f0 in zip(fs, nominal):
        assert abs(f / f0 - 1) <= 1e-4
