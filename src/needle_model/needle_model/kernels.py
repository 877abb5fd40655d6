"""Compiled (numba) kernels of the model's hot paths.

The equations are those of ``banded`` (module docstring there), the iteration that of
``VirtualSpringsModel.solve`` and the linearisation that of ``jacobian``; the numpy /
LAPACK code in those modules stays as the reference the tests compare these kernels
with. What is here, and why: at N = 32 one fixed-point pass is about 25 numpy calls of
1-2 us each; compiled, the whole iteration is one call.

* Band storage: ``ab`` has shape (n, 23), ``ab[c, KV + r - c] = A[r, c]`` (KV = KL + KU):
  the memory layout of LAPACK's Fortran-ordered (2 KL + KU + 1, n) gbtrf array, so the
  column operations of the elimination run on contiguous memory.
* ``gbtrf`` / ``gbtrs1`` / ``gbtrs``: LAPACK's unblocked dgbtf2 (what dgbtrf runs for
  KL = 7 < its block size) and dgbtrs, operation for operation: partial pivoting over
  the KL rows below the diagonal, the same fill-in bound JU; zero multipliers and zero
  pivot-row entries are skipped (a - 0 * u = a), and multiply-adds are fused as the
  BLAS kernels do. On this machine the factors equal LAPACK's bit for bit; the tests
  ask 1e-12 relative of the solutions. ``compress_lu`` + ``solve6``: the same solve
  for the Jacobian's six right-hand sides on the non-zeros only.
* ``solve_fixed_point``: every pass of ``VirtualSpringsModel.solve`` (assembly, factor
  or chord step, tip-frame turn, arc lengths by the 4-point Gauss rule, junction
  tangents, the change measure, the final torsion-free transport).
* ``jacobian_fast``: the whole of ``jacobian.jacobian_fast`` (one factorisation, six
  right-hand sides, the linearised passes, the frame rates of the bevel-load direction).
* ``shape_sensitivity`` and ``fit_residuals``: the K_T estimator's residual and its
  derivative (``estimator._shape_sensitivity`` / ``_nearest`` / ``residuals_reference``).
* ``pose_check``, ``slide_lengths``, ``predict``, ``tip_point``: the small steps of
  ``update`` around the solve (each was several numpy calls).

Compiled once per machine into ``__pycache__`` beside this file (``cache=True``); a new
process loads the machine code from there.
"""

from __future__ import annotations

import math
import threading

import numpy as np
from numba import njit

KL, KU = 7, 8
KV = KL + KU  # row of the diagonal in band storage
LDAB = 2 * KL + KU + 1

_x, _w = np.polynomial.legendre.leggauss(4)
GL_X = 0.5 * (_x + 1.0)  # 4-point Gauss-Legendre rule on [0, 1]
GL_W = 0.5 * _w
del _x, _w

ST_OK, ST_CAP, ST_NONFINITE, ST_OPPOSITE, ST_SINGULAR = 0, 1, 2, 3, 4
CHORD_SMALL = 1e-4  # plane (rad) / length (per spacing) change a chord step absorbs


# ---------------------------------------------------------------------------- band LU
# Indices into the flat band array are unsigned (np.uint64): numba then omits the
# negative-index wrap-around test on every access (a third of the solve time).
_U = np.uint64


@njit(cache=True, fastmath={'contract'})
def gbtrf(ab, piv):
    """LU with partial pivoting of the band matrix ``ab`` (n, 23) in place (dgbtf2).

    The rank-1 update skips zero multipliers as well as the zeros of the pivot row (the
    reference dger skips only the latter): the same arithmetic on the non-zeros, so the
    same factors, in less time on this sparse band. Returns info: 0, or j + 1 for the
    first zero pivot (column j)."""
    n = ab.shape[0]
    a = ab.reshape(-1)
    LD = _U(LDAB)
    # fill-in rows of the first columns (dgbtf2 zeroes them; the assembly also does)
    for j in range(KU + 1, min(KV, n)):
        for i in range(KV - j, KL):
            ab[j, i] = 0.0
    ju = 0
    info = 0
    rows = np.empty(KL, dtype=np.uint64)
    mult = np.empty(KL)
    for j in range(n):
        if j + KV < n:
            for i in range(KL):
                a[_U(j + KV) * LD + _U(i)] = 0.0
        km = min(KL, n - 1 - j)
        cj = _U(j) * LD + _U(KV)  # flat index of the diagonal of column j
        jp = 0
        amax = abs(a[cj])
        for i in range(1, km + 1):
            v = abs(a[cj + _U(i)])
            if v > amax:
                amax = v
                jp = i
        piv[j] = j + jp
        if a[cj + _U(jp)] != 0.0:
            ju = max(ju, min(j + KU + jp, n - 1))
            if jp != 0:
                for c in range(j, ju + 1):
                    o = _U(c) * LD + _U(KV + j - c)
                    t = a[o + _U(jp)]
                    a[o + _U(jp)] = a[o]
                    a[o] = t
            if km > 0:
                r = 1.0 / a[cj]
                cnt = 0
                for i in range(1, km + 1):
                    v = a[cj + _U(i)] * r
                    a[cj + _U(i)] = v
                    if v != 0.0:  # the band is sparse: about 3 of 7 are not
                        rows[cnt] = _U(i)
                        mult[cnt] = v
                        cnt += 1
                if cnt:
                    for c in range(j + 1, ju + 1):
                        o = _U(c) * LD + _U(KV + j - c)
                        u = a[o]
                        if u != 0.0:
                            for q in range(cnt):
                                a[o + rows[q]] -= mult[q] * u
        elif info == 0:
            info = j + 1
    return info


@njit(cache=True, fastmath={'contract'})
def gbtrs1(ab, piv, x):
    """Solve A x = b in place (b given in x, (n,)) with the factors of ``gbtrf`` (dgbtrs)."""
    n = ab.shape[0]
    a = ab.reshape(-1)
    LD = _U(LDAB)
    for j in range(n - 1):
        lm = min(KL, n - 1 - j)
        p = piv[j]
        if p != j:
            t = x[p]
            x[p] = x[j]
            x[j] = t
        xj = x[j]
        if xj != 0.0:
            cj = _U(j) * LD + _U(KV)
            for i in range(1, lm + 1):
                x[_U(j + i)] -= a[cj + _U(i)] * xj
    for j in range(n - 1, -1, -1):
        xj = x[j]
        if xj != 0.0:
            cj = _U(j) * LD + _U(KV)
            xj = xj / a[cj]
            x[j] = xj
            base = cj - _U(j)
            for i in range(max(0, j - KV), j):
                x[_U(i)] -= xj * a[base + _U(i)]


@njit(cache=True, fastmath={'contract'})
def gbtrs(ab, piv, b):
    """``gbtrs1`` for several right-hand sides, b (n, K) (one rhs a column, rows
    contiguous: each elimination step works on K values at once)."""
    n = ab.shape[0]
    K = b.shape[1]
    a = ab.reshape(-1)
    LD = _U(LDAB)
    for j in range(n - 1):
        lm = min(KL, n - 1 - j)
        p = piv[j]
        if p != j:
            for k in range(K):
                t = b[p, k]
                b[p, k] = b[j, k]
                b[j, k] = t
        cj = _U(j) * LD + _U(KV)
        for i in range(1, lm + 1):
            l = a[cj + _U(i)]
            if l != 0.0:
                for k in range(K):
                    b[j + i, k] -= l * b[j, k]
    for j in range(n - 1, -1, -1):
        cj = _U(j) * LD + _U(KV)
        d = a[cj]
        for k in range(K):
            b[j, k] = b[j, k] / d
        base = cj - _U(j)
        for i in range(max(0, j - KV), j):
            u = a[base + _U(i)]
            if u != 0.0:
                for k in range(K):
                    b[i, k] -= u * b[j, k]


@njit(cache=True)
def compress_lu(ab, fw=None, iw=None):
    """The non-zeros of the factors of ``gbtrf``, column by column, for repeated solves:
    (lptr, lrow, lval) the multipliers below the diagonal, (uptr, urow, uval) the entries
    of U above it, diag its diagonal. About 8 of the 22 band entries a column are not
    zero, so ``solve6`` does a third of the work of ``gbtrs``. fw, iw: float and integer
    buffers of at least ``lu_sizes(n)`` to carve the arrays from (else allocated)."""
    n = ab.shape[0]
    nf, ni = lu_sizes(n)
    if iw is None:
        iw = np.empty(ni, dtype=np.int64)
    if fw is None:
        fw = np.empty(nf)
    lptr = iw[0 : n + 1]
    uptr = iw[n + 1 : 2 * n + 2]
    lrow = iw[2 * n + 2 : 2 * n + 2 + n * KL]
    urow = iw[2 * n + 2 + n * KL : ni]
    lval = fw[0 : n * KL]
    uval = fw[n * KL : n * (KL + KV)]
    diag = fw[n * (KL + KV) : nf]
    lptr[0] = 0
    uptr[0] = 0
    nl = 0
    nu = 0
    for j in range(n):
        for i in range(1, min(KL, n - 1 - j) + 1):
            v = ab[j, KV + i]
            if v != 0.0:
                lrow[nl] = j + i
                lval[nl] = v
                nl += 1
        lptr[j + 1] = nl
        diag[j] = ab[j, KV]
        for i in range(max(0, j - KV), j):
            v = ab[j, KV + i - j]
            if v != 0.0:
                urow[nu] = i
                uval[nu] = v
                nu += 1
        uptr[j + 1] = nu
    return lptr, lrow, lval, uptr, urow, uval, diag


@njit(cache=True)
def lu_sizes(n):
    """(floats, integers) ``compress_lu`` needs for n unknowns."""
    return n * (KL + KV + 1), 2 * n + 2 + n * (KL + KV)


@njit(cache=True, fastmath={'contract'})
def _row_sub6(b, i, c, b0, b1, b2, b3, b4, b5):
    """b[i, :6] -= c * (b0, ..., b5)."""
    b[i, 0] -= c * b0
    b[i, 1] -= c * b1
    b[i, 2] -= c * b2
    b[i, 3] -= c * b3
    b[i, 4] -= c * b4
    b[i, 5] -= c * b5


@njit(cache=True, fastmath={'contract'})
def solve6(piv, lu, b):
    """``gbtrs`` for six right-hand sides b (n, 6) with the factors of ``compress_lu``
    (the same operations on the non-zeros, in the same order). The six values of the
    pivot row are held in registers: the compiler cannot prove rows i and j distinct,
    so reading them from b each time would reload them after every store."""
    lptr, lrow, lval, uptr, urow, uval, diag = lu
    n = b.shape[0]
    for j in range(n - 1):
        p = piv[j]
        if p != j:
            for k in range(6):
                t = b[p, k]
                b[p, k] = b[j, k]
                b[j, k] = t
        b0, b1, b2, b3, b4, b5 = b[j, 0], b[j, 1], b[j, 2], b[j, 3], b[j, 4], b[j, 5]
        for q in range(lptr[j], lptr[j + 1]):
            i = lrow[q]
            l = lval[q]
            _row_sub6(b, i, l, b0, b1, b2, b3, b4, b5)
    for j in range(n - 1, -1, -1):
        d = diag[j]
        b0, b1, b2 = b[j, 0] / d, b[j, 1] / d, b[j, 2] / d
        b3, b4, b5 = b[j, 3] / d, b[j, 4] / d, b[j, 5] / d
        b[j, 0], b[j, 1], b[j, 2], b[j, 3], b[j, 4], b[j, 5] = b0, b1, b2, b3, b4, b5
        for q in range(uptr[j], uptr[j + 1]):
            i = urow[q]
            u = uval[q]
            _row_sub6(b, i, u, b0, b1, b2, b3, b4, b5)


# ---------------------------------------------------------------------------- assembly
@njit(cache=True)
def plane_basis(nrm, e1, e2):
    """frames.plane_basis, row by row, into e1, e2 (N, 3)."""
    for i in range(nrm.shape[0]):
        x = nrm[i, 0]
        y = nrm[i, 1]
        z = nrm[i, 2]
        s = 1.0 if z >= 0.0 else -1.0
        a = -1.0 / (s + z)
        b = x * y * a
        e1[i, 0] = 1.0 + s * x * x * a
        e1[i, 1] = s * b
        e1[i, 2] = -s * x
        e2[i, 0] = b
        e2[i, 1] = s + y * y * a
        e2[i, 2] = -y


@njit(cache=True)
def spring_kappa(ks, depth, last_len, cfac, out):
    """kappa_i = K_T(s_i) l_i H^3 / (6 EI) with the dual-cell weights l_i of
    ``VirtualSpringsModel.weights`` (the last one follows the last segment length)."""
    N = depth.shape[0]
    if N == 0:
        return
    D = depth[N - 1] + last_len
    prev = 0.0
    for i in range(N):
        if i < N - 1:
            nxt = 0.5 * (depth[i] + depth[i + 1])
        else:
            nxt = max(D, depth[N - 1])
        out[i] = ks[i] * (nxt - prev) * cfac
        prev = nxt


@njit(cache=True)
def assemble_band(lam, kappa, e1, e2, nrm, ab):
    """The matrix of ``banded.assemble_band`` in kernel band storage (ab zeroed here)."""
    n = ab.shape[0]
    N = nrm.shape[0]
    ab[:, :] = 0.0
    for j in range(6):
        ab[j, KV] = 1.0
    for i in range(N):
        r0 = 6 + 12 * i
        c0 = 12 * i
        l = lam[i]
        l2 = l * l
        l3 = l2 * l
        for j in range(3):
            r = r0 + j  # C0
            ab[c0 + j, KV + r - c0 - j] = 1.0
            ab[c0 + 3 + j, KV + r - c0 - 3 - j] = l
            ab[c0 + 6 + j, KV + r - c0 - 6 - j] = l2
            ab[c0 + 9 + j, KV + r - c0 - 9 - j] = l3
            ab[c0 + 12 + j, KV + r - c0 - 12 - j] = -1.0
            r = r0 + 3 + j  # C1
            ab[c0 + 3 + j, KV + r - c0 - 3 - j] = 1.0
            ab[c0 + 6 + j, KV + r - c0 - 6 - j] = 2.0 * l
            ab[c0 + 9 + j, KV + r - c0 - 9 - j] = 3.0 * l2
            ab[c0 + 15 + j, KV + r - c0 - 15 - j] = -1.0
            r = r0 + 6 + j  # C2
            ab[c0 + 6 + j, KV + r - c0 - 6 - j] = 2.0
            ab[c0 + 9 + j, KV + r - c0 - 9 - j] = 6.0 * l
            ab[c0 + 18 + j, KV + r - c0 - 18 - j] = -2.0
        k = kappa[i]
        for j in range(3):
            r = r0 + 9  # shear, e1
            ab[c0 + 9 + j, KV + r - c0 - 9 - j] = -e1[i, j]
            ab[c0 + 21 + j, KV + r - c0 - 21 - j] = e1[i, j]
            ab[c0 + 12 + j, KV + r - c0 - 12 - j] = k * e1[i, j]
            r = r0 + 10  # shear, e2
            ab[c0 + 9 + j, KV + r - c0 - 9 - j] = -e2[i, j]
            ab[c0 + 21 + j, KV + r - c0 - 21 - j] = e2[i, j]
            ab[c0 + 12 + j, KV + r - c0 - 12 - j] = k * e2[i, j]
            r = r0 + 11  # plane
            ab[c0 + 12 + j, KV + r - c0 - 12 - j] = nrm[i, j]
    lt = 6.0 * lam[N]
    for j in range(3):
        ab[n - 3 + j, KV - 3] = 1.0  # row n-6+j, col n-3+j
        ab[n - 6 + j, KV + 3] = 2.0  # row n-3+j, col n-6+j
        ab[n - 3 + j, KV] = lt  # row n-3+j, col n-3+j


@njit(cache=True)
def band_rhs(p_base, t_base, H, sf, sm, fv, mv, kappa, e1, e2, nrm, rest, rhs):
    """``banded.band_rhs`` (sf = H^3 / (6 EI), sm = H^2 / EI)."""
    n = rhs.shape[0]
    N = nrm.shape[0]
    rhs[:] = 0.0
    for j in range(3):
        rhs[j] = p_base[j]
        rhs[3 + j] = H * t_base[j]
    for i in range(N):
        b = 6 + 12 * i
        rhs[b + 9] = kappa[i] * (e1[i, 0] * rest[i, 0] + e1[i, 1] * rest[i, 1] + e1[i, 2] * rest[i, 2])
        rhs[b + 10] = kappa[i] * (e2[i, 0] * rest[i, 0] + e2[i, 1] * rest[i, 1] + e2[i, 2] * rest[i, 2])
        rhs[b + 11] = nrm[i, 0] * rest[i, 0] + nrm[i, 1] * rest[i, 1] + nrm[i, 2] * rest[i, 2]
    for j in range(3):
        rhs[n - 6 + j] = -fv[j] * sf
        rhs[n - 3 + j] = -mv[j] * sm


@njit(cache=True)
def residual(lam, kappa, e1, e2, nrm, rhs, x, out):
    """out = rhs - A x from the structure of the equations (no matrix)."""
    n = x.shape[0]
    N = nrm.shape[0]
    for j in range(6):
        out[j] = rhs[j] - x[j]
    for i in range(N):
        r0 = 6 + 12 * i
        a = 12 * i
        b = a + 12
        l = lam[i]
        l2 = l * l
        l3 = l2 * l
        for j in range(3):
            out[r0 + j] = rhs[r0 + j] - (
                x[a + j] + l * x[a + 3 + j] + l2 * x[a + 6 + j] + l3 * x[a + 9 + j] - x[b + j]
            )
            out[r0 + 3 + j] = rhs[r0 + 3 + j] - (
                x[a + 3 + j] + 2.0 * l * x[a + 6 + j] + 3.0 * l2 * x[a + 9 + j] - x[b + 3 + j]
            )
            out[r0 + 6 + j] = rhs[r0 + 6 + j] - (
                2.0 * x[a + 6 + j] + 6.0 * l * x[a + 9 + j] - 2.0 * x[b + 6 + j]
            )
        s1 = 0.0
        s2 = 0.0
        s3 = 0.0
        k = kappa[i]
        for j in range(3):
            s1 += e1[i, j] * (x[b + 9 + j] - x[a + 9 + j]) + k * e1[i, j] * x[b + j]
            s2 += e2[i, j] * (x[b + 9 + j] - x[a + 9 + j]) + k * e2[i, j] * x[b + j]
            s3 += nrm[i, j] * x[b + j]
        out[r0 + 9] = rhs[r0 + 9] - s1
        out[r0 + 10] = rhs[r0 + 10] - s2
        out[r0 + 11] = rhs[r0 + 11] - s3
    lt = 6.0 * lam[N]
    for j in range(3):
        out[n - 6 + j] = rhs[n - 6 + j] - x[n - 3 + j]
        out[n - 3 + j] = rhs[n - 3 + j] - (2.0 * x[n - 6 + j] + lt * x[n - 3 + j])


@njit(cache=True)
def arc_lengths(coef, seglen, H, out):
    """Arc length of every segment, 4-point Gauss-Legendre on |S'| (model.arc_lengths)."""
    for s in range(seglen.shape[0]):
        lam = seglen[s] / H
        acc = 0.0
        for g in range(4):
            u = lam * GL_X[g]
            b1 = 2.0 * u
            b2 = 3.0 * u * u
            d0 = coef[s, 1, 0] + b1 * coef[s, 2, 0] + b2 * coef[s, 3, 0]
            d1 = coef[s, 1, 1] + b1 * coef[s, 2, 1] + b2 * coef[s, 3, 1]
            d2 = coef[s, 1, 2] + b1 * coef[s, 2, 2] + b2 * coef[s, 3, 2]
            acc += math.sqrt(d0 * d0 + d1 * d1 + d2 * d2) * GL_W[g]
        out[s] = acc * lam


# ---------------------------------------------------------------------------- frames
@njit(cache=True)
def rotate_frame_to(R, bx, by, bz):
    """frames.rotate_frame_to in place on R (3, 3); False for opposite vectors."""
    ax = R[0, 2]
    ay = R[1, 2]
    az = R[2, 2]
    x0 = R[0, 0]
    x1 = R[1, 0]
    x2 = R[2, 0]
    vx = ay * bz - az * by
    vy = az * bx - ax * bz
    vz = ax * by - ay * bx
    c = ax * bx + ay * by + az * bz
    if c <= -1.0 + 1e-12:
        return False
    wx = vy * x2 - vz * x1
    wy = vz * x0 - vx * x2
    wz = vx * x1 - vy * x0
    ux = vy * wz - vz * wy
    uy = vz * wx - vx * wz
    uz = vx * wy - vy * wx
    f = 1.0 / (1.0 + c)
    x0, x1, x2 = x0 + wx + f * ux, x1 + wy + f * uy, x2 + wz + f * uz
    d = x0 * bx + x1 * by + x2 * bz
    x0, x1, x2 = x0 - d * bx, x1 - d * by, x2 - d * bz
    nx = 1.0 / math.sqrt(x0 * x0 + x1 * x1 + x2 * x2)
    x0, x1, x2 = x0 * nx, x1 * nx, x2 * nx
    R[0, 0] = x0
    R[1, 0] = x1
    R[2, 0] = x2
    R[0, 1] = by * x2 - bz * x1
    R[1, 1] = bz * x0 - bx * x2
    R[2, 1] = bx * x1 - by * x0
    R[0, 2] = bx
    R[1, 2] = by
    R[2, 2] = bz
    return True


@njit(cache=True)
def tip_tangent(coef, lam_last):
    """Unit tangent at the tip, c1 + 2 c2 u + 3 c3 u^2 normalised (model._tip_tangent)."""
    S = coef.shape[0] - 1
    uu = lam_last * lam_last
    t0 = coef[S, 1, 0] + 2.0 * coef[S, 2, 0] * lam_last + 3.0 * coef[S, 3, 0] * uu
    t1 = coef[S, 1, 1] + 2.0 * coef[S, 2, 1] * lam_last + 3.0 * coef[S, 3, 1] * uu
    t2 = coef[S, 1, 2] + 2.0 * coef[S, 2, 2] * lam_last + 3.0 * coef[S, 3, 2] * uu
    r = math.sqrt(t0 * t0 + t1 * t1 + t2 * t2)
    return t0 / r, t1 / r, t2 / r


@njit(cache=True)
def _turn(x0, x1, x2, ax, ay, az, bx, by, bz):
    """x turned by the minimal rotation taking unit a to unit b:
    x + v x x + v x (v x x) / (1 + c), v = a x b, c = a . b."""
    vx = ay * bz - az * by
    vy = az * bx - ax * bz
    vz = ax * by - ay * bx
    c = ax * bx + ay * by + az * bz
    wx = vy * x2 - vz * x1
    wy = vz * x0 - vx * x2
    wz = vx * x1 - vy * x0
    ux = vy * wz - vz * wy
    uy = vz * wx - vx * wz
    uz = vx * wy - vy * wx
    f = 1.0 / (1.0 + c)
    return x0 + wx + f * ux, x1 + wy + f * uy, x2 + wz + f * uz


@njit(cache=True)
def _write_frame(x0, x1, x2, ax, ay, az, out):
    """out = [x, z x x, z] with z = a and x made orthonormal to it."""
    d = x0 * ax + x1 * ay + x2 * az
    x0 -= d * ax
    x1 -= d * ay
    x2 -= d * az
    r = math.sqrt(x0 * x0 + x1 * x1 + x2 * x2)
    x0 /= r
    x1 /= r
    x2 /= r
    out[0, 0] = x0
    out[1, 0] = x1
    out[2, 0] = x2
    out[0, 1] = ay * x2 - az * x1
    out[1, 1] = az * x0 - ax * x2
    out[2, 1] = ax * x1 - ay * x0
    out[0, 2] = ax
    out[1, 2] = ay
    out[2, 2] = az


@njit(cache=True)
def transport(R0, coef, lam_last, out):
    """Tip frame of ``coef`` carried from R0 along the junction tangents without torsion
    (model.tip_frame_for / frames.transport_frame), into out (3, 3)."""
    x0 = R0[0, 0]
    x1 = R0[1, 0]
    x2 = R0[2, 0]
    ax = R0[0, 2]
    ay = R0[1, 2]
    az = R0[2, 2]
    S = coef.shape[0]
    for s in range(1, S + 1):
        if s < S:
            bx = coef[s, 1, 0]
            by = coef[s, 1, 1]
            bz = coef[s, 1, 2]
            r = math.sqrt(bx * bx + by * by + bz * bz)
            bx /= r
            by /= r
            bz /= r
        else:
            bx, by, bz = tip_tangent(coef, lam_last)
        x0, x1, x2 = _turn(x0, x1, x2, ax, ay, az, bx, by, bz)
        ax, ay, az = bx, by, bz
    _write_frame(x0, x1, x2, ax, ay, az, out)


# ---------------------------------------------------------------------------- the solve
@njit(cache=True)
def _linear_pass(
    seglen,
    normals,
    rest,
    depth,
    ks,
    p_base,
    R_base,
    R_tip,
    H,
    cfac,
    sm,
    f,
    m,
    lam,
    kappa,
    e1,
    e2,
    rhs,
    ab,
    piv,
    x,
    chord,
    work,
):
    """Assemble and solve one linear system (factor, or a chord step with the LU in ab).
    Returns (info, step): info != 0 for a zero pivot; x is overwritten with the solution."""
    S = seglen.shape[0]
    for s in range(S):
        lam[s] = seglen[s] / H
    plane_basis(normals, e1, e2)
    spring_kappa(ks, depth, seglen[S - 1], cfac, kappa)
    fv = np.empty(3)
    mv = np.empty(3)
    for j in range(3):
        fv[j] = f * R_tip[j, 1]
        mv[j] = m * R_tip[j, 1]
    band_rhs(p_base, R_base[:, 2], H, cfac, sm, fv, mv, kappa, e1, e2, normals, rest, rhs)
    n = rhs.shape[0]
    if not chord:
        assemble_band(lam, kappa, e1, e2, normals, ab)
        info = gbtrf(ab, piv)
        if info != 0:
            return info, 0.0
        x[:] = rhs
        gbtrs1(ab, piv, x)
        return 0, 0.0
    residual(lam, kappa, e1, e2, normals, rhs, x, work)
    gbtrs1(ab, piv, work)
    step = 0.0
    for i in range(n):
        x[i] += work[i]
        a = abs(work[i])
        if a > step:
            step = a
    return 0, step


@njit(cache=True)
def solve_fixed_point(
    seglen,
    normals,
    rest,
    depth,
    ks,
    p_base,
    R_base,
    R_tip,
    coef,
    H,
    EI,
    L,
    tol,
    f,
    m,
    cap,
    frozen,
    loaded,
    init_frame,
    final_linear,
    overrun,
    chord_geo=True,
    fw=None,
    iw=None,
):
    """The iteration of ``VirtualSpringsModel.solve`` (its docstring), in place on the
    arrays seglen (S,), normals (N, 3), R_tip (3, 3) and coef (S, 4, 3).

    f, m: the bevel load magnitudes (F_tip, M_tip, already ramped), their direction the
    tip frame's y axis. Returns (status, iterations, change, overrun, transported,
    info): status ST_*; transported tells that R_tip was carried from R_base. fw, iw:
    work buffers of at least (n LDAB, n) for the band and its pivots (``workspace``),
    else allocated.
    """
    S = seglen.shape[0]
    N = S - 1
    n = 12 * S
    cfac = H**3 / (6.0 * EI)
    sm = H**2 / EI
    lam = np.empty(S)
    kappa = np.empty(N)
    e1 = np.empty((N, 3))
    e2 = np.empty((N, 3))
    rhs = np.empty(n)
    if fw is None or iw is None or fw.shape[0] < n * LDAB or iw.shape[0] < n:
        ab = np.empty((n, LDAB))
        piv = np.empty(n, dtype=np.int64)
    else:
        ab = fw[0 : n * LDAB].reshape(n, LDAB)
        piv = iw[0:n]
    x = np.empty(n)
    work = np.empty(n)
    arc = np.empty(S)
    Rt = np.empty((3, 3))
    cflat = coef.reshape(n)
    transported = False
    if loaded and init_frame:
        transport(R_base, coef, seglen[N] / H, Rt)
        R_tip[:, :] = Rt
        transported = True
    chord = False
    prev_change = np.inf
    prev_geo = np.inf
    prev_step = np.inf
    acc_geo = 0.0
    change = 0.0
    for it in range(1, cap + 1):
        info, step = _linear_pass(
            seglen,
            normals,
            rest,
            depth,
            ks,
            p_base,
            R_base,
            R_tip,
            H,
            cfac,
            sm,
            f,
            m,
            lam,
            kappa,
            e1,
            e2,
            rhs,
            ab,
            piv,
            x,
            chord,
            work,
        )
        if info != 0:
            return ST_SINGULAR, it, change, overrun, transported, info
        cflat[:] = x
        if loaded:
            bx, by, bz = tip_tangent(coef, seglen[N] / H)
            if not rotate_frame_to(R_tip, bx, by, bz):
                return ST_OPPOSITE, it, change, overrun, transported, 0
        for i in range(n):
            if not math.isfinite(x[i]):
                return ST_NONFINITE, it, change, overrun, transported, 0
        arc_lengths(coef, seglen, H, arc)
        change = 0.0
        if N:
            for i in range(N):
                t0 = coef[i + 1, 1, 0]
                t1 = coef[i + 1, 1, 1]
                t2 = coef[i + 1, 1, 2]
                r = math.sqrt(t0 * t0 + t1 * t1 + t2 * t2)
                t0 /= r
                t1 /= r
                t2 /= r
                if not frozen:
                    change = max(
                        change, abs(t0 - normals[i, 0]), abs(t1 - normals[i, 1]), abs(t2 - normals[i, 2])
                    )
                    normals[i, 0] = t0
                    normals[i, 1] = t1
                    normals[i, 2] = t2
            tot = 0.0
            dl = 0.0
            for i in range(N):
                tot += arc[i]
                dl = max(dl, abs(arc[i] - seglen[i]))
                seglen[i] = arc[i]
            target = L - tot
            overrun = target < 1e-9 * H
            target = max(target, 1e-9 * H)
            last = seglen[N] * target / arc[N] if arc[N] > 1e-300 else target
        else:
            dl = 0.0
            last = seglen[0] * L / arc[0]
        dl = max(dl, abs(last - seglen[N]))
        seglen[N] = last
        geo = max(change, dl / H)
        change = max(geo, step / H)
        if chord_geo:
            # chord passes (the last LU, the current matrix's residual) while the matrix
            # settles: its own change contracting (not that of the solution, which a
            # chord step adds to), or, near the fixed point, while the planes and
            # lengths have moved by less than CHORD_SMALL since the factorisation (the
            # chord step is then exact to that order) and its corrections contract
            was_chord = chord
            acc_geo = acc_geo + geo if was_chord else geo
            chord = N > 0 and (geo < 0.5 * prev_geo or (acc_geo < CHORD_SMALL and step < 0.5 * prev_step))
            prev_step = step if was_chord else np.inf
        else:
            chord = N > 0 and change < 0.5 * prev_change
        prev_change = change
        prev_geo = geo
        if change < tol:
            transport(R_base, coef, seglen[N] / H, Rt)
            transported = True
            if loaded:
                dy = max(
                    abs(Rt[0, 1] - R_tip[0, 1]), abs(Rt[1, 1] - R_tip[1, 1]), abs(Rt[2, 1] - R_tip[2, 1])
                )
                R_tip[:, :] = Rt
                if dy >= tol:
                    change = dy
                    prev_change = dy
                    prev_geo = dy
                    chord = False
                    continue
            else:
                R_tip[:, :] = Rt
            return ST_OK, it, change, overrun, transported, 0
    if final_linear:
        info, step = _linear_pass(
            seglen,
            normals,
            rest,
            depth,
            ks,
            p_base,
            R_base,
            R_tip,
            H,
            cfac,
            sm,
            f,
            m,
            lam,
            kappa,
            e1,
            e2,
            rhs,
            ab,
            piv,
            x,
            False,
            work,
        )
        if info != 0:
            return ST_SINGULAR, cap, change, overrun, transported, info
        cflat[:] = x
        transport(R_base, coef, seglen[N] / H, Rt)
        R_tip[:, :] = Rt
        transported = True
    return ST_CAP, cap, change, overrun, transported, 0


@njit(cache=True)
def solve_linear_system(seglen, normals, rest, depth, ks, p_base, R_base, R_tip, H, EI, f, m):
    """x of the linear system at the current state (factor + solve), and info."""
    S = seglen.shape[0]
    N = S - 1
    n = 12 * S
    x = np.empty(n)
    info, _ = _linear_pass(
        seglen,
        normals,
        rest,
        depth,
        ks,
        p_base,
        R_base,
        R_tip,
        H,
        H**3 / (6.0 * EI),
        H**2 / EI,
        f,
        m,
        np.empty(S),
        np.empty(N),
        np.empty((N, 3)),
        np.empty((N, 3)),
        np.empty(n),
        np.empty((n, LDAB)),
        np.empty(n, dtype=np.int64),
        x,
        False,
        np.empty(n),
    )
    return x, info


# ---------------------------------------------------------------------------- Jacobian
@njit(cache=True)
def weights(depth, last_len, out):
    """Dual-cell weights l_i of ``VirtualSpringsModel.weights`` into out (N,)."""
    N = depth.shape[0]
    if N == 0:
        return
    D = depth[N - 1] + last_len
    prev = 0.0
    for i in range(N):
        nxt = 0.5 * (depth[i] + depth[i + 1]) if i < N - 1 else max(D, depth[N - 1])
        out[i] = nxt - prev
        prev = nxt


@njit(cache=True)
def exp_so3(wx, wy, wz):
    """frames.exp_so3 (Rodrigues), as a new (3, 3)."""
    th = math.sqrt(wx * wx + wy * wy + wz * wz)
    K = np.zeros((3, 3))
    K[0, 1] = -wz
    K[0, 2] = wy
    K[1, 0] = wz
    K[1, 2] = -wx
    K[2, 0] = -wy
    K[2, 1] = wx
    KK = np.zeros((3, 3))
    for i in range(3):
        for j in range(3):
            KK[i, j] = K[i, 0] * K[0, j] + K[i, 1] * K[1, j] + K[i, 2] * K[2, j]
    out = np.eye(3)
    if th < 1e-8:
        a = 1.0
        b = 0.5
    else:
        a = math.sin(th) / th
        b = (1.0 - math.cos(th)) / (th * th)
    for i in range(3):
        for j in range(3):
            out[i, j] += a * K[i, j] + b * KK[i, j]
    return out


@njit(cache=True)
def transport_tangents(R0, tg, out):
    """frames.transport_frame: R0 carried along unit tangents tg (M, 3), tg[0] = R0's z."""
    x0 = R0[0, 0]
    x1 = R0[1, 0]
    x2 = R0[2, 0]
    ax = tg[0, 0]
    ay = tg[0, 1]
    az = tg[0, 2]
    for s in range(1, tg.shape[0]):
        bx = tg[s, 0]
        by = tg[s, 1]
        bz = tg[s, 2]
        x0, x1, x2 = _turn(x0, x1, x2, ax, ay, az, bx, by, bz)
        ax, ay, az = bx, by, bz
    _write_frame(x0, x1, x2, ax, ay, az, out)


@njit(cache=True)
def _frame_rates(coef, dc, dL, lam_last, H, rot_p, R_tip, h, only_rotations, out):
    """d R_tip / d(direction), one-sided over h, (K, 3, 3) (jacobian.frame_rates)."""
    K = dc.shape[0]
    S = coef.shape[0]
    N = S - 1
    tg = np.empty((S + 1, 3))
    Rk = np.empty((3, 3))
    for k in range(K):
        if only_rotations and k < 3:
            out[k] = 0.0
            continue
        for j in range(3):
            tg[0, j] = rot_p[k, j, 2]
        for s in range(1, S):
            t0 = coef[s, 1, 0] + h * dc[k, s, 1, 0]
            t1 = coef[s, 1, 1] + h * dc[k, s, 1, 1]
            t2 = coef[s, 1, 2] + h * dc[k, s, 1, 2]
            r = math.sqrt(t0 * t0 + t1 * t1 + t2 * t2)
            tg[s, 0] = t0 / r
            tg[s, 1] = t1 / r
            tg[s, 2] = t2 / r
        lt = lam_last + h * (dL[k, N] / H)
        for j in range(3):
            c1 = coef[N, 1, j] + h * dc[k, N, 1, j]
            c2 = coef[N, 2, j] + h * dc[k, N, 2, j]
            c3 = coef[N, 3, j] + h * dc[k, N, 3, j]
            tg[S, j] = c1 + 2.0 * c2 * lt + 3.0 * c3 * lt**2
        r = math.sqrt(tg[S, 0] ** 2 + tg[S, 1] ** 2 + tg[S, 2] ** 2)
        for j in range(3):
            tg[S, j] /= r
        transport_tangents(rot_p[k], tg, Rk)
        for i in range(3):
            for j in range(3):
                out[k, i, j] = (Rk[i, j] - R_tip[i, j]) / h


@njit(cache=True)
def _load_rhs(B, rates, f, mtip, H, EI, out):
    """The base columns B (n, K) with the bevel load turned by the frame rates."""
    n = B.shape[0]
    out[:, :] = B
    for k in range(B.shape[1]):
        for j in range(3):
            dy = rates[k, j, 1]
            out[n - 6 + j, k] = -f * dy * H**3 / (6.0 * EI)
            out[n - 3 + j, k] = -mtip * dy * H**2 / EI


@njit(cache=True)
def jacobian_sizes(n):
    """(floats, integers) of work buffer ``jacobian_fast`` needs for n unknowns."""
    lf, li = lu_sizes(n)
    return n * LDAB + 4 * n * 6 + lf, n + li


_WORK = threading.local()


def workspace(nf, ni):
    """Work buffers (float64 (>= nf,), int64 (>= ni,)) for the kernels, kept per thread
    and grown as needed. The large temporaries of a kernel are carved from them instead
    of allocated per call: at N = 400 a Jacobian's dozen arrays of 0.2-0.9 MB cost about
    40 % of its time in fresh pages on this VM (the allocator returns them to the system
    on every free)."""
    buf = getattr(_WORK, 'buf', None)
    if buf is None or buf[0].shape[0] < nf or buf[1].shape[0] < ni:
        old_f, old_i = (0, 0) if buf is None else (buf[0].shape[0], buf[1].shape[0])
        buf = (np.empty(max(nf, old_f)), np.empty(max(ni, old_i), dtype=np.int64))
        _WORK.buf = buf
    return buf


@njit(cache=True)
def jacobian_fast(
    coef, seglen, normals, rest, depth, ks, k_t, Rb, R_tip, H, EI, f, mtip, frozen, passes, tol, fw, iw
):
    """``jacobian.jacobian_fast`` compiled: returns (J (6, 6), grad_dm (6,), passes).

    f, mtip: the (ramped) bevel load magnitudes. The linearisation is that of
    ``jacobian._Linearisation`` (its docstrings); directions k = 0..5 are the base screw
    components v_x, v_y, v_z, w_x, w_y, w_z. fw, iw: float and integer work buffers of
    at least ``jacobian_sizes(n)`` (``workspace``): the large arrays are carved from them.
    """
    S = seglen.shape[0]
    N = S - 1
    n = 12 * S
    K = 6
    nf, ni = jacobian_sizes(n)
    if fw.shape[0] < nf or iw.shape[0] < ni:
        raise ValueError('jacobian_fast: work buffers too small')
    o = n * LDAB
    ab = fw[0:o].reshape(n, LDAB)
    B = fw[o : o + n * K].reshape(n, K)
    Bk = fw[o + n * K : o + 2 * n * K].reshape(n, K)
    X = fw[o + 2 * n * K : o + 3 * n * K].reshape(n, K)
    dc = fw[o + 3 * n * K : o + 4 * n * K].reshape(K, S, 4, 3)
    fw_lu = fw[o + 4 * n * K : nf]
    piv = iw[0:n]
    iw_lu = iw[n:ni]
    h = 1e-8
    loaded = f != 0.0 or mtip != 0.0
    # ---- the factorisation of the converged system
    lam = np.empty(S)
    for s in range(S):
        lam[s] = seglen[s] / H
    cfac = H**3 / (6.0 * EI)
    kappa = np.empty(N)
    spring_kappa(ks, depth, seglen[N], cfac, kappa)
    e1 = np.empty((N, 3))
    e2 = np.empty((N, 3))
    plane_basis(normals, e1, e2)
    assemble_band(lam, kappa, e1, e2, normals, ab)
    info = gbtrf(ab, piv)
    J = np.zeros((6, 6))
    g = np.zeros(6)
    if info != 0:
        return J, g, -info
    # ---- right-hand sides of the six base screws
    B[:, :] = 0.0
    for k in range(3):
        for j in range(3):
            B[j, k] = Rb[j, k]
    for j in range(3):
        B[3 + j, 3] = H * -Rb[j, 1]  # Rb (e_x x e_z)
        B[3 + j, 4] = H * Rb[j, 0]  # Rb (e_y x e_z)
    rot_p = np.empty((K, 3, 3))
    for k in range(K):
        if k < 3:
            rot_p[k] = Rb
        else:
            E = exp_so3(h if k == 3 else 0.0, h if k == 4 else 0.0, h if k == 5 else 0.0)
            for i in range(3):
                for j in range(3):
                    rot_p[k, i, j] = Rb[i, 0] * E[0, j] + Rb[i, 1] * E[1, j] + Rb[i, 2] * E[2, j]
    lam_last = seglen[N] / H
    # ---- the linearisation (jacobian._Linearisation.__init__)
    dkappa = (ks[N - 1] if N else k_t) * H**3 / (6.0 * EI)
    el = np.empty((N, 3))
    qn = np.empty(N)
    c1n = np.empty(N)
    for i in range(N):
        a = 0.0
        b = 0.0
        for j in range(3):
            el[i, j] = coef[i + 1, 0, j] - rest[i, j]
            q = (coef[i + 1, 3, j] - coef[i, 3, j]) + kappa[i] * el[i, j]
            a += q * normals[i, j]
            b += coef[i + 1, 1, j] * coef[i + 1, 1, j]
        qn[i] = a
        c1n[i] = math.sqrt(b)
    Bm = np.empty((S, 4, 3))
    d2 = np.empty((S, 4, 3))
    that = np.empty((S, 4, 3))
    arc_rate = np.zeros(S)
    for s in range(S):
        for q in range(4):
            u = lam[s] * GL_X[q]
            Bm[s, q, 0] = 1.0
            Bm[s, q, 1] = 2.0 * u
            Bm[s, q, 2] = 3.0 * u * u
            sp = 0.0
            for j in range(3):
                dj = coef[s, 1, j] + 2.0 * coef[s, 2, j] * u + 3.0 * coef[s, 3, j] * (u * u)
                that[s, q, j] = dj
                sp += dj * dj
                d2[s, q, j] = 2.0 * coef[s, 2, j] + 6.0 * coef[s, 3, j] * u
            sp = math.sqrt(sp)
            for j in range(3):
                that[s, q, j] /= sp
            arc_rate[s] += (sp / H) * GL_W[q]
    Wl = np.empty((S, 3, 3))
    wd = np.empty(S)
    length_weights(Bm, d2, that, Wl, wd)
    # ---- the passes
    dc[:] = 0.0
    dL = np.zeros((K, S))
    dn = np.zeros((K, N, 3))
    da = np.empty((K, S))
    rates = np.zeros((K, 3, 3))
    if loaded:
        _frame_rates(coef, dc, dL, lam_last, H, rot_p, R_tip, h, True, rates)
        _load_rhs(B, rates, f, mtip, H, EI, Bk)
    else:
        Bk[:, :] = B
    X[:, :] = Bk
    lu = compress_lu(ab, fw_lu, iw_lu)
    solve6(piv, lu, X)
    for k in range(K):
        dck = dc[k].reshape(n)
        for i in range(n):
            dck[i] = X[i, k]
    it = 0
    for it in range(passes):
        if frozen:
            break
        _normals_derivative(dc, c1n, normals, dn)
        _length_update(dc, dL, lam, H, Wl, wd, arc_rate, da)
        if loaded and it == 1:
            _frame_rates(coef, dc, dL, lam_last, H, rot_p, R_tip, h, False, rates)
            _load_rhs(B, rates, f, mtip, H, EI, Bk)
        X[:, :] = Bk
        _sub_residual_derivative(coef, lam, dn, dL, H, qn, e1, e2, el, dkappa, X)
        solve6(piv, lu, X)
        delta = 0.0
        for k in range(K):
            dck = dc[k].reshape(n)
            dmax = 0.0
            vmax = 0.0
            for i in range(n):
                dmax = max(dmax, abs(X[i, k] - dck[i]))
                vmax = max(vmax, abs(X[i, k]))
                dck[i] = X[i, k]
            delta = max(delta, dmax / max(vmax, 1e-300))
        if delta < tol:
            break
    npass = it + 1 if passes else 0
    _normals_derivative(dc, c1n, normals, dn)
    _length_update(dc, dL, lam, H, Wl, wd, arc_rate, da)
    # ---- the tip screw and the d_m gradient
    _frame_rates(coef, dc, dL, lam_last, H, rot_p, R_tip, h, False, rates)
    u = lam_last
    tan_last = np.empty(3)
    for j in range(3):
        tan_last[j] = (coef[N, 1, j] + 2.0 * coef[N, 2, j] * u + 3.0 * coef[N, 3, j] * u**2) / H
    w = np.empty(N)
    weights(depth, seglen[N], w)
    nrm = np.empty(N)
    num = 0.0
    den = 0.0
    for i in range(N):
        nrm[i] = math.sqrt(el[i, 0] ** 2 + el[i, 1] ** 2 + el[i, 2] ** 2)
        num += w[i] * nrm[i]
        den += w[i]
    W = np.empty((3, 3))
    for k in range(K):
        dtip = np.empty(3)
        for j in range(3):
            dtip[j] = (
                dc[k, N, 0, j] + dc[k, N, 1, j] * u + dc[k, N, 2, j] * u * u + dc[k, N, 3, j] * u**3
            ) + tan_last[j] * dL[k, N]
        for i in range(3):
            J[i, k] = R_tip[0, i] * dtip[0] + R_tip[1, i] * dtip[1] + R_tip[2, i] * dtip[2]
            for j in range(3):
                W[i, j] = (
                    R_tip[0, i] * rates[k, 0, j] + R_tip[1, i] * rates[k, 1, j] + R_tip[2, i] * rates[k, 2, j]
                )
        J[3, k] = 0.5 * (W[2, 1] - W[1, 2])
        J[4, k] = 0.5 * (W[0, 2] - W[2, 0])
        J[5, k] = 0.5 * (W[1, 0] - W[0, 1])
        if N:
            dnum = 0.0
            for i in range(N):
                safe = nrm[i] if nrm[i] > 1e-300 else 1.0
                dnum += w[i] * (
                    (
                        el[i, 0] * dc[k, i + 1, 0, 0]
                        + el[i, 1] * dc[k, i + 1, 0, 1]
                        + el[i, 2] * dc[k, i + 1, 0, 2]
                    )
                    / safe
                )
            dnum += dL[k, N] * nrm[N - 1]
            g[k] = dnum / den - num * dL[k, N] / den**2
    return J, g, npass


@njit(cache=True)
def _normals_derivative(dc, c1n, nrm, out):
    for k in range(dc.shape[0]):
        for i in range(nrm.shape[0]):
            d0 = dc[k, i + 1, 1, 0] / c1n[i]
            d1 = dc[k, i + 1, 1, 1] / c1n[i]
            d2 = dc[k, i + 1, 1, 2] / c1n[i]
            p = d0 * nrm[i, 0] + d1 * nrm[i, 1] + d2 * nrm[i, 2]
            out[k, i, 0] = d0 - p * nrm[i, 0]
            out[k, i, 1] = d1 - p * nrm[i, 1]
            out[k, i, 2] = d2 - p * nrm[i, 2]


@njit(cache=True)
def _length_update(dc, dL, lam, H, W, wd, arc_rate, da):
    """dL <- the linearised length update (jacobian._Linearisation.length_update).

    W (S, 3, 3), wd (S,): the Gauss sums of ``length_weights``: the arc-length change of
    segment s is lam_s (sum_{a,j} W[s, a, j] dc[s, a + 1, j] + wd_s dL_s / H)
    + arc_rate_s dL_s."""
    K = dc.shape[0]
    S = dL.shape[1]
    N = S - 1
    for k in range(K):
        for s in range(S):
            acc = wd[s] * (dL[k, s] / H)
            for a in range(3):
                acc += (
                    W[s, a, 0] * dc[k, s, a + 1, 0]
                    + W[s, a, 1] * dc[k, s, a + 1, 1]
                    + W[s, a, 2] * dc[k, s, a + 1, 2]
                )
            da[k, s] = dL[k, s] * arc_rate[s] + acc * lam[s]
        tot = 0.0
        for s in range(N):
            dL[k, s] = da[k, s]
            tot += da[k, s]
        dL[k, N] = dL[k, N] + (-tot - da[k, N])


@njit(cache=True)
def length_weights(Bm, d2, that, W, wd):
    """The direction-independent sums of ``_length_update``, per segment: the Gauss rule
    over the 4 nodes q of that . d(H S')/dc_a (W[s, a, j], a = 1..3 as 0..2) and of
    x_q that . d(H S')/du (wd[s])."""
    S = Bm.shape[0]
    for s in range(S):
        wd[s] = 0.0
        for a in range(3):
            for j in range(3):
                W[s, a, j] = 0.0
        for q in range(4):
            acc = 0.0
            for j in range(3):
                acc += d2[s, q, j] * that[s, q, j]
                for a in range(3):
                    W[s, a, j] += GL_W[q] * Bm[s, q, a] * that[s, q, j]
            wd[s] += GL_W[q] * GL_X[q] * acc


@njit(cache=True)
def _sub_residual_derivative(coef, lam, dn, dL, H, qn, e1, e2, el, dkappa, X):
    """X (n, K) -= d(A x - b) for the plane and length changes dn, dL at fixed x
    (jacobian._Linearisation.residual_derivative)."""
    K = dL.shape[0]
    S = dL.shape[1]
    N = S - 1
    n = 12 * S
    for i in range(N):
        l = lam[i]
        r0 = 6 + 12 * i
        for j in range(3):
            c1 = coef[i, 1, j]
            c2 = coef[i, 2, j]
            c3 = coef[i, 3, j]
            C0 = c1 + 2.0 * l * c2 + 3.0 * l**2 * c3
            C1 = 2.0 * c2 + 6.0 * l * c3
            C2 = 6.0 * c3
            for k in range(K):
                dl = dL[k, i] / H
                X[r0 + j, k] -= dl * C0
                X[r0 + 3 + j, k] -= dl * C1
                X[r0 + 6 + j, k] -= dl * C2
        for k in range(K):
            p1 = dn[k, i, 0] * e1[i, 0] + dn[k, i, 1] * e1[i, 1] + dn[k, i, 2] * e1[i, 2]
            p2 = dn[k, i, 0] * e2[i, 0] + dn[k, i, 1] * e2[i, 1] + dn[k, i, 2] * e2[i, 2]
            r9 = -qn[i] * p1
            r10 = -qn[i] * p2
            if i == N - 1:
                dk = dkappa * dL[k, N]
                r9 += dk * (el[i, 0] * e1[i, 0] + el[i, 1] * e1[i, 1] + el[i, 2] * e1[i, 2])
                r10 += dk * (el[i, 0] * e2[i, 0] + el[i, 1] * e2[i, 1] + el[i, 2] * e2[i, 2])
            X[r0 + 9, k] -= r9
            X[r0 + 10, k] -= r10
            X[r0 + 11, k] -= dn[k, i, 0] * el[i, 0] + dn[k, i, 1] * el[i, 1] + dn[k, i, 2] * el[i, 2]
    for k in range(K):
        dl = dL[k, N] / H
        for j in range(3):
            X[n - 3 + j, k] -= 6.0 * dl * coef[N, 3, j]


# ---------------------------------------------------------------------------- K_T fit
@njit(cache=True)
def shape_sensitivity(coef, seglen, normals, rest, depth, ks, k_t, p_base, R_base, R_tip, H, EI, f, m):
    """estimator._shape_sensitivity: d coef / d K_T with planes and lengths held, one
    factor + solve of the system at the current state. Returns (dcoef, info)."""
    S = seglen.shape[0]
    N = S - 1
    n = 12 * S
    out = np.zeros((S, 4, 3))
    if k_t <= 0.0:
        return out, 0
    cfac = H**3 / (6.0 * EI)
    lam = np.empty(S)
    for s in range(S):
        lam[s] = seglen[s] / H
    kappa = np.empty(N)
    spring_kappa(ks, depth, seglen[N], cfac, kappa)
    e1 = np.empty((N, 3))
    e2 = np.empty((N, 3))
    plane_basis(normals, e1, e2)
    ab = np.empty((n, LDAB))
    assemble_band(lam, kappa, e1, e2, normals, ab)
    piv = np.empty(n, dtype=np.int64)
    info = gbtrf(ab, piv)
    if info != 0:
        return out, info
    w = np.empty(N)
    weights(depth, seglen[N], w)
    x = out.reshape(n)
    for i in range(N):
        kap = k_t * w[i] * H**3 / (6.0 * EI)
        a = 0.0
        b = 0.0
        for j in range(3):
            el = coef[i + 1, 0, j] - rest[i, j]
            a += e1[i, j] * el
            b += e2[i, j] * el
        x[6 + 12 * i + 9] = -(kap / k_t * a)
        x[6 + 12 * i + 10] = -(kap / k_t * b)
    # the bevel load is proportional to K_T: d rhs / dK = rhs_tip / K
    for j in range(3):
        x[n - 6 + j] = -(-(-f * R_tip[j, 1] * H**3 / (6.0 * EI)) / k_t)
        x[n - 3 + j] = -(-(-m * R_tip[j, 1] * H**2 / EI) / k_t)
    gbtrs1(ab, piv, x)
    return out, 0


@njit(cache=True)
def fit_residuals(coef, seglen, H, s, pts, sigma, dcoef, k_t, with_jacobian):
    """estimator.residuals: lateral residuals (M*3,) of the points pts (M, 3) against the
    needle sampled at arc lengths s, scaled by sigma, and their derivative with respect
    to log K_T from the shape sensitivity dcoef (estimator._nearest for the matching)."""
    S = seglen.shape[0]
    P = s.shape[0]
    M = pts.shape[0]
    edges = np.empty(S + 1)
    edges[0] = 0.0
    for i in range(S):
        edges[i + 1] = edges[i] + seglen[i]
    kk = np.searchsorted(edges, s, side='right') - 1
    shape = np.empty((P, 3))
    uu = np.empty(P)
    for p in range(P):
        k = min(max(kk[p], 0), S - 1)
        kk[p] = k
        u = (s[p] - edges[k]) / H
        uu[p] = u
        for j in range(3):
            shape[p, j] = coef[k, 0, j] + coef[k, 1, j] * u + coef[k, 2, j] * u**2 + coef[k, 3, j] * u**3
    r = np.zeros(M * 3)
    J = np.zeros(M * 3)
    last = P - 2
    for i in range(M):
        best = np.inf
        idx = 0
        for p in range(P):
            d0 = pts[i, 0] - shape[p, 0]
            d1 = pts[i, 1] - shape[p, 1]
            d2 = pts[i, 2] - shape[p, 2]
            dd = d0 * d0 + d1 * d1 + d2 * d2
            if dd < best:
                best = dd
                idx = p
        ba = 0
        bt = 0.0
        bd = np.inf
        bq = np.empty(3)
        btg = np.empty(3)
        q = np.empty(3)
        for cand in range(2):
            a = max(idx - 1, 0) if cand == 0 else min(idx, last)
            v0 = shape[a + 1, 0] - shape[a, 0]
            v1 = shape[a + 1, 1] - shape[a, 1]
            v2 = shape[a + 1, 2] - shape[a, 2]
            vv = max(v0 * v0 + v1 * v1 + v2 * v2, 1e-300)
            t = (
                (pts[i, 0] - shape[a, 0]) * v0
                + (pts[i, 1] - shape[a, 1]) * v1
                + (pts[i, 2] - shape[a, 2]) * v2
            ) / vv
            t = min(max(t, 0.0), 1.0)
            q[0] = shape[a, 0] + t * v0
            q[1] = shape[a, 1] + t * v1
            q[2] = shape[a, 2] + t * v2
            e0 = pts[i, 0] - q[0]
            e1 = pts[i, 1] - q[1]
            e2 = pts[i, 2] - q[2]
            dist = e0 * e0 + e1 * e1 + e2 * e2
            if cand == 0 or dist < bd:
                rv = math.sqrt(vv)
                ba = a
                bt = t
                bd = dist
                bq[:] = q
                btg[0] = v0 / rv
                btg[1] = v1 / rv
                btg[2] = v2 / rv
        l0 = pts[i, 0] - bq[0]
        l1 = pts[i, 1] - bq[1]
        l2 = pts[i, 2] - bq[2]
        pr = l0 * btg[0] + l1 * btg[1] + l2 * btg[2]
        r[3 * i] = (l0 - pr * btg[0]) / sigma
        r[3 * i + 1] = (l1 - pr * btg[1]) / sigma
        r[3 * i + 2] = (l2 - pr * btg[2]) / sigma
        if with_jacobian:
            dq = np.empty(3)
            for j in range(3):
                acc = 0.0
                for side in range(2):
                    p = ba + side
                    k = kk[p]
                    u = uu[p]
                    ds = dcoef[k, 0, j] + dcoef[k, 1, j] * u + dcoef[k, 2, j] * u**2 + dcoef[k, 3, j] * u**3
                    acc += ((1 - bt) if side == 0 else bt) * ds
                dq[j] = acc
            pr = dq[0] * btg[0] + dq[1] * btg[1] + dq[2] * btg[2]
            for j in range(3):
                J[3 * i + j] = -(dq[j] - pr * btg[j]) * (k_t / sigma)
    return r, J


# ---------------------------------------------------------------------------- update glue
@njit(cache=True)
def pose_check(p, R, p_old, z_old):
    """(finite, ortho, det, ax) of a new base pose: all entries finite, max |R^T R - I|,
    det R (as (x cross y) . z) and the axial step (p - p_old) . z_old."""
    finite = True
    for j in range(3):
        if not math.isfinite(p[j]):
            finite = False
        for i in range(3):
            if not math.isfinite(R[i, j]):
                finite = False
    ortho = 0.0
    for i in range(3):
        for j in range(3):
            v = R[0, i] * R[0, j] + R[1, i] * R[1, j] + R[2, i] * R[2, j]
            if i == j:
                v -= 1.0
            ortho = max(ortho, abs(v))
    cx = R[1, 0] * R[2, 1] - R[2, 0] * R[1, 1]
    cy = R[2, 0] * R[0, 1] - R[0, 0] * R[2, 1]
    cz = R[0, 0] * R[1, 1] - R[1, 0] * R[0, 1]
    det = cx * R[0, 2] + cy * R[1, 2] + cz * R[2, 2]
    ax = (p[0] - p_old[0]) * z_old[0] + (p[1] - p_old[1]) * z_old[1] + (p[2] - p_old[2]) * z_old[2]
    return finite, ortho, det, ax


@njit(cache=True)
def slide_lengths(seglen, ax, L, H):
    """Warm start of the lengths for an axial base step ax (set_base_pose)."""
    S = seglen.shape[0]
    seg = seglen.copy()
    seg[0] = max(seg[0] - ax, 1e-9)
    tot = 0.0
    for i in range(S - 1):
        tot += seg[i]
    seg[S - 1] = max(L - tot, 1e-9 * H)
    return seg


@njit(cache=True)
def predict(normals, seglen, dn, dseg, motion, prev, L, H):
    """The secant predictor of VirtualSpringsModel._predict: (scale, normals, lengths)."""
    den = 0.0
    num = 0.0
    for j in range(motion.shape[0]):
        den += prev[j] * prev[j]
        num += motion[j] * prev[j]
    scale = min(max(num / den, 0.0), 2.0) if den > 0 else 0.0
    if scale <= 0.0:
        return 0.0, normals, seglen
    N = normals.shape[0]
    S = seglen.shape[0]
    nrm = np.empty((N, 3))
    for i in range(N):
        a = normals[i, 0] + scale * dn[i, 0]
        b = normals[i, 1] + scale * dn[i, 1]
        c = normals[i, 2] + scale * dn[i, 2]
        r = math.sqrt(a * a + b * b + c * c)
        nrm[i, 0] = a / r
        nrm[i, 1] = b / r
        nrm[i, 2] = c / r
    seg = np.empty(S)
    tot = 0.0
    for i in range(S - 1):
        seg[i] = max(seglen[i] + scale * dseg[i], 1e-9 * H)
        tot += seg[i]
    seg[S - 1] = max(L - tot, 1e-9 * H)
    return scale, nrm, seg


@njit(cache=True)
def tip_point(coef, u):
    """The needle tip, S_{N+1}(u) (u the last segment's length / H)."""
    S = coef.shape[0] - 1
    out = np.empty(3)
    for j in range(3):
        out[j] = coef[S, 0, j] + coef[S, 1, j] * u + coef[S, 2, j] * u * u + coef[S, 3, j] * u**3
    return out
