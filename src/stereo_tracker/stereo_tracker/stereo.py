"""Stereo correspondences along epipolar lines and triangulation (no rclpy).

Points are *ideal* pixels (``CameraModel.ideal_from_raw``), the coordinates the
3x4 world -> pixel projections P predict, so ``cv2.triangulatePoints`` returns world
points.

Correspondence: every left needle point x_l has its epipolar line ``F x_l`` in the
right image; its match is where that line crosses the right needle polyline (linear
interpolation between consecutive right rows). A left point is kept only when the
line crosses the polyline exactly once and not too obliquely (``min_sin``: the sine of
the angle between line and curve; a needle running along the epipolar lines cannot be
matched that way). Outliers: points whose reprojection error in either view exceeds
``max_error`` px are dropped.
"""

from __future__ import annotations

import cv2
import numpy as np

__all__ = ['epipolar_matches', 'triangulate', 'reprojection_errors']


def epipolar_matches(
    F: np.ndarray,
    x_left: np.ndarray,
    x_right: np.ndarray,
    right_rows: np.ndarray | None = None,
    min_sin: float = 0.2,
    max_row_gap: float = 3.0,
):
    """Match left points (n, 2) to the right polyline (m, 2) (ordered along the needle).

    ``right_rows`` (m,) are the strip rows of the right points: segments between rows
    more than ``max_row_gap`` apart are not interpolated. Returns (index into
    x_left (k,), matched right points (k, 2)).
    """
    xl = np.asarray(x_left, float)
    xr = np.asarray(x_right, float)
    if len(xl) == 0 or len(xr) < 2:
        return np.zeros(0, np.intp), np.zeros((0, 2))
    lines = np.column_stack([xl, np.ones(len(xl))]) @ F.T  # (n, 3)
    norm = np.hypot(lines[:, 0], lines[:, 1])
    lines = lines / norm[:, None]
    D = lines[:, :2] @ xr.T + lines[:, 2:3]  # (n, m) signed distances
    cross = (D[:, :-1] * D[:, 1:]) <= 0.0
    seg_ok = np.ones(len(xr) - 1, bool)
    if right_rows is not None:
        seg_ok = np.abs(np.diff(np.asarray(right_rows, float))) <= max_row_gap
    cross &= seg_ok[None, :]
    count = cross.sum(axis=1)
    sel = np.flatnonzero(count == 1)
    if len(sel) == 0:
        return np.zeros(0, np.intp), np.zeros((0, 2))
    j = cross[sel].argmax(axis=1)
    d0, d1 = D[sel, j], D[sel, j + 1]
    with np.errstate(divide='ignore', invalid='ignore'):
        alpha = np.where(d0 == d1, 0.5, d0 / (d0 - d1))
    seg = xr[j + 1] - xr[j]
    pts = xr[j] + alpha[:, None] * seg
    seg_len = np.hypot(seg[:, 0], seg[:, 1])
    with np.errstate(divide='ignore', invalid='ignore'):
        sin = np.abs(np.sum(lines[sel, :2] * seg, axis=1)) / seg_len
    good = np.isfinite(sin) & (sin >= min_sin)
    return sel[good], pts[good]


def triangulate(
    P_left: np.ndarray, P_right: np.ndarray, x_left: np.ndarray, x_right: np.ndarray
) -> np.ndarray:
    """World points (n, 3) from ideal pixel pairs (n, 2): the linear (DLT) triangulation
    of ``cv2.triangulatePoints``, batched in numpy.

    The same equations as OpenCV's: per point the 4x4 system of rows u P3 - P1,
    v P3 - P2 of each camera, the point the right singular vector of the smallest
    singular value. OpenCV solves them one point at a time (about 40 us a point here,
    the tracker's largest single cost); one batched SVD takes about 3 us a point.
    ``cv2.triangulatePoints`` is the reference in the tests (agreement to 1e-9 m)."""
    xl = np.asarray(x_left, np.float64).reshape(-1, 2)
    xr = np.asarray(x_right, np.float64).reshape(-1, 2)
    if xl.shape[0] == 0:
        return np.zeros((0, 3))
    Pl, Pr = np.asarray(P_left, np.float64), np.asarray(P_right, np.float64)
    A = np.empty((xl.shape[0], 4, 4))
    A[:, 0] = xl[:, :1] * Pl[2] - Pl[0]
    A[:, 1] = xl[:, 1:] * Pl[2] - Pl[1]
    A[:, 2] = xr[:, :1] * Pr[2] - Pr[0]
    A[:, 3] = xr[:, 1:] * Pr[2] - Pr[1]
    Xh = np.linalg.svd(A)[2][:, 3, :]
    with np.errstate(divide='ignore', invalid='ignore'):
        return Xh[:, :3] / Xh[:, 3:]


def triangulate_opencv(P_left, P_right, x_left, x_right) -> np.ndarray:
    """``cv2.triangulatePoints`` itself (the reference of :func:`triangulate`)."""
    xl = np.ascontiguousarray(np.asarray(x_left, np.float64).reshape(-1, 2).T)
    xr = np.ascontiguousarray(np.asarray(x_right, np.float64).reshape(-1, 2).T)
    if xl.shape[1] == 0:
        return np.zeros((0, 3))
    Xh = cv2.triangulatePoints(np.asarray(P_left, np.float64), np.asarray(P_right, np.float64), xl, xr)
    with np.errstate(divide='ignore', invalid='ignore'):
        return (Xh[:3] / Xh[3]).T


def _project(P, X):
    h = X @ P[:, :3].T + P[:, 3]
    with np.errstate(divide='ignore', invalid='ignore'):
        return h[:, :2] / h[:, 2:3], h[:, 2]


def reprojection_errors(P_left, P_right, X, x_left, x_right) -> np.ndarray:
    """Largest of the two views' reprojection errors (px) per point (n,); inf for a
    point behind either camera."""
    ul, wl = _project(P_left, X)
    ur, wr = _project(P_right, X)
    e = np.maximum(np.linalg.norm(ul - x_left, axis=1), np.linalg.norm(ur - x_right, axis=1))
    return np.where((wl > 0) & (wr > 0) & np.isfinite(e), e, np.inf)
