"""How a run ended (sim_phantom.outcome): the classification table on constructed
inputs, the in-process loop's outcome when the world's physics fails, and
scripts/run_experiment.py's exit code and JSON for a missed and a reached run."""

import json
import math
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from sim_phantom import outcome as oc
from sim_phantom.outcome import DEFAULT_TOLERANCE, EXIT_CODES, Tolerance, classify

ROOT = Path(__file__).resolve().parents[1]
SCENES = ROOT / 'config' / 'scenes'
PLANE = 'target plane passed: the tip is past the target plane'  # the controller core's words


# ------------------------------------------------------------------------------ the table


@pytest.mark.parametrize(
    'reason, lat, ax, ended_by, expected',
    [
        (PLANE, 0.1, -0.05, 'controller', 'reached'),
        (PLANE, 3.5, -0.05, 'controller', 'missed'),
        (PLANE, 0.1, -0.6, 'controller', 'missed'),
        (PLANE, 16.0, 0.1, 'controller', 'missed'),
        ('tracking lost: no tracked tip for 2.0 s', 0.1, 0.0, 'controller', 'tracking lost'),
        ('safety bound: no admissible motion', 0.1, 0.0, 'controller', 'safety bound'),
        ('unreachable: target 40 deg off the axis', None, None, 'unreachable', 'unreachable'),
        ('truth physics failed: planes did not converge', 0.1, 0.0, 'world', 'world failure'),
        ('the driver was stopped', 0.1, 0.0, 'operator', 'operator stop'),
        ('max time 300 s', 0.1, 0.0, 'timeout', 'timeout'),
        ('maximum depth 90.0 mm reached', 0.1, 0.0, 'controller', 'depth limit'),
        ('something new', 0.1, 0.0, 'controller', 'unclassified'),
        (None, 0.1, 0.0, 'controller', 'unclassified'),
    ],
)
def test_each_outcome_and_its_code(reason, lat, ax, ended_by, expected):
    o = classify(reason, lat, ax, DEFAULT_TOLERANCE, ended_by)
    assert o.name == expected, o
    assert o.exit_code == EXIT_CODES[expected]
    assert o.as_dict() == {'outcome': expected, 'exit_code': EXIT_CODES[expected], 'outcome_detail': o.detail}
    assert o.detail
    # only a passed plane within the tolerance counts as reached
    assert o.reached == (expected == 'reached')


def test_the_codes_are_distinct_and_reached_is_zero():
    assert EXIT_CODES['reached'] == 0
    codes = list(EXIT_CODES.values()) + list(oc.CELL_EXIT_CODES.values())
    assert len(codes) == len(set(codes)), codes
    assert oc.CELL_EXIT_CODES == {
        'bad configuration': 2,
        'start-up failed': 3,
        'node died': 4,
        'interrupted': 130,
    }
    text = oc.exit_codes_text()
    for name, code in EXIT_CODES.items():
        assert f'{code:<3d} {name}' in text


def test_what_ended_the_run_wins_over_the_errors():
    """A world failure, an operator stop or a timeout with the tip on the target is not
    reached: the run did not end by passing the plane."""
    for ended_by, name in (('world', 'world failure'), ('operator', 'operator stop'), ('timeout', 'timeout')):
        assert classify(PLANE, 0.0, 0.0, ended_by=ended_by).name == name


@pytest.mark.parametrize(
    'lat, ax, reached',
    [
        (0.5, 0.0, True),  # edges inclusive
        (0.0, 0.2, True),
        (0.0, -0.2, True),
        (0.5, -0.2, True),
        (0.5 + 1e-9, 0.0, False),
        (0.0, 0.2 + 1e-9, False),
        (0.0, -0.2 - 1e-9, False),
    ],
)
def test_the_tolerance_edges(lat, ax, reached):
    assert classify(PLANE, lat, ax).reached is reached


def test_the_scene_tolerance_is_used():
    loose = Tolerance(lateral_mm=4.0, axial_mm=1.0)
    assert classify(PLANE, 3.5, -0.5, loose).reached
    assert not classify(PLANE, 3.5, -0.5).reached
    o = classify(PLANE, 4.5, -1.5, loose)
    assert (
        o.name == 'missed' and 'lateral 4.50 mm > 4 mm' in o.detail and '|axial| 1.50 mm > 1 mm' in o.detail
    )


@pytest.mark.parametrize(
    'lat, ax',
    [
        (math.nan, 0.0),
        (0.0, math.nan),
        (math.inf, 0.0),
        (0.0, -math.inf),
        (None, 0.0),
        (0.1, None),
        ('x', 0.0),
    ],
)
def test_errors_not_known_are_never_reached(lat, ax):
    o = classify(PLANE, lat, ax)
    assert o.name == 'missed' and 'not known' in o.detail, o


def test_a_bad_ended_by_is_refused():
    with pytest.raises(ValueError, match='ended_by'):
        classify(PLANE, 0.0, 0.0, ended_by='gave up')


# ------------------------------------------------------------------------------ in process


def test_closed_loop_writes_a_world_failure_result_when_the_truth_physics_fails():
    """The truth solver made to fail (one pass of the spring planes, which does not
    converge once in the tissue): run() returns a result, no exception."""
    from sim_phantom.closed_loop import ClosedLoop, LoopSettings
    from sim_phantom.scene import load_scene

    loop = ClosedLoop(load_scene(SCENES / 'short.yaml'), LoopSettings(truth_tracking=True, max_time=30.0))
    loop.truth.model.max_iter = 1
    res = loop.run()
    assert res['outcome'] == 'world failure' and res['exit_code'] == EXIT_CODES['world failure'], res
    assert res['exit_reason'].startswith('truth physics failed:'), res['exit_reason']
    assert 'did not converge' in res['exit_reason']
    assert res['sim_time_s'] < 30.0  # it ended at the failure, not at max_time
    json.loads(json.dumps(res, allow_nan=False))


def test_closed_loop_ends_a_tracking_loss_as_tracking_lost():
    """The tracker's answer cut past 10 mm depth (truth tracking): the controller's
    tracking_timeout ends the run, and the outcome is tracking lost, not a timeout."""
    from sim_phantom.closed_loop import ClosedLoop, LoopSettings
    from sim_phantom.scene import load_scene

    loop = ClosedLoop(
        load_scene(SCENES / 'short.yaml'),
        LoopSettings(truth_tracking=True, max_time=60.0, controller={'tracking_timeout': 1.0}),
    )
    track = loop._track
    loop._track = lambda: (None, 'not_found') if loop.truth.depth > 0.01 else track()
    res = loop.run()
    assert res['outcome'] == 'tracking lost' and res['exit_code'] == EXIT_CODES['tracking lost'], res
    assert res['exit_reason'].startswith('tracking lost:'), res['exit_reason']
    assert res['axial_mm'] > 15.0  # stopped near 10 mm of the 30


def test_closed_loop_names_max_time_a_timeout():
    from sim_phantom.closed_loop import ClosedLoop, LoopSettings
    from sim_phantom.scene import load_scene

    res = ClosedLoop(load_scene(SCENES / 'short.yaml'), LoopSettings(truth_tracking=True, max_time=3.0)).run()
    assert res['outcome'] == 'timeout' and res['exit_code'] == EXIT_CODES['timeout'], res
    assert res['exit_reason'] == 'max time 3 s'


# ------------------------------------------------------------------------------ run_experiment


def run_experiment(tmp_path, *args):
    out = tmp_path / 'result.json'
    run = subprocess.run(
        [sys.executable, str(ROOT / 'scripts' / 'run_experiment.py'), '--json', str(out), *args],
        capture_output=True,
        text=True,
        timeout=600,
        cwd=str(ROOT),
    )
    text = out.read_text() if out.exists() else ''
    return run, text


def strict_json(text):
    def refuse(word):
        raise AssertionError(f'not JSON: {word}')

    return json.loads(text, parse_constant=refuse)


def test_run_experiment_a_missed_run_exits_missed(tmp_path):
    """The uncontrolled (``none``) insertion of the shifted paper scene, its target 30 mm
    deep instead of 80 (the same 10 mm offset): the tip passes the target plane ~10 mm
    off, which the controller calls "target plane passed"; the outcome says missed."""
    d = yaml.safe_load((SCENES / 'paper_shifted.yaml').read_text())
    d['target'] = [0.46, 0.0, 0.19]
    scene = tmp_path / 'shifted_30mm.yaml'
    scene.write_text(yaml.safe_dump(d))
    run, text = run_experiment(tmp_path, '--scene', str(scene), '--strategy', 'none', '--truth-tracking')
    assert run.returncode == EXIT_CODES['missed'], run.stdout + run.stderr
    res = strict_json(text)
    assert res['outcome'] == 'missed' and res['exit_code'] == EXIT_CODES['missed']
    assert 'target plane' in res['exit_reason']
    assert res['lateral_mm'] > 5.0, res['lateral_mm']
    assert res['target_tolerance'] == {'lateral_mm': 0.5, 'axial_mm': 0.2}
    assert 'missed (exit code 10)' in run.stdout and 'lateral' in res['outcome_detail']


def test_run_experiment_a_reached_run_exits_0(tmp_path):
    """The short scene, fused. Truth tracking with 0.02 mm noise: the controller stops at
    the first frame its (noisy) tip is past the plane, so the cell's 0.1 mm default
    would end the true tip up to about that short of the plane, at the axial edge."""
    run, text = run_experiment(
        tmp_path, '--scene', str(SCENES / 'short.yaml'), '--truth-tracking', '--tracking-noise', '2e-5'
    )
    assert run.returncode == 0, run.stdout + run.stderr
    res = strict_json(text)
    assert res['outcome'] == 'reached' and res['exit_code'] == 0
    assert res['lateral_mm'] <= 0.5 and abs(res['axial_mm']) <= 0.2, res
    assert res['exit_reason'] == PLANE


def test_run_experiment_bad_scene_exits_2(tmp_path):
    bad = tmp_path / 'bad.yaml'
    d = yaml.safe_load((SCENES / 'short.yaml').read_text())
    d['target_tolerance'] = {'lateral_mm': -1}
    bad.write_text(yaml.safe_dump(d))
    run, _ = run_experiment(tmp_path, '--scene', str(bad))
    assert run.returncode == 2 and 'target_tolerance.lateral_mm' in run.stderr, run.stderr
    assert 'Traceback' not in run.stderr


# ------------------------------------------------------------------------------ paper_table


def test_paper_table_lists_each_run_outcome_and_writes_null_for_an_unknown_number():
    """The table of constructed results (no run: the four take many minutes): the outcome
    and its code per run, the controller's words beside; a value not known prints n/a."""
    import importlib.util

    spec = importlib.util.spec_from_file_location('paper_table', ROOT / 'scripts' / 'paper_table.py')
    pt = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(pt)

    def result(lat, ax, reason=PLANE, ended_by='controller'):
        o = classify(reason, lat, ax, ended_by=ended_by)
        return {
            'lateral_mm': lat,
            'axial_mm': ax,
            'exit_reason': reason,
            **o.as_dict(),
            'roll_deg': 0.0,
            'depth_mm': 80.0,
            'sim_time_s': 90.0,
            'run_time_s': 60.0,
            'k_t_final': 19000.0,
            'peak_d_m_mm': None,
            'tracking_ok_fraction': 1.0,
        }

    results = {
        'paper_aligned': {'none': result(7.2, 0.1), 'fused': result(0.3, -0.1)},
        'paper_shifted': {
            'none': result(None, None, 'truth physics failed: x', 'world'),
            'fused': result(0.9, -0.1),
        },
    }
    md = pt.table_md(results, truth_tracking=True, wall=1.0)
    assert '| paper_aligned / fused | 0 | reached (0) | ' + PLANE in md
    assert '| paper_shifted / fused | 0 | missed (10) | ' + PLANE in md
    assert '| paper_shifted / none | 0 | world failure (13) | truth physics failed: x' in md
    assert '| n/a (4.9) | n/a (< 0.2) |' in md  # the world failure's errors not known
    goals = pt.check_goals(results)
    assert goals['fused runs reached (outcome)'] is False
    assert goals['none lateral > 2 mm'] is False  # an unknown error meets no goal
