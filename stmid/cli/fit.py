"""``stmid fit``: from a campaign (or an open-loop FRF) to the plant.

Nonparametric stage (SPEC §2): joint input-output division, ``plant_frf.csv``
and ``bode.png`` in the output directory, and a short summary on stdout.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from ..errors import InputError

__all__ = ["register", "run"]


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "fit",
        help="identify the plant from a campaign directory or an open-loop FRF",
        description=(
            "Joint input-output division of a swept-sine campaign (SPEC 2): writes "
            "OUT/plant_frf.csv and OUT/bode.png and prints a summary."
        ),
    )
    p.add_argument("campaign", nargs="?", help="campaign directory (with campaign.toml)")
    p.add_argument("--plant", metavar="FILE", help="an already open-loop FRF file instead of a campaign")
    p.add_argument("--out", required=True, metavar="DIR", help="output directory")
    p.add_argument("--columns", nargs="+", metavar="NAME", help="column hint for --plant (SPEC 7 names)")
    p.add_argument("--channel", help="trace to take from a multi-trace --plant file")
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    from ..io.atomic import atomic_output_dir

    if (args.campaign is None) == (args.plant is None):
        raise InputError("give either a CAMPAIGN_DIR or --plant FILE (exactly one)")
    if args.campaign is not None and (args.columns or args.channel):
        raise InputError("--columns/--channel apply to --plant; a campaign sets them in [format]")
    out = Path(args.out)
    with atomic_output_dir(out) as stage:
        if args.campaign is not None:
            lines = _campaign_stage(Path(args.campaign), stage)
        else:
            lines = _plant_stage(Path(args.plant), stage, args.columns, args.channel)
    print("\n".join(lines))
    print(f"wrote {out / 'plant_frf.csv'} and {out / 'bode.png'}")
    return 0


def _campaign_stage(path: Path, stage: Path) -> list[str]:
    from ..io.campaign import load_campaign
    from ..io.plantfile import write_plant_table
    from ..plot.bode import plot_division
    from ..quality import agreement, controller_check

    camp = load_campaign(path)
    est = camp.plant()
    ctl = camp.controller()
    write_plant_table(est, ctl, stage / "plant_frf.csv")
    fig = plot_division(est, ctl, title=f"Joint input-output division: {path}")
    fig.savefig(stage / "bode.png", dpi=110)
    g = est.g
    lines = [
        f"campaign {path}: {len(g)} points, {g.f_hz[0]:g}-{g.f_hz[-1]:g} Hz, fs = {camp.fs_hz:g} Hz, "
        f"hold {'on' if camp.hold.enabled else 'off'} (+{camp.hold.extra_delay_samples} samples)",
        f"grid: {est.alignment.describe()}",
        f"variances from {camp.variance_basis}; G = {est.rule}",
        agreement(est).describe(),
    ]
    chk = controller_check(ctl)
    lines.append(chk.describe() if chk is not None else "no [controller] declared: K1, K2 not checked")
    return lines


def _plant_stage(path: Path, stage: Path, columns: list[str] | None, channel: str | None) -> list[str]:
    from matplotlib.figure import Figure

    from ..io.atomic import atomic_write_text
    from ..io.plantfile import format_traces
    from ..io.read import read_frf
    from ..plot.bode import bode_axes, plot_bode

    g = read_frf(path, columns=columns, channel=channel).with_(name="G")
    atomic_write_text(stage / "plant_frf.csv", format_traces([g], [f"G read from {path} (open loop)"]))
    fig = Figure(figsize=(8, 6), layout="constrained")
    axes = bode_axes(fig)
    plot_bode(axes, g, label=f"G ({path.name})", band_sigma=2.0)
    axes[0].legend(loc="best", fontsize=8)
    fig.savefig(stage / "bode.png", dpi=110)
    return [f"plant {path}: {len(g)} points, {g.f_hz[0]:g}-{g.f_hz[-1]:g} Hz"]
