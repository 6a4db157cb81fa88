"""Outputs of a plant fit: ``model.json`` (SPEC §7), ``fit.png`` and
``report.md`` (parameter table, figures, warnings).

:func:`format_report_md` builds the Markdown text; :func:`write_fit_outputs`
writes the three files into a directory, each atomically
(:mod:`stmid.io.atomic`), so a failure leaves no half-written file.
"""

from __future__ import annotations

import json
import os
from pathlib import Path

from .result import FitResult

__all__ = ["format_report_md", "write_fit_outputs", "model_json_text"]


def model_json_text(result: FitResult) -> str:
    """``model.json`` text: :meth:`FitResult.to_dict`, indented, sorted lists."""
    return json.dumps(result.to_dict(), indent=2, allow_nan=False) + "\n"


def format_report_md(result: FitResult, *, source: str = "", figure: str = "fit.png") -> str:
    """Markdown report: source, fit band and figures, the parameter table in
    the layout of the seed's Tables 3.1/3.2 (value ± standard deviation),
    the order search, notes and warnings, and the figure."""
    fig = result.fit
    chi = "n/a (no variances)" if fig["chi2_per_dof"] is None else f"{fig['chi2_per_dof']:.3f}"
    lines = [f"# Plant fit{': ' + source if source else ''}", ""]
    lines += [
        f"* method: {result.method} ({result.residual} residuals), {result.modes} mode(s)",
        f"* converged: {'yes' if result.converged else '**NO**'} ({result.iterations} iterations)",
        f"* band: {fig['f_min_hz']:.6g}-{fig['f_max_hz']:.6g} Hz, {fig['n_points']} points"
        f" ({int((~result.keep).sum())} of {len(result.full)} excluded)",
        f"* residual: rms {fig['rms_db']:.3g} dB, {fig['rms_deg']:.3g} deg; chi2/dof {chi}",
        f"* DC gain sign: {'negative' if result.model.dc_gain < 0 else 'positive'} (kept in model.json)",
        "",
        "## Parameters",
        "",
        "```",
        result.model.format_table(uncertainty=result.uncertainty),
        "```",
        "",
    ]
    if result.order_steps:
        lines += ["## Order search", "", "| modes | parameters | chi2 | dof | p-value | accepted |", "|---|---|---|---|---|---|"]
        for s in result.order_steps:
            if s.chi2 == float("inf"):
                lines.append(f"| {s.modes} | - | no seed with {s.modes} in-band pole pairs | - | - | no |")
                continue
            p = "-" if s.p_value is None else f"{s.p_value:.3g}"
            lines.append(f"| {s.modes} | {s.n_params} | {s.chi2:.6g} | {s.dof} | {p} | {'yes' if s.accepted else 'no'} |")
        lines.append("")
    if result.notes:
        lines += ["## Notes", ""] + [f"* {n}" for n in result.notes] + [""]
    lines += ["## Warnings", ""]
    lines += [f"* {w}" for w in result.warnings] if result.warnings else ["none"]
    lines += ["", "## Figure", "", f"![data, model and residuals]({figure})", ""]
    return "\n".join(lines)


def write_fit_outputs(
    result: FitResult, out_dir: str | os.PathLike[str], *, source: str = "", title: str = ""
) -> list[Path]:
    """Write ``model.json``, ``fit.png`` and ``report.md`` into ``out_dir``.

    Each file is written atomically; returns the three paths.
    """
    from ..io.atomic import atomic_path, atomic_write_text
    from ..plot.figure import save_figure
    from ..plot.fit import plot_fit

    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    paths = [out / "model.json", out / "fit.png", out / "report.md"]
    json_text = model_json_text(result)
    fig = plot_fit(result, title=title)
    with atomic_path(paths[1]) as tmp:
        save_figure(fig, tmp, dpi=110, format="png")
    atomic_write_text(paths[0], json_text)
    atomic_write_text(paths[2], format_report_md(result, source=source))
    return paths
