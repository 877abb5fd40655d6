#!/usr/bin/env python3
"""Record cell topics to a real rosbag2 bag (rosbags writer, serialized messages).

    scripts/record.py [--topics T ...] [--storage mcap|sqlite3] [--summary FILE] DIR

A recorder node subscribes raw (serialized CDR, no deserialisation) to every requested
topic as soon as it appears on the graph, with a QoS that matches its publishers
(best effort for sensor streams, transient local for latched state), and writes each
message with its receive time. ``DIR`` must not exist (nothing is overwritten). The
bag is closed in every exit path (end of --duration, SIGINT, SIGTERM, an error), so
``metadata.yaml`` is written and ``ros2 bag info`` / rosbags' AnyReader read it. With
mcap, the pending chunk is also written out every ``--flush`` seconds, so a recorder
killed with SIGKILL leaves a file readable up to its last chunk (see README).

Default topics: the cell's contract topics (README topic table). Exit codes: 0 done,
2 bad arguments (e.g. DIR exists), 1 an error while recording.
"""
from __future__ import annotations

import argparse
import json
import pathlib
import sys
import time

CONTRACT_TOPICS = (
    '/stereo/left/image_raw', '/stereo/right/image_raw',
    '/stereo/left/camera_info', '/stereo/right/camera_info',
    '/needle/tracked/shape', '/needle/tracked/tip',
    '/needle/model/springs', '/needle/model/stiffness', '/needle/model/shape',
    '/needle/target', '/viper/cmd_twist', '/viper/needle_base_pose', '/joint_states',
    '/diagnostics', '/phantom/needle_truth',
)


def parse_args(argv):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('dir', help='output bag folder (must not exist)')
    ap.add_argument('--topics', nargs='+', default=list(CONTRACT_TOPICS))
    ap.add_argument('--storage', choices=('mcap', 'sqlite3'), default='mcap')
    ap.add_argument('--duration', type=float, default=0.0, help='stop after S seconds (0: until signalled)')
    ap.add_argument('--flush', type=float, default=1.0, help='mcap: write the pending chunk every S seconds')
    ap.add_argument('--summary', default='', help='write per-topic message counts here (JSON) on close')
    return ap.parse_args(argv)


def get_message(ros_type: str):
    """'sensor_msgs/msg/Image' -> the rclpy message class."""
    import importlib
    pkg, kind, name = ros_type.split('/')
    return getattr(importlib.import_module(f'{pkg}.{kind}'), name)


class BagRecorder:
    """The recording part of the node: connections, writes, flushes, close."""

    def __init__(self, path: pathlib.Path, storage: str):
        from rosbags.rosbag2 import StoragePlugin, Writer
        from rosbags.typesys import Stores, get_typestore
        plugin = StoragePlugin.MCAP if storage == 'mcap' else StoragePlugin.SQLITE3
        self.typestore = get_typestore(Stores.ROS2_JAZZY)
        self.writer = Writer(path, version=9, storage_plugin=plugin)
        self.writer.open()
        self.storage = storage
        self.connections = {}
        self.counts: dict[str, int] = {}
        self.closed = False

    def add(self, topic: str, ros_type: str):
        """ros_type like 'sensor_msgs/msg/Image'."""
        self.connections[topic] = self.writer.add_connection(topic, ros_type, typestore=self.typestore)
        self.counts[topic] = 0

    def write(self, topic: str, t_ns: int, data: bytes):
        self.writer.write(self.connections[topic], t_ns, data)
        self.counts[topic] += 1

    def flush(self):
        st = getattr(self.writer, 'storage', None)
        if self.storage != 'mcap' or st is None:
            return
        if st.chunk.msgs:                       # rosbags' McapWriter: write the pending chunk
            st.close_chunk()
        st.bio.flush()

    def close(self):
        if not self.closed:
            self.closed = True
            self.writer.close()


def main(argv=None) -> int:
    args = parse_args(sys.argv[1:] if argv is None else argv)
    out = pathlib.Path(args.dir)
    if out.exists():
        print(f'record.py: output folder {out} already exists; nothing overwritten '
              f'(choose a new folder)', file=sys.stderr)
        return 2
    if not out.parent.is_dir():
        print(f'record.py: parent folder {out.parent} does not exist', file=sys.stderr)
        return 2

    import rclpy
    from rclpy.executors import ExternalShutdownException
    from rclpy.node import Node
    from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy

    rclpy.init()
    node = Node('recorder')
    bag = BagRecorder(out, args.storage)
    wanted = set(args.topics)
    subs = {}
    code = 0

    def qos_for(topic):
        infos = node.get_publishers_info_by_topic(topic)
        best_effort = any(i.qos_profile.reliability == ReliabilityPolicy.BEST_EFFORT for i in infos)
        latched = infos and all(i.qos_profile.durability == DurabilityPolicy.TRANSIENT_LOCAL for i in infos)
        return QoSProfile(
            depth=100,
            reliability=ReliabilityPolicy.BEST_EFFORT if best_effort else ReliabilityPolicy.RELIABLE,
            durability=DurabilityPolicy.TRANSIENT_LOCAL if latched else DurabilityPolicy.VOLATILE)

    def discover():
        for topic, types in node.get_topic_names_and_types():
            if topic in wanted and topic not in subs and types:
                if not node.get_publishers_info_by_topic(topic):
                    continue
                ros_type = types[0]
                bag.add(topic, ros_type)

                def cb(data, topic=topic):
                    bag.write(topic, time.time_ns(), data)
                subs[topic] = node.create_subscription(get_message(ros_type), topic, cb,
                                                       qos_for(topic), raw=True)
                node.get_logger().info(f'recording {topic} [{ros_type}]')

    discover()
    node.create_timer(0.25, discover)
    if args.storage == 'mcap' and args.flush > 0:
        node.create_timer(args.flush, bag.flush)
    t_end = time.monotonic() + args.duration if args.duration > 0 else None
    try:
        while rclpy.ok():
            rclpy.spin_once(node, timeout_sec=0.1)
            if t_end is not None and time.monotonic() >= t_end:
                break
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    except Exception as e:  # noqa: BLE001 - report, then close the bag
        print(f'record.py: error while recording: {e}', file=sys.stderr)
        code = 1
    finally:
        bag.close()
        total = sum(bag.counts.values())
        print(f'record.py: bag {out} closed, {total} messages on {len(bag.counts)} topics', flush=True)
        if args.summary:
            pathlib.Path(args.summary).write_text(json.dumps(bag.counts, indent=2))
        node.destroy_node()
        rclpy.try_shutdown()
    return code


if __name__ == '__main__':
    raise SystemExit(main())
