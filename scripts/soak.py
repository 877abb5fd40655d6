#!/usr/bin/env python3
"""Soak test: the whole cell, recording, inserting again and again for M minutes.

    scripts/soak.py --minutes M [--json FILE] [--scenes FILE ...] [--record DIR]
                    [--keep-bag] [--log-dir DIR] [--domain-id N] [--params FILE]

The cell's nodes (sim_phantom, viper_driver, stereo_tracker, model_update,
needle_controller) and the recorder are started once, as scripts/start_cell.py starts
them (own process groups, localhost discovery, the cell's Fast DDS profile), and stay up
for the whole soak: that is what shows a leak. Then the scenes (default: short and
default, in a loop) are run one after the other until M minutes have passed: the robot
is stopped, every node is reset (driver: arm back at the start pose; phantom: the
run's scene reloaded; tracker, model and controller: fresh state), the robot enabled,
and the run lasts until the controller says done (or a time cap, or no progress of the
true depth for 40 s: "stalled", with the controller's phase and the driver's message). The scenes of a
soak must share the insertion, the needle and the controller block (the nodes are
configured once).

Reported (printed, and with --json; keys):

* ``topics``: per contract topic, messages ``published`` (the nodes' own counts: their
  ``~/stats`` at the start of the measured window, their final ``needle_cell_stats``
  line at shutdown), ``recorded`` (the recorder's counts, checked against the bag's
  metadata.yaml) over the same window, and their difference ``lost``. The window opens
  once the recorder records every contract topic and every continuous stream has
  reached it (what is published before is the discovery start-up, excluded and
  reported as ``published_before_window``) and closes when the nodes have stopped
  publishing (the recorder is stopped last; each node once the recorder has caught up
  with it, ``recorder_catch_up_s``, so a message still queued in the recorder when its
  writer exits is not at risk; None for a node the recorder never caught up with, whose
  missing messages are then reported as lost). The opening snapshot asks the recorder
  first, then the nodes: a message in flight then counts as recorded but not published
  in the window, so ``lost`` can only err low, by at most the messages of the snapshot's
  few milliseconds (``snapshot_ms``); it never reports a loss that did not happen.
* ``lost_messages``: {topic: lost} (target: all 0), ``lost_total``.
* ``rss_mb``: per node (recorder included) at start (graph up), warm (after the first
  run: JIT compilation, caches and the shared-memory segments are in use by then) and
  end; ``rss_growth_mb`` = end - warm per node (target: < 20 MB), and
  ``rss_growth_from_start_mb``.
* ``restarts``: every node that died (name, time, exit code); it is restarted, the run
  in progress abandoned and the next one started. Its published counts are then
  incomplete: its topics get ``lost`` = null.
* ``runs``: scene, seconds, end reason, final lateral and axial error of the true tip.
* ``targets``: the soak's targets and whether they are met.

The bag (``--record DIR``, default a new folder in the log folder) is deleted at the
end unless ``--keep-bag`` (30 Hz stereo is 18 MB/s). Exit codes: 0 soak done (targets
met or not: see ``targets``; ``--check`` makes a missed target exit 1), 2 bad arguments
or configuration, 3 the graph did not come up.
"""

from __future__ import annotations

import argparse
import itertools
import json
import math
import os
import pathlib
import shutil
import signal
import sys
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / 'scripts'))

import start_cell as cell  # noqa: E402  (the cell's launch helpers)

EXIT_OK, EXIT_CONFIG, EXIT_STARTUP, EXIT_TARGETS = 0, 2, 3, 1
DEFAULT_SCENES = (
    str(ROOT / 'config' / 'scenes' / 'short.yaml'),
    str(ROOT / 'config' / 'scenes' / 'default.yaml'),
)
RSS_TARGET_MB = 20.0
STALL_S = 40.0  # a run whose true depth does not grow for this long has stalled
#: how long the shutdown waits for the recorder to catch up with a node before stopping it
RECORDER_CATCH_UP_S = 10.0

#: topics published all the time once the graph is up (the window opens once each has
#: reached the recorder); the others (tracked shape/tip) only flow while inserting
CONTINUOUS = (
    '/stereo/left/image_raw',
    '/stereo/right/image_raw',
    '/stereo/left/camera_info',
    '/stereo/right/camera_info',
    '/viper/needle_base_pose',
    '/joint_states',
    '/diagnostics',
    '/phantom/needle_truth',
    '/needle/model/springs',
    '/needle/model/stiffness',
    '/needle/model/shape',
    '/viper/cmd_twist',
)
RESET_ORDER = ('viper_driver', 'sim_phantom', 'stereo_tracker', 'model_update', 'needle_controller')


def parse_args(argv):
    ap = argparse.ArgumentParser(
        description=__doc__.splitlines()[0], formatter_class=argparse.RawDescriptionHelpFormatter
    )
    ap.add_argument('--minutes', type=float, required=True, help='soak length (wall minutes)')
    ap.add_argument('--json', default='', help='write the report here')
    ap.add_argument('--scenes', nargs='+', default=list(DEFAULT_SCENES), help='scenes, in a loop')
    ap.add_argument('--record', default='', help='bag folder (must not exist; default in --log-dir)')
    ap.add_argument('--keep-bag', action='store_true', help='keep the bag (deleted by default)')
    ap.add_argument('--log-dir', default='', help='node logs (default: a new temporary folder)')
    ap.add_argument('--domain-id', type=int, default=None)
    ap.add_argument('--params', default=str(ROOT / 'config' / 'cell.yaml'))
    ap.add_argument(
        '--run-timeout',
        type=float,
        default=0.0,
        help='cap of one run (s; default 4 x depth / insertion speed + 30)',
    )
    ap.add_argument('--check', action='store_true', help='exit 1 if a target is missed')
    ap.add_argument('--quiet', action='store_true')
    return ap.parse_args(argv)


def same_cell(a, b) -> str:
    """'' if scenes a and b can share one configured cell, else the difference."""
    ia, ib = a.insertion, b.insertion
    for what, x, y in (
        ('insertion.point', list(ia.point), list(ib.point)),
        ('insertion.direction', list(ia.direction), list(ib.direction)),
        ('insertion.roll_deg', ia.roll_deg, ib.roll_deg),
        ('insertion.standoff', ia.standoff, ib.standoff),
        ('needle', a.needle, b.needle),
        ('controller', a.controller, b.controller),
        ('physics.max_depth', a.physics.max_depth, b.physics.max_depth),
    ):
        if x != y:
            return what
    return ''


def final_stats(log_path: pathlib.Path) -> dict | None:
    """The last ``needle_cell_stats {json}`` line a node printed on its way out."""
    from needle_model.edge import STATS_PREFIX

    try:
        lines = log_path.read_text(errors='replace').splitlines()
    except OSError:
        return None
    for line in reversed(lines):
        if line.startswith(STATS_PREFIX):
            try:
                return json.loads(line[len(STATS_PREFIX) :])
            except ValueError:
                return None
    return None


def bag_metadata_counts(bag: pathlib.Path) -> dict[str, int]:
    import yaml

    meta = yaml.safe_load((bag / 'metadata.yaml').read_text())
    info = meta['rosbag2_bagfile_information']
    return {t['topic_metadata']['name']: int(t['message_count']) for t in info['topics_with_message_count']}


class Soak:
    def __init__(self, args):
        self.args = args
        self.report: dict = {
            'minutes': args.minutes,
            'scenes': [],
            'runs': [],
            'restarts': [],
            'topics': {},
            'lost_messages': {},
            'rss_mb': {},
        }
        self.procs: dict[str, cell.Process] = {}
        self.argv: dict[str, list[str]] = {}
        self.mon = None

    # ------------------------------------------------------------------ set-up
    def configure(self):
        from sim_phantom.scene import SceneError, load_scene

        a = self.args
        if not (0.1 <= a.minutes <= 24 * 60):
            raise cell.ConfigProblem(f'--minutes {a.minutes}: allowed 0.1 .. 1440')
        self.scenes = []
        for path in a.scenes:
            try:
                self.scenes.append((str(pathlib.Path(path).resolve()), load_scene(path)))
            except (SceneError, OSError) as e:
                raise cell.ConfigProblem(f'scene: {e}') from None
        for path, sc in self.scenes[1:]:
            why = same_cell(self.scenes[0][1], sc)
            if why:
                raise cell.ConfigProblem(
                    f'scene {path}: {why} differs from {self.scenes[0][0]}; '
                    'the scenes of one soak share one configured cell'
                )
        if not pathlib.Path(a.params).is_file():
            raise cell.ConfigProblem(f'--params {a.params}: no such file')
        cell.check_params_file(a.params)
        self.log_dir = pathlib.Path(a.log_dir or tempfile.mkdtemp(prefix='needle_soak_'))
        self.log_dir.mkdir(parents=True, exist_ok=True)
        self.bag = pathlib.Path(a.record) if a.record else self.log_dir / 'soak_bag'
        if self.bag.exists():
            raise cell.ConfigProblem(f'--record {self.bag}: folder exists; nothing overwritten')
        if not self.bag.resolve().parent.is_dir():
            raise cell.ConfigProblem(f'--record {self.bag}: its parent folder does not exist')
        if a.domain_id is not None and not (0 <= a.domain_id <= 101):
            raise cell.ConfigProblem(f'--domain-id {a.domain_id}: allowed 0..101')
        self.report['scenes'] = [sc.name for _, sc in self.scenes]

    def start(self):
        from needle_model.edge import PROFILE_ENVS

        a = self.args
        first_path, first = self.scenes[0]
        strategy = first.controller.get('strategy', 'fused')
        self.domain = a.domain_id if a.domain_id is not None else 1 + os.getpid() % 100
        env = cell.cell_env(os.environ, self.domain)
        os.environ.update(
            {k: env[k] for k in ('ROS_DOMAIN_ID', 'ROS_AUTOMATIC_DISCOVERY_RANGE') + PROFILE_ENVS if k in env}
        )
        self.env = env
        per_node = cell.scene_parameters(first, first_path, strategy)
        per_node['viper_driver']['required_nodes'] = [n for n, _ in cell.NODES if n != 'viper_driver']
        self.argv[cell.RECORDER] = [
            sys.executable,
            str(ROOT / 'scripts' / 'record.py'),
            str(self.bag),
            '--summary',
            str(self.log_dir / 'record_counts.json'),
        ]
        for name, module in cell.NODES:
            self.argv[name] = [sys.executable, '-m', module, *cell.ros_args(a.params, per_node.get(name, {}))]
        self.mon = cell.Monitor()
        from std_srvs.srv import Trigger

        self.Trigger = Trigger
        for name in (cell.RECORDER,) + tuple(n for n, _ in cell.NODES):
            self._spawn(name)
        print(
            f'soak: {a.minutes:g} min of {", ".join(self.report["scenes"])} in a loop, domain '
            f'{self.domain}, logs {self.log_dir}',
            flush=True,
        )
        self.current_scene = first_path

    def _spawn(self, name, incarnation=0):
        suffix = f'.{incarnation}' if incarnation else ''
        self.procs[name] = cell.Process(name, self.argv[name], self.log_dir / f'{name}{suffix}.log', self.env)

    def dead(self):
        return [n for n, p in self.procs.items() if not p.alive()]

    def wait_graph(self, timeout=90.0) -> bool:
        wanted = {n for n, _ in cell.NODES} | {cell.RECORDER}
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            self.mon.spin(0.2)
            cell.watch_topics(self.mon, cell.STARTUP_TOPICS)
            if self.dead():
                return False
            if wanted <= self.mon.node_names() and all(self.mon.seen.get(t) for t in cell.STARTUP_TOPICS):
                return True
        return False

    # ------------------------------------------------------------------ services
    def trigger(self, service, timeout=5.0):
        res = self.mon.call_trigger(service, timeout=timeout)
        return res

    def stats(self, name, timeout=5.0) -> dict | None:
        res = self.trigger(f'/{name}/stats', timeout)
        if res is None or not res.success:
            return None
        return json.loads(res.message)

    def stats_many(self, names, timeout=5.0) -> dict:
        """``~/stats`` of several processes asked at the same time (one spin for all):
        {name: dict or None}."""
        clients = {}
        for n in names:
            srv = f'/{n}/stats'
            cli = self.mon._clients.get(srv)
            if cli is None:
                cli = self.mon._clients[srv] = self.mon.node.create_client(self.Trigger, srv)
            clients[n] = cli
        end = time.monotonic() + timeout
        while not all(c.service_is_ready() for c in clients.values()):
            if time.monotonic() > end:
                return {n: None for n in names}
            self.mon.rclpy.spin_once(self.mon.node, timeout_sec=0.02)
        futs = {n: c.call_async(self.Trigger.Request()) for n, c in clients.items()}
        while not all(f.done() for f in futs.values()) and time.monotonic() < end:
            self.mon.rclpy.spin_once(self.mon.node, timeout_sec=0.005)
        return {
            n: (json.loads(f.result().message) if f.done() and f.result().success else None)
            for n, f in futs.items()
        }

    def set_scene(self, path) -> bool:
        from rcl_interfaces.msg import Parameter, ParameterType, ParameterValue
        from rcl_interfaces.srv import SetParameters

        cli = self.mon.node.create_client(SetParameters, '/sim_phantom/set_parameters')
        try:
            if not cli.wait_for_service(timeout_sec=5.0):
                return False
            req = SetParameters.Request()
            req.parameters = [
                Parameter(
                    name='scene', value=ParameterValue(type=ParameterType.PARAMETER_STRING, string_value=path)
                )
            ]
            fut = cli.call_async(req)
            end = time.monotonic() + 5.0
            while not fut.done() and time.monotonic() < end:
                self.mon.spin(0.02)
            return bool(fut.done() and fut.result().results[0].successful)
        finally:
            self.mon.node.destroy_client(cli)

    def rss(self) -> dict[str, float]:
        from needle_model.edge import rss_mb

        return {n: round(rss_mb(p.popen.pid), 2) for n, p in self.procs.items() if p.alive()}

    def rss_detail(self) -> dict[str, dict]:
        """RssAnon / RssFile / RssShmem (MB) per process: the shared-memory transport's
        segments count in RSS as their pages are first touched."""
        out = {}
        for n, p in self.procs.items():
            try:
                text = pathlib.Path(f'/proc/{p.popen.pid}/status').read_text()
            except OSError:
                continue
            out[n] = {
                k[3:].lower(): round(int(v.split()[0]) / 1024, 2)
                for k, v in (line.split(':', 1) for line in text.splitlines())
                if k in ('RssAnon', 'RssFile', 'RssShmem')
            }
        return out

    # ------------------------------------------------------------------ the window
    def open_window(self, timeout=60.0) -> bool:
        """Wait until the recorder records every contract topic and every continuous
        stream has reached it; then snapshot the recorder, then the nodes."""
        from needle_model.edge import CONTRACT_TOPICS

        end = time.monotonic() + timeout
        while time.monotonic() < end:
            self.mon.spin(0.3)
            rec = self.stats(cell.RECORDER)
            if rec is None:
                continue
            got = rec['recorded']
            if set(CONTRACT_TOPICS) <= set(got) and all(got.get(t, 0) > 0 for t in CONTINUOUS):
                break
        else:
            return False
        self.stats_many([n for n, _ in cell.NODES])  # every client ready and warm
        t0 = time.monotonic()
        rec = self.stats(cell.RECORDER)
        nodes = self.stats_many([n for n, _ in cell.NODES])
        self.snapshot_ms = (time.monotonic() - t0) * 1e3
        if rec is None or any(v is None for v in nodes.values()):
            return False
        self.r0 = rec['recorded']
        self.p0 = {n: v['published'] for n, v in nodes.items()}
        self.pids0 = {n: v['pid'] for n, v in nodes.items()}
        return True

    # ------------------------------------------------------------------ one run
    def reset_all(self, scene_path) -> str:
        self.trigger('/viper_driver/stop')
        if scene_path != self.current_scene:
            if not self.set_scene(scene_path):
                return f'phantom refused the scene {scene_path}'
            self.current_scene = scene_path
        for name in RESET_ORDER:
            res = self.trigger(f'/{name}/reset')
            if res is None or not res.success:
                return f'{name} ~/reset: {res.message if res is not None else "no answer"}'
        self.mon.diag.pop('needle_controller', None)
        self.mon.truth = None
        self.mon.spin(1.5)  # the reset model, truth and target reach everyone
        return ''

    def run_once(self, scene_path, scene, deadline) -> dict:
        t0 = time.monotonic()
        out = {'scene': scene.name, 'seconds': None, 'end': None, 'lateral_mm': None, 'axial_mm': None}
        why = self.reset_all(scene_path)
        if why:
            out['end'] = f'reset failed: {why}'
            return out
        res = None
        for _ in range(20):
            res = self.trigger('/viper_driver/enable')
            if res is not None and res.success:
                break
            self.mon.spin(0.5)
        if res is None or not res.success:
            out['end'] = f'enable refused: {res.message if res is not None else "no answer"}'
            return out
        depth = float(scene.physics.max_depth)
        ins = scene.insertion
        import numpy as np

        depth = min(depth, float(np.linalg.norm(np.asarray(scene.target) - np.asarray(ins.point))) + 0.01)
        cap = self.args.run_timeout or 4.0 * depth / 1e-3 + 30.0
        t_run = time.monotonic()
        next_print = t_run + 10.0
        progress = (t_run, -1.0)  # (when, true depth mm) of the last progress
        while True:
            self.mon.spin(0.05)
            gone = self.dead()
            if gone:
                out['end'] = f'node died: {", ".join(gone)}'
                break
            ctrl = self.mon.diag.get('needle_controller', {})
            if ctrl.get('done') == 'true' or ctrl.get('phase') == 'done':
                out['end'] = f'done: {ctrl.get("reason", "")}'
                break
            now = time.monotonic()
            try:
                depth = float(self.mon.diag.get('sim_phantom', {}).get('depth_mm', 'nan'))
            except ValueError:
                depth = math.nan
            if depth > progress[1] + 0.1:
                progress = (now, depth)
            elif now - progress[0] > STALL_S:
                drv = self.mon.diag.get('viper_driver', {})
                out['end'] = (
                    f'stalled: no progress for {STALL_S:g} s at {progress[1]:.2f} mm '
                    f'(controller {ctrl.get("phase", "?")}: {ctrl.get("reason", "")}; '
                    f'driver: {drv.get("message", "?")})'
                )
                break
            if now >= deadline:
                out['end'] = 'soak time over'
                break
            if now - t_run > cap:
                out['end'] = f'run cap {cap:.0f} s'
                break
            if not self.args.quiet and now >= next_print:
                next_print += 10.0
                print(f'  {cell.progress_line(self.mon, now - t_run)}', flush=True)
        self.trigger('/viper_driver/stop', timeout=2.0)
        out['seconds'] = round(time.monotonic() - t0, 2)
        if self.mon.truth is not None and self.mon.target is not None:
            lat, ax = cell.lateral_axial(*self.mon.truth, self.mon.target)
            out['lateral_mm'], out['axial_mm'] = round(lat * 1e3, 4), round(ax * 1e3, 4)
        return out

    def restart_dead(self):
        for name in self.dead():
            p = self.procs[name]
            self.report['restarts'].append(
                {
                    'node': name,
                    'exit_code': p.popen.returncode,
                    'time_s': round(time.monotonic() - self.t_start, 1),
                }
            )
            print(
                f'soak: {name} died (exit {p.popen.returncode}); restarting it', file=sys.stderr, flush=True
            )
            p.stop()
            self._spawn(name, incarnation=len(self.report['restarts']))
        self.mon.spin(5.0)

    # ------------------------------------------------------------------ all of it
    def run(self) -> int:
        a = self.args
        self.t_start = time.monotonic()
        if not self.wait_graph():
            gone = self.dead()
            self.report['error'] = f'graph not up (dead: {gone})'
            for n in gone:
                print(f'soak: {n} exited:\n{self.procs[n].tail()}', file=sys.stderr)
            return EXIT_STARTUP
        if not self.open_window():
            self.report['error'] = 'the recorder did not get every contract topic in time'
            return EXIT_STARTUP
        self.report['rss_mb'] = {n: {'start': v} for n, v in self.rss().items()}
        self.report['rss_detail_mb'] = {'start': self.rss_detail()}
        self.report['snapshot_ms'] = round(self.snapshot_ms, 1)
        deadline = self.t_start + a.minutes * 60.0
        for k, (path, scene) in enumerate(itertools.cycle(self.scenes)):
            if time.monotonic() >= deadline - 5.0:
                break
            r = self.run_once(path, scene, deadline)
            self.report['runs'].append(r)
            if not a.quiet:
                print(
                    f'soak: run {k + 1} {r["scene"]}: {r["end"]} in {r["seconds"]} s, lateral '
                    f'{r["lateral_mm"]} mm',
                    flush=True,
                )
            if k == 0:
                for n, v in self.rss().items():
                    self.report['rss_mb'].setdefault(n, {})['warm'] = v
                self.report['rss_detail_mb']['warm'] = self.rss_detail()
            if self.dead():
                self.restart_dead()
        for n, v in self.rss().items():
            self.report['rss_mb'].setdefault(n, {})['end'] = v
        self.report['rss_detail_mb']['end'] = self.rss_detail()
        return EXIT_OK

    def recorder_caught_up(self, name, timeout=RECORDER_CATCH_UP_S) -> float | None:
        """Wait until the recorder has taken, of every topic only ``name`` publishes, as
        many messages since the window opened as ``name`` says it has published since
        then, so that no message is still queued in the recorder when its writer exits.
        Seconds waited, or None (no stats, no window, or still behind after ``timeout``:
        what is missing then is reported as lost)."""
        if not hasattr(self, 'r0'):
            return None
        t0 = time.monotonic()
        end = t0 + timeout
        while time.monotonic() < end:
            st, rec = self.stats(name, timeout=2.0), self.stats(cell.RECORDER, timeout=2.0)
            if st is None or rec is None:
                return None
            own = [
                t
                for t in st['published']
                if t in self.p0.get(name, {})
                and not any(t in self.p0.get(n, {}) for n, _ in cell.NODES if n != name)
            ]
            behind = [
                t
                for t in own
                if rec['recorded'].get(t, 0) - self.r0.get(t, 0) < st['published'][t] - self.p0[name][t]
            ]
            if not behind:
                return time.monotonic() - t0
            self.mon.spin(0.05)
        return None

    def shutdown(self):
        """Robot first, then the nodes (their final counts), the recorder last; each node
        stopped once the recorder has caught up with it (``recorder_caught_up``)."""
        order = ['viper_driver'] + [n for n, _ in cell.NODES if n != 'viper_driver']
        if self.mon is not None:
            try:
                self.trigger('/viper_driver/stop', timeout=2.0)
            except Exception:  # noqa: BLE001 - shutdown goes on
                pass
        waits = {}
        for name in order + [cell.RECORDER]:
            if (
                self.mon is not None
                and name != cell.RECORDER
                and name in self.procs
                and not self.report.get('interrupted')
            ):  # Ctrl+C: no waiting
                try:
                    w = self.recorder_caught_up(name)
                    waits[name] = None if w is None else round(w, 3)
                except Exception:  # noqa: BLE001 - shutdown goes on
                    waits[name] = None
            if name == cell.RECORDER and self.mon is not None:
                self.mon.close()
            if name in self.procs:
                self.procs[name].stop()
        self.report['recorder_catch_up_s'] = waits

    def account(self):
        """Published vs recorded per topic over the window (see the module docstring)."""
        rep = self.report
        if not hasattr(self, 'r0'):
            return
        restarted = {r['node'] for r in rep['restarts']}
        p1 = {}
        for name, _ in cell.NODES:
            st = final_stats(self.procs[name].log_path)
            p1[name] = st['published'] if st is not None and name not in restarted else None
        try:
            r1 = json.loads((self.log_dir / 'record_counts.json').read_text())
        except (OSError, ValueError):
            r1 = None
        try:
            meta = bag_metadata_counts(self.bag)
        except (OSError, KeyError, TypeError, ValueError) as e:
            meta = None
            rep['bag_error'] = f'metadata.yaml unreadable: {e}'
        from needle_model.edge import CONTRACT_TOPICS

        lost_all = {}
        for topic in CONTRACT_TOPICS:
            pub_total = pub_before = 0
            known = True
            for name, _ in cell.NODES:
                if p1[name] is None:
                    if topic in self.p0[name]:
                        known = False
                    continue
                pub_total += p1[name].get(topic, 0)
                pub_before += self.p0[name].get(topic, 0)
            rec_total = (r1 or {}).get(topic, 0)
            rec_before = self.r0.get(topic, 0)
            published = pub_total - pub_before
            recorded = rec_total - rec_before
            raw = published - recorded
            entry = {
                'published': published,
                'recorded': recorded,
                'published_before_window': pub_before,
                'recorded_before_window': rec_before,
                'bag_message_count': (meta or {}).get(topic),
                'lost': max(0, raw) if known and r1 is not None else None,
                'lost_raw': raw,
            }
            rep['topics'][topic] = entry
            lost_all[topic] = entry['lost']
        rep['lost_messages'] = lost_all
        rep['lost_total'] = (
            sum(v for v in lost_all.values() if v is not None)
            if all(v is not None for v in lost_all.values())
            else None
        )
        rep['bag_matches_recorder'] = (
            meta is not None and r1 is not None and all(meta.get(t, 0) == r1.get(t, 0) for t in r1)
        )
        growth, growth0 = {}, {}
        for n, v in rep['rss_mb'].items():
            if 'end' in v and 'warm' in v:
                growth[n] = round(v['end'] - v['warm'], 2)
            if 'end' in v and 'start' in v:
                growth0[n] = round(v['end'] - v['start'], 2)
        rep['rss_growth_mb'] = growth
        rep['rss_growth_from_start_mb'] = growth0
        done = [r for r in rep['runs'] if (r['end'] or '').startswith('done')]
        rep['targets'] = {
            'zero_lost_messages': rep['lost_total'] == 0,
            'rss_growth_under_20mb': bool(growth) and all(g < RSS_TARGET_MB for g in growth.values()),
            'no_restart': not rep['restarts'],
            'runs_done': f'{len(done)}/{len(rep["runs"])}',
        }


def main(argv=None) -> int:
    args = parse_args(sys.argv[1:] if argv is None else argv)
    soak = Soak(args)
    try:
        soak.configure()
    except cell.ConfigProblem as e:
        print(f'soak: {e}', file=sys.stderr)
        return EXIT_CONFIG
    stop = {'sig': None}

    def on_signal(sig, _frame):
        stop['sig'] = sig
        raise KeyboardInterrupt

    signal.signal(signal.SIGTERM, on_signal)
    code = EXIT_OK
    t0 = time.monotonic()
    try:
        soak.start()
        code = soak.run()
    except KeyboardInterrupt:
        soak.report['interrupted'] = True
    finally:
        soak.shutdown()
        soak.account()
        soak.report['wall_s'] = round(time.monotonic() - t0, 1)
        soak.report['log_dir'] = str(soak.log_dir) if hasattr(soak, 'log_dir') else None
        if hasattr(soak, 'bag'):
            soak.report['bag'] = str(soak.bag)
            if not args.keep_bag and soak.bag.exists():
                shutil.rmtree(soak.bag, ignore_errors=True)
                soak.report['bag_deleted'] = True
        print_report(soak.report)
        if args.json:
            pathlib.Path(args.json).write_text(json.dumps(soak.report, indent=2))
    if (
        code == EXIT_OK
        and args.check
        and not all(v is True for k, v in soak.report.get('targets', {}).items() if k != 'runs_done')
    ):
        return EXIT_TARGETS
    return code


def print_report(rep: dict) -> None:
    print(
        f'soak: {len(rep.get("runs", []))} runs in {rep.get("wall_s")} s; restarts '
        f'{len(rep.get("restarts", []))}'
    )
    topics = rep.get('topics', {})
    if topics:
        print(f'  {"topic":<28} {"published":>9} {"recorded":>9} {"lost":>5}  (before window)')
        for t, e in topics.items():
            print(
                f'  {t:<28} {e["published"]:>9} {e["recorded"]:>9} {str(e["lost"]):>5}  '
                f'({e["published_before_window"]})'
            )
    for n, v in rep.get('rss_mb', {}).items():
        print(f'  RSS {n:<18} start {v.get("start")} warm {v.get("warm")} end {v.get("end")} MB')
    print(f'  targets: {rep.get("targets")}', flush=True)


if __name__ == '__main__':
    raise SystemExit(main())
