"""``stmid design``: convex robust PI (+ notch) design for a set of plants (SPEC §5)."""

from __future__ import annotations

import argparse
import math
from pathlib import Path

from ..errors import InputError
from ..physics import DEFAULT_FS_HZ
from .pimap import add_plant_options, controller_shape, dc_gains, load_plant

__all__ = ["register", "run"]


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "design",
        help="robust PI (+ notch) design maximising ki for a set of plants (cvxpy)",
        description=(
            "Iterated convex design of K = ki (1/s + 1/wc) N(s) for every plant (model .json files "
            "or measured FRF files) and DC gain: ||G_img|| and ||S|| bounded on a frequency grid, ki "
            "maximised; every design verified with the exact PI-map curves."
        ),
    )
    p.add_argument("plants", nargs="+", metavar="MODEL_OR_FRF", help="model.json (SPEC 7) or FRF files")
    p.add_argument("--json", required=True, metavar="FILE", help="design.json output")
    p.add_argument("--out", metavar="PNG", help="optional plot: robust map with the design marked")
    p.add_argument("--dc-gain-db", type=float, nargs="+", metavar="X", help="DC gains to include, 20 log10|C| in dB (the model's own: its dc_gain_db)")
    p.add_argument("--dc-gain-range", metavar="A:B", help="DC-gain range, 20 log10|C| in dB, e.g. 50:62 (ends and middle included)")
    p.add_argument("--n-dc-gains", type=int, help="gains in --dc-gain-range (default 3)")
    p.add_argument("--notch", type=float, nargs="+", default=[], metavar="HZ", help="fixed notch filters at HZ")
    p.add_argument("--notch-damping", type=float, default=0.1, help="notch pole damping (default 0.1)")
    p.add_argument("--notch-depth-db", type=float, default=20.0, help="notch depth, dB (default 20)")
    p.add_argument("--ringing-db", type=float, default=5.0, help="bound on ||G_img|| above DC, dB (default 5)")
    p.add_argument("--max-sensitivity-db", type=float, default=6.0, help="bound on ||S||, dB (default 6)")
    p.add_argument("--margin-db", type=float, default=0.05,
                   help="tightening of both bounds inside the design, dB, > 0 (default 0.05; raise it for noisy data)")
    p.add_argument("--bandwidth-hz", type=float, default=200.0, help="bandwidth to report against, Hz (default 200)")
    p.add_argument("--sampled", action="store_true", help="sampled-data analysis (digital PI and hold)")
    p.add_argument("--fs", type=float,
                   help=f"sampling frequency for --sampled, Hz (default {DEFAULT_FS_HZ:g})")
    add_plant_options(p)
    p.set_defaults(run=run)


def _named(plant, name: str):
    """``plant`` (a model or a measured response) named ``name``."""
    from dataclasses import replace

    from ..model import ResonantModel

    return replace(plant, name=name) if isinstance(plant, ResonantModel) else plant.with_(name=name)


def run(args: argparse.Namespace) -> int:
    from ..design import robust_pi_design
    from ..io.atomic import atomic_outputs
    from ..io.jsontext import json_text

    gains = dc_gains(args, default_n=3)
    if args.out and Path(args.out).suffix.lower() not in (".png", ".pdf", ".svg"):
        raise InputError(f"plot file {args.out!r} must end in .png, .pdf or .svg")
    plants = [
        load_plant(p, frf=Path(p).suffix.lower() != ".json", columns=args.columns, channel=args.channel)
        for p in args.plants
    ]
    if len({p.name for p in plants}) < len(plants):
        # the table, the JSON and the plot label plants by name: the files' "G" and
        # "plant_frf" repeat, so every plant is named by its file as given
        plants = [_named(p, path) for p, path in zip(plants, args.plants)]
    if args.frf_dc_gain is not None and all(Path(p).suffix.lower() == ".json" for p in args.plants):
        raise InputError("--frf-dc-gain applies to measured FRF files; every plant given is a model")
    common = dict(controller=controller_shape(args), frd_dc_gain=args.frf_dc_gain)
    d = robust_pi_design(
        plants, dc_gain_db=gains, ringing_db=args.ringing_db, max_sensitivity_db=args.max_sensitivity_db,
        bandwidth_hz=args.bandwidth_hz, margin_db=args.margin_db, **common,
    )
    out = d.to_dict()
    out["inputs"] = [str(p) for p in args.plants]
    text = json_text(out, indent=1)  # valid JSON: a non-finite number is null with a reason
    if args.out:
        from ..io.figure import save_figure
        from ..pimap import pi_map, wc_grid
        from ..plot.pimap import plot_pi_map

        lo_wc = min(1e2, d.wc_rad_s / 10) if math.isfinite(d.wc_rad_s) else 1e2
        hi_wc = max(1e6, d.wc_rad_s * 10) if math.isfinite(d.wc_rad_s) and d.wc_rad_s < 1e9 else 1e6
        m = pi_map(plants, wc_rad_s=wc_grid(lo_wc, hi_wc, 121), dc_gain_db=gains, bandwidth_hz=args.bandwidth_hz,
                   ringing_db=args.ringing_db, tuning_db=args.ringing_db, **common)
        fig = plot_pi_map(m, mark=(d.ki, d.wc_rad_s), mark_label="robust design")
    outputs = [x for x in (args.json, args.out) if x]
    with atomic_outputs(*outputs) as tmps:  # the JSON and the plot appear together or not at all
        tmps[0].write_text(text, encoding="utf-8")
        if args.out:
            save_figure(fig, tmps[1], dpi=120, format=Path(args.out).suffix.lower()[1:])
    print(d.report())
    print("ADMISSIBLE for every plant" if d.admissible else "NOT admissible for every plant (see the table)")
    print("wrote " + " and ".join(x for x in (args.json, args.out) if x))
    return 0
