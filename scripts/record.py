#!/usr/bin/env python3
"""Record cell topics to a real rosbag2 bag (rosbags writer, serialized messages).

    scripts/record.py [--topics T ...] [--storage mcap|sqlite3] [--compression none|zstd|lz4]
                      [--image-every N] [--duration S] [--flush S] [--summary FILE] BAG

A recorder node subscribes raw (serialized CDR, no deserialisation) to every requested
topic as soon as it appears on the graph, with a QoS that matches its publishers
(best effort for sensor streams, transient local for latched state), and writes each
message with its receive time. ``BAG`` must not exist (nothing is overwritten). The
bag is closed in every exit path (end of --duration, SIGINT, SIGTERM, an error), so
``metadata.yaml`` is written and ``ros2 bag info`` / rosbags' AnyReader read it. With
mcap, the pending chunk is also written out every ``--flush`` seconds, so a recorder
killed with SIGKILL leaves a file readable up to its last chunk (docs/graph.md, recovering a bag).

QoS: each topic's ``offered_qos_profiles`` are those its publishers offer on the graph
when the recorder subscribes (``get_publishers_info_by_topic``, one profile per
publisher), written as rosbag2 Jazzy writes them: a YAML list in ``metadata.yaml``
(metadata version 9: policy names such as ``reliable``, ``transient_local``) and the
same list as a YAML string in the mcap channel metadata / the sqlite3 topics table.
Durations are the graph's (``sec: 9223372036, nsec: 854775807``: infinite). DDS
discovery does not carry a publisher's history and depth: Fast DDS reports them as
``history: unknown, depth: 0``, and so they are recorded, as ``ros2 bag record`` does
(scripts/replay.py chooses the depth for those).

Compression (``--compression``): with mcap, zstd (level 1: ``ZSTD_LEVEL``) or lz4
compression of each chunk, the mcap format's own (what rosbag2's mcap plugin writes with
its ``compression`` storage option; every mcap reader, ``ros2 bag`` included,
decompresses it); the bag stays a plain ``.mcap`` file, every flushed chunk readable and
``--recover`` unchanged. With sqlite3, zstd compresses each message (rosbag2's
``compression_mode: message``, read by ``ros2 bag`` with its zstd plugin); lz4 is
refused there (rosbag2 has no lz4 compressor). zstd is the one to take: on the cell's
images it makes the bag 0.44 of its size for 3.6 % of a core more (bench/record.json).

Decimation (``--image-every N``): of the camera topics (sensor_msgs Image,
CompressedImage, CameraInfo) only every Nth frame is written, the frame decided by the
header stamp for all the cameras of a rig at once (the topics under one namespace, e.g.
``/stereo``: left and right images and their camera_info): a stereo pair is written
whole or not at all, even when a message of it is lost on the way. The other topics
are written whole. Messages left out are counted (``~/stats`` ``decimated``).

Default topics: the cell's contract topics (README topic table) and the model update's
RViz markers. Exit codes: 0 done, 2 bad arguments (e.g. BAG exists), 1 an error while
recording.

Recovering a bag whose recorder was killed (SIGKILL, power loss)::

    scripts/record.py BAG --recover NEW_BAG

A killed recorder leaves ``BAG/BAG.mcap`` without its summary section and no
``metadata.yaml``: rosbags' AnyReader and ``ros2 bag`` refuse it. Every chunk written
before the kill is intact (the recorder writes its pending chunk every ``--flush`` s, 1 s
by default, so at most the last ``--flush`` s are lost). ``--recover`` reads the file
with the ``mcap`` package's stream reader up to the torn end (schemas, channels with
their offered QoS, and the messages of every complete chunk, compressed or not) and
writes them into a new, closed, uncompressed rosbag2 bag ``NEW_BAG`` (mcap; ``BAG`` is
only read), printing the messages recovered per topic.

Security: message types come from the graph; only names of the form
``package/msg/Type`` are imported (``get_message``), nothing is evaluated.
"""

from __future__ import annotations

import argparse
import json
import os
import pathlib
import re
import struct
import sys
import time
from collections import deque

from needle_model.edge import CONTRACT_TOPICS

TYPE_NAME = re.compile(r'^[A-Za-z][A-Za-z0-9_]*/msg/[A-Za-z][A-Za-z0-9_]*$')

#: recorded by default besides the contract topics: RViz markers of the model update
#: (5 Hz) and its entry point (latched, sent once an insertion: the contract topics are the
#: streams the soak's window waits for)
EXTRA_TOPICS = ('/needle/model/markers', '/needle/model/entry')
DEFAULT_TOPICS = CONTRACT_TOPICS + EXTRA_TOPICS
COMPRESSIONS = ('none', 'zstd', 'lz4')
#: the camera topics --image-every decimates (a frame = the messages of one header stamp)
CAMERA_TYPES = ('sensor_msgs/msg/Image', 'sensor_msgs/msg/CompressedImage', 'sensor_msgs/msg/CameraInfo')
#: messages of the cameras of one rig within this of each other are one frame (s; the
#: stereo tracker's default pairing tolerance)
FRAME_TOLERANCE_S = 0.002


def _image_every(text: str) -> int:
    try:
        n = int(text)
    except ValueError:
        n = 0
    if n < 1:
        raise argparse.ArgumentTypeError(f'{text!r}: allowed an integer >= 1 (1: every image)')
    return n


def build_parser() -> argparse.ArgumentParser:
    """The command line (the docstring's forms; tested against them)."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument(
        'dir', metavar='BAG', help='output bag folder (must not exist); with --recover the killed bag'
    )
    ap.add_argument(
        '--recover',
        metavar='NEW_BAG',
        default='',
        help='recover the killed mcap bag BAG into the new bag NEW_BAG, then exit '
        '(scripts/record.py BAG --recover NEW_BAG)',
    )
    ap.add_argument('--topics', nargs='+', default=list(DEFAULT_TOPICS))
    ap.add_argument('--storage', choices=('mcap', 'sqlite3'), default='mcap')
    ap.add_argument(
        '--compression',
        choices=COMPRESSIONS,
        default='none',
        help='mcap: chunk compression (zstd or lz4); sqlite3: zstd per message',
    )
    ap.add_argument(
        '--image-every',
        type=_image_every,
        default=1,
        metavar='N',
        help='keep every Nth frame of the camera topics (a stereo pair and its camera_info whole); 1: all',
    )
    ap.add_argument('--duration', type=float, default=0.0, help='stop after S seconds (0: until signalled)')
    ap.add_argument('--flush', type=float, default=1.0, help='mcap: write the pending chunk every S seconds')
    ap.add_argument('--summary', default='', help='write per-topic message counts here (JSON) on close')
    return ap


def parse_args(argv):
    return build_parser().parse_args(argv)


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


# --------------------------------------------------------------------------- QoS


def _duration(ns: int):
    from rosbags.interfaces import QosTime

    ns = int(ns)
    return QosTime(ns // 1_000_000_000, ns % 1_000_000_000)


def _policy(enum, value):
    try:
        return enum(int(value))
    except (TypeError, ValueError):
        return enum.UNKNOWN


def offered_qos(profile):
    """An rclpy QoSProfile (a publisher's, from ``get_publishers_info_by_topic``) as
    rosbags' ``Qos``: every policy as the graph reports it (the enum values of rmw,
    rclpy and rosbags are the same numbers), durations split into sec / nsec."""
    from rosbags.interfaces import Qos, QosDurability, QosHistory, QosLiveliness, QosReliability

    return Qos(
        _policy(QosHistory, profile.history),
        int(profile.depth),
        _policy(QosReliability, profile.reliability),
        _policy(QosDurability, profile.durability),
        _duration(profile.deadline.nanoseconds),
        _duration(profile.lifespan.nanoseconds),
        _policy(QosLiveliness, profile.liveliness),
        _duration(profile.liveliness_lease_duration.nanoseconds),
        bool(profile.avoid_ros_namespace_conventions),
    )


# --------------------------------------------------------------------------- decimation


def header_stamp_ns(data) -> int | None:
    """The header stamp (ns) of a serialized message that starts with a std_msgs/Header
    (Image, CompressedImage, CameraInfo), read from the CDR bytes: the 4-byte
    encapsulation header (its second byte 1: little endian), then sec (int32), nanosec
    (uint32). None if the bytes are too short to hold it."""
    if len(data) < 12:
        return None
    sec, nsec = struct.unpack_from('<iI' if data[1] & 1 else '>iI', data, 4)
    return sec * 1_000_000_000 + nsec


class ImageDecimator:
    """``--image-every N``: which camera messages are written.

    A frame is the set of camera messages of one rig (the topics under one namespace:
    ``/stereo/left/image_raw`` and ``/stereo/right/camera_info`` are both of rig
    ``/stereo``) whose header stamps are within ``tolerance_ns`` of each other; the
    first message of a new frame decides for the whole frame (every Nth frame of the rig
    is kept, the first one seen included), the others follow that decision. So a pair
    is kept whole or dropped whole whatever order its messages come in, and a message
    lost on the way does not shift the others' phase. Other topics are always kept."""

    def __init__(self, every: int, tolerance_ns: int = int(FRAME_TOLERANCE_S * 1e9), memory: int = 64):
        self.every = int(every)
        self.tolerance_ns = int(tolerance_ns)
        self.memory = memory
        self.rigs: dict[str, str] = {}  # camera topic -> rig
        self.frames: dict[str, deque] = {}  # rig -> recent (stamp ns, keep)
        self.count: dict[str, int] = {}  # rig -> frames seen
        self.dropped: dict[str, int] = {}  # topic -> messages left out

    @staticmethod
    def rig_of(topic: str) -> str:
        """'/stereo/left/image_raw' -> '/stereo' (the camera's namespace's parent)."""
        return topic.rsplit('/', 2)[0] if topic.count('/') >= 2 else ''

    def add(self, topic: str, ros_type: str) -> None:
        if self.every > 1 and ros_type in CAMERA_TYPES:
            rig = self.rig_of(topic)
            self.rigs[topic] = rig
            self.frames.setdefault(rig, deque(maxlen=self.memory))
            self.count.setdefault(rig, 0)
            self.dropped.setdefault(topic, 0)

    def keep(self, topic: str, data) -> bool:
        rig = self.rigs.get(topic)
        if rig is None:
            return True
        stamp = header_stamp_ns(data)
        if stamp is None:
            return True  # not ours to judge: written
        frames = self.frames[rig]
        decision = next((d for t, d in reversed(frames) if abs(t - stamp) <= self.tolerance_ns), None)
        if decision is None:  # a new frame of this rig
            decision = self.count[rig] % self.every == 0
            self.count[rig] += 1
            frames.append((stamp, decision))
        if not decision:
            self.dropped[topic] += 1
        return decision


# --------------------------------------------------------------------------- writing

#: zstd level of the mcap chunks: on the cell's rendered, noisy 640x480 mono8 images, level
#: 1 compresses a 1 MiB chunk to 0.43 at ~330 MB/s, level 3 (the zstd and rosbags default)
#: to 0.48 at ~95 MB/s, lz4 to 0.83 at ~300 MB/s (one core of this host; bench/record.json
#: has the whole runs)
ZSTD_LEVEL = 1


def _chunk_writer(codec: str):
    """rosbags' mcap storage writer whose chunks are compressed with ``codec`` (zstd at
    ZSTD_LEVEL, or lz4 in the LZ4 frame format the mcap specification asks for); the
    chunk record names its compression, so any mcap reader decompresses it."""
    from rosbags.rosbag2.storage_mcap import McapWriter

    if codec == 'lz4':
        from lz4.frame import compress
    else:
        if sys.version_info >= (3, 14):
            from compression import zstd
        else:  # rosbags' own dependency before 3.14
            from backports import zstd

        def compress(data: bytes) -> bytes:
            return zstd.compress(data, level=ZSTD_LEVEL)

    class ChunkCompressedMcapWriter(McapWriter):
        def __init__(self, path, compression):
            super().__init__(path, compression)
            self.compression, self.compressor = codec, compress

    return ChunkCompressedMcapWriter


def options_problem(storage: str, compression: str) -> str:
    """'' if rosbag2 reads a ``storage`` bag with ``compression``, else why not (lz4 is an
    mcap chunk compression: sqlite3 bags take zstd per message or none). start_cell
    asks this before it starts the recorder."""
    if storage not in ('mcap', 'sqlite3'):
        return f'--storage {storage!r}: allowed mcap, sqlite3'
    if compression not in COMPRESSIONS:
        return f'--compression {compression!r}: allowed {", ".join(COMPRESSIONS)}'
    if storage == 'sqlite3' and compression == 'lz4':
        return (
            '--compression lz4 is an mcap chunk compression; with --storage sqlite3 '
            'allowed zstd (per message) or none'
        )
    return ''


def open_writer(path: pathlib.Path, storage: str, compression: str = 'none'):
    """An open rosbags Writer (rosbag2 version 9) of ``storage`` with ``compression``
    (ValueError for a combination rosbag2 cannot read: ``options_problem``)."""
    from rosbags.rosbag2 import CompressionFormat, CompressionMode, StoragePlugin, Writer

    why = options_problem(storage, compression)
    if why:
        raise ValueError(why)
    plugin = StoragePlugin.MCAP if storage == 'mcap' else StoragePlugin.SQLITE3
    writer = Writer(path, version=9, storage_plugin=plugin)
    if storage == 'mcap' and compression != 'none':
        writer.STORAGE_PLUGINS = {**Writer.STORAGE_PLUGINS, StoragePlugin.MCAP: _chunk_writer(compression)}
    elif compression == 'zstd':  # sqlite3: rosbags' zstd per message (rosbag2's mode)
        writer.set_compression(CompressionMode.MESSAGE, CompressionFormat.ZSTD)
    writer.open()
    return writer


class BadBag(ValueError):
    """A bag this tool will not take further (the reason in the message)."""


def recover(src: pathlib.Path, dst: pathlib.Path) -> dict[str, int]:
    """Messages of the killed mcap bag ``src`` (a folder or its .mcap file) up to the
    last complete chunk, written into the new rosbag2 bag ``dst`` with the offered QoS
    of their channels. Returns the counts per topic. Raises FileNotFoundError /
    FileExistsError / ValueError with the reason."""
    from mcap.stream_reader import StreamReader
    from rosbags.rosbag2.metadata import parse_qos
    from rosbags.typesys import Stores, get_typestore

    files = sorted(src.glob('*.mcap')) if src.is_dir() else [src]
    if not files or not files[0].is_file():
        raise FileNotFoundError(f'{src}: no .mcap file')
    if dst.exists():
        raise FileExistsError(f'{dst} already exists; nothing overwritten (choose a new folder)')
    typestore = get_typestore(Stores.ROS2_JAZZY)
    schemas, channels, counts = {}, {}, {}
    writer = open_writer(dst, 'mcap')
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
                            channels[rec.id] = (
                                rec.topic,
                                schemas.get(rec.schema_id, ''),
                                rec.metadata.get('offered_qos_profiles', ''),
                            )
                        elif kind == 'Message' and rec.channel_id in channels:
                            topic, msgtype, qos_text = channels[rec.channel_id]
                            if topic not in conns:
                                if not TYPE_NAME.match(msgtype):
                                    raise BadBag(f'{topic}: bad type name {msgtype!r}')
                                try:
                                    qos = parse_qos(qos_text)
                                except Exception:  # noqa: BLE001 - a torn or foreign QoS string
                                    qos = []
                                conns[topic] = writer.add_connection(
                                    topic, msgtype, typestore=typestore, offered_qos_profiles=qos
                                )
                                counts[topic] = 0
                            writer.write(conns[topic], rec.log_time, rec.data)
                            counts[topic] += 1
                except BadBag:
                    raise
                except Exception:  # noqa: BLE001 - the torn end of a killed recorder's file
                    pass
    finally:
        writer.close()
    return counts


class BagRecorder:
    """The recording part of the node: connections, decimation, writes, flushes, close."""

    def __init__(self, path: pathlib.Path, storage: str, compression: str = 'none', image_every: int = 1):
        from rosbags.typesys import Stores, get_typestore

        self.typestore = get_typestore(Stores.ROS2_JAZZY)
        self.writer = open_writer(path, storage, compression)
        self.storage = storage
        self.decimator = ImageDecimator(image_every)
        self.connections = {}
        self.counts: dict[str, int] = {}
        self.closed = False

    def add(self, topic: str, ros_type: str, offered_qos_profiles=()):
        """ros_type like 'sensor_msgs/msg/Image'; offered_qos_profiles: rosbags ``Qos``
        (``offered_qos``), one per publisher."""
        self.connections[topic] = self.writer.add_connection(
            topic, ros_type, typestore=self.typestore, offered_qos_profiles=list(offered_qos_profiles)
        )
        self.counts[topic] = 0
        self.decimator.add(topic, ros_type)

    def write(self, topic: str, t_ns: int, data: bytes):
        if self.decimator.keep(topic, data):
            self.writer.write(self.connections[topic], t_ns, data)
            self.counts[topic] += 1

    @property
    def decimated(self) -> dict[str, int]:
        """Messages left out by --image-every, per camera topic."""
        return dict(self.decimator.dropped)

    def flush(self):
        st = getattr(self.writer, 'storage', None)
        if self.storage != 'mcap' or st is None:
            return
        if st.chunk.msgs:  # rosbags' McapWriter: write the pending chunk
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
        print(
            f'record.py: recovered {sum(counts.values())} messages on {len(counts)} topics '
            f'into {args.recover}: {json.dumps(counts)}',
            flush=True,
        )
        return 0
    if out.exists():
        print(
            f'record.py: output folder {out} already exists; nothing overwritten (choose a new folder)',
            file=sys.stderr,
        )
        return 2
    if not out.parent.is_dir():
        print(f'record.py: parent folder {out.parent} does not exist', file=sys.stderr)
        return 2
    why = options_problem(args.storage, args.compression)
    if why:
        print(f'record.py: {why}', file=sys.stderr)
        return 2

    import rclpy
    from rclpy.executors import ExternalShutdownException
    from rclpy.node import Node
    from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy

    from needle_model.edge import localhost_defaults, tune_malloc

    localhost_defaults()  # this host only, unless the environment says otherwise
    tune_malloc()  # image-sized buffers from the heap, reused
    rclpy.init()
    node = Node('recorder')
    bag = BagRecorder(out, args.storage, args.compression, args.image_every)
    wanted = set(args.topics)
    subs = {}
    skipped = set()
    code = 0

    def qos_for(infos, ros_type=''):
        best_effort = any(i.qos_profile.reliability == ReliabilityPolicy.BEST_EFFORT for i in infos)
        latched = infos and all(i.qos_profile.durability == DurabilityPolicy.TRANSIENT_LOCAL for i in infos)
        return QoSProfile(
            # the messages this process may fall behind by: 100 images (3 s at 30 Hz, 30
            # MB), 1000 of anything else (10 s of the driver's 100 Hz streams; a depth of
            # 100 lost 77-88 of each in a 2-minute soak on a slow host, the recorder more
            # than 1 s behind for a while, and none of the 30 Hz ones)
            depth=100 if ros_type.endswith('/Image') else 1000,
            reliability=ReliabilityPolicy.BEST_EFFORT if best_effort else ReliabilityPolicy.RELIABLE,
            durability=DurabilityPolicy.TRANSIENT_LOCAL if latched else DurabilityPolicy.VOLATILE,
        )

    def discover():
        for topic, types in node.get_topic_names_and_types():
            if topic in wanted and topic not in subs and topic not in skipped and types:
                infos = node.get_publishers_info_by_topic(topic)
                if not infos:
                    continue
                ros_type = types[0]
                try:
                    msg_class = get_message(ros_type)
                except (ImportError, ValueError) as e:
                    skipped.add(topic)
                    node.get_logger().error(f'{topic}: not recorded: {e}')
                    continue
                # the publishers' own offers, as ros2 bag record keeps them (replay uses them)
                bag.add(topic, ros_type, [offered_qos(i.qos_profile) for i in infos])

                def cb(data, topic=topic):
                    bag.write(topic, time.time_ns(), data)

                subs[topic] = node.create_subscription(
                    msg_class, topic, cb, qos_for(infos, ros_type), raw=True
                )
                node.get_logger().info(f'recording {topic} [{ros_type}]')

    from std_srvs.srv import Trigger

    def on_stats(_req, resp):
        """~/stats: messages written so far per topic (JSON), for scripts/soak.py; and
        the camera messages --image-every left out."""
        resp.success = True
        resp.message = json.dumps(
            {
                'node': 'recorder',
                'pid': os.getpid(),
                'time': time.time(),
                'recorded': dict(bag.counts),
                'decimated': bag.decimated,
            }
        )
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
        left_out = sum(bag.decimated.values())
        print(
            f'record.py: bag {out} closed, {total} messages on {len(bag.counts)} topics'
            + (
                f' ({left_out} camera messages left out by --image-every {args.image_every})'
                if args.image_every > 1
                else ''
            ),
            flush=True,
        )
        if args.summary:
            pathlib.Path(args.summary).write_text(json.dumps(bag.counts, indent=2))
        node.destroy_node()
        rclpy.try_shutdown()
    return code


if __name__ == '__main__':
    raise SystemExit(main())
