"""Checks of the values read from a topic, shared by the nodes and start_cell's supervisor
(rclpy-free: cores and scripts import it without ROS).

Each check returns '' when the value is usable, else the reason: what is wrong and what
is allowed, for the caller's refusal (counted, logged throttled, on /diagnostics, the
last good value kept). One rule per input, so the controller and the supervisor that
watches the run refuse the same junk with the same words.

* ``frame_problem``: a header's frame_id against the frame the node works in;
* ``point_problem``: 3 finite coordinates within ``MAX_COORDINATE`` m (a coordinate of
  1e300 m is finite, but an error computed from it overflows);
* ``stiffness_problem``: K_T in (0, ``K_T_MAX``] N/m^2 (the model needs a stiff tissue:
  at K_T = 0 its springs carry no force and the tissue-deformation task has nothing to
  act on; the estimator's own bounds are [1, 1e9]);
* ``header_frame_id``: the frame_id of a serialized stamped message (a raw
  subscription's bytes), for ``frame_problem``.
"""

from __future__ import annotations

import math
import struct

#: the largest K_T accepted (N/m^2), as the model's Tissue allows
K_T_MAX = 1e10
#: the largest coordinate accepted (m): the cell is a metre across
MAX_COORDINATE = 1e3


def frame_problem(what: str, frame: str, expected: str) -> str:
    """'' if ``frame`` is ``expected``, else why ``what`` is refused."""
    if frame == expected:
        return ''
    return f'{what} in frame {frame!r}: allowed {expected!r}'


def point_problem(what: str, xyz) -> str:
    """'' if ``xyz`` is 3 finite numbers within +-``MAX_COORDINATE`` m, else the reason."""
    try:
        v = [float(c) for c in xyz]
    except (TypeError, ValueError):
        return f'{what} is not 3 numbers: allowed 3 finite coordinates (m)'
    if len(v) != 3:
        return f'{what} has {len(v)} coordinates: allowed 3'
    if not all(math.isfinite(c) and abs(c) <= MAX_COORDINATE for c in v):
        return (
            f'{what} ({", ".join(f"{c:g}" for c in v)}) m: allowed 3 finite coordinates '
            f'within +-{MAX_COORDINATE:g} m'
        )
    return ''


def stiffness_problem(k_t) -> str:
    """'' if ``k_t`` is a usable tissue stiffness (0 < K_T <= K_T_MAX N/m^2), else the reason."""
    try:
        k = float(k_t)
    except (TypeError, ValueError):
        return f'K_T = {k_t!r}: allowed a number 0 < K_T <= {K_T_MAX:g} N/m^2'
    if not (math.isfinite(k) and 0.0 < k <= K_T_MAX):
        return f'K_T = {k!r}: allowed 0 < K_T <= {K_T_MAX:g} N/m^2'
    return ''


def header_frame_id(raw: bytes) -> str:
    """The frame_id of a serialized message that starts with a std_msgs/Header (little-
    endian CDR: the 4-byte encapsulation header, the stamp's int32 sec and uint32
    nanosec, then the frame_id as a uint32 length with its NUL and the bytes).
    ValueError if the bytes are not that."""
    raw = memoryview(raw)
    if len(raw) < 16 or bytes(raw[:2]) != b'\x00\x01':
        raise ValueError('not a little-endian CDR message with a header')
    (n,) = struct.unpack_from('<I', raw, 12)
    if n == 0 or 16 + n > len(raw):
        raise ValueError('header frame_id past the end of the message')
    return bytes(raw[16 : 16 + n - 1]).decode(errors='replace')
