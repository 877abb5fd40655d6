"""Camera models built from sensor_msgs/CameraInfo fields (no rclpy).

A :class:`CameraModel` is made from the CameraInfo fields as plain values (a dict with
``width``, ``height``, ``distortion_model``, ``d``, ``k``, ``r``, ``p``; the node
converts the message, :func:`camera_info_to_dict` does it for any object with those
attributes).

Convention (the one ``sim_phantom.cameras`` publishes and ``calibrate_stereo.py``
writes): images are *raw* (distorted by ``d`` if it is non-zero) and ``p`` is a full
3x4 projection from the **world frame** to the pixels of an ideal (undistorted,
rectified by ``r``) image. Two common cases are both covered by the same maths:

* project convention: ``r = I`` and ``p = K [R_cw | t_cw]`` (world -> this camera);
* ROS stereo convention: ``r`` = rectification rotation and ``p = K' [I | t']`` in
  the left rectified camera frame (which is then the "world").

Let ``p = K_p [R_p | t_p]`` (RQ decomposition). A raw pixel ``x`` maps to the ideal
pixel ``K_p r undistort(x)`` (``undistort`` gives normalised coordinates with ``k``
and ``d``), which is exactly what ``p`` predicts for the world point, so
``cv2.triangulatePoints(p_left, p_right, ...)`` on ideal pixels returns world points.
A world point X is seen in the raw image at ``project(K, d, r^T (R_p X + t_p))``.

Errors are :class:`CameraInfoError` with a message naming the field.
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np
import scipy.linalg

__all__ = ['CameraInfoError', 'CameraModel', 'camera_info_to_dict', 'fundamental_matrix', 'DISTORTION_MODELS']

#: accepted ``distortion_model`` names and the coefficient counts OpenCV takes
DISTORTION_MODELS = {'plumb_bob': (0, 4, 5), 'rational_polynomial': (0, 4, 5, 8, 12, 14), '': (0,)}


class CameraInfoError(ValueError):
    """CameraInfo fields that do not make a usable camera (message names the field)."""


def camera_info_to_dict(msg) -> dict:
    """The fields of a CameraInfo-like object (message or namespace) as a dict."""
    return {
        'width': int(msg.width),
        'height': int(msg.height),
        'distortion_model': str(msg.distortion_model),
        'd': np.asarray(msg.d, dtype=float).tolist(),
        'k': np.asarray(msg.k, dtype=float).tolist(),
        'r': np.asarray(msg.r, dtype=float).tolist(),
        'p': np.asarray(msg.p, dtype=float).tolist(),
    }


def _array(info, key, n, name=None):
    name = name or key
    if key not in info:
        raise CameraInfoError(f'camera_info.{name}: missing')
    try:
        a = np.asarray(info[key], dtype=float).ravel()
    except (TypeError, ValueError):
        raise CameraInfoError(f'camera_info.{name}: not numbers') from None
    if n is not None and a.size != n:
        raise CameraInfoError(f'camera_info.{name}: {a.size} values, need {n}')
    if not np.all(np.isfinite(a)):
        raise CameraInfoError(f'camera_info.{name}: non-finite values')
    return a


def _rq3(M):
    """RQ decomposition of a 3x3 matrix: M = K R, K upper triangular with a positive
    diagonal, R orthogonal."""
    K, R = scipy.linalg.rq(M)
    S = np.diag(np.where(np.diag(K) < 0, -1.0, 1.0))
    return K @ S, S @ R


@dataclass(eq=False)
class CameraModel:
    """A calibrated camera (module docstring for the convention).

    Attributes: ``width``, ``height``, ``K`` (3x3), ``D`` (distortion coefficients),
    ``R`` (3x3 rectification), ``P`` (3x4 world -> ideal pixels), and derived ``K_p``,
    ``R_p``, ``t_p`` (P = K_p [R_p | t_p]), ``center`` (world, m).
    """

    width: int
    height: int
    K: np.ndarray
    D: np.ndarray
    R: np.ndarray
    P: np.ndarray
    distortion_model: str = 'plumb_bob'

    def __post_init__(self):
        self.K = np.asarray(self.K, float).reshape(3, 3)
        self.D = np.asarray(self.D, float).ravel()
        self.R = np.asarray(self.R, float).reshape(3, 3)
        self.P = np.asarray(self.P, float).reshape(3, 4)
        if self.width <= 0 or self.height <= 0:
            raise CameraInfoError(f'camera_info.width/height: {self.width}x{self.height}, need > 0')
        if not (self.K[0, 0] > 0 and self.K[1, 1] > 0 and abs(self.K[2, 2] - 1.0) < 1e-9):
            raise CameraInfoError('camera_info.k: need fx > 0, fy > 0 and k[8] = 1')
        allowed = DISTORTION_MODELS.get(self.distortion_model)
        if allowed is None:
            raise CameraInfoError(
                f'camera_info.distortion_model: {self.distortion_model!r} is '
                f'not supported (one of {", ".join(map(repr, DISTORTION_MODELS))})'
            )
        if self.D.size not in allowed:
            raise CameraInfoError(
                f'camera_info.d: {self.D.size} coefficients for {self.distortion_model!r}, allowed {allowed}'
            )
        if np.all(self.R == 0):
            self.R = np.eye(3)  # an unset CameraInfo.r (all zeros) means "no rectification"
        if abs(np.linalg.det(self.R) - 1.0) > 1e-3 or np.abs(self.R @ self.R.T - np.eye(3)).max() > 1e-3:
            raise CameraInfoError('camera_info.r: not a rotation matrix')
        M = self.P[:, :3]
        if abs(np.linalg.det(M)) < 1e-12 * max(1.0, np.abs(M).max()) ** 3:
            raise CameraInfoError(
                'camera_info.p: the left 3x3 block is singular (need a full '
                'world -> pixel projection, see docs/perception.md)'
            )
        K_p, R_p = _rq3(M)
        if np.linalg.det(R_p) < 0:  # P defined up to scale: take the sign with det R = +1
            self.P = -self.P
            K_p, R_p = _rq3(self.P[:, :3])
        scale = K_p[2, 2]
        self.K_p = K_p / scale
        self.R_p = R_p
        self.t_p = np.linalg.solve(self.K_p, self.P[:, 3] / scale)
        self.center = -self.R_p.T @ self.t_p
        self.has_distortion = bool(np.any(self.D != 0.0))
        self._identity = (
            not self.has_distortion
            and np.allclose(self.R, np.eye(3), atol=1e-12)
            and np.allclose(self.K, self.K_p, rtol=1e-12, atol=1e-9)
        )
        self._dist = self.D if self.D.size else np.zeros(5)

    @classmethod
    def from_camera_info(cls, info: dict) -> CameraModel:
        """From the CameraInfo fields as a dict (``camera_info_to_dict``); raises
        :class:`CameraInfoError`."""
        if not isinstance(info, dict):
            raise CameraInfoError(f'camera_info: need a dict of fields, got {type(info).__name__}')
        try:
            w, h = int(info.get('width', 0)), int(info.get('height', 0))
        except (TypeError, ValueError):
            raise CameraInfoError('camera_info.width/height: not integers') from None
        k = _array(info, 'k', 9)
        p = _array(info, 'p', 12)
        r = _array(info, 'r', 9) if 'r' in info else np.eye(3).ravel()
        d = _array(info, 'd', None) if 'd' in info else np.zeros(0)
        model = str(info.get('distortion_model', 'plumb_bob') or ('plumb_bob' if not d.size else ''))
        if model == '' and d.size:
            model = 'plumb_bob'
        return cls(width=w, height=h, K=k, D=d, R=r, P=p, distortion_model=model)

    # ------------------------------------------------------------------ geometry

    def to_camera(self, X) -> np.ndarray:
        """World points (n, 3) -> raw camera frame (n, 3) (z = depth)."""
        X = np.asarray(X, float).reshape(-1, 3)
        return (X @ self.R_p.T + self.t_p) @ self.R  # r^T applied to row vectors

    def depth(self, X) -> np.ndarray:
        return self.to_camera(X)[:, 2]

    def project(self, X) -> np.ndarray:
        """World points (n, 3) -> raw (distorted) pixels (n, 2)."""
        pc = self.to_camera(X)
        if not self.has_distortion:
            with np.errstate(divide='ignore', invalid='ignore'):
                q = pc[:, :2] / pc[:, 2:3]
            return q @ self.K[:2, :2].T + self.K[:2, 2]
        uv, _ = cv2.projectPoints(pc.reshape(-1, 1, 3), np.zeros(3), np.zeros(3), self.K, self._dist)
        return uv.reshape(-1, 2)

    def project_ideal(self, X) -> np.ndarray:
        """World points (n, 3) -> ideal pixels (n, 2) (``P @ [X, 1]``)."""
        X = np.asarray(X, float).reshape(-1, 3)
        h = X @ self.P[:, :3].T + self.P[:, 3]
        with np.errstate(divide='ignore', invalid='ignore'):
            return h[:, :2] / h[:, 2:3]

    def ideal_from_raw(self, uv) -> np.ndarray:
        """Raw pixels (n, 2) -> ideal pixels (n, 2), the coordinates ``P`` predicts."""
        uv = np.asarray(uv, float).reshape(-1, 2)
        if self._identity or len(uv) == 0:
            return uv.copy()
        nrm = cv2.undistortPoints(uv.reshape(-1, 1, 2), self.K, self._dist).reshape(-1, 2)
        h = np.column_stack([nrm, np.ones(len(nrm))]) @ (self.K_p @ self.R).T
        return h[:, :2] / h[:, 2:3]

    def pixel_size_at(self, X) -> np.ndarray:
        """Size (m) of one pixel at the depth of world points X (n,) (mean focal)."""
        return self.depth(X) / np.sqrt(self.K[0, 0] * self.K[1, 1])

    @property
    def f(self) -> float:
        return float(np.sqrt(self.K[0, 0] * self.K[1, 1]))

    def same_as(self, other: CameraModel | None) -> bool:
        return (
            other is not None
            and self.width == other.width
            and self.height == other.height
            and np.array_equal(self.K, other.K)
            and np.array_equal(self.D, other.D)
            and np.array_equal(self.R, other.R)
            and np.array_equal(self.P, other.P)
        )


def fundamental_matrix(left: CameraModel, right: CameraModel) -> np.ndarray:
    """F with x_r^T F x_l = 0 for ideal pixels (from the two P's)."""
    C = np.append(left.center, 1.0)
    e_r = right.P @ C
    ex = np.array([[0, -e_r[2], e_r[1]], [e_r[2], 0, -e_r[0]], [-e_r[1], e_r[0], 0]])
    F = ex @ right.P @ np.linalg.pinv(left.P)
    return F / np.linalg.norm(F)
