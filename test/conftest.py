import warnings

import numpy as np
import pytest

from needle_model.model import Tissue, VirtualSpringsModel
from needle_model.needle import Needle

warnings.filterwarnings('ignore', message='.*sre_(parse|constants).*', category=DeprecationWarning)

L0 = 0.126


def static_model(k_t=1e4, spacing=2.5e-3, depth=0.08, needle=None, rest_offset=None, tol=1e-11):
    """Needle base at the origin along +z, the last ``depth`` embedded, springs at the
    midpoints of intervals of length ``spacing`` with rest points on the axis."""
    needle = needle or Needle(beveled=False)
    L = needle.length
    m = VirtualSpringsModel(needle, Tissue(k_t, np.array([0, 0, L - depth]), np.array([0, 0, 1.0])),
                            spacing=spacing, tol=tol, max_iter=400)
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
