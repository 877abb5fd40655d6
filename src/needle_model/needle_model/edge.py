"""The rclpy-free half of the nodes' edge: what crosses the boundary of a node without
needing ROS to run (cores, scripts and tests use it without importing rclpy).

* Message bytes: ``pose_array_cdr``, ``image_cdr`` (little-endian CDR as rmw_fastrtps
  writes it; equality with ``rclpy.serialization`` is tested), ``RawImage`` and
  ``last_pose_of_pose_array_cdr`` (fields of a raw subscription's bytes, zero-copy).
* Poses and stamps on any object with the message's fields: ``pose_to_matrix``,
  ``fill_pose``, ``stamp_to_sec``; quaternions: ``quaternion_to_matrix``,
  ``quaternion_z_axes``, ``matrix_to_quaternion``, ``tangent_quaternion(s)``.
* Files and environment: ``SetupError``, ``checked_file`` (file paths from parameters),
  ``find_config`` (``$NEEDLE_CELL_CONFIG_DIR`` or ``config/`` above the package, or a
  colcon install's share), ``localhost_defaults`` (discovery and transport limited to
  this host unless the environment opens them) and the Fast DDS profile it writes.
* Statistics: ``ms_summary``, ``DurationHistogram``, ``rss_mb``, ``gc_pauses`` (the
  process's garbage-collector pauses).

``common_node`` is the rclpy half (parameters, QoS, NodeStats, run_node, ...).
"""

from __future__ import annotations

import gc
import math
import os
import pathlib
import stat
import struct
import time

import numpy as np

CONFIG_ENV = 'NEEDLE_CELL_CONFIG_DIR'

#: environment of a cell node unless set otherwise: discovery on this host only, and the
#: data over shared memory only (see ``localhost_defaults``)
DISCOVERY_ENV = 'ROS_AUTOMATIC_DISCOVERY_RANGE'
TRANSPORT_ENV = 'FASTDDS_BUILTIN_TRANSPORTS'
STATS_PREFIX = 'needle_cell_stats '


class SetupError(RuntimeError):
    """The node cannot start: a parameter or a file is bad (the message says which)."""


def vector3(name: str, value) -> np.ndarray:
    v = np.asarray(value, dtype=float)
    if v.shape != (3,) or not np.all(np.isfinite(v)):
        raise SetupError(f'parameter {name} = {list(value)} is invalid: allowed 3 finite numbers')
    return v


#: the topics of the cell's contract (docs/architecture.md): what the recorder records and
#: the monitor watches by default
CONTRACT_TOPICS = (
    '/stereo/left/image_raw',
    '/stereo/right/image_raw',
    '/stereo/left/camera_info',
    '/stereo/right/camera_info',
    '/needle/tracked/shape',
    '/needle/tracked/tip',
    '/needle/model/springs',
    '/needle/model/stiffness',
    '/needle/model/shape',
    '/needle/target',
    '/viper/cmd_twist',
    '/viper/needle_base_pose',
    '/joint_states',
    '/diagnostics',
    '/phantom/needle_truth',
)


CELL_PACKAGES = ('needle_model', 'needle_controller', 'stereo_tracker', 'viper_driver', 'sim_phantom')


def find_config(relative: str) -> str:
    """Where a config file is, for a source checkout, a pip install and a colcon install:

    ``$NEEDLE_CELL_CONFIG_DIR/<relative>`` if that variable is set; else the first
    ``config/<relative>`` in a folder above this package's own (a checkout's root
    ``config/``, whose files link to the packages' ``src/<pkg>/config``; the editable
    install is the checkout); else ``share/<pkg>/config/<relative>`` of any cell package
    under the prefixes of ``AMENT_PREFIX_PATH`` or above this file (colcon installs each
    package's ``config/`` there: ``scenes/`` by sim_phantom, ``viper_s650.yaml`` by
    viper_driver, ``cell.yaml`` and ``fastdds.xml`` by needle_model, ...). '' if none.
    """
    env = os.environ.get(CONFIG_ENV)
    if env:
        return str(pathlib.Path(env) / relative)
    here = pathlib.Path(__file__).resolve()
    # parents[0] is the module's folder, parents[1] the package's (src/needle_model in a
    # checkout, whose own config/ holds only its files): the search starts above it
    for parent in here.parents[2:]:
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
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
        ]
    )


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
    pose.orientation.x, pose.orientation.y, pose.orientation.z, pose.orientation.w = matrix_to_quaternion(R)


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
    Equality with serialize_message is tested (test_common_node.py)."""
    fid = frame_id.encode() + b'\0'
    head = struct.pack('<4siII', b'\x00\x01\x00\x00', int(stamp.sec), int(stamp.nanosec), len(fid)) + fid
    n = len(positions)
    body = len(head) - 4  # CDR alignment counts from after the 4-byte header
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


def pose_stamped_cdr(stamp, frame_id: str, position, quaternion) -> bytes:
    """A geometry_msgs/PoseStamped serialized (little-endian CDR, as
    :func:`pose_array_cdr`): the header, then the 7 doubles at the next 8-aligned offset.
    A PoseStamped object costs ~0.1 ms to build and convert on publish here, on the way
    from the tracker's fit to the controller. Equality with serialize_message is tested."""
    fid = frame_id.encode() + b'\0'
    head = struct.pack('<4siII', b'\x00\x01\x00\x00', int(stamp.sec), int(stamp.nanosec), len(fid)) + fid
    head += b'\0' * (-(len(head) - 4) % 8)
    return head + struct.pack('<7d', *(float(v) for v in position), *(float(v) for v in quaternion))


def stamped_cdr(raw: bytearray, stamp) -> bytes:
    """A serialized message that starts with a std_msgs/Header (every stamped message:
    its stamp is the first field after the 4-byte encapsulation header) with the stamp
    written in: the bytes ``serialize_message`` gives for the message so stamped (tested).
    ``raw`` is the message serialized once (a bytearray, changed in place). A CameraInfo
    object costs ~0.1-0.2 ms to convert on publish, two a frame."""
    struct.pack_into('<iI', raw, 4, int(stamp.sec), int(stamp.nanosec))
    return bytes(raw)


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
    head += b'\0'  # is_bigendian
    head += b'\0' * (-(len(head) - 4) % 4) + struct.pack('<II', step, a.size)
    return b''.join((head, a.data))  # the pixels copied once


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
            off += -(off - 4) % 4  # aligned from after the 4-byte header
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
            v = bytes(buf[off : off + ln - 1]).decode(errors='replace')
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
        self.data = buf[off : off + size]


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
    path = (
        find_config('fastdds.xml')
        if not env.get(CONFIG_ENV)
        else str(pathlib.Path(env[CONFIG_ENV]) / 'fastdds.xml')
    )
    if not (path and pathlib.Path(path).is_file()):
        path = fastdds_profile_file() if env[DISCOVERY_ENV] == 'LOCALHOST' else ''
    if path:
        env[PROFILE_ENVS[0]] = path


#: glibc's malloc in the cell's processes: blocks below MMAP_THRESHOLD from the heap,
#: reused, and the heap's top given back only past TRIM_THRESHOLD (``tune_malloc``)
MALLOC_MMAP_THRESHOLD = 4 * 1024 * 1024
MALLOC_TRIM_THRESHOLD = 32 * 1024 * 1024
MALLOC_ENVS = ('MALLOC_MMAP_THRESHOLD_', 'MALLOC_TRIM_THRESHOLD_', 'GLIBC_TUNABLES')
TUNE_MALLOC_ENV = 'NEEDLE_TUNE_MALLOC'
_M_TRIM_THRESHOLD, _M_MMAP_THRESHOLD = -1, -3  # mallopt's parameter numbers


def tune_malloc() -> bool:
    """Have glibc serve blocks below 4 MB from its heap, reused, instead of fresh pages.

    glibc maps every block of 128 kB or more afresh and unmaps it on free, and a fresh
    page costs a fault on first touch: each 300 kB image the cell sends passes several
    such buffers (Fast DDS's, rmw's, Python's bytes) in each process. Measured here, one
    image from one process to another: 1.6-1.8 ms median by default, 1.0 ms with this.
    The heap's top is given back past 32 MB free. The user's own setting
    (``MALLOC_MMAP_THRESHOLD_``, ``MALLOC_TRIM_THRESHOLD_``, ``GLIBC_TUNABLES``) is left
    alone, and ``NEEDLE_TUNE_MALLOC=0`` keeps glibc's defaults. True if glibc took it
    (False elsewhere: another C library, or no mallopt)."""
    if any(os.environ.get(k) for k in MALLOC_ENVS) or os.environ.get(TUNE_MALLOC_ENV) == '0':
        return False
    try:
        import ctypes
        import ctypes.util

        libc = ctypes.CDLL(ctypes.util.find_library('c') or 'libc.so.6')
        mallopt = libc.mallopt
    except (OSError, AttributeError):
        return False
    return bool(
        mallopt(_M_MMAP_THRESHOLD, MALLOC_MMAP_THRESHOLD)
        and mallopt(_M_TRIM_THRESHOLD, MALLOC_TRIM_THRESHOLD)
    )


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
        raise SetupError(f'parameter {name} = {path!r} is {st.st_size} bytes: allowed at most {max_bytes}')
    return str(p.resolve())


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


def ms_summary(values_s) -> dict:
    """Count, median, p95 and max (ms) of durations in seconds (NaN/inf ignored), for
    the ``~/stats`` of the nodes that time themselves (tracker, controller)."""
    a = np.asarray(list(values_s), float) * 1e3
    a = a[np.isfinite(a)]
    if not a.size:
        return {'n': 0, 'p50': None, 'p95': None, 'max': None}
    return {
        'n': int(a.size),
        'p50': round(float(np.percentile(a, 50)), 2),
        'p95': round(float(np.percentile(a, 95)), 2),
        'max': round(float(a.max()), 2),
    }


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


class GcPauses:
    """The garbage collector's pauses in this process, per generation: count, total and
    longest (ms), from ``gc.callbacks``. A full collection of a node process (about
    110 000 tracked objects: rclpy, numpy, scipy, OpenCV) takes 25-30 ms in an idle
    process here and 35-65 ms measured in the running cell, one to two camera periods;
    ``run_node`` freezes the start-up objects so that one looks only at what came after."""

    def __init__(self):
        self._t0 = None
        self.reset()
        gc.callbacks.append(self._on_gc)

    def reset(self) -> None:
        """Forget the pauses so far (``run_node``: the start-up's own collection)."""
        self.count = [0, 0, 0]
        self.total_s = [0.0, 0.0, 0.0]
        self.max_s = [0.0, 0.0, 0.0]

    def _on_gc(self, phase, info):
        if phase == 'start':
            self._t0 = time.perf_counter()
        elif self._t0 is not None:
            g = min(int(info.get('generation', 0)), 2)
            d = time.perf_counter() - self._t0
            self._t0 = None
            self.count[g] += 1
            self.total_s[g] += d
            self.max_s[g] = max(self.max_s[g], d)

    def summary(self) -> dict:
        return {
            f'gen{g}': {
                'n': self.count[g],
                'total_ms': round(self.total_s[g] * 1e3, 2),
                'max_ms': round(self.max_s[g] * 1e3, 3),
            }
            for g in range(3)
        }


_GC_PAUSES = None


def gc_pauses() -> GcPauses:
    """This process's ``GcPauses`` (installed on the first call)."""
    global _GC_PAUSES
    if _GC_PAUSES is None:
        _GC_PAUSES = GcPauses()
    return _GC_PAUSES
