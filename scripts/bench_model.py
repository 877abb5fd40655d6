#!/usr/bin/env python3
"""Benchmark of the needle model: prints a table and writes JSON.

For N in {10, 32, 100, 400} springs (80 mm inserted, spacing 80 mm / N, K_T = 1e4):
median microseconds of a full model update (planes converged again after a 0.1 mm
insertion step from the previous state), of the fast Jacobian, of a K_T fit (from
K_T = 1e4 to a shape made with 2e4), and of one dense solve of the same linear system
(N <= 100). Also the log-log exponent of the update over N = 100..400 and the BLAS
info. Medians over rotations that time every call of every N in turn, since this
machine is shared and noisy: read the ratios, measured side by side in one run. The
targets table checks the ratios at every N.

The model's hot paths are numba kernels: a warm-up call compiles them (or loads them
from numba's cache) before anything is timed; ``jit_warmup_s`` is that first call in
this process, ``jit_first_import_call_s`` the import + first call in a fresh process
with the cache as it is (``warm_cache``) and with an empty one (``cold_cache``).
"""

from __future__ import annotations

import argparse
import json
import math
import os
import statistics
import subprocess
import sys
import tempfile
import time

_t_import = time.perf_counter()
import numpy as np  # noqa: E402

from needle_model import banded  # noqa: E402
from needle_model.estimator import fit_stiffness  # noqa: E402
from needle_model.jacobian import jacobian_fast  # noqa: E402
from needle_model.model import Tissue, VirtualSpringsModel  # noqa: E402
from needle_model.needle import Needle  # noqa: E402

_t_import = time.perf_counter() - _t_import


def inserted_model(N, k_t=1e4, depth=0.08):
    h = depth / N
    L = Needle().length
    m = VirtualSpringsModel(Needle(), Tissue(k_t, np.array([0, 0, L]), np.array([0, 0, 1.0])), spacing=h)
    steps = int(round(depth / 1e-4))
    for k in range(steps):
        m.update(np.array([0, 0, (k + 1) * 1e-4]), np.eye(3))
    return m


def warm_up():
    """One call of every compiled kernel the benchmark times (numba compiles on the first
    call, or loads the machine code from its cache): a short insertion with the bevel
    load on, a Jacobian, a K_T fit and the reference solves. Returns its seconds."""
    t = time.perf_counter()
    m = VirtualSpringsModel(
        Needle(), Tissue(1e4, np.array([0, 0, Needle().length]), np.array([0, 0, 1.0])), spacing=2e-3
    )
    for k in range(80):
        m.update(np.array([0, 0, (k + 1) * 1e-4]), np.eye(3))
    jacobian_fast(m)
    truth = m.copy()
    truth.set_k_t(2e4)
    truth.solve()
    fit_stiffness(m, truth.point_at(np.linspace(0.1, 0.126, 10)), 0.25e-3)
    Nn, vals, rhs = m.linear_system()
    banded.solve_banded(Nn, vals, rhs)
    return time.perf_counter() - t


def first_call_in_fresh_process(cache_dir=None):
    """Import + first-call seconds of ``warm_up`` in a new interpreter; with cache_dir, numba
    caches there (an empty directory: a cold cache, everything compiled)."""
    env = dict(os.environ)
    if cache_dir is not None:
        env['NUMBA_CACHE_DIR'] = cache_dir
    out = subprocess.run(
        [sys.executable, os.path.abspath(__file__), '--warmup-only'],
        env=env,
        capture_output=True,
        text=True,
        check=True,
    ).stdout
    return json.loads(out.strip().splitlines()[-1])


NS = (10, 32, 100, 400)
BURST = 3


def targets(res):
    """The model's speed targets, each with its measured value and whether it is met (the
    ratios at every N, not only at N = 32)."""
    u = res['update_us']
    r = res['ratios']
    rows = [
        ('dense / update at N = 32', r['dense_over_update_32'], '>=', 8.0),
        ('dense / update at N = 100', r['dense_over_update_100'], '>=', 30.0),
    ]
    rows += [(f'jacobian / update at N = {N}', r[f'jacobian_over_update_{N}'], '<=', 3.0) for N in NS]
    rows += [(f'fit / update at N = {N}', r[f'fit_over_update_{N}'], '<=', 15.0) for N in NS]
    rows += [
        ('exponent of update, N = 100..400', res['exponent'], '<=', 1.15),
        ('update at N = 32, us', u[32], '<=', 250.0),
    ]
    return [
        {'target': name, 'value': v, 'bound': f'{op} {b:g}', 'met': bool(v >= b if op == '>=' else v <= b)}
        for name, v, op, b in rows
    ]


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
    ap.add_argument(
        '--reps', type=int, default=16, help='rotations of every timed call (each a burst of 3 kept calls)'
    )
    ap.add_argument(
        '--no-cold',
        action='store_true',
        help='skip the cold-cache compile measurement (a fresh process, ~1 min)',
    )
    ap.add_argument('--warmup-only', action='store_true', help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    if args.warmup_only:
        w = warm_up()
        print(json.dumps({'import_s': _t_import, 'first_call_s': w, 'total_s': _t_import + w}))
        return 0
    # numba: compile (or load from the cache) before anything is timed
    res = {'jit_warmup_s': warm_up(), 'import_s': _t_import}
    import numba

    res['numba'] = numba.__version__
    res['jit_first_import_call_s'] = {'warm_cache': first_call_in_fresh_process()}
    if not args.no_cold:
        with tempfile.TemporaryDirectory() as d:
            res['jit_first_import_call_s']['cold_cache'] = first_call_in_fresh_process(d)
    res.update(
        {
            'update_us': {},
            'jacobian_us': {},
            'fit_us': {},
            'dense_us': {},
            'banded_solve_us': {},
            'update_iterations': {},
        }
    )
    # every timed call of every N in one rotation, repeated: a slow spell of the shared
    # machine then falls on all of them alike, and the ratios (jacobian / update, the
    # exponent over N) are of measurements taken side by side
    cases = {}
    for N in NS:
        m = inserted_model(N)
        truth = m.copy()
        truth.set_k_t(2e4)
        truth.solve()
        pts = truth.point_at(np.linspace(0.126 - 0.09, 0.126, 30))
        p_next = m.p_base + np.array([0, 0, 1e-4])

        def update(m=m, p_next=p_next):
            c = m.copy()
            c.update(p_next, np.eye(3))
            return c

        res['update_iterations'][N] = update().last_info.iterations
        Nn, vals, rhs = m.linear_system()
        fns = {
            'update_us': update,
            'jacobian_us': lambda m=m: jacobian_fast(m),
            'fit_us': lambda m=m, pts=pts: fit_stiffness(m, pts, 0.25e-3),
            'banded_solve_us': lambda a=(Nn, vals, rhs): banded.solve_banded(*a),
        }
        if N <= 100:
            fns['dense_us'] = lambda a=(Nn, vals, rhs): banded.solve_dense(*a)
        cases[N] = fns
    samples = {(N, key): [] for N, fns in cases.items() for key in fns}
    for rep in range(args.reps):
        for N, fns in cases.items():
            for key, fn in fns.items():
                # the slow ones (fit; dense, N = 100) every 4th / 2nd rotation
                if (key == 'fit_us' and rep % 4) or (key == 'dense_us' and rep % 2):
                    continue
                # a short burst: its first call brings the case's data back into the
                # caches the other cases used, and is not kept
                for k in range(BURST + 1):
                    t = time.perf_counter()
                    fn()
                    if k:
                        samples[(N, key)].append(time.perf_counter() - t)
    for (N, key), ts in samples.items():
        res[key][N] = statistics.median(ts) * 1e6
    u = res['update_us']
    res['exponent'] = math.log(u[400] / u[100]) / math.log(4.0)
    res['ratios'] = {}
    for N in NS:
        res['ratios'][f'jacobian_over_update_{N}'] = res['jacobian_us'][N] / u[N]
        res['ratios'][f'fit_over_update_{N}'] = res['fit_us'][N] / u[N]
    for N in (32, 100):
        res['ratios'][f'dense_over_update_{N}'] = res['dense_us'][N] / u[N]
    res['targets'] = targets(res)
    try:
        from threadpoolctl import threadpool_info

        res['blas'] = [
            {k: d.get(k) for k in ('internal_api', 'version', 'num_threads', 'architecture')}
            for d in threadpool_info()
        ]
    except Exception as e:  # pragma: no cover
        res['blas'] = str(e)
    print(
        f'{"N":>5} {"update us":>10} {"iters":>6} {"jacobian us":>12} {"fit us":>10} '
        f'{"dense us":>10} {"banded us":>10}'
    )
    for N in NS:
        d = res['dense_us'].get(N)
        dense = '-' if d is None else str(round(d))
        print(
            f'{N:5d} {u[N]:10.0f} {res["update_iterations"][N]:6d} {res["jacobian_us"][N]:12.0f} '
            f'{res["fit_us"][N]:10.0f} {dense:>10} {res["banded_solve_us"][N]:10.0f}'
        )
    print(f'exponent (update, N=100..400): {res["exponent"]:.2f}')
    fc = res['jit_first_import_call_s']
    print(
        f'numba warm-up in this process: {res["jit_warmup_s"]:.2f} s; fresh process, import + first '
        f'calls: warm cache {fc["warm_cache"]["total_s"]:.2f} s'
        + (f', cold cache {fc["cold_cache"]["total_s"]:.2f} s' if 'cold_cache' in fc else '')
    )
    print(f'{"target":<36} {"measured":>10} {"bound":>8}  met')
    for t in res['targets']:
        print(f'{t["target"]:<36} {t["value"]:10.2f} {t["bound"]:>8}  {"yes" if t["met"] else "NO"}')
    with open(args.json, 'w') as f:
        json.dump(res, f, indent=2)
    return 0


if __name__ == '__main__':
    raise SystemExit(main())
