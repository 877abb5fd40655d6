"""Stereo calibration from checkerboard images and the ROS camera_info YAML format
(no rclpy).

YAML format (``camera_calibration_parsers``, what ``camera_calibration`` writes)::

    image_width: 640
    image_height: 480
    camera_name: left
    camera_matrix: {rows: 3, cols: 3, data: [fx, 0, cx, 0, fy, cy, 0, 0, 1]}
    distortion_model: plumb_bob
    distortion_coefficients: {rows: 1, cols: 5, data: [k1, k2, p1, p2, k3]}
    rectification_matrix: {rows: 3, cols: 3, data: [1, 0, 0, 0, 1, 0, 0, 0, 1]}
    projection_matrix: {rows: 3, cols: 4, data: [...]}

A stereo file holds two such mappings under ``left:`` and ``right:``; one file per
camera works too. **P convention** (the tracker's, see ``camera.py``): the images are
not rectified (``rectification_matrix`` = I) and ``projection_matrix`` = K [R | t] maps
the *world* frame to this camera's undistorted pixels. :func:`calibrate_stereo` takes
the world to be the left camera's frame (P_left = K_l [I | 0], P_right = K_r [R | T]
from ``cv2.stereoCalibrate``), or the checkerboard's frame in one chosen image pair
(origin at its first inner corner, x along the first row of corners, z the board
normal), optionally placed in the world by a known board pose (e.g. the board laid on
the phantom at a pose known in the robot base frame): that is how the cell's world
(robot base) enters a real calibration.
"""

from __future__ import annotations

import glob
import os
from dataclasses import dataclass, field
from pathlib import Path

import cv2
import numpy as np
import yaml

__all__ = [
    'CalibrationError',
    'camera_info_from_yaml',
    'camera_info_to_yaml',
    'load_calibration',
    'save_calibration',
    'find_corners',
    'calibrate_stereo',
    'StereoCalibration',
    'expand_image_paths',
    'parse_squares',
]


class CalibrationError(ValueError):
    """A calibration file or input that cannot be used (the message says why)."""


def _matrix(d, key, rows, cols, src):
    m = d.get(key)
    if not isinstance(m, dict) or 'data' not in m:
        raise CalibrationError(f'{src}: {key}: need a mapping with rows, cols, data')
    data = np.asarray(m['data'], float).ravel()
    if rows is not None and data.size != rows * (cols or 1):
        raise CalibrationError(f'{src}: {key}: {data.size} values, need {rows}x{cols}')
    return data


def camera_info_from_yaml(d: dict, src: str = '<yaml>') -> dict:
    """CameraInfo fields (dict: width, height, distortion_model, d, k, r, p, plus
    camera_name) from one camera's YAML mapping."""
    if not isinstance(d, dict):
        raise CalibrationError(f'{src}: a camera calibration must be a mapping')
    for key in ('image_width', 'image_height', 'camera_matrix', 'projection_matrix'):
        if key not in d:
            raise CalibrationError(f'{src}: missing {key}')
    k = _matrix(d, 'camera_matrix', 3, 3, src)
    p = _matrix(d, 'projection_matrix', 3, 4, src)
    r = _matrix(d, 'rectification_matrix', 3, 3, src) if 'rectification_matrix' in d else np.eye(3).ravel()
    dist = (
        _matrix(d, 'distortion_coefficients', None, None, src)
        if 'distortion_coefficients' in d
        else np.zeros(5)
    )
    return {
        'width': int(d['image_width']),
        'height': int(d['image_height']),
        'camera_name': str(d.get('camera_name', '')),
        'distortion_model': str(d.get('distortion_model', 'plumb_bob')),
        'd': dist.tolist(),
        'k': k.tolist(),
        'r': r.tolist(),
        'p': p.tolist(),
    }


def camera_info_to_yaml(info: dict, camera_name: str) -> dict:
    """The YAML mapping of one camera from CameraInfo fields."""
    d = [float(x) for x in info['d']]
    return {
        'image_width': int(info['width']),
        'image_height': int(info['height']),
        'camera_name': camera_name,
        'camera_matrix': {'rows': 3, 'cols': 3, 'data': [float(x) for x in info['k']]},
        'distortion_model': info.get('distortion_model', 'plumb_bob'),
        'distortion_coefficients': {'rows': 1, 'cols': len(d), 'data': d},
        'rectification_matrix': {'rows': 3, 'cols': 3, 'data': [float(x) for x in info['r']]},
        'projection_matrix': {'rows': 3, 'cols': 4, 'data': [float(x) for x in info['p']]},
    }


def load_calibration(path, side: str | None = None) -> dict:
    """Read a calibration YAML. A stereo file (``left:``/``right:``) gives
    {'left': info, 'right': info} (or the one ``side``); a single-camera file gives
    that camera's info (whatever ``side``)."""
    path = Path(path)
    try:
        d = yaml.safe_load(path.read_text())
    except OSError as e:
        raise CalibrationError(f'{path}: cannot read: {e.strerror or e}') from None
    except yaml.YAMLError as e:
        raise CalibrationError(f'{path}: not valid YAML: {e}') from None
    if not isinstance(d, dict):
        raise CalibrationError(f'{path}: not a calibration mapping')
    if 'left' in d or 'right' in d:
        out = {s: camera_info_from_yaml(d[s], f'{path}: {s}') for s in ('left', 'right') if s in d}
        if side is not None:
            if side not in out:
                raise CalibrationError(f'{path}: has no {side!r} camera')
            return out[side]
        return out
    info = camera_info_from_yaml(d, str(path))
    return info if side is not None else {'camera': info}


def save_calibration(path, infos: dict, names: dict | None = None) -> None:
    """Write {'left': info, 'right': info} as one stereo YAML file."""
    names = names or {}
    doc = {side: camera_info_to_yaml(info, names.get(side, side)) for side, info in infos.items()}
    text = (
        '# Stereo calibration (ROS camera_info YAML per camera). Images are not rectified\n'
        '# (rectification_matrix = I); projection_matrix = K [R | t] maps the world frame\n'
        '# to undistorted pixels of this camera (stereo_tracker convention).\n'
    )
    Path(path).write_text(text + yaml.safe_dump(doc, sort_keys=False, default_flow_style=None))


# --------------------------------------------------------------------------------------
# calibration


def parse_squares(text: str) -> tuple[int, int]:
    """'9x6' -> (9, 6) squares (8 x 5 inner corners)."""
    try:
        a, b = (int(v) for v in str(text).lower().split('x'))
    except ValueError:
        raise CalibrationError(f'--squares {text!r}: need NXxNY, e.g. 9x6') from None
    if a < 3 or b < 3:
        raise CalibrationError(f'--squares {text!r}: need at least 3x3 squares')
    return a, b


def expand_image_paths(spec) -> list[str]:
    """A folder (all .png/.jpg/.jpeg/.bmp/.tif in it), a glob, or a list of either,
    sorted by name."""
    specs = [spec] if isinstance(spec, (str, os.PathLike)) else list(spec)
    out = []
    for s in specs:
        s = str(s)
        if os.path.isdir(s):
            out += [
                str(p)
                for p in Path(s).iterdir()
                if p.suffix.lower() in ('.png', '.jpg', '.jpeg', '.bmp', '.tif', '.tiff')
            ]
        else:
            hits = glob.glob(s)
            if not hits and os.path.isfile(s):
                hits = [s]
            out += hits
    return sorted(out)


def find_corners(image: np.ndarray, squares=(9, 6)):
    """Sub-pixel inner corners (n, 2) of a checkerboard in a grey image, ordered so that
    the first corner is above the last one (the same physical order in both cameras
    of an upright rig, as ROS camera_calibration does); None if not found."""
    pattern = (squares[0] - 1, squares[1] - 1)
    flags = cv2.CALIB_CB_ADAPTIVE_THRESH | cv2.CALIB_CB_NORMALIZE_IMAGE
    ok, c = cv2.findChessboardCorners(image, pattern, flags=flags)
    if not ok:
        return None
    c = cv2.cornerSubPix(
        image, c, (5, 5), (-1, -1), (cv2.TERM_CRITERIA_EPS + cv2.TERM_CRITERIA_MAX_ITER, 50, 1e-4)
    )
    c = c.reshape(-1, 2).astype(np.float64)
    if c[0, 1] > c[-1, 1]:
        c = c[::-1].copy()
    return c


@dataclass
class StereoCalibration:
    left: dict  # CameraInfo fields
    right: dict
    rms_left: float  # px, calibrateCamera
    rms_right: float
    rms_stereo: float  # px, stereoCalibrate (intrinsics fixed)
    R: np.ndarray  # right-from-left rotation
    T: np.ndarray  # right-from-left translation (m)
    pairs_used: int
    skipped: list = field(default_factory=list)  # (left path, right path, reason)

    @property
    def baseline(self) -> float:
        return float(np.linalg.norm(self.T))


def _read_grey(path):
    img = cv2.imread(str(path), cv2.IMREAD_GRAYSCALE)
    if img is None:
        raise CalibrationError(f'{path}: cannot read the image')
    return img


def calibrate_stereo(
    left_paths,
    right_paths,
    squares=(9, 6),
    square: float = 0.01,
    world: str = 'left',
    board_index: int = 0,
    board_pose=None,
    fix_k3: bool = True,
    zero_tangent: bool = True,
    zero_distortion: bool = False,
) -> StereoCalibration:
    """Calibrate both cameras and their relative pose from checkerboard image pairs
    (``left_paths[i]`` and ``right_paths[i]`` show the same board pose).

    ``world``: 'left' (the left camera frame) or 'board' (the board in pair
    ``board_index`` of the pairs used, placed in the world by ``board_pose``, a 4x4
    board -> world transform, identity by default). Distortion: k1 and k2 by default;
    ``fix_k3``/``zero_tangent`` False also estimate k3/p1 p2 (with a narrow field of
    view and a small board they trade off against the principal point: measured 4 px
    off with p1 p2 free, 0.5 px without), ``zero_distortion`` fixes all at 0.
    Raises CalibrationError.
    """
    left_paths, right_paths = list(left_paths), list(right_paths)
    if len(left_paths) != len(right_paths):
        raise CalibrationError(
            f'{len(left_paths)} left but {len(right_paths)} right images: '
            'need the same number, paired by sorted name'
        )
    if not left_paths:
        raise CalibrationError('no images')
    nx, ny = squares
    grid = np.zeros(((nx - 1) * (ny - 1), 3), np.float32)
    jj, ii = np.mgrid[0 : ny - 1, 0 : nx - 1]
    grid[:, 0] = ii.ravel() * square
    grid[:, 1] = jj.ravel() * square
    obj, pl, pr, skipped = [], [], [], []
    size_l = size_r = None
    for a, b in zip(left_paths, right_paths):
        ia, ib = _read_grey(a), _read_grey(b)
        if size_l is None:
            size_l, size_r = ia.shape[::-1], ib.shape[::-1]
        if ia.shape[::-1] != size_l or ib.shape[::-1] != size_r:
            skipped.append((a, b, 'image size differs from the first pair'))
            continue
        ca, cb = find_corners(ia, squares), find_corners(ib, squares)
        if ca is None or cb is None:
            skipped.append(
                (
                    a,
                    b,
                    'board not found in '
                    + ('both views' if ca is None and cb is None else 'left' if ca is None else 'right'),
                )
            )
            continue
        obj.append(grid)
        pl.append(ca.astype(np.float32).reshape(-1, 1, 2))
        pr.append(cb.astype(np.float32).reshape(-1, 1, 2))
    if len(obj) < 3:
        raise CalibrationError(
            f'the board ({nx}x{ny} squares) was found in both views of only '
            f'{len(obj)} pair(s); need at least 3 (better 10+, tilted)'
        )
    flags = (cv2.CALIB_FIX_K3 if fix_k3 else 0) | (cv2.CALIB_ZERO_TANGENT_DIST if zero_tangent else 0)
    if zero_distortion:
        flags |= cv2.CALIB_FIX_K1 | cv2.CALIB_FIX_K2 | cv2.CALIB_FIX_K3 | cv2.CALIB_ZERO_TANGENT_DIST
    rms_l, K_l, D_l, rv_l, tv_l = cv2.calibrateCamera(obj, pl, size_l, None, None, flags=flags)
    rms_r, K_r, D_r, _, _ = cv2.calibrateCamera(obj, pr, size_r, None, None, flags=flags)
    crit = (cv2.TERM_CRITERIA_EPS + cv2.TERM_CRITERIA_MAX_ITER, 100, 1e-9)
    rms_s, *_, R, T, _E, _F = cv2.stereoCalibrate(
        obj, pl, pr, K_l, D_l, K_r, D_r, size_l, flags=cv2.CALIB_FIX_INTRINSIC, criteria=crit
    )
    T = T.ravel()
    if world == 'left':
        R_wl, t_wl = np.eye(3), np.zeros(3)  # world -> left camera
    elif world == 'board':
        if not 0 <= board_index < len(obj):
            raise CalibrationError(f'board index {board_index} out of range: {len(obj)} pairs used')
        R_bl = cv2.Rodrigues(rv_l[board_index])[0]  # board -> left camera
        t_bl = tv_l[board_index].ravel()
        Tbw = np.eye(4) if board_pose is None else np.asarray(board_pose, float)
        R_wb, t_wb = Tbw[:3, :3].T, -Tbw[:3, :3].T @ Tbw[:3, 3]  # world -> board
        R_wl, t_wl = R_bl @ R_wb, R_bl @ t_wb + t_bl
    else:
        raise CalibrationError(f"world must be 'left' or 'board', got {world!r}")
    P_l = K_l @ np.hstack([R_wl, t_wl[:, None]])
    P_r = K_r @ np.hstack([R @ R_wl, (R @ t_wl + T)[:, None]])

    def info(size, K, D, P):
        return {
            'width': int(size[0]),
            'height': int(size[1]),
            'distortion_model': 'plumb_bob',
            'd': D.ravel().tolist(),
            'k': K.ravel().tolist(),
            'r': np.eye(3).ravel().tolist(),
            'p': P.ravel().tolist(),
        }

    return StereoCalibration(
        info(size_l, K_l, D_l, P_l),
        info(size_r, K_r, D_r, P_r),
        float(rms_l),
        float(rms_r),
        float(rms_s),
        R,
        T,
        len(obj),
        skipped,
    )
