"""The control law of eq. 17 compiled (numba): ``task_hierarchy`` in one call.

``control.task_hierarchy_reference`` (numpy) is the law as written, kept as the
reference the tests compare this kernel with; ``control.task_hierarchy`` calls this
kernel for the Euclidean law (``length_scale`` 1, the paper's and the default). Why:
the reference is about 40 numpy calls of 1-10 us each (three SVDs, four filters, the
products), 0.2-0.4 ms of the controller's period, more with the caches cold between
camera frames; compiled it is one call. The SVDs are LAPACK's gesdd on both sides
(numba calls the one scipy ships; here it gives numpy's singular vectors bit for bit),
and the inverses and projectors are built from them in the same order of operations.

Compiled once per machine into ``__pycache__`` beside this file (``cache=True``);
``needle_controller.warmup`` runs it (``make warm``, and the controller node at start).
"""

from __future__ import annotations

import numpy as np
from numba import njit


@njit(cache=True)
def _filter(s, rank_tol, damp_threshold, damping, f):
    """``control._filter`` into ``f``: f[i] = s^2 / (s^2 + mu^2) for a kept s[i]
    (s[i] > max(rank_tol s[0], 1e-12), so f[i] > 0), else 0."""
    n = s.size
    cut = max(rank_tol * s[0], 1e-12) if n else 0.0
    damped = damp_threshold > 0.0 and damping > 0.0
    for i in range(n):
        if s[i] > cut:
            mu2 = 0.0
            if damped and s[i] < damp_threshold:
                r = s[i] / damp_threshold
                mu2 = damping**2 * (1.0 - r * r)
            f[i] = s[i] * s[i] / (s[i] * s[i] + mu2)
        else:
            f[i] = 0.0


@njit(cache=True)
def _projector(Vt, f, P):
    """P = I - (Vt^T diag(f)) Vt."""
    k, n = Vt.shape
    for a in range(n):
        for b in range(n):
            acc = 0.0
            for i in range(k):
                acc += (Vt[i, a] * f[i]) * Vt[i, b]
            P[a, b] = (1.0 if a == b else 0.0) - acc


@njit(cache=True)
def task_hierarchy(
    J,
    grad_dm,
    d_m,
    v_d,
    omega_b,
    has_roll,
    lambda_dm,
    M,
    rank_tol,
    damp_threshold_v,
    damping_v,
    damp_threshold_dm,
    damping_dm,
):
    """Eq. 17 with Euclidean inverses: (ok, twist, P1, P12, t1, t2, t3), each as
    ``control.task_hierarchy_reference`` (see there). J (6, 6), grad_dm (6,), v_d (3,),
    M (6,) the strategy's mask as floats; ``has_roll`` False drops task 2. The first
    element returned is False, and the rest are not computed, for v_d = 0 or a non-finite
    input: the caller goes to the reference (a zero twist; LAPACK's SVD of a NaN)."""
    ok = np.isfinite(d_m) and np.isfinite(omega_b) and np.isfinite(lambda_dm)
    ok = ok and np.all(np.isfinite(J)) and np.all(np.isfinite(grad_dm)) and np.all(np.isfinite(M))
    ok = ok and np.all(np.isfinite(v_d)) and np.any(v_d != 0.0)
    if not ok:
        z = np.zeros(6)
        return False, z, np.eye(6), np.eye(6), z, z, z
    Jm = np.empty((6, 6))
    for r in range(6):
        for c in range(6):
            Jm[r, c] = J[r, c] * M[c]
    # task 1: Jv^+ v_d and P1 from one SVD of Jv
    U, s, Vt = np.linalg.svd(Jm[:3], full_matrices=False)
    f = np.empty(s.size)
    _filter(s, rank_tol, damp_threshold_v, damping_v, f)
    inv = np.zeros(s.size)
    for i in range(s.size):
        if f[i] > 0.0:  # kept
            inv[i] = f[i] / s[i]
    Jv_pinv = (Vt.T * inv) @ U.T
    t1 = Jv_pinv @ v_d
    P1 = np.empty((6, 6))
    _projector(Vt, f, P1)
    # task 2: the bevel by the base roll alone (control.roll_pinv), within P1
    if has_roll:
        r = np.zeros(6)
        j = Jm[5, 5]
        if abs(j) > max(rank_tol, 1e-12):
            r[5] = 1.0 / j
        t2 = P1 @ (r * omega_b)
        J12 = np.empty((4, 6))
        J12[:3] = Jm[:3]
        J12[3] = Jm[5]
        _, s12, Vt12 = np.linalg.svd(J12, full_matrices=False)
        f12 = np.empty(s12.size)
        _filter(s12, rank_tol, damp_threshold_v, damping_v, f12)
        P12 = np.empty((6, 6))
        _projector(Vt12, f12, P12)
    else:
        t2 = np.zeros(6)
        P12 = P1
    # task 3: the mean displacement, within P12; one row's SVD in closed form
    # (control._svd: s = |g|, U = 1, Vt = g / |g|); a zero row has no inverse
    g = grad_dm * M
    sg = np.empty(1)
    sg[0] = np.sqrt(g @ g)
    t3 = np.zeros(6)
    if sg[0] > 0.0:
        fg = np.empty(1)
        _filter(sg, rank_tol, damp_threshold_dm, damping_dm, fg)
        if fg[0] > 0.0:  # kept
            g_pinv = (g / sg[0]) * (fg[0] / sg[0])
            t3 = -lambda_dm * (P12 @ (g_pinv * d_m))
    t1 = t1 * M
    t2 = t2 * M
    t3 = t3 * M
    return True, t1 + t2 + t3, P1, P12, t1, t2, t3
