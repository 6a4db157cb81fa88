"""``stmid pimap``: PI parameter-space map of a model or a measured plant FRF (SPEC §5)."""

from __future__ import annotations

import argparse
import math

from ..errors import InputError
from ..physics import DEFAULT_FS_HZ

__all__ = ["register", "run", "parse_range"]


def parse_range(text: str, *, what: str) -> tuple[float, float]:
    """``"A:B"`` -> ``(A, B)`` floats; refuses anything else."""
    parts = text.split(":")
    try:
        if len(parts) != 2:
            raise ValueError
        lo, hi = float(parts[0]), float(parts[1])
    except ValueError:
        raise InputError(f"{what} {text!r} is not a range", expected="A:B, e.g. 48:60") from None
    if not (math.isfinite(lo) and math.isfinite(hi)) or hi < lo:
        raise InputError(f"{what} {text!r} is empty or inverted", expected="A:B with A <= B")
    return lo, hi


def add_plant_options(p: argparse.ArgumentParser) -> None:
    """Options shared with ``stmid design`` for reading measured FRFs."""
    p.add_argument("--columns", nargs="+", metavar="NAME", help="column hint for FRF files (SPEC 7 names)")
    p.add_argument("--channel", help="trace to take from a multi-trace FRF file (e.g. G of plant_frf.csv)")
    p.add_argument("--frf-dc-gain", type=float, metavar="C",
                   help="signed DC gain of measured FRFs (default: their lowest-frequency point)")


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "pimap",
        help="PI parameter-space map: stability, bandwidth and ringing curves",
        description=(
            "Curves ki_stability, ki_bandwidth, ki_ringing and ki_conventional over a grid of "
            "corner frequencies wc for K = ki (1/s + 1/wc) (SPEC 5), for a model.json or a "
            "measured plant FRF; optional DC-gain family and robust region."
        ),
    )
    p.add_argument("model", nargs="?", metavar="MODEL.json", help="plant model (SPEC 7 model JSON)")
    p.add_argument("--frf", metavar="FILE", help="measured plant FRF instead of a model")
    p.add_argument("--out", metavar="PNG", help="plot file")
    p.add_argument("--json", metavar="FILE", help="pimap.json (SPEC 7)")
    p.add_argument("--wc-min", type=float, default=1e2, help="smallest wc, rad/s (default 1e2)")
    p.add_argument("--wc-max", type=float, default=1e6, help="largest wc, rad/s (default 1e6)")
    p.add_argument("--n-wc", type=int, default=161, help="number of wc values, log-spaced (default 161)")
    p.add_argument("--bandwidth-hz", type=float, default=200.0, help="required bandwidth, Hz (default 200)")
    p.add_argument("--ringing-db", type=float, default=5.0, help="ringing threshold, dB (default 5)")
    p.add_argument("--tuning-db", type=float, default=5.0,
                   help="ringing threshold of the conventional tuning model, dB (default 5, SPEC 5)")
    p.add_argument("--back-off", type=float, default=0.5, help="conventional tuning back-off factor (default 0.5)")
    p.add_argument("--dc-gain-db", type=float, nargs="+", metavar="X", help="DC gains to map, 20 log10|C| in dB (the model's own: its dc_gain_db)")
    p.add_argument("--dc-gain-range", metavar="A:B", help="DC-gain range for the robust region, 20 log10|C| in dB, e.g. 50:62")
    p.add_argument("--n-dc-gains", type=int, help="gains in --dc-gain-range, ends included (default 5)")
    p.add_argument("--resonance-spread", type=float, metavar="S",
                   help="also map the model with every resonance scaled by 1-S..1+S (plant set, e.g. 0.1)")
    p.add_argument("--n-variants", type=int, help="plants in --resonance-spread, ends included (default 3)")
    p.add_argument("--sampled", action="store_true", help="sampled-data analysis (digital PI and hold)")
    p.add_argument("--fs", type=float,
                   help=f"sampling frequency for --sampled, Hz (default {DEFAULT_FS_HZ:g})")
    p.add_argument("--discretisation", choices=["backward_euler", "tustin"],
                   help="integrator of the digital PI, with --sampled (default backward_euler)")
    p.add_argument("--extra-delay-samples", type=int, default=0, help="extra whole-sample delay (--sampled)")
    add_plant_options(p)
    p.set_defaults(run=run)


def load_plant(path: str, *, frf: bool, columns: list[str] | None, channel: str | None):
    """A model (``.json``) or a measured FRF, read through :mod:`stmid.io`."""
    if frf:
        from ..io import read_frf

        return read_frf(path, columns=columns, channel=channel)
    from ..io.modelfile import read_model

    return read_model(path)


def dc_gains(args: argparse.Namespace, *, default_n: int = 5) -> list[float] | None:
    """The DC gains of ``--dc-gain-db`` and ``--dc-gain-range`` (``--n-dc-gains``
    of them, ``default_n`` when not given), sorted, or None for the plant's own."""
    from ..pimap import dc_gain_grid

    gains: list[float] = list(args.dc_gain_db or [])
    if args.n_dc_gains is not None and not args.dc_gain_range:
        raise InputError("--n-dc-gains applies to --dc-gain-range")
    if args.dc_gain_range:
        lo, hi = parse_range(args.dc_gain_range, what="--dc-gain-range")
        gains += [float(g) for g in dc_gain_grid(lo, hi, n=default_n if args.n_dc_gains is None else args.n_dc_gains)]
    return sorted(set(gains)) if gains else None


def controller_shape(args: argparse.Namespace):
    """The controller settings of ``stmid pimap`` / ``stmid design`` as one
    :class:`~stmid.pimap.ControllerShape` (the options a command lacks take
    their defaults)."""
    from ..pimap import ControllerShape

    discretisation = getattr(args, "discretisation", None)
    if not args.sampled and (args.fs is not None or discretisation is not None):
        given = "--fs" if args.fs is not None else "--discretisation"
        raise InputError(f"{given} applies to the sampled-data analysis", expected="--sampled too, or no " + given)
    return ControllerShape.make(
        analysis="sampled" if args.sampled else "continuous",
        fs_hz=(DEFAULT_FS_HZ if args.fs is None else args.fs) if args.sampled else None,
        discretisation=discretisation or "backward_euler",
        extra_delay_samples=getattr(args, "extra_delay_samples", 0),
        notch_hz=tuple(getattr(args, "notch", ()) or ()),
        notch_damping=getattr(args, "notch_damping", 0.1),
        notch_depth_db=getattr(args, "notch_depth_db", 20.0),
    )


def summary(m) -> list[str]:
    """Text lines: per map, the largest admissible ki and where; then the robust region."""
    lines = []
    rows = [(f"C = {c.dc_gain_db:6.2f} dB ({c.plant}{', sign absorbed' if c.sign_absorbed < 0 else ''})", i)
            for i, c in enumerate(m.maps)]
    if len(m.maps) > 1:
        rows.append(("robust (all maps)", None))
    for label, i in rows:
        b = m.best(i)
        if b is None:
            lines.append(f"{label}: no admissible (ki, wc) on the wc grid")
            continue
        lines.append(
            f"{label}: admissible for wc {b.wc_min_rad_s:.4g}-{b.wc_max_rad_s:.4g} rad/s; "
            f"largest ki {b.ki:.4g} 1/s at wc = {b.wc_rad_s:.4g} rad/s (ki_bandwidth there {b.ki_bandwidth:.4g})"
        )
    return lines


def run(args: argparse.Namespace) -> int:
    from ..io.atomic import atomic_outputs
    from ..io.jsontext import json_text
    from ..pimap import pi_map, wc_grid

    if (args.model is None) == (args.frf is None):
        raise InputError("give either MODEL.json or --frf FILE (exactly one)")
    if args.out is None and args.json is None:
        raise InputError("nothing to write: give --out PNG and/or --json FILE")
    if args.frf is None and (args.columns or args.channel or args.frf_dc_gain is not None):
        raise InputError("--columns/--channel/--frf-dc-gain apply to --frf")
    fmt = _fmt(args.out) if args.out else None
    plant = load_plant(args.frf or args.model, frf=args.frf is not None, columns=args.columns, channel=args.channel)
    if args.n_variants is not None and args.resonance_spread is None:
        raise InputError("--n-variants applies to --resonance-spread")
    if args.resonance_spread is not None:
        from ..pimap import resonance_variants

        if args.frf is not None:
            raise InputError("--resonance-spread needs a model (MODEL.json), not measured data")
        plant = resonance_variants(plant, spread=args.resonance_spread, n=3 if args.n_variants is None else args.n_variants)
    m = pi_map(
        plant,
        wc_rad_s=wc_grid(args.wc_min, args.wc_max, args.n_wc),
        dc_gain_db=dc_gains(args),
        bandwidth_hz=args.bandwidth_hz,
        ringing_db=args.ringing_db,
        tuning_db=args.tuning_db,
        back_off=args.back_off,
        controller=controller_shape(args),
        frd_dc_gain=args.frf_dc_gain,
    )
    text = json_text(m.to_dict(), indent=1)  # valid JSON: a non-finite number is null with a reason
    outputs = [x for x in (args.out, args.json) if x]
    with atomic_outputs(*outputs) as tmps:  # the plot and the JSON appear together or not at all
        staged = dict(zip(outputs, tmps))
        if args.out:
            from ..io.figure import save_figure
            from ..plot.pimap import plot_pi_map

            save_figure(plot_pi_map(m), staged[args.out], dpi=120, format=fmt)
        if args.json:
            staged[args.json].write_text(text, encoding="utf-8")
    print("\n".join(summary(m)))
    print("wrote " + " and ".join(x for x in (args.out, args.json) if x))
    return 0


def _fmt(path: str) -> str:
    ext = path.rsplit(".", 1)[-1].lower() if "." in path else "png"
    if ext not in ("png", "pdf", "svg"):
        raise InputError(f"plot file {path!r} must end in .png, .pdf or .svg")
    return ext
