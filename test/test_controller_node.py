"""The needle_controller node in a real process on a private localhost graph.

The probe plays the cell: the model state of a needle pushed 30 mm into K_T = 2e4
(springs, stiffness, base pose), the tracked tip and a target off the axis. Asserts on
what arrives: a finite twist equal to what the core computes from the same state, the
strategy change refused while inserting, a zero twist and a diagnostic with the reason
within the timeout once the tip stream stops, and a clean failure on a bad parameter.
"""

import math
import pathlib
import time

import numpy as np
import pytest
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import PointStamped, PoseArray, PoseStamped, TwistStamped
from rcl_interfaces.msg import Parameter, ParameterType, ParameterValue
from rcl_interfaces.srv import SetParameters
from rosgraph import pose_message, springs_message
from std_msgs.msg import Float64

from needle_controller.control import ControllerConfig, HybridController
from needle_controller.state import ModelBuilder, tip_frame
from needle_model.common_node import LATCHED, RELIABLE1
from needle_model.edge import tangent_quaternion
from needle_model.jacobian import jacobian_fast, spring_point_rates

pytestmark = pytest.mark.filterwarnings('ignore:module .sre_:DeprecationWarning')

MODULE = 'needle_controller.controller_node'
PARAMS = pathlib.Path(__file__).resolve().parents[1] / 'config' / 'controller.yaml'
TIMEOUT = 0.3
PERIOD = 1 / 30


def status_of(msg):
    return next((s for s in msg.status if s.name == 'needle_controller'), None)


def values(status):
    return {kv.key: kv.value for kv in status.values}


def twist_of(msg):
    t = msg.twist
    return np.array([t.linear.x, t.linear.y, t.linear.z, t.angular.x, t.angular.y, t.angular.z])


def set_strategy(probe, value):
    req = SetParameters.Request()
    req.parameters = [
        Parameter(
            name='strategy', value=ParameterValue(type=ParameterType.PARAMETER_STRING, string_value=value)
        )
    ]
    return probe.call(SetParameters, '/needle_controller/set_parameters', req).results[0]


def open_cell(ros_graph, model, target, params, shape=False):
    """The node started on PARAMS with ``params``; the probe's publishers of its inputs
    (and of the tracked shape, if ``shape``), each matched; K_T and the target published
    once. Returns (node, probe, twists, diags, publishers)."""
    node = ros_graph.start_module('needle_controller', MODULE, params_file=PARAMS, params=params)
    probe = ros_graph.probe()
    twists = probe.subscribe('/viper/cmd_twist', TwistStamped, RELIABLE1)
    diags = probe.subscribe('/diagnostics', DiagnosticArray, 50)
    pub = {
        'springs': probe.publisher('/needle/model/springs', PoseArray, LATCHED),
        'k': probe.publisher('/needle/model/stiffness', Float64, LATCHED),
        'target': probe.publisher('/needle/target', PointStamped, LATCHED),
        'base': probe.publisher('/viper/needle_base_pose', PoseStamped, RELIABLE1),
        'tip': probe.publisher('/needle/tracked/tip', PoseStamped, RELIABLE1),
    }
    if shape:
        pub['shape'] = probe.publisher('/needle/tracked/shape', PoseArray, RELIABLE1)
        pub['entry'] = probe.publisher('/needle/model/entry', PointStamped, LATCHED)
    for name, p in pub.items():
        probe.wait_until(lambda p=p: p.get_subscription_count() >= 1, 20.0, f'{name} subscriber')
    assert node.poll() is None, node.log()
    pub['k'].publish(Float64(data=float(model.k_t)))
    tgt = PointStamped()
    tgt.header.frame_id = 'world'
    tgt.point.x, tgt.point.y, tgt.point.z = (float(v) for v in target)
    pub['target'].publish(tgt)
    return node, probe, twists, diags, pub


def tip_message(stamp, tip, q):
    """The tracked tip at ``tip`` with orientation quaternion ``q`` (x, y, z, w)."""
    t = PoseStamped()
    t.header.stamp, t.header.frame_id = stamp, 'world'
    t.pose.position.x, t.pose.position.y, t.pose.position.z = (float(v) for v in tip)
    (t.pose.orientation.x, t.pose.orientation.y, t.pose.orientation.z, t.pose.orientation.w) = q
    return t


def test_controller_node_steers_holds_on_stale_tracking_and_guards_the_strategy(ros_graph, cell_state):
    model, tip, R, target = cell_state
    node, probe, twists, diags, pub = open_cell(ros_graph, model, target, {'rate': 30.0, 'timeout': TIMEOUT})
    # the tracker's tip orientation: minimal rotation z -> tangent (no bevel roll)
    q_tip = tangent_quaternion(R[:, 2])

    state = {'tip': True}

    def stream():
        stamp = probe.stamp()
        pub['springs'].publish(springs_message(model, stamp))
        pub['base'].publish(pose_message(model.p_base, model.R_base, stamp))
        if state['tip']:
            pub['tip'].publish(tip_message(stamp, tip, q_tip))
            state['last_tip'] = time.monotonic()

    def stream_until(cond, timeout, what):
        end = time.monotonic() + timeout
        while not cond():
            if time.monotonic() > end:
                raise AssertionError(f'timed out after {timeout:g} s waiting for {what}\n{node.log()}')
            probe.spin_for(PERIOD, stream, PERIOD)

    def last_twist():
        return twist_of(twists.messages[-1]) if len(twists) else np.zeros(6)

    # --- holding before any state: zero twists (this also waits for the match)
    first = probe.wait_for(twists, timeout=20.0)
    assert not np.any(twist_of(first))
    # --- steering: a finite, non-zero twist, the one the core computes from this state
    stream_until(lambda: np.any(last_twist()), 15.0, 'a non-zero twist')
    probe.spin_for(0.2, stream, PERIOD)
    v = last_twist()
    assert twists.messages[-1].header.frame_id == 'needle_base'
    assert np.all(np.isfinite(v)) and np.all(v != 0), v
    ctrl = HybridController(ControllerConfig())
    rebuilt = ModelBuilder(spacing=2.5e-3).build(
        model.rest, model.normals, model.k_t, model.p_base, model.R_base, tip
    )
    ref = ctrl.step(rebuilt, tip, tip_frame(rebuilt.R_tip, R[:, 2]), target, PERIOD)
    assert ref.phase == 'steer'
    np.testing.assert_allclose(v, ref.twist, rtol=1e-4, atol=1e-9)
    st = status_of(
        probe.wait_for(
            diags,
            lambda m: status_of(m) is not None and values(status_of(m))['phase'] == 'steer',
            timeout=5.0,
        )
    )
    vals = values(st)
    assert float(vals['sigma_rad']) == pytest.approx(ref.sigma, abs=1e-3)
    assert float(vals['lateral_error_mm']) == pytest.approx(6.0, abs=0.01)
    for key in ('theta_d_rad', 'd_m_mm', 'reason', 'strategy'):
        assert key in vals

    # --- strategy change while inserting: refused with the reason
    res = set_strategy(probe, 'tip')
    assert not res.successful and 'inserting' in res.reason
    res = set_strategy(probe, 'sideways')
    assert not res.successful and 'allowed' in res.reason

    # --- the tip stream stops: zero twist within the timeout, and the reason published
    state['tip'] = False
    n_t, n_d = len(twists), len(diags)
    probe.wait_until(lambda: any(not np.any(twist_of(m)) for m in twists.messages[n_t:]), 5.0, 'a zero twist')
    first_zero = next(t for t, m in twists.items[n_t:] if not np.any(twist_of(m)))
    assert first_zero - state['last_tip'] <= TIMEOUT + 2 * PERIOD + 0.25  # + spin latency
    st = status_of(
        probe.wait_for(
            diags,
            lambda m: status_of(m) is not None and 'tracked tip stale' in status_of(m).message,
            after=n_d,
            timeout=5.0,
        )
    )
    assert values(st)['phase'] == 'hold' and st.level == bytes([1])
    probe.spin_for(0.3, stream, PERIOD)
    assert not np.any(twist_of(twists.messages[-1]))

    # --- stopped: the strategy may change now
    assert set_strategy(probe, 'tip').successful
    state['tip'] = True
    stream_until(lambda: np.any(last_twist()), 15.0, 'a non-zero twist again')
    v = last_twist()
    assert np.all(v[[0, 1, 3, 4]] == 0) and v[5] != 0  # tip: roll only
    assert node.poll() is None
    assert node.stop() == 0, node.log()
    assert 'Traceback' not in node.log()


def test_controller_node_refuses_a_bad_parameter(ros_graph):
    node = ros_graph.start_module('needle_controller_bad', MODULE, params={'l_dc': 0.5})
    assert node.wait(timeout=30.0) == 2
    assert 'l_dc' in node.log() and '0.05' in node.log()


def test_controller_node_ends_the_run_when_tracking_is_lost_in_the_tissue(ros_graph, cell_state):
    """Steering, then the tip stream stops while the springs and base pose keep coming: a
    hold (WARN) first, then after tracking_timeout a done (ERROR) whose reason starts
    ``tracking lost:``, zero twists; not before the timeout (the core's rule, counted on
    the node's clock), and latched when the tip comes back."""
    model, tip, R, target = cell_state
    lost_after = 1.0
    node, probe, twists, diags, pub = open_cell(
        ros_graph, model, target, {'rate': 30.0, 'timeout': TIMEOUT, 'tracking_timeout': lost_after}
    )
    q_tip = tangent_quaternion(R[:, 2])
    state = {'tip': True}

    def stream():
        stamp = probe.stamp()
        pub['springs'].publish(springs_message(model, stamp))
        pub['base'].publish(pose_message(model.p_base, model.R_base, stamp))
        if state['tip']:
            pub['tip'].publish(tip_message(stamp, tip, q_tip))
            state['last_tip'] = time.monotonic()

    end = time.monotonic() + 20.0
    while not (len(twists) and np.any(twist_of(twists.messages[-1]))):
        assert time.monotonic() < end, f'no steering twist\n{node.log()}'
        probe.spin_for(PERIOD, stream, PERIOD)
    # --- the tracker stops: holds, then the end
    state['tip'] = False
    n_d = len(diags)
    t_lost = time.monotonic()

    def done_status(m):
        s = status_of(m)
        return s is not None and values(s)['done'] == 'true'

    end = time.monotonic() + 10.0
    while not any(done_status(m) for m in diags.messages[n_d:]):
        assert time.monotonic() < end, f'no done after the tip stopped\n{node.log()}'
        probe.spin_for(PERIOD, stream, PERIOD)
    t_done = time.monotonic()
    after = diags.messages[n_d:]
    st = status_of(next(m for m in after if done_status(m)))
    vals = values(st)
    assert vals['reason'].startswith('tracking lost: tracked tip stale'), vals['reason']
    assert vals['phase'] == 'done' and st.level == b'\x02'
    # before it: steering on the last tip (until it is stale), then holds (WARN, the stale
    # reason), never another done
    before = [status_of(m) for m in after if status_of(m) is not None and not done_status(m)]
    holds = [h for h in before if values(h)['phase'] != 'steer']
    assert holds and all(h.level == b'\x01' and values(h)['phase'] == 'hold' for h in holds), holds
    assert all(values(h)['reason'].startswith('tracked tip stale') for h in holds)
    # not before the timeout: the tip is stale after TIMEOUT, then lost_after of holds
    assert t_done - state['last_tip'] >= TIMEOUT + lost_after - 0.1, t_done - state['last_tip']
    assert t_done - t_lost < TIMEOUT + lost_after + 3.0
    # --- the tip comes back: still done (latched), zero twists
    state['tip'] = True
    n_t = len(twists)
    probe.spin_for(1.0, stream, PERIOD)
    assert len(twists) > n_t and not any(np.any(twist_of(m)) for m in twists.messages[n_t:])
    last = status_of(diags.messages[-1])
    assert values(last)['done'] == 'true' and values(last)['reason'] == vals['reason']
    assert node.stop() == 0, node.log()
    assert 'Traceback' not in node.log()


def test_controller_node_bounds_the_tracked_surface_stretch(ros_graph, cell_state):
    """The tracked shape's first point (the needle's crossing of the entry plane) 1.9 mm
    from the entry point on ``/needle/model/entry`` (0.3 mm off the cut path's surface
    point), past the 1.6 mm bound while the model's needle reads 0.74 mm: the node's twist
    is the core's with that crossing and entry (the barrier makes it shrink the stretch),
    its diagnostics carry the measured stretch; when the shape stops, after ``timeout``
    the crossing is stale and the twist is the model's alone again."""
    model, tip, R, target = cell_state
    node, probe, twists, diags, pub = open_cell(
        ros_graph, model, target, {'rate': 30.0, 'timeout': TIMEOUT}, shape=True
    )
    q_tip = tangent_quaternion(R[:, 2])
    n = model.normals[0]
    e1 = np.cross(n, [1.0, 0.0, 0.0])
    e1 /= np.linalg.norm(e1)
    e2 = np.cross(n, e1)
    origin = 1.5 * model.rest[0] - 0.5 * model.rest[1] + 0.3e-3 * e2
    msg = PointStamped()
    msg.header.frame_id = 'world'
    msg.point.x, msg.point.y, msg.point.z = (float(v) for v in origin)
    pub['entry'].publish(msg)
    state = {'shape': True, 'crossing': origin}

    def stream():
        stamp = probe.stamp()
        pub['springs'].publish(springs_message(model, stamp))
        pub['base'].publish(pose_message(model.p_base, model.R_base, stamp))
        pub['tip'].publish(tip_message(stamp, tip, q_tip))
        if state['shape']:
            s = PoseArray()
            s.header.stamp, s.header.frame_id = stamp, 'world'
            for p in (state['crossing'], tip):
                pose = pose_message(p, model.R_base, stamp).pose
                s.poses.append(pose)
            pub['shape'].publish(s)

    def core(with_crossing):
        ctrl = HybridController(ControllerConfig())
        rebuilt = ModelBuilder(spacing=2.5e-3).build(
            model.rest, model.normals, model.k_t, model.p_base, model.R_base, tip, origin
        )
        ctrl.surface_crossing = state['crossing'] if with_crossing else None
        return ctrl.step(rebuilt, tip, tip_frame(rebuilt.R_tip, R[:, 2]), target, PERIOD)

    # the crossing towards where the model's free twist would stretch the surface most
    free = core(False)
    jacobian_fast(model)
    rates = np.tensordot(spring_point_rates(model)[:, :2, :], [1.5, -0.5], axes=([1], [0]))
    dirs = [math.cos(a) * e1 + math.sin(a) * e2 for a in np.radians(np.arange(0.0, 360.0, 10.0))]
    u = max(dirs, key=lambda d: (rates @ d) @ free.twist)
    state['crossing'] = origin + 1.9e-3 * u
    bounded = core(True)
    assert bounded.phase == free.phase == 'steer'
    assert bounded.surface_measured == pytest.approx(1.9e-3, rel=1e-6)
    assert free.surface_stretch < 1e-3 and 'surface stretch' in bounded.constrained
    assert np.linalg.norm(bounded.twist - free.twist) > 1e-2 * np.linalg.norm(free.twist)

    def settle_on(ref, timeout, what):
        end = time.monotonic() + timeout
        while not (len(twists) and np.allclose(twist_of(twists.messages[-1]), ref, rtol=1e-4, atol=1e-9)):
            assert time.monotonic() < end, (
                f'timed out waiting for {what}: {twists.messages[-1:]}\n{node.log()}'
            )
            probe.spin_for(PERIOD, stream, PERIOD)

    settle_on(bounded.twist, 20.0, "the core's twist with the tracked crossing")
    n_d = len(diags)
    probe.spin_for(0.3, stream, PERIOD)
    st = status_of(
        probe.wait_for(
            diags,
            lambda m: status_of(m) is not None and values(status_of(m))['phase'] == 'steer',
            after=n_d,
            timeout=5.0,
        )
    )
    assert float(values(st)['surface_measured_mm']) == pytest.approx(1.9, abs=1e-3)
    assert float(values(st)['surface_stretch_mm']) == pytest.approx(1.9, abs=1e-3)
    state['shape'] = False
    settle_on(free.twist, TIMEOUT + 5.0, "the model's twist once the crossing is stale")
    assert node.poll() is None
    assert node.stop() == 0, node.log()
    assert 'Traceback' not in node.log()
