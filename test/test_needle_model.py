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
    assert n.second_moment == pytest.approx(math.pi / 64 * (0.7e-3 ** 4 - 0.48e-3 ** 4), rel=1e-15)
    assert n.EI == pytest.approx(1.84e-3, rel=0.01)   # NUMERICS.md


def test_bevel_load_closed_forms():
    n = Needle()
    f0, m0 = n.tip_load(2e4, 0.0)
    assert f0 == pytest.approx(-2e4 * 0.7e-3 ** 2 / (4 * math.sin(math.radians(24))), rel=1e-12)
    assert f0 == pytest.approx(-6.0e-3, rel=0.01)      # about 6 mN (AUTHORS_CODE.md)
    assert m0 > 0
    assert math.degrees(n.balance_angle()) == pytest.approx(12.5, abs=0.1)
    assert Needle(beveled=False).tip_load(2e4, 0.0) == (0.0, 0.0)


@pytest.mark.parametrize('field,kw', [
    ('length', {'length': -1}), ('d_out', {'d_out': float('nan')}),
    ('d_in', {'d_in': 0.8e-3}), ('young', {'young': 0}), ('bevel_angle', {'bevel_angle': 2.0}),
])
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
    base = static_model(k_t=2e4, needle=Needle(), rest_offset=lambda s: np.column_stack(
        [1e-4 * np.sin(40 * s), 2e-4 * s, 0 * s]))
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
    m = static_model(k_t=2e4, needle=Needle(), rest_offset=lambda s: np.column_stack([3e-4 * s, 0 * s, 0 * s]))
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
    s = np.append(s, depth + 0.5 * h)        # a spring just added at the tip
    D = s[-1] + ratio * h
    m = VirtualSpringsModel(Needle(), Tissue(2e4, np.array([0, 0, 0.126 - D]), np.array([0, 0, 1.0])),
                            spacing=h, tol=1e-12)
    rest = np.column_stack([np.zeros(s.size), 1e-4 * s, 0.126 - D + s])
    m.set_springs(rest, s, D)
    m.bevel_scale = 1.0
    m._solve_linear()                      # the linear system at exactly these lengths
    assert m.seglen[-1] == pytest.approx(ratio * h, rel=1e-9)
    assert np.all(np.isfinite(m.coef))
    assert forward_error(m) <= 1e-9
    m.tol = 1e-10
    assert m.solve().converged             # and the full iteration from there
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
    print(f'{deg} deg: {info.iterations} iterations, length error {rel:.2e}, '
          f'springs {n0} -> {m.n_springs}')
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
    for D, _, m in insert_straight(2e4, 0.02):
        pass
    np.testing.assert_allclose(m.depth, (np.arange(m.n_springs) + 0.5) * 2.5e-3, atol=1e-9)
    assert m.n_springs == 8
    for k in range(60):   # withdraw 6 mm
        m.update(m.p_base - np.array([0, 0, 1e-4]), np.eye(3))
    assert m.depth[-1] <= m.inserted + 1e-12
    assert m.n_springs == int((m.inserted - 1.25e-3) // 2.5e-3) + 1
    assert m.bevel_scale == 0.0                      # no bevel load while withdrawing
    for k in range(200):
        m.update(m.p_base - np.array([0, 0, 1e-4]), np.eye(3))
    assert m.n_springs == 0 and not m.in_tissue      # a free cantilever again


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
    sol, *_ = np.linalg.lstsq(A, -(y ** 2 + z ** 2), rcond=None)
    yc, zc = -sol[0] / 2, -sol[1] / 2
    R = math.sqrt(yc ** 2 + zc ** 2 - sol[2])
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
    """kappa = M0/EI + F0/(EI beta_w) + sqrt(K_T/EI) l (NUMERICS.md section 6), l the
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
    sol, *_ = np.linalg.lstsq(A, -(y ** 2 + z ** 2), rcond=None)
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
