"""The ``columns=`` hint to suggest for a headerless export, from what the file says.

A headerless table cannot be read without a hint, and a wrong guess misreads
silently (``freq_hz mag_db phase_deg`` copied onto a ZMA file takes ohms for
dB). The suggestion is built, in this order, from

1. a ``Data: ...`` or ``Data format: ...`` line of the file's own preamble
   (ZMA: ``Data: Impedance (ohms), Phase (degrees)``; the frequency column
   it leaves out is put first);
2. a sidecar ``<stem>.par`` beside the file: its ``Data format:`` line (SR785
   / 4395A dumps: ``Freq, Real Part(), Imaginary Part()``), else its SR785
   ``View:`` and ``Unit:`` lines (``"Log Magnitude" "Phase"`` / ``"dB" "deg"``);

and otherwise the common hint sets are listed. Columns the description does
not cover become ``ignore``.
"""

from __future__ import annotations

import re
from collections.abc import Mapping, Sequence

from .columns import classify

__all__ = ["COMMON_HINTS", "hint_from_description", "hint_from_sr785_views", "headerless_advice"]

#: Hint sets listed when the file says nothing about its columns.
COMMON_HINTS: tuple[tuple[str, ...], ...] = (
    ("freq_hz", "mag_db", "phase_deg"),
    ("freq_hz", "mag_lin", "phase_deg"),
    ("freq_hz", "re", "im"),
)

_DATA_LINE = re.compile(r"^\s*data(?:\s+format)?\s*[:=]\s*(?P<fields>.+?)\s*$", re.IGNORECASE)
_QUOTED = re.compile(r'"([^"]*)"')
_VIEW = {
    ("log magnitude", "db"): "mag_db",
    ("linear magnitude", ""): "mag_lin",
    ("phase", "deg"): "phase_deg",
    ("phase", "rad"): "phase_rad",
    ("real part", ""): "re",
    ("imag part", ""): "im",
    ("imaginary part", ""): "im",
}


def _fit(names: list[str], n: int) -> list[str] | None:
    """Frequency first, padded with ``ignore`` to ``n`` columns; None when it cannot fit."""
    if not any(m.startswith("freq") for m in names):
        names = ["freq_hz", *names]
    if len(names) > n or not any(m in ("mag_db", "mag_lin", "re") for m in names):
        return None
    return names + ["ignore"] * (n - len(names))


def hint_from_description(fields: str, n: int) -> list[str] | None:
    """Hint from a comma-separated column description (``Impedance (ohms), Phase (degrees)``)."""
    names = []
    for j, field in enumerate(x.strip() for x in fields.split(",")):
        meaning = classify(j, field).meaning
        names.append("phase_deg" if meaning == "phase" and "deg" in field.lower() else meaning)
    if any(m in ("ignore", "phase") or m.endswith("_std") for m in names):
        return None
    names = [{"freq_ghz": "ignore", "freq_millihz": "ignore"}.get(m, m) for m in names]
    return _fit(names, n)


def hint_from_sr785_views(text: str, n: int) -> list[str] | None:
    """Hint from an SR785 parameter file's ``View:`` and ``Unit:`` lines."""
    views = units = None
    for line in text.splitlines():
        key, _, rest = line.partition(":")
        if key.strip().lower() == "view":
            views = [v.strip().lower() for v in _QUOTED.findall(rest)]
        elif key.strip().lower() == "unit":
            units = [u.strip().lower() for u in _QUOTED.findall(rest)]
    if not views or units is None or len(views) != len(units):
        return None
    names = []
    for v, u in zip(views, units):
        m = _VIEW.get((v, u)) or _VIEW.get((v, ""))
        if m is None:
            return None
        names.append(m)
    return _fit(names, n)


def _description(lines: Sequence[str]) -> tuple[str, str] | None:
    for line in lines:
        m = _DATA_LINE.match(line.lstrip("#*%! "))
        if m:
            return line.strip(), m["fields"]
    return None


def headerless_advice(
    n_columns: int, meta: Mapping[str, object], sidecar: tuple[str, str] | None = None
) -> str:
    """The ``expected ...`` text of the headerless-file error (module docstring).

    Parameters
    ----------
    n_columns
        Columns of the data rows.
    meta
        The table's meta (its ``preamble`` lines).
    sidecar
        ``(file name, text)`` of a ``<stem>.par`` beside the file, if there is one.
    """
    def say(source: str, hint: list[str]) -> str:
        return (f"a columns= hint with one name per column; {source} says "
                f"columns={hint!r} (CLI: --columns {' '.join(hint)})")

    preamble = [str(x) for x in meta.get("preamble", ()) or ()]  # type: ignore[union-attr]
    found = _description(preamble)
    if found is not None:
        hint = hint_from_description(found[1], n_columns)
        if hint is not None:
            return say(f"the file's line {found[0]!r}", hint)
    if sidecar is not None:
        name, text = sidecar
        found = _description(text.splitlines())
        hint = hint_from_description(found[1], n_columns) if found else None
        if hint is None:
            hint = hint_from_sr785_views(text, n_columns)
        if hint is not None:
            return say(f"the sidecar {name}", hint)
    if n_columns < 3:
        return ("a columns= hint with one name per column, but 2 columns cannot hold a frequency "
                "plus magnitude and phase or re and im")
    sets = "; ".join(" ".join(list(h) + ["ignore"] * (n_columns - 3)) for h in COMMON_HINTS)
    return (f"a columns= hint with one name per column, saying what the file holds, e.g. one of: {sets} "
            "(dB or linear magnitude, degrees or radians: check the instrument's export settings)")
