"""Causal amplitude estimators at a known dither frequency (seed §4.3).

Each estimator is a small stateful filter with two entry points that give the
same numbers: :meth:`step` for one sample (as a real-time controller would call
it) and :meth:`process` for a whole array, which continues from the current
state. ``process(x)`` equals ``[step(v) for v in x]`` bit for bit (tested; the
lock-in's higher-order low-pass, through ``scipy.signal.lfilter``, to rounding).

* :class:`BandPass` — 2nd-order Butterworth band-pass centred at the dither
  frequency, 300 Hz wide by default (Fig. 4.1).
* :class:`LyapunovFilter` — the adaptive amplitude tracker (4.6)-(4.9),
  ``d theta/dt = eps * gamma * Phi``, ``Phi = [sin Omega t, cos Omega t]``,
  discretised with forward Euler at fs.
* :class:`LockIn` — the lock-in amplifier (4.1)-(4.5): AC coupling, mixing with
  sin and cos, Butterworth low-pass, ``a1 = 2 sqrt(xss^2 + xcs^2)``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..errors import InputError
from ..units import TWO_PI
from .sections import butterworth_bandpass, gain_at, steady_state

__all__ = ["BandPass", "LyapunovFilter", "LockIn", "check_dither", "gain_at"]


def check_dither(
    fs_hz: float, dither_hz: float, *, half_width_hz: float = 0.0, edges_hz: tuple[float, float] | None = None
) -> None:
    """Refuse a dither frequency (and band: ``dither +- half_width_hz``, or the
    edges ``edges_hz``) that the sampling rate cannot carry."""
    if not (math.isfinite(fs_hz) and fs_hz > 0):
        raise InputError(f"fs must be finite and > 0 Hz, got {fs_hz!r}")
    nyq = fs_hz / 2.0
    if not (math.isfinite(dither_hz) and dither_hz > 0):
        raise InputError(f"dither frequency must be finite and > 0 Hz, got {dither_hz!r}")
    if dither_hz >= nyq:
        raise InputError(
            f"dither frequency {dither_hz:g} Hz is at or above the Nyquist frequency {nyq:g} Hz"
        )
    lo, hi = edges_hz if edges_hz is not None else (dither_hz - half_width_hz, dither_hz + half_width_hz)
    if (half_width_hz or edges_hz is not None) and not (lo > 0 and hi < nyq):
        raise InputError(
            f"band-pass {lo:g}-{hi:g} Hz around the "
            f"dither does not fit between 0 and the Nyquist frequency {nyq:g} Hz",
            expected="a narrower band or a dither further from 0 Hz and Nyquist",
        )


class _IIR:
    """Direct-form II transposed IIR section with state, shared by the filters.

    With ``prime=True`` the first sample sets the state to the steady state of
    a constant input equal to it (:func:`~stmid.lbh.sections.steady_state`), so a DC
    offset present from the start causes no transient. :meth:`process` runs a
    second-order section (the band-pass; a second-order lock-in low-pass) through
    the compiled loop of :func:`~stmid.lbh.tracker_kernel.track` (``lfilter``'s
    numbers, without importing :mod:`scipy.signal`) and other orders through
    :func:`scipy.signal.lfilter`.
    """

    def __init__(self, b: NDArray[np.float64], a: NDArray[np.float64], *, prime: bool = False) -> None:
        self.b = np.asarray(b, float) / a[0]
        self.a = np.asarray(a, float) / a[0]
        self.z = np.zeros(max(len(self.a), len(self.b)) - 1)
        self.prime = prime
        self._fresh = True

    def _start(self, x0: float) -> None:
        if self._fresh:
            if self.prime:
                self.z = steady_state(self.b, self.a) * x0
            self._fresh = False

    def step(self, x: float) -> float:
        self._start(x)
        b, a, z = self.b, self.a, self.z
        y = b[0] * x + z[0]
        n = len(z)
        for i in range(n - 1):
            z[i] = b[i + 1] * x + z[i + 1] - a[i + 1] * y
        z[n - 1] = b[n] * x - a[n] * y
        return float(y)

    def process(self, x: NDArray[np.float64]) -> NDArray[np.float64]:
        if x.size == 0:
            return x.copy()
        self._start(float(x[0]))
        if self.b.size == self.a.size == 3:
            from .tracker_kernel import track

            state = np.array([self.z[0], self.z[1], 0.0, 0.0])
            y, _ = track(x, state, ba=(self.b, self.a), lyapunov=None)
            self.z = state[:2].copy()
            return y
        # scipy.signal costs 0.85 CPU-s to import: the lock-in's filters only
        from scipy.signal import lfilter

        y, self.z = lfilter(self.b, self.a, x, zi=self.z)
        return y

    def reset(self) -> None:
        self.z[:] = 0.0
        self._fresh = True


@dataclass
class BandPass:
    """2nd-order Butterworth band-pass around ``center_hz`` (Fig. 4.1).

    The filter starts as if its input had always been equal to the first
    sample (no transient from a DC offset). The digital -3 dB edges are ``f_lo`` and ``f_hi = f_lo + width_hz`` with
    geometric centre ``center_hz`` (``f_lo f_hi = center_hz^2``); the design is
    the bilinear Butterworth of :func:`~stmid.lbh.sections.butterworth_bandpass`
    (scipy's), so the edges are exact in the digital domain.

    Parameters
    ----------
    fs_hz
        Sampling frequency in Hz.
    center_hz
        Dither frequency Omega in Hz.
    width_hz
        -3 dB bandwidth in Hz (default 300, as in the seed).
    """

    fs_hz: float
    center_hz: float
    width_hz: float = 300.0
    _iir: _IIR = field(init=False, repr=False)

    def __post_init__(self) -> None:
        if not (math.isfinite(self.width_hz) and self.width_hz > 0):
            raise InputError(f"band-pass width must be > 0 Hz, got {self.width_hz!r}")
        check_dither(self.fs_hz, self.center_hz, half_width_hz=self.width_hz / 2)
        w = self.width_hz
        f_lo = (-w + math.sqrt(w * w + 4 * self.center_hz**2)) / 2
        self.edges_hz = (f_lo, f_lo + w)
        # the geometric edges reach w^2 / (8 centre) above the arithmetic ones check_dither saw
        check_dither(self.fs_hz, self.center_hz, edges_hz=self.edges_hz)
        b, a = butterworth_bandpass(self.fs_hz, *self.edges_hz)
        self._iir = _IIR(b, a, prime=True)

    @property
    def gain_at_center(self) -> float:
        """``|H|`` at ``center_hz`` (slightly below 1 after the bilinear warping)."""
        return gain_at(self._iir.b, self._iir.a, self.center_hz, self.fs_hz)

    @property
    def ba(self) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """Numerator and denominator coefficients (z^-1 powers)."""
        return self._iir.b.copy(), self._iir.a.copy()

    def step(self, x: float) -> float:
        """Filter one sample."""
        return self._iir.step(float(x))

    def process(self, x: ArrayLike) -> NDArray[np.float64]:
        """Filter a 1-D array, continuing from the current state (compiled:
        :func:`~stmid.lbh.tracker_kernel.track`, the numbers of
        ``scipy.signal.lfilter``)."""
        x = np.asarray(x, dtype=float)
        if x.ndim != 1:
            raise InputError(f"the band-pass filters one signal at a time (1-D), got shape {x.shape}")
        return self._iir.process(x)

    def reset(self) -> None:
        """Zero the state."""
        self._iir.reset()


@dataclass
class LyapunovFilter:
    """Adaptive amplitude tracker of a known-frequency sine, eqs. (4.6)-(4.9).

    Model ``x = theta . Phi`` with ``Phi = [sin(Omega t), cos(Omega t)]`` and
    ``theta = [X cos psi, X sin psi]``; update (forward Euler of 4.8)::

        eps_k = x_k - theta_k . Phi_k
        theta_{k+1} = theta_k + gamma Ts eps_k Phi_k

    The amplitude estimate after sample k is ``|theta_{k+1}|`` (4.9). Averaged
    over a period the error dynamics are first order with rate ``gamma / 2``
    (1/s), so the estimate settles with time constant ``2 / gamma`` seconds.

    Parameters
    ----------
    fs_hz
        Sampling frequency in Hz.
    dither_hz
        Dither frequency Omega in Hz.
    gamma
        Adaptive gain in 1/s (> 0); the seed uses 30-1000.
    """

    fs_hz: float
    dither_hz: float
    gamma: float = 100.0
    theta: NDArray[np.float64] = field(default_factory=lambda: np.zeros(2))
    n: int = 0

    def __post_init__(self) -> None:
        check_dither(self.fs_hz, self.dither_hz)
        if not (math.isfinite(self.gamma) and self.gamma > 0):
            raise InputError(f"Lyapunov gain gamma must be > 0, got {self.gamma!r}")
        if self.mu >= 1.0:
            raise InputError(
                f"gamma / fs = {self.mu:g} makes the Euler update unstable",
                expected="gamma well below fs",
            )
        self.theta = np.array(self.theta, dtype=float)

    @property
    def mu(self) -> float:
        """The update's gain per sample, ``gamma / fs``."""
        return self.gamma / self.fs_hz

    @property
    def dphi(self) -> float:
        """``Omega`` in radians per sample, ``2 pi dither / fs``."""
        return TWO_PI * self.dither_hz / self.fs_hz

    def _loop(self, x: NDArray[np.float64]) -> NDArray[np.float64]:
        mu, dphi = self.mu, self.dphi
        t1, t2 = float(self.theta[0]), float(self.theta[1])
        n0 = self.n
        out = np.empty(x.size)
        sin, cos, sqrt = math.sin, math.cos, math.sqrt
        for k in range(x.size):
            ph = dphi * (n0 + k)
            s, c = sin(ph), cos(ph)
            e = x[k] - (t1 * s + t2 * c)
            t1 += mu * e * s
            t2 += mu * e * c
            out[k] = sqrt(t1 * t1 + t2 * t2)
        self.theta[0], self.theta[1] = t1, t2
        self.n = n0 + x.size
        return out

    def step(self, x: float) -> float:
        """One sample; returns the amplitude estimate X-hat."""
        return float(self._loop(np.array([float(x)]))[0])

    def process(self, x: ArrayLike) -> NDArray[np.float64]:
        """An array of samples; returns X-hat after each, continuing the state.

        Compiled (:func:`~stmid.lbh.tracker_kernel.track`): the operations of
        :meth:`_loop` (which :meth:`step` runs) in its order, so the same numbers.
        """
        from .tracker_kernel import track

        x = np.asarray(x, dtype=float).ravel()
        state = np.array([0.0, 0.0, self.theta[0], self.theta[1]])
        _, amp = track(x, state, ba=None, lyapunov=(self.mu, self.dphi, self.n))
        self.theta[0], self.theta[1] = state[2], state[3]
        self.n += x.size
        return amp

    @property
    def phase_rad(self) -> float:
        """Phase psi of the tracked sine ``X sin(Omega t + psi)`` (4.9), radians."""
        return math.atan2(float(self.theta[1]), float(self.theta[0]))

    def reset(self) -> None:
        """Zero the parameter estimate and the time index."""
        self.theta[:] = 0.0
        self.n = 0


@dataclass
class LockIn:
    """Lock-in amplifier, eqs. (4.1)-(4.5).

    The input is AC-coupled by a first-order Butterworth high-pass at
    ``ac_hz`` (started at the first sample's steady state), mixed with ``sin(Omega t)`` and ``cos(Omega t)``, and each product
    low-passed by a Butterworth filter of ``order`` with -3 dB frequency
    ``bandwidth_hz``; the amplitude is ``2 sqrt(xss^2 + xcs^2)`` (4.5), divided
    by the AC coupling's known gain at Omega so that it is the input's amplitude.

    Parameters
    ----------
    fs_hz, dither_hz
        Sampling and dither frequencies in Hz.
    bandwidth_hz
        Low-pass bandwidth in Hz (must be below ``dither_hz``; 2 Omega leaks).
    order
        Low-pass order (default 4).
    ac_hz
        AC-coupling corner in Hz (default ``dither_hz / 10``).
    """

    fs_hz: float
    dither_hz: float
    bandwidth_hz: float = 100.0
    order: int = 4
    ac_hz: float | None = None
    n: int = 0

    def __post_init__(self) -> None:
        check_dither(self.fs_hz, self.dither_hz)
        if not (math.isfinite(self.bandwidth_hz) and 0 < self.bandwidth_hz < self.dither_hz):
            raise InputError(
                f"lock-in bandwidth must be > 0 and below the dither {self.dither_hz:g} Hz, "
                f"got {self.bandwidth_hz!r}"
            )
        if self.order < 1:
            raise InputError(f"lock-in low-pass order must be >= 1, got {self.order}")
        ac = self.dither_hz / 10.0 if self.ac_hz is None else self.ac_hz
        if not (0 < ac < self.dither_hz):
            raise InputError(f"AC-coupling corner must lie in (0, {self.dither_hz:g}) Hz, got {ac!r}")
        from scipy import signal  # the lock-in's designs only (see stmid.lbh.sections)

        self._hp = _IIR(*signal.butter(1, ac, btype="highpass", fs=self.fs_hz), prime=True)
        self._scale = 2.0 / gain_at(self._hp.b, self._hp.a, self.dither_hz, self.fs_hz)
        b, a = signal.butter(self.order, self.bandwidth_hz, btype="lowpass", fs=self.fs_hz)
        self._lp_s = _IIR(b, a)
        self._lp_c = _IIR(b, a)

    def _phase(self, k: NDArray[np.float64] | int) -> NDArray[np.float64]:
        """``Omega t`` at sample(s) ``k`` (rad)."""
        return TWO_PI * self.dither_hz / self.fs_hz * k

    def step(self, x: float) -> float:
        """One sample; returns the amplitude estimate a1."""
        ph = float(self._phase(self.n))
        self.n += 1
        v = self._hp.step(float(x))
        xs = self._lp_s.step(v * math.sin(ph))
        xc = self._lp_c.step(v * math.cos(ph))
        return self._scale * math.sqrt(xs * xs + xc * xc)

    def process(self, x: ArrayLike) -> NDArray[np.float64]:
        """An array of samples; returns a1 after each, continuing the state."""
        x = np.asarray(x, dtype=float).ravel()
        ph = self._phase(np.arange(self.n, self.n + x.size, dtype=float))
        self.n += x.size
        v = self._hp.process(x)
        xs = self._lp_s.process(v * np.sin(ph))
        xc = self._lp_c.process(v * np.cos(ph))
        return self._scale * np.hypot(xs, xc)

    def reset(self) -> None:
        """Zero all filter states and the time index."""
        for f in (self._hp, self._lp_s, self._lp_c):
            f.reset()
        self.n = 0
