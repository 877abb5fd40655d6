"""Ground-truth physics of the simulated phantom (sim_phantom.physics), no ROS.

References: symmetry (a symmetric tip stays straight; a 180 deg roll mirrors the
path), the measured natural curvature of a 22G bevel needle in gel (5-10 mm
over 80 mm; the paper's uncontrolled run drifted 7.6 mm), the sign of the bevel force
(eq. 3 with the cut angle bounded to [0, alpha]), and robustness to bad base poses.
"""

import copy

import numpy as np
import pytest

from sim_phantom.physics import TruthPhysics, start_base_pose
from sim_phantom.scene import load_scene, scene_from_dict

SCENE = 'config/scenes/default.yaml'
SPEED_STEP = 1e-3 / 30  # 1 mm/s at 30 Hz camera frames


def push_straight(scene, depth=0.08, step=SPEED_STEP):
    ph = TruthPhysics(scene)
    p, R = start_base_pose(scene)
    k = 0
    while ph.depth < depth:
        k += 1
        info = ph.step(p + R[:, 2] * step * k, R)
        assert info.ok, info.reason
    return ph


def variant(**changes):
    raw = copy.deepcopy(load_scene(SCENE).raw)
    for dotted, value in changes.items():
        d = raw
        *path, last = dotted.split('.')
        for key in path:
            d = d[key]
        d[last] = value
    return scene_from_dict(raw)


@pytest.fixture(scope='module')
def default_80mm():
    return push_straight(load_scene(SCENE))


def test_symmetric_tip_inserted_straight_stays_straight():
    ph = push_straight(variant(**{'needle.beveled': False}), depth=0.05, step=2e-4)
    assert np.linalg.norm(ph.lateral_deviation()) < 1e-9
    assert np.abs(ph.model.spring_forces()).max() < 1e-9


def test_bevel_needle_drifts_5_to_10_mm_towards_the_bevel(default_80mm):
    ph = default_80mm
    lat = ph.lateral_deviation()
    drift = float(np.linalg.norm(lat))
    assert 5e-3 <= drift <= 10e-3, drift
    # towards the bevel side: the start bevel direction is -y of the needle frame
    _, R0 = start_base_pose(ph.scene)
    assert lat @ (-R0[:, 1]) > 0.99 * drift
    # the bevel force keeps its sign after entry (past the ramp-in, depth > 1 mm)
    F = np.array(ph.bevel_force_history)
    after = F[F[:, 0] > 1e-3, 1]
    assert np.all(after < 0) or np.all(after > 0)


def test_rolling_the_needle_180_deg_mirrors_the_path(default_80mm):
    mirrored = push_straight(variant(**{'insertion.roll_deg': 180.0}))
    a, b = default_80mm.lateral_deviation(), mirrored.lateral_deviation()
    np.testing.assert_allclose(b, -a, atol=1e-6 * np.linalg.norm(a) + 1e-12)


def test_layers_change_the_truth_stiffness_with_depth():
    layered = variant(
        **{'phantom.layers': [{'thickness': 0.02, 'k_t': 1e4}, {'thickness': 0.08, 'k_t': 4e4}]}
    )
    ph = push_straight(layered, depth=0.04, step=1e-4)
    k = ph.model.spring_stiffness()
    d = ph.model.depth
    assert np.all(k[d < 0.02] == 1e4) and np.all(k[d >= 0.02] == 4e4)


def test_bad_base_pose_keeps_the_state_and_says_why():
    scene = load_scene(SCENE)
    ph = TruthPhysics(scene)
    before = ph.model.tip_position().copy()
    p, R = start_base_pose(scene)
    for bad in (np.array([np.nan, 0, 0]), np.zeros(2)):
        info = ph.step(bad, R)
        assert not info.ok and 'finite' in info.reason
    info = ph.step(p + np.array([0, 0, -50.0]), R)
    assert not info.ok and 'jumped' in info.reason
    np.testing.assert_array_equal(ph.model.tip_position(), before)


def test_a_large_jump_is_sub_stepped_into_the_same_cut():
    """One 20 mm step gives the same needle as 600 camera-rate steps (the cut path is
    sampled every quarter spacing either way)."""
    scene = load_scene(SCENE)
    fine = push_straight(scene, depth=0.02)
    coarse = TruthPhysics(scene)
    p, R = start_base_pose(scene)
    info = coarse.step(fine.model.p_base, R)
    assert info.ok and info.substeps >= 20 / (0.25 * 0.5)
    assert abs(coarse.depth - fine.depth) < 1e-6
    assert np.linalg.norm(coarse.model.tip_position() - fine.model.tip_position()) < 2e-5
