"""Hybrid needle steering law of the paper, section III (no rclpy).

Functional layer (plain numpy, unit-tested one by one):

* ``desired_velocity`` (eq. 25), ``bevel_error`` (eq. 14, wrapped into (-pi, pi]),
  ``steer_angle`` (eq. 22), ``sliding_mode`` (eq. 15), ``duty_cycle`` (eqs. 21, 23, 24);
* ``pinv`` (damped and truncated pseudo-inverse), ``null_projector`` (exact orthogonal
  projector onto a null space), ``task_hierarchy`` (eqs. 17-20).

``HybridController`` puts them together with the duty-cycling state machine, the
strategies (``none``, ``tip``, ``base``, ``fused``), the stop conditions and the safety
checks. ``step(model, tip_p, tip_R, target, dt)`` returns a ``ControlOutput`` whose
``twist`` is the needle-base screw [v_x, v_y, v_z, w_x, w_y, w_z] (m/s, rad/s) in the
needle-base frame, the frame of the Jacobian's columns.

Frames and signs. The tip frame is the model's (and the tracker's): z = tip axis,
bevel direction = -y. The target in the tip frame is p_tar = R_tip^T (target - tip).
Rotating the tip by +w about its z axis turns the bevel direction towards +x, and
increases sigma of eq. 14 at the rate w; eq. 15's minus sign then drives sigma to zero.

Choices (the reasons and measurements: docs/steering.md):

* Pseudo-inverses are Euclidean in [m/s, rad/s], as in the paper. Singular values below
  ``rank_tol`` (relative to the largest, and 1e-12 absolute) are truncated; below
  ``damp_threshold`` the damping grows as mu^2 = mu_max^2 (1 - (s/threshold)^2)
  (Maciejewski-Klein): continuous, and with mu_max = threshold the inverse gain never
  exceeds 1/threshold. The lateral rows of tJb,v pass through zero twice per insertion (the
  needle pivots in the tissue: measured singular value 0.003 at 5 mm and 93 mm depth,
  0.1 at 25-35 mm, K_T = 2e4): damping there is what keeps the base still.
* Projectors P1, P12 (eqs. 19, 20) are I - J^# J with the same damped inverse: the
  exact orthogonal projectors (idempotent, symmetric, J P = 0) wherever the task is not
  damped, and near a singularity they give up the direction the task gave up (exact
  projectors there turn the bevel task's 1e-4 m/rad of tip motion per base roll into
  cm/s of lateral base motion compensating a task that cannot be met).
* Zero desired velocity (a target at the tip, or ``speed`` = 0): sigma is undefined and
  the base is not asked to move: zero twist.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, fields, replace

import numpy as np

from . import kernels as _kernels

STRATEGIES = ('none', 'tip', 'base', 'fused')
TWO_PI = 2.0 * math.pi

# base-screw components each strategy may use ([v_x, v_y, v_z, w_x, w_y, w_z])
STRATEGY_MASK = {
    'none': np.array([0, 0, 1, 0, 0, 0], bool),
    'tip': np.array([0, 0, 1, 0, 0, 1], bool),
    'base': np.array([1, 1, 1, 1, 1, 0], bool),
    'fused': np.ones(6, bool),
}


class ConfigError(ValueError):
    """A controller setting is out of its range (the message names the field)."""


# ============================================================================ config
def _range(lo, hi, lo_open=False, hi_open=False):
    return (lo, hi, lo_open, hi_open)


#: allowed range of every numeric field: (lo, hi, lo exclusive, hi exclusive)
RANGES = {
    'speed': _range(0.0, 0.01),
    'insertion_speed': _range(0.0, 0.01, lo_open=True),
    'rotation_speed': _range(0.0, 3.0, lo_open=True),
    'omega_z_max': _range(0.0, 3.0),
    'lambda_dm': _range(0.0, 10.0),
    'l_dc': _range(1e-4, 0.05),
    'k_nat': _range(0.0, 100.0),
    'cut_offset': _range(0.0, 5e-3),
    'dc_exit_factor': _range(1.0, 100.0),
    'rank_tol': _range(1e-15, 1e-3),
    'damp_threshold_v': _range(0.0, 1.0),
    'damping_v': _range(0.0, 1.0),
    'damp_threshold_dm': _range(0.0, 1.0),
    'damping_dm': _range(0.0, 1.0),
    'cond_max': _range(10.0, 1e15),
    'length_scale': _range(1e-4, 10.0),
    'min_axial_gain': _range(0.0, 1.0),
    'max_linear': _range(0.0, 1.0, lo_open=True),
    'max_angular': _range(0.0, 3.5, lo_open=True),
    'max_depth': _range(0.0, 0.2, lo_open=True),
    'pre_insert': _range(0.0, 0.03),
    'tracking_timeout': _range(0.0, 60.0, lo_open=True),
    'max_track_gap': _range(0.0, 0.05),
    'max_surface_stretch': _range(0.0, 0.02),
    'max_d_m': _range(0.0, 0.02),
    'max_lateral_speed': _range(0.0, 0.05),
    'safety_gain': _range(0.0, 100.0, lo_open=True),
    'safety_timeout': _range(0.0, 60.0, lo_open=True),
    'max_swing': _range(0.0, 0.05),
    'max_tilt': _range(0.0, 1.0),
    'min_progress': _range(0.0, 1.0),
}
UNITS = {
    'speed': 'm/s',
    'insertion_speed': 'm/s',
    'rotation_speed': 'rad/s',
    'omega_z_max': 'rad/s',
    'lambda_dm': '1/s',
    'l_dc': 'm',
    'k_nat': '1/m',
    'cut_offset': 'm',
    'max_linear': 'm/s',
    'max_angular': 'rad/s',
    'max_depth': 'm',
    'pre_insert': 'm',
    'tracking_timeout': 's',
    'max_track_gap': 'm',
    'max_surface_stretch': 'm',
    'max_d_m': 'm',
    'max_lateral_speed': 'm/s',
    'safety_gain': '1/s',
    'safety_timeout': 's',
    'max_swing': 'm',
    'max_tilt': 'rad',
}


def describe_range(name: str) -> str:
    lo, hi, lo_open, hi_open = RANGES[name]
    unit = f' {UNITS[name]}' if name in UNITS else ''
    return f'{lo:g} {"<" if lo_open else "<="} {name} {"<" if hi_open else "<="} {hi:g}{unit}'


@dataclass(frozen=True)
class ControllerConfig:
    """Settings of ``HybridController`` (SI units). Validated on construction: a bad value
    raises ``ConfigError`` naming the field and its range. Defaults and their reasons are
    in docs/steering.md."""

    strategy: str = 'fused'
    #: |v_t^d| of eq. 25: the paper's 1 mm/s
    speed: float = 1e-3
    #: base insertion speed of the duty-cycling insertion phase and of ``none``
    insertion_speed: float = 1e-3
    #: roll speed of the duty-cycling rotation phase
    rotation_speed: float = 0.5
    #: omega_z,max of eq. 15
    omega_z_max: float = 0.5
    #: lambda of task 3 (d_m_dot = -lambda d_m)
    lambda_dm: float = 0.5
    #: L_DC, insertion length of one duty cycle (eq. 23)
    l_dc: float = 0.01
    #: natural curvature K_nat; 0 = from the model (natural_curvature with its K_T)
    k_nat: float = 0.0
    #: rest-point offset of the cut used in the K_nat formula when the model has none
    cut_offset: float = 0.3e-3
    #: a cycle is abandoned (back to eq. 17) when theta_d exceeds this times theta_DC
    dc_exit_factor: float = 10.0
    #: singular values below rank_tol * s_max are truncated (pseudo-inverses, projectors)
    rank_tol: float = 1e-9
    #: damping of the tip-velocity task: threshold and largest damping on tJb,v's singular values
    damp_threshold_v: float = 0.03
    damping_v: float = 0.03
    #: damping of the d_m task (1 x 6 gradient)
    damp_threshold_dm: float = 0.03
    damping_dm: float = 0.03
    #: metric of the pseudo-inverses of tasks 1 and 3: |V|^2 = |v / length_scale|^2 + |w|^2
    #: (1 = plain SI units, the paper)
    length_scale: float = 1.0
    #: the 6x6 Jacobian is called near singular above this condition number: zero twist
    cond_max: float = 1e7
    #: the tip must advance (roll, for fused) at least this much per unit of base
    #: insertion (roll): tJb[2, 2] (tJb[5, 5])
    min_axial_gain: float = 0.5
    #: a twist above these is refused (zero twist): m/s, rad/s
    max_linear: float = 0.05
    max_angular: float = 1.0
    #: stop when the tip is this deep (model insertion depth)
    max_depth: float = 0.09
    #: the paper's protocol (IV-C): the needle is inserted straight at ``insertion_speed``
    #: while the model's inserted depth is below this, then steered. Steering from the
    #: surface swings the tip axis (the lateral singular value of tJb is ~0.003 there)
    pre_insert: float = 5e-3
    #: in the tissue without a tracked tip the robot holds; after this long without one
    #: the run ends (``done``, reason ``tracking lost: ...``) with the robot halted
    tracking_timeout: float = 3.0
    #: a tracked tip farther than this along the needle from the model's tip (its inserted
    #: length from the base's odometry) is not used (a step without a tip: hold, then
    #: ``tracking lost``; 0 = off). In the continuum world a tracked tip stuck 6 mm short,
    #: on the shaft's gap, let the base insert 64 mm on it, to the depth limit 22 mm past
    #: the target; the model's tip stayed within 0.3 mm of the truth along the needle
    max_track_gap: float = 2e-3
    #: tissue-safety bounds on the controller's own model estimates, constraints of the
    #: law (``admissible_twist``; 0 = that bound off): the surface stretch (elongation of
    #: the shallowest spring: the needle's distance from its cut path at the surface),
    #: d_m (eq. 16) and the lateral speed of the base (holder point, across its own axis)
    #: (the surface stretch 20 % inside the 2 mm judged on the truth: the model's estimate
    #: read up to 16 % low against the truth's crossing of the entry face in random scenes)
    max_surface_stretch: float = 1.6e-3
    max_d_m: float = 1e-3
    max_lateral_speed: float = 5e-3
    #: rate of the stretch barriers: d(stretch)/dt <= safety_gain (bound - stretch)
    safety_gain: float = 1.0
    #: with no admissible motion the robot holds; after this long in a row the run ends
    #: (``done``, reason ``safety bound: ...``)
    safety_timeout: float = 1.0
    #: the tip axis may not swing away from the target by more than this beyond the
    #: lateral distance (target - tip axis) at the run's first step (the straight
    #: pre-insertion's curve counts): a constraint of the law too (0 = off). Eq. 17 asks
    #: the tip's velocity, not its axis: at a few mm the lateral tip motion it asks comes
    #: with the axis turning away from the target
    max_swing: float = 1e-3
    #: the base axis may not tilt more than this from its axis at the first step (rad, 10
    #: deg; 0 = off): a constraint of the law too. Without it the law, held back from a
    #: sideways swing of the holder, turned the base instead: 20-80 deg in random scenes
    max_tilt: float = math.radians(10.0)
    #: while steering by eq. 17 the tip advances at least this fraction of ``speed`` along
    #: its axis, a constraint of the law (0 = off): near the target plane eq. 25 asks a mostly lateral tip
    #: velocity; with the lateral motion held by a bound the tip hovered at the plane (axial
    #: error 0.00 mm, 300 s, no end) in 2 of 8 random scenes tracked without noise
    min_progress: float = 0.25

    def __post_init__(self):
        if self.strategy not in STRATEGIES:
            raise ConfigError(
                f'strategy = {self.strategy!r} is invalid: allowed one of {", ".join(STRATEGIES)}'
            )
        for f in fields(self):
            if f.name not in RANGES:
                continue
            v = getattr(self, f.name)
            if isinstance(v, bool) or not isinstance(v, (int, float)):
                raise ConfigError(f'{f.name} = {v!r} is invalid: allowed a number, {describe_range(f.name)}')
            lo, hi, lo_open, hi_open = RANGES[f.name]
            ok = math.isfinite(v) and (v > lo if lo_open else v >= lo) and (v < hi if hi_open else v <= hi)
            if not ok:
                raise ConfigError(f'{f.name} = {v!r} is invalid: allowed {describe_range(f.name)}')
            object.__setattr__(self, f.name, float(v))

    def with_changes(self, **kw) -> ControllerConfig:
        """A validated copy with some fields changed (unknown names raise ConfigError)."""
        names = {f.name for f in fields(self)}
        bad = sorted(set(kw) - names)
        if bad:
            raise ConfigError(
                f'unknown controller setting(s) {", ".join(bad)}: allowed {", ".join(sorted(names))}'
            )
        return replace(self, **kw)

    @classmethod
    def from_dict(cls, d: dict | None) -> ControllerConfig:
        """From a mapping (a scene's ``controller`` block); unknown keys raise ConfigError."""
        return cls().with_changes(**dict(d or {}))


# ============================================================================ functional layer
def wrap_angle(a: float) -> float:
    """a wrapped into (-pi, pi]."""
    w = math.fmod(a + math.pi, TWO_PI)
    if w <= 0.0:
        w += TWO_PI
    return w - math.pi


def desired_velocity(p_tar: np.ndarray, speed: float) -> np.ndarray:
    """Eq. 25: speed * p_tar / |p_tar| (tip frame). Zero for a target at the tip."""
    p = np.asarray(p_tar, float)
    n = math.sqrt(float(p @ p))
    if n <= 1e-12 or speed == 0.0:
        return np.zeros(3)
    return speed * p / n


def bevel_error(v_d: np.ndarray) -> float:
    """Eq. 14, sigma = -pi/2 - atan2(v_y, v_x), wrapped into (-pi, pi]: the angle from the
    lateral part of v_d to the bevel direction (-y), positive about +z (a tip roll of +w
    increases it at the rate w). 0 if v_d has no lateral part."""
    if v_d[0] == 0.0 and v_d[1] == 0.0:
        return 0.0
    return wrap_angle(-0.5 * math.pi - math.atan2(float(v_d[1]), float(v_d[0])))


def steer_angle(v_d: np.ndarray) -> float:
    """Eq. 22: theta_d, the angle between v_d and the tip axis, in [0, pi]."""
    return math.atan2(math.hypot(float(v_d[0]), float(v_d[1])), float(v_d[2]))


def sliding_mode(sigma: float, omega_max: float) -> float:
    """Eq. 15: -sign(sigma) omega_max for |sigma| >= pi/4, -(4/pi) sigma omega_max inside
    (continuous at pi/4)."""
    if abs(sigma) >= 0.25 * math.pi:
        return -math.copysign(omega_max, sigma)
    return -4.0 / math.pi * sigma * omega_max


def duty_cycle(theta_d: float, k_nat: float, l_dc: float) -> tuple[float, float, float]:
    """Eqs. 21, 23, 24: (DC, K_eff, theta_DC). K_eff = theta_d / L_DC bounded to
    [0, K_nat]; DC = 1 - K_eff / K_nat in [0, 1] (0 without natural curvature)."""
    theta_dc = k_nat * l_dc
    if k_nat <= 0.0:
        return 0.0, 0.0, 0.0
    k_eff = min(max(theta_d / l_dc, 0.0), k_nat)
    dc = min(max(1.0 - k_eff / k_nat, 0.0), 1.0)
    return dc, k_eff, theta_dc


def _svd(A):
    """(A, U, s, Vt) of the thin SVD. A single nonzero row a (the d_m gradient, the
    axial row of the insertion screw) in closed form: s = |a|, U = 1, Vt = a / |a| (what
    LAPACK gives up to the signs of U and Vt, which the inverses and projectors built
    from them do not see; tested), without its ~30 us of set-up."""
    A = np.atleast_2d(np.asarray(A, float))
    if A.shape[0] == 1:
        n = math.sqrt(float(A[0] @ A[0]))
        if n > 0.0 and math.isfinite(n):
            return A, np.ones((1, 1)), np.array([n]), A / n
    U, s, Vt = np.linalg.svd(A, full_matrices=False)
    return A, U, s, Vt


def _filter(s, rank_tol, damp_threshold, damping):
    """Kept singular values and their filter factors f = s^2 / (s^2 + mu^2)."""
    cut = max(rank_tol * float(s[0]), 1e-12) if s.size else 0.0
    keep = s > cut
    if damp_threshold > 0.0 and damping > 0.0:
        mu2 = np.where(s < damp_threshold, damping**2 * (1.0 - (s / damp_threshold) ** 2), 0.0)
    else:
        mu2 = np.zeros_like(s)
    f = np.where(keep, s * s / np.where(keep, s * s + mu2, 1.0), 0.0)
    return keep, f


def pinv(
    A, rank_tol: float = 1e-9, damp_threshold: float = 0.0, damping: float = 0.0, svd=None
) -> np.ndarray:
    """Damped, truncated pseudo-inverse of A (m x n) -> (n x m).

    Singular values s <= max(rank_tol s_max, 1e-12) are dropped. Below ``damp_threshold``
    each kept one is inverted as s / (s^2 + mu^2), mu^2 = damping^2 (1 - (s/threshold)^2)
    (Maciejewski-Klein): exact above the threshold and continuous there; with
    damping = threshold the gain s / (s^2 + mu^2) = s / damping^2 grows linearly up to
    1 / threshold, never more. ``svd``: ``_svd(A)`` if already at hand.
    """
    A, U, s, Vt = svd if svd is not None else _svd(A)
    keep, f = _filter(s, rank_tol, damp_threshold, damping)
    inv = np.where(keep, f / np.where(keep, s, 1.0), 0.0)
    return (Vt.T * inv) @ U.T


def null_projector(
    A, rank_tol: float = 1e-9, damp_threshold: float = 0.0, damping: float = 0.0, svd=None
) -> np.ndarray:
    """P = I - A^# A (eqs. 19, 20) with the same damped, truncated A^# as ``pinv``:
    I - sum f_i v_i v_i^T. Wherever no singular value is damped (all above
    ``damp_threshold``, or no damping) it is the exact orthogonal projector onto the null
    space of A: idempotent, symmetric, A P = 0. A direction the damping gives up on
    (f_i < 1) is given up by the projector too, so the lower tasks are not turned into
    huge base motions compensating a task that cannot be met there. ``svd``: ``_svd(A)``
    if already at hand."""
    A, U, s, Vt = svd if svd is not None else _svd(A)
    _, f = _filter(s, rank_tol, damp_threshold, damping)
    return np.eye(A.shape[1]) - (Vt.T * f) @ Vt


def weighted_pinv(
    A, length_scale: float, rank_tol: float = 1e-9, damp_threshold: float = 0.0, damping: float = 0.0
) -> np.ndarray:
    """Pseudo-inverse of A (m x 6, columns [v, w]) minimising |v / length_scale|^2 + |w|^2
    instead of |v|^2 + |w|^2: S (A S)^+ with S = diag(l, l, l, 1, 1, 1). The damping
    acts on the singular values of A S."""
    S = np.array([length_scale] * 3 + [1.0] * 3)
    return S[:, None] * pinv(np.atleast_2d(A) * S[None, :], rank_tol, damp_threshold, damping)


def roll_pinv(J: np.ndarray, rank_tol: float = 1e-9) -> np.ndarray:
    """Jwz^+ of eq. 17, taken over the base roll alone: e_wz / tJb[5, 5] (6 x 1).

    The min-norm inverse of the whole sixth row would turn the bevel partly by swinging
    or tilting the base: a bent needle's tip rolls by 0.28 rad per m of lateral base
    translation and 0.01-0.1 rad per rad of base tilt (torsion-free transport), so in
    [m/s, rad/s] it asks 0.13 m/s sideways for 0.5 rad/s of roll, and a tilt that cones
    the base and pushes the tip sideways. The bevel is turned by the roll of the base."""
    out = np.zeros((6, 1))
    j = float(J[5, 5])
    if abs(j) > max(rank_tol, 1e-12):
        out[5, 0] = 1.0 / j
    return out


_ONES6 = np.ones(6)
_EYE3 = np.eye(3)


def _det3(R) -> float:
    """det of a 3 x 3 matrix by its triple product (only its sign is asked for, of a
    matrix within 1e-3 of orthonormal: LAPACK's LU is not needed)."""
    return (
        R[0, 0] * (R[1, 1] * R[2, 2] - R[1, 2] * R[2, 1])
        - R[0, 1] * (R[1, 0] * R[2, 2] - R[1, 2] * R[2, 0])
        + R[0, 2] * (R[1, 0] * R[2, 1] - R[1, 1] * R[2, 0])
    )


@dataclass
class Hierarchy:
    twist: np.ndarray
    P1: np.ndarray
    P12: np.ndarray
    terms: tuple


def task_hierarchy(
    J: np.ndarray,
    grad_dm: np.ndarray,
    d_m: float,
    v_d: np.ndarray,
    omega_b: float | None,
    lambda_dm: float,
    cfg: ControllerConfig,
    mask: np.ndarray | None = None,
) -> Hierarchy:
    """Eq. 17 (``task_hierarchy_reference``, see there), compiled for the Euclidean law
    (``length_scale`` 1: ``kernels.task_hierarchy``, equal to the reference to rounding,
    tested); a weighted law, other shapes or non-finite input go to the reference."""
    # float64 and C order always: another argument type would be a new specialization,
    # compiled (seconds) in the middle of an insertion
    J = np.ascontiguousarray(J, float)
    g = np.ascontiguousarray(grad_dm, float)
    v = np.ascontiguousarray(v_d, float)
    M = _ONES6 if mask is None else np.ascontiguousarray(mask, float)
    if (
        cfg.length_scale == 1.0
        and J.shape == (6, 6)
        and g.shape == (6,)
        and v.shape == (3,)
        and M.shape == (6,)
    ):
        ok, twist, P1, P12, t1, t2, t3 = _kernels.task_hierarchy(
            J,
            g,
            float(d_m),
            v,
            0.0 if omega_b is None else float(omega_b),
            omega_b is not None,
            float(lambda_dm),
            M,
            float(cfg.rank_tol),
            float(cfg.damp_threshold_v),
            float(cfg.damping_v),
            float(cfg.damp_threshold_dm),
            float(cfg.damping_dm),
        )
        if ok:
            return Hierarchy(twist, P1, P12, (t1, t2, t3))
    return task_hierarchy_reference(J, grad_dm, d_m, v_d, omega_b, lambda_dm, cfg, mask)


def task_hierarchy_reference(
    J: np.ndarray,
    grad_dm: np.ndarray,
    d_m: float,
    v_d: np.ndarray,
    omega_b: float | None,
    lambda_dm: float,
    cfg: ControllerConfig,
    mask: np.ndarray | None = None,
) -> Hierarchy:
    """Eq. 17: V = Jv^+ v_d + P1 Jwz^+ omega_b - lambda P12 Jdm^+ d_m.

    Jv^+ (damped) and Jdm^+ (damped) are Euclidean in [m/s, rad/s] (``length_scale`` 1,
    the paper); Jwz^+ is over the base roll alone (``roll_pinv``). P1 = I - Jv^# Jv and
    P12 = I - J12^# J12 use the damped inverses (``null_projector``): exact orthogonal
    projectors (J_v P1 = J_v P12 = 0, J_wz P12 = 0) whenever tJb,v is not damped.
    ``omega_b`` None drops task 2 (then P12 = P1). ``mask`` (6 bools) keeps only the base
    components a strategy may use: the other columns of every task Jacobian are zeroed,
    so they are zero in the result. Zero v_d gives a zero twist.
    """
    if not np.any(v_d):
        z = np.zeros(6)
        return Hierarchy(z, np.eye(6), np.eye(6), (z, z, z))
    M = np.ones(6) if mask is None else np.asarray(mask, float)
    Jm = J * M[None, :]
    Jv = Jm[:3]
    tol = cfg.rank_tol
    ls = cfg.length_scale
    if ls == 1.0:
        # Euclidean (the paper's default): Jv^+ and P1 from one SVD of Jv (the same
        # numbers as weighted_pinv, whose scaling by ones is exact)
        sv = _svd(Jv)
        t1 = pinv(Jv, tol, cfg.damp_threshold_v, cfg.damping_v, svd=sv) @ v_d
    else:
        sv = None
        t1 = weighted_pinv(Jv, ls, tol, cfg.damp_threshold_v, cfg.damping_v) @ v_d
    P1 = null_projector(Jv, tol, cfg.damp_threshold_v, cfg.damping_v, svd=sv)
    if omega_b is not None:
        Jwz = Jm[5:6]
        t2 = P1 @ (roll_pinv(Jm, tol) @ np.array([omega_b]))
        P12 = null_projector(np.vstack([Jv, Jwz]), tol, cfg.damp_threshold_v, cfg.damping_v)
    else:
        t2 = np.zeros(6)
        P12 = P1
    g = (np.asarray(grad_dm, float) * M)[None, :]
    t3 = -lambda_dm * (
        P12 @ (weighted_pinv(g, ls, tol, cfg.damp_threshold_dm, cfg.damping_dm) @ np.array([d_m]))
    )
    t1, t2, t3 = t1 * M, t2 * M, t3 * M
    return Hierarchy(t1 + t2 + t3, P1, P12, (t1, t2, t3))


def insertion_twist(J: np.ndarray, v_tip: float, w_tip: float, cfg: ControllerConfig) -> np.ndarray:
    """Duty-cycling base screw of the fused strategy: V_b,ins = tJb,vz^+ v_tip (the paper:
    the base motion that maximises the axial insertion of the tip), plus the roll
    P_vz Jwz^+ w_tip (``roll_pinv``) that leaves the axial insertion unchanged."""
    Jvz = J[2:3]
    tol = cfg.rank_tol
    V = weighted_pinv(Jvz, cfg.length_scale, tol) @ np.array([v_tip])
    if w_tip != 0.0:
        V = V + null_projector(Jvz, tol) @ (roll_pinv(J, tol) @ np.array([w_tip]))
    return V


# ============================================================================ tissue safety
#: half-planes of the polygon that bounds the lateral base velocity (inscribed in the
#: circle |(v_x, v_y)| <= max_lateral_speed, so the bound holds exactly)
LATERAL_SIDES = 16
#: the polygon's vertices sit this fraction of the bound out: the base executes a
#: commanded speed to within 0.2 % over a 0.1 s window (the driver's ramps at 100 Hz), so
#: a command on a vertex measured 5.008 mm/s against a 5 mm/s bound
LATERAL_MARGIN = 0.98
#: lever (m) that turns a tip rotation about its lateral axes into the tip motion it is
#: weighed as in ``admissible_twist``: the axis moved this far ahead of the tip
AXIS_LEVER = 0.02


@dataclass
class SafetyState:
    """The model's tissue-safety estimates at one step (SI units) and the rates of the
    stretches per base screw component (6,), for the constraints of ``admissible_twist``."""

    surface_stretch: float = 0.0  # the larger of the model's and the measured one
    surface_measured: float = math.nan  # from the tracked surface crossing (nan: none)
    surface_rate: np.ndarray | None = None  # d(surface stretch)/dV, None: not known
    d_m: float = 0.0
    d_m_rate: np.ndarray | None = None  # d(d_m)/dV (grad of eq. 16)
    lateral: float = 0.0  # distance target - tip axis now
    lateral_ref: float | None = None  # at the run's first step (None: no swing bound)
    lateral_rate: np.ndarray | None = None  # d(lateral)/dV
    tilt: float = 0.0  # angle of the base axis from its axis at the first step (rad)
    tilt_rate: np.ndarray | None = None  # d(tilt)/dV
    axial_rate: np.ndarray | None = None  # the tip's axial speed per V (tJb row 2), None: no progress bound


def tilt_rate(R_base: np.ndarray, axis0: np.ndarray) -> tuple[float, np.ndarray | None]:
    """(tilt, d tilt / dV): tilt = the angle between the base's z axis z = R e_z and
    ``axis0``. A base screw's rotation w (base frame) turns z at R (w x e_z) =
    R (w_y, -w_x, 0), so d cos(tilt) / dt = axis0 . R (w_y, -w_x, 0) and
    d tilt / dt = -(that) / sin(tilt). None at tilt 0 (no direction)."""
    R = np.asarray(R_base, float)
    a = np.asarray(axis0, float)
    z = R[:, 2]
    c = float(np.clip(z @ a, -1.0, 1.0))
    sn = float(np.linalg.norm(np.cross(z, a)))
    tilt = math.atan2(sn, c)
    if sn < 1e-9:
        return tilt, None
    g = a @ R  # axis0 in the base frame
    row = np.zeros(6)
    row[3] = g[1] / sn  # w_x: d cos = -g_y w_x, d tilt = g_y w_x / sin
    row[4] = -g[0] / sn  # w_y: d cos = g_x w_y
    return tilt, row


def lateral_rate(p_tar: np.ndarray, J: np.ndarray) -> np.ndarray | None:
    """d l / dV (6,) of l = |(p_x, p_y)|, the distance from the target to the tip axis,
    p_tar the target in the tip frame: the target is fixed, so p_tar' = -v - w x p_tar
    for the tip twist (v, w) = tJb V; l' = u . p_tar' with u = (p_x, p_y, 0) / l.
    None on the axis (l = 0: no direction)."""
    p = np.asarray(p_tar, float)
    lat = math.hypot(float(p[0]), float(p[1]))
    if lat < 1e-9:
        return None
    u = np.array([p[0] / lat, p[1] / lat, 0.0])
    a = np.concatenate([-u, -np.cross(p, u)])
    return a @ np.asarray(J, float)


#: the linear extrapolation to depth 0 of a quantity at the two shallowest springs (depths
#: h/2 and 3h/2): 1.5 x_0 - 0.5 x_1
SURFACE_EXTRAPOLATION = np.array([1.5, -0.5])


def measured_surface_elongation(model, crossing) -> np.ndarray | None:
    """The surface stretch as the tracker sees it: the tracked needle's crossing of the
    entry plane (the tracked shape's first point, ``crossing`` (3,) world) less the entry
    point, its component along the first spring's normal removed. The entry point is the
    model's ``entry_point`` (where the rigid needle crossed the surface at contact, from
    odometry: the stretch's own reference); without one, the cut path's point at the
    surface extrapolated from the two shallowest rest points (1.5 r_0 - 0.5 r_1), which
    the first tracked cut points put 0.3-0.6 mm off the entry. None without two springs or
    a finite crossing."""
    if crossing is None or model.n_springs < 2:
        return None
    c = np.asarray(crossing, float).reshape(-1)
    if c.shape != (3,) or not np.isfinite(c).all():
        return None
    ref = getattr(model, 'entry_point', None)
    if ref is None or not np.isfinite(ref).all():
        ref = SURFACE_EXTRAPOLATION @ np.asarray(model.rest, float)[:2]
    e = c - np.asarray(ref, float)
    n = np.asarray(model.normals, float)[0]
    return e - (e @ n) * n


def safety_state(model, grad_dm, crossing=None) -> SafetyState:
    """The controller model's estimates. Surface stretch: the needle's distance from its
    own cut path at the surface, extrapolated linearly to depth 0 from the elongations of
    the two shallowest springs (at h/2 and 3h/2: e_s = 1.5 e_0 - 0.5 e_1; the needle
    pivots near the surface, so the shallowest spring alone, half a spacing down, reads
    low: by up to 20 % against the truth's crossing in random scenes); with one spring,
    its elongation. Given the tracked needle's surface crossing (``crossing``), the
    larger of the model's and the measured one (``measured_surface_elongation``): the
    model's 2.5 mm springs read up to 30 % low where a soft layer lies over a stiff one,
    the tracked shape does not. Its rate per base screw component from the spring-point
    sensitivities of the Jacobian just computed
    (``needle_model.jacobian.spring_point_rates``; unknown if that Jacobian left none),
    along the stretch used."""
    st = SafetyState(d_m=float(model.mean_displacement()), d_m_rate=np.asarray(grad_dm, float))
    n = model.n_springs
    if n == 0:
        return st
    el = np.asarray(model.elongations(), float)
    coef = SURFACE_EXTRAPOLATION if n >= 2 else np.array([1.0])
    e = coef @ el[: coef.size]
    s = math.sqrt(float(e @ e))
    e_meas = measured_surface_elongation(model, crossing)
    if e_meas is not None:
        st.surface_measured = math.sqrt(float(e_meas @ e_meas))
        if st.surface_measured > s:
            e, s = e_meas, st.surface_measured
    st.surface_stretch = s
    try:
        from needle_model.jacobian import spring_point_rates

        rates = np.tensordot(spring_point_rates(model)[:, : coef.size, :], coef, axes=([1], [0]))  # (6, 3)
    except (ValueError, AttributeError):
        return st
    # (on its cut path, s = 0, the stretch has no direction to take a rate along)
    st.surface_rate = rates @ (e / s) if s > 1e-9 else None
    return st


def safety_constraints(st: SafetyState, cfg: ControllerConfig) -> tuple[np.ndarray, np.ndarray, list]:
    """(G (m, 6), h (m,), names): the linear constraints G V <= h on the base screw V.

    * lateral base speed: (v_x, v_y) inside the regular ``LATERAL_SIDES``-gon inscribed in
      the circle of radius ``LATERAL_MARGIN max_lateral_speed`` (so |(v_x, v_y)| stays
      under the bound);
    * surface stretch, d_m, tip-axis swing, base tilt: barriers d(x)/dt <= safety_gain
      (bound - x), first order in V (the rates). Within its bound a stretch may grow,
      slower as it nears the bound; past it (the tissue moved, the model was corrected)
      it must shrink;
    * tip progress (when ``st.axial_rate`` is given, eq. 17 steering): tJb[2] V >=
      min_progress speed.
    """
    G, h, names = [], [], []
    if cfg.max_lateral_speed > 0.0:
        c = LATERAL_MARGIN * cfg.max_lateral_speed * math.cos(math.pi / LATERAL_SIDES)
        for k in range(LATERAL_SIDES):
            a = TWO_PI * k / LATERAL_SIDES
            row = np.zeros(6)
            row[0], row[1] = math.cos(a), math.sin(a)
            G.append(row)
            h.append(c)
            names.append('lateral base speed')
    swing_bound = (
        (st.lateral_ref + cfg.max_swing) if st.lateral_ref is not None and cfg.max_swing > 0 else 0.0
    )
    for bound, value, rate, name in (
        (cfg.max_surface_stretch, st.surface_stretch, st.surface_rate, 'surface stretch'),
        (cfg.max_d_m, st.d_m, st.d_m_rate, 'd_m'),
        (swing_bound, st.lateral, st.lateral_rate, 'tip axis swing'),
        (cfg.max_tilt, st.tilt, st.tilt_rate, 'base tilt'),
    ):
        if bound > 0.0 and rate is not None and np.any(rate):
            G.append(np.asarray(rate, float))
            h.append(cfg.safety_gain * (bound - value))
            names.append(name)
    if cfg.min_progress > 0.0 and st.axial_rate is not None:
        # the tip advances along its axis: tJb[2] V >= min_progress speed
        G.append(-np.asarray(st.axial_rate, float))
        h.append(-cfg.min_progress * cfg.speed)
        names.append('tip progress')
    if not G:
        return np.zeros((0, 6)), np.zeros(0), []
    return np.array(G), np.array(h), names


def least_distance(G: np.ndarray, h: np.ndarray) -> np.ndarray | None:
    """min |z| subject to G z <= h (Lawson and Hanson's least-distance program, by its
    dual non-negative least squares): z, or None if no z satisfies the constraints.
    Rows are normalised first (the constraints mix m/s and rad/s rates)."""
    from scipy.optimize import nnls

    n = G.shape[1]
    norms = np.linalg.norm(G, axis=1)
    keep = norms > 0.0
    if not np.all(h[~keep] >= 0.0):
        return None  # 0 <= h violated by a row that no z can change
    Gn = G[keep] / norms[keep, None]
    hn = h[keep] / norms[keep]
    if not Gn.shape[0] or np.all(hn >= 0.0):
        return np.zeros(n)
    # G z <= h  <=>  E z >= f with E = -G, f = -h; dual: min |M u - e| over u >= 0
    M = np.vstack([-Gn.T, -hn[None, :]])
    e = np.zeros(n + 1)
    e[n] = 1.0
    u, _ = nnls(M, e, maxiter=50 * M.shape[1])
    r = M @ u - e
    if abs(r[n]) < 1e-12:
        return None  # the residual is zero: infeasible
    return -r[:n] / r[n]


@dataclass
class Admissible:
    twist: np.ndarray
    ok: bool  # False: no base screw meets the constraints
    active: tuple  # names of the constraints the twist sits on


def admissible_twist(
    V_h: np.ndarray, J: np.ndarray, G: np.ndarray, h: np.ndarray, names: list, cfg: ControllerConfig, mask
) -> Admissible:
    """The base screw nearest to ``V_h`` (the hierarchy's, eq. 17, or a duty cycle's) that
    meets G V <= h, nearest in the tip motion it makes: min |W tJb (V - V_h)|^2 over the
    components ``mask`` allows, W = diag(1/speed x 3, 1/omega_z_max x 3) (each tip rate
    against the law's own scale of it; a 1e-9 ridge keeps the metric definite near a
    singular tJb). Where V_h meets the constraints it is returned unchanged; otherwise
    the law gives up as little of its tip motion as the tissue allows, using whatever
    base motion makes it admissibly (a tilt about the entry point in place of a lateral
    swing of the holder, say). A quadratic program with linear constraints, solved
    exactly as a least-distance program."""
    V_h = np.asarray(V_h, float)
    idx = np.flatnonzero(np.asarray(mask, bool))
    if G.shape[0] == 0 or idx.size == 0:
        return Admissible(V_h, True, ())
    x_h = V_h[idx]
    Gm = G[:, idx]
    slack = h - Gm @ x_h
    if np.all(slack >= 0.0):
        return Admissible(V_h, True, ())
    w = np.array(
        [1.0 / max(cfg.speed, 1e-6)] * 3
        + [AXIS_LEVER / max(cfg.speed, 1e-6)] * 2
        + [1.0 / max(cfg.omega_z_max, 1e-3)]
    )
    A = w[:, None] * np.asarray(J, float)[:, idx]
    Q = A.T @ A
    Q = Q + 1e-9 * (np.trace(Q) / idx.size + 1.0) * np.eye(idx.size)
    L = np.linalg.cholesky(Q)  # Q = L L^T; z = L^T (x - x_h)
    Gz = np.linalg.solve(L, Gm.T).T  # Gm L^-T
    z = least_distance(Gz, slack)
    if z is None:
        return Admissible(np.zeros(6), False, tuple(dict.fromkeys(names)))
    x = x_h + np.linalg.solve(L.T, z)
    V = np.zeros(6)
    V[idx] = x
    on = Gm @ x >= h - (1e-9 + 1e-6 * np.abs(h))
    return Admissible(V, True, tuple(dict.fromkeys(n for n, a in zip(names, on) if a)))


# ============================================================================ controller
@dataclass
class ControlOutput:
    """One step of the controller. Angles in rad, lengths in m."""

    twist: np.ndarray  # (6,) base screw, needle-base frame
    phase: str  # pre_insert | steer | dc_rotate | dc_insert | insert | done | hold | wrist_unwind
    sigma: float = float('nan')  # eq. 14
    theta_d: float = float('nan')  # eq. 22
    d_m: float = float('nan')  # eq. 16
    lateral_error: float = float('nan')  # distance target - tip axis
    done: bool = False
    reason: str = ''  # why the twist is zero ('' while steering)
    dc: float = float('nan')  # duty cycle of the current cycle
    k_nat: float = float('nan')
    theta_dc: float = float('nan')  # eq. 23
    target_tip: np.ndarray = field(default_factory=lambda: np.full(3, np.nan))  # p_tar (tip frame)
    depth: float = float('nan')  # model insertion depth
    cond: float = float('nan')  # condition number of the 6x6 tJb (nan if not computed)
    surface_stretch: float = float('nan')  # the estimate the bound acts on (safety_state), m
    surface_measured: float = float('nan')  # from the tracked surface crossing, m (nan: none)
    constrained: str = ''  # the safety constraints the twist sits on ('' = none)

    @property
    def moving(self) -> bool:
        return bool(np.any(self.twist != 0.0))


@dataclass
class _Cycle:
    """One duty cycle: a rotation phase of ``angle`` (signed) while inserting ``dc * l_dc``,
    then an insertion phase of ``(1 - dc) l_dc`` with the bevel held."""

    dc: float
    angle: float
    rot_speed: float  # |w| of the rotation phase
    rot_ins_speed: float  # insertion speed during the rotation phase
    ins_length: float
    turned: float = 0.0  # |angle| done so far
    inserted: float = 0.0  # insertion-phase length done so far

    @property
    def phase(self) -> str:
        return 'dc_rotate' if self.turned < abs(self.angle) - 1e-9 else 'dc_insert'

    @property
    def finished(self) -> bool:
        return self.phase == 'dc_insert' and self.inserted >= self.ins_length - 1e-12


def _finite(name, a, shape):
    a = np.asarray(a, dtype=float)
    if a.shape != shape:
        return None, f'{name} has shape {a.shape}, expected {shape}'
    if not np.isfinite(a).all():
        return None, f'non-finite input: {name}'
    return a, ''


class HybridController:
    """The hybrid base-manipulation / duty-cycling controller (paper section III).

    Stateful: the duty cycle in progress, the latched ``done`` and the time without a
    tracked tip. ``step`` never raises on bad data: it returns a zero twist with the
    reason. ``reset()`` starts over.

    The protocol, for every strategy and every caller (the controller node, the
    in-process loop): ``pre_insert`` (straight insertion while the model's depth is below
    ``pre_insert``), then the strategy's phases, then ``done``. A step without a tracked
    tip in the tissue is ``no_tip``: a hold, and after ``tracking_timeout`` of them in a
    row the latched ``done`` (reason ``tracking lost: ...``).
    """

    def __init__(self, config: ControllerConfig | None = None, jacobian=None):
        self.config = config or ControllerConfig()
        if jacobian is None:
            from needle_model.jacobian import jacobian_fast as jacobian
        self._jacobian = jacobian
        self.reset()

    # ---------------------------------------------------------------- state
    def reset(self):
        self.cycle: _Cycle | None = None
        self.done = False
        self.done_reason = ''
        self.last: ControlOutput | None = None
        self._base = None  # base pose (p, R) at the previous step
        self.roll_total = 0.0  # base roll accumulated since the reset (rad)
        self.tip_lost = 0.0  # time in the tissue without a tracked tip, in a row (s)
        self.unsafe = 0.0  # time with no admissible motion, in a row (s)
        self.lateral_ref = None  # distance target - tip axis at the run's first step
        self.start_axis = None  # the base's z axis at the first step (world)
        self.surface_crossing = None  # the tracked needle's crossing of the entry plane (world)

    @property
    def inserting(self) -> bool:
        """True while the last step commanded motion (strategy changes are refused)."""
        return self.last is not None and self.last.moving

    def set_strategy(self, strategy: str) -> str:
        """Change the strategy; refused (returns the reason) while inserting."""
        if self.inserting:
            return f'strategy change to {strategy!r} refused: inserting (wait for a stop)'
        try:
            cfg = self.config.with_changes(strategy=strategy)
        except ConfigError as e:
            return str(e)
        self.config = cfg
        self.cycle = None
        return ''

    def set_config(self, config: ControllerConfig) -> str:
        """Replace the settings; a strategy change is refused (reason returned) while
        inserting."""
        changed = config.strategy != self.config.strategy
        if changed and self.inserting:
            return f'strategy change to {config.strategy!r} refused: inserting (wait for a stop)'
        self.config = config
        if changed:
            self.cycle = None
        return ''

    # ---------------------------------------------------------------- helpers
    def natural_curvature(self, model) -> float:
        """K_nat: the configured value, else the steady-state formula
        (needle_model.kinematic.natural_curvature) with the model's K_T and the mean cut
        offset of its springs (``cut_offset`` when the model records none)."""
        if self.config.k_nat > 0.0:
            return self.config.k_nat
        from needle_model.kinematic import natural_curvature

        off = getattr(model, 'offset', None)
        offset = self.config.cut_offset
        if off is not None and np.size(off):
            mean = float(np.mean(off))
            if mean > 0.0:
                offset = mean
        return float(natural_curvature(model.needle, float(model.k_t), offset))

    def _measure_motion(self, model):
        """Base insertion and roll since the last step (from the model's base pose)."""
        p = np.asarray(getattr(model, 'p_base', np.zeros(3)), float)
        R = np.asarray(getattr(model, 'R_base', np.eye(3)), float)
        prev = self._base
        self._base = (p.copy(), R.copy())
        if prev is None:
            return 0.0, 0.0
        p0, R0 = prev
        from needle_model.frames import log_so3

        ins = float((p - p0) @ R0[:, 2])
        roll = float(log_so3(R0.T @ R)[2])
        return ins, roll

    def hold(self, reason: str) -> ControlOutput:
        """A zero twist with ``reason`` for a step the caller cannot make (stale inputs, a
        model that could not be built); the base motion bookkeeping restarts after it."""
        self._base = None
        return self._hold(ControlOutput(twist=np.zeros(6), phase='hold'), reason)

    def no_tip(self, dt: float, reason: str, in_tissue: bool = True) -> ControlOutput:
        """A step without a tracked tip (none, stale or unusable; ``reason`` says which),
        ``dt`` (s) after the previous step. Out of the tissue (``in_tissue`` False: no
        spring yet, nothing to track) a plain hold. In the tissue a hold, and once the
        tip has been missing for ``tracking_timeout`` in a row (the sum of the ``dt`` since
        the last ``step``, which a tracked tip resets) the run ends: latched ``done``, zero
        twist, reason ``tracking lost: ...``; the holds before keep ``reason`` as given
        (the time lost so far is ``tip_lost``). Without it a tracker that never finds the
        needle again holds the robot, and the run, forever."""
        self._base = None
        out = ControlOutput(twist=np.zeros(6), phase='hold')
        if self.done:
            return self._finish(out, self.done_reason)
        if not in_tissue:
            self.tip_lost = 0.0
            return self._hold(out, reason)
        if isinstance(dt, (int, float)) and math.isfinite(dt) and dt > 0:
            self.tip_lost += float(dt)
        timeout = self.config.tracking_timeout
        if self.tip_lost >= timeout - 1e-9:
            return self._finish(
                out,
                f'tracking lost: {reason}; no tracked tip for {self.tip_lost:.2f} s in the tissue '
                f'(tracking_timeout {timeout:g} s): the robot halted',
            )
        return self._hold(out, reason)

    def _track_gap(self, model, p, R) -> str:
        """The reason a tracked tip at ``p`` (tip frame ``R``) disagrees with the model's
        tip along the needle by more than ``max_track_gap``, else ''. Along the needle the
        model is odometry (the inserted length follows the base); across it the model
        may be millimetres off in a world it does not know, so only the axial part counts."""
        bound = self.config.max_track_gap
        if bound <= 0.0:
            return ''
        try:
            m_tip = np.asarray(model.tip_pose()[0], float)
        except Exception:  # noqa: BLE001 - the step's own model checks report it
            return ''
        gap = float((m_tip - p) @ R[:, 2])
        if not (math.isfinite(gap) and abs(gap) > bound):
            return ''
        where = 'short of' if gap > 0.0 else 'beyond'
        return (
            f"tracked tip {abs(gap) * 1e3:.1f} mm {where} the model's tip along the needle "
            f'(max_track_gap {bound * 1e3:g} mm): not used'
        )

    def _hold(self, out: ControlOutput, reason: str) -> ControlOutput:
        out.twist = np.zeros(6)
        out.phase = 'hold'
        out.reason = reason
        self.last = out
        return out

    def _finish(self, out: ControlOutput, reason: str) -> ControlOutput:
        self.done = True
        self.done_reason = reason
        self.cycle = None
        out.twist = np.zeros(6)
        out.phase = 'done'
        out.done = True
        out.reason = reason
        self.last = out
        return out

    def _new_cycle(self, sigma, theta_d, k_nat) -> _Cycle:
        cfg = self.config
        dc, _, _ = duty_cycle(theta_d, k_nat, cfg.l_dc)
        # the bevel ends the same for any angle -sigma + 2 pi k: DC > 0 needs a full turn
        # (k = +-1), DC = 0 only orients the bevel (k = 0, or +-1 if the wrist needs it).
        # The sense that brings the accumulated roll back towards zero is taken, so the
        # turns alternate and the wrist (J6 +-360 deg on the Viper) never reaches a limit.
        ks = (1, -1) if dc > 0.0 else (0, 1, -1)
        angle = min(
            (k * TWO_PI - sigma for k in ks),
            key=lambda a: (round(abs(self.roll_total + a) / math.pi), abs(a)),
        )
        w = cfg.rotation_speed
        duration = abs(angle) / w
        v_rot = dc * cfg.l_dc / duration if duration > 0 else 0.0
        if v_rot > cfg.insertion_speed:  # keep the insertion speed bounded
            w *= cfg.insertion_speed / v_rot
            v_rot = cfg.insertion_speed
        return _Cycle(dc=dc, angle=angle, rot_speed=w, rot_ins_speed=v_rot, ins_length=(1.0 - dc) * cfg.l_dc)

    def _cycle_command(self, c: _Cycle, dt: float) -> tuple[float, float, str]:
        """(tip insertion speed, tip roll rate, phase) of the cycle in progress; the last
        command of a phase is shortened so it ends on its length / angle after dt."""
        if c.phase == 'dc_rotate':
            left = abs(c.angle) - c.turned
            scale = min(1.0, left / (c.rot_speed * dt)) if dt > 0 else 1.0
            return c.rot_ins_speed * scale, math.copysign(c.rot_speed * scale, c.angle), 'dc_rotate'
        left = c.ins_length - c.inserted
        v = self.config.insertion_speed
        scale = min(1.0, left / (v * dt)) if dt > 0 else 1.0
        return v * scale, 0.0, 'dc_insert'

    # ---------------------------------------------------------------- the step
    def step(self, model, tip_p, tip_R, target, dt: float) -> ControlOutput:
        """One control step.

        model: the needle model (VirtualSpringsModel) at the current base pose; tip_p (3,)
        and tip_R (3, 3): the tracked tip (world); target (3,) world; dt: the control
        period (s), used to end a duty-cycle phase on its length/angle.
        """
        cfg = self.config
        out = ControlOutput(twist=np.zeros(6), phase='hold')
        # ---- inputs
        p, why = _finite('tip position', tip_p, (3,))
        if p is None:
            return self._hold(out, why)
        R, why = _finite('tip rotation', tip_R, (3, 3))
        if R is None:
            return self._hold(out, why)
        if float(np.abs(R.T @ R - _EYE3).max()) > 1e-3 or _det3(R) < 0:
            return self._hold(out, 'tip rotation is not a rotation matrix')
        tgt, why = _finite('target', target, (3,))
        if tgt is None:
            return self._hold(out, why)
        if not (isinstance(dt, (int, float)) and math.isfinite(dt) and dt > 0):
            return self._hold(out, f'non-finite input: dt = {dt!r} (must be > 0)')
        gap = self._track_gap(model, p, R)
        if gap:
            return self.no_tip(dt, gap)
        self.tip_lost = 0.0  # a tracked tip: the tracking is back
        if self.start_axis is None:
            R_b = getattr(model, 'R_base', None)
            if R_b is not None and np.isfinite(R_b).all():
                self.start_axis = np.asarray(R_b, float)[:, 2].copy()
        try:
            ins, roll = self._measure_motion(model)
            self.roll_total += roll
            d_m = float(model.mean_displacement())
            depth = float(model.inserted)
            k_nat = self.natural_curvature(model)
        except Exception as e:  # noqa: BLE001 - a model failure stops the robot, never the node
            return self._hold(out, f'model error: {type(e).__name__}: {e}')
        p_tar = R.T @ (tgt - p)
        v_d = desired_velocity(p_tar, cfg.speed)
        sigma = bevel_error(v_d)
        moving = bool(v_d.any())
        theta_d = steer_angle(v_d) if moving else 0.0
        out.sigma, out.theta_d, out.d_m, out.depth = sigma, theta_d, d_m, depth
        out.lateral_error = float(math.hypot(p_tar[0], p_tar[1]))
        if self.lateral_ref is None:  # the swing bound's reference: the run's first step
            self.lateral_ref = out.lateral_error
        out.target_tip = p_tar
        out.k_nat = k_nat
        out.theta_dc = k_nat * cfg.l_dc
        if not (math.isfinite(d_m) and math.isfinite(depth) and math.isfinite(k_nat)):
            return self._hold(out, 'model error: non-finite d_m, depth or K_nat')
        # ---- progress of the duty cycle in progress (measured base motion)
        c = self.cycle
        if c is not None:
            if c.phase == 'dc_rotate':
                c.turned += abs(roll) if roll * c.angle > 0 else 0.0
            else:
                c.inserted += max(ins, 0.0)
        # ---- stop conditions
        if self.done:
            return self._finish(out, self.done_reason)
        if p_tar[2] <= 0.0:
            return self._finish(out, 'target plane passed: the tip is past the target plane')
        if depth >= cfg.max_depth:
            return self._finish(out, f'maximum depth {cfg.max_depth * 1e3:.1f} mm reached')
        if not moving:
            return self._hold(out, 'zero desired velocity')
        if depth < cfg.pre_insert:
            # the paper's protocol (IV-C): a few mm inserted straight before steering
            # (tip, fused) turn the bevel towards the target meanwhile (eq. 15): a roll
            # about the needle's own axis, which moves no tissue, so the straight part
            # curves towards the target instead of wherever the bevel started
            self.cycle = None
            w = sliding_mode(sigma, cfg.omega_z_max) if STRATEGY_MASK[cfg.strategy][5] else 0.0
            out.twist = np.array([0.0, 0.0, cfg.insertion_speed, 0.0, 0.0, w])
            out.phase = 'pre_insert'
            return self._limited(out)
        # ---- the strategies
        strategy = cfg.strategy
        mask = STRATEGY_MASK[strategy]
        J = grad = None
        if strategy in ('base', 'fused'):
            try:
                J, grad = self._jacobian(model)
                J = np.asarray(J, float)
                grad = np.asarray(grad, float)
            except Exception as e:  # noqa: BLE001
                return self._hold(out, f'model error: {type(e).__name__}: {e}')
            if not (np.isfinite(J).all() and np.isfinite(grad).all()):
                return self._hold(out, 'jacobian not finite')
            s = np.linalg.svd(J, compute_uv=False)
            out.cond = float(s[0] / s[-1]) if s[-1] > 0 else math.inf
            if not out.cond <= cfg.cond_max:
                return self._hold(
                    out,
                    f'jacobian near singular: condition number {out.cond:.3g} > cond_max {cfg.cond_max:g}',
                )
            if J[2, 2] < cfg.min_axial_gain:
                return self._hold(
                    out,
                    f'jacobian near singular: insertion advances the tip by '
                    f'{J[2, 2]:.3g} < min_axial_gain {cfg.min_axial_gain:g}',
                )
            if strategy == 'fused' and J[5, 5] < cfg.min_axial_gain:
                return self._hold(
                    out,
                    f'jacobian near singular: base roll turns the tip by '
                    f'{J[5, 5]:.3g} < min_axial_gain {cfg.min_axial_gain:g}',
                )
        if strategy == 'none':
            twist = np.array([0, 0, cfg.insertion_speed, 0, 0, 0], float)
            phase = 'insert'
            self.cycle = None
        elif strategy == 'base':
            h = task_hierarchy(J, grad, d_m, v_d, None, cfg.lambda_dm, cfg, mask)
            twist, phase = h.twist, 'steer'
        else:
            twist, phase = self._tip_or_fused(
                strategy, J, grad, d_m, v_d, sigma, theta_d, k_nat, dt, mask, out
            )
        twist = np.asarray(twist, float) * mask
        if J is not None:
            # the tissue-safety bounds, constraints of the law (admissible_twist)
            st = safety_state(model, grad, self.surface_crossing)
            st.lateral, st.lateral_ref = out.lateral_error, self.lateral_ref
            st.lateral_rate = lateral_rate(p_tar, J)
            if self.start_axis is not None:
                st.tilt, st.tilt_rate = tilt_rate(model.R_base, self.start_axis)
            if phase == 'steer':  # eq. 17 steering always advances the tip (a duty cycle's turn need not)
                st.axial_rate = J[2]
            out.surface_stretch, out.surface_measured = st.surface_stretch, st.surface_measured
            G, h, names = safety_constraints(st, cfg)
            adm = admissible_twist(twist, J, G, h, names, cfg, mask)
            if not adm.ok:
                return self._unsafe(out, dt, ', '.join(adm.active), st)
            twist = adm.twist * mask
            out.constrained = ', '.join(adm.active)
        self.unsafe = 0.0
        out.twist = twist
        out.phase = phase
        if self.cycle is not None:
            out.dc = self.cycle.dc
        return self._limited(out)

    def _unsafe(self, out: ControlOutput, dt: float, which: str, st: SafetyState) -> ControlOutput:
        """A step with no admissible base motion: a hold; after ``safety_timeout`` of them
        in a row the run ends (latched ``done``, reason ``safety bound: ...``)."""
        cfg = self.config
        self._base = None
        self.unsafe += float(dt)
        what = (
            f'no admissible motion under the tissue-safety bounds ({which}): surface stretch '
            f'{st.surface_stretch * 1e3:.2f} mm (max {cfg.max_surface_stretch * 1e3:g}), d_m '
            f'{st.d_m * 1e3:.2f} mm (max {cfg.max_d_m * 1e3:g})'
        )
        if self.unsafe >= cfg.safety_timeout - 1e-9:
            return self._finish(
                out,
                f'safety bound: {what}, for {self.unsafe:.2f} s (safety_timeout {cfg.safety_timeout:g} s)',
            )
        return self._hold(out, f'safety hold: {what}')

    def _limited(self, out: ControlOutput) -> ControlOutput:
        """The safety checks on a step's twist: a hold if it is not finite or over a limit."""
        cfg = self.config
        if not np.isfinite(out.twist).all():
            return self._hold(out, 'twist not finite')
        v, w = out.twist[:3], out.twist[3:]
        vn = math.sqrt(float(v @ v))  # = np.linalg.norm, without its checks
        wn = math.sqrt(float(w @ w))
        if vn > cfg.max_linear:
            return self._hold(
                out,
                f'twist above limit: |v| = {vn * 1e3:.3g} mm/s > max_linear {cfg.max_linear * 1e3:g} mm/s',
            )
        if wn > cfg.max_angular:
            return self._hold(
                out, f'twist above limit: |w| = {wn:.3g} rad/s > max_angular {cfg.max_angular:g} rad/s'
            )
        self.last = out
        return out

    def _tip_or_fused(self, strategy, J, grad, d_m, v_d, sigma, theta_d, k_nat, dt, mask, out):
        cfg = self.config
        theta_dc = k_nat * cfg.l_dc
        c = self.cycle
        if strategy == 'fused':
            if c is not None and theta_d > cfg.dc_exit_factor * theta_dc:
                c = self.cycle = None  # target moved off-axis: back to eq. 17
            if c is not None and c.finished:
                c = self.cycle = None
            if c is None and theta_d < theta_dc:
                c = self.cycle = self._new_cycle(sigma, theta_d, k_nat)
            if c is None:
                h = task_hierarchy(
                    J, grad, d_m, v_d, sliding_mode(sigma, cfg.omega_z_max), cfg.lambda_dm, cfg, mask
                )
                return h.twist, 'steer'
            v, w, phase = self._cycle_command(c, dt)
            return insertion_twist(J, v, w, cfg), phase
        # tip: always duty cycling (DC = 0 when theta_d >= theta_DC: orient, then insert)
        if c is not None and c.finished:
            c = self.cycle = None
        if c is None:
            c = self.cycle = self._new_cycle(sigma, theta_d, k_nat)
        v, w, phase = self._cycle_command(c, dt)
        return np.array([0, 0, v, 0, 0, w], float), phase


WRIST_MARGIN = math.radians(60.0)  # the steer roll towards a J6 limit unwinds within this
WRIST_TURN_MARGIN = math.radians(90.0)  # a duty-cycle turn may not end closer than this
WRIST_UNWIND_DONE = math.radians(5.0)  # |sigma| that ends a steer-phase unwind
WRIST_UNWIND_WRONG = math.radians(10.0)  # J6 this far against an unwind's sense reverses it


def wrist_guard(ctrl, wrist, q_min, q_max, margin=WRIST_MARGIN, turn_margin=WRIST_TURN_MARGIN):
    """Keep the controller's duty-cycle turns within the wrist's range: ``wrist()`` gives
    the roll joint's angle now (rad; None: not known yet, the controller's own rule is
    kept), ``q_min``/``q_max`` its limits. Used by the in-process loop (the driver's J6)
    and the controller node (J6 from /joint_states).

    ``HybridController._new_cycle`` turns by ``2 pi k - sigma``, the sense chosen by
    ``round(|roll_total + angle| / pi)`` with its accumulated roll ``roll_total`` started at
    zero. Two faults, measured here: (1) the wrist starts at J6 = the start roll, not 0;
    (2) the rounding ties any end in [1.5 pi, 2.5 pi], and the tie goes to the shorter
    turn: from J6 = -90 deg with sigma = -10 deg it turned -350 deg towards -440 deg, the
    arm stopped on J6's -360 deg limit, the rotation phase never ended (4 of 12 paper
    runs stuck). Here, with ``wrist()`` the driver's J6 now, a full turn (DC > 0) goes
    the sense that ends nearer J6 = 0 (the two end with the same bevel orientation,
    2 pi apart). If even that one ends within ``turn_margin`` of a limit (J6 near the
    bevel's target angle mod 2 pi: a full turn from J6 = 0 ends on +-360 deg), the cycle is run
    at DC = 0 instead: the bevel-only turn, then ``l_dc`` inserted with the bevel towards
    the target, the controller's own cycle for theta_d >= theta_DC (the path curves
    towards the target: K_nat l_dc^2 / 2 = 0.05 mm over the cycle). A bevel-only turn
    takes the shortest of -sigma, +-2 pi - sigma that ends at least ``turn_margin`` inside
    the range (else the one ending farthest inside). The cycle's speeds are recomputed as
    the controller does. Replacements are counted in ``ctrl.wrist_flips``. The steer
    phase's roll (eq. 15, the short way to sigma = 0) is guarded too: within ``margin``
    of a limit a roll towards it becomes a turn the long way round, in place (phase
    ``wrist_unwind``, counted in ``ctrl.wrist_unwinds``), until sigma is back within
    5 deg after at least half a turn. ``turn_margin`` > ``margin`` is a hysteresis: a turn
    that ended just outside ``margin`` left the steer roll that follows (eq. 15, a few
    degrees) to decide on an unwind; in the short scene off axis a turn ended 76 deg from
    +360 deg and the steer roll took J6 to 62 deg from it, so a graph run's few degrees of
    delay unwound where the in-process run did not."""
    orig = ctrl._new_cycle
    ctrl.wrist_flips = 0

    def room(end):
        return min(end - q_min, q_max - end)

    def new_cycle(sigma, theta_d, k_nat):
        c = orig(sigma, theta_d, k_nat)
        q6 = wrist()
        if q6 is None:
            return c
        base = c.angle - TWO_PI * round(c.angle / TWO_PI)  # -sigma, in (-pi, pi]
        dc = c.dc
        if dc > 0.0:
            alt = min((base + TWO_PI, base - TWO_PI), key=lambda a: abs(q6 + a))
            if room(q6 + alt) < turn_margin:
                dc = 0.0
        if dc <= 0.0:
            cands = (base, base + TWO_PI, base - TWO_PI)
            ok = [a for a in cands if room(q6 + a) >= turn_margin]
            alt = min(ok, key=abs) if ok else max(cands, key=lambda a: room(q6 + a))
        if abs(alt - c.angle) < 1e-9 and dc == c.dc:
            return c
        cfg = ctrl.config
        w = cfg.rotation_speed
        duration = abs(alt) / w
        v_rot = dc * cfg.l_dc / duration if duration > 0 else 0.0
        if v_rot > cfg.insertion_speed:
            w *= cfg.insertion_speed / v_rot
            v_rot = cfg.insertion_speed
        ctrl.wrist_flips += 1
        return type(c)(dc=dc, angle=alt, rot_speed=w, rot_ins_speed=v_rot, ins_length=(1.0 - dc) * cfg.l_dc)

    ctrl._new_cycle = new_cycle

    # the steer phase's roll (eq. 15, the short way to sigma = 0): in `make cell`
    # (paper_shifted through the graph) with J6 near -360 deg, the short way
    # pushed it onto the limit, the driver held the whole twist and the insertion stopped
    # 5 mm before the target. Within ``margin`` of a limit, a roll towards it is replaced
    # by the long way round: the base turns the other sense about the needle axis, not
    # inserting (the path does not change while the bevel turns), until the bevel is
    # back at sigma ~ 0 having turned at least half a turn; then steering resumes.
    orig_step = ctrl.step
    unwind = {'sense': 0.0, 'q0': 0.0, 'away': 0.0}
    ctrl.wrist_unwinds = 0
    ctrl.wrist_unwind_reversals = 0

    def step(model, tip_p, tip_R, target, dt):
        out = orig_step(model, tip_p, tip_R, target, dt)
        q6 = wrist()
        if q6 is None or out.phase != 'steer':
            unwind['sense'] = 0.0  # hold, done, a duty cycle: theirs
            return out
        w = float(out.twist[5])
        if not unwind['sense']:
            towards_min = q6 - q_min < q_max - q6
            pushes = w < 0.0 if towards_min else w > 0.0
            if not (pushes and room(q6) < margin):
                return out
            unwind['sense'], unwind['q0'] = (1.0 if w < 0.0 else -1.0), q6
            unwind['away'] = 1.0 if towards_min else -1.0  # J6's way out, off the near limit
            ctrl.wrist_unwinds += 1
        elif abs(q6 - unwind['q0']) >= math.pi and abs(out.sigma) < WRIST_UNWIND_DONE:
            unwind['sense'] = 0.0
            return out
        elif (q6 - unwind['q0']) * unwind['away'] < -WRIST_UNWIND_WRONG:
            # J6 moves towards the near limit, not off it (the base roll turns J6 the other
            # way than assumed: a wrist mounted the other way, a reading from before a
            # turn): roll the other way from here, never on into the limit
            unwind['sense'], unwind['q0'] = -unwind['sense'], q6
            ctrl.wrist_unwind_reversals += 1
        speed = ctrl.config.omega_z_max or ctrl.config.rotation_speed
        out.twist = np.array([0.0, 0.0, 0.0, 0.0, 0.0, unwind['sense'] * speed])
        out.phase = 'wrist_unwind'
        # the J6 of the unwind's start: one reason for the whole unwind (logged once)
        out.reason = (
            f'J6 at {math.degrees(unwind["q0"]):.0f} deg, near its limit: the bevel '
            f'turns the long way round to sigma = 0, not inserting'
        )
        return out

    ctrl.step = step
