"""Simulated Adept Viper S650 executing needle-base twists (no rclpy).

The robot state is the joint vector ``q`` (rad, (6,)). A command is a needle-base twist
``[v, w]`` (m/s, rad/s, needle-base axes, see ``kinematics``) with a frame id and a
stamp; :meth:`SimulatedViper.step` integrates ``q += q_dot dt`` with ``q_dot`` recomputed
from the last accepted twist at the current ``q`` (the twist is in the moving
needle-base frame, as the real robot's MotionBlox interprets a tool-frame speed).
Times (``now``, ``stamp``) are seconds on one clock (ROS time in the node).

Safety behaviour, all numbers from the robot config:

* **watchdog**: a command whose stamp is older than ``command.timeout`` stops the robot;
* **rejection**: a non-finite twist, a frame other than ``command.frame_id``, a stamp
  later than ``now + command.future_tolerance`` or already older than the timeout, or
  a magnitude ``|v| > command.reject_linear`` / ``|w| > command.reject_angular`` (far
  above the saturation, most likely a unit bug) is rejected with a reason; the robot
  then holds (zero velocity) until the next valid command;
* **disabled** (the start state unless ``driver.start_enabled``): commands are
  checked, then ignored; :meth:`stop` disables and halts, :meth:`enable` re-enables
  (a fresh command is needed to move).
"""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass

import numpy as np

from .kinematics import (
    N_JOINTS,
    RobotConfig,
    Status,
    VelocityResult,
    base_twist_to_joint_velocity,
    forward_kinematics,
    integrate,
)

#: the longest stall of the driver process whose controller cycles are caught up (s):
#: this machine stalls up to ~130 ms (a 50 ms cap lost 2.5 % of the 100 Hz cycles); a
#: longer gap is one long step (the command watchdog covers it)
MAX_CATCH_UP_S = 0.25


class Level(enum.IntEnum):
    """Diagnostic level (same values as diagnostic_msgs/DiagnosticStatus)."""

    OK = 0
    WARN = 1
    ERROR = 2


@dataclass(frozen=True)
class DriverState:
    """What the driver reports: ``level`` and one-line ``message`` for diagnostics,
    ``status`` (a kinematics Status value, or ``idle``, ``disabled``, ``rejected``),
    ``enabled`` and ``command_age`` (s since the last accepted command's stamp, inf if
    none)."""

    level: Level
    message: str
    status: str
    enabled: bool
    command_age: float


_LEVEL_OF_STATUS = {
    Status.OK: Level.OK,
    Status.SATURATED: Level.OK,
    Status.SINGULAR_SLOWDOWN: Level.WARN,
    Status.SINGULAR_STOP: Level.WARN,
    Status.JOINT_LIMIT: Level.WARN,
}


class SimulatedViper:
    """The simulated arm: joint state, enable flag, last accepted command, watchdog.

    ``q0``: initial joints (rad, (6,), within the limits); default the config's rest pose.
    """

    def __init__(self, cfg: RobotConfig, q0: np.ndarray | None = None):
        self.cfg = cfg
        q = np.array(cfg.driver.rest_pose if q0 is None else q0, dtype=float).reshape(-1)
        if q.shape != (N_JOINTS,) or not np.all(np.isfinite(q)):
            raise ValueError(f'q0 must be {N_JOINTS} finite joint angles (rad)')
        lo, hi = cfg.joints.q_min, cfg.joints.q_max
        if np.any(q < lo) or np.any(q > hi):
            i = int(np.flatnonzero((q < lo) | (q > hi))[0])
            raise ValueError(
                f'q0[{i}] = {math.degrees(q[i]):.2f} deg is outside the limits '
                f'[{math.degrees(lo[i]):g}, {math.degrees(hi[i]):g}] deg'
            )
        self.q = q
        self.q_dot = np.zeros(N_JOINTS)
        self.enabled = bool(cfg.driver.start_enabled)
        self.command_timeout = cfg.command.timeout
        self._twist: np.ndarray | None = None  # last accepted twist (6,)
        self._stamp = -math.inf  # its stamp (s)
        self._rejection: str | None = None  # reason of the last rejection, until a good command
        self._ignored = False  # a valid command arrived while disabled
        self._result: VelocityResult | None = None  # last conversion while moving
        self._now = -math.inf

    # ------------------------------------------------------------------ commands

    def check_command(self, twist6, frame_id: str, stamp: float, now: float) -> str | None:
        """The reason a command would be rejected, or None if it is valid."""
        c = self.cfg.command
        t = np.asarray(twist6, dtype=float).reshape(-1)
        if t.shape != (6,):
            return f'twist must have 6 components [vx vy vz wx wy wz], got {t.size}'
        if not np.all(np.isfinite(t)):
            return f'non-finite twist component(s) {t.tolist()}'
        if frame_id != c.frame_id:
            return f"frame_id '{frame_id}' is not '{c.frame_id}' (twists must be in needle-base axes)"
        if not math.isfinite(stamp):
            return 'non-finite stamp'
        if stamp > now + c.future_tolerance:
            return (
                f'stamp {stamp - now:.3f} s in the future '
                f'(tolerance {c.future_tolerance:g} s; clocks out of sync?)'
            )
        if now - stamp > self.command_timeout:
            hint = ' (header.stamp unset?)' if stamp == 0.0 else ''
            return f'stale: stamp {now - stamp:.3f} s old, timeout {self.command_timeout:g} s{hint}'
        nv, nw = float(np.linalg.norm(t[:3])), float(np.linalg.norm(t[3:]))
        if nv > c.reject_linear:
            return f'|v| = {nv:.3g} m/s out of range (reject above {c.reject_linear:g} m/s; units?)'
        if nw > c.reject_angular:
            return f'|w| = {nw:.3g} rad/s out of range (reject above {c.reject_angular:g} rad/s; units?)'
        return None

    def command(self, twist6, frame_id: str, stamp: float, now: float) -> str | None:
        """Offer a twist command. Returns None when accepted, else the reason it was
        not (invalid: the robot holds with zero velocity until the next valid command;
        or ``'disabled'``: valid but ignored)."""
        self._now = max(self._now, now)
        reason = self.check_command(twist6, frame_id, stamp, now)
        if reason is not None:
            self._hold()
            self._rejection = reason
            return reason
        self._rejection = None
        if not self.enabled:
            self._hold()
            self._ignored = True
            return 'disabled'
        self._ignored = False
        self._twist = np.asarray(twist6, dtype=float).reshape(6).copy()
        self._stamp = float(stamp)
        return None

    def stop(self) -> None:
        """Halt now and disable: later commands are ignored until :meth:`enable`."""
        self.enabled = False
        self._hold()

    def enable(self) -> None:
        """Accept commands again (the robot moves on the next valid command)."""
        self.enabled = True
        self._hold()
        self._rejection = None
        self._ignored = False

    def _hold(self) -> None:
        self._twist = None
        self._stamp = -math.inf
        self._result = None
        self.q_dot = np.zeros(N_JOINTS)

    # ------------------------------------------------------------------ time

    def command_age(self, now: float) -> float:
        """Seconds since the last accepted command's stamp (inf if none is active)."""
        return now - self._stamp if self._twist is not None else math.inf

    def step(self, dt: float, now: float) -> np.ndarray:
        """Advance by ``dt`` s at time ``now``: stop if the command is older than the
        timeout (watchdog), else integrate the joint velocity of the last command,
        stopping a joint exactly at its limit. Returns the joint velocity used (rad/s)."""
        if not (dt >= 0.0 and math.isfinite(dt)):
            raise ValueError(f'dt = {dt!r} must be a finite number >= 0 s')
        self._now = max(self._now, now)
        if self._twist is not None and now - self._stamp > self.command_timeout:
            self._hold()  # watchdog
        if not self.enabled or self._twist is None:
            self.q_dot = np.zeros(N_JOINTS)
            return self.q_dot
        self._result = base_twist_to_joint_velocity(self.cfg, self.q, self._twist)
        self.q, _ = integrate(self.cfg, self.q, self._result.q_dot, dt)
        self.q_dot = self._result.q_dot
        return self.q_dot

    # ------------------------------------------------------------------ outputs

    @property
    def last_result(self) -> VelocityResult | None:
        """The twist conversion of the last moving step (None when holding)."""
        return self._result

    def needle_base_pose(self) -> np.ndarray:
        """World pose (4x4) of the needle base."""
        return forward_kinematics(self.cfg, self.q).needle_base

    def state(self, now: float | None = None) -> DriverState:
        """Level, message and status for diagnostics at time ``now`` (default: the
        latest time seen)."""
        now = self._now if now is None else now
        age = self.command_age(now)
        if self._rejection is not None:
            return DriverState(
                Level.ERROR, 'command rejected, holding: ' + self._rejection, 'rejected', self.enabled, age
            )
        if not self.enabled:
            if self._ignored:
                return DriverState(
                    Level.WARN, 'disabled: command ignored (call ~/enable)', 'disabled', False, age
                )
            return DriverState(Level.OK, 'disabled', 'disabled', False, age)
        if self._twist is None:
            return DriverState(
                Level.OK, f'idle: no command within {self.command_timeout:g} s', 'idle', True, age
            )
        if self._result is None:
            return DriverState(Level.OK, 'command accepted', Status.OK.value, True, age)
        r = self._result
        return DriverState(_LEVEL_OF_STATUS[r.status], r.detail, r.status.value, True, age)
