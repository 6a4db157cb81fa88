"""The unit-gain controller shape ``P(jw; wc)`` with ``K = ki P``.

Continuous analysis (SPEC §5, seed eq. 3.17): ``P = 1/s + 1/wc``.

Sampled-data analysis at ``fs`` (SPEC §1): the digital PI
``P_d = I(e^{jwTs}) + 1/wc`` with the integrator discretised as

* ``"backward_euler"`` (default): ``I = Ts / (1 - z^-1)``, i.e. the update
  ``u[n] = u[n-1] + ki Ts e[n]`` of a typical STM controller;
* ``"tustin"``: ``I = (Ts/2) (1 + z^-1) / (1 - z^-1)``,

times the hold ``z(s) = (1 - e^{-s Ts}) / (s Ts)`` and ``extra_delay_samples``
whole samples ``e^{-s n Ts}``. This is SPEC §2's loop ``K z G`` evaluated at
``s = jw`` below the Nyquist frequency; aliased images of ``G`` are not
added (the plant rolls off well below ``fs/2`` in the STM loops of the seed;
:mod:`stmid.pimap.aliasing` warns for a model where it does not).

Optional fixed notch filters multiply ``P``:
``N(s) = prod (s^2 + 2 zeta_z w_n s + w_n^2) / (s^2 + 2 zeta_p w_n s + w_n^2)``
with ``zeta_z = zeta_p 10^(-depth_db/20)`` (unit gain at DC and at high
frequency, ``depth_db`` attenuation at ``w_n``).

All phases are computed analytically and continuously, so the loop phase of
the maps is the plant's unwrapped phase plus :meth:`ControllerShape.phase`.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..errors import InputError
from ..loop import integrator_response
from ..units import TWO_PI

__all__ = ["ControllerShape", "Notch", "Analysis", "Discretisation"]

Analysis = Literal["continuous", "sampled"]
Discretisation = Literal["backward_euler", "tustin"]


@dataclass(frozen=True)
class Notch:
    """Fixed notch filter at ``hz`` (Hz): pole damping ``damping``, depth ``depth_db``."""

    hz: float
    damping: float = 0.1
    depth_db: float = 20.0

    def __post_init__(self) -> None:
        if not (math.isfinite(self.hz) and self.hz > 0):
            raise InputError(f"notch frequency must be > 0 Hz, got {self.hz!r}")
        if not (0 < self.damping < 1):
            raise InputError(f"notch damping must be in (0, 1), got {self.damping!r}")
        if not (math.isfinite(self.depth_db) and self.depth_db > 0):
            raise InputError(f"notch depth must be > 0 dB, got {self.depth_db!r}")

    @property
    def zero_damping(self) -> float:
        """Damping of the notch zeros, ``damping * 10^(-depth_db/20)``."""
        return self.damping * 10.0 ** (-self.depth_db / 20.0)

    def response(self, w: NDArray[np.float64]) -> tuple[NDArray[np.complex128], NDArray[np.float64]]:
        """``(N(jw), continuous phase in rad)``."""
        x = w / (TWO_PI * self.hz)
        num = 1.0 - x * x + 2j * self.zero_damping * x
        den = 1.0 - x * x + 2j * self.damping * x
        ph = np.arctan2(2 * self.zero_damping * x, 1 - x * x) - np.arctan2(2 * self.damping * x, 1 - x * x)
        return num / den, ph


@dataclass(frozen=True)
class ControllerShape:
    """``P(jw; wc)`` such that the controller is ``K = ki P`` (see module doc).

    Parameters
    ----------
    analysis
        ``"continuous"`` (seed) or ``"sampled"`` (digital PI, hold, delay).
    fs_hz
        Sampling frequency in Hz (sampled analysis only).
    discretisation
        Integrator discretisation of the digital PI.
    extra_delay_samples
        Whole-sample computation delay (sampled analysis only).
    notches
        Fixed notch filters in series with the PI.
    """

    analysis: Analysis = "continuous"
    fs_hz: float | None = None
    discretisation: Discretisation = "backward_euler"
    extra_delay_samples: int = 0
    notches: tuple[Notch, ...] = ()

    def __post_init__(self) -> None:
        if self.analysis not in ("continuous", "sampled"):
            raise InputError(f"unknown analysis {self.analysis!r}", expected="'continuous' or 'sampled'")
        if self.discretisation not in ("backward_euler", "tustin"):
            raise InputError(
                f"unknown discretisation {self.discretisation!r}", expected="'backward_euler' or 'tustin'"
            )
        if self.analysis == "sampled":
            if self.fs_hz is None or not (math.isfinite(self.fs_hz) and self.fs_hz > 0):
                raise InputError(f"sampled analysis needs fs_hz > 0, got {self.fs_hz!r}")
            if self.extra_delay_samples < 0:
                raise InputError(f"extra_delay_samples must be >= 0, got {self.extra_delay_samples}")
        elif self.extra_delay_samples:
            raise InputError("extra_delay_samples needs sampled analysis")
        object.__setattr__(self, "notches", tuple(self.notches))

    @property
    def nyquist_hz(self) -> float:
        """``fs/2`` (infinite for continuous analysis)."""
        return math.inf if self.analysis == "continuous" else 0.5 * float(self.fs_hz)

    def _pi(self, w: NDArray[np.float64], wc: NDArray[np.float64]) -> NDArray[np.complex128]:
        if self.analysis == "continuous":
            return integrator_response(w) + 1.0 / wc
        return integrator_response(w, self.discretisation, self.fs_hz) + 1.0 / wc

    def _filter(self, w: NDArray[np.float64]) -> tuple[NDArray[np.complex128], NDArray[np.float64]] | None:
        """Hold, delay and notches in series with the PI, or None when there
        are none (continuous analysis without notches: ``P`` is the PI alone)."""
        if self.analysis == "continuous" and not self.notches:
            return None
        h = np.ones(w.shape, dtype=complex)
        ph = np.zeros(w.shape)
        if self.analysis == "sampled":
            ts = 1.0 / float(self.fs_hz)
            half = 0.5 * w * ts
            lag = half + self.extra_delay_samples * w * ts
            h = h * (np.sinc(half / np.pi) * np.exp(-1j * lag))
            ph = ph - lag
        for n in self.notches:
            hn, pn = n.response(w)
            h, ph = h * hn, ph + pn
        return h, ph

    def response(
        self, w_rad_s: ArrayLike, wc_rad_s: ArrayLike
    ) -> tuple[NDArray[np.complex128], NDArray[np.float64]]:
        """``P`` and its continuous phase (rad), broadcast over ``w`` and ``wc``.

        Parameters
        ----------
        w_rad_s
            Angular frequencies, rad/s (below the Nyquist frequency when sampled).
        wc_rad_s
            PI corner frequencies, rad/s, broadcastable against ``w_rad_s``.
        """
        w = np.asarray(w_rad_s, dtype=float)
        wc = np.asarray(wc_rad_s, dtype=float)
        pi = self._pi(w, wc)
        filt = self._filter(w)
        if filt is None:
            return pi, np.angle(pi)
        return pi * filt[0], np.angle(pi) + filt[1]

    def value(self, w_rad_s: ArrayLike, wc_rad_s: ArrayLike) -> NDArray[np.complex128]:
        """``P`` alone (what :meth:`response` returns first, without the phase)."""
        w = np.asarray(w_rad_s, dtype=float)
        pi = self._pi(w, np.asarray(wc_rad_s, dtype=float))
        filt = self._filter(w)
        return pi if filt is None else pi * filt[0]

    def magnitude_range(
        self, w_lo: NDArray[np.float64], w_hi: NDArray[np.float64], wc_rad_s: NDArray[np.float64]
    ) -> tuple[NDArray[np.float64], NDArray[np.float64]] | None:
        """Smallest and largest ``|P|`` over ``[w_lo, w_hi]`` (below the Nyquist
        frequency), or None with notches.

        Without notches ``|P|`` falls with ``w``: ``|1/(j w) + 1/wc|^2 = 1/w^2 +
        1/wc^2``; the digital integrators add ``(Ts/2 cot(w Ts/2))^2`` to a
        constant, and the hold's ``sinc`` falls on ``(0, fs/2)``. So the extremes
        are ``|P(w_hi)|`` and ``|P(w_lo)|``. A notch's modulus dips and rises.
        """
        if self.notches:
            return None
        return np.abs(self.value(w_hi, wc_rad_s)), np.abs(self.value(w_lo, wc_rad_s))

    def describe(self) -> str:
        """One-line description for reports and plot titles."""
        if self.analysis == "continuous":
            text = "continuous PI"
        else:
            text = f"digital PI ({self.discretisation.replace('_', ' ')}) at {self.fs_hz:g} Hz + hold"
            if self.extra_delay_samples:
                text += f" + {self.extra_delay_samples} sample delay"
        if self.notches:
            text += " + notch " + ", ".join(f"{n.hz:g} Hz" for n in self.notches)
        return text

    @classmethod
    def make(
        cls,
        *,
        analysis: Analysis = "continuous",
        fs_hz: float | None = None,
        discretisation: Discretisation = "backward_euler",
        extra_delay_samples: int = 0,
        notch_hz: Sequence[float] = (),
        notch_damping: float = 0.1,
        notch_depth_db: float = 20.0,
    ) -> ControllerShape:
        """Build a shape from plain settings (notches share damping and depth)."""
        notches = tuple(Notch(float(f), notch_damping, notch_depth_db) for f in notch_hz)
        return cls(analysis, fs_hz, discretisation, extra_delay_samples, notches)

    @classmethod
    def resolve(cls, controller: ControllerShape | None) -> ControllerShape:
        """``controller``, or the default shape (continuous analysis, no notch)
        when None: what ``pi_map``, ``ki_crit_vs_dc_gain`` and
        ``robust_pi_design`` do with their ``controller`` argument."""
        if controller is None:
            return cls.make()
        if not isinstance(controller, ControllerShape):
            raise InputError(
                f"controller must be a ControllerShape, got {type(controller).__name__}",
                expected='ControllerShape.make(analysis="sampled", fs_hz=..., notch_hz=(...), ...)',
            )
        return controller
