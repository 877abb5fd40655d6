"""scripts/record.py on a live graph: a real rosbag2 bag that rosbags' AnyReader reads
back, message counts matching what a test subscriber received, closed on SIGINT and
SIGTERM, partly recoverable after SIGKILL (mcap), and an existing folder refused; each
topic's offered QoS recorded as rosbag2 Jazzy writes it, compressed bags read back by
rosbags and by the mcap package alike, --image-every keeping whole stereo frames, and
the documented command forms parsed by the recorder's own parser."""

import itertools
import pathlib
import signal
import sys

import pytest
from geometry_msgs.msg import PoseArray
from rosbags.highlevel import AnyReader
from sensor_msgs.msg import Image

from needle_model.common_node import SENSOR

pytestmark = pytest.mark.filterwarnings('ignore:module .sre_:DeprecationWarning')
ROOT = pathlib.Path(__file__).resolve().parents[1]
RECORD = [sys.executable, str(ROOT / 'scripts' / 'record.py')]


def bag_counts(path):
    counts = {}
    with AnyReader([path]) as r:
        for con, _, raw in r.messages():
            counts[con.topic] = counts.get(con.topic, 0) + 1
            if con.topic == '/phantom/needle_truth' and counts[con.topic] == 1:
                assert r.deserialize(raw, con.msgtype).poses
    return counts


@pytest.mark.parametrize('storage, stop_signal', [('mcap', signal.SIGINT), ('sqlite3', signal.SIGTERM)])
def test_recorded_bag_reads_back_with_the_received_counts(ros_graph, tmp_path, storage, stop_signal):
    phantom = ros_graph.start_module('sim_phantom', 'sim_phantom.phantom_node')
    probe = ros_graph.probe()
    truth = probe.subscribe('/phantom/needle_truth', PoseArray, 100)
    images = probe.subscribe('/stereo/left/image_raw', Image, SENSOR)
    probe.wait_for(truth, timeout=25.0)
    bag = tmp_path / 'bag'
    rec = ros_graph.start(
        'recorder',
        [
            *RECORD,
            str(bag),
            '--storage',
            storage,
            '--topics',
            '/phantom/needle_truth',
            '/stereo/left/image_raw',
            '/needle/target',
        ],
    )
    # the recorder is on once it subscribes to both streams (start-up under load varies)
    probe.wait_until(
        lambda: (
            probe.node.count_subscribers('/phantom/needle_truth') >= 2
            and probe.node.count_subscribers('/stereo/left/image_raw') >= 2
        ),
        30.0,
        'the recorder subscriptions',
    )
    probe.spin_for(0.5)
    n_probe = len(truth)
    n_img = len(images)
    probe.spin_for(2.0)
    rec._signal(stop_signal)
    assert rec.wait(15.0) == 0, rec.log()
    got_truth = len(truth) - n_probe
    got_img = len(images) - n_img
    assert (bag / 'metadata.yaml').is_file()
    counts = bag_counts(bag)
    # the recorder saw everything the probe saw in the last 2 s (plus its start-up part)
    assert counts['/phantom/needle_truth'] >= 0.95 * got_truth
    assert counts['/stereo/left/image_raw'] >= 0.9 * got_img
    assert counts.get('/needle/target', 0) >= 1  # latched, recorded late
    assert phantom.stop() == 0


def test_an_existing_bag_folder_is_refused_and_untouched(tmp_path):
    import subprocess

    bag = tmp_path / 'bag'
    bag.mkdir()
    (bag / 'keep.txt').write_text('precious')
    run = subprocess.run([*RECORD, str(bag)], capture_output=True, text=True, timeout=60)
    assert run.returncode == 2
    assert 'exists' in run.stderr
    assert (bag / 'keep.txt').read_text() == 'precious'


def test_a_killed_mcap_recorder_leaves_its_flushed_chunks_readable(ros_graph, tmp_path):
    """SIGKILL: no metadata.yaml, but the mcap file holds every chunk written before
    (the recorder writes its pending chunk every --flush s): the mcap package's stream
    reader recovers the messages (README, 'Recovering a bag')."""
    mcap = pytest.importorskip('mcap.stream_reader')
    phantom = ros_graph.start_module('sim_phantom', 'sim_phantom.phantom_node')
    probe = ros_graph.probe()
    truth = probe.subscribe('/phantom/needle_truth', PoseArray, 100)
    probe.wait_for(truth, timeout=25.0)
    bag = tmp_path / 'bag'
    rec = ros_graph.start(
        'recorder', [*RECORD, str(bag), '--topics', '/phantom/needle_truth', '--flush', '0.5']
    )
    probe.wait_until(
        lambda: probe.node.count_subscribers('/phantom/needle_truth') >= 2, 30.0, 'the recorder subscription'
    )
    probe.spin_for(4.0)
    rec._signal(signal.SIGKILL)
    rec.wait(10.0)
    assert not (bag / 'metadata.yaml').exists()
    files = list(bag.glob('*.mcap'))
    assert files
    n = 0
    with open(files[0], 'rb') as f:
        try:
            for record in mcap.StreamReader(f, skip_magic=False).records:
                if type(record).__name__ == 'Message':
                    n += 1
        except Exception:  # the torn end of the file
            pass
    assert n >= 30  # about 3 s at 30 Hz were flushed before the kill
    assert phantom.stop() == 0


# --------------------------------------------------------------------------- command line


def _record_module():
    import importlib.util

    spec = importlib.util.spec_from_file_location('record', ROOT / 'scripts' / 'record.py')
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_the_documented_recover_form_parses_to_bag_and_new_bag():
    """The docstring's recover command, word for word, through record.py's own parser:
    the killed bag is the positional, the new one the value of --recover."""
    rec = _record_module()
    lines = [
        ln.strip()
        for ln in rec.__doc__.splitlines()
        if '--recover' in ln and ln.strip().startswith('scripts/record.py')
    ]
    assert lines == ['scripts/record.py BAG --recover NEW_BAG']
    args = rec.build_parser().parse_args(lines[0].split()[1:])
    assert (args.dir, args.recover) == ('BAG', 'NEW_BAG')
    recover_help = next(a.help for a in rec.build_parser()._actions if a.dest == 'recover')
    assert '(scripts/record.py BAG --recover NEW_BAG)' in recover_help  # --help says the same


def test_bad_compression_and_decimation_options_are_refused_naming_the_allowed_values(tmp_path):
    import subprocess

    for extra, words in (
        (['--storage', 'sqlite3', '--compression', 'lz4'], ('lz4', 'zstd')),
        (['--image-every', '0'], ('--image-every', '>= 1')),
        (['--compression', 'gzip'], ('--compression', 'zstd', 'lz4')),
    ):
        run = subprocess.run(
            [*RECORD, str(tmp_path / 'bag'), *extra], capture_output=True, text=True, timeout=60
        )
        assert run.returncode == 2, (extra, run.stderr)
        assert all(w in run.stderr for w in words), (extra, run.stderr)
        assert 'Traceback' not in run.stderr
        assert not (tmp_path / 'bag').exists()


# --------------------------------------------------------------------------- offline: writer, decimation


def _image_cdr(sec: int, nsec: int, value: int, frame: str = 'left', size=(48, 64)) -> bytes:
    """A serialized mono8 sensor_msgs/Image (rclpy's own serialization)."""
    from rclpy.serialization import serialize_message

    m = Image()
    m.header.stamp.sec, m.header.stamp.nanosec, m.header.frame_id = sec, nsec, frame
    m.height, m.width, m.encoding, m.step = size[0], size[1], 'mono8', size[1]
    # a ramp with a little texture: compressible like a rendered image, not trivially
    m.data = bytes((value + (i * 7) // 5 + (i % 13)) % 256 for i in range(size[0] * size[1]))
    return serialize_message(m)


def _truth_cdr(z: float) -> bytes:
    from geometry_msgs.msg import Pose
    from rclpy.serialization import serialize_message

    m = PoseArray()
    m.poses = [Pose() for _ in range(3)]
    for i, pose in enumerate(m.poses):
        pose.position.z = z + i * 1e-3
    return serialize_message(m)


@pytest.mark.parametrize(
    'storage, compression', [('mcap', 'none'), ('mcap', 'zstd'), ('mcap', 'lz4'), ('sqlite3', 'zstd')]
)
def test_a_compressed_bag_reads_back_whole_with_rosbags_and_the_mcap_reader(tmp_path, storage, compression):
    """What BagRecorder writes, compressed, comes back byte for byte: through rosbags'
    AnyReader (and deserialized by rosbags, the same pixels as rclpy's own
    deserialization of what was written) and, for mcap, through the mcap package's own
    reader (the chunks name their compression); the same message counts."""
    from rclpy.serialization import deserialize_message

    rec = _record_module()
    bag_path = tmp_path / 'bag'
    bag = rec.BagRecorder(bag_path, storage, compression)
    bag.add('/stereo/left/image_raw', 'sensor_msgs/msg/Image')
    bag.add('/phantom/needle_truth', 'geometry_msgs/msg/PoseArray')
    written = {'/stereo/left/image_raw': [], '/phantom/needle_truth': []}
    for k in range(40):
        for topic, raw in (
            ('/stereo/left/image_raw', _image_cdr(100, k * 33_000_000, k)),
            ('/phantom/needle_truth', _truth_cdr(k * 1e-3)),
        ):
            bag.write(topic, 1_000 + k, raw)
            written[topic].append(raw)
    bag.close()
    meta = (bag_path / 'metadata.yaml').read_text()
    got = {t: [] for t in written}
    pixels = []
    with AnyReader([bag_path]) as r:
        for con, _, raw in r.messages():
            got[con.topic].append(bytes(raw))
            if con.topic == '/stereo/left/image_raw':
                pixels.append(bytes(r.deserialize(raw, con.msgtype).data))
    assert got == written
    assert pixels == [bytes(deserialize_message(x, Image).data) for x in written['/stereo/left/image_raw']]
    if storage == 'sqlite3':
        assert 'compression_mode: message' in meta and 'compression_format: zstd' in meta
        return
    from mcap.reader import make_reader

    mcap_file = next(bag_path.glob('*.mcap'))
    with open(mcap_file, 'rb') as f:
        reader = make_reader(f)
        chunks = {c.compression for c in reader.get_summary().chunk_indexes}
        by_mcap = {t: [] for t in written}
        for _, channel, message in reader.iter_messages(log_time_order=True):
            by_mcap[channel.topic].append(bytes(message.data))
    assert chunks == {'' if compression == 'none' else compression}
    assert by_mcap == written
    plain = sum(len(x) for v in written.values() for x in v)
    if compression != 'none':
        assert mcap_file.stat().st_size < 0.8 * plain  # it did compress
    else:
        assert mcap_file.stat().st_size > plain


def _info_cdr(sec: int, nsec: int) -> bytes:
    from rclpy.serialization import serialize_message
    from sensor_msgs.msg import CameraInfo

    m = CameraInfo()
    m.header.stamp.sec, m.header.stamp.nanosec = sec, nsec
    m.width, m.height = 64, 48
    return serialize_message(m)


def test_decimation_keeps_every_nth_frame_of_a_rig_whole_whatever_the_order_and_losses():
    """--image-every 3 on a stereo rig, messages in a shuffled order within each frame,
    the right image of one frame and every message of another lost on the way, and the
    stamps of a pair 1 ms apart: each kept frame has all its surviving messages (a pair
    stays a pair), every third frame seen is kept, and other topics are all kept."""
    import random

    rec = _record_module()
    dec = rec.ImageDecimator(3)
    cams = {
        '/stereo/left/image_raw': 'sensor_msgs/msg/Image',
        '/stereo/right/image_raw': 'sensor_msgs/msg/Image',
        '/stereo/left/camera_info': 'sensor_msgs/msg/CameraInfo',
        '/stereo/right/camera_info': 'sensor_msgs/msg/CameraInfo',
    }
    for topic, kind in cams.items():
        dec.add(topic, kind)
    dec.add('/phantom/needle_truth', 'geometry_msgs/msg/PoseArray')
    rng = random.Random(4)
    kept: dict[int, set] = {}
    seen_frames = []
    for k in range(60):
        if k == 17:  # the whole frame lost
            continue
        t = 1_700_000_000 * 10**9 + k * 33_333_333
        msgs = []
        for topic in cams:
            if k == 25 and topic == '/stereo/right/image_raw':
                continue  # one image lost
            shift = 1_000_000 if 'right' in topic else 0  # 1 ms apart: within the tolerance
            sec, nsec = divmod(t + shift, 10**9)
            msgs.append(
                (topic, _image_cdr(sec, nsec, k, size=(4, 4)) if 'image' in topic else _info_cdr(sec, nsec))
            )
        rng.shuffle(msgs)
        seen_frames.append(k)
        for topic, raw in msgs:
            if dec.keep(topic, raw):
                kept.setdefault(k, set()).add(topic)
        assert dec.keep('/phantom/needle_truth', _truth_cdr(0.0))
    assert sorted(kept) == seen_frames[::3]
    for k, topics in kept.items():
        expect = set(cams) - ({'/stereo/right/image_raw'} if k == 25 else set())
        assert topics == expect, k
    n_frames = len(seen_frames)
    assert dec.dropped['/stereo/left/image_raw'] == n_frames - len(kept)
    assert rec.ImageDecimator.rig_of('/stereo/left/image_raw') == '/stereo'
    one = rec.ImageDecimator(1)
    one.add('/stereo/left/image_raw', 'sensor_msgs/msg/Image')
    assert all(one.keep('/stereo/left/image_raw', _image_cdr(1, k, 0, size=(2, 2))) for k in range(10))


def test_a_killed_compressed_recorder_is_recovered_with_its_qos(tmp_path):
    """An lz4 mcap bag copied while still open (no summary, no metadata.yaml: what
    SIGKILL leaves) is recovered into a closed bag: every flushed message, and the
    offered QoS of its channels."""
    import shutil

    from rosbags.interfaces import Qos, QosDurability, QosHistory, QosLiveliness, QosReliability, QosTime

    rec = _record_module()
    inf = QosTime(9223372036, 854775807)
    latched = Qos(
        QosHistory.UNKNOWN,
        0,
        QosReliability.RELIABLE,
        QosDurability.TRANSIENT_LOCAL,
        inf,
        inf,
        QosLiveliness.AUTOMATIC,
        inf,
        False,
    )
    bag = rec.BagRecorder(tmp_path / 'bag', 'mcap', 'lz4')
    bag.add('/stereo/left/image_raw', 'sensor_msgs/msg/Image')
    bag.add('/needle/target', 'geometry_msgs/msg/PointStamped', [latched])
    from geometry_msgs.msg import PointStamped
    from rclpy.serialization import serialize_message

    bag.write('/needle/target', 999, serialize_message(PointStamped()))
    for k in range(30):
        bag.write('/stereo/left/image_raw', 1_000 + k, _image_cdr(100, k, k))
    bag.flush()
    killed = tmp_path / 'killed'
    killed.mkdir()
    shutil.copy(next((tmp_path / 'bag').glob('*.mcap')), killed / 'killed.mcap')
    bag.close()
    counts = rec.recover(killed, tmp_path / 'recovered')
    assert counts == {'/needle/target': 1, '/stereo/left/image_raw': 30}
    with AnyReader([tmp_path / 'recovered']) as r:
        qos = {c.topic: c.ext.offered_qos_profiles for c in r.connections}
        assert sum(1 for _ in r.messages()) == 31
    assert qos['/needle/target'] == [latched] and qos['/stereo/left/image_raw'] == []


# --------------------------------------------------------------------------- live: QoS, decimation

CAMERA_TOPICS = (
    '/stereo/left/image_raw',
    '/stereo/right/image_raw',
    '/stereo/left/camera_info',
    '/stereo/right/camera_info',
)
INFINITE = {'sec': 9223372036, 'nsec': 854775807}


def _stored_qos_strings(bag, storage):
    """topic -> the offered_qos_profiles string the storage itself holds: the mcap
    channel metadata (read with the mcap package's reader), or the sqlite3 topics table."""
    if storage == 'mcap':
        from mcap.reader import make_reader

        with open(next(bag.glob('*.mcap')), 'rb') as f:
            channels = make_reader(f).get_summary().channels.values()
            return {c.topic: c.metadata['offered_qos_profiles'] for c in channels}
    import sqlite3

    con = sqlite3.connect(next(bag.glob('*.db3')))
    try:
        return dict(con.execute('SELECT name, offered_qos_profiles FROM topics').fetchall())
    finally:
        con.close()


@pytest.mark.parametrize('storage, compression, every', [('mcap', 'lz4', 3), ('sqlite3', 'zstd', 2)])
def test_a_live_recording_keeps_the_offered_qos_and_every_nth_stereo_frame(
    ros_graph, tmp_path, storage, compression, every
):
    """The phantom's topics recorded compressed and decimated. QoS: metadata.yaml holds,
    per topic, the phantom's offer as rosbag2 Jazzy writes it (metadata version 9: a
    list, policy names): the latched /needle/target reliable + transient local, the
    images and camera_info best effort + volatile (the contract's LATCHED and SENSOR,
    needle_model.common_node), the truth reliable + volatile; history and depth as the
    graph itself reports them to this test's probe (Fast DDS: unknown, 0; discovery
    does not carry them); durations infinite. The storage's own copy (mcap channel
    metadata, sqlite3 topics table) says the same. Decimation: only every Nth frame, its
    left and right image and both camera_infos together."""
    import yaml
    from rclpy.qos import QoSProfile, ReliabilityPolicy
    from sensor_msgs.msg import CameraInfo

    from needle_model.common_node import LATCHED, SENSOR

    phantom = ros_graph.start_module('sim_phantom', 'sim_phantom.phantom_node')
    probe = ros_graph.probe()
    truth = probe.subscribe('/phantom/needle_truth', PoseArray, 100)
    # every frame published (its stamp), the reference of which frames were left out
    frames = probe.subscribe(
        '/stereo/left/camera_info',
        CameraInfo,
        QoSProfile(depth=100, reliability=ReliabilityPolicy.BEST_EFFORT),
    )
    probe.wait_for(truth, timeout=25.0)
    bag = tmp_path / 'bag'
    topics = ['/needle/target', '/phantom/needle_truth', *CAMERA_TOPICS]
    rec = ros_graph.start(
        'recorder',
        [
            *RECORD,
            str(bag),
            '--storage',
            storage,
            '--compression',
            compression,
            '--image-every',
            str(every),
            '--topics',
            *topics,
        ],
    )
    probe.wait_until(
        lambda: (
            probe.node.count_subscribers('/phantom/needle_truth') >= 2
            and all(probe.node.count_subscribers(t) >= 1 for t in CAMERA_TOPICS)
        ),
        30.0,
        'the recorder subscriptions',
    )
    probe.spin_for(3.0)
    graph = {t: probe.node.get_publishers_info_by_topic(t) for t in topics}
    rec._signal(signal.SIGINT)
    assert rec.wait(15.0) == 0, rec.log()
    assert phantom.stop() == 0

    def name(policy) -> str:  # rclpy's enum -> rosbag2's name (rmw's *_to_str)
        return policy.name.lower()

    contract = {
        '/needle/target': LATCHED,
        '/phantom/needle_truth': None,
        **{t: SENSOR for t in CAMERA_TOPICS},
    }
    meta = yaml.safe_load((bag / 'metadata.yaml').read_text())['rosbag2_bagfile_information']
    assert meta['version'] == 9
    recorded = {
        t['topic_metadata']['name']: t['topic_metadata']['offered_qos_profiles']
        for t in meta['topics_with_message_count']
    }
    stored = {t: yaml.safe_load(text) for t, text in _stored_qos_strings(bag, storage).items()}
    assert set(recorded) == set(topics)
    for topic in topics:
        profiles = recorded[topic]
        assert len(profiles) == len(graph[topic]) == 1, (topic, profiles)  # the phantom's one publisher
        q = profiles[0]
        want = contract[topic]
        assert q['reliability'] == ('reliable' if want is None else name(want.reliability)), topic
        assert q['durability'] == ('volatile' if want is None else name(want.durability)), topic
        seen = graph[topic][0].qos_profile
        assert (q['history'], q['depth']) == (name(seen.history), seen.depth), topic
        assert q['deadline'] == q['lifespan'] == q['liveliness_lease_duration'] == INFINITE
        assert q['liveliness'] == 'automatic' and q['avoid_ros_namespace_conventions'] is False
        assert stored[topic] == profiles, topic
    assert recorded['/needle/target'][0]['durability'] == 'transient_local'

    stamps = {t: [] for t in CAMERA_TOPICS}
    assert meta['compression_mode'] == ('message' if storage == 'sqlite3' else '')  # mcap: in the chunks
    if storage == 'mcap':
        from mcap.reader import make_reader

        with open(next(bag.glob('*.mcap')), 'rb') as f:
            assert {c.compression for c in make_reader(f).get_summary().chunk_indexes} == {compression}
    with AnyReader([bag]) as r:
        for con, _, raw in r.messages():
            if con.topic in stamps:
                st = r.deserialize(raw, con.msgtype).header.stamp
                stamps[con.topic].append(st.sec * 10**9 + st.nanosec)
    # the window where the recorder had all four subscriptions (they match one by one)
    lo = max(min(v) for v in stamps.values())
    hi = min(max(v) for v in stamps.values())
    kept = {t: {x for x in v if lo <= x <= hi} for t, v in stamps.items()}
    for t in CAMERA_TOPICS[1:]:
        assert kept[t] == kept[CAMERA_TOPICS[0]], t  # both images, both camera_infos: whole
    kept_frames = sorted(kept[CAMERA_TOPICS[0]])
    published = sorted({m.header.stamp.sec * 10**9 + m.header.stamp.nanosec for m in frames.messages})
    index = {t: i for i, t in enumerate(published)}
    seen = [t for t in kept_frames if t in index]  # (the probe too may miss a frame)
    assert len(kept_frames) >= 5 and len(seen) >= 0.9 * len(kept_frames)
    steps = [index[b] - index[a] for a, b in itertools.pairwise(seen)]
    # one in N of the frames published: N frames from one kept frame to the next (a frame
    # the probe missed would make a step of N - 1, one the recorder missed N + 1)
    assert sum(k == every for k in steps) >= 0.9 * len(steps), steps
