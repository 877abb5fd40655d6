"""sim_phantom.worlds and the scripts' --world: the same scene in the continuum world (the
gel's settings, one homogeneous slab, the image realism), the springs world unchanged, and
the suite's continuum draw keeping every quantity of the springs draw."""

import pathlib
import sys

import numpy as np
import pytest
import yaml

from sim_phantom.scene import load_scene, scene_from_dict
from sim_phantom.worlds import CONTINUUM_GEL, apply_world

ROOT = pathlib.Path(__file__).resolve().parents[1]
SCENES = ROOT / 'config' / 'scenes'
sys.path.insert(0, str(ROOT / 'scripts'))
import paper_table  # noqa: E402
import scene_suite as ss  # noqa: E402


def test_springs_is_the_scene_itself_and_the_input_is_not_modified():
    raw = load_scene(SCENES / 'paper_shifted.yaml').raw
    keep = yaml.safe_dump(raw)
    assert apply_world(raw, 'springs') == raw
    cont = apply_world(raw, 'continuum')
    assert yaml.safe_dump(raw) == keep
    assert cont != raw


def test_springs_turns_a_continuum_scene_back():
    """A continuum scene in the springs world: ``physics.model: springs``, its max_depth
    kept, the gel's E and nu gone; the rest of the scene the same."""
    raw = apply_world(load_scene(SCENES / 'paper_shifted.yaml').raw, 'continuum')
    raw['physics']['max_depth'] = 0.09
    back = scene_from_dict(apply_world(raw, 'springs'))
    assert back.physics.model == 'springs'
    assert back.physics.max_depth == 0.09
    cont = scene_from_dict(raw)
    np.testing.assert_array_equal(back.target, cont.target)
    assert back.needle == cont.needle


def test_continuum_sets_the_gel_and_drops_the_springs_settings():
    raw = load_scene(SCENES / 'paper_shifted.yaml').raw
    sc = scene_from_dict(apply_world(raw, 'continuum'))
    p = sc.physics
    assert p.model == 'continuum'
    assert (p.young, p.poisson) == (CONTINUUM_GEL['young'], CONTINUUM_GEL['poisson'])
    assert p.spacing == 1e-3  # the continuum's default, not the springs' 0.5 mm
    assert p.max_depth == load_scene(SCENES / 'paper_shifted.yaml').physics.max_depth
    assert not sc.cameras.realism.enabled
    sc = scene_from_dict(apply_world(raw, 'continuum', young=3e4, poisson=0.46, realism=True))
    assert (sc.physics.young, sc.physics.poisson) == (3e4, 0.46)
    assert sc.cameras.realism.enabled
    # the rest of the scene is the same scene
    base = load_scene(SCENES / 'paper_shifted.yaml')
    np.testing.assert_array_equal(sc.target, base.target)
    np.testing.assert_array_equal(sc.insertion.direction, base.insertion.direction)
    assert sc.needle == base.needle


def test_layers_of_different_stiffness_become_one_gel_slab():
    raw = load_scene(SCENES / 'symmetric_layers.yaml').raw
    layers = raw['phantom']['layers']
    assert len({l['k_t'] for l in layers}) > 1
    sc = scene_from_dict(apply_world(raw, 'continuum'))
    assert len(sc.phantom.layers) == 1
    assert sc.phantom.layers[0].thickness == pytest.approx(sum(l['thickness'] for l in layers))


def test_an_unknown_world_is_named_with_the_choices():
    with pytest.raises(ValueError, match="'fem'.*springs, continuum"):
        apply_world({}, 'fem')


def test_the_paper_table_runs_its_scenes_in_either_world():
    for st in paper_table.STRATEGIES:
        a = paper_table.scene_for('paper_aligned', st)
        b = paper_table.scene_for('paper_aligned', st, 'continuum', realism=True)
        assert (a.physics.model, b.physics.model) == ('springs', 'continuum')
        assert b.cameras.realism.enabled and not a.cameras.realism.enabled
        assert a.insertion.roll_deg == b.insertion.roll_deg  # none's roll override kept


def test_the_suites_continuum_draw_is_the_springs_draw_in_another_gel():
    base = yaml.safe_load(ss.BASE_SCENE.read_text())
    for i in range(6):
        s, ps = ss.draw_scene(7, i, base)
        c, pc = ss.draw_scene(7, i, base, world='continuum')
        for k in ('tilt_deg', 'roll_deg', 'depth_mm', 'offset_mm', 'bevel_angle_deg', 'noise_std', 'seed'):
            assert ps[k] == pc[k], k
        assert s['target'] == c['target'] and s['insertion'] == c['insertion']
        C = ss.DISTRIBUTION_CONTINUUM
        assert C['young_pa'][0] <= pc['young_pa'] <= C['young_pa'][1]
        assert C['poisson'][0] <= pc['poisson'] <= C['poisson'][1]
        sc = scene_from_dict(c)
        assert sc.physics.model == 'continuum' and len(sc.phantom.layers) == 1
        assert sc.physics.young == pc['young_pa'] and sc.cameras.realism.enabled


def _record(index, outcome, lateral, k_t, k_true, stretch, violations=()):
    return {
        'index': index,
        'outcome': outcome,
        'lateral_mm': lateral,
        'axial_mm': 0.0,
        'k_t_final': k_t,
        'k_t_true': k_true,
        'safety': {
            'surface_stretch_max_mm': stretch,
            'd_m_max_mm': 0.5,
            'base_lateral_speed_max_mm_s': 4.0,
            'base_tilt_max_deg': 2.0,
            'violations': list(violations),
        },
    }


def test_the_gap_table_pairs_the_same_scenes_and_counts_by_hand(tmp_path):
    import json

    import world_gap

    def paper(lat):
        return {
            n: {
                s: _record(0, 'reached' if s == 'fused' else 'missed', lat, 2e4, 2e4, 1.0)
                for s in ('none', 'fused')
            }
            for n in ('paper_aligned', 'paper_shifted')
        }

    springs = {
        'runs': [_record(i, 'reached', 0.1 * (i + 1), 2e4, 2e4, 1.0) for i in range(4)],
        'settings': {'seed': 1},
    }
    for r in springs['runs']:
        r['reachable'] = r['index'] != 2  # the springs verdict: scene 2 out of reach
    continuum = {
        'runs': [
            _record(0, 'reached', 0.2, 1e4, 4212, 1.5),
            _record(2, 'missed', 0.9, 1e4, 4212, 1.2),
            _record(3, 'reached', 0.3, 1e4, 4212, 2.1, ['surface_stretch_mm']),
        ],
        'command': 'scripts/scene_suite.py --count 4 --seed 1 --world continuum',
        'settings': {'seed': 1},
    }
    dirs = {}
    for name, data in (('sp', paper(0.1)), ('cp', paper(0.3)), ('ss', springs), ('cs', continuum)):
        dirs[name] = tmp_path / name
        dirs[name].mkdir()
        (dirs[name] / 'results.json').write_text(json.dumps(data))
    out = tmp_path / 'gap'
    argv = ['--springs-paper', dirs['sp'], '--continuum-paper', dirs['cp']]
    argv += ['--springs-suite', dirs['ss'], '--continuum-suite', dirs['cs'], '--out', out]
    assert world_gap.main([str(a) for a in argv]) == 0
    gap = json.loads((out / 'gap.json').read_text())
    assert [p['scene'] for p in gap['suite']] == ['000', '002', '003']  # index 1 has no continuum run
    assert [p['springs']['lateral_mm'] for p in gap['suite']] == pytest.approx([0.1, 0.3, 0.4])
    s, c = gap['suite_summary']['springs'], gap['suite_summary']['continuum']
    assert (s['success'], c['success']) == (3, 1)  # a miss and a violated bound are no successes
    # of the scenes the springs verdict found reachable (0 and 3): the continuum's 0 only
    assert (c['reachable_springs_verdict'], c['success_of_springs_reachable']) == (2, 1)
    assert c['success_rate_of_springs_reachable'] == pytest.approx(0.5)
    assert c['reachable_own_verdict'] == 0  # the continuum records carry no verdict here
    assert c['lateral_median_mm'] == pytest.approx(0.3) and c['lateral_max_mm'] == pytest.approx(0.9)
    assert c['surface_stretch_max_mm'] == pytest.approx(2.1)
    assert len(gap['paper']) == 4 and gap['paper'][1]['continuum']['lateral_mm'] == pytest.approx(0.3)
    md = (out / 'gap.md').read_text()
    assert '| 002 | reached / missed | 0.30 / 0.90 |' in md
    # suites of two seeds are other scenes: refused, naming both
    continuum['settings'] = {'seed': 2}
    (dirs['cs'] / 'results.json').write_text(json.dumps(continuum))
    with pytest.raises(SystemExit) as e:
        world_gap.main([str(a) for a in argv])
    assert e.value.code == 2


def test_the_gap_derives_a_suite_runs_true_k_t_from_its_draw():
    """A suite record without ``k_t_true``: the continuum gel's Vesic modulus (4212 N/m^2 at
    15 kPa, nu 0.475, the value docs/world.md gives) or the springs layer at the final depth
    along the surface normal (the depth along a tilted axis times cos(tilt))."""
    import world_gap

    assert world_gap.true_k_t({'params': {'world': 'continuum', 'young_pa': 15e3, 'poisson': 0.475}}) == (
        pytest.approx(4212, abs=1)
    )
    layers = [[20.0, 1e4], [30.0, 2e4], [50.0, 3e4]]
    run = {'depth_mm': 55.0, 'params': {'tilt_deg': 0.0, 'layers': layers}}
    assert world_gap.true_k_t(run) == 3e4
    run['params']['tilt_deg'] = 30.0  # 55 mm along the axis: 47.6 mm deep, the second layer
    assert world_gap.true_k_t(run) == 2e4
    assert world_gap.true_k_t({'k_t_true': 5.0, 'params': {}}) == 5.0
