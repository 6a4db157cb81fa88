"""``stmid lbh``: C~ = RY/RW (and the LBH) from a recording with a dither (seed §4.4),
or with ``--iz`` the apparent barrier height of an I(z) spectroscopy (:mod:`stmid.lbh.iz`)."""

from __future__ import annotations

import argparse
import math
import sys
import warnings
from pathlib import Path

from ..errors import InputError
from .recording_options import add_recording_options, read_recording_args

__all__ = ["register", "run"]

OUTPUT_RATE_HZ = 2000.0


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "lbh",
        help="estimate C~ = |G(jΩ)| and the local barrier height from a dithered recording",
        description=(
            "Track the dither component of y and w with a band-pass + Lyapunov filter (default) or a "
            "lock-in, form C~ = RY/RW (eq. 4.14) and, with --model and --piezo-a-per-v, the LBH "
            "(eq. 4.15). Writes OUT/lbh.csv and OUT/lbh.png. With --iz FILE instead: the apparent barrier "
            "height phi = 0.952 (d ln|I|/dz [1/Å])^2 of a Nanonis Z spectroscopy, each sweep forward and "
            "backward; writes OUT/iz_fits.csv and OUT/iz.png."
        ),
    )
    p.add_argument("recording", nargs="?",
                   help="CSV with columns t_s, y, w (SPEC 7), or a Nanonis .dat time series")
    p.add_argument("--iz", metavar="FILE.dat", help="Nanonis Z spectroscopy: fit ln|I| against z instead "
                   "(--current-column names its current columns)")
    p.add_argument("--z-range-pm", "--z-range", dest="z_range_pm", type=_z_range, metavar="ZMIN:ZMAX",
                   help="with --iz: fit only ZMIN <= z <= ZMAX, in pm of the file's z axis (e.g. -100:100)")
    add_recording_options(p)
    p.add_argument("--fs", type=float, help="sampling frequency in Hz (checked against t_s)")
    p.add_argument("--dither-hz", type=float, help="dither frequency Ω in Hz (required with a recording)")
    how = p.add_mutually_exclusive_group()
    how.add_argument("--gamma", type=float, default=100.0, help="Lyapunov filter gain in 1/s (default 100)")
    how.add_argument("--lockin-bw-hz", type=float, help="use a lock-in with this low-pass bandwidth instead")
    p.add_argument("--bandpass-width-hz", type=float, default=300.0, help="band-pass width (default 300 Hz)")
    p.add_argument("--model", metavar="MODEL.json", help="plant model for |G0(jΩ)| (enables lbh_ev)")
    p.add_argument("--piezo-a-per-v", type=float, help="piezo sensitivity γ in Å/V (needed with --model)")
    p.add_argument("--a-h", type=float, default=13.5, help="high-voltage amplifier gain (default 13.5)")
    p.add_argument(
        "--every",
        type=int,
        help=f"write every N-th sample (default: about {OUTPUT_RATE_HZ:g} samples/s; the estimates "
        "are far narrower than that)",
    )
    p.add_argument("--out", required=True, metavar="DIR", help="output directory")
    p.set_defaults(run=run)


def _z_range(text: str) -> tuple[float, float]:
    """``ZMIN:ZMAX`` in pm with ZMIN < ZMAX."""
    try:
        lo, hi = (float(v) for v in text.split(":"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected ZMIN:ZMAX in pm, got {text!r}") from None
    if not lo < hi:
        raise argparse.ArgumentTypeError(f"expected ZMIN < ZMAX, got {text!r}")
    return lo, hi


def run(args: argparse.Namespace) -> int:
    if (args.recording is None) == (args.iz is None):
        raise InputError("give either a RECORDING or --iz FILE (exactly one)")
    if args.iz is not None:
        from .lbh_iz import run_iz

        # the recording's options did nothing here
        given = [f"--{n.replace('_', '-')}" for n in ("dither_hz", "model", "piezo_a_per_v", "lockin_bw_hz", "every", "fs",
                                                       "z_column", "z_m_per_v") if getattr(args, n) is not None]
        if given:
            raise InputError(f"{', '.join(given)} appl{'ies' if len(given) == 1 else 'y'} to a recording, not to --iz")
        return run_iz(args)
    if args.z_range_pm is not None:
        raise InputError("--z-range applies to --iz")
    if args.dither_hz is None:
        raise InputError("a recording needs --dither-hz (the dither frequency Ω in Hz)")
    import numpy as np

    from ..io.atomic import atomic_output_dir
    from ..io.figure import save_figure
    from ..io.recording import write_columns
    from ..lbh.checks import DitherWarning
    from ..lbh.estimate import estimate_dither
    from ..plot.lbh import plot_dither_estimate

    if args.model is not None and args.piezo_a_per_v is None:
        raise InputError("--model needs --piezo-a-per-v (Å/V) to turn C~ into an LBH (eq. 4.15)")
    if args.piezo_a_per_v is not None and args.model is None:
        raise InputError("--piezo-a-per-v needs --model (for |G0(jΩ)|)")
    if args.every is not None and args.every < 1:
        raise InputError(f"--every must be >= 1, got {args.every}")
    rec = read_recording_args(args.recording, args, fs_hz=args.fs)
    model = None
    if args.model is not None:
        from ..io.modelfile import read_model

        model = read_model(args.model)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", DitherWarning)
        try:
            est = estimate_dither(
                rec.t_s,
                rec.y,
                rec.w,
                fs_hz=rec.fs_hz,
                dither_hz=args.dither_hz,
                method="lockin" if args.lockin_bw_hz is not None else "lyapunov",
                gamma=args.gamma,
                bandpass_width_hz=args.bandpass_width_hz,
                lockin_bw_hz=args.lockin_bw_hz if args.lockin_bw_hz is not None else 100.0,
                model=model,
                piezo_a_per_v=args.piezo_a_per_v,
                a_h=args.a_h,
            )
        except InputError as exc:  # no dither, a corrupt sample: name the recording
            raise InputError(exc.message, path=args.recording, expected=exc.expected) from None
    for w in caught:
        if issubclass(w.category, DitherWarning):
            print(f"stmid: warning: {args.recording}: {w.message}", file=sys.stderr)
        else:
            warnings.warn_explicit(w.message, w.category, w.filename, w.lineno)
    every = args.every or max(1, math.floor(rec.fs_hz / OUTPUT_RATE_HZ))
    cols = {"t_s": est.t_s, "ry": est.ry, "rw": est.rw, "ctilde": est.ctilde}
    if est.lbh_ev is not None:
        cols["lbh_ev"] = est.lbh_ev
    sel = slice(None, None, every)
    comments = (
        f"stmid lbh: {Path(args.recording).name}, fs = {rec.fs_hz:g} Hz, dither {args.dither_hz:g} Hz, "
        f"estimator {est.method}, every {every}-th sample written",
        f"estimator settling time {est.settle_s:.4g} s from the start",
    )
    ok = est.settled()
    if not ok.any():
        raise InputError(
            f"recording ({rec.duration_s:.3g} s) is shorter than the estimator's settling time "
            f"({est.settle_s:.3g} s)",
            path=args.recording,
        )
    with atomic_output_dir(args.out) as stage:
        write_columns(stage / "lbh.csv", {k: v[sel] for k, v in cols.items()}, comments=comments)
        fig = plot_dither_estimate(est, title=f"{Path(args.recording).name}: dither {args.dither_hz:g} Hz")
        save_figure(fig, stage / "lbh.png", dpi=110)
    c = est.ctilde[ok]
    print(
        f"{len(rec)} samples, {rec.duration_s:.3g} s at {rec.fs_hz:g} Hz; after {est.settle_s:.3g} s settling: "
        f"C~ = {np.mean(c):.6g} 1/V (std {np.std(c):.3g}), RY = {np.mean(est.ry[ok]):.4g}, "
        f"RW = {np.mean(est.rw[ok]):.4g} V"
    )
    if est.lbh_ev is not None:
        lbh = est.lbh_ev[ok]
        print(f"LBH = {np.mean(lbh):.4g} eV (std {np.std(lbh):.3g} eV)")
    print(f"wrote {Path(args.out) / 'lbh.csv'} and {Path(args.out) / 'lbh.png'}")
    return 0
