"""ROS 2 node ``model_update``: the cell's needle model kept in step with tracking.

In: ``/needle/tracked/shape`` (geometry_msgs/PoseArray, entry to tip),
``/needle/tracked/tip`` (PoseStamped), ``/viper/needle_base_pose`` (PoseStamped),
``/needle/target`` (PointStamped, latched; markers only).
Out, on every tracked frame (paired tip + shape, the base pose at hand):
``/needle/model/springs`` (PoseArray, latched: rest points in insertion order, spring i
at depth (i + 0.5) * spacing along the cut path, orientation = the spring plane's
normal), ``/needle/model/stiffness`` (std_msgs/Float64, K_T in N/m^2, latched),
``/needle/model/entry`` (geometry_msgs/PointStamped, latched: where the needle entered
the tissue, the rigid needle's crossing of the surface at contact; sent when it changes,
the reference of the controller's measured surface stretch),
``/needle/model/shape`` (PoseArray, base to tip, orientation = tangent),
``/needle/model/markers`` (visualization_msgs/MarkerArray for RViz: model, tracked
shape, springs, target; at most ``markers_rate``, 5 Hz: a viewer needs no more) and
``/diagnostics`` (fit residual, K_T and its standard deviation, springs, the reason of any refusal).

The core is ``needle_model.model_update.ModelUpdater``; this file only converts.

Bad input: a pose, tip or shape in another frame, with NaN or infinite
values, or a tracked frame stamped more than ``max_frame_age`` s before (or
``max_future`` s after) this node's clock is refused: the previous model is kept, the
refusal is logged (throttled) and sent on ``/diagnostics`` (at once when the reason
changes, else at most every 0.1 s). Every callback is guarded (an exception is logged
and counted, the node keeps running). Services ``~/reset`` (a new model at the start:
scripts/soak.py inserts again) and ``~/stats`` (published counts, JSON). A parameter
this node does not declare stops the start (exit code 2).
"""

from __future__ import annotations

import math

import numpy as np
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import Point, PointStamped, PoseArray, PoseStamped
from rclpy.node import Node
from std_msgs.msg import ColorRGBA, Float64
from std_srvs.srv import Trigger
from visualization_msgs.msg import Marker, MarkerArray

from .common_node import (
    ERROR,
    LATCHED,
    OK,
    RELIABLE1,
    WARN,
    NodeStats,
    declare,
    declare_needle,
    diagnostic,
    guarded,
    refuse_unknown_parameters,
    run_node,
)
from .edge import SetupError, pose_array_cdr, pose_to_matrix, stamp_to_sec, tangent_quaternions, vector3
from .model_update import ModelUpdater, UpdaterConfig
from .needle import Needle
from .warmup import warm as warm_kernels

NODE_NAME = 'model_update'
LOG_THROTTLE_S = 1.0
REFUSAL_DIAG_PERIOD_S = 0.1


def _rgba(r, g, b, a=1.0):
    return ColorRGBA(r=float(r), g=float(g), b=float(b), a=float(a))


class ModelUpdateNode(Node):
    def __init__(self, **kwargs):
        super().__init__(NODE_NAME, **kwargs)
        D = declare
        spacing = D(self, 'spacing', 2.5e-3, 'tracked-tip advance between springs (m)', (1e-4, 0.05))
        k0 = D(self, 'k_t_initial', 1e4, 'first K_T estimate (N/m^2)', (1.0, 1e9))
        sigma = D(self, 'shape_noise', 0.25e-3, 'tracking noise of shape points (m)', (1e-6, 0.01))
        min_depth = D(self, 'min_fit_depth', 15e-3, 'no K_T fit before this depth (m)', (0.0, 0.1))
        jump = D(self, 'max_jump_sigma', 5.0, 'gate on a K_T fit (std devs)', (0.5, 100.0))
        self.pair_tol = D(self, 'pair_tolerance', 0.02, 'tip and shape stamps paired within (s)', (0.0, 1.0))
        point = vector3(
            'insertion_point', D(self, 'insertion_point', [0.45, 0.0, 0.22], 'tissue entry point, world (m)')
        )
        direction = vector3(
            'insertion_direction',
            D(self, 'insertion_direction', [0.0, 0.0, -1.0], 'insertion direction into the tissue'),
        )
        if np.linalg.norm(direction) < 1e-9:
            raise SetupError(
                'parameter insertion_direction = [0, 0, 0] is invalid: allowed a non-zero vector'
            )
        needle_kw = declare_needle(self)
        self.frame_id = D(self, 'frame_id', 'world', 'frame of every pose')
        self.max_frame_age = D(
            self, 'max_frame_age', 1.0, 'tracked frames older than this are refused (s)', (1e-3, 1e6)
        )
        self.max_future = D(
            self,
            'max_future',
            0.5,
            'tracked frames stamped further ahead of the node clock are refused (s)',
            (1e-3, 1e6),
        )
        self.markers_rate = D(
            self,
            'markers_rate',
            5.0,
            'RViz markers at most this often (Hz; the model topics follow every frame)',
            (0.1, 100.0),
        )
        refuse_unknown_parameters(self)
        try:
            needle = Needle(**needle_kw)
            cfg = UpdaterConfig(
                spacing=spacing, k0=k0, sigma=sigma, min_fit_depth=min_depth, max_jump_sigma=jump
            )
        except ValueError as e:
            raise SetupError(f'parameter {e}') from None
        self.updater = ModelUpdater(needle, point, direction, cfg)
        self._updater_args = (needle, point, direction, cfg)
        self.base = None
        self.tip = None  # (stamp, p)
        self.shape = None  # (stamp, points)
        self.target = None
        self.refused = 0
        self.last = None
        self.last_frame = -math.inf  # stamp of the last tracked frame used (s)
        self.last_publish = -math.inf  # stamp of the last model publication (s)
        self.last_markers = -math.inf  # stamp of the last markers (s)
        self._last_refusal = None  # (reason, time) of the last refusal diagnostic

        self.stats = NodeStats(self)
        st = self.stats
        self.pub_springs = st.publisher(PoseArray, '/needle/model/springs', LATCHED)
        self.pub_k = st.publisher(Float64, '/needle/model/stiffness', LATCHED)
        self.pub_entry = st.publisher(PointStamped, '/needle/model/entry', LATCHED)
        self._entry_sent = None  # the entry point last published
        self.pub_shape = st.publisher(PoseArray, '/needle/model/shape', RELIABLE1)
        self.pub_markers = st.publisher(MarkerArray, '/needle/model/markers', 10)
        self.pub_diag = st.publisher(DiagnosticArray, '/diagnostics', 10)
        g = self._guard
        self.create_subscription(
            PoseArray, '/needle/tracked/shape', g('tracked shape', self._on_shape), RELIABLE1
        )
        self.create_subscription(
            PoseStamped, '/needle/tracked/tip', g('tracked tip', self._on_tip), RELIABLE1
        )
        self.create_subscription(
            PoseStamped, '/viper/needle_base_pose', g('base pose', self._on_base), RELIABLE1
        )
        self.create_subscription(PointStamped, '/needle/target', g('target', self._on_target), LATCHED)
        self.create_service(Trigger, '~/reset', self._on_reset)
        self._publish_model(self.get_clock().now().to_msg())
        # a 1 Hz heartbeat: the operator sees the node and its state even before tracking
        self.create_timer(1.0, self._heartbeat)
        # the model's compiled kernels loaded now, not on the first tracked frames
        t_warm = warm_kernels(('solve', 'fit'))
        self.get_logger().info(
            f'model update ready: springs every {spacing * 1e3:g} mm, '
            f'K_T from {k0:g} N/m^2 (kernels loaded in {t_warm:.2f} s)'
        )

    # ------------------------------------------------------------------ inputs
    def _guard(self, what, fn):
        return guarded(
            self, what, fn, lambda w, e: self._refuse(f'{w}: internal error {type(e).__name__}: {e}')
        )

    def _refuse(self, why: str, what: str = 'input'):
        self.refused += 1
        self.stats.refused(what)
        self.get_logger().warning(why, throttle_duration_sec=LOG_THROTTLE_S)
        now = self.get_clock().now()
        t = now.nanoseconds * 1e-9
        last = self._last_refusal
        if last is None or last[0] != why or t - last[1] >= REFUSAL_DIAG_PERIOD_S:
            self._last_refusal = (why, t)
            self._publish_diag(now.to_msg(), WARN, why)

    def _stamp_problem(self, what: str, stamp) -> str:
        """'' if a tracked frame's stamp is usable on this node's clock, else why not."""
        now = self.get_clock().now().nanoseconds * 1e-9
        if now <= 0.0:
            return ''
        age = now - stamp_to_sec(stamp)
        if age > self.max_frame_age:
            return f'{what} stamped {age:.3f} s ago (max_frame_age {self.max_frame_age:g} s): ignored'
        if -age > self.max_future:
            return f'{what} stamped {-age:.3f} s in the future (max_future {self.max_future:g} s): ignored'
        return ''

    def _heartbeat(self):
        now = self.get_clock().now()
        if stamp_to_sec(now.to_msg()) - self.last_publish > 0.9:
            waiting = 'waiting for tracking' if self.updater.model.n_springs == 0 else 'tracking stale'
            self._publish_diag(now.to_msg(), OK if self.updater.model.n_springs == 0 else WARN, waiting)

    def _on_reset(self, request, response):
        self.updater = ModelUpdater(*self._updater_args)
        self._entry_sent = None
        self.tip = self.shape = None
        self.last = None
        self.last_frame = self.last_publish = -math.inf
        self._publish_model(self.get_clock().now().to_msg())
        response.success, response.message = True, 'model reset: no springs, K_T initial'
        self.get_logger().info(response.message)
        return response

    def _on_base(self, msg: PoseStamped):
        if msg.header.frame_id != self.frame_id:
            return self._refuse(
                f'base pose frame {msg.header.frame_id!r}, expected {self.frame_id!r}: ignored', 'base pose'
            )
        try:
            self.base = pose_to_matrix(msg.pose)
        except ValueError as e:
            return self._refuse(f'base pose ignored: {e}', 'base pose')
        # without tracked frames (the tip not in view yet) the model follows odometry
        # while the needle is in the air, and its state is published at <= 30 Hz so the
        # controller has a fresh model to approach with
        now = stamp_to_sec(msg.header.stamp)
        if now - self.last_frame > 0.2 and now - self.last_publish >= 1.0 / 30.0:
            self.updater.update_odometry(*self.base)
            self._publish_model(msg.header.stamp)

    def _on_target(self, msg: PointStamped):
        t = np.array([msg.point.x, msg.point.y, msg.point.z])
        if msg.header.frame_id != self.frame_id:
            return self._refuse(f'target frame {msg.header.frame_id!r}: ignored', 'target')
        if not np.all(np.isfinite(t)):
            return self._refuse('target not finite: ignored', 'target')
        self.target = t

    def _on_tip(self, msg: PoseStamped):
        if msg.header.frame_id != self.frame_id:
            return self._refuse(f'tracked tip frame {msg.header.frame_id!r}: ignored', 'tracked tip')
        p = msg.pose.position
        tip = np.array([p.x, p.y, p.z])
        if not np.all(np.isfinite(tip)):
            return self._refuse('tracked tip not finite: ignored', 'tracked tip')
        why = self._stamp_problem('tracked tip', msg.header.stamp)
        if why:
            return self._refuse(why, 'tracked tip')
        self.tip = (stamp_to_sec(msg.header.stamp), tip, msg.header.stamp)
        self._try_frame()

    def _on_shape(self, msg: PoseArray):
        if msg.header.frame_id != self.frame_id:
            return self._refuse(f'tracked shape frame {msg.header.frame_id!r}: ignored', 'tracked shape')
        why = self._stamp_problem('tracked shape', msg.header.stamp)
        if why:
            return self._refuse(why, 'tracked shape')
        pts = np.array([[q.position.x, q.position.y, q.position.z] for q in msg.poses]).reshape(-1, 3)
        if not np.all(np.isfinite(pts)) or len(pts) < 2:
            # the tip still updates the springs; the core refuses such a shape for the K_T
            # fit (K_T kept): say so here, at the edge
            self._refuse(
                f'tracked shape of {len(pts)} pose(s)'
                f'{"" if np.all(np.isfinite(pts)) else " with NaN or infinite points"}: '
                'not used for the K_T fit',
                'tracked shape',
            )
        self.shape = (stamp_to_sec(msg.header.stamp), pts)
        self._try_frame()

    # ------------------------------------------------------------------ processing
    def _try_frame(self):
        if self.tip is None or self.shape is None:
            return
        t_tip, tip, stamp = self.tip
        t_shape, pts = self.shape
        if abs(t_tip - t_shape) > self.pair_tol:
            return  # wait for the matching half
        self.tip = self.shape = None
        if self.base is None:
            return self._refuse('no base pose yet: frame skipped')
        res = self.updater.update(self.base[0], self.base[1], tip, pts)
        self.last = res
        self.last_frame = t_tip
        if not res.ok:
            self.refused += 1
            self.get_logger().warning(res.reason, throttle_duration_sec=LOG_THROTTLE_S)
        self._publish_model(stamp, res)

    def _publish_model(self, stamp, res=None):
        self.last_publish = stamp_to_sec(stamp)
        m = self.updater.model
        e = m.entry_point
        if e is not None and (self._entry_sent is None or not np.array_equal(e, self._entry_sent)):
            # before the springs that first show the needle in the tissue
            self._entry_sent = np.array(e, float)
            msg = PointStamped()
            msg.header.stamp, msg.header.frame_id = stamp, self.frame_id
            msg.point = Point(x=float(e[0]), y=float(e[1]), z=float(e[2]))
            self.pub_entry.publish(msg)
        # serialized from the arrays (a PoseArray of Pose objects costs ~3 us a field)
        self.pub_springs.publish(pose_array_cdr(stamp, self.frame_id, m.rest, tangent_quaternions(m.normals)))
        self.pub_k.publish(Float64(data=float(self.updater.k_t)))
        L = m.needle.length
        s = np.linspace(0.0, L, 64)
        pts = m.point_at(s)
        tg = np.gradient(pts, axis=0)
        self.pub_shape.publish(pose_array_cdr(stamp, self.frame_id, pts, tangent_quaternions(tg)))
        t = stamp_to_sec(stamp)
        if not t - self.last_markers < 1.0 / self.markers_rate:
            self.last_markers = t
            self._publish_markers(stamp, pts)
        if res is not None:
            level = OK if res.ok and not res.reason else (WARN if res.ok else ERROR)
            self._publish_diag(stamp, level, res.reason or 'tracking', res)

    def _publish_markers(self, stamp, model_pts):
        arr = MarkerArray()

        def line(mid, ns, pts, color, width=0.0007, kind=Marker.LINE_STRIP):
            mk = Marker()
            mk.header.stamp = stamp
            mk.header.frame_id = self.frame_id
            mk.ns, mk.id, mk.type, mk.action = ns, mid, kind, Marker.ADD
            mk.scale.x = mk.scale.y = mk.scale.z = width
            mk.pose.orientation.w = 1.0
            mk.color = color
            mk.points = [Point(x=float(p[0]), y=float(p[1]), z=float(p[2])) for p in pts]
            return mk

        arr.markers.append(line(0, 'model', model_pts, _rgba(0.1, 0.4, 1.0)))
        if self.updater.model.n_springs:
            arr.markers.append(
                line(1, 'springs', self.updater.model.rest, _rgba(1.0, 0.6, 0.0), 0.001, Marker.SPHERE_LIST)
            )
        if self.target is not None:
            arr.markers.append(
                line(2, 'target', [self.target], _rgba(1.0, 0.0, 0.0), 0.002, Marker.SPHERE_LIST)
            )
        self.pub_markers.publish(arr)

    def _publish_diag(self, stamp, level, message, res=None):
        u = self.updater
        values = {
            'k_t': f'{u.k_t:.1f}',
            'k_t_std': f'{u.k_std:.1f}',
            'springs': u.model.n_springs,
            'depth_mm': f'{u.model.inserted * 1e3:.2f}',
            'fits_tried': u.fits_tried,
            'fits_rejected': u.fits_rejected,
            'frames_refused': self.refused,
            'callback_errors': self.stats.callback_errors,
        }
        if res is not None and res.fit is not None:
            values['fit_residual_mm'] = f'{res.fit.residual_rms * 1e3:.3f}'
            values['fit_k_t'] = f'{res.fit.k_t:.1f}'
        self.pub_diag.publish(diagnostic(NODE_NAME, level, message, values, stamp))


def main(args=None) -> None:
    run_node(ModelUpdateNode, NODE_NAME, args)


if __name__ == '__main__':
    main()
