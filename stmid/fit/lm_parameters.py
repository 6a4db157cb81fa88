"""The numeric parameters of the bounded Levenberg-Marquardt method.

One job: the constants that :mod:`stmid.fit.bounded_lm` (the method, with
numpy) and :mod:`stmid.fit.sf_kernel` (the same method, compiled) share, in
a file of their own. It is part of the compiled structured fit's cache key
(:data:`stmid.fit.sf_native.SOURCES`); ``bounded_lm.py`` is not (its code is
not what is compiled), so editing it leaves the shipped IR current.
"""

from __future__ import annotations

__all__ = ["INITIAL_DAMPING", "NOT_FINITE_AT_START", "ON_BOUND_RTOL", "TO_BOUND"]

#: Largest fraction of the distance to a bound one step may cover.
TO_BOUND = 0.995
#: Initial damping, relative to the scaled Jacobian's unit column norms.
INITIAL_DAMPING = 1e-3
#: A variable this close to a bound (relative to max(1, |bound|)) is on it.
ON_BOUND_RTOL = 1e-10
#: Status of the compiled solver when the residual at the start is not finite
#: (:func:`~stmid.fit.bounded_lm.least_squares_bounded` raises ValueError, as
#: its caller then does).
NOT_FINITE_AT_START = -2
