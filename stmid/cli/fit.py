"""``stmid fit``: from a campaign (or an open-loop FRF) to the plant.

Nonparametric stage (SPEC §2): joint input-output division, ``plant_frf.csv``
and ``bode.png`` in the output directory, and a short summary on stdout.
Parametric stage (SPEC §3-4, :func:`stmid.fit.fit_plant`): ``model.json``
(SPEC §7), ``fit.png`` and ``report.md``, and the parameter table on stdout.
"""

from __future__ import annotations

import argparse
import os
import sys
import warnings
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING

from ..errors import InputError
from .convert import add_phase_options

if TYPE_CHECKING:  # pragma: no cover
    from ..fit.result import FitResult
    from ..frd import FrequencyResponse
    from ..loop import PlantEstimate

__all__ = ["register", "run", "write_fit_outputs"]


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "fit",
        help="identify the plant from a campaign directory or an open-loop FRF",
        description=(
            "Joint input-output division of a swept-sine campaign (SPEC 2), then the "
            "structured resonant model fit (SPEC 3-4): writes OUT/plant_frf.csv, OUT/bode.png, "
            "OUT/model.json, OUT/fit.png and OUT/report.md and prints the parameter table."
        ),
    )
    p.add_argument("campaign", nargs="?", help="campaign directory (with campaign.toml)")
    p.add_argument("--plant", metavar="FILE", help="an already open-loop FRF file instead of a campaign")
    p.add_argument("--out", required=True, metavar="DIR", help="output directory")
    p.add_argument("--columns", nargs="+", metavar="NAME", help="column hint for --plant (SPEC 7 names)")
    p.add_argument("--channel", help="trace to take from a multi-trace --plant file (name or column prefix)")
    add_phase_options(p)
    p.add_argument(
        "--modes", type=_modes, default="auto", metavar="N|auto",
        help="number of resonant pole pairs, or auto (order selection; default)",
    )
    p.add_argument("--band", type=_band, metavar="FMIN:FMAX", help="fit only FMIN <= f <= FMAX (Hz)")
    p.add_argument(
        "--integrators", type=_integrators, default="auto", metavar="K|auto",
        help="poles at the origin (0-4), or auto: from the low-frequency end (-20K dB/decade, -90K deg; default)",
    )
    p.add_argument(
        "--method", choices=("structured", "vectfit"), default="structured",
        help="structured (vector fit + nonlinear refinement, with uncertainties; default) or vectfit",
    )
    p.set_defaults(run=run)


def _count_or_auto(text: str, hi: int | None, what: str) -> int | str:
    """``auto`` or an integer ``0 <= n (<= hi)``."""
    if text == "auto":
        return text
    rng = f"{what} >= 0" if hi is None else f"{what} in 0-{hi}"
    try:
        n = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected {rng} or auto, got {text!r}") from None
    if n < 0 or (hi is not None and n > hi):
        raise argparse.ArgumentTypeError(f"expected {rng} or auto, got {text!r}")
    return n


def _modes(text: str) -> int | str:
    """``auto`` or a non-negative integer."""
    return _count_or_auto(text, None, "N")


def _integrators(text: str) -> int | str:
    """``auto`` or an integer 0-4."""
    from ..model import MAX_INTEGRATORS

    return _count_or_auto(text, MAX_INTEGRATORS, "K")


def _band(text: str) -> tuple[float, float]:
    """``FMIN:FMAX`` in Hz with 0 <= FMIN < FMAX."""
    try:
        lo, hi = (float(v) for v in text.split(":"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected FMIN:FMAX in Hz, got {text!r}") from None
    if not (0 <= lo < hi < float("inf")):
        raise argparse.ArgumentTypeError(f"expected 0 <= FMIN < FMAX < inf, got {text!r}")
    return lo, hi


def run(args: argparse.Namespace) -> int:
    from ..io.atomic import atomic_output_dir

    if (args.campaign is None) == (args.plant is None):
        raise InputError("give either a CAMPAIGN_DIR or --plant FILE (exactly one)")
    if args.campaign is not None and (args.columns or args.channel or args.phase_sign != 1
                                      or args.phase_offset_deg != 0.0):
        raise InputError("--columns/--channel/--phase-sign/--phase-offset-deg apply to --plant; "
                         "a campaign sets them in [format]")
    from ..fit import FitWarning, fit_plant
    from ..fit.report import report_text
    from .progress import progress_printer

    out = Path(args.out)
    with atomic_output_dir(args.out) as stage:  # the string: Path("") would be "."
        data_warnings: list[str] = []
        if args.campaign is not None:
            lines, plant, data_warnings = _campaign_stage(Path(args.campaign), stage)
            g, g1, g2 = plant.g, plant.g1, plant.g2
        else:
            lines, g = _plant_stage(Path(args.plant), stage, args.columns, args.channel,
                                    (args.phase_sign, args.phase_offset_deg))
            g1 = g2 = None
        source = args.campaign if args.campaign is not None else args.plant
        # on a terminal: a progress line, which says so when this first fit of a
        # stmid version compiles the vector fit and the structured refinement (once per version and user)
        label = "fitting" if _fit_code_compiled() else "fitting (first run: compiling, about 25 CPU-s, once)"
        progress = progress_printer(label)
        with warnings.catch_warnings():
            # FitWarnings are reported below, in report.md and in model.json
            warnings.simplefilter("ignore", FitWarning)
            try:
                result = fit_plant(g, modes=args.modes, band=args.band, method=args.method, g1=g1, g2=g2,
                                   integrators=args.integrators, progress=progress)
            except InputError as exc:
                if exc.path is not None:
                    raise
                # the fit's refusals (a band of one frequency, too few points) name the data's source
                raise type(exc)(exc.message, path=source, expected=exc.expected) from None
        write_fit_outputs(result, stage, source=str(source), inputs=lines, input_warnings=data_warnings)
    for msg in data_warnings + list(result.warnings):
        print(f"stmid: warning: {msg}", file=sys.stderr)
    print("\n".join(lines))
    print(report_text(result))
    print(f"wrote {out / 'plant_frf.csv'}, {out / 'bode.png'}, {out / 'model.json'}, {out / 'fit.png'} and {out / 'report.md'}")
    return 0


def _fit_code_compiled() -> bool:
    """Whether the fit's compiled kernels (the vector fit, the structured
    refinement) are all in the user cache or can be built from the IR shipped
    with the package; else this first fit compiles them."""
    from ..fit.kernels import fit_kernels

    return all(kernel.compiled_somewhere() for kernel in fit_kernels())


def _campaign_stage(path: Path, stage: Path) -> tuple[list[str], PlantEstimate, list[str]]:
    """Read and divide the campaign, write plant_frf.csv and bode.png into
    ``stage``; returns the summary lines, the plant estimate and the
    warnings on the data (a G1/G2 gain offset, K1/K2 against the declared PI)."""
    from ..io.campaign import load_campaign
    from ..io.figure import save_figure
    from ..io.plantfile import write_plant_table
    from ..plot.bode import plot_division
    from ..plot.figure import short_path
    from ..quality import agreement, controller_check

    camp = load_campaign(path)
    est = camp.plant()
    ctl = camp.controller()
    write_plant_table(est, ctl, stage / "plant_frf.csv")
    fig = plot_division(est, ctl, title=f"Joint input-output division: {short_path(path)}")
    save_figure(fig, stage / "bode.png", dpi=110)
    g = est.g
    lines = [
        f"campaign {path}: {len(g)} points, {g.f_hz[0]:g}-{g.f_hz[-1]:g} Hz, fs = {camp.fs_hz:g} Hz, "
        f"hold {'on' if camp.hold.enabled else 'off'} (+{camp.hold.extra_delay_samples} samples)",
        f"grid: {est.alignment.describe()}",
        f"variances from {camp.variance_basis}; G = {est.rule}",
    ]
    agree = agreement(est)
    lines.append(agree.describe())
    chk = controller_check(ctl)
    lines.append(chk.describe() if chk is not None else "no [controller] declared: K1, K2 not checked")
    found = [w for w in (agree.warning, chk.warning if chk is not None else "") if w]
    return lines, est, found


def _plant_stage(
    path: Path, stage: Path, columns: list[str] | None, channel: str | None, phase: tuple[int, float]
) -> tuple[list[str], FrequencyResponse]:
    from ..io.atomic import atomic_write_text
    from ..io.figure import save_figure
    from ..io.plantfile import format_traces
    from ..io.read import read_frf
    from ..plot.bode import bode_axes, plot_bode
    from ..plot.figure import fixed_margins, new_figure

    g = read_frf(path, columns=columns, channel=channel, phase_sign=phase[0],
                 phase_offset_deg=phase[1]).with_(name="G")
    atomic_write_text(stage / "plant_frf.csv", format_traces([g], [f"G read from {path} (open loop)"]))
    fig = new_figure(8, 6)
    axes = bode_axes(fig)
    plot_bode(axes, g, label=f"G ({path.name})", band_sigma=2.0)
    axes[0].legend(loc="best", fontsize=8)
    save_figure(fixed_margins(fig), stage / "bode.png", dpi=110)
    return [f"plant {path}: {len(g)} points, {g.f_hz[0]:g}-{g.f_hz[-1]:g} Hz"], g


def write_fit_outputs(
    result: FitResult,
    out_dir: str | os.PathLike[str],
    *,
    source: str = "",
    title: str = "",
    inputs: Sequence[str] = (),
    input_warnings: Sequence[str] = (),
) -> list[Path]:
    """Write ``model.json``, ``fit.png`` and ``report.md`` of ``result`` into
    ``out_dir`` (``stmid fit`` passes its atomic output directory's stage;
    each file is also written atomically on its own). Returns the three paths.
    ``inputs``, ``input_warnings``: the data's summary lines and warnings for
    report.md (:func:`stmid.fit.report.format_report_md`)."""
    from ..fit.report import format_report_md, model_json_text
    from ..io.atomic import atomic_path, atomic_write_text
    from ..io.figure import save_figure
    from ..plot.fit import plot_fit

    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    paths = [out / "model.json", out / "fit.png", out / "report.md"]
    json_text = model_json_text(result)
    fig = plot_fit(result, title=title)
    with atomic_path(paths[1]) as tmp:
        save_figure(fig, tmp, dpi=110, format="png")
    atomic_write_text(paths[0], json_text)
    atomic_write_text(paths[2], format_report_md(result, source=source, inputs=inputs, input_warnings=input_warnings))
    return paths
