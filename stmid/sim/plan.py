"""Swept-sine experiment plans (TOML) and their validation.

A plan is a list of frequency bands; each band has its own spacing, number of
points, injection amplitudes (``amplitude_r`` in nepers on the log set-point,
``amplitude_u`` in volts on the command), measured periods per average and
settling. ``averages`` is one number for the whole plan, so that every point
of the written campaign has the same number of averages (the campaign's
``[experiment] averages`` turns coherence into variance). See
``docs/simulate_plan.md`` for the file format.

Bands may overlap (e.g. a dense, low-amplitude band across a resonance inside
a broad band); the union of their points is measured in ascending frequency,
and two points landing on the same frequency are refused.
"""

from __future__ import annotations

import math
import os
import re
from dataclasses import dataclass, field
from typing import Any, Literal

import numpy as np
from numpy.typing import NDArray

from ..errors import InputError
from ..io.files import parse_toml, read_text_file

__all__ = ["Spacing", "Band", "SweepPlan", "parse_plan", "read_plan", "plan_to_toml"]

Spacing = Literal["log", "lin"]

_BAND_KEYS = {
    "f_start_hz": float,
    "f_stop_hz": float,
    "points": int,
    "spacing": str,
    "amplitude_r": float,
    "amplitude_u": float,
    "periods": int,
    "settle_periods": float,
    "settle_min_s": float,
    "label": str,
}
_BAND_DEFAULTABLE = {"spacing", "periods", "settle_periods", "settle_min_s", "amplitude_r", "amplitude_u"}
_TOP_KEYS = {"averages", "name", "defaults", "band"}


@dataclass(frozen=True)
class Band:
    """One band of a swept-sine plan.

    Parameters
    ----------
    f_start_hz, f_stop_hz
        Band edges (Hz), ``0 < f_start <= f_stop``; equal edges need ``points = 1``.
    points
        Number of frequencies in the band (>= 1).
    spacing
        ``"log"`` or ``"lin"``.
    amplitude_r
        Sine amplitude injected on the log set-point while sweeping r (nepers, > 0).
    amplitude_u
        Sine amplitude injected on the command while sweeping u (V, > 0).
    periods
        Whole periods per average (lock-in window), >= 1. Raised where needed
        so a whole number of periods fits a whole number of samples with the
        frequency moved by at most 0.1 % (see :func:`~.sweep.build_jobs`).
    settle_periods
        Periods waited after switching to a point before measuring (>= 0).
    settle_min_s
        Lower bound of the settling time (s), e.g. a few decay times of a
        lightly damped mode (>= 0).
    label
        Free text naming the band in messages.
    """

    f_start_hz: float
    f_stop_hz: float
    points: int
    amplitude_r: float
    amplitude_u: float
    spacing: Spacing = "log"
    periods: int = 10
    settle_periods: float = 10.0
    settle_min_s: float = 0.02
    label: str = ""

    def __post_init__(self) -> None:
        name = f"band {self.label!r}" if self.label else "band"
        for key in ("f_start_hz", "f_stop_hz", "amplitude_r", "amplitude_u"):
            v = getattr(self, key)
            if not (isinstance(v, (int, float)) and math.isfinite(v) and v > 0):
                raise InputError(f"{name}: {key} must be a finite number > 0, got {v!r}")
        for key in ("settle_periods", "settle_min_s"):
            v = getattr(self, key)
            if not (isinstance(v, (int, float)) and math.isfinite(v) and v >= 0):
                raise InputError(f"{name}: {key} must be a finite number >= 0, got {v!r}")
        for key in ("points", "periods"):
            v = getattr(self, key)
            if isinstance(v, bool) or not isinstance(v, int) or v < 1:
                raise InputError(f"{name}: {key} must be an integer >= 1, got {v!r}")
        if self.spacing not in ("log", "lin"):
            raise InputError(f"{name}: spacing must be 'log' or 'lin', got {self.spacing!r}")
        if self.f_stop_hz < self.f_start_hz:
            raise InputError(f"{name}: f_stop_hz {self.f_stop_hz:g} is below f_start_hz {self.f_start_hz:g}")
        if self.points == 1 and self.f_stop_hz != self.f_start_hz:
            raise InputError(f"{name}: one point needs f_start_hz = f_stop_hz")
        if self.points > 1 and self.f_stop_hz == self.f_start_hz:
            raise InputError(f"{name}: {self.points} points need f_stop_hz > f_start_hz")

    def frequencies_hz(self) -> NDArray[np.float64]:
        """The band's nominal frequencies (Hz), ascending, shape (points,)."""
        if self.points == 1:
            return np.array([float(self.f_start_hz)])
        if self.spacing == "log":
            return np.geomspace(self.f_start_hz, self.f_stop_hz, self.points)
        return np.linspace(self.f_start_hz, self.f_stop_hz, self.points)


@dataclass(frozen=True)
class SweepPlan:
    """A swept-sine experiment: ``bands`` and ``averages`` per point (>= 2).

    The same plan is run twice, injecting at r and then at u (SPEC §2).
    """

    bands: tuple[Band, ...]
    averages: int = 8
    name: str = ""
    source: str | None = field(default=None, compare=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "bands", tuple(self.bands))
        if not self.bands:
            raise InputError("plan has no bands", path=self.source, expected="at least one [[band]]")
        a = self.averages
        if isinstance(a, bool) or not isinstance(a, int) or a < 2:
            raise InputError(
                f"averages must be an integer >= 2 (variance and coherence need two), got {a!r}",
                path=self.source,
            )


def _line_of(text: str, key: str, band_index: int | None) -> int | None:
    """1-based line of ``key`` (in the ``band_index``-th [[band]] table, or at top level)."""
    lines = text.splitlines()
    start, stop = 0, len(lines)
    if band_index is not None:
        heads = [i for i, ln in enumerate(lines) if re.match(r"\s*\[\[\s*band\s*\]\]", ln)]
        if band_index >= len(heads):
            return None
        start = heads[band_index]
        stop = heads[band_index + 1] if band_index + 1 < len(heads) else len(lines)
        later = [i for i, ln in enumerate(lines) if i > start and re.match(r"\s*\[", ln)]
        if later:
            stop = min(stop, later[0])
        if key == "":
            return start + 1
    else:
        first = [i for i, ln in enumerate(lines) if re.match(r"\s*\[", ln)]
        stop = first[0] if first else len(lines)
    pat = re.compile(rf"\s*{re.escape(key)}\s*=")
    for i in range(start, stop):
        if pat.match(lines[i]):
            return i + 1
    return start + 1 if band_index is not None else None


def _defaults_line(text: str, key: str) -> int | None:
    lines = text.splitlines()
    inside = False
    for i, ln in enumerate(lines):
        if re.match(r"\s*\[", ln):
            inside = bool(re.match(r"\s*\[\s*defaults\s*\]", ln))
            continue
        if inside and re.match(rf"\s*{re.escape(key)}\s*=", ln):
            return i + 1
    return None


def _typed(value: Any, kind: type, key: str, path: str | None, line: int | None) -> Any:
    if kind is float:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise InputError(f"{key} must be a number, got {value!r}", path=path, line=line)
        return float(value)
    if kind is int:
        if isinstance(value, bool) or not isinstance(value, int):
            raise InputError(f"{key} must be an integer, got {value!r}", path=path, line=line)
        return value
    if not isinstance(value, str):
        raise InputError(f"{key} must be a string, got {value!r}", path=path, line=line)
    return value


def parse_plan(text: str, *, path: str | os.PathLike[str] | None = None) -> SweepPlan:
    """Parse the TOML text of a swept-sine plan.

    Parameters
    ----------
    text
        TOML document (format in ``docs/simulate_plan.md``).
    path
        File name used in error messages.

    Raises
    ------
    InputError
        Malformed TOML (with its line), unknown keys, wrong types or values
        out of range (naming the band and the line of the key).
    """
    src = None if path is None else os.fspath(path)
    doc = parse_toml(text, path=src, prefix="malformed TOML")
    extra = set(doc) - _TOP_KEYS
    if extra:
        k = sorted(extra)[0]
        raise InputError(
            f"unknown key {k!r} in plan", path=src, line=_line_of(text, k, None),
            expected=", ".join(sorted(_TOP_KEYS)),
        )
    defaults = doc.get("defaults", {})
    if not isinstance(defaults, dict):
        raise InputError("[defaults] must be a table", path=src)
    for k, v in defaults.items():
        if k not in _BAND_DEFAULTABLE:
            raise InputError(
                f"unknown key {k!r} in [defaults]", path=src, line=_defaults_line(text, k),
                expected=", ".join(sorted(_BAND_DEFAULTABLE)),
            )
        defaults[k] = _typed(v, _BAND_KEYS[k], k, src, _defaults_line(text, k))
    raw_bands = doc.get("band")
    if not isinstance(raw_bands, list) or not raw_bands:
        raise InputError("plan has no [[band]] tables", path=src, expected="at least one [[band]]")
    bands = []
    for i, raw in enumerate(raw_bands):
        where = f"[[band]] #{i + 1}"
        for k in raw:
            if k not in _BAND_KEYS:
                raise InputError(
                    f"{where}: unknown key {k!r}", path=src, line=_line_of(text, k, i),
                    expected=", ".join(sorted(_BAND_KEYS)),
                )
        merged = {**defaults, **{k: _typed(v, _BAND_KEYS[k], k, src, _line_of(text, k, i)) for k, v in raw.items()}}
        missing = [k for k in ("f_start_hz", "f_stop_hz", "points", "amplitude_r", "amplitude_u") if k not in merged]
        if missing:
            raise InputError(f"{where}: missing {', '.join(missing)}", path=src, line=_line_of(text, "", i))
        merged.setdefault("label", f"#{i + 1}")
        try:
            bands.append(Band(**merged))
        except InputError as exc:
            found = [(exc.message.find(k), k) for k in _BAND_KEYS if k in exc.message]
            key = min(found)[1] if found else ""
            raise InputError(f"{where}: {exc.message}", path=src, line=_line_of(text, key, i)) from None
    averages = doc.get("averages", 8)
    name = doc.get("name", "")
    if not isinstance(name, str):
        raise InputError("name must be a string", path=src, line=_line_of(text, "name", None))
    if isinstance(averages, bool) or not isinstance(averages, int) or averages < 2:
        raise InputError(
            f"averages must be an integer >= 2, got {averages!r}", path=src, line=_line_of(text, "averages", None)
        )
    return SweepPlan(tuple(bands), averages, name, source=src)


def read_plan(path: str | os.PathLike[str]) -> SweepPlan:
    """Read and parse a swept-sine plan TOML file (:func:`parse_plan`; errors name ``path``)."""
    return parse_plan(read_text_file(path, what="plan file", encoding="utf-8-sig"), path=path)


def plan_to_toml(plan: SweepPlan) -> str:
    """TOML text of ``plan`` that :func:`parse_plan` reads back unchanged."""
    out = [f"# stmid swept-sine plan{(': ' + plan.name) if plan.name else ''}"]
    if plan.name:
        out.append(f'name = "{plan.name}"')
    out.append(f"averages = {plan.averages}")
    for b in plan.bands:
        out += [
            "",
            "[[band]]",
            f'label = "{b.label}"',
            f"f_start_hz = {b.f_start_hz!r}",
            f"f_stop_hz = {b.f_stop_hz!r}",
            f"points = {b.points}",
            f'spacing = "{b.spacing}"',
            f"amplitude_r = {b.amplitude_r!r}",
            f"amplitude_u = {b.amplitude_u!r}",
            f"periods = {b.periods}",
            f"settle_periods = {b.settle_periods!r}",
            f"settle_min_s = {b.settle_min_s!r}",
        ]
    return "\n".join(out) + "\n"
