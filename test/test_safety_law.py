"""The tissue-safety constraints of the steering law (needle_controller.control):
the least-distance solver against an independent optimiser, the constraint rows against
finite differences of the model, and the controller keeping its bounds.

- ``least_distance`` / ``admissible_twist``: feasible, and optimal (scipy's SLSQP on the
  same quadratic program, from another method, agrees), and the hierarchy's twist is kept
  whenever it is admissible;
- ``needle_model.jacobian.spring_point_rates`` (the spring points' rates the fast Jacobian
  leaves) against full re-solves (``jacobian_fd``); the surface-stretch and lateral
  distance rates against finite differences of moved models;
- ``HybridController``: every steering twist meets the bounds (lateral base speed, the
  model's surface stretch barrier); no admissible motion holds, then ends the run as
  ``safety bound`` (sim_phantom.outcome, exit 14); the settings are validated.
"""

import math

import numpy as np
import pytest
from scipy.optimize import minimize

from needle_controller.control import (
    LATERAL_MARGIN,
    LATERAL_SIDES,
    STRATEGY_MASK,
    ConfigError,
    ControllerConfig,
    HybridController,
    SafetyState,
    admissible_twist,
    lateral_rate,
    least_distance,
    measured_surface_elongation,
    safety_constraints,
    safety_state,
)
from needle_model.frames import exp_so3
from needle_model.jacobian import jacobian_fast, jacobian_fd, spring_point_rates
from needle_model.model import Tissue, VirtualSpringsModel
from needle_model.needle import Needle


def bent_model(depth=0.03, k_t=2e4, swing=3e-4, spacing=2.5e-3):
    """A needle inserted ``depth`` with the base drifting sideways as it goes, so its
    springs are stretched (none of the numbers is special)."""
    needle = Needle()
    L = needle.length
    m = VirtualSpringsModel(
        needle, Tissue(k_t, np.array([0.0, 0.0, L]), np.array([0.0, 0.0, 1.0])), spacing=spacing
    )
    n = int(round(depth / 1e-3))
    for k in range(n + 1):
        m.update(
            np.array([swing * k / n, -0.5 * swing * k / n, 1e-3 * k]),
            exp_so3(np.array([0.0, 0.002 * k / n, 0.0])),
        )
    return m


# ============================================================================ the solver
def _slsqp(G, h, P=None, x0=None):
    n = G.shape[1]
    P = np.eye(n) if P is None else P / np.abs(P).max()  # (the cost's scale is SLSQP's problem)
    nr = np.linalg.norm(G, axis=1)
    G, h = G / nr[:, None], h / nr
    res = minimize(
        lambda z: float(z @ P @ z),
        np.zeros(n) if x0 is None else x0,
        jac=lambda z: 2 * P @ z,
        constraints=[{'type': 'ineq', 'fun': lambda z: h - G @ z, 'jac': lambda z: -G}],
        method='SLSQP',
        options={'ftol': 1e-14, 'maxiter': 500},
    )
    return res


@pytest.mark.parametrize('seed', range(8))
def test_least_distance_is_the_nearest_feasible_point(seed):
    rng = np.random.default_rng(seed)
    n, m = 6, 12
    G = rng.normal(size=(m, n))
    x0 = rng.normal(size=n)  # feasible by construction; the origin (mostly) not
    h = G @ x0 + rng.uniform(0.0, 0.5, m)
    assert np.any(h < 0)
    z = least_distance(G, h)
    ref = _slsqp(G, h, x0=x0)
    assert ref.success
    assert z is not None
    assert np.all(G @ z <= h + 1e-9)
    assert np.linalg.norm(z) == pytest.approx(np.linalg.norm(ref.x), rel=1e-6, abs=1e-9)
    np.testing.assert_allclose(z, ref.x, atol=1e-6)


def test_least_distance_keeps_the_origin_and_reports_infeasible():
    G = np.array([[1.0, 0.0], [0.0, 1.0]])
    np.testing.assert_array_equal(least_distance(G, np.array([0.1, 0.2])), [0.0, 0.0])
    # x <= -1 and -x <= -1 (x >= 1): no point
    assert least_distance(np.array([[1.0, 0.0], [-1.0, 0.0]]), np.array([-1.0, -1.0])) is None
    # a zero row with a negative bound: no point either
    assert least_distance(np.array([[0.0, 0.0]]), np.array([-1.0])) is None
    # rows of very different scale (m/s against rad/s) give the same answer as unit rows
    Gs = np.array([[1e-3, 0.0], [0.0, 5.0]])
    np.testing.assert_allclose(least_distance(Gs, np.array([-1e-3, 5.0])), [-1.0, 0.0], atol=1e-9)


@pytest.mark.parametrize('seed', range(6))
def test_admissible_twist_minimises_the_tip_motion_given_up(seed):
    """Against SLSQP on the same program: min |W J (V - V_h)|^2 s.t. G V <= h."""
    rng = np.random.default_rng(100 + seed)
    cfg = ControllerConfig()
    J = np.eye(6) + 0.3 * rng.normal(size=(6, 6))
    V_h = np.concatenate([rng.normal(size=3) * 1e-2, rng.normal(size=3) * 0.05])
    G, h, names = safety_constraints(
        SafetyState(
            surface_stretch=1.5e-3,
            surface_rate=rng.normal(size=6) * 0.1,
            d_m=0.5e-3,
            d_m_rate=rng.normal(size=6) * 0.05,
        ),
        cfg,
    )
    adm = admissible_twist(V_h, J, G, h, names, cfg, np.ones(6, bool))
    assert adm.ok
    assert np.all(G @ adm.twist <= h + 1e-12)
    from needle_controller.control import AXIS_LEVER

    w = np.array([1 / cfg.speed] * 3 + [AXIS_LEVER / cfg.speed] * 2 + [1 / cfg.omega_z_max])
    A = w[:, None] * J
    P = A.T @ A
    ref = _slsqp(G, h - G @ V_h, P, x0=-V_h)  # from V = 0, which is admissible here
    assert ref.success
    d = adm.twist - V_h
    dr = ref.x
    assert np.all(G @ (V_h + dr) <= h + 1e-9)
    assert float(d @ P @ d) <= float(dr @ P @ dr) * (1 + 1e-6) + 1e-18
    assert adm.active  # V_h was outside: it sits on at least one constraint


def test_an_admissible_twist_is_kept_and_masked_components_stay_zero():
    cfg = ControllerConfig()
    J = np.eye(6)
    G, h, names = safety_constraints(SafetyState(), cfg)
    V = np.array([1e-3, -2e-3, 1e-3, 0.01, 0.0, 0.3])
    adm = admissible_twist(V, J, G, h, names, cfg, np.ones(6, bool))
    np.testing.assert_array_equal(adm.twist, V)
    assert adm.active == ()
    # base strategy: no roll; a lateral speed of 20 mm/s is cut to the bound without a roll
    mask = STRATEGY_MASK['base']
    V = np.array([0.02, 0.0, 1e-3, 0.0, 0.0, 0.0])
    adm = admissible_twist(V, J, G, h, names, cfg, mask)
    assert adm.twist[5] == 0.0
    assert math.hypot(*adm.twist[:2]) <= cfg.max_lateral_speed * (1 + 1e-12)
    assert adm.active == ('lateral base speed',)


def test_the_lateral_polygon_bounds_the_speed_in_every_direction():
    cfg = ControllerConfig(max_lateral_speed=4e-3)
    G, h, _ = safety_constraints(SafetyState(), cfg)
    assert G.shape == (LATERAL_SIDES, 6)
    for a in np.linspace(0, 2 * math.pi, 97):
        V = np.array([math.cos(a), math.sin(a), 0, 0, 0, 0]) * 0.05
        adm = admissible_twist(V, np.eye(6), G, h, ['lateral base speed'] * len(h), cfg, np.ones(6, bool))
        speed = math.hypot(*adm.twist[:2])
        assert speed <= LATERAL_MARGIN * 4e-3 * (1 + 1e-9)  # (the vertices: to rounding of the solve)
        assert speed >= LATERAL_MARGIN * 4e-3 * math.cos(math.pi / LATERAL_SIDES) * (1 - 1e-9)
    # off: no rows
    assert safety_constraints(SafetyState(), cfg.with_changes(max_lateral_speed=0.0))[0].shape[0] == 0


# ============================================================================ the rows
def test_spring_point_rates_agree_with_full_re_solves():
    m = bent_model()
    jacobian_fast(m)
    fast = spring_point_rates(m).copy()
    jacobian_fd(m)
    fd = spring_point_rates(m).copy()
    assert fast.shape == (6, m.n_springs, 3)
    for col in range(6):
        scale = np.abs(fd[col]).max()
        # insertion: one-sided differences in fd; roll: its rates are 1e-4 of the others'
        # (a roll about a nearly straight axis), which fd's 1e-6 steps resolve to ~1e-3
        tol = 2e-3 if col in (2, 5) else 1e-5
        assert np.abs(fast[col] - fd[col]).max() <= tol * scale, col


def test_spring_point_rates_need_a_jacobian():
    m = bent_model(depth=0.01)
    with pytest.raises(ValueError, match='Jacobian'):
        spring_point_rates(m)


def surface_estimate(model):
    """The stretch at the surface, extrapolated by hand from the two shallowest springs
    (depths h/2 and 3h/2) to depth 0."""
    e0, e1 = model.elongations()[:2]
    return float(np.linalg.norm(e0 + (e0 - e1) * 0.5))


def _moved(model, twist, eps):
    mm = model.copy()
    mm.tol = 1e-12
    tw = np.asarray(twist, float) * eps
    mm.set_base_pose(mm.p_base + mm.R_base @ tw[:3], mm.R_base @ exp_so3(tw[3:]))
    mm.solve()
    return mm


@pytest.mark.parametrize('col', [0, 1, 3, 4])
def test_surface_stretch_rate_is_the_derivative_of_the_stretch(col):
    m = bent_model()
    m.tol = 1e-12
    m.solve()
    J, g = jacobian_fast(m)
    st = safety_state(m, g)
    assert st.surface_stretch == pytest.approx(surface_estimate(m))
    assert st.surface_stretch > 1e-5
    e = np.zeros(6)
    e[col] = 1.0
    eps = 1e-6
    sp = surface_estimate(_moved(m, e, eps))
    sm = surface_estimate(_moved(m, e, -eps))
    fd = (sp - sm) / (2 * eps)
    assert st.surface_rate[col] == pytest.approx(fd, rel=1e-3, abs=1e-6 * np.abs(st.surface_rate).max())
    np.testing.assert_array_equal(st.d_m_rate, g)


def test_lateral_rate_is_the_derivative_of_the_axis_distance():
    m = bent_model()
    m.tol = 1e-12
    m.solve()
    J, _ = jacobian_fast(m)
    tip, R = m.tip_pose()
    target = tip + R @ np.array([0.004, -0.003, 0.04])

    def lateral(model):
        p, Rt = model.tip_pose()
        q = Rt.T @ (target - p)
        return math.hypot(q[0], q[1])

    rate = lateral_rate(R.T @ (target - tip), J)
    for col in (0, 1, 3, 4, 5):
        e = np.zeros(6)
        e[col] = 1.0
        eps = 1e-6
        fd = (lateral(_moved(m, e, eps)) - lateral(_moved(m, e, -eps))) / (2 * eps)
        assert rate[col] == pytest.approx(fd, rel=2e-3, abs=1e-6 * np.abs(rate).max()), col
    assert lateral_rate(np.array([0.0, 0.0, 0.04]), J) is None  # on the axis


# ============================================================================ the controller
def _steer_inputs(depth=0.03):
    m = bent_model(depth)
    tip, R = m.tip_pose()
    target = tip + R @ np.array([0.008, 0.004, 0.04])
    return m, tip, R, target


def test_steering_twists_meet_the_bounds():
    m, tip, R, target = _steer_inputs()
    for cfg in (
        ControllerConfig(),
        ControllerConfig(max_lateral_speed=1e-3, speed=5e-3),
        ControllerConfig(strategy='base', max_lateral_speed=5e-4),
    ):
        ctrl = HybridController(cfg)
        out = ctrl.step(m, tip, R, target, 0.1)
        assert out.phase in ('steer', 'dc_rotate', 'dc_insert'), out.reason
        assert math.hypot(*out.twist[:2]) <= cfg.max_lateral_speed * (1 + 1e-9)
        J, g = jacobian_fast(m)
        st = safety_state(m, g)
        assert out.surface_stretch == pytest.approx(st.surface_stretch)
        # the barrier: d(stretch)/dt <= gain (bound - stretch)
        assert (
            st.surface_rate @ out.twist
            <= cfg.safety_gain * (cfg.max_surface_stretch - st.surface_stretch) + 1e-12
        )
        assert st.d_m_rate @ out.twist <= cfg.safety_gain * (cfg.max_d_m - st.d_m) + 1e-12


def test_no_admissible_motion_holds_then_ends_as_safety_bound():
    from sim_phantom.outcome import classify

    m, tip, R, target = _steer_inputs()
    J, g = jacobian_fast(m)
    st = safety_state(m, g)
    # both stretches past their bounds, and a d_m gradient (a stand-in Jacobian's) that
    # is minus the surface stretch's rate: what shrinks one grows the other, so no base
    # motion shrinks both
    cfg = ControllerConfig(
        max_surface_stretch=st.surface_stretch * 0.5, max_d_m=st.d_m * 0.5, safety_timeout=0.25
    )
    ctrl = HybridController(cfg, jacobian=lambda model: (J, -st.surface_rate))
    outs = [ctrl.step(m, tip, R, target, 0.1) for _ in range(4)]
    assert [o.phase for o in outs[:2]] == ['hold', 'hold']
    assert outs[0].reason.startswith('safety hold: no admissible motion')
    assert not np.any(outs[0].twist)
    assert outs[2].done and outs[2].reason.startswith('safety bound: ')
    assert outs[3].done and not np.any(outs[3].twist)  # latched
    oc = classify(outs[2].reason, 0.3, 0.0)
    assert oc.name == 'safety bound' and oc.exit_code == 14


def test_safety_settings_are_validated_and_zero_turns_a_bound_off():
    for key in ('max_surface_stretch', 'max_d_m', 'max_lateral_speed', 'max_swing'):
        with pytest.raises(ConfigError, match=key):
            ControllerConfig(**{key: -1e-3})
        with pytest.raises(ConfigError, match=key):
            ControllerConfig(**{key: float('nan')})
    for key in ('safety_gain', 'safety_timeout'):
        with pytest.raises(ConfigError, match=key):
            ControllerConfig(**{key: 0.0})
    off = ControllerConfig(
        max_surface_stretch=0.0,
        max_d_m=0.0,
        max_lateral_speed=0.0,
        max_swing=0.0,
        max_tilt=0.0,
        min_progress=0.0,
    )
    st = SafetyState(surface_stretch=5e-3, surface_rate=np.ones(6), d_m=5e-3, d_m_rate=np.ones(6))
    assert safety_constraints(st, off)[0].shape == (0, 6)
    # with the bounds off the controller gives the hierarchy's twist itself
    m, tip, R, target = _steer_inputs()
    a = HybridController(off).step(m, tip, R, target, 0.1)
    assert a.constrained == ''


def test_the_swing_bound_keeps_the_axis_from_turning_away():
    """The lateral distance may grow at most max_swing beyond its value at the run's
    first step: the rate row holds it (first order)."""
    m, tip, R, target = _steer_inputs()
    cfg = ControllerConfig(max_swing=1e-4, max_surface_stretch=0.0, max_d_m=0.0, max_lateral_speed=0.0)
    ctrl = HybridController(cfg)
    out = ctrl.step(m, tip, R, target, 0.1)
    assert ctrl.lateral_ref == pytest.approx(out.lateral_error)
    J, _ = jacobian_fast(m)
    rate = lateral_rate(R.T @ (target - tip), J)
    assert rate @ out.twist <= cfg.safety_gain * cfg.max_swing + 1e-12
    ctrl.reset()
    assert ctrl.lateral_ref is None


def test_the_swing_reference_is_the_runs_first_step_not_the_steering_start():
    """The straight pre-insertion may curve the tip axis away from the target (a target on
    the axis: the bevel cannot be turned to it); the swing bound counts that curve, so the
    lateral distance's growth over the whole run stays within max_swing (first order)."""
    cfg = ControllerConfig(max_surface_stretch=0.0, max_d_m=0.0, max_lateral_speed=0.0)
    shallow = bent_model(depth=0.5 * cfg.pre_insert, swing=0.0)
    tip0, R0 = shallow.tip_pose()
    target = tip0 + R0 @ np.array([0.0, 0.0, 0.06])  # on the axis: lateral 0 at the start
    ctrl = HybridController(cfg)
    first = ctrl.step(shallow, tip0, R0, target, 0.1)
    assert first.phase == 'pre_insert'
    assert ctrl.lateral_ref == pytest.approx(first.lateral_error, abs=1e-12)
    deep = bent_model(depth=0.03)  # the axis has swung: the lateral distance grew
    tip, R = deep.tip_pose()
    out = ctrl.step(deep, tip, R, target, 0.1)
    assert out.phase in ('steer', 'dc_rotate', 'dc_insert'), out.reason
    assert out.lateral_error > first.lateral_error + 1e-4
    assert ctrl.lateral_ref == pytest.approx(first.lateral_error, abs=1e-12)  # kept
    J, _ = jacobian_fast(deep)
    rate = lateral_rate(R.T @ (target - tip), J)
    bound = cfg.safety_gain * (first.lateral_error + cfg.max_swing - out.lateral_error)
    assert rate @ out.twist <= bound + 1e-12


def test_tilt_rate_is_the_derivative_of_the_base_tilt():
    from needle_controller.control import tilt_rate

    rng = np.random.default_rng(5)
    axis0 = np.array([0.0, 0.0, -1.0])
    R = exp_so3(np.array([np.pi, 0.0, 0.0])) @ exp_so3(rng.normal(size=3) * 0.1)  # ~axis0, tilted
    tilt, row = tilt_rate(R, axis0)
    assert tilt == pytest.approx(math.acos(float(R[:, 2] @ axis0)), abs=1e-12)
    eps = 1e-7
    for col in range(6):
        w = np.zeros(3)
        if col >= 3:
            w[col - 3] = eps
        Rp = R @ exp_so3(w)  # a base screw's rotation is in the base frame
        Rm = R @ exp_so3(-w)
        fd = (tilt_rate(Rp, axis0)[0] - tilt_rate(Rm, axis0)[0]) / (2 * eps)
        assert row[col] == pytest.approx(fd, abs=1e-6), col
    assert tilt_rate(np.diag([1.0, -1.0, -1.0]), axis0) == (0.0, None)


def test_the_tilt_bound_holds_the_base_axis():
    m, tip, R, target = _steer_inputs()
    cfg = ControllerConfig(
        max_tilt=1e-3, max_surface_stretch=0.0, max_d_m=0.0, max_lateral_speed=0.0, max_swing=0.0
    )
    ctrl = HybridController(cfg)
    ctrl.start_axis = m.R_base[:, 2] @ exp_so3(np.array([0.0, 2e-3, 0.0])).T  # 2 mrad off: past the bound
    out = ctrl.step(m, tip, R, target, 0.1)
    from needle_controller.control import tilt_rate

    tilt, row = tilt_rate(m.R_base, ctrl.start_axis)
    assert tilt > cfg.max_tilt
    assert row @ out.twist <= cfg.safety_gain * (cfg.max_tilt - tilt) + 1e-12  # it turns back
    assert 'base tilt' in out.constrained


# ============================================================================ the measured stretch
def _model_crossing(model):
    """The model needle's own crossing of the plane through the cut path's surface point
    (1.5 r_0 - 0.5 r_1) normal to the first spring's plane: found on a fine polyline of
    its shape, by a route that shares nothing with the springs' elongations."""
    origin = 1.5 * model.rest[0] - 0.5 * model.rest[1]
    n = model.normals[0]
    pts = model.shape(per_segment=200)
    h = (pts - origin) @ n
    k = int(np.flatnonzero(h <= 0.0)[-1])
    w = h[k] / (h[k] - h[k + 1])
    return pts[k] + w * (pts[k + 1] - pts[k])


def test_the_measured_surface_stretch_is_the_models_on_its_own_needle():
    """Fed the model needle's own crossing of the entry plane, the measured stretch equals
    the springs' extrapolation 1.5 e_0 - 0.5 e_1 (the needle is nearly straight over the
    first 1.5 spacings: 1 % of the stretch) when the entry point is the cut path's surface
    point, and the state keeps the larger."""
    m = bent_model()
    m.tol = 1e-12
    m.solve()
    m.entry_point = 1.5 * m.rest[0] - 0.5 * m.rest[1]
    _, g = jacobian_fast(m)
    model_only = safety_state(m, g)
    crossing = _model_crossing(m)
    e = measured_surface_elongation(m, crossing)
    assert abs(e @ m.normals[0]) < 1e-15
    assert np.linalg.norm(e) == pytest.approx(surface_estimate(m), rel=0.01)
    st = safety_state(m, g, crossing)
    assert st.surface_measured == pytest.approx(np.linalg.norm(e))
    assert st.surface_stretch == pytest.approx(max(model_only.surface_stretch, st.surface_measured))


def test_a_tracked_stretch_above_the_models_is_the_one_bounded():
    """The tracked crossing farther out than the model's needle (the model reads low): the
    stretch used is the measured one, its rate along it; closer in, or not finite, or with
    one spring only, the model's. A measured stretch past the bound makes the controller's
    twist shrink it (the barrier, d s/dt <= gain (bound - s) < 0)."""
    m = bent_model()
    m.tol = 1e-12
    m.solve()
    J, g = jacobian_fast(m)
    base = safety_state(m, g)
    origin = 1.5 * m.rest[0] - 0.5 * m.rest[1]
    m.entry_point = origin
    crossing = _model_crossing(m)
    far = origin + 1.6 * (crossing - origin)
    st = safety_state(m, g, far)
    assert st.surface_stretch == pytest.approx(st.surface_measured)
    assert st.surface_stretch > 1.5 * base.surface_stretch
    rates = np.tensordot(spring_point_rates(m)[:, :2, :], [1.5, -0.5], axes=([1], [0]))
    u = measured_surface_elongation(m, far)
    np.testing.assert_allclose(st.surface_rate, rates @ (u / np.linalg.norm(u)), rtol=1e-12)
    near = origin + 0.5 * (crossing - origin)
    for c in (near, np.full(3, np.nan), None):
        s2 = safety_state(m, g, c)
        assert s2.surface_stretch == base.surface_stretch
        np.testing.assert_array_equal(s2.surface_rate, base.surface_rate)
    one = bent_model(depth=0.003)
    assert one.n_springs == 1
    assert measured_surface_elongation(one, far) is None
    # in the controller: a tracked stretch past the bound, the model's under it
    tip, R = m.tip_pose()
    target = tip + R @ np.array([0.008, 0.004, 0.04])
    cfg = ControllerConfig(max_surface_stretch=0.5 * (base.surface_stretch + st.surface_stretch))
    ctrl = HybridController(cfg)
    ctrl.surface_crossing = far
    out = ctrl.step(m, tip, R, target, 0.1)
    assert out.phase in ('steer', 'dc_rotate', 'dc_insert'), out.reason
    assert out.surface_stretch == pytest.approx(st.surface_stretch)
    assert out.surface_measured == pytest.approx(st.surface_measured)
    assert (
        st.surface_rate @ out.twist
        <= cfg.safety_gain * (cfg.max_surface_stretch - st.surface_stretch) + 1e-12
    )
    assert st.surface_rate @ out.twist < 0.0
    free = HybridController(cfg).step(m, tip, R, target, 0.1)
    assert math.isnan(free.surface_measured)
    assert free.surface_stretch == pytest.approx(base.surface_stretch)


def test_the_measured_surface_stretch_is_taken_from_the_entry_point():
    """The measured stretch is the crossing's distance from the model's entry point (where
    the rigid needle crossed the surface at contact), across the first spring's normal:
    an entry moved by d across it moves the stretch vector by -d, one moved along it
    changes nothing; without an entry point (or a non-finite one) the cut path's
    extrapolated surface point stands in. ModelBuilder carries a given entry point into
    the rebuilt model and refuses a non-finite one."""
    m = bent_model()
    assert m.entry_point is not None
    n = m.normals[0]
    crossing = _model_crossing(m)
    e = measured_surface_elongation(m, crossing)
    d = np.cross(n, [1.0, 0.0, 0.0])
    d *= 0.3e-3 / np.linalg.norm(d)
    entry = m.entry_point.copy()
    m.entry_point = entry + d + 0.7e-3 * n
    np.testing.assert_allclose(measured_surface_elongation(m, crossing), e - d, atol=1e-15)
    origin = 1.5 * m.rest[0] - 0.5 * m.rest[1]
    want = (crossing - origin) - ((crossing - origin) @ n) * n
    for missing in (None, np.full(3, np.nan)):
        m.entry_point = missing
        np.testing.assert_allclose(measured_surface_elongation(m, crossing), want, atol=1e-15)
    from needle_controller.state import ModelBuilder, ModelStateError

    b = ModelBuilder(spacing=m.spacing)
    tip = m.tip_position()
    rebuilt = b.build(m.rest, m.normals, m.k_t, m.p_base, m.R_base, tip, entry)
    np.testing.assert_array_equal(rebuilt.entry_point, entry)
    default = b.build(m.rest, m.normals, m.k_t, m.p_base, m.R_base, tip)
    np.testing.assert_allclose(default.entry_point, m.rest[0] - 0.5 * m.spacing * n / np.linalg.norm(n))
    with pytest.raises(ModelStateError, match='entry point'):
        b.build(m.rest, m.normals, m.k_t, m.p_base, m.R_base, tip, [0.0, math.nan, 0.0])
