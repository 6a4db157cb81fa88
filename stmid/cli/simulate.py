"""``stmid simulate``: a simulated swept-sine identification campaign.

Builds the time-domain loop of a reference scanner (or of a ``model.json``),
runs the plan's r and u sweeps and writes a campaign directory that
``stmid fit`` reads. A tip crash exits with code 3 and writes nothing.
"""

from __future__ import annotations

import argparse

from ..io.dialects import DIALECTS
from . import arguments
from .progress import progress_printer

__all__ = ["register", "run"]


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "simulate",
        help="simulate a swept-sine campaign on a modelled STM loop",
        description=(
            "Time-domain simulation of the STM Z loop (junction, pre-amplifier, 20-bit A/D, digital PI "
            "at fs) running a swept-sine plan at r and at u; writes a campaign directory "
            "(campaign.toml + r2y/r2w/u2y/u2w.csv). Exit code 3 on a simulated tip crash."
        ),
    )
    p.add_argument("--scanner", required=True, metavar="NAME|MODEL.json",
                   help="lyding, pyadkin, omicron, or a model.json file")
    p.add_argument("--plan", metavar="PLAN.toml", help="swept-sine plan (default: designed from the model)")
    p.add_argument("--seed", type=arguments.seed, default=0, help="noise seed (default 0)")
    p.add_argument("--out", metavar="DIR", help="campaign directory to write")
    p.add_argument("--dialect", choices=DIALECTS, default="setup-block",
                   help="analyzer export style of the four files (default setup-block)")
    p.add_argument("--print-plan", action="store_true",
                   help="print the plan (default or --plan) as TOML and exit without simulating")
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    from ..errors import InputError
    from ..io.modelfile import read_scanner
    from ..sim.campaign import simulate_campaign
    from ..sim.loop import StmLoop
    from ..sim.plan import plan_to_toml, read_plan
    from ..sim.sweep import default_plan

    model, label = read_scanner(args.scanner)
    loop = StmLoop.from_model(model)
    plan = read_plan(args.plan) if args.plan else default_plan(loop)
    if args.print_plan:
        print(plan_to_toml(plan), end="")
        return 0
    if not args.out:
        raise InputError("--out DIR is required to simulate (or use --print-plan)")
    res = simulate_campaign(args.out, scanner=model, plan=plan, loop=loop, seed=args.seed,
                            progress=progress_printer(), dialect=args.dialect)
    n = len(res.frfs["u2y"])
    print(
        f"wrote {args.out}: 4 closed-loop FRFs x {n} points ({label}, ki = {loop.pi.ki:.4g} 1/s, "
        f"wc = {loop.pi.wc_rad_s:.4g} rad/s, {res.averages} averages); simulated {res.simulated_time_s:.1f} s "
        f"of experiment in {res.wall_time_s:.1f} s ({res.simulated_time_s / res.wall_time_s:.0f}x real time)"
    )
    return 0
