"""ROS 2 node ``sim_phantom``: the simulated gelatin phantom and its stereo cameras.

In: ``/viper/needle_base_pose`` (geometry_msgs/PoseStamped, frame ``world``).
Out, every camera frame (the scene's rate, 30 Hz by default):
``/stereo/{left,right}/image_raw`` (sensor_msgs/Image mono8, same stamp on both) and
``/stereo/{left,right}/camera_info`` (sensor data QoS; P is the world->pixel projection,
R identity, no rectification: see sim_phantom.cameras), ``/phantom/needle_truth``
(geometry_msgs/PoseArray, the true needle from base to tip, 1 mm apart, orientation =
tangent; evaluation only, never the cell) and ``/diagnostics``. Once, latched:
``/needle/target`` (geometry_msgs/PointStamped).

Time: wall clock by default. With ``publish_clock`` the node is the clock of the cell:
it publishes ``/clock`` (every ``clock_step`` of simulated time) and runs ``speed``
times faster than real time; every other node then runs with ``use_sim_time``.

Parameters: ``scene`` (file), ``rate`` (Hz, default the scene's), ``publish_clock``,
``speed``, ``clock_step``, ``frame_id``. A bad value stops the start (exit code 2).
"""
from __future__ import annotations

import math
import time

import numpy as np
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import PointStamped, Pose, PoseArray, PoseStamped
from rclpy.clock import Clock, ClockType
from rclpy.node import Node
from rosgraph_msgs.msg import Clock as ClockMsg
from sensor_msgs.msg import CameraInfo, Image

from needle_model.ros_common import (ERROR, LATCHED, OK, RELIABLE1, SENSOR, WARN, SetupError,
                                     declare, diagnostic, fill_pose, find_config, pose_to_matrix,
                                     run_node, sec_to_stamp, stamp_to_sec, tangent_quaternion)

from .physics import TruthPhysics, start_base_pose
from .render import StereoRenderer
from .scene import SceneError, load_scene

NODE_NAME = 'sim_phantom'
LOG_THROTTLE_S = 1.0


class PhantomNode(Node):
    def __init__(self, **kwargs):
        super().__init__(NODE_NAME, **kwargs)
        path = declare(self, 'scene', find_config('scenes/default.yaml'), 'scene file (YAML)')
        try:
            self.scene = load_scene(path)
        except (SceneError, OSError) as e:
            raise SetupError(f'parameter scene: {e}') from None
        sc = self.scene
        self.rate = declare(self, 'rate', float(sc.cameras.rate_hz), 'camera frame rate (Hz)',
                            (1.0, 240.0))
        self.publish_clock = declare(self, 'publish_clock', False,
                                     'publish /clock and run on simulated time')
        self.speed = declare(self, 'speed', 1.0, 'simulated seconds per wall second (with '
                             'publish_clock)', (0.05, 50.0))
        self.clock_step = declare(self, 'clock_step', 0.01, 'simulated time between /clock '
                                  'messages (s)', (1e-4, 0.1))
        self.frame_id = declare(self, 'frame_id', 'world', 'frame of every published pose')
        if self.get_parameter('use_sim_time').value and self.publish_clock:
            raise SetupError('parameters use_sim_time and publish_clock: the clock source '
                             'cannot itself run on /clock; allowed one of them')

        self.physics = TruthPhysics(sc)
        self.renderer = StereoRenderer(sc)
        self.rng = np.random.default_rng(sc.seed)
        self.base = start_base_pose(sc)
        self.base_stamp = None
        self.rejected_poses = 0
        self.failures = 0
        self.last_reason = ''
        self.frames = 0
        self.timing = {'physics_ms': 0.0, 'render_ms': 0.0}

        self.pub_img = [self.create_publisher(Image, f'/stereo/{c.name}/image_raw', SENSOR)
                        for c in self.renderer.cameras]
        self.pub_info = [self.create_publisher(CameraInfo, f'/stereo/{c.name}/camera_info', SENSOR)
                         for c in self.renderer.cameras]
        self.pub_truth = self.create_publisher(PoseArray, '/phantom/needle_truth', 10)
        self.pub_target = self.create_publisher(PointStamped, '/needle/target', LATCHED)
        self.pub_diag = self.create_publisher(DiagnosticArray, '/diagnostics', 10)
        self.create_subscription(PoseStamped, '/viper/needle_base_pose', self._on_pose, RELIABLE1)
        self.infos = [self._camera_info(c) for c in self.renderer.cameras]

        if self.publish_clock:
            self.pub_clock = self.create_publisher(ClockMsg, '/clock', 10)
            self.sim_time = time.time()
            self.next_frame = self.sim_time
            wall = Clock(clock_type=ClockType.STEADY_TIME)
            self.create_timer(self.clock_step / self.speed, self._on_clock_tick, clock=wall)
        else:
            self.create_timer(1.0 / self.rate, self._on_frame)
        self._publish_target()
        self.get_logger().info(
            f'phantom {sc.name!r} ready: K_T {[l.k_t for l in sc.phantom.layers]} N/m^2, '
            f'{self.rate:g} Hz cameras, spacing {sc.physics.spacing * 1e3:g} mm'
            + (f', publishing /clock at x{self.speed:g}' if self.publish_clock else ''))

    # ------------------------------------------------------------------ helpers
    def _camera_info(self, cam) -> CameraInfo:
        d = cam.camera_info_dict()
        msg = CameraInfo()
        msg.header.frame_id = f'{cam.name}_camera'
        msg.width, msg.height = int(d['width']), int(d['height'])
        msg.distortion_model = d['distortion_model']
        msg.d = [float(v) for v in d['d']]
        msg.k = [float(v) for v in d['k']]
        msg.r = [float(v) for v in d['r']]
        msg.p = [float(v) for v in d['p']]
        return msg

    def _now(self) -> float:
        if self.publish_clock:
            return self.sim_time
        return self.get_clock().now().nanoseconds * 1e-9

    def _publish_target(self):
        msg = PointStamped()
        msg.header.stamp = sec_to_stamp(self._now())
        msg.header.frame_id = self.frame_id
        msg.point.x, msg.point.y, msg.point.z = (float(v) for v in self.scene.target)
        self.pub_target.publish(msg)

    # ------------------------------------------------------------------ callbacks
    def _on_pose(self, msg: PoseStamped):
        reason = None
        if msg.header.frame_id != self.frame_id:
            reason = f'frame_id {msg.header.frame_id!r}, expected {self.frame_id!r}'
        else:
            try:
                self.base = pose_to_matrix(msg.pose)
                self.base_stamp = stamp_to_sec(msg.header.stamp)
            except ValueError as e:
                reason = str(e)
        if reason is not None:
            self.rejected_poses += 1
            self.last_reason = f'base pose rejected, previous kept: {reason}'
            self.get_logger().warning(self.last_reason, throttle_duration_sec=LOG_THROTTLE_S)

    def _on_clock_tick(self):
        self.sim_time += self.clock_step
        clk = ClockMsg()
        clk.clock = sec_to_stamp(self.sim_time)
        self.pub_clock.publish(clk)
        if self.sim_time + 1e-9 >= self.next_frame:
            self.next_frame += 1.0 / self.rate
            self._on_frame()

    def _on_frame(self):
        now = self._now()
        t0 = time.perf_counter()
        info = self.physics.step(*self.base)
        t1 = time.perf_counter()
        if not info.ok:
            self.failures += 1
            self.last_reason = info.reason
            self.get_logger().error(info.reason, throttle_duration_sec=LOG_THROTTLE_S)
        left, right = self.renderer.render(self.physics.shape_points(5e-4), self.rng)
        t2 = time.perf_counter()
        self.timing = {'physics_ms': (t1 - t0) * 1e3, 'render_ms': (t2 - t1) * 1e3}
        stamp = sec_to_stamp(now)
        for pub, pinfo, info_msg, img in zip(self.pub_img, self.pub_info, self.infos, (left, right)):
            msg = Image()
            msg.header.stamp = stamp
            msg.header.frame_id = info_msg.header.frame_id
            msg.height, msg.width = img.shape
            msg.encoding = 'mono8'
            msg.step = img.shape[1]
            msg.data = img.tobytes()
            pub.publish(msg)
            info_msg.header.stamp = stamp
            pinfo.publish(info_msg)
        self._publish_truth(stamp)
        self.frames += 1
        if self.frames % max(1, int(self.rate)) == 0 or not info.ok:
            self._publish_diagnostics(stamp, info.ok)

    def _publish_truth(self, stamp):
        m = self.physics.model
        L = m.needle.length
        s = np.linspace(0.0, L, int(round(L / 1e-3)) + 1)
        pts = m.point_at(s)
        tg = self.physics.tangents_at(s)
        msg = PoseArray()
        msg.header.stamp = stamp
        msg.header.frame_id = self.frame_id
        poses = []
        for p, t in zip(pts, tg):
            pose = Pose()
            pose.position.x, pose.position.y, pose.position.z = (float(v) for v in p)
            (pose.orientation.x, pose.orientation.y, pose.orientation.z,
             pose.orientation.w) = tangent_quaternion(t)
            poses.append(pose)
        # the last pose carries the true tip frame (bevel roll included)
        tip, R_tip = m.tip_pose()
        fill_pose(poses[-1], tip, R_tip)
        msg.poses = poses
        self.pub_truth.publish(msg)

    def _publish_diagnostics(self, stamp, ok: bool):
        lat = self.physics.lateral_deviation()
        level = OK if ok and not self.rejected_poses else (WARN if ok else ERROR)
        values = {
            'depth_mm': f'{self.physics.depth * 1e3:.2f}',
            'springs': self.physics.model.n_springs,
            'lateral_mm': f'{np.linalg.norm(lat) * 1e3:.3f}',
            'physics_ms': f'{self.timing["physics_ms"]:.2f}',
            'render_ms': f'{self.timing["render_ms"]:.2f}',
            'frames': self.frames,
            'rejected_poses': self.rejected_poses,
            'solver_failures': self.failures,
        }
        msg = self.last_reason if level != OK else 'running'
        self.pub_diag.publish(diagnostic(NODE_NAME, level, msg, values, stamp))


def main(args=None) -> None:
    run_node(PhantomNode, NODE_NAME, args)


if __name__ == '__main__':
    main()
