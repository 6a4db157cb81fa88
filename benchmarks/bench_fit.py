"""What a whole plant fit costs, in units of one vector fit at the chosen order
(the goal: no more than a few).

For each case, in one process and on the same data:

* ``fit_plant`` CPU seconds (minimum of ``REPEATS`` runs, one BLAS thread as
  in the library), with the number of ``vector_fit`` calls, structured
  refinements and their function evaluations counted, and the CPU seconds
  spent inside each kind (mean of the runs; the rest is the search's own
  Python: seeds, pruning, admissibility, uncertainties);
* one ``vector_fit`` at the chosen order (``2 modes + real poles`` of the
  result, the pipeline's default iterations) on the same data and weights;
* the ratio: fit_plant / vector_fit;
* what the search spends on the chosen order alone, from scratch (joint
  delay estimate, vector-fit seeds, refinement, pruning:
  ``search._candidate``), in the same unit: the floor of an order search
  that knew the order beforehand and tried no other.

Last, the worst fit_plant CPU seconds against the absolute bounds proposed
in the closing notes in place of the vector-fit goal (``PROPOSED_CPU_S``;
they are not the issue's goal).

Cases: the three example campaigns of ``data/`` (division, then the fit), a
dense 10 000-point Pyadkin response with noise, and the six real exports of
``tests/data/real`` (copies of ``../shared/data/real``).

Run: ``python benchmarks/bench_fit.py`` from the repository root.
"""

from __future__ import annotations

import inspect
import time
import warnings
from pathlib import Path

import numpy as np
from _cpu import cpu_min_s

import stmid.fit.delay as delay_mod
import stmid.fit.prune as prune_mod
import stmid.fit.seed as seed_mod
from stmid.fit import FitWarning, fit_plant
from stmid.fit.delay import default_weights
from stmid.fit.integrators import remove_integrators
from stmid.fit.options import FitOptions
from stmid.fit.pipeline import _search_points
from stmid.fit.search import _candidate
from stmid.fit.seed import seed_weights
from stmid.fit.structured import refine_structured
from stmid.fit.vectfit import vector_fit
from stmid.frd import FrequencyResponse
from stmid.io.campaign import load_campaign
from stmid.io.read import read_frf
from stmid.noise import local_noise
from stmid.reference import pyadkin
from stmid.threads import single_blas_thread

ROOT = Path(__file__).resolve().parents[1]
REPEATS = 3
#: fit_plant's defaults, for the single-order column's options
DEFAULTS = {name: par.default for name, par in inspect.signature(fit_plant).parameters.items()}
#: Goal 3 of the speed issue: fit_plant within this many vector fits at the
#: chosen order on every case, and within this many CPU seconds at 10 000 points.
GOAL_VF_UNITS = 5.0
GOAL_DENSE_CPU_S = 3.0
#: Not the issue's: the absolute bounds the closing notes propose in place of
#: GOAL_VF_UNITS (no order search that refines its candidates costs 5 vector
#: fits; see the "1 order" column), in CPU seconds: (points up to, bound).
PROPOSED_CPU_S = ((1000, 0.5), (10_000, 1.0))
COUNTS = {"vector_fit": 0, "refine": 0, "nfev": 0, "vf_s": 0.0, "refine_s": 0.0}


def _counting_vf(*args, **kwargs):
    t0 = time.process_time()
    out = vector_fit(*args, **kwargs)
    COUNTS["vf_s"] += time.process_time() - t0
    COUNTS["vector_fit"] += 1
    return out


def _counting_refine(*args, **kwargs):
    t0 = time.process_time()
    r = refine_structured(*args, **kwargs)
    COUNTS["refine_s"] += time.process_time() - t0
    COUNTS["refine"] += 1
    COUNTS["nfev"] += r.nfev
    return r


for mod in (seed_mod, delay_mod):
    mod.vector_fit = _counting_vf
# every structured refinement of the pipeline goes through prune.refine_step
prune_mod.refine_structured = _counting_refine


def _cases():
    for name in ("pyadkin", "lyding", "omicron"):
        est = load_campaign(ROOT / "data" / name).plant()
        yield f"data/{name} (campaign)", est.g
    f = np.geomspace(10, 20_000, 10_000)
    h = pyadkin().response(f).h
    rng = np.random.default_rng(0)
    noise = 0.005 * np.abs(h) * (rng.normal(size=f.size) + 1j * rng.normal(size=f.size)) / np.sqrt(2)
    yield "pyadkin, 10 000 points", FrequencyResponse(f, h + noise, (0.005 * np.abs(h)) ** 2)
    real = ROOT / "tests" / "data" / "real"
    for fname, kw in (
        ("bode100_lc_filter_gain.csv", {}),
        ("waveforms_ad2_converter_openloop.csv", {"channel": "Channel 2"}),
        ("sr785_ligo40m_cm_servo_olg.dat", {"columns": ["freq_hz", "mag_db", "phase_deg"]}),
        ("speakerbench_L16RNX_0g_impedance.zma", {"columns": ["freq_hz", "mag_lin", "phase_deg"]}),
        ("mokugo_fra_47R_100R_shunt.csv", {"channel": "Math"}),
        ("keysight_n5242a_resonator_36mm.s2p", {"channel": "S21"}),
    ):
        yield fname, read_frf(real / fname, **kw)


def _cpu(fun):
    """Smallest CPU seconds of REPEATS calls, and the last result."""
    out = []
    best = cpu_min_s(lambda: out.append(fun()), repeat=REPEATS)
    return best, out[-1]


def main() -> None:
    print(f"{'case':38s} {'pts':>6s} {'modes':>5s} {'fit_plant s':>11s} {'VF calls':>8s} {'in VF':>6s} {'NLS':>4s} "
          f"{'nfev':>5s} {'in NLS':>6s} {'1 VF s':>7s} {'ratio':>6s} {'1 order':>7s}")
    ratios, singles, dense, cpu_by_points = [], [], [], []
    with single_blas_thread(), warnings.catch_warnings():
        warnings.simplefilter("ignore", FitWarning)
        for label, g in _cases():
            for key in COUNTS:
                COUNTS[key] = 0
            t_fit, r = _cpu(lambda: fit_plant(g))
            counts = {k: v // REPEATS if isinstance(v, int) else v / REPEATS for k, v in COUNTS.items()}
            data = r.data if r.data.variance is not None else r.data.with_(variance=local_noise(r.data).variance)
            n_poles = max(1, 2 * r.modes + len(r.model.real_poles_hz))
            t_vf, _ = _cpu(lambda: vector_fit(data.f_hz, data.h, n_poles=n_poles, weights=seed_weights(data),
                                              delay_s=r.model.delay_s))
            search, _ = _search_points(remove_integrators(data, r.model.integrators))
            opts = FitOptions.for_band(search.f_hz[-1], DEFAULTS["max_delay_s"], DEFAULTS["residual"],
                                       DEFAULTS["method"], DEFAULTS["max_iterations"], DEFAULTS["alpha"])
            t_one, _ = _cpu(lambda: _candidate(search, default_weights(search), r.modes, opts, []))
            print(f"{label:38s} {len(g):6d} {r.modes:5d} {t_fit:11.3f} {counts['vector_fit']:8d} {counts['vf_s']:6.3f} "
                  f"{counts['refine']:4d} {counts['nfev']:5d} {counts['refine_s']:6.3f} {t_vf:7.4f} {t_fit / t_vf:6.1f} "
                  f"{t_one / t_vf:7.1f}")
            ratios.append(t_fit / t_vf)
            singles.append(t_one / t_vf)
            cpu_by_points.append((len(g), t_fit))
            if len(g) >= 10_000:
                dense.append(t_fit)
    met = "met" if max(ratios) <= GOAL_VF_UNITS else "NOT met"
    print(f"goal: fit_plant <= {GOAL_VF_UNITS:g} vector fits at the chosen order: {met} "
          f"({min(ratios):.0f}-{max(ratios):.0f}; the chosen order alone from scratch: "
          f"{min(singles):.0f}-{max(singles):.0f})")
    met = "met" if max(dense) <= GOAL_DENSE_CPU_S else "NOT met"
    print(f"goal: fit_plant <= {GOAL_DENSE_CPU_S:g} CPU-s at 10 000 points: {met} ({max(dense):.3f})")
    parts, lower = [], 0
    for points, bound in PROPOSED_CPU_S:
        worst = max((t for n, t in cpu_by_points if lower < n <= points), default=float("nan"))
        parts.append(f"<= {bound:g} CPU-s up to {points} points: {'met' if worst <= bound else 'NOT met'} ({worst:.3f})")
        lower = points
    print("proposed in place of the vector-fit goal (not the issue's):", "; ".join(parts))


if __name__ == "__main__":
    main()
