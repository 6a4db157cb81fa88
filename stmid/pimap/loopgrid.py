"""The loop ``P`` on a plant's grid for a chunk of corner frequencies.

Every curve of a PI map (SPEC §5) starts from ``P(j w; wc)`` on the whole
frequency grid, for every ``wc``: the stability curve from its phase, the
ringing and bandwidth curves from ``|C P|^2`` and ``G_lp = P G``. A
:class:`LoopGrid` computes each of these arrays once, when a curve first
asks for it, so that the curves of one map share them; :func:`loop_chunks`
cuts the corner frequencies so that no array exceeds :data:`CHUNK` values.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from .controller import ControllerShape
from .plant import PlantGrid

__all__ = ["LoopGrid", "loop_chunks", "CHUNK"]

#: Cap on complex elements per chunk of the (n_wc, N) work arrays.
CHUNK = 1_500_000


def _chunks(n_wc: int, n_w: int) -> list[slice]:
    step = max(1, CHUNK // max(n_w, 1))
    return [slice(i, min(i + step, n_wc)) for i in range(0, n_wc, step)]


class LoopGrid:
    """``P`` and what the curves derive from it on the whole grid, for a
    chunk of corner frequencies: each array is computed once, when a curve
    first needs it, and shared by the others (one map evaluates ``P`` on the
    grid once, not once per curve)."""

    def __init__(self, plant: PlantGrid, shape: ControllerShape, wc: NDArray[np.float64]) -> None:
        self.plant, self.shape, self.wc = plant, shape, wc
        self._p: NDArray[np.complex128] | None = None
        self._phase: NDArray[np.float64] | None = None
        self._cp2: NDArray[np.float64] | None = None
        self._glp: NDArray[np.complex128] | None = None

    @property
    def p(self) -> NDArray[np.complex128]:
        """``P(j w; wc)``, shape (chunk, N)."""
        if self._p is None:
            self._p = self.shape.value(self.plant.w_rad_s[None, :], self.wc[:, None])
        return self._p

    @property
    def phase_rad(self) -> NDArray[np.float64]:
        """Continuous phase of ``G_lp = P G``, shape (chunk, N)."""
        if self._phase is None:
            p, php = self.shape.response(self.plant.w_rad_s[None, :], self.wc[:, None])
            if self._p is None:
                self._p = p
            self._phase = self.plant.phase_rad[None, :] + php
        return self._phase

    @property
    def cp2(self) -> NDArray[np.float64]:
        """``|C P|^2``."""
        if self._cp2 is None:
            p = self.p
            self._cp2 = self.plant.dc_gain**2 * (p.real**2 + p.imag**2)
        return self._cp2

    @property
    def glp(self) -> NDArray[np.complex128]:
        """``G_lp = P G``."""
        if self._glp is None:
            self._glp = self.p * self.plant.g[None, :]
        return self._glp


def loop_chunks(plant: PlantGrid, shape: ControllerShape, wc_rad_s: NDArray[np.float64]) -> list[tuple[slice, LoopGrid]]:
    """The corner frequencies in chunks of at most ``CHUNK`` grid values each."""
    return [(sl, LoopGrid(plant, shape, wc_rad_s[sl])) for sl in _chunks(wc_rad_s.size, plant.f_hz.size)]
