"""Stereo calibration: rendered checkerboards seen by the default scene's known cameras
-> scripts/calibrate_stereo.py -> the ROS camera_info YAML, compared with the truth
(K within 1 %, baseline within 1 %, RMS < 0.5 px), and the YAML read back."""

import re
import subprocess
import sys
from pathlib import Path

import cv2
import numpy as np
import pytest
import yaml

from sim_phantom.cameras import stereo_pair
from sim_phantom.render import checkerboard_corners, render_checkerboard
from sim_phantom.scene import load_scene
from stereo_tracker.calibration import CalibrationError, calibrate_stereo, load_calibration, parse_squares
from stereo_tracker.camera import CameraModel

ROOT = Path(__file__).resolve().parents[1]
SCRIPT = ROOT / 'scripts' / 'calibrate_stereo.py'
SQUARES, SQUARE = (9, 6), 0.01


@pytest.fixture(scope='module')
def cameras():
    return stereo_pair(load_scene(ROOT / 'config' / 'scenes' / 'default.yaml'))


def board_poses(left, right, count=12, margin=15.0):
    """Board -> world poses around the point both cameras look at, facing them, tilted
    by up to 30 deg and moved +-2-3 cm, kept only if the whole board (with its border)
    is inside both images."""
    centre = 0.5 * (np.asarray(left.spec.look_at) + np.asarray(right.spec.look_at))
    face = 0.5 * (left.position + right.position) - centre
    face /= np.linalg.norm(face)
    up = np.asarray(left.spec.up, float)
    z = -face
    y = -(up - up @ z * z)
    y /= np.linalg.norm(y)
    x = np.cross(y, z)
    R0 = np.column_stack([x, y, z])
    half = np.array([(SQUARES[0] - 2) / 2 * SQUARE, (SQUARES[1] - 2) / 2 * SQUARE, 0.0])
    dist = np.linalg.norm(0.5 * (left.position + right.position) - centre)
    out = []
    rng = np.random.default_rng(3)
    for _k in range(200):
        yaw, pitch, roll = rng.uniform(-30, 30), rng.uniform(-30, 30), rng.uniform(-10, 10)
        R = (
            cv2.Rodrigues(up * np.radians(yaw))[0]
            @ cv2.Rodrigues(x * np.radians(pitch))[0]
            @ cv2.Rodrigues(z * np.radians(roll))[0]
            @ R0
        )
        c = (
            centre
            + rng.uniform(-0.08, 0.08) * dist * x
            + rng.uniform(-0.05, 0.05) * dist * y
            + rng.uniform(-0.1, 0.1) * dist * face
        )
        T = np.eye(4)
        T[:3, :3] = R
        T[:3, 3] = c - R @ half
        # board with its one-square border, as render_checkerboard draws it
        border = checkerboard_corners(T, (SQUARES[0] + 4, SQUARES[1] + 4), SQUARE) - R @ np.array(
            [2 * SQUARE, 2 * SQUARE, 0.0]
        )
        if all(cam.in_image(border, margin).all() for cam in (left, right)):
            out.append(T)
        if len(out) == count:
            return out
    raise AssertionError(f'only {len(out)} board poses fit both images')


@pytest.fixture(scope='module')
def board_images(cameras, tmp_path_factory):
    left, right = cameras
    root = tmp_path_factory.mktemp('boards')
    rng = np.random.default_rng(7)
    for side, cam in (('left', left), ('right', right)):
        (root / side).mkdir()
    for i, T in enumerate(board_poses(left, right)):
        for side, cam in (('left', left), ('right', right)):
            img = render_checkerboard(cam, T, SQUARES, SQUARE, rng=rng)
            cv2.imwrite(str(root / side / f'board_{i:02d}.png'), img)
    return root


def test_calibrate_stereo_script_recovers_the_known_rig(cameras, board_images, tmp_path):
    out = tmp_path / 'stereo.yaml'
    run = subprocess.run(
        [
            sys.executable,
            str(SCRIPT),
            str(board_images / 'left'),
            str(board_images / 'right'),
            '--squares',
            '9x6',
            '--square',
            '0.01',
            '-o',
            str(out),
        ],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert run.returncode == 0, run.stderr + run.stdout
    assert 'RMS reprojection error' in run.stdout
    m = re.search(
        r'RMS reprojection error: left ([\d.]+) px, right ([\d.]+) px, '
        r'stereo ([\d.]+) px',
        run.stdout,
    )
    assert m, run.stdout
    assert max(float(v) for v in m.groups()) < 0.5, run.stdout

    doc = yaml.safe_load(out.read_text())
    for side, cam in zip(('left', 'right'), cameras):
        c = doc[side]
        assert c['camera_name'] == side and c['distortion_model'] == 'plumb_bob'
        assert (c['image_width'], c['image_height']) == (cam.width, cam.height)
        assert c['rectification_matrix']['data'] == [1.0, 0, 0, 0, 1.0, 0, 0, 0, 1.0]
        K = np.array(c['camera_matrix']['data']).reshape(3, 3)
        for i, j in ((0, 0), (1, 1), (0, 2), (1, 2)):
            assert K[i, j] == pytest.approx(cam.K[i, j], rel=0.01), (side, i, j, K, cam.K)

    # P convention: world = left camera frame; the baseline is the true one
    infos = load_calibration(out)
    left, right = (CameraModel.from_camera_info(infos[s]) for s in ('left', 'right'))
    np.testing.assert_allclose(left.center, 0.0, atol=1e-9)
    true_baseline = np.linalg.norm(cameras[1].position - cameras[0].position)
    assert np.linalg.norm(right.center) == pytest.approx(true_baseline, rel=0.01)
    # the relative rotation is the true one (to 0.2 deg)
    R_true = cameras[1].R_cw @ cameras[0].R_cw.T
    ang = np.degrees(np.linalg.norm(cv2.Rodrigues(right.R_p @ R_true.T)[0]))
    assert ang < 0.2


def test_world_from_a_board_pose_gives_world_to_pixel_projections(cameras, board_images):
    """With --world board:0 placed at its true pose, P maps world points to pixels."""
    left, right = cameras
    T0 = board_poses(left, right)[0]
    paths = {s: sorted(str(p) for p in (board_images / s).iterdir()) for s in ('left', 'right')}
    cal = calibrate_stereo(
        paths['left'], paths['right'], SQUARES, SQUARE, world='board', board_index=0, board_pose=T0
    )
    X = checkerboard_corners(T0, SQUARES, SQUARE)
    X = np.vstack([X, X.mean(axis=0) + [0.0, 0.0, 0.02]])  # and a point off the board
    for info, cam in ((cal.left, left), (cal.right, right)):
        model = CameraModel.from_camera_info(info)
        err = np.linalg.norm(model.project(X) - cam.project(X), axis=1)
        assert err.max() < 1.0, err.max()


def test_calibration_errors_are_clear(tmp_path, board_images):
    with pytest.raises(CalibrationError, match='NXxNY'):
        parse_squares('9by6')
    lp = sorted(str(p) for p in (board_images / 'left').iterdir())
    with pytest.raises(CalibrationError, match='same number'):
        calibrate_stereo(lp, lp[:-1])
    run = subprocess.run(
        [sys.executable, str(SCRIPT), str(tmp_path / 'none'), str(tmp_path), '-o', str(tmp_path / 'x.yaml')],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert run.returncode == 2 and 'no left images' in run.stderr
    blank = tmp_path / 'blank'
    blank.mkdir()
    for i in range(3):
        cv2.imwrite(str(blank / f'{i}.png'), np.full((480, 640), 200, np.uint8))
    run = subprocess.run(
        [sys.executable, str(SCRIPT), str(blank), str(blank), '-o', str(tmp_path / 'x.yaml')],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert run.returncode == 2 and 'found in both views of only 0' in run.stderr


def test_the_example_calibration_file_is_a_usable_stereo_calibration():
    infos = load_calibration(ROOT / 'config' / 'calibration_example.yaml')
    assert set(infos) == {'left', 'right'}
    left, right = (CameraModel.from_camera_info(infos[s]) for s in ('left', 'right'))
    assert left.width == 640 and np.linalg.norm(left.center - right.center) > 0.05
