"""JSON that every reader parses: no NaN, no Infinity (rclpy-free).

Python's ``json.dumps`` writes a non-finite float as the bare word ``NaN`` or
``Infinity``, which is not JSON (RFC 8259): ``jq``, JavaScript and strict parsers refuse
the whole file. ``finite_or_none`` maps every non-finite float (numpy's included) to
None, recursively, and numpy scalars and arrays to Python numbers and lists; ``dumps``
writes that with ``allow_nan=False``, so a value it missed raises instead of being
written as junk.
"""

from __future__ import annotations

import json
import math

import numpy as np


def finite_or_none(obj):
    """``obj`` with every non-finite float replaced by None (dicts, lists and tuples
    walked; numpy scalars and arrays made Python numbers and lists)."""
    if isinstance(obj, dict):
        return {k: finite_or_none(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [finite_or_none(v) for v in obj]
    if isinstance(obj, np.ndarray):
        return finite_or_none(obj.tolist())
    if isinstance(obj, (bool, np.bool_)):
        return bool(obj)
    if isinstance(obj, np.integer):
        return int(obj)
    if isinstance(obj, (float, np.floating)):
        return float(obj) if math.isfinite(obj) else None
    return obj


def dumps(obj, **kwargs) -> str:
    """``json.dumps`` of ``finite_or_none(obj)`` with ``allow_nan=False``."""
    return json.dumps(finite_or_none(obj), allow_nan=False, **kwargs)
