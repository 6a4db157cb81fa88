"""Linear mechanical path of the STM Z loop and its exact sampled-data form.

The plant model ``G(s)`` of SPEC §3 (a :class:`~stmid.model.ResonantModel`)
is split into the physical blocks of seed Fig. 3.1a:

``G(s) = P0(s) * k * M(s) * exp(-s T)``

* ``M(s)`` — the mechanical path from the D/A command ``w`` (V) through the
  high-voltage amplifier and the piezo to the tip displacement ``d_tp`` (Å);
  its DC gain is ``C / k`` Å/V (``k = 1.025 sqrt(phi)``, 1/Å);
* ``k`` — the small-signal gain of ``ln i`` with respect to the tip
  displacement (eq. 3.2): ``d ln i / d d_tp = 1.025 sqrt(phi)``;
* ``P0(s) = 1 / (1 + s / (2 pi f_p))`` — the pre-amplifier bandwidth, one of
  the model's real poles (see :func:`split_preamp_pole`).

Sign convention: eq. (3.16) writes ``C = -1.025 sqrt(phi) A_H gamma``. With
``delta = delta_home - d0 - h - d_tp`` (eq. 3.4) this means the displacement is
``d_tp = -A_H gamma w`` at DC, i.e. a positive ``gamma`` retracts the tip for a
positive command. ``gamma`` carries the sign of ``-C``.

The sampled-data form is exact: the command is held for one sample (D/A
zero-order hold), delayed by ``T = k_d Ts + theta`` with ``0 <= theta < Ts``;
on each sampling interval the delayed input takes the older held value for
the first ``theta`` seconds and the newer one after, so the interval splits in
two and both parts integrate exactly (the modified z-transform, Åström &
Wittenmark §2.3). No Padé or Thiran approximation is involved.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ..errors import InputError
from ..model import Pair, ResonantModel
from ..physics import A_H_DEFAULT
from ..units import TWO_PI
from .matexp import expm

__all__ = [
    "A_H_DEFAULT",
    "StateSpace",
    "MechanicalPath",
    "SampledPath",
    "split_preamp_pole",
    "cascade_state_space",
    "sample_path",
]



@dataclass(frozen=True)
class StateSpace:
    """Continuous single-input single-output state space ``x' = A x + B u``,
    ``y = C x + D u``; time in seconds. Shapes (n, n), (n,), (n,), scalar."""

    a: NDArray[np.float64]
    b: NDArray[np.float64]
    c: NDArray[np.float64]
    d: float

    @property
    def order(self) -> int:
        return int(self.a.shape[0])

    def frequency_response(self, f_hz: NDArray[np.float64]) -> NDArray[np.complex128]:
        """``C (sI - A)^-1 B + D`` at ``s = j 2 pi f_hz``."""
        f = np.atleast_1d(np.asarray(f_hz, dtype=float))
        if not self.order:
            return np.full(f.shape, self.d, dtype=complex)
        return _resolvent_response(self.a, self.b, self.c, 1j * TWO_PI * f) + self.d


def _series(first: StateSpace, second: StateSpace) -> StateSpace:
    """``second`` after ``first`` (output of ``first`` drives ``second``)."""
    n1, n2 = first.order, second.order
    a = np.zeros((n1 + n2, n1 + n2))
    a[:n1, :n1] = first.a
    a[n1:, n1:] = second.a
    a[n1:, :n1] = np.outer(second.b, first.c)
    b = np.concatenate([first.b, second.b * first.d])
    c = np.concatenate([second.d * first.c, second.c])
    return StateSpace(a, b, c, second.d * first.d)


def _section(num: list[float], den: list[float]) -> StateSpace:
    """Well-scaled realisation of one factor ``num(s)/den(s)``.

    ``num`` and ``den`` hold ascending coefficients with constant term 1;
    ``den`` has order 1 or 2 and ``num`` no higher order than ``den``.
    """
    num = list(num) + [0.0] * (len(den) - len(num))
    if len(den) == 2:
        wp = 1.0 / den[1]  # 1 + s/wp  ->  den[1] = 1/wp (wp < 0: unstable pole)
        dd = num[1] * wp
        # H = dd + (1 - dd) / (1 + s/wp); state x = u / (1 + s/wp)
        return StateSpace(np.array([[-wp]]), np.array([wp]), np.array([1.0 - dd]), dd)
    a2, a1 = den[2], den[1]
    wn = 1.0 / math.sqrt(a2)
    zeta = a1 * wn / 2.0
    dd = num[2] / a2
    r0 = num[0] - dd * den[0]
    r1 = num[1] - dd * den[1]
    # x1 = u / Q(s), x2 = s x1 / wn ; remainder (r0 + r1 s)/Q = r0 x1 + r1 wn x2
    a = np.array([[0.0, wn], [-wn, -2.0 * zeta * wn]])
    b = np.array([0.0, wn])
    c = np.array([r0, r1 * wn])
    return StateSpace(a, b, c, dd)


def _factors(model: ResonantModel, which: str) -> list[tuple[float, list[float]]]:
    reals = model.real_zeros_hz if which == "zeros" else model.real_poles_hz
    pairs = model.zero_pairs if which == "zeros" else model.pole_pairs
    out: list[tuple[float, list[float]]] = []
    for f in reals:
        out.append((abs(f), [1.0, 1.0 / (TWO_PI * f)]))
    for p in pairs:
        wn = TWO_PI * p.hz
        out.append((p.hz, [1.0, 2.0 * p.damping / wn, 1.0 / wn**2]))
    return out


def cascade_state_space(model: ResonantModel) -> StateSpace:
    """Delay-free part of ``model`` as a cascade of first/second-order sections.

    Zero factors are paired with the pole factor of equal order closest in
    frequency; left-over zeros go with left-over poles of at least their
    order (two real poles are merged when a zero pair needs them). The cascade
    avoids the ill-conditioned polynomial coefficients of a companion form
    (damping ratios of 0.001 at kHz frequencies). The DC gain sits on the
    last section's output.

    Raises
    ------
    InputError
        If the model has more zeros than poles (improper), integrators or
        right-half-plane poles.
    """
    if model.integrators:
        raise InputError(
            f"model {model.name!r} has {model.integrators} integrator(s); the scanner simulator needs a "
            "plant with a finite DC gain (fit the plant without --integrators)"
        )
    if model.rhp_poles_hz:
        raise InputError(
            f"model {model.name or ''!r} has right-half-plane pole(s) at "
            f"{', '.join(f'{f:g} Hz' for f in model.rhp_poles_hz)}; a scanner plant is open-loop stable",
            expected="real poles > 0 Hz and pole pairs with damping > 0",
        )
    zeros = sorted(_factors(model, "zeros"), key=lambda t: t[0])
    poles = sorted(_factors(model, "poles"), key=lambda t: t[0])
    if sum(len(z) - 1 for _, z in zeros) > sum(len(p) - 1 for _, p in poles):
        raise InputError(
            f"model {model.name or ''!r} has more zeros than poles; a physical plant is proper",
            expected="no more zeros than poles",
        )
    sections: list[tuple[list[float], list[float]]] = []
    # 1) zero factors with a pole factor of the same order, closest in frequency
    left_z = []
    for fz, z in zeros:
        cands = [i for i, (_, p) in enumerate(poles) if len(p) == len(z)]
        if cands:
            i = min(cands, key=lambda i: abs(math.log(poles[i][0] / fz)))
            sections.append((z, poles.pop(i)[1]))
        else:
            left_z.append((fz, z))
    # 2) left-over zeros with any pole factor of at least their order
    for fz, z in left_z:
        cands = [i for i, (_, p) in enumerate(poles) if len(p) >= len(z)]
        if not cands:  # a zero pair and only real poles left: merge two real poles
            reals = [i for i, (_, p) in enumerate(poles) if len(p) == 2][:2]
            if len(reals) < 2:
                raise InputError(f"cannot realise model {model.name!r} as proper sections")
            p1, p2 = poles[reals[1]][1], poles[reals[0]][1]
            for i in sorted(reals, reverse=True):
                poles.pop(i)
            merged = list(np.polynomial.polynomial.polymul(p1, p2))
            poles.append((fz, merged))
            cands = [len(poles) - 1]
        i = min(cands, key=lambda i: abs(math.log(poles[i][0] / fz)))
        sections.append((z, poles.pop(i)[1]))
    sections.extend(([1.0], p) for _, p in poles)
    ss = StateSpace(np.zeros((0, 0)), np.zeros(0), np.zeros(0), 1.0)
    for num, den in sections:
        ss = _series(ss, _section(num, den))
    return StateSpace(ss.a, ss.b, ss.c * model.dc_gain, ss.d * model.dc_gain)


def split_preamp_pole(model: ResonantModel, preamp_pole_hz: float | None = None) -> tuple[float | None, ResonantModel]:
    """Take the pre-amplifier's first-order pole out of ``model``.

    Parameters
    ----------
    model
        Plant ``G(s)`` (SPEC §3).
    preamp_pole_hz
        Which real pole (Hz) belongs to the pre-amplifier. ``None`` picks the
        highest-frequency stable real pole (the only one for the Lyding and
        Pyadkin models; 2.11 kHz for Omicron); if the model has none, the
        pre-amplifier is taken as flat.

    Returns
    -------
    (pole_hz or None, rest)
        The pre-amplifier corner in Hz and the model without it (same DC gain
        and delay).
    """
    poles = list(model.real_poles_hz)
    stable = [p for p in poles if p > 0]
    if preamp_pole_hz is None:
        if not stable:
            return None, model
        chosen = max(stable)
    else:
        matches = [p for p in stable if math.isclose(p, preamp_pole_hz, rel_tol=1e-9)]
        if not matches:
            raise InputError(
                f"pre-amplifier pole {preamp_pole_hz:g} Hz is not a stable real pole of model {model.name!r}",
                expected=f"one of {stable}",
            )
        chosen = matches[0]
    poles.remove(chosen)
    rest = ResonantModel(
        dc_gain=model.dc_gain,
        delay_s=model.delay_s,
        real_poles_hz=tuple(poles),
        real_zeros_hz=model.real_zeros_hz,
        pole_pairs=tuple(Pair(p.hz, p.damping) for p in model.pole_pairs),
        zero_pairs=tuple(Pair(p.hz, p.damping) for p in model.zero_pairs),
        name=model.name,
    )
    return chosen, rest


@dataclass(frozen=True)
class MechanicalPath:
    """Command ``w`` (V) to tip displacement ``d_tp`` (Å), with delay.

    Parameters
    ----------
    ss
        Delay-free state space of ``M(s)`` (V -> Å).
    delay_s
        Pure delay ``T`` of the plant (s), placed at the command input.
    a_h
        High-voltage amplifier gain (V/V), for reporting ``gamma``.
    gamma_a_per_v
        Piezo sensitivity (Å/V) in the sign convention of eq. (3.16).
    """

    ss: StateSpace
    delay_s: float
    a_h: float
    gamma_a_per_v: float

    @classmethod
    def from_model(cls, rest: ResonantModel, *, k_per_a: float, a_h: float = A_H_DEFAULT) -> MechanicalPath:
        """Mechanical path of ``rest`` (the model without the pre-amplifier
        pole) for junction gain ``k_per_a`` = 1.025 sqrt(phi) in 1/Å.

        ``M(s) = rest(s) / k``, so that ``k M(s)`` is the plant without the
        pre-amplifier; ``gamma = -C / (k A_H)`` (eq. 3.16).
        """
        if not (k_per_a > 0 and math.isfinite(k_per_a)):
            raise InputError(f"junction gain must be > 0 1/Å, got {k_per_a!r}")
        full = cascade_state_space(rest)
        ss = StateSpace(full.a, full.b, full.c / k_per_a, full.d / k_per_a)
        return cls(ss, rest.delay_s, a_h, -rest.dc_gain / (k_per_a * a_h))


@dataclass(frozen=True)
class SampledPath:
    """Exact sampled-data form of a held, delayed continuous path.

    With history ``w[n-j]`` the state advances as
    ``x[n+1] = phi x[n] + gam_old w[n-kd-1] + gam_new w[n-kd]`` and the
    continuous output at ``t_n + sigma_q`` is
    ``c_x[q] x[n] + g_old[q] w[n-kd-1] + g_new[q] w[n-kd]``.

    Attributes
    ----------
    ts_s, kd, theta_s
        Sample period, integer delay (samples), fractional delay (s).
    phi, gam_old, gam_new
        (n, n), (n,), (n,).
    sigma_s, weights_s
        Output nodes inside the interval and their Gauss-Legendre weights
        (s), shape (q,): the interval is split at ``theta`` where the input
        steps, each part gets ``nodes_per_part`` nodes.
    c_x, g_old, g_new
        (q, n), (q,), (q,) node output maps.
    c_end, g_end
        (n,), scalar: output just before the end of the interval,
        ``c_end x[n] + g_end w[n-kd]`` plus ``g_end_old w[n-kd-1]``.
    g_end_old
        scalar, see ``c_end``.
    """

    ts_s: float
    kd: int
    theta_s: float
    phi: NDArray[np.float64]
    gam_old: NDArray[np.float64]
    gam_new: NDArray[np.float64]
    sigma_s: NDArray[np.float64]
    weights_s: NDArray[np.float64]
    c_x: NDArray[np.float64]
    g_old: NDArray[np.float64]
    g_new: NDArray[np.float64]
    c_end: NDArray[np.float64]
    g_end: float
    g_end_old: float

    @property
    def order(self) -> int:
        return int(self.phi.shape[0])


def _phi_gamma(a: NDArray[np.float64], b: NDArray[np.float64], t: float) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """``exp(A t)`` and ``int_0^t exp(A r) dr B`` from one augmented exponential."""
    n = a.shape[0]
    m = np.zeros((n + 1, n + 1))
    m[:n, :n] = a * t
    m[:n, n] = b * t
    e = expm(m)
    return e[:n, :n], e[:n, n]


def sample_path(ss: StateSpace, *, delay_s: float, ts_s: float, nodes_per_part: int = 4) -> SampledPath:
    """Exact ZOH discretisation of ``ss`` with input delay ``delay_s``.

    Parameters
    ----------
    ss
        Continuous path (delay-free).
    delay_s
        Input delay (s), >= 0; split into ``kd`` whole samples and a fraction.
    ts_s
        Sample period (s).
    nodes_per_part
        Gauss-Legendre nodes on each of the (at most two) parts of the
        interval where the held, delayed input is constant.
    """
    if delay_s < 0 or not math.isfinite(delay_s):
        raise InputError(f"delay must be finite and >= 0 s, got {delay_s!r}")
    kd = int(math.floor(delay_s / ts_s + 1e-12))
    theta = delay_s - kd * ts_s
    if theta < 1e-12 * ts_s:
        theta = 0.0
    n = ss.order
    a, b = ss.a, ss.b
    phi, _ = _phi_gamma(a, b, ts_s)
    if theta > 0:
        e_rest, int_rest = _phi_gamma(a, b, ts_s - theta)
        _, int_theta = _phi_gamma(a, b, theta)
        gam_old = e_rest @ int_theta
        gam_new = int_rest
        parts = [(0.0, theta, "old"), (theta, ts_s, "new")]
    else:
        gam_old = np.zeros(n)
        _, gam_new = _phi_gamma(a, b, ts_s)
        parts = [(0.0, ts_s, "new")]
    xg, wg = np.polynomial.legendre.leggauss(nodes_per_part)
    sig, wts, cx, go, gn = [], [], [], [], []
    for lo, hi, which in parts:
        half = (hi - lo) / 2.0
        for xi, wi in zip(xg, wg):
            s = lo + half * (xi + 1.0)
            sig.append(s)
            wts.append(half * wi)
            e_s, _ = _phi_gamma(a, b, s)
            cx.append(ss.c @ e_s)
            if which == "old":
                _, int_s = _phi_gamma(a, b, s)
                go.append(ss.c @ int_s + ss.d)
                gn.append(0.0)
            else:
                e_new, int_new = _phi_gamma(a, b, s - lo)
                old_part = ss.c @ (e_new @ int_theta) if theta > 0 else 0.0
                go.append(old_part)
                gn.append(ss.c @ int_new + ss.d)
    # output at t_{n+1}^- : state x[n+1] plus feedthrough of the newer input
    return SampledPath(
        ts_s=ts_s,
        kd=kd,
        theta_s=theta,
        phi=phi,
        gam_old=np.asarray(gam_old, dtype=float),
        gam_new=np.asarray(gam_new, dtype=float),
        sigma_s=np.array(sig),
        weights_s=np.array(wts),
        c_x=np.array(cx).reshape(len(sig), n),
        g_old=np.array(go, dtype=float),
        g_new=np.array(gn, dtype=float),
        c_end=ss.c @ phi,
        g_end=float(ss.c @ gam_new + ss.d),
        g_end_old=float(ss.c @ gam_old),
    )


def augmented_discrete(
    path: SampledPath, c: NDArray[np.float64], d: float
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64], float]:
    """Discrete state space from the command ``w[n]`` to the sampled output.

    The state is ``xi = [x, w[n-1], ..., w[n-kd-1]]`` and the output at
    ``t_n`` (just before the hold steps) is ``y[n] = c x[n] + d w[n-kd-1]``.

    Returns
    -------
    (A, B, C, D)
        Shapes (m, m), (m,), (m,), scalar with ``m = n + kd + 1``; ``D`` is 0.
    """
    n, kd = path.order, path.kd
    m = n + kd + 1
    a = np.zeros((m, m))
    b = np.zeros(m)
    a[:n, :n] = path.phi
    # w[n-kd] is the input itself when kd == 0, else history slot kd
    if kd == 0:
        b[:n] += path.gam_new
    else:
        a[:n, n + kd - 1] += path.gam_new
    a[:n, n + kd] += path.gam_old
    b[n] = 1.0
    for j in range(1, kd + 1):
        a[n + j, n + j - 1] = 1.0
    cc = np.zeros(m)
    cc[:n] = c
    cc[n + kd] += d
    return a, b, cc, 0.0


def discrete_response(
    a: NDArray[np.float64], b: NDArray[np.float64], c: NDArray[np.float64], f_hz: NDArray[np.float64], ts_s: float
) -> NDArray[np.complex128]:
    """``c (zI - A)^-1 b`` at ``z = exp(j 2 pi f Ts)``; ``f_hz`` shape (N,)."""
    f = np.atleast_1d(np.asarray(f_hz, dtype=float))
    return _resolvent_response(a, b, c, np.exp(1j * TWO_PI * f * ts_s))


def _resolvent_response(
    a: NDArray[np.float64], b: NDArray[np.float64], c: NDArray[np.float64], s: NDArray[np.complex128]
) -> NDArray[np.complex128]:
    """``c (s I - A)^-1 b`` at each of the points ``s`` (N,): one stacked solve."""
    eye = np.eye(a.shape[0])
    # b as one (1, n, 1) matrix broadcast over the stack: with as many dimensions as
    # the stack, numpy 1.x and 2.x both read it as matrices (a (n, 1) b is a stack
    # of vectors to numpy 1.x, which then fails on its length)
    x = np.linalg.solve(s[:, None, None] * eye - a, b[None, :, None])
    return np.array([c @ xi for xi in x[:, :, 0]], dtype=complex).reshape(s.shape)
