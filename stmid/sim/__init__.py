"""Time-domain simulator of the STM Z loop and simulated swept-sine campaigns (SPEC §6).

Modules, in data-flow order: :mod:`.plant` (mechanical path, exact sampled
form), :mod:`.junction` (tunneling junction, pre-amplifier, A/D),
:mod:`.controller` (digital PI), :mod:`.loop` (time stepping, linear truth),
:mod:`.plan` (swept-sine plans), :mod:`.sweep` (the experiment, lock-in),
:mod:`.campaign` (simulate and write a campaign), :mod:`.scalar` (per-sample
reference loop), :mod:`.crash` (:class:`TipCrash`); chapter 4: :mod:`.selftune`
(varying LBH, C~ estimators, self-tuning PI), :mod:`.surface` (topography + LBH
maps), :mod:`.scan` (raster scans); chapter 5: :mod:`.hdl` (lithography lines).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from .._lazy import lazy_attributes

#: Public name -> defining module, imported on first use (PEP 562): importing one
#: sub-module (say the sweep engine) does not load the others (hdl -> selftune ->
#: lbh) nor their dependencies.
_LAZY: dict[str, str] = {
    "simulate_campaign": ".campaign",
    "DigitalPI": ".controller",
    "TipCrash": ".crash",
    "Adc": ".junction",
    "Junction": ".junction",
    "PreAmp": ".junction",
    "HdlRun": ".hdl",
    "HdlSettings": ".hdl",
    "hdl_loop": ".hdl",
    "simulate_hdl": ".hdl",
    "Recording": ".loop",
    "StmLoop": ".loop",
    "default_ki": ".loop",
    "simulate": ".loop",
    "Band": ".plan",
    "SweepPlan": ".plan",
    "parse_plan": ".plan",
    "read_plan": ".plan",
    "plan_to_toml": ".plan",
    "ScanResult": ".scan",
    "ScanSettings": ".scan",
    "run_scan": ".scan",
    "Dither": ".selftune",
    "SelfTuning": ".selftune",
    "TunedRecording": ".selftune",
    "run_tuned": ".selftune",
    "Surface": ".surface",
    "builtin_surface": ".surface",
    "read_surface": ".surface",
    "SweepResult": ".sweep",
    "build_jobs": ".sweep",
    "default_plan": ".sweep",
    "run_sweep": ".sweep",
}

if TYPE_CHECKING:  # pragma: no cover
    from .campaign import simulate_campaign
    from .controller import DigitalPI
    from .crash import TipCrash
    from .junction import Adc, Junction, PreAmp
    from .hdl import HdlRun, HdlSettings, hdl_loop, simulate_hdl
    from .loop import Recording, StmLoop, default_ki, simulate
    from .plan import Band, SweepPlan, parse_plan, plan_to_toml, read_plan
    from .scan import ScanResult, ScanSettings, run_scan
    from .selftune import Dither, SelfTuning, TunedRecording, run_tuned
    from .surface import Surface, builtin_surface, read_surface
    from .sweep import SweepResult, build_jobs, default_plan, run_sweep

__getattr__, __dir__ = lazy_attributes(__name__, globals(), _LAZY)

__all__ = [
    "Adc",
    "Band",
    "DigitalPI",
    "HdlRun",
    "HdlSettings",
    "Dither",
    "Junction",
    "PreAmp",
    "Recording",
    "ScanResult",
    "ScanSettings",
    "SelfTuning",
    "StmLoop",
    "Surface",
    "SweepPlan",
    "SweepResult",
    "TipCrash",
    "TunedRecording",
    "build_jobs",
    "builtin_surface",
    "default_ki",
    "default_plan",
    "hdl_loop",
    "parse_plan",
    "read_plan",
    "plan_to_toml",
    "read_surface",
    "run_scan",
    "run_sweep",
    "run_tuned",
    "simulate",
    "simulate_campaign",
    "simulate_hdl",
]
