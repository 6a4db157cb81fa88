"""How well the sampled-data maps' no-aliasing approximation holds for a model.

The sampled analysis (:mod:`stmid.pimap.controller`) evaluates the loop
``K_d z G`` at ``s = jw`` below the Nyquist frequency: the plant held by the
D/A and sampled by the A/D is taken as its baseband term alone. The exact
sampled plant is the sum over the images (Franklin, Powell & Workman,
*Digital Control of Dynamic Systems*, ch. 4, the hold-equivalent's frequency
response)::

    G_d(e^{jwTs}) = sum_k G(j(w + k ws)) z(j(w + k ws)),   z(s) = (1 - e^{-s Ts}) / (s Ts)

so the approximation is good where the images ``k != 0`` are small against
the ``k = 0`` term: where the plant has rolled off by ``fs/2``, as in the
seed's loops at 50 kHz. :func:`alias_ratio` measures it;
:func:`warn_aliasing` warns where it fails at the frequencies that set the
curves (the -180 deg crossings, the ringing peaks, the bandwidth).
"""

from __future__ import annotations

import warnings

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..model import ResonantModel
from ..units import TWO_PI
from .plant import PIMapWarning

__all__ = ["AliasingWarning", "alias_ratio", "warn_aliasing", "ALIAS_WARN", "N_IMAGES"]

#: Images ``|sum_{k != 0}| / |k = 0 term|`` above this at a frequency that sets
#: a curve: the maps there are not those of the sampled loop.
ALIAS_WARN = 0.1
#: Images summed on each side (``|k| <= N_IMAGES``): a proper plant and the
#: hold fall at least as ``1/k``, their product as ``1/k^2``.
N_IMAGES = 50


class AliasingWarning(PIMapWarning):
    """The plant has not rolled off by fs/2: the sampled maps leave out its aliased images."""


def _held(model: ResonantModel, f_hz: NDArray[np.float64], ts_s: float) -> NDArray[np.complex128]:
    """``G(j 2 pi f) z(j 2 pi f)`` (any real ``f``, negative ones included)."""
    s = 1j * TWO_PI * f_hz
    x = np.pi * f_hz * ts_s
    return model.evaluate_s(s) * np.sinc(x / np.pi) * np.exp(-1j * x)


def alias_ratio(model: ResonantModel, fs_hz: float, f_hz: ArrayLike) -> NDArray[np.float64]:
    """``|sum_{0 < |k| <= N_IMAGES} G z (f + k fs)| / |G z (f)|`` at ``f_hz``
    (``0 < f < fs/2``): 0 for a plant without images, 1 where an image is as
    large as the baseband response (at ``f -> fs/2`` for any plant that has not
    rolled off there)."""
    f = np.atleast_1d(np.asarray(f_hz, dtype=float))
    ts = 1.0 / float(fs_hz)
    k = np.concatenate([np.arange(-N_IMAGES, 0), np.arange(1, N_IMAGES + 1)]).astype(float)
    images = _held(model, f[:, None] + k[None, :] * fs_hz, ts).sum(axis=1)
    return np.abs(images) / np.abs(_held(model, f, ts))


def warn_aliasing(model: ResonantModel, fs_hz: float, f_check_hz: ArrayLike, *, stacklevel: int = 2) -> None:
    """:class:`AliasingWarning` when :func:`alias_ratio` exceeds
    :data:`ALIAS_WARN` at any of ``f_check_hz`` (the finite ones below fs/2),
    naming the worst."""
    f = np.asarray(f_check_hz, dtype=float).ravel()
    f = np.unique(f[np.isfinite(f) & (f > 0) & (f < fs_hz / 2)])
    if f.size == 0:
        return
    r = alias_ratio(model, fs_hz, f)
    k = int(np.argmax(r))
    if not r[k] > ALIAS_WARN:
        return
    warnings.warn(
        f"sampled analysis at fs = {fs_hz:g} Hz: the images of {model.name or 'the model'} above Nyquist reach "
        f"{100 * r[k]:.0f} % of its response at {f[k]:.4g} Hz, where a curve is set; the maps leave the images "
        "out (K z G below Nyquist), so ki_stability and the margins there are not those of the sampled loop "
        "(an infinite ki_stability may just be a crossing the images move); sample faster, or map the "
        "plant with its images",
        AliasingWarning,
        stacklevel=stacklevel + 1,
    )
