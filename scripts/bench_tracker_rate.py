#!/usr/bin/env python3
"""Benchmark of the tracker at a camera rate (images at 60 Hz): table and JSON.

    scripts/bench_tracker_rate.py [--rate HZ] [--windows N] [--json FILE]

The phantom at ``--rate`` (default 60 Hz, twice the scene's), the simulated driver
inserting at 2 mm/s (a probe sends the twist), the stereo tracker: each its own process
on a private domain (the graph of test_faults' 60 Hz test, here measured, there
bounded). Per 8 s window, from the nodes' own ``~/stats``: stereo frames published,
pairs processed and dropped, tracked tips, the tracker's latency image stamp -> tracked
tip published (p50 / p95 / max over its last 300 tips), the image's way in (stamp -> its
callback), processing per pair, and the queue's high-water mark. Medians over the
windows are reported. Target on a 2-core machine: latency p95 < 50 ms, the
queue within its size, frames dropped rather than queued. The whole cell at 60 Hz is
``scripts/bench_graph.py --rate 60``. JSON keys: latency_ms_p95, latency_ms_p50,
windows, queue_max, queue_size, frames_per_s, pairs_per_s.
"""

from __future__ import annotations

import argparse
import json
import pathlib
import sys
import tempfile

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / 'test'))
SHORT = ROOT / 'config' / 'scenes' / 'short.yaml'
WINDOW_S = 8.0


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('--rate', type=float, default=60.0, help='camera rate (Hz)')
    ap.add_argument('--windows', type=int, default=3, help='8 s windows measured')
    ap.add_argument('--json', default='bench_tracker_rate.json')
    args = ap.parse_args(argv)

    from rosgraph import RosGraph, TrackerRig

    rows = []
    with RosGraph(tempfile.mkdtemp(prefix='bench_tracker_rate_')) as g:
        rig = TrackerRig(g, SHORT, args.rate, 'bench_probe')
        probe, send, stats = rig.probe, rig.send, rig.stats
        probe.spin_for(4.0, send, 0.02)  # 6 mm in before measuring
        for _ in range(args.windows):
            ph0, tr0 = stats('sim_phantom'), stats('stereo_tracker')
            probe.spin_for(WINDOW_S, send, 0.02)
            ph1, tr1 = stats('sim_phantom'), stats('stereo_tracker')
            frames = ph1['published']['/stereo/left/image_raw'] - ph0['published']['/stereo/left/image_raw']
            c0, c1 = tr0['counters'], tr1['counters']
            rows.append(
                {
                    'frames': frames,
                    'pairs': c1['pairs'] - c0['pairs'],
                    'ok': c1['ok'] - c0['ok'],
                    'dropped': c1['dropped'] - c0['dropped'],
                    'latency_ms': tr1['latency_ms'],
                    'arrival_ms': tr1['arrival_ms'],
                    'processing_ms': tr1['processing_ms'],
                    'queue_max': tr1['queue_max'],
                    'queue_size': tr1['queue_size'],
                }
            )

    def med(key, sub):
        return float(np.median([r[key][sub] for r in rows]))

    res = {
        'rate_hz': args.rate,
        'window_s': WINDOW_S,
        'windows': rows,
        'latency_ms_p50': med('latency_ms', 'p50'),
        'latency_ms_p95': med('latency_ms', 'p95'),
        'queue_max': max(r['queue_max'] for r in rows),
        'queue_size': rows[0]['queue_size'],
        'frames_per_s': float(np.median([r['frames'] for r in rows])) / WINDOW_S,
        'pairs_per_s': float(np.median([r['pairs'] for r in rows])) / WINDOW_S,
    }
    res['met'] = res['latency_ms_p95'] < 50.0 and res['queue_max'] <= res['queue_size']
    print(f'tracker at {args.rate:g} Hz ({len(rows)} windows of {WINDOW_S:g} s)')
    print(
        f'{"window":>6} {"frames":>7} {"pairs":>6} {"dropped":>8} {"tips":>5} {"lat p50":>8} '
        f'{"lat p95":>8} {"arrival p50":>12} {"proc p50":>9} {"queue":>6}'
    )
    for k, r in enumerate(rows):
        print(
            f'{k:6d} {r["frames"]:7d} {r["pairs"]:6d} {r["dropped"]:8d} {r["ok"]:5d} '
            f'{r["latency_ms"]["p50"]:8.1f} {r["latency_ms"]["p95"]:8.1f} '
            f'{r["arrival_ms"]["p50"]:12.1f} {r["processing_ms"]["p50"]:9.1f} '
            f'{r["queue_max"]:3d}/{r["queue_size"]}'
        )
    print(
        f'median latency p50 {res["latency_ms_p50"]:.1f} ms, p95 {res["latency_ms_p95"]:.1f} ms '
        f'(target p95 < 50): {"met" if res["met"] else "NOT met"}; frames {res["frames_per_s"]:.1f}/s, '
        f'pairs processed {res["pairs_per_s"]:.1f}/s'
    )
    with open(args.json, 'w') as f:
        json.dump(res, f, indent=2)
    return 0


if __name__ == '__main__':
    raise SystemExit(main())
