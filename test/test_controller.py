"""The hybrid controller core (needle_controller.control, .state), without ROS.

Laws one by one (eqs. 14, 15, 21-25), the task hierarchy's algebra (eqs. 17-20) on
random and on model Jacobians, the duty-cycling state machine driven through the needle
model itself, each strategy's twist structure, stop and safety cases, the model rebuilt
from the published state, and a closed loop with a finer needle model as the plant.
"""

import math

import numpy as np
import pytest

from needle_controller.control import (
    STRATEGIES,
    ConfigError,
    ControllerConfig,
    HybridController,
    bevel_error,
    desired_velocity,
    duty_cycle,
    insertion_twist,
    null_projector,
    pinv,
    sliding_mode,
    steer_angle,
    task_hierarchy,
    task_hierarchy_reference,
    wrap_angle,
)
from needle_controller.state import ModelBuilder, ModelStateError, tip_frame
from needle_model.demo import insert_straight
from needle_model.errors import ConvergenceError
from needle_model.frames import log_so3, rot_axis
from needle_model.jacobian import jacobian_fast
from needle_model.model import Tissue, VirtualSpringsModel
from needle_model.needle import Needle

DT = 0.1


def inserted(depth, k_t=2e4, spacing=2.5e-3, step=2e-4):
    for _, _, m in insert_straight(k_t, depth, step=step, spacing=spacing):
        pass
    return m


@pytest.fixture(scope='module')
def model30():
    """The default needle pushed straight 30 mm into K_T = 2e4 (lateral gain 0.1)."""
    return inserted(0.03)


def target_for(model, ahead, lateral, angle_deg):
    """A target ``ahead`` along the tip axis and ``lateral`` off it, at ``angle_deg`` from
    the bevel direction (-y_tip) about +z_tip (so that sigma = -angle)."""
    tip, R = model.tip_pose()
    a = math.radians(angle_deg)
    return tip + R @ np.array([lateral * math.sin(a), -lateral * math.cos(a), ahead])


def twist_apply(model, twist, dt):
    """Move the base by twist * dt, sub-stepped like the truth physics (quarter spacing,
    0.5 deg) so the cut path is sampled finely."""
    twist = np.asarray(twist, float)
    n = max(
        1,
        math.ceil(
            max(
                np.linalg.norm(twist[:3]) * dt / (0.25 * model.spacing),
                np.linalg.norm(twist[3:]) * dt / math.radians(0.5),
            )
        ),
    )
    for _ in range(n):
        model.move_base(twist, dt / n)


# ============================================================================ laws
def test_wrap_angle_lands_in_half_open_interval_and_keeps_the_angle():
    assert wrap_angle(math.pi) == pytest.approx(math.pi)
    assert wrap_angle(-math.pi) == pytest.approx(math.pi)
    assert wrap_angle(3 * math.pi) == pytest.approx(math.pi)
    assert wrap_angle(0.0) == 0.0
    rng = np.random.default_rng(0)
    for a in rng.uniform(-30, 30, 500):
        w = wrap_angle(a)
        assert -math.pi < w <= math.pi
        k = (a - w) / (2 * math.pi)
        assert abs(k - round(k)) < 1e-9


def test_desired_velocity_points_at_the_target_with_the_given_norm():
    p = np.array([0.003, -0.004, 0.012])
    v = desired_velocity(p, 1e-3)
    assert np.linalg.norm(v) == pytest.approx(1e-3)
    np.testing.assert_allclose(np.cross(v, p), 0.0, atol=1e-15)
    assert v @ p > 0
    assert not np.any(desired_velocity(np.zeros(3), 1e-3))


def test_bevel_error_is_the_angle_from_the_desired_direction_to_the_bevel():
    assert bevel_error(np.array([0.0, -1.0, 1.0])) == pytest.approx(0.0)  # bevel = -y
    for deg in (-170, -135, -90, -30, 0, 30, 90, 135, 170):
        a = math.radians(deg)
        v = np.array([math.sin(a), -math.cos(a), 0.5])  # bevel turned by a about +z
        assert bevel_error(v) == pytest.approx(-a)
    assert bevel_error(np.array([0.0, 1.0, 1.0])) == pytest.approx(math.pi)  # wrapped, not -pi
    assert bevel_error(np.array([0.0, 0.0, 1.0])) == 0.0


def test_rolling_the_tip_by_delta_changes_sigma_by_delta(model30):
    """dsigma/dt = +w_z(tip): the sign eq. 15 relies on to drive sigma to zero."""
    tip, R = model30.tip_pose()
    target = target_for(model30, 0.02, 0.005, 60.0)
    s0 = bevel_error(desired_velocity(R.T @ (target - tip), 1e-3))
    assert s0 == pytest.approx(math.radians(-60.0), abs=1e-9)
    for d in (0.01, 0.3, -0.4):
        R1 = R @ rot_axis('z', d)
        s1 = bevel_error(desired_velocity(R1.T @ (target - tip), 1e-3))
        assert s1 - s0 == pytest.approx(d, abs=1e-9)


def test_steer_angle_eq_22():
    assert steer_angle(np.array([0.0, 0.0, 1.0])) == 0.0
    assert steer_angle(np.array([1.0, 0.0, 1.0])) == pytest.approx(math.pi / 4)
    assert steer_angle(np.array([0.0, -1.0, 0.0])) == pytest.approx(math.pi / 2)
    assert steer_angle(np.array([0.0, 1e-3, -1.0])) == pytest.approx(math.pi, abs=2e-3)


def test_sliding_mode_is_piecewise_continuous_odd_and_saturated():
    w = 0.5
    q = math.pi / 4
    assert sliding_mode(0.0, w) == 0.0
    assert sliding_mode(q, w) == pytest.approx(-w)
    assert sliding_mode(-q, w) == pytest.approx(w)
    for eps in (1e-6, 1e-9):  # continuous at +-pi/4
        assert sliding_mode(q - eps, w) == pytest.approx(sliding_mode(q + eps, w), abs=1e-5)
        assert sliding_mode(-q + eps, w) == pytest.approx(sliding_mode(-q - eps, w), abs=1e-5)
    for s in np.linspace(-3.1, 3.1, 63):
        u = sliding_mode(s, w)
        assert u == pytest.approx(-sliding_mode(-s, w))
        assert abs(u) <= w + 1e-15
        if abs(s) < q:
            assert u == pytest.approx(-4 / math.pi * s * w)
        else:
            assert u == pytest.approx(-math.copysign(w, s))


def test_duty_cycle_switch_and_clamping():
    k_nat, L = 1.07, 0.01
    dc, k_eff, th_dc = duty_cycle(0.0, k_nat, L)
    assert (dc, k_eff) == (1.0, 0.0) and th_dc == pytest.approx(k_nat * L)  # eq. 23
    dc, k_eff, _ = duty_cycle(0.5 * th_dc, k_nat, L)
    assert k_eff == pytest.approx(0.5 * th_dc / L) and dc == pytest.approx(0.5)  # eqs. 21, 24
    for theta in (th_dc, 2 * th_dc, math.pi):  # no duty cycle beyond the switch
        dc, k_eff, _ = duty_cycle(theta, k_nat, L)
        assert dc == 0.0 and k_eff == pytest.approx(k_nat)
    assert duty_cycle(0.001, 0.0, L) == (0.0, 0.0, 0.0)  # symmetric tip: no curvature


# ============================================================================ algebra
def test_pinv_is_exact_above_the_threshold_and_bounded_below():
    rng = np.random.default_rng(1)
    for _ in range(20):
        A = rng.normal(size=(3, 6))
        np.testing.assert_allclose(pinv(A, 1e-9, 0.03, 0.03), np.linalg.pinv(A), atol=1e-12)
    U, _ = np.linalg.qr(rng.normal(size=(3, 3)))
    V, _ = np.linalg.qr(rng.normal(size=(6, 6)))
    t = 0.03
    gains = []
    for s in np.linspace(1e-4, 0.06, 200):
        A = U @ np.diag([1.0, 0.5, s]) @ V[:3]
        gains.append(np.linalg.norm(pinv(A, 1e-9, t, t) @ U[:, 2]))
    gains = np.array(gains)
    assert gains.max() <= 1 / t + 1e-9  # never above 1/threshold
    s = np.linspace(1e-4, 0.06, 200)
    np.testing.assert_allclose(gains[s >= t], 1 / s[s >= t], rtol=1e-12)  # exact above
    assert np.all(np.diff(gains[s < t]) > 0)  # continuous ramp, no jump
    assert not np.any(pinv(np.zeros((1, 6))))  # truncated, not inf


def test_a_single_row_in_closed_form_equals_lapacks_svd():
    """pinv and null_projector of one row (its SVD in closed form) against the same
    built on LAPACK's SVD of that row, across damped, kept and truncated magnitudes."""
    rng = np.random.default_rng(5)
    for scale in (1.0, 0.05, 0.02, 1e-3, 1e-13):
        for _ in range(10):
            a = rng.normal(size=(1, 6)) * scale
            U, sv, Vt = np.linalg.svd(a, full_matrices=False)
            ref = (a, U, sv, Vt)
            for args in ((1e-9, 0.03, 0.03), (1e-9, 0.0, 0.0)):
                np.testing.assert_allclose(
                    pinv(a, *args), pinv(a, *args, svd=ref), rtol=1e-13, atol=1e-13 / max(scale, 1e-12)
                )
                np.testing.assert_allclose(
                    null_projector(a, *args), null_projector(a, *args, svd=ref), atol=1e-14
                )
    assert not np.any(pinv(np.zeros((1, 6)))) and np.array_equal(null_projector(np.zeros((1, 6))), np.eye(6))


def test_projectors_are_idempotent_symmetric_and_annihilate_their_task():
    rng = np.random.default_rng(2)
    for _ in range(50):
        J = rng.normal(size=(6, 6)) * rng.uniform(0.1, 2.0, 6)
        for A in (J[:3], J[[0, 1, 2, 5]], J[2:3]):
            P = null_projector(A, 1e-9, 0.03, 0.03)
            np.testing.assert_allclose(P @ P, P, atol=1e-12)
            np.testing.assert_allclose(P, P.T, atol=1e-12)
            np.testing.assert_allclose(A @ P, 0.0, atol=1e-12)
            assert np.linalg.matrix_rank(P, tol=1e-9) == 6 - A.shape[0]


def test_damped_projector_gives_up_only_the_damped_direction():
    rng = np.random.default_rng(3)
    U, _ = np.linalg.qr(rng.normal(size=(3, 3)))
    V, _ = np.linalg.qr(rng.normal(size=(6, 6)))
    A = U @ np.diag([1.0, 0.5, 0.01]) @ V[:3]  # third direction below 0.03
    P = null_projector(A, 1e-9, 0.03, 0.03)
    assert np.all(np.linalg.eigvalsh(P) > -1e-12)  # positive semi-definite
    np.testing.assert_allclose(A[:2] @ P @ V[:2].T, 0.0, atol=1e-12)
    f = 0.01**2 / (0.01**2 + 0.03**2 * (1 - (0.01 / 0.03) ** 2))
    assert V[2] @ P @ V[2] == pytest.approx(1 - f)  # kept with weight 1 - f


def test_model_jacobian_has_the_shape_the_law_assumes(model30):
    """At 30 mm: insertion advances the tip (J_vz,z ~ 1), roll reaches the tip (J_wz,wz ~ 1),
    lateral base translation moves the tip by ~0.1 of it (undamped: > 0.03)."""
    J, _ = jacobian_fast(model30)
    assert J[2, 2] == pytest.approx(1.0, abs=1e-3)
    assert J[5, 5] == pytest.approx(1.0, abs=1e-3)
    s = np.linalg.svd(J[:3], compute_uv=False)
    assert 0.05 < s[-1] < 0.2


def test_primary_task_met_exactly_and_untouched_by_the_lower_ones(model30):
    cfg = ControllerConfig()
    J, g = jacobian_fast(model30)
    tip, R = model30.tip_pose()
    v_d = desired_velocity(R.T @ (target_for(model30, 0.02, 0.006, 135.0) - tip), 1e-3)
    d_m = model30.mean_displacement()
    base = task_hierarchy(J, g, d_m, v_d, sliding_mode(bevel_error(v_d), 0.5), 0.5, cfg)
    np.testing.assert_allclose(J[:3] @ base.twist, v_d, atol=1e-15, rtol=1e-12)
    t1, t2, t3 = base.terms
    np.testing.assert_allclose(J[:3] @ t2, 0.0, atol=1e-15)
    np.testing.assert_allclose(J[:3] @ t3, 0.0, atol=1e-15)
    np.testing.assert_allclose(J[5] @ t3, 0.0, atol=1e-15)  # P12 protects task 2 too
    assert g @ t3 < 0  # task 3 lowers d_m
    for w_b, lam, dm in ((0.0, 0.0, d_m), (-0.5, 2.0, d_m), (0.3, 5.0, 3 * d_m)):
        h = task_hierarchy(J, g, dm, v_d, w_b, lam, cfg)
        np.testing.assert_allclose(J[:3] @ h.twist, v_d, atol=1e-15, rtol=1e-12)
    # the needle model itself, moved by the twist, gives the tip the velocity asked
    m = model30.copy()
    m.move_base(base.twist, 0.01)
    p1, _ = m.tip_pose()
    v_meas = R.T @ (p1 - tip) / 0.01
    np.testing.assert_allclose(v_meas, v_d, atol=0.03 * np.linalg.norm(v_d))


def _law_cases(model30):
    """(J, grad, d_m, v_d) the compiled law is checked on: the model's, random ones, a
    rank-deficient Jv, a zero column, a Jv damped below the threshold, a zero gradient."""
    rng = np.random.default_rng(11)
    J, g = jacobian_fast(model30)
    tip, R = model30.tip_pose()
    v_d = desired_velocity(R.T @ (target_for(model30, 0.02, 0.006, 135.0) - tip), 1e-3)
    yield J, g, model30.mean_displacement(), v_d
    for k in range(60):
        J = rng.normal(size=(6, 6)) * rng.choice([1e-3, 0.05, 1.0, 10.0])
        g = rng.normal(size=6) * rng.choice([1e-14, 1e-3, 1.0])
        if k % 4 == 1:
            J[1] = 0.3 * J[0]  # Jv of rank 2
        if k % 4 == 2:
            J[:, 4] = 0.0  # a base axis with no effect
        if k % 4 == 3:
            J[:3] *= 0.02  # every Jv direction damped (< 0.03)
        if k % 10 == 0:
            g = np.zeros(6)  # no displacement to lower
        yield J, g, rng.uniform(0.0, 1e-3), rng.normal(size=3) * 1e-3


def test_compiled_law_equals_the_numpy_reference(model30):
    """kernels.task_hierarchy (what task_hierarchy runs for the Euclidean law) against
    task_hierarchy_reference: every term and both projectors, with and without the roll
    task, every strategy's mask, damping on and off. 1e-12 of each output's scale: both
    take LAPACK's SVDs (equal here bit for bit); only the products' summation order
    differs (BLAS against loops), seen at 5e-14."""
    from needle_controller.control import STRATEGY_MASK

    cfgs = (
        ControllerConfig(),
        ControllerConfig(damping_v=0.0, damping_dm=0.0),
        ControllerConfig(rank_tol=1e-3),
    )
    n = 0
    for J, g, d_m, v_d in _law_cases(model30):
        for cfg in cfgs:
            for mask in (None, STRATEGY_MASK['base'], STRATEGY_MASK['fused']):
                for w_b in (None, 0.3):
                    a = task_hierarchy(J, g, d_m, v_d, w_b, 0.5, cfg, mask)
                    b = task_hierarchy_reference(J, g, d_m, v_d, w_b, 0.5, cfg, mask)
                    for x, y in ((a.twist, b.twist), (a.P1, b.P1), (a.P12, b.P12), *zip(a.terms, b.terms)):
                        np.testing.assert_allclose(x, y, rtol=0, atol=1e-12 * max(np.abs(y).max(), 1e-300))
                    n += 1
    assert n == 61 * 3 * 3 * 2


def test_the_compiled_law_has_one_machine_code_whatever_the_callers_types(model30):
    """Fortran-ordered or float32 arrays, a list, integer settings and masks: the kernel is
    called with one argument signature (another would be compiled, seconds, mid-run)."""
    from needle_controller import kernels
    from needle_controller.control import STRATEGY_MASK

    J, g = jacobian_fast(model30)
    v_d = np.array([1e-4, 0.0, 1e-3])
    ref = task_hierarchy(J, g, 1e-4, v_d, 0.3, 0.5, ControllerConfig())
    for args in (
        (np.asfortranarray(J), g, 1e-4, v_d, 0.3, 0.5),
        (J.astype(np.float32), list(g), 1, [1e-4, 0, 1e-3], 0, 1),
    ):
        task_hierarchy(*args, ControllerConfig(damping_v=0, rank_tol=1e-9))
    task_hierarchy(J, g, 1e-4, v_d, None, 0.5, ControllerConfig(), STRATEGY_MASK['base'])
    assert len(kernels.task_hierarchy.signatures) == 1, kernels.task_hierarchy.signatures
    np.testing.assert_allclose(
        task_hierarchy(np.asfortranarray(J), g, 1e-4, v_d, 0.3, 0.5, ControllerConfig()).twist,
        ref.twist,
        rtol=0,
        atol=0,
    )


def test_law_goes_to_the_reference_where_it_is_not_compiled(model30):
    """A weighted law (length_scale != 1), a zero v_d and a non-finite input are the
    reference's: the same numbers, or the same error."""
    J, g = jacobian_fast(model30)
    v_d = np.array([1e-4, 0.0, 1e-3])
    cfg = ControllerConfig(length_scale=0.05)
    for args, c in (
        ((J, g, 1e-4, v_d, 0.3, 0.5), cfg),
        ((J, g, 1e-4, np.zeros(3), 0.3, 0.5), ControllerConfig()),
    ):
        a, b = task_hierarchy(*args, c), task_hierarchy_reference(*args, c)
        assert np.array_equal(a.twist, b.twist) and np.array_equal(a.P12, b.P12)
    bad = J.copy()
    bad[0, 0] = np.nan
    errors = []
    for law in (task_hierarchy, task_hierarchy_reference):
        try:
            law(bad, g, 1e-4, v_d, 0.3, 0.5, ControllerConfig())
        except np.linalg.LinAlgError as e:
            errors.append(type(e))
        else:
            errors.append(None)
    assert errors[0] is errors[1]


def test_zero_desired_velocity_gives_zero_twist(model30):
    J, g = jacobian_fast(model30)
    h = task_hierarchy(J, g, model30.mean_displacement(), np.zeros(3), 0.5, 0.5, ControllerConfig())
    assert not np.any(h.twist)
    ctrl = HybridController(ControllerConfig(speed=0.0))
    tip, R = model30.tip_pose()
    out = ctrl.step(model30, tip, R, target_for(model30, 0.02, 0.005, 30.0), DT)
    assert not np.any(out.twist) and out.phase == 'hold' and 'zero desired velocity' in out.reason


def test_insertion_twist_inserts_the_tip_and_rolls_without_disturbing_it(model30):
    cfg = ControllerConfig()
    J, _ = jacobian_fast(model30)
    V = insertion_twist(J, 1e-3, 0.5, cfg)
    assert J[2] @ V == pytest.approx(1e-3, rel=1e-12)
    assert J[5] @ V == pytest.approx(0.5, rel=1e-3)
    assert np.linalg.norm(V[3:5]) < 1e-3 * 0.5  # the roll does not tilt the base


# ============================================================================ controller
def test_target_behind_the_tip_stops_and_stays_stopped(model30):
    ctrl = HybridController()
    tip, R = model30.tip_pose()
    out = ctrl.step(model30, tip, R, tip - 1e-3 * R[:, 2] + 1e-3 * R[:, 0], DT)
    assert out.done and not np.any(out.twist) and out.phase == 'done'
    assert 'target plane' in out.reason
    again = ctrl.step(model30, tip, R, target_for(model30, 0.02, 0.0, 0.0), DT)
    assert again.done and not np.any(again.twist)  # latched
    ctrl.reset()
    assert not ctrl.step(model30, tip, R, target_for(model30, 0.02, 0.0, 0.0), DT).done


def test_maximum_depth_stops(model30):
    ctrl = HybridController(ControllerConfig(max_depth=0.025))
    tip, R = model30.tip_pose()
    out = ctrl.step(model30, tip, R, target_for(model30, 0.02, 0.003, 0.0), DT)
    assert out.done and not np.any(out.twist) and 'maximum depth' in out.reason


@pytest.mark.parametrize('strategy', STRATEGIES)
def test_each_strategy_twist_has_its_structure(model30, strategy):
    ctrl = HybridController(ControllerConfig(strategy=strategy))
    tip, R = model30.tip_pose()
    out = ctrl.step(model30, tip, R, target_for(model30, 0.02, 0.006, 135.0), DT)
    v = out.twist
    assert out.reason == '' and np.all(np.isfinite(v))
    assert out.sigma == pytest.approx(math.radians(-135.0), abs=1e-6)
    if strategy == 'none':
        np.testing.assert_array_equal(v, [0, 0, 1e-3, 0, 0, 0])
        assert out.phase == 'insert'
    elif strategy == 'tip':
        assert out.phase == 'dc_rotate' and out.dc == 0.0  # far off-axis: DC = 0, orient
        assert np.all(v[[0, 1, 3, 4]] == 0) and v[5] != 0 and v[2] == 0
        assert np.sign(v[5]) == np.sign(-out.sigma)  # shortest way to sigma = 0
    elif strategy == 'base':
        assert out.phase == 'steer'
        assert v[5] == 0 and np.linalg.norm(v[:2]) > 1e-4
    else:
        assert out.phase == 'steer'
        assert np.all(v != 0)
        assert v[5] == pytest.approx(sliding_mode(out.sigma, 0.5), rel=0.01)


def test_fused_duty_cycle_turns_the_bevel_then_inserts(model30):
    """Target nearly aligned: theta_d = theta_DC / 2 -> DC = 0.5. The rotation phase turns
    the base by +-2 pi - sigma_0 while inserting DC L_DC, and leaves the bevel facing the
    target; the insertion phase then inserts (1 - DC) L_DC without roll."""
    m = model30.copy()
    cfg = ControllerConfig()
    ctrl = HybridController(cfg)
    k_nat = ctrl.natural_curvature(m)
    theta = 0.5 * k_nat * cfg.l_dc
    target = target_for(m, 0.05, 0.05 * math.tan(theta), 100.0)
    tip, R = m.tip_pose()
    z0 = R[:, 2]
    lat0 = (target - tip) - ((target - tip) @ z0) * z0
    lat0 /= np.linalg.norm(lat0)
    first = ctrl.step(m, tip, R, target, DT)
    assert first.phase == 'dc_rotate' and first.dc == pytest.approx(0.5, abs=0.01)
    sigma0 = first.sigma
    cycle = ctrl.cycle
    log = [first]
    roll = {'dc_rotate': 0.0, 'dc_insert': 0.0}
    ins = {'dc_rotate': 0.0, 'dc_insert': 0.0}
    out = first
    while len(log) < 400:
        p0, R0 = m.p_base.copy(), m.R_base.copy()
        twist_apply(m, out.twist, DT)
        roll[out.phase] += log_so3(R0.T @ m.R_base)[2]
        ins[out.phase] += (m.p_base - p0) @ R0[:, 2]
        tip, R = m.tip_pose()
        out = ctrl.step(m, tip, R, target, DT)
        if ctrl.cycle is not cycle:  # the cycle is over
            break
        if log[-1].phase == 'dc_rotate' and out.phase == 'dc_insert':
            # the bevel faces the direction sigma_0 was measured from
            b = m.bevel_direction()
            b = b - (b @ z0) * z0
            assert math.acos(min(1.0, b @ lat0 / np.linalg.norm(b))) < 0.05
        log.append(out)
    phases = [o.phase for o in log]
    assert 'dc_insert' in phases
    # a full turn plus the accumulation angle, in the sense that keeps the accumulated
    # roll smallest (turns alternate so the wrist stays within its range)
    turn = min(2 * math.pi - sigma0, -2 * math.pi - sigma0, key=abs)
    assert roll['dc_rotate'] == pytest.approx(turn, abs=0.01)
    assert ins['dc_rotate'] == pytest.approx(first.dc * cfg.l_dc, rel=0.02)
    assert ins['dc_insert'] == pytest.approx((1 - first.dc) * cfg.l_dc, rel=0.02)
    assert abs(roll['dc_insert']) < 1e-6


def test_tip_strategy_orients_the_bevel_before_inserting(model30):
    m = model30.copy()
    ctrl = HybridController(ControllerConfig(strategy='tip'))
    target = target_for(m, 0.04, 0.01, 135.0)
    tip, R = m.tip_pose()
    out = ctrl.step(m, tip, R, target, DT)
    while out.phase == 'dc_rotate':
        assert out.twist[2] == 0.0  # DC = 0: no insertion while turning
        twist_apply(m, out.twist, DT)
        tip, R = m.tip_pose()
        out = ctrl.step(m, tip, R, target, DT)
    assert out.phase == 'dc_insert' and out.twist[5] == 0.0
    lateral = m.R_tip.T @ (target - tip)
    bevel_tip = m.R_tip.T @ m.bevel_direction()
    cosang = (lateral[:2] @ bevel_tip[:2]) / np.linalg.norm(lateral[:2]) / np.linalg.norm(bevel_tip[:2])
    assert cosang > math.cos(0.05)  # bevel towards the target


def test_set_config_guards_the_strategy_too(model30):
    ctrl = HybridController(ControllerConfig(strategy='none'))
    tip, R = model30.tip_pose()
    ctrl.step(model30, tip, R, target_for(model30, 0.02, 0.0, 0.0), DT)
    assert 'refused' in ctrl.set_config(ControllerConfig(strategy='tip'))
    assert ctrl.set_config(ControllerConfig(strategy='none', speed=5e-4)) == ''
    assert ctrl.config.speed == 5e-4


def test_strategy_change_refused_while_inserting(model30):
    ctrl = HybridController(ControllerConfig(strategy='none'))
    tip, R = model30.tip_pose()
    ctrl.step(model30, tip, R, target_for(model30, 0.02, 0.0, 0.0), DT)
    assert ctrl.inserting
    why = ctrl.set_strategy('fused')
    assert 'refused' in why and ctrl.config.strategy == 'none'
    ctrl.step(model30, np.full(3, np.nan), R, target_for(model30, 0.02, 0.0, 0.0), DT)  # hold
    assert not ctrl.inserting and ctrl.set_strategy('fused') == ''
    assert ctrl.config.strategy == 'fused'
    assert 'strategy' in ctrl.set_strategy('sideways')


# ---------------------------------------------------------------------------- safety
class _Broken:
    """A model whose state cannot be read (as if the solve had failed)."""

    needle = Needle()
    k_t = 2e4
    inserted = 0.02

    def mean_displacement(self):
        raise ConvergenceError(60, 1e-3, 1e-6)


def _bad_jacobian(J):
    return lambda model: (J, np.zeros(6))


@pytest.mark.parametrize(
    'case, reason',
    [
        ('nan_tip', 'non-finite input: tip position'),
        ('inf_rotation', 'non-finite input: tip rotation'),
        ('not_rotation', 'not a rotation matrix'),
        ('nan_target', 'non-finite input: target'),
        ('bad_dt', 'dt'),
        ('model_raised', 'model error: ConvergenceError'),
        ('jacobian_raised', 'model error: ConvergenceError'),
        ('singular', 'jacobian near singular: condition number'),
        ('no_insertion', 'jacobian near singular: insertion'),
        ('no_roll', 'jacobian near singular: base roll'),
        ('nan_jacobian', 'jacobian not finite'),
        ('too_fast', 'twist above limit: |v|'),
        ('too_fast_rotation', 'twist above limit: |w|'),
    ],
)
def test_safety_gives_zero_twist_with_the_reason(model30, case, reason):
    tip, R = model30.tip_pose()
    target = target_for(model30, 0.02, 0.006, 135.0)
    model, dt, cfg, jac = model30, DT, ControllerConfig(), None
    J0, _ = jacobian_fast(model30)
    if case == 'nan_tip':
        tip = tip.copy()
        tip[1] = np.nan
    elif case == 'inf_rotation':
        R = R.copy()
        R[0, 0] = np.inf
    elif case == 'not_rotation':
        R = 1.1 * R
    elif case == 'nan_target':
        target = np.array([0.0, np.nan, 0.1])
    elif case == 'bad_dt':
        dt = float('nan')
    elif case == 'model_raised':
        model = _Broken()
    elif case == 'jacobian_raised':

        def jac(m):
            raise ConvergenceError(60, 1e-3, 1e-6)
    elif case == 'singular':
        J = J0.copy()
        J[:, 4] = 0.0
        jac = _bad_jacobian(J)
    elif case == 'no_insertion':
        J = J0.copy()
        J[2, 2] = 0.1
        jac = _bad_jacobian(J)
    elif case == 'no_roll':
        J = J0.copy()
        J[5, 5] = 0.2
        jac = _bad_jacobian(J)
    elif case == 'nan_jacobian':
        J = J0.copy()
        J[3, 3] = np.nan
        jac = _bad_jacobian(J)
    elif case == 'too_fast':
        cfg = ControllerConfig(max_linear=1e-4)
    elif case == 'too_fast_rotation':
        cfg = ControllerConfig(max_angular=0.1)
    ctrl = HybridController(cfg, jacobian=jac)
    out = ctrl.step(model, tip, R, target, dt)
    assert out.phase == 'hold' and not out.done
    assert not np.any(out.twist)
    assert reason in out.reason


def test_config_errors_name_the_field_and_its_range():
    with pytest.raises(ConfigError, match=r'l_dc = -1 .*0.0001 <= l_dc <= 0.05 m'):
        ControllerConfig(l_dc=-1)
    with pytest.raises(ConfigError, match=r'omega_z_max = nan'):
        ControllerConfig(omega_z_max=float('nan'))
    with pytest.raises(ConfigError, match=r"strategy = 'fast'.*none, tip, base, fused"):
        ControllerConfig(strategy='fast')
    with pytest.raises(ConfigError, match=r'insertion_speed = 0 .*0 < insertion_speed'):
        ControllerConfig(insertion_speed=0)
    with pytest.raises(ConfigError, match='unknown controller setting'):
        ControllerConfig.from_dict({'gain': 1.0})
    with pytest.raises(ConfigError, match='speed'):
        ControllerConfig.from_dict({'speed': 'fast'})
    assert ControllerConfig.from_dict({'strategy': 'tip', 'l_dc': 0.005}).l_dc == 0.005


def test_natural_curvature_from_the_model_matches_its_path():
    """K_nat from the formula (model K_T, mean cut offset) against the curvature of the
    tip path of the same model pushed straight (parabola fitted over 10-40 mm)."""
    path = []
    for D, tip, m in insert_straight(2e4, 0.04, step=2e-4):
        if D >= 0.01:
            path.append(tip.copy())
    path = np.array(path)
    c = np.polyfit(path[:, 2], path[:, 1], 2)
    k_path = abs(2 * c[0])
    k = HybridController().natural_curvature(m)
    assert k == pytest.approx(k_path, rel=0.1)
    assert HybridController(ControllerConfig(k_nat=3.0)).natural_curvature(m) == 3.0


# ============================================================================ model state
def test_model_rebuilt_from_the_published_state_matches_the_model(model30):
    m = model30
    tip, _ = m.tip_pose()
    r = ModelBuilder(spacing=m.spacing).build(m.rest, m.normals, m.k_t, m.p_base, m.R_base, tip)
    assert r.n_springs == m.n_springs
    assert r.inserted == pytest.approx(m.inserted, abs=1e-8)
    assert np.linalg.norm(r.tip_position() - tip) < 0.1e-3  # bevel load not sent
    J0, _ = jacobian_fast(m)
    J1, _ = jacobian_fast(r)
    np.testing.assert_allclose(J1, J0, atol=0.01 * np.abs(J0).max())
    assert r.mean_displacement() == pytest.approx(m.mean_displacement(), rel=0.1)


def test_rebuild_without_the_straight_solve_is_the_same_model(model30):
    """The builder's model skips the constructor's straight-needle solve
    (``straight=False``): its solve starts from the springs, so the model is the one
    built with that solve, bit for bit (springs placed, and none: the approach)."""
    m = model30
    tip, _ = m.tip_pose()
    b = ModelBuilder(spacing=m.spacing)
    z = m.R_base[:, 2]
    for rest, normals, tp in (
        (m.rest, m.normals, tip),
        (np.zeros((0, 3)), np.zeros((0, 3)), m.p_base + m.needle.length * z),
    ):
        r = b.build(rest, normals, m.k_t, m.p_base, m.R_base, tp)
        n = rest.shape[0]
        entry = (
            rest[0] - 0.5 * m.spacing * normals[0] / np.linalg.norm(normals[0])
            if n
            else r.tissue.surface_point
        )
        ref = VirtualSpringsModel(
            b.needle,
            Tissue(m.k_t, entry, normals[0] if n else z),
            spacing=m.spacing,
            tol=b.tol,
            max_iter=b.max_iter,
        )
        ref.set_base_pose(m.p_base, m.R_base)
        if n:
            ref.set_springs(rest, (np.arange(n) + 0.5) * m.spacing, r.inserted, entry_point=entry)
        ref.solve()
        for k in ('coef', 'R_tip', 'seglen', 'normals', 'rest', 'p_base', 'R_base'):
            assert np.array_equal(getattr(r, k), getattr(ref, k)), k
        assert r.inserted == ref.inserted and r.last_info == ref.last_info


def test_tip_frame_takes_the_tracked_axis_and_keeps_the_model_bevel_roll(model30):
    """The tracker's tip orientation is a bare tangent; the bevel roll comes from the model."""
    R_model = model30.R_tip @ rot_axis('z', 0.7)  # a rolled bevel
    axis = R_model @ np.array([0.02, -0.01, 1.0])
    axis /= np.linalg.norm(axis)
    R = tip_frame(R_model, axis)
    np.testing.assert_allclose(R[:, 2], axis, atol=1e-12)
    np.testing.assert_allclose(R.T @ R, np.eye(3), atol=1e-12)
    assert np.linalg.norm(log_so3(R_model.T @ R)) == pytest.approx(math.acos(axis @ R_model[:, 2]))
    assert log_so3(R_model.T @ R)[2] == pytest.approx(0.0, abs=1e-12)  # no roll added
    np.testing.assert_array_equal(tip_frame(R_model, np.zeros(3)), R_model)


def test_model_state_errors():
    b = ModelBuilder()
    z = np.zeros(3)
    with pytest.raises(ModelStateError, match='2 rest points but 1 normals'):
        b.build(np.zeros((2, 3)), np.ones((1, 3)), 1e4, z, np.eye(3), z)
    with pytest.raises(ModelStateError, match='NaN'):
        b.build(np.full((1, 3), np.nan), np.ones((1, 3)), 1e4, z, np.eye(3), z)
    for k_t in (-1.0, 0.0, float('nan'), 2e10):
        with pytest.raises(ModelStateError, match='K_T'):
            b.build(np.zeros((0, 3)), np.zeros((0, 3)), k_t, z, np.eye(3), z)
    with pytest.raises(ModelStateError, match='do not fit'):
        b.build(np.zeros((60, 3)), np.ones((60, 3)), 1e4, z, np.eye(3), z)
    with pytest.raises(ModelStateError, match='spacing'):
        ModelBuilder(spacing=0.0)
    free = b.build(np.zeros((0, 3)), np.zeros((0, 3)), 1e4, z, np.eye(3), z)  # in air
    np.testing.assert_allclose(free.tip_position(), [0, 0, free.needle.length], atol=1e-12)


# ============================================================================ closed loop
def closed_loop(strategy, lateral=0.01, depth=0.04, angle_deg=135.0, pre=0.003, seed=1, t_max=150.0):
    """Plant: 0.5 mm springs, K_T 2e4, driven by the commanded twist (sub-stepped). The
    controller: its own 2.5 mm model at the true K_T, moved to the plant's base pose;
    tracked tip = true tip + 0.1 mm noise. Target ``lateral`` off the initial axis at
    ``angle_deg`` from the bevel, ``depth`` below the surface. Returns (lateral error,
    axial error, distance) of the true tip at the stop (m) and the last output."""
    needle = Needle()
    L = needle.length
    tissue = Tissue(2e4, np.array([0.0, 0.0, L]), np.array([0.0, 0.0, 1.0]))
    truth = VirtualSpringsModel(needle, tissue, spacing=0.5e-3)
    model = VirtualSpringsModel(needle, tissue, spacing=2.5e-3)
    for k in range(1, 31):  # "first inserted a few millimetres"
        for m in (truth, model):
            m.update(np.array([0.0, 0.0, pre * k / 30]), np.eye(3))
    a = math.radians(angle_deg)
    target = np.array([lateral * math.sin(a), -lateral * math.cos(a), L + depth])
    ctrl = HybridController(ControllerConfig(strategy=strategy))
    rng = np.random.default_rng(seed)
    t = 0.0
    while True:
        tip, R = truth.tip_pose()
        out = ctrl.step(model, tip + rng.normal(0.0, 1e-4, 3), R, target, DT)
        assert out.phase != 'hold', out.reason
        if out.done or t > t_max:
            break
        twist_apply(truth, out.twist, DT)
        model.update(truth.p_base, truth.R_base)
        t += DT
    tip, R = truth.tip_pose()
    rel = R.T @ (target - tip)
    return math.hypot(rel[0], rel[1]), rel[2], float(np.linalg.norm(target - tip)), out


def test_closed_loop_fused_reaches_a_shifted_target_and_a_plain_insertion_misses():
    """The paper's shifted-target experiment, scaled: 1 cm lateral, 40 mm deep, 135 deg
    from the bevel. Fused control: within 1 mm; straight insertion: misses by > 2 mm."""
    lat, ax, dist, out = closed_loop('fused')
    assert out.done and 'target plane' in out.reason
    assert lat < 1e-3 and dist < 1.5e-3
    lat_none, _, _, out_none = closed_loop('none')
    assert out_none.done
    assert lat_none > 2e-3


def test_shipped_parameter_file_is_the_validated_defaults():
    import pathlib

    import yaml

    path = pathlib.Path(__file__).resolve().parents[1] / 'config' / 'controller.yaml'
    params = yaml.safe_load(path.read_text())['needle_controller']['ros__parameters']
    defaults = ControllerConfig()
    shared = {k: v for k, v in params.items() if hasattr(defaults, k)}
    assert len(shared) >= 15
    assert ControllerConfig.from_dict(shared) == defaults


def test_duty_cycle_turns_alternate_so_the_roll_stays_bounded(model30):
    """Cycle after cycle on a nearly aligned target, the accumulated base roll stays
    within about one turn (the Viper's J6 allows +-360 deg)."""
    m = model30.copy()
    ctrl = HybridController(ControllerConfig())
    theta = 0.5 * ctrl.natural_curvature(m) * ControllerConfig().l_dc
    target = target_for(m, 0.05, 0.05 * math.tan(theta), 100.0)
    total, worst, cycles, cycle = 0.0, 0.0, 0, None
    out = None
    for _ in range(3000):
        tip, R = m.tip_pose()
        out = ctrl.step(m, tip, R, target, DT)
        if ctrl.cycle is not None and ctrl.cycle is not cycle:
            cycles += 1
            cycle = ctrl.cycle
        if out.done or cycles > 4:
            break
        R0 = m.R_base.copy()
        twist_apply(m, out.twist, DT)
        total += log_so3(R0.T @ m.R_base)[2]
        worst = max(worst, abs(total))
    assert cycles >= 3
    assert worst <= 2 * math.pi + 0.5


@pytest.mark.parametrize(
    'q6_deg, sigma_deg, dc_kept',
    [(-66.0, 10.0, False), (-150.0, 10.0, True), (100.0, -20.0, True), (40.0, -30.0, False)],
)
def test_a_duty_cycle_turn_ends_at_least_the_turn_margin_inside_the_wrist_range(q6_deg, sigma_deg, dc_kept):
    """A full turn (DC > 0) goes the sense that ends nearer J6 = 0; when even that one
    ends within the turn margin (90 deg) of a J6 limit the cycle runs bevel-only (DC = 0).
    The first case is the short scene off axis: J6 -66 deg, a turn of +350 deg would end
    at 284 deg, 76 deg from +360 deg, outside the steer roll's 60 deg margin but inside the
    turn margin, so the cycle turns the bevel alone by -10 deg. Every accepted turn ends
    with the bevel at sigma = 0 (angle = -sigma mod 2 pi)."""
    from needle_controller.control import WRIST_MARGIN, WRIST_TURN_MARGIN, _Cycle, wrist_guard

    assert WRIST_TURN_MARGIN > WRIST_MARGIN  # the hysteresis
    lim = math.radians(360.0)
    ctrl = HybridController(ControllerConfig())
    sigma = math.radians(sigma_deg)
    ctrl._new_cycle = lambda s, th, k: _Cycle(
        dc=0.5, angle=2 * math.pi - s, rot_speed=0.5, rot_ins_speed=1e-3, ins_length=1e-3
    )
    q6 = math.radians(q6_deg)
    wrist_guard(ctrl, lambda: q6, -lim, lim)
    c = ctrl._new_cycle(sigma, 0.1, 3.0)
    end = q6 + c.angle
    assert min(end + lim, lim - end) >= WRIST_TURN_MARGIN - 1e-9
    assert math.remainder(c.angle + sigma, 2 * math.pi) == pytest.approx(0.0, abs=1e-9)
    if dc_kept:
        assert c.dc > 0.0 and abs(abs(c.angle) - 2 * math.pi) < math.pi
    else:
        assert (
            c.dc == 0.0
            and c.angle == pytest.approx(-sigma)
            and c.ins_length == pytest.approx(ctrl.config.l_dc)
        )


class _SteerOnly:
    """A controller stand-in in the steer phase: the roll of eq. 15 (sliding mode, the
    short way to sigma = 0) and a constant insertion; the bevel error follows the roll."""

    def __init__(self, sigma0):
        from needle_controller.control import ControllerConfig

        self.config = ControllerConfig()
        self.sigma = sigma0

    def _new_cycle(self, sigma, theta_d, k_nat):
        raise AssertionError('no duty cycle in this test')

    def step(self, model, tip_p, tip_R, target, dt):
        from needle_controller.control import ControlOutput

        w = -self.config.omega_z_max * float(np.clip(self.sigma / 0.05, -1.0, 1.0))
        return ControlOutput(twist=np.array([0, 0, 1e-3, 0, 0, w]), phase='steer', sigma=self.sigma)


@pytest.mark.parametrize('sign', [1.0, -1.0], ids=['j6-with-the-roll', 'j6-against-the-roll'])
@pytest.mark.parametrize('q6_deg, sigma_deg', [(-340.0, 30.0), (345.0, -40.0), (-300.0, 80.0)])
def test_the_steer_roll_near_a_wrist_limit_turns_the_long_way_round(q6_deg, sigma_deg, sign):
    """The steer phase rolls the short way to sigma = 0; with J6 near a limit that way
    runs into it (make cell: the driver holds, the insertion stops). The
    guard turns the other way round in place instead: J6 stays inside its range by the
    margin, the bevel comes back to sigma = 0 (the same orientation, 2 pi away), the
    insertion is zero meanwhile, and steering resumes after. With J6 turning against the
    base roll (``sign`` -1: the guard's assumed sense wrong) the unwind reverses once J6
    has moved 10 deg the wrong way, and still never reaches the limit."""
    from needle_controller.control import WRIST_MARGIN, wrist_guard

    lim = math.radians(360.0)
    ctrl = _SteerOnly(math.radians(sigma_deg))
    q6 = [math.radians(q6_deg)]
    wrist_guard(ctrl, lambda: q6[0], -lim, lim)
    dt, phases, lowest_room = 0.02, [], math.inf
    for _ in range(3000):
        out = ctrl.step(None, None, None, None, dt)
        phases.append(out.phase)
        if out.phase == 'wrist_unwind':
            assert out.twist[2] == 0.0 and out.reason
        roll = out.twist[5] * dt
        q6[0] += sign * roll
        ctrl.sigma = (ctrl.sigma + roll + math.pi) % (2 * math.pi) - math.pi
        lowest_room = min(lowest_room, lim - abs(q6[0]))
        if out.phase == 'steer' and 'wrist_unwind' in phases and abs(ctrl.sigma) < 1e-3:
            break
    assert ctrl.wrist_unwinds == 1 and 'wrist_unwind' in phases
    assert ctrl.wrist_unwind_reversals == (0 if sign > 0 else 1)
    assert phases[-1] == 'steer' and abs(ctrl.sigma) < 1e-3
    assert lowest_room > 0.0  # never on the limit
    if sign > 0:
        assert abs(q6[0]) < lim - WRIST_MARGIN + math.radians(1.0)  # ended well inside
