"""Node-side helpers shared by every node of the cell (imports rclpy; cores never do).

* ``SetupError`` and ``declare``: typed, ranged, described parameters; a bad value stops
  the start with a message naming the parameter and the allowed range.
* QoS profiles of the topic contract (ARCHITECTURE.md): ``SENSOR``, ``RELIABLE1``,
  ``LATCHED``.
* Stamps, poses and diagnostics conversions at the edge.
* ``find_config`` (``$NEEDLE_CELL_CONFIG_DIR`` or ``config/`` above the package) and
  ``run_node`` (the main() idiom: init, spin, clean shutdown, exit code 2 on a bad start).
"""
from __future__ import annotations

import os
import pathlib
import sys

import numpy as np
import rclpy
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from rcl_interfaces.msg import FloatingPointRange, IntegerRange, ParameterDescriptor, ParameterType
from rclpy.exceptions import (InvalidParameterTypeException, InvalidParameterValueException,
                              ParameterUninitializedException)
from rclpy.executors import ExternalShutdownException
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy, qos_profile_sensor_data
from rclpy.time import Time

CONFIG_ENV = 'NEEDLE_CELL_CONFIG_DIR'

SENSOR = qos_profile_sensor_data
RELIABLE1 = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE)
LATCHED = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE,
                     durability=DurabilityPolicy.TRANSIENT_LOCAL)

OK, WARN, ERROR, STALE = 0, 1, 2, 3

TYPE_NAMES = {
    ParameterType.PARAMETER_BOOL: 'bool',
    ParameterType.PARAMETER_INTEGER: 'integer',
    ParameterType.PARAMETER_DOUBLE: 'double',
    ParameterType.PARAMETER_STRING: 'string',
    ParameterType.PARAMETER_DOUBLE_ARRAY: 'double array',
}
PTYPE = {bool: ParameterType.PARAMETER_BOOL, int: ParameterType.PARAMETER_INTEGER,
         float: ParameterType.PARAMETER_DOUBLE, str: ParameterType.PARAMETER_STRING,
         list: ParameterType.PARAMETER_DOUBLE_ARRAY}


class SetupError(RuntimeError):
    """The node cannot start: a parameter or a file is bad (the message says which)."""


def declare(node, name: str, default, description: str, rng=None, read_only: bool = True):
    """Declare a typed parameter (type from ``default``) with its range in the descriptor.

    A value of the wrong type, or outside ``rng`` = (lo, hi), raises SetupError naming
    the parameter, the given value and what is allowed.
    """
    ptype = PTYPE[type(default)]
    desc = ParameterDescriptor(name=name, type=ptype, description=description, read_only=read_only)
    if rng is not None:
        if ptype == ParameterType.PARAMETER_INTEGER:
            desc.integer_range = [IntegerRange(from_value=int(rng[0]), to_value=int(rng[1]), step=1)]
        else:
            desc.floating_point_range = [FloatingPointRange(from_value=float(rng[0]),
                                                            to_value=float(rng[1]), step=0.0)]
        desc.description = f'{description} [{rng[0]:g}, {rng[1]:g}]'
    try:
        value = node.declare_parameter(name, default, desc).value
    except (InvalidParameterValueException, InvalidParameterTypeException,
            ParameterUninitializedException):
        allowed = f'a {TYPE_NAMES.get(ptype, "value")}'
        if rng is not None:
            allowed += f' in [{rng[0]:g}, {rng[1]:g}]'
        given = getattr(node, '_parameter_overrides', {}).get(name)
        shown = repr(given.value) if given is not None else '?'
        raise SetupError(f'parameter {name} = {shown} is invalid: allowed {allowed}') from None
    if ptype == ParameterType.PARAMETER_DOUBLE_ARRAY and not np.all(np.isfinite(np.asarray(value, float))):
        raise SetupError(f'parameter {name} = {list(value)} is invalid: allowed finite numbers')
    return value


def vector3(name: str, value) -> np.ndarray:
    v = np.asarray(value, dtype=float)
    if v.shape != (3,) or not np.all(np.isfinite(v)):
        raise SetupError(f'parameter {name} = {list(value)} is invalid: allowed 3 finite numbers')
    return v


CELL_PACKAGES = ('needle_model', 'needle_controller', 'stereo_tracker', 'viper_driver', 'sim_phantom')


def find_config(relative: str) -> str:
    """Where a config file is, for a source checkout, a pip install and a colcon install:

    ``$NEEDLE_CELL_CONFIG_DIR/<relative>`` if that variable is set; else the first
    ``config/<relative>`` walking up from this package (checkout, editable install);
    else ``share/<pkg>/config/<relative>`` under the prefixes of ``AMENT_PREFIX_PATH``
    (colcon installs the files there). '' if none.
    """
    env = os.environ.get(CONFIG_ENV)
    if env:
        return str(pathlib.Path(env) / relative)
    here = pathlib.Path(__file__).resolve()
    for parent in here.parents:
        candidate = parent / 'config' / relative
        if candidate.is_file():
            return str(candidate)
    prefixes = [p for p in os.environ.get('AMENT_PREFIX_PATH', '').split(os.pathsep) if p]
    prefixes += [str(parent) for parent in here.parents]
    for prefix in prefixes:
        for pkg in CELL_PACKAGES:
            candidate = pathlib.Path(prefix) / 'share' / pkg / 'config' / relative
            if candidate.is_file():
                return str(candidate)
    return ''


def stamp_to_sec(stamp) -> float:
    return stamp.sec + stamp.nanosec * 1e-9


def sec_to_stamp(t: float):
    return Time(nanoseconds=int(round(t * 1e9))).to_msg()


def pose_to_matrix(pose) -> tuple[np.ndarray, np.ndarray]:
    """geometry_msgs/Pose -> (p (3,), R (3, 3)); raises ValueError if not finite or the
    quaternion is far from unit."""
    p = np.array([pose.position.x, pose.position.y, pose.position.z])
    q = np.array([pose.orientation.x, pose.orientation.y, pose.orientation.z, pose.orientation.w])
    if not (np.all(np.isfinite(p)) and np.all(np.isfinite(q))):
        raise ValueError('pose has NaN or infinite values')
    nq = float(np.linalg.norm(q))
    if abs(nq - 1.0) > 1e-3:
        raise ValueError(f'quaternion norm {nq:.4f} is not 1')
    x, y, z, w = q / nq
    R = np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                  [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                  [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])
    return p, R


def fill_pose(pose, p, R) -> None:
    """Write position p and rotation R into a geometry_msgs/Pose."""
    pose.position.x, pose.position.y, pose.position.z = (float(v) for v in p)
    pose.orientation.x, pose.orientation.y, pose.orientation.z, pose.orientation.w = \
        matrix_to_quaternion(R)


def matrix_to_quaternion(R) -> tuple[float, float, float, float]:
    """Rotation matrix -> (x, y, z, w), w >= 0 (Shepperd's method)."""
    R = np.asarray(R, dtype=float)
    tr = R[0, 0] + R[1, 1] + R[2, 2]
    if tr > 0:
        s = 2.0 * np.sqrt(tr + 1.0)
        q = ((R[2, 1] - R[1, 2]) / s, (R[0, 2] - R[2, 0]) / s, (R[1, 0] - R[0, 1]) / s, 0.25 * s)
    else:
        i = int(np.argmax(np.diag(R)))
        j, k = (i + 1) % 3, (i + 2) % 3
        s = 2.0 * np.sqrt(1.0 + R[i, i] - R[j, j] - R[k, k])
        v = [0.0, 0.0, 0.0]
        v[i] = 0.25 * s
        v[j] = (R[j, i] + R[i, j]) / s
        v[k] = (R[k, i] + R[i, k]) / s
        w = (R[k, j] - R[j, k]) / s
        q = (v[0], v[1], v[2], w)
    q = np.array(q, dtype=float)
    if q[3] < 0:
        q = -q
    q /= np.linalg.norm(q)
    return tuple(float(v) for v in q)


def tangent_quaternion(t) -> tuple[float, float, float, float]:
    """Quaternion of the minimal rotation taking z onto the unit tangent t."""
    t = np.asarray(t, dtype=float)
    t = t / np.linalg.norm(t)
    c = float(t[2])
    if c < -1.0 + 1e-12:
        return (1.0, 0.0, 0.0, 0.0)
    w = np.sqrt(0.5 * (1.0 + c))
    # axis z x t = (-t_y, t_x, 0), sin(theta/2) = |z x t| / (2 w)
    return (float(-t[1] / (2 * w)), float(t[0] / (2 * w)), 0.0, float(w))


def diagnostic(name: str, level: int, message: str, values: dict, stamp, hardware_id: str = ''):
    """A DiagnosticArray with one status."""
    st = DiagnosticStatus(level=bytes([int(level)]), name=name, message=message,
                          hardware_id=hardware_id or name)
    st.values = [KeyValue(key=str(k), value=str(v)) for k, v in values.items()]
    msg = DiagnosticArray()
    msg.header.stamp = stamp
    msg.status = [st]
    return msg


def run_node(factory, name: str, args=None) -> None:
    """init, construct (``factory()``), spin, shut down; exit 2 if the start is refused.

    ``factory`` returns the node; a node may define ``on_shutdown()`` (called before
    destroy, e.g. to stop a robot).
    """
    rclpy.init(args=args)
    node = None
    code = 0
    try:
        node = factory()
        rclpy.spin(node)
    except SetupError as e:
        rclpy.logging.get_logger(name).fatal(f'cannot start: {e}')
        code = 2
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        if node is not None:
            hook = getattr(node, 'on_shutdown', None)
            if hook is not None:
                try:
                    hook()
                except Exception as e:  # noqa: BLE001 - shutdown must go on
                    rclpy.logging.get_logger(name).error(f'shutdown hook failed: {e}')
            node.destroy_node()
        rclpy.try_shutdown()
    sys.exit(code)
