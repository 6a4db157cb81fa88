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
by ``omega_ref = 2 pi f_max`` internally, and ``w``, ``h`` by powers of two.

Numerics: the triangular factor of the weighted real system comes from a
blocked Householder QR (:mod:`stmid.fit.vf_linalg`, rows built by
:mod:`stmid.fit.vf_kernel`), except in a relocation step whose column-scaled
matrix is provably well conditioned (``kappa <= 2e4``): there the Cholesky
factor of its Gram matrix, whose error ``eps kappa^2 <= 9e-8`` stays a decade
under the pole tolerance, costs half as much. The final residue fit always
takes the QR. The
small system left for ``c~, d~`` is solved by a truncated SVD, so over-order
and noise-free data (where that system is rank-deficient: rank = true order +
1) give the minimum-norm scaling function instead of an exception; when
``||T||_F ||T^-1||_F`` of its triangle proves full rank the same solution
comes from back substitution. Each iteration's condition number and numerical
rank are kept in the result; a relocation that yields non-finite poles keeps
the previous ones.

Speed: after the input checks the whole fit is one compiled call
(:func:`stmid.fit.vf_relocation.fit_scaled`, numba, LAPACK through
:mod:`stmid.fit.vf_lapack`), so that a relocation costs its Gram matrix or QR, its small
SVD or triangle and its eigenvalues, not two dozen interpreted array operations.
Its machine code is kept in the user cache directory, keyed by its sources
(:mod:`stmid.fit.vf_native`; first use of a version: built from the LLVM IR
shipped with the package, 0.1-1 CPU-s, or compiled by numba, about 20 CPU-s,
where that IR is not current; then about 10 ms to load, without importing
numba).

The fitter is a function returning a :class:`VectorFitResult`; nothing is
stateful.
"""

from __future__ import annotations

import ctypes
import functools
from dataclasses import dataclass, field
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..errors import InputError
from ..model import ResonantModel
from ..scipy_lapack import routine_addresses
from ..units import TWO_PI

__all__ = ["VectorFitResult", "vector_fit", "starting_poles"]

Asymptote = Literal["none", "constant", "linear"]

#: Columns ``d`` (constant) and ``e s`` (linear) each asymptote adds.
_N_EXTRA = {"none": 0, "constant": 1, "linear": 2}


@dataclass(frozen=True)
class VectorFitResult:
    """Pole-residue model ``sum c/(s-a) + d + s e`` found by :func:`vector_fit`.

    Attributes
    ----------
    poles_rad_s
        Poles in rad/s, shape (n,), complex; each complex pair appears as
        ``a, conj(a)`` (upper half-plane first), then the real poles; all
        have ``Re <= 0`` (unstable ones are reflected; only a relocation that
        lands exactly on the origin, as integrator data can, gives ``Re = 0``).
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
    condition_numbers
        Per relocation iteration, ``s_max / s_min`` of the column-scaled small
        system that gives the scaling function (``[R22; relaxation row]``, or
        ``R22`` without its ``d~`` column when not relaxed).
    ranks
        Per iteration, the numerical rank of that system (singular values
        above ``RANK_RTOL * s_max``, :mod:`stmid.fit.vf_linalg`).
    full_rank
        Number of unknowns of that system (``n_poles + 1`` relaxed,
        ``n_poles`` otherwise); 0 when not recorded.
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
    ranks: tuple[int, ...] = ()
    full_rank: int = 0
    #: Per iteration the condition number, or NaN with the small system's
    #: triangle beside it in ``_triangles`` (its ``s_max / s_min`` is the
    #: condition number, computed on first access of ``condition_numbers``).
    _conditions: tuple[float, ...] = field(default=(), repr=False, compare=False)
    _triangles: tuple[NDArray[np.float64] | None, ...] = field(default=(), repr=False, compare=False)

    @functools.cached_property
    def condition_numbers(self) -> tuple[float, ...]:
        """Per relocation iteration, ``s_max / s_min`` of the column-scaled small
        system (see the class docstring)."""
        out = []
        for cond, tri in zip(self._conditions, self._triangles):
            if tri is not None:
                sv = np.linalg.svd(tri, compute_uv=False)
                cond = float(sv[0] / sv[-1]) if sv[-1] > 0 else np.inf
            out.append(cond)
        return tuple(out)

    @property
    def rank_deficient(self) -> bool:
        """True when some relocation's small system had a numerical rank below
        its number of unknowns (over-order, or exact data with more poles than
        the response has): the scaling function was then the minimum-norm
        solution in the retained subspace."""
        return any(r < self.full_rank for r in self.ranks)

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
        return self._zeros.copy()

    @functools.cached_property
    def _zeros(self) -> NDArray[np.complex128]:
        """:meth:`zeros_rad_s`, computed once (a seed asks for them twice)."""
        a, b, c, d = self.state_space()
        n = a.shape[0]
        if n == 0:
            return np.array([-d / self.e]) if self.e != 0 else np.zeros(0, complex)
        m = np.zeros((n + 1, n + 1))
        m[:n, :n], m[:n, n], m[n, :n], m[n, n] = a, b, c, d
        nmat = np.zeros((n + 1, n + 1))
        nmat[:n, :n] = np.eye(n)
        nmat[n, n] = -self.e
        return _conjugate_clean(_finite_eigvals(m, nmat))

    def dc_gain(self) -> float:
        """``f(0)``, the DC value of the rational part (real); not finite when
        a pole sits exactly at the origin (data of an integrator)."""
        with np.errstate(divide="ignore", invalid="ignore"):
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


#: LAPACK's ``dggev`` (SciPy's, :mod:`stmid.scipy_lapack`) through ctypes:
#: ``dggev(jobvl, jobvr, n, a, lda, b, ldb, alphar, alphai, beta, vl, ldvl, vr,
#: ldvr, work, lwork, info)``, every argument a pointer. Looked up when this
#: module is imported, so that its library is loaded before a fit limits the
#: BLAS threads (:mod:`stmid.threads` acts on the libraries loaded then).
_DGGEV = ctypes.CFUNCTYPE(None, *[ctypes.c_void_p] * 17)(routine_addresses(("dggev",))["dggev"])
_JOB_NONE = ctypes.create_string_buffer(b"N")


@functools.cache
def _dggev_lwork(n: int) -> int:
    """``dggev``'s optimal workspace for order ``n`` without eigenvectors (its
    workspace query, ``lwork = -1``; it depends on ``n`` only)."""
    ints = np.array([n, 1, -1, 0], np.intc)
    work = np.empty(1)
    p = ints.ctypes.data
    i4 = ints.itemsize
    # the query reads neither matrix nor output: work stands in for them all
    w = work.ctypes.data
    _DGGEV(ctypes.addressof(_JOB_NONE), ctypes.addressof(_JOB_NONE), p, w, p, w, p, w, w, w, w, p + i4, w,
           p + i4, w, p + 2 * i4, p + 3 * i4)
    if ints[3] != 0:
        raise np.linalg.LinAlgError(f"generalized eigenvalues (LAPACK dggev) failed, info = {int(ints[3])}")
    return max(int(work[0]), 1)


def _finite_eigvals(a: NDArray[np.float64], b: NDArray[np.float64]) -> NDArray[np.complex128]:
    """Finite eigenvalues of the real pencil ``a - s b``: LAPACK's ``dggev``
    (QZ), the routine behind ``scipy.linalg.eigvals(a, b)`` and its values bit
    for bit (same library, same workspace), called directly through ctypes
    (without SciPy's import; each seed of the order search asks). The
    matrices and outputs share one buffer, so that a call makes two ctypes
    pointers, not twenty."""
    if not (np.all(np.isfinite(a)) and np.all(np.isfinite(b))):
        raise ValueError("the pencil holds infs or NaNs")
    n = a.shape[0]
    lwork = _dggev_lwork(n)
    nn = n * n
    # a and b column-major (copies: dggev overwrites them), alphar, alphai, beta, vl/vr (unused), work
    buf = np.empty(2 * nn + 3 * n + 1 + lwork)
    buf[:nn] = np.asarray(a, dtype=np.float64).ravel(order="F")
    buf[nn:2 * nn] = np.asarray(b, dtype=np.float64).ravel(order="F")
    ints = np.array([n, 1, lwork, 0], np.intc)  # n (also lda, ldb), ldvl = ldvr, lwork, info
    d, i4 = buf.ctypes.data, ints.itemsize
    p = ints.ctypes.data
    out = d + 8 * 2 * nn
    job = ctypes.addressof(_JOB_NONE)
    _DGGEV(job, job, p, d, p, d + 8 * nn, p, out, out + 8 * n, out + 16 * n, out + 24 * n, p + i4,
           out + 24 * n, p + i4, out + 24 * n + 8, p + 2 * i4, p + 3 * i4)
    if ints[3] != 0:
        raise np.linalg.LinAlgError(f"generalized eigenvalues (LAPACK dggev) failed, info = {int(ints[3])}")
    alpha_re, alpha_im, beta = buf[2 * nn:2 * nn + 3 * n].reshape(3, n)
    finite = beta != 0
    with np.errstate(over="ignore"):
        w = (alpha_re[finite] + 1j * alpha_im[finite]) / beta[finite]
    return w[np.isfinite(w)]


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
    """Real ``(A, b, c, d)`` for ordered poles (pairs ``a, conj a`` first)."""
    poles = np.asarray(poles, complex)
    residues = np.asarray(residues, complex)
    a, b = _block_ab(poles)
    c = residues.real.copy()
    n2 = 2 * _n_pairs(poles)
    c[1:n2:2] = residues[0:n2:2].imag
    return a, b, c, float(d)


def _n_pairs(poles: NDArray[np.complex128]) -> int:
    return int(np.count_nonzero(poles.imag > 0))


def _block_ab(poles: NDArray[np.complex128]) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """``A`` (block diagonal, ``[[Re a, Im a], [-Im a, Re a]]`` per pair) and
    ``b`` (``[2, 0]`` per pair, 1 per real pole) of the real block state space
    of Gustavsen & Semlyen (1999) for ordered poles."""
    n = poles.size
    n2 = 2 * _n_pairs(poles)
    a = np.zeros((n, n))
    b = np.zeros(n)
    i = np.arange(0, n2, 2)
    up = poles[0:n2:2]
    a[i, i] = a[i + 1, i + 1] = up.real
    a[i, i + 1] = up.imag
    a[i + 1, i] = -up.imag
    r = np.arange(n2, n)
    a[r, r] = poles[n2:].real
    b[i] = 2.0
    b[r] = 1.0
    return a, b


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


def _order_poles(poles: NDArray[np.complex128]) -> NDArray[np.complex128]:
    """Stable, conjugate-paired pole list: pairs as ``a, conj(a)`` with Im a > 0
    (sorted by ``|a|``), then the real poles (by ``|a|``); poles that are not
    closed under conjugation are paired up first (:func:`_conjugate_clean`)."""
    order_paired_poles = _code().order_paired_poles
    p = np.ascontiguousarray(poles, dtype=complex)
    out = order_paired_poles(p)
    return out if out.size == p.size else order_paired_poles(_conjugate_clean(p))


@functools.cache
def _code():
    """The compiled vector fit: ``order_paired_poles`` and ``fit_scaled`` of
    :mod:`stmid.fit.vf_relocation` run from the cached machine code
    (:mod:`stmid.fit.vf_native`, no numba import), built on first use."""
    from .vf_native import native_fit

    return native_fit()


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

    Raises
    ------
    InputError
        Bad shapes, non-finite or non-positive input, too few weighted points
        for the number of unknowns, or residues that overflow double precision.
        Rank deficiency is not an error (see ``VectorFitResult.ranks``).
    """
    f = np.asarray(f_hz, dtype=float)
    # a writable copy: the compiled fit has one signature, not a second one for
    # read-only input (a FrequencyResponse's arrays), each costing a compile
    hh = np.array(h, dtype=complex)
    if f.ndim != 1 or hh.shape != f.shape:
        raise InputError(f"f_hz and h must be 1-D of equal length, got {f.shape} and {hh.shape}")
    if not (np.isfinite(f).all() and np.isfinite(hh).all()):
        raise InputError("vector fitting needs finite frequencies and responses")
    if f.size and not f.min() > 0:
        raise InputError("vector fitting needs frequencies > 0 Hz")
    if weights is None:
        w = np.ones(f.size)
    else:
        w = np.asarray(weights, dtype=float)
        if w.shape != f.shape or not (np.isfinite(w).all() and (w >= 0).all()):
            raise InputError("weights must be finite, >= 0 and one per frequency")
    if initial_poles_rad_s is None:
        if n_poles is None:
            raise InputError("give n_poles or initial_poles_rad_s")
        poles0 = starting_poles(n_poles, float(f.min()), float(f.max()))
    else:
        poles0 = np.asarray(initial_poles_rad_s, dtype=complex)
    n = poles0.size
    if asymptote not in _N_EXTRA:
        raise InputError(f"unknown asymptote {asymptote!r}", expected=" | ".join(_N_EXTRA))
    n_extra = _N_EXTRA[asymptote]
    n_unknown = n + n_extra + n + 1
    if 2 * np.count_nonzero(w) < n_unknown:
        raise InputError(
            f"{np.count_nonzero(w)} weighted points are too few for {n} poles "
            f"({n_unknown} real unknowns need at least {(n_unknown + 1) // 2} points)"
        )
    if poles0.ndim != 1 or poles0.size < 1:
        raise InputError(f"vector fitting needs at least one starting pole, got shape {poles0.shape}")
    if not (np.isfinite(poles0).all() and np.isfinite(delay_s)):
        raise InputError("starting poles and delay_s must be finite")
    fit_scaled = _code().fit_scaled
    w_ref = TWO_PI * float(f.max())
    om = TWO_PI * f / w_ref
    hd = hh * np.exp(1j * TWO_PI * f * delay_s) if delay_s else hh
    poles = _order_poles(poles0 / w_ref)
    n_steps = max(int(max_iterations), 0)
    conditions = np.empty(n_steps)
    ranks = np.empty(n_steps, dtype=np.int64)
    triangles = np.empty((n_steps, n + 1, n + 1))
    poles, res, x, rms, rms_rel, it, converged, finite = fit_scaled(
        om, np.ascontiguousarray(w), np.ascontiguousarray(hd), poles, n_extra, bool(relaxed), n_steps,
        float(tol), conditions, ranks, triangles,
    )
    if not finite:
        raise InputError(
            f"vector fitting failed: the residues for {n} poles are not finite "
            "(the response or its weights overflow double precision)"
        )
    d = float(x[n]) if n_extra >= 1 else 0.0
    e = float(x[n + 1]) if n_extra == 2 else 0.0
    return VectorFitResult(
        poles_rad_s=poles * w_ref,
        residues=res * w_ref,
        d=d,
        e=e / w_ref,
        rms=float(rms),
        rms_rel=float(rms_rel),
        iterations=it,
        converged=converged,
        delay_s=float(delay_s),
        ranks=tuple(ranks[:it].tolist()),
        full_rank=n + 1 if relaxed else n,
        _conditions=tuple(conditions[:it].tolist()),
        _triangles=tuple(
            triangles[i, :k, :k] if np.isnan(c) else None for i, (c, k) in enumerate(zip(conditions[:it], ranks[:it]))
        ),
    )
