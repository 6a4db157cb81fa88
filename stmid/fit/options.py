"""Settings shared by the steps of a plant fit (:func:`stmid.fit.fit_plant`)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

from ..errors import InputError
from ..validate import is_real
from .delay import default_max_delay_s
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

    @classmethod
    def for_band(
        cls, f_top_hz: float, max_delay_s: float | None, residual: ResidualKind, method: FitMethod,
        max_iterations: int, alpha: float,
    ) -> FitOptions:
        """The options of a fit whose data end at ``f_top_hz``: ``max_delay_s``
        None is :func:`~stmid.fit.delay.default_max_delay_s` of it."""
        if max_delay_s is not None and (not is_real(max_delay_s) or not 0 <= max_delay_s < float("inf")):
            raise InputError(f"max_delay_s must be a number >= 0 s (0: a model without delay), got {max_delay_s!r}")
        t_max = default_max_delay_s(float(f_top_hz)) if max_delay_s is None else float(max_delay_s)
        return cls(t_max, residual, method, int(max_iterations), float(alpha))
