#!/usr/bin/env python3
"""Live terminal view of a running cell.

    scripts/monitor.py [--domain-id N] [--period S] [--once S] [--json FILE]

Every ``--period`` seconds: the rate (Hz, over the last period) and age of the last
message of every contract topic, the latest diagnostics of every node (level, message
and key values), and the latest errors and warnings. Counts are taken with raw
best-effort subscriptions (no deserialisation, compatible with every publisher QoS).
``--once S`` watches for S seconds, prints one report and exits (with ``--json``, the
report as JSON: ``topics`` {rate_hz, age_s, count}, ``nodes``, ``errors``).
"""

from __future__ import annotations

import argparse
import importlib
import json
import os
import sys
import time
from collections import deque

from needle_model.edge import CONTRACT_TOPICS

LEVELS = {0: 'OK', 1: 'WARN', 2: 'ERROR', 3: 'STALE'}


def msg_class(ros_type: str):
    pkg, kind, name = ros_type.split('/')
    return getattr(importlib.import_module(f'{pkg}.{kind}'), name)


class Watch:
    def __init__(self, node, topics):
        from diagnostic_msgs.msg import DiagnosticArray
        from rclpy.qos import QoSProfile, ReliabilityPolicy

        self.node = node
        self.topics = list(topics)
        self.qos = QoSProfile(depth=10, reliability=ReliabilityPolicy.BEST_EFFORT)
        self.stamps = {t: deque(maxlen=2000) for t in self.topics}
        self.subs = {}
        self.nodes: dict[str, dict] = {}
        self.errors: deque = deque(maxlen=10)
        node.create_subscription(DiagnosticArray, '/diagnostics', self._diag, 50)

    def discover(self):
        types = dict(self.node.get_topic_names_and_types())
        for t in self.topics:
            if t not in self.subs and t in types:
                self.subs[t] = self.node.create_subscription(
                    msg_class(types[t][0]),
                    t,
                    lambda _m, t=t: self.stamps[t].append(time.monotonic()),
                    self.qos,
                    raw=True,
                )

    def _diag(self, msg):
        for st in msg.status:
            level = st.level[0] if isinstance(st.level, (bytes, bytearray)) else int(st.level)
            self.nodes[st.name] = {
                'level': LEVELS.get(level, str(level)),
                'message': st.message,
                'values': {kv.key: kv.value for kv in st.values},
                'time': time.monotonic(),
            }
            if level >= 1:
                entry = f'{time.strftime("%H:%M:%S")} {st.name}: {LEVELS.get(level)} {st.message}'
                if not self.errors or self.errors[-1] != entry:
                    self.errors.append(entry)

    def report(self, window: float) -> dict:
        now = time.monotonic()
        topics = {}
        for t in self.topics:
            s = self.stamps[t]
            recent = [x for x in s if now - x <= window]
            topics[t] = {
                'rate_hz': len(recent) / window if window > 0 else 0.0,
                'age_s': (now - s[-1]) if s else None,
                'count': len(s),
            }
        nodes = {
            n: {k: v for k, v in d.items() if k != 'time'} | {'age_s': now - d['time']}
            for n, d in sorted(self.nodes.items())
        }
        return {'topics': topics, 'nodes': nodes, 'errors': list(self.errors)}


def render(rep: dict) -> str:
    lines = [f'{"topic":<34} {"rate Hz":>8} {"age s":>7} {"count":>7}']
    for t, d in rep['topics'].items():
        age = f'{d["age_s"]:7.2f}' if d['age_s'] is not None else '      -'
        lines.append(f'{t:<34} {d["rate_hz"]:8.1f} {age} {d["count"]:7d}')
    lines.append('')
    lines.append(f'{"node":<20} {"level":<6} message / values')
    for n, d in rep['nodes'].items():
        vals = ', '.join(f'{k}={v}' for k, v in list(d['values'].items())[:6])
        lines.append(f'{n:<20} {d["level"]:<6} {d["message"]}  [{vals}]')
    if rep['errors']:
        lines.append('')
        lines.append('latest warnings/errors:')
        lines.extend(f'  {e}' for e in rep['errors'])
    return '\n'.join(lines)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('--domain-id', type=int, default=None)
    ap.add_argument('--period', type=float, default=1.0)
    ap.add_argument('--once', type=float, default=0.0, help='watch S seconds, print once, exit')
    ap.add_argument('--json', default='')
    ap.add_argument('--topics', nargs='+', default=list(CONTRACT_TOPICS))
    args = ap.parse_args(argv)
    if args.domain_id is not None:
        os.environ['ROS_DOMAIN_ID'] = str(args.domain_id)
    os.environ.setdefault('ROS_AUTOMATIC_DISCOVERY_RANGE', 'LOCALHOST')
    import rclpy
    from rclpy.executors import ExternalShutdownException

    rclpy.init()
    node = rclpy.create_node('cell_monitor')
    w = Watch(node, args.topics)
    try:
        start = time.monotonic()
        next_out = start + (args.once if args.once > 0 else args.period)
        next_disc = start
        while rclpy.ok():
            rclpy.spin_once(node, timeout_sec=0.02)
            now = time.monotonic()
            if now >= next_disc:
                w.discover()
                next_disc = now + 0.5
            if now >= next_out:
                window = min(args.period, now - start) if args.once <= 0 else max(now - start - 1.0, 0.5)
                rep = w.report(window)
                if args.once > 0:
                    print(render(rep), flush=True)
                    if args.json:
                        with open(args.json, 'w') as f:
                            json.dump(rep, f, indent=2)
                    break
                sys.stdout.write('\x1b[2J\x1b[H' + render(rep) + '\n')
                sys.stdout.flush()
                next_out = now + args.period
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        node.destroy_node()
        rclpy.try_shutdown()
    return 0


if __name__ == '__main__':
    raise SystemExit(main())
