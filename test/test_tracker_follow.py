"""The tracker follows the needle wherever it goes in view (no ROS): the views are
searched around the filter's predicted needle, the surface crossing near the predicted
one, and a lost needle is searched for in the whole region around the insertion axis.
Images rendered with the default scene's cameras and noise (sim_phantom's
StereoRenderer); needle shapes constructed here: bent so that the tip ends 25 mm off
the insertion axis (beyond the 12 mm nominal band), an entry dragged 5 and 9 mm across
the surface, and a needle lost (absent, or hidden under the surface) that reappears
bent elsewhere, with a distractor line in the region."""

import math
from collections import Counter
from pathlib import Path

import numpy as np
import pytest

from sim_phantom.closed_loop import scene_tracker
from sim_phantom.render import StereoRenderer
from sim_phantom.scene import load_scene
from stereo_tracker.detect import detect_needle
from stereo_tracker.tracker import PARAMETERS, Frame, TrackerConfig

ROOT = Path(__file__).resolve().parents[1]
TIP_GOAL, SHAPE_GOAL = 0.25e-3, 0.30e-3  # m RMS (the tracker's accuracy goals)


@pytest.fixture(scope='module')
def scene():
    return load_scene(ROOT / 'config' / 'scenes' / 'default.yaml')


@pytest.fixture(scope='module')
def renderer(scene):
    return StereoRenderer(scene)


def make_tracker(scene, cameras, **kw):
    return scene_tracker(scene, cameras, **kw)  # raises if a camera info is refused


def needle(scene, depth, offset=(0.0, 0.0, 0.0), drag=(0.0, 0.0, 0.0), n=1500):
    """Needle points from 40 mm above the insertion point (the holder's side) to the
    tip: straight in the air down to the surface crossing (the insertion point moved by
    ``drag`` along the surface), then ``depth`` along the insertion direction bending
    away as (h / depth)^2 so that the tip ends ``offset`` off the axis."""
    d = scene.insertion.direction
    p = scene.insertion.point
    entry = p + np.asarray(drag, float)
    top = p - 0.04 * d
    air = top + np.linspace(0.0, 1.0, 200)[:-1, None] * (entry - top)
    h = np.linspace(0.0, depth, n)
    inside = entry + h[:, None] * d + ((h / depth) ** 2)[:, None] * np.asarray(offset, float)
    return np.vstack([air, inside])


def distance_to_polyline(poly, q):
    a, b = poly[:-1], poly[1:]
    seg = b - a
    L2 = (seg * seg).sum(axis=1)
    t = np.clip(((q[:, None, :] - a[None]) * seg[None]).sum(axis=2) / L2[None], 0.0, 1.0)
    p = a[None] + t[..., None] * seg[None]
    return np.linalg.norm(q[:, None, :] - p, axis=2).min(axis=1)


def inserted(scene, pts):
    """The part of a needle polyline past the surface plane."""
    h = (pts - scene.insertion.point) @ scene.insertion.direction
    return pts[h >= 0.0]


def render(renderer, curves, rng):
    """Both views of one or more polylines (NaN rows separate them)."""
    pts = np.vstack([np.vstack([c, np.full((1, 3), np.nan)]) for c in curves])[:-1]
    return renderer.left.render(pts, rng), renderer.right.render(pts, rng)


def process(tr, images, t):
    a, b = images
    return tr.process(Frame(a, 'mono8', t), Frame(b, 'mono8', t))


def tracked_straight(scene, renderer, rng, to=0.040):
    """A tracker that followed a straight insertion 0.5 mm a frame at 30 Hz to ``to``:
    (tracker, depth, frames); its last frame tracked."""
    tr = make_tracker(scene, renderer.cameras)
    depth, k = 0.002, 0
    while depth < to:
        k += 1
        depth += 5e-4
        res = process(tr, render(renderer, [needle(scene, depth)], rng), k / 30.0)
    assert res.ok, res.reason
    return tr, depth, k


@pytest.mark.parametrize(
    'direction', [(1.0, 0.0, 0.0), (-1.0, 1.0, 0.0)], ids=['across-the-view', 'across-and-in-depth']
)
def test_a_needle_bending_25mm_off_the_axis_is_tracked_to_the_accuracy_goal(scene, renderer, direction):
    """Inserted from 10 to 80 mm, 0.5 mm a frame, while bending so that the tip ends
    25 mm off the insertion axis ((depth / 80 mm)^2 of it): every frame tracked, filtered
    tip and shape within the goals over the run and over its last 20 frames (where the
    needle is 20-25 mm off, past the nominal 12 mm band)."""
    lat = np.asarray(direction, float) / np.linalg.norm(direction)
    tr = make_tracker(scene, renderer.cameras)
    rng = np.random.default_rng(21)
    tip_err, shape_err, modes, offs = [], [], Counter(), []
    u = np.linspace(0.0, 1.0, 41)
    for i, depth in enumerate(np.arange(0.010, 0.08001, 0.0005)):
        off = 0.025 * (depth / 0.08) ** 2
        pts = needle(scene, depth, off * lat)
        r = process(tr, render(renderer, [pts], rng), i / 30.0)
        assert r.ok, (i, depth, r.status, r.reason)
        modes[r.search] += 1
        tip_err.append(np.linalg.norm(r.tip - pts[-1]))
        shape_err.append(distance_to_polyline(inserted(scene, pts), r.curve.point(u)))
        axis_off = pts[-1] - scene.insertion.point
        offs.append(
            np.linalg.norm(axis_off - (axis_off @ scene.insertion.direction) * scene.insertion.direction)
        )
    assert offs[-1] == pytest.approx(0.025, abs=1e-6)
    assert modes['follow'] == len(tip_err) - 1  # after the first frame, around the prediction
    tip_err = np.array(tip_err)
    rms_tip = float(np.sqrt(np.mean(tip_err**2)))
    rms_shape = float(np.sqrt(np.mean(np.concatenate(shape_err) ** 2)))
    rms_tip_end = float(np.sqrt(np.mean(tip_err[-20:] ** 2)))
    rms_shape_end = float(np.sqrt(np.mean(np.concatenate(shape_err[-20:]) ** 2)))
    text = (
        f'tip {rms_tip * 1e3:.3f} mm (last 20 {rms_tip_end * 1e3:.3f}), shape {rms_shape * 1e3:.3f} mm '
        f'(last 20 {rms_shape_end * 1e3:.3f}), {len(tip_err)} frames'
    )
    print('\n' + text)
    assert rms_tip <= TIP_GOAL and rms_tip_end <= TIP_GOAL, text
    assert rms_shape <= SHAPE_GOAL and rms_shape_end <= SHAPE_GOAL, text


def test_the_same_run_is_lost_by_the_nominal_band_alone(scene, renderer):
    """The comparison that makes the test above mean something: searching only the
    nominal band (a follow margin and region too narrow to leave it) loses the needle
    once it bends out of the 12 mm band."""
    tr = make_tracker(scene, renderer.cameras, reacquire_half_width=0.012)
    rng = np.random.default_rng(21)
    lost = None
    for i, depth in enumerate(np.arange(0.010, 0.08001, 0.0005)):
        off = 0.025 * (depth / 0.08) ** 2
        r = process(tr, render(renderer, [needle(scene, depth, (off, 0.0, 0.0))], rng), i / 30.0)
        if r.status == 'not_found' and lost is None:
            lost = off
            print(f'\nnominal band only: lost at {off * 1e3:.1f} mm off the axis ({r.reason})')
    assert lost is not None and 0.010 < lost < 0.02, lost


@pytest.mark.parametrize('drag_mm', [5.0, 9.0])
def test_an_entry_dragged_across_the_surface_is_found(scene, renderer, drag_mm):
    """The gel drags the surface crossing 0.1 mm a frame (3 mm/s) up to ``drag_mm`` from the
    insertion point (9 mm: past entry_tolerance, 6 mm), the needle 50 mm in and bent
    5 mm: tracked every frame, and the estimate starts where the needle crosses the
    surface (within 0.3 mm) with the tip within the goal."""
    tr = make_tracker(scene, renderer.cameras)
    rng = np.random.default_rng(5)
    steps = int(round(drag_mm / 0.1))
    for i in range(steps + 5):
        drag = np.array([-1.0, 0.5, 0.0]) / math.sqrt(1.25) * min(i, steps) * 0.1e-3
        pts = needle(scene, 0.05, (0.005, 0.0, 0.0), drag=drag)
        r = process(tr, render(renderer, [pts], rng), i / 30.0)
        assert r.ok, (i, r.status, r.reason)
    crossing = scene.insertion.point + drag
    assert np.linalg.norm(drag) == pytest.approx(drag_mm * 1e-3)
    assert np.linalg.norm(r.curve.entry - crossing) < 0.3e-3, r.curve.entry - crossing
    assert np.linalg.norm(r.tip - pts[-1]) < TIP_GOAL


@pytest.mark.parametrize('hide', ['absent', 'under-the-surface'])
def test_a_lost_needle_is_reacquired_elsewhere_and_not_a_distractor(scene, renderer, hide):
    """Tracked straight at 40 mm; then 6 frames without it (absent, or only its shaft
    above the surface seen) while a distractor line crosses the surface 15 mm beside
    the insertion point: never reported as the needle. Then the needle reappears bent
    20 mm off the axis at 60 mm: with the distractor beside it, refused as ambiguous;
    without it, re-acquired within 6 frames (the gate's 5 rejections in a row restart
    the filter), on the needle, not on the distractor."""
    tr = make_tracker(scene, renderer.cameras)
    rng = np.random.default_rng(9)
    d, p = scene.insertion.direction, scene.insertion.point
    distractor = p + np.array([-0.015, 0.0, 0.0]) + np.linspace(-0.01, 0.05, 400)[:, None] * d
    t = 0.0
    for _ in range(5):
        t += 1 / 30
        assert process(tr, render(renderer, [needle(scene, 0.04)], rng), t).ok
    gone = [] if hide == 'absent' else [needle(scene, 0.04)[:199]]  # the shaft in the air
    statuses = []
    for _ in range(6):
        t += 1 / 30
        r = process(tr, render(renderer, gone + [distractor], rng), t)
        statuses.append((r.status, r.search))
        assert r.status in ('not_found', 'ambiguous') and r.tip is None, (r.status, r.reason)
    assert statuses[-1][1] == 'region', statuses
    back = needle(scene, 0.06, (0.02, 0.0, 0.0))
    t += 1 / 30
    r = process(tr, render(renderer, [back, distractor], rng), t)
    assert r.status == 'ambiguous' and 'two dark curves' in r.reason, (r.status, r.reason)
    for k in range(6):
        t += 1 / 30
        r = process(tr, render(renderer, [back], rng), t)
        if r.ok:
            break
        assert r.status == 'rejected', (k, r.status, r.reason)  # measured, not yet believed
    assert r.ok, (r.status, r.reason)
    print(f'\nre-acquired {k + 1} frames after it reappeared alone')
    assert np.linalg.norm(r.tip - back[-1]) < TIP_GOAL
    u = np.linspace(0.0, 1.0, 41)
    assert np.sqrt(np.mean(distance_to_polyline(inserted(scene, back), r.curve.point(u)) ** 2)) < SHAPE_GOAL
    for _ in range(3):  # and followed from there
        t += 1 / 30
        r = process(tr, render(renderer, [back], rng), t)
        assert r.ok and r.search == 'follow' and np.linalg.norm(r.tip - back[-1]) < TIP_GOAL


def test_the_read_roi_holds_every_pixel_the_detection_reads(scene, renderer):
    """A renderer drawing only ``read_roi`` (the rest static background without noise
    or needle, as sim_phantom's ROI renderer does) gives the same detections as the
    whole image, frame after frame while the needle bends out of the nominal band; and
    the geometry's ``roi`` (what a renderer reading it once gets) contains every
    frame's ``read_roi``."""
    tr = make_tracker(scene, renderer.cameras)
    rng = np.random.default_rng(3)
    for i, depth in enumerate(np.arange(0.03, 0.045, 0.0005)):
        pts = needle(scene, depth, (0.02 * (depth / 0.07) ** 2, 0.0, 0.0))
        images = render(renderer, [pts], rng)
        t = i / 30.0
        cut = []
        for side, img, cam in zip(('left', 'right'), images, renderer.cameras, strict=True):
            x0, x1, y0, y1 = tr.read_roi(side, t)
            gx0, gx1, gy0, gy1 = tr._geometry(side).roi
            assert gx0 <= x0 and x1 <= gx1 and gy0 <= y0 and y1 <= gy1
            out = np.clip(renderer.left.static + 0.5, 0, 255).astype(np.uint8)
            if side == 'right':
                out = np.clip(renderer.right.static + 0.5, 0, 255).astype(np.uint8)
            out[y0 : y1 + 1, x0 : x1 + 1] = img[y0 : y1 + 1, x0 : x1 + 1]
            cut.append(out)
            g = tr._geometry(side)
            _, w = tr.search_window(side, t)
            full, part = detect_needle(img, g, w), detect_needle(out, g, w)
            assert full.ok and part.ok
            np.testing.assert_array_equal(full.uv, part.uv)
            np.testing.assert_array_equal(full.tip_uv, part.tip_uv)
        r = process(tr, images, t)
        assert r.ok, (i, r.status, r.reason)


def test_the_new_settings_are_declared_with_ranges():
    for name in ('follow_margin', 'reacquire_half_width', 'reacquire_after'):
        kind, lo, hi, text = PARAMETERS[name]
        assert lo < getattr(TrackerConfig(), name) <= hi and text
        with pytest.raises(ValueError, match=name):
            TrackerConfig(**{name: hi * 2})


def test_the_perception_bench_times_the_far_needle_on_tracked_pairs(scene):
    """scripts/bench_perception.py's far case (tip 25 mm off the axis): every timed pair
    tracked ``ok`` (a bench of failing frames would time the wrong path)."""
    import sys

    sys.path.insert(0, str(ROOT / 'scripts'))
    import bench_perception

    ms, tracked = bench_perception.tracker_pair_ms(scene, 3, tip_offset=0.025)
    assert np.isfinite(ms) and ms > 0
    assert tracked['pairs'] == 3 and tracked['ok'] == 3, tracked


def test_a_reflection_near_the_tip_in_one_view_is_bridged(scene, renderer):
    """A straight insertion tracked to 40 mm; in the next frame the left view's shaft is
    washed out over 8 rows 3.5 mm before the tip (a reflection the right view does not
    see): the first detection ends the left needle at the gap, so the two tips fail the
    epipolar check (as without the second search, which the left tip short of the
    prediction or the mismatch call for); the second search bridges the gap and the tip
    is measured to the accuracy goal."""
    import copy

    from stereo_tracker.tracker import TIP_MISMATCH

    rng = np.random.default_rng(7)
    tr, depth, k = tracked_straight(scene, renderer, rng)
    ins = scene.insertion
    depth += 5e-4
    left, right = render(renderer, [needle(scene, depth)], rng)
    tip = ins.point + depth * ins.direction
    u, v = renderer.left.camera.project((tip - 0.0035 * ins.direction)[None])[0]
    u, v = int(round(u)), int(round(v))
    left = left.copy()
    left[v - 4 : v + 4, u - 5 : u + 6] = np.median(left[v - 12 : v - 6, u + 8 : u + 14])
    t = (k + 1) / 30.0
    without = copy.deepcopy(tr)
    without._remeasure = lambda monos, views, dets, stamp, res: res
    without._short_of_prediction = lambda g, w, d: False  # the left tip 3.5 mm short
    assert without.process(Frame(left, 'mono8', t), Frame(right, 'mono8', t)).reason.startswith(TIP_MISMATCH)
    res = tr.process(Frame(left, 'mono8', t), Frame(right, 'mono8', t))
    assert res.ok, res.reason
    assert np.linalg.norm(res.tip - tip) < TIP_GOAL


def test_a_reflection_across_the_shaft_in_both_views_is_bridged(scene, renderer):
    """A straight insertion tracked to 40 mm, then the shaft washed out over 1.2 mm of
    depth 3.5 mm behind the tip in both views (a reflection fixed in the world, as the
    realism's dropouts), for 30 frames of insertion at 0.5 mm a frame: the first search
    ends the needle at the gap in both views, the tips correspond, and without the check
    on a tip short of the prediction the filter rejects the length (the needle past the
    gap is too short to read as a line continuing it); with it the second search bridges
    the gap and the tip is measured to the accuracy goal in every frame."""
    import copy

    rng = np.random.default_rng(11)
    tr, depth, k = tracked_straight(scene, renderer, rng)
    ins = scene.insertion
    gap = (depth - 0.0035, depth - 0.0023)  # depths of the washed-out stretch
    without = copy.deepcopy(tr)
    without._short_of_prediction = lambda g, w, d: False
    errors, statuses_without = [], []
    for j in range(30):
        k += 1
        depth += 5e-4
        pts = needle(scene, depth)
        images = []
        for view, img in zip((renderer.left, renderer.right), render(renderer, [pts], rng)):
            img = img.copy()
            h = (pts - ins.point) @ ins.direction
            uv = view.camera.project(pts[(h >= gap[0]) & (h <= gap[1])])
            (u0, v0), (u1, v1) = np.floor(uv.min(axis=0)).astype(int), np.ceil(uv.max(axis=0)).astype(int)
            u0, u1 = u0 - 4, u1 + 4  # across the needle's width; along it the gap's rows
            img[v0 : v1 + 1, u0 : u1 + 1] = np.median(img[v0 - 10 : v0 - 4, u1 + 6 : u1 + 12])
            images.append(img)
        tip = ins.point + depth * ins.direction
        res = process(tr, images, k / 30.0)
        assert res.ok, (j, res.reason)
        errors.append(np.linalg.norm(res.tip - tip))
        r0 = process(without, images, k / 30.0)
        statuses_without.append((r0.status, r0.reason))
    assert max(errors) < TIP_GOAL, max(errors)
    status, reason = statuses_without[0]
    assert status == 'rejected' and 'length innovation -' in reason, statuses_without[:3]


def test_the_second_search_keeps_the_needle_nearest_the_prediction(scene, renderer):
    """After four frames missed (the margin widened to 7.5 mm), the last 5 mm of the needle at 45 % of
    its contrast in both views (a far, dim stretch: vignetting, a reflection): at the
    second search's highest contrast the needle ends where it dims, at the lowest it runs
    to the tip; both tips lie within the widened margin, and the second search keeps the
    one nearest the predicted tip (the whole needle), whose tip meets the accuracy goal."""
    import copy
    from dataclasses import replace

    from stereo_tracker.detect import to_mono
    from stereo_tracker.tracker import TIGHT_CONTRASTS

    rng = np.random.default_rng(5)
    tr, depth, k = tracked_straight(scene, renderer, rng)
    ins = scene.insertion
    depth += 5e-4
    k += 1
    pts = needle(scene, depth)
    h = (pts - ins.point) @ ins.direction
    dim = h >= depth - 0.005
    tr.misses = 4  # four frames missed before this one
    tr._version += 1  # (the search windows are cached per tracker state)
    stamp = k / 30.0
    tip = ins.point + depth * ins.direction
    views = (renderer.left, renderer.right)
    for side, view, img in zip(('left', 'right'), views, render(renderer, [pts], rng)):
        img = img.astype(float)
        uv = view.camera.project(pts[dim])
        (u0, v0), (u1, v1) = np.floor(uv.min(axis=0)).astype(int) - 6, np.ceil(uv.max(axis=0)).astype(int) + 6
        bg = np.median(img[v0:v1, u1 + 4 : u1 + 10])
        img[v0:v1, u0:u1] = bg + 0.45 * (img[v0:v1, u0:u1] - bg)
        mono = to_mono(np.clip(np.rint(img), 0, 255).astype(np.uint8), 'mono8')
        g = tr._geometry(side)
        _, w = tr.search_window(side, stamp)
        wt, cut, tip_lo = tr._tight_window(g, w)
        t_true = float(tr._project_strip(g, tip[None])[0][0])
        tips = {}
        for factor in (TIGHT_CONTRASTS[0], TIGHT_CONTRASTS[-1]):
            gg = copy.copy(g)
            gg.settings = replace(
                g.settings, min_contrast=g.settings.min_contrast * factor, max_gap=tr.config.tight_max_gap
            )
            d = detect_needle(mono, gg, wt)
            assert d.ok, (side, factor, d.reason)
            assert tip_lo <= d.tip_t < cut - 2.0 * g.h  # both plausible within the margin
            tips[factor] = d.tip_t - t_true
        px_mm = g.px_per_m_axis * 1e-3
        assert tips[TIGHT_CONTRASTS[0]] < -3.0 * px_mm, tips  # ends where it dims
        assert abs(tips[TIGHT_CONTRASTS[-1]]) < 0.25 * px_mm, tips  # the whole needle
        kept = tr._tight_detect(mono, g, w)
        assert kept is not None and kept.tip_t == pytest.approx(t_true + tips[TIGHT_CONTRASTS[-1]])
