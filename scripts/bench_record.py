#!/usr/bin/env python3
"""Benchmark of the recorder's compression and image decimation (a table and JSON).

    scripts/bench_record.py [--duration S] [--repeat N] [--every N] [--configs C ...]
                            [--json FILE]

Live: for each configuration (``none``, ``zstd``, ``lz4``: mcap chunk compression;
``/N``: with ``--image-every N``), the default cell (scripts/start_cell.py, default
scene, its own domain) runs, and once the robot is enabled scripts/record.py records
its default topics for ``--duration`` s with that configuration: the bag's bytes per
second of bag time, the camera images written per second beside those the phantom
published meanwhile (its ``~/stats``; 60 = both 30 Hz cameras: written = published /
N when the recorder keeps up), and the recorder's CPU time per second (its share of one
core; the compression is done in its callbacks). ``--repeat`` runs of every
configuration, alternated; medians.

Offline, on identical content: the first ``none`` bag rewritten with every
configuration (and sqlite3, plain and zstd per message) through the recorder's own
writer (``record.BagRecorder``): the size ratio to the uncompressed bag and the CPU time
of the writing per second of bag (single process, no graph). The live sizes vary a
little with what each run's images show; these ratios do not.

JSON (default bench/record.json): ``live`` and ``offline``, per configuration, with
``bytes_per_s``, ``ratio`` (to ``none``), ``images_per_s``, ``published_images_per_s``
(live), ``cpu_share``; the host's
load average around the runs.
"""

from __future__ import annotations

import argparse
import json
import os
import pathlib
import resource
import shutil
import signal
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / 'scripts'))
sys.path.insert(0, str(ROOT / 'test'))

IMAGE_TOPIC = '/stereo/left/image_raw'
CAMERA_TOPICS = ('/stereo/left/image_raw', '/stereo/right/image_raw')


def configs(every: int) -> list[tuple[str, str, int]]:
    """(name, compression, image_every) of the live runs."""
    out = [(c, c, 1) for c in ('none', 'zstd', 'lz4')]
    return out + [(f'{c}/{every}', c, every) for c in ('none', 'zstd', 'lz4')]


def bag_bytes(path: pathlib.Path) -> int:
    return sum(f.stat().st_size for f in path.rglob('*') if f.is_file())


def bag_facts(path: pathlib.Path) -> dict:
    """Bytes, duration (first to last message, s), messages per topic, from the bag."""
    from rosbags.rosbag2 import Reader

    with Reader(path) as r:
        counts = {c.topic: c.msgcount for c in r.connections}
        duration = r.duration * 1e-9
    return {'bytes': bag_bytes(path), 'duration_s': duration, 'counts': counts}


def children_cpu() -> float:
    ru = resource.getrusage(resource.RUSAGE_CHILDREN)
    return ru.ru_utime + ru.ru_stime


def published_images(probe) -> tuple[float, int] | None:
    """(time, images the phantom has published on both cameras), from its ~/stats."""
    from std_srvs.srv import Trigger

    try:
        st = json.loads(probe.call(Trigger, '/sim_phantom/stats', timeout=10.0).message)
    except Exception:  # noqa: BLE001 - no answer: the column stays empty
        return None
    return time.monotonic(), sum(st['published'].get(t, 0) for t in CAMERA_TOPICS)


def live_run(
    work: pathlib.Path,
    name: str,
    compression: str,
    every: int,
    duration: float,
    domain: int,
    env: dict,
    probe,
) -> dict:
    """The default cell, and the recorder with this configuration once the robot is
    enabled; the recorder's bag facts and CPU time, and the images the phantom
    published per second meanwhile."""
    tag = name.replace('/', '_every')
    log = work / f'cell_{tag}.log'
    cell = subprocess.Popen(
        [
            sys.executable,
            str(ROOT / 'scripts' / 'start_cell.py'),
            '--domain-id',
            str(domain),
            '--quiet',
            '--log-dir',
            str(work / f'logs_{tag}'),
        ],
        env=env,
        stdout=open(log, 'w'),
        stderr=subprocess.STDOUT,
        start_new_session=True,
    )
    bag = work / f'bag_{tag}'
    try:
        end = time.monotonic() + 180.0
        while 'robot enabled' not in log.read_text(errors='replace'):
            if cell.poll() is not None or time.monotonic() > end:
                raise SystemExit(
                    f'bench_record: the cell did not come up ({name}):\n'
                    + '\n'.join(log.read_text(errors='replace').splitlines()[-10:])
                )
            time.sleep(0.2)
        pub0 = published_images(probe)
        cpu0 = children_cpu()
        rec = subprocess.run(
            [
                sys.executable,
                str(ROOT / 'scripts' / 'record.py'),
                str(bag),
                '--compression',
                compression,
                '--image-every',
                str(every),
                '--duration',
                str(duration),
            ],
            env=env,
            capture_output=True,
            text=True,
            timeout=duration + 120,
        )
        cpu = children_cpu() - cpu0  # the recorder only: the cell is not reaped yet
        pub1 = published_images(probe)
        if rec.returncode != 0:
            raise SystemExit(f'bench_record: record.py exited with {rec.returncode}:\n{rec.stderr}')
    finally:
        if cell.poll() is None:
            os.killpg(cell.pid, signal.SIGINT)
            try:
                cell.wait(90)
            except subprocess.TimeoutExpired:
                os.killpg(cell.pid, signal.SIGKILL)
                cell.wait(10)
    facts = bag_facts(bag)
    d = max(facts['duration_s'], 1e-9)
    return {
        'bag': bag,
        'bytes': facts['bytes'],
        'duration_s': round(d, 3),
        'bytes_per_s': facts['bytes'] / d,
        'images_per_s': sum(facts['counts'].get(t, 0) for t in CAMERA_TOPICS) / d,
        'cpu_share': cpu / duration,
        'messages': sum(facts['counts'].values()),
        'published_images_per_s': (
            (pub1[1] - pub0[1]) / (pub1[0] - pub0[0]) if pub0 and pub1 and pub1[0] > pub0[0] else None
        ),
    }


def rewrite(src: pathlib.Path, dst: pathlib.Path, storage: str, compression: str, every: int) -> dict:
    """``src`` written again through record.BagRecorder with this configuration: size,
    CPU time of the writing (the reading not counted), per second of bag."""
    from record import BagRecorder
    from rosbags.rosbag2 import Reader

    clock = time.process_time
    with Reader(src) as r:
        duration = r.duration * 1e-9
        t0 = clock()
        bag = BagRecorder(dst, storage, compression, every)
        for c in r.connections:
            bag.add(c.topic, c.msgtype, c.ext.offered_qos_profiles)
        cpu = clock() - t0
        for c, t, raw in r.messages():
            t0 = clock()
            bag.write(c.topic, t, raw)
            cpu += clock() - t0
        t0 = clock()
        bag.close()
        cpu += clock() - t0
    n_img = sum(bag.counts.get(t, 0) for t in CAMERA_TOPICS)
    size = bag_bytes(dst)
    shutil.rmtree(dst)
    return {
        'bytes': size,
        'bytes_per_s': size / duration,
        'images_per_s': n_img / duration,
        'cpu_share': cpu / duration,
    }


def _fmt(d: dict | None, key: str, scale: float = 1.0, spec: str = '.2f', unit: str = '') -> str:
    return f'{d[key] * scale:{spec}}{unit}' if d and d.get(key) is not None else '-'


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('--duration', type=float, default=20.0, help='seconds recorded per run')
    ap.add_argument('--repeat', type=int, default=1, help='runs of every configuration')
    ap.add_argument('--every', type=int, default=3, help='the --image-every of the decimated runs')
    ap.add_argument('--configs', nargs='+', default=None, help='only these live configurations')
    ap.add_argument('--json', default=str(ROOT / 'bench' / 'record.json'))
    args = ap.parse_args(sys.argv[1:] if argv is None else argv)
    if not (1.0 <= args.duration <= 600.0):
        print(f'bench_record: --duration {args.duration}: allowed 1..600 s', file=sys.stderr)
        return 2
    if not (1 <= args.repeat <= 20) or not (2 <= args.every <= 100):
        print('bench_record: --repeat allowed 1..20, --every allowed 2..100', file=sys.stderr)
        return 2
    table = configs(args.every)
    names = [n for n, _, _ in table]
    if args.configs:
        bad = [c for c in args.configs if c not in names]
        if bad:
            print(f'bench_record: --configs {" ".join(bad)}: allowed {" ".join(names)}', file=sys.stderr)
            return 2
        table = [t for t in table if t[0] in args.configs]

    from rosgraph import Probe, domain_id, graph_env

    domain = domain_id()
    env = graph_env(domain)
    probe = Probe(domain, 'bench_record_probe')
    work = pathlib.Path(tempfile.mkdtemp(prefix='bench_record_'))
    load0 = os.getloadavg()
    runs: dict[str, list[dict]] = {n: [] for n, _, _ in table}
    reference = None
    try:
        for k in range(args.repeat):
            for name, compression, every in table:
                r = live_run(
                    work,
                    f'{name}#{k}' if args.repeat > 1 else name,
                    compression,
                    every,
                    args.duration,
                    domain,
                    env,
                    probe,
                )
                pub = _fmt(r, 'published_images_per_s', spec='.1f')
                print(
                    f'bench_record: {name:>8} run {k + 1}: {r["bytes_per_s"] / 1e6:7.2f} MB/s, '
                    f'{r["images_per_s"]:5.1f} images/s written of {pub} published, '
                    f'recorder {100 * r["cpu_share"]:5.1f} % of a core',
                    flush=True,
                )
                bag = r.pop('bag')
                if name == 'none' and reference is None:
                    reference = bag
                else:
                    shutil.rmtree(bag)
                runs[name].append(r)
        offline = {}
        if reference is not None:
            for name, compression, every in configs(args.every) + [
                ('sqlite3', 'none', 1),
                ('sqlite3+zstd', 'zstd', 1),
            ]:
                storage = 'sqlite3' if name.startswith('sqlite3') else 'mcap'
                offline[name] = rewrite(reference, work / 'rewrite', storage, compression, every)
            base = offline['none']['bytes']
            for v in offline.values():
                v['ratio'] = round(v['bytes'] / base, 4)
    finally:
        probe.close()
        shutil.rmtree(work, ignore_errors=True)
    load1 = os.getloadavg()

    live = {}
    for name, rs in runs.items():
        if rs:
            live[name] = {
                key: statistics.median(r[key] for r in rs)
                for key in ('bytes_per_s', 'images_per_s', 'cpu_share')
            }
            pub = [r['published_images_per_s'] for r in rs if r['published_images_per_s'] is not None]
            live[name]['published_images_per_s'] = statistics.median(pub) if pub else None
            live[name]['runs'] = rs
    if 'none' in live:
        for v in live.values():
            v['ratio'] = round(v['bytes_per_s'] / live['none']['bytes_per_s'], 4)

    print(
        f'\n{"config":>13} | {"live MB/s":>9} | {"ratio":>6} | {"images/s":>8} | {"of pub.":>7} | '
        f'{"rec. CPU":>8} | {"offline MB/s":>12} | {"ratio":>6} | {"write CPU":>9}'
    )
    print('-' * 108)
    for name in list(live) + [n for n in offline if n not in live]:
        a, b = live.get(name), offline.get(name)
        print(
            f'{name:>13} | {_fmt(a, "bytes_per_s", 1e-6):>9} | {_fmt(a, "ratio", spec=".3f"):>6} | '
            f'{_fmt(a, "images_per_s", spec=".1f"):>8} | '
            f'{_fmt(a, "published_images_per_s", spec=".1f"):>7} | '
            f'{_fmt(a, "cpu_share", 100, ".1f", " %"):>8} | '
            f'{_fmt(b, "bytes_per_s", 1e-6):>12} | {_fmt(b, "ratio", spec=".3f"):>6} | '
            f'{_fmt(b, "cpu_share", 100, ".1f", " %"):>9}'
        )
    out = {
        'duration_s': args.duration,
        'repeat': args.repeat,
        'every': args.every,
        'host': {
            'cpus': os.cpu_count(),
            'loadavg_before': [round(x, 2) for x in load0],
            'loadavg_after': [round(x, 2) for x in load1],
        },
        'live': live,
        'offline': offline,
    }
    path = pathlib.Path(args.json)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(out, indent=2) + '\n')
    print(f'\nbench_record: wrote {path}')
    return 0


if __name__ == '__main__':
    raise SystemExit(main())
