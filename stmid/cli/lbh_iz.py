"""``stmid lbh --iz``: apparent barrier height of an I(z) spectroscopy (:mod:`stmid.lbh.iz`)."""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from ..errors import InputError

__all__ = ["run_iz"]


def run_iz(args: argparse.Namespace) -> int:
    from ..io.atomic import atomic_output_dir
    from ..io.figure import save_figure
    from ..io.nanonis import read_nanonis
    from ..io.nanonis_iz import iz_curves
    from ..io.recording import write_columns
    from ..lbh.iz import FLOOR_SIGMAS, summarize_iz
    from ..plot.iz import plot_iz

    src = Path(args.iz)
    data = read_nanonis(src)
    curves = iz_curves(data, current=args.current_column)
    z_range = None if args.z_range_pm is None else (args.z_range_pm[0] * 1e-12, args.z_range_pm[1] * 1e-12)
    try:
        summary = summarize_iz(curves, z_range_m=z_range)
    except InputError as exc:  # a curve without points above the noise: name the file
        if exc.path is not None:
            raise
        raise InputError(exc.message, path=src, expected=exc.expected) from None
    fits = summary.fits
    cols = {
        "sweep": np.array([-1.0 if f.curve.averaged else float(f.curve.sweep or 0) for f in fits]),
        "backward": np.array([float(f.curve.backward) for f in fits]),
        "n_points": np.array([float(f.n_points) for f in fits]),
        "z_min_pm": np.array([f.z_fit_m[0] * 1e12 for f in fits]),
        "z_max_pm": np.array([f.z_fit_m[1] * 1e12 for f in fits]),
        "slope_per_a": np.array([f.slope_per_a for f in fits]),
        "slope_se_per_a": np.array([f.slope_se_per_a for f in fits]),
        "phi_ev": np.array([f.phi_ev for f in fits]),
        "phi_se_ev": np.array([f.phi_se_ev for f in fits]),
        "noise_a": np.array([f.noise_a for f in fits]),
        "offset_a": np.array([f.offset_a for f in fits]),
    }
    comments = (
        f"stmid lbh --iz: {src.name} ({data.experiment}); phi = (d ln|I - I_off|/dz / 1.025)^2, z in Å",
        "rows in file column order: " + "; ".join(f.curve.label for f in fits),
        f"sweep -1 = [AVG]; fitted where |I - I_off| > {FLOOR_SIGMAS:g} sigma (sigma from second differences)",
    )
    with atomic_output_dir(args.out) as stage:
        write_columns(stage / "iz_fits.csv", cols, comments=comments)
        save_figure(plot_iz(summary, title=f"{src.name}: ln|I| vs z"), stage / "iz.png", dpi=110)
    print(f"{src}: {data.experiment}, {len(curves)} current curve(s), {len(curves[0].z_m)} points")
    for f in fits:
        lo, hi = f.z_fit_m
        print(f"  {f.curve.label}: {f.n_points} points, z {lo * 1e12:.4g}..{hi * 1e12:.4g} pm above "
              f"{f.floor_a:.3g} A (noise {f.noise_a:.3g} A): slope {f.slope_per_a:.5g} ± "
              f"{f.slope_se_per_a:.2g} 1/Å, phi = {f.phi_ev:.4g} ± {f.phi_se_ev:.2g} eV")
    for name, c in (("forward", summary.forward), ("backward", summary.backward), ("average", summary.overall)):
        if c is not None:
            print(f"{name}: phi = {c.phi_ev:.4g} ± {c.phi_se_ev:.2g} eV ({c.n} curve(s), {c.how})")
    print(f"wrote {Path(args.out) / 'iz_fits.csv'} and {Path(args.out) / 'iz.png'}")
    return 0
