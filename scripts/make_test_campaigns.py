#!/usr/bin/env python3
"""Generate the test campaigns in tests/data/campaigns/ from the closed-loop formulas of SPEC §2.

These campaigns have exactly known noise (independent channel noise whose
variance is the stated one), which the tests of the division and the fit rely
on; the example campaigns in ``data/`` come from the simulator instead
(``scripts/make_example_data.py``).

For each reference scanner of SPEC §3 (Lyding, Pyadkin, Omicron) this writes
``tests/data/campaigns/<scanner>/`` with ``campaign.toml`` and the four closed-loop FRFs
r2y, r2w, u2y, u2w as an analyzer would export them. Seeded: running it again
gives byte-identical files.

Measurement model (what a swept-sine analyzer with ``N_AVERAGES`` averages sees)
-------------------------------------------------------------------------------
* Truth: eqs. (3.5)-(3.8) with the scanner model G, the PI in the loop K
  (eq. 3.17) and the hold z(s) of SPEC §1 at fs = 50 kHz.
* Injection amplitude per band (as the seed does to stay linear): bands are the
  decades of the log grid and each zoom window; in every band the amplitude is set so that the largest |y| in that band is ``Y_TARGET``,
  capped at ``R_MAX`` (r, log-setpoint units) or ``U_MAX`` (u, volts).
* Channel noise: complex circular noise of per-average standard deviation
  ``sigma_y(f)`` on y (ln of current, rising below 20 Hz) and ``SIGMA_W`` on w
  (volts), independent between channels and sweeps, divided by the injection
  amplitude; the mean of ``N_AVERAGES`` averages is written.
* Coherence: ``|H A|^2 / (|H A|^2 + sigma^2)`` per average, so that
  stmid's coherence-to-variance rule recovers the variance used here.
* Lyding only: the tip is slightly unstable (SPEC §3, Fig. 3.8): below ~40 Hz
  the plant's magnitude and phase wander independently in each sweep
  (1.5 dB rms at 10 Hz, falling as 1/f^2), which makes G1 and G2 disagree there
  beyond their variance.
* Frequency grid: a log grid plus zoom windows (+-3 %, 0.1 % steps) around the
  resonances, as an experimenter adds after a coarse first sweep. Omicron's
  r-sweep uses a different log grid from its u-sweep, to exercise alignment.

File dialects (stmid.io.dialects): Lyding all ``setup-block``; Pyadkin r-sweep
``setup-block`` and u-sweep ``german`` (semicolons, decimal commas); Omicron
``tab-reim-khz`` (real/imag, frequency in kHz).

Usage: ``python scripts/make_test_campaigns.py [OUT_DIR]`` (default
``tests/data/campaigns``).
"""

from __future__ import annotations

import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from stmid.frd import FrequencyResponse
from stmid.io.atomic import atomic_write_text
from stmid.io.campaign import campaign_toml
from stmid.io.dialects import DIALECT_SUFFIX, write_analyzer_file
from stmid.loop import Hold, PIController, closed_loop_responses
from stmid.model import ResonantModel
from stmid.physics import DEFAULT_FS_HZ
from stmid.reference import lyding, omicron, pyadkin

N_AVERAGES = 20
Y_TARGET = 0.1  # largest |y| per band (ln units)
R_MAX = 1.0  # largest r amplitude (ln units)
U_MAX = 0.02  # largest u amplitude (V)
SIGMA_W = 1e-6  # w-channel noise per average (V)
BAND_EDGES_HZ = (10.0, 100.0, 1000.0, 5000.0, 25000.0)


def sigma_y(f_hz: np.ndarray) -> np.ndarray:
    """y-channel noise per average (ln units), rising below 20 Hz."""
    return 1e-3 * (1.0 + 20.0 / f_hz)


@dataclass(frozen=True)
class Scenario:
    model: ResonantModel
    pi: PIController
    f_max_hz: float
    n_log: int
    dialect_r: str
    dialect_u: str
    r_grid_log: int | None = None  # different r-sweep grid (points) if set
    wander: bool = False
    seed: int = 0


def zoom_windows(model: ResonantModel, f_max: float) -> list[tuple[float, float]]:
    """Merged +-3 % windows around every pole and zero pair below ``f_max``."""
    spans = sorted((p.hz * 0.97, p.hz * 1.03) for p in model.pole_pairs + model.zero_pairs if p.hz < f_max)
    merged: list[tuple[float, float]] = []
    for lo, hi in spans:
        if merged and lo <= merged[-1][1]:
            merged[-1] = (merged[-1][0], max(hi, merged[-1][1]))
        else:
            merged.append((lo, hi))
    return merged


def grid(model: ResonantModel, f_min: float, f_max: float, n_log: int) -> np.ndarray:
    """Log grid plus the zoom windows at 0.1 % steps."""
    parts = [np.geomspace(f_min, f_max, n_log)]
    for lo, hi in zoom_windows(model, f_max):
        parts.append(np.exp(np.arange(np.log(lo), np.log(hi), np.log(1.001))))
    f = np.unique(np.concatenate(parts))
    f = f[(f >= f_min) & (f <= f_max)]
    keep = np.concatenate([[True], np.diff(np.log(f)) > 2e-4])
    return f[keep]


def bands(model: ResonantModel, f_hz: np.ndarray) -> np.ndarray:
    """Band label of every point: each zoom window is a band, the rest by decade."""
    label = np.digitize(f_hz, BAND_EDGES_HZ)
    for k, (lo, hi) in enumerate(zoom_windows(model, f_hz[-1] * 1.03)):
        label[(f_hz >= lo) & (f_hz <= hi)] = 100 + k
    return label


def band_amplitudes(label: np.ndarray, to_y: np.ndarray, cap: float) -> np.ndarray:
    """Per-band injection amplitude: largest |y| in the band = Y_TARGET, capped."""
    amp = np.empty(label.shape)
    for b in np.unique(label):
        sel = label == b
        amp[sel] = min(cap, Y_TARGET / np.max(np.abs(to_y[sel])))
    return amp


def wander_factor(f_hz: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """Multiplicative low-frequency plant wander of an unstable tip."""
    rms_db = 1.5 * (10.0 / f_hz) ** 2
    a = rng.normal(size=f_hz.shape) * rms_db / (20 / np.log(10))
    b = rng.normal(size=f_hz.shape) * rms_db / (20 / np.log(10))
    return np.exp(a + 1j * b)


def measure_sweep(
    f_hz: np.ndarray,
    label: np.ndarray,
    g: np.ndarray,
    k: np.ndarray,
    z: np.ndarray,
    source: str,
    rng: np.random.Generator,
) -> dict[str, FrequencyResponse]:
    """Noisy averaged estimates of (source)2y and (source)2w, with coherence."""
    cl = closed_loop_responses(g, k, z)
    hy, hw = cl[f"{source}2y"], cl[f"{source}2w"]
    amp = band_amplitudes(label, hy, R_MAX if source == "r" else U_MAX)
    out = {}
    for ch, h, sig in (("y", hy, sigma_y(f_hz)), ("w", hw, np.full(f_hz.shape, SIGMA_W))):
        std = sig / (amp * np.sqrt(N_AVERAGES))  # complex std of the averaged estimate
        noise = (rng.normal(size=h.shape) + 1j * rng.normal(size=h.shape)) * std / np.sqrt(2)
        snr = np.abs(h * amp) ** 2
        coherence = snr / (snr + sig**2)
        out[f"{source}2{ch}"] = FrequencyResponse(f_hz, h + noise, coherence=coherence, name=f"{source}2{ch}")
    return out


def closed_loop_stable(model: ResonantModel, pi: PIController, fs_hz: float) -> bool:
    """Closed-loop poles of K z G (Pade for the delays) all in the left half-plane."""
    import control

    s = control.tf("s")
    k = pi.ki * (1 / s + 1 / pi.wc_rad_s)
    # The loop gain is K z G (SPEC §2); the hold is approximated by its
    # half-sample delay.
    n, d = control.pade(0.5 / fs_hz, 2)
    loop = k * model.to_control(pade_order=8) * control.tf(n, d)
    sign = np.sign(model.dc_gain)
    cl = control.feedback(loop, 1)
    return bool(np.all(np.real(control.poles(cl)) < 0)) and sign * pi.ki > 0


SCENARIOS = {
    "lyding": Scenario(lyding(), PIController(4.0, 10_000.0), 10_000.0, 300, "setup-block", "setup-block", wander=True, seed=1),
    "pyadkin": Scenario(pyadkin(), PIController(1.5, 10_000.0), 20_000.0, 300, "setup-block", "german", seed=2),
    "omicron": Scenario(omicron(), PIController(-1.0, 10_000.0), 20_000.0, 300, "tab-reim-khz", "tab-reim-khz", r_grid_log=241, seed=3),
}


def make_campaign(name: str, sc: Scenario, out: Path) -> None:
    if not closed_loop_stable(sc.model, sc.pi, DEFAULT_FS_HZ):
        raise SystemExit(f"{name}: the chosen PI does not stabilise the loop")
    rng = np.random.default_rng(sc.seed)
    hold = Hold(DEFAULT_FS_HZ)
    frs: dict[str, FrequencyResponse] = {}
    f_u = grid(sc.model, 10.0, sc.f_max_hz, sc.n_log)
    f_r = f_u if sc.r_grid_log is None else grid(sc.model, 12.0, sc.f_max_hz, sc.r_grid_log)
    for source, f in (("r", f_r), ("u", f_u)):
        g = sc.model.evaluate_s(2j * np.pi * f)
        if sc.wander:
            g = g * wander_factor(f, rng)
        frs.update(measure_sweep(f, bands(sc.model, f), g, sc.pi.response(f), hold.response(f), source, rng))
    out.mkdir(parents=True, exist_ok=True)
    files = {}
    for path in ("r2y", "r2w", "u2y", "u2w"):
        dialect = sc.dialect_r if path[0] == "r" else sc.dialect_u
        fname = path + DIALECT_SUFFIX[dialect]
        files[path] = fname
        setup = {
            "Device": "stmid test-campaign generator (closed-loop formulas, SPEC 2)",
            "Injection": f"{path[0]} -> {path[2]}",
            "Averages": N_AVERAGES,
            "Points": len(frs[path]),
        }
        write_analyzer_file(frs[path], out / fname, dialect=dialect, setup=setup)
    text = campaign_toml(
        description=f"{name} scanner (SPEC 3), generated by scripts/make_test_campaigns.py, seed {sc.seed}",
        fs_hz=DEFAULT_FS_HZ,
        files=files,
        zoh={"enabled": True, "extra_delay_samples": 0},
        controller={"ki": sc.pi.ki, "wc_rad_s": sc.pi.wc_rad_s},
        experiment={"averages": N_AVERAGES, "scanner": name, "seed": sc.seed},
    )
    atomic_write_text(out / "campaign.toml", text)
    print(f"{name}: {len(f_u)} u-sweep points, {len(f_r)} r-sweep points -> {out}")


def main(argv: list[str]) -> int:
    root = Path(argv[1]) if len(argv) > 1 else Path(__file__).resolve().parents[1] / "tests" / "data" / "campaigns"
    for name, sc in SCENARIOS.items():
        make_campaign(name, sc, root / name)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
