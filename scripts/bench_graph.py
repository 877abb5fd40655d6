#!/usr/bin/env python3
"""Benchmark of the cell as a ROS 2 graph (issue 6): prints a table and writes JSON.

    scripts/bench_graph.py [--scene FILE] [--speed X] [--json FILE]

Runs scripts/start_cell.py on the scene (its own domain) and watches it with a probe:
- end-to-end latency from an image's stamp to the twist computed from it: each
  /viper/cmd_twist received is matched with the newest /needle/tracked/tip received
  before it (the tracker stamps the tip with its images' stamp); latency = twist
  arrival - that stamp (median and p95, ms, while the controller is steering);
- the achieved rate of every contract topic (probe, the middle half of the run; per
  second of simulated time with --speed);
- the CPU share of each node process (/proc utime + stime over the run / wall time);
- the real-time factor (simulated / wall time) with --speed.
Targets at 30 Hz on this 2-core machine: latency median <= 15 ms and p95 <= 33 ms, no
contract topic below 95 % of its nominal rate. JSON keys: latency_ms_median,
latency_ms_p95, topic_rates, cpu_share.
"""
from __future__ import annotations

import argparse
import json
import os
import pathlib
import signal
import subprocess
import sys
import time

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / 'test'))
NOMINAL = {'/stereo/left/image_raw': 30.0, '/stereo/right/image_raw': 30.0,
           '/stereo/left/camera_info': 30.0, '/stereo/right/camera_info': 30.0,
           '/needle/tracked/shape': 30.0, '/needle/tracked/tip': 30.0,
           '/needle/model/springs': 30.0, '/needle/model/stiffness': 30.0,
           '/needle/model/shape': 30.0, '/viper/cmd_twist': 30.0,
           '/viper/needle_base_pose': 100.0, '/joint_states': 100.0,
           '/phantom/needle_truth': 30.0}
MODULES = ('sim_phantom.phantom_node', 'viper_driver.driver_node', 'stereo_tracker.tracker_node',
           'needle_model.model_update_node', 'needle_controller.controller_node')


def proc_cpu(pid: int) -> float:
    """utime + stime of a process, s."""
    with open(f'/proc/{pid}/stat') as f:
        parts = f.read().rsplit(')', 1)[1].split()
    return (int(parts[11]) + int(parts[12])) / os.sysconf('SC_CLK_TCK')


def node_pids(session_pid: int) -> dict[str, int]:
    out = {}
    for d in pathlib.Path('/proc').iterdir():
        if not d.name.isdigit():
            continue
        try:
            cmd = (d / 'cmdline').read_bytes().split(b'\0')
            if os.getsid(int(d.name)) == 0:
                continue
        except (OSError, ProcessLookupError):
            continue
        text = [c.decode(errors='replace') for c in cmd]
        for m in MODULES:
            if m in text:
                try:
                    env = (d / 'environ').read_bytes()
                except OSError:
                    continue
                if f'CELL_BENCH_TAG={session_pid}'.encode() in env:
                    out[m.split('.')[0]] = int(d.name)
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('--scene', default=str(ROOT / 'config' / 'scenes' / 'short.yaml'))
    ap.add_argument('--speed', type=float, default=1.0)
    ap.add_argument('--json', default='bench_graph.json')
    args = ap.parse_args(argv)

    from rclpy.qos import QoSProfile, ReliabilityPolicy
    from rosgraph import Probe, domain_id, graph_env
    domain = domain_id()
    env = graph_env(domain, {'CELL_BENCH_TAG': str(os.getpid())})
    out_json = pathlib.Path(f'/tmp/bench_graph_{os.getpid()}.json')
    cell = subprocess.Popen([sys.executable, str(ROOT / 'scripts' / 'start_cell.py'), '--scene', args.scene,
                             '--domain-id', str(domain), '--speed', str(args.speed), '--json', str(out_json),
                             '--quiet'], env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            text=True, start_new_session=True)
    probe = Probe(domain, 'bench_probe')
    arrivals = {t: [] for t in NOMINAL}
    tips: list[tuple[float, float]] = []          # (arrival, stamp)
    twists: list[tuple[float, bool]] = []         # (arrival, moving)
    qos = QoSProfile(depth=50, reliability=ReliabilityPolicy.BEST_EFFORT)
    from geometry_msgs.msg import PoseStamped, TwistStamped
    import importlib
    subscribed = set()
    pids, cpu0, t_cpu0 = {}, {}, None
    wall0 = time.monotonic()
    try:
        while cell.poll() is None and time.monotonic() - wall0 < 600:
            probe.spin_for(0.1)
            for topic, types in probe.node.get_topic_names_and_types():
                if topic in NOMINAL and topic not in subscribed:
                    subscribed.add(topic)
                    pkg, kind, name = types[0].split('/')
                    cls = getattr(importlib.import_module(f'{pkg}.{kind}'), name)
                    probe.node.create_subscription(cls, topic, lambda _m, t=topic: arrivals[t].append(time.monotonic()),
                                                   qos, raw=True)
            if not pids and len(subscribed) == len(NOMINAL):
                probe.node.create_subscription(
                    PoseStamped, '/needle/tracked/tip',
                    lambda m: tips.append((time.time(), m.header.stamp.sec + m.header.stamp.nanosec * 1e-9)), 10)
                probe.node.create_subscription(
                    TwistStamped, '/viper/cmd_twist',
                    lambda m: twists.append((time.time(), abs(m.twist.linear.z) + abs(m.twist.angular.z) > 0)), 10)
                pids = node_pids(os.getpid())
                cpu0 = {n: proc_cpu(p) for n, p in pids.items()}
                t_cpu0 = time.monotonic()
                cpu_last = dict(cpu0)
            if pids:
                for n, p in pids.items():
                    try:
                        cpu_last[n] = proc_cpu(p)
                    except OSError:
                        pass
                t_cpu1 = time.monotonic()
        cell.communicate(timeout=120)
    finally:
        if cell.poll() is None:
            os.killpg(cell.pid, signal.SIGINT)
            cell.wait(60)
        probe.close()
    result = json.loads(out_json.read_text()) if out_json.exists() else {}
    # latency: each moving twist against the newest tip that arrived before it
    lat = []
    ti = 0
    tips.sort()
    for arr, moving in twists:
        while ti + 1 < len(tips) and tips[ti + 1][0] <= arr:
            ti += 1
        if moving and tips and tips[ti][0] <= arr:
            lat.append((arr - tips[ti][1]) * 1e3)
    lat = np.array(lat)
    rates = {}
    for t, arr in arrivals.items():
        if len(arr) > 4:
            a, b = arr[0] + 0.25 * (arr[-1] - arr[0]), arr[0] + 0.75 * (arr[-1] - arr[0])
            rates[t] = sum(a <= x <= b for x in arr) / max(b - a, 1e-9) / args.speed
        else:
            rates[t] = 0.0                  # per second of simulated time
    span = (t_cpu1 - t_cpu0) if t_cpu0 else float('nan')
    cpu = {n: (cpu_last[n] - cpu0[n]) / span for n in pids} if pids else {}
    res = {
        'latency_ms_median': float(np.median(lat)) if lat.size else None,
        'latency_ms_p95': float(np.percentile(lat, 95)) if lat.size else None,
        'latency_samples': int(lat.size),
        'topic_rates': rates, 'nominal_rates': NOMINAL,
        'rate_fraction_min': min(rates[t] / NOMINAL[t] for t in NOMINAL) if rates else None,
        'cpu_share': cpu, 'speed': args.speed,
        # camera frames come at the scene's rate of simulated time: their wall rate over
        # that rate is the real-time factor reached
        'realtime_factor': rates.get('/stereo/left/camera_info', 0.0) * args.speed / 30.0,
        'cell': result,
    }
    print(f'latency image stamp -> twist: median {res["latency_ms_median"]} ms, p95 {res["latency_ms_p95"]} ms '
          f'({lat.size} samples)')
    print(f'{"topic":<32} {"Hz":>7} {"nominal":>8} {"ratio":>6}')
    for t in NOMINAL:
        print(f'{t:<32} {rates[t]:7.1f} {NOMINAL[t]:8.1f} {rates[t] / NOMINAL[t]:6.2f}')
    print('CPU share per node:', {n: round(v, 3) for n, v in cpu.items()})
    print(f'cell: {result.get("exit_reason")}, lateral {result.get("lateral_mm")} mm')
    with open(args.json, 'w') as f:
        json.dump(res, f, indent=2)
    return 0


if __name__ == '__main__':
    raise SystemExit(main())
