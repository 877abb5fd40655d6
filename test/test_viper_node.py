"""The viper_driver node in a real process on a private localhost graph.

Asserts on what arrives on the topics: the start pose, insertion along the needle
axis once enabled, the watchdog, a NaN command held with an ERROR diagnostic, ~/stop,
and a clean failure on a bad parameter.
"""

import math
import pathlib
import time

import numpy as np
import pytest
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from geometry_msgs.msg import PoseStamped, TwistStamped
from sensor_msgs.msg import JointState
from std_srvs.srv import Trigger

from viper_driver import kinematics as kin

# message support imports lark, which warns about sre_parse / sre_constants (docs/ros.md)
pytestmark = pytest.mark.filterwarnings('ignore:module .sre_:DeprecationWarning')

MODULE = 'viper_driver.driver_node'
CONFIG = pathlib.Path(__file__).resolve().parents[1] / 'config' / 'viper_s650.yaml'
SPEED = 0.01  # m/s along the needle axis
PUBLISH_PERIOD = 0.02  # s (50 Hz command stream)


def position(msg: PoseStamped) -> np.ndarray:
    p = msg.pose.position
    return np.array([p.x, p.y, p.z])


def stamp_s(msg) -> float:
    return msg.header.stamp.sec + msg.header.stamp.nanosec * 1e-9


def driver_status(msg: DiagnosticArray):
    return next((s for s in msg.status if s.name == 'viper_driver'), None)


def test_driver_node_executes_insertion_twists_and_holds_when_told(ros_graph):
    node = ros_graph.start_module('viper_driver', MODULE)
    probe = ros_graph.probe()
    poses = probe.subscribe('/viper/needle_base_pose', PoseStamped, 1)
    diags = probe.subscribe('/diagnostics', DiagnosticArray, 50)
    joints = probe.subscribe('/joint_states', JointState, 10)
    cmd = probe.publisher('/viper/cmd_twist', TwistStamped, 1)

    # --- starts at the IK solution of the default start pose, disabled
    first = probe.wait_for(poses, timeout=20.0)
    assert node.poll() is None, node.log()
    assert first.header.frame_id == 'world'
    cfg = kin.load_config(CONFIG)
    expected = kin.start_pose([0.45, 0.0, 0.22], [0, 0, -1], 0.0, 0.002, 0.126)
    np.testing.assert_allclose(position(first), expected[:3, 3], atol=1e-6)
    js = probe.wait_for(joints, timeout=5.0)
    assert list(js.name) == [f'joint_{i}' for i in range(1, 7)]
    np.testing.assert_allclose(
        kin.needle_base_pose(cfg, np.array(js.position))[:3, 3], expected[:3, 3], atol=1e-6
    )
    probe.wait_until(lambda: cmd.get_subscription_count() >= 1, 10.0, 'the driver subscription')

    def send(vz=SPEED, frame='needle_base'):
        m = TwistStamped()
        m.header.stamp = probe.stamp()
        m.header.frame_id = frame
        m.twist.linear.z = vz
        cmd.publish(m)
        return probe.now()

    # --- disabled: a command is ignored
    probe.spin_for(0.3, send, PUBLISH_PERIOD)
    poses.clear()
    probe.spin_for(0.15)
    assert np.allclose(position(probe.wait_for(poses, timeout=2.0)), expected[:3, 3], atol=1e-9)

    # --- enable, insert for 0.6 s: the needle base moves along its own axis (world -z)
    assert probe.call(Trigger, '/viper_driver/enable').success
    start = position(probe.wait_for(poses, after=len(poses), timeout=2.0))
    last_sent = [0.0]

    def stream():
        last_sent[0] = send()

    probe.spin_for(0.6, stream, PUBLISH_PERIOD)
    t_last = last_sent[0]

    # --- stale: stop publishing; the pose stops changing within 0.2 s
    after_stop = len(poses)
    probe.spin_for(0.5)
    tail = poses.items[after_stop:]
    assert len(tail) > 20
    final = position(tail[-1][1])
    changes = [stamp_s(m) for _, m in tail if not np.allclose(position(m), final, atol=1e-12)]
    assert changes and max(changes) - t_last <= 0.2, max(changes) - t_last if changes else None
    moved = final - start
    axial = -moved[2]  # needle axis = world -z
    assert SPEED * 0.5 < axial < SPEED * (0.6 + 0.2 + 0.05)
    assert np.linalg.norm(moved[:2]) < 1e-3 * axial
    d_ok = driver_status(probe.wait_for(diags, after=len(diags), timeout=2.0))
    assert d_ok.level == DiagnosticStatus.OK
    keys = {kv.key: kv.value for kv in d_ok.values}
    assert keys['enabled'] == 'true' and {'status', 'last_command_age_s'} <= set(keys)

    # --- NaN command: ERROR diagnostic naming it, the pose does not move
    probe.spin_for(0.2, stream, PUBLISH_PERIOD)  # moving again
    n_diag = len(diags)
    send(vz=math.nan)
    bad = probe.wait_for(
        diags,
        lambda m: (s := driver_status(m)) is not None and s.level == DiagnosticStatus.ERROR,
        timeout=2.0,
        after=n_diag,
    )
    assert 'non-finite' in driver_status(bad).message
    probe.spin_for(0.05)
    held = position(probe.wait_for(poses, after=len(poses), timeout=2.0))
    n = len(poses)
    probe.spin_for(0.3)
    assert all(np.array_equal(position(m), held) for m in poses.messages[n:])

    # --- ~/stop while a command stream runs: the robot halts and ignores commands
    probe.spin_for(0.3, stream, PUBLISH_PERIOD)
    moving = position(poses.messages[-1])
    assert not np.allclose(moving, held, atol=1e-6)
    assert probe.call(Trigger, '/viper_driver/stop').success
    probe.spin_for(0.05)
    n = len(poses)
    stopped = position(probe.wait_for(poses, after=n, timeout=2.0))
    probe.spin_for(0.4, stream, PUBLISH_PERIOD)
    assert all(np.array_equal(position(m), stopped) for m in poses.messages[n:])
    last = driver_status(probe.wait_for(diags, after=len(diags), timeout=2.0))
    assert {kv.key: kv.value for kv in last.values}['enabled'] == 'false'

    # --- SIGINT ends it cleanly
    assert node.stop() == 0, node.log()
    assert 'Traceback' not in node.log()


@pytest.mark.parametrize(
    'params, words',
    [
        ({'rate': -5.0}, ['rate', '[1, 1000]']),
        ({'start_insertion_point': [2.0, 0.0, 0.2]}, ['unreachable', 'start_insertion_point']),
    ],
)
def test_bad_parameter_fails_the_start_with_its_name_and_range(ros_graph, params, words):
    node = ros_graph.start_module('viper_driver', MODULE, params=params)
    t0 = time.monotonic()
    code = node.wait(timeout=20.0)
    log = node.log()
    assert code == 2, log
    assert all(w in log for w in words), log
    assert 'Traceback' not in log
    assert time.monotonic() - t0 < 20.0


def test_robot_config_default_comes_from_the_env_var_or_the_repo(monkeypatch, tmp_path):
    from viper_driver.driver_node import default_config_path

    monkeypatch.delenv('NEEDLE_CELL_CONFIG_DIR', raising=False)
    assert pathlib.Path(default_config_path()) == CONFIG
    monkeypatch.setenv('NEEDLE_CELL_CONFIG_DIR', str(tmp_path))
    assert pathlib.Path(default_config_path()) == tmp_path / 'viper_s650.yaml'
