"""The structured refinement's optimiser against SciPy's ``least_squares``.

For each case, the final model of ``fit_plant`` perturbed by 2 % in every
parameter is refined again from there, on the same data, residual and bounds
(complex residuals, then log residuals, as :func:`stmid.fit.prune.refine`
does), by

* stmid: :func:`stmid.fit.sf_kernel.solve`, the compiled bounded
  Levenberg-Marquardt of :mod:`stmid.fit.bounded_lm`, one call a refinement;
* scipy: :func:`scipy.optimize.least_squares` (``method="trf"``,
  ``x_scale="jac"``, the same tolerance and budget) on the same compiled
  residual and Jacobian (one call returns both, kept for the Jacobian request);

and prints CPU milliseconds (minimum of ``REPEATS`` alternated runs, one BLAS
thread), evaluations and the final sum of squares of each, and the time ratio.

Run: ``python benchmarks/bench_refine.py`` from the repository root.
"""

from __future__ import annotations

import warnings
from dataclasses import replace

import numpy as np
import scipy.optimize
from _cpu import cpu_min_s
from bench_fit import _cases

from stmid.fit import FitWarning, fit_plant
from stmid.fit.integrators import remove_integrators
from stmid.fit.structured import ParameterLayout, _Residual, refinement_bounds, strictly_inside
from stmid.threads import single_blas_thread

REPEATS = 5
TOL = 1e-10
MAX_NFEV = 400


def _problem(g):
    """(residuals by kind, start vector, bounds) around fit_plant's model."""
    r = fit_plant(g)
    data = remove_integrators(r.data, r.model.integrators)
    model = replace(r.model, integrators=0)
    f_max = float(data.f_hz[-1])
    lay = ParameterLayout.of(model, f_ref_hz=f_max)
    lo, hi = refinement_bounds(lay, data.f_hz, model)
    residuals = {kind: _Residual(data, lay, kind, None, 0.0) for kind in ("complex", "log")}
    # each refinement starts strictly inside the bounds, as refine_structured clips its start
    inside = lambda x: strictly_inside(x, lo, hi)  # noqa: E731
    return residuals, inside(lay.pack(model) * 1.02), lo, hi, inside


def _stmid(residuals, x0, lo, hi, inside):
    first = residuals["complex"].solve(x0, lo, hi, max_nfev=MAX_NFEV, tol=TOL)
    second = residuals["log"].solve(inside(first.x), lo, hi, max_nfev=MAX_NFEV, tol=TOL)
    return first.nfev + second.nfev, float(second.r @ second.r)


def _scipy(residuals, x0, lo, hi, inside):
    nfev, x, cost = 0, x0, 0.0
    for kind in ("complex", "log"):
        res = residuals[kind]
        last = {}

        def both(x, res=res, last=last):
            if last.get("x") is None or not np.array_equal(last["x"], x):
                last["x"], last["rj"] = x.copy(), res.evaluate(x)
            return last["rj"]

        sol = scipy.optimize.least_squares(lambda x: both(x)[0], inside(x), jac=lambda x: both(x)[1], bounds=(lo, hi),
                                           method="trf", x_scale="jac", max_nfev=MAX_NFEV, xtol=TOL, ftol=TOL,
                                           gtol=TOL)
        nfev, x, cost = nfev + sol.nfev, sol.x, float(sol.fun @ sol.fun)
    return nfev, cost


def main() -> None:
    print(f"{'case':40s} {'stmid ms':>9s} {'nfev':>5s} {'scipy ms':>9s} {'nfev':>5s} {'ratio':>6s}  final sum of squares")
    ratios = []
    with single_blas_thread(), warnings.catch_warnings():
        warnings.simplefilter("ignore", FitWarning)
        for label, g in _cases():
            prob = _problem(g)
            out = {}
            # alternate the two sides, REPEATS times each; keep the smallest CPU time
            times = {"stmid": [], "scipy": []}
            for _ in range(REPEATS):
                for name, fun in (("stmid", _stmid), ("scipy", _scipy)):
                    times[name].append(cpu_min_s(lambda fun=fun, name=name: out.__setitem__(name, fun(*prob)), repeat=1))
            t_s, t_p = min(times["stmid"]), min(times["scipy"])
            ratios.append(t_p / t_s)
            print(f"{label:40s} {1e3 * t_s:9.2f} {out['stmid'][0]:5d} {1e3 * t_p:9.2f} {out['scipy'][0]:5d} "
                  f"{t_p / t_s:6.1f}  {out['stmid'][1]:.8g} / {out['scipy'][1]:.8g}")
    print(f"scipy/stmid CPU time: smallest {min(ratios):.1f}x, geometric mean {np.exp(np.mean(np.log(ratios))):.1f}x")


if __name__ == "__main__":
    main()
