"""ROS 2 node ``stereo_tracker``: stereo images in, tracked needle shape and tip out
(wiring only; the maths is in ``tracker.py``).

Images are taken serialized (a raw subscription parsed by ``RawImage``: the pixels are a
zero-copy view, where rclpy's conversion to an Image message costs ~0.25 ms a 640x480
image); bytes that are not an Image are skipped with a reason like any bad image.

Subscribes (sensor data QoS): ``/stereo/{left,right}/image_raw`` (sensor_msgs/Image:
mono8, mono16, rgb8, bgr8, rgba8, bgra8; anything else is skipped with a reason) and
``/stereo/{left,right}/camera_info`` (sensor_msgs/CameraInfo, the P = world -> pixel
convention of ``camera.py``; the latest one per camera is used).

Publishes (reliable, depth 1), only for frames the filter accepts:

* ``/needle/tracked/shape`` (geometry_msgs/PoseArray, frame ``world_frame``):
  ``shape_points`` poses from the entry to the tip, orientation = a quaternion whose z
  axis is the local tangent (``tracker.orientations``: x/y steady along the needle);
* ``/needle/tracked/tip`` (geometry_msgs/PoseStamped): the tip, z axis = tip tangent.

Stamps are the image stamps of the pair. ``/diagnostics`` (diagnostic_msgs/
DiagnosticArray, status name ``stereo_tracker``): level OK/WARN/ERROR, message
``<status>: <reason>``, values = status, reason, counters (pairs, ok, dropped,
rejected, not_found, ambiguous, skipped, errors, restarts), the last drop reason, the
tip, visible length and processing time; sent every ``diagnostics_period`` and at once
when the status or reason changes.

Work: the image callbacks only convert and pair (``StereoPairer``); complete pairs go
to a bounded drop-oldest queue (``queue_size``; a pair pushed out counts as dropped)
drained by a deferred callback (``Deferred``: runs after the callbacks already waiting),
so one slow frame never blocks reception; the
drain (``drain: newest``, the default) processes only the newest waiting pair, older
ones dropped and counted: a pair is never processed behind another (frames dropped,
not latency piled up). ``drain: all`` processes every pair the queue kept, oldest
first: a burst (the frames a stall of the cameras' host caught up, phantom
``catch_up``) is tracked whole, at the cost of up to ``queue_size`` - 1 pairs'
processing added to a pair's latency. The first
image of a pair is searched for the needle at once when nothing waits
(``StereoTracker.predetect``), while the other camera's image is still on its way. The
image subscriptions keep only the ``image_depth`` newest images per camera (default 1;
with ``drain: all`` behind a catching-up phantom take 3: a burst of caught-up frames
arrives 2-3 ms apart, faster than a pair is processed, and a reader of 1 overwrites all
but the last). ``/diagnostics`` carries the latency (image stamp to the
publication of the tip: last, p95 over the last 300 frames) and the largest queue depth.

Bad input: images of an unknown encoding, of the wrong size, with short data
or stamped more than ``max_future`` s ahead of this node's clock are skipped with the
reason (counter ``skipped``; a future stamp would otherwise block every later frame as
"out of order"); a camera_info that does not make a camera is refused with the reason.
Every such log line is throttled (``LOG_THROTTLE_S``), the camera_info ones per camera
(loggers ``stereo_tracker.left_camera`` and ``.right_camera``), its acceptance too: junk
alternating with good camera_info would otherwise log each good one at the camera rate.
Every callback is guarded (an exception is logged, counted in ``callback_errors`` and
the node keeps running). Services ``~/reset`` (restart the filter, keep the cameras)
and ``~/stats`` (published counts, JSON).

Parameters (descriptors carry the ranges; a bad value stops the start with a message,
exit code 2): ``scene`` (scene YAML whose insertion and needle give the defaults,
default ``config/scenes/default.yaml`` found above the package or in
``$NEEDLE_CELL_CONFIG_DIR/scenes``), ``insertion_point``, ``insertion_direction``,
``world_frame``, ``queue_size``, ``drain``, ``image_depth``, ``max_future``,
``diagnostics_period`` and every entry of ``tracker.PARAMETERS`` (pairing tolerance,
needle diameter, Kalman noises, gates...), which can also be changed at run time. A
parameter this node does not declare stops the start too.
"""

from __future__ import annotations

import math
import pathlib
import time
from collections import deque
from dataclasses import replace

import numpy as np
import yaml
from builtin_interfaces.msg import Time as TimeMsg
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from geometry_msgs.msg import PoseArray, PoseStamped
from rcl_interfaces.msg import SetParametersResult
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy, qos_profile_sensor_data
from sensor_msgs.msg import CameraInfo, Image
from std_srvs.srv import Trigger

from needle_model.common_node import (
    Deferred,
    NodeStats,
    declare,
    guarded,
    refuse_unknown_parameters,
    run_node,
)
from needle_model.edge import (
    RawImage,
    checked_file,
    find_config,
    ms_summary,
    pose_array_cdr,
    pose_stamped_cdr,
)
from needle_model.edge import SetupError as CommonSetupError

from .camera import camera_info_to_dict
from .pairing import SIDES, Frame
from .shape import ShapeFilter
from .tracker import (
    PARAMETERS,
    ConfigError,
    StereoTracker,
    TrackerConfig,
    orientation_frame,
    orientations,
    tip_orientation,
)
from .warmup import warm as warm_kernels

NODE_NAME = 'stereo_tracker'
LOG_THROTTLE_S = 2.0
DRAINS = ('all', 'newest')
_BYTES = {
    'mono8': (1, np.uint8),
    '8UC1': (1, np.uint8),
    'mono16': (1, np.uint16),
    '16UC1': (1, np.uint16),
    'rgb8': (3, np.uint8),
    'bgr8': (3, np.uint8),
    'rgba8': (4, np.uint8),
    'bgra8': (4, np.uint8),
}
_LEVEL = {
    'ok': DiagnosticStatus.OK,
    'rejected': DiagnosticStatus.WARN,
    'not_found': DiagnosticStatus.WARN,
    'ambiguous': DiagnosticStatus.WARN,
    'skipped': DiagnosticStatus.WARN,
    'error': DiagnosticStatus.ERROR,
}


SetupError = CommonSetupError  # the node cannot start (the message names the parameter)
LATENCY_WINDOW = 300  # frames in the latency statistics


def default_scene_path() -> str:
    """The default scene, wherever the cell's config is (checkout, pip or colcon install)."""
    return find_config('scenes/default.yaml')


def scene_defaults(path: str) -> dict:
    """insertion_point, insertion_direction, needle_diameter from a scene YAML (only
    those keys are read; the scene loader of sim_phantom validates the rest)."""
    try:
        d = yaml.safe_load(pathlib.Path(path).read_text())
        ins = d['insertion']
        out = {
            'insertion_point': [float(v) for v in ins['point']],
            'insertion_direction': [float(v) for v in ins['direction']],
        }
        needle = d.get('needle') or {}
        if 'd_out' in needle:
            out['needle_diameter'] = float(needle['d_out'])
        return out
    except (OSError, yaml.YAMLError, KeyError, TypeError, ValueError) as e:
        raise SetupError(f'parameter scene = {path!r}: cannot read the insertion from it: {e}') from None


def image_to_frame(msg: RawImage) -> Frame:
    """Serialized Image (``RawImage``, from the raw subscription) -> core Frame (a
    zero-copy array view of the pixels; ``error`` if unusable)."""
    stamp = msg.stamp[0] + msg.stamp[1] * 1e-9
    enc = msg.encoding
    if enc not in _BYTES:
        return Frame(None, enc, stamp)  # the core names the unsupported encoding
    ch, dtype = _BYTES[enc]
    item = np.dtype(dtype).itemsize
    h, w, step = int(msg.height), int(msg.width), int(msg.step)
    if h == 0 or w == 0:
        return Frame(None, enc, stamp, error=f'empty image ({w}x{h})')
    if step < w * ch * item or len(msg.data) < step * h:
        return Frame(
            None,
            enc,
            stamp,
            error=f'{enc} {w}x{h}: {len(msg.data)} bytes with step '
            f'{step}, need step >= {w * ch * item} and {step * h} bytes',
        )
    buf = np.frombuffer(msg.data, np.uint8, count=step * h).reshape(h, step)
    buf = buf[:, : w * ch * item]
    if item == 2:
        arr = buf.copy().view('>u2' if msg.is_bigendian else '<u2').astype(np.uint16)
    else:
        arr = buf
    arr = arr.reshape(h, w, ch) if ch > 1 else arr.reshape(h, w)
    return Frame(arr, enc, stamp)


class StereoTrackerNode(Node):
    def __init__(self, **kwargs):
        super().__init__(NODE_NAME, **kwargs)
        cfg = self._load_parameters()
        refuse_unknown_parameters(self)
        self.tracker = StereoTracker(cfg)
        self.frame_id = self.get_parameter('world_frame').value
        self.queue = deque()
        self.queue_size = int(self.get_parameter('queue_size').value)
        self.drain_newest = self.get_parameter('drain').value == 'newest'
        self.max_future = float(self.get_parameter('max_future').value)
        self.queue_max = 0  # largest queue depth seen
        self.latencies = deque(maxlen=LATENCY_WINDOW)  # s, image stamp -> tip published
        self.arrivals = deque(maxlen=LATENCY_WINDOW)  # s, image stamp -> image callback
        self.pair_arrivals = deque(maxlen=LATENCY_WINDOW)  # s, stamp -> the pair's second image
        self.waits = deque(maxlen=LATENCY_WINDOW)  # s, pair complete -> its processing
        self.predetections = deque(maxlen=LATENCY_WINDOW)  # s, one view detected early
        self.processing = deque(maxlen=LATENCY_WINDOW)  # s, one pair through the core
        self.processed = deque(maxlen=LATENCY_WINDOW)  # s, image stamp -> core done
        self.tip_out = deque(maxlen=LATENCY_WINDOW)  # s, image stamp -> tip published
        self.tip_publish = deque(maxlen=LATENCY_WINDOW)  # s, the tip's publish call
        self._orientation_frame = (None, None)  # (insertion direction, orientation_frame)
        self.future_skipped = 0
        self._stamps = {}  # float stamp -> header stamp of recent left frames
        self._info_keys = {s: None for s in SIDES}
        # one logger per camera: rclpy throttles per logger and call site, and the left
        # camera's lines must not silence the right one's
        self._info_log = {s: self.get_logger().get_child(f'{s}_camera') for s in SIDES}
        self.stats = NodeStats(self)
        self.stats.extra = self._stats_extra
        reliable1 = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE)
        self.pub_shape = self.stats.publisher(PoseArray, '/needle/tracked/shape', reliable1)
        self.pub_tip = self.stats.publisher(PoseStamped, '/needle/tracked/tip', reliable1)
        self.pub_diag = self.stats.publisher(DiagnosticArray, '/diagnostics', 10)
        images = QoSProfile(
            depth=int(self.get_parameter('image_depth').value),
            history=HistoryPolicy.KEEP_LAST,
            reliability=ReliabilityPolicy.BEST_EFFORT,
            durability=DurabilityPolicy.VOLATILE,
        )
        for side in SIDES:
            self.create_subscription(
                Image,
                f'/stereo/{side}/image_raw',
                guarded(self, f'{side} image', lambda m, s=side: self._on_image(s, m), self._on_error),
                images,
                raw=True,
            )
            self.create_subscription(
                CameraInfo,
                f'/stereo/{side}/camera_info',
                guarded(self, f'{side} camera_info', lambda m, s=side: self._on_info(s, m), self._on_error),
                qos_profile_sensor_data,
            )
        self._work = Deferred(self, guarded(self, 'processing', self._drain, self._on_error))
        self._last_key = None
        self.create_timer(
            float(self.get_parameter('diagnostics_period').value),
            guarded(self, 'diagnostics', lambda: self._publish_diagnostics(force=True)),
        )
        self.create_service(Trigger, '~/reset', self._on_reset)
        self.add_on_set_parameters_callback(self._on_set_parameters)
        c = self.tracker.config
        t_warm = warm_kernels()  # loaded now, not on the first frames
        self.get_logger().info(
            f'tracking the needle from {np.round(c.insertion_point, 4).tolist()} along '
            f'{np.round(c.insertion_direction, 4).tolist()} (world frame {self.frame_id!r}); '
            f'kernels loaded in {t_warm:.2f} s; '
            'waiting for /stereo/{left,right}/image_raw and camera_info'
        )
        # the first diagnostic once it spins: on the graph, it is running (a signal then
        # stops it cleanly, where one during the construction ends its start)
        Deferred(self, lambda: self._publish_diagnostics(force=True)).trigger()

    # ------------------------------------------------------------------ parameters

    def _load_parameters(self) -> TrackerConfig:
        scene = declare(
            self, 'scene', default_scene_path(), 'scene YAML giving the default insertion and needle diameter'
        )
        dflt = TrackerConfig()
        sd = scene_defaults(checked_file('scene', scene)) if scene else {}
        values = {}
        values['insertion_point'] = declare(
            self,
            'insertion_point',
            [float(v) for v in sd.get('insertion_point', dflt.insertion_point)],
            'insertion point on the phantom surface, world frame (m) [3 values]',
        )
        values['insertion_direction'] = declare(
            self,
            'insertion_direction',
            [float(v) for v in sd.get('insertion_direction', dflt.insertion_direction)],
            'insertion direction into the tissue, world frame (normalised) [3 values]',
        )
        for name, (kind, lo, hi, text) in PARAMETERS.items():
            default = sd.get(name, getattr(dflt, name))
            # reconfigurable at run time (``_on_set_parameters``)
            values[name] = declare(
                self, name, int(default) if kind == 'int' else float(default), text, (lo, hi), read_only=False
            )
        frame = declare(self, 'world_frame', 'world', 'frame of the published shape and tip')
        if not frame:
            raise SetupError('parameter world_frame: empty; allowed a non-empty frame name')
        declare(self, 'queue_size', 2, 'stereo pairs waiting for processing (drop-oldest)', (1, 100))
        declare(
            self,
            'image_depth',
            1,
            'images kept per camera while waiting for a callback (newest first)',
            (1, 100),
        )
        declare(
            self,
            'drain',
            'newest',
            'which waiting pairs are processed: newest (older ones dropped) or all (oldest first)',
            choices=DRAINS,
        )
        declare(
            self,
            'max_future',
            0.5,
            'images stamped further ahead of the node clock are skipped (s)',
            (1e-3, 1e6),
        )
        declare(self, 'diagnostics_period', 1.0, 'period of the /diagnostics status (s)', (0.05, 60.0))
        try:
            return TrackerConfig(
                **{
                    k: (tuple(v) if isinstance(v, (list, tuple)) or hasattr(v, 'tolist') else v)
                    for k, v in values.items()
                }
            )
        except ConfigError as e:
            raise SetupError(f'parameter {e}') from None

    def _on_set_parameters(self, params) -> SetParametersResult:
        changes = {}
        for p in params:
            if p.name in PARAMETERS:
                changes[p.name] = p.value
        if not changes:
            return SetParametersResult(successful=True)
        try:
            replace(self.tracker.config, **changes)
        except (ConfigError, TypeError) as e:
            return SetParametersResult(successful=False, reason=str(e))
        self.tracker.reconfigure(**changes)
        self.get_logger().info(f'reconfigured: {changes}')
        return SetParametersResult(successful=True)

    # ------------------------------------------------------------------ callbacks

    def _on_info(self, side: str, msg: CameraInfo) -> None:
        key = (
            msg.width,
            msg.height,
            msg.distortion_model,
            tuple(msg.d),
            tuple(msg.k),
            tuple(msg.r),
            tuple(msg.p),
        )
        if key == self._info_keys[side]:
            return
        self._info_keys[side] = key
        reason = self.tracker.set_camera_info(side, camera_info_to_dict(msg))
        log = self._info_log[side]
        if reason:
            self.stats.refused(f'{side} camera_info')
            log.warning(reason, throttle_duration_sec=LOG_THROTTLE_S)
            self._publish_diagnostics(error=reason)
        else:
            log.info(f'{side} camera: {msg.width}x{msg.height}', throttle_duration_sec=LOG_THROTTLE_S)

    def _on_error(self, what, exc) -> None:
        self._publish_diagnostics(force=True, error=f'{what}: {type(exc).__name__}: {exc}')

    def _on_reset(self, request, response):
        self.queue.clear()
        self.tracker.filter = ShapeFilter(self.tracker.config.filter())
        self.tracker.last = None
        self.latencies.clear()
        response.success, response.message = True, 'tracker reset: filter restarted, cameras kept'
        self.get_logger().info(response.message)
        return response

    def _now(self) -> float:
        return self.get_clock().now().nanoseconds * 1e-9

    def _stats_extra(self) -> dict:
        summary = ms_summary
        return {
            'counters': dict(self.tracker.counters),
            'queue_max': self.queue_max,
            'queue_size': self.queue_size,
            'future_skipped': self.future_skipped,
            'latency_ms': summary(self.latencies),  # image stamp -> tip published
            'arrival_ms': summary(self.arrivals),  # image stamp -> its callback
            'pair_arrival_ms': summary(self.pair_arrivals),  # stamp -> the pair complete
            'wait_ms': summary(self.waits),  # pair complete -> processed
            'predetect_ms': summary(self.predetections),  # first view, before its pair
            'processing_ms': summary(self.processing),  # the core, per pair
            'processed_ms': summary(self.processed),  # stamp -> the core done
            'tip_ms': summary(self.tip_out),  # stamp -> tip published
            'tip_publish_ms': summary(self.tip_publish),
        }  # the tip's publish call

    def _skip_image(self, side: str, reason: str) -> None:
        """An image refused at the edge: counted as skipped and refused, and said on
        /diagnostics (the caller has logged it)."""
        self.tracker.counters['skipped'] += 1
        self.stats.refused(f'{side} image')
        self._publish_diagnostics(error=reason)

    def _on_image(self, side: str, raw: bytes) -> None:
        now = self._now()
        try:
            msg = RawImage(raw)
        except ValueError as e:
            reason = f'{side} image: {e}: skipped'
            # one log call site per reason: rclpy throttles per call site
            self.get_logger().warning(reason, throttle_duration_sec=LOG_THROTTLE_S)
            return self._skip_image(side, reason)
        frame = image_to_frame(msg)
        if now > 0 and math.isfinite(frame.stamp):
            self.arrivals.append(now - frame.stamp)
        if now > 0 and frame.stamp > now + self.max_future:
            self.future_skipped += 1
            reason = (
                f'{side} image stamped {frame.stamp - now:.3f} s in the future (max_future '
                f'{self.max_future:g} s): skipped'
            )
            self.get_logger().warning(reason, throttle_duration_sec=LOG_THROTTLE_S)
            return self._skip_image(side, reason)
        if side == 'left':
            self._stamps[frame.stamp] = TimeMsg(sec=msg.stamp[0], nanosec=msg.stamp[1])
            if len(self._stamps) > 64:
                for k in list(self._stamps)[:32]:
                    del self._stamps[k]
        pairs = self.tracker.pair(side, frame)
        if not pairs and not self.queue:
            # the first image of a pair, the tracker idle: detect in it now, while the
            # other camera's image is still on its way (process() then uses it)
            t0 = time.perf_counter()
            if self.tracker.predetect(side, frame):
                self.predetections.append(time.perf_counter() - t0)
        for pair in pairs:
            if now > 0 and math.isfinite(frame.stamp):
                self.pair_arrivals.append(now - frame.stamp)
            self.queue.append((pair, time.perf_counter()))
            while len(self.queue) > self.queue_size:
                self.queue.popleft()
                self.tracker.counters['dropped'] += 1
                self.tracker.last_drop_reason = 'processing too slow: oldest waiting pair dropped'
            self.queue_max = max(self.queue_max, len(self.queue))
            self._work.trigger()

    def _drain(self) -> None:
        while self.queue:
            # newest (default): an older pair would be processed late (drop frames, not
            # latency); all: every pair the bounded queue kept, oldest first
            while self.drain_newest and len(self.queue) > 1:
                self.queue.popleft()
                self.tracker.counters['dropped'] += 1
                self.tracker.last_drop_reason = 'a newer pair was waiting: older pair dropped'
            (left, right), t_complete = self.queue.popleft()
            self.waits.append(time.perf_counter() - t_complete)
            res = self.tracker.process(left, right)
            self.processing.append(res.timings_ms.get('total', float('nan')) * 1e-3)
            stamp = float(max(left.stamp, right.stamp))
            now = self._now()
            if now > 0:
                self.processed.append(now - stamp)
            if res.ok:
                self._publish(res, self._stamps.get(left.stamp, None), left.stamp, stamp)
                now = self._now()
                if now > 0:
                    self.latencies.append(now - stamp)
            else:
                self.get_logger().warning(f'{res.status}: {res.reason}', throttle_duration_sec=LOG_THROTTLE_S)
            self._publish_diagnostics()

    # ------------------------------------------------------------------ output

    def _publish(self, res, stamp_msg, stamp: float, pair_stamp: float) -> None:
        if stamp_msg is None:
            from rclpy.time import Time

            stamp_msg = Time(nanoseconds=int(round(stamp * 1e9))).to_msg()
        # the tip first, its orientation alone (in floats: the shape's last to rounding):
        # the controller computes on it (latency); then the shape. Both serialized from
        # the arrays (message objects cost ~3 us a field to build and convert)
        ref = self.tracker.config.insertion_direction
        key = tuple(float(v) for v in ref)
        if self._orientation_frame[0] != key:  # once per insertion direction
            self._orientation_frame = (key, orientation_frame(ref))
        q_tip = tip_orientation(res.tangents[-1], self._orientation_frame[1])
        raw = pose_stamped_cdr(stamp_msg, self.frame_id, res.points[-1], q_tip)
        t0 = time.perf_counter()
        self.pub_tip.publish(raw)
        self.tip_publish.append(time.perf_counter() - t0)
        now = self._now()
        if now > 0:
            self.tip_out.append(now - pair_stamp)
        q = orientations(res.tangents, ref)
        self.pub_shape.publish(pose_array_cdr(stamp_msg, self.frame_id, res.points, q))

    def _publish_diagnostics(self, force: bool = False, error: str = '') -> None:
        tr = self.tracker
        last = tr.last
        if error:
            status, reason, level = 'skipped', error, DiagnosticStatus.WARN
        elif last is None:
            missing = [e for e in tr.camera_errors.values() if e]
            status = 'waiting'
            reason = 'no stereo pair yet' + (f' ({"; ".join(missing)})' if missing else '')
            level = DiagnosticStatus.WARN
        if not error and last is not None:
            status, reason = last.status, last.reason
            level = _LEVEL.get(status, DiagnosticStatus.WARN)
        key = (status, reason)
        if not force and key == self._last_key:
            return
        self._last_key = key
        st = DiagnosticStatus(
            level=level,
            name=NODE_NAME,
            message=f'{status}: {reason}' if reason else status,
            hardware_id='stereo_cameras',
        )
        vals = [('status', status), ('reason', reason)]
        vals += [(k, str(v)) for k, v in tr.counters.items()]
        vals.append(('last_drop_reason', tr.last_drop_reason))
        c = tr.filter.curve
        if c is not None:
            vals.append(('tip_m', ' '.join(f'{v:.5f}' for v in c.tip)))
            vals.append(('visible_length_mm', f'{c.length * 1e3:.2f}'))
        if last is not None and 'total' in last.timings_ms:
            vals.append(('processing_ms', f'{last.timings_ms["total"]:.2f}'))
        if self.latencies:
            lat = np.asarray(self.latencies)
            vals.append(('latency_ms', f'{lat[-1] * 1e3:.1f}'))
            vals.append(('latency_p95_ms', f'{np.percentile(lat, 95) * 1e3:.1f}'))
        vals += [
            ('queue_max', str(self.queue_max)),
            ('queue_size', str(self.queue_size)),
            ('future_skipped', str(self.future_skipped)),
            ('callback_errors', str(self.stats.callback_errors)),
        ]
        st.values = [KeyValue(key=k, value=v) for k, v in vals]
        msg = DiagnosticArray()
        msg.header.stamp = self.get_clock().now().to_msg()
        msg.status = [st]
        self.pub_diag.publish(msg)


def main(args=None) -> None:
    run_node(StereoTrackerNode, NODE_NAME, args)


if __name__ == '__main__':
    main()
