"""Physics and numerics of the virtual-springs model against independent references."""

import math

import mpmath as mp
import numpy as np
import pytest
from conftest import static_model

from needle_model import banded
from needle_model.errors import ConvergenceError, InvalidInput, InvalidParameter
from needle_model.estimator import fit_stiffness
from needle_model.frames import exp_so3, log_so3, rot_axis
from needle_model.jacobian import jacobian_fast, jacobian_fd
from needle_model.kinematic import KinematicModel
from needle_model.model import Tissue, VirtualSpringsModel
from needle_model.needle import Needle


# ---------------------------------------------------------------- geometry and loads
def test_second_moment_is_eq_10():
    n = Needle()
    assert n.second_moment == pytest.approx(math.pi / 64 * (0.7e-3**4 - 0.48e-3**4), rel=1e-15)
    assert n.EI == pytest.approx(1.84e-3, rel=0.01)  # docs/model.md


def test_bevel_load_closed_forms():
    n = Needle()
    f0, m0 = n.tip_load(2e4, 0.0)
    assert f0 == pytest.approx(-2e4 * 0.7e-3**2 / (4 * math.sin(math.radians(24))), rel=1e-12)
    assert f0 == pytest.approx(-6.0e-3, rel=0.01)  # about 6 mN (docs/model.md)
    assert m0 > 0
    assert math.degrees(n.balance_angle()) == pytest.approx(12.5, abs=0.1)
    assert Needle(beveled=False).tip_load(2e4, 0.0) == (0.0, 0.0)


@pytest.mark.parametrize(
    'field,kw',
    [
        ('length', {'length': -1}),
        ('d_out', {'d_out': float('nan')}),
        ('d_in', {'d_in': 0.8e-3}),
        ('young', {'young': 0}),
        ('bevel_angle', {'bevel_angle': 2.0}),
    ],
)
def test_invalid_needle_names_the_field(field, kw):
    with pytest.raises(InvalidParameter, match=field):
        Needle(**kw)


def test_bad_inputs_raise_clear_errors():
    with pytest.raises(InvalidParameter, match='k_t'):
        Tissue(-1.0)
    m = VirtualSpringsModel()
    with pytest.raises(InvalidInput, match='NaN'):
        m.update(np.array([np.nan, 0, 0]), np.eye(3))
    with pytest.raises(InvalidInput, match='rotation'):
        m.set_base_pose(np.zeros(3), 2 * np.eye(3))
    with pytest.raises(InvalidInput, match='non-empty'):
        fit_stiffness(m, np.zeros((0, 3)), 1e-4)
    with pytest.raises(InvalidParameter, match='spacing'):
        VirtualSpringsModel(spacing=0.0)


# ---------------------------------------------------------------- straight, equilibrium, invariance
def test_straight_needle_without_bevel_stays_straight():
    m = static_model(k_t=2e4)
    pts = m.shape()
    assert np.abs(pts[:, :2]).max() < 1e-15
    assert np.abs(m.spring_forces()).max() < 1e-15
    assert m.tip_position()[2] == pytest.approx(0.126, rel=1e-12)


def test_spring_loads_balance_the_base_reaction():
    """Internal shear and bending moment at the base (from S''', S'') equal the loads the
    springs and tip apply. Exact in the linear regime where the model is a beam; the
    loads here (a 1e-3 scaled bevel load, micrometre base motion) keep every slope under
    1e-6, so the geometric second-order terms sit below 1e-11 relative."""
    m = static_model(k_t=2e4, needle=Needle())
    m.bevel_scale = 1e-3
    m.set_base_pose(np.array([1e-6, -2e-6, 0]), exp_so3(np.array([3e-6, 1e-6, 0.2])))
    m.solve()
    F, M = m.base_reaction()
    shear, moment = m.internal_base_load()
    t = m.R_base[:, 2]
    F_lat = F - (F @ t) * t
    M_lat = M - (M @ t) * t
    assert np.linalg.norm(shear - F_lat) <= 1e-9 * np.linalg.norm(F_lat)
    assert np.linalg.norm(moment - M_lat) <= 1e-9 * np.linalg.norm(M_lat)


def test_moving_the_whole_scene_moves_the_solution():
    base = static_model(
        k_t=2e4,
        needle=Needle(),
        rest_offset=lambda s: np.column_stack([1e-4 * np.sin(40 * s), 2e-4 * s, 0 * s]),
    )
    base.bevel_scale = 1.0
    base.solve()
    R = exp_so3(np.array([0.3, -0.7, 1.1]))
    p = np.array([0.1, -0.2, 0.3])
    moved = base.copy()
    moved.rest = base.rest @ R.T + p
    moved.normals = base.normals @ R.T
    moved.tissue = Tissue(base.k_t, R @ base.tissue.surface_point + p, R @ base.tissue.normal)
    moved.p_base, moved.R_base = R @ base.p_base + p, R @ base.R_base
    moved.solve()
    np.testing.assert_allclose(moved.shape(), base.shape() @ R.T + p, atol=1e-12)
    np.testing.assert_allclose(moved.R_tip, R @ base.R_tip, atol=1e-10)


def test_banded_equals_dense():
    m = static_model(
        k_t=2e4, needle=Needle(), rest_offset=lambda s: np.column_stack([3e-4 * s, 0 * s, 0 * s])
    )
    m.bevel_scale = 1.0
    m.set_base_pose(np.array([1e-3, 0, 0]), rot_axis('y', 0.1))
    m.solve()
    N, vals, rhs = m.linear_system()
    xb = banded.solve_banded(N, vals, rhs)
    xd = banded.solve_dense(N, vals, rhs)
    assert np.linalg.norm(xb - xd) <= 1e-10 * np.linalg.norm(xd)
    A = banded.to_dense(N, vals)
    r, c = np.nonzero(A)
    assert (r - c).max() <= banded.KL and (c - r).max() <= banded.KU


# ---------------------------------------------------------------- extremes, against 40-digit arithmetic
def mp_banded_solve(N, vals, rhs, dps=40):
    """Gaussian elimination with partial pivoting on the band, in mpmath."""
    mp.mp.dps = dps
    n = rhs.size
    R, C, _, _, _ = banded.pattern(N)
    rows = [dict() for _ in range(n)]
    for r, c, v in zip(R.tolist(), C.tolist(), vals.tolist()):
        rows[r][c] = rows[r].get(c, mp.mpf(0)) + mp.mpf(v)
    b = [mp.mpf(float(x)) for x in rhs]
    for k in range(n):
        cand = [i for i in range(k, min(n, k + banded.KL + 1)) if k in rows[i]]
        p = max(cand, key=lambda i: abs(rows[i][k]))
        rows[k], rows[p] = rows[p], rows[k]
        b[k], b[p] = b[p], b[k]
        piv = rows[k][k]
        for i in range(k + 1, min(n, k + banded.KL + 1)):
            if k in rows[i] and rows[i][k] != 0:
                f = rows[i][k] / piv
                for c, v in rows[k].items():
                    rows[i][c] = rows[i].get(c, mp.mpf(0)) - f * v
                del rows[i][k]
                b[i] -= f * b[k]
    x = [mp.mpf(0)] * n
    for k in range(n - 1, -1, -1):
        s = b[k] - mp.fsum(v * x[c] for c, v in rows[k].items() if c > k)
        x[k] = s / rows[k][k]
    return np.array([float(v) for v in x])


def forward_error(m):
    N, vals, rhs = m.linear_system()
    x = banded.solve_banded(N, vals, rhs)
    ref = mp_banded_solve(N, vals, rhs)
    return np.linalg.norm(x - ref) / np.linalg.norm(ref)


@pytest.mark.parametrize('k_t', [0.0, 1e2, 1e4, 1e7, 1e9])
def test_extreme_stiffness_is_accurate(k_t):
    m = static_model(k_t=k_t, needle=Needle())
    m.bevel_scale = 1.0
    m.set_base_pose(np.array([2e-4, 0, 0]), rot_axis('x', 0.05))
    m.solve()
    assert np.all(np.isfinite(m.coef))
    assert forward_error(m) <= 1e-9


@pytest.mark.parametrize('ratio', [1e-2, 1e-6])
def test_tiny_last_segment_is_accurate(ratio):
    h = 2.5e-3
    depth = 0.08
    n = int(depth / h)
    s = (np.arange(n) + 0.5) * h
    s = np.append(s, depth + 0.5 * h)  # a spring just added at the tip
    D = s[-1] + ratio * h
    m = VirtualSpringsModel(
        Needle(), Tissue(2e4, np.array([0, 0, 0.126 - D]), np.array([0, 0, 1.0])), spacing=h, tol=1e-12
    )
    rest = np.column_stack([np.zeros(s.size), 1e-4 * s, 0.126 - D + s])
    m.set_springs(rest, s, D)
    m.bevel_scale = 1.0
    m._solve_linear()  # the linear system at exactly these lengths
    assert m.seglen[-1] == pytest.approx(ratio * h, rel=1e-9)
    assert np.all(np.isfinite(m.coef))
    assert forward_error(m) <= 1e-9
    m.tol = 1e-10
    assert m.solve().converged  # and the full iteration from there
    assert np.all(np.isfinite(m.coef)) and forward_error(m) <= 1e-9


def test_four_hundred_springs_are_accurate():
    m = static_model(k_t=2e4, spacing=0.25e-3, depth=0.1, needle=Needle())
    assert m.n_springs == 400
    m.bevel_scale = 1.0
    m.set_base_pose(np.array([5e-4, 0, 0]), rot_axis('y', 0.05))
    m.solve()
    assert forward_error(m) <= 1e-9


@pytest.mark.parametrize('deg', [5, 20, 45, 85])
def test_large_base_rotations(deg):
    """Finite and accurate to 85 deg; the needle keeps its length to 1e-6 (it is held to
    the solver tolerance at every angle: springs the needle is pulled out of are removed)."""
    m = static_model(k_t=1e4, needle=Needle(), tol=1e-11)
    m.max_iter = 500
    m.bevel_scale = 1.0
    n0 = m.n_springs
    info = m.update(np.zeros(3), rot_axis('x', math.radians(deg)))
    assert info.converged
    assert forward_error(m) <= 1e-9
    rel = abs(m.length() / 0.126 - 1)
    print(f'{deg} deg: {info.iterations} iterations, length error {rel:.2e}, springs {n0} -> {m.n_springs}')
    assert rel <= 1e-6
    # planes are normal to the needle at every junction
    np.testing.assert_allclose(m.normals, m.junction_tangents(), atol=1e-9)


def test_non_convergence_is_reported_and_state_kept():
    m = static_model(k_t=1e4, needle=Needle())
    before = m.shape()
    m.max_iter = 2
    with pytest.raises(ConvergenceError, match='did not converge'):
        m.update(np.zeros(3), rot_axis('x', math.radians(60)))
    np.testing.assert_array_equal(m.shape(), before)


# ---------------------------------------------------------------- insertion and natural curvature
def test_springs_follow_insertion_and_withdrawal():
    from needle_model.demo import insert_straight

    for _D, _, m in insert_straight(2e4, 0.02):
        pass
    np.testing.assert_allclose(m.depth, (np.arange(m.n_springs) + 0.5) * 2.5e-3, atol=1e-9)
    assert m.n_springs == 8
    for _k in range(60):  # withdraw 6 mm
        m.update(m.p_base - np.array([0, 0, 1e-4]), np.eye(3))
    assert m.depth[-1] <= m.inserted + 1e-12
    assert m.n_springs == int((m.inserted - 1.25e-3) // 2.5e-3) + 1
    assert m.bevel_scale == 0.0  # no bevel load while withdrawing
    for _k in range(200):
        m.update(m.p_base - np.array([0, 0, 1e-4]), np.eye(3))
    assert m.n_springs == 0 and not m.in_tissue  # a free cantilever again


def tip_path_radius(spacing, k_t=2e4):
    """Circle fit of the tip path in its bending plane between 20 and 80 mm."""
    from needle_model.demo import insert_straight

    pts, signs = [], []
    for D, tip, m in insert_straight(k_t, 0.08, spacing=spacing):
        if D >= 0.02:
            pts.append(tip.copy())
        if D > 0.005:
            signs.append(m.tip_load_vectors()[2])
    p = np.array(pts)
    y, z = p[:, 1], p[:, 2]
    A = np.column_stack([y, z, np.ones_like(y)])
    sol, *_ = np.linalg.lstsq(A, -(y**2 + z**2), rcond=None)
    yc, zc = -sol[0] / 2, -sol[1] / 2
    R = math.sqrt(yc**2 + zc**2 - sol[2])
    return R, np.array(signs), m


def test_natural_curvature_is_physical_stable_and_spacing_independent():
    radii = {}
    for h in (2.5e-3, 1e-3, 0.5e-3):
        R, signs, m = tip_path_radius(h)
        radii[h] = R
        assert 0.3 <= R <= 1.5
        assert np.all(signs < 0), 'bevel force changed sign after entry'
        lateral = abs(m.tip_position()[1])
        assert 5e-3 <= lateral <= 10e-3
    print('tip path radii', radii)
    vals = np.array(list(radii.values()))
    assert vals.max() / vals.min() - 1 <= 0.10


@pytest.mark.parametrize('k_t', [2e4, 4e4])
def test_natural_curvature_matches_steady_state_formula(k_t):
    """kappa = M0/EI + F0/(EI beta_w) + sqrt(K_T/EI) l (docs/model.md), l the
    mean rest-point offset the sharp-edge rule produced; curvature read off the model
    tip path over its last 40 mm (steady state)."""
    from needle_model.demo import insert_straight

    n = Needle()
    EI = n.EI
    pts = []
    for D, tip, m in insert_straight(k_t, 0.1, spacing=1e-3):
        if D >= 0.06:
            pts.append(tip.copy())
    p = np.array(pts)
    y, z = p[:, 1], p[:, 2]
    A = np.column_stack([y, z, np.ones_like(y)])
    sol, *_ = np.linalg.lstsq(A, -(y**2 + z**2), rcond=None)
    R = math.sqrt(sol[0] ** 2 / 4 + sol[1] ** 2 / 4 - sol[2])
    f0, m0 = n.tip_load(k_t, 0.0)
    bw = (k_t / (4 * EI)) ** 0.25
    l_mean = float(m.offset[m.depth > 0.01].mean())
    kappa = abs(m0) / EI + abs(f0) / (EI * bw) + math.sqrt(k_t / EI) * l_mean
    print(f'K_T={k_t:g}: model {1 / R:.4f} 1/m, formula {kappa:.4f} 1/m, offset {l_mean * 1e3:.3f} mm')
    assert 1 / R == pytest.approx(kappa, rel=0.05)


def test_rolling_the_needle_mirrors_the_path():
    from needle_model.model import Tissue

    out = []
    for roll in (0.0, math.pi):
        m = VirtualSpringsModel(Needle(), Tissue(2e4, np.array([0, 0, 0.126]), np.array([0, 0, 1.0])))
        R = rot_axis('z', roll)
        for k in range(400):
            m.update(np.array([0, 0, (k + 1) * 1e-4]), R)
        out.append(m.tip_position())
    np.testing.assert_allclose(out[1][:2], -out[0][:2], atol=1e-9)


def test_tip_frame_is_carried_without_torsion():
    """A planar bend keeps the out-of-plane axis; a base roll reaches the tip unchanged."""
    m = static_model(k_t=2e4, needle=Needle())
    m.set_base_pose(np.zeros(3), rot_axis('x', 0.3))
    m.solve()
    np.testing.assert_allclose(m.R_tip[:, 0], [1, 0, 0], atol=1e-12)
    m2 = static_model(k_t=2e4, needle=Needle())
    m2.set_base_pose(np.zeros(3), rot_axis('x', 0.3) @ rot_axis('z', 0.7))
    m2.solve()
    np.testing.assert_allclose(m2.shape(), m.shape(), atol=1e-12)
    ang = math.atan2(m2.R_tip[:, 0] @ m.R_tip[:, 1], m2.R_tip[:, 0] @ m.R_tip[:, 0])
    assert ang == pytest.approx(0.7, abs=1e-9)


# ---------------------------------------------------------------- Jacobian and d_m gradient
def test_fast_jacobian_equals_finite_differences(inserted_80mm):
    m = inserted_80mm
    m.tol = 1e-12
    m.solve()
    Jf, gf = jacobian_fast(m, tol=1e-9)
    Jd, gd = jacobian_fd(m)
    scale = np.abs(Jd).max(axis=0)
    assert np.all(np.abs(Jf - Jd).max(axis=0) <= 1e-4 * scale)
    assert np.all(np.abs(gf - gd) <= 1e-4 * np.abs(gd).max())
    # pure insertion moves the tip along its axis at about the insertion speed
    assert Jd[2, 2] == pytest.approx(1.0, abs=0.01)
    # the fast insertion column is a derivative of the same solve; the forward
    # difference above carries an O(eps) truncation (6e-5 here): a central difference
    # of the same solve (the equilibrium has no insertion logic) agrees far closer
    eps = 1e-6
    poses = []
    for sgn in (1.0, -1.0):
        c = m.copy()
        c.set_base_pose(m.p_base + sgn * eps * m.R_base[:, 2], m.R_base)
        c.solve()
        poses.append(c.tip_pose())
    (pp, Rp), (pm, Rm) = poses
    p0, R0 = m.tip_pose()
    col = np.concatenate([R0.T @ (pp - pm), log_so3(R0.T @ Rp) - log_so3(R0.T @ Rm)]) / (2 * eps)
    assert np.abs(Jf[:, 2] - col).max() <= 1e-6 * np.abs(col).max()
    # the default pass tolerance (1e-4) stays within 1e-4 of the converged sensitivities
    J4, g4 = jacobian_fast(m)
    assert np.all(np.abs(J4 - Jf).max(axis=0) <= 1e-4 * scale)
    assert np.all(np.abs(g4 - gf) <= 1e-4 * np.abs(gf).max())


# ---------------------------------------------------------------- K_T estimator
def measured_shape(model, n=30):
    s = np.linspace(0.126 - model.inserted - 0.02, 0.126, n)
    return model.point_at(s)


def test_fit_recovers_stiffness_without_noise(inserted_80mm):
    truth = inserted_80mm
    pts = measured_shape(truth)
    cell = truth.copy()
    cell.set_k_t(1e4)
    res = fit_stiffness(cell, pts, 0.25e-3)
    assert res.converged
    assert res.k_t == pytest.approx(2e4, rel=0.01)


def test_fit_with_noise_is_within_three_sigma(inserted_80mm):
    truth = inserted_80mm
    pts = measured_shape(truth, 40)
    cell = truth.copy()
    cell.set_k_t(1e4)
    rng = np.random.default_rng(7)
    z = []
    for _ in range(5):
        res = fit_stiffness(cell, pts + rng.normal(0, 0.25e-3, pts.shape), 0.25e-3)
        z.append(math.log(res.k_t / 2e4) / res.std_log)
    assert np.all(np.abs(z) <= 3.0), z


@pytest.mark.parametrize('k0', [1.0, 1e9])
def test_fit_from_extreme_starts_does_not_diverge(inserted_80mm, k0):
    pts = measured_shape(inserted_80mm)
    res = fit_stiffness(inserted_80mm, pts, 0.25e-3, k0=k0)
    assert math.isfinite(res.k_t) and 1.0 <= res.k_t <= 1e9
    assert res.k_t == pytest.approx(2e4, rel=0.01)


# ---------------------------------------------------------------- kinematic model
def test_kinematic_model_follows_a_circle_of_its_curvature():
    k = KinematicModel(curvature=2.0)
    for i in range(100):
        k.update(np.array([0, 0, (i + 1) * 1e-3]), np.eye(3))
    p = k.tip_position() - np.array([0, 0, 0.126])
    s = 0.1
    np.testing.assert_allclose(p, [0, -(1 - math.cos(2 * s)) / 2, math.sin(2 * s) / 2], atol=1e-6)
    J, _ = k.jacobian()
    assert J[2, 2] == 1.0 and J[3, 2] == 2.0


# ---------------------------------------------------------------- compiled kernels against their references
def _scene(name):
    """The scenes of the extremes tests above, solved: (model, solve tolerance)."""
    if name.startswith('k_t='):
        m = static_model(k_t=float(name[4:]), needle=Needle())
        m.bevel_scale = 1.0
        m.set_base_pose(np.array([2e-4, 0, 0]), rot_axis('x', 0.05))
        m.solve()
    elif name.startswith('tiny='):
        h, depth, ratio = 2.5e-3, 0.08, float(name[5:])
        n = int(depth / h)
        s = np.append((np.arange(n) + 0.5) * h, depth + 0.5 * h)
        D = s[-1] + ratio * h
        m = VirtualSpringsModel(
            Needle(), Tissue(2e4, np.array([0, 0, 0.126 - D]), np.array([0, 0, 1.0])), spacing=h, tol=1e-10
        )
        m.set_springs(np.column_stack([np.zeros(s.size), 1e-4 * s, 0.126 - D + s]), s, D)
        m.bevel_scale = 1.0
        m.solve()
    elif name == 'N=400':
        m = static_model(k_t=2e4, spacing=0.25e-3, depth=0.1, needle=Needle())
        m.bevel_scale = 1.0
        m.set_base_pose(np.array([5e-4, 0, 0]), rot_axis('y', 0.05))
        m.solve()
    elif name == '85deg':
        m = static_model(k_t=1e4, needle=Needle(), tol=1e-11)
        m.max_iter = 500
        m.bevel_scale = 1.0
        m.update(np.zeros(3), rot_axis('x', math.radians(85)))
    else:
        raise ValueError(name)
    return m


SCENES = ['k_t=0', 'k_t=100', 'k_t=1e4', 'k_t=1e7', 'k_t=1e9', 'tiny=1e-2', 'tiny=1e-6', 'N=400', '85deg']


@pytest.mark.parametrize('name', SCENES)
def test_compiled_band_solve_equals_lapack(name):
    """The kernels' band LU and solves (dgbtf2 / dgbtrs operation for operation) give
    LAPACK's solution of the same matrix to 1e-12, and the kernel assembly is the
    matrix of banded.assemble_band exactly."""
    from needle_model import kernels
    from needle_model.frames import plane_basis

    m = _scene(name)
    N, vals, rhs = m.linear_system()
    ab_lapack = banded.to_band(N, vals)
    x_ref = banded.solve_banded(N, vals, rhs)
    ab = np.ascontiguousarray(ab_lapack.T)
    piv = np.zeros(ab.shape[0], dtype=np.int64)
    assert kernels.gbtrf(ab, piv) == 0
    x = rhs.copy()
    kernels.gbtrs1(ab, piv, x)
    assert np.linalg.norm(x - x_ref) <= 1e-12 * np.linalg.norm(x_ref)
    # six right-hand sides at once, with the compressed factors
    B = np.random.default_rng(3).normal(size=(rhs.size, 6))
    X_ref = np.column_stack([banded.solve_banded(N, vals, B[:, k]) for k in range(6)])
    X = B.copy()
    kernels.solve6(piv, kernels.compress_lu(ab), X)
    assert np.linalg.norm(X - X_ref) <= 1e-12 * np.linalg.norm(X_ref)
    X = B.copy()
    kernels.gbtrs(ab, piv, X)
    assert np.linalg.norm(X - X_ref) <= 1e-12 * np.linalg.norm(X_ref)
    # assembly
    lam = m.seglen / m.H
    kappa = m.spring_stiffness() * m.weights() * (m.H**3 / (6.0 * m.EI))
    e1, e2 = plane_basis(m.normals) if N else (m.normals, m.normals)
    ab_k = np.empty((12 * (N + 1), kernels.LDAB))
    kernels.assemble_band(lam, kappa, e1, e2, np.ascontiguousarray(m.normals), ab_k)
    np.testing.assert_array_equal(ab_k.T, banded.assemble_band(lam, kappa, e1, e2, m.normals))
    # the kernel's own system (its assembly, LU and solve) against LAPACK on linear_system
    fv, mv, f, mt = m.tip_load_vectors()
    xk, info = kernels.solve_linear_system(
        m.seglen,
        np.ascontiguousarray(m.normals),
        m.rest,
        m.depth,
        m.spring_stiffness(),
        m.p_base,
        m.R_base,
        m.R_tip,
        m.H,
        m.EI,
        f,
        mt,
    )
    assert info == 0
    assert np.linalg.norm(xk - x_ref) <= 1e-12 * np.linalg.norm(x_ref)


def _roundoff_spread(m, ref, trials=3):
    """How far the reference's own solution moves when its inputs (rest points, base
    position) are perturbed by about one ulp: the round-off sensitivity of the scene,
    (coef relative to its largest, normals, seglen relative to L, R_tip), the largest
    over a few seeded perturbations. Two implementations of the same iteration that order
    their arithmetic differently cannot agree better than this."""
    rng = np.random.default_rng(7)
    scale = np.abs(ref.coef).max()
    spread = np.zeros(4)
    for _ in range(trials):
        p = m.copy()
        p.rest = p.rest * (1 + np.finfo(float).eps * rng.standard_normal(p.rest.shape))
        p.p_base = p.p_base * (1 + np.finfo(float).eps * rng.standard_normal(3))
        p._solve_reference()
        spread = np.maximum(
            spread,
            [
                np.abs(p.coef - ref.coef).max() / scale,
                np.abs(p.normals - ref.normals).max(),
                np.abs(p.seglen - ref.seglen).max() / m.needle.length,
                np.abs(p.R_tip - ref.R_tip).max(),
            ],
        )
    return spread


@pytest.mark.parametrize('name', SCENES)
def test_compiled_iteration_equals_reference(name):
    """The compiled fixed point (kernels.solve_fixed_point) is the iteration of
    _solve_reference: with the reference's chord rule, the same passes (to one) and the same
    shape, planes, lengths and tip frame to round-off; with its own chord rule, the
    same fixed point within the solver tolerance.

    "To round-off" is a fixed floor or 10 times the scene's own round-off sensitivity
    (``_roundoff_spread``), whichever is larger. A fixed 1e-12 on the normals alone was
    wrong: in the K_T = 1e4 scene the reference itself moves its normals and tip frame by
    1.6e-12 when its inputs move by one ulp (the fixed point amplifies round-off about
    7000x there, 2000x at K_T = 100, at most 300x in the other scenes), and the compiled
    kernel (numba, vectorised for the host CPU) and LAPACK (OpenBLAS picks its kernels by
    CPU) order their arithmetic differently on each machine: 1.5e-12 on an AVX2 host,
    under 1e-12 on the one the bound was set on."""
    m = _scene(name)
    m.set_base_pose(m.p_base + np.array([1e-5, -2e-5, 3e-5]), m.R_base @ rot_axis('y', 2e-3))
    ref = m.copy()
    info_ref = ref._solve_reference()
    same = m.copy()
    same._chord_on_geometry = False
    info = same.solve()
    # (round-off of the chord residual may flip one borderline chord/refactor decision
    # of the slow K_T = 1e9 iteration)
    assert abs(info.iterations - info_ref.iterations) <= 1 and info.converged
    spread = 10 * _roundoff_spread(m, ref)
    scale = np.abs(ref.coef).max()
    assert np.abs(same.coef - ref.coef).max() <= max(1e-12, spread[0]) * scale
    assert np.abs(same.normals - ref.normals).max() <= max(1e-12, spread[1])
    # (the last length is L minus the sum of the others: round-off of the sum, eps L)
    assert np.abs(same.seglen - ref.seglen).max() <= max(1e-12, spread[2]) * m.needle.length
    assert np.abs(same.R_tip - ref.R_tip).max() <= max(1e-11, spread[3])
    own = m.copy()
    assert own.solve().converged
    assert np.abs(own.coef - ref.coef).max() <= 1e-8 * scale
    assert np.abs(own.normals - ref.normals).max() <= 10 * m.tol


@pytest.mark.parametrize('mode', ['converged', 'frozen'])
def test_compiled_jacobian_equals_reference(inserted_80mm, mode):
    from needle_model.jacobian import jacobian_fast_reference

    m = inserted_80mm
    m.plane_update = mode
    J, g = jacobian_fast(m)
    passes = m._jacobian_passes
    Jr, gr = jacobian_fast_reference(m)
    assert passes == m._jacobian_passes
    assert np.abs(J - Jr).max() <= 1e-10 * np.abs(Jr).max()
    assert np.abs(g - gr).max() <= 1e-10 * np.abs(gr).max()
    s = static_model(k_t=1e4, needle=Needle())  # no bevel load, all springs on the axis
    J, g = jacobian_fast(s)
    Jr, gr = jacobian_fast_reference(s)
    assert np.abs(J - Jr).max() <= 1e-10 * np.abs(Jr).max()
    assert np.abs(g - gr).max() <= 1e-10 * max(np.abs(gr).max(), 1e-300)


def test_kernel_work_buffers_carry_no_state(inserted_80mm):
    """The solve and the Jacobian carve their large arrays from per-thread buffers
    (kernels.workspace): garbage left there changes nothing, and threads each have their
    own (two models of different sizes solved and differentiated side by side give what
    each gives alone)."""
    import threading

    from needle_model import kernels

    m = inserted_80mm
    J0, g0 = jacobian_fast(m)
    s0 = m.copy()
    s0.set_base_pose(m.p_base + np.array([1e-4, 0, 1e-4]), m.R_base)
    s0.solve()
    fw, iw = kernels.workspace(1, 1)  # this thread's buffers, as they are
    fw[:] = np.nan
    iw[:] = -7
    J1, g1 = jacobian_fast(m)
    s1 = m.copy()
    s1.set_base_pose(m.p_base + np.array([1e-4, 0, 1e-4]), m.R_base)
    s1.solve()
    assert np.array_equal(J1, J0) and np.array_equal(g1, g0)
    assert np.array_equal(s1.coef, s0.coef) and np.array_equal(s1.normals, s0.normals)
    other = static_model(k_t=2e4, spacing=1e-3, needle=Needle())
    alone = {
        'small': [jacobian_fast(m)[0] for _ in range(3)],
        'large': [jacobian_fast(other)[0] for _ in range(3)],
    }
    got = {}
    buffers = {'main': id(kernels.workspace(1, 1)[0])}

    def work(name, model):
        got[name] = [jacobian_fast(model)[0] for _ in range(40)]
        buffers[name] = id(kernels.workspace(1, 1)[0])

    ts = [threading.Thread(target=work, args=a) for a in (('small', m), ('large', other))]
    for t in ts:
        t.start()
    for t in ts:
        t.join()
    for name in alone:
        assert all(np.array_equal(J, alone[name][0]) for J in got[name] + alone[name])
    # (the kernels hold the GIL, so the threads never run one at the same time: what
    # keeps them apart when they do is that each has buffers of its own)
    assert len(set(buffers.values())) == 3


def test_compiled_fit_residuals_equal_reference(inserted_80mm):
    from needle_model.estimator import _shape_sensitivity, residuals, residuals_reference, shape_sensitivity

    m = inserted_80mm
    pts = measured_shape(m, 40) + np.random.default_rng(5).normal(0, 1e-4, (40, 3))
    d, dr = shape_sensitivity(m), _shape_sensitivity(m)
    assert np.abs(d - dr).max() <= 1e-12 * np.abs(dr).max()
    for wj in (True, False):
        r, J = residuals(m, pts, 2e-4, with_jacobian=wj)
        rr, Jr = residuals_reference(m, pts, 2e-4, with_jacobian=wj)
        assert np.abs(r - rr).max() <= 1e-12 * np.abs(rr).max()
        assert np.abs(J - Jr).max() <= 1e-12 * max(np.abs(Jr).max(), 1e-300)


def test_predictor_is_carried_over_added_springs():
    """After a step that adds a spring, the next step starts from the secant predictor
    (not from the last state): fewer passes, the same insertion within the solver's
    own error."""

    def insert(carry):
        m = VirtualSpringsModel(
            Needle(), Tissue(2e4, np.array([0, 0, 0.126]), np.array([0, 0, 1.0])), spacing=0.2e-3
        )
        if not carry:
            m._pred_added = lambda pred, n: None
        its = 0
        for k in range(200):
            its += m.update(np.array([0, 0, (k + 1) * 1e-4]), np.eye(3)).iterations
        return m, its

    a, its_a = insert(True)
    b, its_b = insert(False)
    assert a._pred is not None and a._pred[0] == a.n_springs
    assert its_a < its_b
    assert a.n_springs == b.n_springs
    assert np.abs(a.tip_position() - b.tip_position()).max() <= 1e-8
    assert np.abs(a.R_tip - b.R_tip).max() <= 1e-6


def test_numba_cache_is_reused_by_a_fresh_process():
    """The kernels compile once (cache=True, __pycache__ beside kernels.py): a second
    fresh process loads every kernel it calls from the cache and compiles none."""
    import subprocess
    import sys

    code = (
        'import numpy as np\n'
        'from needle_model import kernels\n'
        'from needle_model.demo import insert_straight\n'
        'from needle_model.jacobian import jacobian_fast\n'
        'for _, _, m in insert_straight(2e4, 0.01): pass\n'
        'jacobian_fast(m)\n'
        'ks = [kernels.solve_fixed_point, kernels.jacobian_fast, kernels.pose_check]\n'
        'print(sum(sum(k.stats.cache_hits.values()) for k in ks),'
        ' sum(sum(k.stats.cache_misses.values()) for k in ks))\n'
    )
    for _ in range(2):  # the first may compile (and store), the second must not
        out = subprocess.run([sys.executable, '-c', code], capture_output=True, text=True, check=True)
    hits, misses = (int(v) for v in out.stdout.split())
    assert misses == 0 and hits >= 3
