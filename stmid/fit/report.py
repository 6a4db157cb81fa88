"""The texts of a plant fit: ``model.json`` (SPEC §7), ``report.md``
(parameter table, figures, warnings) and the console report.

:func:`model_json_text`, :func:`format_report_md` and :func:`report_text`
build text only; ``stmid fit`` (:mod:`stmid.cli.fit`) writes the files, with
``fit.png`` from :func:`stmid.plot.fit.plot_fit`, through one atomic output
directory.
"""

from __future__ import annotations

import json
import math
from collections.abc import Sequence

from ..numfmt import format_value
from ..units import DB_PER_NEPER
from .advice import figures_text, summary_warnings, variance_kind, variance_statement
from .result import FitResult

__all__ = ["format_report_md", "report_text", "model_json_text", "STRONG_CORRELATION"]

#: Parameter correlations above this magnitude are listed in report.md.
STRONG_CORRELATION = 0.95
_MAX_CORRELATIONS = 6


def model_json_text(result: FitResult) -> str:
    """``model.json`` text: :meth:`FitResult.to_dict` (non-finite numbers as
    null), indented."""
    return json.dumps(result.to_dict(), indent=2, allow_nan=False) + "\n"


def report_text(result: FitResult) -> str:
    """Plain-text report (what ``stmid fit`` prints): the parameter table
    (Tables 3.1/3.2 layout), fit figures, where the variances came from,
    notes, and each warning once with what to try next."""
    band, rms, chi = figures_text(result)
    lines = [
        result.model.format_table(uncertainty=result.uncertainty, at_bound=result.at_bound),
        "",
        f"method {result.method}, {result.modes} mode(s), residual {result.residual}, "
        f"{'converged' if result.converged else 'NOT CONVERGED'} after {result.iterations} iterations",
        f"band {band}, {result.fit['n_points']} points; rms {rms}; chi2/dof {chi}",
        f"variances: {variance_statement(result)}",
    ]
    lines += [f"note: {n}" for n in result.notes]
    for w, advice in summary_warnings(result):
        lines.append(f"warning: {w}")
        if advice:
            lines.append(f"  try: {advice}")
    return "\n".join(lines)


def format_report_md(
    result: FitResult,
    *,
    source: str = "",
    figure: str = "fit.png",
    inputs: Sequence[str] = (),
    input_warnings: Sequence[str] = (),
) -> str:
    """Markdown report: source, fit band and figures, where the variances came
    from, the parameter table in the layout of the seed's Tables 3.1/3.2
    (value ± standard deviation, parameters on a bound flagged), the order
    search, notes, each warning once with what to try next, and the figure.
    ``inputs`` are lines on the data before the fit (``stmid fit`` on a
    campaign: the division's grid, variances, G1/G2 agreement and the K1/K2
    check), listed under "Data"; ``input_warnings`` lead the warnings.

    The order-search column is ``chi2`` with measured variances, ``chi2
    (estimated noise)`` with variances estimated from the data (its p-values
    rest on that estimate), and ``RSS`` without p-values when there are no
    variances (:func:`stmid.fit.advice.variance_kind`).
    """
    fig = result.fit
    kind = variance_kind(result)
    band, rms, chi = figures_text(result)
    lines = [f"# Plant fit{': ' + source if source else ''}", ""]
    lines += [
        f"* method: {result.method} ({result.residual} residuals), {result.modes} mode(s)",
        f"* converged: {'yes' if result.converged else '**NO**'} ({result.iterations} iterations)",
        f"* band: {band}, {fig['n_points']} points ({int((~result.keep).sum())} of {len(result.full)} excluded)",
        f"* variances: {variance_statement(result)}",
        f"* residual: rms {rms}; chi2/dof {chi}",
    ]
    if result.noise_rms is not None:
        lines.append(
            f"* estimated noise: {format_value(DB_PER_NEPER * result.noise_rms, 'dB', digits=2)} / "
            f"{format_value(math.degrees(result.noise_rms), 'deg', digits=2)} rms per component"
        )
    lines += [
        f"* DC gain sign: {'negative' if result.model.dc_gain < 0 else 'positive'} (kept in model.json)",
        "",
    ]
    if inputs:
        lines += ["## Data", ""] + [f"* {x}" for x in inputs] + [""]
    lines += [
        "## Parameters",
        "",
        "```",
        result.model.format_table(uncertainty=result.uncertainty, at_bound=result.at_bound),
        "```",
        "",
    ]
    if result.uncertainty is not None:
        lines += [_uncertainty_legend(result), ""]
    if result.covariance is not None:
        strong = result.covariance.strongly_correlated(STRONG_CORRELATION)
        if strong:
            pairs = ", ".join(f"{a} / {b} {r:+.3f}" for a, b, r in strong[:_MAX_CORRELATIONS])
            more = f" (and {len(strong) - _MAX_CORRELATIONS} more)" if len(strong) > _MAX_CORRELATIONS else ""
            lines += [f"Correlations above {STRONG_CORRELATION} in magnitude: {pairs}{more}.", ""]
    lines += _order_table(result, kind)
    if result.notes:
        lines += ["## Notes", ""] + [f"* {n}" for n in result.notes] + [""]
    lines += ["## Warnings", ""]
    found = [(w, "") for w in input_warnings] + summary_warnings(result)
    for w, advice in found:
        lines.append(f"* {w}")
        if advice:
            lines.append(f"  * try: {advice}")
    if not found:
        lines.append("none")
    lines += ["", "## Figure", "", f"![data, model and residuals]({figure})", ""]
    return "\n".join(lines)


def _uncertainty_legend(result: FitResult) -> str:
    """What the ± values and the flags in the table mean."""
    text = "± is one standard deviation (linearised, from the Jacobian at the optimum)"
    if variance_kind(result) == "none":
        text += ", scaled by RSS/dof"
    flags = []
    if result.at_bound:
        flags.append('"(on bound)": the optimiser stopped on the parameter\'s bound, so no error bar applies')
    if result.covariance is not None and result.covariance.undetermined:
        flags.append('"(undetermined)": the data do not determine it (infinite standard deviation)')
    if result.covariance is not None and result.covariance.fixed:
        flags.append('"(fixed)": not fitted')
    return text + (". " + "; ".join(flags) + "." if flags else ".")


def _order_table(result: FitResult, kind: str) -> list[str]:
    """The order-search section (see :func:`format_report_md`)."""
    if not result.order_steps:
        return []
    with_p = kind != "none"
    stat = {"measured": "chi2", "estimated": "chi2 (estimated noise)", "none": "RSS"}[kind]
    head = ["modes", "parameters", stat, "dof"] + (["p-value"] if with_p else []) + ["accepted"]
    lines = ["## Order search", ""]
    if kind == "estimated":
        lines += [f"chi2 and p-values rest on the noise estimated from the data ({result.variance_source}).", ""]
    elif kind == "none":
        lines += ["No variances: the residual sum of squares (RSS) is not a chi-square, so no p-values.", ""]
    lines += ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for s in result.order_steps:
        if s.chi2 == float("inf"):
            cells = [str(s.modes), "-", f"no seed with {s.modes} in-band pole pairs", "-"] + (["-"] if with_p else []) + ["no"]
        else:
            cells = [str(s.modes), str(s.n_params), f"{s.chi2:.6g}", str(s.dof)]
            if with_p:
                cells.append("-" if s.p_value is None else f"{s.p_value:.3g}")
            # a significant improvement refused for admissibility says why (an order
            # with the lowest chi2 marked "no" and nothing else would leave a reader guessing)
            cells.append("yes" if s.accepted else (f"no: {s.note}" if s.note else "no"))
        lines.append("| " + " | ".join(cells) + " |")
    lines.append("")
    return lines
