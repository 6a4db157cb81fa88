"""``stmid litho``: lithography event analysis and setpoint programs (seed ch. 5)."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np

from ..errors import InputError

__all__ = ["register", "run_analyze", "run_program"]


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("litho", help="hydrogen-depassivation lithography: events and setpoint programs")
    lsub = p.add_subparsers(dest="litho_command", metavar="ACTION", parser_class=type(p))
    lsub.required = True

    a = lsub.add_parser(
        "analyze",
        help="detect depassivation spikes and saturations in a recording",
        description="Writes OUT/events.csv (t_s, height, width_s, saturated), OUT/summary.json and OUT/events.png.",
    )
    a.add_argument("recording", help="CSV with columns t_s, y, w (SPEC 7)")
    a.add_argument("--speed-nm-s", type=float, help="tip speed along the line in nm/s (for spacings in nm)")
    a.add_argument("--lattice-nm", type=float, default=0.384, help="dimer spacing (default 0.384 nm)")
    a.add_argument("--saturation-y", type=float, help="pre-amplifier saturation level of y (default: detect flat tops)")
    a.add_argument("--threshold-sigma", type=float, default=6.0, help="spike threshold in noise sigmas (default 6)")
    a.add_argument("--out", required=True, metavar="DIR")
    a.set_defaults(run=run_analyze)

    g = lsub.add_parser(
        "program",
        help="write a setpoint-modulation program (Figs. 5.7, 5.14) as CSV",
        description="pause: 1 -> step to LOW -> hold -> ramp back; write: LOW -> ramp up -> write -> step down.",
    )
    g.add_argument("kind", choices=["pause", "write"])
    g.add_argument("--fs", type=float, default=50_000.0, help="sampling frequency (default 50000 Hz)")
    g.add_argument("--low", type=float, default=0.1, help="low factor (default 0.1)")
    g.add_argument("--slope-per-s", type=float, required=True, help="ramp-up slope of the factor per second")
    g.add_argument("--start-s", type=float, default=0.1, help="pause: time of the step down (default 0.1 s)")
    g.add_argument("--hold-s", type=float, help="pause: time at the low level")
    g.add_argument("--write-s", type=float, help="write: writing time")
    g.add_argument("--dimers", type=int, help="write: number of dimers to write (needs --speed-nm-s)")
    g.add_argument("--speed-nm-s", type=float, help="tip speed in nm/s")
    g.add_argument("--lattice-nm", type=float, default=0.384)
    g.add_argument("--out", required=True, metavar="PROGRAM.csv")
    g.set_defaults(run=run_program)


def run_analyze(args: argparse.Namespace) -> int:
    from ..io.atomic import atomic_output_dir
    from ..io.recording import read_recording, write_columns
    from ..litho.events import analyze_events
    from ..plot.litho import plot_events

    rec = read_recording(args.recording)
    try:
        res = analyze_events(
            rec.t_s,
            rec.y,
            fs_hz=rec.fs_hz,
            speed_nm_s=args.speed_nm_s,
            lattice_nm=args.lattice_nm,
            saturation_y=args.saturation_y,
            threshold_sigma=args.threshold_sigma,
        )
    except InputError as exc:
        raise InputError(exc.message, path=args.recording, expected=exc.expected) from None
    summary = res.summary()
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
        (stage / "summary.json").write_text(json.dumps(summary, indent=2) + "\n", encoding="utf-8")
        plot_events(rec.t_s, rec.y, res, title=Path(args.recording).name).savefig(stage / "events.png", dpi=110)
    sp = summary["spacing_nm_mean"]
    spacing = f"spacing {sp:.4g} ± {summary['spacing_nm_std']:.2g} nm" if sp is not None else (
        f"spacing {summary['spacing_s_mean'] * 1e3:.4g} ms" if summary["spacing_s_mean"] else "no spacing")
    print(
        f"{res.count} spikes in {res.duration_s:.3g} s, {spacing}, {summary['saturations']} saturations "
        f"({summary['undershoots']} followed by an undershoot); m = {res.y_mean:.4g}, SD = {res.y_sd:.3g}"
    )
    print(f"wrote {Path(args.out) / 'events.csv'}, summary.json and events.png")
    return 0


def run_program(args: argparse.Namespace) -> int:
    from ..io.recording import write_columns
    from ..litho.program import pause_program, write_program

    if args.kind == "pause":
        if args.hold_s is None:
            raise InputError("a pause program needs --hold-s")
        prog = pause_program(fs_hz=args.fs, start_s=args.start_s, hold_s=args.hold_s,
                             slope_per_s=args.slope_per_s, low=args.low)
    else:
        prog = write_program(fs_hz=args.fs, slope_per_s=args.slope_per_s, write_s=args.write_s,
                             n_dimers=args.dimers, speed_nm_s=args.speed_nm_s, lattice_nm=args.lattice_nm,
                             low=args.low)
    write_columns(args.out, {"t_s": prog.t_s, "setpoint_factor": prog.factor}, comments=(prog.description,))
    print(f"{prog.description}: {prog.t_s.size} samples, {prog.t_s[-1]:.4g} s -> {args.out}")
    return 0
