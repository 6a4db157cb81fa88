"""Writers for analyzer-style exports (used for example data and simulations).

stmid's own lossless format is written by :func:`stmid.write_frf`; the dialects
here imitate what instruments write, so that example campaigns exercise the
same reading path as real exports:

``"setup-block"``
    ``---Measurement Setup---`` block of ``Key: Value`` lines, then
    ``Frequency (Hz),Magnitude (dB),Phase (deg)[,Coherence]`` (comma, dot decimal).
``"german"``
    ``#`` comment lines, then ``Frequenz (Hz);Betrag (dB);Phase (°)[;Kohärenz]``
    with semicolons and decimal commas.
``"tab-reim-khz"``
    ``!`` comment lines, then tab-separated ``Frequency (kHz)``, ``Real``,
    ``Imag`` [, ``Coherence``].
"""

from __future__ import annotations

import os
from collections.abc import Mapping
from typing import TYPE_CHECKING, Literal

from ..errors import InputError
from .atomic import atomic_write_text

if TYPE_CHECKING:  # pragma: no cover - annotations only; the CLI reads DIALECTS without numpy
    from ..frd import FrequencyResponse

__all__ = ["ExportDialect", "DIALECTS", "DIALECT_SUFFIX", "format_analyzer_text", "write_analyzer_file"]

ExportDialect = Literal["setup-block", "german", "tab-reim-khz"]
DIALECTS: tuple[ExportDialect, ...] = ("setup-block", "german", "tab-reim-khz")
#: File-name suffix each dialect's exports carry.
DIALECT_SUFFIX: dict[str, str] = {"setup-block": ".csv", "german": ".csv", "tab-reim-khz": ".txt"}


def _fmt(x: float) -> str:
    return f"{x:.10e}"


def format_analyzer_text(
    fr: FrequencyResponse, *, dialect: ExportDialect, setup: Mapping[str, object] | None = None
) -> str:
    """Text of ``fr`` in an analyzer-style ``dialect`` (see module docstring).

    ``setup`` entries become the preamble (``Key: Value`` lines or comments).
    The phase is written wrapped to (-180, 180], as analyzers do.
    """
    setup = dict(setup or {})
    coh = fr.coherence
    lines: list[str] = []
    if dialect == "setup-block":
        lines.append("---Measurement Setup" + "-" * 40)
        lines += [f"{k}: {v}" for k, v in setup.items()]
        lines.append("-" * 60)
        head = ["Frequency (Hz)", "Magnitude (dB)", "Phase (deg)"] + (["Coherence"] if coh is not None else [])
        lines.append(",".join(head))
        cols = [fr.f_hz, fr.mag_db, fr.phase_deg] + ([coh] if coh is not None else [])
        lines += [",".join(_fmt(c[k]) for c in cols) for k in range(len(fr))]
    elif dialect == "german":
        lines += [f"# {k}: {v}" for k, v in setup.items()]
        head = ["Frequenz (Hz)", "Betrag (dB)", "Phase (°)"] + (["Kohärenz"] if coh is not None else [])
        lines.append(";".join(head))
        cols = [fr.f_hz, fr.mag_db, fr.phase_deg] + ([coh] if coh is not None else [])
        lines += [";".join(_fmt(c[k]).replace(".", ",") for c in cols) for k in range(len(fr))]
    elif dialect == "tab-reim-khz":
        lines += [f"! {k}: {v}" for k, v in setup.items()]
        head = ["Frequency (kHz)", "Real", "Imag"] + (["Coherence"] if coh is not None else [])
        lines.append("\t".join(head))
        cols = [fr.f_hz / 1e3, fr.h.real, fr.h.imag] + ([coh] if coh is not None else [])
        lines += ["\t".join(_fmt(c[k]) for c in cols) for k in range(len(fr))]
    else:
        raise InputError(f"unknown analyzer dialect {dialect!r}", expected=" | ".join(DIALECTS))
    return "\n".join(lines) + "\n"


def write_analyzer_file(
    fr: FrequencyResponse,
    path: str | os.PathLike[str],
    *,
    dialect: ExportDialect,
    setup: Mapping[str, object] | None = None,
) -> None:
    """Write ``fr`` atomically in an analyzer-style dialect."""
    atomic_write_text(path, format_analyzer_text(fr, dialect=dialect, setup=setup))
