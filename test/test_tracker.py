"""The stereo tracker core (no ROS), against images rendered with the default scene's
cameras and noise: tip and shape accuracy for straight and bent needles (shapes from
the needle model) at 10-80 mm, the Kalman filter's noise reduction and outlier gate,
and every bad-frame case returning a status and a reason without raising. Camera,
triangulation, fit and pairing pieces are checked against independent references."""

import copy
import math
from pathlib import Path

import cv2
import numpy as np
import pytest

from needle_model.demo import insert_straight
from sim_phantom.cameras import stereo_pair
from sim_phantom.render import StereoRenderer
from sim_phantom.scene import load_scene, scene_from_dict
from stereo_tracker import tracker as tracker_mod
from stereo_tracker.camera import CameraInfoError, CameraModel, fundamental_matrix
from stereo_tracker.pairing import StereoPairer
from stereo_tracker.shape import (
    CubicCurve,
    ShapeFilter,
    cut_at_plane,
    fit_curve,
    lagrange_basis,
    resample_matrix,
)
from stereo_tracker.stereo import epipolar_matches, triangulate
from stereo_tracker.tracker import (
    ConfigError,
    Frame,
    StereoTracker,
    TrackerConfig,
    orientation_frame,
    orientations,
    tip_orientation,
)

ROOT = Path(__file__).resolve().parents[1]
DEPTHS = (0.010, 0.030, 0.060, 0.080)
FRAMES = 20
TIP_GOAL, SHAPE_GOAL = 0.25e-3, 0.30e-3  # m RMS (the tracker's accuracy goals)


# --------------------------------------------------------------------------- fixtures


@pytest.fixture(scope='module')
def scene():
    return load_scene(ROOT / 'config' / 'scenes' / 'default.yaml')


@pytest.fixture(scope='module')
def renderer(scene):
    return StereoRenderer(scene)


@pytest.fixture(scope='module')
def model_shapes(scene):
    """Needle-model shapes (model frame: entry at (0, 0, L), insertion along +z,
    bevel bending towards -y) of the default beveled needle pushed straight into
    K_T = 2e4 N/m^2, at each depth of DEPTHS: {depth: (points (n, 3), tip)}."""
    L = scene.needle.length
    out = {}
    for D, _tip, model in insert_straight(2e4, max(DEPTHS), needle=scene.needle_model_needle()):
        for d in DEPTHS:
            if d not in out and abs(D - d) < 5e-5:
                out[d] = (model.point_at(np.linspace(0.0, L, 2521)), model.tip_position())
    assert set(out) == set(DEPTHS)
    return out


def to_world(scene, X_model, azimuth):
    """Model frame -> world: entry on the insertion point, +z on the insertion
    direction, the model's bevel side (-y) turned to ``azimuth`` (rad) about it."""
    ins, L = scene.insertion, scene.needle.length
    d = ins.direction
    ref = np.array([1.0, 0.0, 0.0]) if abs(d[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    e1 = np.cross(d, ref)
    e1 /= np.linalg.norm(e1)
    e2 = np.cross(d, e1)
    y = -(math.cos(azimuth) * e1 + math.sin(azimuth) * e2)  # model -y -> azimuth
    R = np.column_stack([np.cross(y, d), y, d])
    return ins.point + (np.asarray(X_model).reshape(-1, 3) - [0.0, 0.0, L]) @ R.T


def straight_needle(scene, depth, n=2521):
    ins, L = scene.insertion, scene.needle.length
    s = np.linspace(0.0, L, n)
    return ins.point + depth * ins.direction - (L - s)[:, None] * ins.direction


def make_tracker(scene, cameras, **kw):
    ins = scene.insertion
    cfg = TrackerConfig(
        insertion_point=tuple(ins.point),
        insertion_direction=tuple(ins.direction),
        needle_diameter=scene.needle.d_out,
        **kw,
    )
    tr = StereoTracker(cfg)
    for side, cam in zip(('left', 'right'), cameras, strict=True):
        assert tr.set_camera_info(side, cam.camera_info_dict()) == ''
    return tr


def distance_to_polyline(poly, q):
    a, b = poly[:-1], poly[1:]
    seg = b - a
    L2 = (seg * seg).sum(axis=1)
    t = np.clip(((q[:, None, :] - a[None]) * seg[None]).sum(axis=2) / L2[None], 0.0, 1.0)
    p = a[None] + t[..., None] * seg[None]
    return np.linalg.norm(q[:, None, :] - p, axis=2).min(axis=1)


def run(tr, renderer, points, frames, rng, t0=0.0, encoding='mono8'):
    out = []
    for i in range(frames):
        a, b = renderer.render(points, rng)
        if encoding == 'rgb8':
            a, b = (np.repeat(x[:, :, None], 3, axis=2) for x in (a, b))
        t = t0 + i / 30.0
        out.append(tr.process(Frame(a, encoding, t), Frame(b, encoding, t)))
    return out


# --------------------------------------------------------------------------- accuracy

CASES = [('straight', None)] + [('bent', az) for az in (0.0, math.pi / 2)]
ACCURACY = {}


@pytest.mark.parametrize('depth', DEPTHS, ids=lambda d: f'{d * 1e3:.0f}mm')
@pytest.mark.parametrize('kind,azimuth', CASES, ids=['straight', 'bent-across', 'bent-in-depth'])
def test_tip_and_shape_accuracy_over_noisy_frames(scene, renderer, model_shapes, kind, azimuth, depth):
    """~20 noisy frames of a static needle: filtered tip and shape errors (RMS over the
    frames) within the goals; the raw per-frame measurement too."""
    if kind == 'straight':
        pts = straight_needle(scene, depth)
        tip = pts[-1]
    else:
        X, tip_m = model_shapes[depth]
        pts, tip = to_world(scene, X, azimuth), to_world(scene, tip_m, azimuth)[0]
    tr = make_tracker(scene, renderer.cameras)
    results = run(tr, renderer, pts, FRAMES, np.random.default_rng(11))
    bad = [(r.status, r.reason) for r in results if not r.ok]
    assert not bad, bad
    u = np.linspace(0.0, 1.0, 41)
    tip_f = np.array([r.tip for r in results])
    tip_r = np.array([r.measured.tip for r in results])
    shape_f = np.concatenate([distance_to_polyline(pts, r.curve.point(u)) for r in results])
    shape_r = np.concatenate([distance_to_polyline(pts, r.measured.point(u)) for r in results])
    rms = {
        name: float(np.sqrt(np.mean(e**2)))
        for name, e in (
            ('tip', np.linalg.norm(tip_f - tip, axis=1)),
            ('tip_raw', np.linalg.norm(tip_r - tip, axis=1)),
            ('shape', shape_f),
            ('shape_raw', shape_r),
        )
    }
    ACCURACY[(kind, azimuth, depth)] = rms
    text = ', '.join(f'{k} {v * 1e3:.3f} mm' for k, v in rms.items())
    print(f'\n{kind} az={azimuth} depth {depth * 1e3:.0f} mm: {text}')
    assert rms['tip'] <= TIP_GOAL and rms['tip_raw'] <= TIP_GOAL, text
    assert rms['shape'] <= SHAPE_GOAL and rms['shape_raw'] <= SHAPE_GOAL, text
    # the curve runs from where the needle crosses the surface (the model's needle is
    # pushed off the insertion point by the tissue), over the inserted arc length
    c = results[-1].curve
    h = (pts - scene.insertion.point) @ scene.insertion.direction
    k = int(np.argmax(h >= 0.0))
    crossing = pts[k - 1] + (pts[k] - pts[k - 1]) * (0.0 - h[k - 1]) / (h[k] - h[k - 1])
    assert np.linalg.norm(c.entry - crossing) < 0.3e-3
    inside = np.vstack([crossing, pts[h >= 0.0]])
    true_length = np.linalg.norm(np.diff(inside, axis=0), axis=1).sum()
    assert c.length == pytest.approx(true_length, abs=0.3e-3)


def test_kalman_filter_lowers_the_noise_of_a_static_needle(scene, renderer, model_shapes):
    X, _ = model_shapes[0.060]
    pts = to_world(scene, X, math.pi / 4)
    tr = make_tracker(scene, renderer.cameras)
    results = run(tr, renderer, pts, 40, np.random.default_rng(2))
    assert all(r.ok for r in results)
    raw = np.array([r.measured.tip for r in results])[10:]
    filt = np.array([r.tip for r in results])[10:]
    std_raw = float(np.sqrt(raw.var(axis=0).sum()))
    std_filt = float(np.sqrt(filt.var(axis=0).sum()))
    print(f'\nstatic tip std: raw {std_raw * 1e6:.1f} um, filtered {std_filt * 1e6:.1f} um')
    assert std_filt < 0.8 * std_raw
    raw_c = np.array([r.measured.C for r in results])[10:]
    filt_c = np.array([r.curve.C for r in results])[10:]
    assert filt_c.std(axis=0).sum() < raw_c.std(axis=0).sum()


def displaced_tip(scene, pts, offset, last=0.010):
    """The needle with its last ``last`` m bent smoothly so the tip moves by ``offset``."""
    s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(pts, axis=0), axis=1))])
    w = np.clip((s - (s[-1] - last)) / last, 0.0, 1.0) ** 2
    return pts + w[:, None] * np.asarray(offset)


@pytest.mark.parametrize('offset', [(0.005, 0.0, 0.0), (0.0, 0.005, 0.0)], ids=['across', 'in-depth'])
def test_a_frame_with_the_tip_5mm_off_is_rejected_and_the_output_does_not_jump(
    scene, renderer, model_shapes, offset
):
    X, _ = model_shapes[0.030]
    pts = to_world(scene, X, 0.0)
    tr = make_tracker(scene, renderer.cameras)
    rng = np.random.default_rng(4)
    before = run(tr, renderer, pts, 10, rng)
    assert all(r.ok for r in before)
    out = run(tr, renderer, displaced_tip(scene, pts, offset), 1, rng, t0=10 / 30)[0]
    assert out.status == 'rejected', (out.status, out.reason)
    assert 'outlier' in out.reason and tr.counters['rejected'] == 1
    assert out.points is None and out.tip is None  # nothing to publish
    assert np.linalg.norm(out.measured.tip - before[-1].tip) > 3e-3  # it was measured 5 mm off
    assert np.linalg.norm(out.curve.tip - before[-1].tip) < 0.05e-3  # the estimate held
    after = run(tr, renderer, pts, 3, rng, t0=11 / 30)
    assert all(r.ok for r in after)
    assert max(np.linalg.norm(r.tip - before[-1].tip) for r in after) < 0.05e-3


def test_the_tip_5mm_further_along_the_needle_is_rejected_by_the_length_gate(scene, renderer):
    tr = make_tracker(scene, renderer.cameras)
    rng = np.random.default_rng(6)
    assert all(r.ok for r in run(tr, renderer, straight_needle(scene, 0.030), 8, rng))
    out = run(tr, renderer, straight_needle(scene, 0.035), 1, rng, t0=8 / 30)[0]
    assert out.status == 'rejected' and 'length innovation +5.0' in out.reason, out.reason


def test_a_real_jump_is_followed_after_max_rejections(scene, renderer):
    tr = make_tracker(scene, renderer.cameras, max_rejections=3)
    rng = np.random.default_rng(8)
    run(tr, renderer, straight_needle(scene, 0.030), 5, rng)
    res = run(tr, renderer, straight_needle(scene, 0.040), 4, rng, t0=5 / 30)
    assert [r.status for r in res] == ['rejected', 'rejected', 'ok', 'ok']
    assert 'restarted after 3 rejections' in res[2].reason and tr.counters['restarts'] == 1
    assert np.linalg.norm(res[3].tip - straight_needle(scene, 0.040)[-1]) < 0.1e-3


def test_the_filter_follows_an_insertion_without_lag_or_rejections(scene, renderer):
    """6 mm/s insertion (0.2 mm per frame at 30 Hz): the filtered tip stays within the
    goal of the true one; the length filter's rate follows."""
    tr = make_tracker(scene, renderer.cameras)
    rng = np.random.default_rng(12)
    errs = []
    for i in range(40):
        pts = straight_needle(scene, 0.020 + 0.0002 * i)
        r = run(tr, renderer, pts, 1, rng, t0=i / 30)[0]
        assert r.ok, (i, r.status, r.reason)
        errs.append(np.linalg.norm(r.tip - pts[-1]))
    print(f'\ninsertion: tip error max {max(errs[10:]) * 1e3:.3f} mm after 10 frames')
    assert max(errs[10:]) < 0.1e-3
    assert tr.filter.kf_len.x[1, 0] == pytest.approx(0.006, abs=0.001)


@pytest.mark.parametrize(
    'direction',
    [(0.3, 0.0, -1.0), (0.0, 0.3, -1.0), (0.25, 0.25, -1.0)],
    ids=['tilted-across', 'tilted-in-depth', 'tilted-both'],
)
def test_oblique_insertions_are_tracked(scene, direction):
    """Insertion directions 17-20 deg off vertical: the strip follows the projected axis."""
    raw = copy.deepcopy(scene.raw)
    raw['insertion']['direction'] = list(direction)
    sc = scene_from_dict(raw)
    rend = StereoRenderer(sc)
    pts = straight_needle(sc, 0.05)
    res = run(make_tracker(sc, rend.cameras), rend, pts, 5, np.random.default_rng(0))
    assert all(r.ok for r in res), [r.reason for r in res]
    assert np.linalg.norm(res[-1].tip - pts[-1]) < TIP_GOAL
    u = np.linspace(0.0, 1.0, 41)
    assert np.sqrt(np.mean(distance_to_polyline(pts, res[-1].curve.point(u)) ** 2)) < SHAPE_GOAL


# --------------------------------------------------------------------------- bad frames


@pytest.fixture
def tracker(scene, renderer):
    return make_tracker(scene, renderer.cameras)


@pytest.fixture(scope='module')
def good_pair(scene, renderer):
    return renderer.render(straight_needle(scene, 0.03), np.random.default_rng(1))


def test_rgb8_is_converted_to_mono(scene, renderer, tracker):
    res = run(tracker, renderer, straight_needle(scene, 0.03), 2, np.random.default_rng(3), encoding='rgb8')
    assert all(r.ok for r in res), [r.reason for r in res]
    assert np.linalg.norm(res[-1].tip - straight_needle(scene, 0.03)[-1]) < 0.1e-3


def test_unknown_encoding_is_skipped_with_a_reason(tracker, good_pair):
    a, b = good_pair
    r = tracker.process(Frame(a, 'yuv422', 1.0), Frame(b, 'mono8', 1.0))
    assert r.status == 'skipped' and 'left image: unsupported encoding' in r.reason
    assert tracker.counters['skipped'] == 1


def test_missing_or_bad_camera_info(scene, good_pair):
    a, b = good_pair
    tr = StereoTracker(TrackerConfig())
    r = tr.process(Frame(a, 'mono8', 1.0), Frame(b, 'mono8', 1.0))
    assert r.status == 'skipped' and 'no camera_info' in r.reason
    left, right = stereo_pair(scene)
    tr.set_camera_info('left', left.camera_info_dict())
    info = right.camera_info_dict()
    info['p'] = [0.0] * 12
    assert 'singular' in tr.set_camera_info('right', info)
    r = tr.process(Frame(a, 'mono8', 2.0), Frame(b, 'mono8', 2.0))
    assert r.status == 'skipped' and 'right camera_info invalid' in r.reason
    info['p'] = right.camera_info_dict()['p']
    info['distortion_model'] = 'fisheye9'
    assert 'not supported' in tr.set_camera_info('right', info)


def test_image_size_must_match_its_camera_info(tracker, good_pair):
    a, b = good_pair
    r = tracker.process(Frame(a, 'mono8', 1.0), Frame(b[::2, ::2].copy(), 'mono8', 1.0))
    assert r.status == 'skipped' and 'right image is 320x240 but its camera_info says 640x480' in r.reason


def test_left_and_right_cameras_of_different_sizes(scene):
    """A right camera at 800x600 (same field of view): tracked like the default pair."""
    raw = copy.deepcopy(scene.raw)
    rc = raw['cameras']['right']
    k = 800 / rc.get('width', 640)
    rc.update(
        width=800, height=600, fx=rc.get('fx', 1200.0) * k, fy=rc.get('fy', 1200.0) * k, cx=399.5, cy=299.5
    )
    sc = scene_from_dict(raw)
    rend = StereoRenderer(sc)
    tr = make_tracker(sc, rend.cameras)
    pts = straight_needle(sc, 0.05)
    res = run(tr, rend, pts, 3, np.random.default_rng(5))
    assert all(r.ok for r in res), [r.reason for r in res]
    assert res[1].detections[1].uv.shape[1] == 2 and rend.right_camera.width == 800
    assert np.linalg.norm(res[-1].tip - pts[-1]) < 0.1e-3


def test_empty_black_and_needle_free_images(scene, renderer, tracker, good_pair):
    a, b = good_pair
    r = tracker.process(Frame(np.zeros((0, 0), np.uint8), 'mono8', 1.0), Frame(b, 'mono8', 1.0))
    assert r.status == 'skipped' and 'empty image' in r.reason
    r = tracker.process(Frame(np.zeros_like(a), 'mono8', 2.0), Frame(b, 'mono8', 2.0))
    assert r.status == 'not_found' and 'too dark' in r.reason
    empty = renderer.render(np.zeros((0, 3)), np.random.default_rng(0))
    r = tracker.process(Frame(empty[0], 'mono8', 3.0), Frame(empty[1], 'mono8', 3.0))
    assert r.status == 'not_found' and r.reason
    assert tracker.counters['not_found'] == 2


def test_needle_not_inserted_yet(scene, renderer, tracker):
    above = straight_needle(scene, -0.004)  # tip 4 mm above the surface
    r = run(tracker, renderer, above, 1, np.random.default_rng(0))[0]
    assert r.status == 'not_found' and 'insertion point' in r.reason


def test_two_dark_curves_are_ambiguous_and_nothing_is_published(scene, renderer, tracker):
    pts = straight_needle(scene, 0.04)
    second = straight_needle(scene, 0.05) + [0.004, 0.0, 0.0]  # a second needle 4 mm away
    rng = np.random.default_rng(0)
    a = renderer.left.render(np.vstack([pts, [[np.nan] * 3], second]), rng)
    b = renderer.right.render(np.vstack([pts, [[np.nan] * 3], second]), rng)
    r = tracker.process(Frame(a, 'mono8', 1.0), Frame(b, 'mono8', 1.0))
    assert r.status == 'ambiguous' and 'two dark curves' in r.reason, r.reason
    assert r.points is None and r.tip is None and tracker.counters['ambiguous'] == 1


def test_stamps_out_of_order_and_unpaired_frames(scene, renderer, tracker, good_pair):
    a, b = good_pair
    assert tracker.process(Frame(a, 'mono8', 2.0), Frame(b, 'mono8', 2.0)).ok
    r = tracker.process(Frame(a, 'mono8', 1.0), Frame(b, 'mono8', 1.0))
    assert r.status == 'skipped' and 'out of order' in r.reason
    # through the pairer: exact stamps pair, a lone frame is dropped and counted
    assert tracker.push('left', Frame(a, 'mono8', 3.0)) == []
    assert [x.status for x in tracker.push('right', Frame(b, 'mono8', 3.0))] == ['ok']
    assert tracker.push('left', Frame(a, 'mono8', 3.5)) == []  # never gets a partner
    assert tracker.push('left', Frame(a, 'mono8', 4.0)) == []
    assert [x.status for x in tracker.push('right', Frame(b, 'mono8', 4.0))] == ['ok']
    assert tracker.counters['dropped'] == 1 and 'never paired' in tracker.last_drop_reason
    assert tracker.push('right', Frame(b, 'mono8', 3.9)) == []  # older than the last pair
    assert tracker.counters['dropped'] == 2 and 'out of order' in tracker.last_drop_reason


def test_an_internal_error_is_a_result_not_an_exception(tracker, good_pair, monkeypatch):
    def boom(*args):
        raise RuntimeError('synthetic failure')

    monkeypatch.setattr(tracker_mod, 'detect_needle', boom)
    a, b = good_pair
    r = tracker.process(Frame(a, 'mono8', 1.0), Frame(b, 'mono8', 1.0))
    assert r.status == 'error' and 'synthetic failure' in r.reason and tracker.counters['errors'] == 1


def test_config_values_out_of_range_name_the_setting():
    with pytest.raises(ConfigError, match='pairing_tolerance'):
        TrackerConfig(pairing_tolerance=-1.0)
    with pytest.raises(ConfigError, match='insertion_direction'):
        TrackerConfig(insertion_direction=(0.0, 0.0, 0.0))
    with pytest.raises(ConfigError, match='unknown setting'):
        TrackerConfig.from_dict({'pairing_tolerence': 0.1})


# --------------------------------------------------------------------------- pieces


def test_pairing_within_a_tolerance():
    p = StereoPairer(tolerance=0.004)
    f = lambda t: Frame(None, 'mono8', t)  # noqa: E731
    assert p.push('left', f(1.000)) == ([], [])
    pairs, dropped = p.push('right', f(1.003))
    assert len(pairs) == 1 and pairs[0][0].stamp == 1.000 and not dropped
    p.push('left', f(1.100))
    pairs, dropped = p.push('right', f(1.110))  # 10 ms: no pair, the left can never pair
    assert pairs == [] and len(dropped) == 1 and dropped[0][0] == 'left'


def test_camera_model_matches_the_simulated_cameras(scene):
    rng = np.random.default_rng(0)
    for cam in stereo_pair(scene):
        m = CameraModel.from_camera_info(cam.camera_info_dict())
        np.testing.assert_allclose(m.K_p, cam.K, atol=1e-9)
        np.testing.assert_allclose(m.R_p, cam.R_cw, atol=1e-12)
        np.testing.assert_allclose(m.center, cam.position, atol=1e-12)
        X = scene.insertion.point + rng.uniform(-0.03, 0.03, (50, 3))
        np.testing.assert_allclose(m.project(X), cam.project(X), atol=1e-9)


def test_distorted_and_rectified_cameras_are_consistent():
    """With distortion and a rectification rotation (the ROS stereo convention,
    P = K' [I | t']), raw pixels map to the ideal pixels P predicts."""
    K = np.array([[800.0, 0, 330], [0, 805, 250], [0, 0, 1]])
    D = np.array([-0.2, 0.05, 0.001, -0.0005, 0.0])
    R = cv2.Rodrigues(np.array([0.02, -0.05, 0.01]))[0]
    Kp = np.array([[780.0, 0, 320], [0, 780, 240], [0, 0, 1]])
    P = Kp @ np.hstack([np.eye(3), [[-0.1], [0.0], [0.0]]])
    cam = CameraModel(width=640, height=480, K=K, D=D, R=R, P=P)
    rng = np.random.default_rng(1)
    X = np.column_stack([rng.uniform(-0.1, 0.1, 40), rng.uniform(-0.08, 0.08, 40), rng.uniform(0.4, 0.8, 40)])
    raw = cam.project(X)
    np.testing.assert_allclose(cam.ideal_from_raw(raw), cam.project_ideal(X), atol=1e-3)
    with pytest.raises(CameraInfoError, match='rotation'):
        CameraModel(width=640, height=480, K=K, D=D, R=2 * R, P=P)


def test_triangulation_and_epipolar_matching_recover_world_points(scene):
    left, right = (CameraModel.from_camera_info(c.camera_info_dict()) for c in stereo_pair(scene))
    s = np.linspace(0.0, 0.06, 200)
    X = scene.insertion.point + np.column_stack([0.002 * (s / 0.06) ** 2, 0.003 * (s / 0.06) ** 3, -s])
    xl, xr = left.project_ideal(X), right.project_ideal(X)
    np.testing.assert_allclose(triangulate(left.P, right.P, xl, xr), X, atol=1e-9)
    F = fundamental_matrix(left, right)
    idx, m = epipolar_matches(F, xl[::7], xr)
    assert len(idx) >= 25
    Y = triangulate(left.P, right.P, xl[::7][idx], m)
    np.testing.assert_allclose(Y, X[::7][idx], atol=2e-6)  # polyline interpolation only


def test_the_batched_triangulation_is_opencvs(scene):
    """triangulate (numpy, batched) against cv2.triangulatePoints on the same pixel pairs,
    exact and with 0.5 px of noise (the noisy case is where two ways of solving the
    same DLT could part): within 1e-9 m; and no points gives no points."""
    from stereo_tracker.stereo import triangulate_opencv

    left, right = (CameraModel.from_camera_info(c.camera_info_dict()) for c in stereo_pair(scene))
    rng = np.random.default_rng(5)
    X = scene.insertion.point + rng.uniform([-0.01, -0.01, -0.08], [0.01, 0.01, 0.01], (300, 3))
    xl, xr = left.project_ideal(X), right.project_ideal(X)
    for noise in (0.0, 0.5):
        nl = xl + rng.normal(0.0, noise, xl.shape)
        nr = xr + rng.normal(0.0, noise, xr.shape)
        np.testing.assert_allclose(
            triangulate(left.P, right.P, nl, nr),
            triangulate_opencv(left.P, right.P, nl, nr),
            rtol=0,
            atol=1e-9,
        )
    assert triangulate(left.P, right.P, np.zeros((0, 2)), np.zeros((0, 2))).shape == (0, 3)


def test_cubic_fit_resampling_and_cut():
    C = np.array([[0, 0, 0], [0.001, 0.0, 0.01], [0.003, 0.001, 0.02], [0.006, 0.003, 0.03]], float)
    true = CubicCurve(C, 1.0)
    u = np.linspace(0, 1, 4001)
    P = true.point(u)
    fit = fit_curve(P[::40], direction=[0, 0, 1.0])
    dense = fit.curve.point(np.linspace(0, 1, 201))
    # not exact: the fit's parameter follows arc length, which this cubic's does not
    assert distance_to_polyline(P, dense).max() < 1e-5
    # control points at 0, L/3, 2L/3, L of the arc length
    seg = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(P, axis=0), axis=1))])
    for k, frac in enumerate((0.0, 1 / 3, 2 / 3, 1.0)):
        target = P[np.argmin(np.abs(seg - frac * seg[-1]))]
        assert np.linalg.norm(fit.curve.C[k] - target) < 2e-5
    assert fit.curve.length == pytest.approx(seg[-1], abs=1e-5)
    # resampling is exact: the same curve over a different parameter range
    M = resample_matrix(0.5)
    half = CubicCurve(M @ C, 0.5)
    np.testing.assert_allclose(half.point(u), true.point(0.5 * u), atol=1e-15)
    np.testing.assert_allclose(lagrange_basis([0, 1 / 3, 2 / 3, 1]), np.eye(4), atol=1e-12)
    cut = cut_at_plane(true, [0, 0, 0.015], [0, 0, 1.0])
    assert cut.entry[2] == pytest.approx(0.015, abs=1e-12)
    np.testing.assert_allclose(cut.tip, C[3], atol=1e-12)


def test_shape_filter_restarts_when_stale():
    f = ShapeFilter()
    C = np.array([[0, 0, 0], [0, 0, -0.01], [0, 0, -0.02], [0, 0, -0.03]], float)
    assert f.update(CubicCurve(C, 0.03), 0.0).accepted
    out = f.update(CubicCurve(C + 0.01, 0.03), 5.0)  # long after: a fresh start
    assert out.accepted and out.restarted and 'no accepted frame' in out.reason


def test_orientations_put_z_on_the_tangent_and_stay_steady():
    t = np.array([[0, 0, -1.0], [0.01, 0, -1], [0, 0.02, -1], [0.3, 0.2, -1]])
    t /= np.linalg.norm(t, axis=1, keepdims=True)
    q = orientations(t, [0, 0, -1.0])
    from scipy.spatial.transform import Rotation

    Rs = Rotation.from_quat(q)
    np.testing.assert_allclose(Rs.apply([0, 0, 1.0]), t, atol=1e-12)
    x = Rs.apply([1.0, 0, 0])
    assert np.all(x[:3] @ x[0] > 0.999)  # x barely turns for small tangent changes


@pytest.mark.parametrize('ref', [[0, 0, -1.0], [0, 0, 1.0], [0.3, -0.2, -0.9], [1.0, 0, 0]])
def test_orientations_equal_scipys_composition_of_smallest_rotations(ref):
    """The vectorised quaternions against scipy's Rotation algebra: the smallest rotation
    ref -> t (from its axis-angle: axis ref x t, angle acos(ref . t)) after the smallest
    rotation z -> ref; tangents include ref itself and its opposite (a half turn)."""
    from scipy.spatial.transform import Rotation

    ref = np.asarray(ref, float) / np.linalg.norm(ref)
    rng = np.random.default_rng(4)
    t = np.vstack([ref, -ref, rng.normal(size=(20, 3)), ref + 0.05 * rng.normal(size=(5, 3))])
    t /= np.linalg.norm(t, axis=1, keepdims=True)
    q = orientations(t, ref)

    def smallest(a, b):
        ax = np.cross(a, b)
        ang = math.atan2(np.linalg.norm(ax), float(a @ b))
        if np.linalg.norm(ax) < 1e-9:
            if a @ b > 0:
                return Rotation.identity()
            ax = np.cross(a, [1.0, 0, 0])
            if np.linalg.norm(ax) < 1e-6:
                ax = np.cross(a, [0, 1.0, 0])
        return Rotation.from_rotvec(ang * ax / np.linalg.norm(ax))

    base = smallest(np.array([0, 0, 1.0]), ref)
    for qi, ti in zip(q, t, strict=True):
        expect = (smallest(ref, ti) * base).as_matrix()
        np.testing.assert_allclose(Rotation.from_quat(qi).as_matrix(), expect, atol=1e-9)
        np.testing.assert_allclose(np.linalg.norm(qi), 1.0, atol=1e-12)


@pytest.mark.parametrize('ref', [[0, 0, -1.0], [0, 0, 1.0], [0.3, -0.2, -0.9], [1.0, 0, 0]])
def test_the_tip_orientation_in_floats_equals_the_vectorised_one(ref):
    """tip_orientation (scalar, the tip's publication) against orientations (tested
    against scipy above) on tangents of any length: random ones, the reference, its
    opposite (the half turn) and near both."""
    rng = np.random.default_rng(11)
    r = np.asarray(ref, float) / np.linalg.norm(ref)
    t = np.vstack(
        [
            r,
            -r,
            3.0 * r,
            rng.normal(size=(30, 3)),
            r + 1e-7 * rng.normal(size=(3, 3)),
            -r + 1e-3 * rng.normal(size=(3, 3)),
        ]
    )
    frame = orientation_frame(ref)
    eps = np.finfo(float).eps
    for ti in t:
        # both round 1 + r.t (the dot product summed in another order) and divide by the
        # norm of (r x t, 1 + r.t), sqrt(2 (1 + r.t)): an absolute error of a few eps
        # grows by its inverse near the half turn (4e-13 at 1e-3 from -r)
        c = 1.0 + float(r @ ti) / np.linalg.norm(ti)
        bound = 8 * eps / math.sqrt(2.0 * c) if c > 1e-12 else 8 * eps
        np.testing.assert_allclose(
            tip_orientation(ti, frame), orientations(ti[None], ref)[0], rtol=0, atol=max(bound, 8 * eps)
        )


def test_the_perception_bench_times_the_tracker_on_rendered_pairs(scene):
    """scripts/bench_perception.py's tracker bench (its 10 ms target is reported there,
    not timed here): a finite, positive median over pairs that all tracked ``ok`` (the
    bench times the path the cell runs, not a failing one)."""
    import sys

    sys.path.insert(0, str(ROOT / 'scripts'))
    import bench_perception

    ms, tracked = bench_perception.tracker_pair_ms(scene, 3)
    assert np.isfinite(ms) and ms > 0
    assert tracked['pairs'] == 3 and tracked['ok'] == 3, tracked


def test_a_view_detected_before_its_pair_gives_the_same_result(scene, renderer):
    """predetect (the node runs it on the first image of a pair while the other is on
    its way) against detecting both views in process: the same tip, shape and status
    frame after frame; a detection made before the camera changed is not used."""
    rng = np.random.default_rng(11)
    pairs = [renderer.render(straight_needle(scene, 0.02 + 0.0001 * k), rng) for k in range(6)]
    plain, early = make_tracker(scene, renderer.cameras), make_tracker(scene, renderer.cameras)
    for k, (a, b) in enumerate(pairs):
        t = k / 30.0
        r0 = plain.process(Frame(a, 'mono8', t), Frame(b, 'mono8', t))
        left = Frame(a, 'mono8', t)
        assert early.predetect('left', left) and left.detection is not None
        r1 = early.process(left, Frame(b, 'mono8', t))
        assert r0.status == r1.status == 'ok', (r0.reason, r1.reason)
        assert r1.detections[0] is left.detection[1]
        np.testing.assert_array_equal(r0.points, r1.points)
        np.testing.assert_array_equal(r0.tip, r1.tip)
    # a new camera_info after the early detection: process detects again
    a, b = pairs[0]
    left = Frame(a, 'mono8', 1.0)
    early.predetect('left', left)
    stale = left.detection
    info = renderer.cameras[0].camera_info_dict()
    info['k'] = list(info['k'])
    info['p'] = list(info['p'])
    info['k'][2] += 0.5  # the principal point moved half a pixel
    info['p'][2] += 0.5 * info['p'][10]
    assert early.set_camera_info('left', info) == ''
    res = early.process(left, Frame(b, 'mono8', 1.0))
    assert res.detections[0] is not stale[1]
    # an unusable frame is not detected early; process reports it as before
    bad = Frame(None, 'mono8', 2.0, error='empty image (0x0)')
    assert not early.predetect('left', bad) and bad.detection is None
    assert early.process(bad, Frame(b, 'mono8', 2.0)).status == 'skipped'


# --------------------------------------------------------------------------- compiled kernels


def test_the_compiled_line_following_is_the_numpy_one():
    """follow_ridge (numba) against follow_ridge_reference (numpy argmax) on random
    responses with ties (quantised values), gaps (below threshold) and -inf borders,
    float32 strided views (what detect passes) and float64, both directions."""
    from stereo_tracker.detect import follow_ridge, follow_ridge_reference

    rng = np.random.default_rng(3)
    n = 0
    for trial in range(300):
        T, W = int(rng.integers(5, 120)), int(rng.integers(3, 30))
        full = np.round(rng.normal(0.0, 1.0, (T, W + 4)) * 2) / 2  # many equal values
        full[:, :2] = -np.inf
        full[rng.random((T, W + 4)) < 0.05] = -np.inf
        R = full[:, 2 : 2 + W]
        R = R.astype(np.float32) if trial % 3 else R
        start, col = int(rng.integers(0, T)), int(rng.integers(0, W))
        thr = float(rng.choice([-0.5, 0.0, 0.25, 1.0]))
        gap = int(rng.integers(0, 4))
        for step in (-1, 1):
            a = follow_ridge(R, start, col, step, thr, gap)
            b = follow_ridge_reference(R, start, col, step, thr, gap)
            np.testing.assert_array_equal(a[0], b[0])
            np.testing.assert_array_equal(a[1], b[1])
            n += len(a[0])
    assert n > 2000  # the lines were followed, not stopped at once


def test_detection_with_the_compiled_kernel_is_identical_on_rendered_images(scene, renderer, monkeypatch):
    from stereo_tracker import detect

    tr = make_tracker(scene, renderer.cameras)
    rng = np.random.default_rng(5)
    pts = straight_needle(scene, 0.04) + np.outer(np.linspace(0, 1, 2521) ** 2, [0.002, 0.0, 0.0])
    for _ in range(3):
        a, b = renderer.render(pts, rng)
        for side, img in (('left', a), ('right', b)):
            g = tr._geometry(side)
            fast = detect.detect_needle(img, g)
            with monkeypatch.context() as m:
                m.setattr(detect, 'follow_ridge', detect.follow_ridge_reference)
                ref = detect.detect_needle(img, g)
            assert fast.ok and ref.ok
            np.testing.assert_array_equal(fast.uv, ref.uv)
            assert fast.tip_uv.tolist() == ref.tip_uv.tolist()
            # every compiled step by its numpy/OpenCV reference: the same rows, centres
            # to float32 round-off (the kernels sum in another order)
            with monkeypatch.context() as m:
                m.setattr(detect, 'follow_ridge', detect.follow_ridge_reference)
                m.setattr(detect, 'ridge', detect.ridge_reference)
                m.setattr(detect, 'second_ridge_rows', detect.second_ridge_rows_reference)
                m.setattr(detect, '_window_sums', detect.window_sums_reference)
                ref = detect.detect_needle(img, g)
            assert ref.ok
            np.testing.assert_array_equal(fast.t, ref.t)
            np.testing.assert_allclose(fast.uv, ref.uv, rtol=0, atol=1e-4)
            np.testing.assert_allclose(fast.tip_uv, ref.tip_uv, rtol=0, atol=1e-4)
            assert fast.second_ridge_rows == ref.second_ridge_rows


def test_the_compiled_ridge_and_window_sums_are_the_numpy_ones():
    """ridge (numba) against ridge_reference (numpy + cv2.blur): the same float32
    responses and the same strongest columns, on random strips with ties (quantised
    grey levels) and with search columns past the flanks (-inf); second_ridge_rows
    against its numpy count; _window_sums against window_sums_reference to float32
    round-off, on windows with positive, zero and negative darkness."""
    from stereo_tracker import detect

    rng = np.random.default_rng(4)
    rows_seen = 0
    for trial in range(200):
        T, N = int(rng.integers(3, 90)), int(rng.integers(12, 60))
        S = (np.round(rng.uniform(0, 255, (T, N)) / 8) * 8).astype(np.float32)
        k = int(rng.integers(2, 4))
        c_lo = int(rng.integers(0, N // 3))
        c_hi = int(rng.integers(N // 2, N))
        a = detect.ridge(S, k, c_lo, c_hi)
        b = detect.ridge_reference(S, k, c_lo, c_hi)
        assert a[0].tobytes() == np.ascontiguousarray(b[0]).tobytes(), trial
        np.testing.assert_array_equal(a[1], b[1])
        np.testing.assert_array_equal(a[2], b[2])
        Rs = a[0]
        rows = np.sort(rng.choice(T, size=min(T, 20), replace=False))
        cols = rng.integers(0, Rs.shape[1], len(rows))
        sep, thr = int(rng.integers(1, 6)), float(rng.choice([-10.0, 0.0, 5.0, 20.0]))
        assert detect.second_ridge_rows(Rs, rows, cols, sep, thr) == detect.second_ridge_rows_reference(
            Rs, rows, cols, sep, thr
        )
        h, f = int(rng.integers(2, 6)), int(rng.integers(1, 4))
        if N <= 2 * (h + f) + 1:
            continue
        centres = rng.integers(h + f, N - h - f, len(rows))
        S[rows[::3], :] = 100.0  # flat rows: zero darkness
        area, cen = detect._window_sums(S, rows, centres, h, f)
        area_r, cen_r = detect.window_sums_reference(S, rows, centres, h, f)
        np.testing.assert_allclose(area, area_r, rtol=1e-5, atol=1e-3)
        np.testing.assert_array_equal(np.isnan(cen), np.isnan(cen_r))
        np.testing.assert_allclose(cen, cen_r, rtol=0, atol=1e-4)
        rows_seen += int(np.count_nonzero(np.isfinite(cen)))
    assert rows_seen > 500


def test_the_compiled_closest_point_search_is_the_numpy_one():
    """shape._closest_params (numba) against closest_params_reference (numpy) on random
    polylines, with repeated samples (zero-length segments) and points exactly on
    samples (ties between the two neighbouring segments): the same bytes."""
    from stereo_tracker.shape import _closest_params, closest_params_reference

    rng = np.random.default_rng(0)
    for t in range(300):
        m, n = int(rng.integers(8, 80)), int(rng.integers(1, 150))
        pts = np.cumsum(rng.normal(size=(m, 3)) * 1e-3, axis=0)
        if t % 7 == 0:
            pts[3:6] = pts[3]
        s_cum = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(pts, axis=0), axis=1))])
        X = pts[rng.integers(0, m, n)] + rng.normal(size=(n, 3)) * 1e-4
        if t % 5 == 0:
            X[: n // 2] = pts[rng.integers(0, m, n // 2)]
        a, b = _closest_params(pts, s_cum, X), closest_params_reference(pts, s_cum, X)
        assert a[0].tobytes() == b[0].tobytes() and a[1].tobytes() == b[1].tobytes(), t


def test_the_compiled_least_squares_is_lstsq():
    """shape._solve (numba, normal equations in powers of u - 1/2) against
    solve_reference (np.linalg.lstsq): the control points of weighted fits of degree 1,
    2 and 3 to noisy needle-like points with a heavy tip weight agree to 1e-10 m (the
    normal equations square the condition number, up to 7600 here with 4 points and a
    tip weight of 1000; the largest difference over 2000 such fits was 7e-12 m, a
    millionth of the tracking noise); an
    exact cubic is reproduced (its control points are its values at the nodes); a system
    with fewer distinct parameters than coefficients gets lstsq's minimum-norm answer."""
    from stereo_tracker.shape import NODES, _solve, solve_reference

    rng = np.random.default_rng(8)
    for _trial in range(200):
        n = int(rng.integers(4, 60))
        u = np.sort(rng.uniform(0.0, 1.0, n))
        u[0], u[-1] = 0.0, 1.0
        X = np.column_stack([0.01 * u**2, 0.002 * u**3, 0.06 * u]) + rng.normal(0, 1e-4, (n, 3))
        w = np.ones(n)
        w[-1] = float(rng.choice([1.0, 100.0, 1000.0]))
        for degree in (1, 2, 3):
            np.testing.assert_allclose(
                _solve(u, X, w, degree), solve_reference(u, X, w, degree), rtol=0, atol=1e-10
            )
    coef = rng.normal(size=(4, 3))
    u = np.linspace(0.0, 1.0, 9)
    X = np.vander(u, 4, increasing=True) @ coef
    np.testing.assert_allclose(
        _solve(u, X, np.ones(9), 3), np.vander(NODES, 4, increasing=True) @ coef, rtol=0, atol=1e-13
    )
    u = np.array([0.0, 0.0, 1.0, 1.0, 1.0])  # two distinct values, a cubic
    X = rng.normal(size=(5, 3))
    np.testing.assert_array_equal(_solve(u, X, np.ones(5), 3), solve_reference(u, X, np.ones(5), 3))


def test_the_hot_path_helpers_equal_numpy_and_filterpy():
    """shape.median, white_noise_q2, kron_eye3 and tracker._cross (the tracker's
    per-frame shortcuts) against what they replace: np.median (odd and even sizes, ties,
    float32, float64 and uint8, infinities, strided views), filterpy's
    Q_discrete_white_noise, np.kron and np.cross (the same bytes)."""
    from filterpy.common import Q_discrete_white_noise

    from stereo_tracker.shape import kron_eye3, median, white_noise_q2

    rng = np.random.default_rng(3)
    for n in (1, 2, 3, 4, 7, 10, 201, 1000):
        for dtype in (np.float32, np.float64):
            a = rng.normal(size=n).astype(dtype)
            assert median(a) == float(np.median(a))
            b = np.round(a * 2) / 2  # many ties
            assert median(b) == float(np.median(b))
        u = rng.integers(200, 256, n).astype(np.uint8)  # integers: no overflow in the mean
        assert median(u) == float(np.median(u))
    c = rng.normal(size=(40, 30)).astype(np.float32)
    c[3, 4] = -np.inf
    assert median(c[::2, ::3]) == float(np.median(c[::2, ::3]))
    assert median(c) == float(np.median(c))
    assert math.isnan(median(np.array([])))
    from stereo_tracker.tracker import _cross

    a, B = rng.normal(size=3), rng.normal(size=(21, 3))
    for x, y in ((a, B), (B, a), (a, a), (B, B), (a, [1.0, 0.0, 0.0]), (B[:, :3], a)):
        assert _cross(x, y).tobytes() == np.cross(x, y).tobytes()
    for dt in (1e-3, 1.0 / 30.0, 0.5, 2.0):
        for var in (1e-8, 1.0):
            np.testing.assert_allclose(
                white_noise_q2(dt, var), Q_discrete_white_noise(2, dt, var), rtol=1e-15, atol=0
            )
    for n in (1, 4):
        M = rng.normal(size=(n, n))
        assert np.array_equal(kron_eye3(M), np.kron(M, np.eye(3)))
