"""Running statistics of 1-D arrays, in numpy.

:func:`running_median` is what ``scipy.ndimage.median_filter(x, size,
mode="nearest")`` computes for a 1-D array, written with a strided window
view so that the fit and PI-map modules need not import ``scipy.ndimage``
(about 0.15 CPU-s of start-up per command) for it.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .errors import InputError

__all__ = ["running_median"]


def running_median(x: ArrayLike, size: int) -> NDArray[np.float64]:
    """Median of each point's ``size``-point neighbourhood, edges extended by repetition.

    The window of point ``i`` is ``x[i - size//2 : i - size//2 + size]``,
    with ``x[0]`` repeated before the start and ``x[-1]`` after the end.
    For an even ``size`` the result is the upper of the two middle values
    (element ``size//2`` of the sorted window), as in ``scipy.ndimage``.
    """
    a = np.asarray(x, dtype=float)
    if a.ndim != 1:
        raise InputError(f"running_median needs a 1-D array, got shape {a.shape}", expected="shape (n,)")
    if size < 1:
        raise InputError(f"running_median needs a window of size >= 1, got {size}", expected="size >= 1")
    if a.size == 0:
        return a.copy()
    before = size // 2
    padded = np.pad(a, (before, size - 1 - before), mode="edge")
    windows = np.lib.stride_tricks.sliding_window_view(padded, size)
    return np.partition(windows, size // 2, axis=-1)[:, size // 2].copy()
