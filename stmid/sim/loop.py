"""Time stepping of the nonlinear STM Z loop at ``fs`` (SPEC §1, §6).

One sample ``n`` of the loop, in order:

1. ``y[n] = ln(ADC(V[n]))`` — the pre-amplifier output ``V`` sampled at
   ``t_n`` and quantised (20 bits over +-10.24 V by default);
2. ``e[n] = ln(R i_d) + r[n] - y[n]``, ``w[n] = clip(PI(e)[n] + u[n])`` — the
   digital PI (:mod:`.controller`) and the D/A range;
3. over ``[t_n, t_{n+1})`` the held, delayed command drives the mechanical
   path exactly (:func:`.plant.sample_path`); the tip displacement is
   evaluated at Gauss nodes, the junction (eq. 3.1) turns each into a
   current, and the pre-amplifier's first-order filter integrates the current
   with the same quadrature (4 Gauss nodes on each side of the delay's step) to give
   ``V[n+1]``, plus input noise, clipped at saturation.

The small-signal linearisation of these steps is the exact zero-order-hold
discretisation of ``G(s)`` (with its delay) up to the quadrature error, below
1e-5 relative for the reference scanners; :meth:`StmLoop.linear_frfs` gives
that discrete-time truth.

Speed: the loop is sequential in time, so it is vectorised across *lanes*:
independent runs stepped together, one matrix product per sample for the
whole linear state (mechanics and the delay line). See :func:`run_block`
(recordings, scans, self-tuning). Swept-sine experiments use the compiled
engine of :mod:`.kernel`, which does the same per-sample arithmetic.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Literal

import numpy as np
from numpy.typing import NDArray

from ..errors import InputError
from ..model import ResonantModel
from ..physics import DEFAULT_FS_HZ, K_TUNNEL
from ..units import TWO_PI
from ..validate import is_integer
from .controller import DigitalPI
from .crash import TipCrash
from .junction import Adc, Junction, PreAmp
from .plant import (
    A_H_DEFAULT,
    MechanicalPath,
    SampledPath,
    augmented_discrete,
    cascade_state_space,
    discrete_response,
    sample_path,
    split_preamp_pole,
)

__all__ = ["StmLoop", "LaneState", "run_block", "default_ki", "BlockOutput", "Recording", "simulate", "zoh_response"]

#: Loop bandwidth aimed at by :func:`default_ki` (Table 4.1: ~200 Hz).
DEFAULT_BANDWIDTH_HZ = 200.0
#: PI corner used by default (Fig. 3.11: wc = 10 krad/s).
DEFAULT_WC_RAD_S = 1.0e4


@dataclass(frozen=True, eq=False)
class StmLoop:
    """The simulated STM Z loop: components and precomputed stepping matrices.

    Build it with :meth:`from_model`. All fields are read-only.

    Attributes
    ----------
    model
        Plant model the mechanics were built from (its DC gain holds at
        ``phi_nominal_ev``).
    fs_hz
        Sampling frequency of A/D, PI and D/A (Hz).
    junction, preamp, adc, pi
        Components.
    mechanics
        Mechanical path (command V to displacement Å, delay, ``gamma``).
    path
        Its exact sampled form.
    phi_nominal_ev
        Barrier height at which ``model``'s DC gain holds (sets ``gamma``).
    w_limit_v
        D/A output range (+-V); the integrator itself is not clamped.
    drift_a_per_s
        Linear gap drift ``d0`` (Å/s).
    topography_a, topography_hz
        Sinusoidal surface corrugation ``h`` seen while scanning (Å, Hz).
    """

    model: ResonantModel
    fs_hz: float
    junction: Junction
    preamp: PreAmp
    adc: Adc
    pi: DigitalPI
    mechanics: MechanicalPath
    path: SampledPath
    phi_nominal_ev: float
    w_limit_v: float
    drift_a_per_s: float
    topography_a: float
    topography_hz: float
    _engine: dict = field(repr=False, default_factory=dict)

    # ------------------------------------------------------------ building
    @classmethod
    def from_model(
        cls,
        model: ResonantModel,
        *,
        fs_hz: float = DEFAULT_FS_HZ,
        ki: float | None = None,
        wc_rad_s: float = DEFAULT_WC_RAD_S,
        junction: Junction | None = None,
        preamp_gain_v_per_a: float = 1e9,
        preamp_pole_hz: float | None = None,
        preamp_saturation_v: float = 10.0,
        preamp_noise_a_per_rthz: float = 5e-15,
        adc: Adc | None = None,
        a_h: float = A_H_DEFAULT,
        phi_nominal_ev: float = 4.0,
        w_limit_v: float = 10.0,
        drift_a_per_s: float = 0.002,
        topography_a: float = 0.0,
        topography_hz: float = 0.0,
    ) -> StmLoop:
        """Simulator of the loop whose small-signal plant is ``model``.

        Parameters
        ----------
        model
            Plant ``G(s)`` (SPEC §3), true sign; DC gain valid at
            ``phi_nominal_ev``. Its highest stable real pole (or
            ``preamp_pole_hz``) becomes the pre-amplifier bandwidth.
        fs_hz
            Sampling frequency (Hz).
        ki, wc_rad_s
            PI gains (eq. 3.17); ``ki=None`` picks :func:`default_ki`.
        junction
            Junction parameters; its ``phi_ev`` may differ from
            ``phi_nominal_ev``, scaling the loop gain by
            ``sqrt(phi/phi_nominal)`` (eq. 3.16).
        preamp_gain_v_per_a, preamp_pole_hz, preamp_saturation_v, preamp_noise_a_per_rthz
            Pre-amplifier (:class:`~.junction.PreAmp`).
        adc
            A/D converter (default 20 bits, +-10.24 V).
        a_h
            High-voltage amplifier gain (13.5 in the seed).
        phi_nominal_ev
            LBH at which ``model.dc_gain`` holds; with it eq. (3.16) gives the
            piezo sensitivity ``gamma = -C / (1.025 sqrt(phi) A_H)``.
        w_limit_v
            D/A range (+-V).
        drift_a_per_s, topography_a, topography_hz
            Disturbances ``d0 = drift t`` and ``h = a sin(2 pi f t)`` (eq. 3.4).
        """
        if not isinstance(model, ResonantModel):  # a model's dict gave an AttributeError
            raise InputError(f"the simulator needs a ResonantModel, got {type(model).__name__}",
                             expected="ResonantModel.from_dict(d) or read_model(path)")
        fs_hz = float(fs_hz)
        if not (math.isfinite(fs_hz) and fs_hz > 0):
            raise InputError(f"fs_hz must be finite and > 0, got {fs_hz!r}")
        junction = junction or Junction()
        adc = adc or Adc()
        for name, v in (("phi_nominal_ev", phi_nominal_ev), ("a_h", a_h), ("w_limit_v", w_limit_v)):
            if not (math.isfinite(v) and v > 0):
                raise InputError(f"{name} must be finite and > 0, got {v!r}")
        for name, v in (("drift_a_per_s", drift_a_per_s), ("topography_a", topography_a), ("topography_hz", topography_hz)):
            if not math.isfinite(v) or (name != "drift_a_per_s" and v < 0):
                raise InputError(f"{name} must be finite{'' if name == 'drift_a_per_s' else ' and >= 0'}, got {v!r}")
        pole_hz, rest = split_preamp_pole(model, preamp_pole_hz)
        preamp = PreAmp(preamp_gain_v_per_a, pole_hz, preamp_saturation_v, preamp_noise_a_per_rthz)
        k_nom = K_TUNNEL * math.sqrt(phi_nominal_ev)
        mech = MechanicalPath.from_model(rest, k_per_a=k_nom, a_h=a_h)
        ts = 1.0 / fs_hz
        path = sample_path(mech.ss, delay_s=mech.delay_s, ts_s=ts)
        if ki is None:
            ki = default_ki(model, wc_rad_s=wc_rad_s, fs_hz=fs_hz)
        _check_pi_sign(model, ki)
        pi = DigitalPI(ki, wc_rad_s, fs_hz)
        loop = cls(
            model=model,
            fs_hz=fs_hz,
            junction=junction,
            preamp=preamp,
            adc=adc,
            pi=pi,
            mechanics=mech,
            path=path,
            phi_nominal_ev=float(phi_nominal_ev),
            w_limit_v=float(w_limit_v),
            drift_a_per_s=float(drift_a_per_s),
            topography_a=float(topography_a),
            topography_hz=float(topography_hz),
        )
        loop._engine.update(_engine_matrices(loop))
        return loop

    def with_pi(self, *, ki: float, wc_rad_s: float) -> StmLoop:
        """The same loop with other PI gains."""
        from dataclasses import replace

        _check_pi_sign(self.model, ki)
        new = replace(self, pi=DigitalPI(ki, wc_rad_s, self.fs_hz), _engine={})
        new._engine.update(_engine_matrices(new))
        return new

    # ------------------------------------------------------------ linear truth
    @property
    def ts_s(self) -> float:
        return 1.0 / self.fs_hz

    @property
    def plant_model(self) -> ResonantModel:
        """Small-signal plant at the junction's ``phi``: ``model`` with its DC
        gain scaled by ``sqrt(phi / phi_nominal)`` (eq. 3.16)."""
        scale = math.sqrt(self.junction.phi_ev / self.phi_nominal_ev)
        from dataclasses import replace

        return replace(self.model, dc_gain=self.model.dc_gain * scale)

    def _plant_discrete(self) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
        if "plant_d" not in self._engine:
            full = self.plant_model
            ss = cascade_state_space(_without_delay(full))
            p = sample_path(ss, delay_s=full.delay_s, ts_s=self.ts_s)
            a, b, c, _ = augmented_discrete(p, ss.c, ss.d)
            self._engine["plant_d"] = (a, b, c)
        return self._engine["plant_d"]

    def plant_discrete_response(self, f_hz: NDArray[np.float64]) -> NDArray[np.complex128]:
        """``G_d(exp(j w Ts))``: exact zero-order-hold discretisation of the
        small-signal plant (delay included), from command ``w[n]`` to
        ``y[n]``. It is SPEC's ``z(s) G(s)`` up to aliasing."""
        a, b, c = self._plant_discrete()
        return discrete_response(a, b, c, np.asarray(f_hz, dtype=float), self.ts_s)

    def linear_frfs(
        self, f_hz: NDArray[np.float64], *, record: Literal["digital", "analog"] = "digital"
    ) -> dict[str, NDArray[np.complex128]]:
        """Small-signal closed-loop responses of the simulated loop (SPEC §2).

        The injections r and u are digital sequences added inside the
        controller. With ``record="digital"`` y and w are recorded as the
        controller's sequences, so SPEC's ``z K z`` and ``z G`` are the
        sampled-data ``K_d`` and ``G_d`` and the outer conversions are 1:
        ``r2w = K_d S``, ``r2y = K_d G_d S``, ``u2w = S``, ``u2y = G_d S`` with
        ``S = 1/(1 + K_d G_d)``; then ``u2y/u2w = G_d ~ z G`` (eq. 3.9, up to
        aliasing).

        With ``record="analog"`` an analyzer records the held D/A output (its
        component at ``w`` is ``z(jw)`` times the sequence's) and the
        pre-amplifier output normalised by its DC level (``G(jw)`` times the
        analog command): ``r2w = z K_d S``, ``r2y = G z K_d S``,
        ``u2w = z S``, ``u2y = G z S``; then ``u2y/u2w = G`` exactly.
        """
        f = np.asarray(f_hz, dtype=float)
        g = self.plant_discrete_response(f)
        k = self.pi.response(f)
        s = 1.0 / (1.0 + k * g)
        if record == "digital":
            return {"r2w": k * s, "r2y": k * g * s, "u2w": s, "u2y": g * s}
        if record != "analog":
            raise InputError(f"record must be 'digital' or 'analog', got {record!r}")
        z = zoh_response(f, self.ts_s)
        gc = self.plant_model.response(f).h
        return {"r2w": z * k * s, "r2y": gc * z * k * s, "u2w": z * s, "u2y": gc * z * s}

    def closed_loop_poles(self) -> NDArray[np.complex128]:
        """Eigenvalues of the linearised discrete closed loop (stable if all |.| < 1)."""
        a, b, c = self._plant_discrete()
        return _closed_loop_poles(a, b, c, self.pi)

    # ------------------------------------------------------------ operating point
    @property
    def log_setpoint(self) -> float:
        """``ln(R i_d)`` (the log set-point, nepers of V)."""
        return math.log(self.preamp.gain_v_per_a * self.junction.current_setpoint_a)

    @property
    def mech_gain_a_per_v(self) -> float:
        """DC displacement per command volt (Å/V) = ``-A_H gamma``."""
        return self.model.dc_gain / (K_TUNNEL * math.sqrt(self.phi_nominal_ev))

    def disturbance_a(self, t_s: NDArray[np.float64], *, out: NDArray[np.float64] | None = None) -> NDArray[np.float64]:
        """``d0 + h`` (Å) at times ``t_s``: drift plus topography (eq. 3.4);
        written into ``out`` if given (which may be ``t_s`` itself)."""
        t = np.asarray(t_s, dtype=float)
        topo = None
        if self.topography_a > 0 and self.topography_hz > 0:
            topo = self.topography_a * np.sin(TWO_PI * self.topography_hz * t)
        out = np.multiply(t, self.drift_a_per_s, out=out)
        if topo is not None:
            out += topo
        return out

    def equilibrium_command_v(self, disturbance_a: NDArray[np.float64]) -> NDArray[np.float64]:
        """Command (V) that holds the set-point gap against ``d0 + h`` (Å)."""
        return -np.asarray(disturbance_a, dtype=float) / self.mech_gain_a_per_v

    def gap_a(self, log_ratio: NDArray[np.float64]) -> NDArray[np.float64]:
        """Gap (Å) from ``ln(i / i_d)`` (eq. 3.1 inverted)."""
        return self.junction.gap_setpoint_a - np.asarray(log_ratio) / self.junction.k_per_a

    def new_lanes(self, w0_v: NDArray[np.float64]) -> LaneState:
        """Lanes at equilibrium for held commands ``w0_v`` (shape (L,))."""
        w0 = np.asarray(w0_v, dtype=float)
        e = self._engine
        st = LaneState(
            f=np.outer(w0, e["f_unit"]),
            s=w0 / self.pi.ki,
            v=np.full(w0.shape, e["v_set"]),
        )
        return st

    def reset_lanes(self, st: LaneState, lanes: NDArray[np.intp], w0_v: NDArray[np.float64]) -> None:
        """Put ``lanes`` of ``st`` back to equilibrium for commands ``w0_v``."""
        e = self._engine
        st.f[lanes] = np.outer(w0_v, e["f_unit"])
        st.s[lanes] = w0_v / self.pi.ki
        st.v[lanes] = e["v_set"]


def zoh_response(f_hz: NDArray[np.float64], ts_s: float) -> NDArray[np.complex128]:
    """SPEC §1 hold model ``z(jw) = (1 - exp(-jw Ts)) / (jw Ts)``."""
    x = 1j * TWO_PI * np.asarray(f_hz, dtype=float) * ts_s
    return (1.0 - np.exp(-x)) / x


def _without_delay(m: ResonantModel) -> ResonantModel:
    from dataclasses import replace

    return replace(m, delay_s=0.0)


def _closed_loop_poles(a, b, c, pi: DigitalPI) -> NDArray[np.complex128]:
    m = a.shape[0]
    # w = ki (s - c1 y) with y = c xi ; xi' = a xi + b w ; s' = s - Ts y
    c1 = pi.direct_gain
    acl = np.zeros((m + 1, m + 1))
    acl[:m, :m] = a - pi.ki * c1 * np.outer(b, c)
    acl[:m, m] = pi.ki * b
    acl[m, :m] = -pi.ts_s * c
    acl[m, m] = 1.0
    return np.linalg.eigvals(acl)


def default_ki(model: ResonantModel, *, wc_rad_s: float = DEFAULT_WC_RAD_S, fs_hz: float = DEFAULT_FS_HZ,
               bandwidth_hz: float = DEFAULT_BANDWIDTH_HZ, margin: float = 2.0) -> float:
    """A safe default integral gain for ``model`` (signed like its DC gain).

    Starts from ``ki = 2 pi f_bw / |C|`` (loop crossover at the bandwidth of
    Table 4.1, 200 Hz) and lowers it by steps of 1.25 until the sampled-data
    loop stays stable at ``margin`` times that gain (a gain margin of at least
    ``margin``).
    """
    ss = cascade_state_space(_without_delay(model))
    p = sample_path(ss, delay_s=model.delay_s, ts_s=1.0 / fs_hz)
    a, b, c, _ = augmented_discrete(p, ss.c, ss.d)
    ki = math.copysign(TWO_PI * bandwidth_hz / abs(model.dc_gain), model.dc_gain)
    for _ in range(60):
        if np.max(np.abs(_closed_loop_poles(a, b, c, DigitalPI(margin * ki, wc_rad_s, fs_hz)))) < 1.0:
            return float(ki)
        ki /= 1.25
    raise InputError(f"no stable PI gain found for model {model.name!r} with wc = {wc_rad_s:g} rad/s")


@dataclass
class LaneState:
    """Mutable state of ``L`` lanes: linear state ``f`` (L, nF) =
    [mechanics x, w[n], w[n-1], ..., w[n-kd-1]], PI integrator ``s`` (L,) and
    pre-amplifier output ``v`` (L,) in V."""

    f: NDArray[np.float64]
    s: NDArray[np.float64]
    v: NDArray[np.float64]


@dataclass(frozen=True)
class BlockOutput:
    """Recorded signals of a block: ``y`` (ln V) and ``w`` (command, V),
    shape (C, L), and ``nodes`` (L, C, q + 1), the current ``i/i_d`` at the
    Gauss nodes of each sampling interval and at its end (for crash
    detection and the analog lock-in)."""

    y: NDArray[np.float64]
    w: NDArray[np.float64]
    nodes: NDArray[np.float64]

    @property
    def peak_log_ratio(self) -> NDArray[np.float64]:
        """(C, L) largest ``ln(i/i_d)`` over each sampling interval."""
        with np.errstate(divide="ignore", invalid="ignore"):
            return np.log(self.nodes.max(axis=2)).T


def _engine_matrices(loop: StmLoop) -> dict:
    p = loop.path
    n, kd, q = p.order, p.kd, p.sigma_s.size
    nf = n + kd + 2
    k = loop.junction.k_per_a
    m = np.zeros((nf, nf + q + 1))
    iw = n  # column of w[n]; w[n-j] sits at n + j
    m[:n, :n] = p.phi.T
    m[iw + kd, :n] += p.gam_new
    m[iw + kd + 1, :n] += p.gam_old
    for j in range(1, kd + 2):
        m[iw + j - 1, iw + j] = 1.0
    # node log-current ratios k * d_tp(t_n + sigma_q) and the end-of-interval value
    m[:n, nf:nf + q] = k * p.c_x.T
    m[iw + kd, nf:nf + q] += k * p.g_new
    m[iw + kd + 1, nf:nf + q] += k * p.g_old
    m[:n, nf + q] = k * p.c_end
    m[iw + kd, nf + q] += k * p.g_end
    m[iw + kd + 1, nf + q] += k * p.g_end_old
    v_set = loop.preamp.gain_v_per_a * loop.junction.current_setpoint_a
    ts = loop.ts_s
    if loop.preamp.pole_hz is not None:
        wp = TWO_PI * loop.preamp.pole_hz
        a_pre = math.exp(-wp * ts)
        w_nodes = v_set * wp * np.exp(-wp * (ts - p.sigma_s)) * p.weights_s
        w_r = np.concatenate([w_nodes, [0.0]])
        noise_gain = (1.0 - a_pre) * loop.preamp.gain_v_per_a
    else:
        a_pre = 0.0
        w_r = np.zeros(q + 1)
        w_r[-1] = v_set
        noise_gain = loop.preamp.gain_v_per_a
    # equilibrium of the linear state for a held unit command (d_tp at DC = mech gain)
    x_unit = np.linalg.solve(np.eye(n) - p.phi, p.gam_new + p.gam_old) if n else np.zeros(0)
    f_unit = np.concatenate([x_unit, np.ones(kd + 2)])
    return {
        "m": m,
        "nf": nf,
        "iw": iw,
        "w_r": w_r,
        "a_pre": a_pre,
        "v_set": v_set,
        "f_unit": f_unit,
        "noise_std_v": noise_gain * loop.preamp.noise_a_per_rthz * math.sqrt(loop.fs_hz / 2.0),
    }


class _Stepper:
    """The per-sample arithmetic of the loop, shared by :func:`run_block` and
    :func:`stmid.sim.selftune.run_tuned_block` (so the ADC, PI output and plant
    steps exist once). Operates on lanes in place where possible; the order of
    floating-point operations is that of the original loop."""

    __slots__ = ("m", "nf", "iw", "w_r", "a_pre", "inv_lsb", "ln_lsb", "qmax", "quantise",
                 "ki", "c1", "ts", "wlim", "vsat")

    def __init__(self, loop: StmLoop) -> None:
        e = loop._engine
        self.m, self.nf, self.iw, self.w_r, self.a_pre = e["m"], e["nf"], e["iw"], e["w_r"], e["a_pre"]
        lsb = loop.adc.lsb_v
        self.inv_lsb, self.ln_lsb, self.qmax = 1.0 / lsb, math.log(lsb), loop.adc.max_code
        self.quantise = loop.adc.bits is not None
        self.ki, self.c1, self.ts = loop.pi.ki, loop.pi.direct_gain, loop.ts_s
        self.wlim, self.vsat = loop.w_limit_v, loop.preamp.saturation_v

    @property
    def n_nodes(self) -> int:
        """Quadrature nodes per interval (columns of the junction output)."""
        return self.m.shape[1] - self.nf

    def measure(self, v: NDArray[np.float64]) -> NDArray[np.float64]:
        """``y = ln(ADC(V))``: quantise (if the ADC has bits), clip to >= 1 LSB, log."""
        if self.quantise:
            y = np.rint(v * self.inv_lsb)
            np.maximum(y, 1.0, out=y)
            np.minimum(y, self.qmax, out=y)
        else:
            y = np.maximum(v * self.inv_lsb, 1.0)
        np.log(y, out=y)
        y += self.ln_lsb
        return y

    def command(self, e: NDArray[np.float64], s: NDArray[np.float64], u: NDArray[np.float64]) -> NDArray[np.float64]:
        """PI output ``clip(ki (c1 e + s) + u)`` for the (scaled) error ``e``."""
        w = e * self.c1
        w += s
        w *= self.ki
        w += u
        np.maximum(w, -self.wlim, out=w)
        np.minimum(w, self.wlim, out=w)
        return w

    def advance(
        self,
        f: NDArray[np.float64],
        w: NDArray[np.float64],
        v: NDArray[np.float64],
        disturbance_log: NDArray[np.float64],
        noise_v: NDArray[np.float64],
        k_ratio: NDArray[np.float64] | None = None,
    ) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
        """One interval of mechanics, junction and pre-amp: returns the new
        linear state, the node currents (relative) and ``V[n+1]``."""
        f[:, self.iw] = w
        out = f @ self.m
        f_new = out[:, : self.nf]
        arg = out[:, self.nf :]
        if k_ratio is not None:
            arg *= k_ratio[:, None]
        arg += disturbance_log[:, None]
        np.exp(arg, out=arg)
        v_new = arg @ self.w_r
        v_new += self.a_pre * v
        v_new += noise_v
        np.maximum(v_new, -self.vsat, out=v_new)
        np.minimum(v_new, self.vsat, out=v_new)
        return f_new, arg, v_new


def run_block(
    loop: StmLoop,
    st: LaneState,
    *,
    setpoint: NDArray[np.float64],
    command: NDArray[np.float64],
    disturbance_log: NDArray[np.float64],
    noise_v: NDArray[np.float64],
    resets: dict[int, tuple[NDArray[np.intp], NDArray[np.float64]]] | None = None,
) -> BlockOutput:
    """Advance ``L`` lanes by ``C`` samples in place.

    Parameters
    ----------
    loop
        The loop.
    st
        Lane state, updated in place.
    setpoint
        (C, L) log set-point ``ln(R i_d) + r[n]`` (nepers).
    command
        (C, L) command injection ``u[n]`` (V).
    disturbance_log
        (C, L) ``k (d0 + h)`` at each sample (nepers), held over the interval.
    noise_v
        (C, L) pre-amplifier noise added to ``V[n+1]`` (V).
    resets
        ``{c: (lanes, w0)}``: before step ``c`` put ``lanes`` at equilibrium
        for commands ``w0`` (a new run starting in those lanes).
    Returns
    -------
    BlockOutput
        ``y``, ``w`` (C, L) and the node currents (L, C, q + 1).
    """
    step = _Stepper(loop)
    n_steps, n_lanes = setpoint.shape
    ts = step.ts
    y_out = np.empty((n_steps, n_lanes))
    w_out = np.empty((n_steps, n_lanes))
    nodes_out = np.empty((n_lanes, n_steps, step.n_nodes))
    resets = resets or {}
    f, s, v = st.f, st.s, st.v
    with np.errstate(over="ignore", invalid="ignore"):
        for i in range(n_steps):
            if i in resets:
                st.f, st.s, st.v = f, s, v
                loop.reset_lanes(st, *resets[i])
                f, s, v = st.f, st.s, st.v
            y = step.measure(v)
            err = setpoint[i] - y
            w = step.command(err, s, command[i])
            s = s + ts * err
            f, arg, v = step.advance(f, w, v, disturbance_log[i], noise_v[i])
            nodes_out[:, i] = arg
            y_out[i] = y
            w_out[i] = w
    st.f, st.s, st.v = f, s, v
    return BlockOutput(y_out, w_out, nodes_out)


@dataclass(frozen=True)
class Recording:
    """Result of :func:`simulate`: ``t_s`` (N,), and ``y``, ``w``,
    ``gap_min_a`` (N, L) per lane (``gap_min_a``: smallest gap in Å over each
    sampling interval)."""

    t_s: NDArray[np.float64]
    y: NDArray[np.float64]
    w: NDArray[np.float64]
    gap_min_a: NDArray[np.float64]


def simulate(
    loop: StmLoop,
    *,
    r: NDArray[np.float64] | None = None,
    u: NDArray[np.float64] | None = None,
    n_steps: int | None = None,
    seed: int | None = 0,
    t0_s: float = 0.0,
    chunk: int = 4096,
) -> Recording:
    """Run the loop from equilibrium with injections ``r`` and/or ``u``.

    Parameters
    ----------
    loop
        The loop.
    r, u
        Set-point injection (nepers) and command injection (V), shape (N,)
        or (N, L) for ``L`` independent lanes; missing ones are zero.
    n_steps
        Number of samples when neither ``r`` nor ``u`` is given.
    seed
        Seed of the pre-amplifier noise (``None``: fresh entropy).
    t0_s
        Time of the first sample on the disturbance timeline (s).
    chunk
        Samples per block (memory only; results do not depend on it).

    Raises
    ------
    TipCrash
        When a lane's gap falls below the junction's crash floor; the run
        stops at the end of that block and nothing is returned.
    """
    arrays = [np.asarray(x, dtype=float) for x in (r, u) if x is not None]
    for name, x in (("r", r), ("u", u)):
        bad = np.flatnonzero(~np.isfinite(np.asarray(x, dtype=float))) if x is not None else ()
        if len(bad):  # a NaN ran into a "tip crash, gap -inf" (exit 3)
            raise InputError(f"{name} must be finite: sample {int(bad[0])} is not ({len(bad)} such samples)")
    if arrays:
        try:
            shape = np.broadcast_shapes(*[a.shape for a in arrays])
        except ValueError:
            raise InputError(f"r and u have shapes {arrays[0].shape} and {arrays[1].shape}",
                             expected="one shape, (steps,) or (steps, lanes)") from None
    elif n_steps is not None:
        if not is_integer(n_steps) or n_steps < 1:
            raise InputError(f"n_steps must be an integer >= 1, got {n_steps!r}")
        shape = (int(n_steps),)
    else:
        raise InputError("give r, u or n_steps")
    if len(shape) not in (1, 2) or shape[0] < 1:
        raise InputError(f"r/u must be of shape (steps,) or (steps, lanes) with steps >= 1, got {shape}")
    squeeze = len(shape) == 1
    n, lanes = shape[0], (1 if squeeze else shape[1])
    rr = np.zeros((n, lanes)) if r is None else np.broadcast_to(np.asarray(r, float).reshape(n, -1), (n, lanes))
    uu = np.zeros((n, lanes)) if u is None else np.broadcast_to(np.asarray(u, float).reshape(n, -1), (n, lanes))
    rng = np.random.default_rng(seed)
    t = t0_s + np.arange(n) * loop.ts_s
    dist = loop.disturbance_a(t)
    st = loop.new_lanes(np.full(lanes, float(loop.equilibrium_command_v(dist[:1])[0])))
    k = loop.junction.k_per_a
    crash = loop.junction.crash_log_ratio
    ys, ws, gs = [], [], []
    std = loop._engine["noise_std_v"]
    for i0 in range(0, n, chunk):
        i1 = min(n, i0 + chunk)
        c = i1 - i0
        noise = rng.standard_normal((c, lanes)) * std if std > 0 else np.zeros((c, lanes))
        out = run_block(
            loop,
            st,
            setpoint=loop.log_setpoint + rr[i0:i1],
            command=uu[i0:i1],
            disturbance_log=np.repeat((k * dist[i0:i1])[:, None], lanes, axis=1),
            noise_v=noise,
        )
        peak = out.peak_log_ratio
        bad = ~(peak <= crash)
        if bad.any():
            step, lane = np.unravel_index(int(np.argmax(bad)), bad.shape)
            pk = peak[step, lane]
            raise TipCrash(
                t_s=float(t[i0 + step]),
                gap_a=float(loop.gap_a(pk)) if np.isfinite(pk) else float("-inf"),
                floor_a=loop.junction.crash_gap_a,
                where=f"lane {lane}, sample {i0 + step}",
                why="the injected signal or a disturbance drove the tip into the sample",
            )
        ys.append(out.y)
        ws.append(out.w)
        gs.append(loop.gap_a(peak))
    y, w, g = (np.concatenate(a) for a in (ys, ws, gs))
    if squeeze:
        y, w, g = y[:, 0], w[:, 0], g[:, 0]
    return Recording(t, y, w, g)


def _check_pi_sign(model: ResonantModel, ki: float) -> None:
    """Refuse a ``ki`` whose sign is not that of the plant's DC gain ``C``:
    ``K G`` is then positive feedback at low frequency and the tip runs
    away (SPEC §1: the controller's sign matches the plant's; Omicron's C and
    ki are both negative)."""
    if math.isfinite(float(ki)) and float(ki) * model.dc_gain < 0:  # numpy numbers too
        raise InputError(
            f"ki = {ki:g} 1/s has the opposite sign of the plant's DC gain C = {model.dc_gain:g}: the loop is "
            "positive feedback and the tip runs away",
            expected=f"ki {'> 0' if model.dc_gain > 0 else '< 0'} (the sign of C, SPEC §1)",
        )

