"""The small shared pieces of the nodes (needle_model.ros_common), without a graph."""
import numpy as np
import pytest

from needle_model.ros_common import DurationHistogram, ms_summary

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
    h.add(float('nan'))                         # ignored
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
    assert s == {'n': 4, 'p50': round(float(np.percentile(finite, 50)), 2),
                 'p95': round(float(np.percentile(finite, 95)), 2), 'max': 10.0}


@pytest.mark.parametrize('frame_id, n', [('world', 127), ('w', 3), ('world', 0), ('abcd', 1),
                                         ('camera_left_optical', 64)])
def test_the_array_built_pose_array_is_byte_for_byte_what_rclpy_serializes(frame_id, n):
    """pose_array_cdr against rclpy's own serializer (the reference), for frame names of
    every length modulo 4 and 8 (the CDR padding) and an empty array: the same length and
    the same bytes, except in the alignment padding (which rclpy leaves uninitialised:
    there ours are zero); and the message deserializes back to the same numbers."""
    from builtin_interfaces.msg import Time
    from geometry_msgs.msg import Pose, PoseArray
    from rclpy.serialization import deserialize_message, serialize_message

    from needle_model.ros_common import pose_array_cdr, tangent_quaternion, tangent_quaternions
    rng = np.random.default_rng(n)
    pts = rng.normal(size=(n, 3))
    tg = rng.normal(size=(n, 3))
    tg[:1] = [0.0, 0.0, -1.0]                  # the flipped tangent branch
    q = tangent_quaternions(tg)
    for qi, ti in zip(q, tg):
        assert np.allclose(qi, tangent_quaternion(ti), atol=1e-15)
    stamp = Time(sec=1797070427, nanosec=935123456)
    ref = PoseArray()
    ref.header.stamp, ref.header.frame_id = stamp, frame_id
    for p, qq in zip(pts, q):
        pose = Pose()
        pose.position.x, pose.position.y, pose.position.z = (float(v) for v in p)
        pose.orientation.x, pose.orientation.y, pose.orientation.z, pose.orientation.w = (float(v) for v in qq)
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


def test_the_last_pose_is_read_straight_from_the_serialized_bytes():
    """last_pose_of_pose_array_cdr against rclpy's deserializer; an empty array and
    bytes that are not CDR are refused."""
    from geometry_msgs.msg import Pose, PoseArray
    from rclpy.serialization import serialize_message

    from needle_model.ros_common import last_pose_of_pose_array_cdr, pose_to_matrix, quaternion_to_matrix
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
