"""``stmid litho``: lithography event analysis and setpoint programs (seed ch. 5)."""

from __future__ import annotations

import argparse
from pathlib import Path

from ..errors import InputError
from ..physics import DEFAULT_FS_HZ, LATTICE_NM
from . import arguments
from .progress import progress_printer
from .recording_options import add_recording_options, read_recording_args

__all__ = ["register", "run_analyze", "run_program", "run_simulate"]


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("litho", help="hydrogen-depassivation lithography: events and setpoint programs")
    lsub = p.add_subparsers(dest="litho_command", metavar="ACTION", parser_class=type(p))
    lsub.required = True

    a = lsub.add_parser(
        "analyze",
        help="detect depassivation spikes and saturations in a recording",
        description="Writes OUT/events.csv (t_s, height, width_s, saturated), OUT/summary.json and OUT/events.png.",
    )
    a.add_argument("recording", help="CSV with columns t_s, y, w (SPEC 7), or a Nanonis .dat time series")
    add_recording_options(a)
    a.add_argument("--speed-nm-s", type=float, help="tip speed along the line in nm/s (for spacings in nm)")
    a.add_argument("--lattice-nm", type=float, default=LATTICE_NM, help=f"dimer spacing (default {LATTICE_NM:g} nm)")
    a.add_argument("--saturation-y", type=float,
                   help="pre-amplifier saturation level of y (default: detect flat tops); with a setpoint_factor "
                        "column it is compared with y - ln(factor), the same level wherever the factor is 1 "
                        "(as while writing)")
    a.add_argument("--threshold-sigma", type=float, default=6.0, help="spike threshold in noise sigmas (default 6)")
    a.add_argument("--out", required=True, metavar="DIR")
    a.set_defaults(run=run_analyze)

    g = lsub.add_parser(
        "program",
        help="write a setpoint-modulation program (Figs. 5.7, 5.14) as CSV",
        description="pause: 1 -> step to LOW -> hold -> ramp back; write: LOW -> ramp up -> write -> step down.",
    )
    g.add_argument("kind", choices=["pause", "write"])
    g.add_argument("--fs", type=float, default=DEFAULT_FS_HZ,
                   help=f"sampling frequency (default {DEFAULT_FS_HZ:g} Hz)")
    g.add_argument("--low", type=float, default=0.1, help="low factor (default 0.1)")
    g.add_argument("--slope-per-s", type=float, required=True, help="ramp-up slope of the factor per second")
    g.add_argument("--start-s", type=float, help="pause: time of the step down (default 0.1 s)")
    g.add_argument("--hold-s", type=float, help="pause: time at the low level")
    g.add_argument("--write-s", type=float, help="write: writing time")
    g.add_argument("--dimers", type=int, help="write: number of dimers to write (needs --speed-nm-s)")
    g.add_argument("--speed-nm-s", type=float, help="tip speed in nm/s")
    g.add_argument("--lattice-nm", type=float, default=LATTICE_NM, help=f"dimer spacing (default {LATTICE_NM:g} nm)")
    g.add_argument("--out", required=True, metavar="PROGRAM.csv")
    g.set_defaults(run=run_program)

    m = lsub.add_parser(
        "simulate",
        help="simulate writing a line of dimers (HDL, +4 V, 1.5 nA) with a scanner's loop",
        description="Writes OUT/recording.csv (t_s, y, w, ...; SPEC 7), OUT/truth.json (true depassivations) "
                    "and OUT/hdl.png. Default tip speed 75 nm/s: the seed's 7.5 nm/s contradicts its 5 ms / "
                    f"{LATTICE_NM:g} nm spike spacing.",
    )
    m.add_argument("--scanner", required=True, metavar="NAME|MODEL.json", help="lyding, pyadkin, omicron, or a model.json")
    m.add_argument("--dimers", type=int, required=True, help="dimers along the line (sets the run length)")
    m.add_argument("--selftune", choices=("on", "off"), default="off",
                   help="self-tuning PI (4.16), gain factor within [1, 4] times the factor over an intact W-H site "
                        "(stmid.sim.hdl.HDL_TUNING; default off)")
    m.add_argument("--design-phi-ev", type=float, metavar="EV",
                   help="LBH at which the scanner model, the fixed PI gains and C~_d were obtained (default: the "
                        "writing junction's W-H 4.0 eV); e.g. a PI tuned in imaging, before the switch to +4 V")
    m.add_argument("--program", metavar="PROGRAM.csv", help="setpoint program t_s,setpoint_factor (stmid litho program)")
    m.add_argument("--exact-count", type=int, metavar="N",
                   help="instead of a program: the exact-count procedure (stmid.litho.online.ExactCount): "
                        "setpoint at 10 %%, ramp up, count spikes in real time, step down after the N-th")
    m.add_argument("--slope-per-s", type=float, default=100.0,
                   help="--exact-count: ramp-up slope of the setpoint factor (default 100 1/s)")
    m.add_argument("--seed", type=arguments.seed, default=0, help="seed of noise and depassivation (default 0)")
    m.add_argument("--speed-nm-s", type=float, default=75.0, help="tip speed (default 75 nm/s)")
    m.add_argument("--threshold-na", type=float, default=0.8, help="median depassivation threshold (default 0.8 nA)")
    m.add_argument("--phi-drop-ev", type=float, default=1.2, help="mean LBH drop W-H -> W-Si (default 1.2 eV)")
    m.add_argument("--out", required=True, metavar="DIR")
    m.set_defaults(run=run_simulate)


def run_analyze(args: argparse.Namespace) -> int:
    import numpy as np

    from ..io.atomic import atomic_output_dir
    from ..io.figure import save_figure
    from ..io.jsontext import json_text
    from ..io.recording import write_columns
    from ..litho.events import analyze_events, setpoint_step_mask
    from ..plot.litho import plot_events

    rec = read_recording_args(args.recording, args)
    # with a setpoint program recorded, spikes are measured against the commanded setpoint:
    # y - ln(factor), so the program's own steps and ramps are not taken for current changes
    relative = rec.setpoint_factor is not None
    y = rec.y - np.log(rec.setpoint_factor) if relative else rec.y
    try:
        res = analyze_events(
            rec.t_s,
            y,
            fs_hz=rec.fs_hz,
            speed_nm_s=args.speed_nm_s,
            lattice_nm=args.lattice_nm,
            saturation_y=args.saturation_y,
            threshold_sigma=args.threshold_sigma,
            exclude=setpoint_step_mask(rec.setpoint_factor, fs_hz=rec.fs_hz) if relative else None,
        )
    except InputError as exc:
        raise InputError(exc.message, path=args.recording, expected=exc.expected) from None
    summary = res.summary()
    summary["relative_to_setpoint"] = relative
    with atomic_output_dir(args.out) as stage:
        write_columns(
            stage / "events.csv",
            {
                "t_s": np.array([s.t_s for s in res.spikes]),
                "height": np.array([s.height for s in res.spikes]),
                "width_s": np.array([s.width_s for s in res.spikes]),
                "saturated": np.array([float(s.saturated) for s in res.spikes]),
            },
            comments=(f"stmid litho analyze: {Path(args.recording).name}; height in ln units above baseline",),
        )
        (stage / "summary.json").write_text(json_text(summary), encoding="utf-8")
        label = "y - ln(setpoint factor)" if relative else "y = ln(R i)"
        fig = plot_events(rec.t_s, y, res, title=Path(args.recording).name, y_label=label)
        save_figure(fig, stage / "events.png", dpi=110)
    sp = summary["spacing_nm_mean"]
    sd = summary["spacing_nm_std"]
    spacing = f"spacing {sp:.4g}{'' if sd is None else f' ± {sd:.2g}'} nm" if sp is not None else (
        f"spacing {summary['spacing_s_mean'] * 1e3:.4g} ms" if summary["spacing_s_mean"] else "no spacing")
    print(
        f"{res.count} spikes in {res.duration_s:.3g} s, {spacing}, {summary['saturations']} saturations "
        f"({summary['undershoots']} followed by an undershoot); m = {res.y_mean:.4g}, SD = {res.y_sd:.3g}"
    )
    if relative:
        print("y taken against the recorded setpoint program (y - ln setpoint_factor)")
    print(f"wrote {Path(args.out) / 'events.csv'}, summary.json and events.png")
    return 0


def run_program(args: argparse.Namespace) -> int:
    from ..io.recording import write_columns
    from ..litho.program import pause_program, write_program

    # the options of the other kind were ignored: refuse them
    other = {"pause": ("write_s", "dimers", "speed_nm_s"), "write": ("start_s", "hold_s")}[args.kind]
    given = [name for name in other if getattr(args, name) is not None]
    if given:
        flags = ", ".join("--" + name.replace("_", "-") for name in given)
        raise InputError(f"{flags} do(es) not apply to a {args.kind} program",
                         expected="pause: --start-s, --hold-s; write: --write-s or --dimers with --speed-nm-s")
    if args.kind == "pause":
        if args.hold_s is None:
            raise InputError("a pause program needs --hold-s")
        prog = pause_program(fs_hz=args.fs, start_s=0.1 if args.start_s is None else args.start_s,
                             hold_s=args.hold_s, slope_per_s=args.slope_per_s, low=args.low)
    else:
        prog = write_program(fs_hz=args.fs, slope_per_s=args.slope_per_s, write_s=args.write_s,
                             n_dimers=args.dimers, speed_nm_s=args.speed_nm_s, lattice_nm=args.lattice_nm,
                             low=args.low)
    write_columns(args.out, {"t_s": prog.t_s, "setpoint_factor": prog.factor}, comments=(prog.description,))
    print(f"{prog.description}: {prog.t_s.size} samples, {prog.t_s[-1]:.4g} s -> {args.out}")
    return 0


def run_simulate(args: argparse.Namespace) -> int:
    from dataclasses import replace

    import numpy as np

    from ..io.atomic import atomic_output_dir
    from ..io.figure import save_figure
    from ..io.jsontext import json_text
    from ..io.modelfile import read_scanner
    from ..io.program import read_program
    from ..io.recording import write_columns
    from ..plot.hdl import plot_hdl_run
    from ..sim.hdl import HdlSettings, hdl_loop, write_line

    model, label = read_scanner(args.scanner)
    if args.dimers < 1:
        raise InputError(f"number of dimers must be >= 1, got {args.dimers}")
    settings = HdlSettings(speed_nm_s=args.speed_nm_s, threshold_a=args.threshold_na * 1e-9,
                           phi_drop_ev=args.phi_drop_ev)
    settings = replace(settings, tuning=replace(settings.tuning, enabled=args.selftune == "on"))
    if args.design_phi_ev is not None and not (np.isfinite(args.design_phi_ev) and args.design_phi_ev > 0):
        raise InputError(f"--design-phi-ev must be a barrier height > 0 eV, got {args.design_phi_ev!r}")
    loop = hdl_loop(model, design_phi_ev=args.design_phi_ev)
    procedure = None
    if args.exact_count is not None:
        if args.program is not None:
            raise InputError("give --program or --exact-count, not both")
        from ..litho.online import ExactCount

        procedure = ExactCount(n_dimers=args.exact_count, slope_per_s=args.slope_per_s)
    program = read_program(args.program) if args.program is not None else None
    run = write_line(loop, n_dimers=args.dimers, settings=settings, program=program, program_path=args.program,
                     procedure=procedure, seed=args.seed, progress=progress_printer("writing the line"))
    truth = run.truth(0)
    comments = (
        f"stmid litho simulate: {label}, {args.dimers} dimers at {settings.lattice_nm:g} nm, "
        f"{settings.speed_nm_s:g} nm/s, self-tuning {args.selftune}, seed {args.seed}",
        f"+{loop.junction.bias_v:g} V, {loop.junction.current_setpoint_a * 1e9:g} nA; y = ln of the pre-amplifier "
        f"output (V), w = command (V); fs = {loop.fs_hz:g} Hz",
    )
    with atomic_output_dir(args.out) as stage:
        write_columns(
            stage / "recording.csv",
            {"t_s": run.t_s, "y": run.y[:, 0], "w": run.w[:, 0], "x_nm": run.x_nm,
             "setpoint_factor": run.setpoint_factor[:, 0], "gain_factor": run.gain_factor[:, 0]},
            comments=comments,
        )
        (stage / "truth.json").write_text(json_text(truth), encoding="utf-8")
        design = "" if args.design_phi_ev is None else f", PI designed at {loop.phi_nominal_ev:g} eV"
        fig = plot_hdl_run(run, title=f"{label}: {args.dimers} dimers at {loop.junction.phi_ev:g} eV W-H, "
                                      f"self-tuning {args.selftune}{design}")
        save_figure(fig, stage / "hdl.png", dpi=110)
    asked = f", {args.exact_count} asked by the exact-count procedure" if args.exact_count is not None else ""
    print(f"{truth['count']} of {truth['n_sites']} dimers depassivated in {run.t_s.size / loop.fs_hz:.4g} s "
          f"(self-tuning {args.selftune}, seed {args.seed}{asked})")
    print(f"wrote {Path(args.out)}: recording.csv, truth.json, hdl.png")
    return 0
