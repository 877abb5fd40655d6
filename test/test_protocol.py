"""The insertion protocol of the controller core (needle_controller.control), the one every
caller runs (the controller node, start_cell's graph, the in-process closed loop).

- ``pre_insert``: straight insertion at ``insertion_speed`` while the model's depth is
  below ``pre_insert``, for every strategy, then the strategy's phases;
- ``no_tip``: in the tissue without a tracked tip a hold, and after ``tracking_timeout``
  of continuous loss a latched ``done`` (``tracking lost: ...``), zero twist;
- the same scene and seed through the ROS graph and in process: the same collapsed phase
  sequence and base paths within 0.5 mm as a function of the base's insertion depth.
"""

import math

import numpy as np
import pytest

from needle_controller.control import STRATEGIES, ConfigError, ControllerConfig, HybridController
from needle_model.demo import insert_straight
from needle_model.model import Tissue, VirtualSpringsModel
from needle_model.needle import Needle

DT = 0.1


def inserted(depth, k_t=2e4):
    m = None
    for _, _, m in insert_straight(k_t, depth, step=2e-4, spacing=2.5e-3):
        pass
    return m


def ahead_target(model, ahead=0.03, lateral=0.005):
    """A target ``ahead`` along the tip axis, ``lateral`` off it towards +x of the tip."""
    tip, R = model.tip_pose()
    return tip + R @ np.array([lateral, 0.0, ahead])


# ============================================================================ pre_insert
@pytest.mark.parametrize('strategy', STRATEGIES)
def test_pre_insert_inserts_straight_for_every_strategy(strategy):
    m = inserted(0.002)
    ctrl = HybridController(ControllerConfig(strategy=strategy, insertion_speed=1.5e-3))
    tip, R = m.tip_pose()
    out = ctrl.step(m, tip, R, ahead_target(m), DT)
    assert out.phase == 'pre_insert' and not out.done and out.reason == ''
    # straight along the needle axis; the strategies that roll the base (tip, fused) turn
    # the bevel towards the target meanwhile, by eq. 15 (a roll about the needle's own
    # axis moves no tissue): the target is at +x of the tip, the bevel along -y, so
    # sigma = -pi/2 - atan2(0, +) = -pi/2 and the roll is +omega_z_max
    roll = ControllerConfig().omega_z_max if strategy in ('tip', 'fused') else 0.0
    assert out.sigma == pytest.approx(-math.pi / 2)
    np.testing.assert_allclose(out.twist, [0.0, 0.0, 1.5e-3, 0.0, 0.0, roll], atol=1e-15)
    assert ctrl.cycle is None


@pytest.mark.parametrize('strategy', STRATEGIES)
def test_past_pre_insert_the_strategy_steers(strategy):
    m = inserted(0.006)
    ctrl = HybridController(ControllerConfig(strategy=strategy))
    tip, R = m.tip_pose()
    out = ctrl.step(m, tip, R, ahead_target(m), DT)
    assert out.phase in {'none': ('insert',), 'base': ('steer',)}.get(
        strategy, ('steer', 'dc_rotate', 'dc_insert')
    ), (out.phase, out.reason)
    # and pre_insert 0 steers from the surface
    m = inserted(0.002)
    ctrl = HybridController(ControllerConfig(strategy=strategy, pre_insert=0.0))
    tip, R = m.tip_pose()
    assert ctrl.step(m, tip, R, ahead_target(m), DT).phase != 'pre_insert'


@pytest.mark.parametrize('strategy', STRATEGIES)
def test_pre_insert_ends_at_its_depth(strategy):
    """From the surface, the model driven by the commanded twist: the phase is
    ``pre_insert`` until the base has advanced ``pre_insert`` (the needle is straight:
    the base advance is the depth), then the strategy's."""
    needle = Needle()
    L = needle.length
    model = VirtualSpringsModel(needle, Tissue(2e4, np.array([0.0, 0.0, L]), np.array([0.0, 0.0, 1.0])))
    model.update(np.zeros(3), np.eye(3))
    target = np.array([0.004, 0.0, L + 0.04])
    ctrl = HybridController(ControllerConfig(strategy=strategy, pre_insert=4e-3))
    phases, advance = [], []
    for _ in range(80):
        tip, R = model.tip_pose()
        out = ctrl.step(model, tip, R, target, DT)
        phases.append(out.phase)
        advance.append(float(model.p_base[2]))
        if out.phase != 'pre_insert':
            break
        model.move_base(out.twist, DT)
        model.update(model.p_base, model.R_base)
    assert phases[-1] != 'pre_insert' and set(phases[:-1]) == {'pre_insert'}, phases
    # 1 mm/s, 0.1 s steps: the first steering step is the first at or past 4 mm
    assert 4e-3 - 1e-9 <= advance[-1] < 4e-3 + 1e-4 + 1e-9, advance[-1]
    assert advance[-2] < 4e-3


@pytest.mark.parametrize(
    'key, value',
    [
        ('pre_insert', -1e-3),
        ('pre_insert', 0.05),
        ('pre_insert', math.nan),
        ('pre_insert', 'five'),
        ('tracking_timeout', 0.0),
        ('tracking_timeout', -1.0),
        ('tracking_timeout', 61.0),
        ('tracking_timeout', math.inf),
    ],
)
def test_protocol_settings_are_validated(key, value):
    with pytest.raises(ConfigError) as e:
        ControllerConfig(**{key: value})
    msg = str(e.value)
    assert msg.startswith(f'{key} = ') and 'allowed' in msg
    unit = 'm' if key == 'pre_insert' else 's'
    hi = '0.03' if key == 'pre_insert' else '60'
    assert f'{key} <= {hi} {unit}' in msg, msg


def test_protocol_defaults_and_range_ends():
    c = ControllerConfig()
    assert c.pre_insert == 5e-3 and c.tracking_timeout == 3.0
    assert ControllerConfig(pre_insert=0.0, tracking_timeout=60.0).pre_insert == 0.0
    assert ControllerConfig.from_dict({'pre_insert': 0.03, 'tracking_timeout': 0.01}).pre_insert == 0.03


# ============================================================================ tracking loss
@pytest.fixture()
def steering():
    """A controller that has steered one step at 30 mm depth, and its inputs."""
    m = inserted(0.03)
    ctrl = HybridController(ControllerConfig(tracking_timeout=1.0))
    tip, R = m.tip_pose()
    target = ahead_target(m)
    assert ctrl.step(m, tip, R, target, DT).phase not in ('hold', 'done')
    return ctrl, m, tip, R, target


def test_tracking_loss_ends_the_run_after_the_timeout_not_before(steering):
    ctrl, m, tip, R, target = steering
    for k in range(9):  # 0.9 s
        out = ctrl.no_tip(0.1, 'tracked tip stale')
        assert out.phase == 'hold' and not out.done and not ctrl.done, (k, out.reason)
        assert not out.twist.any()
        assert out.reason == 'tracked tip stale'
        assert ctrl.tip_lost == pytest.approx(0.1 * (k + 1))
    out = ctrl.no_tip(0.1, 'tracked tip stale')  # 1.0 s
    assert out.done and ctrl.done and out.phase == 'done'
    assert out.reason.startswith('tracking lost: tracked tip stale'), out.reason
    assert 'tracking_timeout 1 s' in out.reason and 'halted' in out.reason
    assert not out.twist.any()
    # latched: a tip coming back does not restart the run
    back = ctrl.step(m, tip, R, target, DT)
    assert back.done and back.reason == out.reason and not back.twist.any()
    assert ctrl.no_tip(0.1, 'x').reason == out.reason


def test_a_tip_back_before_the_timeout_resumes_and_restarts_the_count(steering):
    ctrl, m, tip, R, target = steering
    for _ in range(9):
        assert not ctrl.no_tip(0.1, 'no tracked tip').done
    out = ctrl.step(m, tip, R, target, DT)
    assert out.phase not in ('hold', 'done') and out.twist.any(), out.reason
    for _ in range(9):  # 0.9 s again: the loss is counted from the tip's return
        assert not ctrl.no_tip(0.1, 'no tracked tip').done
    assert ctrl.no_tip(0.1, 'no tracked tip').done


def test_out_of_the_tissue_there_is_no_tracking_to_lose(steering):
    ctrl = steering[0]
    for _ in range(100):  # 10 s
        out = ctrl.no_tip(0.1, 'no tracked tip yet', in_tissue=False)
        assert out.phase == 'hold' and not out.done
    assert out.reason == 'no tracked tip yet'
    # bad dt is not counted
    for dt in (math.nan, -1.0, math.inf):
        assert not ctrl.no_tip(dt, 'stale').done
    assert ctrl.tip_lost == 0.0


def test_reset_clears_a_tracking_loss(steering):
    ctrl, m, tip, R, target = steering
    for _ in range(10):
        ctrl.no_tip(0.1, 'stale')
    assert ctrl.done
    ctrl.reset()
    assert not ctrl.done and ctrl.tip_lost == 0.0
    assert ctrl.step(m, tip, R, target, DT).phase not in ('hold', 'done')


@pytest.mark.parametrize('along', [-3e-3, 3e-3], ids=['short', 'beyond'])
def test_a_tracked_tip_off_the_model_along_the_needle_is_a_lost_tip(steering, along):
    """A tracked tip 3 mm along the needle from the model's tip (its inserted length from
    the base's odometry; max_track_gap 2 mm) is not steered on: a hold, counted as a step
    without a tip, the run ended ``tracking lost`` after tracking_timeout. The same tip
    moved 3 mm across the needle (where the model may be off in an unknown world) or
    1.5 mm along it is used."""
    ctrl, m, tip, R, target = steering
    off = tip + along * R[:, 2]
    out = ctrl.step(m, off, R, target, DT)
    assert out.phase == 'hold' and not out.twist.any() and not out.done
    assert ctrl.tip_lost == pytest.approx(DT)
    where = 'short of' if along < 0 else 'beyond'
    assert out.reason.startswith(f'tracked tip 3.0 mm {where} the model'), out.reason
    assert 'max_track_gap 2 mm' in out.reason
    for _ in range(20):
        out = ctrl.step(m, off, R, target, DT)
        if out.done:
            break
    assert out.done and out.reason.startswith('tracking lost: tracked tip 3.0 mm'), out.reason
    assert ctrl.tip_lost == pytest.approx(1.0)  # tracking_timeout of the fixture

    for tip_used in (tip + 3e-3 * R[:, 0], tip + 1.5e-3 * np.sign(along) * R[:, 2]):
        ctrl.reset()
        out = ctrl.step(m, tip_used, R, target, DT)
        assert out.phase not in ('hold', 'done') and out.twist.any(), out.reason
    # 0 turns the check off
    ctrl = HybridController(ControllerConfig(max_track_gap=0.0))
    assert ctrl.step(m, off, R, target, DT).twist.any()


# ============================================================================ the in-process loop
def test_the_in_process_loop_runs_the_protocol_and_ends_on_tracking_loss():
    """ClosedLoop (truth tracking) on the short scene, the tracking cut at 10 mm depth:
    phases pre_insert up to 5 mm (the controller's, the loop adds none), then steering,
    then holds, and the run ends ``tracking_timeout`` after the loss with ``tracking
    lost``, the base still from then on."""
    import pathlib

    from sim_phantom.closed_loop import ClosedLoop, LoopSettings
    from sim_phantom.scene import load_scene

    scene = load_scene(pathlib.Path(__file__).resolve().parents[1] / 'config' / 'scenes' / 'short.yaml')
    loop = ClosedLoop(scene, LoopSettings(truth_tracking=True, controller={'tracking_timeout': 1.0}))
    track = loop._track
    lost = {}

    def cut():
        if loop.truth.depth > 0.01:
            lost.setdefault('t', loop.t)
            return None, 'not_found'
        return track()

    loop._track = cut
    r = loop.run()
    assert r['exit_reason'].startswith('tracking lost: no tracked tip (tracker: not_found)'), r['exit_reason']
    L = loop.log
    t, depth, phase = np.array(L['t']), np.array(L['depth']), L['phase']
    pre = depth[[p == 'pre_insert' for p in phase]]
    assert pre.size and pre.max() < 5e-3 + 1e-4
    first_steer = phase.index('steer')
    assert 5e-3 - 1e-4 <= depth[first_steer] <= 5e-3 + 1e-4
    assert set(phase[:first_steer]) == {'pre_insert'}
    after = [p for ti, p in zip(t, phase) if ti >= lost['t']]
    assert set(after[:-1]) == {'hold'} and after[-1] == 'done', set(after)
    dt = 1.0 / scene.cameras.rate_hz
    assert 1.0 - 1e-6 <= t[-1] - lost['t'] + dt <= 1.0 + 2 * dt, (t[-1], lost['t'])
    assert not np.any(L['twist'][-1])
