"""Rotations and frames on plain numpy arrays (no classes, no rclpy).

Conventions: a rotation is a 3x3 matrix whose columns are the frame's x, y, z axes
in the world frame. A twist is [v, w] (6,), linear first. Body-frame twists move a
pose (p, R) as p += R v dt, R = R exp([w] dt).
"""

from __future__ import annotations

import math

import numpy as np


def skew(w: np.ndarray) -> np.ndarray:
    return np.array([[0.0, -w[2], w[1]], [w[2], 0.0, -w[0]], [-w[1], w[0], 0.0]])


def exp_so3(w: np.ndarray) -> np.ndarray:
    """Rodrigues' formula, accurate for small and large angles."""
    w = np.asarray(w, dtype=float)
    th = math.sqrt(float(w @ w))
    K = skew(w)
    if th < 1e-8:
        return np.eye(3) + K + 0.5 * K @ K
    return np.eye(3) + math.sin(th) / th * K + (1.0 - math.cos(th)) / (th * th) * K @ K


def log_so3(R: np.ndarray) -> np.ndarray:
    """Rotation vector of R (angle in [0, pi])."""
    c = max(-1.0, min(1.0, 0.5 * (np.trace(R) - 1.0)))
    th = math.acos(c)
    v = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])
    if th < 1e-6:
        return 0.5 * v
    if math.pi - th < 1e-6:
        # near pi: axis from the symmetric part
        B = 0.5 * (R + np.eye(3))
        axis = np.sqrt(np.clip(np.diag(B), 0.0, None))
        k = int(np.argmax(axis))
        axis = B[:, k] / max(axis[k], 1e-300)
        axis /= np.linalg.norm(axis)
        if axis @ v < 0:
            axis = -axis
        return th * axis
    return th / (2.0 * math.sin(th)) * v


def rot_axis(axis: str, angle: float) -> np.ndarray:
    e = {'x': np.array([1.0, 0, 0]), 'y': np.array([0, 1.0, 0]), 'z': np.array([0, 0, 1.0])}[axis]
    return exp_so3(e * angle)


def minimal_rotation(t0: np.ndarray, t1: np.ndarray) -> np.ndarray:
    """The rotation of least angle carrying unit vector t0 onto unit vector t1."""
    v = np.cross(t0, t1)
    c = float(t0 @ t1)
    if c < -1.0 + 1e-12:
        raise ValueError('minimal rotation undefined for opposite vectors')
    K = skew(v)
    return np.eye(3) + K + K @ K / (1.0 + c)


def _transport_loop(R0: np.ndarray, tangents: np.ndarray) -> np.ndarray:
    x0, x1, x2 = (float(v) for v in R0[:, 0])
    tz = tangents.tolist()
    ax, ay, az = tz[0]
    for bx, by, bz in tz[1:]:
        # minimal rotation of vector x about v = a x b: x' = x + v x x + v x (v x x) / (1 + c)
        vx, vy, vz = ay * bz - az * by, az * bx - ax * bz, ax * by - ay * bx
        c = ax * bx + ay * by + az * bz
        wx, wy, wz = vy * x2 - vz * x1, vz * x0 - vx * x2, vx * x1 - vy * x0
        ux, uy, uz = vy * wz - vz * wy, vz * wx - vx * wz, vx * wy - vy * wx
        f = 1.0 / (1.0 + c)
        x0, x1, x2 = x0 + wx + f * ux, x1 + wy + f * uy, x2 + wz + f * uz
        ax, ay, az = bx, by, bz
    return np.array([x0, x1, x2])


def transport_frame(R0: np.ndarray, tangents: np.ndarray) -> np.ndarray:
    """Carry frame R0 (z = tangents[0]) along a curve without torsion.

    ``tangents`` (M, 3) are unit tangents at successive points; the frame is turned at
    each step by the minimal rotation between consecutive tangents (discrete
    rotation-minimising frame). Returns the frame at the last tangent. Plain floats in
    the loop: measured 4x faster than a vectorised form at N = 32 (numpy call overhead).
    """
    x = _transport_loop(R0, tangents)
    z = tangents[-1]
    x = x - (x @ z) * z
    x /= math.sqrt(float(x @ x))
    y = np.array([z[1] * x[2] - z[2] * x[1], z[2] * x[0] - z[0] * x[2], z[0] * x[1] - z[1] * x[0]])
    return np.column_stack([x, y, z])


def rotate_frame_to(R: np.ndarray, t_new: np.ndarray) -> np.ndarray:
    """Turn frame R (z = its tangent) by the minimal rotation taking R's z to unit t_new.

    One step of the transport of ``transport_frame``, in plain floats (O(1)).
    """
    ax, ay, az = (float(v) for v in R[:, 2])
    bx, by, bz = (float(v) for v in t_new)
    x0, x1, x2 = (float(v) for v in R[:, 0])
    vx, vy, vz = ay * bz - az * by, az * bx - ax * bz, ax * by - ay * bx
    c = ax * bx + ay * by + az * bz
    if c <= -1.0 + 1e-12:
        raise ValueError('minimal rotation undefined for opposite vectors')
    wx, wy, wz = vy * x2 - vz * x1, vz * x0 - vx * x2, vx * x1 - vy * x0
    ux, uy, uz = vy * wz - vz * wy, vz * wx - vx * wz, vx * wy - vy * wx
    f = 1.0 / (1.0 + c)
    x0, x1, x2 = x0 + wx + f * ux, x1 + wy + f * uy, x2 + wz + f * uz
    d = x0 * bx + x1 * by + x2 * bz
    x0, x1, x2 = x0 - d * bx, x1 - d * by, x2 - d * bz
    nx = 1.0 / math.sqrt(x0 * x0 + x1 * x1 + x2 * x2)
    x0, x1, x2 = x0 * nx, x1 * nx, x2 * nx
    return np.array([[x0, by * x2 - bz * x1, bx], [x1, bz * x0 - bx * x2, by], [x2, bx * x1 - by * x0, bz]])


def orthonormalize(R: np.ndarray) -> np.ndarray:
    u, _, vt = np.linalg.svd(R)
    Q = u @ vt
    if np.linalg.det(Q) < 0:
        u[:, -1] *= -1
        Q = u @ vt
    return Q


def cross_rows(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Row-wise cross product of (K, 3) arrays (numpy.cross is slow on small arrays)."""
    out = np.empty(np.broadcast_shapes(a.shape, b.shape))
    out[:, 0] = a[:, 1] * b[:, 2] - a[:, 2] * b[:, 1]
    out[:, 1] = a[:, 2] * b[:, 0] - a[:, 0] * b[:, 2]
    out[:, 2] = a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0]
    return out


def plane_basis(n: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Two orthonormal vectors spanning the plane normal to each unit row of n (K, 3).

    Branch-free construction of Duff et al. (2017, "Building an orthonormal basis,
    revisited"): continuous except where n_z changes sign, exact to round-off for unit
    n. Only the plane matters to the model, so the basis may jump between calls.
    """
    n = np.asarray(n, dtype=float).reshape(-1, 3)
    x, y, z = n[:, 0], n[:, 1], n[:, 2]
    s = np.where(z >= 0.0, 1.0, -1.0)
    a = -1.0 / (s + z)
    b = x * y * a
    e1 = np.empty_like(n)
    e2 = np.empty_like(n)
    e1[:, 0] = 1.0 + s * x * x * a
    e1[:, 1] = s * b
    e1[:, 2] = -s * x
    e2[:, 0] = b
    e2[:, 1] = s + y * y * a
    e2[:, 2] = -y
    return e1, e2
