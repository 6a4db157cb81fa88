"""``model.json`` files (SPEC §7): read and write a :class:`~stmid.ResonantModel`."""

from __future__ import annotations

import json
import math
import os
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from ..covariance import ParameterCovariance
from ..errors import InputError
from ..model import MODEL_SCHEMA_VERSION, ResonantModel
from .atomic import atomic_write_text
from .files import as_path, read_text_file
from .jsontext import json_finite
from .limits import clip, load_json
from .schema import Integer, Items, Number, Table, Text, validate

__all__ = ["read_model", "read_model_covariance", "write_model", "read_json", "read_scanner", "SCHEMA"]


def read_json(path: str | os.PathLike[str], *, what: str = "JSON") -> Any:
    """Parse a JSON file; errors name the file and the 1-based line."""
    p = as_path(path, "JSON")
    text = read_text_file(p, what=what, encoding="utf-8-sig")  # a BOM, as Windows editors write it
    return load_json(text, what=what, path=p)


#: Physical ranges of a model (Hz, linear gain, damping ratio, pairs per list).
#: With k integrators C is the gain of s^k G, in (rad/s)^k: the SR785 servo's
#: type-2 loop has 2.6e8, four integrators at a 100 kHz crossover ~1e23.
F_MIN_HZ, F_MAX_HZ = 1e-6, 1e12
DC_GAIN_MIN, DC_GAIN_MAX = 1e-30, 1e30
DAMPING_MIN, DAMPING_MAX = -1.0, 10.0
MAX_PAIRS = 50
#: Largest accepted difference between dc_gain_db and 20 log10 |dc_gain| (dB).
DC_GAIN_DB_TOL = 0.01

_CORNER = Number(F_MIN_HZ, F_MAX_HZ, magnitude=True, unit="Hz")  # signed: negative is right-half-plane
_PAIR = Table(
    {"hz": Number(F_MIN_HZ, F_MAX_HZ, required=True, unit="Hz"),
     "damping": Number(DAMPING_MIN, DAMPING_MAX, required=True)},
    open=True,
)

#: The one schema of ``model.json`` (SPEC §7), checked before any value is used;
#: extra keys are allowed (SPEC §7), ``integrators`` is the count of poles at the origin.
SCHEMA = Table(
    {
        "stmid_model": Integer(MODEL_SCHEMA_VERSION, MODEL_SCHEMA_VERSION, required=True),
        "form": Text(choices=("resonant",), required=True),
        "name": Text(max_len=1000),
        "dc_gain": Number(DC_GAIN_MIN, DC_GAIN_MAX, required=True, magnitude=True),
        "dc_gain_db": Number(20 * math.log10(DC_GAIN_MIN), 20 * math.log10(DC_GAIN_MAX), unit="dB"),
        "delay_s": Number(0.0, 1.0, required=True, unit="s"),
        "real_poles_hz": Items(_CORNER, 2 * MAX_PAIRS, required=True),
        "real_zeros_hz": Items(_CORNER, 2 * MAX_PAIRS, required=True),
        "pole_pairs": Items(_PAIR, MAX_PAIRS, required=True),
        "zero_pairs": Items(_PAIR, MAX_PAIRS, required=True),
        "integrators": Integer(0, 4),
        "fit": Table(open=True, nullable=True),
        "uncertainty": Table(open=True, nullable=True),
    },
    open=True,
)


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
    version = d.get("stmid_model")
    if isinstance(version, bool) or version != MODEL_SCHEMA_VERSION:
        raise InputError(f"not an stmid model (stmid_model = {clip(repr(version), 60)})", path=path,
                         expected=f"stmid_model = {MODEL_SCHEMA_VERSION}")
    validate(d, SCHEMA, path=path)
    if "dc_gain_db" in d and abs(d["dc_gain_db"] - 20.0 * math.log10(abs(d["dc_gain"]))) > DC_GAIN_DB_TOL:
        raise InputError(
            f"dc_gain_db = {d['dc_gain_db']!r} disagrees with dc_gain = {d['dc_gain']!r} "
            f"(20 log10 |dc_gain| = {20.0 * math.log10(abs(d['dc_gain'])):.6g} dB)",
            path=path, expected="dc_gain_db = 20 log10 |dc_gain|, or no dc_gain_db",
        )
    try:
        return ResonantModel.from_dict(d)
    except InputError as exc:
        raise InputError(exc.message, path=path, expected=exc.expected) from None


def read_model_covariance(path: str | os.PathLike[str]) -> ParameterCovariance | None:
    """The ``uncertainty.covariance`` block of a ``model.json`` as a
    :class:`~stmid.covariance.ParameterCovariance`, or None when the file
    has none (older files, vector fits). ``null`` entries come back as ``inf``
    on the diagonal of an undetermined parameter and NaN elsewhere.

    Raises
    ------
    InputError
        Missing or malformed file, or a malformed covariance block; the
        message names the file.
    """
    d = read_json(path, what="model JSON")
    unc = d.get("uncertainty") if isinstance(d, Mapping) else None
    block = unc.get("covariance") if isinstance(unc, Mapping) else None
    if block is None:
        return None
    if not isinstance(block, Mapping):
        raise InputError("uncertainty.covariance must be an object", path=path, expected='{"names": [...], "matrix": [[...]]}')
    try:
        return ParameterCovariance.from_dict(block)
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
    numbers in ``fit``/``uncertainty`` are written as null.

    Raises
    ------
    InputError
        A model outside what :func:`read_model` accepts (:data:`SCHEMA`: a delay
        over 1 s, a gain beyond 1e+-12, a corner below 1e-6 Hz...), naming the
        value; nothing is written (a file stmid writes reads back)."""
    d = json_finite(model.to_dict(fit=fit, uncertainty=uncertainty))
    try:
        validate(d, SCHEMA, path=None)
    except InputError as exc:
        raise InputError(f"cannot write this model as model.json: {exc.message}", path=path,
                         expected=exc.expected) from None
    text = json.dumps(d, indent=2, allow_nan=False)
    atomic_write_text(path, text + "\n")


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
