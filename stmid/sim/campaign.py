"""Simulate a whole identification campaign and write it (SPEC §6-§7).

:func:`simulate_campaign` is the one call behind ``stmid simulate`` and the
generator of the example data: model -> loop -> plan -> sweep -> directory.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Mapping

from ..io.dialects import ExportDialect
from ..model import ResonantModel
from ..reference import scanner as reference_scanner
from .loop import StmLoop
from .plan import SweepPlan, plan_to_toml
from .sweep import Record, SweepResult, default_plan, run_sweep

__all__ = ["simulate_campaign"]


def simulate_campaign(
    out_dir: str | os.PathLike[str],
    *,
    scanner: str | ResonantModel,
    plan: SweepPlan | None = None,
    loop: StmLoop | None = None,
    seed: int | None = 0,
    record: Record = "analog",
    progress: Callable[[float], None] | None = None,
    dialect: ExportDialect | Mapping[str, ExportDialect] = "setup-block",
) -> SweepResult:
    """Simulate the swept-sine campaign of ``scanner`` and write ``out_dir``.

    Parameters
    ----------
    out_dir
        Campaign directory to write (SPEC §7); written whole or not at all.
    scanner
        ``"lyding"``, ``"pyadkin"``, ``"omicron"`` or a plant model.
    plan
        Swept-sine plan; default :func:`~.sweep.default_plan` of the loop.
    loop
        Simulated loop; default :meth:`StmLoop.from_model` of the scanner
        with all defaults (phi = 4 eV, PI from :func:`~.loop.default_ki`).
    seed
        Noise seed (``None``: fresh entropy).
    record
        ``"analog"`` (analyzer on the D/A and pre-amplifier outputs; the
        campaign's hold is disabled) or ``"digital"`` (the controller's
        sequences; hold enabled). See :func:`~.sweep.run_sweep`.
    progress
        Called with the fraction done (0..1) while simulating.
    dialect
        Analyzer export dialect of the four files (:mod:`stmid.io.dialects`),
        or one per sweep, ``{"r": ..., "u": ...}``.

    Raises
    ------
    TipCrash
        The plan crashed the tip; nothing is written.
    """
    from ..io.simulated import file_dialects, write_simulated_campaign

    dialects = {"r": dialect, "u": dialect} if isinstance(dialect, str) else dict(dialect)
    file_dialects(dialects)  # bad names fail before the simulation, not after
    model = reference_scanner(scanner) if isinstance(scanner, str) else scanner
    name = scanner if isinstance(scanner, str) else (model.name or "model")
    loop = loop or StmLoop.from_model(model)
    plan = plan or default_plan(loop)
    result = run_sweep(loop, plan, seed=seed, record=record, progress=progress)
    setup = {
        "Scanner": name,
        "Sampling Frequency (Hz)": f"{loop.fs_hz:g}",
        "PI ki (1/s)": f"{loop.pi.ki:.10g}",
        "PI wc (rad/s)": f"{loop.pi.wc_rad_s:.10g}",
        "Averages": result.averages,
        "Points": len(result.frfs["u2y"]),
        "Seed": "none" if seed is None else seed,
        "Recorded": "D/A output and pre-amplifier output (analog)" if record == "analog"
        else "controller sequences y[n], w[n] (digital)",
    }
    write_simulated_campaign(
        out_dir,
        frfs=result.frfs,
        fs_hz=loop.fs_hz,
        ki=loop.pi.ki,
        wc_rad_s=loop.pi.wc_rad_s,
        simulated_time_s=result.simulated_time_s,
        averages=result.averages,
        plan_toml=plan_to_toml(plan),
        truth=loop.plant_model,
        scanner=name,
        seed=seed,
        setup=setup,
        hold_enabled=record == "digital",
        dialects=dialects,
    )
    return result
