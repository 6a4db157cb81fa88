"""``model.json`` files (SPEC §7): read and write a :class:`~stmid.ResonantModel`."""

from __future__ import annotations

import json
import os
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from ..errors import InputError
from ..model import ResonantModel
from .atomic import atomic_write_text
from .files import read_text_file
from .limits import load_json

__all__ = ["read_model", "write_model", "read_json", "read_scanner"]


def read_json(path: str | os.PathLike[str], *, what: str = "JSON") -> Any:
    """Parse a JSON file; errors name the file and the 1-based line."""
    p = Path(path)
    text = read_text_file(p, what=what)
    return load_json(text, what=what, path=p)


def read_model(path: str | os.PathLike[str]) -> ResonantModel:
    """Read a ``model.json`` (SPEC §7) into a :class:`~stmid.ResonantModel`.

    Raises
    ------
    InputError
        Missing file, malformed JSON (with its line) or a document that is not
        an stmid model; the message names the file.
    """
    d = read_json(path, what="model JSON")
    if not isinstance(d, Mapping):
        raise InputError("model JSON must be an object", path=path, line=1, expected='{"stmid_model": 1, ...}')
    try:
        return ResonantModel.from_dict(d)
    except InputError as exc:
        raise InputError(exc.message, path=path, expected=exc.expected) from None


def write_model(
    model: ResonantModel,
    path: str | os.PathLike[str],
    *,
    fit: Mapping[str, Any] | None = None,
    uncertainty: Mapping[str, Any] | None = None,
) -> None:
    """Write ``model`` as ``model.json`` (SPEC §7), atomically; non-finite
    numbers in ``fit``/``uncertainty`` are written as null."""
    text = json.dumps(_finite(model.to_dict(fit=fit, uncertainty=uncertainty)), indent=2, allow_nan=False)
    atomic_write_text(path, text + "\n")


def _finite(v: Any) -> Any:
    """Replace NaN/inf floats by None, recursively (JSON has no NaN)."""
    if isinstance(v, float):
        return v if v == v and abs(v) != float("inf") else None
    if isinstance(v, Mapping):
        return {k: _finite(x) for k, x in v.items()}
    if isinstance(v, list | tuple):
        return [_finite(x) for x in v]
    return v


def read_scanner(name: str) -> tuple[ResonantModel, str]:
    """A reference scanner by name (``lyding``, ``pyadkin``, ``omicron``) or a
    ``model.json`` file; returns the model and a label for reports."""
    from ..reference import SCANNERS, scanner

    if name.lower() in SCANNERS:
        return scanner(name), name.lower()
    if name.lower().endswith(".json") or Path(name).exists():
        model = read_model(name)
        return model, model.name or Path(name).stem
    raise InputError(f"unknown scanner {name!r}", expected=" | ".join(SCANNERS) + " | a model.json file")
