"""The covariance of a fit's parameters, with their names (SPEC §7
``uncertainty.covariance``): the value object that :mod:`stmid.fit.uncertainty`
computes and :mod:`stmid.io.modelfile` writes and reads back. It lives below
both so that reading a model file does not need the fitting code.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from .errors import InputError

__all__ = ["ParameterCovariance", "NULL_MEANS"]

#: The reason a covariance entry is null in model.json.
NULL_MEANS = (
    "null: the parameter is not determined by the data (infinite variance on the "
    "diagonal, undefined covariance off it)"
)


def _read_only(a: NDArray[Any]) -> NDArray[Any]:
    a = np.array(a, dtype=float)
    a.setflags(write=False)
    return a


@dataclass(frozen=True)
class ParameterCovariance:
    """Covariance of a fit's parameters, with their names.

    Attributes
    ----------
    names
        Parameter names (:func:`stmid.fit.structured.parameter_names`); index
        ``k`` of ``pole_pair_k_*`` etc. is the model's sorted order (the order
        of ``model.pole_pairs`` and of the model JSON lists).
    coordinates
        What each entry measures, with its unit (``"ln|C|"``, ``"T (µs)"``,
        ``"ln(f/Hz)"``, ``"zeta"``, ``"f_ref/z"``).
    matrix
        Covariance, shape (P, P), read-only; ``inf`` on the diagonal and NaN
        elsewhere in the row/column of an undetermined parameter, 0 for a
        fixed one.
    undetermined
        Names of the parameters the data do not determine.
    fixed
        Names of the parameters that were not fitted.
    """

    names: tuple[str, ...]
    coordinates: tuple[str, ...]
    matrix: NDArray[np.float64]
    undetermined: tuple[str, ...] = ()
    fixed: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        mat = _read_only(self.matrix)
        p = len(self.names)
        if mat.shape != (p, p) or len(self.coordinates) != p:
            raise InputError(
                f"covariance of shape {mat.shape} with {p} names and {len(self.coordinates)} coordinates",
                expected="a square matrix with one name and coordinate per row",
            )
        object.__setattr__(self, "names", tuple(self.names))
        object.__setattr__(self, "coordinates", tuple(self.coordinates))
        object.__setattr__(self, "matrix", mat)
        object.__setattr__(self, "undetermined", tuple(self.undetermined))
        object.__setattr__(self, "fixed", tuple(self.fixed))

    @property
    def sd(self) -> NDArray[np.float64]:
        """Standard deviations: ``inf`` undetermined, 0 fixed."""
        return _read_only(np.sqrt(np.diag(self.matrix)))

    def correlation(self) -> NDArray[np.float64]:
        """Correlation matrix; NaN where undefined (undetermined or fixed
        parameters, on and off the diagonal)."""
        sd = np.sqrt(np.diag(self.matrix))
        ok = np.isfinite(sd) & (sd > 0)
        out = np.full(self.matrix.shape, np.nan)
        out[np.ix_(ok, ok)] = self.matrix[np.ix_(ok, ok)] / np.outer(sd[ok], sd[ok])
        return _read_only(out)

    def strongly_correlated(self, threshold: float = 0.95) -> list[tuple[str, str, float]]:
        """Pairs of parameters with ``|correlation| > threshold``, strongest
        first: ``(name_a, name_b, r)`` (parameters the data barely tell apart)."""
        r = self.correlation()
        i, j = np.triu_indices(len(self.names), k=1)
        vals = r[i, j]
        hit = np.isfinite(vals) & (np.abs(vals) > threshold)
        order = np.argsort(-np.abs(vals[hit]), kind="stable")
        return [(self.names[a], self.names[b], float(v)) for a, b, v in zip(i[hit][order], j[hit][order], vals[hit][order])]

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready ``uncertainty.covariance`` block of model.json: non-finite
        entries are null, and ``null_means`` says why."""
        mat = [[float(v) if np.isfinite(v) else None for v in row] for row in self.matrix]
        return {
            "names": list(self.names),
            "coordinates": list(self.coordinates),
            "matrix": mat,
            "undetermined": list(self.undetermined),
            "fixed": list(self.fixed),
            "null_means": NULL_MEANS,
        }

    @classmethod
    def from_dict(cls, d: Mapping[str, Any]) -> ParameterCovariance:
        """Inverse of :meth:`to_dict`: a null on the diagonal of an undetermined
        parameter becomes ``inf``, any other null NaN."""
        try:
            names = [str(v) for v in d["names"]]
            coords = [str(v) for v in d.get("coordinates", [""] * len(names))]
            undet = [str(v) for v in d.get("undetermined", [])]
            rows = d["matrix"]
            mat = np.array([[np.nan if v is None else float(v) for v in row] for row in rows], dtype=float)
        except (KeyError, TypeError, ValueError) as exc:
            raise InputError(
                f"malformed uncertainty.covariance: {exc}", expected='{"names": [...], "matrix": [[...]]}'
            ) from None
        if mat.shape != (len(names), len(names)):
            raise InputError(
                f"uncertainty.covariance matrix has shape {mat.shape} for {len(names)} names",
                expected="one row and column per name",
            )
        for n in undet:
            if n in names:
                k = names.index(n)
                mat[k, k] = np.inf
        return cls(tuple(names), tuple(coords), mat, tuple(undet), tuple(str(v) for v in d.get("fixed", [])))
