"""Assembly and solve of the virtual-springs equations (paper eqs. 5-11).

Unknowns: for each of the N+1 segments, the cubic S_i(l) = sum_k a_k l^k (eq. 4) with
its coefficients stored as c_k = a_k H^k (metres; H is one global length scale, so the
units stay physical and every segment keeps its local origin, docs/model.md).
Per segment the 12 unknowns are ordered [c0(xyz), c1(xyz), c2(xyz), c3(xyz)].

Equations, 12(N+1) of them:

* base (6): S_1(0) = p_b, S_1'(0) = t_b;
* each spring i, at the junction of segments i and i+1 (12): C0, C1, C2 continuity
  (eqs. 5-7); the shear jump in the spring plane (2 rows, the local form of eqs. 8-9):
  EI (S'''_{i+1} - S'''_i) . e_k = -K_i (S_{i+1}(0) - p0_i) . e_k, with e_1, e_2 spanning
  the plane P_i; and the plane row n_i . (S_{i+1}(0) - p0_i) = 0 (the junction lies on
  P_i, so the spring force is normal to the needle);
* tip (6): EI S''' = -F_tip y_tip (eq. 9 with eq. 8 at the tip), EI S'' = -M_tip y_tip
  (eq. 11).

Written this way every row touches only two neighbouring segments: with the row order
used here the matrix is banded with lower/upper bandwidth (7, 8) at every N, solved by
LAPACK ``gbsv`` in O(N). ``solve_dense`` builds the same matrix densely and is kept as
a test and benchmark reference only.

The model's own solves run the same assembly and the same elimination compiled
(``kernels``: dgbtf2 / dgbtrs operation for operation, in the same band storage
transposed); the numpy / LAPACK functions here are their reference (tests: the
solutions agree to 1e-12 on the extreme scenes).
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np
from scipy.linalg import blas, lapack

from .frames import plane_basis

KL, KU = 7, 8  # band widths of the row order below (checked in tests)
NROW_AB = 2 * KL + KU + 1


@lru_cache(maxsize=64)
def pattern(n_springs: int):
    """Row and column indices of every non-zero, in the order ``values`` fills them.

    Returned arrays index the global matrix; the layout of each junction block is
    documented in the module docstring.
    """
    N = n_springs
    rows, cols = [], []
    # base rows 0..5
    for j in range(3):
        rows.append(j)
        cols.append(j)
    for j in range(3):
        rows.append(3 + j)
        cols.append(3 + j)
    base_len = len(rows)
    # junction block template (local row, local col)
    tmpl_r, tmpl_c = [], []
    for j in range(3):  # C0
        for k in range(4):
            tmpl_r.append(j)
            tmpl_c.append(3 * k + j)
        tmpl_r.append(j)
        tmpl_c.append(12 + j)
    for j in range(3):  # C1
        for k in range(1, 4):
            tmpl_r.append(3 + j)
            tmpl_c.append(3 * k + j)
        tmpl_r.append(3 + j)
        tmpl_c.append(15 + j)
    for j in range(3):  # C2
        for k in range(2, 4):
            tmpl_r.append(6 + j)
            tmpl_c.append(3 * k + j)
        tmpl_r.append(6 + j)
        tmpl_c.append(18 + j)
    for s in range(2):  # shear jump rows
        for j in range(3):
            tmpl_r.append(9 + s)
            tmpl_c.append(9 + j)
        for j in range(3):
            tmpl_r.append(9 + s)
            tmpl_c.append(21 + j)
        for j in range(3):
            tmpl_r.append(9 + s)
            tmpl_c.append(12 + j)
    for j in range(3):  # plane row
        tmpl_r.append(11)
        tmpl_c.append(12 + j)
    tr = np.array(tmpl_r)
    tc = np.array(tmpl_c)
    i = np.arange(N)[:, None]
    jr = (6 + 12 * i + tr[None, :]).ravel()
    jc = (12 * i + tc[None, :]).ravel()
    n = 12 * (N + 1)
    tip_r, tip_c = [], []
    for j in range(3):  # shear at tip: c3
        tip_r.append(n - 6 + j)
        tip_c.append(n - 12 + 9 + j)
    for j in range(3):  # moment at tip: 2 c2 + 6 lam c3
        tip_r.append(n - 3 + j)
        tip_c.append(n - 12 + 6 + j)
        tip_r.append(n - 3 + j)
        tip_c.append(n - 12 + 9 + j)
    R = np.concatenate([np.array(rows), jr, np.array(tip_r)])
    C = np.concatenate([np.array(cols), jc, np.array(tip_c)])
    # positions in gbsv band storage: ab[KL + KU + r - c, c]
    band_r = KL + KU + R - C
    return R, C, band_r, base_len, len(tmpl_r)


@lru_cache(maxsize=64)
def _template(n_springs: int) -> np.ndarray:
    """Junction-block values with the constant entries already in place, (N, 57)."""
    N = n_springs
    t = np.zeros((N, 57))
    for j in range(3):
        t[:, 5 * j] = 1.0  # C0: c0 of left
        t[:, 5 * j + 4] = -1.0  # C0: c0 of right
        t[:, 15 + 4 * j] = 1.0  # C1: c1 of left
        t[:, 15 + 4 * j + 3] = -1.0  # C1: c1 of right
        t[:, 27 + 3 * j] = 2.0  # C2: c2 of left
        t[:, 27 + 3 * j + 2] = -2.0  # C2: c2 of right
    t.setflags(write=False)
    return t


def junction_values(
    lam: np.ndarray, kappa: np.ndarray, e1: np.ndarray, e2: np.ndarray, n: np.ndarray
) -> np.ndarray:
    """Non-zero values of all junction blocks, (N, 57), in ``pattern`` order.

    lam: (N,) left segment length / H; kappa: (N,) K_i H^3 / (6 EI); e1, e2, n: (N, 3).
    """
    N = lam.shape[0]
    v = _template(N).copy()
    l2 = lam * lam
    l3 = l2 * lam
    for j in range(3):
        v[:, 5 * j + 1] = lam
        v[:, 5 * j + 2] = l2
        v[:, 5 * j + 3] = l3
        v[:, 15 + 4 * j + 1] = 2.0 * lam
        v[:, 15 + 4 * j + 2] = 3.0 * l2
        v[:, 27 + 3 * j + 1] = 6.0 * lam
    v[:, 36:39] = -e1
    v[:, 39:42] = e1
    v[:, 42:45] = kappa[:, None] * e1
    v[:, 45:48] = -e2
    v[:, 48:51] = e2
    v[:, 51:54] = kappa[:, None] * e2
    v[:, 54:57] = n
    return v


def assemble_values(lam, kappa, normals, p_base, t_base, H, EI, f_tip_vec, m_tip_vec):
    """All non-zero values and the right-hand side of the system.

    Returns (vals, rhs, e1, e2) with rhs shape (12(N+1),). ``f_tip_vec`` is the applied
    tip force F_tip y_tip and ``m_tip_vec`` the vector M_tip y_tip of eq. 11.
    """
    N = normals.shape[0]
    n = 12 * (N + 1)
    rhs = np.zeros(n)
    rhs[0:3] = p_base
    rhs[3:6] = H * t_base
    vals = np.empty(6 + 57 * N + 9)
    vals[:6] = 1.0
    if N:
        e1, e2 = plane_basis(normals)
        vals[6 : 6 + 57 * N] = junction_values(lam[:N], kappa, e1, e2, normals).ravel()
    else:
        e1 = e2 = np.zeros((0, 3))
    lt = lam[N]
    vals[6 + 57 * N :] = (1.0, 1.0, 1.0, 2.0, 6.0 * lt, 2.0, 6.0 * lt, 2.0, 6.0 * lt)
    rhs[n - 6 : n - 3] = -f_tip_vec * H**3 / (6.0 * EI)
    rhs[n - 3 :] = -m_tip_vec * H**2 / EI
    return vals, rhs, e1, e2


def spring_rhs(rhs: np.ndarray, kappa, e1, e2, normals, rest):
    """Fill the spring rows of rhs (they depend on the rest points)."""
    N = normals.shape[0]
    if N == 0:
        return rhs
    base = 6 + 12 * np.arange(N)
    rhs[base + 9] = kappa * np.einsum('ij,ij->i', e1, rest)
    rhs[base + 10] = kappa * np.einsum('ij,ij->i', e2, rest)
    rhs[base + 11] = np.einsum('ij,ij->i', normals, rest)
    return rhs


# Columns of a junction block (module docstring order) that depend on the segment
# length: per coordinate j, lam, lam^2, lam^3 (C0), 2 lam, 3 lam^2 (C1), 6 lam (C2).
_LAM_COLS = np.array(
    [
        c
        for j in range(3)
        for c in (5 * j + 1, 5 * j + 2, 5 * j + 3, 15 + 4 * j + 1, 15 + 4 * j + 2, 27 + 3 * j + 1)
    ]
)
_GEO_COLS = np.arange(36, 57)  # -e1, e1, kappa e1, -e2, e2, kappa e2, n


@lru_cache(maxsize=64)
def _band_layout(n_springs: int):
    """Band-storage template with every constant entry in place, and the flat positions
    (into the band array) of the entries that change between solves."""
    N = n_springs
    n = 12 * (N + 1)
    _, C, band_r, _, _ = pattern(N)
    flat = band_r * n + C
    const = np.zeros(6 + 57 * N + 9)
    const[:6] = 1.0
    if N:
        const[6 : 6 + 57 * N] = _template(N).ravel()
    const[6 + 57 * N :] = (1.0, 1.0, 1.0, 2.0, 0.0, 2.0, 0.0, 2.0, 0.0)
    ab = np.zeros((NROW_AB, n))
    ab.ravel()[flat] = const
    ab.setflags(write=False)
    junction = flat[6 : 6 + 57 * N].reshape(N, 57)
    lam_idx = junction[:, _LAM_COLS].copy()
    geo_idx = junction[:, _GEO_COLS].copy()
    tip_idx = flat[6 + 57 * N + np.array([4, 6, 8])]
    base = 6 + 12 * np.arange(N)
    return ab, lam_idx, geo_idx, tip_idx, base


def assemble_band(lam, kappa, e1, e2, normals) -> np.ndarray:
    """The matrix of ``assemble_values`` written straight into LAPACK band storage.

    Only the entries that depend on the segment lengths and the spring planes are
    written; the constant ones come from a cached template. Same matrix as
    ``to_band(N, assemble_values(...)[0])`` (checked in the tests), a few times faster.
    """
    N = normals.shape[0]
    tmpl, lam_idx, geo_idx, tip_idx, _ = _band_layout(N)
    ab = tmpl.copy()
    flat = ab.ravel()
    if N:
        l = lam[:N]
        l2 = l * l
        per = np.column_stack((l, l2, l2 * l, 2.0 * l, 3.0 * l2, 6.0 * l))
        flat[lam_idx] = np.tile(per, 3)
        k = kappa[:, None]
        flat[geo_idx] = np.concatenate((-e1, e1, k * e1, -e2, e2, k * e2, normals), axis=1)
    flat[tip_idx] = 6.0 * lam[N]
    return ab


def band_rhs(N: int, p_base, t_base, H, EI, f_tip_vec, m_tip_vec, kappa, e1, e2, normals, rest):
    """Right-hand side of the system (the rhs of ``assemble_values`` + ``spring_rhs``)."""
    n = 12 * (N + 1)
    rhs = np.zeros(n)
    rhs[0:3] = p_base
    rhs[3:6] = H * t_base
    if N:
        base = _band_layout(N)[4]
        rhs[base + 9] = kappa * np.einsum('ij,ij->i', e1, rest)
        rhs[base + 10] = kappa * np.einsum('ij,ij->i', e2, rest)
        rhs[base + 11] = np.einsum('ij,ij->i', normals, rest)
    rhs[n - 6 : n - 3] = -f_tip_vec * (H**3 / (6.0 * EI))
    rhs[n - 3 :] = -m_tip_vec * (H**2 / EI)
    return rhs


def factor_solve(ab: np.ndarray, rhs: np.ndarray):
    """Factor band matrix ``ab`` in place (dgbtrf) and solve; returns (x, (lu, piv))."""
    lu, piv, info = lapack.dgbtrf(ab, KL, KU, overwrite_ab=1)
    if info != 0:
        raise np.linalg.LinAlgError(f'singular virtual-springs matrix (zero pivot {info})')
    x, info = lapack.dgbtrs(lu, KL, KU, rhs, piv)
    if info != 0:
        raise np.linalg.LinAlgError(f'dgbtrs failed (info {info})')
    return x, (lu, piv)


def lu_solve(lu, rhs: np.ndarray) -> np.ndarray:
    """Solve with the factors (lu, piv) of ``factor_solve`` (dgbtrs)."""
    x, info = lapack.dgbtrs(lu[0], KL, KU, rhs, lu[1])
    if info != 0:
        raise np.linalg.LinAlgError(f'dgbtrs failed (info {info})')
    return x


def band_matvec(ab: np.ndarray, x: np.ndarray) -> np.ndarray:
    """A x for A in LAPACK gbtrf band storage (BLAS dgbmv on its rows KL..)."""
    n = ab.shape[1]
    return blas.dgbmv(n, n, KL, KU, 1.0, ab[KL:], x)


def to_band(N: int, vals: np.ndarray) -> np.ndarray:
    _, C, band_r, _, _ = pattern(N)
    n = 12 * (N + 1)
    ab = np.zeros((NROW_AB, n))
    ab[band_r, C] = vals
    return ab


def to_dense(N: int, vals: np.ndarray) -> np.ndarray:
    R, C, _, _, _ = pattern(N)
    n = 12 * (N + 1)
    A = np.zeros((n, n))
    A[R, C] = vals
    return A


class BandedLU:
    """LU factors of the banded matrix (LAPACK dgbtrf), reusable for many right-hand sides."""

    def __init__(self, N: int, vals: np.ndarray):
        self.N = N
        ab = to_band(N, vals)
        self.lu, self.piv, info = lapack.dgbtrf(ab, KL, KU, overwrite_ab=1)
        if info > 0:
            raise np.linalg.LinAlgError(f'singular virtual-springs matrix (zero pivot {info})')

    def solve(self, rhs: np.ndarray) -> np.ndarray:
        x, info = lapack.dgbtrs(self.lu, KL, KU, rhs, self.piv)
        if info != 0:
            raise np.linalg.LinAlgError(f'dgbtrs failed (info {info})')
        return x


def solve_banded(N: int, vals: np.ndarray, rhs: np.ndarray) -> np.ndarray:
    """Factor and solve in one LAPACK call (dgbsv)."""
    ab = to_band(N, vals)
    _, _, x, info = lapack.dgbsv(KL, KU, ab, rhs, overwrite_ab=1, overwrite_b=0)
    if info != 0:
        raise np.linalg.LinAlgError(f'singular virtual-springs matrix (dgbsv info {info})')
    return x


def solve_dense(N: int, vals: np.ndarray, rhs: np.ndarray) -> np.ndarray:
    """Reference: the same equations, dense LU. Tests and benchmarks only."""
    return np.linalg.solve(to_dense(N, vals), rhs)
