#!/usr/bin/env python3
"""Benchmark of the controller (issue 5): prints a table and writes JSON.

At N = 32 springs (80 mm inserted straight, 2.5 mm spacing, K_T = 2e4), the median
microseconds of one controller step (``HybridController.step``, strategy ``fused`` in
its task-hierarchy phase: fast Jacobian, its SVD check and the control law of eqs.
13-25), and of its parts: the fast Jacobian alone, the law alone (``task_hierarchy`` on
a fixed Jacobian) and the node's model rebuild from the published state
(``ModelBuilder.build``). Steps interleaved over repetitions (shared, noisy machine).

Target (issue 5): controller_step_us <= 1000. ``realtime_factor_images`` and
``realtime_factor_truth`` are the closed-loop factors of a later issue: null here.
"""
from __future__ import annotations

import argparse
import json
import math
import statistics
import sys
import time

import numpy as np

from needle_controller.control import (ControllerConfig, HybridController, bevel_error,
                                       desired_velocity, sliding_mode, task_hierarchy)
from needle_controller.state import ModelBuilder
from needle_model.demo import insert_straight
from needle_model.jacobian import jacobian_fast

TARGET_STEP_US = 1000.0


def inserted_model(n_springs=32, spacing=2.5e-3, k_t=2e4):
    depth = n_springs * spacing
    for _, _, m in insert_straight(k_t, depth, step=2e-4, spacing=spacing):
        pass
    return m


def _median_us(fn, reps):
    ts = []
    for _ in range(reps):
        t = time.perf_counter()
        fn()
        ts.append((time.perf_counter() - t) * 1e6)
    return statistics.median(ts)


def run(reps=300, rounds=5):
    m = inserted_model()
    if m.n_springs != 32:
        raise RuntimeError(f'expected 32 springs, got {m.n_springs}')
    tip, R = m.tip_pose()
    # target 10 mm off the tip axis, 30 mm ahead, 135 deg from the bevel: eq. 17 phase
    a = math.radians(135.0)
    lateral = R @ np.array([math.sin(a), math.cos(a), 0.0])
    target = tip + 0.03 * R[:, 2] + 0.01 * lateral
    ctrl = HybridController(ControllerConfig(strategy='fused'))
    out = ctrl.step(m, tip, R, target, 1 / 30)
    if out.phase != 'steer':
        raise RuntimeError(f'bench expects the eq. 17 phase, got {out.phase} ({out.reason})')
    J, g = jacobian_fast(m)
    cfg = ctrl.config
    v_d = desired_velocity(R.T @ (target - tip), cfg.speed)
    w_b = sliding_mode(bevel_error(v_d), cfg.omega_z_max)
    d_m = m.mean_displacement()
    builder = ModelBuilder(spacing=2.5e-3)
    rest, normals = m.rest.copy(), m.normals.copy()
    parts = {
        'controller_step_us': lambda: ctrl.step(m, tip, R, target, 1 / 30),
        'jacobian_us': lambda: jacobian_fast(m),
        'law_us': lambda: task_hierarchy(J, g, d_m, v_d, w_b, cfg.lambda_dm, cfg),
        'rebuild_us': lambda: builder.build(rest, normals, m.k_t, m.p_base, m.R_base, tip),
    }
    for fn in parts.values():        # warm-up (numba kernels compile or load from cache)
        fn()
    samples = {k: [] for k in parts}
    for _ in range(rounds):
        for k, fn in parts.items():
            samples[k].append(_median_us(fn, max(1, reps // rounds)))
    res = {k: statistics.median(v) for k, v in samples.items()}
    out = ctrl.step(m, tip, R, target, 1 / 30)
    return {
        'controller_step_us': res['controller_step_us'],
        'realtime_factor_images': None,
        'realtime_factor_truth': None,
        'details': {
            'n_springs': m.n_springs, 'spacing_mm': 2.5, 'k_t': m.k_t, 'strategy': 'fused',
            'phase': out.phase, 'jacobian_us': res['jacobian_us'], 'law_us': res['law_us'],
            'rebuild_us': res['rebuild_us'], 'reps': reps, 'rounds': rounds,
            'node_cycle_us': res['rebuild_us'] + res['controller_step_us'],
        },
        'targets_us': {'controller_step_us': TARGET_STEP_US},
        'met': {'controller_step_us': res['controller_step_us'] <= TARGET_STEP_US},
    }


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--json', help='write the results to this file')
    ap.add_argument('--reps', type=int, default=300)
    args = ap.parse_args(argv)
    r = run(args.reps)
    d = r['details']
    print(f'controller at N = {d["n_springs"]} springs ({d["spacing_mm"]} mm, K_T {d["k_t"]:g}), '
          f'strategy {d["strategy"]}, phase {d["phase"]}')
    print(f'{"item":<38} {"median us":>10}')
    rows = [('controller step (Jacobian + law)', r['controller_step_us']),
            ('  fast Jacobian', d['jacobian_us']), ('  control law (eq. 17)', d['law_us']),
            ('model rebuild from springs (node)', d['rebuild_us']),
            ('node cycle (rebuild + step)', d['node_cycle_us'])]
    for name, v in rows:
        print(f'{name:<38} {v:>10.0f}')
    print(f'target controller step <= {TARGET_STEP_US:g} us: '
          f'{"met" if r["met"]["controller_step_us"] else "NOT met"}')
    if args.json:
        with open(args.json, 'w') as f:
            json.dump(r, f, indent=2)
            f.write('\n')
    return 0


if __name__ == '__main__':
    sys.exit(main())
