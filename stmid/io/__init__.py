"""File input and output: analyzer readers, stmid FRF CSV, atomic writes.

Files are opened only in this package (STYLE: constructors never read files).
``read_frf`` and ``write_frf`` are loaded on first use (PEP 562), so that a
light sub-module such as :mod:`.dialects` or :mod:`.atomic` can be imported
without the readers and numpy.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from .._lazy import lazy_attributes

if TYPE_CHECKING:  # pragma: no cover
    from .read import read_frf, write_frf

__getattr__, __dir__ = lazy_attributes(__name__, globals(), {"read_frf": ".read", "write_frf": ".read"})

__all__ = ["read_frf", "write_frf"]
