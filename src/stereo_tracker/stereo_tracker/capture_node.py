"""ROS 2 node ``stereo_capture``: two real cameras (V4L2 devices) or two video files
-> the stereo topics the tracker reads (wiring over ``cv2.VideoCapture``).

Publishes at ``rate`` (sensor data QoS) ``/stereo/{left,right}/image_raw``
(sensor_msgs/Image, ``encoding`` mono8 or rgb8) and ``/stereo/{left,right}/camera_info``
(from the calibration YAML, ROS camera_info format, stereo_tracker P convention; see
``calibration.py``). Both images of a pair are grabbed first and retrieved after
(``grab``/``retrieve``) and carry the same stamp, so the tracker pairs them exactly.

Parameters: ``left_source``, ``right_source`` (a device index such as ``0`` or
``/dev/video2``, or a video file), ``calibration`` (one file with ``left:`` and
``right:``) or ``left_calibration`` + ``right_calibration`` (one camera each),
``rate`` (Hz), ``encoding``, ``frame_id`` (default ``world``: P maps world points),
``loop`` (video files: start again at the end; else the node ends, exit code 0),
``width``/``height`` (devices: requested capture size, 0 = the driver's default).
A missing device or file, an unreadable calibration or an image size differing from
the calibration stops the start with a message naming it (exit code 2).
"""

from __future__ import annotations

import os
import re
import sys

import cv2
import numpy as np
import rclpy
from rcl_interfaces.msg import FloatingPointRange, ParameterDescriptor, ParameterType
from rclpy.executors import ExternalShutdownException
from rclpy.node import Node
from rclpy.qos import qos_profile_sensor_data
from sensor_msgs.msg import CameraInfo, Image

from .calibration import CalibrationError, load_calibration
from .pairing import SIDES

NODE_NAME = 'stereo_capture'
ENCODINGS = ('mono8', 'rgb8')


class SetupError(RuntimeError):
    """The node cannot start (the message says which source or file)."""


def open_source(name: str, source: str, width: int = 0, height: int = 0):
    """An opened cv2.VideoCapture for a device index/path or a video file."""
    src = source.strip()
    if not src:
        raise SetupError(f'parameter {name}: empty; give a device index (0), /dev/videoN or a file')
    m = re.fullmatch(r'(?:/dev/video)?(\d+)', src)
    if m and (src.isdigit() or os.path.exists(src)):
        cap = cv2.VideoCapture(int(m.group(1)), cv2.CAP_V4L2)
        kind = f'V4L2 device {src}'
        if cap.isOpened() and width > 0 and height > 0:
            cap.set(cv2.CAP_PROP_FRAME_WIDTH, width)
            cap.set(cv2.CAP_PROP_FRAME_HEIGHT, height)
    else:
        if not os.path.isfile(src):
            raise SetupError(f'parameter {name}: video file {src} does not exist')
        cap = cv2.VideoCapture(src)
        kind = f'video file {src}'
    if not cap.isOpened():
        raise SetupError(f'parameter {name}: cannot open the {kind}')
    return cap, kind, not kind.startswith('V4L2')


def camera_info_msg(info: dict, frame_id: str) -> CameraInfo:
    m = CameraInfo()
    m.header.frame_id = frame_id
    m.width, m.height = int(info['width']), int(info['height'])
    m.distortion_model = info.get('distortion_model', 'plumb_bob')
    m.d = [float(v) for v in info['d']]
    m.k = [float(v) for v in info['k']]
    m.r = [float(v) for v in info['r']]
    m.p = [float(v) for v in info['p']]
    return m


class StereoCaptureNode(Node):
    def __init__(self, **kwargs):
        super().__init__(NODE_NAME, **kwargs)
        S, D, B, I = (
            ParameterType.PARAMETER_STRING,
            ParameterType.PARAMETER_DOUBLE,
            ParameterType.PARAMETER_BOOL,
            ParameterType.PARAMETER_INTEGER,
        )

        def declare(name, default, text, ptype, rng=None):
            desc = ParameterDescriptor(name=name, type=ptype, description=text, read_only=True)
            if rng:
                desc.floating_point_range = [FloatingPointRange(from_value=rng[0], to_value=rng[1], step=0.0)]
            try:
                return self.declare_parameter(name, default, desc).value
            except Exception as e:  # rclpy raises several types for a bad override
                raise SetupError(f'parameter {name}: invalid value ({e})') from None

        sources = {
            s: declare(f'{s}_source', '', f'{s} camera: device index, /dev/videoN or video file', S)
            for s in SIDES
        }
        calib = declare('calibration', '', 'stereo calibration YAML (left: and right:)', S)
        per = {s: declare(f'{s}_calibration', '', f'{s} camera calibration YAML', S) for s in SIDES}
        self.rate = declare('rate', 30.0, 'publishing rate (Hz) [0.1, 200]', D, (0.1, 200.0))
        self.encoding = declare('encoding', 'mono8', 'published encoding: mono8 or rgb8', S)
        self.frame_id = declare('frame_id', 'world', 'header frame of images and camera_info', S)
        self.loop = declare('loop', True, 'video files: loop at the end', B)
        w = declare('width', 0, 'device capture width (0 = default)', I)
        h = declare('height', 0, 'device capture height (0 = default)', I)
        if self.encoding not in ENCODINGS:
            raise SetupError(f'parameter encoding: {self.encoding!r}, allowed {ENCODINGS}')
        infos = self._calibrations(calib, per)
        self.caps, self.is_file = {}, {}
        try:
            for s in SIDES:
                self.caps[s], kind, self.is_file[s] = open_source(f'{s}_source', sources[s], w, h)
                self.get_logger().info(f'{s}: {kind}')
            first = {}
            for s in SIDES:
                ok, img = self.caps[s].read()
                if not ok or img is None:
                    raise SetupError(f'parameter {s}_source: {sources[s]} gives no image')
                hh, ww = img.shape[:2]
                if (ww, hh) != (infos[s]['width'], infos[s]['height']):
                    raise SetupError(
                        f'{s} images are {ww}x{hh} but the {s} calibration says '
                        f'{infos[s]["width"]}x{infos[s]["height"]}'
                    )
                first[s] = img
        except SetupError:
            self.release()
            raise
        self._pending = first  # publish the frames already read
        self.infos = {s: camera_info_msg(infos[s], self.frame_id) for s in SIDES}
        self.pub_img = {
            s: self.create_publisher(Image, f'/stereo/{s}/image_raw', qos_profile_sensor_data) for s in SIDES
        }
        self.pub_info = {
            s: self.create_publisher(CameraInfo, f'/stereo/{s}/camera_info', qos_profile_sensor_data)
            for s in SIDES
        }
        self.done = False
        self.frames = 0
        self.create_timer(1.0 / self.rate, self._on_timer)

    def _calibrations(self, calib: str, per: dict) -> dict:
        try:
            if calib:
                infos = load_calibration(calib)
                missing = [s for s in SIDES if s not in infos]
                if missing:
                    raise SetupError(
                        f'parameter calibration: {calib} has no {missing[0]!r} camera '
                        '(need left: and right:, or left_calibration/right_calibration)'
                    )
                return infos
            if per['left'] and per['right']:
                return {s: load_calibration(per[s], side=s) for s in SIDES}
        except CalibrationError as e:
            raise SetupError(f'calibration: {e}') from None
        raise SetupError(
            'no calibration: set calibration (one stereo file) or both left_calibration and right_calibration'
        )

    def release(self) -> None:
        for cap in getattr(self, 'caps', {}).values():
            cap.release()

    def _grab(self):
        if self._pending is not None:
            imgs, self._pending = self._pending, None
            return imgs
        ok = {s: self.caps[s].grab() for s in SIDES}
        if not all(ok.values()) and self.loop and all(self.is_file.values()):
            for s in SIDES:
                self.caps[s].set(cv2.CAP_PROP_POS_FRAMES, 0)
            ok = {s: self.caps[s].grab() for s in SIDES}
        if not all(ok.values()):
            return None
        imgs = {}
        for s in SIDES:
            good, img = self.caps[s].retrieve()
            if not good:
                return None
            imgs[s] = img
        return imgs

    def _on_timer(self) -> None:
        if self.done:
            return
        imgs = self._grab()
        if imgs is None:
            self.get_logger().info(
                f'end of the video after {self.frames} frames'
                if all(self.is_file.values())
                else 'a camera stopped delivering'
            )
            self.done = True
            return
        stamp = self.get_clock().now().to_msg()
        for s in SIDES:
            img = imgs[s]
            if self.encoding == 'mono8':
                out = img if img.ndim == 2 else cv2.cvtColor(img, cv2.COLOR_BGR2GRAY)
            else:
                out = cv2.cvtColor(img, cv2.COLOR_GRAY2RGB if img.ndim == 2 else cv2.COLOR_BGR2RGB)
            out = np.ascontiguousarray(out)
            m = Image()
            m.header.stamp, m.header.frame_id = stamp, self.frame_id
            m.height, m.width = out.shape[:2]
            m.encoding = self.encoding
            m.step = out.strides[0]
            m.data = out.tobytes()
            info = self.infos[s]
            info.header.stamp = stamp
            self.pub_info[s].publish(info)
            self.pub_img[s].publish(m)
        self.frames += 1


def main(args=None) -> None:
    rclpy.init(args=args)
    node = None
    code = 0
    try:
        node = StereoCaptureNode()
        while rclpy.ok() and not node.done:
            rclpy.spin_once(node, timeout_sec=0.1)
    except SetupError as e:
        rclpy.logging.get_logger(NODE_NAME).fatal(f'cannot start: {e}')
        code = 2
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        if node is not None:
            node.release()
            node.destroy_node()
        rclpy.try_shutdown()
    sys.exit(code)


if __name__ == '__main__':
    main()
