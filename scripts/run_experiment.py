#!/usr/bin/env python3
"""One closed-loop insertion in one process, without ROS.

    scripts/run_experiment.py --scene FILE [--strategy none|tip|base|fused] [--out DIR]
                              [--truth-tracking] [--seed N] [--camera-rate HZ]
                              [--control-rate HZ] [--max-time S] [--pre-insert M]

Composes the cores: phantom truth, rendered images, tracker, model update, controller,
driver (sim_phantom.closed_loop). Deterministic for a seed. Writes DIR/result.json
(final lateral and axial error of the true tip against the target, the lateral distance
between the tip axis and the target over time, the K_T estimate and d_m over time, run
time) and DIR/result.png in the style of the paper's Fig. 3. ``--truth-tracking``
feeds the true tip and shape with Gaussian noise instead of images (fast sweeps).
``--pre-insert`` (m, default 0.005): straight insertion before the controller starts,
the paper's protocol (section IV-C).
"""

from __future__ import annotations

import argparse
import json
import pathlib
import sys

ROOT = pathlib.Path(__file__).resolve().parents[1]


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('--scene', default=str(ROOT / 'config' / 'scenes' / 'default.yaml'))
    ap.add_argument('--strategy', choices=('none', 'tip', 'base', 'fused'), default=None)
    ap.add_argument('--out', default='')
    ap.add_argument('--truth-tracking', action='store_true')
    ap.add_argument('--tracking-noise', type=float, default=0.1e-3)
    ap.add_argument('--seed', type=int, default=None)
    ap.add_argument('--camera-rate', type=float, default=None)
    ap.add_argument('--control-rate', type=float, default=None)
    ap.add_argument('--max-time', type=float, default=300.0)
    ap.add_argument('--pre-insert', type=float, default=5e-3)
    ap.add_argument('--quiet', action='store_true')
    args = ap.parse_args(argv)

    from sim_phantom.closed_loop import ClosedLoop, LoopSettings, plot_result
    from sim_phantom.scene import SceneError, load_scene

    try:
        scene = load_scene(args.scene)
    except (SceneError, OSError) as e:
        print(f'run_experiment: {e}', file=sys.stderr)
        return 2
    strategy = args.strategy or scene.controller.get('strategy', 'fused')
    settings = LoopSettings(
        strategy=strategy,
        truth_tracking=args.truth_tracking,
        tracking_noise=args.tracking_noise,
        control_rate=args.control_rate,
        camera_rate=args.camera_rate,
        max_time=args.max_time,
        seed=args.seed,
        pre_insert=args.pre_insert,
    )
    loop = ClosedLoop(scene, settings)
    res = loop.run()
    if not args.quiet:
        print(
            f'{scene.name} / {strategy}{" (truth tracking)" if args.truth_tracking else ""}: '
            f'lateral {res["lateral_mm"]:.2f} mm, axial {res["axial_mm"]:.2f} mm, '
            f'depth {res["depth_mm"]:.1f} mm, K_T {res["k_t_final"]:.0f} (true {res["k_t_true"]:.0f}), '
            f'{res["exit_reason"]}; {res["sim_time_s"]:.1f} s simulated in {res["run_time_s"]:.1f} s'
        )
    if args.out:
        out = pathlib.Path(args.out)
        out.mkdir(parents=True, exist_ok=True)
        (out / 'result.json').write_text(json.dumps(res, indent=1))
        plot_result(res, out / 'result.png')
    return 0


if __name__ == '__main__':
    raise SystemExit(main())
