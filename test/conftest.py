import math
import warnings

import numpy as np
import pytest
from rosgraph import ros_graph  # noqa: F401  (the graph fixture of every ROS test)

from needle_model.model import Tissue, VirtualSpringsModel
from needle_model.needle import Needle

warnings.filterwarnings('ignore', message='.*sre_(parse|constants).*', category=DeprecationWarning)

L0 = 0.126


def static_model(k_t=1e4, spacing=2.5e-3, depth=0.08, needle=None, rest_offset=None, tol=1e-11):
    """Needle base at the origin along +z, the last ``depth`` embedded, springs at the
    midpoints of intervals of length ``spacing`` with rest points on the axis."""
    needle = needle or Needle(beveled=False)
    L = needle.length
    m = VirtualSpringsModel(
        needle,
        Tissue(k_t, np.array([0, 0, L - depth]), np.array([0, 0, 1.0])),
        spacing=spacing,
        tol=tol,
        max_iter=400,
    )
    n = int(round(depth / spacing))
    s = (np.arange(n) + 0.5) * spacing
    rest = np.column_stack([np.zeros(n), np.zeros(n), L - depth + s])
    if rest_offset is not None:
        rest = rest + rest_offset(s)
    m.set_springs(rest, s, depth)
    m.solve()
    return m


@pytest.fixture
def inserted_80mm():
    """The default needle pushed straight 80 mm into K_T = 2e4 (0.1 mm steps)."""
    from needle_model.demo import insert_straight

    for _, _, model in insert_straight(2e4, 0.08):
        pass
    return model


@pytest.fixture(scope='module')
def cell_state():
    """The controller nodes' test state: 30 mm pushed straight into K_T = 2e4 (0.2 mm
    steps), the tip pose, and a target 20 mm ahead, 6 mm off at 135 deg from the bevel."""
    from needle_model.demo import insert_straight

    for _, _, m in insert_straight(2e4, 0.03, step=2e-4):
        pass
    tip, R = m.tip_pose()
    a = math.radians(135.0)
    target = tip + R @ np.array([0.006 * math.sin(a), -0.006 * math.cos(a), 0.02])
    return m, tip, R, target
