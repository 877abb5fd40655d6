"""ROS 2 node ``viper_driver``: the simulated Viper S650 on the graph (wiring only).

Subscribes ``/viper/cmd_twist`` (geometry_msgs/TwistStamped, frame ``needle_base``,
reliable depth 1). Publishes at ``rate``: ``/joint_states`` (joint_1..joint_6),
``/viper/needle_base_pose`` (PoseStamped in ``frame_id``, reliable depth 1), and
``/diagnostics`` (status ``viper_driver``) at the config's ``driver.diagnostics_rate``
and at once on every change of level or status. Services ``~/stop`` and ``~/enable``
(std_srvs/Trigger). The robot starts disabled (unless ``start_enabled``) at the IK
solution of the start pose, solved from the rest pose.

Operator commands: ``~/stop`` always works (any state, any number of times:
the robot halts and the driver disables). ``~/enable`` is refused, with the missing
names, while a node of ``required_nodes`` is not on the graph (start_cell passes the
cell's nodes). ``~/reset`` (simulation only, refused while enabled) puts the arm back at
the start pose, so a long run (scripts/soak.py) can insert again. ``~/stats``: published
counts (JSON). A rejected command holds the robot, logs (throttled) and publishes a
diagnostic at once when the reason changes, else at most every 0.1 s; a hold on the
command input (rejected, or none fresh: the watchdog) names its topic in the
diagnostic's message (``/viper/cmd_twist: command rejected, holding: stale: ...``) and
in its value ``input``.

Parameters (defaults from ``robot_config``; ranges in their descriptors):
``robot_config``, ``rate``, ``command_timeout`` (changeable at run time),
``start_enabled``, ``start_insertion_point``, ``start_direction``, ``start_roll``,
``start_standoff``, ``needle_length``, ``frame_id``, ``required_nodes`` (string array,
changeable at run time). A bad value, or a parameter this node does not declare, stops
the start with a message naming the parameter and its range (exit code 2).
"""

from __future__ import annotations

import math

import numpy as np
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from geometry_msgs.msg import PoseStamped, TwistStamped
from rcl_interfaces.msg import ParameterDescriptor, ParameterType, SetParametersResult
from rclpy.exceptions import InvalidParameterTypeException, InvalidParameterValueException
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.qos import QoSProfile, ReliabilityPolicy
from rclpy.time import Time
from sensor_msgs.msg import JointState
from std_srvs.srv import Trigger

from needle_model.common_node import (
    Deferred,
    NodeStats,
    declare,
    guarded,
    refuse_unknown_parameters,
    run_node,
)
from needle_model.cycles import CycleGrid
from needle_model.edge import CONFIG_ENV, checked_file, fill_pose, find_config
from needle_model.edge import SetupError as CommonSetupError

from .driver import MAX_CATCH_UP_S, Level, SimulatedViper
from .kinematics import (
    ConfigError,
    RobotConfig,
    UnreachableError,
    ViperError,
    load_config,
    start_configuration,
    validate_start,
    with_overrides,
)

NODE_NAME = 'viper_driver'
CONFIG_FILE = 'viper_s650.yaml'
LOG_THROTTLE_S = 1.0
REJECTION_DIAG_PERIOD_S = 0.1  # diagnostics on a flood of rejected commands: at most 10 Hz


class SetupError(ViperError):
    """The node cannot start: a parameter or the config is bad (message says which)."""


def default_config_path() -> str:
    """The robot config: see ``needle_model.edge.find_config`` ('' if none)."""
    return find_config(CONFIG_FILE)


#: the Python type ``common_node.declare`` declares each parameter type from
_AS_TYPE = {
    ParameterType.PARAMETER_BOOL: bool,
    ParameterType.PARAMETER_DOUBLE: float,
    ParameterType.PARAMETER_STRING: str,
    ParameterType.PARAMETER_DOUBLE_ARRAY: lambda v: [float(x) for x in v],
}


def _stamp_seconds(stamp) -> float:
    return stamp.sec + stamp.nanosec * 1e-9


class ViperDriverNode(Node):
    """The driver node. Raises :class:`SetupError` from the constructor on bad parameters."""

    def __init__(self, **node_kwargs):
        super().__init__(NODE_NAME, **node_kwargs)
        self.cfg, q0 = self._load_parameters()
        self.q0 = q0.copy()
        self.viper = SimulatedViper(self.cfg, q0)
        self.frame_id = self.get_parameter('frame_id').value
        self._joint_names = list(self.cfg.joints.names)
        self.required_nodes = self._declare_required_nodes()
        refuse_unknown_parameters(self)

        self.stats = NodeStats(self)
        reliable1 = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE)
        self.pub_joints = self.stats.publisher(JointState, '/joint_states', 10)
        self.pub_pose = self.stats.publisher(PoseStamped, '/viper/needle_base_pose', reliable1)
        self.pub_diag = self.stats.publisher(DiagnosticArray, '/diagnostics', 10)
        sub = self.create_subscription(
            TwistStamped,
            '/viper/cmd_twist',
            guarded(self, 'cmd_twist', self._on_twist, self._on_error),
            reliable1,
        )
        self.cmd_topic = sub.topic_name  # as resolved (remappings included)
        self.create_service(Trigger, '~/stop', self._on_stop)
        self.create_service(Trigger, '~/enable', self._on_enable)
        self.create_service(Trigger, '~/reset', self._on_reset)
        self.add_on_set_parameters_callback(self._on_set_parameters)

        self._last_step = self._now()
        self._cycles = CycleGrid.covering(1.0 / self.cfg.driver.rate, self._last_step, MAX_CATCH_UP_S)
        self._last_key = None  # (level, status) last published
        self._next_diag = -math.inf
        self._last_rejection = None  # (reason, time) of the last rejection diagnostic
        self.create_timer(
            1.0 / self.cfg.driver.rate, guarded(self, 'driver cycle', self._on_timer, self._on_error)
        )
        self.get_logger().info(
            f'simulated Viper S650 ready at q = {np.round(np.degrees(q0), 2).tolist()} deg, '
            f'{self.cfg.driver.rate:g} Hz, {"enabled" if self.viper.enabled else "disabled (call ~/enable)"}'
            f', config {self.cfg.source}'
        )
        # the first state and diagnostic once it spins: on the graph, it is running (a
        # signal then stops it cleanly, where one during the construction ends its start)
        first = Deferred(self, lambda: self._publish_state(self._last_step, force_diagnostics=True))
        first.trigger()

    # ------------------------------------------------------------------ parameters

    def _declare(self, name, default, description, ptype, rng=None, read_only=True):
        """``common_node.declare`` with the type named here, not taken from ``default``:
        a robot config's ``rate: 100`` would otherwise declare an integer parameter."""
        return declare(self, name, _AS_TYPE[ptype](default), description, rng, read_only)

    def _load_parameters(self) -> tuple[RobotConfig, np.ndarray]:
        path = self._declare(
            'robot_config',
            default_config_path(),
            f'robot config YAML (default: ${CONFIG_ENV}/{CONFIG_FILE} or '
            f'config/{CONFIG_FILE} above the package)',
            ParameterType.PARAMETER_STRING,
        )
        if not path:
            raise SetupError(
                f'parameter robot_config: no {CONFIG_FILE} found; set robot_config or {CONFIG_ENV}'
            )
        path = checked_file('robot_config', path)
        try:
            cfg = load_config(path)
        except ConfigError as e:
            raise SetupError(f'robot config {path}: {e}') from None
        D, S = ParameterType.PARAMETER_DOUBLE, cfg.start
        rate = self._declare(
            'rate', cfg.driver.rate, 'integration and publishing rate (Hz)', D, (1.0, 1000.0)
        )
        timeout = self._declare(
            'command_timeout',
            cfg.command.timeout,
            'watchdog: commands older than this stop the robot (s)',
            D,
            (1e-3, 10.0),
            read_only=False,
        )
        enabled = self._declare(
            'start_enabled',
            cfg.driver.start_enabled,
            'accept commands from the start (else call ~/enable)',
            ParameterType.PARAMETER_BOOL,
        )
        A = ParameterType.PARAMETER_DOUBLE_ARRAY
        point = self._declare(
            'start_insertion_point',
            S.insertion_point.tolist(),
            'insertion point, world frame (m) [3 values, each in [-5, 5]]',
            A,
        )
        direction = self._declare(
            'start_direction',
            S.direction.tolist(),
            'needle axis into the tissue, world frame (normalised) [3 values]',
            A,
        )
        roll = self._declare(
            'start_roll', S.roll, 'roll about the needle axis (rad)', D, (-2 * math.pi, 2 * math.pi)
        )
        standoff = self._declare(
            'start_standoff', S.standoff, 'tip distance before the insertion point (m)', D, (0.0, 1.0)
        )
        length = self._declare('needle_length', S.needle_length, 'needle base to tip (m)', D, (1e-6, 1.0))
        frame = self._declare(
            'frame_id', cfg.driver.world_frame, 'frame of the published pose', ParameterType.PARAMETER_STRING
        )
        if not frame:
            raise SetupError('parameter frame_id: empty; allowed a non-empty frame name')
        keys = {
            'insertion_point': 'start_insertion_point',
            'direction': 'start_direction',
            'roll': 'start_roll',
            'standoff': 'start_standoff',
            'needle_length': 'needle_length',
        }
        try:
            start = validate_start(point, direction, roll, standoff, length, keys)
        except ConfigError as e:
            raise SetupError(f'parameter {e}') from None
        cfg = with_overrides(
            cfg,
            command={'timeout': timeout},
            driver={
                'rate': rate,
                'start_enabled': enabled,
                'world_frame': frame,
                'diagnostics_rate': min(cfg.driver.diagnostics_rate, rate),
            },
            start={
                'insertion_point': start.insertion_point,
                'direction': start.direction,
                'roll': start.roll,
                'standoff': start.standoff,
                'needle_length': start.needle_length,
            },
        )
        try:
            q0 = start_configuration(cfg)
        except UnreachableError as e:
            raise SetupError(
                f'start pose unreachable (parameters start_insertion_point, '
                f'start_direction, start_roll, start_standoff, needle_length): {e}'
            ) from None
        return cfg, q0

    def _declare_required_nodes(self) -> list[str]:
        desc = ParameterDescriptor(
            name='required_nodes',
            type=ParameterType.PARAMETER_STRING_ARRAY,
            read_only=False,
            description='nodes that must be on the graph for ~/enable to succeed (names '
            'without namespace; default none)',
        )
        try:
            p = self.declare_parameter('required_nodes', Parameter.Type.STRING_ARRAY, desc)
        except (InvalidParameterValueException, InvalidParameterTypeException):
            given = getattr(self, '_parameter_overrides', {}).get('required_nodes')
            raise SetupError(
                f'parameter required_nodes = '
                f'{given.value if given is not None else "?"!r} is invalid: '
                'allowed a string array of node names'
            ) from None
        if p.type_ == Parameter.Type.NOT_SET:
            return []
        names = [str(n) for n in p.value]
        bad = [n for n in names if not n or not all(c.isalnum() or c == '_' for c in n.lstrip('/'))]
        if bad:
            raise SetupError(
                f'parameter required_nodes: {bad!r} are not node names: allowed letters, digits and _'
            )
        return [n.lstrip('/') for n in names]

    def _on_set_parameters(self, params) -> SetParametersResult:
        for p in params:
            if p.name == 'command_timeout':
                if p.type_ != p.Type.DOUBLE or not 1e-3 <= p.value <= 10.0:
                    return SetParametersResult(
                        successful=False, reason='command_timeout: allowed a double in [0.001, 10] s'
                    )
            if p.name == 'required_nodes' and p.type_ not in (p.Type.STRING_ARRAY, p.Type.NOT_SET):
                return SetParametersResult(successful=False, reason='required_nodes: allowed a string array')
        for p in params:
            if p.name == 'command_timeout':
                self.viper.command_timeout = float(p.value)
            if p.name == 'required_nodes':
                self.required_nodes = (
                    [] if p.type_ == p.Type.NOT_SET else [str(n).lstrip('/') for n in p.value]
                )
        return SetParametersResult(successful=True)

    def missing_nodes(self) -> list[str]:
        """Required nodes not on the graph now (discovery's view)."""
        present = {n for n, _ in self.get_node_names_and_namespaces()}
        return [n for n in self.required_nodes if n not in present]

    # ------------------------------------------------------------------ callbacks

    def _now(self) -> float:
        return self.get_clock().now().nanoseconds * 1e-9

    def _on_twist(self, msg: TwistStamped) -> None:
        now = self._now()
        lin, ang = msg.twist.linear, msg.twist.angular
        twist = (lin.x, lin.y, lin.z, ang.x, ang.y, ang.z)
        reason = self.viper.command(twist, msg.header.frame_id, _stamp_seconds(msg.header.stamp), now)
        if reason == 'disabled':
            self.get_logger().info(
                'command ignored: driver disabled (call ~/enable)', throttle_duration_sec=LOG_THROTTLE_S
            )
        elif reason is not None:
            self.stats.refused('cmd_twist')
            self.get_logger().warning(
                f'{self.cmd_topic}: command rejected, holding: {reason}', throttle_duration_sec=LOG_THROTTLE_S
            )
            last = self._last_rejection
            if last is None or last[0] != reason or now - last[1] >= REJECTION_DIAG_PERIOD_S:
                self._last_rejection = (reason, now)
                self._publish_diagnostics(now)

    def _on_error(self, what, exc) -> None:
        """A callback raised: halt and disable (call ~/enable again), and say so."""
        self.viper.stop()
        self._publish_diagnostics(self._now())

    def _on_timer(self) -> None:
        # each controller cycle this wake-up stands for (a late one catches up the cycles
        # the timer skipped: CycleGrid); measured step, capped at the timeout
        for t in self._cycles.due(self._now()):
            dt = min(max(t - self._last_step, 0.0), self.viper.command_timeout)
            self._last_step = t
            self.viper.step(dt, t)
            self._publish_state(t)

    def _on_stop(self, request, response):
        self.viper.stop()
        response.success, response.message = True, 'stopped and disabled'
        self.get_logger().info('stop: robot halted, driver disabled')
        self._publish_diagnostics(self._now())
        return response

    def _on_enable(self, request, response):
        missing = self.missing_nodes()
        if missing:
            response.success = False
            response.message = (
                f'enable refused: required node{"s" if len(missing) > 1 else ""} '
                f'{", ".join(missing)} not on the graph'
            )
            self.get_logger().warning(response.message)
            return response
        self.viper.enable()
        response.success, response.message = True, 'enabled: waiting for commands'
        self.get_logger().info('enabled')
        self._publish_diagnostics(self._now())
        return response

    def _on_reset(self, request, response):
        if self.viper.enabled:
            response.success, response.message = False, 'reset refused: enabled (call ~/stop first)'
            return response
        self.viper.q = self.q0.copy()
        self.viper.stop()
        response.success, response.message = True, 'reset: arm back at the start pose (simulation)'
        self.get_logger().info(response.message)
        self._publish_state(self._now(), force_diagnostics=True)
        return response

    # ------------------------------------------------------------------ output

    def _publish_state(self, now: float, force_diagnostics: bool = False) -> None:
        stamp = Time(nanoseconds=int(round(now * 1e9))).to_msg()
        # the pose first: the phantom, the model and the controller wait on it
        T = self.viper.needle_base_pose()
        pose = PoseStamped()
        pose.header.stamp = stamp
        pose.header.frame_id = self.frame_id
        fill_pose(pose.pose, T[:3, 3], T[:3, :3])
        self.pub_pose.publish(pose)

        js = JointState()
        js.header.stamp = stamp
        js.name = self._joint_names
        js.position = self.viper.q.tolist()
        js.velocity = self.viper.q_dot.tolist()
        self.pub_joints.publish(js)

        state = self.viper.state(now)
        key = (state.level, state.status)
        if force_diagnostics or key != self._last_key or now >= self._next_diag:
            if key != self._last_key and state.level is not Level.OK and state.status != 'rejected':
                self.get_logger().warning(state.message)
            self._publish_diagnostics(now)

    def _publish_diagnostics(self, now: float) -> None:
        state = self.viper.state(now)
        self._last_key = (state.level, state.status)
        self._next_diag = now + 1.0 / self.cfg.driver.diagnostics_rate
        result = self.viper.last_result
        # a hold on the command input says which input
        on_input = state.status in ('rejected', 'idle')
        message = f'{self.cmd_topic}: {state.message}' if on_input else state.message
        status = DiagnosticStatus(
            level=bytes([int(state.level)]),
            name=NODE_NAME,
            message=message,
            hardware_id='viper_s650_simulated',
        )
        age = state.command_age
        status.values = [
            KeyValue(key='enabled', value=str(state.enabled).lower()),
            KeyValue(key='status', value=state.status),
            KeyValue(key='input', value=self.cmd_topic if on_input else ''),
            KeyValue(key='last_command_age_s', value=f'{age:.3f}' if math.isfinite(age) else 'none'),
            KeyValue(
                key='condition_number', value=f'{result.condition:.1f}' if result is not None else 'n/a'
            ),
        ]
        msg = DiagnosticArray()
        msg.header.stamp = Time(nanoseconds=int(round(now * 1e9))).to_msg()
        msg.status = [status]
        self.pub_diag.publish(msg)

    def on_shutdown(self) -> None:
        """Halt and disable before the process ends."""
        self.viper.stop()
        self._publish_diagnostics(self._now())


def main(args=None) -> None:
    run_node(ViperDriverNode, NODE_NAME, args, setup_errors=(SetupError, CommonSetupError))


if __name__ == '__main__':
    main()
