"""``stmid simulate`` command line: outputs, exit codes and messages."""

from __future__ import annotations

import json

import pytest

from stmid.cli import main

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
    from stmid.reference import lyding

    m = tmp_path / "m.json"
    m.write_text(json.dumps(lyding().to_dict()))
    plan = tmp_path / "plan.toml"
    plan.write_text(SMALL_PLAN)
    assert main(["simulate", "--scanner", str(m), "--plan", str(plan), "--out", str(tmp_path / "o")]) == 0


def test_print_plan(capsys):
    assert main(["simulate", "--scanner", "pyadkin", "--print-plan"]) == 0
    text = capsys.readouterr().out
    from stmid.sim.plan import parse_plan

    assert len(parse_plan(text).bands) >= 4


def test_crash_exits_3_with_one_line(tmp_path, capsys):
    plan = tmp_path / "crash.toml"
    plan.write_text(SMALL_PLAN.replace("amplitude_u = 2e-5", "amplitude_u = 0.2"))
    out = tmp_path / "camp"
    assert main(["simulate", "--scanner", "pyadkin", "--plan", str(plan), "--out", str(out)]) == 3
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("stmid: error: tip crash at t = ")
    assert not out.exists()


@pytest.mark.parametrize(
    "args, text",
    [
        (["--scanner", "nosuch"], "unknown scanner 'nosuch'"),
        (["--scanner", "{bad}.json"], "no such file"),
        (["--scanner", "pyadkin", "--plan", "{plan}"], "plan.toml:2: malformed TOML"),
        (["--scanner", "pyadkin", "--plan", "{nyq}"], "at or above Nyquist"),
        (["--scanner", "{broken}"], "malformed model JSON"),
    ],
)
def test_bad_input_exits_2(tmp_path, capsys, args, text):
    (tmp_path / "plan.toml").write_text("averages = 2\n[[band]\nf_start_hz = 1\n")
    (tmp_path / "nyq.toml").write_text(SMALL_PLAN.replace("2000.0", "25000.0"))
    (tmp_path / "broken.json").write_text('{"stmid_model": 1,\n  oops}\n')
    subs = {"bad": str(tmp_path / "bad"), "plan": str(tmp_path / "plan.toml"), "nyq": str(tmp_path / "nyq.toml"),
            "broken": str(tmp_path / "broken.json")}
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
