"""Cameras and rendering: projection against OpenCV, the CameraInfo convention, the
camera placement (what is in view), the needle's darkness, width and ends, clipping of
the shaft that leaves the image, noise, determinism, checkerboards. No speed targets
here (shared, noisy machine): ``bench_render`` is the benchmark script's."""

from pathlib import Path

import cv2
import numpy as np
import pytest

from sim_phantom.cameras import PinholeCamera, look_at_rotation, stereo_pair
from sim_phantom.render import StereoRenderer, bench_render, checkerboard_corners, render_checkerboard
from sim_phantom.scene import CameraSpec, load_scene

SCENES = Path(__file__).resolve().parents[1] / 'config' / 'scenes'


@pytest.fixture(scope='module')
def scene():
    return load_scene(SCENES / 'default.yaml')


@pytest.fixture(scope='module')
def renderer(scene):
    return StereoRenderer(scene)


def needle_points(scene, depth, bend=0.0, n=253):
    """Base-to-tip points of the needle with its tip ``depth`` past the entry point
    along the insertion axis, bent by ``bend`` (m, at the tip, quadratic) along x."""
    ins, L = scene.insertion, scene.needle.length
    s = np.linspace(0.0, L, n)
    p = ins.point + depth * ins.direction - (L - s)[:, None] * ins.direction
    return p + np.outer(bend * (s / L) ** 2, [1.0, 0.0, 0.0])


def random_cameras(rng, k=5):
    for _ in range(k):
        pos = rng.uniform(-1, 1, 3)
        look = pos + rng.normal(size=3)
        up = rng.normal(size=3)
        yield PinholeCamera(
            CameraSpec(
                'c',
                width=800,
                height=600,
                fx=rng.uniform(300, 2000),
                fy=rng.uniform(300, 2000),
                cx=rng.uniform(300, 500),
                cy=rng.uniform(200, 400),
                position=pos,
                look_at=look,
                up=up,
            )
        )


def points_in_front(cam, rng, n=200):
    """World points 0.1-2 m in front of the camera, spread over its field of view."""
    pc = np.column_stack([rng.uniform(-0.5, 0.5, n), rng.uniform(-0.4, 0.4, n), np.ones(n)])
    pc *= rng.uniform(0.1, 2.0, n)[:, None]
    return (pc - cam.t_cw) @ cam.R_cw  # inverse of R p + t


# --------------------------------------------------------------------------------- cameras


def test_projection_equals_cv2_project_points(scene):
    rng = np.random.default_rng(0)
    cams = list(stereo_pair(scene)) + list(random_cameras(rng))
    for cam in cams:
        X = points_in_front(cam, rng)
        rvec, _ = cv2.Rodrigues(cam.R_cw)
        ref, _ = cv2.projectPoints(X, rvec, cam.t_cw, cam.K, cam.D)
        np.testing.assert_allclose(cam.project(X), ref.reshape(-1, 2), rtol=0, atol=1e-9)
        np.testing.assert_allclose(cam.depth(X), (X @ cam.R_cw.T + cam.t_cw)[:, 2], atol=1e-15)


def test_camera_frame_is_opencv_z_forward_x_right_y_down(scene):
    for spec in (scene.cameras.left, scene.cameras.right):
        cam = PinholeCamera(spec)
        R = cam.R_cw
        np.testing.assert_allclose(R @ R.T, np.eye(3), atol=1e-15)
        assert np.linalg.det(R) == pytest.approx(1.0)
        np.testing.assert_allclose(cam.project(spec.look_at[None]), [[spec.cx, spec.cy]], atol=1e-9)
        assert cam.depth(spec.look_at[None])[0] == pytest.approx(np.linalg.norm(spec.look_at - spec.position))
        above, right = cam.project(np.array([spec.look_at + [0, 0, 0.01], spec.look_at + [0.01, 0, 0]]))
        assert above[1] < spec.cy - 10 and abs(above[0] - spec.cx) < 1e-9  # world up = image up
        assert right[0] > spec.cx + 10  # seen from -y, world +x is image right
        np.testing.assert_allclose(cam.t_cw, -R @ spec.position)
    left, right = stereo_pair(scene)
    assert left.position[0] < right.position[0]  # the left camera is on the left
    with pytest.raises(ValueError):
        look_at_rotation([0, 0, 0], [0, 0, 1], [0, 0, 2])


def test_camera_info_p_is_the_world_to_pixel_projection(scene):
    rng = np.random.default_rng(1)
    for cam in list(stereo_pair(scene)) + list(random_cameras(rng, 2)):
        info = cam.camera_info_dict()
        assert set(info) == {'width', 'height', 'distortion_model', 'd', 'k', 'r', 'p'}
        assert (info['width'], info['height']) == (cam.width, cam.height)
        assert info['distortion_model'] == 'plumb_bob' and info['d'] == [0.0] * 5
        assert all(type(v) is float for k in 'dkrp' for v in info[k])
        np.testing.assert_array_equal(np.reshape(info['k'], (3, 3)), cam.K)
        np.testing.assert_array_equal(np.reshape(info['r'], (3, 3)), np.eye(3))
        P = np.reshape(info['p'], (3, 4))
        X = points_in_front(cam, rng)
        h = np.column_stack([X, np.ones(len(X))]) @ P.T
        np.testing.assert_allclose(h[:, :2] / h[:, 2:], cam.project(X), atol=1e-9)
        np.testing.assert_allclose(h[:, 2], cam.depth(X), atol=1e-12)
        # the extrinsics come back from P = K [R | t]
        Rt = np.linalg.solve(np.reshape(info['k'], (3, 3)), P)
        np.testing.assert_allclose(Rt[:, :3], cam.R_cw, atol=1e-12)


def test_triangulating_with_the_two_p_matrices_gives_world_points(scene):
    left, right = stereo_pair(scene)
    X = needle_points(scene, 0.06, bend=0.01, n=20)
    Pl = np.reshape(left.camera_info_dict()['p'], (3, 4))
    Pr = np.reshape(right.camera_info_dict()['p'], (3, 4))
    h = cv2.triangulatePoints(Pl, Pr, left.project(X).T, right.project(X).T)
    np.testing.assert_allclose((h[:3] / h[3]).T, X, atol=1e-9)


#: the needle must be seen from this height (15 mm above the surface) downwards
Z_SEEN = 0.235


@pytest.mark.parametrize('name', ['default', 'short'])
def test_box_target_and_needle_below_15mm_above_the_surface_are_in_both_images(name):
    """The cameras' placement: about 0.33 m from the phantom, baseline 0.15 m,
    f = 1200 px, 640x480, converging from the -y side, about horizontal (a slight
    downward tilt allowed). In both images with >= 5 px margin: the whole box, the
    target and the needle from z = 0.235 (15 mm above the surface) down to the depth
    cap. The shaft higher up leaves the image at the top (expected)."""
    s = load_scene(SCENES / f'{name}.yaml')
    left, right = stereo_pair(s)
    assert np.linalg.norm(right.position - left.position) == pytest.approx(0.15)
    for pts_name, pts in (
        ('start', needle_points(s, -s.insertion.standoff)),
        ('deepest', needle_points(s, s.physics.max_depth)),
    ):
        below = pts[pts[:, 2] <= Z_SEEN]
        assert below[0, 2] > Z_SEEN - 0.5e-3 and len(below) > 20
        for cam in (left, right):
            for what, p in (
                ('box', s.phantom.corners()),
                ('target', s.target[None]),
                (pts_name, below),
                ('z = 0.235', [[0.45, 0.0, Z_SEEN]]),
            ):
                assert cam.in_image(p, margin=5).all(), (name, cam.name, what)
            # the base is well above the image top: the upper shaft is out of view
            assert not cam.in_image(pts[:1]).any()
            assert cam.project(pts[:1])[0, 1] < -0.5
    for cam in (left, right):
        assert cam.width == 640 and cam.height == 480 and cam.f == 1200.0
        assert np.linalg.norm(cam.position - s.phantom.center) == pytest.approx(0.33, abs=0.01)
        axis = cam.R_cw[2]
        assert axis[1] > 0.9  # looks at the phantom from the -y side
        assert -np.sin(np.radians(10)) <= axis[2] <= 1e-12  # horizontal or slightly down
    # converging: the two optical axes meet (within 1 mm) near the middle of the box
    a, b = left.R_cw[2], right.R_cw[2]
    n = np.cross(a, b)
    assert np.linalg.norm(n) > np.sin(np.radians(15))  # a real convergence angle
    gap = abs(np.dot(right.position - left.position, n)) / np.linalg.norm(n)
    assert gap < 1e-3
    ta, tb = np.linalg.lstsq(np.column_stack([a, -b]), right.position - left.position, rcond=None)[0]
    meet = 0.5 * (left.position + ta * a + right.position + tb * b)
    assert s.phantom.contains(meet) and np.linalg.norm(meet - s.phantom.center) < 0.01


def test_needle_width_and_triangulation_precision_at_the_placement(scene):
    """What the placement buys: a 2.5 px wide needle and, per px of image noise,
    <= 0.9 mm along the view (depth) and <= 0.25 mm across, at the surface and the
    target (the old 0.65 m placement: 1.28 px, 3.4 mm)."""
    left, right = stereo_pair(scene)
    for X in (scene.insertion.point, scene.target):
        for cam in (left, right):
            assert scene.needle.d_out * cam.f / cam.depth(X[None])[0] == pytest.approx(2.54, abs=0.03)
        e = 1e-6
        J = np.vstack(
            [
                np.column_stack(
                    [
                        (cam.project((X + e * d)[None]) - cam.project((X - e * d)[None]))[0] / (2 * e)
                        for d in np.eye(3)
                    ]
                )
                for cam in (left, right)
            ]
        )
        sigma = np.sqrt(np.diag(np.linalg.inv(J.T @ J)))  # m per px, world x, y, z
        assert sigma[1] < 0.9e-3 and sigma[0] < 0.25e-3 and sigma[2] < 0.25e-3, sigma


# --------------------------------------------------------------------------------- needle


def along(pts, lo=0.1, hi=0.9):
    k = len(pts)
    return pts[int(lo * k) : int(hi * k)]


def seen(cam, pts, margin=12):
    """The points ``margin`` px inside the image (the needle's shaft leaves it)."""
    return pts[cam.in_image(pts, margin=margin)]


def test_needle_is_dark_where_it_projects_and_background_10px_away(scene, renderer):
    pts = needle_points(scene, 0.06, bend=0.006)
    imgs = renderer.render(pts, np.random.default_rng(3))
    for img, r in zip(imgs, (renderer.left, renderer.right)):
        static = r.static
        uv = r.camera.project(along(seen(r.camera, pts)))
        iu, iv = np.rint(uv).astype(int).T
        dark = static[iv, iu] - img[iv, iu]
        assert dark.mean() > 50 and dark.min() > 30, dark.mean()
        for off in (-10, 10):  # the needle is about vertical in both images
            side = img[iv, iu + off].astype(float) - static[iv, iu + off]
            assert abs(side.mean()) < 0.7 and np.abs(side).max() < 12


def row_widths(r, img, pts, halfwin=6):
    """Per image row across the needle: (measured width, expected width, centroid
    error), the width as the integral of darkness / contrast times cos(image tilt).
    Only rows inside the image (the shaft above it is clipped)."""
    cam = r.camera
    pts = seen(cam, pts, margin=halfwin + 1)
    uv = cam.project(pts)
    w = scene_d_out(r) * cam.f / cam.depth(pts)
    rows = np.arange(int(np.ceil(uv[:, 1].min())) + 3, int(np.floor(uv[:, 1].max())) - 3)
    order = np.argsort(uv[:, 1])
    uc = np.interp(rows, uv[order, 1], uv[order, 0])
    wc = np.interp(rows, uv[order, 1], w[order])
    du = np.gradient(uv[order, 0], uv[order, 1])
    cos = 1.0 / np.sqrt(1.0 + np.interp(rows, uv[order, 1], du) ** 2)
    out = []
    for v, u0, we, c in zip(rows, uc, wc, cos):
        us = np.arange(int(round(u0)) - halfwin, int(round(u0)) + halfwin + 1)
        cov = (r.static[v, us] - img[v, us].astype(float)) / (r.static[v, us] - r.needle_grey)
        out.append((cov.sum() * c, we, (cov * us).sum() / cov.sum() - u0))
    return np.array(out)


def scene_d_out(r):
    return r.d_out


def test_rendered_width_matches_the_projected_diameter(scene, renderer):
    pts = needle_points(scene, 0.06, bend=0.006)
    imgs = renderer.render(pts, np.random.default_rng(4))
    for img, r in zip(imgs, (renderer.left, renderer.right)):
        m = row_widths(r, img, pts)
        assert m[:, 0].mean() == pytest.approx(m[:, 1].mean(), rel=0.20)
        assert 2.4 < m[:, 1].mean() < 2.7  # d_out f / z at 0.33 m
        m = row_widths(r, r.clean(pts), pts)  # noise-free: exact area coverage
        np.testing.assert_allclose(m[:, 0], m[:, 1], rtol=0.01)
        # centred on the projection: the centroid of area-sampled pixels has a bias
        # periodic in the sub-pixel phase (up to ~0.09 px at 1.3 px wide), zero mean
        assert len(m) > 200  # the tip region down to 60 mm deep, about 230 rows
        assert abs(m[:, 2].mean()) < 0.01 and np.abs(m[:, 2]).max() < 0.1


def test_coverage_equals_a_supersampled_reference(scene, renderer):
    """Pixel darkness = area of the pixel inside the needle band, against 64 x 64
    point samples per pixel of the distance to the unsimplified polyline."""
    pts = needle_points(scene, 0.06, bend=0.008)
    r = renderer.right
    cam = r.camera
    uv = cam.project(pts)
    w = r.d_out * cam.f / cam.depth(pts)
    img = r.clean(pts)
    k = 64
    sub = (np.arange(k) + 0.5) / k - 0.5
    assert cam.in_image(pts[[150, 190, 240]], margin=20).all()
    for i in (150, 190, 240):  # rows through three needle points in the image
        v0 = int(round(uv[i, 1]))
        u0 = int(round(uv[i, 0]))
        near = slice(max(i - 12, 0), i + 12)
        a, b, wa = uv[near][:-1], uv[near][1:], w[near][:-1]
        for v in (v0 - 1, v0, v0 + 1):
            for u in range(u0 - 3, u0 + 4):
                q = np.stack(np.meshgrid(u + sub, v + sub), -1).reshape(-1, 1, 2)
                d = b - a
                t = np.clip(((q - a) * d).sum(-1) / (d * d).sum(-1), 0, 1)
                dist = np.linalg.norm(q - (a + t[..., None] * d), axis=-1)
                ref = (dist <= wa / 2).any(axis=1).mean()
                got = (r.static[v, u] - img[v, u]) / (r.static[v, u] - r.needle_grey)
                assert got == pytest.approx(ref, abs=0.02), (i, u, v)


@pytest.mark.parametrize('seed', range(4))
def test_the_compiled_coverage_equals_the_numpy_reference(seed):
    """needle_coverage (numba, per pixel) against needle_coverage_reference (numpy, per
    segment box): the same float32 coverage bit for bit, on random polylines of every
    direction, widths below and above a pixel, both end kinds and image offsets, with
    pixels already covered (max-combined)."""
    from sim_phantom.render import needle_coverage, needle_coverage_reference

    rng = np.random.default_rng(seed)
    for _ in range(50):
        n = int(rng.integers(2, 12))
        uv = np.cumsum(rng.normal(0.0, 8.0, (n, 2)), axis=0) + rng.uniform(20, 100, 2)
        w = rng.uniform(0.3, 4.0, n)
        fs, fe = bool(rng.integers(2)), bool(rng.integers(2))
        xo, yo = (int(v) for v in rng.integers(-5, 6, 2))
        base = (rng.random((120, 130)) * (rng.random((120, 130)) < 0.05)).astype(np.float32)
        a, b = base.copy(), base.copy()
        needle_coverage(a, uv, w, fs, fe, xo, yo)
        needle_coverage_reference(b, uv, w, fs, fe, xo, yo)
        np.testing.assert_array_equal(a, b)
        assert (a > base).any() or not (b > base).any()


def test_width_and_centre_of_an_oblique_needle(scene, renderer):
    # a straight needle tilted 35 deg in the image plane, closer to the left camera
    c = np.array([0.45, -0.02, 0.18])
    d = np.array([np.sin(np.radians(35)), 0.0, -np.cos(np.radians(35))])
    pts = c + np.outer(np.linspace(-0.05, 0.05, 200), d)
    r = renderer.left
    assert r.camera.in_image(pts, margin=20).all()
    m = row_widths(r, r.clean(pts), pts, halfwin=8)
    np.testing.assert_allclose(m[:, 0], m[:, 1], rtol=0.01)
    assert abs(m[:, 2].mean()) < 0.01 and np.abs(m[:, 2]).max() < 0.1


def test_needle_ends_are_cut_flat_at_the_true_end_points(scene, renderer):
    # a straight vertical 60 mm needle wholly in view: total darkness / contrast =
    # projected length x width
    tip = scene.insertion.point + 0.08 * scene.insertion.direction
    pts = tip - np.outer(np.linspace(0.06, 0.0, 121), scene.insertion.direction)
    for r in (renderer.left, renderer.right):
        assert r.camera.in_image(pts, margin=10).all()
        img = r.clean(pts)
        cov = (r.static - img) / (r.static - r.needle_grey)
        uv = r.camera.project(pts)
        w = r.d_out * r.camera.f / r.camera.depth(pts)
        length = np.hypot(*(uv[-1] - uv[0]))
        per_row = cov.sum(axis=1)
        assert per_row.sum() / w.mean() == pytest.approx(length, abs=0.05)
        v_tip = uv[-1, 1]  # below the tip row nothing
        assert per_row[int(np.ceil(v_tip + 0.5)) + 1 :].max() < 1e-6
        assert per_row[: int(np.floor(uv[0, 1] - 0.5)) - 1].max() < 1e-6


def test_thin_needle_keeps_its_integrated_darkness(scene):
    """Sub-pixel widths (< 1 px) still integrate to the projected width."""
    from dataclasses import replace

    s = replace(scene, needle=replace(scene.needle, d_out=0.15e-3, d_in=0.1e-3))
    r = StereoRenderer(s).left
    pts = needle_points(s, 0.05, bend=0.004)
    m = row_widths(r, r.clean(pts), pts)
    assert m[:, 1].mean() == pytest.approx(0.545, abs=0.02)
    np.testing.assert_allclose(m[:, 0], m[:, 1], rtol=0.01)


def test_points_behind_the_camera_are_skipped(scene, renderer):
    cam = renderer.left.camera
    behind = cam.position - 0.1 * cam.R_cw[2]
    front = scene.insertion.point
    through = behind + np.outer(np.linspace(0, 1, 50), front - behind)
    img = renderer.left.clean(through)  # the visible part is drawn, no error
    assert (img < renderer.left.static - 50).any()
    away = np.array([behind, behind - [0, 0.05, 0], behind - [0.02, 0.1, 0]])
    np.testing.assert_array_equal(renderer.left.clean(away), renderer.left.static)
    np.testing.assert_array_equal(renderer.left.clean(np.empty((0, 3))), renderer.left.static)


@pytest.mark.parametrize('depth,bend', [(-0.002, 0.0), (0.03, 0.0), (0.09, 0.0), (0.06, 0.008)])
def test_needle_leaving_the_image_at_the_top_is_clipped(scene, renderer, depth, bend):
    """The shaft above the image is clipped: the image is that of the needle cut
    12 mm above the image top (z = 0.25), the band runs out through the top row, and
    ends only at the tip."""
    pts = needle_points(scene, depth, bend=bend)
    cut = pts[pts[:, 2] <= 0.25]
    rng = np.random.default_rng(5)
    imgs = renderer.render(pts, rng)  # no error, with noise
    for img, r in zip(imgs, (renderer.left, renderer.right)):
        cam = r.camera
        assert img.shape == (480, 640) and img.dtype == np.uint8
        assert not cam.in_image(pts[:1]).any() and cam.in_image(pts[-1:], margin=5).all()
        full, part = r.clean(pts), r.clean(cut)
        # the same visible piece, so the same simplified polyline: the same image
        np.testing.assert_allclose(full, part, rtol=0, atol=1e-4)
        cov = (r.static - full) / (r.static - r.needle_grey)
        w = r.d_out * cam.f / cam.depth(pts[-1:])[0]
        u_top = np.interp(-0.5, *cam.project(pts).T[::-1])  # where it leaves (v rises)
        top = cov[0, int(round(u_top)) - 5 : int(round(u_top)) + 6]
        assert top.sum() == pytest.approx(w, rel=0.05)  # full width through row 0
        v_tip = cam.project(pts[-1:])[0, 1]
        per_row = cov.sum(axis=1)
        assert per_row[int(np.ceil(v_tip + 0.5)) + 1 :].max() < 1e-6


def test_a_needle_far_outside_or_across_the_image_is_clipped(scene, renderer):
    for r in (renderer.left, renderer.right):
        cam = r.camera
        # wholly above the image (its top 0.1 m higher): nothing drawn
        above = needle_points(scene, -0.1)
        assert not cam.in_image(above).any()
        np.testing.assert_array_equal(r.clean(above), r.static)
        # a wire across the whole image, its ends hundreds of px outside
        wire = np.column_stack([np.linspace(0.0, 0.9, 301), np.zeros(301), np.full(301, 0.2)])
        assert (cam.depth(wire) > 0.1).all()
        uv = cam.project(wire)
        assert uv[0, 0] < -500 and uv[-1, 0] > 640 + 300
        inner = wire[(wire[:, 0] >= 0.3) & (wire[:, 0] <= 0.6)]
        assert not cam.in_image(inner[[0, -1]]).any()
        np.testing.assert_allclose(r.clean(wire), r.clean(inner), rtol=0, atol=1e-3)
        cov = (r.static - r.clean(wire)) / (r.static - r.needle_grey)
        assert (cov[:, [0, 320, 639]].sum(axis=0) > 1.5).all()  # crosses every column


def test_box_edges_are_drawn(scene, renderer):
    for r in (renderer.left, renderer.right):
        for a, b in scene.phantom.edges():
            u, v = np.rint(r.camera.project(((a + b) / 2)[None])[0]).astype(int)
            patch = r.static[v - 1 : v + 2, u - 1 : u + 2]
            assert patch.min() <= (scene.cameras.background + scene.cameras.edge_grey) / 2


# --------------------------------------------------------------------------------- noise


def test_images_are_deterministic_for_a_seed(scene, renderer):
    pts = needle_points(scene, 0.04, bend=0.003)
    a = renderer.render(pts, np.random.default_rng(7))
    b = StereoRenderer(scene).render(pts, np.random.default_rng(7))
    c = renderer.render(pts, np.random.default_rng(8))
    for x, y, z in zip(a, b, c):
        assert x.dtype == np.uint8 and x.shape == (480, 640)
        assert x.tobytes() == y.tobytes()
        assert x.tobytes() != z.tobytes()
    assert a[0].tobytes() != a[1].tobytes()
    rng = np.random.default_rng(7)
    first = renderer.render(pts, rng)
    second = renderer.render(pts, rng)  # the next frame has fresh noise
    assert first[0].tobytes() != second[0].tobytes()


def test_noise_drawn_ahead_gives_the_same_images(scene):
    """The phantom node draws the next frame's noise right after publishing a frame
    (draw_noise): the image sequence is the one drawing it inside render gives."""
    pts = [needle_points(scene, d, bend=0.002) for d in (0.02, 0.03, 0.04)]
    inline, ahead = StereoRenderer(scene), StereoRenderer(scene)
    rng_a, rng_b = np.random.default_rng(3), np.random.default_rng(3)
    for p in pts:
        a = inline.render(p, rng_a)
        b = ahead.render(p, rng_b)
        ahead.draw_noise(rng_b)
        ahead.draw_noise(rng_b)  # a second call draws nothing more
        for x, y in zip(a, b):
            assert x.tobytes() == y.tobytes()


@pytest.mark.parametrize('noise', [2.0, 0.0])
def test_the_needle_box_render_equals_the_whole_image_composition(scene, noise):
    """render (the needle-free image made with the noise, only the needle's box composed
    per frame) against render_reference (the whole image composed, noise added and
    rounded per frame), the same draws: the same bytes, over frames with the needle
    deep, shallow, leaving the image at the top, out of view and absent, with and
    without sensor noise."""
    from dataclasses import replace

    sc = scene if noise else replace(scene, cameras=replace(scene.cameras, noise_std=0.0))
    fast, ref = StereoRenderer(sc), StereoRenderer(sc)
    rng_a, rng_b = np.random.default_rng(11), np.random.default_rng(11)
    far = needle_points(scene, 0.04) + [5.0, 0.0, 0.0]
    frames = [
        needle_points(scene, d, bend=b)
        for d, b in ((0.06, 0.004), (0.005, 0.0), (-0.02, 0.001), (0.09, -0.003))
    ] + [far, np.zeros((0, 3))]
    for i, p in enumerate(frames):
        for cf, cr in zip((fast.left, fast.right), (ref.left, ref.right)):
            a = cf.render(p, rng_a)
            b = cr.render_reference(p, rng_b)
            assert a.tobytes() == b.tobytes(), i
        if i % 2:
            fast.draw_noise(rng_a)  # drawn ahead, as the node does
            ref.draw_noise(rng_b)


def test_noise_is_gaussian_with_the_scene_std_and_independent(scene, renderer):
    rng = np.random.default_rng(9)
    left, right = renderer.render(np.empty((0, 3)), rng)
    left2, _ = renderer.render(np.empty((0, 3)), rng)
    sl = (slice(0, 480), slice(0, 640))  # the static image is integer: noise = image - static
    n = left[sl].astype(float) - renderer.left.static[sl]
    n2 = left2[sl].astype(float) - renderer.left.static[sl]
    nr = right[sl].astype(float) - renderer.right.static[sl]
    std = np.sqrt(scene.cameras.noise_std**2 + 1 / 12)  # plus rounding
    assert n.mean() == pytest.approx(0.0, abs=0.02)
    assert n.std() == pytest.approx(std, rel=0.02)
    z = n / n.std()
    assert (z**4).mean() - 3.0 == pytest.approx(0.0, abs=0.1)  # Gaussian kurtosis
    for other in (n[:, 1:], n[1:, :], n2, nr):  # neighbours, next frame, other camera
        a = n[: other.shape[0], : other.shape[1]]
        assert abs(np.corrcoef(a.ravel(), other.ravel())[0, 1]) < 0.01


# --------------------------------------------------------------------------------- checkerboard


def board_pose(yaw_deg, pitch_deg, centre):
    R0 = np.column_stack([[1.0, 0, 0], [0, 0, -1.0], [0, 1.0, 0]])  # facing the -y side
    Rz = cv2.Rodrigues(np.array([0, 0, np.radians(yaw_deg)]))[0]
    Rx = cv2.Rodrigues(np.array([np.radians(pitch_deg), 0, 0]))[0]
    T = np.eye(4)
    T[:3, :3] = Rz @ Rx @ R0
    T[:3, 3] = centre - T[:3, :3] @ [0.035, 0.02, 0.0]  # board centre at ``centre``
    return T


@pytest.mark.parametrize('yaw,pitch,y', [(0, 0, 0.0), (25, 10, 0.0), (-35, -15, 0.03), (10, 30, -0.03)])
def test_checkerboard_corners_are_found_where_they_project(scene, yaw, pitch, y):
    T = board_pose(yaw, pitch, np.array([0.45, y, 0.172]))
    for k, cam in enumerate(stereo_pair(scene)):
        img = render_checkerboard(cam, T, squares=(9, 6), square=0.01, rng=np.random.default_rng(k))
        ok, corners = cv2.findChessboardCorners(img, (8, 5))
        assert ok, (cam.name, yaw, pitch)
        corners = cv2.cornerSubPix(
            img, corners, (5, 5), (-1, -1), (cv2.TERM_CRITERIA_EPS + cv2.TERM_CRITERIA_MAX_ITER, 50, 1e-4)
        )
        c = corners.reshape(-1, 2)
        true = cam.project(checkerboard_corners(T, (9, 6), 0.01))
        if np.linalg.norm(c[0] - true[0]) > np.linalg.norm(c[0] - true[-1]):
            c = c[::-1]  # OpenCV may report the grid from either end
        err = np.linalg.norm(c - true, axis=1)
        assert err.max() < 0.3, (cam.name, err.max())


def test_checkerboard_without_noise_is_deterministic_and_clean(scene):
    cam = stereo_pair(scene)[0]
    T = board_pose(15, 5, np.array([0.45, 0.0, 0.172]))
    a = render_checkerboard(cam, T)
    b = render_checkerboard(cam, T)
    assert a.dtype == np.uint8 and a.shape == (480, 640) and a.tobytes() == b.tobytes()
    assert set(np.unique(a[:5, :5])) == {200}  # untouched background, no noise
    assert a.min() == 30 and a.max() == 230


# --------------------------------------------------------------------------------- benchmark


def test_bench_render_runs():
    """The benchmark entry point works; its speed target lives in the benchmark
    script, never in a timed test."""
    ms = bench_render(2)
    assert np.isfinite(ms) and ms > 0.0
