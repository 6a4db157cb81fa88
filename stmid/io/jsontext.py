"""JSON text that is always valid JSON: no bare ``NaN``/``Infinity`` (RFC 8259).

A value that is not a finite number is written as ``null`` and a sibling key
``<key>_null_reason`` says why (``"not a finite number (nan)"``), so a reader
sees that the value is missing, not zero, and that stmid knew it.
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping
from typing import Any

import numpy as np

__all__ = ["json_text", "finite_or_null", "json_finite"]


def _reason(value: float) -> str:
    return f"not a finite number ({value!r})"


def finite_or_null(doc: Any, *, reasons: bool = True) -> Any:
    """``doc`` with every non-finite float replaced by None (recursively;
    numpy scalars and arrays become Python numbers and lists); with
    ``reasons``, in a mapping ``key`` gets a sibling ``key_null_reason``."""
    if isinstance(doc, np.generic):
        doc = doc.item()
    if isinstance(doc, float):
        return doc if math.isfinite(doc) else None
    if isinstance(doc, Mapping):
        out: dict[str, Any] = {}
        for k, v in doc.items():
            item = v.item() if isinstance(v, np.generic) else v
            out[k] = finite_or_null(item, reasons=reasons)
            if reasons and isinstance(item, float) and not math.isfinite(item):
                out[f"{k}_null_reason"] = _reason(item)
        return out
    if isinstance(doc, list | tuple):
        return [finite_or_null(v, reasons=reasons) for v in doc]
    if isinstance(doc, np.ndarray):
        return finite_or_null(doc.tolist(), reasons=reasons)
    return doc


def json_finite(doc: Any) -> Any:
    """``doc`` with every non-finite float replaced by None, no reason keys
    (model.json says once, in ``null_means``, what a null means)."""
    return finite_or_null(doc, reasons=False)


def json_text(doc: Any, *, indent: int | None = 2) -> str:
    """``doc`` as JSON text ending in a newline, never with a bare NaN."""
    return json.dumps(finite_or_null(doc), indent=indent, allow_nan=False) + "\n"
