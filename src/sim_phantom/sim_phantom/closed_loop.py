"""The whole cell composed in one process, without ROS (experiments, sweeps, tests).

Per camera frame (the scene's rate): the simulated Viper executes the last base twist
(100 Hz sub-steps, the driver core with its saturation, limits and watchdog), the
phantom truth follows the base pose, the stereo pair is rendered and tracked (or, with
``truth_tracking``, the true tip and shape with Gaussian noise replace the images), the
model is updated (springs, K_T fit), and the controller computes the next twist every
``1 / control_rate`` s. Same cores as the ROS graph, same order of data; deterministic
for a seed.

Before the tip enters the tissue there is nothing to track: the model's tip (rigid
needle in the air, exact from odometry) stands in for it. The tracked tip gives the
tip's position and tangent; the roll of the tip frame (the
bevel direction) is the model's, turned onto the tracked tangent (the cameras cannot
see the bevel).
"""
from __future__ import annotations

import math
import pathlib
import time
from dataclasses import dataclass, field

import numpy as np

from needle_model.frames import rotate_frame_to
from needle_model.model_update import ModelUpdater, UpdaterConfig

from .physics import TruthPhysics
from .render import StereoRenderer
from .scene import Scene

ROOT = pathlib.Path(__file__).resolve().parents[3]


@dataclass
class LoopSettings:
    strategy: str = 'fused'
    truth_tracking: bool = False
    tracking_noise: float = 0.1e-3        # m, truth tracking only
    control_rate: float | None = None     # Hz, default: the camera rate
    camera_rate: float | None = None      # Hz, default: the scene's
    max_time: float = 300.0               # s of simulated time
    seed: int | None = None               # default: the scene's
    controller: dict = field(default_factory=dict)   # ControllerConfig overrides
    updater: dict = field(default_factory=dict)      # UpdaterConfig overrides
    model: dict = field(default_factory=dict)        # VirtualSpringsModel overrides (spacing, ...)


def lateral_axial(tip, tip_R, target):
    """(lateral, axial) of the target against the tip axis, m; axial > 0: still ahead."""
    t = tip_R[:, 2]
    d = np.asarray(target, float) - np.asarray(tip, float)
    ax = float(d @ t)
    return float(np.linalg.norm(d - ax * t)), ax


def _driver_for(scene: Scene):
    from viper_driver.driver import SimulatedViper
    from viper_driver.kinematics import load_config, start_configuration, validate_start, with_overrides
    cfg = load_config(ROOT / 'config' / 'viper_s650.yaml')
    ins = scene.insertion
    start = validate_start(ins.point, ins.direction, math.radians(ins.roll_deg), ins.standoff,
                           scene.needle.length)
    cfg = with_overrides(cfg, start={'insertion_point': start.insertion_point,
                                     'direction': start.direction, 'roll': start.roll,
                                     'standoff': start.standoff, 'needle_length': start.needle_length})
    viper = SimulatedViper(cfg, start_configuration(cfg))
    viper.enable()
    return viper


class ClosedLoop:
    def __init__(self, scene: Scene, settings: LoopSettings | None = None):
        from needle_controller.control import ControllerConfig, HybridController
        from stereo_tracker.tracker import StereoTracker, TrackerConfig
        self.scene = scene
        s = self.settings = settings or LoopSettings()
        self.rng = np.random.default_rng(scene.seed if s.seed is None else s.seed)
        self.camera_rate = s.camera_rate or scene.cameras.rate_hz
        self.control_rate = s.control_rate or self.camera_rate
        self.viper = _driver_for(scene)
        T = self.viper.needle_base_pose()
        self.truth = TruthPhysics(scene, T[:3, 3], T[:3, :3])
        ucfg = UpdaterConfig(**s.updater)
        self.updater = ModelUpdater(scene.needle_model_needle(), scene.insertion.point,
                                    scene.insertion.direction, ucfg)
        for k, v in s.model.items():
            setattr(self.updater.model, k, v)
        ccfg = dict(scene.controller)
        ccfg.update(s.controller)
        ccfg['strategy'] = s.strategy
        ccfg.setdefault('max_depth', scene.physics.max_depth)
        self.controller = HybridController(ControllerConfig.from_dict(ccfg))
        if not s.truth_tracking:
            self.renderer = StereoRenderer(scene)
            ins = scene.insertion
            self.tracker = StereoTracker(TrackerConfig(insertion_point=tuple(ins.point),
                                                       insertion_direction=tuple(ins.direction),
                                                       needle_diameter=scene.needle.d_out))
            for side, cam in zip(('left', 'right'), self.renderer.cameras):
                self.tracker.set_camera_info(side, cam.camera_info_dict())
        self.twist = np.zeros(6)
        self.t = 0.0
        self.log: dict[str, list] = {k: [] for k in (
            't', 'lateral', 'axial', 'k_t', 'k_std', 'd_m', 'depth', 'phase', 'twist', 'tip_truth',
            'tip_tracked', 'tip_model', 'track_status')}
        self.result = None

    # ------------------------------------------------------------------ one frame
    def _track(self):
        """(tip (3,), tangent (3,), shape (M, 3)) or None, and a status."""
        ph = self.truth
        if self.settings.truth_tracking:
            if ph.depth <= 0:
                return None, 'not_found'
            n = self.settings.tracking_noise
            tip, R = ph.tip_pose()
            pts = ph.inserted_points(2e-3)
            return (tip + self.rng.normal(0, n, 3), R[:, 2],
                    pts + self.rng.normal(0, n, pts.shape)), 'ok'
        from stereo_tracker.pairing import Frame
        left, right = self.renderer.render(ph.shape_points(5e-4), self.rng)
        res = self.tracker.process(Frame(left, 'mono8', self.t), Frame(right, 'mono8', self.t))
        if not res.ok:
            return None, res.status
        return (res.tip, res.tip_tangent, res.points), 'ok'

    def step_frame(self):
        dt_cam = 1.0 / self.camera_rate
        # robot: 100 Hz sub-steps of the last command (restamped: the controller runs
        # in this process, so the command is fresh unless the controller stopped)
        n_sub = max(1, int(round(dt_cam * self.viper.cfg.driver.rate)))
        for k in range(n_sub):
            now = self.t + (k + 1) * dt_cam / n_sub
            self.viper.command(tuple(self.twist), 'needle_base', now, now)
            self.viper.step(dt_cam / n_sub, now)
        self.t += dt_cam
        T = self.viper.needle_base_pose()
        info = self.truth.step(T[:3, 3], T[:3, :3])
        if not info.ok:
            raise RuntimeError(f'truth physics failed: {info.reason}')
        tracked, status = self._track()
        m = self.updater.model
        if tracked is not None:
            tip, tangent, pts = tracked
            self.updater.update(T[:3, 3], T[:3, :3], tip, pts)
            tip_R = rotate_frame_to(self.updater.model.R_tip, tangent / np.linalg.norm(tangent))
        elif not m.in_tissue:
            # approach: before the entry the needle is a rigid cantilever in the air and
            # the model's tip (odometry) is exact; nothing to track yet
            self.updater.update(T[:3, 3], T[:3, :3], m.tip_position(), None)
            tip, tip_R = self.updater.model.tip_pose()
        else:
            # in the tissue without tracking: the controller holds
            tip, tip_R = None, None
        self._control(tip, tip_R)
        self._record(tracked, status)

    def _control(self, tip, tip_R):
        dt_ctrl = 1.0 / self.control_rate
        if self.t + 1e-9 < getattr(self, '_next_control', 0.0):
            return
        self._next_control = self.t + dt_ctrl
        if tip is None:
            self.twist = np.zeros(6)
            self.last_out = None
            return
        out = self.controller.step(self.updater.model, tip, tip_R, self.scene.target, dt_ctrl)
        self.twist = out.twist
        self.last_out = out

    def _record(self, tracked, status):
        tip, R = self.truth.tip_pose()
        lat, ax = lateral_axial(tip, R, self.scene.target)
        L = self.log
        out = getattr(self, 'last_out', None)
        L['t'].append(self.t)
        L['lateral'].append(lat)
        L['axial'].append(ax)
        L['k_t'].append(self.updater.k_t)
        L['k_std'].append(self.updater.k_std)
        L['d_m'].append(self.updater.model.mean_displacement())
        L['depth'].append(self.truth.depth)
        L['phase'].append(out.phase if out is not None else 'hold')
        L['twist'].append(self.twist.tolist())
        L['tip_truth'].append(tip.tolist())
        L['tip_tracked'].append(tracked[0].tolist() if tracked is not None else None)
        L['tip_model'].append(self.updater.model.tip_position().tolist())
        L['track_status'].append(status)

    # ------------------------------------------------------------------ run
    def run(self) -> dict:
        wall = time.perf_counter()
        reason = f'max time {self.settings.max_time:g} s'
        while self.t < self.settings.max_time:
            self.step_frame()
            out = getattr(self, 'last_out', None)
            if out is not None and out.done:
                reason = out.reason or 'done'
                break
        wall = time.perf_counter() - wall
        tip, R = self.truth.tip_pose()
        lat, ax = lateral_axial(tip, R, self.scene.target)
        statuses = self.log['track_status']
        self.result = {
            'scene': self.scene.name, 'strategy': self.settings.strategy,
            'truth_tracking': self.settings.truth_tracking,
            'lateral_mm': lat * 1e3, 'axial_mm': ax * 1e3, 'exit_reason': reason,
            'sim_time_s': self.t, 'run_time_s': wall, 'realtime_factor': self.t / wall if wall > 0 else None,
            'depth_mm': self.truth.depth * 1e3, 'k_t_final': self.updater.k_t,
            'k_t_true': self.scene.phantom.layers[0].k_t,
            'tracking_ok_fraction': statuses.count('ok') / max(len(statuses), 1),
            'series': {'t': self.log['t'], 'lateral_mm': [v * 1e3 for v in self.log['lateral']],
                       'axial_mm': [v * 1e3 for v in self.log['axial']], 'k_t': self.log['k_t'],
                       'd_m_mm': [v * 1e3 for v in self.log['d_m']],
                       'depth_mm': [v * 1e3 for v in self.log['depth']], 'phase': self.log['phase']},
        }
        return self.result


def plot_result(result: dict, path) -> None:
    """A PNG in the style of the paper's Fig. 3: lateral distance between the target and
    the tip axis over time, with depth, K_T estimate and d_m."""
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    s = result['series']
    fig, axs = plt.subplots(3, 1, figsize=(7, 7), sharex=True)
    axs[0].plot(s['t'], s['lateral_mm'], label='lateral distance target - tip axis')
    axs[0].set_ylabel('mm')
    axs[0].set_title(f'{result["scene"]}, {result["strategy"]}: final lateral '
                     f'{result["lateral_mm"]:.2f} mm, axial {result["axial_mm"]:.2f} mm')
    axs[0].legend(fontsize=8)
    axs[1].plot(s['t'], s['k_t'], label='K_T estimate')
    axs[1].axhline(result['k_t_true'], color='k', ls=':', label='true K_T')
    axs[1].set_ylabel('N/m^2')
    axs[1].legend(fontsize=8)
    axs[2].plot(s['t'], s['d_m_mm'], label='d_m (eq. 16)')
    axs[2].plot(s['t'], np.array(s['depth_mm']) / 10.0, '--', label='depth / 10')
    axs[2].set_ylabel('mm')
    axs[2].set_xlabel('time (s)')
    axs[2].legend(fontsize=8)
    for a in axs:
        a.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
