"""Files of a simulated scan: the time series CSV and the images as ``.npz``."""

from __future__ import annotations

import os
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from .atomic import atomic_path
from .recording import write_columns

if TYPE_CHECKING:  # pragma: no cover
    from ..sim.scan import ScanResult

__all__ = ["write_scan_series", "write_scan_images"]


def write_scan_series(result: ScanResult, path: str | os.PathLike[str], *, comments: tuple[str, ...] = ()) -> None:
    """``t_s, x_nm, y_line, y_err, w, ctilde, gain_factor`` (every ``series_every``-th sample), atomically."""
    write_columns(path, result.series(), comments=comments)


def write_scan_images(result: ScanResult, path: str | os.PathLike[str]) -> None:
    """The images (lines x pixels) and ``width_nm`` as a NumPy ``.npz``, atomically."""
    with atomic_path(Path(path)) as tmp:
        with open(tmp, "wb") as fh:
            np.savez(fh, width_nm=np.array(result.width_nm), **result.images)
