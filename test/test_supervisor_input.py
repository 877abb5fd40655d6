"""start_cell's supervisor (the ``/cell_supervisor`` node) checks what it reads, and its
output is always valid JSON.

* ``needle_model.inputs`` (the checks the controller and the supervisor share) against
  hand-made values, and ``header_frame_id`` against rclpy's own serializer;
* ``needle_model.jsonsafe``: no NaN or Infinity ever written, a strict parser reads it;
* the recovery command start_cell prints after a killed recorder, parsed by record.py's
  own argument parser, and run: record.py names the killed bag;
* on a real graph: junk on every topic the supervisor reads (target, true tip, K_T,
  /diagnostics) while start_cell runs the short scene: the live lines and the final
  ``--json`` stay finite (a strict parser reads the JSON), the final errors agree with
  the ones computed here from the phantom's own messages, every junk input is refused
  with a throttled log line naming its topic, and the run goes on; the run, cut by
  ``--duration``, ends as a ``timeout`` (sim_phantom.outcome) with its exit code;
* an operator stop on a real graph: ``/viper_driver/stop`` or ``/cell_supervisor/stop``
  called from outside mid-insertion ends the run as ``operator stop`` with its exit code.
"""

from __future__ import annotations

import importlib.util
import json
import math
import os
import pathlib
import re
import signal
import subprocess
import sys
import time

import numpy as np
import pytest
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from geometry_msgs.msg import PointStamped, Pose, PoseArray
from rosgraph import Probe, domain_id, graph_env
from std_msgs.msg import Float64

from needle_model import inputs, jsonsafe
from needle_model.common_node import LATCHED
from needle_model.edge import pose_array_cdr, quaternion_to_matrix
from sim_phantom.outcome import EXIT_CODES

pytestmark = pytest.mark.filterwarnings('ignore:module .sre_:DeprecationWarning')

ROOT = pathlib.Path(__file__).resolve().parents[1]
START_CELL = ROOT / 'scripts' / 'start_cell.py'
RECORD = ROOT / 'scripts' / 'record.py'
SHORT = ROOT / 'config' / 'scenes' / 'short.yaml'
NAN, INF = float('nan'), float('inf')
NON_FINITE = re.compile(r'\b(nan|-?inf(inity)?)\b', re.I)


def load_script(name: str, path: pathlib.Path):
    """A script of scripts/ imported by its path (it is no package)."""
    spec = importlib.util.spec_from_file_location(name, path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def strict_json(text: str):
    """json.loads that refuses the non-JSON words NaN, Infinity and -Infinity."""

    def reject(word):
        raise ValueError(f'not JSON: {word}')

    return json.loads(text, parse_constant=reject)


# --------------------------------------------------------------------------- the checks


@pytest.mark.parametrize(
    'k, ok',
    [
        (2e4, True),
        (1.0, True),
        (1e10, True),
        (0.0, False),
        (-0.0, False),
        (-2e4, False),
        (NAN, False),
        (INF, False),
        (-INF, False),
        (1.0001e10, False),
        ('soft', False),
    ],
)
def test_stiffness_needs_a_finite_positive_k_t(k, ok):
    why = inputs.stiffness_problem(k)
    assert (why == '') == ok, why
    if not ok:
        assert why.startswith('K_T = ') and '0 < K_T <= 1e+10 N/m^2' in why


@pytest.mark.parametrize(
    'xyz, ok',
    [
        ((0.45, 0.0, 0.19), True),
        ((-1e3, 1e3, 0.0), True),
        ((NAN, 0.0, 0.19), False),
        ((0.45, -INF, 0.19), False),
        ((1e300, 0.0, 0.0), False),
        ((0.45, 0.0), False),
        ((0.45, 0.0, 0.19, 1.0), False),
        (('a', 'b', 'c'), False),
    ],
)
def test_a_point_needs_three_finite_coordinates_within_reach(xyz, ok):
    why = inputs.point_problem('target', xyz)
    assert (why == '') == ok, why
    if not ok:
        assert why.startswith('target ') and 'allowed 3' in why


def test_frame_problem_names_the_input_and_the_allowed_frame():
    assert inputs.frame_problem('target', 'world', 'world') == ''
    assert inputs.frame_problem('target', 'camera', 'world') == "target in frame 'camera': allowed 'world'"
    assert inputs.frame_problem('target', '', 'world') == "target in frame '': allowed 'world'"


@pytest.mark.parametrize('frame', ['world', '', 'a_much_longer_frame_name/with/slashes'])
def test_header_frame_id_reads_what_rclpy_serialized(frame):
    from builtin_interfaces.msg import Time
    from rclpy.serialization import serialize_message

    m = PoseArray()
    m.header.stamp, m.header.frame_id = Time(sec=12, nanosec=34), frame
    pose = Pose()
    pose.orientation.w = 1.0
    m.poses = [pose, pose]
    assert inputs.header_frame_id(serialize_message(m)) == frame
    own = pose_array_cdr(Time(sec=1, nanosec=2), frame, np.zeros((3, 3)), np.tile([0, 0, 0, 1.0], (3, 1)))
    assert inputs.header_frame_id(own) == frame
    for bad in (b'', b'\x07' * 40, serialize_message(m)[:14]):
        with pytest.raises(ValueError):
            inputs.header_frame_id(bad)


def test_jsonsafe_writes_null_for_every_non_finite_float():
    obj = {
        'lateral_mm': NAN,
        'axial_mm': INF,
        'k': np.float64(-np.inf),
        'n': np.int64(3),
        'ok': np.bool_(True),
        'list': [1.5, NAN, (np.float32(np.nan), 2)],
        'arr': np.array([1.0, np.inf]),
        'nested': {'depth_mm': np.float64(12.5), 'name': 'x'},
    }
    text = jsonsafe.dumps(obj, indent=2)
    assert 'NaN' not in text and 'Infinity' not in text
    back = strict_json(text)
    assert back == {
        'lateral_mm': None,
        'axial_mm': None,
        'k': None,
        'n': 3,
        'ok': True,
        'list': [1.5, None, [None, 2]],
        'arr': [1.0, None],
        'nested': {'depth_mm': 12.5, 'name': 'x'},
    }
    # what json.dumps itself writes for the same floats is refused by the strict parser
    with pytest.raises(ValueError):
        strict_json(json.dumps({'lateral_mm': NAN}))


# --------------------------------------------------------------------------- the recovery command


def parse_record_args(argv):
    """record.py's own parser: ``build_parser()`` where record.py has it, else its
    ``parse_args``."""
    record = load_script('record_under_test', RECORD)
    if hasattr(record, 'build_parser'):
        return record.build_parser().parse_args(argv)
    return record.parse_args(argv)


def test_the_printed_recovery_command_is_what_record_py_parses(tmp_path):
    start_cell = load_script('start_cell_under_test', START_CELL)
    bag = tmp_path / 'killed bag'
    cmd = start_cell.recover_command(str(bag))
    assert cmd[0] == 'scripts/record.py'
    args = parse_record_args(cmd[1:])
    assert pathlib.Path(args.dir) == bag.resolve()  # the killed bag: the positional
    assert args.recover == 'NEW_BAG'  # the new one: --recover's value
    # run as printed (the script's real path, a new folder for NEW_BAG) on a bag that is
    # not there: record.py's error names the killed bag, not the new one
    new = tmp_path / 'recovered'
    run = subprocess.run(
        [sys.executable, str(RECORD), *cmd[1:-1], str(new)],
        capture_output=True,
        text=True,
        timeout=60,
        cwd=str(ROOT),
    )
    assert run.returncode == 2, run.stderr
    assert f'cannot recover {bag.resolve()}' in run.stderr, run.stderr
    assert not new.exists()


# --------------------------------------------------------------------------- junk at a running start_cell


def _point(frame, xyz):
    m = PointStamped()
    m.header.frame_id = frame
    m.point.x, m.point.y, m.point.z = (float(v) for v in xyz)
    return m


def _truth(frame, tip, q=(0.0, 0.0, 0.0, 1.0), n=3):
    m = PoseArray()
    m.header.frame_id = frame
    for k in range(n):
        pose = Pose()
        p = tip if k == n - 1 else (0.45, 0.0, 0.3 - 0.01 * k)
        pose.position.x, pose.position.y, pose.position.z = (float(v) for v in p)
        pose.orientation.x, pose.orientation.y, pose.orientation.z, pose.orientation.w = q
        m.poses.append(pose)
    return m


def _status(name, level, **values):
    st = DiagnosticStatus(name=name, level=bytes([level]), message='junk', hardware_id=name)
    st.values = [KeyValue(key=k, value=v) for k, v in values.items()]
    m = DiagnosticArray()
    m.status = [st]
    return m


JUNK = {  # topic -> (type, qos, [messages])
    '/needle/target': (
        PointStamped,
        LATCHED,
        [
            _point('world', (NAN, 0.0, 0.19)),
            _point('world', (0.45, INF, 0.19)),
            _point('world', (0.45, 0.0, -INF)),
            _point('world', (1e300, 0.0, 0.19)),
            _point('camera', (0.45, 0.01, 0.19)),
        ],
    ),
    '/phantom/needle_truth': (
        PoseArray,
        10,
        [
            _truth('world', (NAN, 0.0, 0.2)),
            _truth('world', (0.45, INF, 0.2)),
            _truth('world', (1e300, 0.0, 0.2)),
            _truth('camera', (0.45, 0.01, 0.2)),
            _truth('world', (0.45, 0.0, 0.2), q=(0.0, 0.0, 0.0, 7.0)),
            _truth('world', (0.45, 0.0, 0.2), q=(NAN, 0.0, 0.0, 1.0)),
            _truth('world', (0, 0, 0), n=0),
        ],
    ),
    '/needle/model/stiffness': (
        Float64,
        LATCHED,
        [Float64(data=v) for v in (0.0, -2e4, NAN, INF, -INF, 1e300)],
    ),
    '/diagnostics': (
        DiagnosticArray,
        10,
        [
            _status('sim_phantom', 0, depth_mm='nan'),
            _status('sim_phantom', 0, depth_mm='inf'),
            _status('sim_phantom', 0, depth_mm='-Infinity'),
            _status('sim_phantom', 0, depth_mm='deep'),
            _status('sim_phantom', 0, depth_mm='1e300'),
            _status('sim_phantom', 9, depth_mm='12.0'),
            _status('needle_controller', 200, phase='steer'),
        ],
    ),
}
JUNK_S = 6.0  # seconds of junk, from 2 s after the robot is enabled
DURATION_S = 12.0  # start_cell --duration


def _good_truth(m) -> bool:
    """A true-tip message of the phantom (not one of the junk ones above)."""
    if m.header.frame_id != 'world' or not m.poses:
        return False
    p, o = m.poses[-1].position, m.poses[-1].orientation
    v = np.array([p.x, p.y, p.z, o.x, o.y, o.z, o.w])
    return bool(
        np.all(np.isfinite(v)) and np.all(np.abs(v[:3]) < 10) and abs(np.linalg.norm(v[3:]) - 1) < 1e-3
    )


def _errors_mm(m, target):
    """(lateral, axial) in mm of ``target`` against the last pose of a truth message,
    computed here (the tip axis is the quaternion's z)."""
    p, o = m.poses[-1].position, m.poses[-1].orientation
    z = quaternion_to_matrix([o.x, o.y, o.z, o.w])[:, 2]
    d = np.asarray(target) - np.array([p.x, p.y, p.z])
    ax = float(d @ z)
    return float(np.linalg.norm(d - ax * z)) * 1e3, ax * 1e3


def test_junk_on_every_supervisor_input_never_reaches_its_progress_or_json(tmp_path):
    domain = domain_id()
    out_path, summary_path = tmp_path / 'start_cell.out', tmp_path / 'summary.json'
    probe = Probe(domain, 'supervisor_junk_probe')
    truths, targets = [], []  # the phantom's last true tip; every target

    def on_truth(m):
        if _good_truth(m):
            truths[:] = [m]

    probe.node.create_subscription(PoseArray, '/phantom/needle_truth', on_truth, 50)
    probe.node.create_subscription(PointStamped, '/needle/target', targets.append, LATCHED)
    pubs = {t: probe.publisher(t, mtype, qos) for t, (mtype, qos, _) in JUNK.items()}
    with open(out_path, 'wb') as out:
        proc = subprocess.Popen(
            [
                sys.executable,
                str(START_CELL),
                '--scene',
                str(SHORT),
                '--domain-id',
                str(domain),
                '--duration',
                str(DURATION_S),
                '--json',
                str(summary_path),
                '--log-dir',
                str(tmp_path / 'logs'),
            ],
            stdout=out,
            stderr=subprocess.STDOUT,
            env=graph_env(domain),
            start_new_session=True,
            cwd=str(ROOT),
        )
    sent = {t: 0 for t in JUNK}
    try:
        probe.wait_until(
            lambda: proc.poll() is not None or 'robot enabled' in out_path.read_text(),
            240.0,
            'the robot enabled',
        )
        assert proc.poll() is None, out_path.read_text()
        probe.spin_for(2.0)
        good_target = next(m for m in targets if m.header.frame_id == 'world')
        end = time.monotonic() + JUNK_S
        k = 0
        while time.monotonic() < end and proc.poll() is None:
            for topic, (_, _, msgs) in JUNK.items():
                pubs[topic].publish(msgs[k % len(msgs)])
                sent[topic] += 1
            k += 1
            probe.spin_for(0.02)
        probe.wait_until(lambda: proc.poll() is not None, 120.0, 'start_cell to end')
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGINT)
            try:
                proc.wait(30)
            except subprocess.TimeoutExpired:
                os.killpg(proc.pid, signal.SIGKILL)
                proc.wait(10)
        probe.close()
    text = out_path.read_text(errors='replace')
    assert 'Traceback' not in text, text

    # --- the final summary: strict JSON, finite errors, the junk counted; the short
    # scene takes ~35 s to its target: --duration cuts it, an honest timeout
    summary = strict_json(summary_path.read_text())
    assert proc.returncode == EXIT_CODES['timeout'], text
    assert summary['outcome'] == 'timeout' and summary['exit_code'] == EXIT_CODES['timeout'], summary
    assert 'duration' in summary['exit_reason'], summary
    assert f'outcome timeout (exit code {EXIT_CODES["timeout"]})' in text
    for key in ('lateral_mm', 'axial_mm', 'depth_mm', 'k_t_estimate', 'run_s'):
        assert isinstance(summary[key], float) and math.isfinite(summary[key]), (key, summary)
    assert 1.0 <= summary['k_t_estimate'] <= 1e9
    refused = summary['refused_inputs']
    for topic in JUNK:
        assert 1 <= refused.get(topic, 0) <= sent[topic], (topic, refused, sent)
    # ... and its errors are the phantom's: computed here from the last true tip the
    # phantom published and its own target (the needle stood still at the end)
    last = truths[-1]
    target = (good_target.point.x, good_target.point.y, good_target.point.z)
    lat, ax = _errors_mm(last, target)
    assert summary['lateral_mm'] == pytest.approx(lat, abs=0.2), (summary, lat)
    assert summary['axial_mm'] == pytest.approx(ax, abs=0.3), (summary, ax)
    final = [ln for ln in text.splitlines() if 'final lateral error' in ln]
    assert final and not NON_FINITE.search(final[-1]), final

    # --- the live lines: once a second, every number finite
    live = [ln for ln in text.splitlines() if re.match(r'\[\s*\d+\.\d s\] depth', ln)]
    assert len(live) >= DURATION_S - 2, text
    number = r'(-?\d+\.\d+|-)'
    pattern = re.compile(rf'depth +{number} +mm +lateral +{number} +mm +K_T +(-?\d+|-) +N/m\^2')
    for ln in live:
        assert pattern.search(ln) and not NON_FINITE.search(ln), ln

    # --- every junk input refused with a log line naming its topic, throttled
    for topic in JUNK:
        lines = [ln for ln in text.splitlines() if f'input {topic} refused' in ln]
        assert lines, f'no refusal logged for {topic}'
        # at most one a second per input (+1: the window's two ends)
        assert len(lines) <= JUNK_S / 1.0 + 2 < sent[topic], (topic, len(lines), sent[topic])
    print(
        f'\nsupervisor: junk sent {sent}; refused {refused}; lateral {summary["lateral_mm"]:.3f} mm '
        f'(here {lat:.3f}), axial {summary["axial_mm"]:.3f} mm (here {ax:.3f}); {len(live)} live lines'
    )


# --------------------------------------------------------------------------- an operator stop


@pytest.mark.parametrize('service', ['/viper_driver/stop', '/cell_supervisor/stop'])
def test_an_external_stop_mid_run_ends_it_as_operator_stop(tmp_path, service):
    """start_cell on the short scene; once the needle is 3 mm in, ``service`` is called
    from outside (std_srvs/Trigger): the run ends within seconds as ``operator stop``,
    its exit code, the robot stopped, the errors of the true tip when it stopped."""
    from std_srvs.srv import Trigger

    domain = domain_id()
    out_path, summary_path = tmp_path / 'start_cell.out', tmp_path / 'summary.json'
    probe = Probe(domain, 'operator_stop_probe')
    depth = {'mm': 0.0}

    def on_diag(m):
        for st in m.status:
            for kv in st.values:
                if st.name == 'sim_phantom' and kv.key == 'depth_mm':
                    depth['mm'] = float(kv.value)

    probe.node.create_subscription(DiagnosticArray, '/diagnostics', on_diag, 50)
    with open(out_path, 'wb') as out:
        proc = subprocess.Popen(
            [
                sys.executable,
                str(START_CELL),
                '--scene',
                str(SHORT),
                '--domain-id',
                str(domain),
                '--json',
                str(summary_path),
                '--log-dir',
                str(tmp_path / 'logs'),
                '--quiet',
            ],
            stdout=out,
            stderr=subprocess.STDOUT,
            env=graph_env(domain),
            start_new_session=True,
            cwd=str(ROOT),
        )
    try:
        probe.wait_until(lambda: proc.poll() is not None or depth['mm'] >= 3.0, 240.0, 'the needle 3 mm in')
        assert proc.poll() is None, out_path.read_text()
        res = probe.call(Trigger, service, timeout=10.0)
        assert res.success, res.message
        t_stop = time.monotonic()
        probe.wait_until(lambda: proc.poll() is not None, 60.0, 'start_cell to end')
        ended_s = time.monotonic() - t_stop
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGINT)
            try:
                proc.wait(30)
            except subprocess.TimeoutExpired:
                os.killpg(proc.pid, signal.SIGKILL)
                proc.wait(10)
        probe.close()
    text = out_path.read_text(errors='replace')
    assert 'Traceback' not in text, text
    assert proc.returncode == EXIT_CODES['operator stop'], text
    summary = strict_json(summary_path.read_text())
    assert summary['outcome'] == 'operator stop', summary
    assert summary['exit_code'] == EXIT_CODES['operator stop'], summary
    assert summary['exit_reason'].startswith('operator stop:'), summary
    assert ('driver was stopped' if service.startswith('/viper') else 'cell_supervisor/stop') in summary[
        'exit_reason'
    ], summary
    # stopped mid-insertion, the target 30 mm deep still ahead
    assert 3.0 <= summary['depth_mm'] < 25.0 and summary['axial_mm'] > 5.0, summary
    assert f'outcome operator stop (exit code {EXIT_CODES["operator stop"]})' in text
    print(f'\n{service}: start_cell ended {ended_s:.1f} s after the stop, {summary["exit_reason"]}')


def test_the_supervisor_reads_a_stop_and_a_world_failure_off_the_diagnostics(monkeypatch):
    """start_cell's Monitor fed constructed /diagnostics (its callback called directly):
    the driver disabled counts as an operator stop only once it was seen enabled (it
    starts disabled); the phantom's solver_failures > 0 is a world failure, a junk count
    refused; its own ~/stop sets the operator stop."""
    from std_srvs.srv import Trigger

    env = graph_env(domain_id())
    for k, v in env.items():
        if k.startswith(('ROS_', 'FASTDDS', 'FASTRTPS')):
            monkeypatch.setenv(k, v)
    cell = load_script('start_cell_monitor', START_CELL)
    mon = cell.Monitor()
    try:

        def driver(enabled):
            return _status('viper_driver', 0, enabled=enabled, status='ok')

        mon._diag(driver('false'))  # the start state, before ~/enable
        assert mon.operator_stop is None
        mon._diag(driver('true'))
        assert mon.operator_stop is None
        mon._diag(driver('false'))
        assert mon.operator_stop == 'operator stop: the driver was stopped and disabled (junk)'

        mon._diag(_status('sim_phantom', 0, depth_mm='3.0', solver_failures='0'))
        assert mon.world_failure is None and mon.depth_mm == 3.0
        mon._diag(_status('sim_phantom', 2, depth_mm='3.0', solver_failures='nan'))
        assert mon.world_failure is None and mon.refused['/diagnostics'] == 1
        mon._diag(_status('sim_phantom', 2, depth_mm='3.5', solver_failures='1'))
        assert mon.world_failure == "the phantom's physics failed: junk"

        mon.operator_stop = None
        res = mon._on_stop(Trigger.Request(), Trigger.Response())
        assert res.success and mon.operator_stop == 'operator stop: /cell_supervisor/stop called'
    finally:
        mon.close()
