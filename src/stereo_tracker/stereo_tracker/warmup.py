"""Compile the tracker's numba kernels once, at set-up (``make warm`` runs this, with the
other packages' warm-ups): the line following of ``detect`` and the closest-point search
of ``shape`` are ``cache=True``, so a new tracker process loads the machine code instead
of compiling it on its first image."""
from __future__ import annotations


def main() -> int:
    import time

    import numpy as np

    from .detect import warm
    from .shape import _closest_params
    t0 = time.perf_counter()
    warm()
    pts = np.linspace(0.0, 1.0, 12).reshape(4, 3)
    _closest_params(pts, np.arange(4.0), pts[:2] + 0.1)
    print(f'stereo_tracker kernels ready ({time.perf_counter() - t0:.1f} s)')
    return 0


if __name__ == '__main__':
    raise SystemExit(main())
