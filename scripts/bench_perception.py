#!/usr/bin/env python3
"""Benchmark of perception (issue 4): prints a table and writes JSON.

Median milliseconds per stereo pair for the tracker (detection, triangulation, fit,
filter) on rendered 640x480 images of the default scene, and per model update with
the K_T fit at 80 mm inserted (the cell's 2.5 mm model, a tracked frame from the
phantom truth with 0.1 mm noise). Targets: tracker <= 10 ms, model update <= 5 ms.
JSON keys: tracker_pair_ms, model_update_ms (+ details).
"""
from __future__ import annotations

import argparse
import json
import pathlib
import statistics
import time

import numpy as np

from needle_model.model_update import ModelUpdater
from sim_phantom.physics import TruthPhysics, start_base_pose
from sim_phantom.scene import load_scene
from stereo_tracker.tracker import bench_tracker

ROOT = pathlib.Path(__file__).resolve().parents[1]
TARGETS = {'tracker_pair_ms': 10.0, 'model_update_ms': 5.0}


def model_update_ms(scene, reps: int) -> tuple[float, dict]:
    ph = TruthPhysics(scene)
    p, R = start_base_pose(scene)
    up = ModelUpdater(scene.needle_model_needle(), scene.insertion.point, scene.insertion.direction)
    rng = np.random.default_rng(scene.seed)
    step = 1e-3 / scene.cameras.rate_hz
    k = 0

    def frame():
        tip = ph.model.tip_position() + rng.normal(0.0, 1e-4, 3)
        pts = ph.inserted_points(2e-3)
        return tip, pts + rng.normal(0.0, 1e-4, pts.shape)
    while ph.depth < 0.08:
        k += 1
        ph.step(p + R[:, 2] * step * k, R)
        if k % 3 == 0:
            up.update(ph.model.p_base, ph.model.R_base, *frame())
    times = []
    fits = 0
    for _ in range(reps):
        k += 1
        ph.step(p + R[:, 2] * step * k, R)
        tip, pts = frame()
        t = time.perf_counter()
        res = up.update(ph.model.p_base, ph.model.R_base, tip, pts)
        times.append(time.perf_counter() - t)
        fits += res.fit is not None
    return statistics.median(times) * 1e3, {'springs': up.model.n_springs, 'fits_in_timed_updates': fits,
                                            'k_t_estimate': up.k_t, 'k_t_true': scene.phantom.layers[0].k_t}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('--json', default='bench_perception.json')
    ap.add_argument('--reps', type=int, default=40)
    ap.add_argument('--scene', default=str(ROOT / 'config' / 'scenes' / 'default.yaml'))
    args = ap.parse_args(argv)
    scene = load_scene(args.scene)
    tracker = bench_tracker(args.reps, scene)
    update, details = model_update_ms(scene, args.reps)
    res = {'tracker_pair_ms': tracker, 'model_update_ms': update, 'details': details,
           'targets_ms': TARGETS}
    res['met'] = {k: res[k] <= v for k, v in TARGETS.items()}
    print(f'{"item":<18} {"median ms":>10} {"target ms":>10} {"met":>5}')
    for key, target in TARGETS.items():
        print(f'{key:<18} {res[key]:10.2f} {target:10.1f} {"yes" if res["met"][key] else "NO":>5}')
    print(f'(model update at 80 mm: {details["springs"]} springs, K_T estimate '
          f'{details["k_t_estimate"]:.0f} vs true {details["k_t_true"]:.0f})')
    with open(args.json, 'w') as f:
        json.dump(res, f, indent=2)
    return 0


if __name__ == '__main__':
    raise SystemExit(main())
