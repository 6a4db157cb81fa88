"""Type and range checks for the documents stmid reads (campaign.toml, model.json).

A schema is a :class:`Table` of named fields, each a small spec object
(:class:`Number`, :class:`Integer`, :class:`Flag`, :class:`Text`,
:class:`TextList`, :class:`Items`, or a nested :class:`Table`).
:func:`validate` checks a parsed document against it before anything uses a
value, and raises the caller's error type naming the key (``[controller] ki``,
``pole_pairs[2].hz``) and what was expected. Booleans are never numbers, a
table must be a table, numbers must be finite and inside their range, integers
must be integers. The schemas themselves live next to their readers
(:mod:`stmid.io.campaign`, :mod:`stmid.io.modelfile`), one per file format.
"""

from __future__ import annotations

import math
import os
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

from ..errors import InputError
from .limits import clip

__all__ = ["Number", "Integer", "Flag", "Text", "TextList", "Items", "Table", "validate"]


@dataclass(frozen=True)
class Number:
    """A finite real number (an integer is accepted) with ``lo <= |x| <= hi``
    when ``magnitude`` (signed values such as a DC gain or a right-half-plane
    corner), else ``lo <= x <= hi``."""

    lo: float
    hi: float
    required: bool = False
    magnitude: bool = False
    unit: str = ""

    def expected(self) -> str:
        span = f"{self.lo:g} <= |x| <= {self.hi:g}" if self.magnitude else f"{self.lo:g} <= x <= {self.hi:g}"
        return f"a finite number, {span}{' ' + self.unit if self.unit else ''}"


@dataclass(frozen=True)
class Integer:
    """An integer (not a bool, not a float) with ``lo <= n <= hi``."""

    lo: int
    hi: int
    required: bool = False
    #: the integers allowed within [lo, hi], if not all of them (a sign: -1 or 1)
    values: tuple[int, ...] = ()

    def expected(self) -> str:
        if self.values:
            return " or ".join(str(v) for v in self.values)
        return f"an integer from {self.lo} to {self.hi}"


@dataclass(frozen=True)
class Flag:
    """``true`` or ``false``."""

    required: bool = False

    def expected(self) -> str:
        return "true or false"


@dataclass(frozen=True)
class Text:
    """A string, optionally one of ``choices`` or non-empty, at most ``max_len`` characters."""

    choices: tuple[str, ...] = ()
    required: bool = False
    nonempty: bool = False
    max_len: int = 10_000

    def expected(self) -> str:
        return "one of " + ", ".join(repr(c) for c in self.choices) if self.choices else "a string"


@dataclass(frozen=True)
class TextList:
    """A list of strings (at most ``max_items``)."""

    max_items: int = 1000
    required: bool = False
    #: a string is accepted too (a comma-separated list, split by its user)
    string: bool = False

    def expected(self) -> str:
        return "a list of strings" + (" or a comma-separated string" if self.string else "")


@dataclass(frozen=True)
class Items:
    """A list of at most ``max_items`` entries, each checked by ``item``."""

    item: Any
    max_items: int
    required: bool = False

    def expected(self) -> str:
        return f"a list of at most {self.max_items} entries"


@dataclass(frozen=True)
class Table:
    """A table/object with known ``fields``; other keys refused unless ``open``."""

    fields: Mapping[str, Any] = field(default_factory=dict)
    required: bool = False
    open: bool = False
    nullable: bool = False

    def expected(self) -> str:
        return "a table" + (f" with keys {', '.join(sorted(self.fields))}" if self.fields else "")


def _show(value: Any) -> str:
    return clip(repr(value), 60)


def _kind(value: Any) -> str:
    if isinstance(value, bool):
        return "a boolean"
    if isinstance(value, Mapping):
        return "a table"
    if isinstance(value, list | tuple):
        return "a list"
    if isinstance(value, str):
        return "a string"
    return _show(value)


class _Checker:
    def __init__(self, error: type[InputError], path: str | os.PathLike[str] | None, toml: bool) -> None:
        self.error = error
        self.path = path
        self.toml = toml

    def name(self, where: str, key: str, sub: Any) -> str:
        """``[section] key`` in TOML, ``a.b`` in JSON."""
        if self.toml:
            if not where:
                return f"[{key}]" if isinstance(sub, Table) else key
            return f"{where} {key}"
        return f"{where}.{key}" if where else key

    def fail(self, where: str, spec: Any, value: Any, why: str = "") -> InputError:
        got = why or f"got {_kind(value)}"
        return self.error(f"{where} must be {spec.expected()}, {got}", path=self.path)

    def check(self, where: str, spec: Any, value: Any) -> None:
        if isinstance(spec, Table):
            self.table(where, spec, value)
        elif isinstance(spec, Number):
            self.number(where, spec, value)
        elif isinstance(spec, Integer):
            if isinstance(value, bool) or not isinstance(value, int):
                raise self.fail(where, spec, value)
            if not spec.lo <= value <= spec.hi or (spec.values and value not in spec.values):
                raise self.fail(where, spec, value, f"got {_show(value)}")
        elif isinstance(spec, Flag):
            if not isinstance(value, bool):
                raise self.fail(where, spec, value)
        elif isinstance(spec, Text):
            if not isinstance(value, str) or (spec.choices and value not in spec.choices):
                raise self.fail(where, spec, value, "" if not isinstance(value, str) else f"got {_show(value)}")
            if (spec.nonempty and not value) or len(value) > spec.max_len:
                raise self.fail(where, spec, value, "got an empty string" if not value else "got a too long string")
        elif isinstance(spec, TextList):
            if spec.string and isinstance(value, str):
                return
            if not isinstance(value, list) or len(value) > spec.max_items or not all(isinstance(v, str) for v in value):
                raise self.fail(where, spec, value)
        elif isinstance(spec, Items):
            if not isinstance(value, list):
                raise self.fail(where, spec, value)
            if len(value) > spec.max_items:
                raise self.fail(where, spec, value, f"got {len(value)}")
            for i, v in enumerate(value):
                self.check(f"{where}[{i}]", spec.item, v)
        else:  # pragma: no cover - a schema bug, not bad input
            raise TypeError(f"unknown schema entry {spec!r}")

    def number(self, where: str, spec: Number, value: Any) -> None:
        if isinstance(value, bool) or not isinstance(value, int | float):
            raise self.fail(where, spec, value)
        try:
            x = float(value)
        except OverflowError:
            raise self.fail(where, spec, value, "got an integer too large for a float") from None
        if not math.isfinite(x):
            raise self.fail(where, spec, value, f"got {_show(value)}")
        v = abs(x) if spec.magnitude else x
        if not spec.lo <= v <= spec.hi:
            raise self.fail(where, spec, value, f"got {_show(value)}")

    def table(self, where: str, spec: Table, value: Any) -> None:
        if value is None and spec.nullable:
            return
        if not isinstance(value, Mapping):
            raise self.fail(where or "the document", spec, value)
        if not spec.open:
            extra = sorted(str(k) for k in value if k not in spec.fields)
            if extra:
                at = where or "top level"
                raise self.error(
                    f"unknown key(s) {clip(', '.join(extra), 120)} at {at}",
                    path=self.path, expected=", ".join(sorted(spec.fields)),
                )
        for key, sub in spec.fields.items():
            name = self.name(where, key, sub)
            if key not in value:
                if getattr(sub, "required", False):
                    raise self.error(f"missing key {name}", path=self.path, expected=sub.expected())
                continue
            self.check(name, sub, value[key])


def validate(
    doc: Any,
    schema: Table,
    *,
    path: str | os.PathLike[str] | None,
    error: type[InputError] = InputError,
    toml: bool = False,
) -> None:
    """Check ``doc`` against ``schema``; the first violation is ``error`` naming the key.

    Keys are written ``[section] key`` with ``toml=True`` and ``a.b`` / ``a[i]``
    otherwise (JSON documents).
    """
    _Checker(error, path, toml).check("", schema, doc)
