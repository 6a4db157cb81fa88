"""Surfaces for simulated scans: topography plus a local-barrier-height map (seed §4.6).

A :class:`Surface` is two grids over a rectangle: the height ``h`` (Å, the
disturbance of eq. 3.4) and the LBH ``phi`` (eV, eq. 3.1), sampled bilinearly
at the tip position; optionally a *tip change*, a step of ``phi`` by a factor
at a time on the scan's timeline (it multiplies the whole map from then on).

Built-ins (:func:`builtin_surface`):

* ``"dangling-bonds"`` — a clean H:Si(100)-2x1-like surface: dimer rows
  (0.768 nm period, 0.3 Å corrugation) with a few dangling bonds, bright
  Gaussian bumps (1 Å, 0.35 nm wide) whose LBH is lower (by 40 % at the centre;
  the seed's Fig. 4.11 reports a C~ change there);
* ``"litho-lines"`` — the same rows with two depassivated lithography lines
  running across the fast-scan direction, 0.5 Å higher and with
  ``phi_ratio`` times the LBH (default 2.25: C~ 50 % higher, as Fig. 4.10 reports);
* ``"tip-change"`` — the clean rows with a step of ``phi`` by ``tip_ratio``
  (default 1.5) at ``tip_time_frac`` (0.5) of the scan.

File format (:func:`read_surface`): a NumPy ``.npz`` with arrays ``height_a``
(ny, nx) in Å and ``phi_ev`` (ny, nx) in eV (row ``i`` at ``y = (i + 0.5)
height_nm / ny``, column ``j`` at ``x = (j + 0.5) width_nm / nx``) and
``size_nm`` = ``[width_nm, height_nm]``; optional scalars ``tip_change_s`` and
``tip_change_ratio``.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..errors import InputError

__all__ = ["Surface", "BuiltinSurface", "BUILTIN_SURFACES", "builtin_surface", "read_surface", "DIMER_ROW_NM"]

BuiltinSurface = Literal["dangling-bonds", "litho-lines", "tip-change"]
BUILTIN_SURFACES: tuple[str, ...] = ("dangling-bonds", "litho-lines", "tip-change")
#: Dimer-row period of H:Si(100)-2x1 (nm).
DIMER_ROW_NM = 0.768


@dataclass(frozen=True, eq=False)
class Surface:
    """Topography and LBH over ``width_nm`` x ``height_nm``.

    Attributes
    ----------
    height_a
        (ny, nx) height ``h`` (Å).
    phi_ev
        (ny, nx) local barrier height (eV), > 0.
    width_nm, height_nm
        Size of the rectangle (nm); cell centres as in the module docstring.
    name
        Label.
    tip_change_s
        Time on the scan's timeline (s) of a tip change, or ``None``.
    tip_change_ratio
        Factor on ``phi`` from ``tip_change_s`` on.
    """

    height_a: NDArray[np.float64]
    phi_ev: NDArray[np.float64]
    width_nm: float
    height_nm: float
    name: str = ""
    tip_change_s: float | None = None
    tip_change_ratio: float = 1.0

    def __post_init__(self) -> None:
        h = np.array(self.height_a, dtype=float)
        p = np.array(self.phi_ev, dtype=float)
        if h.ndim != 2 or h.shape != p.shape or min(h.shape) < 2:
            raise InputError(
                f"surface grids must be 2-D, of equal shape and at least 2 x 2, got {h.shape} and {p.shape}"
            )
        if not np.all(np.isfinite(h)):
            raise InputError("surface height_a must be finite")
        if not np.all(np.isfinite(p) & (p > 0)):
            raise InputError("surface phi_ev must be finite and > 0 eV")
        for name in ("width_nm", "height_nm"):
            v = float(getattr(self, name))
            if not (math.isfinite(v) and v > 0):
                raise InputError(f"surface {name} must be finite and > 0, got {v!r}")
            object.__setattr__(self, name, v)
        r = float(self.tip_change_ratio)
        if not (math.isfinite(r) and r > 0):
            raise InputError(f"tip_change_ratio must be finite and > 0, got {r!r}")
        if self.tip_change_s is not None and not math.isfinite(float(self.tip_change_s)):
            raise InputError(f"tip_change_s must be finite, got {self.tip_change_s!r}")
        h.flags.writeable = False
        p.flags.writeable = False
        object.__setattr__(self, "height_a", h)
        object.__setattr__(self, "phi_ev", p)
        object.__setattr__(self, "tip_change_ratio", r)

    def sample(self, x_nm: ArrayLike, y_nm: ArrayLike, t_s: ArrayLike | None = None) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """Height (Å) and LBH (eV) at points ``(x_nm, y_nm)`` (broadcast), bilinear, edges held.

        With ``t_s`` (same shape) a tip change multiplies ``phi`` from ``tip_change_s`` on.
        """
        x, y = np.broadcast_arrays(np.asarray(x_nm, float), np.asarray(y_nm, float))
        ny, nx = self.height_a.shape
        fx = np.clip(x / self.width_nm * nx - 0.5, 0.0, nx - 1.0)
        fy = np.clip(y / self.height_nm * ny - 0.5, 0.0, ny - 1.0)
        i0 = np.minimum(fy.astype(int), ny - 2)
        j0 = np.minimum(fx.astype(int), nx - 2)
        ty, tx = fy - i0, fx - j0

        def bil(g: NDArray[np.float64]) -> NDArray[np.float64]:
            return ((g[i0, j0] * (1 - tx) + g[i0, j0 + 1] * tx) * (1 - ty)
                    + (g[i0 + 1, j0] * (1 - tx) + g[i0 + 1, j0 + 1] * tx) * ty)

        h, p = bil(self.height_a), bil(self.phi_ev)
        if t_s is not None and self.tip_change_s is not None:
            p = np.where(np.asarray(t_s, float) >= self.tip_change_s, p * self.tip_change_ratio, p)
        return h, p


def _grid(width_nm: float, n: int) -> NDArray[np.float64]:
    return (np.arange(n) + 0.5) * width_nm / n


def _rows(x: NDArray[np.float64], corrugation_a: float) -> NDArray[np.float64]:
    return corrugation_a * np.cos(2 * np.pi * x / DIMER_ROW_NM)


def builtin_surface(
    name: BuiltinSurface,
    *,
    size_nm: float = 20.0,
    phi_ev: float = 4.0,
    phi_ratio: float = 2.25,
    tip_ratio: float = 1.5,
    tip_time_s: float | None = None,
    n_grid: int = 512,
    seed: int = 0,
) -> Surface:
    """One of the built-in surfaces (module docstring), ``size_nm`` square.

    Parameters
    ----------
    name
        ``"dangling-bonds"``, ``"litho-lines"`` or ``"tip-change"``.
    size_nm
        Side of the square (nm).
    phi_ev
        LBH of the clean H-terminated surface (eV).
    phi_ratio
        LBH factor on the lithography lines (``"litho-lines"``).
    tip_ratio, tip_time_s
        Tip change of ``"tip-change"``: ``phi`` factor and time on the scan's
        timeline (s); ``tip_time_s`` must be given for that surface.
    n_grid
        Grid points per side.
    seed
        Places the dangling bonds.
    """
    if name not in BUILTIN_SURFACES:
        raise InputError(f"unknown surface {name!r}", expected=" | ".join(BUILTIN_SURFACES) + " or an .npz file")
    for label, v in (("size_nm", size_nm), ("phi_ev", phi_ev), ("phi_ratio", phi_ratio), ("tip_ratio", tip_ratio)):
        if not (math.isfinite(v) and v > 0):
            raise InputError(f"{label} must be finite and > 0, got {v!r}")
    g = _grid(size_nm, n_grid)
    x, y = np.meshgrid(g, g)
    h = _rows(x, 0.3)
    phi = np.full_like(h, phi_ev)
    if name == "dangling-bonds":
        rng = np.random.default_rng(seed)
        n_db = max(3, int(round(0.02 * size_nm**2)))
        cx = (np.floor(rng.uniform(0.1, 0.9, n_db) * size_nm / DIMER_ROW_NM) + 0.0) * DIMER_ROW_NM
        cy = rng.uniform(0.1, 0.9, n_db) * size_nm
        bump = np.zeros_like(h)
        for a, b in zip(cx, cy):
            bump = np.maximum(bump, np.exp(-((x - a) ** 2 + (y - b) ** 2) / (2 * 0.35**2)))
        h = h + 1.0 * bump
        phi = phi_ev * (1.0 - 0.4 * bump)
        return Surface(h, phi, size_nm, size_nm, name)
    if name == "litho-lines":
        edge = 0.3  # nm, smoothness of the line edges
        lines = np.zeros_like(h)
        for x0, x1 in ((0.30, 0.50), (0.65, 0.75)):
            lines = np.maximum(lines, 0.5 * (np.tanh((x - x0 * size_nm) / edge) - np.tanh((x - x1 * size_nm) / edge)))
        h = h + 0.5 * lines
        phi = phi_ev * (1.0 + (phi_ratio - 1.0) * lines)
        return Surface(h, phi, size_nm, size_nm, name)
    if tip_time_s is None:
        raise InputError("the tip-change surface needs the time of the tip change (tip_time_s)")
    return Surface(h, phi, size_nm, size_nm, name, tip_change_s=float(tip_time_s), tip_change_ratio=tip_ratio)


def read_surface(path: str | os.PathLike[str]) -> Surface:
    """A surface from an ``.npz`` file (format in the module docstring)."""
    p = os.fspath(path)
    try:
        with np.load(p, allow_pickle=False) as z:
            data = {k: np.array(z[k]) for k in z.files}
    except FileNotFoundError:
        raise InputError("surface file not found", path=p) from None
    except (OSError, ValueError) as exc:
        raise InputError(f"cannot read the surface file: {exc}", path=p, expected="a NumPy .npz archive") from None
    missing = [k for k in ("height_a", "phi_ev", "size_nm") if k not in data]
    if missing:
        raise InputError(
            f"the surface file lacks {', '.join(missing)}", path=p,
            expected="arrays height_a (ny, nx), phi_ev (ny, nx), size_nm [width, height]",
        )
    size = np.asarray(data["size_nm"], float).ravel()
    if size.size != 2:
        raise InputError(f"size_nm must hold [width_nm, height_nm], got {size.size} values", path=p)
    tc = data.get("tip_change_s")
    try:
        return Surface(
            data["height_a"], data["phi_ev"], float(size[0]), float(size[1]), os.path.basename(p),
            tip_change_s=None if tc is None else float(tc),
            tip_change_ratio=float(data.get("tip_change_ratio", 1.0)),
        )
    except InputError as exc:
        raise InputError(exc.message, path=p, expected=exc.expected) from None
