#!/usr/bin/env python3
"""Replay a rosbag2 bag into a ROS 2 graph, with each topic's recorded QoS and timing.

    scripts/replay.py BAG [--rate R] [--topics T ...] [--start S] [--clock] [--loop]
                          [--wait-for-subscribers [T ...]] [--wait-timeout S]

``BAG`` is a rosbag2 bag folder (mcap or sqlite3, compressed or not; what
scripts/record.py or ``ros2 bag record`` write), or a single ``.mcap`` file. Every
message is published as it was recorded, serialized (the bytes of the bag, no
deserialisation), at its recorded time: bag time ``start + S`` is now, and ``R``
seconds of bag time pass each second (``--rate 2``: twice as fast). ``--topics``
replays only those (each must be in the bag); ``--loop`` starts again at ``S`` after
the end, until Ctrl+C.

QoS: each topic is offered with its recorded profile (``offered_qos_profiles`` of the
bag's metadata, one per original publisher): reliable if a recorded publisher was,
transient local if one was (so every subscriber that matched an original publisher
matches the replay; the latched ``/needle/target`` is latched again), deadline,
lifespan and liveliness as recorded when the publishers agree. History and depth as
recorded when the bag has them; DDS discovery does not carry them (a bag of
scripts/record.py or ``ros2 bag record`` on Fast DDS says ``history: unknown``), so
then keep-last 1 for a transient-local topic (a latched topic's state is its newest
value) and 10 otherwise (rosbag2's own default). A topic without recorded QoS (a bag
of another tool) gets the sensor-data profile if it is a sensor type (images,
camera_info, point clouds, scans, IMU) and reliable, volatile, keep-last 10 otherwise.

Clock (``--clock``): ``/clock`` (rosgraph_msgs/Clock) is published ``--clock-rate``
times a second with the bag time being replayed, never ahead of the next message, so
that nodes started with ``use_sim_time:=true`` run on the bag's time; a ``/clock`` of
the bag itself is then not replayed. Bag time is the recorder's receive time (what
scripts/record.py writes), a little after the messages' header stamps.

``--wait-for-subscribers``: before the first message, wait until each listed topic
(without a list: every replayed topic) has a matched subscriber, at most
``--wait-timeout`` s: the first messages of a volatile topic published before a
subscriber has matched are lost to it. At the end, the reliable publishers are given
up to 2 s to have their last messages acknowledged.

Exit codes: 0 the bag replayed to its end; 1 no subscriber within --wait-timeout;
2 bad arguments, a missing or unreadable bag, an unknown topic, a message type not
installed here; 130 Ctrl+C (SIGINT); 143 SIGTERM.
"""

from __future__ import annotations

import argparse
import pathlib
import signal
import sys
import time
from collections.abc import Callable, Iterable

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / 'scripts'))

EXIT_OK, EXIT_NO_SUBSCRIBER, EXIT_BAD, EXIT_SIGINT, EXIT_SIGTERM = 0, 1, 2, 130, 143
#: types offered the sensor-data QoS when a bag records none
SENSOR_TYPES = (
    'sensor_msgs/msg/Image',
    'sensor_msgs/msg/CompressedImage',
    'sensor_msgs/msg/CameraInfo',
    'sensor_msgs/msg/PointCloud2',
    'sensor_msgs/msg/LaserScan',
    'sensor_msgs/msg/Imu',
)
CLOCK_TOPIC = '/clock'
#: rosbag2's default depth, for a topic whose history the bag does not know
DEFAULT_DEPTH = 10
#: the end of the run: how long reliable publishers may take to have everything acknowledged (s)
FLUSH_S = 2.0
INFINITE_NS = 9223372036854775807  # RMW_DURATION_INFINITE: sec 9223372036, nsec 854775807


class BagProblem(Exception):
    """A bag that cannot be replayed (the reason, for the user, in the message)."""


class Stop(Exception):
    """SIGTERM: the replay ends with this exit code."""

    def __init__(self, code: int):
        super().__init__(code)
        self.code = code


def _positive(kind: str, lo: float, hi: float):
    def check(text: str) -> float:
        try:
            v = float(text)
        except ValueError:
            v = float('nan')
        if not (lo < v <= hi):
            raise argparse.ArgumentTypeError(f'{text!r}: allowed {kind} in ({lo:g}, {hi:g}]')
        return v

    return check


def _non_negative(text: str) -> float:
    try:
        v = float(text)
    except ValueError:
        v = float('nan')
    if not v >= 0.0 or v == float('inf'):
        raise argparse.ArgumentTypeError(f'{text!r}: allowed seconds >= 0')
    return v


def build_parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(
        description=__doc__.splitlines()[0],
        formatter_class=argparse.RawDescriptionHelpFormatter,
        epilog=__doc__[__doc__.index('Exit codes') :],
    )
    ap.add_argument('bag', metavar='BAG', help='rosbag2 bag folder (or a .mcap file)')
    ap.add_argument(
        '--rate',
        type=_positive('a rate', 0.0, 100.0),
        default=1.0,
        help='bag seconds per wall second (default 1)',
    )
    ap.add_argument('--topics', nargs='+', default=None, metavar='T', help='only these topics')
    ap.add_argument(
        '--start', type=_non_negative, default=0.0, metavar='S', help='start S seconds into the bag'
    )
    ap.add_argument('--clock', action='store_true', help='publish /clock with the bag time')
    ap.add_argument(
        '--clock-rate',
        type=_positive('a rate', 0.0, 10000.0),
        default=100.0,
        metavar='HZ',
        help='/clock messages per wall second (default 100)',
    )
    ap.add_argument('--loop', action='store_true', help='start again after the end, until Ctrl+C')
    ap.add_argument(
        '--wait-for-subscribers',
        nargs='*',
        default=None,
        metavar='T',
        help='wait for a subscriber on these topics (none listed: every replayed one)',
    )
    ap.add_argument('--wait-timeout', type=_positive('seconds', 0.0, 3600.0), default=30.0, metavar='S')
    return ap


# --------------------------------------------------------------------------- the bag


def open_bag(path: pathlib.Path):
    """An open rosbags Reader of ``path``; BagProblem with the reason (and what to do)."""
    from rosbags.rosbag2 import Reader

    if not path.exists():
        raise BagProblem(f'{path}: no such bag folder')
    if path.is_dir() and not (path / 'metadata.yaml').is_file():
        if any(path.glob('*.mcap')):
            raise BagProblem(
                f'{path}: no metadata.yaml (the bag of a killed recorder?); recover it '
                f'with: scripts/record.py {path} --recover NEW_BAG'
            )
        raise BagProblem(f'{path}: not a rosbag2 bag (no metadata.yaml)')
    try:
        reader = Reader(path)
        reader.open()
    except Exception as e:  # noqa: BLE001 - whatever the reader says, it is the bag's fault
        raise BagProblem(f'{path}: cannot read the bag: {e}') from None
    return reader


def select(reader, topics: list[str] | None, clock: bool) -> tuple[list, list[str]]:
    """The connections to replay and notes for the user; BagProblem for a topic the bag
    does not have."""
    names = sorted({c.topic for c in reader.connections})
    if topics is not None:
        unknown = [t for t in topics if t not in names]
        if unknown:
            raise BagProblem(f'--topics: {", ".join(unknown)} not in the bag; allowed: {", ".join(names)}')
    conns = [c for c in reader.connections if topics is None or c.topic in topics]
    notes = []
    if clock and any(c.topic == CLOCK_TOPIC for c in conns):
        conns = [c for c in conns if c.topic != CLOCK_TOPIC]
        notes.append(f"the bag's own {CLOCK_TOPIC} is not replayed (--clock publishes it)")
    if not conns:
        raise BagProblem('nothing to replay: no topic left')
    return conns, notes


def _same(values) -> bool:
    return len(set(values)) == 1


def replay_qos(profiles, msgtype: str):
    """The rclpy QoSProfile offered for a topic recorded with the rosbags ``Qos``
    ``profiles`` (one per original publisher; module docstring: the rules)."""
    from rclpy.duration import Duration
    from rclpy.qos import (
        DurabilityPolicy,
        HistoryPolicy,
        LivelinessPolicy,
        QoSProfile,
        ReliabilityPolicy,
        qos_profile_sensor_data,
    )
    from rosbags.interfaces import QosDurability, QosHistory, QosReliability

    if not profiles:
        if msgtype in SENSOR_TYPES:
            return qos_profile_sensor_data
        return QoSProfile(
            depth=DEFAULT_DEPTH, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.VOLATILE
        )
    reliable = any(p.reliability == QosReliability.RELIABLE for p in profiles)
    latched = any(p.durability == QosDurability.TRANSIENT_LOCAL for p in profiles)
    qos = QoSProfile(
        depth=1 if latched else DEFAULT_DEPTH,
        reliability=ReliabilityPolicy.RELIABLE if reliable else ReliabilityPolicy.BEST_EFFORT,
        durability=DurabilityPolicy.TRANSIENT_LOCAL if latched else DurabilityPolicy.VOLATILE,
    )
    if any(p.history == QosHistory.KEEP_ALL for p in profiles):
        qos.history = HistoryPolicy.KEEP_ALL
    elif all(p.history == QosHistory.KEEP_LAST and p.depth > 0 for p in profiles):
        qos.depth = max(p.depth for p in profiles)

    def duration(t):
        ns = t.sec * 1_000_000_000 + t.nsec
        return None if ns <= 0 or ns >= INFINITE_NS else Duration(nanoseconds=ns)

    for name in ('deadline', 'lifespan', 'liveliness_lease_duration'):
        values = [getattr(p, name) for p in profiles]
        if _same(values) and duration(values[0]) is not None:
            setattr(qos, name, duration(values[0]))
    lv = [p.liveliness.name for p in profiles]
    if _same(lv) and lv[0] in ('AUTOMATIC', 'MANUAL_BY_TOPIC'):
        qos.liveliness = LivelinessPolicy[lv[0]]
    return qos


# --------------------------------------------------------------------------- timing


class Player:
    """The recorded timing: bag time ``start_ns`` is the moment ``play`` begins, then
    ``rate`` bag seconds per second of ``now``; ``/clock`` every ``clock_period`` s of
    ``now`` (the bag time then, never past the next message), and the last message's
    time at the end. ``now`` and ``sleep`` are injectable (tests)."""

    def __init__(
        self,
        rate: float = 1.0,
        clock_period: float | None = None,
        now: Callable[[], float] = time.monotonic,
        sleep: Callable[[float], None] = time.sleep,
    ):
        self.rate = float(rate)
        self.clock_period = clock_period
        self.now = now
        self.sleep = sleep

    def play(
        self,
        messages: Iterable[tuple[str, int, bytes]],
        start_ns: int,
        publish: Callable[[str, bytes], None],
        publish_clock: Callable[[int], None] | None = None,
    ) -> int:
        """Publish ``(topic, bag time ns, data)`` in order, each when due; the count."""
        t0 = self.now()
        clock = publish_clock if self.clock_period else None
        next_tick = t0
        last_ns = start_ns
        n = 0
        for topic, t_ns, data in messages:
            due = t0 + (t_ns - start_ns) / (1e9 * self.rate)
            while True:
                t = self.now()
                if clock is not None and t >= next_tick:
                    clock(min(start_ns + int((t - t0) * self.rate * 1e9), t_ns))
                    next_tick += self.clock_period
                    if next_tick <= t:  # late: no burst of missed ticks
                        next_tick = t + self.clock_period
                if t >= due:
                    break
                self.sleep(max(0.0, (min(due, next_tick) if clock is not None else due) - t))
            publish(topic, data)
            last_ns = max(last_ns, t_ns)
            n += 1
        if clock is not None:
            clock(last_ns)
        return n


# --------------------------------------------------------------------------- main


def _on_sigterm(_sig, _frame):
    raise Stop(EXIT_SIGTERM)


def main(argv=None) -> int:
    args = build_parser().parse_args(sys.argv[1:] if argv is None else argv)
    path = pathlib.Path(args.bag)
    try:
        reader = open_bag(path)
    except BagProblem as e:
        print(f'replay.py: {e}', file=sys.stderr)
        return EXIT_BAD
    try:
        return _replay(args, path, reader)
    except BagProblem as e:
        print(f'replay.py: {e}', file=sys.stderr)
        return EXIT_BAD
    finally:
        reader.close()


def _replay(args, path: pathlib.Path, reader) -> int:
    from record import get_message

    conns, notes = select(reader, args.topics, args.clock)
    duration_s = reader.duration / 1e9
    if args.start > duration_s:
        raise BagProblem(f"--start {args.start:g}: allowed 0..{duration_s:.3f} s (the bag's duration)")
    classes = {}
    for c in conns:
        try:
            classes[c.topic] = get_message(c.msgtype)
        except (ImportError, ValueError) as e:
            raise BagProblem(
                f'{c.topic}: type {c.msgtype} is not installed here ({e}); leave the topic out with --topics'
            ) from None
    waits = None
    if args.wait_for_subscribers is not None:
        waits = args.wait_for_subscribers or sorted({c.topic for c in conns})
        unknown = [t for t in waits if t not in classes]
        if unknown:
            raise BagProblem(
                f'--wait-for-subscribers: {", ".join(unknown)} not replayed; allowed: '
                f'{", ".join(sorted(classes))}'
            )

    import rclpy
    from rclpy.qos import QoSProfile, ReliabilityPolicy
    from rclpy.signals import SignalHandlerOptions

    from needle_model.edge import localhost_defaults

    localhost_defaults()  # this host only, unless the environment says otherwise
    signal.signal(signal.SIGTERM, _on_sigterm)
    # Ctrl+C: KeyboardInterrupt, set here: a process started with SIGINT ignored (a
    # background job of a non-interactive shell, and its children) keeps it ignored, and
    # a --loop replay then ran until SIGTERM
    signal.signal(signal.SIGINT, signal.default_int_handler)
    rclpy.init(signal_handler_options=SignalHandlerOptions.NO)
    node = rclpy.create_node('bag_replay')
    pubs = {}
    try:
        for c in conns:
            if c.topic not in pubs:
                qos = replay_qos(getattr(c.ext, 'offered_qos_profiles', []), c.msgtype)
                pubs[c.topic] = node.create_publisher(classes[c.topic], c.topic, qos)
        clock_pub = None
        if args.clock:
            from rosgraph_msgs.msg import Clock

            clock_pub = node.create_publisher(
                Clock, CLOCK_TOPIC, QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE)
            )
        for note in notes:
            print(f'replay.py: {note}', flush=True)
        if waits:
            end = time.monotonic() + args.wait_timeout
            while True:
                missing = [t for t in waits if pubs[t].get_subscription_count() < 1]
                if not missing:
                    break
                if time.monotonic() > end:
                    print(
                        f'replay.py: no subscriber on {", ".join(missing)} after {args.wait_timeout:g} s',
                        file=sys.stderr,
                    )
                    return EXIT_NO_SUBSCRIBER
                time.sleep(0.05)

        def publish(topic, data):
            pubs[topic].publish(data if isinstance(data, bytes) else bytes(data))

        def publish_clock(t_ns):
            m = Clock()
            m.clock.sec, m.clock.nanosec = divmod(int(t_ns), 1_000_000_000)
            clock_pub.publish(m)

        player = Player(args.rate, 1.0 / args.clock_rate if args.clock else None)
        start_ns = reader.start_time + int(round(args.start * 1e9))
        n_msgs = sum(c.msgcount for c in conns)
        print(
            f'replay.py: {path}: {len(pubs)} topics, {n_msgs} messages, {duration_s:.2f} s; from '
            f'{args.start:g} s at rate {args.rate:g}'
            + (', /clock' if args.clock else '')
            + (', looping' if args.loop else ''),
            flush=True,
        )
        by_id = {c.id: c.topic for c in conns}
        while True:
            t0 = time.monotonic()
            try:
                stream = ((by_id[c.id], t, raw) for c, t, raw in reader.messages(conns, start=start_ns))
                n = player.play(stream, start_ns, publish, publish_clock if args.clock else None)
            except (KeyboardInterrupt, Stop):
                raise
            except Exception as e:  # noqa: BLE001 - a chunk the reader cannot read
                raise BagProblem(f'{path}: cannot read the bag: {e}') from None
            print(f'replay.py: {n} messages replayed in {time.monotonic() - t0:.2f} s', flush=True)
            if not args.loop:
                break
        from rclpy.duration import Duration

        end = time.monotonic() + FLUSH_S
        for pub in pubs.values():
            left = end - time.monotonic()
            if left > 0 and pub.qos_profile.reliability == ReliabilityPolicy.RELIABLE:
                pub.wait_for_all_acked(Duration(nanoseconds=int(left * 1e9)))
        return EXIT_OK
    except KeyboardInterrupt:
        print('replay.py: interrupted', file=sys.stderr)
        return EXIT_SIGINT
    except Stop as e:
        print('replay.py: terminated', file=sys.stderr)
        return e.code
    finally:
        node.destroy_node()
        rclpy.try_shutdown()


if __name__ == '__main__':
    raise SystemExit(main())
