"""``stmid scan``: a simulated raster scan with C~ estimation and (optionally) the self-tuning PI.

Writes ``OUT/topography.png``, ``OUT/current_error.png``, ``OUT/ctilde.png``,
``OUT/lbh.png``, ``OUT/images.npz``, ``OUT/images.gwy`` (Gwyddion, one channel per
map with its physical size) and ``OUT/series.csv`` (columns ``t_s,
x_nm, y_line, y_err, w, ctilde, gain_factor``), all or nothing. A tip crash is
exit code 3 with one line on stderr.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

from . import arguments

__all__ = ["register", "run"]


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "scan",
        help="simulate a raster scan over a surface with LBH contrast, self-tuning PI on or off",
        description=(
            "Raster a built-in surface (dangling-bonds, litho-lines, tip-change) or an .npz surface file "
            "(arrays height_a, phi_ev, size_nm) with the simulated loop of a scanner, a set-point dither "
            "(Table 4.1: 4 kHz, SNR 10 dB), C~ = RY/RW estimated causally and the PI gains scaled by "
            "sat(C~_d/C~) when --selftune on (eq. 4.16). Lines run as parallel lanes, each a trace from "
            "equilibrium (retrace not simulated)."
        ),
    )
    p.add_argument("--scanner", required=True, metavar="NAME|MODEL.json", help="lyding, pyadkin, omicron, or a model.json")
    p.add_argument("--surface", required=True, metavar="NAME|FILE.npz",
                   help="dangling-bonds, litho-lines, tip-change, or an .npz file")
    p.add_argument("--selftune", required=True, choices=("on", "off"), help="self-tuning PI (4.16) on or off")
    p.add_argument("--ki", type=float, help="PI integral gain in 1/s, signed (default: ~200 Hz bandwidth)")
    p.add_argument("--wc-rad-s", type=float, default=1e4, help="PI corner in rad/s (default 1e4)")
    p.add_argument("--seed", type=arguments.seed, default=0, help="noise seed (default 0)")
    p.add_argument("--pixels", type=int, default=64, help="pixels per line (default 64)")
    p.add_argument("--lines", type=int, default=64, help="scan lines (default 64)")
    p.add_argument("--size-nm", type=float, default=20.0, help="side of a built-in surface in nm (default 20)")
    p.add_argument("--speed-nm-s", type=float, default=60.0, help="rastering speed in nm/s (default 60)")
    p.add_argument("--phi-ev", type=float, default=4.0, help="LBH of the clean surface in eV (default 4)")
    p.add_argument("--phi-ratio", type=float, default=2.25, help="LBH factor on litho lines (default 2.25)")
    p.add_argument("--tip-ratio", type=float, default=1.5, help="LBH factor of the tip change (default 1.5)")
    p.add_argument("--tip-time-s", type=float,
                   help="time of the tip change in s (default: mid-trace of the middle line)")
    p.add_argument("--dither-hz", type=float, default=4000.0, help="dither frequency Ω in Hz (default 4000)")
    p.add_argument("--snr-db", type=float, default=10.0, help="dither SNR in y, dB (default 10)")
    p.add_argument("--gamma", type=float, default=300.0, help="Lyapunov gain in 1/s (default 300)")
    p.add_argument("--bandpass-width-hz", type=float, default=400.0, help="band-pass width in Hz (default 400)")
    p.add_argument("--factor-min", type=float, default=0.25, help="lower limit of the gain factor (default 0.25)")
    p.add_argument("--factor-max", type=float, default=4.0, help="upper limit of the gain factor (default 4)")
    p.add_argument("--ctilde-d", type=float, help="desired C~ in 1/V (default: the plant's at --phi-ev)")
    p.add_argument("--series-every", type=int, default=10, help="keep every N-th sample in series.csv (default 10)")
    p.add_argument("--out", required=True, metavar="DIR", help="output directory")
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    import numpy as np

    from ..errors import InputError
    from ..io.atomic import atomic_output_dir
    from ..io.figure import save_figure
    from ..io.modelfile import read_scanner
    from ..io.scan import write_scan_gwy, write_scan_images, write_scan_series
    from ..plot.scan import plot_scan_image
    from ..sim.junction import Junction
    from ..sim.loop import StmLoop
    from ..sim.scan import ScanSettings, run_scan, scan_timeline
    from ..sim.selftune import Dither, SelfTuning
    from ..sim.surface import BUILTIN_SURFACES, builtin_surface, read_surface

    model, label = read_scanner(args.scanner)
    settings = ScanSettings(
        pixels=args.pixels, lines=args.lines, speed_nm_s=args.speed_nm_s,
        dither=Dither(hz=args.dither_hz, snr_db=args.snr_db),
        tuning=SelfTuning(enabled=args.selftune == "on", ctilde_d=args.ctilde_d, factor_min=args.factor_min,
                          factor_max=args.factor_max, gamma=args.gamma, bandpass_width_hz=args.bandpass_width_hz),
        series_every=args.series_every,
    )
    loop = StmLoop.from_model(model, ki=args.ki, wc_rad_s=args.wc_rad_s,
                              junction=Junction(phi_ev=args.phi_ev), phi_nominal_ev=args.phi_ev)
    if args.tip_time_s is not None and args.surface != "tip-change":
        raise InputError("--tip-time-s applies to --surface tip-change")
    if args.tip_time_s is not None and not args.tip_time_s >= 0:
        raise InputError(f"--tip-time-s {args.tip_time_s:g}: the tip change must come at t >= 0 s")
    if args.surface in BUILTIN_SURFACES:
        tip_t = args.tip_time_s
        if args.surface == "tip-change" and tip_t is None:
            n_settle, n_trace, period = scan_timeline(settings, width_nm=args.size_nm, fs_hz=loop.fs_hz)
            tip_t = (args.lines // 2) * period + (n_settle + n_trace / 2) / loop.fs_hz
        surface = builtin_surface(args.surface, size_nm=args.size_nm, phi_ev=args.phi_ev, phi_ratio=args.phi_ratio,
                                  tip_ratio=args.tip_ratio, tip_time_s=tip_t, seed=args.seed)
    elif Path(args.surface).suffix.lower() == ".npz" or Path(args.surface).exists():
        surface = read_surface(args.surface)
    else:
        raise InputError(f"unknown surface {args.surface!r}", expected=" | ".join(BUILTIN_SURFACES) + " | FILE.npz")
    t0 = time.perf_counter()
    res = run_scan(loop, surface, settings=settings, seed=args.seed)
    wall = time.perf_counter() - t0
    comments = (
        f"stmid scan: {label}, surface {surface.name}, self-tuning {args.selftune}, "
        f"ki = {loop.pi.ki:.6g} 1/s, wc = {loop.pi.wc_rad_s:.6g} rad/s, fs = {loop.fs_hz:g} Hz",
        f"dither {settings.dither.hz:g} Hz, r0 = {res.dither_nepers:.4g} nepers, C~_d = {res.ctilde_d:.6g} 1/V; "
        f"every {settings.series_every}-th sample; y_err = y - ln(R i_d) in nepers",
        "each line: hold at x = 0 then trace at the rastering speed, from equilibrium (retrace not simulated)",
    )
    with atomic_output_dir(args.out) as stage:
        write_scan_series(res, stage / "series.csv", comments=comments)
        write_scan_images(res, stage / "images.npz")
        write_scan_gwy(res, stage / "images.gwy", height_nm=surface.height_nm)
        for key, fname in (("topography_a", "topography.png"), ("current_error", "current_error.png"),
                           ("ctilde", "ctilde.png"), ("lbh_ev", "lbh.png")):
            save_figure(plot_scan_image(res, key), stage / fname, dpi=110)
    ce = res.images["current_error"]
    print(
        f"{settings.lines} x {settings.pixels} pixels over {res.width_nm:g} nm at {settings.speed_nm_s:g} nm/s "
        f"(self-tuning {args.selftune}, ki = {loop.pi.ki:.4g} 1/s): instrument time {res.instrument_time_s:.1f} s, "
        f"simulated in {wall:.1f} s; rms current error median {float(np.median(ce)):.3g}, max {float(ce.max()):.3g} nepers"
    )
    print(f"wrote {Path(args.out)}: series.csv, images.npz, images.gwy, topography.png, current_error.png, ctilde.png, lbh.png")
    return 0

