"""The stereo_tracker node (and the capture node feeding it) in real processes on a
private localhost graph: rendered images + camera_info in, shape and tip out; a bad
image gives a diagnostic with the reason and the node keeps tracking; the capture node
publishes two MJPG video files with their calibration and fails clearly on a missing
file."""

import math
from pathlib import Path

import cv2
import numpy as np
import pytest
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import PoseArray, PoseStamped
from rclpy.qos import QoSProfile, ReliabilityPolicy, qos_profile_sensor_data
from scipy.spatial.transform import Rotation
from sensor_msgs.msg import CameraInfo, Image

from sim_phantom.render import StereoRenderer
from sim_phantom.scene import load_scene
from stereo_tracker.calibration import save_calibration

pytestmark = pytest.mark.filterwarnings('ignore:module .sre_:DeprecationWarning')

ROOT = Path(__file__).resolve().parents[1]
SCENE = ROOT / 'config' / 'scenes' / 'default.yaml'
RELIABLE1 = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE)
DEPTH, BEND = 0.04, 0.002  # m: tip 40 mm past the entry, bent 2 mm along x there


@pytest.fixture(scope='module')
def scene():
    return load_scene(SCENE)


def needle_points(scene, depth=DEPTH, bend=BEND, n=600):
    ins, L = scene.insertion, scene.needle.length
    s = np.linspace(0.0, L, n)
    p = ins.point + depth * ins.direction - (L - s)[:, None] * ins.direction
    inside = np.clip((s - (L - depth)) / depth, 0.0, None)  # bent past the entry only
    return p + np.outer(bend * inside**2, [1.0, 0.0, 0.0])


def info_msg(cam, stamp):
    d = cam.camera_info_dict()
    m = CameraInfo()
    m.header.stamp, m.header.frame_id = stamp, 'world'
    m.width, m.height, m.distortion_model = d['width'], d['height'], d['distortion_model']
    m.d, m.k, m.r, m.p = d['d'], d['k'], d['r'], d['p']
    return m


def image_msg(img, stamp, encoding='mono8'):
    m = Image()
    m.header.stamp, m.header.frame_id = stamp, 'world'
    m.height, m.width = img.shape[:2]
    m.encoding = encoding
    m.step = img.strides[0]
    m.data = img.tobytes()
    return m


def xyz(p):
    return np.array([p.x, p.y, p.z])


def status_of(msg):
    return next((s for s in msg.status if s.name == 'stereo_tracker'), None)


def test_tracker_node_tracks_rendered_images_and_survives_a_bad_one(ros_graph, scene):
    renderer = StereoRenderer(scene)
    pts = needle_points(scene)
    rng = np.random.default_rng(5)
    pairs = [renderer.render(pts, rng) for _ in range(3)]
    node = ros_graph.start_module(
        'stereo_tracker', 'stereo_tracker.tracker_node', params_file=ROOT / 'config' / 'stereo_tracker.yaml'
    )
    probe = ros_graph.probe()
    shapes = probe.subscribe('/needle/tracked/shape', PoseArray, RELIABLE1)
    tips = probe.subscribe('/needle/tracked/tip', PoseStamped, RELIABLE1)
    diags = probe.subscribe('/diagnostics', DiagnosticArray, 50)
    pubs = {
        (s, k): probe.publisher(f'/stereo/{s}/{k}', t, qos_profile_sensor_data)
        for s in ('left', 'right')
        for k, t in (('image_raw', Image), ('camera_info', CameraInfo))
    }
    for (s, k), pub in pubs.items():
        probe.wait_until(lambda pub=pub: pub.get_subscription_count() >= 1, 20.0, f'{s} {k} subscriber')
    assert node.poll() is None, node.log()
    sent = {'n': 0}

    def send(left_encoding='mono8', left_image=None):
        stamp = probe.stamp()
        a, b = pairs[sent['n'] % len(pairs)]
        sent['n'] += 1
        for side, cam, img in (('left', renderer.left_camera, a), ('right', renderer.right_camera, b)):
            pubs[(side, 'camera_info')].publish(info_msg(cam, stamp))
            if side == 'left' and left_image is not None:
                img = left_image
            pubs[(side, 'image_raw')].publish(
                image_msg(img, stamp, left_encoding if side == 'left' else 'mono8')
            )
        return stamp

    # --- good pairs: shape and tip arrive within a few seconds
    probe.spin_for(0.0)
    end = probe.now() + 10.0
    while not len(tips) and probe.now() < end:
        send()
        probe.spin_for(1 / 15)
    last = [status_of(m).message for m in diags.messages if status_of(m) is not None][-1:]
    assert len(tips), f'no tip; last diagnostic {last}; log:\n{node.log()}'
    tip = tips.messages[-1]
    shape = probe.wait_for(shapes, timeout=2.0)
    assert tip.header.frame_id == 'world' and shape.header.frame_id == 'world'
    assert np.linalg.norm(xyz(tip.pose.position) - pts[-1]) < 0.5e-3
    assert len(shape.poses) == 21
    ins = scene.insertion
    assert np.linalg.norm(xyz(shape.poses[0].position) - ins.point) < 0.5e-3  # from the entry
    assert np.linalg.norm(xyz(shape.poses[-1].position) - pts[-1]) < 0.5e-3  # to the tip
    q = tip.pose.orientation
    z_axis = Rotation.from_quat([q.x, q.y, q.z, q.w]).apply([0.0, 0.0, 1.0])
    true_tangent = (pts[-1] - pts[-2]) / np.linalg.norm(pts[-1] - pts[-2])
    assert math.degrees(math.acos(np.clip(z_axis @ true_tangent, -1, 1))) < 1.0
    good = status_of(
        probe.wait_for(
            diags, lambda m: status_of(m) is not None and status_of(m).message.startswith('ok'), timeout=3.0
        )
    )
    values = {kv.key: kv.value for kv in good.values}
    assert int(values['pairs']) >= 1 and 'rejected' in values and 'not_found' in values

    # --- a bad image (unknown encoding): a diagnostic with the reason, the node lives on
    def send_until_diagnosed(text, **bad_frame):
        """Send the bad frame (best-effort images may be lost: again every 0.2 s) until
        a diagnostic whose message contains ``text`` arrives; that status."""
        n = len(diags)
        end = probe.now() + 5.0
        while probe.now() < end:
            send(**bad_frame)
            probe.spin_for(0.2)
            hit = [
                status_of(m)
                for m in diags.messages[n:]
                if status_of(m) is not None and text in status_of(m).message
            ]
            if hit:
                return hit[0]
        raise AssertionError(
            f'no diagnostic with {text!r}; got {[status_of(m).message for m in diags.messages[n:]]}'
        )

    bad = send_until_diagnosed('unsupported encoding', left_encoding='yuv422')
    assert bad.level == bytes([1])  # WARN
    assert {kv.key: kv.value for kv in bad.values}['status'] == 'skipped'
    # and an image whose size does not match its camera_info
    send_until_diagnosed('but its camera_info says 640x480', left_image=np.full((240, 320), 200, np.uint8))
    assert node.poll() is None, node.log()
    n_tips = len(tips)
    end = probe.now() + 5.0
    while len(tips) <= n_tips and probe.now() < end:
        send()
        probe.spin_for(1 / 15)
    assert len(tips) > n_tips, 'no tip after the bad frames'
    assert node.poll() is None


def write_video(path, frames, fps=10.0):
    h, w = frames[0].shape
    vw = cv2.VideoWriter(str(path), cv2.VideoWriter_fourcc(*'MJPG'), fps, (w, h), True)
    assert vw.isOpened()
    for f in frames:
        vw.write(cv2.cvtColor(f, cv2.COLOR_GRAY2BGR))
    vw.release()


def test_capture_node_publishes_video_files_with_their_calibration(ros_graph, scene, tmp_path):
    renderer = StereoRenderer(scene)
    rng = np.random.default_rng(9)
    frames = [renderer.render(needle_points(scene), rng) for _ in range(5)]
    for i, side in enumerate(('left', 'right')):
        write_video(tmp_path / f'{side}.avi', [f[i] for f in frames])
    calib = tmp_path / 'stereo.yaml'
    save_calibration(
        calib,
        {'left': renderer.left_camera.camera_info_dict(), 'right': renderer.right_camera.camera_info_dict()},
    )
    cap = ros_graph.start_module(
        'stereo_capture',
        'stereo_tracker.capture_node',
        params={
            'left_source': str(tmp_path / 'left.avi'),
            'right_source': str(tmp_path / 'right.avi'),
            'calibration': str(calib),
            'rate': 15.0,
        },
    )
    tracker = ros_graph.start_module('stereo_tracker', 'stereo_tracker.tracker_node')
    probe = ros_graph.probe()
    images = {
        s: probe.subscribe(f'/stereo/{s}/image_raw', Image, qos_profile_sensor_data)
        for s in ('left', 'right')
    }
    infos = {
        s: probe.subscribe(f'/stereo/{s}/camera_info', CameraInfo, qos_profile_sensor_data)
        for s in ('left', 'right')
    }
    tips = probe.subscribe('/needle/tracked/tip', PoseStamped, RELIABLE1)
    for s, cam in (('left', renderer.left_camera), ('right', renderer.right_camera)):
        img = probe.wait_for(images[s], timeout=20.0)
        assert (img.encoding, img.width, img.height) == ('mono8', cam.width, cam.height)
        arr = np.frombuffer(img.data, np.uint8).reshape(img.height, img.step)[:, : img.width]
        assert abs(float(np.median(arr)) - scene.cameras.background) < 3  # the video's content
        info = probe.wait_for(infos[s], timeout=5.0)
        np.testing.assert_allclose(np.asarray(info.p), cam.P.ravel(), rtol=1e-9)
    probe.spin_for(0.3)
    stamps_l = {(m.header.stamp.sec, m.header.stamp.nanosec) for m in images['left'].messages}
    stamps_r = {(m.header.stamp.sec, m.header.stamp.nanosec) for m in images['right'].messages}
    assert stamps_l & stamps_r, 'left and right frames share stamps'
    # the tracker follows the needle through the JPEG-compressed video
    tip = probe.wait_for(tips, timeout=10.0)
    assert np.linalg.norm(xyz(tip.pose.position) - needle_points(scene)[-1]) < 1e-3
    assert cap.poll() is None and tracker.poll() is None, cap.log() + tracker.log()

    # a missing file stops the start with a clear message
    bad = ros_graph.start_module(
        'stereo_capture_bad',
        'stereo_tracker.capture_node',
        params={
            'left_source': str(tmp_path / 'missing.avi'),
            'right_source': str(tmp_path / 'right.avi'),
            'calibration': str(calib),
        },
    )
    assert bad.wait(timeout=15.0) == 2
    assert 'missing.avi' in bad.log() and 'does not exist' in bad.log()
