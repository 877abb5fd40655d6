"""ROS 2 node ``needle_controller``: model state + tracked tip + target in, base twist out.

In:
``/needle/model/springs`` (geometry_msgs/PoseArray, latched: rest points in insertion
order, spring i at depth (i + 0.5) * ``spacing``, orientation z = spring plane normal),
``/needle/model/stiffness`` (std_msgs/Float64, K_T, latched),
``/needle/model/entry`` (PointStamped, latched: where the needle entered the tissue, the
measured surface stretch's reference; until one arrives, the first rest point less its
depth),
``/needle/tracked/tip`` (PoseStamped; only its z axis is used for the orientation),
``/needle/tracked/shape`` (PoseArray, entry to tip: its first point, the tracked needle's
crossing of the entry plane, is the measured surface stretch the law's bound also acts on;
used while no older than ``timeout`` from the tip's stamp, else the model's estimate alone),
``/needle/target`` (PointStamped, latched), ``/viper/needle_base_pose`` (PoseStamped),
``/joint_states`` (JointState: the roll joint's angle for the wrist guard, which keeps
duty-cycle turns within its range, ``wrist_guard``/``wrist_joint``/``wrist_min_deg``/
``wrist_max_deg``; see ``control.wrist_guard``).
Out, on each tracked tip (``trigger: tip``, the default) and at least at ``rate``:
``/viper/cmd_twist`` (TwistStamped, frame ``base_frame``, reliable
depth 1; a zero twist whenever the controller holds or is done) and ``/diagnostics``
(status ``needle_controller``: phase, sigma, theta_d, d_m, lateral error, reason; at
``diagnostics_rate`` and at once on a change of phase or reason).

Every period the model is rebuilt from the latest springs, K_T and base pose
(``needle_controller.state``) and ``HybridController.step`` runs on it. A period runs
when a tracked tip arrives (the twist follows its image by the tracker's and this node's
processing only), and from a ``rate`` timer whenever no period ran
for 1.5 periods (before tracking, in the approach, in a camera blackout: the
watchdog that holds on stale inputs); ``trigger: timer`` runs on the timer only. The
latency image stamp -> twist published of the tip-triggered periods (the last 300) is
in ``~/stats`` (``latency_ms``) and ``/diagnostics`` (``latency_ms``). A tracked tip,
base pose or springs message older than ``timeout`` (by its stamp, on this node's
clock), or none yet, gives a zero twist and the reason. In the tissue (the model has
springs) a missing, stale or refused tracked tip is ``HybridController.no_tip``: a hold,
and after ``tracking_timeout`` without a tip the run ends: ``done`` true, reason
``tracking lost: ...``, zero twist (start_cell ends the run on it). The insertion starts
with the controller's ``pre_insert`` phase (straight, up to ``pre_insert`` deep) as in
every caller of the controller. Service ``~/reset``
(std_srvs/Trigger) clears a finished run; a new target (moved > 1 um) does too.

Parameters: the ``ControllerConfig`` fields (same names, ranges in the descriptors;
``strategy`` changeable at run time, refused with a reason while inserting), ``rate``,
``timeout``, ``diagnostics_rate``, ``spacing``, ``max_axis_mismatch_deg``, the needle
geometry (as ``model_update``), ``frame_id``, ``base_frame``, ``model_max_iter`` and
``model_tol`` (the rebuilt model's fixed-point iteration: a solve that does not converge
holds the robot with the reason). A bad value, or a parameter this node does not
declare, stops the start with a message naming it (exit code 2).

Fail-safe: every input callback converts and checks at the edge (frame, NaN/inf,
coordinates beyond 1 km, K_T outside (0, 1e10]: the checks of ``needle_model.inputs``)
and refuses junk with a throttled log and a diagnostic whose message names the topic
(``input /needle/model/stiffness refused: K_T = 0.0: allowed 0 < K_T <= 1e+10 N/m^2
...``; value ``refused_input``), the last good value kept; stale, future-stamped,
refused or missing inputs, a model that cannot be rebuilt or solved
(``ConvergenceError``), a near-singular Jacobian (``cond_max``, ``min_axial_gain``) or
a twist over the limits give a zero twist whose reason is in ``/diagnostics``
(``reason``, ``phase`` hold; a hold on an input names its topic: ``tracked tip stale:
the last on /needle/tracked/tip is 0.412 s old``). An exception anywhere in a callback is
caught: the period publishes a zero twist with the reason ``internal error``. On the
way out (SIGINT/SIGTERM) a last zero twist is published. Services ``~/reset`` (also
forgets the inputs of the previous run) and ``~/stats`` (published counts, JSON).
"""

from __future__ import annotations

import json
import math
import os
import pathlib
import re
import time
from collections import deque

import numpy as np
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import PointStamped, PoseArray, PoseStamped, TwistStamped
from rcl_interfaces.msg import SetParametersResult
from rclpy.node import Node
from sensor_msgs.msg import JointState
from std_msgs.msg import Float64
from std_srvs.srv import Trigger

from needle_model.common_node import (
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
    sec_to_stamp,
)
from needle_model.edge import (
    DurationHistogram,
    SetupError,
    ms_summary,
    pose_to_matrix,
    quaternion_z_axes,
    stamp_to_sec,
)
from needle_model.errors import NeedleModelError
from needle_model.inputs import frame_problem, point_problem, stiffness_problem
from needle_model.needle import Needle
from needle_model.warmup import warm as warm_kernels

from .control import (
    RANGES,
    STRATEGIES,
    ConfigError,
    ControllerConfig,
    ControlOutput,
    HybridController,
    wrist_guard,
)
from .state import ModelBuilder, ModelStateError, tip_frame
from .warmup import warm as warm_law

NODE_NAME = 'needle_controller'
TRIGGERS = ('tip', 'timer')
LOG_THROTTLE_S = 1.0
_NUMBER = re.compile(r'[-+]?\d+(\.\d*)?(e[-+]?\d+)?')
REFUSAL_DIAG_PERIOD_S = 0.1
#: a file the node writes at shutdown: [wall time s, image-to-twist latency s] of every
#: tip-triggered period of the run, as JSON (for benchmarks; unset: nothing kept)
LATENCY_LOG_ENV = 'NEEDLE_LATENCY_LOG'

DESCRIPTIONS = {
    'speed': '|v_t^d| of eq. 25 (m/s)',
    'insertion_speed': 'insertion speed of the duty-cycling insertion phase and of none (m/s)',
    'rotation_speed': 'roll speed of the duty-cycling rotation phase (rad/s)',
    'omega_z_max': 'omega_z,max of the sliding mode, eq. 15 (rad/s)',
    'lambda_dm': 'gain lambda of the tissue-deformation task (1/s)',
    'l_dc': 'insertion length L_DC of a duty cycle (m)',
    'k_nat': 'natural curvature K_nat (1/m); 0 = from the model',
    'cut_offset': 'cut offset in the K_nat formula when the model has none (m)',
    'dc_exit_factor': 'a cycle is abandoned above this times theta_DC',
    'rank_tol': 'relative truncation of the pseudo-inverses',
    'damp_threshold_v': 'damping threshold on the tip-velocity task singular values',
    'damping_v': 'largest damping of the tip-velocity task',
    'damp_threshold_dm': 'damping threshold of the d_m task',
    'damping_dm': 'largest damping of the d_m task',
    'cond_max': 'Jacobian condition number above which the robot is held',
    'min_axial_gain': 'tJb[2, 2] below which the robot is held',
    'length_scale': 'length scale of the pseudo-inverse metric (m)',
    'max_linear': 'a twist faster than this is refused (m/s)',
    'max_angular': 'a twist turning faster than this is refused (rad/s)',
    'max_depth': 'stop at this insertion depth (m)',
    'pre_insert': 'straight insertion up to this model depth before steering, the paper protocol (m)',
    'tracking_timeout': 'in the tissue without a tracked tip this long: the run ends, robot halted (s)',
    'max_track_gap': 'a tracked tip this far along the needle from the model tip is not used; 0 = off (m)',
    'max_surface_stretch': 'bound on the surface stretch (model or tracked), a law constraint; 0 = off (m)',
    'max_d_m': 'bound on the model d_m (eq. 16), a constraint of the law; 0 = off (m)',
    'max_lateral_speed': 'bound on the base speed across its axis, a constraint of the law; 0 = off (m/s)',
    'max_swing': 'the tip axis may swing from the target this far past its first-step distance; 0 = off (m)',
    'max_tilt': 'the base axis may tilt this much from its axis at the first step; 0 = off (rad)',
    'min_progress': 'the tip advances at least this fraction of speed along its axis when bounds bind',
    'safety_gain': 'barrier rate of the stretch bounds: d(stretch)/dt <= gain (bound - stretch) (1/s)',
    'safety_timeout': 'this long with no admissible motion: the run ends, safety bound (s)',
}


class ControllerNode(Node):
    """The controller node; raises SetupError from the constructor on bad parameters."""

    def __init__(self, **kwargs):
        super().__init__(NODE_NAME, **kwargs)
        D = declare
        defaults = ControllerConfig()
        strategy = D(
            self,
            'strategy',
            defaults.strategy,
            f'{" | ".join(STRATEGIES)}; changeable at run time when not inserting',
            read_only=False,
        )
        values = {'strategy': strategy}
        for name, (lo, hi, _, _) in RANGES.items():
            values[name] = D(self, name, float(getattr(defaults, name)), DESCRIPTIONS[name], (lo, hi))
        try:
            cfg = ControllerConfig(**values)
        except ConfigError as e:
            raise SetupError(f'parameter {e}') from None
        self.rate = D(self, 'rate', 30.0, 'control rate (Hz): the timer, and the step dt', (1.0, 200.0))
        self.trigger = D(
            self,
            'trigger',
            'tip',
            'tip: a period on each tracked tip (the timer as watchdog); timer: periods on the timer only',
            choices=TRIGGERS,
        )
        guard = D(
            self,
            'wrist_guard',
            True,
            "keep duty-cycle turns within the roll joint's range (its angle from /joint_states)",
        )
        self.wrist_joint = D(self, 'wrist_joint', 'joint_6', 'the joint that rolls the needle')
        wmin = D(self, 'wrist_min_deg', -360.0, 'roll joint lower limit (deg)', (-3600.0, 0.0))
        wmax = D(self, 'wrist_max_deg', 360.0, 'roll joint upper limit (deg)', (0.0, 3600.0))
        self.timeout = D(
            self, 'timeout', 0.3, 'tip, base pose or springs older than this: zero twist (s)', (0.01, 10.0)
        )
        self.diag_rate = D(self, 'diagnostics_rate', 5.0, 'diagnostics rate (Hz)', (0.1, 100.0))
        spacing = D(self, 'spacing', 2.5e-3, 'spring spacing of the published model (m)', (1e-4, 0.05))
        self.max_mismatch = math.radians(
            D(
                self,
                'max_axis_mismatch_deg',
                30.0,
                'tracked tip axis against the model tip axis: hold beyond (deg)',
                (0.1, 180.0),
            )
        )
        needle_kw = declare_needle(self)
        self.frame_id = D(self, 'frame_id', 'world', 'frame of the inputs')
        self.base_frame = D(self, 'base_frame', 'needle_base', 'frame of the published twist')
        max_iter = D(
            self,
            'model_max_iter',
            60,
            'fixed-point iterations of the rebuilt model before it counts as not converged',
            (1, 1000),
        )
        tol = D(
            self,
            'model_tol',
            1e-6,
            'convergence tolerance of the rebuilt model (rad, length/spacing)',
            (1e-14, 1e-2),
        )
        refuse_unknown_parameters(self)
        try:
            needle = Needle(**needle_kw)
            self.builder = ModelBuilder(needle, spacing, tol=tol, max_iter=max_iter)
        except (ValueError, ModelStateError) as e:
            raise SetupError(f'parameter {e}') from None
        self.ctrl = HybridController(cfg)
        self.q_wrist = None  # the roll joint's angle (rad), from /joint_states
        self.wrist_range = (math.radians(wmin), math.radians(wmax))
        if guard:
            # without it a duty cycle's full turn can end past J6's +-360 deg: the arm
            # stops on the limit and the rotation phase never ends (seen in make cell)
            wrist_guard(self.ctrl, lambda: self.q_wrist, math.radians(wmin), math.radians(wmax))

        self.springs = None  # (rest (N, 3), normals (N, 3), stamp s)
        self.k_t = None
        self.tip = None  # (p, axis, stamp s)
        self.crossing = None  # (tracked surface crossing (3,), stamp s)
        # the model update's entry point (3,) (kept over a reset: it is the model's, and a
        # new insertion's comes before its springs)
        self.entry = None
        self.base = None  # (p, R, stamp s)
        self.target = None
        self.last_out: ControlOutput | None = None
        self.last_key = None
        self.next_diag = -math.inf
        self.step_ms = float('nan')
        self.n_springs = 0
        self.refusals = 0
        self._last_refusal = None  # (reason, time) of the last refusal diagnostic
        self._refused_topic = ''  # the topic of the last refusal
        # inputs whose last message was refused but kept, to hold on: {what: reason}
        # (a tip or springs with NaN is no tip or model: holding beats moving on the old)
        self._unusable: dict[str, str] = {}
        self._error = ''  # the last callback exception, for the next period
        self.last_period = -math.inf  # monotonic time of the last period
        self.last_period_now = None  # node-clock time of the last period (s)
        self._stale_what = ''  # the input _stale named ('' if none)
        self.latencies = deque(maxlen=300)  # image stamp -> twist, tip-triggered periods (s)
        self.tip_arrivals = deque(maxlen=300)  # image stamp -> tracked tip callback (s)
        self.steps = deque(maxlen=300)  # the tip-triggered periods' computation (s)
        self.steps_cpu = deque(maxlen=300)  # the same in this thread's CPU time (s): less
        # than the wall time by what the period waited for a core
        self.status_times = deque(maxlen=300)  # their log line and diagnostics, after the twist (s)
        self.latency_run = DurationHistogram()  # the same over the whole run
        # (wall time, latency) of every tip-triggered period, written at shutdown to the
        # file named by $NEEDLE_LATENCY_LOG (bench_graph: the latency against the stalls)
        self.latency_log = os.environ.get(LATENCY_LOG_ENV, '')
        self.latency_series = deque(maxlen=200_000) if self.latency_log else None
        self.periods = {'tip': 0, 'timer': 0}

        self.stats = NodeStats(self)
        self.stats.extra = lambda: {
            'trigger': self.trigger,
            'periods': dict(self.periods),
            'latency_ms': ms_summary(self.latencies),
            'latency_ms_run': self.latency_run.summary(),
            'tip_arrival_ms': ms_summary(self.tip_arrivals),
            'step_ms': round(self.step_ms, 3),
            'steps_ms': ms_summary(self.steps),
            'steps_cpu_ms': ms_summary(self.steps_cpu),
            'status_ms': ms_summary(self.status_times),
        }
        self.pub_twist = self.stats.publisher(TwistStamped, '/viper/cmd_twist', RELIABLE1)
        self.pub_diag = self.stats.publisher(DiagnosticArray, '/diagnostics', 10)
        g = self._guard
        subs = {
            'springs': self.create_subscription(
                PoseArray, '/needle/model/springs', g('springs', self._on_springs), LATCHED
            ),
            'stiffness': self.create_subscription(
                Float64, '/needle/model/stiffness', g('stiffness', self._on_stiffness), LATCHED
            ),
            'entry': self.create_subscription(
                PointStamped, '/needle/model/entry', g('entry', self._on_entry), LATCHED
            ),
            'tracked tip': self.create_subscription(
                PoseStamped, '/needle/tracked/tip', g('tracked tip', self._on_tip), RELIABLE1
            ),
            'tracked shape': self.create_subscription(
                PoseArray, '/needle/tracked/shape', g('tracked shape', self._on_shape), RELIABLE1
            ),
            'target': self.create_subscription(
                PointStamped, '/needle/target', g('target', self._on_target), LATCHED
            ),
            'base pose': self.create_subscription(
                PoseStamped, '/viper/needle_base_pose', g('base pose', self._on_base), RELIABLE1
            ),
            # J6 now: the newest only (a catch-up burst is 25)
            'joint states': self.create_subscription(
                JointState, '/joint_states', g('joint states', self._on_joints), RELIABLE1
            ),
        }
        # each input's topic as resolved (remappings included), for the diagnostics
        self.topics = {what: sub.topic_name for what, sub in subs.items()}
        self.create_service(Trigger, '~/reset', self._on_reset)
        self.add_on_set_parameters_callback(self._on_set_parameters)
        self._run_period = guarded(self, 'control period', self._period, self._on_period_error)
        self.create_timer(1.0 / self.rate, self._on_timer)
        # the model's compiled kernels loaded now, not on the first tracked frames
        t_warm = warm_kernels(('solve', 'jacobian')) + warm_law()
        self.get_logger().info(
            f'controller ready: strategy {cfg.strategy}, {self.rate:g} Hz, '
            f'timeout {self.timeout:g} s, springs every {spacing * 1e3:g} mm '
            f'(kernels loaded in {t_warm:.2f} s)'
        )

    # ------------------------------------------------------------------ parameters
    def _on_set_parameters(self, params) -> SetParametersResult:
        for p in params:
            if p.name != 'strategy':
                continue
            if p.type_ != p.Type.STRING or p.value not in STRATEGIES:
                return SetParametersResult(
                    successful=False, reason=f'strategy = {p.value!r}: allowed one of {", ".join(STRATEGIES)}'
                )
            why = self.ctrl.set_strategy(p.value)
            if why:
                self.get_logger().warning(why)
                return SetParametersResult(successful=False, reason=why)
            self.get_logger().info(f'strategy now {p.value}')
        return SetParametersResult(successful=True)

    # ------------------------------------------------------------------ inputs (convert only)
    def _now(self) -> float:
        return self.get_clock().now().nanoseconds * 1e-9

    def _guard(self, what, fn):
        return guarded(
            self, what, fn, lambda w, e: self._refuse(w, f'{w}: internal error {type(e).__name__}: {e}')
        )

    def _refuse(self, what: str, why: str) -> None:
        """An input refused at the edge: counted, logged (throttled) and on /diagnostics
        (at once when the reason changes, else at most every 0.1 s), both naming its
        topic; the last good kept."""
        self.refusals += 1
        self.stats.refused(what)
        topic = self.topics.get(what, what)
        self.get_logger().warning(f'input {topic} refused: {why}', throttle_duration_sec=LOG_THROTTLE_S)
        now = self._now()
        last = self._last_refusal
        if last is None or last[0] != why or now - last[1] >= REFUSAL_DIAG_PERIOD_S:
            self._last_refusal = (why, now)
            self._refused_topic = topic
            out = self.last_out if self.last_out is not None else self.ctrl.hold(why)
            self._publish_diag(now, out, WARN, refused=why)

    def _on_period_error(self, what, exc) -> None:
        """The control period raised: zero twist now, with the reason."""
        self._error = f'internal error in the {what}: {type(exc).__name__}: {exc}'
        self._publish(self._now(), self.ctrl.hold(self._error), ERROR)

    def _frame_ok(self, what: str, frame: str) -> bool:
        why = frame_problem(what, frame, self.frame_id)
        if why:
            self._refuse(what, f'{why}: ignored')
        return not why

    def _on_springs(self, msg: PoseArray):
        if not self._frame_ok('springs', msg.header.frame_id):
            return
        rest = np.array([[q.position.x, q.position.y, q.position.z] for q in msg.poses]).reshape(-1, 3)
        normals = quaternion_z_axes(
            [[q.orientation.x, q.orientation.y, q.orientation.z, q.orientation.w] for q in msg.poses]
        )
        self._unusable.pop('springs', None)
        if not (np.all(np.isfinite(rest)) and np.all(np.isfinite(normals))):
            # the model is unusable: hold (the build refuses it too), do not keep moving
            # on the previous springs
            why = f'springs with NaN, infinite or non-unit poses ({len(msg.poses)} springs)'
            self._unusable['springs'] = why
            self._refuse('springs', f'{why}: the robot holds')
        self.springs = (rest, normals, stamp_to_sec(msg.header.stamp))

    def _on_stiffness(self, msg: Float64):
        why = stiffness_problem(msg.data)
        if why:
            return self._refuse('stiffness', f'{why} (previous {self.k_t!r} kept)')
        self.k_t = float(msg.data)

    def _on_tip(self, msg: PoseStamped):
        now = self._now()
        if not self._frame_ok('tracked tip', msg.header.frame_id):
            return
        if now > 0:
            self.tip_arrivals.append(now - stamp_to_sec(msg.header.stamp))
        p = msg.pose.position
        tip = np.array([p.x, p.y, p.z])
        self._unusable.pop('tracked tip', None)
        try:
            axis = pose_to_matrix(msg.pose)[1][:, 2]
        except ValueError as e:
            # a tip without a usable axis is not a tip: hold rather than move on the old one
            self._unusable['tracked tip'] = f'tracked tip: {e}'
            self._refuse('tracked tip', f'tracked tip: {e}: the robot holds')
            axis = np.full(3, np.nan)
        why = point_problem('tracked tip position', tip)
        if why:
            self._unusable['tracked tip'] = why
            self._refuse('tracked tip', f'{why}: the robot holds')
        self.tip = (tip, axis, stamp_to_sec(msg.header.stamp))
        if self.trigger == 'tip':
            self._run_period('tip')

    def _on_shape(self, msg: PoseArray):
        """The tracked shape's first pose: the needle's crossing of the entry plane (a shape
        without a finite first point is refused, the model's surface estimate alone used)."""
        if not self._frame_ok('tracked shape', msg.header.frame_id):
            return
        if not msg.poses:
            self.crossing = None
            return self._refuse('tracked shape', 'tracked shape without poses: no measured surface stretch')
        q = msg.poses[0].position
        c = np.array([q.x, q.y, q.z])
        why = point_problem('tracked shape entry point', c)
        if why:
            self.crossing = None
            return self._refuse('tracked shape', f'{why}: no measured surface stretch')
        self.crossing = (c, stamp_to_sec(msg.header.stamp))

    def _point(self, what: str, msg: PointStamped, name: str, kept: str):
        """A PointStamped input as (3,), or None when refused (its frame, or not a point:
        ``point_problem`` naming it ``name``, the refusal ending in ``kept``)."""
        if not self._frame_ok(what, msg.header.frame_id):
            return None
        p = np.array([msg.point.x, msg.point.y, msg.point.z])
        why = point_problem(name, p)
        if why:
            self._refuse(what, f'{why}: {kept}')
            return None
        return p

    def _on_entry(self, msg: PointStamped):
        """The model update's entry point (refused, the previous one kept, if not finite)."""
        e = self._point('entry', msg, 'model entry point', 'the previous entry point kept')
        if e is not None:
            self.entry = e

    def _on_base(self, msg: PoseStamped):
        if not self._frame_ok('base pose', msg.header.frame_id):
            return
        try:
            p, R = pose_to_matrix(msg.pose)
        except ValueError as e:
            return self._refuse('base pose', f'base pose ignored: {e}')
        self.base = (p, R, stamp_to_sec(msg.header.stamp))

    def _on_joints(self, msg: JointState):
        try:
            q = float(msg.position[list(msg.name).index(self.wrist_joint)])
        except (ValueError, IndexError):
            return self._refuse('joint states', f'joint states without {self.wrist_joint!r}: ignored')
        lo, hi = self.wrist_range
        if not (math.isfinite(q) and lo - 0.5 <= q <= hi + 0.5):
            return self._refuse(
                'joint states',
                f'{self.wrist_joint} = {q!r} rad refused: allowed '
                f'within its limits [{lo:.3f}, {hi:.3f}] rad (+-0.5)',
            )
        self.q_wrist = q

    def _on_target(self, msg: PointStamped):
        t = self._point('target', msg, 'target', 'ignored (previous kept)')
        if t is None:
            return
        ahead = stamp_to_sec(msg.header.stamp) - self._now()
        if self._now() > 0 and ahead > 1.0:
            # a latched target may be old; one from the future says the clocks disagree
            return self._refuse(
                'target',
                f'target stamped {ahead:.3f} s in the future: ignored (previous kept; clocks out of sync?)',
            )
        if self.target is not None and np.all(np.isfinite(t)) and np.linalg.norm(t - self.target) > 1e-6:
            if self.ctrl.done:
                self.ctrl.reset()
                self.get_logger().info('new target: controller reset')
        self.target = t

    def _on_reset(self, request, response):
        self.ctrl.reset()
        self.tip = self.springs = self.base = self.crossing = None
        self._unusable.clear()
        self._error = ''
        response.success, response.message = True, 'controller reset'
        self.get_logger().info('reset')
        return response

    # ------------------------------------------------------------------ the period
    def _stale(self, now: float) -> str:
        """Why the inputs do not make a period ('' if they do), naming the input's topic."""
        t = self.topics
        self._stale_what = ''
        for what, value in (
            ('tracked tip', self.tip),
            ('base pose', self.base),
            ('springs', self.springs),
            ('stiffness', self.k_t),
            ('target', self.target),
        ):
            if value is None:
                self._stale_what = what
                return f'no {"model " if what in ("springs", "stiffness") else ""}{what} yet on {t[what]}'
        for what, stamp in (
            ('tracked tip', self.tip[2]),
            ('base pose', self.base[2]),
            ('springs', self.springs[2]),
        ):
            age = now - stamp
            name = 'model springs' if what == 'springs' else what
            if not abs(age) <= self.timeout:
                self._stale_what = what
                return (
                    f'{name} stale: the last on {t[what]} is {age:.3f} s old (timeout {self.timeout:g} s)'
                    if age > 0
                    else f'{name} on {t[what]} stamped {-age:.3f} s in the future'
                )
        return ''

    def _on_timer(self):
        if self.trigger == 'timer' or time.monotonic() - self.last_period >= 1.5 / self.rate:
            self._run_period('timer')

    def _period(self, source: str = 'timer'):
        self.last_period = time.monotonic()
        self.periods[source] += 1
        now = self._now()
        prev, self.last_period_now = self.last_period_now, now
        dt = max(now - prev, 0.0) if prev is not None else 1.0 / self.rate
        t0, c0 = time.perf_counter(), time.thread_time()
        why = self._stale(now)
        level = WARN
        if self._error:
            # one period of hold after an exception in the previous one
            out, level, self._error = self.ctrl.hold(self._error), ERROR, ''
        elif why and self._approaching(now):
            # before the first spring the needle is a rigid cantilever in the air (or
            # barely in): the model's tip, from odometry, is exact; there is nothing the
            # cameras can track yet
            out, level = self._control(approach=True)
        elif why and self._stale_what == 'tracked tip' and self._in_tissue():
            # in the tissue without a (fresh) tracked tip: a hold, and after
            # tracking_timeout of them the run ends (the controller's done)
            out = self.ctrl.no_tip(dt, why)
            level = ERROR if out.done else WARN
        elif why:
            out = self.ctrl.hold(why)
        else:
            out, level = self._control(dt=dt)
        self.step_ms = (time.perf_counter() - t0) * 1e3
        step_cpu = time.thread_time() - c0
        self._publish_twist(now, out)
        if source == 'tip' and not why:
            # the latency: image stamp -> this twist published (its diagnostics and log
            # lines come after it, off its way)
            self.steps.append(self.step_ms * 1e-3)
            self.steps_cpu.append(step_cpu)
            lat = self._now() - self.tip[2]
            self.latencies.append(lat)
            self.latency_run.add(lat)
            if self.latency_series is not None:
                self.latency_series.append((time.time(), lat))
        t1 = time.perf_counter()
        self._publish_status(now, out, level)
        if source == 'tip' and not why:
            self.status_times.append(time.perf_counter() - t1)

    def _approaching(self, now: float) -> bool:
        """The tip is not trackable yet and need not be: the model has no spring, and the
        base pose, the (empty) springs, K_T and the target are all at hand and fresh."""
        if self.springs is None or self.base is None or self.k_t is None or self.target is None:
            return False
        if self.springs[0].shape[0] != 0:
            return False
        return all(abs(now - stamp) <= self.timeout for stamp in (self.base[2], self.springs[2]))

    def _in_tissue(self) -> bool:
        """The model has springs: the needle is in the tissue, where the tip is tracked."""
        return self.springs is not None and self.springs[0].shape[0] > 0

    def _control(self, approach: bool = False, dt: float = 0.0):
        rest, normals, _ = self.springs
        p_base, R_base, _ = self.base
        if approach:
            tip_p = np.asarray(p_base, float) + self.builder.needle.length * np.asarray(R_base)[:, 2]
            axis = np.asarray(R_base)[:, 2]
        else:
            tip_p, axis, _ = self.tip
        self.n_springs = rest.shape[0]
        for what in ('springs',) if approach else ('springs', 'tracked tip'):
            if what in self._unusable:
                why = f'input {self.topics[what]} refused: {self._unusable[what]}'
                if what == 'tracked tip' and rest.shape[0] > 0:
                    return self.ctrl.no_tip(dt, why), ERROR  # an unusable tip is no tip
                return self.ctrl.hold(why), ERROR
        try:
            model = self.builder.build(rest, normals, self.k_t, p_base, R_base, tip_p, self.entry)
        except (ModelStateError, NeedleModelError, ValueError) as e:
            return self.ctrl.hold(f'model error: {type(e).__name__}: {e}'), ERROR
        R_model = model.R_tip
        if not np.isfinite(axis).all():
            return self.ctrl.hold(
                f'non-finite input on {self.topics["tracked tip"]}: tracked tip orientation'
            ), ERROR
        mismatch = math.acos(min(1.0, max(-1.0, float(axis @ R_model[:, 2]) / math.sqrt(float(axis @ axis)))))
        if mismatch > self.max_mismatch:
            return self.ctrl.hold(
                f'tracked tip axis {math.degrees(mismatch):.1f} deg off the model '
                f'(max_axis_mismatch_deg {math.degrees(self.max_mismatch):g})'
            ), ERROR
        # the measured surface stretch: the tracked crossing of the tip's frame or one
        # within ``timeout`` of it (the shape and the tip of a frame arrive apart)
        c = self.crossing
        fresh = c is not None and not approach and abs(c[1] - self.tip[2]) <= self.timeout
        self.ctrl.surface_crossing = c[0] if fresh else None
        out = self.ctrl.step(model, tip_p, tip_frame(R_model, axis), self.target, 1.0 / self.rate)
        if out.phase == 'hold' or out.reason.startswith('tracking lost'):
            return out, ERROR
        return out, OK

    # ------------------------------------------------------------------ output
    def _publish(self, now: float, out: ControlOutput, level: int):
        self._publish_twist(now, out)
        self._publish_status(now, out, level)

    def _publish_twist(self, now: float, out: ControlOutput):
        msg = TwistStamped()
        msg.header.stamp = sec_to_stamp(now)
        msg.header.frame_id = self.base_frame
        v = [float(x) for x in out.twist]
        msg.twist.linear.x, msg.twist.linear.y, msg.twist.linear.z = v[:3]
        msg.twist.angular.x, msg.twist.angular.y, msg.twist.angular.z = v[3:]
        self.pub_twist.publish(msg)

    def _publish_status(self, now: float, out: ControlOutput, level: int):
        """The log line and /diagnostics of a period (after its twist)."""
        # a reason's kind: its words, numbers left out ('base pose stale: 0.308 s old'
        # and '... 0.342 s old' are one): a reason with a changing number (an age, an
        # angle) is logged once, not every period, and /diagnostics follow at diag_rate
        key = (out.phase, _NUMBER.sub('#', out.reason))
        if key != self.last_key and out.reason:
            # one call site per severity: rclpy's logger refuses a site changing severity
            if out.done:
                self.get_logger().info(f'{out.phase}: {out.reason}')
            else:
                self.get_logger().warning(f'{out.phase}: {out.reason}')
        if key != self.last_key or now >= self.next_diag:
            self.last_key = key
            self.next_diag = now + 1.0 / self.diag_rate
            self._publish_diag(now, out, level)
        self.last_out = out

    def _publish_diag(self, now: float, out: ControlOutput, level: int, refused: str = ''):
        def f(x, scale=1.0, fmt='.4f'):
            return format(x * scale, fmt) if np.isfinite(x) else 'nan'

        values = {
            'strategy': self.ctrl.config.strategy,
            'phase': out.phase,
            'sigma_rad': f(out.sigma),
            'theta_d_rad': f(out.theta_d, fmt='.5f'),
            'd_m_mm': f(out.d_m, 1e3),
            'lateral_error_mm': f(out.lateral_error, 1e3),
            'reason': out.reason,
            'done': str(out.done).lower(),
            'dc': f(out.dc, fmt='.3f'),
            'k_nat_per_m': f(out.k_nat, fmt='.3f'),
            'depth_mm': f(out.depth, 1e3, '.2f'),
            'springs': str(self.n_springs),
            'jacobian_cond': f(out.cond, fmt='.3g'),
            'twist': ' '.join(f'{x:.6f}' for x in out.twist),
            'step_ms': f(self.step_ms, fmt='.2f'),
            'latency_ms': f(self.latencies[-1] if self.latencies else math.nan, 1e3, '.1f'),
            'inputs_refused': str(self.refusals),
            'last_refused': refused or (self._last_refusal[0] if self._last_refusal else ''),
            'refused_input': self._refused_topic,
            'callback_errors': str(self.stats.callback_errors),
            'tip_lost_s': f(self.ctrl.tip_lost, fmt='.2f'),
            'surface_stretch_mm': f(out.surface_stretch, 1e3),
            'surface_measured_mm': f(out.surface_measured, 1e3),
            'constrained': out.constrained,
            'unsafe_s': f(self.ctrl.unsafe, fmt='.2f'),
        }
        message = (
            (f'input {self._refused_topic} refused: {refused}' if refused else '') or out.reason or out.phase
        )
        self.pub_diag.publish(diagnostic(NODE_NAME, level, message, values, sec_to_stamp(now)))

    def on_shutdown(self):
        """Leave the robot with a zero command (and write the latency log, if asked)."""
        if self.latency_series is not None:
            try:
                pathlib.Path(self.latency_log).write_text(json.dumps(list(self.latency_series)))
            except OSError as e:
                self.get_logger().error(f'latency log {self.latency_log!r} not written: {e}')
        msg = TwistStamped()
        msg.header.stamp = sec_to_stamp(self._now())
        msg.header.frame_id = self.base_frame
        self.pub_twist.publish(msg)


def main(args=None) -> None:
    run_node(ControllerNode, NODE_NAME, args)


if __name__ == '__main__':
    main()
