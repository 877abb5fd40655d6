"""Compile the tracker's numba kernels once, at set-up (``make warm`` runs this, with the
other packages' warm-ups): the ridge, line following and window sums of ``detect`` and
the closest-point search and least-squares solve of ``shape`` are ``cache=True``, so a
new tracker process loads the machine code instead of compiling it on its first image.
The tracker node calls ``warm`` at start, so that the loading does not fall on its first frames either."""

from __future__ import annotations


def warm() -> float:
    """Run each kernel once; the seconds it took (compile, or load from the cache)."""
    import time

    import numpy as np

    from .detect import warm as warm_detect
    from .shape import _closest_params, _solve

    t0 = time.perf_counter()
    warm_detect()
    pts = np.linspace(0.0, 1.0, 12).reshape(4, 3)
    _closest_params(pts, np.arange(4.0), pts[:2] + 0.1)
    _solve(np.linspace(0.0, 1.0, 4), pts, np.ones(4), 3)
    return time.perf_counter() - t0


def main() -> int:
    print(f'stereo_tracker kernels ready ({warm():.1f} s)')
    return 0


if __name__ == '__main__':
    raise SystemExit(main())
