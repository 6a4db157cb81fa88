"""Matrix exponential by scaling and squaring of the [13/13] Padé approximant.

Higham, "The scaling and squaring method for the matrix exponential
revisited", SIAM J. Matrix Anal. Appl. 26 (2005) 1179-1193, Algorithm 2.3
with the degree fixed at 13: ``A`` is scaled by ``2^-s`` until
``||A||_1 <= theta_13 = 5.37``, where the [13/13] approximant has a relative
backward error below the unit roundoff; the result is squared ``s`` times.
The mechanical path's matrices are small (order <= 12 for the reference
scanners, a few tens of them per loop), so numpy's cost per call is what
matters: importing scipy.linalg for its ``expm`` cost a simulation command
0.13 CPU-s, more than all of these exponentials.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

__all__ = ["expm"]

#: Coefficients b_0 .. b_13 of the [13/13] Padé approximant of exp (Higham 2005, Table 2.3 / eq. 2.1).
_B13 = (
    64764752532480000.0, 32382376266240000.0, 7771770303897600.0, 1187353796428800.0, 129060195264000.0,
    10559470521600.0, 670442572800.0, 33522128640.0, 1323241920.0, 40840800.0, 960960.0, 16380.0, 182.0, 1.0,
)
#: Largest 1-norm for which the [13/13] approximant is accurate to the unit roundoff (Higham 2005, Table 2.3).
THETA_13 = 5.371920351148152


def expm(a: NDArray[np.float64]) -> NDArray[np.float64]:
    """``exp(A)`` of a real square matrix ``a`` (n, n)."""
    a = np.asarray(a, dtype=float)
    if a.ndim != 2 or a.shape[0] != a.shape[1]:
        raise ValueError(f"expm needs a square matrix, got shape {a.shape}")
    n = a.shape[0]
    if n == 0:
        return np.zeros((0, 0))
    norm = float(np.max(np.sum(np.abs(a), axis=0)))
    if not math.isfinite(norm):
        raise ValueError("expm needs a finite matrix")
    s = max(0, math.ceil(math.log2(norm / THETA_13))) if norm > THETA_13 else 0
    a = a / 2.0**s
    b = _B13
    eye = np.eye(n)
    a2 = a @ a
    a4 = a2 @ a2
    a6 = a4 @ a2
    u = a @ (a6 @ (b[13] * a6 + b[11] * a4 + b[9] * a2) + b[7] * a6 + b[5] * a4 + b[3] * a2 + b[1] * eye)
    v = a6 @ (b[12] * a6 + b[10] * a4 + b[8] * a2) + b[6] * a6 + b[4] * a4 + b[2] * a2 + b[0] * eye
    r = np.linalg.solve(v - u, v + u)
    for _ in range(s):
        r = r @ r
    return r
