"""Files of a simulated scan: the time series CSV, the images as ``.npz`` and as Gwyddion ``.gwy``."""

from __future__ import annotations

import os
from collections.abc import Mapping
from pathlib import Path
from typing import Protocol

import numpy as np
from numpy.typing import NDArray

from .atomic import atomic_path
from .recording import write_columns

__all__ = ["GWY_CHANNELS", "ScanImages", "write_scan_gwy", "write_scan_images", "write_scan_series"]


class ScanImages(Protocol):
    """What the writers read of a scan (``stmid.sim.scan.ScanResult`` has it; ``io`` does not import ``sim``)."""

    @property
    def images(self) -> Mapping[str, NDArray[np.float64]]:
        """The (lines, pixels) maps by key (:data:`GWY_CHANNELS`)."""
        ...

    @property
    def width_nm(self) -> float:
        """Scanned length of a line (nm)."""
        ...

    def series(self) -> Mapping[str, NDArray[np.float64]]:
        """The time-series columns, name -> (N,) values."""
        ...


def write_scan_series(result: ScanImages, path: str | os.PathLike[str], *, comments: tuple[str, ...] = ()) -> None:
    """``t_s, x_nm, y_line, y_err, w, ctilde, gain_factor`` (every ``series_every``-th sample), atomically."""
    write_columns(path, result.series(), comments=comments)


def write_scan_images(result: ScanImages, path: str | os.PathLike[str]) -> None:
    """The images (lines x pixels) and ``width_nm`` as a NumPy ``.npz``, atomically."""
    with atomic_path(Path(path)) as tmp:
        with open(tmp, "wb") as fh:
            np.savez(fh, width_nm=np.array(result.width_nm), **result.images)


#: Image key -> (Gwyddion channel title, factor to SI, SI unit of the values).
GWY_CHANNELS: dict[str, tuple[str, float, str]] = {
    "topography_a": ("Topography", 1e-10, "m"),
    "current_error": ("Current error rms (nepers)", 1.0, ""),
    "ctilde": ("C~ = RY/RW", 1.0, "V^-1"),
    "lbh_ev": ("LBH estimate", 1.0, "eV"),
    "phi_true_ev": ("LBH of the surface (truth)", 1.0, "eV"),
}


def write_scan_gwy(result: ScanImages, path: str | os.PathLike[str], *, height_nm: float) -> None:
    """The images as a Gwyddion ``.gwy`` file, one channel per map, atomically.

    Written with the ``gwyfile`` package (the standard Python writer of the
    format). Each channel has the physical size ``width_nm x height_nm`` in
    metres (``xreal``, ``yreal``, lateral unit ``m``) and its value unit
    (:data:`GWY_CHANNELS`: the topography in m, C~ in 1/V, the LBH in eV);
    row ``i`` is scan line ``i`` (line 0 first, at the top in Gwyddion).
    """
    from gwyfile.objects import GwyContainer, GwyDataField, GwySIUnit

    container = GwyContainer()
    for k, (key, (title, scale, unit)) in enumerate((k, v) for k, v in GWY_CHANNELS.items() if k in result.images):
        data = np.ascontiguousarray(result.images[key], dtype=float) * scale
        container[f"/{k}/data"] = GwyDataField(
            data, xreal=result.width_nm * 1e-9, yreal=height_nm * 1e-9,
            si_unit_xy=GwySIUnit(unitstr="m"), si_unit_z=GwySIUnit(unitstr=unit),
        )
        container[f"/{k}/data/title"] = title
    with atomic_path(Path(path)) as tmp:
        with open(tmp, "wb") as fh:
            container.tofile(fh)
