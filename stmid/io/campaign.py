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

import os
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from ..errors import CampaignError, StmidError
from ..loop import INTEGRATORS, NOISE_MODELS, PATHS, Campaign, Hold, PIController
from .files import parse_toml, read_text_file

__all__ = ["load_campaign", "campaign_toml", "MANIFEST"]

MANIFEST = "campaign.toml"

_ALLOWED = {
    "": {"fs_hz", "files", "zoh", "controller", "format", "experiment", "description"},
    "files": set(PATHS),
    "zoh": {"enabled", "extra_delay_samples"},
    "controller": {"ki", "wc_rad_s", "integrator"},
    "format": {"columns", "channel", "phase_sign", "phase_offset_deg"},
    "experiment": {"simulated_time_s", "averages", "noise", "plan", "seed", "scanner", "notes"},
}


def _check_keys(table: Mapping[str, Any], section: str, path: Path) -> None:
    extra = set(table) - _ALLOWED[section]
    if extra:
        where = f"[{section}]" if section else "top level"
        raise CampaignError(
            f"unknown key(s) {', '.join(sorted(extra))} at {where}",
            path=path,
            expected=", ".join(sorted(_ALLOWED[section])),
        )


def _number(table: Mapping[str, Any], key: str, section: str, path: Path, *, positive: bool) -> float:
    where = f"[{section}] {key}" if section else key
    if key not in table:
        raise CampaignError(f"missing key {where}", path=path)
    v = table[key]
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        raise CampaignError(f"{where} must be a number, got {v!r}", path=path)
    v = float(v)
    if positive and not v > 0:
        raise CampaignError(f"{where} must be > 0, got {v!r}", path=path)
    return v


def _read_toml(path: Path) -> dict[str, Any]:
    text = read_text_file(path, what="campaign manifest", error=CampaignError)
    return parse_toml(text, path=path, error=CampaignError)


def load_campaign(path: str | os.PathLike[str]) -> Campaign:
    """Read a campaign directory (or its ``campaign.toml``) into a :class:`Campaign`.

    The four FRFs are read with :func:`stmid.read_frf`, each on its own grid;
    ``[format]`` hints apply to all of them.
    """
    from .read import read_frf

    p = Path(path)
    manifest = p / MANIFEST if p.is_dir() else p
    if not p.exists():
        raise CampaignError("campaign directory does not exist", path=p)
    root = manifest.parent
    cfg = _read_toml(manifest)
    _check_keys(cfg, "", manifest)
    fs_hz = _number(cfg, "fs_hz", "", manifest, positive=True)

    files = cfg.get("files")
    if not isinstance(files, Mapping):
        raise CampaignError("missing table [files]", path=manifest, expected=f"keys {', '.join(PATHS)}")
    _check_keys(files, "files", manifest)
    missing = [k for k in PATHS if k not in files]
    if missing:
        raise CampaignError(f"[files] lacks {', '.join(missing)}", path=manifest)

    zoh = cfg.get("zoh", {})
    _check_keys(zoh, "zoh", manifest)
    enabled = zoh.get("enabled", True)
    extra = zoh.get("extra_delay_samples", 0)
    if not isinstance(enabled, bool):
        raise CampaignError(f"[zoh] enabled must be true or false, got {enabled!r}", path=manifest)
    if isinstance(extra, bool) or not isinstance(extra, int) or extra < 0:
        raise CampaignError(
            f"[zoh] extra_delay_samples must be an integer >= 0, got {extra!r}", path=manifest
        )
    hold = Hold(fs_hz, enabled, extra)

    declared = None
    if "controller" in cfg:
        ctl = cfg["controller"]
        _check_keys(ctl, "controller", manifest)
        ki = _number(ctl, "ki", "controller", manifest, positive=False)
        wc = _number(ctl, "wc_rad_s", "controller", manifest, positive=True)
        integrator = ctl.get("integrator", "continuous")
        if integrator not in INTEGRATORS:
            raise CampaignError(f"[controller] integrator {integrator!r} is not known", path=manifest,
                                expected=", ".join(repr(v) for v in INTEGRATORS))
        try:
            declared = PIController(ki, wc, integrator, None if integrator == "continuous" else fs_hz)
        except StmidError as exc:
            raise CampaignError(str(exc), path=manifest) from None

    fmt = cfg.get("format", {})
    _check_keys(fmt, "format", manifest)
    columns = fmt.get("columns")
    channel = fmt.get("channel")
    if columns is not None and not (
        isinstance(columns, list) and all(isinstance(c, str) for c in columns)
    ):
        raise CampaignError("[format] columns must be a list of strings", path=manifest)
    if channel is not None and not isinstance(channel, str):
        raise CampaignError("[format] channel must be a string", path=manifest)
    phase_sign = fmt.get("phase_sign", 1)
    phase_offset = fmt.get("phase_offset_deg", 0.0)
    if isinstance(phase_sign, bool) or phase_sign not in (1, -1):
        raise CampaignError(f"[format] phase_sign must be 1 or -1, got {phase_sign!r}", path=manifest)
    if isinstance(phase_offset, bool) or not isinstance(phase_offset, (int, float)):
        raise CampaignError(f"[format] phase_offset_deg must be a number, got {phase_offset!r}", path=manifest)

    exp = cfg.get("experiment", {})
    _check_keys(exp, "experiment", manifest)
    n_avg = exp.get("averages")
    if n_avg is not None and (isinstance(n_avg, bool) or not isinstance(n_avg, int) or n_avg < 1):
        raise CampaignError(f"[experiment] averages must be an integer >= 1, got {n_avg!r}", path=manifest)

    noise = exp.get("noise", "independent")
    if noise not in NOISE_MODELS:
        raise CampaignError(
            f"[experiment] noise = {noise!r} is not a noise model", path=manifest, expected=" or ".join(repr(m) for m in NOISE_MODELS)
        )

    frs = {}
    for key in PATHS:
        rel = files[key]
        if not isinstance(rel, str) or not rel:
            raise CampaignError(f"[files] {key} must be a file name", path=manifest)
        fpath = root / rel
        if not fpath.is_file():
            raise CampaignError(f"[files] {key} = {rel!r}: file not found", path=manifest)
        frs[key] = read_frf(fpath, columns=columns, channel=channel, phase_sign=phase_sign,
                            phase_offset_deg=float(phase_offset)).with_(name=key)

    return Campaign(
        r2w=frs["r2w"],
        r2y=frs["r2y"],
        u2w=frs["u2w"],
        u2y=frs["u2y"],
        hold=hold,
        declared_pi=declared,
        n_averages=n_avg,
        noise_model=noise,
        source=os.fspath(root),
        meta={k: v for k, v in exp.items()},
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
