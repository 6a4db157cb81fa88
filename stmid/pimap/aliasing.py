"""How well the sampled-data maps' no-aliasing approximation holds for a model.

The sampled analysis (:mod:`stmid.pimap.controller`) evaluates the loop
``K_d z G`` at ``s = jw`` below the Nyquist frequency: the plant held by the
D/A and sampled by the A/D is taken as its baseband term alone. The exact
sampled plant is the sum over the images (Franklin, Powell & Workman,
*Digital Control of Dynamic Systems*, ch. 4, the hold-equivalent's frequency
response)::

    G_d(e^{jwTs}) = sum_k G(j(w + k ws)) z(j(w + k ws)),   z(s) = (1 - e^{-s Ts}) / (s Ts)

for a strictly proper ``G``. With a direct feed-through ``D = G(inf)`` (as
many zeros as poles) and a delay of a whole number ``m`` of samples, the
held-and-sampled feed-through jumps at the sampling instants and the sum of
images converges to the midpoint of each jump: the exact response is the sum
plus ``D z^-m j sin(x) e^{-jx}``, ``x = pi f Ts`` (for ``G = D`` the sum is
``D e^{-jx} cos x``). So the approximation is good where the images ``k != 0``
(and that term) are small against the ``k = 0`` term: where the plant has
rolled off by ``fs/2``, as in the seed's loops at 50 kHz. :func:`alias_ratio`
measures it;
:func:`warn_aliasing` warns where it fails at the frequencies that set the
curves (the -180 deg crossings, the ringing peaks, the bandwidth).
"""

from __future__ import annotations

import warnings

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..loop import Hold
from ..model import ResonantModel
from ..units import TWO_PI
from .plant import PIMapWarning

__all__ = ["AliasingWarning", "alias_ratio", "feedthrough", "warn_aliasing", "ALIAS_WARN", "N_IMAGES"]

#: Images ``|sum_{k != 0}| / |k = 0 term|`` above this at a frequency that sets
#: a curve: the maps there are not those of the sampled loop.
ALIAS_WARN = 0.1
#: Images summed on each side (``|k| <= N_IMAGES``): a strictly proper plant
#: and the hold fall at least as ``1/k``, their product as ``1/k^2``; a
#: biproper plant's terms fall as ``1/k`` only, but those of ``k`` and ``-k``
#: nearly cancel (the sum converges; to 1e-2 of the ratio in the test).
N_IMAGES = 50
#: A delay within this many samples of a whole number puts the feed-through's
#: jumps on the sampling instants (the correction of the module docstring).
WHOLE_SAMPLE_TOL = 1e-9


class AliasingWarning(PIMapWarning):
    """The plant has not rolled off by fs/2: the sampled maps leave out its aliased images."""


def _held(model: ResonantModel, f_hz: NDArray[np.float64], hold: Hold) -> NDArray[np.complex128]:
    """``G(j 2 pi f) z(j 2 pi f)`` (any real ``f``, negative ones included), with
    the campaign's hold model (:meth:`stmid.loop.Hold.response`)."""
    return model.evaluate_s(1j * TWO_PI * f_hz) * hold.response(f_hz)


def feedthrough(model: ResonantModel) -> float:
    """``D = lim G(s) e^{sT}`` for ``s -> inf``: 0 unless the model has as many
    zeros as poles (then ``C prod p / prod z`` over the real factors, times
    ``prod f_p^2 / prod f_z^2`` over the pairs)."""
    n_zeros = len(model.real_zeros_hz) + 2 * len(model.zero_pairs)
    n_poles = len(model.real_poles_hz) + 2 * len(model.pole_pairs) + model.integrators
    if n_zeros < n_poles:
        return 0.0
    d = model.dc_gain
    for p in model.real_poles_hz:
        d *= p
    for z in model.real_zeros_hz:
        d /= z
    for pp in model.pole_pairs:
        d *= pp.hz**2
    for zp in model.zero_pairs:
        d /= zp.hz**2
    return float(d)


def alias_ratio(model: ResonantModel, fs_hz: float, f_hz: ArrayLike) -> NDArray[np.float64]:
    """``|sum_{0 < |k| <= N_IMAGES} G z (f + k fs)| / |G z (f)|`` at ``f_hz``
    (``0 < f < fs/2``): 0 for a plant without images, 1 where an image is as
    large as the baseband response (at ``f -> fs/2`` for any plant that has not
    rolled off there)."""
    f = np.atleast_1d(np.asarray(f_hz, dtype=float))
    ts = 1.0 / float(fs_hz)
    k = np.concatenate([np.arange(-N_IMAGES, 0), np.arange(1, N_IMAGES + 1)]).astype(float)
    hold = Hold(float(fs_hz))
    images = _held(model, f[:, None] + k[None, :] * fs_hz, hold).sum(axis=1)
    d = feedthrough(model)
    m = model.delay_s / ts
    if d != 0.0 and abs(m - round(m)) <= WHOLE_SAMPLE_TOL:  # the jumps on the samples (module docstring)
        x = np.pi * f * ts
        images = images + d * np.exp(-2j * np.pi * f * round(m) * ts) * 1j * np.sin(x) * np.exp(-1j * x)
    return np.abs(images) / np.abs(_held(model, f, hold))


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
