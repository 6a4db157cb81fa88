"""Campaign directories: ``campaign.toml`` plus four FRF files (SPEC §7).

Reference of the manifest (every key below is checked; unknown keys are refused
so that a typo does not silently fall back to a default)::

    fs_hz = 50000.0                # required, Hz
    [files]                        # required: paths relative to the directory
    r2y = "r2y.csv"
    r2w = "r2w.csv"
    u2y = "u2y.csv"
    u2w = "u2w.csv"
    [zoh]                          # optional; defaults enabled = true, 0 extra samples
    enabled = true
    extra_delay_samples = 0
    [controller]                   # optional: the PI in the loop while measuring
    ki = 2.0                       # signed, 1/s
    wc_rad_s = 10000.0
    integrator = "tustin"          # optional: "continuous" (default, 1/s), "tustin" or
                                   # "backward_euler" (digital at fs_hz)
    [format]                       # optional read hints passed to read_frf for every file
    columns = ["freq_hz", "mag_db", "phase_deg"]
    channel = "Channel 2"
    phase_sign = -1                # optional: the files' phase convention (stmid.io.phase)
    phase_offset_deg = 0.0
    [experiment]                   # optional; written by the simulator
    simulated_time_s = 95.2
    averages = 20                  # averages per point: turns coherence into variance
    noise = "output"               # "independent" (default) or "output": how FRF errors
                                   # relate, i.e. how variance propagates into G1, G2
"""

from __future__ import annotations

import math
import os
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np

from ..errors import CampaignError, StmidError
from ..loop import INTEGRATORS, NOISE_MODELS, PATHS, Campaign, Hold, PIController
from .files import as_path, parse_toml, read_text_file
from .limits import clip
from .schema import Flag, Integer, Number, Table, Text, TextList, validate

__all__ = ["load_campaign", "campaign_toml", "MANIFEST", "SCHEMA"]

MANIFEST = "campaign.toml"

#: Physical range of every frequency stmid accepts in a file (Hz).
F_MIN_HZ, F_MAX_HZ = 1e-6, 1e12
_RAD_S = 2.0 * math.pi

#: The one schema of ``campaign.toml`` (module docstring), checked before any value is used.
SCHEMA = Table(
    {
        "description": Text(),
        "fs_hz": Number(F_MIN_HZ, F_MAX_HZ, required=True, unit="Hz"),
        "files": Table({k: Text(required=True, nonempty=True, max_len=4096) for k in PATHS}, required=True),
        "zoh": Table({"enabled": Flag(), "extra_delay_samples": Integer(0, 10_000)}),
        "controller": Table(
            {
                "ki": Number(0.0, 1e12, required=True, magnitude=True, unit="1/s"),
                "wc_rad_s": Number(F_MIN_HZ * _RAD_S, F_MAX_HZ * _RAD_S, required=True, unit="rad/s"),
                "integrator": Text(choices=INTEGRATORS),
            }
        ),
        "format": Table(
            {
                "columns": TextList(max_items=64, string=True),  # as formats.md allows
                "channel": Text(max_len=1000),
                "phase_sign": Integer(-1, 1, values=(-1, 1)),  # 0 passed, and the reader's error named r2w.csv
                "phase_offset_deg": Number(-360.0, 360.0, unit="deg"),
            }
        ),
        "experiment": Table(
            {
                "simulated_time_s": Number(0.0, 1e9, unit="s"),
                "averages": Integer(1, 10**9),
                "noise": Text(choices=NOISE_MODELS),
                "plan": Text(max_len=4096),
                "seed": Integer(0, 2**63 - 1),
                "scanner": Text(max_len=1000),
                "notes": Text(),
            }
        ),
    }
)


def _read_toml(path: Path) -> dict[str, Any]:
    text = read_text_file(path, what="campaign manifest", error=CampaignError, encoding="utf-8-sig")  # a Windows editor's BOM
    return parse_toml(text, path=path, error=CampaignError)


def load_campaign(path: str | os.PathLike[str]) -> Campaign:
    """Read a campaign directory (or its ``campaign.toml``) into a :class:`Campaign`.

    ``campaign.toml`` is checked against :data:`SCHEMA` first (types, ranges,
    unknown keys: each a :class:`~stmid.errors.CampaignError` naming the key).
    The four FRFs are read with :func:`stmid.read_frf`, each on its own grid;
    ``[format]`` hints apply to all of them. Degenerate campaigns are refused:
    two files holding the same response, or points above the Nyquist
    frequency ``fs_hz / 2`` of the digital loop.
    """
    from .read import read_frf

    p = as_path(path, "campaign")
    manifest = p / MANIFEST if p.is_dir() else p
    if not p.exists():
        raise CampaignError("campaign directory does not exist", path=p)
    root = manifest.parent
    cfg = _read_toml(manifest)
    validate(cfg, SCHEMA, path=manifest, error=CampaignError, toml=True)
    fs_hz = float(cfg["fs_hz"])
    files = cfg["files"]
    zoh = cfg.get("zoh", {})
    hold = Hold(fs_hz, zoh.get("enabled", True), zoh.get("extra_delay_samples", 0))

    declared = None
    if "controller" in cfg:
        ctl = cfg["controller"]
        integrator = ctl.get("integrator", "continuous")
        try:
            declared = PIController(float(ctl["ki"]), float(ctl["wc_rad_s"]), integrator,
                                    None if integrator == "continuous" else fs_hz)
        except StmidError as exc:
            raise CampaignError(str(exc), path=manifest) from None

    fmt = cfg.get("format", {})
    exp = cfg.get("experiment", {})
    frs = {}
    for key in PATHS:
        rel = files[key]
        fpath = root / rel
        if not fpath.is_file():
            raise CampaignError(f"[files] {key} = {clip(rel, 200)!r}: file not found", path=manifest)
        frs[key] = read_frf(fpath, columns=fmt.get("columns"), channel=fmt.get("channel"),
                            phase_sign=int(fmt.get("phase_sign", 1)),
                            phase_offset_deg=float(fmt.get("phase_offset_deg", 0.0))).with_(name=key)
    _check_distinct(frs, files, manifest)
    _check_nyquist(frs, files, fs_hz, manifest)

    return Campaign(
        r2w=frs["r2w"],
        r2y=frs["r2y"],
        u2w=frs["u2w"],
        u2y=frs["u2y"],
        hold=hold,
        declared_pi=declared,
        n_averages=exp.get("averages"),
        noise_model=exp.get("noise", "independent"),
        source=os.fspath(root),
        meta={k: v for k, v in exp.items()},
    )


def _check_distinct(frs: Mapping[str, Any], files: Mapping[str, str], manifest: Path) -> None:
    """Two of the four closed-loop FRFs equal point for point cannot be
    measurements of one loop (r2w = u2w would mean K = 1 exactly, SPEC §2)."""
    keys = list(PATHS)
    for i, a in enumerate(keys):
        for b in keys[i + 1:]:
            fa, fb = frs[a], frs[b]
            if len(fa) == len(fb) and np.array_equal(fa.f_hz, fb.f_hz) and np.array_equal(fa.h, fb.h):
                raise CampaignError(
                    f"[files] {a} ({clip(files[a], 80)}) and {b} ({clip(files[b], 80)}) hold the same "
                    "response point for point",
                    path=manifest, expected="four different measurements (r2w, r2y, u2w, u2y)",
                )


def _check_nyquist(frs: Mapping[str, Any], files: Mapping[str, str], fs_hz: float, manifest: Path) -> None:
    """Points above fs/2 cannot come from the digital loop running at ``fs_hz``."""
    for key in PATHS:
        top = float(frs[key].f_hz[-1])
        if top > fs_hz / 2 * (1 + 1e-9):
            raise CampaignError(
                f"fs_hz = {fs_hz:g} Hz, but [files] {key} ({clip(files[key], 80)}) has points up to "
                f"{top:g} Hz, above the Nyquist frequency {fs_hz / 2:g} Hz",
                path=manifest, expected="the loop's sampling frequency in fs_hz",
            )


def _toml_value(v: Any) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (int, float)):
        return repr(v)
    if isinstance(v, str):
        return '"' + v.replace("\\", "\\\\").replace('"', '\\"') + '"'
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_toml_value(x) for x in v) + "]"
    raise TypeError(f"cannot write {type(v).__name__} to TOML")


def campaign_toml(
    *,
    fs_hz: float,
    files: Mapping[str, str],
    zoh: Mapping[str, Any] | None = None,
    controller: Mapping[str, Any] | None = None,
    format: Mapping[str, Any] | None = None,
    experiment: Mapping[str, Any] | None = None,
    description: str | None = None,
) -> str:
    """Text of a ``campaign.toml`` that :func:`load_campaign` reads back."""
    lines = []
    if description:
        lines.append(f"description = {_toml_value(description)}")
    lines.append(f"fs_hz = {_toml_value(float(fs_hz))}")
    for name, table in (
        ("files", files),
        ("zoh", zoh),
        ("controller", controller),
        ("format", format),
        ("experiment", experiment),
    ):
        if table:
            lines.append("")
            lines.append(f"[{name}]")
            lines.extend(f"{k} = {_toml_value(v)}" for k, v in table.items())
    return "\n".join(lines) + "\n"
