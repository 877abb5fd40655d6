"""K_T estimator: fit the tissue stiffness so the model shape matches a measured shape.

Gauss-Newton on theta = log K_T, bounded, with residuals scaled by the measurement
noise (docs/model.md: residuals left in metres stop early). Residual of a
measured point: its offset from the nearest point of the model needle, with the
component along the needle removed (a point anywhere along the shaft constrains only
the lateral shape). The sensitivity of the shape to K_T comes from the same banded
factorisation as the solve: K_T enters the spring rows and the bevel load linearly.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from . import banded, kernels
from .errors import InvalidInput, InvalidParameter


@dataclass
class FitResult:
    k_t: float
    std: float  # standard deviation of the estimate, N/m^2 (linearised)
    std_log: float  # standard deviation of log K_T (the fitted parameter)
    residual_rms: float  # RMS lateral residual, m
    iterations: int
    converged: bool
    at_bound: bool


def _samples(model, step=2e-4):
    """Uniform arc-length samples of the needle: (segment index, local u) and points."""
    L = model.needle.length
    s = np.linspace(0.0, L, max(int(L / step), 8) + 1)
    edges = np.concatenate([[0.0], np.cumsum(model.seglen)])
    k = np.clip(np.searchsorted(edges, s, side='right') - 1, 0, model.seglen.size - 1)
    u = (s - edges[k]) / model.H
    return k, u


def _eval(coef, k, u):
    c = coef[k]
    uu = u[:, None]
    return c[:, 0] + c[:, 1] * uu + c[:, 2] * uu**2 + c[:, 3] * uu**3


def _nearest(model, pts):
    """Nearest point of the sampled model needle to each measured point, vectorised.

    Returns (a, t, q, tangent), each per point: the chord [a, a+1] of the samples it
    projects on, the fraction t along it, the nearest point q and the chord's unit
    tangent; and the samples (k, u).
    """
    k, u = _samples(model)
    shape = _eval(model.coef, k, u)
    d = pts[:, None, :] - shape[None, :, :]
    idx = np.argmin(np.einsum('ijk,ijk->ij', d, d), axis=1)
    last = len(shape) - 2
    best = None
    for a in (np.maximum(idx - 1, 0), np.minimum(idx, last)):  # the two chords at idx
        s0 = shape[a]
        v = shape[a + 1] - s0
        vv = np.maximum(np.einsum('ij,ij->i', v, v), 1e-300)
        t = np.clip(np.einsum('ij,ij->i', pts - s0, v) / vv, 0.0, 1.0)
        q = s0 + t[:, None] * v
        e = pts - q
        dist = np.einsum('ij,ij->i', e, e)
        tg = v / np.sqrt(vv)[:, None]
        if best is None:
            best = [a, t, q, tg, dist]
        else:
            take = dist < best[4]
            for slot, val in zip(range(4), (a, t, q, tg)):
                best[slot] = np.where(take.reshape((-1,) + (1,) * (val.ndim - 1)), val, best[slot])
            best[4] = np.minimum(dist, best[4])
    return tuple(best[:4]), (k, u)


def _shape_sensitivity(model):
    """d coef / d K_T with the planes and lengths held (one banded solve)."""
    N, vals, rhs = model.linear_system()
    k = model.k_t
    if k <= 0:
        return np.zeros_like(model.coef)
    n = rhs.size
    r = np.zeros(n)
    if N:
        from .frames import plane_basis

        e1, e2 = plane_basis(model.normals)
        kappa = k * model.weights() * model.H**3 / (6.0 * model.EI)
        el = model.coef[1:, 0, :] - model.rest
        base = 6 + 12 * np.arange(N)
        r[base + 9] = kappa / k * np.einsum('ij,ij->i', e1, el)
        r[base + 10] = kappa / k * np.einsum('ij,ij->i', e2, el)
    # the bevel load is proportional to K_T: d rhs / dK = rhs_tip / K
    r[n - 6 :] = -rhs[n - 6 :] / k
    dx = banded.solve_banded(N, vals, -r)
    return dx.reshape(model.coef.shape)


def _samples_s(model, step=2e-4):
    L = model.needle.length
    return np.linspace(0.0, L, max(int(L / step), 8) + 1)


def shape_sensitivity(model):
    """d coef / d K_T with the planes and lengths held (compiled ``_shape_sensitivity``)."""
    _, _, f, m = model.tip_load_vectors()
    dcoef, info = kernels.shape_sensitivity(
        model.coef,
        model.seglen,
        np.ascontiguousarray(model.normals, dtype=float),
        np.ascontiguousarray(model.rest, dtype=float),
        model.depth,
        model.spring_stiffness(),
        float(model.k_t),
        model.p_base,
        model.R_base,
        np.ascontiguousarray(model.R_tip),
        model.H,
        model.EI,
        float(f),
        float(m),
    )
    if info:
        raise np.linalg.LinAlgError(f'singular virtual-springs matrix (zero pivot {info})')
    return dcoef


def residuals(model, pts, sigma, with_jacobian=True):
    """Lateral residuals (M*3,) of the measured points, scaled by sigma, and their
    derivative with respect to log K_T (M*3,). Compiled (``kernels.fit_residuals``);
    ``residuals_reference`` is the numpy / LAPACK reference."""
    dcoef = shape_sensitivity(model) if with_jacobian else np.zeros_like(model.coef)
    return kernels.fit_residuals(
        model.coef,
        model.seglen,
        model.H,
        _samples_s(model),
        np.ascontiguousarray(pts, dtype=float),
        float(sigma),
        dcoef,
        float(model.k_t),
        bool(with_jacobian),
    )


def residuals_reference(model, pts, sigma, with_jacobian=True):
    """``residuals`` on numpy and LAPACK (the reference)."""
    (a, t, q, tg), (k, u) = _nearest(model, pts)
    lat = pts - q
    lat -= np.einsum('ij,ij->i', lat, tg)[:, None] * tg  # (I - tg tg^T)(p - q)
    r = lat / sigma
    if not with_jacobian:
        return r.ravel(), np.zeros(r.size)
    dshape = _eval(_shape_sensitivity(model), k, u)
    dq = (1 - t)[:, None] * dshape[a] + t[:, None] * dshape[a + 1]
    dq -= np.einsum('ij,ij->i', dq, tg)[:, None] * tg
    J = -dq * (model.k_t / sigma)  # d r / d log K_T
    return r.ravel(), J.ravel()


def fit_stiffness(
    model,
    points,
    sigma: float,
    k0: float | None = None,
    bounds=(1.0, 1e9),
    max_iter: int = 30,
    step_tol: float = 1e-6,
) -> FitResult:
    """Fit K_T of ``model`` (a VirtualSpringsModel, left unchanged) to ``points`` (M, 3).

    ``sigma`` is the measurement noise (m). Returns the estimate, its standard deviation
    (from the Gauss-Newton normal equation, scaled by the residual when it exceeds the
    noise), the RMS lateral residual and whether it converged.
    """
    pts = np.asarray(points, dtype=float)
    if pts.ndim != 2 or pts.shape[1] != 3 or len(pts) == 0:
        raise InvalidInput(f'measured shape must be a non-empty (M, 3) array, got {pts.shape}')
    if not np.all(np.isfinite(pts)):
        raise InvalidInput('measured shape contains NaN or infinite values')
    if not (isinstance(sigma, (int, float)) and math.isfinite(sigma) and sigma > 0):
        raise InvalidParameter('sigma', sigma, 'sigma > 0 (m)')
    lo, hi = math.log(bounds[0]), math.log(bounds[1])
    m = model.copy()
    th = math.log(min(max(k0 if k0 is not None else max(m.k_t, bounds[0]), bounds[0]), bounds[1]))
    m.set_k_t(math.exp(th))
    m.solve()
    r, J = residuals(m, pts, sigma)
    cost = float(r @ r)
    converged = False
    it = 0
    for it in range(1, max_iter + 1):
        jj = float(J @ J)
        if jj <= 1e-300:
            break
        step = -float(J @ r) / jj
        # damped: at most a factor e^2 per iteration
        step = max(-2.0, min(2.0, step))
        accepted = False
        for _ in range(12):
            th_new = min(max(th + step, lo), hi)
            m.set_k_t(math.exp(th_new))
            m.solve()
            r_new, J_new = residuals(m, pts, sigma)
            c_new = float(r_new @ r_new)
            if c_new <= cost * (1 + 1e-12):
                accepted = True
                break
            step *= 0.5
        if not accepted:
            m.set_k_t(math.exp(th))
            m.solve()
            converged = True
            break
        moved = abs(th_new - th)
        th, r, J, cost = th_new, r_new, J_new, c_new
        # stop when the step is below step_tol, or below 1e-3 of the estimate's own
        # standard deviation (further steps would move it by a negligible fraction of
        # what the data can tell)
        jj_new = float(J @ J)
        std_now = math.sqrt(max(1.0, cost / max(len(r) - 1, 1)) / jj_new) if jj_new > 0 else math.inf
        if moved < max(step_tol, 1e-3 * std_now) or (th in (lo, hi) and moved == 0.0):
            converged = True
            break
    jj = float(J @ J)
    dof = max(len(r) - 1, 1)
    scale = max(1.0, cost / dof)
    std_th = math.sqrt(scale / jj) if jj > 0 else float('inf')
    k = math.exp(th)
    lateral = r.reshape(-1, 3) * sigma
    rms = float(np.sqrt(np.mean(np.einsum('ij,ij->i', lateral, lateral))))
    return FitResult(k, k * std_th, std_th, rms, it, converged, th <= lo + 1e-12 or th >= hi - 1e-12)
