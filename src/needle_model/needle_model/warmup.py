"""Compile the numba kernels once, at set-up (``make setup`` runs this).

The kernels are ``cache=True``: the first call on a machine compiles them (tens of
seconds on a loaded 2-core machine, several kernels) and writes the machine code beside
``kernels.py``; every later process loads it in milliseconds. Without this step the first
node to solve the model after a fresh install (the model_update node, the controller)
would stall its first frame by the compile time. Runs every kernel the cell calls: the
model solve, the fast Jacobian and the K_T fit, on a 20 mm insertion.
"""

from __future__ import annotations

import time

PARTS = ('solve', 'jacobian', 'fit')


def warm(parts=PARTS) -> float:
    """Run each kernel of ``parts`` once; returns the seconds it took (compile, or load
    from the cache). The nodes call it at start for the parts they use: with a warm
    cache, loading the machine code still takes 0.35-0.45 s in a new process here (each
    kernel on its first call), which would otherwise fall on the first tracked frames;
    with a cold cache (no ``make warm``) the compile, tens of seconds, happens at the
    node's start rather than in the middle of an insertion."""
    t0 = time.perf_counter()
    from .demo import insert_straight

    for _, _, model in insert_straight(2e4, 0.02, step=1e-3):
        pass
    if 'jacobian' in parts:
        from .jacobian import jacobian

        jacobian(model, 'fast')
    if 'fit' in parts:
        from .estimator import fit_stiffness

        fit_stiffness(model, model.shape(), 1e-4)
    return time.perf_counter() - t0


def main() -> int:
    dt = warm()
    print(f'needle_model kernels ready ({dt:.1f} s)')
    return 0


if __name__ == '__main__':
    raise SystemExit(main())
