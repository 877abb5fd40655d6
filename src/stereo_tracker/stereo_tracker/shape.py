"""The needle's visible shape: a cubic 3D polynomial given by four control points, its
least-squares fit, and the Kalman filter that smooths it (no rclpy).

Curve. ``c(u) = sum_k C_k l_k(u)``, u in [0, 1], with ``l_k`` the cubic Lagrange basis
on the nodes 0, 1/3, 2/3, 1: the control points C_k (4, 3) *are* curve points, at the
arc lengths 0, L/3, 2L/3 and L of the visible length L from the entry (the ustk
``usPolynomialCurve3D`` convention). The fit makes u proportional to arc length (to
the fit's accuracy), so these are the points at those fractions of the length.

Fit (:func:`fit_curve`): points ordered from the entry to the tip, parameters first
from their depth along the insertion direction, then twice re-parameterised by the
arc length of their closest points on the current fit; weighted least squares (the
entry and tip samples get ``end_weight``), then one pass dropping points farther than
4 robust sigmas from the curve. Short needles get a lower degree (a line below 3 mm,
a parabola below 8 mm), still expressed as four control points.

Filter (:class:`ShapeFilter`). A filterpy ``KalmanFilter`` with 12 states (the control
points, constant position: F = H = I, Q = q^2 dt I, R = r^2 I) and a second one for the
visible length L (constant velocity, so a steady insertion does not lag). When L
changes from L0 to L1 the state is re-sampled exactly: the cubic composed with u ->
u L1/L0 is a cubic, so C' = M C with M the Lagrange basis at (L1/L0) [0, 1/3, 2/3, 1],
P' = M P M^T, inflated by (growth_noise * extension)^2 for every control point that
moves past the old tip (an extrapolation). A measurement is re-sampled to the predicted
length the same way before the update. Gating: the squared Mahalanobis distances of
the length innovation (1 dof) and of the control-point innovation (12 dof) against the
chi-square quantile ``gate_probability``; a rejected frame leaves the estimate as
predicted and is counted; after ``max_rejections`` rejections in a row, or when the last
accepted frame is older than ``stale_after`` s, the filter restarts from the measurement.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from filterpy.kalman import KalmanFilter
from numba import njit
from scipy.stats import chi2

__all__ = [
    'NODES',
    'lagrange_basis',
    'lagrange_derivative',
    'CubicCurve',
    'FitResult',
    'fit_curve',
    'cut_at_plane',
    'resample_matrix',
    'ShapeFilter',
    'FilterOutcome',
    'FilterSettings',
]

NODES = np.array([0.0, 1.0 / 3.0, 2.0 / 3.0, 1.0])
_EYE3 = np.eye(3)


def white_noise_q2(dt: float, var: float) -> np.ndarray:
    """Process noise of a constant-velocity state (position, rate) under white
    acceleration noise of variance ``var`` over ``dt``: filterpy's
    ``Q_discrete_white_noise(2, dt, var)`` written out (equal, tested; ~2 us a call
    instead of ~100 us)."""
    return var * np.array([[0.25 * dt**4, 0.5 * dt**3], [0.5 * dt**3, dt * dt]])


def median(a) -> float:
    """``np.median`` of a finite array, by one partition (the same value: the middle
    element, or the mean of the two middle ones): np.median's checks and dispatch cost
    ~50 us a call, ten calls a stereo pair, against ~5 us for the partition."""
    a = np.ravel(a)
    if a.dtype.kind in 'biu':
        a = a.astype(np.float64)  # as np.median: no integer overflow in the mean
    n = a.size
    if n == 0:
        return float('nan')
    k = n // 2
    if n % 2:
        return float(np.partition(a, k)[k])
    part = np.partition(a, (k - 1, k))
    return float((part[k - 1] + part[k]) / 2)  # np.mean of the two, in their dtype


def kron_eye3(M: np.ndarray) -> np.ndarray:
    """``np.kron(M, np.eye(3))`` for a square M, by broadcasting (equal, tested; np.kron
    costs ~50 us a call, four calls a frame)."""
    n = M.shape[0]
    return (M[:, None, :, None] * _EYE3[None, :, None, :]).reshape(3 * n, 3 * n)


# monomial coefficients (columns: 1, u, u^2, u^3) of the Lagrange basis on NODES
_V = np.vander(NODES, 4, increasing=True)
_LAGRANGE = np.linalg.inv(_V)  # l_k(u) = [1 u u^2 u^3] @ _LAGRANGE[:, k]
_GL_X, _GL_W = np.polynomial.legendre.leggauss(16)


def lagrange_basis(u) -> np.ndarray:
    """(n, 4) values of the 4 basis functions at parameters u (n,)."""
    u = np.atleast_1d(np.asarray(u, float))
    return np.vander(u, 4, increasing=True) @ _LAGRANGE


def lagrange_derivative(u) -> np.ndarray:
    """(n, 4) first derivatives d l_k / du."""
    u = np.atleast_1d(np.asarray(u, float))
    dV = np.column_stack([np.zeros_like(u), np.ones_like(u), 2 * u, 3 * u * u])
    return dV @ _LAGRANGE


def resample_matrix(ratio: float) -> np.ndarray:
    """M (4, 4) with C_new = M C_old for the same curve over ``ratio`` times the
    parameter range (new node k at old parameter ratio * k / 3)."""
    return lagrange_basis(ratio * NODES)


@dataclass
class CubicCurve:
    """Cubic through control points ``C`` (4, 3) at 0, L/3, 2L/3, L; ``length`` L (m)."""

    C: np.ndarray
    length: float

    def point(self, u) -> np.ndarray:
        return lagrange_basis(u) @ self.C

    def derivative(self, u) -> np.ndarray:
        return lagrange_derivative(u) @ self.C

    def tangent(self, u) -> np.ndarray:
        d = self.derivative(u)
        return d / np.linalg.norm(d, axis=1, keepdims=True)

    def sample(self, n: int = 21) -> tuple[np.ndarray, np.ndarray]:
        """(points (n, 3), unit tangents (n, 3)) from the entry (u = 0) to the tip."""
        u = np.linspace(0.0, 1.0, int(n))
        return self.point(u), self.tangent(u)

    @property
    def tip(self) -> np.ndarray:
        return self.C[3].copy()

    @property
    def entry(self) -> np.ndarray:
        return self.C[0].copy()

    def arc_length(self) -> float:
        u = 0.5 * (_GL_X + 1.0)
        return float(0.5 * np.sum(_GL_W * np.linalg.norm(self.derivative(u), axis=1)))

    def resampled(self, new_length: float) -> CubicCurve:
        """The same curve cut (or extrapolated) to ``new_length`` of parameter."""
        ratio = new_length / self.length if self.length > 0 else 1.0
        return CubicCurve(resample_matrix(ratio) @ self.C, float(new_length))


@dataclass
class FitResult:
    curve: CubicCurve | None
    rms: float = math.nan  # m, residual distance of the kept points
    n_points: int = 0
    n_dropped: int = 0
    degree: int = 3
    reason: str = ''


def closest_params_reference(curve_pts, s_cum, X):
    """Arc-length fraction (n,) and distance (n,) of each point X to a densely sampled
    curve (m, 3) with cumulative lengths s_cum (m,), refined on the segment."""
    d2 = ((X[:, None, :] - curve_pts[None, :, :]) ** 2).sum(axis=2)
    j = d2.argmin(axis=1)
    m = len(curve_pts)
    out_s = np.empty(len(X))
    out_d = np.empty(len(X))
    # refine on both neighbouring segments, keep the nearer projection
    best_d = np.full(len(X), np.inf)
    for a_off in (-1, 0):
        a = np.clip(j + a_off, 0, m - 2)
        p0, p1 = curve_pts[a], curve_pts[a + 1]
        seg = p1 - p0
        L2 = np.maximum((seg * seg).sum(axis=1), 1e-30)
        tau = np.clip(((X - p0) * seg).sum(axis=1) / L2, 0.0, 1.0)
        q = p0 + tau[:, None] * seg
        d = np.linalg.norm(X - q, axis=1)
        s = s_cum[a] + tau * (s_cum[a + 1] - s_cum[a])
        better = d < best_d
        best_d = np.where(better, d, best_d)
        out_s = np.where(better, s, out_s)
    out_d = best_d
    return out_s, out_d


@njit(cache=True)
def _closest_kernel(P, s_cum, X, out_s, out_d):  # pragma: no cover
    n, m = X.shape[0], P.shape[0]
    for i in range(n):
        x0, x1, x2 = X[i, 0], X[i, 1], X[i, 2]
        j, best = 0, np.inf
        for k in range(m):  # nearest sample (first of equals)
            d0, d1, d2 = x0 - P[k, 0], x1 - P[k, 1], x2 - P[k, 2]
            v = d0 * d0 + d1 * d1 + d2 * d2
            if v < best:
                j, best = k, v
        bd, bs = np.inf, 0.0
        for a_off in (-1, 0):  # both neighbouring segments, the nearer
            a = min(max(j + a_off, 0), m - 2)
            s0, s1, s2 = P[a + 1, 0] - P[a, 0], P[a + 1, 1] - P[a, 1], P[a + 1, 2] - P[a, 2]
            L2 = max(s0 * s0 + s1 * s1 + s2 * s2, 1e-30)
            tau = ((x0 - P[a, 0]) * s0 + (x1 - P[a, 1]) * s1 + (x2 - P[a, 2]) * s2) / L2
            tau = min(max(tau, 0.0), 1.0)
            e0 = x0 - (P[a, 0] + tau * s0)
            e1 = x1 - (P[a, 1] + tau * s1)
            e2 = x2 - (P[a, 2] + tau * s2)
            d = np.sqrt(e0 * e0 + e1 * e1 + e2 * e2)
            if d < bd:
                bd, bs = d, s_cum[a] + tau * (s_cum[a + 1] - s_cum[a])
        out_s[i], out_d[i] = bs, bd


def _closest_params(curve_pts, s_cum, X):
    """:func:`closest_params_reference` compiled (numba; equal to it, tested): three
    calls a pair cost ~0.35 ms in numpy."""
    P = np.ascontiguousarray(curve_pts, dtype=np.float64)
    Xc = np.ascontiguousarray(X, dtype=np.float64)
    out_s, out_d = np.empty(len(Xc)), np.empty(len(Xc))
    if len(Xc) and len(P) >= 2:
        _closest_kernel(P, np.ascontiguousarray(s_cum, dtype=np.float64), Xc, out_s, out_d)
        return out_s, out_d
    return closest_params_reference(curve_pts, s_cum, X)


def solve_reference(u, X, w, degree):
    """Control points (4, 3) of the weighted least-squares polynomial of ``degree`` in
    u through points X (n, 3), by ``np.linalg.lstsq`` (SVD): the reference of
    :func:`_solve`."""
    V = np.vander(u, degree + 1, increasing=True)
    sw = np.sqrt(w)[:, None]
    coef, *_ = np.linalg.lstsq(V * sw, X * sw, rcond=None)
    C = np.vander(NODES, degree + 1, increasing=True) @ coef
    return C


@njit(cache=True)
def _wls_kernel(u, X, w, degree, C):  # pragma: no cover
    """Normal equations in powers of (u - 1/2) (condition number below 300 for a cubic
    on [0, 1], against 1.5e4 for powers of u), Cholesky; False if not positive definite
    (fewer distinct parameters than coefficients)."""
    m = degree + 1
    M = np.zeros((m, m))
    b = np.zeros((m, 3))
    v = np.empty(m)
    for i in range(len(u)):
        x = u[i] - 0.5
        v[0] = 1.0
        for k in range(1, m):
            v[k] = v[k - 1] * x
        for r in range(m):
            wr = w[i] * v[r]
            for c in range(r + 1):
                M[r, c] += wr * v[c]
            for d in range(3):
                b[r, d] += wr * X[i, d]
    L = np.zeros((m, m))
    for r in range(m):
        for c in range(r + 1):
            acc = M[r, c]
            for k in range(c):
                acc -= L[r, k] * L[c, k]
            if r == c:
                if not acc > 1e-12 * M[0, 0]:
                    return False
                L[r, r] = math.sqrt(acc)
            else:
                L[r, c] = acc / L[c, c]
    for d in range(3):  # L L^T coef = b
        y = np.empty(m)
        for r in range(m):
            acc = b[r, d]
            for k in range(r):
                acc -= L[r, k] * y[k]
            y[r] = acc / L[r, r]
        for r in range(m - 1, -1, -1):
            acc = y[r]
            for k in range(r + 1, m):
                acc -= L[k, r] * y[k]
            y[r] = acc / L[r, r]
        for j in range(4):  # the polynomial at the nodes 0, 1/3, 2/3, 1
            x = j / 3.0 - 0.5
            acc, p = 0.0, 1.0
            for k in range(m):
                acc += y[k] * p
                p *= x
            C[j, d] = acc
    return True


def _solve(u, X, w, degree):
    """:func:`solve_reference` compiled (numba; equal to 1e-10 m, tested): four calls
    a pair cost ~0.2 ms through ``lstsq``. A rank-deficient system (fewer distinct
    parameters than coefficients) goes to the reference's minimum-norm solution."""
    C = np.empty((4, 3))
    if _wls_kernel(
        np.ascontiguousarray(u, np.float64),
        np.ascontiguousarray(X, np.float64),
        np.ascontiguousarray(w, np.float64),
        int(degree),
        C,
    ):
        return C
    return solve_reference(u, X, w, degree)


def fit_curve(
    points: np.ndarray,
    weights: np.ndarray | None = None,
    direction=None,
    iterations: int = 2,
    outlier_sigma: float = 4.0,
    min_outlier_distance: float = 5e-5,
) -> FitResult:
    """Least-squares cubic (4 control points) through ordered points (n, 3) from the
    entry (first) to the tip (last); ``direction`` (3,) gives the first parameters."""
    X = np.asarray(points, float)
    n = len(X)
    if n < 4:
        return FitResult(None, reason=f'only {n} 3D points to fit')
    w = np.ones(n) if weights is None else np.asarray(weights, float)
    d = X[-1] - X[0] if direction is None else np.asarray(direction, float)
    d = d / np.linalg.norm(d)
    h = (X - X[0]) @ d
    span = h[-1] - h[0]
    if not span > 0:
        chord = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(X, axis=0), axis=1))])
        if not chord[-1] > 0:
            return FitResult(None, reason='degenerate 3D points (no extent)')
        u = chord / chord[-1]
    else:
        u = np.clip((h - h[0]) / span, 0.0, 1.0)
    extent = float(np.linalg.norm(X[-1] - X[0]))
    degree = 1 if extent < 3e-3 else (2 if extent < 8e-3 else 3)
    keep = np.ones(n, bool)
    dropped = 0
    dense_u = np.linspace(0.0, 1.0, 65)
    C = _solve(u, X, w, degree)
    dist = np.zeros(n)
    for it in range(iterations + 1):
        pts = lagrange_basis(dense_u) @ C
        seg = np.linalg.norm(np.diff(pts, axis=0), axis=1)
        s_cum = np.concatenate([[0.0], np.cumsum(seg)])
        s, dist = _closest_params(pts, s_cum, X)
        if s_cum[-1] <= 0:
            return FitResult(None, reason='degenerate fit (zero length)')
        u = s / s_cum[-1]
        u[0], u[-1] = 0.0, 1.0  # the entry and tip samples define the ends
        if it == iterations - 1 and outlier_sigma > 0:
            sig = 1.4826 * median(dist[keep])
            lim = max(outlier_sigma * sig, min_outlier_distance)
            new_keep = dist <= lim
            new_keep[0] = new_keep[-1] = True
            if new_keep.sum() >= 4:
                dropped = int(n - new_keep.sum())
                keep = new_keep
        C = _solve(u[keep], X[keep], w[keep], degree)
    curve = CubicCurve(C, 1.0)
    curve.length = curve.arc_length()
    rms = float(np.sqrt(np.mean(dist[keep] ** 2)))
    return FitResult(curve, rms=rms, n_points=int(keep.sum()), n_dropped=dropped, degree=degree)


def cut_at_plane(curve: CubicCurve, point, normal, u_min: float = -0.5):
    """The part of ``curve`` past the plane through ``point`` with unit ``normal``
    (the insertion direction): from the crossing u0 (the real root of
    (c(u) - point) . normal = 0 in [u_min, 1) nearest 0) to u = 1, re-parameterised
    exactly (a cubic composed with u -> u0 + (1 - u0) v is a cubic). None if the curve
    does not cross the plane there."""
    n = np.asarray(normal, float)
    # monomial coefficients of g(u) = (c(u) - point) . n, increasing powers
    coef = _LAGRANGE @ (curve.C @ n)
    coef = coef.copy()
    coef[0] -= float(np.dot(point, n))
    roots = np.roots(coef[::-1]) if np.any(coef[1:] != 0) else np.array([])
    real = roots[np.abs(roots.imag) < 1e-9].real
    real = real[(real >= u_min) & (real < 1.0)]
    if len(real) == 0:
        return None
    u0 = float(real[np.argmin(np.abs(real))])
    C = lagrange_basis(u0 + (1.0 - u0) * NODES) @ curve.C
    out = CubicCurve(C, 1.0)
    out.length = out.arc_length()
    return out


@dataclass(frozen=True)
class FilterSettings:
    process_noise: float = 3e-4  # m / sqrt(s), control points (random walk)
    measurement_noise: float = 1e-4  # m, control points
    length_process_noise: float = 0.02  # m / s^2, white acceleration of the length
    length_measurement_noise: float = 1e-4  # m
    growth_noise: float = 0.3  # m of lateral uncertainty per m of extension
    gate_probability: float = 0.999  # chi-square quantile of the Mahalanobis gates
    max_rejections: int = 5  # in a row, then restart from the measurement
    stale_after: float = 1.0  # s without an accepted frame: restart
    initial_speed_sigma: float = 0.005  # m/s, the length rate's initial uncertainty


@dataclass
class FilterOutcome:
    accepted: bool
    reason: str = ''
    curve: CubicCurve | None = None  # the estimate after this frame
    d2_shape: float = math.nan
    d2_length: float = math.nan
    restarted: bool = False


class ShapeFilter:
    """Kalman filter of the 4 control points and the visible length (module docstring)."""

    def __init__(self, settings: FilterSettings | None = None):
        self.settings = settings or FilterSettings()
        s = self.settings
        self.gate_shape = float(chi2.ppf(s.gate_probability, 12))
        self.gate_length = float(chi2.ppf(s.gate_probability, 1))
        self.kf = KalmanFilter(dim_x=12, dim_z=12)
        self.kf.F = np.eye(12)
        self.kf.H = np.eye(12)
        self.kf.R = np.eye(12) * s.measurement_noise**2
        self.kf_len = KalmanFilter(dim_x=2, dim_z=1)
        self.kf_len.H = np.array([[1.0, 0.0]])
        self.kf_len.R = np.array([[s.length_measurement_noise**2]])
        self.length = math.nan  # the parameter length of the shape state
        self.initialised = False
        self.last_stamp = -math.inf
        self.last_accept = -math.inf
        self.consecutive_rejections = 0
        self.rejections = 0
        self.restarts = 0

    @property
    def curve(self) -> CubicCurve | None:
        if not self.initialised:
            return None
        return CubicCurve(self.kf.x.reshape(4, 3).copy(), float(self.length))

    def reset(self) -> None:
        self.initialised = False
        self.consecutive_rejections = 0

    def _start(self, meas: CubicCurve, stamp: float) -> None:
        s = self.settings
        self.kf.x = meas.C.reshape(12, 1).copy()
        self.kf.P = np.eye(12) * s.measurement_noise**2
        self.kf_len.x = np.array([[meas.length], [0.0]])
        self.kf_len.P = np.diag([s.length_measurement_noise**2, s.initial_speed_sigma**2])
        self.length = float(meas.length)
        self.initialised = True
        self.last_stamp = self.last_accept = stamp
        self.consecutive_rejections = 0

    def _resample_state(self, new_length: float) -> None:
        if not new_length > 0 or new_length == self.length:
            return
        ratio = new_length / self.length
        M = resample_matrix(ratio)
        big = kron_eye3(M)
        self.kf.x = big @ self.kf.x
        P = big @ self.kf.P @ big.T
        ext = np.maximum(NODES * new_length - self.length, 0.0)  # beyond the old tip
        infl = (self.settings.growth_noise * ext) ** 2
        P += np.diag(np.repeat(infl, 3))
        self.kf.P = 0.5 * (P + P.T)
        self.length = float(new_length)

    def update(self, meas: CubicCurve, stamp: float) -> FilterOutcome:
        """Filter one measured curve taken at ``stamp`` (s, increasing)."""
        s = self.settings
        if (not self.initialised) or stamp - self.last_accept > s.stale_after:
            restarted = self.initialised
            self._start(meas, stamp)
            if restarted:
                self.restarts += 1
            return FilterOutcome(
                True,
                'started'
                if not restarted
                else f'restarted: no accepted frame for more than {s.stale_after:g} s',
                self.curve,
                restarted=restarted,
            )
        dt = stamp - self.last_stamp
        if not dt > 0:
            return FilterOutcome(False, 'stamp not after the previous frame', self.curve)
        self.last_stamp = stamp
        # --- predict
        self.kf_len.F = np.array([[1.0, dt], [0.0, 1.0]])
        self.kf_len.Q = white_noise_q2(dt, s.length_process_noise**2)
        self.kf_len.predict()
        L_pred = float(self.kf_len.x[0, 0])
        if not L_pred > 0:
            L_pred = self.length
        self._resample_state(L_pred)
        self.kf.Q = np.eye(12) * s.process_noise**2 * dt
        self.kf.predict()
        # --- gates
        y_len = meas.length - L_pred
        S_len = float(self.kf_len.P[0, 0] + self.kf_len.R[0, 0])
        d2_len = y_len * y_len / S_len
        z = (resample_matrix(L_pred / meas.length) @ meas.C).reshape(12, 1)
        y = z - self.kf.x
        S = self.kf.P + self.kf.R
        d2 = float((y.T @ np.linalg.solve(S, y))[0, 0])
        if d2_len > self.gate_length or d2 > self.gate_shape:
            self.rejections += 1
            self.consecutive_rejections += 1
            what = []
            if d2_len > self.gate_length:
                what.append(
                    f'length innovation {y_len * 1e3:+.2f} mm (d2 {d2_len:.0f} > {self.gate_length:.1f})'
                )
            if d2 > self.gate_shape:
                what.append(
                    f'shape innovation up to {np.abs(y).max() * 1e3:.2f} mm (d2 {d2:.0f} > '
                    f'{self.gate_shape:.1f})'
                )
            if self.consecutive_rejections >= s.max_rejections:
                n = self.consecutive_rejections
                self._start(meas, stamp)
                self.restarts += 1
                return FilterOutcome(
                    True, f'restarted after {n} rejections in a row', self.curve, d2, d2_len, restarted=True
                )
            # keep the prediction (constant position: the previous estimate, its
            # covariance grown by Q; the length moves on at its filtered rate)
            return FilterOutcome(False, 'outlier rejected: ' + '; '.join(what), self.curve, d2, d2_len)
        # --- update
        self.kf_len.update(np.array([[meas.length]]))
        self.kf.update(z)
        self.kf.P = 0.5 * (self.kf.P + self.kf.P.T)
        L_post = float(self.kf_len.x[0, 0])
        if L_post > 0:
            self._resample_state(L_post)
        self.last_accept = stamp
        self.consecutive_rejections = 0
        return FilterOutcome(True, '', self.curve, d2, d2_len)
