"""Vector fitting speed at equal error: stmid against scikit-rf's VectorFitting.

Both fitters get, in the same run:

* the same data -- the Pyadkin and Lyding plants (SPEC §3,
  ``stmid.reference``) on a log grid 10 Hz-20 kHz of 500 and of 10 000
  points with closed-loop-like complex noise (2 % relative at low frequency,
  0.5 % above a few hundred Hz), the known delay removed (scikit-rf has no
  delay term); 12 poles for Pyadkin (true order 7), 20 for Lyding (true order
  11: with the unweighted criterion fewer poles leave a 70 % model error);
* the same criterion -- unweighted absolute complex error (scikit-rf's
  regular API has no per-point weights), constant term, no proportional term;
* the same starting poles (:func:`stmid.fit.vectfit.starting_poles`, passed to
  scikit-rf as ``init_pole_spacing="custom"``);
* the same number of relocation iterations (``ITERATIONS``; stmid with
  ``tol=0``, scikit-rf with ``max_tol=0``, so neither stops early).

Time is CPU time (``time.process_time``) of the fitting call alone (scikit-rf's
Network is built beforehand, the responses are evaluated afterwards), the two sides alternated, ``REPEATS`` runs each;
min and median are printed, and the ratio of the minima. BLAS runs on one
thread by default for both (``--blas-threads``): with more, OpenBLAS's waiting
threads add CPU time to whichever side calls it on large matrices.

Error: rms of ``|fit - truth| / |truth|`` against the noise-free response
(model error) and rms of ``|fit - data| / |data|`` (residual).

Run: ``python benchmarks/bench_vectfit.py`` (needs ``pip install scikit-rf``).
"""

from __future__ import annotations

import argparse
import os

_parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
_parser.add_argument("--blas-threads", default="1", help="OPENBLAS/OMP/MKL threads for both sides (default 1)")
_parser.add_argument("--repeats", type=int, default=7)
_ARGS = _parser.parse_args()
for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ[_var] = _ARGS.blas_threads

import logging
import time
import warnings

import numpy as np

from stmid.fit.vectfit import starting_poles, vector_fit
from stmid.reference import lyding, pyadkin

ITERATIONS = 10
CASES = ((500, "pyadkin", 12), (500, "lyding", 20), (10_000, "pyadkin", 12), (10_000, "lyding", 20))
MODELS = {"pyadkin": pyadkin, "lyding": lyding}


def _data(n_points: int, name: str, seed: int = 1):
    model = MODELS[name]()
    f = np.geomspace(10.0, 20000.0, n_points)
    truth = model.response(f).h * np.exp(2j * np.pi * f * model.delay_s)
    rel = 0.005 + 0.015 * 40.0 / (40.0 + f)
    rng = np.random.default_rng(seed)
    noise = rel * np.abs(truth) / np.sqrt(2) * (rng.standard_normal(f.size) + 1j * rng.standard_normal(f.size))
    return f, truth + noise, truth


def _errors(fit_h, h, truth):
    return (
        float(np.sqrt(np.mean(np.abs((fit_h - truth) / truth) ** 2))),
        float(np.sqrt(np.mean(np.abs((fit_h - h) / h) ** 2))),
    )


def _stmid(f, h, poles0):
    return vector_fit(f, h, initial_poles_rad_s=poles0, asymptote="constant", max_iterations=ITERATIONS, tol=0.0)


def _skrf_setup(f, h):
    import skrf

    freq = skrf.Frequency.from_f(f, unit="hz")
    return skrf.Network(frequency=freq, s=h.reshape(-1, 1, 1))


def _skrf(net, poles0):
    from skrf.vectorFitting import VectorFitting

    vf = VectorFitting(net)
    vf.max_iterations = ITERATIONS
    vf.max_tol = 0.0
    vf.poles = poles0[poles0.imag >= 0].copy()  # scikit-rf keeps one pole of each pair
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # "did not converge": max_tol = 0 on purpose
        vf.vector_fit(init_pole_spacing="custom", parameter_type="s", fit_constant=True, fit_proportional=False)
    return vf


def _time(fn):
    t0 = time.process_time()
    out = fn()
    return time.process_time() - t0, out


def main() -> None:
    logging.disable(logging.WARNING)
    print(f"BLAS threads: {_ARGS.blas_threads}; {ITERATIONS} relocations each; {_ARGS.repeats} alternated runs; CPU ms")
    print(
        f"{'points':>6s} {'plant':8s} {'poles':>5s} {'fitter':10s} {'min ms':>9s} {'median ms':>9s} {'iter':>4s} "
        f"{'model err':>10s} {'residual':>10s}"
    )
    ratios = []
    for n_points, plant, n_poles in CASES:
        f, h, truth = _data(n_points, plant)
        poles0 = starting_poles(n_poles, float(f.min()), float(f.max()))
        net = _skrf_setup(f, h)
        _stmid(f, h, poles0), _skrf(net, poles0)  # warm-up (imports, caches)
        times = {"stmid": [], "scikit-rf": []}
        out = {}
        for _ in range(_ARGS.repeats):
            t, out["stmid"] = _time(lambda f=f, h=h, p=poles0: _stmid(f, h, p))
            times["stmid"].append(t)
            t, out["scikit-rf"] = _time(lambda net=net, p=poles0: _skrf(net, p))
            times["scikit-rf"].append(t)
        errs = {}
        # responses and iteration counts outside the timed calls
        fitted = {
            "stmid": (out["stmid"].response_h(f), out["stmid"].iterations),
            "scikit-rf": (out["scikit-rf"].get_model_response(0, 0, f), len(out["scikit-rf"].d_res_history)),
        }
        for fitter in ("stmid", "scikit-rf"):
            fit_h, it = fitted[fitter]
            errs[fitter] = _errors(fit_h, h, truth)
            print(
                f"{n_points:6d} {plant:8s} {n_poles:5d} {fitter:10s} {1e3 * min(times[fitter]):9.2f} "
                f"{1e3 * np.median(times[fitter]):9.2f} {it:4d} {errs[fitter][0]:10.3e} {errs[fitter][1]:10.3e}"
            )
        ratio = min(times["scikit-rf"]) / min(times["stmid"])
        ratios.append(ratio)
        print(
            f"{n_points:6d} {plant:8s} {n_poles:5d} ratio scikit-rf/stmid = {ratio:.1f}x (min), "
            f"{np.median(times['scikit-rf']) / np.median(times['stmid']):.1f}x (median); "
            f"model error stmid/scikit-rf = {errs['stmid'][0] / errs['scikit-rf'][0]:.4f}"
        )
    print(f"smallest ratio {min(ratios):.1f}x, geometric mean {np.exp(np.mean(np.log(ratios))):.1f}x")


if __name__ == "__main__":
    main()
