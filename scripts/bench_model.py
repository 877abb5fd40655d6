#!/usr/bin/env python3
"""Benchmark of the needle model (issue 2): prints a table and writes JSON.

For N in {10, 32, 100, 400} springs (80 mm inserted, spacing 80 mm / N, K_T = 1e4):
median microseconds of a full model update (planes converged again after a 0.1 mm
insertion step from the previous state), of the fast Jacobian, of a K_T fit (from
K_T = 1e4 to a shape made with 2e4), and of one dense solve of the same linear system
(N <= 100). Also the log-log exponent of the update over N = 100..400 and the BLAS
info. Medians of repeated runs interleaved, since this machine is shared and noisy:
read the ratios, measured side by side in one run.
"""
from __future__ import annotations

import argparse
import json
import math
import statistics
import time

import numpy as np

from needle_model import banded
from needle_model.estimator import fit_stiffness
from needle_model.jacobian import jacobian_fast
from needle_model.model import Tissue, VirtualSpringsModel
from needle_model.needle import Needle


def inserted_model(N, k_t=1e4, depth=0.08):
    h = depth / N
    L = Needle().length
    m = VirtualSpringsModel(Needle(), Tissue(k_t, np.array([0, 0, L]), np.array([0, 0, 1.0])), spacing=h)
    steps = int(round(depth / 1e-4))
    for k in range(steps):
        m.update(np.array([0, 0, (k + 1) * 1e-4]), np.eye(3))
    return m


def timed(fn, reps):
    out = []
    for _ in range(reps):
        t = time.perf_counter()
        fn()
        out.append(time.perf_counter() - t)
    return statistics.median(out) * 1e6


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument('--json', default='bench_model.json')
    ap.add_argument('--reps', type=int, default=40)
    args = ap.parse_args(argv)
    res = {'update_us': {}, 'jacobian_us': {}, 'fit_us': {}, 'dense_us': {}, 'banded_solve_us': {},
           'update_iterations': {}}
    for N in (10, 32, 100, 400):
        m = inserted_model(N)
        truth = m.copy()
        truth.set_k_t(2e4)
        truth.solve()
        pts = truth.point_at(np.linspace(0.126 - 0.09, 0.126, 30))
        p_next = m.p_base + np.array([0, 0, 1e-4])
        reps = args.reps if N <= 100 else max(5, args.reps // 4)

        def update():
            c = m.copy()
            c.update(p_next, np.eye(3))
            return c
        res['update_iterations'][N] = update().last_info.iterations
        Nn, vals, rhs = m.linear_system()
        res['update_us'][N] = timed(update, reps)
        res['jacobian_us'][N] = timed(lambda: jacobian_fast(m), reps)
        res['fit_us'][N] = timed(lambda: fit_stiffness(m, pts, 0.25e-3), max(3, reps // 4))
        res['banded_solve_us'][N] = timed(lambda: banded.solve_banded(Nn, vals, rhs), reps)
        if N <= 100:
            res['dense_us'][N] = timed(lambda: banded.solve_dense(Nn, vals, rhs), max(5, reps // 2))
    u = res['update_us']
    res['exponent'] = math.log(u[400] / u[100]) / math.log(4.0)
    res['ratios'] = {
        'dense_over_update_32': res['dense_us'][32] / u[32],
        'dense_over_update_100': res['dense_us'][100] / u[100],
        'jacobian_over_update_32': res['jacobian_us'][32] / u[32],
        'fit_over_update_32': res['fit_us'][32] / u[32],
    }
    try:
        from threadpoolctl import threadpool_info
        res['blas'] = [{k: d.get(k) for k in ('internal_api', 'version', 'num_threads', 'architecture')}
                       for d in threadpool_info()]
    except Exception as e:  # pragma: no cover
        res['blas'] = str(e)
    print(f'{"N":>5} {"update us":>10} {"iters":>6} {"jacobian us":>12} {"fit us":>10} '
          f'{"dense us":>10} {"banded us":>10}')
    for N in (10, 32, 100, 400):
        d = res['dense_us'].get(N)
        print(f'{N:5d} {u[N]:10.0f} {res["update_iterations"][N]:6d} {res["jacobian_us"][N]:12.0f} '
              f'{res["fit_us"][N]:10.0f} {"-" if d is None else str(round(d)):>10} {res["banded_solve_us"][N]:10.0f}')
    print(f'exponent (update, N=100..400): {res["exponent"]:.2f}')
    for k, v in res['ratios'].items():
        print(f'{k}: {v:.2f}')
    with open(args.json, 'w') as f:
        json.dump(res, f, indent=2)
    return 0


if __name__ == '__main__':
    raise SystemExit(main())
