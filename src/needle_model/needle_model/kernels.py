"""Compiled (numba) kernels of the model's hot paths.

The equations are those of ``banded`` (module docstring there), the iteration that of
``VirtualSpringsModel.solve`` and the linearisation that of ``jacobian``; the numpy /
LAPACK code in those modules stays as the reference the tests compare these kernels
with. What is here, and why: at N = 32 one fixed-point pass is about 25 numpy calls of
1-2 us each; compiled, the whole iteration is one call.

* Band storage: ``ab`` has shape (n, 23), ``ab[c, KV + r - c] = A[r, c]`` (KV = KL + KU):
  the memory layout of LAPACK's Fortran-ordered (2 KL + KU + 1, n) gbtrf array, so the
  column operations of the elimination run on contiguous memory.
* ``gbtrf`` / ``gbtrs``: LAPACK's unblocked dgbtf2 (what dgbtrf runs for KL = 7 < its
  block size) and dgbtrs, operation for operation: partial pivoting over the KL rows
  below the diagonal, the same fill-in bound JU, zeros skipped as the reference BLAS
  does. The solutions agree with LAPACK to round-off (tests: 1e-12 relative).
* ``solve_fixed_point``: every pass of ``VirtualSpringsModel.solve`` (assembly, factor
  or chord step, tip-frame turn, arc lengths by the 4-point Gauss rule, junction
  tangents, the change measure, the final torsion-free transport).
* ``jacobian_fast``: the whole of ``jacobian.jacobian_fast`` (one factorisation, six
  right-hand sides, the linearised passes, the frame rates of the bevel-load direction).
* ``shape_sensitivity`` and ``nearest``: the two pieces of the K_T estimator's residual.

Compiled once per machine into ``__pycache__`` beside this file (``cache=True``); a new
process loads the machine code from there.
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit

KL, KU = 7, 8
KV = KL + KU                 # row of the diagonal in band storage
LDAB = 2 * KL + KU + 1

_x, _w = np.polynomial.legendre.leggauss(4)
GL_X = 0.5 * (_x + 1.0)      # 4-point Gauss-Legendre rule on [0, 1]
GL_W = 0.5 * _w
del _x, _w

ST_OK, ST_CAP, ST_NONFINITE, ST_OPPOSITE, ST_SINGULAR = 0, 1, 2, 3, 4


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
        cj = _U(j) * LD + _U(KV)             # flat index of the diagonal of column j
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
                    if v != 0.0:           # the band is sparse: about 3 of 7 are not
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
            r = r0 + j                                  # C0
            ab[c0 + j, KV + r - c0 - j] = 1.0
            ab[c0 + 3 + j, KV + r - c0 - 3 - j] = l
            ab[c0 + 6 + j, KV + r - c0 - 6 - j] = l2
            ab[c0 + 9 + j, KV + r - c0 - 9 - j] = l3
            ab[c0 + 12 + j, KV + r - c0 - 12 - j] = -1.0
            r = r0 + 3 + j                              # C1
            ab[c0 + 3 + j, KV + r - c0 - 3 - j] = 1.0
            ab[c0 + 6 + j, KV + r - c0 - 6 - j] = 2.0 * l
            ab[c0 + 9 + j, KV + r - c0 - 9 - j] = 3.0 * l2
            ab[c0 + 15 + j, KV + r - c0 - 15 - j] = -1.0
            r = r0 + 6 + j                              # C2
            ab[c0 + 6 + j, KV + r - c0 - 6 - j] = 2.0
            ab[c0 + 9 + j, KV + r - c0 - 9 - j] = 6.0 * l
            ab[c0 + 18 + j, KV + r - c0 - 18 - j] = -2.0
        k = kappa[i]
        for j in range(3):
            r = r0 + 9                                  # shear, e1
            ab[c0 + 9 + j, KV + r - c0 - 9 - j] = -e1[i, j]
            ab[c0 + 21 + j, KV + r - c0 - 21 - j] = e1[i, j]
            ab[c0 + 12 + j, KV + r - c0 - 12 - j] = k * e1[i, j]
            r = r0 + 10                                 # shear, e2
            ab[c0 + 9 + j, KV + r - c0 - 9 - j] = -e2[i, j]
            ab[c0 + 21 + j, KV + r - c0 - 21 - j] = e2[i, j]
            ab[c0 + 12 + j, KV + r - c0 - 12 - j] = k * e2[i, j]
            r = r0 + 11                                 # plane
            ab[c0 + 12 + j, KV + r - c0 - 12 - j] = nrm[i, j]
    lt = 6.0 * lam[N]
    for j in range(3):
        ab[n - 3 + j, KV - 3] = 1.0                     # row n-6+j, col n-3+j
        ab[n - 6 + j, KV + 3] = 2.0                     # row n-3+j, col n-6+j
        ab[n - 3 + j, KV] = lt                          # row n-3+j, col n-3+j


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
            out[r0 + j] = rhs[r0 + j] - (x[a + j] + l * x[a + 3 + j] + l2 * x[a + 6 + j]
                                         + l3 * x[a + 9 + j] - x[b + j])
            out[r0 + 3 + j] = rhs[r0 + 3 + j] - (x[a + 3 + j] + 2.0 * l * x[a + 6 + j]
                                                 + 3.0 * l2 * x[a + 9 + j] - x[b + 3 + j])
            out[r0 + 6 + j] = rhs[r0 + 6 + j] - (2.0 * x[a + 6 + j] + 6.0 * l * x[a + 9 + j]
                                                 - 2.0 * x[b + 6 + j])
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
        x0, x1, x2 = x0 + wx + f * ux, x1 + wy + f * uy, x2 + wz + f * uz
        ax, ay, az = bx, by, bz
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


# ---------------------------------------------------------------------------- the solve
@njit(cache=True)
def _linear_pass(seglen, normals, rest, depth, ks, p_base, R_base, R_tip, H, cfac, sm, f, m,
                 lam, kappa, e1, e2, rhs, ab, piv, x, chord, work):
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
def solve_fixed_point(seglen, normals, rest, depth, ks, p_base, R_base, R_tip, coef,
                      H, EI, L, tol, f, m, cap, frozen, loaded, init_frame, final_linear,
                      overrun, chord_geo=True):
    """The iteration of ``VirtualSpringsModel.solve`` (its docstring), in place on the
    arrays seglen (S,), normals (N, 3), R_tip (3, 3) and coef (S, 4, 3).

    f, m: the bevel load magnitudes (F_tip, M_tip, already ramped), their direction the
    tip frame's y axis. Returns (status, iterations, change, overrun, transported,
    info): status ST_*; transported tells that R_tip was carried from R_base.
    """
    S = seglen.shape[0]
    N = S - 1
    n = 12 * S
    cfac = H ** 3 / (6.0 * EI)
    sm = H ** 2 / EI
    lam = np.empty(S)
    kappa = np.empty(N)
    e1 = np.empty((N, 3))
    e2 = np.empty((N, 3))
    rhs = np.empty(n)
    ab = np.empty((n, LDAB))
    piv = np.empty(n, dtype=np.int64)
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
    change = 0.0
    for it in range(1, cap + 1):
        info, step = _linear_pass(seglen, normals, rest, depth, ks, p_base, R_base, R_tip, H,
                                  cfac, sm, f, m, lam, kappa, e1, e2, rhs, ab, piv, x, chord,
                                  work)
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
                    change = max(change, abs(t0 - normals[i, 0]), abs(t1 - normals[i, 1]),
                                 abs(t2 - normals[i, 2]))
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
            # chord passes while the matrix (planes, lengths) settles: its own change
            # contracting, not that of the solution (which a chord step adds to)
            chord = N > 0 and geo < 0.5 * prev_geo
        else:
            chord = N > 0 and change < 0.5 * prev_change
        prev_change = change
        prev_geo = geo
        if change < tol:
            transport(R_base, coef, seglen[N] / H, Rt)
            transported = True
            if loaded:
                dy = max(abs(Rt[0, 1] - R_tip[0, 1]), abs(Rt[1, 1] - R_tip[1, 1]),
                         abs(Rt[2, 1] - R_tip[2, 1]))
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
        info, step = _linear_pass(seglen, normals, rest, depth, ks, p_base, R_base, R_tip, H,
                                  cfac, sm, f, m, lam, kappa, e1, e2, rhs, ab, piv, x, False,
                                  work)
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
    info, _ = _linear_pass(seglen, normals, rest, depth, ks, p_base, R_base, R_tip, H,
                           H ** 3 / (6.0 * EI), H ** 2 / EI, f, m, np.empty(S), np.empty(N),
                           np.empty((N, 3)), np.empty((N, 3)), np.empty(n), np.empty((n, LDAB)),
                           np.empty(n, dtype=np.int64), x, False, np.empty(n))
    return x, info
