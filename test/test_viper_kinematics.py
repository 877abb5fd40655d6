"""Viper S650 kinematics and the simulated driver, without ROS.

References are independent of the code under test: the DH chain is recomposed here
from scipy rotations, the Jacobian is checked against central finite differences of
the pose, and motions are checked by integrating and measuring the needle-base pose.
"""

import copy
import math
import pathlib

import numpy as np
import pytest
import yaml
from scipy.spatial.transform import Rotation

from viper_driver import kinematics as kin
from viper_driver.driver import Level, SimulatedViper
from viper_driver.kinematics import ConfigError, Status, UnreachableError

CONFIG = pathlib.Path(__file__).resolve().parents[1] / 'config' / 'viper_s650.yaml'
RAW = yaml.safe_load(CONFIG.read_text())
FRAME = 'needle_base'


@pytest.fixture(scope='module')
def cfg():
    return kin.load_config(CONFIG)


@pytest.fixture(scope='module')
def q_start(cfg):
    """The default start pose (needle vertical, 2 mm above the phantom point)."""
    s = cfg.start
    T = kin.start_pose(s.insertion_point, s.direction, s.roll, s.standoff, s.needle_length)
    return kin.solve_ik(cfg, T, cfg.driver.rest_pose)


def random_q(rng, cfg, n, margin_deg=10.0):
    m = math.radians(margin_deg)
    return rng.uniform(cfg.joints.q_min + m, cfg.joints.q_max - m, (n, 6))


# ----------------------------------------------------------------- independent DH chain


def hom(R=None, t=(0.0, 0.0, 0.0)):
    T = np.eye(4)
    T[:3, :3] = np.eye(3) if R is None else R
    T[:3, 3] = t
    return T


def reference_chain(q):
    """ViSP's table for the 650 written out by hand: Rz(theta) Tz(d) Tx(a) Rx(alpha)."""
    a = [0.075, 0.270, 0.090, 0.0, 0.0, 0.0]
    d = [0.335, 0.0, 0.0, 0.295, 0.0, 0.0]
    alpha = [-np.pi / 2, 0.0, -np.pi / 2, np.pi / 2, -np.pi / 2, 0.0]
    theta = [q[0], q[1], q[2] - np.pi, q[3], q[4], q[5] - np.pi]
    T, frames = np.eye(4), [np.eye(4)]
    for i in range(6):
        Rz = Rotation.from_euler('z', theta[i]).as_matrix()
        Rx = Rotation.from_euler('x', alpha[i]).as_matrix()
        T = T @ hom(Rz) @ hom(t=(0, 0, d[i])) @ hom(t=(a[i], 0, 0)) @ hom(Rx)
        frames.append(T)
    flange = T @ hom(t=(0, 0, 0.080))
    needle_base = flange @ hom(t=(0, 0, 0.05))
    return np.array(frames), flange, needle_base


def test_forward_kinematics_matches_independent_dh_composition(cfg):
    rng = np.random.default_rng(1)
    for q in random_q(rng, cfg, 25, margin_deg=0.0):
        frames, flange, nb = reference_chain(q)
        fk = kin.forward_kinematics(cfg, q)
        np.testing.assert_allclose(fk.frames, frames, atol=1e-12)
        np.testing.assert_allclose(fk.flange, flange, atol=1e-12)
        np.testing.assert_allclose(fk.needle_base, nb, atol=1e-12)


def test_forward_kinematics_reproduces_visp_poses_with_our_flange_offset(cfg):
    # ViSP's values are for d6 = 0.1816 m (tool changer); ours is 0.080 m, and in both
    # poses z6 is vertical, so only the z of the flange changes, by 0.1016 m.
    shorter = 0.1816 - 0.080
    fk = kin.forward_kinematics(cfg, np.zeros(6))
    np.testing.assert_allclose(fk.flange[:3, 3], [0.255, 0.0, 0.8116 - shorter], atol=1e-12)
    np.testing.assert_allclose(fk.flange[:3, :3], np.eye(3), atol=1e-12)
    rest = np.radians([0, -90, 180, 0, 90, 0])
    fk = kin.forward_kinematics(cfg, rest)
    # ViSP's 0.513 m is rounded to 1 mm; by hand: the upper arm is vertical (a2 up), the
    # forearm horizontal (a3 up, d4 along x), the tool z down.
    np.testing.assert_allclose(fk.flange[:3, 3], [0.370, 0.0, 0.513 + shorter], atol=5e-4)
    wrist = np.array([0.075 + 0.295, 0.0, 0.335 + 0.270 + 0.090])
    np.testing.assert_allclose(fk.frames[6][:3, 3], wrist, atol=1e-12)
    np.testing.assert_allclose(fk.flange[:3, 3], wrist - [0, 0, 0.080], atol=1e-12)
    np.testing.assert_allclose(fk.flange[:3, 2], [0, 0, -1], atol=1e-12)  # tool z down
    np.testing.assert_allclose(fk.needle_base[:3, 3], fk.flange[:3, 3] + [0, 0, -0.05], atol=1e-12)


def test_jacobian_matches_central_finite_differences_of_the_pose(cfg):
    rng = np.random.default_rng(2)
    h = 1e-6
    for q in random_q(rng, cfg, 10):
        J = kin.jacobian(cfg, q)
        fd = np.empty((6, 6))
        for i in range(6):
            e = np.zeros(6)
            e[i] = h
            Tp, Tm = reference_chain(q + e)[2], reference_chain(q - e)[2]
            fd[:3, i] = (Tp[:3, 3] - Tm[:3, 3]) / (2 * h)
            # world angular velocity: log(R(q+h) R(q-h)^T) / 2h
            fd[3:, i] = Rotation.from_matrix(Tp[:3, :3] @ Tm[:3, :3].T).as_rotvec() / (2 * h)
        np.testing.assert_allclose(J, fd, atol=1e-8)


# ----------------------------------------------------------------- twist execution


def run(viper, twist, seconds, dt=0.01, t0=0.0, frame=FRAME):
    """Command ``twist`` every step for ``seconds`` (stamp = now) and integrate."""
    n = int(round(seconds / dt))
    for k in range(n):
        now = t0 + k * dt
        assert viper.command(twist, frame, now, now) is None
        viper.step(dt, now)
    return t0 + n * dt


def test_pure_insertion_twist_moves_the_needle_base_along_its_own_axis(cfg, q_start):
    viper = SimulatedViper(cfg, q_start)
    viper.enable()
    T0 = viper.needle_base_pose()
    v = 0.005
    run(viper, [0, 0, v, 0, 0, 0], 1.0)
    T = viper.needle_base_pose()
    # explicit Euler in joint space (as ViSP's simulator): ~0.4 um drift over 5 mm at dt = 10 ms
    np.testing.assert_allclose(T[:3, 3] - T0[:3, 3], v * 1.0 * T0[:3, 2], atol=1e-6)
    angle = np.linalg.norm(Rotation.from_matrix(T[:3, :3] @ T0[:3, :3].T).as_rotvec())
    assert angle < 1e-5
    assert viper.last_result.status is Status.OK


def test_rotation_about_the_needle_axis_keeps_the_needle_base_point(cfg, q_start):
    viper = SimulatedViper(cfg, q_start)
    viper.enable()
    T0 = viper.needle_base_pose()
    run(viper, [0, 0, 0, 0, 0, 0.3], 1.0)
    T = viper.needle_base_pose()
    np.testing.assert_allclose(T[:3, 3], T0[:3, 3], atol=1e-6)
    rv = Rotation.from_matrix(T0[:3, :3].T @ T[:3, :3]).as_rotvec()  # in needle-base axes
    np.testing.assert_allclose(rv, [0, 0, 0.3], atol=1e-5)


def achieved_twist(cfg, q, q_dot):
    """The needle-base twist (needle-base axes) that q_dot produces, by the Jacobian."""
    R = kin.needle_base_pose(cfg, q)[:3, :3]
    x = kin.jacobian(cfg, q) @ q_dot
    return np.concatenate([R.T @ x[:3], R.T @ x[3:]])


@pytest.mark.parametrize(
    'twist, binding',
    [
        ([0.3, -0.4, 0.0, 0.0, 0.0, 0.1], 'linear'),  # |v| = 0.5 m/s
        ([0.01, 0.0, 0.02, 1.0, 1.0, -0.5], 'angular'),  # |w| = 1.5 rad/s
        ([0.4, 0.0, 0.0, 0.0, 0.7, 0.0], 'linear'),  # both over, linear binds (0.5 < 1)
        ([0.1, 0.0, 0.0, 2.8, 0.0, 0.0], 'angular'),  # both under / over: angular binds
    ],
)
def test_saturation_scales_the_whole_twist_and_caps_it(cfg, q_start, twist, binding):
    twist = np.array(twist)
    r = kin.base_twist_to_joint_velocity(cfg, q_start, twist)
    got = achieved_twist(cfg, q_start, r.q_dot)
    s = min(0.2 / np.linalg.norm(twist[:3]), 0.7 / np.linalg.norm(twist[3:]))
    np.testing.assert_allclose(got, s * twist, atol=1e-9)
    if binding == 'linear':
        assert np.linalg.norm(got[:3]) == pytest.approx(0.2, rel=1e-9)
    else:
        assert np.linalg.norm(got[3:]) == pytest.approx(0.7, rel=1e-9)
    assert r.status is Status.SATURATED and r.twist_scale == pytest.approx(s)


def test_twist_within_the_limits_is_executed_unscaled(cfg, q_start):
    twist = np.array([0.05, -0.02, 0.1, 0.2, -0.3, 0.4])
    r = kin.base_twist_to_joint_velocity(cfg, q_start, twist)
    np.testing.assert_allclose(achieved_twist(cfg, q_start, r.q_dot), twist, atol=1e-10)
    assert r.status is Status.OK


def test_joint_velocity_limits_are_respected_keeping_the_direction(cfg, q_start):
    slow = kin.with_overrides(cfg, joints={'q_dot_max': np.full(6, 0.05)})
    twist = np.array([0.1, 0.0, 0.1, 0.0, 0.5, 0.0])
    free = kin.base_twist_to_joint_velocity(cfg, q_start, twist).q_dot
    r = kin.base_twist_to_joint_velocity(slow, q_start, twist)
    assert np.abs(r.q_dot).max() == pytest.approx(0.05, rel=1e-12)
    assert np.all(np.abs(r.q_dot) <= 0.05 * (1 + 1e-12))
    np.testing.assert_allclose(r.q_dot, free * (0.05 / np.abs(free).max()), atol=1e-12)
    assert r.status is Status.SATURATED and r.joint_scale < 1
    # the Cartesian direction is the commanded one
    got = achieved_twist(cfg, q_start, r.q_dot)
    np.testing.assert_allclose(got / np.linalg.norm(got), twist / np.linalg.norm(twist), atol=1e-9)


def twist_for_joint_rate(cfg, q, q_dot):
    """The needle-base twist that the joint velocity q_dot produces at q."""
    return achieved_twist(cfg, q, np.asarray(q_dot, dtype=float))


def test_a_joint_reaching_its_limit_stops_exactly_there(cfg, q_start):
    q0 = q_start.copy()
    q0[0] = cfg.joints.q_max[0] - math.radians(0.5)
    viper = SimulatedViper(cfg, q0)
    viper.enable()
    twist = twist_for_joint_rate(cfg, q0, [0.3, 0, 0, 0, 0, 0])  # J1 at +0.3 rad/s
    t = run(viper, twist, 0.2)
    assert viper.q[0] == cfg.joints.q_max[0]  # exactly on it
    pose = viper.needle_base_pose()
    t = run(viper, twist, 0.2, t0=t)  # keeps pushing
    assert viper.q[0] == cfg.joints.q_max[0]
    np.testing.assert_array_equal(viper.needle_base_pose(), pose)  # whole arm held
    assert viper.last_result.status is Status.JOINT_LIMIT
    assert viper.last_result.joint == 'joint_1'
    st = viper.state()
    assert st.level is Level.WARN and 'joint_1' in st.message
    run(viper, -twist, 0.1, t0=t)  # moving away is allowed
    assert viper.q[0] < cfg.joints.q_max[0] - math.radians(1.0)


def test_a_joint_at_its_limit_is_stopped_only_when_pushed_further(cfg, q_start):
    q = q_start.copy()
    q[4] = cfg.joints.q_min[4]
    push = twist_for_joint_rate(cfg, q, [0, 0, 0, 0, -0.2, 0])
    r = kin.base_twist_to_joint_velocity(cfg, q, push)
    assert r.status is Status.JOINT_LIMIT and r.joint == 'joint_5'
    np.testing.assert_array_equal(r.q_dot, np.zeros(6))
    r = kin.base_twist_to_joint_velocity(cfg, q, -push)
    assert r.status is not Status.JOINT_LIMIT and r.q_dot[4] > 0


def test_integration_shortens_the_step_uniformly_at_a_limit(cfg):
    q = np.zeros(6)
    q[2] = cfg.joints.q_max[2] - 0.01
    q_dot = np.array([0.1, 0.0, 2.0, 0.0, 0.0, 0.0])
    q_new, hit = kin.integrate(cfg, q, q_dot, 0.01)
    assert hit == 'joint_3' and q_new[2] == cfg.joints.q_max[2]
    np.testing.assert_allclose(q_new[0], 0.1 * 0.005, rtol=1e-9)  # half the step


def test_wrist_singularity_slows_then_stops_with_status(cfg, q_start):
    # A twist whose joint motion closes q5 towards 0 (wrist singularity).
    q_far = q_start.copy()
    q_far[4] = math.radians(30.0)
    twist = twist_for_joint_rate(cfg, q_far, [0, 0, 0, 0, -0.1, 0])
    statuses = {}
    for q5_deg in (20.0, 4.0, 0.5, 0.0):
        q = q_start.copy()
        q[4] = math.radians(q5_deg)
        statuses[q5_deg] = kin.base_twist_to_joint_velocity(cfg, q, twist)
    assert statuses[20.0].status is Status.OK
    slow = statuses[4.0]
    assert slow.status is Status.SINGULAR_SLOWDOWN and 0 < slow.singularity_scale < 1
    expected = 1 - (slow.condition - 40.0) / (200.0 - 40.0)
    assert slow.singularity_scale == pytest.approx(expected)
    for q5_deg in (0.5, 0.0):
        r = statuses[q5_deg]
        assert r.status is Status.SINGULAR_STOP and r.condition > 200
        np.testing.assert_array_equal(r.q_dot, np.zeros(6))


def test_driving_into_the_wrist_singularity_never_crosses_the_hard_stop(cfg, q_start):
    q0 = q_start.copy()
    q0[4] = math.radians(10.0)
    twist = twist_for_joint_rate(cfg, q0, [0, 0, 0, 0, -0.5, 0])
    viper = SimulatedViper(cfg, q0)
    viper.enable()
    run(viper, twist, 3.0)
    kappa = kin.condition_number(kin.jacobian(cfg, viper.q))
    assert 150 < kappa < 205
    assert viper.q[4] > 0
    assert viper.last_result.status in (Status.SINGULAR_SLOWDOWN, Status.SINGULAR_STOP)


def test_leaving_a_singularity_is_allowed_beyond_the_hard_stop(cfg, q_start):
    q = q_start.copy()
    q[4] = math.radians(1.0)  # kappa ~ 310 > 200
    away = twist_for_joint_rate(cfg, q, [0, 0, 0, 0, 0.1, 0])
    r = kin.base_twist_to_joint_velocity(cfg, q, away)
    leave_upper = 40.0 + 2.0 * (200.0 - 40.0)
    assert 200 < r.condition < leave_upper
    assert r.status is Status.SINGULAR_SLOWDOWN and r.q_dot[4] > 0
    assert r.singularity_scale == pytest.approx(1 - (r.condition - 40) / (leave_upper - 40))


# ----------------------------------------------------------------- driver: watchdog, commands


def test_watchdog_stops_the_robot_after_the_command_timeout(cfg, q_start):
    viper = SimulatedViper(cfg, q_start)
    viper.enable()
    assert viper.command([0, 0, 0.01, 0, 0, 0], FRAME, 0.0, 0.0) is None
    dt, now, z = 0.01, 0.0, []
    while now < 0.3:
        viper.step(dt, now)
        z.append((now, viper.needle_base_pose()[2, 3]))
        now = round(now + dt, 10)
    moving = [t for (t, a), (_, b) in zip(z, z[1:]) if a != b]
    assert moving and max(moving) <= cfg.command.timeout + 1e-9
    np.testing.assert_array_equal(viper.q_dot, np.zeros(6))
    assert viper.state().status == 'idle' and viper.state().level is Level.OK


BAD_COMMANDS = {
    'nan': ([0, 0, float('nan'), 0, 0, 0], FRAME, 0.0, 'non-finite'),
    'inf': ([0, 0, 0, float('inf'), 0, 0], FRAME, 0.0, 'non-finite'),
    'wrong frame': ([0, 0, 0.01, 0, 0, 0], 'world', 0.0, "frame_id 'world'"),
    'empty frame': ([0, 0, 0.01, 0, 0, 0], '', 0.0, "frame_id ''"),
    'future stamp': ([0, 0, 0.01, 0, 0, 0], FRAME, 0.5, 'future'),
    'stale stamp': ([0, 0, 0.01, 0, 0, 0], FRAME, -0.5, 'stale'),
    'too fast': ([0, 0, 2.0, 0, 0, 0], FRAME, 0.0, 'out of range'),
    'spinning': ([0, 0, 0, 0, 0, 5.0], FRAME, 0.0, 'out of range'),
    'short': ([0, 0, 0.01], FRAME, 0.0, '6 components'),
}


@pytest.mark.parametrize('name', BAD_COMMANDS)
def test_bad_commands_are_rejected_and_the_robot_holds(cfg, q_start, name):
    twist, frame, stamp_offset, words = BAD_COMMANDS[name]
    viper = SimulatedViper(cfg, q_start)
    viper.enable()
    t = run(viper, [0, 0, 0.01, 0, 0, 0], 0.05)  # moving
    reason = viper.command(twist, frame, t + stamp_offset, t)
    assert reason and words in reason
    q = viper.q.copy()
    for k in range(5):
        viper.step(0.01, t + 0.01 * k)
    np.testing.assert_array_equal(viper.q, q)
    st = viper.state()
    assert st.level is Level.ERROR and words in st.message and st.status == 'rejected'
    run(viper, [0, 0, 0.01, 0, 0, 0], 0.02, t0=t + 0.05)  # a good command clears it
    assert viper.state().level is Level.OK and not np.array_equal(viper.q, q)


def test_future_stamp_within_the_tolerance_is_accepted(cfg, q_start):
    viper = SimulatedViper(cfg, q_start)
    viper.enable()
    assert viper.command([0, 0, 0.01, 0, 0, 0], FRAME, 0.04, 0.0) is None


def test_twist_between_saturation_and_rejection_is_saturated(cfg, q_start):
    viper = SimulatedViper(cfg, q_start)
    viper.enable()
    assert viper.command([0, 0, 0.5, 0, 0, 0], FRAME, 0.0, 0.0) is None
    viper.step(0.01, 0.0)
    assert viper.last_result.status is Status.SATURATED
    assert viper.state().status == 'saturated'


def test_disabled_driver_ignores_commands_and_stop_disables(cfg, q_start):
    viper = SimulatedViper(cfg, q_start)
    assert not viper.enabled  # start_enabled: false
    assert viper.command([0, 0, 0.01, 0, 0, 0], FRAME, 0.0, 0.0) == 'disabled'
    q = viper.q.copy()
    viper.step(0.01, 0.0)
    np.testing.assert_array_equal(viper.q, q)
    assert viper.state().level is Level.WARN
    viper.enable()
    t = run(viper, [0, 0, 0.01, 0, 0, 0], 0.05)
    assert not np.array_equal(viper.q, q)
    viper.stop()
    q = viper.q.copy()
    assert viper.command([0, 0, 0.01, 0, 0, 0], FRAME, t, t) == 'disabled'
    viper.step(0.01, t)
    np.testing.assert_array_equal(viper.q, q)
    np.testing.assert_array_equal(viper.q_dot, np.zeros(6))


def test_start_outside_the_joint_limits_is_refused(cfg):
    q = np.array(cfg.driver.rest_pose)
    q[1] = math.radians(60)
    with pytest.raises(ValueError, match=r'q0\[1\]'):
        SimulatedViper(cfg, q)


# ----------------------------------------------------------------- config validation


def mutated(path, value):
    data = copy.deepcopy(RAW)
    node = data
    *head, last = path
    for k in head:
        node = node[k]
    if value is KeyError:
        del node[last]
    else:
        node[last] = value
    return data


@pytest.mark.parametrize(
    'path, value, key',
    [
        (('dh', 'a'), [0.075, 0.270, 0.090], 'dh.a'),
        (('dh', 'd'), [0.335, 0, 0, float('nan'), 0, 0], 'dh.d[3]'),
        (('dh', 'flange_d'), 'long', 'dh.flange_d'),
        (('joints', 'velocity_max'), [5.72, 5.24, 0.0, 6.54, 6.54, 10.47], 'joints.velocity_max[2]'),
        (('joints', 'position_max_deg'), [170, 45, -40, 190, 120, 360], 'joints.position_max_deg[2]'),
        (('joints', 'names'), ['j'] * 6, 'joints.names'),
        (('tool', 'translation'), [0, 0, 5.0], 'tool.translation[2]'),
        (('twist_saturation', 'linear'), -0.2, 'twist_saturation.linear'),
        (('twist_saturation', 'angular'), 0, 'twist_saturation.angular'),
        (('singularity', 'stop_condition'), 30.0, 'singularity.stop_condition'),
        (('singularity', 'slowdown_condition'), 0.5, 'singularity.slowdown_condition'),
        (('dls', 'damping_max'), 2.0, 'dls.damping_max'),
        (('ik', 'max_iterations'), 0, 'ik.max_iterations'),
        (('command', 'timeout'), 0.0, 'command.timeout'),
        (('command', 'reject_linear'), 0.1, 'command.reject_linear'),
        (('command', 'frame_id'), '', 'command.frame_id'),
        (('driver', 'rate'), 'fast', 'driver.rate'),
        (('driver', 'start_enabled'), 'yes', 'driver.start_enabled'),
        (('driver', 'diagnostics_rate'), 500.0, 'driver.diagnostics_rate'),
        (('driver', 'rest_pose_deg'), [0, -90, 180, 0, 130, 0], 'driver.rest_pose_deg[4]'),
        (('start', 'direction'), [0, 0, 0], 'start.direction'),
        (('start', 'standoff'), -0.001, 'start.standoff'),
        (('command', 'timeout'), KeyError, 'command.timeout'),
        (('command', 'timout'), 0.1, 'command.timout'),
        (('dh', 'a'), KeyError, 'dh.a'),
    ],
)
def test_bad_config_values_raise_naming_the_key_and_the_range(path, value, key):
    with pytest.raises(ConfigError) as e:
        kin.config_from_dict(mutated(path, value))
    assert e.value.key == key
    assert str(e.value).startswith(key + ' = ') and 'allowed' in str(e.value)


def test_the_shipped_config_holds_the_documented_values(cfg):
    np.testing.assert_allclose(np.degrees(cfg.joints.q_min), [-170, -190, -29, -190, -120, -360])
    np.testing.assert_allclose(np.degrees(cfg.joints.q_max), [170, 45, 256, 190, 120, 360])
    np.testing.assert_allclose(cfg.joints.q_dot_max, [5.72, 5.24, 6.54, 6.54, 6.54, 10.47])
    assert (cfg.motion.max_linear, cfg.motion.max_angular) == (0.2, 0.7)
    assert (cfg.driver.rate, cfg.command.timeout, cfg.driver.start_enabled) == (100.0, 0.1, False)


def test_unreadable_config_file_raises_a_config_error(tmp_path):
    with pytest.raises(ConfigError, match='robot_config'):
        kin.load_config(tmp_path / 'missing.yaml')
    bad = tmp_path / 'bad.yaml'
    bad.write_text('dh: [unclosed')
    with pytest.raises(ConfigError, match='valid YAML'):
        kin.load_config(bad)


# ----------------------------------------------------------------- IK and start pose


def test_ik_round_trip_from_a_nearby_seed(cfg):
    rng = np.random.default_rng(3)
    for q in random_q(rng, cfg, 15, margin_deg=15.0):
        if kin.condition_number(kin.jacobian(cfg, q)) > 100:
            continue  # too close to a singularity
        T = kin.needle_base_pose(cfg, q)
        seed = q + rng.normal(0, math.radians(5), 6)
        q_sol = kin.solve_ik(cfg, T, seed)
        np.testing.assert_allclose(kin.needle_base_pose(cfg, q_sol), T, atol=1e-6)
        assert np.all(q_sol >= cfg.joints.q_min) and np.all(q_sol <= cfg.joints.q_max)


def test_ik_of_an_unreachable_pose_raises_a_clear_error(cfg):
    T = kin.start_pose([1.5, 0.0, 0.2])
    with pytest.raises(UnreachableError, match='unreachable'):
        kin.solve_ik(cfg, T, cfg.driver.rest_pose)


def test_start_pose_puts_the_tip_at_the_standoff_along_the_direction(cfg, q_start):
    point = np.array([0.45, 0.0, 0.22])
    T = kin.needle_base_pose(cfg, q_start)
    np.testing.assert_allclose(T[:3, 2], [0, 0, -1], atol=1e-9)
    tip = T[:3, 3] + 0.126 * T[:3, 2]
    np.testing.assert_allclose(tip, point + [0, 0, 0.002], atol=1e-9)
    # an oblique direction and a roll
    d = np.array([0.3, 0.0, -1.0]) / math.hypot(0.3, 1.0)
    T0 = kin.start_pose(point, d, 0.0, 0.005, 0.1)
    T1 = kin.start_pose(point, d, 0.4, 0.005, 0.1)
    np.testing.assert_allclose(T0[:3, 2], d, atol=1e-12)
    np.testing.assert_allclose(T0[:3, 3], point - 0.105 * d, atol=1e-12)
    np.testing.assert_allclose(T1[:3, 3], T0[:3, 3], atol=1e-12)
    rv = Rotation.from_matrix(T0[:3, :3].T @ T1[:3, :3]).as_rotvec()
    np.testing.assert_allclose(rv, [0, 0, 0.4], atol=1e-12)
    np.testing.assert_allclose(T0[:3, :3].T @ T0[:3, :3], np.eye(3), atol=1e-12)
    q = kin.solve_ik(cfg, T1, q_start)
    np.testing.assert_allclose(kin.needle_base_pose(cfg, q), T1, atol=1e-6)


def test_roll_zero_vertical_start_matches_the_rest_orientation(cfg):
    R_rest = kin.needle_base_pose(cfg, cfg.driver.rest_pose)[:3, :3]
    np.testing.assert_allclose(kin.start_pose([0.4, 0, 0.2])[:3, :3], R_rest, atol=1e-12)


def _rcl_timer_calls(period, start, delays):
    """Times a timer with rcl's rule calls back: due every ``period`` from ``start``;
    the callback runs ``delay`` after it is due; if it runs more than a period late, rcl
    moves the next due time past now (the missed calls are skipped)."""
    due, calls = start + period, []
    for d in delays:
        now = due + d
        calls.append(now)
        due += period
        if due < now:
            due += period * (1 + (now - due) // period)
    return calls


@pytest.mark.parametrize('late_fraction', [0.0, 0.05, 0.3])
def test_the_driver_publishes_every_controller_cycle_when_its_timer_is_late(late_fraction):
    """CycleGrid against rcl's timer rule on a loaded machine: jitter within a period
    gives one cycle per call; a call later than a period (rcl skips the next) catches up
    the skipped cycles, so the count of cycles equals the grid's elapsed periods and the
    times increase."""
    from needle_model.cycles import CycleGrid
    from viper_driver.driver import MAX_CATCH_UP_S

    P, t0 = 0.01, 100.0
    rng = np.random.default_rng(int(late_fraction * 100))
    n = 2000
    delays = rng.uniform(0.0, 0.6 * P, n)
    late = rng.random(n) < late_fraction
    delays[late] = rng.uniform(1.0 * P, 2.9 * P, late.sum())  # a wake-up 1-3 periods late
    grid = CycleGrid.covering(P, t0, MAX_CATCH_UP_S)
    cycles = [t for now in _rcl_timer_calls(P, t0, delays) for t in grid.due(now)]
    span = cycles[-1] - t0
    assert abs(len(cycles) - span / P) <= 1.0, (len(cycles), span / P)
    assert np.all(np.diff(cycles) > 0)
    if late_fraction:
        calls = _rcl_timer_calls(P, t0, delays)
        assert len(calls) < 0.97 * span / P  # rcl did skip: the catch-up is what fills it


@pytest.mark.parametrize('period', [0.01, 1.0 / 30.0])
def test_the_cycle_grid_catches_up_the_stalls_this_machine_has(period):
    """Stalls of 50-130 ms, about one a second (what a bare sleep loop saw on this VM,
    idle: 8 over 20 ms in 5 s, the longest 73-137 ms): a 100 Hz controller (the driver)
    or a 30 Hz camera (the phantom) keeps every cycle, each at its grid time; rcl's timer alone loses them."""
    from needle_model.cycles import CycleGrid
    from viper_driver.driver import MAX_CATCH_UP_S

    t0, n = 50.0, 3000
    rng = np.random.default_rng(7)
    delays = rng.uniform(0.0, 0.3 * period, n)
    stall = rng.random(n) < period  # about one a second
    delays[stall] = rng.uniform(0.05, 0.13, stall.sum())
    grid = CycleGrid.covering(period, t0, MAX_CATCH_UP_S)
    calls = _rcl_timer_calls(period, t0, delays)
    cycles = [t for now in calls for t in grid.due(now)]
    span = cycles[-1] - t0
    assert abs(len(cycles) - span / period) <= 1.0, (len(cycles), span / period)
    assert len(calls) < 0.97 * span / period
    grid_times = np.asarray(cycles[:-1])
    assert np.all(np.diff(grid_times) > 0)


def test_the_cycle_grid_resyncs_on_a_clock_jump_and_caps_a_long_gap():
    from needle_model.cycles import CycleGrid
    from viper_driver.driver import MAX_CATCH_UP_S

    g = CycleGrid.covering(0.01, 5.0, MAX_CATCH_UP_S)
    assert g.max_cycles == 25  # 0.25 s of 100 Hz cycles
    assert g.due(5.0105) == [5.0105]
    late = g.due(9.0)  # 4 s gap: capped, then re-synced
    assert len(late) == 25 and late[-1] == 9.0 and np.all(np.diff(late) > 0)
    assert g.due(9.0102) == [9.0102]
    assert g.due(1.0) == [1.0]  # simulated time reset: back in time
    assert g.due(1.0101) == [1.0101]
    assert g.due(float('nan')) == []
    with pytest.raises(ValueError):
        CycleGrid(0.0, 0.0, 5)
    with pytest.raises(ValueError):
        CycleGrid(0.01, 0.0, 0)
