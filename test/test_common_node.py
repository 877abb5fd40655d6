"""The small shared pieces of the nodes (needle_model.edge, needle_model.common_node),
without a graph."""

import os

import numpy as np
import pytest

from needle_model.edge import DurationHistogram, ms_summary

pytestmark = pytest.mark.filterwarnings('ignore:module .sre_:DeprecationWarning')


def test_the_run_histogram_gives_the_percentiles_of_its_samples_to_half_a_bin():
    """Against numpy's percentiles of the same samples (a heavy-tailed, latency-like
    distribution): within half a bin (0.25 ms) plus the step between neighbouring
    samples; the maximum exact; samples beyond max_s counted in the last bin."""
    rng = np.random.default_rng(3)
    x = 0.004 + rng.lognormal(np.log(0.008), 0.6, 20000)
    h = DurationHistogram(bin_s=5e-4, max_s=0.05)
    for v in x:
        h.add(float(v))
    h.add(float('nan'))  # ignored
    s = h.summary()
    assert s['n'] == x.size
    for key, q in (('p50', 50), ('p95', 95)):
        assert s[key] == pytest.approx(np.percentile(x, q) * 1e3, abs=0.25 + 0.05)
    assert s['max'] == pytest.approx(x.max() * 1e3, abs=0.01)
    assert h.counts[-1] == np.sum(x >= 0.05)
    assert DurationHistogram().summary() == {'n': 0, 'p50': None, 'p95': None, 'max': None}


def test_the_recent_summary_is_numpy_percentiles_in_ms():
    x = [0.001, 0.002, 0.003, float('inf'), 0.010]
    s = ms_summary(x)
    finite = np.array([0.001, 0.002, 0.003, 0.010]) * 1e3
    assert s == {
        'n': 4,
        'p50': round(float(np.percentile(finite, 50)), 2),
        'p95': round(float(np.percentile(finite, 95)), 2),
        'max': 10.0,
    }


@pytest.mark.parametrize(
    'frame_id, n', [('world', 127), ('w', 3), ('world', 0), ('abcd', 1), ('camera_left_optical', 64)]
)
def test_the_array_built_pose_array_is_byte_for_byte_what_rclpy_serializes(frame_id, n):
    """pose_array_cdr against rclpy's own serializer (the reference), for frame names of
    every length modulo 4 and 8 (the CDR padding) and an empty array: the same length and
    the same bytes, except in the alignment padding (which rclpy leaves uninitialised:
    there ours are zero); and the message deserializes back to the same numbers."""
    from builtin_interfaces.msg import Time
    from geometry_msgs.msg import Pose, PoseArray
    from rclpy.serialization import deserialize_message, serialize_message

    from needle_model.edge import pose_array_cdr, tangent_quaternion, tangent_quaternions

    rng = np.random.default_rng(n)
    pts = rng.normal(size=(n, 3))
    tg = rng.normal(size=(n, 3))
    tg[:1] = [0.0, 0.0, -1.0]  # the flipped tangent branch
    q = tangent_quaternions(tg)
    for qi, ti in zip(q, tg):
        assert np.allclose(qi, tangent_quaternion(ti), atol=1e-15)
    stamp = Time(sec=1797070427, nanosec=935123456)
    ref = PoseArray()
    ref.header.stamp, ref.header.frame_id = stamp, frame_id
    for p, qq in zip(pts, q):
        pose = Pose()
        pose.position.x, pose.position.y, pose.position.z = (float(v) for v in p)
        pose.orientation.x, pose.orientation.y, pose.orientation.z, pose.orientation.w = (
            float(v) for v in qq
        )
        ref.poses.append(pose)
    raw = pose_array_cdr(stamp, frame_id, pts, q)
    want = serialize_message(ref)
    assert len(raw) == len(want)
    # the padding: after the frame name's NUL up to the sequence length (4-aligned), and
    # after that up to the first double (8-aligned); offsets count from the body start
    end_name = 4 + 12 + len(frame_id) + 1
    seq = 4 + -(-(end_name - 4) // 4) * 4
    first = 4 + -(-(seq + 4 - 4) // 8) * 8 if n else seq + 4
    pad = set(range(end_name, seq)) | set(range(seq + 4, first))
    differ = [k for k in range(len(raw)) if raw[k] != want[k]]
    assert set(differ) <= pad and all(raw[k] == 0 for k in pad), (differ, sorted(pad))
    back = deserialize_message(raw, PoseArray)
    assert back.header.frame_id == frame_id and back.header.stamp == stamp and len(back.poses) == n
    if n:
        assert back.poses[-1].position.y == pts[-1, 1] and back.poses[-1].orientation.w == q[-1, 3]


@pytest.mark.parametrize('frame_id', ['world', 'w', '', 'abcd', 'camera_left_optical', 'abcdefg'])
def test_the_array_built_pose_stamped_is_byte_for_byte_what_rclpy_serializes(frame_id):
    """pose_stamped_cdr against rclpy's serializer, for frame names of every length
    modulo 8: the same length, the same bytes outside the alignment padding before the
    first double (zero in ours), and the same numbers back."""
    from builtin_interfaces.msg import Time
    from geometry_msgs.msg import PoseStamped
    from rclpy.serialization import deserialize_message, serialize_message

    from needle_model.edge import pose_stamped_cdr

    stamp = Time(sec=1797070427, nanosec=935123456)
    p, q = [0.1, -0.2, 0.3], [0.5, -0.5, 0.5, 0.5]
    ref = PoseStamped()
    ref.header.stamp, ref.header.frame_id = stamp, frame_id
    ref.pose.position.x, ref.pose.position.y, ref.pose.position.z = p
    o = ref.pose.orientation
    o.x, o.y, o.z, o.w = q
    raw, want = pose_stamped_cdr(stamp, frame_id, p, q), serialize_message(ref)
    assert len(raw) == len(want)
    end_name = 4 + 12 + len(frame_id) + 1
    pad = set(range(end_name, len(raw) - 56))
    differ = [k for k in range(len(raw)) if raw[k] != want[k]]
    assert set(differ) <= pad and all(raw[k] == 0 for k in pad), (differ, sorted(pad))
    back = deserialize_message(raw, PoseStamped)
    assert back.header.frame_id == frame_id and back.header.stamp == stamp
    assert [back.pose.position.x, back.pose.position.y, back.pose.position.z] == p
    assert [
        back.pose.orientation.x,
        back.pose.orientation.y,
        back.pose.orientation.z,
        back.pose.orientation.w,
    ] == q


def test_a_restamped_serialized_message_is_what_rclpy_serializes_with_that_stamp():
    """stamped_cdr: a CameraInfo (and a PoseStamped) serialized once, then stamped in
    place, stamp after stamp (negative seconds too): the stamp's bytes are those
    serialize_message writes for the message so stamped, the rest is the message as
    serialized once, and it deserializes to the stamped message. (The whole bytes are
    not compared: rclpy leaves the alignment padding uninitialised.)"""
    from builtin_interfaces.msg import Time
    from geometry_msgs.msg import PoseStamped
    from rclpy.serialization import deserialize_message, serialize_message
    from sensor_msgs.msg import CameraInfo

    from needle_model.edge import stamped_cdr

    info = CameraInfo()
    info.header.frame_id, info.width, info.height = 'left_camera', 640, 480
    info.distortion_model, info.d = 'plumb_bob', [0.0] * 5
    info.k = [500.0, 0.0, 319.5, 0.0, 500.0, 239.5, 0.0, 0.0, 1.0]
    info.p = [500.0, 0.0, 319.5, 1.0, 0.0, 500.0, 239.5, 2.0, 0.0, 0.0, 1.0, 3.0]
    pose = PoseStamped()
    pose.header.frame_id, pose.pose.position.x = 'world', 0.25
    for msg in (info, pose):
        once = serialize_message(msg)
        raw = bytearray(once)
        for sec, nsec in ((1797070427, 935123456), (0, 1), (-3, 999999999), (12, 0)):
            stamp = Time(sec=sec, nanosec=nsec)
            got = stamped_cdr(raw, stamp)
            msg.header.stamp = stamp
            want = serialize_message(msg)
            assert len(got) == len(want) and got[4:12] == want[4:12]
            assert got[:4] == once[:4] and got[12:] == once[12:]
            assert deserialize_message(got, type(msg)) == msg


_MALLOC_PROBE = """
import ctypes, resource, sys
import numpy as np
from needle_model.edge import tune_malloc
if sys.argv[1] == 'static':       # glibc's first threshold (128 kB), held (no adaptation)
    took = bool(ctypes.CDLL('libc.so.6').mallopt(-3, 128 * 1024))
else:
    took = tune_malloc()
bufs = [np.ones(300_000, np.uint8) for _ in range(3)]     # the heap grown once
del bufs
f0 = resource.getrusage(resource.RUSAGE_SELF).ru_minflt
for _ in range(200):              # three image-sized buffers alive at a time, written, freed
    bufs = [np.ones(300_000, np.uint8) for _ in range(3)]
    del bufs
print(took, resource.getrusage(resource.RUSAGE_SELF).ru_minflt - f0)
"""


def test_tune_malloc_reuses_the_heap_for_image_sized_blocks():
    """edge.tune_malloc, in fresh processes: 200 x 3 buffers of 300 kB (an image) written
    and freed cost a page fault per page each with glibc's mmap threshold at its start
    value (128 kB: each buffer mapped afresh, about 50 faults here) and next to none once
    tuned (the heap's blocks reused). A user's MALLOC_MMAP_THRESHOLD_ or
    NEEDLE_TUNE_MALLOC=0 is left alone (tune_malloc says False).
    (glibc also raises its threshold by itself after a mapped block is freed, which is
    why the probe holds it for the comparison; in the cell, the tuning measured 1.6-1.8
    against 1.0 ms for one image from one process to another.)"""
    import subprocess
    import sys

    env = {
        k: v
        for k, v in os.environ.items()
        if k
        not in ('MALLOC_MMAP_THRESHOLD_', 'MALLOC_TRIM_THRESHOLD_', 'GLIBC_TUNABLES', 'NEEDLE_TUNE_MALLOC')
    }

    def probe(mode, extra=None):
        out = subprocess.run(
            [sys.executable, '-c', _MALLOC_PROBE, mode],
            env={**env, **(extra or {})},
            capture_output=True,
            text=True,
            check=True,
        ).stdout.split()
        return out[0], int(out[1])

    took, tuned = probe('tuned')
    held, static = probe('static')
    assert took == 'True' and held == 'True'
    assert static > 600 * 20, static  # about 50 faults a buffer here
    assert tuned < 600, tuned
    for extra in ({'MALLOC_MMAP_THRESHOLD_': '131072'}, {'NEEDLE_TUNE_MALLOC': '0'}):
        assert probe('tuned', extra)[0] == 'False'


def test_the_last_pose_is_read_straight_from_the_serialized_bytes():
    """last_pose_of_pose_array_cdr against rclpy's deserializer; an empty array and
    bytes that are not CDR are refused."""
    from geometry_msgs.msg import Pose, PoseArray
    from rclpy.serialization import serialize_message

    from needle_model.edge import last_pose_of_pose_array_cdr, pose_to_matrix, quaternion_to_matrix

    for fid, n in (('world', 127), ('w', 1), ('abcdefg', 5)):
        msg = PoseArray()
        msg.header.frame_id = fid
        for k in range(n):
            pose = Pose()
            pose.position.x, pose.position.y, pose.position.z = 0.1 * k, -0.2, 0.3 + k
            pose.orientation.x, pose.orientation.w = np.sin(0.1 * k), np.cos(0.1 * k)
            msg.poses.append(pose)
        p, q = last_pose_of_pose_array_cdr(serialize_message(msg))
        last = msg.poses[-1]
        assert p.tolist() == [last.position.x, last.position.y, last.position.z]
        assert np.allclose(quaternion_to_matrix(q), pose_to_matrix(last)[1], atol=1e-15)
    with pytest.raises(ValueError):
        last_pose_of_pose_array_cdr(serialize_message(PoseArray()))
    with pytest.raises(ValueError):
        last_pose_of_pose_array_cdr(b'\x01\x02' + bytes(60))


@pytest.mark.parametrize('frame_id', ['', 'l', 'left_camera', 'abc'])
@pytest.mark.parametrize(
    'encoding, shape', [('mono8', (480, 640)), ('mono8', (3, 5)), ('rgb8', (2, 3, 3)), ('8UC1', (7, 1))]
)
def test_the_array_built_image_is_what_rclpy_serializes_and_reads_back(frame_id, encoding, shape):
    """image_cdr against rclpy's serializer (same length; rclpy's deserializer gives the
    same message: the bytes differ only in rclpy's uninitialised padding), and RawImage
    against the message rclpy serialized: every field, the pixels as a view."""
    from builtin_interfaces.msg import Time
    from rclpy.serialization import deserialize_message, serialize_message
    from sensor_msgs.msg import Image

    from needle_model.edge import RawImage, image_cdr

    a = np.random.default_rng(len(frame_id)).integers(0, 256, shape, dtype=np.uint8)
    stamp = Time(sec=1797070427, nanosec=935123456)
    ref = Image()
    ref.header.stamp, ref.header.frame_id = stamp, frame_id
    ref.height, ref.width = shape[:2]
    ref.encoding, ref.step, ref.data = encoding, a.size // shape[0], a.tobytes()
    want = serialize_message(ref)
    raw = image_cdr(stamp, frame_id, a, encoding)
    assert len(raw) == len(want)
    assert deserialize_message(raw, Image) == ref
    got = RawImage(want)
    assert got.stamp == (stamp.sec, stamp.nanosec) and got.frame_id == frame_id
    assert (got.height, got.width, got.step) == (ref.height, ref.width, ref.step)
    assert got.encoding == encoding and not got.is_bigendian
    assert isinstance(got.data, memoryview) and bytes(got.data) == a.tobytes()


def test_bytes_that_are_not_an_image_are_refused():
    """Truncated anywhere, a length past the end, or not CDR: a ValueError, never an
    out-of-bounds read."""
    from builtin_interfaces.msg import Time

    from needle_model.edge import RawImage, image_cdr

    raw = image_cdr(Time(sec=1, nanosec=2), 'left_camera', np.zeros((4, 6), np.uint8))
    for cut in range(len(raw) - 1):
        with pytest.raises(ValueError):
            RawImage(raw[:cut])
    with pytest.raises(ValueError):
        RawImage(b'\x01\x00' + raw[2:])  # big-endian CDR: not what rmw writes
    with pytest.raises(ValueError):
        image_cdr(Time(), 'x', np.zeros((0, 4), np.uint8))


def test_the_vectorised_z_axes_are_quaternion_to_matrix_columns():
    """quaternion_z_axes against quaternion_to_matrix(q)[:, 2] one by one: random unit
    quaternions (and near-unit ones, within its 1e-3 tolerance) to 1e-15; NaN rows
    exactly where quaternion_to_matrix raises (NaN, inf, zero, norm 1.01)."""
    from needle_model.edge import quaternion_to_matrix, quaternion_z_axes

    rng = np.random.default_rng(4)
    q = rng.normal(size=(200, 4))
    q /= np.linalg.norm(q, axis=1)[:, None]
    q[:50] *= 1.0 + rng.uniform(-9e-4, 9e-4, (50, 1))
    q[50] = [np.nan, 0, 0, 1]
    q[51] = [0, np.inf, 0, 1]
    q[52] = 0.0
    q[53] = [0, 0, 0, 1.01]
    z = quaternion_z_axes(q)
    assert z.shape == (200, 3)
    for i in range(200):
        try:
            ref = quaternion_to_matrix(q[i])[:, 2]
        except ValueError:
            assert np.all(np.isnan(z[i])), i
            continue
        np.testing.assert_allclose(z[i], ref, rtol=0, atol=1e-15)
    assert np.isnan(z[50:54]).all() and np.isfinite(np.delete(z, range(50, 54), 0)).all()
    assert quaternion_z_axes([]).shape == (0, 3)


def test_the_cores_import_without_rclpy():
    """Every module of the five packages but the node files (``*_node.py``: the nodes
    and their shared rclpy half, ``needle_model.common_node``) imports in a fresh
    interpreter without bringing in rclpy or a ROS message package: the cores, ``edge``
    included, run without ROS."""
    import pathlib
    import subprocess
    import sys

    root = pathlib.Path(__file__).resolve().parents[1] / 'src'
    mods = sorted(
        f'{p.parent.name}.{p.stem}'
        for p in root.glob('*/*/*.py')
        if p.parent.name == p.parent.parent.name and not p.stem.endswith('_node') and p.stem != '__init__'
    )
    assert 'needle_model.edge' in mods and 'needle_model.model' in mods and len(mods) >= 25
    code = (
        'import importlib, sys\n'
        f'for m in {mods!r}:\n'
        '    importlib.import_module(m)\n'
        'top = {k.split(".")[0] for k in sys.modules}\n'
        'ros = sorted(t for t in top if t.endswith(("_msgs", "_srvs", "_interfaces"))\n'
        '             or t.startswith(("rclpy", "rcl_", "rosidl", "rosbag2", "rmw")))\n'
        'print(ros)\n'
    )
    out = subprocess.run([sys.executable, '-c', code], capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == '[]', f'ROS modules imported by the cores: {out.stdout}'


def test_gc_pauses_counts_each_generation_and_resets():
    """Against collections made on purpose: a full one is counted under gen2 with its
    duration (as long as the collect call, at most), a young one under gen0."""
    import gc
    import time

    from needle_model.edge import gc_pauses

    g = gc_pauses()
    g.reset()
    t = time.perf_counter()
    gc.collect()
    took = time.perf_counter() - t
    gc.collect(0)
    s = g.summary()
    assert s['gen2']['n'] == 1 and 0 < s['gen2']['max_ms'] <= took * 1e3 + 1e-3  # rounded to us
    assert s['gen0']['n'] >= 1
    g.reset()
    assert g.summary()['gen2'] == {'n': 0, 'total_ms': 0.0, 'max_ms': 0.0}


def test_the_stats_service_answers_strict_json_when_a_value_is_not_finite():
    """A node's ~/stats before its first period holds NaN (the controller's step_ms):
    the answer is still JSON a strict parser reads, the value null."""
    import json

    from rosgraph import Probe, domain_id

    from needle_model.common_node import NodeStats

    def strict(text):
        raise ValueError(f'not JSON: {text}')

    class Response:
        success, message = False, ''

    with Probe(domain_id(), 'stats_strict_json') as probe:
        stats = NodeStats(probe.node)
        stats.extra = lambda: {'step_ms': float('nan'), 'peak': float('inf'), 'n': 3}
        answer = json.loads(stats._on_stats(None, Response()).message, parse_constant=strict)
    assert answer['step_ms'] is None and answer['peak'] is None and answer['n'] == 3


def test_a_refused_start_exits_with_its_code_even_if_the_shutdown_hangs(tmp_path):
    """The exit code 2 is how start_cell learns of a refusal: a shutdown that hangs
    (rclpy's, made to sleep a minute here) may not hold it back past the watchdog."""
    import subprocess
    import sys

    script = tmp_path / 'refused.py'
    script.write_text(
        'import time\n'
        'from needle_model import common_node\n'
        'from needle_model.edge import SetupError\n'
        'common_node.rclpy.try_shutdown = lambda: time.sleep(60)\n'
        'def factory():\n'
        "    raise SetupError('parameter x = 1: allowed 2')\n"
        "common_node.run_node(factory, 'refused_node')\n"
    )
    env = {**os.environ, 'ROS_AUTOMATIC_DISCOVERY_RANGE': 'LOCALHOST'}
    run = subprocess.run([sys.executable, str(script)], capture_output=True, text=True, timeout=40, env=env)
    assert run.returncode == 2, run.stdout + run.stderr
    assert 'cannot start: parameter x = 1: allowed 2' in run.stdout + run.stderr
