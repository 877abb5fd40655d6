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

Recovering a bag whose recorder was killed (SIGKILL, power loss)::

    scripts/record.py --recover DIR NEW_DIR

A killed recorder leaves ``DIR/DIR.mcap`` without its summary section and no
``metadata.yaml``: rosbags' AnyReader and ``ros2 bag`` refuse it. Every chunk written
before the kill is intact (the recorder writes its pending chunk every ``--flush`` s, 1 s
by default, so at most the last ``--flush`` s are lost). ``--recover`` reads the file
with the ``mcap`` package's stream reader up to the torn end (schemas, channels and
the messages of every complete chunk) and writes them into a new, closed rosbag2 bag
``NEW_DIR`` (mcap; ``DIR`` is only read), printing the messages recovered per topic.

Security: message types come from the graph; only names of the form
``package/msg/Type`` are imported (``get_message``), nothing is evaluated.
"""
from __future__ import annotations

import argparse
import json
import os
import pathlib
import re
import sys
import time

TYPE_NAME = re.compile(r'^[A-Za-z][A-Za-z0-9_]*/msg/[A-Za-z][A-Za-z0-9_]*$')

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
    ap.add_argument('dir', help='output bag folder (must not exist); with --recover the killed bag')
    ap.add_argument('--recover', metavar='NEW_DIR', default='',
                    help='recover the killed mcap bag DIR into the new bag NEW_DIR, then exit')
    ap.add_argument('--topics', nargs='+', default=list(CONTRACT_TOPICS))
    ap.add_argument('--storage', choices=('mcap', 'sqlite3'), default='mcap')
    ap.add_argument('--duration', type=float, default=0.0, help='stop after S seconds (0: until signalled)')
    ap.add_argument('--flush', type=float, default=1.0, help='mcap: write the pending chunk every S seconds')
    ap.add_argument('--summary', default='', help='write per-topic message counts here (JSON) on close')
    return ap.parse_args(argv)


def get_message(ros_type: str):
    """'sensor_msgs/msg/Image' -> the rclpy message class (ValueError for anything not
    of the form package/msg/Type: the name comes from the graph)."""
    import importlib
    if not TYPE_NAME.match(ros_type):
        raise ValueError(f'not a message type name: {ros_type!r}')
    pkg, kind, name = ros_type.split('/')
    cls = getattr(importlib.import_module(f'{pkg}.{kind}'), name, None)
    if cls is None or not hasattr(cls, 'get_fields_and_field_types'):
        raise ValueError(f'{ros_type!r} is not a message type')
    return cls


def recover(src: pathlib.Path, dst: pathlib.Path) -> dict[str, int]:
    """Messages of the killed mcap bag ``src`` (a folder or its .mcap file) up to the
    last complete chunk, written into the new rosbag2 bag ``dst``. Returns the counts
    per topic. Raises FileNotFoundError / FileExistsError / ValueError with the reason."""
    from mcap.stream_reader import StreamReader
    from rosbags.rosbag2 import StoragePlugin, Writer
    from rosbags.typesys import Stores, get_typestore
    files = sorted(src.glob('*.mcap')) if src.is_dir() else [src]
    if not files or not files[0].is_file():
        raise FileNotFoundError(f'{src}: no .mcap file')
    if dst.exists():
        raise FileExistsError(f'{dst} already exists; nothing overwritten (choose a new folder)')
    typestore = get_typestore(Stores.ROS2_JAZZY)
    schemas, channels, counts = {}, {}, {}
    writer = Writer(dst, version=9, storage_plugin=StoragePlugin.MCAP)
    writer.open()
    conns = {}
    try:
        for f in files:
            with open(f, 'rb') as fh:
                try:
                    for rec in StreamReader(fh, skip_magic=False).records:
                        kind = type(rec).__name__
                        if kind == 'Schema':
                            schemas[rec.id] = rec.name
                        elif kind == 'Channel':
                            channels[rec.id] = (rec.topic, schemas.get(rec.schema_id, ''))
                        elif kind == 'Message' and rec.channel_id in channels:
                            topic, msgtype = channels[rec.channel_id]
                            if topic not in conns:
                                if not TYPE_NAME.match(msgtype):
                                    raise ValueError(f'{topic}: bad type name {msgtype!r}')
                                conns[topic] = writer.add_connection(topic, msgtype, typestore=typestore)
                                counts[topic] = 0
                            writer.write(conns[topic], rec.log_time, rec.data)
                            counts[topic] += 1
                except Exception:  # noqa: BLE001 - the torn end of a killed recorder's file
                    pass
    finally:
        writer.close()
    return counts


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
    if args.recover:
        try:
            counts = recover(out, pathlib.Path(args.recover))
        except (OSError, ValueError) as e:
            print(f'record.py: cannot recover {out}: {e}', file=sys.stderr)
            return 2
        print(f'record.py: recovered {sum(counts.values())} messages on {len(counts)} topics '
              f'into {args.recover}: {json.dumps(counts)}', flush=True)
        return 0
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

    from needle_model.edge import localhost_defaults, tune_malloc
    localhost_defaults()            # this host only, unless the environment says otherwise
    tune_malloc()                   # image-sized buffers from the heap, reused
    rclpy.init()
    node = Node('recorder')
    bag = BagRecorder(out, args.storage)
    wanted = set(args.topics)
    subs = {}
    skipped = set()
    code = 0

    def qos_for(topic, ros_type=''):
        infos = node.get_publishers_info_by_topic(topic)
        best_effort = any(i.qos_profile.reliability == ReliabilityPolicy.BEST_EFFORT for i in infos)
        latched = infos and all(i.qos_profile.durability == DurabilityPolicy.TRANSIENT_LOCAL for i in infos)
        return QoSProfile(
            # the messages this process may fall behind by: 100 images (3 s at 30 Hz, 30
            # MB), 1000 of anything else (10 s of the driver's 100 Hz streams; a depth of
            # 100 lost 77-88 of each in a 2-minute soak on a slow host, the recorder more
            # than 1 s behind for a while, and none of the 30 Hz ones)
            depth=100 if ros_type.endswith('/Image') else 1000,
            reliability=ReliabilityPolicy.BEST_EFFORT if best_effort else ReliabilityPolicy.RELIABLE,
            durability=DurabilityPolicy.TRANSIENT_LOCAL if latched else DurabilityPolicy.VOLATILE)

    def discover():
        for topic, types in node.get_topic_names_and_types():
            if topic in wanted and topic not in subs and topic not in skipped and types:
                if not node.get_publishers_info_by_topic(topic):
                    continue
                ros_type = types[0]
                try:
                    msg_class = get_message(ros_type)
                except (ImportError, ValueError) as e:
                    skipped.add(topic)
                    node.get_logger().error(f'{topic}: not recorded: {e}')
                    continue
                bag.add(topic, ros_type)

                def cb(data, topic=topic):
                    bag.write(topic, time.time_ns(), data)
                subs[topic] = node.create_subscription(msg_class, topic, cb,
                                                       qos_for(topic, ros_type), raw=True)
                node.get_logger().info(f'recording {topic} [{ros_type}]')

    from std_srvs.srv import Trigger

    def on_stats(_req, resp):
        """~/stats: messages written so far per topic (JSON), for scripts/soak.py."""
        resp.success = True
        resp.message = json.dumps({'node': 'recorder', 'pid': os.getpid(), 'time': time.time(),
                                   'recorded': dict(bag.counts)})
        return resp
    node.create_service(Trigger, '~/stats', on_stats)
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
        if rclpy.ok():
            print(f'record.py: error while recording: {e}', file=sys.stderr)
            code = 1
        # else: a SIGINT / SIGTERM shut the context down while a callback was calling into
        # it (the discovery poll: 'rcl node's context is invalid', once in a CI run): that
        # is the stop asked for, and the bag is closed as in any stop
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
