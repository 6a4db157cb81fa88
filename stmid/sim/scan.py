"""Simulated raster scans over a :class:`~.surface.Surface` (seed §4.6.3, Figs. 4.10-4.12).

The tip rasters line by line in constant-current mode with the set-point dither
of Table 4.1 (4 kHz, SNR 10 dB), C~ estimated by band-pass + Lyapunov filters
(400 Hz band-pass, ``gamma = 1000``) and, if enabled, the self-tuning law
(4.16) (:mod:`.selftune`). Defaults: 60 nm/s rastering, 64 x 64 pixels.

Approximation (for speed): the scan lines are simulated as parallel *lanes*.
Each line is a **trace only**, left to right, starting from equilibrium at its
first point: the tip holds at ``x = 0`` for ``settle_s`` (the loop and the
estimators settle; the gain factor is held at 1 for the tuning's ``hold_s``),
then moves at the rastering speed. The retrace and the line-to-line move are
not simulated; they are counted in the timeline, on which line ``j`` starts at
``j (settle_s + 2 T_trace)`` (trace and retrace at the same speed). Drift and a
tip change act on that timeline; a line that starts after a tip change starts
at equilibrium with the new LBH.

Images (lines x pixels, pixel = equal share of a trace):
``topography_a`` = mean of ``-(dDC/dw) w`` (Å: the tip displacement that
holds the current), ``current_error`` = rms of ``y_err = y - ln(R i_d)``
(nepers, ~ relative current error), ``ctilde`` = mean C~ (1/V), ``lbh_ev`` =
the LBH from C~ (4.15), ``phi_true_ev`` = the surface's mean LBH.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from ..errors import InputError
from ..lbh.estimate import lbh_from_ctilde
from .loop import StmLoop
from .selftune import Dither, OnCrash, SelfTuning, ctilde_truth, dither_amplitude, run_tuned
from .surface import Surface

__all__ = ["ScanSettings", "ScanResult", "run_scan", "scan_timeline", "SERIES_COLUMNS", "ringing_ratio"]

#: Columns of the scan's time series (SPEC §6).
SERIES_COLUMNS = ("t_s", "x_nm", "y_line", "y_err", "w", "ctilde", "gain_factor")


@dataclass(frozen=True)
class ScanSettings:
    """Raster and estimator settings (Table 4.1 defaults).

    Parameters
    ----------
    pixels, lines
        Image size (pixels per line, lines).
    speed_nm_s
        Rastering speed (nm/s); 60 in Table 4.1.
    settle_s
        Hold at the start of each line before moving (s).
    dither
        Set-point dither (4 kHz, SNR 10 dB).
    tuning
        C~ estimators and self-tuning (on by default).
    series_every
        Keep every N-th sample in the time series (the images use all).
    """

    pixels: int = 64
    lines: int = 64
    speed_nm_s: float = 60.0
    settle_s: float = 0.03
    dither: Dither = field(default_factory=Dither)
    tuning: SelfTuning = field(default_factory=SelfTuning)
    series_every: int = 10

    def __post_init__(self) -> None:
        for name in ("pixels", "lines", "series_every"):
            v = getattr(self, name)
            if int(v) != v or v < 1:
                raise InputError(f"{name} must be a positive integer, got {v!r}")
        if not (math.isfinite(self.speed_nm_s) and self.speed_nm_s > 0):
            raise InputError(f"rastering speed must be finite and > 0 nm/s, got {self.speed_nm_s!r}")
        if not (math.isfinite(self.settle_s) and self.settle_s >= 0):
            raise InputError(f"settle_s must be finite and >= 0, got {self.settle_s!r}")


@dataclass(frozen=True, eq=False)
class ScanResult:
    """A simulated scan. Per-sample arrays are (N, lines); ``x_nm`` is (N,).

    Attributes
    ----------
    settings, surface_name, selftune
        What was run.
    x_nm
        Tip position along the line (nm) at each sample.
    t_s
        Time of each sample on the instrument's timeline (s).
    y_err, w, ctilde, factor, gap_min_a, phi_ev
        ``y - ln(R i_d)`` (nepers), command (V), C~ (1/V), gain factor, the
        smallest gap (Å) and the true LBH (eV) at each sample.
    crash_index
        (lines,) first crashed sample per line (-1: none).
    images
        (lines, pixels) images: ``topography_a``, ``current_error``,
        ``ctilde``, ``lbh_ev``, ``phi_true_ev``.
    n_settle
        Samples of the hold before the trace.
    dither_nepers, ctilde_d
        Dither amplitude used and the desired C~.
    instrument_time_s, trace_time_s
        What the instrument would take (trace + retrace + holds of all lines)
        and the traces alone (s).
    width_nm
        Line length (nm).
    """

    settings: ScanSettings
    surface_name: str
    selftune: bool
    x_nm: NDArray[np.float64]
    t_s: NDArray[np.float64]
    y_err: NDArray[np.float64]
    w: NDArray[np.float64]
    ctilde: NDArray[np.float64]
    factor: NDArray[np.float64]
    gap_min_a: NDArray[np.float64]
    phi_ev: NDArray[np.float64]
    crash_index: NDArray[np.intp]
    images: dict[str, NDArray[np.float64]]
    n_settle: int
    dither_nepers: float
    ctilde_d: float
    instrument_time_s: float
    trace_time_s: float
    width_nm: float

    def series(self) -> dict[str, NDArray[np.float64]]:
        """The time series (every ``series_every``-th sample of each line, line after line)."""
        sel = slice(None, None, self.settings.series_every)
        n = self.x_nm[sel].size
        lines = self.y_err.shape[1]
        return {
            "t_s": self.t_s[sel].T.ravel(),
            "x_nm": np.tile(self.x_nm[sel], lines),
            "y_line": np.repeat(np.arange(lines, dtype=float), n),
            "y_err": self.y_err[sel].T.ravel(),
            "w": self.w[sel].T.ravel(),
            "ctilde": self.ctilde[sel].T.ravel(),
            "gain_factor": self.factor[sel].T.ravel(),
        }


def scan_timeline(settings: ScanSettings, *, width_nm: float, fs_hz: float) -> tuple[int, int, float]:
    """``(n_settle, n_trace, line_period_s)``: samples of a line's hold and trace,
    and the time (s) from one line's start to the next (hold + trace + retrace)."""
    n_settle = int(round(settings.settle_s * fs_hz))
    n_trace = int(math.ceil(width_nm / settings.speed_nm_s * fs_hz))
    return n_settle, n_trace, (n_settle + 2 * n_trace) / fs_hz


def _pixel_reduce(x: NDArray[np.float64], starts: NDArray[np.intp], *, rms: bool = False) -> NDArray[np.float64]:
    """(N, L) -> (L, P): mean (or rms) over the sample ranges starting at ``starts``."""
    counts = np.diff(np.append(starts, x.shape[0]))
    v = x * x if rms else x
    out = np.add.reduceat(v, starts, axis=0) / counts[:, None]
    return (np.sqrt(out) if rms else out).T


def run_scan(
    loop: StmLoop,
    surface: Surface,
    *,
    settings: ScanSettings | None = None,
    seed: int | None = 0,
    on_crash: OnCrash = "raise",
) -> ScanResult:
    """Raster ``surface`` with ``loop`` (module docstring for the approximation).

    Parameters
    ----------
    loop
        The loop (PI gains, junction; its junction's ``phi_ev`` is where the
        mechanics' DC gain holds, so the surface's LBH scales the loop gain by
        ``sqrt(phi / phi_junction)``).
    surface
        Topography and LBH.
    settings
        :class:`ScanSettings`.
    seed
        Seed of the pre-amplifier noise.
    on_crash
        ``"raise"`` (:class:`~stmid.errors.TipCrash`) or ``"record"``.
    """
    s = settings or ScanSettings()
    fs, ts = loop.fs_hz, loop.ts_s
    width = surface.width_nm
    n_settle, n_trace, line_period = scan_timeline(s, width_nm=width, fs_hz=fs)
    if n_trace < s.pixels:
        raise InputError(f"a {width:g} nm line at {s.speed_nm_s:g} nm/s has fewer samples than {s.pixels} pixels")
    n = n_settle + n_trace
    k = np.arange(n)
    x = np.clip((k - n_settle + 1) * ts * s.speed_nm_s, 0.0, width)
    y_nm = (np.arange(s.lines) + 0.5) * surface.height_nm / s.lines
    t = k[:, None] * ts + np.arange(s.lines)[None, :] * line_period
    h, phi = surface.sample(x[:, None], y_nm[None, :], t)
    dist = h + loop.drift_a_per_s * t
    r0 = dither_amplitude(loop, s.dither, width_hz=s.tuning.bandpass_width_hz)
    cd = s.tuning.ctilde_d if s.tuning.ctilde_d is not None else ctilde_truth(loop, s.dither.hz)
    tuning = s.tuning if s.tuning.ctilde_d is not None else _with_cd(s.tuning, cd)
    r = r0 * np.sin(2.0 * np.pi * s.dither.hz * k * ts)
    rec = run_tuned(
        loop, n_steps=n, n_lanes=s.lines, r=r, disturbance_a=dist, phi_ev=phi,
        tuning=tuning, dither_hz=s.dither.hz, seed=seed, on_crash=on_crash,
    )
    y_err = rec.y - loop.log_setpoint
    starts = n_settle + np.ceil(np.arange(s.pixels) * n_trace / s.pixels).astype(np.intp)
    c_img = _pixel_reduce(rec.ctilde, starts)
    mech = loop.mech_gain_a_per_v
    g0 = ctilde_truth(loop, s.dither.hz) / abs(loop.plant_model.dc_gain)
    images = {
        "topography_a": _pixel_reduce(-mech * rec.w, starts),
        "current_error": _pixel_reduce(y_err, starts, rms=True),
        "ctilde": c_img,
        "lbh_ev": lbh_from_ctilde(c_img, piezo_a_per_v=abs(mech) / loop.mechanics.a_h, g0_abs=g0, a_h=loop.mechanics.a_h),
        "phi_true_ev": _pixel_reduce(phi, starts),
    }
    return ScanResult(
        settings=s, surface_name=surface.name, selftune=s.tuning.enabled, x_nm=x, t_s=t,
        y_err=y_err, w=rec.w, ctilde=rec.ctilde, factor=rec.factor, gap_min_a=rec.gap_min_a,
        phi_ev=phi, crash_index=rec.crash_index, images=images, n_settle=n_settle,
        dither_nepers=r0, ctilde_d=cd, instrument_time_s=s.lines * line_period,
        trace_time_s=s.lines * n_trace * ts, width_nm=width,
    )


def _with_cd(tuning: SelfTuning, cd: float) -> SelfTuning:
    from dataclasses import replace

    return replace(tuning, ctilde_d=cd)


def ringing_ratio(result: ScanResult, mask: NDArray[np.bool_]) -> float:
    """rms of ``y_err`` where ``mask`` (N, lines) holds over its rms elsewhere on the traces."""
    trace = np.zeros_like(mask)
    trace[result.n_settle:] = True
    inside = mask & trace
    outside = ~mask & trace
    e = result.y_err
    return float(np.sqrt(np.nanmean(e[inside] ** 2)) / np.sqrt(np.nanmean(e[outside] ** 2)))
