"""campaign.toml and model.json checked by type and range before use; degenerate campaigns refused.

Truth: each hostile value below is outside the documented range or of the wrong
type (SPEC §7, stmid/io/campaign.py, stmid/io/modelfile.py), so the reader must
raise the stated error naming the key; the untouched files load.
"""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest

from stmid.errors import CampaignError, InputError
from stmid.io.campaign import load_campaign
from stmid.io.modelfile import read_model
from stmid.reference import scanner

CAMPAIGN = Path(__file__).resolve().parent / "data" / "campaigns" / "lyding"
HUGE = "1" + "0" * 400


def _campaign(tmp_path: Path, edit) -> Path:
    d = tmp_path / "camp"
    shutil.copytree(CAMPAIGN, d)
    text = (d / "campaign.toml").read_text(encoding="utf-8")
    (d / "campaign.toml").write_text(edit(text), encoding="utf-8")
    return d


def _set_table(name: str, value: str):
    """Replace table ``[name]`` by ``name = value`` at the top."""
    def edit(text: str) -> str:
        out, skip = [], False
        for line in text.splitlines():
            if line.startswith("["):
                skip = line.strip() == f"[{name}]"
            if not skip:
                out.append(line)
        return f"{name} = {value}\n" + "\n".join(out) + "\n"
    return edit


@pytest.mark.parametrize("edit, match", [
    (lambda t: t.replace("fs_hz = 50000.0", f"fs_hz = {HUGE}"), r"fs_hz must be a finite number.*too large for a float"),
    (lambda t: t.replace("fs_hz = 50000.0", "fs_hz = 1e-300"), r"fs_hz must be a finite number, 1e-06 <= x <= 1e\+12 Hz, got 1e-300"),
    (lambda t: t.replace("fs_hz = 50000.0", "fs_hz = true"), r"fs_hz must be a finite number.*got a boolean"),
    (lambda t: t.replace("fs_hz = 50000.0", "fs_hz = nan"), r"fs_hz must be a finite number.*got nan"),
    (lambda t: t.replace("ki = 4.0", f"ki = {HUGE}"), r"\[controller\] ki must be a finite number.*too large"),
    (lambda t: t.replace("ki = 4.0", 'ki = "4"'), r"\[controller\] ki must be a finite number.*got a string"),
    (_set_table("zoh", "3"), r"\[zoh\] must be a table.*got 3"),
    (_set_table("experiment", "[1, 2]"), r"\[experiment\] must be a table.*got a list"),
    (_set_table("controller", '"pi"'), r"\[controller\] must be a table.*got a string"),
    (lambda t: t.replace("averages = 20", "averages = 2.5"), r"\[experiment\] averages must be an integer from 1"),
    (lambda t: t.replace("seed = 1", 'seed = [1]'), r"\[experiment\] seed must be an integer"),
    (lambda t: t.replace("extra_delay_samples = 0", "extra_delay_samples = true"), r"\[zoh\] extra_delay_samples must be an integer"),
    (lambda t: t + '[format]\ncolumns = ["freq_hz", 2]\n', r"\[format\] columns must be a list of strings"),
    (lambda t: t + "[format]\nchannel = 3\n", r"\[format\] channel must be a string"),
    (lambda t: t.replace('r2y = "r2y.csv"', "r2y = 5"), r"\[files\] r2y must be a string"),
    (lambda t: t.replace("fs_hz = 50000.0", "fs_hz = " + "[" * 3000 + "]" * 3000), r"campaign\.toml: invalid TOML"),
    (lambda t: t.replace("fs_hz = 50000.0", "fs_hz = 15000.0"), r"fs_hz = 15000 Hz, but \[files\] r2w .* up to 10000 Hz, above the Nyquist"),
], ids=["fs-huge-int", "fs-tiny", "fs-bool", "fs-nan", "ki-huge", "ki-str", "zoh-int", "experiment-array",
        "controller-str", "averages-float", "seed-list", "delay-bool", "columns-int", "channel-int", "file-int",
        "deep-array", "nyquist"])
def test_hostile_manifest_values_name_the_key(tmp_path, edit, match):
    d = _campaign(tmp_path, edit)
    with pytest.raises(CampaignError, match=match) as exc:
        load_campaign(d)
    assert "campaign.toml" in str(exc.value) and "\n" not in str(exc.value)


def test_the_untouched_campaign_loads(tmp_path):
    d = _campaign(tmp_path, lambda t: t)
    camp = load_campaign(d)
    assert camp.hold.fs_hz == 50000.0 and len(camp.u2y) == 722


def test_identical_files_are_a_campaign_error_not_a_linalg_error(tmp_path):
    d = _campaign(tmp_path, lambda t: t)
    for name in ("r2w.csv", "r2y.csv", "u2w.csv"):
        shutil.copyfile(d / "u2y.csv", d / name)
    with pytest.raises(CampaignError, match=r"\[files\] r2w \(r2w\.csv\) and r2y \(r2y\.csv\) hold the same response"):
        load_campaign(d)


def test_a_zero_divisor_is_a_division_error_naming_the_frequency(tmp_path):
    from stmid.errors import DivisionError

    d = _campaign(tmp_path, lambda t: t)
    lines = (d / "u2w.csv").read_text(encoding="utf-8").splitlines()
    k = next(i for i, x in enumerate(lines) if x[:1].isdigit())
    cells = lines[k].split(",")
    lines[k] = ",".join([cells[0], "-100000", *cells[2:]])  # 10**(-5000) underflows to 0
    (d / "u2w.csv").write_text("\n".join(lines) + "\n", encoding="utf-8")
    # refused when the campaign is read, naming the file (the division said "divisor is 0j at 10 Hz")
    with pytest.raises(DivisionError, match=r"u2w\.csv: u2w is exactly 0 at 10 Hz \(1 of \d+ points\)"):
        load_campaign(d).plant()


def _model_file(tmp_path: Path, change) -> Path:
    d = scanner("lyding").to_dict()
    change(d)
    p = tmp_path / "model.json"
    p.write_text(json.dumps(d), encoding="utf-8")
    return p


def _set(key, value):
    def change(d):
        d[key] = value
    return change


def _set_pair(which, i, key, value):
    def change(d):
        d[which][i][key] = value
    return change


@pytest.mark.parametrize("change, match", [
    (_set("dc_gain", True), r"dc_gain must be a finite number, 1e-30 <= \|x\| <= 1e\+30, got a boolean"),
    (_set("dc_gain", 1e300), r"dc_gain must be .* got 1e\+300"),
    (_set("dc_gain", 1e-300), r"dc_gain must be .* got 1e-300"),
    (_set("dc_gain", 5e-324), r"dc_gain must be .* got 5e-324"),
    (_set("dc_gain", "213"), r"dc_gain must be a finite number.*got a string"),
    (_set("dc_gain", 10**400), r"dc_gain must be a finite number.*too large for a float"),
    (_set("dc_gain_db", 99.0), r"dc_gain_db = 99.0 disagrees with dc_gain = 213.0"),
    (_set("delay_s", float("nan")), r"delay_s must be a finite number, 0 <= x <= 1 s, got nan"),
    (_set("real_poles_hz", [1000.0, 1e300]), r"real_poles_hz\[1\] must be a finite number.*got 1e\+300"),
    (_set("real_poles_hz", 1000.0), r"real_poles_hz must be a list"),
    (_set_pair("pole_pairs", 2, "hz", 1e-300), r"pole_pairs\[2\]\.hz must be a finite number.*got 1e-300"),
    (_set_pair("pole_pairs", 0, "damping", 11.0), r"pole_pairs\[0\]\.damping must be a finite number, -1 <= x <= 10"),
    (_set_pair("zero_pairs", 1, "damping", False), r"zero_pairs\[1\]\.damping must be a finite number.*boolean"),
    (_set("pole_pairs", [{"hz": 100.0 + i, "damping": 0.01} for i in range(51)]), r"pole_pairs must be a list of at most 50 entries, got 51"),
    (_set("pole_pairs", {"hz": 1.0}), r"pole_pairs must be a list"),
    (_set("zero_pairs", [5]), r"zero_pairs\[0\] must be a table"),
    (_set("integrators", 5), r"integrators must be an integer from 0 to 4, got 5"),
    (_set("integrators", 1.0), r"integrators must be an integer"),
    (_set("stmid_model", True), r"not an stmid model \(stmid_model = True\)"),
    (_set("form", "rational"), r"form must be one of 'resonant', got 'rational'"),
], ids=["gain-bool", "gain-huge", "gain-tiny", "gain-subnormal", "gain-str", "gain-bigint", "gain-db", "delay-nan",
        "pole-huge", "poles-scalar", "pair-tiny", "damping-11", "damping-bool", "51-pairs", "pairs-table",
        "pair-int", "integrators-5", "integrators-float", "version-bool", "form"])
def test_hostile_model_values_name_the_key(tmp_path, change, match):
    p = _model_file(tmp_path, change)
    with pytest.raises(InputError, match=match) as exc:
        read_model(p)
    assert "model.json" in str(exc.value)


def test_the_reference_model_and_an_integrators_key_are_accepted(tmp_path):
    ref = scanner("lyding")
    assert read_model(_model_file(tmp_path, lambda d: None)) == ref
    from dataclasses import replace

    assert read_model(_model_file(tmp_path, _set("integrators", 2))) == replace(ref, integrators=2)
