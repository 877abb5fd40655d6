"""scripts/replay.py: a recorded cell run replayed into a fresh stereo tracker gives the
tips the tracker published live; the latched target replayed latched (its recorded
QoS); the recorded timing scaled by --rate from --start (the player's arithmetic on a
fake clock); the QoS rules; and clear errors (exit 2) for a missing, unreadable or
killed bag, an unknown topic and bad options, exit 130 on Ctrl+C."""

import importlib.util
import os
import pathlib
import signal
import subprocess
import sys
import time

import numpy as np
import pytest
from geometry_msgs.msg import PointStamped, PoseStamped, TwistStamped
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy
from rclpy.serialization import serialize_message
from rosbags.highlevel import AnyReader
from rosbags.interfaces import Qos, QosDurability, QosHistory, QosLiveliness, QosReliability, QosTime
from rosgraph_msgs.msg import Clock

pytestmark = pytest.mark.filterwarnings('ignore:module .sre_:DeprecationWarning')
ROOT = pathlib.Path(__file__).resolve().parents[1]
RECORD = [sys.executable, str(ROOT / 'scripts' / 'record.py')]
REPLAY = [sys.executable, str(ROOT / 'scripts' / 'replay.py')]
CAMERAS = (
    '/stereo/left/image_raw',
    '/stereo/right/image_raw',
    '/stereo/left/camera_info',
    '/stereo/right/camera_info',
)
TIP = '/needle/tracked/tip'
INF = QosTime(9223372036, 854775807)
LATCHED_OFFER = Qos(
    QosHistory.UNKNOWN,
    0,
    QosReliability.RELIABLE,
    QosDurability.TRANSIENT_LOCAL,
    INF,
    INF,
    QosLiveliness.AUTOMATIC,
    INF,
    False,
)
SENSOR_OFFER = Qos(
    QosHistory.UNKNOWN,
    0,
    QosReliability.BEST_EFFORT,
    QosDurability.VOLATILE,
    INF,
    INF,
    QosLiveliness.AUTOMATIC,
    INF,
    False,
)
#: the tracker processes every pair it receives, in order (no pair dropped for a newer
#: one, none lost to a full queue): its output is then a function of its input alone,
#: what a replay must reproduce
EVERY_PAIR = {'drain': 'all', 'queue_size': 100, 'image_depth': 50}


def _module(name):
    spec = importlib.util.spec_from_file_location(name, ROOT / 'scripts' / f'{name}.py')
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def _point_bag(path, n=6, n_twists=6, dt_ns=200_000_000, qos=(LATCHED_OFFER,), storage='mcap'):
    """A small bag: ``n`` /needle/target points (x = index) every ``dt_ns`` from its
    start, offered with ``qos``; ``n_twists`` /viper/cmd_twist (no offer recorded), every
    ``dt_ns`` too, 1 ns after the targets'."""
    rec = _module('record')
    bag = rec.BagRecorder(path, storage)
    bag.add('/needle/target', 'geometry_msgs/msg/PointStamped', list(qos))
    bag.add('/viper/cmd_twist', 'geometry_msgs/msg/TwistStamped')
    t0 = 1_700_000_000 * 10**9
    for k in range(max(n, n_twists)):
        if k < n:
            m = PointStamped()
            m.point.x = float(k)
            bag.write('/needle/target', t0 + k * dt_ns, serialize_message(m))
        if k < n_twists:
            tw = TwistStamped()
            tw.twist.linear.x = float(k)
            bag.write('/viper/cmd_twist', t0 + k * dt_ns + 1, serialize_message(tw))
    bag.close()
    return t0


# --------------------------------------------------------------------------- offline


class FakeTime:
    def __init__(self):
        self.t = 100.0

    def now(self):
        return self.t

    def sleep(self, s):
        assert s >= 0
        self.t += s


def test_the_player_keeps_the_recorded_timing_scaled_by_the_rate():
    """Messages 0.2 s apart in the bag, played at rate 2 from bag time 0.3 s: each is
    published 0.1 s after the one before, the first at once; /clock ticks carry the bag
    time and never run ahead of the next message; the last clock is the last message."""
    rp = _module('replay')
    ft = FakeTime()
    out, clocks = [], []
    player = rp.Player(rate=2.0, clock_period=0.01, now=ft.now, sleep=ft.sleep)
    msgs = [('/a', 300_000_000 + k * 200_000_000, b'%d' % k) for k in range(5)]
    n = player.play(
        iter(msgs), 300_000_000, lambda t, d: out.append((ft.t, t, d)), lambda ns: clocks.append((ft.t, ns))
    )
    assert n == 5 and [d for _, _, d in out] == [b'0', b'1', b'2', b'3', b'4']
    times = np.array([t for t, _, _ in out]) - 100.0
    assert np.allclose(times, [0.0, 0.1, 0.2, 0.3, 0.4], atol=1e-9)
    wall = np.array([t for t, _ in clocks]) - 100.0
    bag = np.array([ns for _, ns in clocks]) * 1e-9
    assert len(clocks) >= 40 and np.all(np.diff(bag) >= 0)
    assert np.allclose(bag[:-1], 0.3 + 2.0 * wall[:-1], atol=1e-6)  # bag time, rate 2
    assert bag[-1] == pytest.approx(1.1)
    for (t_pub, _, _), (_, t_bag, _) in zip(out, msgs, strict=True):
        before = [ns for t, ns in clocks if t <= t_pub]  # no clock past a message not yet published
        assert max(before) <= t_bag


def test_replay_qos_follows_the_recorded_offers():
    """The recorded offer: latched (reliable, transient local, history unknown) ->
    keep-last 1 transient local; sensor -> best effort volatile keep-last 10; a known
    depth kept; mixed publishers -> the strictest reliability / durability any of
    them offered; no offer -> by type."""
    rp = _module('replay')
    q = rp.replay_qos([LATCHED_OFFER], 'geometry_msgs/msg/PointStamped')
    assert (q.reliability, q.durability, q.history, q.depth) == (
        ReliabilityPolicy.RELIABLE,
        DurabilityPolicy.TRANSIENT_LOCAL,
        HistoryPolicy.KEEP_LAST,
        1,
    )
    RE, BE, VOL = ReliabilityPolicy.RELIABLE, ReliabilityPolicy.BEST_EFFORT, DurabilityPolicy.VOLATILE
    q = rp.replay_qos([SENSOR_OFFER], 'sensor_msgs/msg/Image')
    assert (q.reliability, q.durability, q.depth) == (BE, VOL, 10)
    kept = SENSOR_OFFER._replace(history=QosHistory.KEEP_LAST, depth=7)
    assert rp.replay_qos([kept], 'sensor_msgs/msg/Image').depth == 7
    q = rp.replay_qos([SENSOR_OFFER, LATCHED_OFFER], 'std_msgs/msg/String')
    assert (q.reliability, q.durability) == (ReliabilityPolicy.RELIABLE, DurabilityPolicy.TRANSIENT_LOCAL)
    q = rp.replay_qos([SENSOR_OFFER._replace(deadline=QosTime(0, 50_000_000))], 'sensor_msgs/msg/Image')
    assert q.deadline.nanoseconds == 50_000_000
    assert rp.replay_qos([], 'sensor_msgs/msg/CameraInfo').reliability == BE
    q = rp.replay_qos([], 'geometry_msgs/msg/PoseStamped')
    assert (q.reliability, q.durability, q.depth) == (RE, VOL, 10)


def _run(argv, timeout=60):
    return subprocess.run([*REPLAY, *argv], capture_output=True, text=True, timeout=timeout)


def test_bad_bags_topics_and_options_are_refused_clearly(tmp_path):
    bag = tmp_path / 'bag'
    _point_bag(bag)
    killed = tmp_path / 'killed'
    killed.mkdir()
    (killed / 'killed.mcap').write_bytes(next(bag.glob('*.mcap')).read_bytes()[:200])
    garbage = tmp_path / 'garbage'
    garbage.mkdir()
    (garbage / 'metadata.yaml').write_text('rosbag2_bagfile_information: [1, 2\n')
    cases = [
        ([str(tmp_path / 'none')], ('no such bag',)),
        ([str(killed)], ('no metadata.yaml', 'record.py', '--recover')),
        ([str(garbage)], ('cannot read',)),
        ([str(tmp_path)], ('not a rosbag2 bag',)),
        ([str(bag), '--topics', '/nope'], ('/nope', 'not in the bag', '/needle/target')),
        ([str(bag), '--rate', '0'], ('--rate', 'allowed')),
        ([str(bag), '--rate', 'fast'], ('--rate', 'allowed')),
        ([str(bag), '--start', '-1'], ('--start', '>= 0')),
        ([str(bag), '--start', '9'], ('--start', 'allowed 0..1.000')),
        ([str(bag), '--wait-for-subscribers', '/stereo/left/image_raw'], ('not replayed',)),
    ]
    for argv, words in cases:
        run = _run(argv)
        assert run.returncode == 2, (argv, run.stdout, run.stderr)
        assert all(w in run.stderr for w in words), (argv, run.stderr)
        assert 'Traceback' not in run.stderr, (argv, run.stderr)


# --------------------------------------------------------------------------- live


def test_the_latched_target_is_replayed_latched_and_from_start(ros_graph, tmp_path):
    """The target recorded with its transient-local offer: a subscriber that joins
    after the replay published it still gets it, the newest one only (keep-last 1),
    where a volatile replay would have lost it. --start 0.5 leaves out what the bag
    holds before 0.5 s; with a subscriber waited for (--wait-for-subscribers), every
    twist from --start on arrives, in order; the replay ends with exit 0. With --loop
    it runs until Ctrl+C: exit 130."""
    bag = tmp_path / 'bag'
    _point_bag(bag, n=6, n_twists=20)  # targets 0..1.0 s, twists 0..3.8 s
    probe = ros_graph.probe()
    reliable = QoSProfile(depth=50, reliability=ReliabilityPolicy.RELIABLE)
    twists = probe.subscribe('/viper/cmd_twist', TwistStamped, reliable)
    rp = ros_graph.start(
        'replay',
        [*REPLAY, str(bag), '--start', '0.5', '--rate', '2', '--wait-for-subscribers', '/viper/cmd_twist'],
    )
    # the twist of bag time 1.6 s arrived: the targets (last at 1.0 s) were published before
    probe.wait_until(lambda: any(m.twist.linear.x >= 8.0 for m in twists.messages), 30.0, 'the twists')
    late = probe.subscribe(
        '/needle/target',
        PointStamped,
        QoSProfile(
            depth=10, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.TRANSIENT_LOCAL
        ),
    )
    msg = probe.wait_for(late, timeout=15.0)
    probe.wait_until(lambda: rp.poll() is not None, 30.0, 'the end of the replay')
    assert rp.poll() == 0, rp.log()
    probe.spin_for(0.5)
    assert msg.point.x == 5.0 and [m.point.x for m in late.messages] == [5.0]
    assert [m.twist.linear.x for m in twists.messages] == [float(k) for k in range(3, 20)]

    looping = ros_graph.start('replay_loop', [*REPLAY, str(bag), '--rate', '4', '--loop'])
    probe.wait_until(lambda: 'looping' in looping.log(), 30.0, 'the looping replay')
    probe.spin_for(1.0)
    looping._signal(signal.SIGINT)
    assert looping.wait(15.0) == 130, looping.log()
    assert 'interrupted' in looping.log() and 'Traceback' not in looping.log()


def test_ctrl_c_ends_a_looping_replay_started_with_sigint_ignored(ros_graph, tmp_path):
    """A background job of a non-interactive shell starts with SIGINT ignored, and its
    children inherit that: a looping replay started so still ends on Ctrl+C (exit 130),
    not only on SIGTERM."""
    bag = tmp_path / 'bag'
    _point_bag(bag, n=3, n_twists=3)
    log = tmp_path / 'loop.log'
    with open(log, 'wb') as out:
        proc = subprocess.Popen(
            [*REPLAY, str(bag), '--rate', '4', '--loop'],
            stdin=subprocess.DEVNULL,
            stdout=out,
            stderr=subprocess.STDOUT,
            env=ros_graph.env,
            start_new_session=True,
            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_IGN),
        )
        try:
            probe = ros_graph.probe()
            probe.wait_until(lambda: 'looping' in log.read_text(errors='replace'), 30.0, 'the looping replay')
            probe.spin_for(1.0)
            os.killpg(proc.pid, signal.SIGINT)
            assert proc.wait(timeout=15.0) == 130, log.read_text(errors='replace')
        finally:
            if proc.poll() is None:
                os.killpg(proc.pid, signal.SIGKILL)
                proc.wait(timeout=5.0)
    assert 'interrupted' in log.read_text(errors='replace')


def _tips(messages):
    return {
        (m.header.stamp.sec, m.header.stamp.nanosec): np.array(
            [m.pose.position.x, m.pose.position.y, m.pose.position.z]
        )
        for m in messages
    }


def test_replayed_images_give_a_fresh_tracker_the_recorded_tips(ros_graph, tmp_path):
    """A short insertion (phantom, driver, tracker) recorded: the four camera topics and
    the tracked tip. Then, the cell gone, only the camera topics replayed (with /clock)
    into a fresh tracker running on that clock (use_sim_time): it publishes, for the same
    image stamps, the tips the live tracker published, within 0.05 mm. Both trackers
    process every pair they receive (EVERY_PAIR)."""
    from needle_model.common_node import RELIABLE1

    phantom = ros_graph.start_module('sim_phantom', 'sim_phantom.phantom_node', params={'rate': 15.0})
    driver = ros_graph.start_module(
        'viper_driver',
        'viper_driver.driver_node',
        params={
            'start_enabled': True,
            'start_insertion_point': [0.45, 0.0, 0.22],
            'start_direction': [0.0, 0.0, -1.0],
            'start_standoff': 0.002,
        },
    )
    tracker = ros_graph.start_module('stereo_tracker', 'stereo_tracker.tracker_node', params=EVERY_PAIR)
    probe = ros_graph.probe()
    cmd = probe.publisher('/viper/cmd_twist', TwistStamped, RELIABLE1, wait_for_subscribers=1, timeout=60.0)
    probe.wait_until(
        lambda: (
            all(probe.node.count_subscribers(t) >= 1 for t in CAMERAS)
            and probe.node.count_publishers(TIP) >= 1
        ),
        60.0,
        'the tracker',
    )
    bag = tmp_path / 'bag'
    rec = ros_graph.start('recorder', [*RECORD, str(bag), '--topics', *CAMERAS, TIP])
    probe.wait_until(
        lambda: (
            all(probe.node.count_subscribers(t) >= 2 for t in CAMERAS)
            and probe.node.count_subscribers(TIP) >= 1
        ),
        30.0,
        'the recorder subscriptions',
    )
    probe.spin_for(1.0)  # a few frames before the needle shows

    def push():
        m = TwistStamped()
        m.header.stamp, m.header.frame_id = probe.stamp(), 'needle_base'
        m.twist.linear.z = 0.002  # 2 mm/s along the needle
        cmd.publish(m)

    probe.spin_for(5.0, every=push, period=0.05)
    probe.spin_for(0.5)
    rec._signal(signal.SIGINT)
    assert rec.wait(15.0) == 0, rec.log()
    for p in (tracker, driver, phantom):
        assert p.stop() == 0, p.log()
    with AnyReader([bag]) as r:
        recorded = _tips(r.deserialize(raw, con.msgtype) for con, _, raw in r.messages() if con.topic == TIP)
        n_images = sum(c.msgcount for c in r.connections if c.topic == CAMERAS[0])
    assert len(recorded) >= 20 and n_images >= 60, (len(recorded), n_images)
    depths = [p[2] for p in recorded.values()]
    assert max(depths) - min(depths) > 3e-3  # the needle moved: tips not all alike

    fresh = ros_graph.start_module(
        'stereo_tracker_fresh', 'stereo_tracker.tracker_node', params={**EVERY_PAIR, 'use_sim_time': True}
    )
    tips = probe.subscribe(TIP, PoseStamped, QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE))
    clocks = probe.subscribe('/clock', Clock, QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE))
    probe.wait_until(lambda: 'waiting for /stereo' in fresh.log(), 60.0, 'the fresh tracker')
    rp = ros_graph.start(
        'replay',
        [
            *REPLAY,
            str(bag),
            '--topics',
            *CAMERAS,
            '--clock',
            '--wait-for-subscribers',
            '--wait-timeout',
            '60',
        ],
    )
    probe.wait_until(lambda: rp.poll() is not None, 120.0, 'the end of the replay')
    assert rp.poll() == 0, rp.log()
    last = (-1, 0.0)  # the fresh tracker's last tips (drain: all)
    while len(tips) < len(recorded) and (len(tips) != last[0] or time.monotonic() - last[1] < 3.0):
        if len(tips) != last[0]:
            last = (len(tips), time.monotonic())
        probe.spin_for(0.1)
    probe.spin_for(1.0)
    assert fresh.stop() == 0, fresh.log()
    replayed = _tips(tips.messages)
    common = sorted(set(recorded) & set(replayed))
    assert len(common) >= 0.9 * len(recorded), (len(common), len(recorded), len(replayed))
    err = max(np.linalg.norm(recorded[k] - replayed[k]) for k in common)
    print(
        f'\nreplay: {len(common)} of {len(recorded)} recorded tips reproduced, max difference '
        f'{err * 1e3:.2e} mm'
    )
    assert err < 5e-5, (err, len(common), len(recorded), len(replayed))
    # the fresh tracker ran on the replayed clock: the bag's time, in order
    t_clock = np.array([c.clock.sec + c.clock.nanosec * 1e-9 for c in clocks.messages])
    with AnyReader([bag]) as r:
        t_start, t_end = r.start_time * 1e-9, r.end_time * 1e-9
    assert len(t_clock) > 10 and np.all(np.diff(t_clock) >= 0)
    assert t_start - 1e-6 <= t_clock[0] and t_clock[-1] <= t_end + 1e-6
