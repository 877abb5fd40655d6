"""Adept Viper S650 kinematics on plain numpy arrays (no rclpy).

Conventions
-----------
* Units: m, rad, s. Joint vectors ``q``, ``q_dot`` have shape (6,).
* Frames: ``world`` is the robot base (ViSP F_f). Poses are 4x4 homogeneous matrices
  ``T`` whose rotation columns are the frame's x, y, z axes in world.
* Classic DH (ViSP ``vpViper``): ``T_i = Rz(q_i + offset_i) Tz(d_i) Tx(a_i) Rx(alpha_i)``;
  the flange is ``T_6 Tz(flange_d)``, the needle base is ``flange @ tool``.
* A twist is ``[v, w]`` (6,), linear first. A *needle-base twist* is the velocity of the
  needle-base point and the angular velocity, both expressed in needle-base axes; the
  pose then moves as ``p += R v dt``, ``R = R exp([w] dt)`` (as in ``needle_model``).
* The geometric Jacobian ``J`` (6x6) maps ``q_dot`` to ``[v; w]`` of the needle-base
  point in world axes.

Everything numeric comes from the robot config (``config/viper_s650.yaml``), loaded and
validated by :func:`load_config`.
"""

from __future__ import annotations

import dataclasses
import enum
import math
import os
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from needle_model.frames import exp_so3, log_so3, skew  # noqa: F401  (re-exported)

N_JOINTS = 6


# --------------------------------------------------------------------------- errors


class ViperError(Exception):
    """Base class of the errors raised by viper_driver."""


class ConfigError(ViperError, ValueError):
    """A config key is missing, unknown, of the wrong type or out of its range.

    The message names the key (dotted path) and the allowed range.
    """

    def __init__(self, key: str, value: Any, allowed: str):
        self.key = key
        self.value = value
        self.allowed = allowed
        super().__init__(f'{key} = {value!r} is invalid: allowed {allowed}')


class UnreachableError(ViperError, RuntimeError):
    """Inverse kinematics found no joint vector within the limits reaching the pose."""


# --------------------------------------------------------------------------- config


@dataclass(frozen=True)
class DH:
    """Classic DH table (6 rows) and flange offset; lengths in m, angles in rad."""

    a: np.ndarray
    d: np.ndarray
    alpha: np.ndarray
    theta_offset: np.ndarray
    flange_d: float


@dataclass(frozen=True)
class Joints:
    names: tuple[str, ...]
    q_min: np.ndarray  # rad, (6,)
    q_max: np.ndarray  # rad, (6,)
    q_dot_max: np.ndarray  # rad/s, (6,), > 0


@dataclass(frozen=True)
class Motion:
    """Twist saturation, singularity scaling and DLS settings."""

    max_linear: float  # m/s
    max_angular: float  # rad/s
    slowdown_condition: float  # condition number where slowing starts
    stop_condition: float  # condition number of the hard stop (approaching)
    leaving_multiplier: float  # >= 1: hard stop when leaving = lower + m (stop - lower)
    probe_step: float  # rad
    damping_max: float  # DLS lambda at sigma_min = 0
    sigma_threshold: float  # DLS damping is 0 for sigma_min >= this


@dataclass(frozen=True)
class IKSettings:
    tolerance_position: float  # m
    tolerance_rotation: float  # rad
    max_iterations: int
    damping: float
    max_step: float  # rad


@dataclass(frozen=True)
class CommandSettings:
    frame_id: str
    timeout: float  # s
    future_tolerance: float  # s
    reject_linear: float  # m/s
    reject_angular: float  # rad/s


@dataclass(frozen=True)
class DriverSettings:
    rate: float  # Hz
    diagnostics_rate: float  # Hz
    start_enabled: bool
    world_frame: str
    rest_pose: np.ndarray  # rad, (6,)


@dataclass(frozen=True)
class StartSettings:
    insertion_point: np.ndarray  # m, (3,), world
    direction: np.ndarray  # unit (3,), world, into the tissue
    roll: float  # rad
    standoff: float  # m
    needle_length: float  # m


@dataclass(frozen=True)
class RobotConfig:
    dh: DH
    joints: Joints
    tool: np.ndarray  # 4x4 flange -> needle base
    motion: Motion
    ik: IKSettings
    command: CommandSettings
    driver: DriverSettings
    start: StartSettings
    source: str = field(default='<dict>', compare=False)


class _Section:
    """Reads one mapping of the YAML, with typed, range-checked getters."""

    def __init__(self, data: Any, path: str):
        if not isinstance(data, Mapping):
            raise ConfigError(path, data, 'a mapping')
        self.data = dict(data)
        self.path = path
        self.used: set[str] = set()

    def _key(self, name: str) -> str:
        return f'{self.path}.{name}' if self.path else name

    def _raw(self, name: str) -> Any:
        if name not in self.data:
            raise ConfigError(self._key(name), None, 'a value (the key is missing)')
        self.used.add(name)
        return self.data[name]

    def section(self, name: str) -> _Section:
        return _Section(self._raw(name), self._key(name))

    def number(self, name: str, lo: float, hi: float, *, lo_open=False, hi_open=False) -> float:
        v = self._raw(name)
        allowed = _range_text(lo, hi, lo_open, hi_open)
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
            raise ConfigError(self._key(name), v, 'a finite number in ' + allowed)
        if v < lo or v > hi or (lo_open and v == lo) or (hi_open and v == hi):
            raise ConfigError(self._key(name), v, allowed)
        return float(v)

    def integer(self, name: str, lo: int, hi: int) -> int:
        v = self._raw(name)
        if isinstance(v, bool) or not isinstance(v, int) or not lo <= v <= hi:
            raise ConfigError(self._key(name), v, f'an integer in [{lo}, {hi}]')
        return int(v)

    def vector(self, name: str, n: int, lo: float, hi: float, *, lo_open=False) -> np.ndarray:
        v = self._raw(name)
        allowed = f'a list of {n} finite numbers in {_range_text(lo, hi, lo_open, False)}'
        if not isinstance(v, (list, tuple)) or len(v) != n:
            raise ConfigError(self._key(name), v, allowed)
        for i, x in enumerate(v):
            if (
                isinstance(x, bool)
                or not isinstance(x, (int, float))
                or not math.isfinite(x)
                or x < lo
                or x > hi
                or (lo_open and x == lo)
            ):
                raise ConfigError(f'{self._key(name)}[{i}]', x, allowed)
        return np.array(v, dtype=float)

    def boolean(self, name: str) -> bool:
        v = self._raw(name)
        if not isinstance(v, bool):
            raise ConfigError(self._key(name), v, 'true or false')
        return v

    def string(self, name: str) -> str:
        v = self._raw(name)
        if not isinstance(v, str) or not v or not v.replace('_', 'a').replace('/', 'a').isalnum():
            raise ConfigError(self._key(name), v, 'a non-empty name of letters, digits, _ and /')
        return v

    def names(self, name: str, n: int) -> tuple[str, ...]:
        v = self._raw(name)
        if (
            not isinstance(v, (list, tuple))
            or len(v) != n
            or len(set(v)) != n
            or not all(isinstance(s, str) and s for s in v)
        ):
            raise ConfigError(self._key(name), v, f'a list of {n} distinct non-empty strings')
        return tuple(v)

    def finish(self) -> None:
        unknown = sorted(set(self.data) - self.used)
        if unknown:
            raise ConfigError(
                self._key(unknown[0]),
                self.data[unknown[0]],
                'no such key here (known: ' + ', '.join(sorted(self.used)) + ')',
            )


def _range_text(lo, hi, lo_open, hi_open) -> str:
    return f'{"(" if lo_open else "["}{lo:g}, {hi:g}{")" if hi_open else "]"}'


def config_from_dict(data: Mapping[str, Any], source: str = '<dict>') -> RobotConfig:
    """Validate a parsed robot config (the YAML's structure) into a :class:`RobotConfig`.

    Raises :class:`ConfigError` naming the first bad key and its allowed range.
    """
    root = _Section(data, '')

    s = root.section('dh')
    dh = DH(
        a=s.vector('a', N_JOINTS, -2.0, 2.0),
        d=s.vector('d', N_JOINTS, -2.0, 2.0),
        alpha=np.radians(s.vector('alpha_deg', N_JOINTS, -180.0, 180.0)),
        theta_offset=np.radians(s.vector('theta_offset_deg', N_JOINTS, -360.0, 360.0)),
        flange_d=s.number('flange_d', -1.0, 1.0),
    )
    s.finish()

    s = root.section('joints')
    names = s.names('names', N_JOINTS)
    q_min = s.vector('position_min_deg', N_JOINTS, -720.0, 720.0)
    q_max = s.vector('position_max_deg', N_JOINTS, -720.0, 720.0)
    for i in range(N_JOINTS):
        if q_max[i] <= q_min[i]:
            raise ConfigError(
                f'joints.position_max_deg[{i}]',
                float(q_max[i]),
                f'> joints.position_min_deg[{i}] = {q_min[i]:g}',
            )
    joints = Joints(
        names=names,
        q_min=np.radians(q_min),
        q_max=np.radians(q_max),
        q_dot_max=s.vector('velocity_max', N_JOINTS, 0.0, 50.0, lo_open=True),
    )
    s.finish()

    s = root.section('tool')
    tool = np.eye(4)
    tool[:3, 3] = s.vector('translation', 3, -1.0, 1.0)
    tool[:3, :3] = rot_xyz(np.radians(s.vector('rotation_xyz_deg', 3, -360.0, 360.0)))
    s.finish()

    sat = root.section('twist_saturation')
    sing = root.section('singularity')
    dls = root.section('dls')
    lower = sing.number('slowdown_condition', 1.0, 1e8, lo_open=True)
    upper = sing.number('stop_condition', 1.0, 1e8, lo_open=True)
    if upper <= lower:
        raise ConfigError(
            'singularity.stop_condition', upper, f'> singularity.slowdown_condition = {lower:g}'
        )
    motion = Motion(
        max_linear=sat.number('linear', 0.0, 10.0, lo_open=True),
        max_angular=sat.number('angular', 0.0, 50.0, lo_open=True),
        slowdown_condition=lower,
        stop_condition=upper,
        leaving_multiplier=sing.number('leaving_multiplier', 1.0, 100.0),
        probe_step=sing.number('probe_step', 0.0, 0.1, lo_open=True),
        damping_max=dls.number('damping_max', 0.0, 1.0),
        sigma_threshold=dls.number('sigma_threshold', 0.0, 10.0, lo_open=True),
    )
    for sec in (sat, sing, dls):
        sec.finish()

    s = root.section('ik')
    ik = IKSettings(
        tolerance_position=s.number('tolerance_position', 0.0, 1e-2, lo_open=True),
        tolerance_rotation=s.number('tolerance_rotation', 0.0, 1e-1, lo_open=True),
        max_iterations=s.integer('max_iterations', 1, 100000),
        damping=s.number('damping', 0.0, 1.0),
        max_step=s.number('max_step', 0.0, math.pi, lo_open=True),
    )
    s.finish()

    s = root.section('command')
    command = CommandSettings(
        frame_id=s.string('frame_id'),
        timeout=s.number('timeout', 0.0, 10.0, lo_open=True),
        future_tolerance=s.number('future_tolerance', 0.0, 10.0),
        reject_linear=s.number('reject_linear', 0.0, 100.0, lo_open=True),
        reject_angular=s.number('reject_angular', 0.0, 1000.0, lo_open=True),
    )
    s.finish()
    if command.reject_linear < motion.max_linear:
        raise ConfigError(
            'command.reject_linear',
            command.reject_linear,
            f'>= twist_saturation.linear = {motion.max_linear:g}',
        )
    if command.reject_angular < motion.max_angular:
        raise ConfigError(
            'command.reject_angular',
            command.reject_angular,
            f'>= twist_saturation.angular = {motion.max_angular:g}',
        )

    s = root.section('driver')
    rate = s.number('rate', 0.0, 1000.0, lo_open=True)
    driver = DriverSettings(
        rate=rate,
        diagnostics_rate=s.number('diagnostics_rate', 0.0, rate, lo_open=True),
        start_enabled=s.boolean('start_enabled'),
        world_frame=s.string('world_frame'),
        rest_pose=np.radians(s.vector('rest_pose_deg', N_JOINTS, -720.0, 720.0)),
    )
    s.finish()
    outside = np.flatnonzero((driver.rest_pose < joints.q_min) | (driver.rest_pose > joints.q_max))
    if outside.size:
        i = int(outside[0])
        raise ConfigError(
            f'driver.rest_pose_deg[{i}]',
            float(np.degrees(driver.rest_pose[i])),
            f'within the joint limits [{np.degrees(joints.q_min[i]):g}, {np.degrees(joints.q_max[i]):g}]',
        )

    s = root.section('start')
    start = validate_start(
        s.vector('insertion_point', 3, -5.0, 5.0),
        s.vector('direction', 3, -1e6, 1e6),
        s.number('roll', -2 * math.pi, 2 * math.pi),
        s.number('standoff', 0.0, 1.0),
        s.number('needle_length', 0.0, 1.0, lo_open=True),
    )
    s.finish()
    root.finish()
    return RobotConfig(
        dh=dh,
        joints=joints,
        tool=tool,
        motion=motion,
        ik=ik,
        command=command,
        driver=driver,
        start=start,
        source=source,
    )


START_KEYS = {f: 'start.' + f for f in ('insertion_point', 'direction', 'roll', 'standoff', 'needle_length')}


def validate_start(
    insertion_point, direction, roll, standoff, needle_length, keys: Mapping[str, str] = START_KEYS
) -> StartSettings:
    """Check a start-pose request (m, rad); errors name ``keys[field]``
    (default the config keys ``start.<field>``). The direction is normalised."""
    p = np.asarray(insertion_point, dtype=float).reshape(-1)
    d = np.asarray(direction, dtype=float).reshape(-1)
    if p.shape != (3,) or not np.all(np.isfinite(p)) or np.any(np.abs(p) > 5.0):
        raise ConfigError(keys['insertion_point'], p.tolist(), '3 finite numbers in [-5, 5] m')
    n = float(np.linalg.norm(d)) if d.shape == (3,) and np.all(np.isfinite(d)) else 0.0
    if n < 1e-9:
        raise ConfigError(keys['direction'], d.tolist(), '3 finite numbers, not all zero')
    for name, v, lo, hi in (
        ('roll', roll, -2 * math.pi, 2 * math.pi),
        ('standoff', standoff, 0.0, 1.0),
        ('needle_length', needle_length, 1e-6, 1.0),
    ):
        if (
            isinstance(v, bool)
            or not isinstance(v, (int, float))
            or not math.isfinite(v)
            or not lo <= v <= hi
        ):
            raise ConfigError(keys[name], v, f'[{lo:g}, {hi:g}]')
    return StartSettings(
        insertion_point=p,
        direction=d / n,
        roll=float(roll),
        standoff=float(standoff),
        needle_length=float(needle_length),
    )


def load_config(path: str | os.PathLike) -> RobotConfig:
    """Read and validate a robot config YAML file (see ``config/viper_s650.yaml``)."""
    import yaml

    try:
        with open(path, encoding='utf-8') as f:
            data = yaml.safe_load(f)
    except OSError as e:
        raise ConfigError('robot_config', str(path), f'a readable YAML file ({e.strerror})') from None
    except yaml.YAMLError as e:
        raise ConfigError('robot_config', str(path), f'valid YAML ({e})') from None
    return config_from_dict(data if data is not None else {}, source=str(path))


def with_overrides(cfg: RobotConfig, **sections: Mapping[str, Any]) -> RobotConfig:
    """A copy of ``cfg`` with fields of its sections replaced, e.g.
    ``with_overrides(cfg, command={'timeout': 0.2})`` (no re-validation)."""
    changes = {name: dataclasses.replace(getattr(cfg, name), **values) for name, values in sections.items()}
    return dataclasses.replace(cfg, **changes)


# --------------------------------------------------------------------------- rotations

# skew, exp_so3, log_so3: the cell's one implementation (needle_model.frames)


def rot_xyz(angles: Sequence[float]) -> np.ndarray:
    """``Rx(a) Ry(b) Rz(c)`` for XYZ Euler angles (rad), ViSP's eMc_ROT_XYZ convention."""
    a, b, c = angles
    return exp_so3([a, 0, 0]) @ exp_so3([0, b, 0]) @ exp_so3([0, 0, c])


def pose_error(T_target: np.ndarray, T: np.ndarray) -> np.ndarray:
    """``[p_t - p, log(R_t R^T)]`` (6,): the world-frame twist (over 1 s) from T to T_target."""
    return np.concatenate([T_target[:3, 3] - T[:3, 3], log_so3(T_target[:3, :3] @ T[:3, :3].T)])


# --------------------------------------------------------------------------- kinematics


def dh_transform(a: float, d: float, alpha: float, theta: float) -> np.ndarray:
    """Classic DH link transform ``Rz(theta) Tz(d) Tx(a) Rx(alpha)`` (4x4)."""
    ct, st, ca, sa = math.cos(theta), math.sin(theta), math.cos(alpha), math.sin(alpha)
    return np.array(
        [
            [ct, -st * ca, st * sa, a * ct],
            [st, ct * ca, -ct * sa, a * st],
            [0.0, sa, ca, d],
            [0.0, 0.0, 0.0, 1.0],
        ]
    )


@dataclass(frozen=True)
class FK:
    """Forward kinematics at one q.

    ``frames``: (7, 4, 4) world poses of DH frames 0 (base, identity) to 6 (wrist,
    ViSP F_w); joint i (1-based) turns about ``frames[i-1]``'s z axis.
    ``flange``, ``needle_base``: world poses (4x4).
    """

    frames: np.ndarray
    flange: np.ndarray
    needle_base: np.ndarray


def forward_kinematics(cfg: RobotConfig, q: np.ndarray) -> FK:
    """All joint frames, the flange and the needle base (= flange @ tool) at ``q`` (rad)."""
    q = np.asarray(q, dtype=float)
    dh = cfg.dh
    frames = np.empty((N_JOINTS + 1, 4, 4))
    frames[0] = np.eye(4)
    for i in range(N_JOINTS):
        frames[i + 1] = frames[i] @ dh_transform(dh.a[i], dh.d[i], dh.alpha[i], q[i] + dh.theta_offset[i])
    flange = frames[-1].copy()
    flange[:3, 3] += dh.flange_d * flange[:3, 2]
    return FK(frames=frames, flange=flange, needle_base=flange @ cfg.tool)


def needle_base_pose(cfg: RobotConfig, q: np.ndarray) -> np.ndarray:
    """World pose (4x4) of the needle base at ``q``."""
    return forward_kinematics(cfg, q).needle_base


def jacobian(cfg: RobotConfig, q: np.ndarray, fk: FK | None = None) -> np.ndarray:
    """Geometric Jacobian (6x6) of the needle-base point, world axes, rows ``[v; w]``.

    Column i: ``[z_{i-1} x (p - o_{i-1}); z_{i-1}]`` with joint axis z and origin o of DH
    frame i-1 and p the needle-base origin.
    """
    fk = fk or forward_kinematics(cfg, q)
    p = fk.needle_base[:3, 3]
    z = fk.frames[:N_JOINTS, :3, 2]  # (6, 3)
    o = fk.frames[:N_JOINTS, :3, 3]
    return np.vstack([np.cross(z, p - o).T, z.T])


def condition_number(J: np.ndarray) -> float:
    """sigma_max / sigma_min of J (inf when singular)."""
    s = np.linalg.svd(J, compute_uv=False)
    return float(s[0] / s[-1]) if s[-1] > 0.0 else math.inf


def dls_solve(J: np.ndarray, x: np.ndarray, damping_max: float, sigma_threshold: float) -> np.ndarray:
    """Damped least squares ``J^T (J J^T + lambda^2 I)^-1 x`` through the SVD, with
    ``lambda^2 = damping_max^2 (1 - (sigma_min/sigma_threshold)^2)`` when sigma_min is
    below the threshold, else 0 (plain inverse)."""
    U, s, Vt = np.linalg.svd(J)
    smin = s[-1]
    lam2 = damping_max**2 * (1.0 - (smin / sigma_threshold) ** 2) if smin < sigma_threshold else 0.0
    denom = s * s + lam2
    with np.errstate(divide='ignore', invalid='ignore'):
        gain = np.where(denom > 0.0, s / denom, 0.0)
    return Vt.T @ (gain * (U.T @ x))


# --------------------------------------------------------------------------- twist -> q_dot


class Status(str, enum.Enum):  # noqa: UP042  (StrEnum would change what str() of a status gives)
    """Outcome of a twist-to-joint-velocity conversion, most severe last."""

    OK = 'ok'
    SATURATED = 'saturated'
    SINGULAR_SLOWDOWN = 'singular-slowdown'
    SINGULAR_STOP = 'singular-stop'
    JOINT_LIMIT = 'joint-limit'


_SEVERITY = {s: i for i, s in enumerate(Status)}


@dataclass(frozen=True)
class VelocityResult:
    """Joint velocity (rad/s, (6,)) and how it was obtained.

    ``status``: the most severe condition met. ``joint``: the joint name at its limit
    (JOINT_LIMIT) else None. ``twist_scale``, ``joint_scale``, ``singularity_scale``:
    the uniform factors applied (1 = none). ``condition``: sigma_max/sigma_min of J.
    ``flags``: every condition met (subset of Status, without OK).
    """

    q_dot: np.ndarray
    status: Status
    joint: str | None = None
    twist_scale: float = 1.0
    joint_scale: float = 1.0
    singularity_scale: float = 1.0
    condition: float = 1.0
    flags: tuple[Status, ...] = ()

    @property
    def detail(self) -> str:
        """One line for logs and diagnostics."""
        if self.status is Status.JOINT_LIMIT:
            return f'joint-limit: {self.joint} at its limit, command pushes further'
        if self.status in (Status.SINGULAR_STOP, Status.SINGULAR_SLOWDOWN):
            return (
                f'{self.status.value}: condition number {self.condition:.1f}, '
                f'speed x{self.singularity_scale:.2f}'
            )
        if self.status is Status.SATURATED:
            return f'saturated: twist x{self.twist_scale:.2f}, joints x{self.joint_scale:.2f}'
        return 'ok'


def saturate_twist(twist: np.ndarray, max_linear: float, max_angular: float) -> tuple[np.ndarray, float]:
    """Scale the whole twist by ``min(max_linear/|v|, max_angular/|w|, 1)`` (direction kept).

    Returns the scaled twist and the factor.
    """
    twist = np.asarray(twist, dtype=float)
    nv, nw = float(np.linalg.norm(twist[:3])), float(np.linalg.norm(twist[3:]))
    s = 1.0
    if nv > max_linear:
        s = min(s, max_linear / nv)
    if nw > max_angular:
        s = min(s, max_angular / nw)
    return twist * s, s


def singularity_scale(kappa: float, lower: float, upper: float) -> float:
    """1 for kappa <= lower, linearly down to 0 at kappa = upper, 0 beyond."""
    if kappa <= lower:
        return 1.0
    if kappa >= upper:
        return 0.0
    return 1.0 - (kappa - lower) / (upper - lower)


def base_twist_to_joint_velocity(
    cfg: RobotConfig, q: np.ndarray, twist_in_needle_base_frame: np.ndarray
) -> VelocityResult:
    """Joint velocity (rad/s) executing a needle-base twist ``[v, w]`` (m/s, rad/s, in
    needle-base axes) at ``q``, as the simulated Viper does:

    1. twist saturation, uniform (``twist_saturation.linear/angular``), direction kept;
    2. DLS inverse of the world Jacobian (``dls``), after rotating the twist to world;
    3. singularity scaling by the condition number kappa of J: 1 up to
       ``slowdown_condition``, linearly to 0 at ``stop_condition`` when the motion
       increases kappa; when it decreases kappa (leaving), 0 is reached only at
       ``lower + leaving_multiplier (stop - lower)``, so the arm can back out;
    4. uniform scaling to the joint velocity limits (direction kept);
    5. a joint at (or past) a position limit whose velocity pushes further stops the
       whole arm (zero velocity, status JOINT_LIMIT naming the joint, like ViSP's
       simulator and the real robot's stop-on-joint); a command moving every such joint
       away from its limit is executed.
    """
    m = cfg.motion
    q = np.asarray(q, dtype=float)
    twist = np.asarray(twist_in_needle_base_frame, dtype=float).reshape(6)
    flags: list[Status] = []

    twist, s_twist = saturate_twist(twist, m.max_linear, m.max_angular)
    fk = forward_kinematics(cfg, q)
    R = fk.needle_base[:3, :3]
    x = np.concatenate([R @ twist[:3], R @ twist[3:]])
    J = jacobian(cfg, q, fk)
    kappa = condition_number(J)
    q_dot = dls_solve(J, x, m.damping_max, m.sigma_threshold)

    s_sing = 1.0
    if kappa > m.slowdown_condition and np.any(q_dot):
        probe = q + m.probe_step * q_dot / np.linalg.norm(q_dot)
        leaving = condition_number(jacobian(cfg, probe)) < kappa
        upper = (
            m.slowdown_condition + m.leaving_multiplier * (m.stop_condition - m.slowdown_condition)
            if leaving
            else m.stop_condition
        )
        s_sing = singularity_scale(kappa, m.slowdown_condition, upper)
        flags.append(Status.SINGULAR_STOP if s_sing == 0.0 else Status.SINGULAR_SLOWDOWN)
    q_dot = q_dot * s_sing

    ratio = np.abs(q_dot) / cfg.joints.q_dot_max
    s_joint = 1.0 / float(ratio.max()) if ratio.max() > 1.0 else 1.0
    q_dot = q_dot * s_joint
    if s_twist < 1.0 or s_joint < 1.0:
        flags.append(Status.SATURATED)

    blocked = np.flatnonzero(
        ((q >= cfg.joints.q_max) & (q_dot > 0.0)) | ((q <= cfg.joints.q_min) & (q_dot < 0.0))
    )
    joint = None
    if blocked.size:
        joint = cfg.joints.names[int(blocked[0])]
        flags.append(Status.JOINT_LIMIT)
        q_dot = np.zeros(N_JOINTS)

    status = max(flags, key=_SEVERITY.__getitem__) if flags else Status.OK
    return VelocityResult(
        q_dot=q_dot,
        status=status,
        joint=joint,
        twist_scale=s_twist,
        joint_scale=s_joint,
        singularity_scale=s_sing,
        condition=kappa,
        flags=tuple(sorted(set(flags), key=_SEVERITY.__getitem__)),
    )


def integrate(cfg: RobotConfig, q: np.ndarray, q_dot: np.ndarray, dt: float) -> tuple[np.ndarray, str | None]:
    """``q + q_dot dt``, shortened uniformly (direction kept) so that no joint passes a
    position limit; a joint reaching one is placed exactly on it.

    Returns the new q and the name of the joint that reached its limit (or None).
    """
    q = np.asarray(q, dtype=float)
    step = np.asarray(q_dot, dtype=float) * dt
    lo, hi = cfg.joints.q_min, cfg.joints.q_max
    frac, hit = 1.0, None
    for i in range(N_JOINTS):
        bound = hi[i] if step[i] > 0.0 else lo[i] if step[i] < 0.0 else None
        if bound is None:
            continue
        room = (bound - q[i]) / step[i]
        if room < frac:
            frac, hit = max(room, 0.0), i
    q_new = q + frac * step
    if hit is not None:
        q_new[hit] = hi[hit] if step[hit] > 0.0 else lo[hit]
    return q_new, (cfg.joints.names[hit] if hit is not None else None)


# --------------------------------------------------------------------------- IK, start pose


def solve_ik(cfg: RobotConfig, T_target: np.ndarray, q0: np.ndarray) -> np.ndarray:
    """Joint vector (rad) within the limits putting the needle base at ``T_target``
    (4x4, world), by damped Newton iterations from ``q0`` (the solution found is the
    one the iterations reach from there, usually the nearest).

    Raises :class:`UnreachableError` (with the remaining error) when the pose is not
    reached within ``ik.max_iterations``.
    """
    s = cfg.ik
    T_target = np.asarray(T_target, dtype=float)
    if T_target.shape != (4, 4) or not np.all(np.isfinite(T_target)):
        raise ValueError('T_target must be a finite 4x4 matrix')
    q = np.clip(np.asarray(q0, dtype=float).copy(), cfg.joints.q_min, cfg.joints.q_max)
    err = pose_error(T_target, needle_base_pose(cfg, q))
    for _ in range(s.max_iterations):
        if (
            np.linalg.norm(err[:3]) <= s.tolerance_position
            and np.linalg.norm(err[3:]) <= s.tolerance_rotation
        ):
            return q
        J = jacobian(cfg, q)
        dq = J.T @ np.linalg.solve(J @ J.T + s.damping**2 * np.eye(6), err)
        big = float(np.abs(dq).max())
        if big > s.max_step:
            dq *= s.max_step / big
        q = np.clip(q + dq, cfg.joints.q_min, cfg.joints.q_max)
        err = pose_error(T_target, needle_base_pose(cfg, q))
    if np.linalg.norm(err[:3]) <= s.tolerance_position and np.linalg.norm(err[3:]) <= s.tolerance_rotation:
        return q
    p = T_target[:3, 3]
    raise UnreachableError(
        f'needle-base pose at ({p[0]:.4f}, {p[1]:.4f}, {p[2]:.4f}) m is unreachable from '
        f'q0 = {np.round(np.degrees(q0), 1).tolist()} deg within the joint limits: after '
        f'{s.max_iterations} iterations the error is {np.linalg.norm(err[:3]) * 1e3:.3f} mm, '
        f'{math.degrees(np.linalg.norm(err[3:])):.3f} deg'
    )


def needle_frame(direction: np.ndarray, roll: float = 0.0) -> np.ndarray:
    """Rotation (3x3) whose z axis is ``direction`` (normalised) and rolled by ``roll``
    (rad, right-handed about z) from the reference x axis.

    Reference (roll = 0): x is the world -x axis projected on the plane normal to z
    (world -y if z is within 1e-6 of world x). For the vertical-down default this is
    the rest-pose orientation of the arm (x = -X, y = +Y, z = -Z), so roll 0 needs no
    wrist turn.
    """
    z = np.asarray(direction, dtype=float)
    z = z / np.linalg.norm(z)
    ref = np.array([-1.0, 0.0, 0.0])
    if np.linalg.norm(np.cross(ref, z)) < 1e-6:
        ref = np.array([0.0, -1.0, 0.0])
    x = ref - (ref @ z) * z
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    R0 = np.column_stack([x, y, z])
    return R0 @ exp_so3([0.0, 0.0, roll])


def start_pose(
    insertion_point: np.ndarray,
    direction: np.ndarray = (0.0, 0.0, -1.0),
    roll: float = 0.0,
    standoff: float = 0.002,
    needle_length: float = 0.126,
) -> np.ndarray:
    """Needle-base target pose (4x4, world) before an insertion.

    The needle axis (needle-base z) is along ``direction`` (into the tissue); the tip is
    ``standoff`` m before ``insertion_point`` along the axis, and the base is
    ``needle_length`` m behind the tip: ``p_base = p_ins - (standoff + needle_length) d``.
    ``roll`` (rad) turns the frame about the axis (see :func:`needle_frame`).
    """
    d = np.asarray(direction, dtype=float)
    d = d / np.linalg.norm(d)
    T = np.eye(4)
    T[:3, :3] = needle_frame(d, roll)
    tip = np.asarray(insertion_point, dtype=float) - standoff * d
    T[:3, 3] = tip - needle_length * d
    return T


def start_configuration(cfg: RobotConfig, start: StartSettings | None = None) -> np.ndarray:
    """Joints (rad) of the start pose ``start`` (default ``cfg.start``), solved by
    :func:`solve_ik` from the rest pose ``cfg.driver.rest_pose``."""
    s = cfg.start if start is None else start
    T = start_pose(s.insertion_point, s.direction, s.roll, s.standoff, s.needle_length)
    return solve_ik(cfg, T, cfg.driver.rest_pose)
