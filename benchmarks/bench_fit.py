"""Vector fitting speed and accuracy: stmid against scikit-rf's VectorFitting.

Both fit the same noisy data, in the same run: a Lyding-like and a
Pyadkin-like plant (SPEC §3) on a 600-point log grid 10 Hz-20 kHz with
closed-loop-like complex noise (2 % relative at low frequency, 0.5 % above a
few hundred Hz). scikit-rf's vector fitting has no delay, so the known delay is
removed from the data for both. Both use the same order, log-spaced complex
starting poles and the same unweighted criterion (absolute complex error;
scikit-rf's regular API has no per-point weights); stmid is also shown with
inverse-noise weights, which it supports.

Error: rms of ``|fit - truth| / |truth|`` against the noise-free response
(model error) and rms of ``|fit - data| / |data|`` (residual). Time: best of
``REPEATS`` runs of the whole fit (pole relocation plus final residues).

Run: ``python benchmarks/bench_fit.py`` (needs ``pip install scikit-rf``).
"""

from __future__ import annotations

import logging
import time
import warnings

import numpy as np

from stmid.fit.vectfit import vector_fit
from stmid.reference import lyding, pyadkin

REPEATS = 5


def _data(model, seed):
    f = np.geomspace(10.0, 20000.0, 600)
    truth = model.response(f).h * np.exp(2j * np.pi * f * model.delay_s)
    rel = 0.005 + 0.015 * 40.0 / (40.0 + f)
    var = (rel * np.abs(truth)) ** 2
    rng = np.random.default_rng(seed)
    h = truth + np.sqrt(var / 2) * (rng.standard_normal(f.size) + 1j * rng.standard_normal(f.size))
    return f, h, truth, var


def _errors(fit_h, h, truth):
    return (
        float(np.sqrt(np.mean(np.abs((fit_h - truth) / truth) ** 2))),
        float(np.sqrt(np.mean(np.abs((fit_h - h) / h) ** 2))),
    )


def _best_time(fn):
    best, out = np.inf, None
    for _ in range(REPEATS):
        t0 = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t0)
    return best, out


def run_stmid(f, h, n_poles, weights=None):
    vf = vector_fit(f, h, n_poles=n_poles, weights=weights, asymptote="constant", max_iterations=100, tol=1e-6)
    return vf.response_h(f), vf.iterations


def run_skrf(f, h, n_real, n_cmplx):
    import skrf
    from skrf.vectorFitting import VectorFitting

    freq = skrf.Frequency.from_f(f, unit="hz")
    net = skrf.Network(frequency=freq, s=h.reshape(-1, 1, 1))
    vf = VectorFitting(net)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        vf.vector_fit(
            n_poles_real=n_real, n_poles_cmplx=n_cmplx, init_pole_spacing="log", parameter_type="s",
            fit_constant=True, fit_proportional=False,
        )
    return vf.get_model_response(0, 0, f), len(getattr(vf, "d_res_history", []))


def main() -> None:
    logging.getLogger("skrf").setLevel(logging.ERROR)
    logging.disable(logging.WARNING)
    print(f"{'case':10s} {'fitter':24s} {'time ms':>9s} {'iter':>5s} {'model err':>10s} {'residual':>10s}")
    ratios, ratios_w = [], []
    for model, seed, n_real, n_cmplx in ((lyding(), 1, 1, 5), (pyadkin(), 2, 1, 3)):
        f, h, truth, var = _data(model, seed)
        n = n_real + 2 * n_cmplx
        t_s, (h_s, it_s) = _best_time(lambda: run_stmid(f, h, n))
        t_w, (h_w, it_w) = _best_time(lambda: run_stmid(f, h, n, 1 / np.sqrt(var)))
        t_k, (h_k, it_k) = _best_time(lambda: run_skrf(f, h, n_real, n_cmplx))
        e_s, e_w, e_k = _errors(h_s, h, truth), _errors(h_w, h, truth), _errors(h_k, h, truth)
        for label, t, it, e in (
            ("stmid (unweighted)", t_s, it_s, e_s),
            ("stmid (1/sigma weights)", t_w, it_w, e_w),
            ("scikit-rf VectorFitting", t_k, it_k, e_k),
        ):
            print(f"{model.name:10s} {label:24s} {1e3 * t:9.2f} {it:5d} {e[0]:10.3e} {e[1]:10.3e}")
        ratios.append(t_k / t_s)
        ratios_w.append(t_k / t_w)
        print(
            f"{model.name:10s} speed ratio scikit-rf/stmid = {t_k / t_s:.1f}x same criterion, "
            f"{t_k / t_w:.1f}x stmid weighted; model error stmid/scikit-rf = {e_s[0] / e_k[0]:.3f} "
            f"(same criterion), {e_w[0] / e_k[0]:.3f} (stmid weighted)"
        )
    print(
        f"geometric-mean speed ratio: {np.exp(np.mean(np.log(ratios))):.1f}x (same criterion), "
        f"{np.exp(np.mean(np.log(ratios_w))):.1f}x (stmid weighted, lower error)"
    )


if __name__ == "__main__":
    main()
