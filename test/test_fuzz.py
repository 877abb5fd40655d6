"""Bad messages on every input topic of every node (real processes).

The five nodes run on one private graph, each with its inputs remapped to a topic of
its own (``/fz/<node>/...``) so that only the probe talks to it, and the controller's
output remapped away from the driver. The probe then sends, to every input of every
node, the bad messages of its type: NaN and infinite numbers, empty arrays, one-point
PoseArrays, wrong or empty frame_id, stamps 100 s in the future, 100 s in the past and
zero, images of the wrong size, step or encoding, unusable camera_info, absurd
magnitudes (each message three times). Then:

* no node crashed, none caught an unexpected exception (``callback_errors`` of
  ``~/stats`` is 0: every bad input was refused by a check, not by luck);
* each node published a WARN/ERROR diagnostic, and logged, throttled (fewer log lines
  than bad messages);
* the robot never moved: the enabled driver's pose never changed, the controller's
  every twist is exactly zero, no tracked tip came out of the tracker, the model and
  the truth stayed finite.

What was tried is counted (printed with ``-s``, and asserted).
"""

from __future__ import annotations

import json
import math
import re
import time

import numpy as np
import pytest
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import PointStamped, Pose, PoseArray, PoseStamped, TwistStamped
from rclpy.qos import QoSProfile, ReliabilityPolicy
from rosgraph import camera_info_message, springs_message
from sensor_msgs.msg import CameraInfo, Image, JointState
from std_msgs.msg import Float64
from std_srvs.srv import Trigger

from needle_model.common_node import LATCHED, RELIABLE1, SENSOR
from needle_model.edge import fill_pose
from sim_phantom.physics import start_base_pose
from sim_phantom.render import StereoRenderer
from sim_phantom.scene import load_scene

pytestmark = pytest.mark.filterwarnings('ignore:module .sre_:DeprecationWarning')

SCENE = load_scene('config/scenes/default.yaml')
REPEAT = 3
DEEP = QoSProfile(depth=500, reliability=ReliabilityPolicy.RELIABLE)
NAN, INF = float('nan'), float('inf')

# node -> (module, params, {standard input topic: remapped})
NODES = {
    'sim_phantom': (
        'sim_phantom.phantom_node',
        {},
        {'/viper/needle_base_pose': '/fz/phantom/needle_base_pose'},
    ),
    'viper_driver': (
        'viper_driver.driver_node',
        {'start_enabled': True},
        {'/viper/cmd_twist': '/fz/driver/cmd_twist'},
    ),
    'stereo_tracker': (
        'stereo_tracker.tracker_node',
        {},
        {
            '/stereo/left/image_raw': '/fz/tracker/left/image_raw',
            '/stereo/right/image_raw': '/fz/tracker/right/image_raw',
            '/stereo/left/camera_info': '/fz/tracker/left/camera_info',
            '/stereo/right/camera_info': '/fz/tracker/right/camera_info',
        },
    ),
    'model_update': (
        'needle_model.model_update_node',
        {},
        {
            '/needle/tracked/shape': '/fz/model/tracked/shape',
            '/needle/tracked/tip': '/fz/model/tracked/tip',
            '/viper/needle_base_pose': '/fz/model/needle_base_pose',
            '/needle/target': '/fz/model/target',
        },
    ),
    'needle_controller': (
        'needle_controller.controller_node',
        {},
        {
            '/needle/model/springs': '/fz/ctrl/springs',
            '/needle/model/stiffness': '/fz/ctrl/stiffness',
            '/needle/model/entry': '/fz/ctrl/entry',
            '/needle/tracked/tip': '/fz/ctrl/tracked/tip',
            '/needle/tracked/shape': '/fz/ctrl/tracked/shape',
            '/needle/target': '/fz/ctrl/target',
            '/viper/needle_base_pose': '/fz/ctrl/needle_base_pose',
            '/joint_states': '/fz/ctrl/joint_states',
            '/viper/cmd_twist': '/fz/ctrl/cmd_twist_out',
        },
    ),
}
INPUTS = {  # remapped topic -> (node, type, qos)
    '/fz/phantom/needle_base_pose': ('sim_phantom', PoseStamped, RELIABLE1),
    '/fz/driver/cmd_twist': ('viper_driver', TwistStamped, RELIABLE1),
    '/fz/tracker/left/image_raw': ('stereo_tracker', Image, SENSOR),
    '/fz/tracker/right/image_raw': ('stereo_tracker', Image, SENSOR),
    '/fz/tracker/left/camera_info': ('stereo_tracker', CameraInfo, SENSOR),
    '/fz/tracker/right/camera_info': ('stereo_tracker', CameraInfo, SENSOR),
    '/fz/model/tracked/shape': ('model_update', PoseArray, RELIABLE1),
    '/fz/model/tracked/tip': ('model_update', PoseStamped, RELIABLE1),
    '/fz/model/needle_base_pose': ('model_update', PoseStamped, RELIABLE1),
    '/fz/model/target': ('model_update', PointStamped, LATCHED),
    '/fz/ctrl/springs': ('needle_controller', PoseArray, LATCHED),
    '/fz/ctrl/stiffness': ('needle_controller', Float64, LATCHED),
    '/fz/ctrl/entry': ('needle_controller', PointStamped, LATCHED),
    '/fz/ctrl/tracked/tip': ('needle_controller', PoseStamped, RELIABLE1),
    '/fz/ctrl/tracked/shape': ('needle_controller', PoseArray, RELIABLE1),
    '/fz/ctrl/target': ('needle_controller', PointStamped, LATCHED),
    '/fz/ctrl/needle_base_pose': ('needle_controller', PoseStamped, RELIABLE1),
    '/fz/ctrl/joint_states': ('needle_controller', JointState, RELIABLE1),
}


# --------------------------------------------------------------------------- bad messages


def _stamp(now, dt=0.0):
    from rclpy.time import Time

    t = max(0.0, now + dt)
    return Time(nanoseconds=int(round(t * 1e9))).to_msg()


def _header(msg, now, frame='world', dt=0.0, zero=False):
    msg.header.frame_id = frame
    msg.header.stamp = _stamp(0.0) if zero else _stamp(now, dt)
    return msg


HEADER_CASES = {  # name -> header arguments (every stamped type gets these)
    'wrong frame_id': dict(frame='camera'),
    'empty frame_id': dict(frame=''),
    'stamp 100 s in the future': dict(dt=100.0),
    'stamp 100 s in the past': dict(dt=-100.0),
    'stamp zero': dict(zero=True),
}


def pose_cases(frame='world'):
    p0, R0 = start_base_pose(SCENE)

    def make(p=p0, q=None, **h):
        def build(now):
            m = _header(PoseStamped(), now, **{'frame': frame, **h})
            fill_pose(m.pose, p0, R0)
            m.pose.position.x, m.pose.position.y, m.pose.position.z = (float(v) for v in p)
            if q is not None:
                o = m.pose.orientation
                o.x, o.y, o.z, o.w = q
            return m

        return build

    cases = {
        'NaN position': make(p=[NAN, 0.0, 0.2]),
        'infinite position': make(p=[INF, 0.0, -INF]),
        'NaN quaternion': make(q=(NAN, 0.0, 0.0, 1.0)),
        'zero quaternion': make(q=(0.0, 0.0, 0.0, 0.0)),
        'non-unit quaternion': make(q=(0.0, 0.0, 0.0, 7.0)),
        'position 1e300 m': make(p=[1e300, 0.0, 0.0]),
        'jump of 1 m': make(p=p0 + [1.0, 0.0, 0.0]),
    }
    cases.update({k: make(**h) for k, h in HEADER_CASES.items()})
    return cases


def twist_cases():
    def make(v=(0.0, 0.0, 0.01), w=(0.0, 0.0, 0.0), **h):
        def build(now):
            m = _header(TwistStamped(), now, **{'frame': 'needle_base', **h})
            m.twist.linear.x, m.twist.linear.y, m.twist.linear.z = v
            m.twist.angular.x, m.twist.angular.y, m.twist.angular.z = w
            return m

        return build

    cases = {
        'NaN linear': make(v=(NAN, 0.0, 0.0)),
        'infinite angular': make(w=(0.0, 0.0, INF)),
        '1e6 m/s': make(v=(0.0, 0.0, 1e6)),
        '100 rad/s': make(w=(100.0, 0.0, 0.0)),
        '1e300 m/s': make(v=(1e300, -1e300, 0.0)),
    }
    cases.update({k: make(**h) for k, h in HEADER_CASES.items()})
    return cases


def pose_array_cases():
    def make(points, q=(0.0, 0.0, 0.0, 1.0), **h):
        def build(now):
            m = _header(PoseArray(), now, **h)
            for p in points:
                pose = Pose()
                pose.position.x, pose.position.y, pose.position.z = (float(v) for v in p)
                o = pose.orientation
                o.x, o.y, o.z, o.w = q
                m.poses.append(pose)
            return m

        return build

    line = [[0.45, 0.0, 0.22 - 0.001 * k] for k in range(10)]
    cases = {
        'empty': make([]),
        'one point': make(line[:1]),
        'NaN point': make(line[:4] + [[NAN, 0.0, 0.2]] + line[5:]),
        'infinite point': make(line[:3] + [[0.45, INF, 0.2]]),
        'zero quaternions': make(line, q=(0.0, 0.0, 0.0, 0.0)),
        '2000 points': make([[0.45, 0.0, 0.22 - 1e-5 * k] for k in range(2000)]),
    }
    cases.update({k: make(line, **h) for k, h in HEADER_CASES.items()})
    return cases


def point_cases():
    def make(p=(0.45, 0.0, 0.19), **h):
        def build(now):
            m = _header(PointStamped(), now, **h)
            m.point.x, m.point.y, m.point.z = (float(v) for v in p)
            return m

        return build

    cases = {'NaN point': make(p=(NAN, 0.0, 0.19)), 'infinite point': make(p=(0.45, -INF, 0.19))}
    cases.update({k: make(**h) for k, h in HEADER_CASES.items()})
    return cases


def float_cases():
    return {
        name: (lambda now, v=v: Float64(data=v))
        for name, v in (('NaN', NAN), ('+inf', INF), ('-inf', -INF), ('negative', -2e4), ('1e300', 1e300))
    }


def joint_state_cases():
    names = [f'joint_{i}' for i in range(1, 7)]

    def make(name=names, pos=(0.0, 0.0, 0.0, 0.0, 0.0, 0.5), **h):
        def build(now):
            m = _header(JointState(), now, **{'frame': '', **h})
            m.name, m.position = list(name), [float(v) for v in pos]
            return m

        return build

    cases = {
        'NaN J6': make(pos=(0.0,) * 5 + (NAN,)),
        'infinite J6': make(pos=(0.0,) * 5 + (INF,)),
        'no joint_6': make(name=names[:5], pos=(0.0,) * 5),
        'empty': make(name=[], pos=()),
        'fewer positions than names': make(pos=(0.0, 0.0)),
        'J6 1e300 rad': make(pos=(0.0,) * 5 + (1e300,)),
    }
    cases.update({k: make(**h) for k, h in HEADER_CASES.items() if k != 'empty frame_id'})
    return cases


def image_cases():
    def make(w=640, h=480, enc='mono8', step=None, nbytes=None, dt=0.0, zero=False, frame='left_camera'):
        def build(now):
            m = _header(Image(), now, frame=frame, dt=dt, zero=zero)
            m.width, m.height, m.encoding = w, h, enc
            m.step = w if step is None else step
            n = m.step * h if nbytes is None else nbytes
            m.data = bytes(min(n, 640 * 480 * 4))
            return m

        return build

    return {
        'wrong size (320x240 for a 640x480 camera)': make(w=320, h=240),
        'empty (0x0)': make(w=0, h=0),
        'data shorter than step x height': make(nbytes=1000),
        'step smaller than width': make(step=100),
        'encoding yuv422': make(enc='yuv422'),
        'encoding 32FC1': make(enc='32FC1', step=640 * 4),
        'encoding garbage': make(enc='#!?'),
        'width 1e9 with no data': make(w=1_000_000_000, h=1_000_000_000, nbytes=10),
        'stamp 100 s in the future': make(dt=100.0),
        'stamp 100 s in the past': make(dt=-100.0),
        'stamp zero': make(zero=True),
        # serialized bytes that are not an Image (the tracker takes images raw)
        'bytes: not CDR': lambda now: b'\x07' * 64,
        'bytes: cut after the encoding': lambda now: _raw_image(now)[:60],
        'bytes: data length past the end': lambda now: _raw_image(now)[:-1000],
    }


def _raw_image(now):
    from builtin_interfaces.msg import Time

    from needle_model.edge import image_cdr

    sec = int(now)
    return image_cdr(
        Time(sec=sec, nanosec=int((now - sec) * 1e9)), 'left_camera', np.zeros((480, 640), np.uint8)
    )


def camera_info_cases(cam):
    good = cam.camera_info_dict()

    def make(**change):
        def build(now):
            return camera_info_message(cam, _stamp(now), 'left_camera', **change)

        return build

    return {
        'NaN in P': make(p=[NAN] + list(good['p'])[1:]),
        'zero K': make(k=[0.0] * 9),
        'width 0': make(width=0),
        'D of 3 values (plumb_bob)': make(d=[0.1, 0.2, 0.3]),
        'unknown distortion model': make(distortion_model='fisheye_of_doom'),
        'infinite R': make(r=[INF] * 9),
    }


def good_camera_info(cam, now):
    d = cam.camera_info_dict()
    m = _header(CameraInfo(), now, frame=f'{cam.name}_camera')
    m.width, m.height, m.distortion_model = int(d['width']), int(d['height']), d['distortion_model']
    m.d, m.k, m.r, m.p = (
        [float(v) for v in d['d']],
        [float(v) for v in d['k']],
        [float(v) for v in d['r']],
        [float(v) for v in d['p']],
    )
    return m


def plan():
    """(remapped topic, case name, builder) for every bad message tried."""
    cams = {c.name: c for c in StereoRenderer(SCENE).cameras}
    by_type = {
        PoseStamped: pose_cases,
        TwistStamped: twist_cases,
        PoseArray: pose_array_cases,
        PointStamped: point_cases,
        Float64: float_cases,
        Image: image_cases,
        JointState: joint_state_cases,
    }
    out = []
    for topic, (_, mtype, _) in INPUTS.items():
        if mtype is CameraInfo:
            side = 'left' if '/left/' in topic else 'right'
            cases = camera_info_cases(cams[side])
        else:
            cases = by_type[mtype]()
        out += [(topic, name, build) for name, build in cases.items()]
    return out, cams


# --------------------------------------------------------------------------- the test


def test_bad_messages_on_every_input_never_crash_a_node_nor_move_the_robot(ros_graph):
    procs = {
        name: ros_graph.start_module(name, module, params=params, remaps=remaps)
        for name, (module, params, remaps) in NODES.items()
    }
    probe = ros_graph.probe('fuzzer')
    poses = probe.subscribe('/viper/needle_base_pose', PoseStamped, DEEP)
    twists = probe.subscribe('/fz/ctrl/cmd_twist_out', TwistStamped, DEEP)
    tracked = probe.subscribe('/needle/tracked/tip', PoseStamped, DEEP)
    springs = probe.subscribe('/needle/model/springs', PoseArray, LATCHED)
    truth = probe.subscribe('/phantom/needle_truth', PoseArray, 100)
    diags = probe.subscribe('/diagnostics', DiagnosticArray, 1000)
    pubs = {t: probe.publisher(t, mtype, qos) for t, (_, mtype, qos) in INPUTS.items()}
    for t, pub in pubs.items():
        probe.wait_until(lambda pub=pub: pub.get_subscription_count() >= 1, 60.0, f'a reader on {t}')
    probe.wait_for(poses, timeout=30.0)
    probe.wait_until(lambda: len(twists) > 3 and len(truth) > 3, 30.0, 'the controller and phantom')
    for name, p in procs.items():
        assert p.poll() is None, p.log()
    assert probe.call(Trigger, '/viper_driver/enable').success  # armed: any move would show
    log_lines0 = {n: len(p.log().splitlines()) for n, p in procs.items()}
    pose0 = poses.messages[-1]
    cases, cams = plan()
    diags.clear()

    # the tracker needs its cameras to look at the images at all
    for side in ('left', 'right'):
        pubs[f'/fz/tracker/{side}/camera_info'].publish(good_camera_info(cams[side], probe.now()))
    probe.spin_for(0.3)
    sent = {n: 0 for n in NODES}
    tried = {}
    # images before camera_info cases (these break the cameras)
    order = sorted(cases, key=lambda c: c[0].endswith('camera_info'))
    for topic, name, build in order:
        node = INPUTS[topic][0]
        for _ in range(REPEAT):
            pubs[topic].publish(build(probe.now()))
            sent[node] += 1
            # paced: the readers keep one message (depth 1), each must be taken first
            probe.spin_for(0.04 if INPUTS[topic][1] is Image else 0.02)
        probe.spin_for(0.03)
        tried.setdefault(node, []).append(f'{topic.split("/fz/")[1]}: {name}')
    probe.spin_for(1.5)

    # --- nobody crashed, nobody needed its last line of defence
    stats = {}
    for name, p in procs.items():
        assert p.poll() is None, f'{name} died:\n{p.log()}'
        res = probe.call(Trigger, f'/{name}/stats')
        stats[name] = json.loads(res.message)
        assert stats[name]['callback_errors'] == 0, (name, p.log())
        assert 'Traceback' not in p.log(), p.log()
    # --- each node said so on /diagnostics and in its log, throttled
    warned = {}
    for m in diags.messages:
        for st in m.status:
            if st.level[0] >= 1:
                warned.setdefault(st.name, []).append(st.message)
    for name in NODES:
        assert warned.get(name), f'no WARN/ERROR diagnostic from {name}'
        lines = procs[name].log().splitlines()[log_lines0[name] :]
        logged = [ln for ln in lines if re.match(r'\[(WARN|ERROR)\]', ln)]
        assert logged, f'{name} logged nothing'
        assert len(logged) < sent[name], f'{name}: {len(logged)} log lines for {sent[name]} bad messages'
    # --- the robot never moved
    assert all(np.array_equal(_pose(m), _pose(pose0)) for m in poses.messages[-200:]), 'the base moved'
    assert len(twists) > 30 and all(not np.any(_twist(m)) for m in twists.messages), 'a non-zero twist'
    assert len(tracked) == 0, 'the tracker published a tip from garbage'
    for m in springs.messages:
        assert all(math.isfinite(v) for q in m.poses for v in (q.position.x, q.position.y, q.position.z))
    tip = truth.messages[-1].poses[-1].position
    tip0 = truth.messages[0].poses[-1].position
    assert math.dist((tip.x, tip.y, tip.z), (tip0.x, tip0.y, tip0.z)) < 1e-9
    for name, p in procs.items():
        assert p.stop() == 0, p.log()

    total = sum(len(v) for v in tried.values())
    refused = {n: f'{sum(s["refused_inputs"].values())}/{sent[n]}' for n, s in stats.items()}
    print(
        f'\nfuzz: {total} bad-message cases x {REPEAT} = {total * REPEAT} messages on '
        f'{len(INPUTS)} input topics of {len(NODES)} nodes; refused at the edge: {refused}; '
        f'diagnostics WARN/ERROR: { {n: len(v) for n, v in warned.items()} }'
    )
    for node, items in tried.items():
        print(f'  {node} ({len(items)}): ' + '; '.join(items))
    assert total == len(cases) >= 100


def _pose(m):
    p, q = m.pose.position, m.pose.orientation
    return np.array([p.x, p.y, p.z, q.x, q.y, q.z, q.w])


def _twist(m):
    t = m.twist
    return np.array([t.linear.x, t.linear.y, t.linear.z, t.angular.x, t.angular.y, t.angular.z])


# --------------------------------------------------------------------------- while steering


def test_bad_messages_while_steering_never_make_the_controller_move_more(ros_graph):
    """The controller steering on a valid state (30 mm into K_T = 2e4, target 6 mm off),
    then, one input at a time, 0.2 s of bad messages in place of the good ones: every
    twist stays finite, within max_linear / max_angular and no larger than the steering
    twist of the valid state; no exception, no crash."""
    from needle_model.demo import insert_straight
    from needle_model.edge import tangent_quaternion

    for _, _, model in insert_straight(2e4, 0.03, step=2e-4):
        pass
    tip, R = model.tip_pose()
    a = math.radians(135.0)
    target = tip + R @ np.array([0.006 * math.sin(a), -0.006 * math.cos(a), 0.02])
    node = ros_graph.start_module('needle_controller', 'needle_controller.controller_node')
    probe = ros_graph.probe('steering_fuzzer')
    twists = probe.subscribe('/viper/cmd_twist', TwistStamped, DEEP)
    topics = {
        '/needle/model/springs': (PoseArray, LATCHED),
        '/needle/model/stiffness': (Float64, LATCHED),
        '/needle/target': (PointStamped, LATCHED),
        '/needle/tracked/tip': (PoseStamped, RELIABLE1),
        '/viper/needle_base_pose': (PoseStamped, RELIABLE1),
    }
    pubs = {t: probe.publisher(t, mt, qos) for t, (mt, qos) in topics.items()}
    for t, pub in pubs.items():
        probe.wait_until(lambda pub=pub: pub.get_subscription_count() >= 1, 30.0, f'a reader on {t}')

    def good(topic, now):
        if topic == '/needle/model/springs':
            return springs_message(model, _stamp(now))
        if topic == '/needle/model/stiffness':
            return Float64(data=float(model.k_t))
        if topic == '/needle/target':
            m = _header(PointStamped(), now)
            m.point.x, m.point.y, m.point.z = (float(v) for v in target)
            return m
        m = _header(PoseStamped(), now)
        if topic == '/viper/needle_base_pose':
            fill_pose(m.pose, model.p_base, model.R_base)
        else:
            m.pose.position.x, m.pose.position.y, m.pose.position.z = (float(v) for v in tip)
            (m.pose.orientation.x, m.pose.orientation.y, m.pose.orientation.z, m.pose.orientation.w) = (
                tangent_quaternion(R[:, 2])
            )
        return m

    def stream(seconds, bad_topic=None, bad=None):
        end = time.monotonic() + seconds
        while time.monotonic() < end:
            now = probe.now()
            for t, pub in pubs.items():
                if t == bad_topic:
                    pub.publish(bad(now))
                elif t in ('/needle/model/springs', '/needle/tracked/tip', '/viper/needle_base_pose'):
                    pub.publish(good(t, now))
            probe.spin_for(0.03)

    for t in ('/needle/model/stiffness', '/needle/target'):
        pubs[t].publish(good(t, probe.now()))
    stream(1.0)
    probe.wait_until(lambda: any(np.any(_twist(m)) for m in twists.messages), 30.0, 'steering')
    stream(1.0)
    steering = max(np.linalg.norm(_twist(m)[:3]) for m in twists.messages)
    steering_w = max(np.linalg.norm(_twist(m)[3:]) for m in twists.messages)
    by_type = {
        PoseStamped: pose_cases,
        PoseArray: pose_array_cases,
        PointStamped: point_cases,
        Float64: float_cases,
    }

    def cases_of(t, mtype):
        """The bad values of the type; the bad headers on the good message of the topic."""
        out = {k: v for k, v in by_type[mtype]().items() if k not in HEADER_CASES}
        if mtype is not Float64:
            for k, h in HEADER_CASES.items():

                def build(now, t=t, h=h):
                    m = good(t, now)
                    _header(m, now, **h)
                    return m

                out[k] = build
        return out

    tried = 0
    worst = {}
    bad = []
    for t, (mtype, _) in topics.items():
        for name, build in cases_of(t, mtype).items():
            n = len(twists)
            stream(0.2, t, build)
            tried += 1
            stream(0.3)
            pubs['/needle/model/stiffness'].publish(good('/needle/model/stiffness', probe.now()))
            pubs['/needle/target'].publish(good('/needle/target', probe.now()))
            w = np.array([_twist(m) for m in twists.messages[n:]])
            assert w.size and np.all(np.isfinite(w)), (t, name)
            v, om = np.linalg.norm(w[:, :3], axis=1).max(), np.linalg.norm(w[:, 3:], axis=1).max()
            worst[f'{t} {name}'] = (v, om)
            if not (v <= steering * 1.05 and v <= 0.05 and om <= steering_w * 1.05 and om <= 1.0):
                bad.append((t, name, round(v * 1e3, 3), round(om, 3)))
    assert not bad, (
        f'moved more than when steering (mm/s {steering * 1e3:.3f}, rad/s {steering_w:.3f}): {bad}'
    )
    assert node.poll() is None, node.log()
    st = json.loads(probe.call(Trigger, '/needle_controller/stats').message)
    assert st['callback_errors'] == 0, node.log()
    assert node.stop() == 0 and 'Traceback' not in node.log()
    print(
        f'\nwhile steering ({steering * 1e3:.3f} mm/s, {steering_w:.3f} rad/s): {tried} bad-message '
        f'cases, largest twist during them {max(v for v, _ in worst.values()) * 1e3:.3f} mm/s, '
        f'{max(o for _, o in worst.values()):.3f} rad/s; refused {sum(st["refused_inputs"].values())}'
    )
    assert tried >= 40
