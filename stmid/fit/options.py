"""Settings shared by the steps of a plant fit (:func:`stmid.fit.fit_plant`)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

from .structured import ResidualKind

__all__ = ["FitMethod", "FitOptions"]

FitMethod = Literal["structured", "vectfit"]


@dataclass(frozen=True)
class FitOptions:
    """What every step of the fit needs to know.

    Attributes
    ----------
    max_delay_s
        Upper bound of the delay.
    residual
        Residual kind of the final refinement (``"log"`` / ``"complex"``).
    method
        ``"structured"`` (refined) or ``"vectfit"`` (seed only).
    max_nfev
        Function-evaluation budget of each structured refinement.
    alpha
        Significance level for adding a mode and for keeping a doubtful factor.
    tol
        ``xtol``, ``ftol`` and ``gtol`` of each structured refinement.
    """

    max_delay_s: float
    residual: ResidualKind
    method: FitMethod
    max_nfev: int
    alpha: float
    tol: float = 1e-10
