#!/usr/bin/env python3
"""Benchmark of the controller: prints a table and writes JSON.

At N = 32 springs (80 mm inserted straight, 2.5 mm spacing, K_T = 2e4), the median
microseconds of one controller step (``HybridController.step``, strategy ``fused`` in
its task-hierarchy phase: fast Jacobian, its SVD check and the control law of eqs.
13-25), and of its parts: the fast Jacobian alone, the law alone (``task_hierarchy`` on
a fixed Jacobian) and the node's model rebuild from the published state
(``ModelBuilder.build``). Steps interleaved over repetitions (shared, noisy machine).

Closed loop (``sim_phantom.closed_loop``, short scene, strategy ``fused``, to the end of
the insertion): ``realtime_factor_images`` (rendered stereo pair + tracker every frame)
and ``realtime_factor_truth`` (truth tracking) = simulated time / wall time, the best of
``--loop-reps`` runs (the machine is shared: wall time includes other load; the CPU-time
factor, ``process_time``, is given too, with the load average). ``details.loop_ms_per_frame``
splits one camera frame (30 Hz) into render, tracker, model update (springs + K_T fit),
controller, driver (100 Hz sub-steps) and truth physics, from an instrumented run.

Targets: controller_step_us <= 1000; realtime_factor_images >= 3.
"""

from __future__ import annotations

import argparse
import json
import math
import statistics
import sys
import time

import numpy as np

from needle_controller.control import (
    ControllerConfig,
    HybridController,
    bevel_error,
    desired_velocity,
    sliding_mode,
    task_hierarchy,
)
from needle_controller.state import ModelBuilder
from needle_model.demo import insert_straight
from needle_model.jacobian import jacobian_fast

TARGET_STEP_US = 1000.0
TARGET_RT_IMAGES = 3.0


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


def _loop(truth_tracking, instrument=False):
    from sim_phantom.closed_loop import ROOT, ClosedLoop, LoopSettings
    from sim_phantom.scene import load_scene

    scene = load_scene(ROOT / 'config' / 'scenes' / 'short.yaml')
    loop = ClosedLoop(scene, LoopSettings(strategy='fused', truth_tracking=truth_tracking))
    acc = {}
    if instrument:

        def wrap(name, obj, attr):
            fn = getattr(obj, attr)

            def timed(*a, **k):
                t = time.perf_counter()
                try:
                    return fn(*a, **k)
                finally:
                    acc[name] = acc.get(name, 0.0) + time.perf_counter() - t

            setattr(obj, attr, timed)

        if not truth_tracking:
            wrap('render', loop.roi if loop.roi is not None else loop.renderer, 'render')
            wrap('tracker', loop.tracker, 'process')
        wrap('model_update', loop.updater, 'update')
        wrap('controller', loop.controller, 'step')
        wrap('driver', loop.viper, 'step')
        wrap('truth_physics', loop.truth, 'step')
    w0, c0 = time.perf_counter(), time.process_time()
    res = loop.run()
    wall, cpu = time.perf_counter() - w0, time.process_time() - c0
    frames = max(len(loop.log['t']), 1)
    out = {
        'sim_s': res['sim_time_s'],
        'wall_s': wall,
        'cpu_s': cpu,
        'frames': frames,
        'realtime_factor': res['sim_time_s'] / wall,
        'realtime_factor_cpu': res['sim_time_s'] / cpu,
        'lateral_mm': res['lateral_mm'],
        'axial_mm': res['axial_mm'],
        'exit_reason': res['exit_reason'],
    }
    if instrument:
        ms = {k: v / frames * 1e3 for k, v in acc.items()}
        ms['other'] = wall / frames * 1e3 - sum(ms.values())
        ms['total'] = wall / frames * 1e3
        out['ms_per_frame'] = ms
    return out


def loop_bench(reps=2):
    """Best-of-``reps`` real-time factors of the closed loop, and the per-frame split."""
    import os

    res = {}
    for mode, truth in (('images', False), ('truth', True)):
        runs = [_loop(truth) for _ in range(reps)]
        best = max(runs, key=lambda r: r['realtime_factor'])
        best['realtime_factor_runs'] = [r['realtime_factor'] for r in runs]
        res[mode] = best
    res['images']['ms_per_frame'] = _loop(False, instrument=True)['ms_per_frame']
    res['truth']['ms_per_frame'] = _loop(True, instrument=True)['ms_per_frame']
    res['load_average'] = list(os.getloadavg())
    return res


def run(reps=300, rounds=5, loop_reps=2):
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
    for fn in parts.values():  # warm-up (numba kernels compile or load from cache)
        fn()
    samples = {k: [] for k in parts}
    for _ in range(rounds):
        for k, fn in parts.items():
            samples[k].append(_median_us(fn, max(1, reps // rounds)))
    res = {k: statistics.median(v) for k, v in samples.items()}
    out = ctrl.step(m, tip, R, target, 1 / 30)
    lb = loop_bench(loop_reps) if loop_reps > 0 else None
    return {
        'controller_step_us': res['controller_step_us'],
        'realtime_factor_images': lb['images']['realtime_factor'] if lb else None,
        'realtime_factor_truth': lb['truth']['realtime_factor'] if lb else None,
        'closed_loop': lb,
        'details': {
            'n_springs': m.n_springs,
            'spacing_mm': 2.5,
            'k_t': m.k_t,
            'strategy': 'fused',
            'phase': out.phase,
            'jacobian_us': res['jacobian_us'],
            'law_us': res['law_us'],
            'rebuild_us': res['rebuild_us'],
            'reps': reps,
            'rounds': rounds,
            'node_cycle_us': res['rebuild_us'] + res['controller_step_us'],
        },
        'targets_us': {'controller_step_us': TARGET_STEP_US},
        'targets': {'realtime_factor_images': TARGET_RT_IMAGES},
        'met': {
            'controller_step_us': res['controller_step_us'] <= TARGET_STEP_US,
            'realtime_factor_images': (lb['images']['realtime_factor'] >= TARGET_RT_IMAGES) if lb else None,
        },
    }


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--json', help='write the results to this file')
    ap.add_argument('--reps', type=int, default=300)
    ap.add_argument('--loop-reps', type=int, default=2, help='closed-loop runs per mode (0: skip)')
    args = ap.parse_args(argv)
    r = run(args.reps, loop_reps=args.loop_reps)
    d = r['details']
    print(
        f'controller at N = {d["n_springs"]} springs ({d["spacing_mm"]} mm, K_T {d["k_t"]:g}), '
        f'strategy {d["strategy"]}, phase {d["phase"]}'
    )
    print(f'{"item":<38} {"median us":>10}')
    rows = [
        ('controller step (Jacobian + law)', r['controller_step_us']),
        ('  fast Jacobian', d['jacobian_us']),
        ('  control law (eq. 17)', d['law_us']),
        ('model rebuild from springs (node)', d['rebuild_us']),
        ('node cycle (rebuild + step)', d['node_cycle_us']),
    ]
    for name, v in rows:
        print(f'{name:<38} {v:>10.0f}')
    print(
        f'target controller step <= {TARGET_STEP_US:g} us: '
        f'{"met" if r["met"]["controller_step_us"] else "NOT met"}'
    )
    lb = r['closed_loop']
    if lb:
        print(f'closed loop, short scene, fused (load average {lb["load_average"][0]:.1f}):')
        for mode in ('images', 'truth'):
            x = lb[mode]
            print(
                f'  {mode:<7} {x["sim_s"]:.1f} s simulated: {x["realtime_factor"]:.2f}x real time '
                f'(wall; CPU time {x["realtime_factor_cpu"]:.2f}x), lateral {x["lateral_mm"]:.2f} mm'
            )
            print(
                '          ms per 33 ms frame: '
                + ', '.join(f'{k} {v:.2f}' for k, v in x['ms_per_frame'].items())
            )
        print(
            f'target realtime_factor_images >= {TARGET_RT_IMAGES:g}: '
            f'{"met" if r["met"]["realtime_factor_images"] else "NOT met"}'
        )
    if args.json:
        with open(args.json, 'w') as f:
            json.dump(r, f, indent=2)
            f.write('\n')
    return 0


if __name__ == '__main__':
    sys.exit(main())
