"""Vector fitting: rational approximation by iterative pole relocation.

Implements the method of Gustavsen & Semlyen (IEEE Trans. Power Delivery 14(3),
1999) with the relaxed non-triviality constraint of Gustavsen (IEEE TPWRD 21(3),
2006), for one frequency response (SPEC §4):

.. math::

    f(s) \\approx \\sum_n \\frac{c_n}{s - a_n} + d + s e

Each iteration solves the weighted linear problem

.. math::

    \\Big(\\sum_n \\frac{c_n}{s_k - a_n} + d + s_k e\\Big)
    - h_k \\Big(\\sum_n \\frac{\\tilde c_n}{s_k - a_n} + \\tilde d\\Big) = 0,
    \\qquad \\operatorname{Re}\\sum_k \\Big(\\sum_n \\frac{\\tilde c_n}{s_k - a_n}
    + \\tilde d\\Big) = N

for ``c, d, e, c~, d~``; the zeros of the scaling function
``sigma(s) = sum c~/(s - a) + d~`` (eigenvalues of ``A - b c~^T / d~``) become
the new poles, unstable ones are reflected into the left half-plane. Complex
conjugate pole pairs use the real basis ``1/(s-a) + 1/(s-a*)``,
``j/(s-a) - j/(s-a*)`` so that every unknown is real. Frequencies are scaled
by ``omega_ref = 2 pi f_max`` internally.

The fitter is a function returning a :class:`VectorFitResult`; nothing is
stateful.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import numpy as np
import scipy.linalg
from numpy.typing import ArrayLike, NDArray

from ..errors import InputError
from ..model import ResonantModel
from ..units import TWO_PI

__all__ = ["VectorFitResult", "vector_fit", "starting_poles"]

#: Below this magnitude the relaxed ``d~`` is fixed (Gustavsen 2006, TOLlow).
_D_TILDE_MIN = 1e-8

Asymptote = Literal["none", "constant", "linear"]


@dataclass(frozen=True)
class VectorFitResult:
    """Pole-residue model ``sum c/(s-a) + d + s e`` found by :func:`vector_fit`.

    Attributes
    ----------
    poles_rad_s
        Poles in rad/s, shape (n,), complex; each complex pair appears as
        ``a, conj(a)`` (upper half-plane first); all have ``Re < 0``.
    residues
        Residues matching ``poles_rad_s`` (conjugate for conjugate poles).
    d
        Constant term.
    e
        Proportional term (rad/s ^-1 scaling: ``e * s`` with s in rad/s).
    rms
        Weighted rms of the complex fit error over the points,
        ``sqrt(sum w^2 |f - h|^2 / sum w^2)``, in units of ``h``.
    rms_rel
        rms of ``|f - h| / |h|`` (unweighted), dimensionless.
    iterations
        Pole-relocation iterations done.
    converged
        True when the relative pole change fell below the tolerance.
    delay_s
        Delay removed from the data before fitting (0 if none).
    """

    poles_rad_s: NDArray[np.complex128]
    residues: NDArray[np.complex128]
    d: float
    e: float
    rms: float
    rms_rel: float
    iterations: int
    converged: bool
    delay_s: float = 0.0

    @property
    def n_poles(self) -> int:
        """Model order (number of poles, a pair counts two)."""
        return int(self.poles_rad_s.size)

    def rational_s(self, s: ArrayLike) -> NDArray[np.complex128]:
        """Delay-free rational part at complex ``s`` (rad/s)."""
        s = np.asarray(s, dtype=complex)
        out = np.full(s.shape, self.d, dtype=complex) + self.e * s
        for a, c in zip(self.poles_rad_s, self.residues):
            out += c / (s - a)
        return out

    def response_h(self, f_hz: ArrayLike) -> NDArray[np.complex128]:
        """Complex response on ``f_hz`` (Hz), the removed delay put back."""
        s = 1j * TWO_PI * np.asarray(f_hz, dtype=float)
        return self.rational_s(s) * np.exp(-s * self.delay_s)

    def state_space(self) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64], float]:
        """Real ``(A, b, c, d)`` of the rational part (rad/s), block form of
        Gustavsen & Semlyen (1999) for complex pairs; ``e`` is not included."""
        return _real_state_space(self.poles_rad_s, self.residues, self.d)

    def zeros_rad_s(self) -> NDArray[np.complex128]:
        """Finite zeros of the rational part (rad/s), from the pencil
        ``[[A - sI, b], [c, d + s e]]``."""
        a, b, c, d = self.state_space()
        n = a.shape[0]
        m = np.zeros((n + 1, n + 1))
        m[:n, :n], m[:n, n], m[n, :n], m[n, n] = a, b, c, d
        nmat = np.zeros((n + 1, n + 1))
        nmat[:n, :n] = np.eye(n)
        nmat[n, n] = -self.e
        if n == 0:
            return np.array([-d / self.e]) if self.e != 0 else np.zeros(0, complex)
        w = scipy.linalg.eigvals(m, nmat)
        w = w[np.isfinite(w)]
        return _conjugate_clean(w)

    def dc_gain(self) -> float:
        """``f(0)``, the DC value of the rational part (real)."""
        return float(np.real(self.rational_s(np.array([0.0]))[0]))

    def to_resonant(
        self,
        *,
        f_keep_max_hz: float = np.inf,
        f_keep_min_hz: float = 0.0,
        name: str = "",
    ) -> ResonantModel:
        """Structured form (SPEC §3): poles and zeros grouped into real factors
        and pairs; zeros (and poles) outside ``[f_keep_min_hz, f_keep_max_hz]``
        by magnitude are dropped, the DC gain is kept. The removed delay becomes
        the model delay."""
        c = self.dc_gain()
        if not np.isfinite(c) or c == 0:
            raise InputError("vector-fit model has no finite non-zero DC gain")
        poles = [p for p in self.poles_rad_s if f_keep_min_hz <= abs(p) / TWO_PI <= f_keep_max_hz]
        zeros = [z for z in self.zeros_rad_s() if f_keep_min_hz <= abs(z) / TWO_PI <= f_keep_max_hz]
        rp, pp = _group(np.array(poles, complex))
        rz, pz = _group(np.array(zeros, complex))
        return ResonantModel(c, self.delay_s, tuple(rp), tuple(rz), tuple(pp), tuple(pz), name=name)


def _group(roots: NDArray[np.complex128]) -> tuple[list[float], list[tuple[float, float]]]:
    """Roots (rad/s) into real corners (Hz; negative = RHP) and (hz, damping)."""
    reals: list[float] = []
    pairs: list[tuple[float, float]] = []
    for r in roots:
        if abs(r) == 0:
            continue
        if r.imag == 0:
            reals.append(-r.real / TWO_PI)
        elif r.imag > 0:
            wn = abs(r)
            pairs.append((wn / TWO_PI, float(np.clip(-r.real / wn, -0.999999, 0.999999))))
    return reals, pairs


def _conjugate_clean(w: NDArray[np.complex128], rtol: float = 1e-7) -> NDArray[np.complex128]:
    """Make numerically real roots exactly real and pairs exactly conjugate."""
    out = []
    used = np.zeros(w.size, bool)
    for i, r in enumerate(w):
        if used[i]:
            continue
        used[i] = True
        if abs(r.imag) <= rtol * max(abs(r), 1e-300):
            out.append(complex(r.real, 0.0))
            continue
        j = np.argmin(np.where(used, np.inf, np.abs(w - np.conj(r))))
        if not used[j]:
            used[j] = True
        mid = 0.5 * (r + np.conj(w[j]))
        up = complex(mid.real, abs(mid.imag))
        out.extend([up, np.conj(up)])
    return np.array(out, dtype=complex)


def _real_state_space(poles, residues, d):
    poles = np.asarray(poles, complex)
    residues = np.asarray(residues, complex)
    n = poles.size
    a = np.zeros((n, n))
    b = np.zeros(n)
    c = np.zeros(n)
    i = 0
    while i < n:
        p = poles[i]
        if p.imag == 0:
            a[i, i], b[i], c[i] = p.real, 1.0, residues[i].real
            i += 1
        else:
            a[i : i + 2, i : i + 2] = [[p.real, p.imag], [-p.imag, p.real]]
            b[i : i + 2] = [2.0, 0.0]
            c[i : i + 2] = [residues[i].real, residues[i].imag]
            i += 2
    return a, b, c, float(d)


def starting_poles(
    n_poles: int, f_min_hz: float, f_max_hz: float, *, damping: float = 0.01
) -> NDArray[np.complex128]:
    """Gustavsen-Semlyen starting poles (rad/s): ``n_poles // 2`` lightly damped
    complex pairs with imaginary parts log-spaced over the band (``Re = -damping
    * Im``), plus one real pole at the geometric band centre if ``n_poles`` is odd."""
    if n_poles < 1:
        raise InputError(f"vector fitting needs at least one pole, got {n_poles}")
    npair = n_poles // 2
    out: list[complex] = []
    if npair:
        w = TWO_PI * np.geomspace(f_min_hz, f_max_hz, npair + 2)[1:-1] if npair > 1 else np.array(
            [TWO_PI * np.sqrt(f_min_hz * f_max_hz)]
        )
        for wi in w:
            out.extend([complex(-damping * wi, wi), complex(-damping * wi, -wi)])
    if n_poles % 2:
        out.append(complex(-TWO_PI * np.sqrt(f_min_hz * f_max_hz), 0.0))
    return np.array(out, dtype=complex)


def _basis(s: NDArray[np.complex128], poles: NDArray[np.complex128]) -> NDArray[np.complex128]:
    """Columns of the real-coefficient basis for ``poles`` at ``s``, shape (N, n).

    ``poles`` are ordered as :func:`_order_poles` leaves them: complex pairs
    ``a, conj(a)`` first, then real poles.
    """
    n = poles.size
    phi = np.empty((s.size, n), dtype=complex)
    n_pair_cols = 2 * int(np.count_nonzero(poles.imag > 0))
    up = poles[0:n_pair_cols:2]
    if up.size:
        g1 = 1.0 / (s[:, None] - up[None, :])
        g2 = 1.0 / (s[:, None] - np.conj(up)[None, :])
        phi[:, 0:n_pair_cols:2] = g1 + g2
        phi[:, 1:n_pair_cols:2] = 1j * (g1 - g2)
    if n > n_pair_cols:
        phi[:, n_pair_cols:] = 1.0 / (s[:, None] - poles[None, n_pair_cols:].real)
    return phi


def _order_poles(poles: NDArray[np.complex128]) -> NDArray[np.complex128]:
    """Stable, conjugate-paired pole list: pairs as ``a, conj(a)`` with Im a > 0."""
    p = np.asarray(poles, complex)
    near_real = np.abs(p.imag) <= 1e-7 * np.maximum(np.abs(p), 1e-300)
    up, low = p[~near_real & (p.imag > 0)], p[~near_real & (p.imag < 0)]
    if up.size == low.size and np.allclose(np.sort_complex(np.conj(low)), np.sort_complex(up), rtol=1e-9, atol=0):
        # eigenvalues of a real matrix: pairs are already exact conjugates
        real = p[near_real].real + 0j
    else:
        p = _conjugate_clean(p)
        real, up = p[p.imag == 0], p[p.imag > 0]
    up = up[np.argsort(np.abs(up), kind="stable")]
    up = np.where(up.real > 0, -up.real + 1j * up.imag, up)
    real = np.sort(-np.abs(real.real)) [::-1] + 0j
    out = np.empty(2 * up.size + real.size, dtype=complex)
    out[0 : 2 * up.size : 2] = up
    out[1 : 2 * up.size : 2] = np.conj(up)
    out[2 * up.size :] = real
    return out


def _residue_coefficients(x: NDArray[np.float64], poles: NDArray[np.complex128]) -> NDArray[np.complex128]:
    """Complex residues from the real basis coefficients."""
    res = np.empty(poles.size, dtype=complex)
    i = 0
    while i < poles.size:
        if poles[i].imag == 0:
            res[i] = x[i]
            i += 1
        else:
            res[i] = x[i] + 1j * x[i + 1]
            res[i + 1] = x[i] - 1j * x[i + 1]
            i += 2
    return res


def _solve(a_c: NDArray[np.complex128], rhs: NDArray[np.complex128]) -> NDArray[np.float64]:
    """Real least squares of a complex system (real/imag rows stacked), with
    column scaling for conditioning."""
    a = np.vstack([a_c.real, a_c.imag])
    b = np.concatenate([rhs.real, rhs.imag])
    return _solve_real(a, b)


def _solve_real(a: NDArray[np.float64], b: NDArray[np.float64]) -> NDArray[np.float64]:
    scale = np.linalg.norm(a, axis=0)
    scale[scale == 0] = 1.0
    # QR with column pivoting (LAPACK gelsy): rank-revealing and much faster
    # than the SVD-based default for these tall, thin systems.
    x, *_ = scipy.linalg.lstsq(a / scale, b, lapack_driver="gelsy", check_finite=False)
    return x / scale


def vector_fit(
    f_hz: ArrayLike,
    h: ArrayLike,
    *,
    n_poles: int | None = None,
    weights: ArrayLike | None = None,
    initial_poles_rad_s: ArrayLike | None = None,
    asymptote: Asymptote = "constant",
    delay_s: float = 0.0,
    max_iterations: int = 30,
    tol: float = 1e-6,
    relaxed: bool = True,
) -> VectorFitResult:
    """Fit ``h(f) e^{s T}`` with a rational function of ``n_poles`` poles.

    Parameters
    ----------
    f_hz
        Frequencies in Hz, shape (N,), > 0.
    h
        Complex response, shape (N,).
    n_poles
        Model order; ignored when ``initial_poles_rad_s`` is given.
    weights
        Per-point weights ``w_k >= 0`` multiplying each complex equation
        (e.g. ``1/sigma_k`` or ``1/|h_k|``); default all ones.
    initial_poles_rad_s
        Starting poles in rad/s (conjugate pairs); default :func:`starting_poles`.
    asymptote
        ``"none"`` (strictly proper), ``"constant"`` (``d``), ``"linear"`` (``d + s e``).
    delay_s
        Delay ``T`` removed first (the data are multiplied by ``e^{sT}``).
    max_iterations
        Maximum pole relocations.
    tol
        Convergence when ``max |a_new - a_old| / |a_old| < tol``.
    relaxed
        Use the relaxed non-triviality constraint (Gustavsen 2006).

    Returns
    -------
    VectorFitResult
    """
    f = np.asarray(f_hz, dtype=float)
    hh = np.asarray(h, dtype=complex)
    if f.ndim != 1 or hh.shape != f.shape:
        raise InputError(f"f_hz and h must be 1-D of equal length, got {f.shape} and {hh.shape}")
    if not (np.all(np.isfinite(f)) and np.all(np.isfinite(hh))):
        raise InputError("vector fitting needs finite frequencies and responses")
    if np.any(f <= 0):
        raise InputError("vector fitting needs frequencies > 0 Hz")
    w = np.ones(f.size) if weights is None else np.asarray(weights, dtype=float)
    if w.shape != f.shape or np.any(~np.isfinite(w)) or np.any(w < 0):
        raise InputError("weights must be finite, >= 0 and one per frequency")
    if initial_poles_rad_s is None:
        if n_poles is None:
            raise InputError("give n_poles or initial_poles_rad_s")
        poles0 = starting_poles(n_poles, float(f.min()), float(f.max()))
    else:
        poles0 = np.asarray(initial_poles_rad_s, dtype=complex)
    n = poles0.size
    n_extra = {"none": 0, "constant": 1, "linear": 2}[asymptote]
    n_unknown = n + n_extra + n + 1
    if 2 * np.count_nonzero(w) < n_unknown:
        raise InputError(
            f"{np.count_nonzero(w)} weighted points are too few for {n} poles "
            f"({n_unknown} real unknowns need at least {(n_unknown + 1) // 2} points)"
        )
    w_ref = TWO_PI * float(f.max())
    s = 1j * TWO_PI * f / w_ref
    hd = hh * np.exp(1j * TWO_PI * f * delay_s)
    poles = _order_poles(poles0 / w_ref)

    converged = False
    it = 0
    for it in range(1, max_iterations + 1):
        new = _relocate(s, hd, w, poles, n_extra, relaxed)
        new = _order_poles(new)
        if new.size != poles.size:  # pragma: no cover - conjugate cleaning keeps the count
            raise InputError("pole relocation lost a pole; data are degenerate")
        change = _pole_change(poles, new)
        poles = new
        if change < tol:
            converged = True
            break
    x = _fit_residues(s, hd, w, poles, n_extra)
    res = _residue_coefficients(x[:n], poles)
    d = float(x[n]) if n_extra >= 1 else 0.0
    e = float(x[n + 1]) if n_extra == 2 else 0.0
    fit = _basis(s, poles) @ x[:n] + d + e * s
    err = fit - hd
    rms = float(np.sqrt(np.sum((w * np.abs(err)) ** 2) / max(np.sum(w**2), 1e-300)))
    rms_rel = float(np.sqrt(np.mean(np.abs(err / np.where(hd == 0, 1, hd)) ** 2)))
    return VectorFitResult(
        poles_rad_s=poles * w_ref,
        residues=res * w_ref,
        d=d,
        e=e / w_ref,
        rms=rms,
        rms_rel=rms_rel,
        iterations=it,
        converged=converged,
        delay_s=float(delay_s),
    )


def _pole_change(old: NDArray[np.complex128], new: NDArray[np.complex128]) -> float:
    """Largest relative distance from each new pole to the nearest old one."""
    if old.size == 0:
        return 0.0
    dist = np.abs(new[:, None] - old[None, :]).min(axis=1)
    return float(np.max(dist / np.maximum(np.abs(new), 1e-12)))


def _relocate(s, h, w, poles, n_extra, relaxed) -> NDArray[np.complex128]:
    """One pole-relocation step: zeros of the scaling function sigma(s).

    The f-part unknowns (c, d, e) are eliminated (fast relaxed VF,
    Deschrijvers et al., IEEE MWCL 18(6), 2008): only the trailing block
    ``R22`` of the triangular factor of the whole real system multiplies
    ``c~, d~``. ``R22^T R22`` is the Schur complement ``S`` of the
    column-scaled Gram matrix, formed with one matrix product and a Cholesky
    solve; the small problem ``min |R22 x|^2 + beta^2 (row x - N)^2`` then
    gives ``c~, d~``. If the Gram block of the f-part is numerically not
    positive definite the QR factorisation is used instead.
    """
    n = poles.size
    n_s = s.size
    phi = _basis(s, poles)
    nf = n + n_extra
    m = np.empty((2 * n_s, nf + n + 1))
    wphi = w[:, None] * phi
    m[:n_s, :n], m[n_s:, :n] = wphi.real, wphi.imag
    if n_extra >= 1:
        m[:n_s, n], m[n_s:, n] = w, 0.0
    if n_extra == 2:
        m[:n_s, n + 1], m[n_s:, n + 1] = 0.0, w * s.imag
    wh = w * h
    whphi = -wh[:, None] * phi
    m[:n_s, nf : nf + n], m[n_s:, nf : nf + n] = whphi.real, whphi.imag
    m[:n_s, -1], m[n_s:, -1] = -wh.real, -wh.imag
    s22, sc = _sigma_block(m, nf)
    if relaxed:
        # Relaxed non-triviality: Re sum_k sigma(s_k) = N, weighted like the data rows.
        row = np.concatenate([phi.real.sum(axis=0), [float(n_s)]]) / sc
        beta2 = (np.linalg.norm(wh) / n_s) ** 2
        y = np.linalg.solve(s22 + beta2 * np.outer(row, row), beta2 * n_s * row)
        x = y / sc
        ct, dt = x[:n], x[-1]
        if abs(dt) < _D_TILDE_MIN:
            dt = np.copysign(_D_TILDE_MIN, dt) if dt != 0 else _D_TILDE_MIN
            ct = _fixed_dt(s22, sc, dt)
    else:
        dt = 1.0
        ct = _fixed_dt(s22, sc, dt)
    # The basis coefficients are exactly the c row of the block state space.
    a_mat, b_vec, _, _ = _real_state_space(poles, _residue_coefficients(ct, poles), 0.0)
    return np.linalg.eigvals(a_mat - np.outer(b_vec, ct) / dt)


def _sigma_block(m: NDArray[np.float64], nf: int) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """``S = R22^T R22`` for the trailing columns of ``m`` after eliminating the
    first ``nf`` (column-scaled), and the column scales of the trailing block."""
    g = m.T @ m
    d = np.sqrt(np.diag(g))
    d[d == 0] = 1.0
    g = g / np.outer(d, d)
    try:
        c = scipy.linalg.cho_factor(g[:nf, :nf], check_finite=False)
        s22 = g[nf:, nf:] - g[:nf, nf:].T @ scipy.linalg.cho_solve(c, g[:nf, nf:], check_finite=False)
        if np.all(np.isfinite(s22)) and np.all(np.diag(s22) > 1e-13):
            return s22, d[nf:]
    except np.linalg.LinAlgError:
        pass
    r = np.linalg.qr(m / d, mode="r")
    r22 = r[nf:, nf:]
    return r22.T @ r22, d[nf:]


def _fixed_dt(s22, sc, dt) -> NDArray[np.float64]:
    """``c~`` with ``d~`` fixed: normal equations of the reduced block."""
    y_d = dt * sc[-1]
    y = np.linalg.lstsq(s22[:-1, :-1], -s22[:-1, -1] * y_d, rcond=None)[0]
    return y / sc[:-1]


def _fit_residues(s, h, w, poles, n_extra) -> NDArray[np.float64]:
    """Residues (real basis coefficients), d and e for fixed poles."""
    a_c = w[:, None] * _model_columns(s, _basis(s, poles), n_extra)
    return _solve(a_c, w * h)


def _model_columns(s, phi, n_extra) -> NDArray[np.complex128]:
    """Columns of ``f(s)``: the pole basis, then ``1`` and ``s`` as asked."""
    cols = [phi]
    if n_extra >= 1:
        cols.append(np.ones((s.size, 1)))
    if n_extra == 2:
        cols.append(s[:, None])
    return np.hstack(cols)
