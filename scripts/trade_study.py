#!/usr/bin/env python3
"""Speed-accuracy trade study of the cell: ``trade_study.py --out DIR``.

Writes DIR/trade.md, DIR/model_pareto.png, DIR/closed_loop.png, DIR/results.json and
DIR/model_table.json (the table ``needle_model.selection`` reads; the committed copy is
``bench/trade/model_table.json``). Every run goes through ``sim_phantom.sweep.run_sweep``
(local worker processes, ``--workers N``; a Dask cluster with ``--scheduler
tcp://HOST:PORT``), cached under DIR/cache (``--cache``): a rerun computes only what
changed (new cases, or edited code). ``--quick`` is the CI size (< 3 min on 2 cores).

Model level (against the phantom's truth, the paper's scenes):

* The truth (``TruthPhysics``, the scene's 0.5 mm springs, its true K_T) is pushed by a
  pure insertion of the base in 0.25 mm steps until its tip is D deep. The cell's model
  gets that base-pose history with the truth's tip as the measured tip at every step
  (``cut_rule='given'``, K_T = the true value: the model's own error, not the estimator's).
* Prediction: from D, both are moved 5 mm further by the same base motion without
  feeding the model any tip (its cut rule switches to ``sharp_edge``: it cuts where its
  own predicted bevel edge goes). Two motions: ``insert`` (pure insertion) and
  ``lateral`` (insertion plus 1 mm of base translation along base x and 1 deg of base
  rotation about base y over the 5 mm: a base-manipulation step, loads the springs).
  The error is the tip distance truth - model at the end (mm); a configuration's error
  is the max over scenes, depths and motions (``err_max``, what the selection uses) and
  the mean (``err_mean``).
* Cost = time per control step: the median of ``model.update`` over the last 12 history
  steps plus the median of one Jacobian (``jacobian_fast`` or ``jacobian_fd``) at D.
* Spring weight rule: the model has only the dual-cell (composite midpoint) rule. The
  study adds ``uniform`` (every spring carries l_i = spacing, the tip's partial interval
  dropped), implemented here by a subclass that scales ``spring_stiffness`` by
  spacing / l_dual (the compiled solver forms K_i l_i from the stiffness and its own
  dual-cell weights, so overriding ``weights`` alone would not reach it).
* Jacobian method: the prediction is the model's (the same for both); the Jacobian's own
  accuracy is given separately as ``jac_lin_um``: |J v dt - actual model tip motion| over
  one 0.5 mm insertion step (um).
* Kinematic model: ``KinematicModel`` with ``natural_curvature(needle, K_T)``, started at
  the truth's tip pose at D, predicting with its constant curvature (base lateral motion
  ignored, by design of that model).

Closed loop (``ClosedLoop``, truth tracking with 0.1 mm noise unless marked ``camera``):
one factor at a time around a baseline (camera 30 Hz, control = camera rate, spacing
2.5 mm, converged planes, 1 mm/s): final lateral and axial targeting error of the true
tip and the cell's compute per simulated second (tracker + model update + controller,
timed by wrapping those three calls of the loop; the simulated world is excluded), and
the whole run's wall time per simulated second.

Extremes: each case runs the model or the controller at a limit and reports what it gives
(finite output, the error raised, the controller's phase/reason).
"""

from __future__ import annotations

import argparse
import json
import math
import os
import pathlib
import statistics
import sys
import time

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[1]
for _p in (
    'src/needle_model',
    'src/sim_phantom',
    'src/needle_controller',
    'src/stereo_tracker',
    'src/viper_driver',
):
    if str(ROOT / _p) not in sys.path:
        sys.path.insert(0, str(ROOT / _p))

SCENES = {
    'paper_aligned': 'config/scenes/paper_aligned.yaml',
    'paper_shifted': 'config/scenes/paper_shifted.yaml',
    'short': 'config/scenes/short.yaml',
}
STEP = 0.25e-3  # base step of the history and of the prediction (m)
HORIZON = 5e-3  # prediction horizon (m of insertion)
TIGHT_MM, LOOSE_MM = 0.005, 0.5  # the tolerances of the selection check


def _scene(name):
    from sim_phantom.scene import load_scene

    return load_scene(ROOT / SCENES.get(name, name))


# ---------------------------------------------------------------------------- model level
def _motion_poses(p, R, motion, n):
    """Base poses of the n prediction steps from (p, R)."""
    from needle_model.frames import exp_so3

    out = []
    for k in range(1, n + 1):
        f = k / n
        dp = R[:, 2] * HORIZON * f
        Rk = R
        if motion == 'lateral':
            dp = dp + R[:, 0] * 1e-3 * f
            Rk = R @ exp_so3(np.array([0.0, math.radians(1.0) * f, 0.0]))
        out.append((p + dp, Rk))
    return out


def truth_run(scene, depth_mm, motion):
    """The truth's base history to tip depth D, its tips, and its tip after the motion."""
    from sim_phantom.physics import TruthPhysics, start_base_pose

    sc = _scene(scene)
    p0, R0 = start_base_pose(sc)
    tr = TruthPhysics(sc, p0, R0)
    D = depth_mm * 1e-3
    n = int(round((sc.insertion.standoff + D) / STEP))
    hist = []
    for k in range(1, n + 1):
        p = p0 + R0[:, 2] * STEP * k
        info = tr.step(p, R0)
        if not info.ok:
            raise RuntimeError(info.reason)
        hist.append((p, R0.copy(), tr.model.tip_position()))
    pred = _motion_poses(hist[-1][0], R0, motion, int(round(HORIZON / STEP)))
    tip_D = tr.tip_pose()
    for p, R in pred:
        info = tr.step(p, R)
        if not info.ok:
            raise RuntimeError(info.reason)
    return {
        'hist': hist,
        'pred': pred,
        'tip_D': tip_D,
        'tip_end': tr.model.tip_position(),
        'k_t': sc.k_t_at(D),
        'depth': tr.depth,
    }


def _uniform_class():
    from needle_model.model import VirtualSpringsModel

    class UniformWeightsModel(VirtualSpringsModel):
        """l_i = spacing for every spring (see the module docstring)."""

        def spring_stiffness(self):
            k = super().spring_stiffness()
            if k.size == 0:
                return k
            return k * self.spacing / np.maximum(self.weights(), 1e-12)

    return UniformWeightsModel


def build_model(sc, cfg, k_t):
    """The cell's model for a configuration dict (kind, spacing_mm, rule, plane)."""
    from needle_model.model import Tissue, VirtualSpringsModel

    needle = sc.needle_model_needle()
    cls = _uniform_class() if cfg.get('rule', 'dual') == 'uniform' else VirtualSpringsModel
    return cls(
        needle,
        Tissue(k_t, sc.insertion.point, sc.insertion.direction),
        spacing=cfg['spacing_mm'] * 1e-3,
        plane_update=cfg.get('plane', 'converged'),
        cut_rule='given',
    )


def _median_time(f, n=3):
    ts = []
    for _ in range(n):
        t = time.perf_counter()
        f()
        ts.append(time.perf_counter() - t)
    return statistics.median(ts)


def model_case(scene, depth_mm, motion, cfg, cache_dir=None):
    """Prediction error (mm) and cost (ms per control step) of one configuration."""
    import pickle

    from needle_model.jacobian import jacobian_fast, jacobian_fd
    from needle_model.kinematic import KinematicModel, natural_curvature
    from sim_phantom.sweep import cache_key, code_version

    T = None
    if cache_dir:
        key = cache_key(truth_run, dict(scene=scene, depth_mm=depth_mm, motion=motion), code_version())
        p = pathlib.Path(cache_dir) / f'truth-{key}.pkl'
        if p.exists():
            T = pickle.loads(p.read_bytes())
    if T is None:
        T = truth_run(scene, depth_mm, motion)
    sc = _scene(scene)
    out = {'scene': scene, 'depth_mm': depth_mm, 'motion': motion, **cfg}
    if cfg['kind'] == 'kinematic':
        kin = KinematicModel(sc.needle_model_needle(), natural_curvature(sc.needle_model_needle(), T['k_t']))
        p, R, _ = T['hist'][-1]
        kin.p_base, kin.R_base = p.copy(), R.copy()
        kin.p_tip, kin.R_tip = T['tip_D'][0].copy(), T['tip_D'][1].copy()
        kin.inserted = T['depth']
        ts = []
        for pp, RR in T['pred']:
            t = time.perf_counter()
            kin.update(pp, RR)
            kin.jacobian()
            ts.append(time.perf_counter() - t)
        out['cost_ms'] = statistics.median(ts) * 1e3
        out['err_mm'] = float(np.linalg.norm(kin.tip_position() - T['tip_end'])) * 1e3
        out['jac_lin_um'] = float('nan')
        return out
    m = build_model(sc, cfg, T['k_t'])
    ts = []
    for p, R, tip in T['hist']:
        t = time.perf_counter()
        m.update(p, R, measured_tip=tip)
        ts.append(time.perf_counter() - t)
    jac = jacobian_fd if cfg.get('jac', 'fast') == 'fd' else jacobian_fast
    t_jac = _median_time(lambda: jac(m))
    out['cost_ms'] = (statistics.median(ts[-12:]) + t_jac) * 1e3
    out['update_ms'] = statistics.median(ts[-12:]) * 1e3
    out['jac_ms'] = t_jac * 1e3
    out['n_springs'] = m.n_springs
    # the Jacobian's own accuracy: one insertion step predicted linearly
    J, _ = jac(m)
    w = m.copy()
    w.cut_rule = 'sharp_edge'
    tip0, R_tip0 = w.tip_pose()
    step = np.array([0.1e-3, 0.0, 0.5e-3, 0.0, math.radians(0.2), 0.0])
    w.move_base(step, 1.0)
    out['jac_lin_um'] = float(np.linalg.norm(J[:3] @ step - R_tip0.T @ (w.tip_position() - tip0))) * 1e6
    m.cut_rule = 'sharp_edge'
    for p, R in T['pred']:
        m.update(p, R)
    out['err_mm'] = float(np.linalg.norm(m.tip_position() - T['tip_end'])) * 1e3
    return out


def model_configs(quick):
    cfgs = []
    sp_all = (1.0, 2.5, 5.0, 10.0) if quick else (0.5, 1.0, 1.5, 2.5, 4.0, 5.0, 7.5, 10.0)
    for sp in sp_all:
        cfgs.append(
            {'kind': 'springs', 'spacing_mm': sp, 'rule': 'dual', 'plane': 'converged', 'jac': 'fast'}
        )
    alt = (2.5,) if quick else (1.0, 2.5, 5.0)
    for sp in alt:
        cfgs.append(
            {'kind': 'springs', 'spacing_mm': sp, 'rule': 'uniform', 'plane': 'converged', 'jac': 'fast'}
        )
        for pl in ('one_pass', 'frozen'):
            cfgs.append({'kind': 'springs', 'spacing_mm': sp, 'rule': 'dual', 'plane': pl, 'jac': 'fast'})
    for sp in (2.5,) if quick else (1.0, 2.5, 5.0):
        cfgs.append({'kind': 'springs', 'spacing_mm': sp, 'rule': 'dual', 'plane': 'converged', 'jac': 'fd'})
    cfgs.append({'kind': 'kinematic', 'spacing_mm': 0.0, 'rule': '-', 'plane': '-', 'jac': 'analytic'})
    return cfgs


def config_label(c):
    if c['kind'] == 'kinematic':
        return 'kinematic'
    return f'springs {c["spacing_mm"]:g} mm {c["rule"]} {c["plane"]} J:{c["jac"]}'


def aggregate(rows):
    """One row per configuration: cost (median), err_max, err_mean over the cases."""
    by = {}
    for r in rows:
        key = json.dumps({k: r[k] for k in ('kind', 'spacing_mm', 'rule', 'plane', 'jac')}, sort_keys=True)
        by.setdefault(key, []).append(r)
    out = []
    for key, rs in by.items():
        cfg = json.loads(key)
        errs = [r['err_mm'] for r in rs]
        out.append(
            {
                'config': cfg,
                'label': config_label(cfg),
                'cost_ms': statistics.median(r['cost_ms'] for r in rs),
                'err_max_mm': max(errs),
                'err_mean_mm': statistics.fmean(errs),
                'jac_lin_um': max((r['jac_lin_um'] for r in rs), default=float('nan')),
                'cases': len(rs),
                'per_scene': {
                    s: max(r['err_mm'] for r in rs if r['scene'] == s)
                    for s in sorted({r['scene'] for r in rs})
                },
            }
        )
    out.sort(key=lambda r: r['cost_ms'])
    for r in out:  # Pareto: no other row both cheaper and at least as accurate
        r['pareto'] = not any(
            o['cost_ms'] < r['cost_ms'] and o['err_max_mm'] <= r['err_max_mm'] for o in out if o is not r
        )
    return out


# ---------------------------------------------------------------------------- closed loop
def closed_loop_case(
    scene, camera_rate, control_rate, spacing_mm, plane, speed_mm_s, truth_tracking, seed, max_time
):
    from sim_phantom.closed_loop import ClosedLoop, LoopSettings

    sc = _scene(scene)
    v = speed_mm_s * 1e-3
    loop = ClosedLoop(
        sc,
        LoopSettings(
            strategy='fused',
            truth_tracking=truth_tracking,
            camera_rate=camera_rate,
            control_rate=control_rate,
            max_time=max_time,
            seed=seed,
            controller={'speed': v, 'insertion_speed': v},
            updater={'spacing': spacing_mm * 1e-3},
            model={'spacing': spacing_mm * 1e-3, 'plane_update': plane},
        ),
    )
    spent = [0.0]

    def timed(f):
        def g(*a, **k):
            t = time.perf_counter()
            try:
                return f(*a, **k)
            finally:
                spent[0] += time.perf_counter() - t

        return g

    loop.updater.update = timed(loop.updater.update)
    loop.controller.step = timed(loop.controller.step)
    if not truth_tracking:
        loop.tracker.process = timed(loop.tracker.process)
    r = loop.run()
    return {
        'scene': scene,
        'camera_rate': camera_rate,
        'control_rate': control_rate or camera_rate,
        'spacing_mm': spacing_mm,
        'plane': plane,
        'speed_mm_s': speed_mm_s,
        'tracking': 'truth' if truth_tracking else 'camera',
        'seed': seed,
        'lateral_mm': r['lateral_mm'],
        'axial_mm': r['axial_mm'],
        'exit': r['exit_reason'],
        'sim_time_s': r['sim_time_s'],
        'run_time_s': r['run_time_s'],
        'cell_cpu_per_s': spent[0] / max(r['sim_time_s'], 1e-9),
        'wall_per_s': r['run_time_s'] / max(r['sim_time_s'], 1e-9),
    }


def closed_loop_cases(quick):
    base = dict(
        scene='paper_shifted',
        camera_rate=30.0,
        control_rate=None,
        spacing_mm=2.5,
        plane='converged',
        speed_mm_s=1.0,
        truth_tracking=True,
        seed=1,
        max_time=300.0,
    )
    if quick:
        base.update(scene='short', max_time=60.0)
        return [dict(base, camera_rate=10.0), dict(base)]
    var = [
        {},
        {'camera_rate': 10.0},
        {'camera_rate': 60.0},
        {'control_rate': 10.0},
        {'spacing_mm': 1.0},
        {'spacing_mm': 5.0},
        {'plane': 'one_pass'},
        {'speed_mm_s': 2.0},
        {'truth_tracking': False},
        {'truth_tracking': False, 'camera_rate': 10.0},
    ]
    return [dict(base, **v) for v in var]


# ---------------------------------------------------------------------------- extremes
def _insert_model(k_t=2e4, spacing=2.5e-3, depth=0.03, step=0.5e-3, lateral=0.0, rot_deg=0.0):
    from needle_model.frames import exp_so3
    from needle_model.model import Tissue, VirtualSpringsModel

    L = 0.126
    m = VirtualSpringsModel(tissue=Tissue(k_t, [0, 0, L], [0, 0, 1]), spacing=spacing)
    n = int(round(depth / step))
    for k in range(1, n + 1):
        m.update(np.array([0, 0, k * step]), np.eye(3))
    if lateral or rot_deg:
        for k in range(1, 21):
            m.update(
                np.array([lateral * k / 20, 0, n * step]),
                exp_so3(np.array([0.0, math.radians(rot_deg) * k / 20, 0.0])),
            )
    return m


def extreme_case(name):
    """Run one extreme; returns (what, result text)."""
    from needle_controller.control import ControllerConfig, HybridController, bevel_error, duty_cycle
    from needle_model.errors import ConvergenceError, InvalidInput, InvalidParameter

    def model_res(**kw):
        try:
            m = _insert_model(**kw)
            tip = m.tip_position()
            ok = bool(np.all(np.isfinite(tip)))
            dev = math.hypot(tip[0], tip[1]) * 1e3
            return (
                f'{"finite" if ok else "NOT FINITE"}: {m.n_springs} springs, tip lateral '
                f'{dev:.3f} mm, {m.last_info.iterations} passes'
            )
        except (ConvergenceError, InvalidInput, InvalidParameter, np.linalg.LinAlgError) as e:
            return f'{type(e).__name__}: {e}'

    def ctrl_res(target_tip, cfg=None, strategy='fused'):
        m = _insert_model(depth=0.03)
        tip, R = m.tip_pose()
        target = tip + R @ np.asarray(target_tip, float)
        c = HybridController(ControllerConfig.from_dict(dict(cfg or {}, strategy=strategy)))
        outs = [c.step(m, tip, R, target, 1 / 30) for _ in range(3)]
        o = outs[-1]
        fin = all(np.all(np.isfinite(x.twist)) for x in outs)
        return (
            f'{"finite" if fin else "NOT FINITE"} twist |v| {np.linalg.norm(o.twist[:3]) * 1e3:.3f} mm/s '
            f'|w| {np.linalg.norm(o.twist[3:]):.3f} rad/s, phase {o.phase}, dc {o.dc:.2f}, '
            f'sigma {o.sigma:.3f}{", reason: " + o.reason if o.reason else ""}'
        )

    cases = {
        'K_T = 1e2 N/m^2 (soft)': lambda: model_res(k_t=1e2),
        'K_T = 1e7 N/m^2 (stiff)': lambda: model_res(k_t=1e7),
        'K_T = 0': lambda: model_res(k_t=0.0),
        'spacing 0.1 mm': lambda: model_res(spacing=0.1e-3, depth=0.01, step=0.1e-3),
        'spacing 10 mm': lambda: model_res(spacing=10e-3),
        'spacing 50 mm (> depth)': lambda: model_res(spacing=50e-3),
        'spacing 0.005 mm (below range)': lambda: model_res(spacing=5e-6),
        'depth 120 mm of 126': lambda: model_res(depth=0.12, step=1e-3),
        'bending: 5 mm lateral base shift at 30 mm': lambda: model_res(lateral=5e-3),
        'bending: 10 deg base tilt at 30 mm': lambda: model_res(rot_deg=10.0),
        'duty cycle DC = 0 (theta_d >= theta_DC)': lambda: (
            f'duty_cycle(pi/2, 4.4, 0.01) = {duty_cycle(math.pi / 2, 4.4, 0.01)[0]:.2f}; '
            + ctrl_res([0.0, -0.03, 0.001], strategy='tip')
        ),
        'duty cycle DC = 1 (target on the axis)': lambda: (
            f'duty_cycle(0, 4.4, 0.01) = {duty_cycle(0.0, 4.4, 0.01)[0]:.2f}; '
            + ctrl_res([0.0, 0.0, 0.03], strategy='tip')
        ),
        'sigma = +pi (target opposite the bevel, +y)': lambda: (
            f'bevel_error -> {bevel_error(np.array([-1e-12, 1.0, 1.0])):+.6f}; '
            + ctrl_res([-1e-9, 0.005, 0.03])
        ),
        'sigma = -pi (+y, other side)': lambda: (
            f'bevel_error -> {bevel_error(np.array([1e-12, 1.0, 1.0])):+.6f}; '
            + ctrl_res([1e-9, 0.005, 0.03])
        ),
        'target behind the tip': lambda: ctrl_res([0.0, -0.002, -0.01]),
        'zero desired velocity (target at the tip)': lambda: ctrl_res([0.0, 0.0, 0.0]),
        'zero desired velocity (speed 0)': lambda: ctrl_res([0.0, -0.002, 0.03], {'speed': 0.0}),
    }
    try:
        res = cases[name]()
    except Exception as e:  # an extreme that raises outside the documented errors
        res = f'UNEXPECTED {type(e).__name__}: {e}'
    return {'case': name, 'result': res}


EXTREMES = [
    'K_T = 1e2 N/m^2 (soft)',
    'K_T = 1e7 N/m^2 (stiff)',
    'K_T = 0',
    'spacing 0.1 mm',
    'spacing 10 mm',
    'spacing 50 mm (> depth)',
    'spacing 0.005 mm (below range)',
    'depth 120 mm of 126',
    'bending: 5 mm lateral base shift at 30 mm',
    'bending: 10 deg base tilt at 30 mm',
    'duty cycle DC = 0 (theta_d >= theta_DC)',
    'duty cycle DC = 1 (target on the axis)',
    'sigma = +pi (target opposite the bevel, +y)',
    'sigma = -pi (+y, other side)',
    'target behind the tip',
    'zero desired velocity (target at the tip)',
    'zero desired velocity (speed 0)',
]


# ---------------------------------------------------------------------------- plots, report
def _plots(out, table, cl):
    import matplotlib

    matplotlib.use('Agg')
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(8, 5.5))
    marks = {'converged': 'o', 'one_pass': 's', 'frozen': '^', '-': '*'}
    for r in table:
        c = r['config']
        col = (
            'k'
            if c['kind'] == 'kinematic'
            else 'tab:red'
            if c['jac'] == 'fd'
            else 'tab:green'
            if c['rule'] == 'uniform'
            else 'tab:blue'
        )
        ax.scatter(
            r['cost_ms'],
            r['err_max_mm'],
            marker=marks.get(c['plane'], 'o'),
            c=col,
            s=60 if r['pareto'] else 25,
            edgecolors='k' if r['pareto'] else 'none',
        )
        ax.annotate(
            r['label']
            .replace('springs ', '')
            .replace(' converged', '')
            .replace(' dual', '')
            .replace(' J:fast', ''),
            (r['cost_ms'], r['err_max_mm']),
            fontsize=6,
            xytext=(3, 2),
            textcoords='offset points',
        )
    p = sorted((r for r in table if r['pareto']), key=lambda r: r['cost_ms'])
    ax.step([r['cost_ms'] for r in p], [r['err_max_mm'] for r in p], where='post', c='grey', lw=0.8)
    ax.set_xscale('log')
    ax.set_yscale('log')
    ax.set_xlabel('time per control step (ms, model update + Jacobian)')
    ax.set_ylabel('tip prediction error over the next 5 mm (mm, max over cases)')
    ax.set_title(
        'Model level: blue dual rule, green uniform rule, red FD Jacobian, black kinematic;\n'
        'o converged, s one pass, ^ frozen planes; outlined: Pareto front',
        fontsize=8,
    )
    fig.tight_layout()
    fig.savefig(out / 'model_pareto.png', dpi=120)
    plt.close(fig)
    fig, ax = plt.subplots(figsize=(8, 5))
    for r in cl:
        lbl = (
            f'{r["tracking"]} cam {r["camera_rate"]:g} ctl {r["control_rate"]:g} '
            f'sp {r["spacing_mm"]:g} {r["plane"]} {r["speed_mm_s"]:g}mm/s'
        )
        ax.scatter(
            r['cell_cpu_per_s'], r['lateral_mm'], c='tab:orange' if r['tracking'] == 'camera' else 'tab:blue'
        )
        ax.annotate(
            lbl, (r['cell_cpu_per_s'], r['lateral_mm']), fontsize=6, xytext=(3, 2), textcoords='offset points'
        )
    ax.set_xscale('log')
    ax.set_xlabel('cell compute per simulated second (s/s: tracker + model update + controller)')
    ax.set_ylabel('final lateral targeting error (mm)')
    ax.set_title('Closed loop (blue: truth tracking 0.1 mm noise, orange: cameras)', fontsize=8)
    fig.tight_layout()
    fig.savefig(out / 'closed_loop.png', dpi=120)
    plt.close(fig)


def selection_check(table, tolerances, scene, depth_mm, cache_dir):
    """Pick the cheapest config per tolerance from this table, re-measure it on a
    validation case (another depth) and report whether it meets the tolerance."""
    from needle_model.selection import choose_from_table

    out = []
    for tol in tolerances:
        cfg, err, cost = choose_from_table(table, tol)
        errs = [model_case(scene, depth_mm, mo, cfg, cache_dir)['err_mm'] for mo in ('insert', 'lateral')]
        out.append(
            {
                'tolerance_mm': tol,
                'config': cfg,
                'label': config_label(cfg),
                'expected_err_mm': err,
                'cost_ms': cost,
                'validation_scene': scene,
                'validation_depth_mm': depth_mm,
                'validation_err_mm': max(errs),
                'meets': max(errs) <= tol,
            }
        )
    return out


def write_report(out, args, table, rows, cl, ext, sel, elapsed):
    scheduler = ', scheduler ' + args.scheduler if args.scheduler else ''
    scenes, depths = sorted({r['scene'] for r in rows}), sorted({r['depth_mm'] for r in rows})
    L = [
        '# Speed-accuracy trade study',
        '',
        f'Generated by `scripts/trade_study.py{" --quick" if args.quick else ""}` in {elapsed:.0f} s '
        f'({args.workers or os.cpu_count()} workers{scheduler}). '
        'Method: the docstring of `scripts/trade_study.py` (summary below).',
        '',
        '## Model level: time per control step vs tip-prediction error over the next 5 mm',
        '',
        'The truth (TruthPhysics, 0.5 mm springs, true K_T) is inserted to depth D; the model gets '
        'its base-pose history with the true tip as measured tip (cut rule `given`, K_T true), '
        'then both move 5 mm further (pure insertion `insert`, and insertion + 1 mm base shift + '
        '1 deg tilt `lateral`) without any tip fed to the model. Error: tip distance at the end; '
        '`err max` over scenes x depths x motions. Cost: median model update + one Jacobian. '
        'Weight rule `uniform` (l_i = spacing) is implemented in the study by a subclass; the model '
        "itself has only `dual` (dual-cell midpoint). `J lin` = the Jacobian's own first-order error "
        'over one 0.5 mm insertion step.',
        '',
        f'Cases: scenes {scenes}, depths {depths} mm, motions insert, lateral.',
        '',
        '![model Pareto](model_pareto.png)',
        '',
        '| configuration | cost (ms/step) | err max (mm) | err mean (mm) | J lin (um) | Pareto |',
        '| --- | ---: | ---: | ---: | ---: | :---: |',
    ]
    for r in table:
        L.append(
            f'| {r["label"]} | {r["cost_ms"]:.3f} | {r["err_max_mm"]:.3f} | {r["err_mean_mm"]:.3f} | '
            f'{r["jac_lin_um"]:.2f} | {"yes" if r["pareto"] else ""} |'
        )
    L += [
        '',
        '## Closed loop: rates, model, speed vs final targeting error and compute',
        '',
        'Fused strategy; one factor at a time around camera 30 Hz, control = camera rate, '
        'spacing 2.5 mm, converged planes, 1 mm/s; `truth` = tracking replaced by the true tip '
        'and shape with 0.1 mm noise, `camera` = rendered images and the stereo tracker. '
        'Cell CPU/s = tracker + model update + controller time per simulated second; wall/s = '
        'the whole run (world simulation included). Final error of the true tip.',
        '',
        '![closed loop](closed_loop.png)',
        '',
        '| scene | tracking | camera Hz | control Hz | spacing mm | planes | speed mm/s '
        '| lateral mm | axial mm | cell CPU/s | wall/s | exit |',
        '| --- | --- | ---: | ---: | ---: | --- | ---: | ---: | ---: | ---: | ---: | --- |',
    ]
    for r in cl:
        L.append(
            f'| {r["scene"]} | {r["tracking"]} | {r["camera_rate"]:g} | {r["control_rate"]:g} | '
            f'{r["spacing_mm"]:g} | {r["plane"]} | {r["speed_mm_s"]:g} | {r["lateral_mm"]:.3f} | '
            f'{r["axial_mm"]:.3f} | {r["cell_cpu_per_s"]:.4f} | {r["wall_per_s"]:.3f} | {r["exit"]} |'
        )
    L += [
        '',
        '## Numerical stability at the extremes',
        '',
        'Model cases: a straight insertion (0.5 mm steps) to 30 mm unless stated; controller cases: '
        'the fused controller (the duty-cycle cases: the tip strategy) on that model at 30 mm, target '
        'given in the tip frame, 3 steps.',
        '',
        '| extreme | what it gives |',
        '| --- | --- |',
    ]
    for e in ext:
        L.append(f'| {e["case"]} | {e["result"].replace("|", "/")} |')
    L += [
        '',
        '## Model selection from this table (`needle_model.selection`)',
        '',
        'Cheapest configuration whose `err max` meets the tolerance, re-measured on a '
        'validation case (another depth, both motions):',
        '',
        '| tolerance mm | chosen | expected err mm | cost ms | validation err mm | meets |',
        '| ---: | --- | ---: | ---: | ---: | :---: |',
    ]
    for s in sel:
        L.append(
            f'| {s["tolerance_mm"]:g} | {s["label"]} | {s["expected_err_mm"]:.3f} | {s["cost_ms"]:.3f} | '
            f'{s["validation_err_mm"]:.3f} ({s["validation_scene"]}, {s["validation_depth_mm"]} mm) | '
            f'{"yes" if s["meets"] else "NO"} |'
        )
    L.append('')
    (out / 'trade.md').write_text('\n'.join(L))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--out', required=True, type=pathlib.Path)
    ap.add_argument('--quick', action='store_true', help='CI size (< 3 min on 2 cores)')
    ap.add_argument('--workers', type=int, default=None, help='local worker processes (default: cores)')
    ap.add_argument('--scheduler', default=None, help='Dask scheduler address tcp://HOST:PORT')
    ap.add_argument('--cache', type=pathlib.Path, default=None, help='cache dir (default DIR/cache)')
    ap.add_argument('--no-progress', action='store_true')
    ap.add_argument('--skip-closed-loop', action='store_true')
    args = ap.parse_args(argv)
    from sim_phantom.sweep import run_sweep

    out = args.out
    out.mkdir(parents=True, exist_ok=True)
    cache = args.cache or out / 'cache'
    kw = dict(workers=args.workers, scheduler=args.scheduler, cache_dir=cache, progress=not args.no_progress)
    t0 = time.perf_counter()
    scenes = ['paper_aligned'] if args.quick else ['paper_aligned', 'paper_shifted']
    depths = [30] if args.quick else [20, 40]
    truths = [
        dict(scene=s, depth_mm=d, motion=mo) for s in scenes for d in depths for mo in ('insert', 'lateral')
    ]
    # the truths, cached under the same keys model_case looks for
    import pickle

    from sim_phantom.sweep import cache_key, code_version

    res = run_sweep(truth_run, truths, label='truth', **kw)
    for t, r in zip(truths, res):
        p = pathlib.Path(cache) / f'truth-{cache_key(truth_run, t, code_version())}.pkl'
        if not p.exists():
            p.write_bytes(pickle.dumps(r))
    cases = [dict(t, cfg=c, cache_dir=str(cache)) for t in truths for c in model_configs(args.quick)]
    rows = run_sweep(model_case, cases, label='model', **kw)
    table = aggregate(rows)
    cl = (
        []
        if args.skip_closed_loop
        else run_sweep(closed_loop_case, closed_loop_cases(args.quick), label='closed loop', **kw)
    )
    ext = run_sweep(extreme_case, [{'name': n} for n in EXTREMES], label='extremes', **kw)
    tols = [TIGHT_MM, LOOSE_MM]
    json.dump(
        {
            'generated_by': 'scripts/trade_study.py' + (' --quick' if args.quick else ''),
            'metric': 'err_max_mm: max tip prediction error over the next 5 mm (mm); cost_ms: '
            'median model update + Jacobian per control step (ms)',
            'rows': table,
        },
        open(out / 'model_table.json', 'w'),
        indent=1,
    )
    sel = selection_check(table, tols, scenes[0], 25 if args.quick else 30, str(cache))
    elapsed = time.perf_counter() - t0
    _plots(out, table, cl)
    json.dump(
        {
            'model_rows': rows,
            'model_table': table,
            'closed_loop': cl,
            'extremes': ext,
            'selection': sel,
            'elapsed_s': elapsed,
            'quick': args.quick,
        },
        open(out / 'results.json', 'w'),
        indent=1,
        default=float,
    )
    write_report(out, args, table, rows, cl, ext, sel, elapsed)
    print(f'wrote {out / "trade.md"} in {elapsed:.0f} s')
    return 0


if __name__ == '__main__':
    sys.exit(main())
