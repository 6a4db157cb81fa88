"""Writing a simulated swept-sine campaign directory (SPEC §7).

Files written, all at once through :func:`~stmid.io.atomic.atomic_output_dir`
(a crash or any error leaves the target untouched):

* ``r2y.csv``, ``r2w.csv``, ``u2y.csv``, ``u2w.csv`` — analyzer-style exports,
  by default the ``setup-block`` dialect (``---Measurement Setup---`` block,
  then ``Frequency (Hz),Magnitude (dB),Phase (deg),Coherence``); any dialect
  of :mod:`stmid.io.dialects` per sweep (``tab-reim-khz`` files end in ``.txt``);
* ``campaign.toml`` — ``fs_hz``, ``[files]``, ``[zoh]`` (disabled for analog
  recordings, whose ratios are ``G`` itself; enabled with 0 extra samples
  for digital ones, whose ratios are ``G_d ~ z G``), ``[controller]`` (the PI in
  the loop), ``[experiment]`` (``simulated_time_s``, ``averages``, ``seed``,
  ``scanner``, ``plan`` and ``noise = "output"``: the simulated noise is the
  pre-amplifier's, at the plant output);
* ``plan.toml`` — the plan that was run;
* ``truth_model.json`` — the small-signal plant the simulator was built from
  (model JSON of SPEC §7), to compare fits with.
"""

from __future__ import annotations

import os
from collections.abc import Mapping
from pathlib import Path

from ..errors import InputError
from ..frd import FrequencyResponse
from ..model import ResonantModel
from .atomic import atomic_output_dir
from .campaign import MANIFEST, campaign_toml
from .dialects import DIALECT_SUFFIX, DIALECTS, ExportDialect, format_analyzer_text
from .jsontext import json_text

__all__ = ["write_simulated_campaign", "file_dialects", "FRF_KEYS"]

#: The four FRFs, in the order the manifest's ``[files]`` lists them.
FRF_KEYS = ("r2y", "r2w", "u2y", "u2w")


def file_dialects(dialects: Mapping[str, str] | None) -> dict[str, ExportDialect]:
    """Dialect of each FRF file from one per sweep (``{"r": ..., "u": ...}``,
    a missing sweep gets ``"setup-block"``).

    Raises
    ------
    InputError
        A key other than ``"r"``/``"u"`` or an unknown dialect.
    """
    dialects = dict(dialects or {})
    for sweep, dialect in dialects.items():
        if sweep not in ("r", "u") or dialect not in DIALECTS:
            raise InputError(
                f"dialect for sweep {sweep!r}: {dialect!r}",
                expected="sweep 'r' or 'u' and one of " + ", ".join(DIALECTS),
            )
    return {key: dialects.get(key[0], "setup-block") for key in FRF_KEYS}


def write_simulated_campaign(
    out_dir: str | os.PathLike[str],
    *,
    frfs: Mapping[str, FrequencyResponse],
    fs_hz: float,
    ki: float,
    wc_rad_s: float,
    simulated_time_s: float,
    averages: int,
    plan_toml: str,
    truth: ResonantModel,
    scanner: str,
    seed: int | None,
    setup: Mapping[str, object],
    hold_enabled: bool = False,
    dialects: Mapping[str, ExportDialect] | None = None,
) -> Path:
    """Write the campaign directory ``out_dir``; returns its path.

    Parameters
    ----------
    out_dir
        Target directory (created; existing files of the same names replaced).
    frfs
        The four closed-loop FRFs (with coherence).
    fs_hz, ki, wc_rad_s
        Loop sampling frequency (Hz) and PI gains (1/s, rad/s) for the manifest.
    simulated_time_s, averages
        Physical duration of the experiment (s) and averages per point.
    plan_toml
        Text of the plan (written as ``plan.toml``).
    truth
        Small-signal plant of the simulated loop.
    scanner, seed
        Provenance for ``[experiment]``.
    setup
        ``Key: Value`` lines for each file's measurement-setup block.
    hold_enabled
        ``[zoh] enabled``: False for analog recordings (``u2y/u2w = G``),
        True for the controller's sequences (``u2y/u2w = G_d ~ z G``).
    dialects
        Export dialect per sweep, ``{"r": ..., "u": ...}`` (a missing sweep
        gets ``"setup-block"``).
    """
    chosen = file_dialects(dialects)
    files = {key: key + DIALECT_SUFFIX[d] for key, d in chosen.items()}
    experiment: dict[str, object] = {
        "simulated_time_s": float(simulated_time_s),
        "averages": int(averages),
        "scanner": scanner,
        "plan": "plan.toml",
        "noise": "output",
    }
    if seed is not None:
        experiment["seed"] = int(seed)
    manifest = campaign_toml(
        fs_hz=fs_hz,
        files=files,
        zoh={"enabled": bool(hold_enabled), "extra_delay_samples": 0},
        controller={"ki": float(ki), "wc_rad_s": float(wc_rad_s), "integrator": "tustin"},  # sim.controller.DigitalPI
        experiment=experiment,
        description=f"simulated swept-sine campaign ({scanner}) written by stmid simulate",
    )
    with atomic_output_dir(out_dir) as stage:
        for key, name in files.items():
            head = {"Device": "stmid simulate", "Measurement": key, **setup}
            (stage / name).write_text(format_analyzer_text(frfs[key], dialect=chosen[key], setup=head),
                                      encoding="utf-8", newline="\n")
        (stage / "plan.toml").write_text(plan_toml, encoding="utf-8", newline="\n")
        (stage / "truth_model.json").write_text(json_text(truth.to_dict()), encoding="utf-8",
                                                newline="\n")
        (stage / MANIFEST).write_text(manifest, encoding="utf-8", newline="\n")
    return Path(out_dir)
