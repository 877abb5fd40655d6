#!/usr/bin/env python3
"""PNG plots of a recorded cell run (a rosbag2 bag, mcap or sqlite3).

    scripts/plot_bag.py BAG --out DIR

Writes into DIR:
  lateral_error.png  lateral distance between the target and the true tip axis over
                     time (the paper's Fig. 3), and the axial distance;
  tip_paths.png      tracked, model and true tip paths (both lateral coordinates
                     against depth along the insertion direction);
  stiffness.png      the K_T estimate over time;
  base_twist.png     the commanded base twist (linear mm/s, angular rad/s);
and summary.json (message counts per topic, final errors). Topics missing from the bag
are skipped with a note.
"""
from __future__ import annotations

import argparse
import json
import pathlib
import sys

import numpy as np


def quat_to_z(q):
    x, y, z, w = q.x, q.y, q.z, q.w
    return np.array([2 * (x * z + y * w), 2 * (y * z - x * w), 1 - 2 * (x * x + y * y)])


def read(bag: pathlib.Path) -> dict:
    from rosbags.highlevel import AnyReader
    series = {k: [] for k in ('truth', 'tracked', 'model', 'k', 'twist', 'target')}
    counts: dict[str, int] = {}
    with AnyReader([bag]) as r:
        for con, t_ns, raw in r.messages():
            counts[con.topic] = counts.get(con.topic, 0) + 1
            t = t_ns * 1e-9
            if con.topic == '/phantom/needle_truth':
                m = r.deserialize(raw, con.msgtype)
                if m.poses:
                    p = m.poses[-1]
                    series['truth'].append((t, p.position.x, p.position.y, p.position.z,
                                            *quat_to_z(p.orientation)))
            elif con.topic == '/needle/tracked/tip':
                m = r.deserialize(raw, con.msgtype)
                series['tracked'].append((t, m.pose.position.x, m.pose.position.y, m.pose.position.z))
            elif con.topic == '/needle/model/shape':
                m = r.deserialize(raw, con.msgtype)
                if m.poses:
                    p = m.poses[-1].position
                    series['model'].append((t, p.x, p.y, p.z))
            elif con.topic == '/needle/model/stiffness':
                series['k'].append((t, r.deserialize(raw, con.msgtype).data))
            elif con.topic == '/viper/cmd_twist':
                m = r.deserialize(raw, con.msgtype).twist
                series['twist'].append((t, m.linear.x, m.linear.y, m.linear.z,
                                        m.angular.x, m.angular.y, m.angular.z))
            elif con.topic == '/needle/target':
                m = r.deserialize(raw, con.msgtype).point
                series['target'] = [(t, m.x, m.y, m.z)]
    return {k: np.array(v, dtype=float) for k, v in series.items()} | {'counts': counts}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('bag')
    ap.add_argument('--out', required=True)
    args = ap.parse_args(argv)
    bag = pathlib.Path(args.bag)
    if not (bag / 'metadata.yaml').is_file():
        print(f'plot_bag.py: {bag} is not a closed rosbag2 bag (no metadata.yaml)', file=sys.stderr)
        return 2
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt

    d = read(bag)
    t0 = min((a[0, 0] for k, a in d.items() if k != 'counts' and a.size), default=0.0)
    summary = {'counts': d['counts'], 'plots': [], 'skipped': []}
    truth, target = d['truth'], d['target']
    if truth.size and target.size:
        T = target[0, 1:4]
        p, z = truth[:, 1:4], truth[:, 4:7]
        dvec = T - p
        axial = np.einsum('ij,ij->i', dvec, z)
        lateral = np.linalg.norm(dvec - axial[:, None] * z, axis=1)
        fig, ax = plt.subplots(figsize=(7, 4))
        ax.plot(truth[:, 0] - t0, lateral * 1e3, label='lateral (target to tip axis)')
        ax.plot(truth[:, 0] - t0, axial * 1e3, '--', label='axial (target ahead of tip)')
        ax.set_xlabel('time (s)')
        ax.set_ylabel('distance (mm)')
        ax.grid(True, alpha=0.3)
        ax.legend()
        fig.tight_layout()
        fig.savefig(out / 'lateral_error.png', dpi=120)
        plt.close(fig)
        summary['plots'].append('lateral_error.png')
        summary['final_lateral_mm'] = float(lateral[-1] * 1e3)
        summary['final_axial_mm'] = float(axial[-1] * 1e3)
    else:
        summary['skipped'].append('lateral_error.png (no /phantom/needle_truth or /needle/target)')

    if truth.size:
        p0 = truth[0, 1:4]
        axis = truth[0, 4:7]
        e1 = np.cross(axis, [0, 0, 1.0]) if abs(axis[2]) < 0.9 else np.array([1.0, 0, 0])
        e1 = e1 - (e1 @ axis) * axis
        e1 /= np.linalg.norm(e1)
        e2 = np.cross(axis, e1)
        fig, axs = plt.subplots(1, 2, figsize=(9, 4), sharey=True)
        for name, a, style in (('truth', truth, '-'), ('tracked', d['tracked'], '.'), ('model', d['model'], '--')):
            if not a.size:
                continue
            q = a[:, 1:4] - p0
            depth = q @ axis
            axs[0].plot(q @ e1 * 1e3, depth * 1e3, style, ms=2, label=name)
            axs[1].plot(q @ e2 * 1e3, depth * 1e3, style, ms=2, label=name)
        if target.size:
            q = target[0, 1:4] - p0
            for i, e in enumerate((e1, e2)):
                axs[i].plot(q @ e * 1e3, q @ axis * 1e3, 'r*', ms=12, label='target')
        for i, lab in enumerate(('lateral 1 (mm)', 'lateral 2 (mm)')):
            axs[i].set_xlabel(lab)
            axs[i].grid(True, alpha=0.3)
            axs[i].invert_yaxis()
        axs[0].set_ylabel('depth along the insertion axis (mm)')
        axs[1].legend()
        fig.tight_layout()
        fig.savefig(out / 'tip_paths.png', dpi=120)
        plt.close(fig)
        summary['plots'].append('tip_paths.png')

    if d['k'].size:
        fig, ax = plt.subplots(figsize=(7, 3.5))
        ax.step(d['k'][:, 0] - t0, d['k'][:, 1], where='post')
        ax.set_xlabel('time (s)')
        ax.set_ylabel('K_T estimate (N/m^2)')
        ax.grid(True, alpha=0.3)
        fig.tight_layout()
        fig.savefig(out / 'stiffness.png', dpi=120)
        plt.close(fig)
        summary['plots'].append('stiffness.png')
    else:
        summary['skipped'].append('stiffness.png (no /needle/model/stiffness)')

    tw = d['twist']
    if tw.size:
        fig, axs = plt.subplots(2, 1, figsize=(7, 5), sharex=True)
        for i, lab in enumerate(('v_x', 'v_y', 'v_z')):
            axs[0].plot(tw[:, 0] - t0, tw[:, 1 + i] * 1e3, label=lab)
        for i, lab in enumerate(('w_x', 'w_y', 'w_z')):
            axs[1].plot(tw[:, 0] - t0, tw[:, 4 + i], label=lab)
        axs[0].set_ylabel('mm/s')
        axs[1].set_ylabel('rad/s')
        axs[1].set_xlabel('time (s)')
        for a in axs:
            a.grid(True, alpha=0.3)
            a.legend(ncol=3, fontsize=8)
        fig.tight_layout()
        fig.savefig(out / 'base_twist.png', dpi=120)
        plt.close(fig)
        summary['plots'].append('base_twist.png')
    else:
        summary['skipped'].append('base_twist.png (no /viper/cmd_twist)')
    (out / 'summary.json').write_text(json.dumps(summary, indent=2))
    print(f'plot_bag.py: {len(summary["plots"])} plots in {out}' +
          (f'; skipped: {"; ".join(summary["skipped"])}' if summary['skipped'] else ''))
    return 0


if __name__ == '__main__':
    raise SystemExit(main())
