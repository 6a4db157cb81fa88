"""``stmid simulate`` command line: outputs, exit codes and messages."""

from __future__ import annotations

import json

import numpy as np
import pytest

from stmid.cli import main
from stmid.reference import pyadkin

SMALL_PLAN = """\
averages = 2
[[band]]
f_start_hz = 200.0
f_stop_hz = 2000.0
points = 4
amplitude_r = 0.05
amplitude_u = 2e-5
periods = 10
"""


def test_simulate_writes_campaign(tmp_path, capsys):
    plan = tmp_path / "plan.toml"
    plan.write_text(SMALL_PLAN)
    out = tmp_path / "camp"
    assert main(["simulate", "--scanner", "omicron", "--plan", str(plan), "--seed", "4", "--out", str(out)]) == 0
    stdout = capsys.readouterr().out
    assert "4 closed-loop FRFs x 4 points" in stdout and "real time" in stdout
    assert sorted(p.name for p in out.iterdir()) == [
        "campaign.toml", "plan.toml", "r2w.csv", "r2y.csv", "truth_model.json", "u2w.csv", "u2y.csv"]
    truth = json.loads((out / "truth_model.json").read_text())
    assert truth["stmid_model"] == 1 and truth["dc_gain"] < 0  # Omicron keeps its negative sign


def test_model_json_scanner(tmp_path, capsys):
    # a model file as the scanner: its model is the campaign's truth, and with the same
    # seed the campaign is byte for byte the one of the named scanner with that model
    from stmid.io.modelfile import read_model
    from stmid.reference import lyding

    m = tmp_path / "m.json"
    m.write_text(json.dumps(lyding().to_dict()))
    plan = tmp_path / "plan.toml"
    plan.write_text(SMALL_PLAN)
    args = ["--plan", str(plan), "--seed", "4", "--out"]
    assert main(["simulate", "--scanner", str(m), *args, str(tmp_path / "o")]) == 0
    assert main(["simulate", "--scanner", "lyding", *args, str(tmp_path / "named")]) == 0
    assert read_model(tmp_path / "o" / "truth_model.json") == lyding()
    for name in ("r2y.csv", "r2w.csv", "u2y.csv", "u2w.csv"):
        assert (tmp_path / "o" / name).read_bytes() == (tmp_path / "named" / name).read_bytes(), name


def test_print_plan(capsys):
    # the default plan as its docstring (stmid.sim.sweep.default_plan) states it, for
    # Pyadkin (fs = 50 kHz): 8 averages; log bands half a decade wide from 10 Hz to
    # 10 kHz, then to 0.4 fs, at 12 / 20 / 40 points per decade below 100 Hz / 1 kHz /
    # above; a 9-point linear band hz (1 +- 4 zeta) across every pair with |zeta| < 0.05
    from stmid.reference import pyadkin
    from stmid.sim.plan import parse_plan

    assert main(["simulate", "--scanner", "pyadkin", "--print-plan"]) == 0
    plan = parse_plan(capsys.readouterr().out)
    assert plan.averages == 8
    broad = [b for b in plan.bands if b.spacing == "log"]
    assert broad[0].f_start_hz == 10.0
    edges = [10**1.5, 100.0, 10**2.5, 1000.0, 10**3.5, 1e4, 0.4 * 50e3]
    np.testing.assert_allclose([b.f_stop_hz for b in broad], edges, rtol=1e-12)
    assert [b.points for b in broad] == [6, 6, 10, 10, 20, 20, round(40 * np.log10(2))]
    m = pyadkin()
    want = sorted((p.hz * (1 - 4 * p.damping), p.hz * (1 + 4 * p.damping))
                  for p in m.pole_pairs + m.zero_pairs if abs(p.damping) < 0.05)
    narrow = sorted((b.f_start_hz, b.f_stop_hz) for b in plan.bands if b.spacing == "lin")
    assert len(want) == 5
    np.testing.assert_allclose(narrow, want, rtol=1e-12)
    assert all(b.points == 9 for b in plan.bands if b.spacing == "lin")


def test_default_plan_merges_narrow_bands_that_collide():
    """Pyadkin with every pair 5 % lower: the 8.65 kHz pole band and the 9.21 kHz
    zero band overlap and their 9-point grids land on one coherent frequency,
    which shifting the broad bands cannot cure ("could not build a default plan").
    The fallback merges overlapping narrow bands: each merged band is the union
    of its pairs' hz (1 +- 4 zeta), with their 18 points; the plan builds."""
    from dataclasses import replace

    from stmid.model import Pair
    from stmid.sim.loop import StmLoop
    from stmid.sim.sweep import build_jobs, default_plan

    m = pyadkin()
    m = replace(m, pole_pairs=tuple(Pair(p.hz * 0.95, p.damping) for p in m.pole_pairs),
                zero_pairs=tuple(Pair(p.hz * 0.95, p.damping) for p in m.zero_pairs))
    plan = default_plan(StmLoop.from_model(m))
    jobs = build_jobs(plan, 50_000.0)
    f = sorted({j.f_hz for j in jobs})
    assert len(f) == sum(b.points for b in plan.bands)  # every point its own frequency
    spans = sorted((p.hz * (1 - 4 * p.damping), p.hz * (1 + 4 * p.damping)) for p in m.pole_pairs + m.zero_pairs
                   if abs(p.damping) < 0.05)
    union = [list(spans[0])]
    for lo, hi in spans[1:]:
        if lo <= union[-1][1]:
            union[-1][1] = max(union[-1][1], hi)
        else:
            union.append([lo, hi])
    narrow = sorted((b.f_start_hz, b.f_stop_hz, b.points) for b in plan.bands if b.spacing == "lin")
    np.testing.assert_allclose([n[:2] for n in narrow], union, rtol=1e-12)
    assert [n[2] for n in narrow] == [18, 18, 9]  # 8.25/8.65, 9.11/9.69 kHz pairs merged; 12.2 kHz alone


def test_crash_exits_3_with_one_line(tmp_path, capsys):
    plan = tmp_path / "crash.toml"
    plan.write_text(SMALL_PLAN.replace("amplitude_u = 2e-5", "amplitude_u = 0.2"))
    out = tmp_path / "camp"
    assert main(["simulate", "--scanner", "pyadkin", "--plan", str(plan), "--out", str(out)]) == 3
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("stmid: error: tip crash at t = ")
    # the plan's band has no label: it is named by its number (it read "band , ...")
    assert ", band #1, " in err and err.rstrip().endswith("lower amplitude_u of band #1")
    assert not out.exists()


@pytest.mark.parametrize(
    "args, text",
    [
        (["--scanner", "nosuch"], "unknown scanner 'nosuch'"),
        (["--scanner", "{bad}.json"], "no such file"),
        (["--scanner", "pyadkin", "--plan", "{plan}"], "plan.toml:2: malformed TOML"),
        (["--scanner", "pyadkin", "--plan", "{nyq}"], "at or above Nyquist"),
        (["--scanner", "{broken}"], "malformed model JSON"),
        # an unstable pole pair ran into a tip crash blamed on the injection (exit 3)
        (["--scanner", "{unstable}"], "has right-half-plane pole(s) at 8000 Hz; a scanner plant is open-loop stable"),
    ],
)
def test_bad_input_exits_2(tmp_path, capsys, args, text):
    (tmp_path / "plan.toml").write_text("averages = 2\n[[band]\nf_start_hz = 1\n")
    (tmp_path / "nyq.toml").write_text(SMALL_PLAN.replace("2000.0", "25000.0"))
    (tmp_path / "broken.json").write_text('{"stmid_model": 1,\n  oops}\n')
    d = pyadkin().to_dict()
    d["pole_pairs"] = [{"hz": 8000.0, "damping": -0.01}] + d["pole_pairs"][1:]
    (tmp_path / "unstable.json").write_text(json.dumps(d))
    subs = {"bad": str(tmp_path / "bad"), "plan": str(tmp_path / "plan.toml"), "nyq": str(tmp_path / "nyq.toml"),
            "broken": str(tmp_path / "broken.json"), "unstable": str(tmp_path / "unstable.json")}
    args = [a.format(**subs) for a in args]
    assert main(["simulate", *args, "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err
    assert text in err and err.count("\n") == 1
    assert not (tmp_path / "o").exists()


def test_dialects_read_back_alike(tmp_path, capsys):
    """The same seeded run written as comma CSV, German CSV and tab real/imag
    in kHz (*.txt): load_campaign reads identical responses back (the files
    carry 11 significant digits: rtol 1e-9 on magnitude, 1e-9 rad on phase)."""
    import numpy as np

    from stmid.io.campaign import load_campaign

    plan = tmp_path / "plan.toml"
    plan.write_text(SMALL_PLAN)
    loaded = {}
    for dialect in ("setup-block", "german", "tab-reim-khz"):
        out = tmp_path / dialect
        assert main(["simulate", "--scanner", "pyadkin", "--plan", str(plan), "--seed", "2",
                     "--dialect", dialect, "--out", str(out)]) == 0
        loaded[dialect] = load_campaign(out)
    assert (tmp_path / "tab-reim-khz" / "u2y.txt").is_file()
    assert "Betrag (dB)" in (tmp_path / "german" / "u2y.csv").read_text(encoding="utf-8")
    ref = loaded["setup-block"]
    for dialect in ("german", "tab-reim-khz"):
        for key in ("r2y", "r2w", "u2y", "u2w"):
            a, b = loaded[dialect].frf(key), ref.frf(key)
            np.testing.assert_allclose(np.abs(a.h), np.abs(b.h), rtol=1e-9, atol=0)
            np.testing.assert_allclose(np.angle(a.h / b.h), 0.0, rtol=0, atol=1e-9)
            np.testing.assert_allclose(a.coherence, b.coherence, rtol=1e-9, atol=0)
