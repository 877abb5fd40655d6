#!/usr/bin/env python3
"""Benchmark of the cell as a ROS 2 graph: prints a table and writes JSON.

    scripts/bench_graph.py [--scene FILE] [--speed X] [--rate HZ] [--repeat N]
                           [--executor events|single|both] [--variant NODE.PARAM=VALUE ...]
                           [--json FILE]

Runs scripts/start_cell.py on the scene (its own domain) and measures, without adding
load to the graph (the probe subscribes to nothing; it calls ``~/stats`` services):
- end-to-end latency from an image's stamp to the twist computed from it: the
  controller times every period a tracked tip triggers (image stamp -> twist
  published, on its clock) and prints them all in its final ``needle_cell_stats`` line;
  median and p95 over the run (ms), and the same for image stamp -> tracked tip (the
  tracker's last 300, the 60 Hz target);
- the achieved rate of every contract topic: the publishers' own counts (``~/stats``,
  sampled every 2 s) over the middle half of the run, per second of simulated time with
  --speed (what a subscriber short of CPU receives is its own load, not the topic's);
- the CPU share of each node process (/proc utime + stime over the run / wall time);
- the real-time factor (simulated / wall time) with --speed.
``--rate HZ`` runs the cameras (and the controller's watchdog) at HZ instead of the
scene's 30 Hz. ``--variant NODE.PARAM=VALUE`` (repeatable) alternates runs of
config/cell.yaml as it is (``base``) with runs of it changed so (``variant``), ``--repeat``
pairs of them, and reports both side by side with the ratio of each pair: on a machine
whose speed drifts within minutes, only such pairs compare two settings.
Beside each run: the machine's stalls (``machine_stalls``) and its speed, a fixed
pure-Python loop timed just before and just after the run (``host_probe_ms``; on this VM
21-24 ms in a fast hour and twice that in a slow one): every stage of the cell slows
with it.
Targets on this 2-core machine: at 30 Hz latency median <= 15 ms and p95 <= 33 ms, no
contract topic below 95 % of its nominal rate; at 60 Hz the tracker's latency
p95 < 50 ms. JSON keys: latency_ms_median, latency_ms_p95, topic_rates,
cpu_share, tracker_latency_ms.
"""

from __future__ import annotations

import argparse
import json
import os
import pathlib
import signal
import subprocess
import sys
import threading
import time

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / 'test'))
NOMINAL = {
    '/stereo/left/image_raw': 30.0,
    '/stereo/right/image_raw': 30.0,
    '/stereo/left/camera_info': 30.0,
    '/stereo/right/camera_info': 30.0,
    '/needle/tracked/shape': 30.0,
    '/needle/tracked/tip': 30.0,
    '/needle/model/springs': 30.0,
    '/needle/model/stiffness': 30.0,
    '/needle/model/shape': 30.0,
    '/viper/cmd_twist': 30.0,
    '/viper/needle_base_pose': 100.0,
    '/joint_states': 100.0,
    '/phantom/needle_truth': 30.0,
}
MODULES = (
    'sim_phantom.phantom_node',
    'viper_driver.driver_node',
    'stereo_tracker.tracker_node',
    'needle_model.model_update_node',
    'needle_controller.controller_node',
)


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


NODE_NAMES = ('sim_phantom', 'viper_driver', 'stereo_tracker', 'model_update', 'needle_controller')


def final_stats(log: pathlib.Path) -> dict:
    """The node's last ``needle_cell_stats {json}`` line (printed on its way out)."""
    from needle_model.edge import STATS_PREFIX

    found = {}
    if log.is_file():
        for line in log.read_text(errors='replace').splitlines():
            if STATS_PREFIX in line:
                try:
                    found = json.loads(line.split(STATS_PREFIX, 1)[1])
                except ValueError:
                    pass
    return found


class StallMeter:
    """How much of the run this machine stalls a sleeping process: a thread of this
    (otherwise idle) process sleeps 2 ms at a time and sums the wake-ups later than a
    camera period. On this VM, idle, such stalls take 5-8 % of the time (41 in 30 s,
    up to 99 ms): a frame exposed during one is either published late (in the latency's
    tail) or lost (off the topic's rate), whatever the software does."""

    def __init__(self, period: float):
        self.period, self.gaps, self.t0, self.t1 = period, [], None, None
        self.intervals = []  # (start, end) of each stall, wall-clock seconds
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, daemon=True)

    def _run(self):
        self.t0 = last = time.monotonic()
        while not self._stop.is_set():
            time.sleep(0.002)
            now = time.monotonic()
            if now - last > self.period:
                self.gaps.append(now - last)
                end = time.time()
                self.intervals.append((end - (now - last), end))
            last = now
        self.t1 = last

    def __enter__(self):
        self._thread.start()
        return self

    def __exit__(self, *exc):
        self._stop.set()
        self._thread.join(1.0)

    def summary(self) -> dict:
        span = (self.t1 or time.monotonic()) - (self.t0 or time.monotonic())
        if not span > 0:
            return {}
        return {
            'over_period_per_s': round(len(self.gaps) / span, 3),
            'time_fraction': round(sum(self.gaps) / span, 4),
            'max_ms': round(max(self.gaps, default=0.0) * 1e3, 1),
            'period_ms': round(self.period * 1e3, 2),
        }


#: a period counts as met by a stall when a stall overlaps the way from its image's
#: stamp to its twist, or ended less than this before its stamp (the backlog after one)
STALL_SHADOW_S = 0.15


def latency_against_stalls(series, intervals, bound_ms: float) -> dict:
    """Split the controller's periods ([wall time of the twist, latency s]) into those a
    stall of the machine met (``STALL_SHADOW_S``) and the others: their count, median
    and p95 (ms), and how many of them took over ``bound_ms`` (``over_bound``)."""
    if not series:
        return {}
    t = np.array([p[0] for p in series])
    lat = np.array([p[1] for p in series]) * 1e3
    met = np.zeros(t.size, bool)
    for s, e in intervals:
        met |= (s < t) & (e + STALL_SHADOW_S > t - lat * 1e-3)

    def part(mask):
        a = lat[mask]
        return {
            'n': int(a.size),
            'p50': round(float(np.percentile(a, 50)), 2) if a.size else None,
            'p95': round(float(np.percentile(a, 95)), 2) if a.size else None,
            'over_bound': int((a > bound_ms).sum()),
        }

    return {
        'met_by_stalls': part(met),
        'clear_of_stalls': part(~met),
        'shadow_s': STALL_SHADOW_S,
        'bound_ms': round(bound_ms, 2),
    }


def host_probe_ms(repeat: int = 5, n: int = 250_000) -> float:
    """The machine's speed as this process sees it: median ms of a fixed pure-Python loop
    (``n`` additions; the cell's nodes are Python-bound the same way)."""
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        acc = 0
        for i in range(n):
            acc += i
        times.append(time.perf_counter() - t0)
    return round(float(np.median(times)) * 1e3, 2)


def parse_variant(items) -> dict:
    """``['node.param=value', ...]`` -> ``{node: {param: value}}`` (values read as YAML:
    numbers, booleans, strings). A malformed item raises ValueError saying which."""
    import yaml

    out: dict = {}
    for item in items or ():
        key, sep, value = item.partition('=')
        node, dot, param = key.partition('.')
        if not sep or not dot or not node or not param or not value:
            raise ValueError(
                f'--variant {item!r}: expected NODE.PARAM=VALUE, e.g. sim_phantom.noise_delay=0.0'
            )
        out.setdefault(node, {})[param] = yaml.safe_load(value)
    return out


def params_file(rate: float | None, out: pathlib.Path, overrides: dict | None = None) -> pathlib.Path:
    """config/cell.yaml, with the camera rate (and the controller's watchdog) at ``rate``
    and ``overrides`` ({node: {param: value}}) applied."""
    import yaml

    d = yaml.safe_load((ROOT / 'config' / 'cell.yaml').read_text())
    if rate:
        for node in ('sim_phantom', 'needle_controller'):
            d.setdefault(node, {'ros__parameters': {}})['ros__parameters']['rate'] = float(rate)
    for node, params in (overrides or {}).items():
        d.setdefault(node, {'ros__parameters': {}})['ros__parameters'].update(params)
    out.write_text(yaml.safe_dump(d))
    return out


def bench_once(scene: str, speed: float, rate: float, executor: str, overrides: dict | None = None) -> dict:
    """One run of the cell on ``scene`` with every node on ``executor`` (and the
    parameter ``overrides``): the result dict."""
    import tempfile

    from rosgraph import Probe, domain_id, graph_env
    from std_srvs.srv import Trigger

    domain = domain_id()
    work = pathlib.Path(tempfile.mkdtemp(prefix='bench_graph_'))
    env = graph_env(
        domain,
        {
            'CELL_BENCH_TAG': str(os.getpid()),
            'NEEDLE_EXECUTOR': executor,
            'NEEDLE_LATENCY_LOG': str(work / 'latency.json'),
        },
    )
    out_json = work / 'result.json'
    nominal = dict(NOMINAL)
    if rate:  # every 30 Hz topic follows the cameras
        nominal.update({t: float(rate) for t, r in NOMINAL.items() if r == 30.0})
    probe_before = host_probe_ms()
    cell = subprocess.Popen(
        [
            sys.executable,
            str(ROOT / 'scripts' / 'start_cell.py'),
            '--scene',
            scene,
            '--domain-id',
            str(domain),
            '--speed',
            str(speed),
            '--json',
            str(out_json),
            '--params',
            str(params_file(rate, work / 'params.yaml', overrides)),
            '--log-dir',
            str(work / 'logs'),
            '--quiet',
        ],
        env=env,
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
        start_new_session=True,
    )
    probe = Probe(domain, 'bench_probe')
    samples: list[tuple[dict, dict]] = []  # ({node: stats}, ...) every 2 s once tracking
    tracker_last, phantom_last = {}, {}
    pids, cpu0, cpu_last, t_cpu0, t_cpu1 = {}, {}, {}, None, None
    wall0 = time.monotonic()
    stalls = StallMeter(1.0 / ((rate or 30.0) * speed)).__enter__()
    try:
        while cell.poll() is None and time.monotonic() - wall0 < 900:
            probe.spin_for(2.0)
            stats = {}
            for n in NODE_NAMES:
                try:
                    stats[n] = json.loads(probe.call(Trigger, f'/{n}/stats', timeout=2.0).message)
                except Exception:  # noqa: BLE001 - not up yet, or gone at the end
                    pass
            if len(stats) < len(NODE_NAMES):
                continue
            if stats['stereo_tracker']['published'].get('/needle/tracked/tip', 0) == 0:
                continue  # measure from the first tracked tip on
            samples.append(stats)
            tracker_last = stats['stereo_tracker']
            phantom_last = stats['sim_phantom']
            if not pids:
                pids = node_pids(os.getpid())
                cpu0 = {n: proc_cpu(p) for n, p in pids.items()}
                cpu_last = dict(cpu0)
                t_cpu0 = time.monotonic()
            for n, p in pids.items():
                try:
                    cpu_last[n] = proc_cpu(p)
                except OSError:
                    pass
            t_cpu1 = time.monotonic()
        cell_out, _ = cell.communicate(timeout=120)
        from sim_phantom.outcome import EXIT_CODES

        if cell.returncode not in EXIT_CODES.values():
            # the cell did not run (configuration, start-up, a dead node): no measurement;
            # any judged outcome of the insertion (reached, missed, ...) is a measured run
            tail = '\n'.join((cell_out or '').strip().splitlines()[-10:])
            raise SystemExit(f'start_cell exited with {cell.returncode}:\n{tail}')
    finally:
        stalls.__exit__()
        if cell.poll() is None:
            os.killpg(cell.pid, signal.SIGINT)
            cell.wait(60)
        probe.close()
    probe_after = host_probe_ms()
    result = json.loads(out_json.read_text()) if out_json.exists() else {}
    ctrl = final_stats(work / 'logs' / 'needle_controller.log')
    try:
        series = json.loads((work / 'latency.json').read_text())
    except (OSError, ValueError):
        series = []
    period_ms = 1e3 / ((rate or 30.0) * speed)
    lat = ctrl.get('latency_ms_run', {'n': 0, 'p50': None, 'p95': None, 'max': None})
    rates = {t: 0.0 for t in nominal}
    if len(samples) >= 3:
        a, b = samples[len(samples) // 4], samples[(3 * len(samples)) // 4]
        if b is a:
            b = samples[-1]
        for t in nominal:
            for n in NODE_NAMES:
                c0, c1 = a[n]['published'].get(t), b[n]['published'].get(t)
                if c0 is not None and c1 is not None and b[n]['time'] > a[n]['time']:
                    rates[t] = max(rates[t], (c1 - c0) / (b[n]['time'] - a[n]['time']) / speed)
    span = (t_cpu1 - t_cpu0) if t_cpu0 and t_cpu1 and t_cpu1 > t_cpu0 else float('nan')
    cpu = {n: (cpu_last[n] - cpu0[n]) / span for n in pids} if pids else {}
    res = {
        'latency_ms_median': lat['p50'],
        'latency_ms_p95': lat['p95'],
        'latency_ms_max': lat['max'],
        'latency_samples': lat['n'],
        'tracker_latency_ms': tracker_last.get('latency_ms'),
        'tracker_processing_ms': tracker_last.get('processing_ms'),
        'tracker_queue_max': tracker_last.get('queue_max'),
        # where the time goes (last 300 frames each, ms): the phantom's physics, render and
        # publication after the stamp; the tracker's image arrival (stamp -> callback),
        # the pair's second image, the wait for the drain, the processing; the tracked
        # tip's arrival at the controller (stamp -> its callback)
        'stages_ms': {
            'phantom_physics': phantom_last.get('physics_ms'),
            'phantom_render': phantom_last.get('render_ms'),
            'phantom_publish': phantom_last.get('publish_ms'),
            'tracker_arrival': tracker_last.get('arrival_ms'),
            'tracker_pair_arrival': tracker_last.get('pair_arrival_ms'),
            'tracker_predetect': tracker_last.get('predetect_ms'),
            'tracker_wait': tracker_last.get('wait_ms'),
            'tracker_processing': tracker_last.get('processing_ms'),
            'tracker_processed': tracker_last.get('processed_ms'),
            'tracker_tip': tracker_last.get('tip_ms'),
            'tracker_tip_publish': tracker_last.get('tip_publish_ms'),
            'tracker_latency': tracker_last.get('latency_ms'),
            'controller_tip_arrival': ctrl.get('tip_arrival_ms'),
            'controller_step': ctrl.get('steps_ms'),
            'controller_step_cpu': ctrl.get('steps_cpu_ms'),
            'controller_status': ctrl.get('status_ms'),
        },
        'controller_step_ms': ctrl.get('step_ms'),
        'controller_periods': ctrl.get('periods'),
        'topic_rates': rates,
        'nominal_rates': nominal,
        'rate_fraction_min': min(rates[t] / nominal[t] for t in nominal) if rates else None,
        'cpu_share': cpu,
        'speed': speed,
        'camera_rate': rate or 30.0,
        'executor': executor,
        # camera frames come at the scene's rate of simulated time: their wall rate over
        # that rate is the real-time factor reached
        'realtime_factor': rates.get('/stereo/left/camera_info', 0.0) * speed / (rate or 30.0),
        'machine_stalls': stalls.summary(),
        'host_probe_ms': {'before': probe_before, 'after': probe_after},
        'overrides': overrides or {},
        # the same latency, the periods a stall met apart from the others
        'latency_vs_stalls': latency_against_stalls(series, stalls.intervals, period_ms),
        'cell': result,
    }
    return res


def report(res: dict) -> None:
    lat = {
        'p50': res['latency_ms_median'],
        'p95': res['latency_ms_p95'],
        'max': res['latency_ms_max'],
        'n': res['latency_samples'],
    }
    print(f'executor {res["executor"]}, camera rate {res["camera_rate"]:g} Hz, speed {res["speed"]:g}')
    print(
        f'latency image stamp -> twist (controller, whole run): median {lat["p50"]} ms, '
        f'p95 {lat["p95"]} ms, max {lat["max"]} ms ({lat["n"]} periods; targets at 30 Hz: 15 / 33)'
    )
    tl = res['tracker_latency_ms'] or {}
    print(
        f'latency image stamp -> tracked tip (tracker, last 300): median {tl.get("p50")} ms, '
        f'p95 {tl.get("p95")} ms (target at 60 Hz: p95 < 50); queue max {res["tracker_queue_max"]}'
    )
    print(
        'stages (median / p95 ms): '
        + ', '.join(f'{k} {v.get("p50")}/{v.get("p95")}' for k, v in res['stages_ms'].items() if v)
    )
    rates, nominal = res['topic_rates'], res['nominal_rates']
    print(f'{"topic":<32} {"Hz":>7} {"nominal":>8} {"ratio":>6}')
    for t in nominal:
        print(f'{t:<32} {rates[t]:7.1f} {nominal[t]:8.1f} {rates[t] / nominal[t]:6.2f}')
    print('CPU share per node:', {n: round(v, 3) for n, v in res['cpu_share'].items()})
    st = res.get('machine_stalls') or {}
    if st:
        print(
            f'machine stalls (a sleeping thread of the bench woken later than a camera period):'
            f' {st["over_period_per_s"]}/s, {st["time_fraction"] * 100:.1f} % of the run, '
            f'longest {st["max_ms"]} ms'
        )
    hp = res.get('host_probe_ms') or {}
    if hp:
        print(f'host probe (fixed Python loop, ms): {hp["before"]} before, {hp["after"]} after')
    vs = res.get('latency_vs_stalls') or {}
    for k in ('met_by_stalls', 'clear_of_stalls'):
        if vs.get(k):
            d = vs[k]
            print(
                f'  periods {k.replace("_", " ")}: {d["n"]}, median {d["p50"]} ms, p95 {d["p95"]} ms, '
                f'over a camera period {d["over_bound"]}'
            )
    print(f'cell: {res["cell"].get("exit_reason")}, lateral {res["cell"].get("lateral_mm")} mm')


def _median(values):
    import statistics

    v = [x for x in values if x is not None]
    return statistics.median(v) if v else None


def paired_ratios(base: list, variant: list, key: str) -> list:
    """variant / base of ``key`` for each pair of runs made one after the other."""
    return [round(v[key] / b[key], 3) for b, v in zip(base, variant) if b.get(key) and v.get(key) is not None]


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('--scene', default=str(ROOT / 'config' / 'scenes' / 'short.yaml'))
    ap.add_argument('--speed', type=float, default=1.0)
    ap.add_argument('--rate', type=float, default=0.0, help="camera rate (Hz; 0: the scene's)")
    ap.add_argument(
        '--executor',
        choices=('events', 'single', 'both'),
        default='events',
        help='executor of every node (NEEDLE_EXECUTOR); both: alternate runs of each',
    )
    ap.add_argument(
        '--variant',
        action='append',
        metavar='NODE.PARAM=VALUE',
        help='alternate runs of config/cell.yaml (base) with runs of it changed so (variant); repeatable',
    )
    ap.add_argument('--repeat', type=int, default=1, help='runs per configuration (alternated)')
    ap.add_argument('--json', default='bench_graph.json')
    args = ap.parse_args(argv)
    try:
        variant = parse_variant(args.variant)
    except ValueError as e:
        ap.error(str(e))
    unknown = sorted(set(variant) - set(NODE_NAMES))
    if unknown:
        ap.error(f'--variant: unknown node {unknown[0]!r}; allowed: {", ".join(NODE_NAMES)}')
    if variant and args.executor == 'both':
        ap.error('--variant and --executor both: compare one thing at a time')
    # (label, executor, overrides) of each configuration, run in turn
    if args.executor == 'both':
        configs = [('events', 'events', {}), ('single', 'single', {})]
    elif variant:
        configs = [('base', args.executor, {}), ('variant', args.executor, variant)]
    else:
        configs = [(args.executor, args.executor, {})]
    runs = {label: [] for label, _, _ in configs}
    for _ in range(max(1, args.repeat)):
        for label, executor, overrides in configs:
            res = bench_once(args.scene, args.speed, args.rate, executor, overrides)
            report(res)
            runs[label].append(res)
    # the first configuration's last run carries the keys of a single run (the headline
    # latencies and rate: medians over that configuration's runs); medians per configuration
    first = configs[0][0]
    out = dict(runs[first][-1])
    if len(configs) > 1 or args.repeat > 1:
        summary = {}
        for k, rs in runs.items():
            summary[k] = {
                key: _median([r[key] for r in rs])
                for key in ('latency_ms_median', 'latency_ms_p95', 'rate_fraction_min')
            }
            summary[k]['cpu_total'] = _median([sum(r['cpu_share'].values()) for r in rs])
            summary[k]['host_probe_ms'] = _median(
                [r['host_probe_ms']['before'] for r in rs] + [r['host_probe_ms']['after'] for r in rs]
            )
            summary[k]['runs'] = len(rs)
        out['by_executor' if args.executor == 'both' else 'by_config'] = summary
        # the headline keys: medians over the runs of the first configuration
        for key in ('latency_ms_median', 'latency_ms_p95', 'rate_fraction_min'):
            out[key] = summary[first][key]
        out['runs'] = {
            k: [
                {
                    key: r[key]
                    for key in (
                        'latency_ms_median',
                        'latency_ms_p95',
                        'rate_fraction_min',
                        'cpu_share',
                        'machine_stalls',
                        'host_probe_ms',
                        'latency_vs_stalls',
                    )
                }
                for r in rs
            ]
            for k, rs in runs.items()
        }
        print(
            f'{"config":<10} {"runs":>4} {"median ms":>10} {"p95 ms":>8} {"min rate":>9} '
            f'{"CPU":>6} {"probe ms":>9}'
        )

        def f(x, d=1):
            return '-' if x is None else f'{x:.{d}f}'

        for k, v in summary.items():
            print(
                f'{k:<10} {v["runs"]:4d} {f(v["latency_ms_median"]):>10} {f(v["latency_ms_p95"]):>8} '
                f'{f(v["rate_fraction_min"], 2):>9} {f(v["cpu_total"], 2):>6} '
                f'{f(v["host_probe_ms"]):>9}'
            )
        if len(configs) > 1:
            (a, _, _), (b, _, overrides) = configs
            pairs = {
                key: paired_ratios(runs[a], runs[b], key) for key in ('latency_ms_median', 'latency_ms_p95')
            }
            out['paired_ratios'] = {'of': f'{b} / {a}', **pairs}
            if overrides:
                out['variant'] = overrides
            print(
                f'{b} / {a}, pair by pair: median '
                + ' '.join(f'{x:.2f}' for x in pairs['latency_ms_median'])
                + ', p95 '
                + ' '.join(f'{x:.2f}' for x in pairs['latency_ms_p95'])
            )
            if args.executor == 'both' and all(summary[k]['latency_ms_median'] for k in ('events', 'single')):
                out['single_over_events_median'] = (
                    summary['single']['latency_ms_median'] / summary['events']['latency_ms_median']
                )
                out['single_over_events_p95'] = (
                    summary['single']['latency_ms_p95'] / summary['events']['latency_ms_p95']
                )
    with open(args.json, 'w') as f:
        json.dump(out, f, indent=2)
    return 0


if __name__ == '__main__':
    raise SystemExit(main())
