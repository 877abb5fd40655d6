"""Needle detection in one image: a thin dark curve on a bright background (no rclpy).

The cell knows where the needle enters the tissue (insertion point and direction, world
frame). Each camera sees them as an entry pixel ``e`` and an image axis ``a`` (unit);
the needle runs near that axis, from a little above the entry (the shaft) down to the
tip. Detection works in a *strip* resampled along the axis (``cv2.remap``, bilinear):
strip row i is the image line ``e + t_i a + n b`` (``t_i`` = i px along the axis,
``b`` = a turned by +90 deg, n in [-Ws, Ws] px), so the needle is a dark, nearly
vertical line in the strip whatever its direction in the image. A detection searches
a band of the strip's columns (a :class:`SearchWindow`: ``search_half_width`` around
the axis by default; the tracker moves and sizes it to the needle it predicts, up to
the strip's ``region_half_width``), and only that band is resampled.

1. **Ridge response** across the axis: ``R = (S[n-k] + S[n+k]) / 2 - S[n]`` with k
   about the needle width, averaged over 3 rows. A dark line gives its contrast; a
   flat background or an edge running across the strip (the phantom box's top edges
   near the entry) gives about 0. Threshold: the larger of ``min_snr`` times the
   noise of R (MAD), ``min_contrast`` grey levels and 35 % of the needle's median
   response.
2. **Tracking from the entry**: the first detected row within the window's start
   tolerance of its surface crossing (:class:`SearchWindow`; by default within
   ``entry_tolerance`` of the entry pixel, the tracker moves it to the predicted
   crossing), then row by row away from it in both directions (down to the tip,
   up the shaft for ``above_entry``), the best response within 2 px of the previous
   column, tolerating ``max_gap`` missing rows. Rows above the entry are used by the
   stereo step to locate the surface crossing; the shape uses only the part past it.
3. **Sub-pixel centre** per row: the median of the darkness (local background from
   3-px flanks on both sides minus the strip) in a window of +-h px (h = ceil(w/2 +
   1.5)): where the cumulative darkness reaches half its total (``_window_sums``: the
   centroid would be biased by up to 0.08 px by the pixel integration).
4. **Tip** to sub-pixel accuracy along the axis: each row's integrated darkness A is
   the needle's darkness per row C times the covered fraction of the row, so the tip
   is ``t_a - 1/2 + sum_{t >= t_a} A(t) / C`` (t_a a few rows before the last detected
   row, the sum running a few rows past it, C the median A before the end). Laterally
   the centre line of the last rows is extrapolated linearly.
5. **Ambiguity**: rows with a second ridge (at least half as strong, outside the
   needle's window), or a detected line continuing past the tip after a gap, mean two
   dark curves: the view reports ``ambiguous`` and nothing is measured.

Every failure is a :class:`Detection2D` with ``ok = False``, a ``status``
(``not_found`` or ``ambiguous``) and a ``reason``; nothing raises on bad pixels.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import cv2
import numpy as np
from numba import njit

from .camera import CameraModel
from .shape import median

__all__ = [
    'ImageError',
    'to_mono',
    'SUPPORTED_ENCODINGS',
    'DetectorSettings',
    'ViewGeometry',
    'Detection2D',
    'SearchWindow',
    'detect_needle',
]

#: encodings accepted by :func:`to_mono`
SUPPORTED_ENCODINGS = ('mono8', '8UC1', 'mono16', '16UC1', 'rgb8', 'bgr8', 'rgba8', 'bgra8')


class ImageError(ValueError):
    """An image that cannot be used (unknown encoding, wrong shape, empty)."""


def to_mono(image: np.ndarray, encoding: str) -> np.ndarray:
    """Grey image (HxW uint8, or float32 0..255 for 16-bit input) from an array
    of the given ROS encoding (HxW or HxWxC). Raises :class:`ImageError`."""
    enc = (encoding or '').strip()
    if enc not in SUPPORTED_ENCODINGS:
        raise ImageError(f'unsupported encoding {encoding!r} (supported: {", ".join(SUPPORTED_ENCODINGS)})')
    a = np.asarray(image)
    if a.size == 0 or a.ndim < 2 or a.shape[0] == 0 or a.shape[1] == 0:
        raise ImageError(f'empty image (shape {a.shape})')
    channels = {'rgb8': 3, 'bgr8': 3, 'rgba8': 4, 'bgra8': 4}.get(enc, 1)
    if channels == 1:
        if a.ndim == 3 and a.shape[2] == 1:
            a = a[:, :, 0]
        if a.ndim != 2:
            raise ImageError(f'{enc} image must be HxW, got shape {a.shape}')
    elif a.ndim != 3 or a.shape[2] != channels:
        raise ImageError(f'{enc} image must be HxWx{channels}, got shape {a.shape}')
    if enc in ('mono16', '16UC1'):
        if a.dtype != np.uint16:
            raise ImageError(f'{enc} image must be uint16, got {a.dtype}')
        return a.astype(np.float32) * np.float32(255.0 / 65535.0)
    if a.dtype != np.uint8:
        raise ImageError(f'{enc} image must be uint8, got {a.dtype}')
    if channels == 1:
        return a
    code = {
        'rgb8': cv2.COLOR_RGB2GRAY,
        'bgr8': cv2.COLOR_BGR2GRAY,
        'rgba8': cv2.COLOR_RGBA2GRAY,
        'bgra8': cv2.COLOR_BGRA2GRAY,
    }[enc]
    return cv2.cvtColor(np.ascontiguousarray(a), code)


@dataclass(frozen=True)
class DetectorSettings:
    """Detection settings in world units (converted to pixels per camera)."""

    needle_diameter: float = 0.7e-3  # m
    search_half_width: float = 0.012  # m, lateral search range around the axis
    above_entry: float = 0.008  # m of shaft above the entry to follow
    entry_tolerance: float = 0.006  # m, needle distance from the entry pixel
    min_contrast: float = 20.0  # grey levels
    min_snr: float = 6.0  # ridge response / its noise
    max_gap: int = 2  # missing rows tolerated while tracking
    ambiguous_fraction: float = 0.2  # of the tracked rows with a second ridge


@dataclass
class Detection2D:
    """One view's needle: rows (px along the axis) ``t``, centres ``n`` (px across),
    raw image points ``uv`` (m, 2) from the top of the followed shaft to the last
    row before the tip, darkness per row ``area``, and the tip (``tip_t``, ``tip_uv``).
    ``ok`` False: ``status`` (``not_found``/``ambiguous``) and ``reason``."""

    ok: bool
    status: str = 'ok'
    reason: str = ''
    t: np.ndarray = field(default_factory=lambda: np.zeros(0))
    n: np.ndarray = field(default_factory=lambda: np.zeros(0))
    uv: np.ndarray = field(default_factory=lambda: np.zeros((0, 2)))
    area: np.ndarray = field(default_factory=lambda: np.zeros(0))
    tip_t: float = math.nan
    tip_uv: np.ndarray = field(default_factory=lambda: np.full(2, np.nan))
    contrast: float = math.nan
    noise: float = math.nan
    second_ridge_rows: int = 0
    entry_t: float = 0.0  # strip row (px along the axis) where the following started


@dataclass(frozen=True)
class SearchWindow:
    """Where one detection looks in the strip of a :class:`ViewGeometry`: the strip
    columns ``col_lo``..``col_hi`` searched for the ridge (the lateral band), the row
    ``start_row`` near which the needle crosses the surface and the strip column
    ``start_col`` it crosses at, within ``start_tol`` px. The strip is resampled only
    over the band (plus the window and flank columns), so a narrow band costs what the
    band is wide. ``ViewGeometry.nominal_window`` is the band of ``search_half_width``
    around the axis, starting at the projected entry within ``entry_tolerance``."""

    col_lo: int
    col_hi: int
    start_row: int
    start_col: float
    start_tol: float


def _fail(status, reason, **kw) -> Detection2D:
    return Detection2D(ok=False, status=status, reason=reason, **kw)


class ViewGeometry:
    """The strip of one camera for an insertion point/direction (cached by the tracker).

    ``ok`` False with ``reason`` when the entry is not usable in this camera (behind
    it, outside the image, or the axis seen end-on).
    """

    def __init__(
        self,
        camera: CameraModel,
        point,
        direction,
        settings: DetectorSettings,
        region_half_width: float = 0.0,
    ):
        self.camera = camera
        self.settings = settings
        self.ok, self.reason = True, ''
        p = np.asarray(point, float)
        d = np.asarray(direction, float)
        d = d / np.linalg.norm(d)
        step = 0.01
        z = camera.depth(np.array([p, p + step * d]))
        if not np.all(z > 1e-3):
            self.ok, self.reason = False, 'the insertion point is behind the camera'
            return
        e, e2 = camera.project(np.array([p, p + step * d]))
        self.entry = e
        W, H = camera.width, camera.height
        if not (0.0 <= e[0] <= W - 1 and 0.0 <= e[1] <= H - 1):
            self.ok, self.reason = (
                False,
                (f'the insertion point projects outside the image at ({e[0]:.1f}, {e[1]:.1f})'),
            )
            return
        ax = e2 - e
        px_per_m_axis = np.linalg.norm(ax) / step
        lateral_px_per_m = camera.f / z[0]
        if px_per_m_axis < 0.2 * lateral_px_per_m:
            self.ok, self.reason = False, 'the insertion axis is seen end-on (along the view)'
            return
        a = ax / np.linalg.norm(ax)
        b = np.array([-a[1], a[0]])
        self.axis, self.perp = a, b
        self.px_per_m_axis = float(px_per_m_axis)
        self.px_per_m_lateral = float(lateral_px_per_m)
        self.width_px = float(settings.needle_diameter * lateral_px_per_m)
        w = self.width_px
        self.k = max(2, int(math.ceil(w)))  # ridge flank offset
        self.h = max(2, int(math.ceil(0.5 * w + 1.5)))  # centre window half-width
        self.f = 3  # background flank width
        self.search = max(3, int(math.ceil(settings.search_half_width * lateral_px_per_m)))
        # the whole region a detection may search (the strip's extent): the larger of
        # the nominal band and the region searched without a track
        self.region = max(self.search, int(math.ceil(region_half_width * lateral_px_per_m)))
        self.entry_tol = max(2.0, settings.entry_tolerance * lateral_px_per_m)
        self.half = self.region + self.h + self.f + 1  # strip half-width (cols)
        # rows: from above_entry up the shaft to where the axis leaves the image
        margin = 1.0
        t_lo, t_hi = -1e9, 1e9
        for c, lim in ((0, W), (1, H)):
            if abs(a[c]) > 1e-12:
                r0 = (margin - e[c]) / a[c]
                r1 = (lim - 1 - margin - e[c]) / a[c]
                t_lo, t_hi = max(t_lo, min(r0, r1)), min(t_hi, max(r0, r1))
        top = -settings.above_entry * px_per_m_axis
        t0 = int(math.floor(max(t_lo, top)))
        t1 = int(math.floor(t_hi))
        if t1 - 0 < 4:
            self.ok, self.reason = False, 'the insertion axis leaves the image at the entry'
            return
        # sample on pixel centres where the strip is axis-aligned (the bilinear blur of
        # half-pixel sampling would bias the centre estimate of a sharp, narrow line)
        ia, ib = int(np.argmax(np.abs(a))), int(np.argmax(np.abs(b)))
        dt = (np.round(e[ia]) - e[ia]) / a[ia]
        dn = (np.round(e[ib]) - e[ib]) / b[ib]
        dt -= np.round(dt)
        dn -= np.round(dn)
        self.t = np.arange(t0, t1 + 1, dtype=float) + dt
        self.entry_row = int(np.argmin(np.abs(self.t)))
        n = np.arange(-self.half, self.half + 1, dtype=float) + dn
        self.n = n
        mx = e[0] + self.t[:, None] * a[0] + n[None, :] * b[0]
        my = e[1] + self.t[:, None] * a[1] + n[None, :] * b[1]
        x0 = max(int(np.floor(mx.min())) - 1, 0)
        x1 = min(int(np.ceil(mx.max())) + 1, W - 1)
        y0 = max(int(np.floor(my.min())) - 1, 0)
        y1 = min(int(np.ceil(my.max())) + 1, H - 1)
        self.roi = (x0, x1, y0, y1)
        self.map_x = (mx - x0).astype(np.float32)
        self.map_y = (my - y0).astype(np.float32)
        self._mx, self._my = mx, my
        self._maps: dict = {}
        self.nominal_window = SearchWindow(
            self.half - self.search, self.half + self.search, self.entry_row, float(self.half), self.entry_tol
        )
        self.region_window = SearchWindow(
            self.half - self.region, self.half + self.region, self.entry_row, float(self.half), self.entry_tol
        )

    def strip_columns(self, window: SearchWindow) -> tuple:
        """The strip columns (first, last) a detection with ``window`` reads: the band
        plus the ridge flanks and the centre window with its background flanks."""
        pad = max(self.k, self.h + self.f) + 1
        return max(window.col_lo - pad, 0), min(window.col_hi + pad, len(self.n) - 1)

    def window_maps(self, window: SearchWindow) -> tuple:
        """(roi (x0, x1, y0, y1), map_x, map_y) of the strip columns ``window`` reads:
        the image box they sample (what a renderer must draw for this detection) and
        the remap tables into it. Cached per column range (the tracker quantises its
        bands to 8 columns, so frames reuse them)."""
        a, b = self.strip_columns(window)
        key = (a, b)
        got = self._maps.get(key)
        if got is None:
            W, H = self.camera.width, self.camera.height
            mx, my = self._mx[:, a : b + 1], self._my[:, a : b + 1]
            x0 = max(int(np.floor(mx.min())) - 1, 0)
            x1 = min(int(np.ceil(mx.max())) + 1, W - 1)
            y0 = max(int(np.floor(my.min())) - 1, 0)
            y1 = min(int(np.ceil(my.max())) + 1, H - 1)
            got = ((x0, x1, y0, y1), (mx - x0).astype(np.float32), (my - y0).astype(np.float32))
            if len(self._maps) > 64:
                self._maps.clear()
            self._maps[key] = got
        return got

    def to_image(self, t, n) -> np.ndarray:
        """Strip coordinates -> raw image pixels (m, 2)."""
        t = np.asarray(t, float)
        n = np.asarray(n, float)
        return self.entry + t[:, None] * self.axis + n[:, None] * self.perp

    def strip(self, mono: np.ndarray, window: SearchWindow | None = None) -> np.ndarray:
        """The strip resampled from ``mono``: whole, or the columns ``window`` reads
        (:meth:`strip_columns`)."""
        if window is None:
            (x0, x1, y0, y1), map_x, map_y = self.roi, self.map_x, self.map_y
        else:
            (x0, x1, y0, y1), map_x, map_y = self.window_maps(window)
        roi = np.ascontiguousarray(mono[y0 : y1 + 1, x0 : x1 + 1], dtype=np.float32)
        return cv2.remap(roi, map_x, map_y, cv2.INTER_LINEAR, borderMode=cv2.BORDER_REPLICATE)


def _window_sums(S, rows, centres, h, f):
    """:func:`window_sums_reference` compiled (numba; equal to float32 round-off,
    tested): its dozen numpy temporaries cost ~0.1 ms a call, two calls a view."""
    rows = np.ascontiguousarray(rows, np.intp)
    centres = np.ascontiguousarray(centres, np.intp)
    area = np.empty(len(rows), np.float32)
    cen = np.empty(len(rows), np.float64)
    _window_kernel(S, rows, centres, int(h), int(f), area, cen)
    return area, cen


@njit(cache=True)
def _window_kernel(S, rows, centres, h, f, area, cen):  # pragma: no cover
    w = 2 * h + 1
    G = np.empty(w, np.float32)
    for r in range(len(rows)):
        i, c = rows[r], centres[r]
        bg = np.float32(0.0)
        for j in range(f):
            bg += S[i, c - h - f + j]
        for j in range(f):
            bg += S[i, c + h + 1 + j]
        bg = bg / np.float32(2 * f)
        acc = np.float32(0.0)
        for j in range(w):
            acc += bg - S[i, c - h + j]
            G[j] = acc
        half = np.float32(0.5) * acc
        idx = 0
        for j in range(w):
            if G[j] >= half:
                idx = j
                break
        g_hi = G[idx]
        g_lo = G[idx - 1] if idx > 0 else np.float32(0.0)
        frac = (half - g_lo) / (g_hi - g_lo) if g_hi != g_lo else np.float32(np.nan)
        if frac < 0.0:
            frac = np.float32(0.0)
        elif frac > 1.0:
            frac = np.float32(1.0)
        area[r] = acc
        cen[r] = idx - h - 0.5 + frac if acc > 0 else np.nan


def window_sums_reference(S, rows, centres, h, f):
    """Background-subtracted darkness in windows of +-h around integer ``centres``:
    (area, centre offset) per row. Background: mean of f-px flanks on both sides.

    The centre is the *median* of the darkness (where its cumulative sum, linearly
    interpolated between sample boundaries, reaches half the area), not the centroid:
    for a band of width >= 1 px with exact area coverage the cumulative darkness is
    exactly linear around the centre, so the median is unbiased, while the centroid of
    pixel-integrated samples is off by up to 0.08 px (w = 1.3 px) or 0.05 px (2.5 px)
    depending on the sub-pixel phase. For a smooth (real) profile the cumulative sum is
    nearly linear at its inflection point, the centre, and the median is as good."""
    offs = np.arange(-h - f, h + f + 1)
    cols = centres[:, None] + offs[None, :]
    vals = S[rows[:, None], cols]
    flank = np.concatenate([vals[:, :f], vals[:, -f:]], axis=1)
    bg = flank.mean(axis=1)
    dark = bg[:, None] - vals[:, f : f + 2 * h + 1]
    area = dark.sum(axis=1)
    G = np.cumsum(dark, axis=1)  # at boundaries j - h + 1/2
    half = 0.5 * area
    idx = np.argmax(G >= half[:, None], axis=1)  # first boundary at or past half
    r = np.arange(len(rows))
    G_hi = G[r, idx]
    G_lo = np.where(idx > 0, G[r, np.maximum(idx - 1, 0)], 0.0)
    with np.errstate(divide='ignore', invalid='ignore'):
        frac = np.clip((half - G_lo) / (G_hi - G_lo), 0.0, 1.0)
    cen = idx - h - 0.5 + frac
    cen = np.where(area > 0, cen, np.nan)
    return area, cen


def ridge_reference(S, k: int, c_lo: int, c_hi: int):
    """Step 1 in numpy and OpenCV (the reference of :func:`ridge`): the ridge response
    ``(S[n-k] + S[n+k]) / 2 - S[n]`` (float32; -inf where a flank leaves the strip)
    averaged over 3 rows (``cv2.blur``, border replicated), in strip columns c_lo..c_hi;
    each row's strongest column (the first of equal maxima) and its response."""
    T, N = S.shape
    R = np.full_like(S, -np.inf)
    R[:, k : N - k] = 0.5 * (S[:, : N - 2 * k] + S[:, 2 * k :]) - S[:, k : N - k]
    core = R[:, k : N - k]
    core[:] = cv2.blur(np.ascontiguousarray(core), (1, 3), borderType=cv2.BORDER_REPLICATE)
    Rs = R[:, c_lo : c_hi + 1]
    best = Rs.argmax(axis=1)
    return Rs, best, Rs[np.arange(T), best]


@njit(cache=True)
def _ridge_kernel(S, k, c_lo, c_hi, Rs, best, rmax):  # pragma: no cover
    # row slices indexed from 0: no negative-index checks in the inner loops (2.5x)
    T, N = S.shape
    nc = c_hi - c_lo + 1
    j0 = min(max(k - c_lo, 0), nc)  # columns with both flanks in the strip
    j1 = max(min(N - k - c_lo, nc), j0)
    w = j1 - j0
    half = np.float32(0.5)
    ninf = np.float32(-np.inf)
    raw = np.empty((T, w), np.float32)
    for i in range(T):
        a = S[i, c_lo + j0 - k : c_lo + j1 - k]
        m = S[i, c_lo + j0 : c_lo + j1]
        b = S[i, c_lo + j0 + k : c_lo + j1 + k]
        r = raw[i]
        for j in range(w):
            r[j] = half * (a[j] + b[j]) - m[j]
    third = 1.0 / 3.0
    for i in range(T):
        ra, rm, rb = raw[max(i - 1, 0)], raw[i], raw[min(i + 1, T - 1)]
        out = Rs[i]
        for j in range(j0):
            out[j] = ninf
        o = out[j0:j1]
        for j in range(w):  # OpenCV's box filter: a float64 sum, scaled, to float32
            o[j] = np.float32((np.float64(ra[j]) + np.float64(rm[j]) + np.float64(rb[j])) * third)
        for j in range(j1, nc):
            out[j] = ninf
        bj, bv = 0, out[0]
        for j in range(1, nc):
            if out[j] > bv:
                bj, bv = j, out[j]
        best[i], rmax[i] = bj, bv


def ridge(S, k: int, c_lo: int, c_hi: int):
    """:func:`ridge_reference` compiled (numba; equal, tested): its full-strip temporaries
    and ``cv2.blur`` take about three times as long. Returns (Rs, best, rmax)."""
    S = np.ascontiguousarray(S, np.float32)
    T = S.shape[0]
    Rs = np.empty((T, c_hi - c_lo + 1), np.float32)
    best = np.empty(T, np.intp)
    rmax = np.empty(T, np.float32)
    _ridge_kernel(S, int(k), int(c_lo), int(c_hi), Rs, best, rmax)
    return Rs, best, rmax


def second_ridge_rows_reference(Rs, rows, cols, sep: int, thr: float) -> int:
    """Step 5's count in numpy (the reference of :func:`second_ridge_rows`): tracked rows
    whose strongest response more than ``sep`` columns from the tracked one is above
    both ``thr`` and half the tracked response."""
    Rrows = Rs[rows]
    away = np.abs(np.arange(Rs.shape[1])[None, :] - cols[:, None]) > sep
    second = np.where(away, Rrows, -np.inf).max(axis=1)
    return int(np.count_nonzero(second > np.maximum(thr, 0.5 * Rrows[np.arange(len(rows)), cols])))


@njit(cache=True)
def _second_kernel(Rs, rows, cols, sep, thr):  # pragma: no cover
    n = 0
    nc = Rs.shape[1]
    for r in range(len(rows)):
        i, c = rows[r], cols[r]
        lim = max(thr, np.float32(0.5) * Rs[i, c])
        for j in range(nc):
            if abs(j - c) > sep and Rs[i, j] > lim:
                n += 1
                break
    return n


def second_ridge_rows(Rs, rows, cols, sep: int, thr: float) -> int:
    """:func:`second_ridge_rows_reference` compiled (numba; equal, tested)."""
    return int(
        _second_kernel(
            Rs,
            np.ascontiguousarray(rows, np.intp),
            np.ascontiguousarray(cols, np.intp),
            int(sep),
            np.float32(thr),
        )
    )


def follow_ridge_reference(R, start: int, col: int, step: int, thr: float, max_gap: int):
    """Step 2's line following, in numpy (the reference of :func:`follow_ridge`): from
    row ``start`` (ridge at column ``col``) row by row in direction ``step`` (+-1), the
    strongest response within 2 px (+ the current gap) of the previous column; a row
    whose best response is not above ``thr`` is a gap; more than ``max_gap`` in a row
    end the line. (rows, cols) found, in the order visited."""
    T, ncols = R.shape
    thr = R.dtype.type(thr)
    rows, cols = [], []
    prev, i, gap = int(col), start + step, 0
    while 0 <= i < T:
        lo, hi = max(prev - 2 - gap, 0), min(prev + 3 + gap, ncols)
        seg = R[i, lo:hi]
        j = int(seg.argmax())
        if seg[j] > thr:
            prev = lo + j
            rows.append(i)
            cols.append(prev)
            gap = 0
        else:
            gap += 1
            if gap > max_gap:
                break
        i += step
    return np.array(rows, np.intp), np.array(cols, np.intp)


@njit(cache=True)
def _follow_kernel(R, start, col, step, thr, max_gap, rows, cols):  # pragma: no cover
    T, ncols = R.shape
    n, prev, i, gap = 0, col, start + step, 0
    while 0 <= i < T:
        lo, hi = max(prev - 2 - gap, 0), min(prev + 3 + gap, ncols)
        j, v = lo, R[i, lo]
        for c in range(lo + 1, hi):  # the first of equal maxima, as argmax
            if R[i, c] > v:
                j, v = c, R[i, c]
        if v > thr:
            prev = j
            rows[n], cols[n] = i, j
            n += 1
            gap = 0
        else:
            gap += 1
            if gap > max_gap:
                break
        i += step
    return n


def follow_ridge(R, start: int, col: int, step: int, thr: float, max_gap: int):
    """:func:`follow_ridge_reference` compiled (numba; the same rows and columns, tested):
    its loop over rows in Python cost ~0.4 ms per direction per image."""
    T = R.shape[0]
    rows = np.empty(T, np.intp)
    cols = np.empty(T, np.intp)
    n = _follow_kernel(R, int(start), int(col), int(step), R.dtype.type(thr), int(max_gap), rows, cols)
    return rows[:n], cols[:n]


def warm() -> float:
    """Compile (or load from the cache) the detection kernels: seconds it took."""
    import time

    t0 = time.perf_counter()
    R = np.zeros((8, 5), np.float32)
    R[:, 2] = 1.0
    follow_ridge(R, 0, 2, 1, 0.5, 1)
    follow_ridge(R[:, 1:4], 7, 1, -1, 0.5, 1)  # a strided view
    follow_ridge(R.astype(float), 0, 2, 1, 0.5, 1)
    S = np.full((9, 12), 100.0, np.float32)
    S[:, 6] = 10.0
    Rs, best, _ = ridge(S, 2, 2, 9)
    follow_ridge(Rs, 0, 4, 1, 0.5, 1)
    second_ridge_rows(Rs, np.arange(3), best[:3], 3, 1.0)
    _window_sums(S, np.arange(3), np.full(3, 6), 2, 2)
    return time.perf_counter() - t0


def detect_needle(mono: np.ndarray, geom: ViewGeometry, window: SearchWindow | None = None) -> Detection2D:
    """Detect the needle in a grey image with the strip geometry of its camera, in the
    band and from the surface crossing of ``window`` (default: the geometry's nominal
    window, ``search_half_width`` around the axis from the projected entry)."""
    if not geom.ok:
        return _fail('not_found', geom.reason)
    st = geom.settings
    if window is None:
        window = geom.nominal_window
    s0, _ = geom.strip_columns(window)
    S = geom.strip(mono, window)
    T, N = S.shape
    k, h, f = geom.k, geom.h, geom.f
    bg_level = median(S[::4, ::4])
    if bg_level < 2.0 * st.min_contrast:
        return _fail('not_found', f'image too dark around the needle (median grey {bg_level:.0f})')

    # 1. ridge response, smoothed over 3 rows, and each row's strongest
    c_lo, c_hi = window.col_lo - s0, window.col_hi - s0
    Rs, best, rmax = ridge(S, k, c_lo, c_hi)
    sub = Rs[::2, ::3]
    med = median(sub)
    noise = 1.4826 * median(np.abs(sub - med)) + 1e-6
    thr = max(st.min_snr * noise + med, st.min_contrast)
    det = rmax > thr
    if det.sum() >= 5:
        thr = max(thr, 0.35 * median(rmax[det]))
        det = rmax > thr
    if not det.any():
        return _fail('not_found', 'no dark line near the insertion axis', noise=noise)

    # 2. follow the line from the entry, both ways
    i0 = min(max(int(window.start_row), 0), T - 1)
    centre_col = window.start_col - window.col_lo  # column of the crossing in Rs
    start = None
    g = st.max_gap + 1
    for di in sorted(range(-g, g + 1), key=abs):
        i = i0 + di
        if 0 <= i < T and det[i] and abs(best[i] - centre_col) <= window.start_tol:
            start = i
            break
    if start is None:
        return _fail(
            'not_found',
            'no dark line at the insertion point (needle not inserted, '
            'or not where the insertion point says)',
            noise=noise,
        )
    up_r, up_c = follow_ridge(Rs, start, int(best[start]), -1, thr, st.max_gap)
    dn_r, dn_c = follow_ridge(Rs, start, int(best[start]), +1, thr, st.max_gap)
    rows = np.concatenate([up_r[::-1], [start], dn_r]).astype(np.intp)
    cols = np.concatenate([up_c[::-1], [int(best[start])], dn_c]).astype(np.intp)
    i_end = int(rows[-1])
    if i_end >= T - 1 - (h + 1):
        return _fail('not_found', 'the needle reaches the image border: tip out of view', noise=noise)
    if i_end - i0 < 2:
        return _fail('not_found', 'no needle below the insertion point (not inserted yet?)', noise=noise)

    # 5. ambiguity: a second ridge beside the tracked one, or a line past the tip
    n_second = second_ridge_rows(Rs, rows, cols, k + h, thr)
    if n_second > max(8, st.ambiguous_fraction * len(rows)):
        return _fail(
            'ambiguous',
            f'two dark curves: a second ridge beside the needle in {n_second} of {len(rows)} rows',
            noise=noise,
            second_ridge_rows=n_second,
        )
    beyond = det[i_end + st.max_gap + 2 : i_end + st.max_gap + 42]
    if np.count_nonzero(beyond) >= 10:
        return _fail(
            'ambiguous',
            f'a dark line continues {np.count_nonzero(beyond)} rows past '
            'the tip after a gap (two curves or an occluded needle)',
            noise=noise,
        )

    # 3. sub-pixel centres (strip column = cols + c_lo)
    scol = cols + c_lo
    ok = (scol - h - f >= 0) & (scol + h + f < N)
    area, cen = _window_sums(S, rows[ok], scol[ok], h, f)
    rows_ok, scol_ok = rows[ok], scol[ok]
    good = np.isfinite(cen) & (area > 0) & (np.abs(cen) <= h)
    rows_ok, area, cen, scol_ok = rows_ok[good], area[good], cen[good], scol_ok[good]
    if len(rows_ok) < 5:
        return _fail('not_found', 'too few needle rows', noise=noise)
    t = geom.t[rows_ok]
    n_sub = geom.n[s0 : s0 + N]
    n = n_sub[scol_ok] + cen

    # 4. tip along the axis
    last = np.flatnonzero(rows_ok <= i_end - 4)[-12:]
    if len(last) < 3:
        last = np.arange(max(len(rows_ok) - 4, 0))[-12:]
    if len(last) < 2:
        return _fail('not_found', 'needle too short in the image to locate its tip', noise=noise)
    C = median(area[last])
    if not C > 0:
        return _fail('not_found', 'needle contrast not measurable near the tip', noise=noise)
    fit_t, fit_n = t[last], n[last]
    A = np.vstack([fit_t - fit_t.mean(), np.ones_like(fit_t)]).T
    slope, icpt = np.linalg.lstsq(A, fit_n, rcond=None)[0]
    ia = i_end - 3
    tail_rows = np.arange(ia, min(i_end + 4, T))
    tail_t = geom.t[tail_rows]
    tail_n = icpt + slope * (tail_t - fit_t.mean())
    tail_c = np.rint(tail_n - n_sub[0]).astype(np.intp)
    if np.any(tail_c - h - f < 0) or np.any(tail_c + h + f >= N):
        return _fail('not_found', 'tip at the edge of the search strip', noise=noise)
    tail_area, _ = _window_sums(S, tail_rows, tail_c, h, f)
    tip_t = float(geom.t[ia] - 0.5 + tail_area.sum() / C)
    tip_n = float(icpt + slope * (tip_t - fit_t.mean()))
    keep = t < tip_t - 0.5  # rows wholly on the needle
    tip_uv = geom.to_image([tip_t], [tip_n])[0]
    uv = geom.to_image(t[keep], n[keep])
    return Detection2D(
        ok=True,
        t=t[keep],
        n=n[keep],
        uv=uv,
        area=area[keep],
        tip_t=tip_t,
        tip_uv=tip_uv,
        contrast=C,
        noise=noise,
        second_ridge_rows=n_second,
        entry_t=float(geom.t[start]),
    )
