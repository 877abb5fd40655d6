"""Node-side helpers shared by every node of the cell (imports rclpy; cores never do).

* ``SetupError`` and ``declare``: typed, ranged, described parameters; a bad value stops
  the start with a message naming the parameter and the allowed range.
* QoS profiles of the topic contract (ARCHITECTURE.md): ``SENSOR``, ``RELIABLE1``,
  ``LATCHED``.
* Stamps, poses and diagnostics conversions at the edge.
* ``find_config`` (``$NEEDLE_CELL_CONFIG_DIR`` or ``config/`` above the package) and
  ``run_node`` (the main() idiom: init, spin, clean shutdown, exit code 2 on a bad start).
* Reliability (issue 7): ``checked_file`` (file paths from parameters), ``refuse_unknown
  _parameters`` (a misspelt key in a parameters file stops the start), ``NodeStats``
  (published counts per topic, refused inputs, callback errors; ``~/stats`` service and
  the final ``needle_cell_stats`` line at shutdown), ``guarded`` (a callback that raises
  logs, publishes a diagnostic and the node keeps running), ``localhost_defaults``
  (discovery and transport limited to this host unless the environment opens them).

Security: nothing here (or in the nodes) evaluates parameter or message content; the
only files opened from parameters are YAML files checked by ``checked_file`` and read
with ``yaml.safe_load`` (or a SafeLoader subclass).
"""
from __future__ import annotations

import json
import math
import os
import pathlib
import signal
import stat
import struct
import sys
import time
import traceback

import numpy as np
import rclpy
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from rcl_interfaces.msg import FloatingPointRange, IntegerRange, ParameterDescriptor, ParameterType
from rclpy.exceptions import (InvalidParameterTypeException, InvalidParameterValueException,
                              ParameterUninitializedException)
from rclpy.executors import ExternalShutdownException, SingleThreadedExecutor
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy, qos_profile_sensor_data
from rclpy.time import Time

CONFIG_ENV = 'NEEDLE_CELL_CONFIG_DIR'

SENSOR = qos_profile_sensor_data
RELIABLE1 = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE)
LATCHED = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE,
                     durability=DurabilityPolicy.TRANSIENT_LOCAL)

OK, WARN, ERROR, STALE = 0, 1, 2, 3

#: environment of a cell node unless set otherwise: discovery on this host only, and the
#: data over shared memory only (see ``localhost_defaults``)
DISCOVERY_ENV = 'ROS_AUTOMATIC_DISCOVERY_RANGE'
TRANSPORT_ENV = 'FASTDDS_BUILTIN_TRANSPORTS'
STATS_PREFIX = 'needle_cell_stats '
PROFILE_ENV = 'NEEDLE_PROFILE'
#: executor of ``run_node``: ``events`` (rclpy.experimental.EventsExecutor, C++ dispatch)
#: or ``single`` (rclpy's SingleThreadedExecutor); see ``make_executor``
EXECUTOR_ENV = 'NEEDLE_EXECUTOR'
EXECUTORS = ('events', 'single')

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


def declare(node, name: str, default, description: str, rng=None, read_only: bool = True,
            choices=None):
    """Declare a typed parameter (type from ``default``) with its range in the descriptor.

    A value of the wrong type, outside ``rng`` = (lo, hi) or not one of ``choices``,
    raises SetupError naming the parameter, the given value and what is allowed.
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
    if choices is not None:
        desc.description = f'{description} [{" | ".join(map(str, choices))}]'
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
    if choices is not None and value not in choices:
        raise SetupError(f'parameter {name} = {value!r} is invalid: allowed one of '
                         f'{", ".join(map(str, choices))}')
    return value


NEEDLE_PARAMETERS = (    # name, default, description, range: as needle_model.needle.Needle
    ('needle_length', 0.126, 'needle free length (m)', (1e-3, 1.0)),
    ('needle_d_out', 0.70e-3, 'outer diameter (m)', (1e-5, 0.05)),
    ('needle_d_in', 0.48e-3, 'inner diameter (m)', (0.0, 0.05)),
    ('needle_young', 200e9, 'Young modulus (Pa)', (1e6, 1e13)),
    ('needle_bevel_deg', 24.0, 'bevel angle (deg)', (1.0, 89.0)))


def declare_needle(node) -> dict:
    """Declare the needle geometry parameters (the model update and the controller must
    agree on them; start_cell passes the scene's) and return ``Needle`` keyword arguments;
    the Needle itself checks the combination (d_in < d_out, ...)."""
    v = {name: declare(node, name, default, desc, rng) for name, default, desc, rng in NEEDLE_PARAMETERS}
    beveled = declare(node, 'needle_beveled', True, 'beveled (true) or symmetric tip')
    return {'length': v['needle_length'], 'd_out': v['needle_d_out'], 'd_in': v['needle_d_in'],
            'young': v['needle_young'], 'bevel_angle': math.radians(v['needle_bevel_deg']),
            'beveled': beveled}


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
    return p, quaternion_to_matrix(q)


def quaternion_to_matrix(q) -> np.ndarray:
    """(x, y, z, w) -> R (3, 3); ValueError if not finite or far from unit."""
    q = np.asarray(q, dtype=float)
    if not np.all(np.isfinite(q)):
        raise ValueError('quaternion has NaN or infinite values')
    nq = float(np.linalg.norm(q))
    if abs(nq - 1.0) > 1e-3:
        raise ValueError(f'quaternion norm {nq:.4f} is not 1')
    x, y, z, w = q / nq
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def quaternion_z_axes(q) -> np.ndarray:
    """(n, 4) quaternions (x, y, z, w) -> (n, 3): the third column of each rotation, as
    ``quaternion_to_matrix`` gives it (tested), NaN rows for a quaternion that is not
    finite or far from unit (where that raises). One pass over the array: a PoseArray's
    33 spring normals, one ``quaternion_to_matrix`` each, took 0.5 ms."""
    q = np.asarray(q, dtype=float).reshape(-1, 4)
    with np.errstate(invalid='ignore'):
        nq = np.sqrt((q * q).sum(axis=1))
        bad = ~(np.isfinite(q).all(axis=1) & (np.abs(nq - 1.0) <= 1e-3))
        x, y, z, w = (q / nq[:, None]).T
        out = np.column_stack([2 * (x * z + y * w), 2 * (y * z - x * w), 1 - 2 * (x * x + y * y)])
    out[bad] = np.nan
    return out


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


def tangent_quaternions(t) -> np.ndarray:
    """``tangent_quaternion`` of each row of t (n, 3): (n, 4) as x, y, z, w."""
    t = np.asarray(t, dtype=float).reshape(-1, 3)
    t = t / np.linalg.norm(t, axis=1, keepdims=True)
    q = np.zeros((t.shape[0], 4))
    flip = t[:, 2] < -1.0 + 1e-12
    w = np.sqrt(0.5 * (1.0 + np.where(flip, 0.0, t[:, 2])))
    q[:, 0] = np.where(flip, 1.0, -t[:, 1] / (2 * w))
    q[:, 1] = np.where(flip, 0.0, t[:, 0] / (2 * w))
    q[:, 3] = np.where(flip, 0.0, w)
    return q


def pose_array_cdr(stamp, frame_id: str, positions, quaternions) -> bytes:
    """A geometry_msgs/PoseArray serialized (little-endian CDR, as rmw_fastrtps writes
    it and ``rclpy.serialization.serialize_message`` gives it), built from arrays.

    ``publisher.publish(bytes)`` sends it as is. Building the message object instead costs
    about 2 us per field in Python (a 127-pose PoseArray: 0.3-0.7 ms to build, 0.2-0.7 ms
    to convert on publish, measured here); this is one numpy copy. ``stamp`` is a
    builtin_interfaces Time; positions (n, 3), quaternions (n, 4) as x, y, z, w.
    Equality with serialize_message is tested (test_ros_common.py)."""
    fid = frame_id.encode() + b'\0'
    head = struct.pack('<4siII', b'\x00\x01\x00\x00', int(stamp.sec), int(stamp.nanosec), len(fid)) + fid
    n = len(positions)
    body = len(head) - 4                      # CDR alignment counts from after the 4-byte header
    head += b'\0' * (-body % 4)
    head += struct.pack('<I', n)
    if n == 0:
        return head
    body = len(head) - 4
    head += b'\0' * (-body % 8)
    data = np.empty((n, 7), '<f8')
    data[:, :3] = positions
    data[:, 3:] = quaternions
    return head + data.tobytes()


def _cdr_string(s: str, offset: int) -> bytes:
    """A CDR string (uint32 length with the NUL, the bytes, NUL) preceded by the padding
    that aligns its length field to 4 when it starts at ``offset`` (after the 4-byte
    encapsulation header)."""
    b = s.encode() + b'\0'
    return b'\0' * (-offset % 4) + struct.pack('<I', len(b)) + b


def image_cdr(stamp, frame_id: str, image: np.ndarray, encoding: str = 'mono8') -> bytes:
    """A sensor_msgs/Image serialized (little-endian CDR, as serialize_message gives
    it) from an HxW (or HxWxC) uint8 array, rows packed (step = W * C): one copy of the
    pixels, where building an Image message and having rclpy serialize it costs about
    0.2 ms per 640x480 image here. Equality with serialize_message is tested."""
    a = np.ascontiguousarray(image)
    if a.dtype != np.uint8 or a.ndim not in (2, 3) or a.size == 0:
        raise ValueError(f'image_cdr: a non-empty HxW(xC) uint8 array, got {a.dtype} {a.shape}')
    h, w = a.shape[:2]
    step = a.size // h
    head = b'\x00\x01\x00\x00' + struct.pack('<iI', int(stamp.sec), int(stamp.nanosec))
    head += _cdr_string(frame_id, len(head) - 4)
    head += b'\0' * (-(len(head) - 4) % 4) + struct.pack('<II', h, w)
    head += _cdr_string(encoding, len(head) - 4)
    head += b'\0'                                         # is_bigendian
    head += b'\0' * (-(len(head) - 4) % 4) + struct.pack('<II', step, a.size)
    return head + a.tobytes()


class RawImage:
    """The fields of a serialized sensor_msgs/Image (a raw subscription's bytes), the
    pixels a zero-copy view: ``stamp`` (sec, nanosec), ``frame_id``, ``height``,
    ``width``, ``encoding``, ``is_bigendian``, ``step``, ``data`` (memoryview).
    ValueError if the bytes are not a little-endian CDR Image (truncated, lengths
    past the end)."""

    __slots__ = ('stamp', 'frame_id', 'height', 'width', 'encoding', 'is_bigendian', 'step', 'data')

    def __init__(self, raw: bytes):
        buf = memoryview(raw)
        n = len(buf)
        if n < 12 or bytes(buf[:2]) != b'\x00\x01':
            raise ValueError('not a little-endian CDR Image')
        off = 4

        def u32():
            nonlocal off
            off += -(off - 4) % 4                 # aligned from after the 4-byte header
            if off + 4 > n:
                raise ValueError('truncated Image')
            (v,) = struct.unpack_from('<I', buf, off)
            off += 4
            return v

        def string():
            nonlocal off
            ln = u32()
            if ln == 0 or off + ln > n:
                raise ValueError('Image string past the end of the message')
            v = bytes(buf[off:off + ln - 1]).decode(errors='replace')
            off += ln
            return v
        sec = struct.unpack_from('<i', buf, 4)[0]
        off = 8
        nsec = u32()
        self.stamp = (sec, nsec)
        self.frame_id = string()
        self.height, self.width = u32(), u32()
        self.encoding = string()
        if off + 1 > n:
            raise ValueError('truncated Image')
        self.is_bigendian = buf[off] != 0
        off += 1
        self.step = u32()
        size = u32()
        if off + size > n:
            raise ValueError(f'Image data of {size} bytes past the end of the message')
        self.data = buf[off:off + size]


def last_pose_of_pose_array_cdr(raw: bytes) -> tuple[np.ndarray, np.ndarray]:
    """(position (3,), quaternion (4,) x, y, z, w) of the last pose of a serialized
    geometry_msgs/PoseArray (a raw subscription's bytes): the poses are the message's
    last field, 7 doubles each, so it is the last 56 bytes. ValueError if the bytes are
    not little-endian CDR or hold no pose."""
    raw = bytes(raw)
    if len(raw) < 20 or raw[:2] != b'\x00\x01':
        raise ValueError('not a little-endian CDR PoseArray')
    (name_len,) = struct.unpack_from('<I', raw, 12)
    off = 16 + name_len
    off += -(off - 4) % 4
    if off + 4 > len(raw):
        raise ValueError('truncated PoseArray')
    (n,) = struct.unpack_from('<I', raw, off)
    if n == 0 or len(raw) < off + 4 + 56 * n:
        raise ValueError(f'PoseArray of {n} poses in {len(raw)} bytes')
    v = np.frombuffer(raw, '<f8', count=7, offset=len(raw) - 56)
    return v[:3].copy(), v[3:].copy()


def diagnostic(name: str, level: int, message: str, values: dict, stamp, hardware_id: str = ''):
    """A DiagnosticArray with one status."""
    st = DiagnosticStatus(level=bytes([int(level)]), name=name, message=message,
                          hardware_id=hardware_id or name)
    st.values = [KeyValue(key=str(k), value=str(v)) for k, v in values.items()]
    msg = DiagnosticArray()
    msg.header.stamp = stamp
    msg.status = [st]
    return msg


# --------------------------------------------------------------------------- reliability

#: Fast DDS profile of a cell participant on localhost when config/fastdds.xml is not
#: found: shared memory only (nothing leaves the host, discovery included) with an 8 MB
#: segment, as config/fastdds.xml's (the default 512 KB holds
#: one 640x480 image: publishing the right image recycles the left one's buffer before
#: a loaded reader has copied it, so the left stream lost up to 40 % of its frames)
FASTDDS_PROFILE = """<?xml version="1.0" encoding="UTF-8" ?>
<profiles xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <transport_descriptors>
    <transport_descriptor>
      <transport_id>needle_cell_shm</transport_id>
      <type>SHM</type>
      <segment_size>8388608</segment_size>
    </transport_descriptor>
  </transport_descriptors>
  <participant profile_name="needle_cell_localhost" is_default_profile="true">
    <rtps>
      <userTransports>
        <transport_id>needle_cell_shm</transport_id>
      </userTransports>
      <useBuiltinTransports>false</useBuiltinTransports>
    </rtps>
  </participant>
</profiles>
"""
PROFILE_ENVS = ('FASTRTPS_DEFAULT_PROFILES_FILE', 'FASTDDS_DEFAULT_PROFILES_FILE')


def fastdds_profile_file() -> str:
    """Write ``FASTDDS_PROFILE`` into a folder of this user only (``$TMPDIR/
    needle_cell_<uid>``, mode 0700, checked) and return its path ('' if that is not
    possible: Fast DDS then keeps its defaults)."""
    import tempfile
    try:
        d = pathlib.Path(tempfile.gettempdir()) / f'needle_cell_{os.getuid()}'
        d.mkdir(mode=0o700, exist_ok=True)
        st = d.lstat()
        if not stat.S_ISDIR(st.st_mode) or st.st_uid != os.getuid() or st.st_mode & 0o077:
            return ''
        f = d / 'fastdds_localhost.xml'
        if not f.is_file() or f.read_text() != FASTDDS_PROFILE:
            tmp = d / f'.fastdds_localhost.{os.getpid()}.xml'
            tmp.write_text(FASTDDS_PROFILE)
            os.replace(tmp, f)
        return str(f)
    except OSError:
        return ''


def localhost_defaults(environ=None) -> None:
    """Discovery limited to this host unless the environment opens it, and the cell's
    Fast DDS profile unless the user chose one.

    ``ROS_AUTOMATIC_DISCOVERY_RANGE`` defaults to ``LOCALHOST`` (set ``SUBNET`` to open
    the graph; ``scripts/start_cell.py --network`` does). Unless the user chose a Fast
    DDS set-up (``FASTRTPS_DEFAULT_PROFILES_FILE``, ``FASTDDS_DEFAULT_PROFILES_FILE`` or
    ``FASTDDS_BUILTIN_TRANSPORTS``), ``FASTRTPS_DEFAULT_PROFILES_FILE`` is set to the
    cell's ``config/fastdds.xml`` (``find_config``: 8 MB shared-memory segment, UDPv4
    for discovery and for readers that cannot share memory), or, on localhost when that
    file is not found, to ``FASTDDS_PROFILE`` (shared memory only, written by
    ``fastdds_profile_file``). Measured in the cell (20 s, 615 stereo frames published):
    with Fast DDS's default 512 kB segment the recorder got 392 left / 586 right images;
    with the 8 MB segment 9375 / 9375 of 9375 on a machine loaded 3x over.
    """
    env = os.environ if environ is None else environ
    env.setdefault(DISCOVERY_ENV, 'LOCALHOST')
    if any(env.get(k) for k in PROFILE_ENVS + (TRANSPORT_ENV,)):
        return
    path = find_config('fastdds.xml') if not env.get(CONFIG_ENV) else \
        str(pathlib.Path(env[CONFIG_ENV]) / 'fastdds.xml')
    if not (path and pathlib.Path(path).is_file()):
        path = fastdds_profile_file() if env[DISCOVERY_ENV] == 'LOCALHOST' else ''
    if path:
        env[PROFILE_ENVS[0]] = path


def checked_file(name: str, path, suffixes=('.yaml', '.yml'), max_bytes: int = 1_000_000) -> str:
    """A file path from parameter ``name``, validated: a non-empty string naming an
    existing regular file (symbolic links followed) with one of ``suffixes``, at most
    ``max_bytes``. Returns the resolved path; SetupError naming the parameter otherwise.
    Only such files are ever opened from parameters (and only read, as YAML)."""
    kinds = '/'.join(suffixes)
    if not isinstance(path, str) or not path.strip():
        raise SetupError(f'parameter {name} is empty: allowed the path of a {kinds} file')
    if '\x00' in path:
        raise SetupError(f'parameter {name} = {path!r}: a path cannot contain NUL')
    p = pathlib.Path(path).expanduser()
    if p.suffix.lower() not in suffixes:
        raise SetupError(f'parameter {name} = {path!r} is not a {kinds} file')
    try:
        st = p.stat()
    except OSError as e:
        raise SetupError(f'parameter {name} = {path!r}: {e.strerror or e}') from None
    if not stat.S_ISREG(st.st_mode):
        raise SetupError(f'parameter {name} = {path!r} is not a regular file')
    if st.st_size > max_bytes:
        raise SetupError(f'parameter {name} = {path!r} is {st.st_size} bytes: allowed at most '
                         f'{max_bytes}')
    return str(p.resolve())


def refuse_unknown_parameters(node) -> None:
    """SetupError if a parameter given to ``node`` (parameters file or ``-p``) is not one
    it declares: a misspelt key would otherwise be ignored silently. Call it at the end
    of the constructor, after every declaration."""
    given = getattr(node, '_parameter_overrides', {}) or {}
    unknown = sorted(k for k in given if not node.has_parameter(k))
    if unknown:
        known = sorted(k for k in node._parameters if k not in ('start_type_description_service',))
        raise SetupError(f'unknown parameter{"s" if len(unknown) > 1 else ""} '
                         f'{", ".join(unknown)} for node {node.get_name()}: allowed '
                         f'{", ".join(known)}')


def rss_mb(pid: int | None = None) -> float:
    """Resident set size of a process (this one by default), MB; nan if unknown."""
    try:
        text = pathlib.Path(f'/proc/{pid or os.getpid()}/status').read_text()
    except OSError:
        return float('nan')
    for line in text.splitlines():
        if line.startswith('VmRSS:'):
            return int(line.split()[1]) / 1024.0
    return float('nan')


class CountingPublisher:
    """A publisher that counts what it published (everything else is the publisher's)."""

    def __init__(self, pub):
        self._pub = pub
        self.count = 0

    def publish(self, msg) -> None:
        self._pub.publish(msg)
        self.count += 1

    def __getattr__(self, name):
        return getattr(self._pub, name)


class NodeStats:
    """What a node did, for ``~/stats`` (std_srvs/Trigger; the message is JSON), its
    diagnostics and the final ``needle_cell_stats {json}`` line it prints at shutdown
    (scripts/soak.py compares the published counts with the bag).

    ``publisher(...)`` creates counted publishers; ``refused(what)`` counts an input
    refused at the edge; ``callback_errors`` counts exceptions ``guarded`` caught."""

    def __init__(self, node):
        self.node = node
        self.publishers: list[CountingPublisher] = []
        self.refused_inputs: dict[str, int] = {}
        self.callback_errors = 0
        self.started = time.time()
        self.extra = None            # optional () -> dict merged into as_dict (node specifics)
        from std_srvs.srv import Trigger
        node.create_service(Trigger, '~/stats', self._on_stats)

    def publisher(self, msg_type, topic: str, qos):
        pub = CountingPublisher(self.node.create_publisher(msg_type, topic, qos))
        self.publishers.append(pub)
        return pub

    def flush(self, timeout_s: float) -> bool:
        """Wait (at most ``timeout_s`` in all) until every reliable subscriber has
        acknowledged what was published: the last messages (a final zero twist, a final
        diagnostic) are delivered before the node goes away."""
        from rclpy.duration import Duration
        end = time.monotonic() + timeout_s
        ok = True
        for p in self.publishers:
            left = end - time.monotonic()
            if left <= 0:
                return False
            try:
                ok = p.wait_for_all_acked(Duration(nanoseconds=int(left * 1e9))) and ok
            except Exception:  # noqa: BLE001 - best effort on the way out
                ok = False
        return ok

    def refused(self, what: str) -> int:
        self.refused_inputs[what] = self.refused_inputs.get(what, 0) + 1
        return self.refused_inputs[what]

    @property
    def n_refused(self) -> int:
        return sum(self.refused_inputs.values())

    def published(self) -> dict[str, int]:
        out: dict[str, int] = {}
        for p in self.publishers:
            out[p.topic_name] = out.get(p.topic_name, 0) + p.count
        return out

    def as_dict(self) -> dict:
        return {'node': self.node.get_name(), 'pid': os.getpid(), 'time': time.time(),
                'published': self.published(), 'refused_inputs': dict(self.refused_inputs),
                'callback_errors': self.callback_errors, 'rss_mb': round(rss_mb(), 2),
                'uptime_s': round(time.time() - self.started, 3),
                **(self.extra() if self.extra is not None else {})}

    def _on_stats(self, request, response):
        response.success, response.message = True, json.dumps(self.as_dict())
        return response


def ms_summary(values_s) -> dict:
    """Count, median, p95 and max (ms) of durations in seconds (NaN/inf ignored), for
    the ``~/stats`` of the nodes that time themselves (tracker, controller)."""
    a = np.asarray(list(values_s), float) * 1e3
    a = a[np.isfinite(a)]
    if not a.size:
        return {'n': 0, 'p50': None, 'p95': None, 'max': None}
    return {'n': int(a.size), 'p50': round(float(np.percentile(a, 50)), 2),
            'p95': round(float(np.percentile(a, 95)), 2), 'max': round(float(a.max()), 2)}


class DurationHistogram:
    """Durations over a whole run in fixed memory: counts in ``bin_s`` bins up to
    ``max_s`` (longer ones in the last bin, their maximum kept exactly). ``summary()``:
    count, median, p95 (bin centres: +- bin_s / 2) and max, in ms."""

    def __init__(self, bin_s: float = 5e-4, max_s: float = 2.0):
        self.bin_s = bin_s
        self.counts = np.zeros(int(round(max_s / bin_s)) + 1, np.int64)
        self.max_s = 0.0

    def add(self, seconds: float) -> None:
        if math.isfinite(seconds):
            self.counts[min(max(int(seconds / self.bin_s), 0), self.counts.size - 1)] += 1
            self.max_s = max(self.max_s, seconds)

    def summary(self) -> dict:
        n = int(self.counts.sum())
        if n == 0:
            return {'n': 0, 'p50': None, 'p95': None, 'max': None}
        c = np.cumsum(self.counts)

        def q(f):
            return round((int(np.searchsorted(c, f * n)) + 0.5) * self.bin_s * 1e3, 2)
        return {'n': n, 'p50': q(0.5), 'p95': q(0.95), 'max': round(float(self.max_s) * 1e3, 2)}


class Deferred:
    """Run ``callback`` once, soon, after the callbacks already waiting: ``trigger()``
    from a callback; triggers before it runs merge into one run.

    A one-shot timer on the steady clock (so it fires with ``use_sim_time`` too, where
    /clock may be slower than the wall), cancelled until triggered: every executor of
    ``make_executor`` runs timers, where the EventsExecutor has no guard conditions.
    Events already queued (the images that came in while a pair was processed) are
    dispatched before it fires, so a drain sees the newest input."""

    def __init__(self, node, callback, delay_s: float = 1e-4):
        from rclpy.clock import Clock, ClockType

        def fire():
            self._timer.cancel()
            callback()
        self._timer = node.create_timer(delay_s, fire, clock=Clock(clock_type=ClockType.STEADY_TIME))
        self._timer.cancel()

    def trigger(self) -> None:
        if self._timer.is_canceled():
            self._timer.reset()


def guarded(node, what: str, fn, on_error=None, throttle_s: float = 1.0):
    """``fn`` wrapped so that an exception does not end the node: it is counted
    (``node.stats.callback_errors`` if the node has ``stats``), logged at ERROR
    (throttled; the first traceback in full) and handed to ``on_error(what, exc)`` (e.g.
    publish a diagnostic, command a zero twist). The input that caused it is dropped."""
    state = {'tracebacks': 0}

    def wrapper(*args):
        try:
            return fn(*args)
        except Exception as e:  # noqa: BLE001 - the point: one bad input never kills the node
            stats = getattr(node, 'stats', None)
            if stats is not None:
                stats.callback_errors += 1
            text = f'{what}: {type(e).__name__}: {e} (input dropped, node running)'
            if state['tracebacks'] == 0:
                state['tracebacks'] += 1
                text += '\n' + traceback.format_exc()
            node.get_logger().error(text, throttle_duration_sec=throttle_s)
            if on_error is not None:
                try:
                    on_error(what, e)
                except Exception:  # noqa: BLE001
                    pass
            return None
    return wrapper


def make_executor(kind: str | None = None):
    """The executor a node spins on: ``kind`` or ``$NEEDLE_EXECUTOR``, default ``events``.

    ``events`` is rclpy's EventsExecutor (rclpy.experimental, in Jazzy's rclpy 7.1): the
    middleware's events are dispatched from C++ instead of rebuilding a wait set in Python
    on every ``spin_once``; ``single`` is the SingleThreadedExecutor. Anything else is a
    SetupError naming the variable and the allowed values."""
    kind = (kind if kind is not None else os.environ.get(EXECUTOR_ENV, '')).strip() or 'events'
    if kind not in EXECUTORS:
        raise SetupError(f'environment {EXECUTOR_ENV}={kind!r}: allowed one of {list(EXECUTORS)}')
    if kind == 'events':
        from rclpy.experimental import EventsExecutor
        return EventsExecutor()
    return SingleThreadedExecutor()


def run_node(factory, name: str, args=None, setup_errors=(SetupError,)) -> None:
    """init, construct (``factory()``), spin, shut down; exit 2 if the start is refused.

    ``factory`` returns the node; a node may define ``on_shutdown()`` (called before
    destroy, with the context still valid, so it can still publish: e.g. stop a robot).
    SIGINT and SIGTERM end the spin (a second one interrupts the shutdown itself). A node
    with ``stats`` (NodeStats) prints ``needle_cell_stats {json}`` on its way out.
    Discovery defaults to this host (``localhost_defaults``). An exception escaping a
    callback ends the node with exit code 1 and its traceback.
    """
    localhost_defaults()
    from rclpy.signals import SignalHandlerOptions
    rclpy.init(args=args, signal_handler_options=SignalHandlerOptions.NO)
    stop = {'signals': 0}

    def on_signal(sig, _frame):
        stop['signals'] += 1
        if stop['signals'] > 1:
            raise KeyboardInterrupt
    for sig in (signal.SIGINT, signal.SIGTERM):
        signal.signal(sig, on_signal)
    node = None
    code = 0
    log = rclpy.logging.get_logger(name)
    profile = None
    if os.environ.get(PROFILE_ENV):
        # developer aid: NEEDLE_PROFILE=DIR writes DIR/<node>.prof (cProfile of the spin)
        import cProfile
        profile = cProfile.Profile()
    try:
        executor = make_executor()
        node = factory()
        executor.add_node(node)
        if profile is not None:
            profile.enable()
        while not stop['signals'] and rclpy.ok():
            executor.spin_once(timeout_sec=0.1)
    except setup_errors as e:
        log.fatal(f'cannot start: {e}')
        code = 2
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    except Exception:  # noqa: BLE001 - report, then the same clean shutdown
        log.fatal(f'crashed:\n{traceback.format_exc()}')
        code = 1
    finally:
        if profile is not None:
            profile.disable()
            out = pathlib.Path(os.environ[PROFILE_ENV])
            out.mkdir(parents=True, exist_ok=True)
            profile.dump_stats(str(out / f'{name}.prof'))
        if node is not None:
            hook = getattr(node, 'on_shutdown', None)
            if hook is not None:
                try:
                    hook()
                except Exception as e:  # noqa: BLE001 - shutdown must go on
                    log.error(f'shutdown hook failed: {e}')
            stats = getattr(node, 'stats', None)
            if isinstance(stats, NodeStats):
                stats.flush(0.5)
                print(STATS_PREFIX + json.dumps(stats.as_dict()), flush=True)
            node.destroy_node()
        rclpy.try_shutdown()
    sys.exit(code)
