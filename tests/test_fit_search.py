"""An order of the search is refused only when none of its starts gives an
admissible model (stmid.fit.search.next_admissible).

Truths: which refined, pruned start the test itself declares inadmissible
(stmid.fit.support.inadmissible replaced by a rule that names it), and the
BIC of each refined start computed here from its chi2 and parameter count.
"""

from __future__ import annotations

import math
from types import SimpleNamespace

import pytest
from _fit_data import log_grid, noisy_response

from stmid.fit import search
from stmid.fit.delay import default_max_delay_s, default_weights
from stmid.fit.options import FitOptions
from stmid.reference import pyadkin


@pytest.fixture(scope="module")
def problem():
    truth = pyadkin()
    data = noisy_response(truth, f_hz=log_grid(160), seed=4)
    opts = FitOptions(default_max_delay_s(float(data.f_hz[-1])), "log", "structured", 150, 1e-3)
    weights = default_weights(data)
    previous = search._candidate(data, weights, 2, opts, [truth.delay_s])
    assert previous is not None and len(previous.model.pole_pairs) == 2
    return data, weights, opts, previous, truth.delay_s


def _recording_prune(monkeypatch):
    pruned = []
    real = search.prune

    def prune(data, fit, opts):
        out = real(data, fit, opts)
        pruned.append(out)
        return out

    monkeypatch.setattr(search, "prune", prune)
    return pruned


def test_starts_are_ranked_by_their_bic(problem):
    data, _, opts, previous, _ = problem
    starts = [previous.model, *search.grown_seeds(previous.model, data, default_weights(data))]
    ranked = search._ranked_starts(data, starts, search.search_options(opts), admissible_only=False)
    # BIC with known variances, written out: chi2 + k ln n, n = 2 N real residuals
    scores = [t.chi2 + t.layout.size * math.log(2 * len(data)) for t in ranked]
    assert len(ranked) == len(starts) and scores == sorted(scores)


def test_the_ranking_is_bic_not_chi2_and_ties_keep_the_starts_order(problem, monkeypatch):
    # on the real starts above the chi2 order and the BIC order agree; stub refinements
    # where they differ: with n = 2 N = 320 residuals, A (chi2 100, 15 parameters) has BIC
    # 100 + 15 ln 320 = 186.5 and B (chi2 104, 11) 167.4, so B first; C and D tie with B
    # (chi2 104, 11) and keep their order behind it; E (chi2 90, 20) is last at 205.4
    data, _, opts, _, _ = problem
    assert 2 * len(data) == 320
    trials = {name: SimpleNamespace(chi2=c, layout=SimpleNamespace(size=k), known_variance=True, name=name)
              for name, c, k in (("A", 100.0, 15), ("B", 104.0, 11), ("C", 104.0, 11), ("D", 104.0, 11),
                                 ("E", 90.0, 20))}
    monkeypatch.setattr(search, "refine_step", lambda data, m, residual, opts: trials[m])
    ranked = search._ranked_starts(data, ["A", "E", "B", "C", "D"], opts, admissible_only=False)
    assert [t.name for t in ranked] == ["B", "C", "D", "A", "E"]


def test_next_admissible_takes_the_next_start_whose_pruned_model_passes(problem, monkeypatch):
    data, weights, opts, previous, delay_s = problem
    cand = search._candidate(data, weights, 3, opts, [delay_s], previous)
    assert len(cand.alternatives) >= 2  # the seed and the two grown starts all refine admissibly here
    pruned = _recording_prune(monkeypatch)
    real_inadmissible = search.inadmissible

    def inadmissible(model, d):  # the first alternative's pruned model is refused
        return "refused by the test" if pruned and model is pruned[0].model else real_inadmissible(model, d)

    monkeypatch.setattr(search, "inadmissible", inadmissible)
    other = search.next_admissible(cand, data, opts)
    assert len(pruned) == 2 and other.fit is pruned[1]
    assert other.alternatives == cand.alternatives[2:] and len(other.model.pole_pairs) == 3
    monkeypatch.setattr(search, "inadmissible", lambda model, d: "refused by the test")
    assert search.next_admissible(cand, data, opts) is None


@pytest.mark.parametrize("fallback", [True, False])
def test_the_search_keeps_an_order_whose_best_start_prunes_to_an_inadmissible_model(problem, monkeypatch, fallback):
    # pyadkin has 3 modes; the best start at 3 modes is made to end inadmissible
    # (as SR785's 2-mode start did after a rounding-level change of its delay seed):
    # the order is accepted from another start; without next_admissible it is refused
    data, _, opts, _, _ = problem
    pruned = _recording_prune(monkeypatch)
    real_inadmissible = search.inadmissible
    first_three: list = []

    def inadmissible(model, d):
        if not first_three:
            first_three.extend(p.model for p in pruned if len(p.model.pole_pairs) == 3)
        return "refused by the test" if first_three and model is first_three[0] else real_inadmissible(model, d)

    monkeypatch.setattr(search, "inadmissible", inadmissible)
    if not fallback:
        monkeypatch.setattr(search, "next_admissible", lambda cand, d, o: None)
    _, steps = search.auto_order(data, 5, opts)
    assert [s.accepted for s in steps[:3]] == [True, True, True] and first_three
    if fallback:
        assert steps[3].accepted and steps[3].note == ""
    else:
        assert not steps[3].accepted and steps[3].note == "refused by the test"


def test_an_admissible_start_that_is_not_significant_gives_way_to_the_next(problem, monkeypatch):
    # order 3: the best start ends inadmissible (as above), the next admissible one is
    # made insignificant; the search goes on to the one after it
    data, _, opts, _, _ = problem
    pruned = _recording_prune(monkeypatch)
    real_inadmissible, real_improvement = search.inadmissible, search._improvement
    first_three: list = []
    tried: list = []

    def inadmissible(model, d):
        if not first_three:
            first_three.extend(p.model for p in pruned if len(p.model.pole_pairs) == 3)
        return "refused by the test" if first_three and model is first_three[0] else real_inadmissible(model, d)

    def improvement(best_score, chi2, n_par, dof, known, alpha):
        p, significant = real_improvement(best_score, chi2, n_par, dof, known, alpha)
        if first_three:  # set once order 3's best start was refused: the calls after are its alternatives'
            tried.append(chi2)
            if len(tried) == 1:
                return 1.0, False
        return p, significant

    monkeypatch.setattr(search, "inadmissible", inadmissible)
    monkeypatch.setattr(search, "_improvement", improvement)
    _, steps = search.auto_order(data, 3, opts)
    assert len(tried) >= 2  # the made-insignificant alternative, then the next
    assert steps[3].accepted and steps[3].note == "" and steps[3].chi2 == tried[1] != tried[0]


def test_options_for_a_band_default_the_delay_bound_to_ten_periods_of_its_top():
    opts = FitOptions.for_band(20_000.0, None, "log", "structured", 400, 1e-3)
    assert opts.max_delay_s == pytest.approx(10 / 20_000.0, rel=1e-15)
    assert (opts.residual, opts.method, opts.max_nfev, opts.alpha) == ("log", "structured", 400, 1e-3)
    assert FitOptions.for_band(20_000.0, 3e-5, "complex", "vectfit", 50, 0.01).max_delay_s == 3e-5
