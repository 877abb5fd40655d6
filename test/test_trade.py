"""Trade study quick mode (scripts/trade_study.py --quick) and the model selection
(needle_model.selection): finer spacing never predicts worse than coarser on the same
scene, a loose tolerance picks a cheaper model than a tight one, and both meet their
tolerance on the phantom."""

import json
import pathlib
import subprocess
import sys
import time

import pytest

from needle_model.selection import (
    SelectionError,
    build_cell_model,
    choose_from_table,
    choose_model,
    load_table,
)
from sim_phantom.scene import load_scene

ROOT = pathlib.Path(__file__).resolve().parents[1]
SCENES = ROOT / 'config' / 'scenes'
SLACK_MM = 1e-3  # 1 um: differences below it are solver tolerance, not the spacing


@pytest.fixture(scope='module')
def quick(tmp_path_factory):
    out = tmp_path_factory.mktemp('trade')
    t = time.perf_counter()
    subprocess.run(
        [
            sys.executable,
            str(ROOT / 'scripts' / 'trade_study.py'),
            '--quick',
            '--out',
            str(out),
            '--workers',
            '2',
            '--no-progress',
        ],
        check=True,
        cwd=ROOT,
        timeout=600,
    )
    elapsed = time.perf_counter() - t
    return out, json.loads((out / 'results.json').read_text()), elapsed


def test_quick_mode_outputs_and_time(quick):
    out, res, elapsed = quick
    assert elapsed < 180, f'quick mode took {elapsed:.0f} s'
    md = (out / 'trade.md').read_text()
    for sec in ('## Model level', '## Closed loop', '## Numerical stability', '## Model selection'):
        assert sec in md
    for png in ('model_pareto.png', 'closed_loop.png'):
        assert (out / png).stat().st_size > 1000
    assert not any('UNEXPECTED' in e['result'] or 'NOT FINITE' in e['result'] for e in res['extremes'])


def test_finer_spacing_never_predicts_worse(quick):
    _, res, _ = quick
    rows = [
        r
        for r in res['model_rows']
        if r['kind'] == 'springs' and r['rule'] == 'dual' and r['plane'] == 'converged' and r['jac'] == 'fast'
    ]
    cases = {(r['scene'], r['depth_mm'], r['motion']) for r in rows}
    for c in cases:
        rs = sorted(
            (r for r in rows if (r['scene'], r['depth_mm'], r['motion']) == c), key=lambda r: r['spacing_mm']
        )
        assert len(rs) >= 3
        for fine, coarse in zip(rs, rs[1:]):
            assert fine['err_mm'] <= coarse['err_mm'] + SLACK_MM, (c, fine, coarse)


def test_chosen_configuration_meets_the_tolerance_on_the_phantom(quick):
    _, res, _ = quick
    sel = res['selection']
    assert len(sel) == 2
    tight, loose = sorted(sel, key=lambda s: s['tolerance_mm'])
    for s in sel:
        assert s['meets'] and s['validation_err_mm'] <= s['tolerance_mm'], s
    # the quick table is coarse: both tolerances may be met by the same cheapest row, so
    # here only 'never dearer'; the strict 'cheaper' is on the full committed table below
    assert loose['cost_ms'] <= tight['cost_ms']


def test_committed_table_loose_cheaper_than_tight():
    table = load_table()
    tight = choose_model(0.005, load_scene(SCENES / 'tolerance_tight.yaml'))
    loose = choose_model(0.5, load_scene(SCENES / 'tolerance_loose.yaml'))
    assert loose[2] < tight[2] and loose[1] <= 0.5 and tight[1] <= 0.005
    assert tight[0]['spacing_mm'] < loose[0]['spacing_mm']
    with pytest.raises(SelectionError, match='no measured model configuration'):
        choose_from_table(table, 1e-9)


def test_build_cell_model_models_only_what_the_scene_needs():
    tight = build_cell_model(load_scene(SCENES / 'tolerance_tight.yaml'))
    loose = build_cell_model(load_scene(SCENES / 'tolerance_loose.yaml'))
    assert loose.cost_ms < tight.cost_ms
    assert tight.build_tracker is False and loose.build_tracker is True
    assert 'tolerance 0.005 mm' in tight.report and 'bevel load' in tight.report
    sym = build_cell_model(load_scene(SCENES / 'symmetric_layers.yaml'))
    assert sym.model['cut_rule'] == 'axis' and not sym.beveled and not sym.homogeneous
    assert 'no bevel load' in sym.report
    dflt = build_cell_model(load_scene(SCENES / 'short.yaml'))
    assert dflt.model == {'spacing': 2.5e-3, 'plane_update': 'converged'} and dflt.homogeneous


def test_the_closed_loop_and_start_cell_build_the_model_the_scene_asks_for():
    """The plan is applied where the cell builds its model: the in-process loop's updater
    (spacing, plane update), and start_cell's node parameters (the spacing of the model
    update and the controller); a scene without a tolerance keeps the cell's defaults."""
    from sim_phantom.closed_loop import ClosedLoop, LoopSettings

    sys.path.insert(0, str(ROOT / 'scripts'))
    import start_cell

    for name in ('tolerance_loose.yaml', 'tolerance_tight.yaml', 'short.yaml'):
        scene = load_scene(SCENES / name)
        plan = build_cell_model(scene, truth_tracking=True)
        loop = ClosedLoop(scene, LoopSettings(truth_tracking=True))
        assert loop.updater.config.spacing == plan.updater['spacing']
        assert loop.updater.model.spacing == plan.updater['spacing']
        assert loop.updater.model.plane_update == plan.model['plane_update']
        assert loop.plan.report == plan.report
        params = start_cell.scene_parameters(scene, SCENES / name, 'fused', plan)
        if scene.model_request.get('tolerance_mm') is None:
            assert 'spacing' not in params['model_update']
        else:
            assert (
                params['model_update']['spacing']
                == params['needle_controller']['spacing']
                == plan.updater['spacing']
            )
    loose = build_cell_model(load_scene(SCENES / 'tolerance_loose.yaml'))
    assert loose.updater['spacing'] > 2.5e-3  # the loose tolerance buys a coarser model
    # a scene fed from the truth (contains.tracking: truth) builds no tracker and no images
    tight = ClosedLoop(load_scene(SCENES / 'tolerance_tight.yaml'))
    assert tight.settings.truth_tracking and not hasattr(tight, 'tracker') and not hasattr(tight, 'renderer')
    assert ClosedLoop(load_scene(SCENES / 'tolerance_loose.yaml')).tracker is not None


def test_chosen_model_meets_tolerance_on_the_phantom_from_the_committed_table():
    """The committed table's choices, re-measured now on another depth of the phantom."""
    sys.path.insert(0, str(ROOT / 'scripts'))
    import trade_study as ts

    for tol in (0.005, 0.5):
        cfg, err, cost = choose_model(tol)
        for motion in ('insert', 'lateral'):
            got = ts.model_case('paper_aligned', 25, motion, cfg)['err_mm']
            assert got <= tol, (tol, cfg, motion, got)
