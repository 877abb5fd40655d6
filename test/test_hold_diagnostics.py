"""A node that refuses or holds on an input says which input and why (real processes).

* the controller, its inputs remapped to topics of this test (``/hd/...``): K_T = 0,
  negative, NaN, infinite or above 1e10 on its stiffness input is refused, the
  diagnostic naming the topic as resolved (``/hd/stiffness``), the allowed range and
  the K_T kept; a hold on a stale tracked tip, and on a refused one (NaN quaternion),
  names the tip's topic;
* the driver: a rejected command (NaN, stale) holds with a diagnostic naming its
  command topic;
* the tracker: 10 s of junk camera_info alternating with good camera_info give a
  bounded number of camera_info log lines (throttled per camera), not one a message.
"""

from __future__ import annotations

import json
import math
import re
import time

import pytest
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import PointStamped, PoseArray, PoseStamped, TwistStamped
from rclpy.qos import qos_profile_sensor_data
from rclpy.time import Time
from rosgraph import camera_info_message, pose_message, springs_message
from sensor_msgs.msg import CameraInfo
from std_msgs.msg import Float64
from std_srvs.srv import Trigger

from needle_model.common_node import LATCHED, RELIABLE1
from needle_model.edge import tangent_quaternion
from sim_phantom.render import StereoRenderer
from sim_phantom.scene import load_scene

pytestmark = pytest.mark.filterwarnings('ignore:module .sre_:DeprecationWarning')

NAN, INF = float('nan'), float('inf')
CONTROLLER_REMAPS = {
    '/needle/model/springs': '/hd/springs',
    '/needle/model/stiffness': '/hd/stiffness',
    '/needle/tracked/tip': '/hd/tip',
    '/needle/target': '/hd/target',
    '/viper/needle_base_pose': '/hd/base_pose',
    '/viper/cmd_twist': '/hd/cmd_out',
}


def status_of(msg, name):
    return next((s for s in msg.status if s.name == name), None)


def values(status):
    return {kv.key: kv.value for kv in status.values}


def stamp_at(t: float):
    return Time(nanoseconds=int(round(t * 1e9))).to_msg()


# --------------------------------------------------------------------------- controller


def test_the_controller_names_the_refused_or_stale_input_in_its_diagnostic(ros_graph, cell_state):
    model, tip, R, target = cell_state
    node = ros_graph.start_module(
        'needle_controller',
        'needle_controller.controller_node',
        params={'timeout': 0.3},
        remaps=CONTROLLER_REMAPS,
    )
    probe = ros_graph.probe('hold_probe')
    diags = probe.subscribe('/diagnostics', DiagnosticArray, 500)
    pub = {
        'springs': probe.publisher('/hd/springs', PoseArray, LATCHED),
        'k': probe.publisher('/hd/stiffness', Float64, LATCHED),
        'target': probe.publisher('/hd/target', PointStamped, LATCHED),
        'base': probe.publisher('/hd/base_pose', PoseStamped, RELIABLE1),
        'tip': probe.publisher('/hd/tip', PoseStamped, RELIABLE1),
    }
    for name, p in pub.items():
        probe.wait_until(lambda p=p: p.get_subscription_count() >= 1, 60.0, f'a reader on {name}')

    def controller_status(pred, after, what, timeout=10.0):
        m = probe.wait_for(
            diags,
            lambda m: (st := status_of(m, 'needle_controller')) is not None and pred(st),
            timeout=timeout,
            after=after,
        )
        return status_of(m, 'needle_controller')

    # --- nothing yet: the hold names the first input missing, by its topic
    st = controller_status(lambda s: 'no tracked tip yet' in s.message, 0, 'the first hold')
    assert st.message == 'no tracked tip yet on /hd/tip', st.message

    # --- a good K_T, then junk K_T: each refused, named, the good one kept
    pub['k'].publish(Float64(data=2e4))
    probe.spin_for(0.3)
    junk = [0.0, -0.0, -2e4, NAN, INF, -INF, 1.5e10]
    for v in junk:
        n = len(diags)
        pub['k'].publish(Float64(data=v))
        st = controller_status(
            lambda s: s.message.startswith('input /hd/stiffness refused'), n, f'the refusal of K_T = {v!r}'
        )
        assert st.message == (
            f'input /hd/stiffness refused: K_T = {v!r}: allowed 0 < K_T <= 1e+10 '
            'N/m^2 (previous 20000.0 kept)'
        ), st.message
        assert st.level == b'\x01'
        vals = values(st)
        assert vals['refused_input'] == '/hd/stiffness'
        assert vals['last_refused'] == st.message.split('refused: ', 1)[1]
    stats = json.loads(probe.call(Trigger, '/needle_controller/stats').message)
    assert stats['refused_inputs'] == {'stiffness': len(junk)}, stats
    assert stats['callback_errors'] == 0

    # --- a complete state but a tracked tip 1 s old: the hold names the tip's topic
    tgt = PointStamped()
    tgt.header.frame_id = 'world'
    tgt.point.x, tgt.point.y, tgt.point.z = (float(v) for v in target)
    pub['target'].publish(tgt)
    q_tip = tangent_quaternion(R[:, 2])

    def tip_msg(t, q=q_tip):
        m = PoseStamped()
        m.header.stamp, m.header.frame_id = stamp_at(t), 'world'
        m.pose.position.x, m.pose.position.y, m.pose.position.z = (float(v) for v in tip)
        m.pose.orientation.x, m.pose.orientation.y, m.pose.orientation.z, m.pose.orientation.w = q
        return m

    def stream(tip_age=None, q=q_tip):
        now = probe.now()
        pub['springs'].publish(springs_message(model, stamp_at(now)))
        pub['base'].publish(pose_message(model.p_base, model.R_base, stamp_at(now)))
        if tip_age is not None:
            pub['tip'].publish(tip_msg(now - tip_age, q))

    n = len(diags)
    probe.spin_for(1.0, lambda: stream(tip_age=1.0), 1 / 30)
    st = controller_status(lambda s: 'tracked tip stale' in s.message, n, 'the stale hold')
    assert re.fullmatch(
        r'tracked tip stale: the last on /hd/tip is 1\.\d{3} s old \(timeout 0\.3 s\)', st.message
    ), st.message
    assert values(st)['phase'] == 'hold'

    # --- a fresh tip with a NaN quaternion: refused (WARN), and the period holds on it
    # (ERROR), both naming the tip's topic
    n = len(diags)
    probe.spin_for(1.0, lambda: stream(tip_age=0.0, q=(NAN, 0.0, 0.0, 1.0)), 1 / 30)
    seen = {
        (s.level, s.message, values(s)['phase'])
        for m in diags.messages[n:]
        if (s := status_of(m, 'needle_controller')) is not None
    }
    why = 'tracked tip: pose has NaN or infinite values'
    assert (b'\x01', f'input /hd/tip refused: {why}: the robot holds', 'hold') in seen, seen
    assert (b'\x02', f'input /hd/tip refused: {why}', 'hold') in seen, seen
    assert node.poll() is None, node.log()
    assert node.stop() == 0 and 'Traceback' not in node.log(), node.log()


# --------------------------------------------------------------------------- driver


def test_the_driver_names_its_command_topic_when_it_holds(ros_graph):
    node = ros_graph.start_module(
        'viper_driver',
        'viper_driver.driver_node',
        params={'start_enabled': True},
        remaps={'/viper/cmd_twist': '/hd/cmd'},
    )
    probe = ros_graph.probe('driver_hold_probe')
    diags = probe.subscribe('/diagnostics', DiagnosticArray, 500)
    cmd = probe.publisher('/hd/cmd', TwistStamped, RELIABLE1, wait_for_subscribers=1, timeout=60.0)

    def driver_status(pred, after, what):
        m = probe.wait_for(
            diags,
            lambda m: (st := status_of(m, 'viper_driver')) is not None and pred(st),
            timeout=10.0,
            after=after,
        )
        return status_of(m, 'viper_driver')

    # idle (no command): the watchdog's hold names the input it waits for
    st = driver_status(lambda s: values(s)['status'] == 'idle', 0, 'idle')
    assert st.message.startswith('/hd/cmd: idle: no command within'), st.message
    assert values(st)['input'] == '/hd/cmd'
    for case, twist, age, words in (
        ('NaN', (NAN, 0.0, 0.0), 0.0, 'non-finite twist component'),
        ('stale', (0.0, 0.0, 0.001), 1.0, 'stale: stamp 1.0'),
    ):
        n = len(diags)
        m = TwistStamped()
        m.header.stamp, m.header.frame_id = stamp_at(probe.now() - age), 'needle_base'
        m.twist.linear.x, m.twist.linear.y, m.twist.linear.z = twist
        cmd.publish(m)
        st = driver_status(lambda s: values(s)['status'] == 'rejected', n, case)
        assert st.message.startswith(f'/hd/cmd: command rejected, holding: {words}'), (case, st.message)
        assert values(st)['input'] == '/hd/cmd' and st.level == b'\x02'
    assert re.search(r'/hd/cmd: command rejected, holding: non-finite', node.log()), node.log()
    assert node.stop() == 0 and 'Traceback' not in node.log(), node.log()


# --------------------------------------------------------------------------- tracker


JUNK_S = 10.0
THROTTLE_S = 2.0  # stereo_tracker.tracker_node.LOG_THROTTLE_S


def test_junk_camera_info_gives_a_bounded_number_of_log_lines(ros_graph):
    scene = load_scene('config/scenes/default.yaml')
    cams = {c.name: c for c in StereoRenderer(scene).cameras}
    node = ros_graph.start_module('stereo_tracker', 'stereo_tracker.tracker_node')
    probe = ros_graph.probe('camera_info_probe')
    pubs = {
        s: probe.publisher(
            f'/stereo/{s}/camera_info',
            CameraInfo,
            qos_profile_sensor_data,
            wait_for_subscribers=1,
            timeout=60.0,
        )
        for s in cams
    }
    probe.wait_until(
        lambda: 'waiting for /stereo' in node.log() or node.poll() is not None, 60.0, 'the tracker ready'
    )
    n0 = len(node.log().splitlines())
    sent = junk_sent = 0
    end = time.monotonic() + JUNK_S
    k = 0
    while time.monotonic() < end:
        for side, cam in cams.items():
            # junk, then the good one again: each good one after a junk one is a change
            junk = {'p': [NAN] + list(cam.camera_info_dict()['p'])[1:]} if k % 2 == 0 else {}
            pubs[side].publish(camera_info_message(cam, probe.stamp(), f'{cam.name}_camera', **junk))
            sent += 1
        junk_sent += k % 2 == 0  # junk per camera (the first round is junk: ceil(rounds / 2))
        k += 1
        probe.spin_for(1 / 60)
    probe.spin_for(0.5)
    stats = json.loads(probe.call(Trigger, '/stereo_tracker/stats').message)
    lines = [ln for ln in node.log().splitlines()[n0:] if 'camera' in ln]
    refused = {s: stats['refused_inputs'].get(f'{s} camera_info', 0) for s in cams}
    # the junk arrived (best effort: most of it) and was refused ...
    junk_per_camera = junk_sent
    assert all(junk_per_camera >= r >= 0.5 * junk_per_camera for r in refused.values()), (refused, sent)
    # ... and logged at most once per THROTTLE_S per camera and kind (refused, usable)
    bound = 2 * len(cams) * (math.floor(JUNK_S / THROTTLE_S) + 1)
    assert 2 * len(cams) <= len(lines) <= bound, (len(lines), bound, lines)
    assert node.poll() is None and stats['callback_errors'] == 0
    assert node.stop() == 0 and 'Traceback' not in node.log()
    print(
        f'\ntracker: {sent} camera_info in {JUNK_S:g} s (half junk), refused {refused}, '
        f'{len(lines)} camera_info log lines (bound {bound})'
    )
