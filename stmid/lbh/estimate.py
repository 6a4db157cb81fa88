"""Plant-gain and local-barrier-height estimates from a dither (seed §4.4).

With a dither of frequency Omega on the setpoint, the Omega-components of the
log current y and of the command w are ``Y = KG/(1+KG) r0`` and
``W = K/(1+KG) r0`` (4.12)-(4.13), so ``C~ = RY/RW = |G(j Omega)|`` (4.14) does
not depend on the controller. With ``G = C G0`` and ``C = 1.025 sqrt(phi) A_H
gamma_p`` (SPEC §3, eq. 3.16) the barrier height follows (4.15, SPEC §6)::

    phi = (C~ / (1.025 A_H gamma_p |G0(j Omega)|))^2      [eV]

The conventional gap-modulation estimate assumes the gap oscillates with the
commanded amplitude ``d_amp`` (Angstrom) and reads ``phi = (RY / d_amp)^2 /
1.025^2`` (3.3, 4.11: 0.952 = 1/1.025^2); it depends on the controller.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..errors import InputError
from ..model import ResonantModel
from ..physics import A_H_DEFAULT, K_TUNNEL
from .checks import check_amplitudes, check_dither_line, check_samples, check_timebase
from .filters import BandPass, LockIn, LyapunovFilter

__all__ = [
    "K_TUNNEL",
    "A_H_DEFAULT",
    "Estimator",
    "AmplitudeTracker",
    "DitherEstimate",
    "ctilde",
    "lbh_from_ctilde",
    "g0_magnitude",
    "gap_modulation_lbh",
    "estimate_dither",
]


Estimator = Literal["lyapunov", "lockin"]


class AmplitudeTracker:
    """Band-pass + Lyapunov filter (Fig. 4.3) or a lock-in, as one causal unit.

    Parameters
    ----------
    fs_hz, dither_hz
        Sampling and dither frequencies (Hz).
    method
        ``"lyapunov"`` (BPF then Lyapunov filter, the seed's choice) or
        ``"lockin"`` (lock-in amplifier; no band-pass).
    gamma
        Lyapunov adaptive gain (1/s).
    bandpass_width_hz
        Width of the band-pass before the Lyapunov filter (Hz).
    lockin_bw_hz
        Low-pass bandwidth of the lock-in (Hz).
    """

    def __init__(
        self,
        *,
        fs_hz: float,
        dither_hz: float,
        method: Estimator = "lyapunov",
        gamma: float = 100.0,
        bandpass_width_hz: float = 300.0,
        lockin_bw_hz: float = 100.0,
    ) -> None:
        if method == "lyapunov":
            self._bpf: BandPass | None = BandPass(fs_hz, dither_hz, bandpass_width_hz)
            self._amp: LyapunovFilter | LockIn = LyapunovFilter(fs_hz, dither_hz, gamma)
        elif method == "lockin":
            self._bpf = None
            self._amp = LockIn(fs_hz, dither_hz, lockin_bw_hz)
        else:
            raise InputError(f"unknown estimator {method!r}", expected="'lyapunov' or 'lockin'")
        self.method = method

        # the band-pass's gain at Omega is divided out: the estimate is the input's amplitude
        self._scale = 1.0 if self._bpf is None else 1.0 / self._bpf.gain_at_center

    def step(self, x: float) -> float:
        """One sample in, the current amplitude estimate out."""
        v = self._bpf.step(x) if self._bpf is not None else float(x)
        return self._scale * self._amp.step(v)

    def process(self, x: ArrayLike) -> NDArray[np.float64]:
        """An array in, the amplitude estimate after each sample out."""
        v = self._bpf.process(x) if self._bpf is not None else np.asarray(x, float)
        return self._scale * self._amp.process(v)


def ctilde(ry: ArrayLike, rw: ArrayLike) -> NDArray[np.float64]:
    """``C~ = RY / RW`` (4.14); NaN where RW is zero (no estimate yet)."""
    ry, rw = np.asarray(ry, float), np.asarray(rw, float)
    if ry.shape != rw.shape:  # they broadcast: C~ of the wrong samples
        raise InputError(f"RY and RW have shapes {ry.shape} and {rw.shape}", expected="one value of each per sample")
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(rw > 0, ry / np.where(rw > 0, rw, 1.0), np.nan)


def g0_magnitude(model: ResonantModel, dither_hz: float) -> float:
    """``|G0(j Omega)| = |G(j Omega)| / |C|``, the unit-DC-gain part of the model."""
    g = model.evaluate_s(np.array([2j * math.pi * dither_hz]))[0]
    return float(abs(g) / abs(model.dc_gain))


def lbh_from_ctilde(
    ctilde_: ArrayLike, *, piezo_a_per_v: float, g0_abs: float, a_h: float = A_H_DEFAULT
) -> NDArray[np.float64]:
    """Local barrier height in eV from C~ (4.15 with SPEC §6's 1.025).

    Parameters
    ----------
    ctilde_
        ``|G(j Omega)|`` estimates (1/V, since y is in nepers and w in volts).
    piezo_a_per_v
        Piezo sensitivity gamma_p in Angstrom per volt (> 0).
    g0_abs
        ``|G0(j Omega)|`` from a model (:func:`g0_magnitude`).
    a_h
        High-voltage amplifier gain (default 13.5).
    """
    for name, v in (("piezo_a_per_v", piezo_a_per_v), ("g0_abs", g0_abs), ("a_h", a_h)):
        if not (math.isfinite(v) and v > 0):
            raise InputError(f"{name} must be finite and > 0, got {v!r}")
    c = np.asarray(ctilde_, float)
    if np.any(c < 0):  # a magnitude: a negative one gave a positive barrier height
        raise InputError(f"C~ is a magnitude (|G(j Omega)|, 1/V), got {float(c[c < 0].flat[0]):g}")
    return (c / (K_TUNNEL * a_h * piezo_a_per_v * g0_abs)) ** 2


def gap_modulation_lbh(ry: ArrayLike, *, gap_amplitude_a: float) -> NDArray[np.float64]:
    """Conventional estimate ``phi = (RY / d_amp)^2 / 1.025^2`` in eV (3.3, 4.11).

    ``gap_amplitude_a`` is the gap modulation amplitude the method assumes
    (Angstrom), i.e. the commanded one, ignoring the loop's response at Omega.
    """
    if not (math.isfinite(gap_amplitude_a) and gap_amplitude_a > 0):
        raise InputError(f"gap amplitude must be > 0 Angstrom, got {gap_amplitude_a!r}")
    return (np.asarray(ry, float) / gap_amplitude_a) ** 2 / K_TUNNEL**2


@dataclass(frozen=True)
class DitherEstimate:
    """RY, RW and C~ for every sample of a recording (and the LBH if computed)."""

    t_s: NDArray[np.float64]
    ry: NDArray[np.float64]
    rw: NDArray[np.float64]
    ctilde: NDArray[np.float64]
    lbh_ev: NDArray[np.float64] | None
    method: str
    settle_s: float

    def settled(self) -> NDArray[np.bool_]:
        """Mask of samples after the estimator's settling time."""
        return self.t_s >= self.t_s[0] + self.settle_s


def estimate_dither(
    t_s: ArrayLike,
    y: ArrayLike,
    w: ArrayLike,
    *,
    fs_hz: float,
    dither_hz: float,
    method: Estimator = "lyapunov",
    gamma: float = 100.0,
    bandpass_width_hz: float = 300.0,
    lockin_bw_hz: float = 100.0,
    model: ResonantModel | None = None,
    piezo_a_per_v: float | None = None,
    a_h: float = A_H_DEFAULT,
) -> DitherEstimate:
    """Track RY and RW with identical estimators and form C~ (4.14), Fig. 4.3.

    With ``model`` and ``piezo_a_per_v`` the LBH (4.15) is computed too.
    A corrupt sample, no dither (RY or RW at the rounding level) or a C~ that
    is not finite after settling is an :class:`~stmid.errors.InputError`; a
    dither line lost in the noise is a :class:`~stmid.lbh.checks.DitherWarning`
    (:mod:`stmid.lbh.checks`).
    ``settle_s`` of the result is 5 time constants of the amplitude tracker
    (``10 / gamma`` for the Lyapunov filter, ``5 / (2 pi bw)`` for the lock-in),
    plus the band-pass's ``5 / (pi width)``.
    """
    if (model is None) != (piezo_a_per_v is None):
        raise InputError("the LBH needs both a model and the piezo sensitivity (or neither)")
    check_timebase(t_s, fs_hz, y=y, w=w)
    check_samples(t_s, y=y, w=w)
    kw = dict(
        fs_hz=fs_hz,
        dither_hz=dither_hz,
        method=method,
        gamma=gamma,
        bandpass_width_hz=bandpass_width_hz,
        lockin_bw_hz=lockin_bw_hz,
    )
    ry = AmplitudeTracker(**kw).process(y)  # type: ignore[arg-type]
    rw = AmplitudeTracker(**kw).process(w)  # type: ignore[arg-type]
    c = ctilde(ry, rw)
    lbh = None
    if model is not None and piezo_a_per_v is not None:
        lbh = lbh_from_ctilde(c, piezo_a_per_v=piezo_a_per_v, g0_abs=g0_magnitude(model, dither_hz), a_h=a_h)
    if method == "lyapunov":
        settle = 10.0 / gamma + 5.0 / (math.pi * bandpass_width_hz)
    else:
        settle = 5.0 / (2 * math.pi * lockin_bw_hz)
    est = DitherEstimate(np.asarray(t_s, float), ry, rw, c, lbh, method, settle)
    ok = est.settled()
    if ok.any():
        check_amplitudes(ry, rw, c, ok, y=y, w=w, dither_hz=dither_hz)
        check_dither_line(fs_hz=fs_hz, dither_hz=dither_hz, y=y, w=w)
    return est
