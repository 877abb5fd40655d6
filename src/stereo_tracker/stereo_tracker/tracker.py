"""The stereo needle tracker: frames in, filtered needle shape out (no rclpy).

Pipeline per stereo pair (:meth:`StereoTracker.process`):

1. grey images (``detect.to_mono``: mono8/16, rgb8, bgr8, rgba8, bgra8), checked
   against their cameras' CameraInfo sizes;
2. the needle in each view (``detect.detect_needle``), from the surface crossing
   towards the tip, shaft above the entry included, in a search window
   (:meth:`StereoTracker.search_window`): while tracking, a band around the filter's
   needle predicted for this frame, the crossing searched near the predicted one (the
   gel drags it); without a track the nominal band around the projected insertion
   axis, and after ``reacquire_after`` frames without the needle the whole region
   ``reacquire_half_width`` around it (the tracker does not know the phantom box).
   A view found ``ambiguous`` (a second dark line in the band: an old insertion
   track, a scratch, a fibre), or, while tracking, with its tip farther than the
   needle can have advanced (it ran on into a line continuing it in this view) or
   short of the predicted tip by more than the margin (a reflection washing the shaft
   out, taken for its end), is searched again (:meth:`StereoTracker._tight_detect`;
   none found: the first detection stands). While tracking, in a tight
   band, ``tight_margin`` (times one plus the frames missed in a row) plus 3 sigma of
   the control points around the predicted needle, with the view cut that far past
   the predicted tip (the pixels beyond set to the local grey: a line crossing below
   the tip is no needle continuing past it), bridging gaps of up to
   ``tight_max_gap`` rows (a reflection washing out a stretch of the shaft reads as a
   needle ending and another line past it; the wide band's ``max_gap`` stays short,
   a long bridge there would jump onto a line beside the needle). Without a track,
   in the same band (a second needle beside the first stays ambiguous). Either way at
   ``TIGHT_CONTRASTS`` times ``min_contrast``, highest first: a line fainter than the
   needle (an old track the needle runs along in one view) drops out before the
   needle does; a faint needle is found at the lower ones. The first detection that
   is unambiguous, keeps 2 px inside the band's sides and before the cut (else it
   may run on: its tip there would be wrong) and, while tracking, has its tip no
   shorter than the predicted one by more than the margin (a gap taken for the tip)
   is used; none: the view stays ambiguous. The tips' epipolar check (step 3) then
   holds the two views together;
3. epipolar correspondences and triangulation (``stereo``), points with a reprojection
   error above ``max_reprojection_error`` px dropped; the two tips triangulated
   together (their epipolar consistency is checked against
   ``max_tip_reprojection_error``);
4. the cubic fit (``shape.fit_curve``) of the points from 3 mm above the surface (the
   plane through the insertion point normal to the insertion direction) to the tip,
   cut exactly at the plane (``shape.cut_at_plane``): 4 control points of the visible
   part from the entry to the tip. The left points are first averaged in blocks of
   consecutive rows (at most ``MAX_STEREO_POINTS``; the batched DLT of
   ``stereo.triangulate``, OpenCV's equations, costs about 3 us a point, OpenCV's own
   one-point-at-a-time solve about 40 us);
5. the Kalman filter with its Mahalanobis gates (``shape.ShapeFilter``).

It never raises on a frame: every call returns a :class:`TrackResult` with a
``status`` (``ok``, ``rejected``, ``not_found``, ``ambiguous``, ``skipped`` or
``error``) and a human ``reason``. Only ``ok`` results carry a new estimate to publish.
Counters (``StereoTracker.counters``): pairs, ok, dropped (unpaired frames), rejected,
not_found, ambiguous, skipped, errors, restarts.
"""

from __future__ import annotations

import copy
import math
import time
from dataclasses import dataclass, field, fields, replace

import numpy as np

from .camera import CameraInfoError, CameraModel, fundamental_matrix
from .detect import DetectorSettings, ImageError, SearchWindow, ViewGeometry, detect_needle, to_mono
from .pairing import SIDES, Frame, StereoPairer
from .shape import (
    CubicCurve,
    FilterSettings,
    ShapeFilter,
    cut_at_plane,
    fit_curve,
    lagrange_basis,
    lagrange_derivative,
)
from .stereo import epipolar_matches, reprojection_errors, triangulate

__all__ = [
    'ConfigError',
    'TrackerConfig',
    'PARAMETERS',
    'TrackResult',
    'StereoTracker',
    'Frame',
    'orientations',
    'STATUSES',
]

MAX_STEREO_POINTS = 40  # left needle points triangulated per pair (block means)
BAND_QUANTUM = 8  # strip columns: follow bands are rounded out to multiples (cached remap tables)
FOLLOW_U = np.linspace(0.0, 1.0, 17)  # samples of the predicted needle projected into each view
SEARCHES = ('nominal', 'follow', 'region')
_D0 = lagrange_derivative(np.zeros(1))[0]  # d l_k / du at the entry
TIGHT_CONTRASTS = (4.0, 2.0, 1.0)  # min_contrast factors of the tight second search, in order
ABOVE_SURFACE_FIT = 3e-3  # m of shaft above the surface included in the fit, then cut
STATUSES = ('ok', 'rejected', 'not_found', 'ambiguous', 'skipped', 'error')


#: the start of the reason of a pair whose two tips fail the epipolar check
TIP_MISMATCH = 'the tips seen in the two views do not correspond'


class ConfigError(ValueError):
    """A tracker setting out of range (message names it and the range)."""


#: name -> (kind, low, high, description); the node declares these as parameters
PARAMETERS = {
    'pairing_tolerance': ('double', 0.0, 1.0, 'max stamp difference of a left/right pair (s)'),
    'needle_diameter': ('double', 1e-5, 0.01, 'needle outer diameter (m)'),
    'search_half_width': ('double', 1e-4, 0.1, 'lateral search range around the insertion axis (m)'),
    'above_entry': ('double', 0.0, 0.1, 'needle shaft above the entry followed for robustness (m)'),
    'entry_tolerance': ('double', 1e-4, 0.05, 'max needle distance from the projected entry (m)'),
    'min_contrast': ('double', 1.0, 255.0, 'min needle darkness (grey levels)'),
    'min_snr': ('double', 2.0, 100.0, 'min ridge response / noise'),
    'max_gap': ('int', 0, 20, 'missing rows tolerated while following the needle'),
    'max_reprojection_error': ('double', 0.01, 20.0, 'outlier limit of triangulated points (px)'),
    'max_tip_reprojection_error': ('double', 0.01, 20.0, 'max epipolar mismatch of the two tips (px)'),
    'min_visible_length': ('double', 0.0, 0.1, 'min tip depth past the surface to track (m)'),
    'end_weight': ('double', 1.0, 1000.0, 'least-squares weight of the tip point in the fit'),
    'process_noise': ('double', 0.0, 0.1, 'control-point random walk (m/sqrt(s))'),
    'measurement_noise': ('double', 1e-6, 0.01, 'control-point measurement noise (m)'),
    'length_process_noise': ('double', 0.0, 10.0, 'visible-length acceleration noise (m/s^2)'),
    'length_measurement_noise': ('double', 1e-6, 0.01, 'visible-length measurement noise (m)'),
    'growth_noise': ('double', 0.0, 10.0, 'uncertainty of extrapolated control points (m/m)'),
    'gate_probability': ('double', 0.5, 0.999999, 'chi-square quantile of the outlier gates'),
    'max_rejections': ('int', 1, 1000, 'rejections in a row before the filter restarts'),
    'stale_after': ('double', 0.01, 60.0, 'restart the filter after this long without a good frame (s)'),
    'shape_points': ('int', 2, 500, 'poses in the published shape (entry to tip)'),
    'follow_margin': (
        'double',
        1e-4,
        0.05,
        'lateral margin around the predicted needle searched while tracking (m; grows with each miss)',
    ),
    'reacquire_half_width': (
        'double',
        1e-4,
        0.1,
        'half-width around the insertion axis searched to re-acquire a lost needle (m)',
    ),
    'reacquire_after': ('int', 1, 1000, 'frames without the needle before the whole region is searched'),
    'tight_margin': (
        'double',
        1e-4,
        0.05,
        'lateral margin of the second search around the predicted needle when the follow band '
        'holds a second dark line (m)',
    ),
    'tight_max_gap': (
        'int',
        0,
        50,
        'missing rows the second, tight search bridges (a stretch of the shaft washed out by a reflection)',
    ),
}


@dataclass(frozen=True)
class TrackerConfig:
    """Tracker settings (SI units). Defaults: the default scene's insertion."""

    insertion_point: tuple = (0.45, 0.0, 0.22)
    insertion_direction: tuple = (0.0, 0.0, -1.0)
    pairing_tolerance: float = 0.002
    needle_diameter: float = 0.7e-3
    search_half_width: float = 0.012
    above_entry: float = 0.008
    entry_tolerance: float = 0.006
    min_contrast: float = 20.0
    min_snr: float = 6.0
    max_gap: int = 2
    max_reprojection_error: float = 1.0
    max_tip_reprojection_error: float = 2.0
    min_visible_length: float = 1e-3
    end_weight: float = 10.0
    process_noise: float = 3e-4
    measurement_noise: float = 1e-4
    length_process_noise: float = 0.02
    length_measurement_noise: float = 1e-4
    growth_noise: float = 0.3
    gate_probability: float = 0.999
    max_rejections: int = 5
    stale_after: float = 1.0
    shape_points: int = 21
    follow_margin: float = 0.006
    reacquire_half_width: float = 0.03
    reacquire_after: int = 3
    tight_margin: float = 0.0015
    tight_max_gap: int = 16

    def __post_init__(self):
        for name, (kind, lo, hi, _) in PARAMETERS.items():
            v = getattr(self, name)
            if (
                isinstance(v, bool)
                or not isinstance(v, (int, float))
                or (kind == 'int' and not float(v).is_integer())
            ):
                raise ConfigError(
                    f'{name}: need a{"n integer" if kind == "int" else " number"} '
                    f'in [{lo:g}, {hi:g}], got {v!r}'
                )
            if not (lo <= v <= hi) or not math.isfinite(v):
                raise ConfigError(f'{name}: {v!r} is out of range [{lo:g}, {hi:g}]')
        for name in ('insertion_point', 'insertion_direction'):
            v = np.asarray(getattr(self, name), float).ravel()
            if v.size != 3 or not np.all(np.isfinite(v)):
                raise ConfigError(f'{name}: need 3 finite numbers, got {getattr(self, name)!r}')
            object.__setattr__(self, name, tuple(float(x) for x in v))
        if np.any(np.abs(self.insertion_point) > 10.0):
            raise ConfigError(f'insertion_point: {self.insertion_point} has a coordinate outside [-10, 10] m')
        n = float(np.linalg.norm(self.insertion_direction))
        if n < 1e-9:
            raise ConfigError('insertion_direction: must not be zero')
        object.__setattr__(self, 'insertion_direction', tuple(float(x) / n for x in self.insertion_direction))

    @classmethod
    def from_dict(cls, d: dict) -> TrackerConfig:
        names = {f.name for f in fields(cls)}
        unknown = sorted(set(d) - names)
        if unknown:
            raise ConfigError(f'unknown setting(s) {", ".join(unknown)}; allowed: {", ".join(sorted(names))}')
        return cls(**d)

    def detector(self) -> DetectorSettings:
        return DetectorSettings(
            needle_diameter=self.needle_diameter,
            search_half_width=self.search_half_width,
            above_entry=self.above_entry,
            entry_tolerance=self.entry_tolerance,
            min_contrast=self.min_contrast,
            min_snr=self.min_snr,
            max_gap=int(self.max_gap),
        )

    def filter(self) -> FilterSettings:
        return FilterSettings(
            process_noise=self.process_noise,
            measurement_noise=self.measurement_noise,
            length_process_noise=self.length_process_noise,
            length_measurement_noise=self.length_measurement_noise,
            growth_noise=self.growth_noise,
            gate_probability=self.gate_probability,
            max_rejections=int(self.max_rejections),
            stale_after=self.stale_after,
        )


@dataclass
class TrackResult:
    """What one stereo pair gave. ``curve`` is the filtered estimate after this pair
    (None before the first good one), ``measured`` this pair's own fit; ``points``,
    ``tangents``, ``tip``, ``tip_tangent`` sample ``curve`` (entry to tip) when
    ``status == 'ok'``."""

    status: str
    reason: str = ''
    stamp: float = math.nan
    curve: CubicCurve | None = None
    measured: CubicCurve | None = None
    points: np.ndarray | None = None
    tangents: np.ndarray | None = None
    tip: np.ndarray | None = None
    tip_tangent: np.ndarray | None = None
    measured_tip: np.ndarray | None = None
    fit_rms: float = math.nan
    n_points: int = 0
    d2_shape: float = math.nan
    d2_length: float = math.nan
    detections: tuple = ()
    timings_ms: dict = field(default_factory=dict)
    search: str = ''  # where the views were searched: nominal, follow or region (SEARCHES)

    @property
    def ok(self) -> bool:
        return self.status == 'ok'


def _cross(a, b) -> np.ndarray:
    """``np.cross`` of 3-vectors (rows, broadcast), written out: the same products and
    differences, so the same bits (tested), without np.cross's ~30 us of set-up a call,
    four calls before each tip publication."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    a0, a1, a2 = a[..., 0], a[..., 1], a[..., 2]
    b0, b1, b2 = b[..., 0], b[..., 1], b[..., 2]
    return np.stack(np.broadcast_arrays(a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0), axis=-1)


def _minimal_rotations(a, B) -> np.ndarray:
    """Quaternions (n, 4, x y z w) of the smallest rotations taking unit vector ``a``
    onto each unit row of ``B`` (n, 3): q = (a x b, 1 + a.b) normalised; for b = -a, a
    half turn about an axis normal to a."""
    a = np.asarray(a, float)
    B = np.asarray(B, float).reshape(-1, 3)
    q = np.empty((len(B), 4))
    q[:, :3] = _cross(a, B)
    q[:, 3] = 1.0 + B @ a
    flip = q[:, 3] < 1e-12
    if np.any(flip):
        q[flip, :3] = _half_turn_axis(a)
        q[flip, 3] = 0.0
    return q / np.linalg.norm(q, axis=1, keepdims=True)


def _half_turn_axis(a) -> np.ndarray:
    """The unit axis normal to unit vector ``a`` about which a half turn takes ``a`` to
    -a: a x x, or a x y where a is nearly x."""
    axis = _cross(a, [1.0, 0.0, 0.0])
    if np.linalg.norm(axis) < 1e-6:
        axis = _cross(a, [0.0, 1.0, 0.0])
    return axis / np.linalg.norm(axis)


def _quat_multiply(p: np.ndarray, q: np.ndarray) -> np.ndarray:
    """Hamilton products p q of quaternions (n, 4) and (4,), x y z w."""
    pv, pw = p[:, :3], p[:, 3:]
    qv, qw = q[:3], q[3]
    out = np.empty_like(p)
    out[:, :3] = pw * qv + qw * pv + _cross(pv, qv)
    out[:, 3] = pw[:, 0] * qw - pv @ qv
    return out


def orientations(tangents: np.ndarray, reference) -> np.ndarray:
    """Quaternions (n, 4, x y z w) whose z axis is each unit tangent (n, 3).

    Built as (smallest rotation reference -> tangent) after a fixed rotation taking z
    onto ``reference`` (the insertion direction), so the x/y axes stay steady even
    when the needle points along -z (where the smallest rotation z -> tangent flips).
    Vectorised (a scipy Rotation per pose cost 3 ms for a 22-point shape, the largest
    step between the tracker's fit and its tip publication).
    """
    ref = np.asarray(reference, float)
    ref = ref / np.linalg.norm(ref)
    base = _minimal_rotations(np.array([0.0, 0.0, 1.0]), ref)[0]
    t = np.asarray(tangents, float).reshape(-1, 3)
    t = t / np.linalg.norm(t, axis=1, keepdims=True)
    return _quat_multiply(_minimal_rotations(ref, t), base)


def orientation_frame(reference) -> tuple:
    """What :func:`tip_orientation` needs of ``reference`` (the insertion direction),
    computed once: the unit reference, the quaternion of the fixed rotation z ->
    reference and the half-turn axis used when a tangent points against the reference
    (all as :func:`orientations` takes them), ten floats."""
    ref = np.asarray(reference, float)
    ref = ref / np.linalg.norm(ref)
    base = _minimal_rotations(np.array([0.0, 0.0, 1.0]), ref)[0]
    return tuple(float(v) for v in (*ref, *base, *_half_turn_axis(ref)))


def tip_orientation(tangent, frame: tuple) -> tuple:
    """The quaternion (x, y, z, w) that :func:`orientations` gives one tangent, in
    Python floats (equal to rounding, tested): the tracker's tip is published with it
    before anything else, and the dozen small numpy calls of ``orientations`` cost
    0.1 ms hot, more in a process whose caches the other nodes have just used.
    ``frame``: :func:`orientation_frame` of the reference."""
    rx, ry, rz, bx, by, bz, bw, fx, fy, fz = frame
    tx, ty, tz = (float(v) for v in tangent)
    n = math.sqrt(tx * tx + ty * ty + tz * tz)
    tx, ty, tz = tx / n, ty / n, tz / n
    # the smallest rotation reference -> tangent: (ref x t, 1 + ref . t) normalised; a
    # half turn about the fixed axis normal to the reference when t = -ref
    qx, qy, qz = ry * tz - rz * ty, rz * tx - rx * tz, rx * ty - ry * tx
    qw = 1.0 + (tx * rx + ty * ry + tz * rz)
    if qw < 1e-12:
        qx, qy, qz, qw = fx, fy, fz, 0.0
    n = math.sqrt(qx * qx + qy * qy + qz * qz + qw * qw)
    qx, qy, qz, qw = qx / n, qy / n, qz / n, qw / n
    # then the fixed rotation z -> reference (Hamilton product q b)
    return (
        qw * bx + bw * qx + (qy * bz - qz * by),
        qw * by + bw * qy + (qz * bx - qx * bz),
        qw * bz + bw * qz + (qx * by - qy * bx),
        qw * bw - (qx * bx + qy * by + qz * bz),
    )


class StereoTracker:
    """Camera models, pairing, per-pair measurement and the filter (module docstring)."""

    COUNTERS = (
        'pairs',
        'ok',
        'dropped',
        'rejected',
        'not_found',
        'ambiguous',
        'skipped',
        'errors',
        'restarts',
    )

    def __init__(self, config: TrackerConfig | None = None):
        self.config = config or TrackerConfig()
        self.pairer = StereoPairer(self.config.pairing_tolerance)
        self.filter = ShapeFilter(self.config.filter())
        self.cameras: dict = {s: None for s in SIDES}
        self.camera_errors: dict = {s: 'no camera_info received yet' for s in SIDES}
        self._geom: dict = {s: None for s in SIDES}
        self._windows: dict = {s: None for s in SIDES}
        self._version = 0  # bumped by every processed pair: the search windows follow it
        self.misses = 0  # processed pairs in a row without an accepted needle
        self._frame_dt = 0.0  # s between the last two processed pairs
        self._predicted = None  # (version, the needle predicted for the next frame)
        self._F = None
        self.counters = {k: 0 for k in self.COUNTERS}
        self.last_stamp = -math.inf
        self.last_drop_reason = ''
        self.last: TrackResult | None = None

    # ------------------------------------------------------------------ configuration

    def reconfigure(self, **changes) -> None:
        """New settings (validated; ConfigError on a bad one). Geometry is rebuilt;
        the filter keeps its state unless a filter setting changed."""
        cfg = replace(self.config, **changes)
        self.config = cfg
        self.pairer.tolerance = cfg.pairing_tolerance
        self._geom = {s: None for s in SIDES}
        self._version += 1  # the search windows are computed again with the new settings
        if cfg.filter() != self.filter.settings:
            self.filter = ShapeFilter(cfg.filter())

    def set_camera_info(self, side: str, info: dict) -> str:
        """Store a camera's CameraInfo fields; '' if usable, else the reason."""
        try:
            cam = CameraModel.from_camera_info(info)
        except CameraInfoError as e:
            self.camera_errors[side] = f'{side} camera_info invalid: {e}'
            self.cameras[side] = None
            self._geom[side] = None
            return self.camera_errors[side]
        if not cam.same_as(self.cameras[side]):
            self.cameras[side] = cam
            self._geom[side] = None
            self._F = None
        self.camera_errors[side] = ''
        return ''

    def _geometry(self, side):
        if self._geom[side] is None:
            c = self.config
            self._geom[side] = ViewGeometry(
                self.cameras[side],
                c.insertion_point,
                c.insertion_direction,
                c.detector(),
                region_half_width=c.reacquire_half_width,
            )
            self._windows[side] = None
        return self._geom[side]

    def _mode(self, stamp: float) -> str:
        """Where the next frame is searched (``SEARCHES``): around the filter's
        prediction while tracking; without a track the nominal band around the
        insertion axis, or after ``reacquire_after`` frames in a row without the needle
        the whole region (``reacquire_half_width``)."""
        cfg, f = self.config, self.filter
        if self.misses >= cfg.reacquire_after:
            return 'region'
        if f.initialised and stamp - f.last_accept <= cfg.stale_after:
            return 'follow'
        return 'nominal'

    def search_window(self, side: str, stamp: float) -> tuple:
        """(mode, :class:`~stereo_tracker.detect.SearchWindow`) of ``side``'s view for a
        frame at ``stamp``, from the tracker's state after the last processed pair
        (cached until the next one)."""
        g = self._geometry(side)
        mode = self._mode(stamp)
        key = (self._version, mode)
        got = self._windows[side]
        if got is not None and got[0] == key:
            return got[1]
        if not g.ok or mode == 'nominal':
            w = g.nominal_window if g.ok else None
        elif mode == 'follow':
            w = self._follow_window(g)
        else:
            w = self._region_window(g)
        self._windows[side] = (key, (mode, w))
        return mode, w

    def read_roi(self, side: str, stamp: float) -> tuple | None:
        """The image box (x0, x1, y0, y1), inclusive, that a frame of ``side`` at
        ``stamp`` is read in (what a renderer drawing only the read pixels must draw);
        None when the view is not usable. ``_geometry(side).roi`` is the union over
        every search (the whole region strip)."""
        g = self._geometry(side)
        if not g.ok:
            return None
        return g.window_maps(self.search_window(side, stamp)[1])[0]

    def _project_strip(self, g: ViewGeometry, X) -> tuple:
        """World points -> strip (row coordinate t, column coordinate) of ``g``."""
        d = g.camera.project(np.asarray(X, float).reshape(-1, 3)) - g.entry
        return d @ g.axis, d @ g.perp - g.n[0]

    def _band(self, g: ViewGeometry, cols, margin: float, quantum: int = BAND_QUANTUM) -> tuple:
        """Strip columns [lo, hi] covering ``cols`` +- ``margin`` px, rounded out to
        ``quantum`` and kept within the region."""
        lo = int(math.floor((float(cols.min()) - margin) / quantum) * quantum)
        hi = int(math.ceil((float(cols.max()) + margin) / quantum) * quantum)
        lo = min(max(lo, g.half - g.region), g.half + g.region)
        hi = max(min(hi, g.half + g.region), lo)
        return lo, hi

    def _prediction(self) -> tuple:
        """(world points, margin m, crossing tolerance m) of the needle predicted for the
        next frame, computed once per processed pair for both views (:meth:`_follow_window`)."""
        if self._predicted is not None and self._predicted[0] == self._version:
            return self._predicted[1]
        cfg, f = self.config, self.filter
        C = f.kf.x.reshape(4, 3)
        L = max(float(f.length), 1e-6)
        rate = max(float(f.kf_len.x[1, 0]), 0.0)
        ratio = (L + rate * self._frame_dt + cfg.follow_margin) / L
        tan0 = _D0 @ C
        tan0 = tan0 / max(float(np.linalg.norm(tan0)), 1e-12)
        X = np.empty((len(FOLLOW_U) + 3, 3))
        X[0] = C[0]
        X[1 : len(FOLLOW_U) + 1] = lagrange_basis(FOLLOW_U * ratio) @ C
        X[-2] = C[0] - (0.5 * cfg.above_entry) * tan0
        X[-1] = C[0] - cfg.above_entry * tan0
        tol = cfg.follow_margin + 3.0 * self._control_sigma()
        out = (X, tol + cfg.follow_margin * self.misses, tol)
        self._predicted = (self._version, out)
        return out

    def _follow_window(self, g: ViewGeometry) -> SearchWindow:
        """The band around the filter's needle predicted for the next frame: the
        estimate extended by the length's rate over the last frame interval plus
        ``follow_margin``, with the shaft ``above_entry`` back along its entry tangent,
        projected into the view, with a margin of ``follow_margin`` plus 3 sigma of the
        control points, widened by ``follow_margin`` per frame missed in a row. The
        surface crossing is searched within the margin (not widened: the crossing moves
        with the gel, slowly) of the predicted one, not of the nominal entry."""
        X, margin, tol = self._prediction()
        t, cols = self._project_strip(g, X)
        lo, hi = self._band(g, cols, margin * g.px_per_m_lateral)
        row = int(round(float(t[0]) - g.t[0]))
        return SearchWindow(lo, hi, row, float(cols[0]), max(tol * g.px_per_m_lateral, 2.0))

    def _tight_window(self, g: ViewGeometry, window: SearchWindow) -> tuple:
        """The band of the second search of a view: (window, cut, tip_lo), strip rows.
        With a track (the filter initialised; also while re-acquiring within
        ``stale_after``) a margin m of ``tight_margin`` times one plus the frames missed
        in a row, plus 3 sigma of the control points, around the needle predicted for
        this frame (rounded out to 2 columns, not 8: it is the exception), the cut m
        plus the detector's tip rows (2 centre windows) past the predicted tip and the
        shortest tip believed m before it; without one ``window`` itself, no cut. The
        crossing searched as in ``window``, the first search's."""
        cfg, f = self.config, self.filter
        if not f.initialised:
            return window, None, -math.inf
        X = self._prediction()[0]
        m = cfg.tight_margin * (1 + self.misses) + 3.0 * self._control_sigma()
        t_tip = self._predicted_tip_t(g)
        cut = t_tip + m * g.px_per_m_axis + 2.0 * g.h + 2.0
        tip_lo = t_tip - m * g.px_per_m_axis
        _, cols = self._project_strip(g, X)
        margin = m * g.px_per_m_lateral
        lo, hi = self._band(g, cols, margin, quantum=2)
        return SearchWindow(lo, hi, window.start_row, window.start_col, window.start_tol), cut, tip_lo

    def _predicted_tip_t(self, g: ViewGeometry) -> float:
        """The strip row of the tip predicted for this frame (the filter's needle
        extended by the length's rate over the last frame interval; the filter
        initialised)."""
        f = self.filter
        L = max(float(f.length), 1e-6)
        grow = L + max(float(f.kf_len.x[1, 0]), 0.0) * self._frame_dt
        tip = lagrange_basis(np.array([grow / L])) @ f.kf.x.reshape(4, 3)
        return float(self._project_strip(g, tip)[0][0])

    def _past_cut(self, g: ViewGeometry, window: SearchWindow, d) -> bool:
        """Whether a detection's tip lies past the second search's cut (with a track):
        farther than the needle can have advanced, a line it ran on into (an old track
        continuing it in this view)."""
        cut = self._tight_window(g, window)[1]
        return cut is not None and d.tip_t >= cut - 2.0 * g.h

    def _short_of_prediction(self, g: ViewGeometry, window: SearchWindow, d) -> bool:
        """Whether a detection's tip lies short of the predicted tip by more than a margin
        (with a track): a gap along the shaft taken for its end (a reflection washing the
        shaft out where the lights meet it, in both views alike, so the tips still
        correspond). Measured so, the length
        innovation is rejected frame after frame until the filter restarts on the short
        needle, and then follows the gap, a fixed depth, while the tip goes on. The margin
        is ``tight_margin`` plus 3 sigma, not widened by missed frames (those frames may
        be this very gap's rejections)."""
        if not self.filter.initialised:
            return False
        m = self.config.tight_margin + 3.0 * self._control_sigma()
        return d.tip_t < self._predicted_tip_t(g) - m * g.px_per_m_axis

    def _control_sigma(self) -> float:
        """The largest standard deviation of the filter's control points (m)."""
        return math.sqrt(max(float(self.filter.kf.P.diagonal().max()), 0.0))

    def _tight_detect(self, mono: np.ndarray, g: ViewGeometry, window: SearchWindow):
        """The second search of a view (module docstring, step 2; band and cut from
        :meth:`_tight_window`): over ``TIGHT_CONTRASTS``, the detections that are
        unambiguous, keep 2 px inside the band's columns, and with a track have their
        tip between ``tip_lo`` and the cut; without a track the first such, with one the
        such whose tip is nearest the predicted tip (a washed-out stretch of the shaft
        drops out at the higher contrasts and ends the needle there, a fainter line
        continuing it joins at the lower ones: the prediction tells them apart while the
        margin, widened by missed frames, lets both through); else None. The cut: the
        read box's pixels past strip row ``cut`` set to their median grey just before it
        (an edge across the strip, which the ridge ignores); with a track gaps of
        ``tight_max_gap`` rows are bridged."""
        wt, cut, tip_lo = self._tight_window(g, window)
        t_pred = self._predicted_tip_t(g) if cut is not None else None
        best = None
        if cut is not None:
            (x0, x1, y0, y1), _, _ = g.window_maps(wt)
            mono = mono.copy()
            box = mono[y0 : y1 + 1, x0 : x1 + 1]
            yy, xx = np.mgrid[y0 : y1 + 1, x0 : x1 + 1]
            t = (xx - g.entry[0]) * g.axis[0] + (yy - g.entry[1]) * g.axis[1]
            past = t > cut
            near = ~past & (t > cut - 10.0)
            if past.any() and near.any():
                box[past] = np.median(box[near]).astype(box.dtype)
        for factor in TIGHT_CONTRASTS:
            gg = copy.copy(g)  # the same maps and caches, other thresholds
            gg.settings = replace(
                g.settings,
                min_contrast=g.settings.min_contrast * factor,
                max_gap=g.settings.max_gap
                if cut is None
                else max(int(self.config.tight_max_gap), g.settings.max_gap),
            )
            d = detect_needle(mono, gg, wt)
            if not d.ok:
                continue
            uv = np.vstack([d.uv, d.tip_uv[None]])
            cols = (uv - g.entry) @ g.perp - g.n[0]
            if not (np.all(cols >= wt.col_lo + 2.0) and np.all(cols <= wt.col_hi - 2.0)):
                continue
            if cut is None:
                return d
            if not (tip_lo <= d.tip_t < cut - 2.0 * g.h):
                continue
            if best is None or abs(d.tip_t - t_pred) < abs(best.tip_t - t_pred):
                best = d
        return best

    def _region_window(self, g: ViewGeometry) -> SearchWindow:
        """The whole region (``reacquire_half_width`` around the insertion axis), the
        crossing searched within ``entry_tolerance`` of the last estimate's crossing
        (of the projected entry without one)."""
        w = g.region_window
        if self.filter.initialised:
            t, cols = self._project_strip(g, self.filter.kf.x.reshape(4, 3)[0])
            row = int(round(float(t[0]) - g.t[0]))
            return SearchWindow(w.col_lo, w.col_hi, row, float(cols[0]), w.start_tol)
        return w

    # ------------------------------------------------------------------ frames

    def pair(self, side: str, frame: Frame) -> list:
        """Pair a frame with the other side's; returns the complete pairs. Frames that
        can no longer pair are counted as ``dropped``."""
        pairs, dropped = self.pairer.push(side, frame)
        for _, _, reason in dropped:
            self.counters['dropped'] += 1
            self.last_drop_reason = reason
        return pairs

    def push(self, side: str, frame: Frame) -> list:
        """Pair and process at once: the results of the pairs completed by ``frame``."""
        return [self.process(l, r) for l, r in self.pair(side, frame)]

    def process(self, left: Frame, right: Frame) -> TrackResult:
        """Measure and filter one stereo pair. Never raises."""
        self.counters['pairs'] += 1
        t0 = time.perf_counter()
        stamp = float(max(left.stamp, right.stamp))
        try:
            res = self._process(left, right, stamp)
        except Exception as e:  # last line of defence: a frame never kills the caller
            res = TrackResult('error', f'internal error: {type(e).__name__}: {e}', stamp)
        res.timings_ms['total'] = (time.perf_counter() - t0) * 1e3
        key = {
            'ok': 'ok',
            'rejected': 'rejected',
            'not_found': 'not_found',
            'ambiguous': 'ambiguous',
            'skipped': 'skipped',
            'error': 'errors',
        }[res.status]
        self.counters[key] += 1
        self.counters['restarts'] = self.filter.restarts
        if res.status == 'ok':
            self.misses = 0
        elif res.status != 'skipped':
            self.misses += 1
        self._version += 1
        self.last = res
        return res

    def _mono(self, side: str, fr: Frame):
        """The grey image of a frame for its camera, or why it cannot be used (str)."""
        cam = self.cameras[side]
        if cam is None:
            return self.camera_errors[side] or f'no {side} camera_info'
        if fr.error:
            return f'{side} image: {fr.error}'
        try:
            mono = to_mono(fr.image, fr.encoding)
        except ImageError as e:
            return f'{side} image: {e}'
        if mono.shape != (cam.height, cam.width):
            return (
                f'{side} image is {mono.shape[1]}x{mono.shape[0]} but its camera_info '
                f'says {cam.width}x{cam.height}'
            )
        return mono

    def predetect(self, side: str, frame: Frame) -> bool:
        """Detect the needle in one view now, before its partner arrives (a node does it
        while the other camera's image is still on its way): the detection is kept on
        the frame and used by :meth:`process` if the camera has not changed since.
        True if it ran; an unusable frame is left for ``process`` to report. Never
        raises."""
        try:
            mono = self._mono(side, frame)
            if isinstance(mono, str):
                return False
            g = self._geometry(side)
            mode, w = self.search_window(side, float(frame.stamp))
            frame.detection = ((g, mode, w), detect_needle(mono, g, w))
            return True
        except Exception:  # noqa: BLE001 - process() detects again and reports
            frame.detection = None
            return False

    def _process(self, left: Frame, right: Frame, stamp: float) -> TrackResult:
        cfg = self.config
        if not math.isfinite(stamp):
            return TrackResult('skipped', 'non-finite stamp', stamp)
        if stamp <= self.last_stamp:
            return TrackResult(
                'skipped', f'stamp {stamp:.6f} out of order (last processed {self.last_stamp:.6f})', stamp
            )
        monos = {}
        for side, fr in (('left', left), ('right', right)):
            mono = self._mono(side, fr)
            if isinstance(mono, str):
                return TrackResult('skipped', mono, stamp)
            monos[side] = mono
        if math.isfinite(self.last_stamp):
            self._frame_dt = min(max(stamp - self.last_stamp, 0.0), 0.2)
        self.last_stamp = stamp
        t0 = time.perf_counter()
        dets, views = {}, {}
        mode = ''
        for side, fr in (('left', left), ('right', right)):
            g = self._geometry(side)
            mode, w = self.search_window(side, stamp)
            views[side] = (g, w)
            key = fr.detection[0] if fr.detection is not None else None
            if key is not None and key[0] is g and key[1] == mode and key[2] == w:
                d = fr.detection[1]  # detected before the pair was complete
            else:
                d = detect_needle(monos[side], g, w)
            if (not d.ok and d.status == 'ambiguous') or (
                d.ok and (self._past_cut(g, w, d) or self._short_of_prediction(g, w, d))
            ):
                # a distractor beside or past it, or a gap taken for its tip?
                dt = self._tight_detect(monos[side], g, w)
                if dt is not None:
                    d = dt
            if not d.ok:
                status = 'ambiguous' if d.status == 'ambiguous' else 'not_found'
                return TrackResult(
                    status,
                    f'{side}: {d.reason}',
                    stamp,
                    curve=self.filter.curve,
                    detections=(dets.get('left'), d),
                    search=mode,
                )
            dets[side] = d
        t1 = time.perf_counter()
        res = self._measure(dets['left'], dets['right'], stamp)
        if res.status == 'not_found' and res.reason.startswith(TIP_MISMATCH) and self.filter.initialised:
            res = self._remeasure(monos, views, dets, stamp, res)
        t2 = time.perf_counter()
        res.timings_ms.update(detect=(t1 - t0) * 1e3, stereo_fit=(t2 - t1) * 1e3)
        res.detections = (dets['left'], dets['right'])
        res.search = mode
        if res.status != 'measured':
            res.curve = self.filter.curve
            return res
        out = self.filter.update(res.measured, stamp)
        res.timings_ms['filter'] = (time.perf_counter() - t2) * 1e3
        res.d2_shape, res.d2_length = out.d2_shape, out.d2_length
        res.curve = out.curve
        if not out.accepted:
            res.status, res.reason = 'rejected', out.reason
            return res
        res.status, res.reason = 'ok', out.reason
        pts, tans = res.curve.sample(cfg.shape_points)
        res.points, res.tangents = pts, tans
        res.tip = res.curve.tip
        res.tip_tangent = tans[-1]
        return res

    def _remeasure(self, monos: dict, views: dict, dets: dict, stamp: float, res: TrackResult) -> TrackResult:
        """The two tips do not correspond (while tracking): a gap along the shaft near the
        tip (a reflection) can end one view's needle early. Each view searched again as
        on an ambiguity (:meth:`_tight_detect`: the tight band, gaps of ``tight_max_gap``
        rows bridged), and the pair measured again with the second search's detection in
        the left, the right, then both views; the first measured is used (``dets``
        updated), else ``res``."""
        tight = {}
        for side in ('left', 'right'):
            d = self._tight_detect(monos[side], *views[side])
            if d is not None and abs(d.tip_t - dets[side].tip_t) > 0.5:
                tight[side] = d
        for use in (('left',), ('right',), ('left', 'right')):
            if not all(side in tight for side in use):
                continue
            trial = {side: tight[side] if side in use else dets[side] for side in ('left', 'right')}
            again = self._measure(trial['left'], trial['right'], stamp)
            if again.status == 'measured':
                dets.update(trial)
                return again
        return res

    def _measure(self, dl, dr, stamp) -> TrackResult:
        cfg = self.config
        cl, cr = self.cameras['left'], self.cameras['right']
        if self._F is None:
            self._F = fundamental_matrix(cl, cr)
        top = -ABOVE_SURFACE_FIT * self._geometry('left').px_per_m_axis - 2.0
        sel = dl.t >= dl.entry_t + top
        xl = _block_means(cl.ideal_from_raw(dl.uv[sel]), dl.t[sel], MAX_STEREO_POINTS)
        xr = cr.ideal_from_raw(dr.uv)
        il, xr_m = epipolar_matches(self._F, xl, xr, dr.t)
        if len(il) < 4:
            return TrackResult(
                'not_found',
                f'only {len(il)} stereo correspondences along the '
                'needle (epipolar lines along the needle, or views disagree)',
                stamp,
            )
        # the two tips triangulated in the same batch, last (each point its own solve)
        pl = np.vstack([xl[il], cl.ideal_from_raw(dl.tip_uv[None])])
        pr = np.vstack([xr_m, cr.ideal_from_raw(dr.tip_uv[None])])
        X = triangulate(cl.P, cr.P, pl, pr)
        err = reprojection_errors(cl.P, cr.P, X, pl, pr)
        etip = float(err[-1])
        if not etip <= cfg.max_tip_reprojection_error:
            return TrackResult(
                'not_found',
                f'{TIP_MISMATCH} (reprojection error {etip:.2f} px > {cfg.max_tip_reprojection_error:g})',
                stamp,
            )
        Xtip = X[-1]
        X = X[:-1][err[:-1] <= cfg.max_reprojection_error]
        p = np.asarray(cfg.insertion_point)
        d = np.asarray(cfg.insertion_direction)
        h = (X - p) @ d
        h_tip = float((Xtip - p) @ d)
        if h_tip < cfg.min_visible_length:
            return TrackResult(
                'not_found',
                f'tip only {h_tip * 1e3:.2f} mm past the surface '
                f'(min_visible_length {cfg.min_visible_length * 1e3:g} mm)',
                stamp,
                measured_tip=Xtip,
            )
        use = (h >= -ABOVE_SURFACE_FIT) & (h < h_tip)
        pts = np.vstack([X[use], Xtip])
        w = np.ones(len(pts))
        w[-1] = cfg.end_weight
        fit = fit_curve(pts, w, direction=d)
        if fit.curve is None:
            return TrackResult('not_found', f'shape fit failed: {fit.reason}', stamp, measured_tip=Xtip)
        curve = cut_at_plane(fit.curve, p, d)
        if curve is None:
            return TrackResult(
                'not_found',
                'the fitted needle does not cross the surface near the insertion point',
                stamp,
                measured_tip=Xtip,
            )
        return TrackResult(
            'measured', '', stamp, measured=curve, measured_tip=Xtip, fit_rms=fit.rms, n_points=fit.n_points
        )


def _block_means(x, t, max_points):
    """Means of consecutive points (n, 2) in blocks of equal row count so that at most
    ``max_points`` remain (a light smoothing along the needle; the chord bias of a
    5-row block on a curve of radius >= 100 px is below 0.01 px)."""
    n = len(x)
    b = int(math.ceil(n / max_points))
    if b <= 1:
        return x
    starts = np.arange(0, n, b)
    counts = np.diff(np.append(starts, n))[:, None]
    return np.add.reduceat(x, starts, axis=0) / counts
