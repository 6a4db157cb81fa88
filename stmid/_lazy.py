"""Lazy public names for a package (PEP 562 module ``__getattr__``).

A package that re-exports names from heavy sub-modules lists them in a
mapping ``name -> relative module`` and installs the two functions returned
here; the sub-module is imported the first time the name is looked up, and
the value is then stored in the package's namespace so that later look-ups
are ordinary attribute reads (STYLE rule 11: importing is cheap).
"""

from __future__ import annotations

import importlib
from collections.abc import Callable, Mapping
from typing import Any

__all__ = ["lazy_attributes"]


def lazy_attributes(
    package: str, namespace: dict[str, Any], where: Mapping[str, str]
) -> tuple[Callable[[str], Any], Callable[[], list[str]]]:
    """Return ``(__getattr__, __dir__)`` for ``package``.

    Parameters
    ----------
    package
        The package's ``__name__`` (relative module names are resolved against it).
    namespace
        The package's ``globals()``; a resolved name is cached there.
    where
        Public name -> the relative module that defines it, e.g. ``{"read_frf": ".read"}``.
    """

    def __getattr__(name: str) -> Any:
        module = where.get(name)
        if module is None:
            raise AttributeError(f"module {package!r} has no attribute {name!r}")
        value = getattr(importlib.import_module(module, package), name)
        namespace[name] = value
        return value

    def __dir__() -> list[str]:
        return sorted(set(namespace) | set(where))

    return __getattr__, __dir__
