"""Pinhole cameras of the simulated stereo rig (no distortion), OpenCV convention.

Camera frame: z forward (optical axis), x right, y down. A camera is placed by its
``position``, a ``look_at`` point and an ``up`` vector (world frame): z = unit(look_at
- position), x = unit(z x up), y = z x x, so world ``up`` appears upwards in the image
(towards smaller v). ``R_cw`` (rows x, y, z) and ``t_cw = -R_cw @ position`` map world
points to the camera: ``p_cam = R_cw @ p_world + t_cw``; pixels are
``(u, v) = (fx x/z + cx, fy y/z + cy)``, exactly what ``cv2.projectPoints`` gives with
``rvec = Rodrigues(R_cw)``, ``tvec = t_cw``, ``K`` and ``D = 0``.

Stereo convention of :meth:`PinholeCamera.camera_info_dict` (the tracker relies on it)
=====================================================================================
The simulated rig converges on the phantom, so its images are **not rectified**
(``stereoRectify`` warps strongly converging rigs badly). Each camera's CameraInfo is:

* ``d`` = 5 zeros (``plumb_bob``), ``k`` = K: the images are already undistorted;
* ``r`` = identity: no rectification rotation;
* ``p`` = **K [R_cw | t_cw]**, the full 3x4 projection from the **world frame**
  (robot base, m) to this camera's pixels, with its own t_cw (not the ROS
  "Tx = -fx B" form, which only applies to rectified pairs with P relative to the
  left camera). For a world point X: ``[u w, v w, w] = P @ [X, 1]`` and ``w`` is the
  depth along the optical axis.

So ``cv2.triangulatePoints(P_left, P_right, uv_left, uv_right)`` returns points
directly in the world frame, and the extrinsics follow from P = K [R | t]
(``R = K^-1 P[:, :3]``, ``t = K^-1 P[:, 3]``). The header frame_id the node uses
should be the world frame for both cameras.

This module imports no rclpy.
"""

from __future__ import annotations

import numpy as np

from .scene import CameraSpec, Scene

__all__ = ['PinholeCamera', 'look_at_rotation', 'stereo_pair']


def look_at_rotation(position, look_at, up) -> np.ndarray:
    """World->camera rotation R_cw (rows = camera x right, y down, z forward in world
    coordinates) of a camera at ``position`` looking at ``look_at`` with ``up``."""
    position = np.asarray(position, dtype=float)
    z = np.asarray(look_at, dtype=float) - position
    z = z / np.linalg.norm(z)
    x = np.cross(z, np.asarray(up, dtype=float))
    nx = np.linalg.norm(x)
    if nx < 1e-9:
        raise ValueError('up vector is parallel to the viewing direction')
    x = x / nx
    y = np.cross(z, x)
    return np.vstack([x, y, z])


class PinholeCamera:
    """An undistorted pinhole camera built from a :class:`CameraSpec`.

    Attributes: ``name``, ``width``, ``height``, ``K`` (3x3), ``D`` (5 zeros),
    ``R_cw`` (3x3), ``t_cw`` (3,), ``position`` (3,), ``P`` = K [R_cw | t_cw] (3x4).
    """

    def __init__(self, spec: CameraSpec):
        self.spec = spec
        self.name = spec.name
        self.width = int(spec.width)
        self.height = int(spec.height)
        self.K = np.array([[spec.fx, 0.0, spec.cx], [0.0, spec.fy, spec.cy], [0.0, 0.0, 1.0]])
        self.D = np.zeros(5)
        self.position = np.array(spec.position, dtype=float)
        self.R_cw = look_at_rotation(spec.position, spec.look_at, spec.up)
        self.t_cw = -self.R_cw @ self.position
        self.P = self.K @ np.hstack([self.R_cw, self.t_cw[:, None]])

    @property
    def f(self) -> float:
        """Mean focal length (px), for widths: sqrt(fx fy)."""
        return float(np.sqrt(self.K[0, 0] * self.K[1, 1]))

    def to_camera(self, points_world) -> np.ndarray:
        """World points (n, 3) -> camera-frame points (n, 3)."""
        p = np.asarray(points_world, dtype=float).reshape(-1, 3)
        return p @ self.R_cw.T + self.t_cw

    def depth(self, points_world) -> np.ndarray:
        """Depth along the optical axis (camera z, m) of world points (n, 3) -> (n,)."""
        p = np.asarray(points_world, dtype=float).reshape(-1, 3)
        return p @ self.R_cw[2] + self.t_cw[2]

    def project(self, points_world) -> np.ndarray:
        """World points (n, 3) -> pixels (n, 2) (u right, v down; pixel centres at
        integers). Points at or behind the camera give non-finite or meaningless
        values: check :meth:`depth` > 0 first."""
        pc = self.to_camera(points_world)
        with np.errstate(divide='ignore', invalid='ignore'):
            x = pc[:, 0] / pc[:, 2]
            y = pc[:, 1] / pc[:, 2]
        return np.column_stack([self.K[0, 0] * x + self.K[0, 2], self.K[1, 1] * y + self.K[1, 2]])

    def in_image(self, points_world, margin: float = 0.0) -> np.ndarray:
        """(n,) bool: in front of the camera and inside the image with ``margin`` px
        (the image covers u in [-0.5, width - 0.5])."""
        uv = self.project(points_world)
        z = self.depth(points_world)
        return (
            (z > 0)
            & (uv[:, 0] >= -0.5 + margin)
            & (uv[:, 0] <= self.width - 0.5 - margin)
            & (uv[:, 1] >= -0.5 + margin)
            & (uv[:, 1] <= self.height - 0.5 - margin)
        )

    def camera_info_dict(self) -> dict:
        """The sensor_msgs/CameraInfo fields (module docstring: unrectified, r = I,
        p = K [R_cw | t_cw] from the world frame). Lists of Python floats."""
        return {
            'width': self.width,
            'height': self.height,
            'distortion_model': 'plumb_bob',
            'd': [float(v) for v in self.D],
            'k': [float(v) for v in self.K.ravel()],
            'r': [float(v) for v in np.eye(3).ravel()],
            'p': [float(v) for v in self.P.ravel()],
        }

    def __repr__(self):
        return (
            f'PinholeCamera({self.name!r}, {self.width}x{self.height}, '
            f'f={self.K[0, 0]:g}/{self.K[1, 1]:g}, at {self.position.tolist()})'
        )


def stereo_pair(scene: Scene) -> tuple[PinholeCamera, PinholeCamera]:
    """(left, right) cameras of a scene."""
    return PinholeCamera(scene.cameras.left), PinholeCamera(scene.cameras.right)
