"""Compile the controller's numba kernel once, at set-up (``make warm`` runs this, after
``needle_model.warmup``): the law of eq. 17 (``kernels.task_hierarchy``) is
``cache=True``, so a new controller process loads its machine code instead of compiling
it in its first control period."""

from __future__ import annotations

import time

import numpy as np


def warm() -> float:
    """Run the compiled law once (compile, or load from the cache); returns the seconds
    it took. The controller node calls it at start, beside the model's kernels."""
    t0 = time.perf_counter()
    from .control import ControllerConfig, task_hierarchy

    J = np.eye(6)
    task_hierarchy(J, np.ones(6), 1e-3, np.array([0.0, 0.0, 1e-3]), 0.1, 1.0, ControllerConfig())
    return time.perf_counter() - t0


def main() -> int:
    print(f'needle_controller law kernel ready ({warm():.1f} s)')
    return 0


if __name__ == '__main__':
    raise SystemExit(main())
