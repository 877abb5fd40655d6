"""The rclpy half of the nodes' edge, shared by every node of the cell: a node file
(``*_node.py``, the packages' one rule for where rclpy may be imported), though it is
no node itself. Cores never import it; ``edge`` is the rclpy-free half: message
bytes, poses, files, statistics.

* ``declare``: typed, ranged, described parameters; a bad value stops the start with a
  message naming the parameter and the allowed range (``edge.SetupError``).
  ``refuse_unknown_parameters``: a misspelt key in a parameters file stops the start.
* QoS profiles of the topic contract (ARCHITECTURE.md): ``SENSOR``, ``RELIABLE1``,
  ``LATCHED``; diagnostic levels and ``diagnostic``; ``sec_to_stamp``.
* ``run_node`` (the main() idiom: init, spin, clean shutdown, exit code 2 on a bad
  start, 128 + the signal's number on a start-up a signal ended) and ``make_executor``.
* Reliability: ``NodeStats`` (published counts per topic, refused inputs,
  callback errors; ``~/stats`` service and the final ``needle_cell_stats`` line at
  shutdown), ``guarded`` (a callback that raises logs, publishes a diagnostic and the
  node keeps running), ``Deferred``.

Security: nothing here (or in the nodes) evaluates parameter or message content; the
only files opened from parameters are YAML files checked by ``edge.checked_file`` and
read with ``yaml.safe_load`` (or a SafeLoader subclass).
"""

from __future__ import annotations

import gc
import math
import os
import pathlib
import signal
import sys
import threading
import time
import traceback

import numpy as np
import rclpy
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from rcl_interfaces.msg import FloatingPointRange, IntegerRange, ParameterDescriptor, ParameterType
from rclpy.exceptions import (
    InvalidParameterTypeException,
    InvalidParameterValueException,
    ParameterUninitializedException,
)
from rclpy.executors import ExternalShutdownException, SingleThreadedExecutor
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy, qos_profile_sensor_data
from rclpy.time import Time

from . import jsonsafe
from .edge import STATS_PREFIX, SetupError, gc_pauses, localhost_defaults, rss_mb, tune_malloc
from .startup import exit_code, interrupted_message

SENSOR = qos_profile_sensor_data
RELIABLE1 = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE)
LATCHED = QoSProfile(
    depth=1, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.TRANSIENT_LOCAL
)

OK, WARN, ERROR, STALE = 0, 1, 2, 3
PROFILE_ENV = 'NEEDLE_PROFILE'
#: ``0``: ``run_node`` leaves the garbage collector as Python sets it (no freeze)
GC_FREEZE_ENV = 'NEEDLE_GC_FREEZE'
#: executor of ``run_node``: ``events`` (rclpy.experimental.EventsExecutor, C++ dispatch)
#: or ``single`` (rclpy's SingleThreadedExecutor); see ``make_executor``
EXECUTOR_ENV = 'NEEDLE_EXECUTOR'
EXECUTORS = ('events', 'single')

TYPE_NAMES = {
    ParameterType.PARAMETER_BOOL: 'bool',
    ParameterType.PARAMETER_INTEGER: 'integer',
    ParameterType.PARAMETER_DOUBLE: 'double',
    ParameterType.PARAMETER_STRING: 'string',
    ParameterType.PARAMETER_DOUBLE_ARRAY: 'double array',
}
PTYPE = {
    bool: ParameterType.PARAMETER_BOOL,
    int: ParameterType.PARAMETER_INTEGER,
    float: ParameterType.PARAMETER_DOUBLE,
    str: ParameterType.PARAMETER_STRING,
    list: ParameterType.PARAMETER_DOUBLE_ARRAY,
}


def declare(node, name: str, default, description: str, rng=None, read_only: bool = True, choices=None):
    """Declare a typed parameter (type from ``default``) with its range in the descriptor.

    A value of the wrong type, outside ``rng`` = (lo, hi) or not one of ``choices``,
    raises SetupError naming the parameter, the given value and what is allowed.
    """
    ptype = PTYPE[type(default)]
    desc = ParameterDescriptor(name=name, type=ptype, description=description, read_only=read_only)
    if rng is not None:
        if ptype == ParameterType.PARAMETER_INTEGER:
            desc.integer_range = [IntegerRange(from_value=int(rng[0]), to_value=int(rng[1]), step=1)]
        else:
            desc.floating_point_range = [
                FloatingPointRange(from_value=float(rng[0]), to_value=float(rng[1]), step=0.0)
            ]
        desc.description = f'{description} [{rng[0]:g}, {rng[1]:g}]'
    if choices is not None:
        desc.description = f'{description} [{" | ".join(map(str, choices))}]'
    try:
        value = node.declare_parameter(name, default, desc).value
    except (InvalidParameterValueException, InvalidParameterTypeException, ParameterUninitializedException):
        kind = TYPE_NAMES.get(ptype, 'value')
        allowed = f'{"an" if kind[0] in "aeiou" else "a"} {kind}'
        if rng is not None:
            allowed += f' in [{rng[0]:g}, {rng[1]:g}]'
        given = getattr(node, '_parameter_overrides', {}).get(name)
        shown = repr(given.value) if given is not None else '?'
        raise SetupError(f'parameter {name} = {shown} is invalid: allowed {allowed}') from None
    if ptype == ParameterType.PARAMETER_DOUBLE_ARRAY and not np.all(np.isfinite(np.asarray(value, float))):
        raise SetupError(f'parameter {name} = {list(value)} is invalid: allowed finite numbers')
    if choices is not None and value not in choices:
        raise SetupError(
            f'parameter {name} = {value!r} is invalid: allowed one of {", ".join(map(str, choices))}'
        )
    return value


NEEDLE_PARAMETERS = (  # name, default, description, range: as needle_model.needle.Needle
    ('needle_length', 0.126, 'needle free length (m)', (1e-3, 1.0)),
    ('needle_d_out', 0.70e-3, 'outer diameter (m)', (1e-5, 0.05)),
    ('needle_d_in', 0.48e-3, 'inner diameter (m)', (0.0, 0.05)),
    ('needle_young', 200e9, 'Young modulus (Pa)', (1e6, 1e13)),
    ('needle_bevel_deg', 24.0, 'bevel angle (deg)', (1.0, 89.0)),
)


def declare_needle(node) -> dict:
    """Declare the needle geometry parameters (the model update and the controller must
    agree on them; start_cell passes the scene's) and return ``Needle`` keyword arguments;
    the Needle itself checks the combination (d_in < d_out, ...)."""
    v = {name: declare(node, name, default, desc, rng) for name, default, desc, rng in NEEDLE_PARAMETERS}
    beveled = declare(node, 'needle_beveled', True, 'beveled (true) or symmetric tip')
    return {
        'length': v['needle_length'],
        'd_out': v['needle_d_out'],
        'd_in': v['needle_d_in'],
        'young': v['needle_young'],
        'bevel_angle': math.radians(v['needle_bevel_deg']),
        'beveled': beveled,
    }


def sec_to_stamp(t: float):
    return Time(nanoseconds=int(round(t * 1e9))).to_msg()


def diagnostic(name: str, level: int, message: str, values: dict, stamp, hardware_id: str = ''):
    """A DiagnosticArray with one status."""
    st = DiagnosticStatus(
        level=bytes([int(level)]), name=name, message=message, hardware_id=hardware_id or name
    )
    st.values = [KeyValue(key=str(k), value=str(v)) for k, v in values.items()]
    msg = DiagnosticArray()
    msg.header.stamp = stamp
    msg.status = [st]
    return msg


def refuse_unknown_parameters(node) -> None:
    """SetupError if a parameter given to ``node`` (parameters file or ``-p``) is not one
    it declares: a misspelt key would otherwise be ignored silently. Call it at the end
    of the constructor, after every declaration."""
    given = getattr(node, '_parameter_overrides', {}) or {}
    unknown = sorted(k for k in given if not node.has_parameter(k))
    if unknown:
        known = sorted(k for k in node._parameters if k not in ('start_type_description_service',))
        raise SetupError(
            f'unknown parameter{"s" if len(unknown) > 1 else ""} '
            f'{", ".join(unknown)} for node {node.get_name()}: allowed '
            f'{", ".join(known)}'
        )


class CountingPublisher:
    """A publisher that counts what it published (everything else is the publisher's)."""

    def __init__(self, pub):
        self._pub = pub
        self.count = 0

    def publish(self, msg) -> None:
        self._pub.publish(msg)
        self.count += 1

    def __getattr__(self, name):
        return getattr(self._pub, name)


class NodeStats:
    """What a node did, for ``~/stats`` (std_srvs/Trigger; the message is JSON), its
    diagnostics and the final ``needle_cell_stats {json}`` line it prints at shutdown
    (scripts/soak.py compares the published counts with the bag).

    ``publisher(...)`` creates counted publishers; ``refused(what)`` counts an input
    refused at the edge; ``callback_errors`` counts exceptions ``guarded`` caught."""

    def __init__(self, node):
        self.node = node
        self.publishers: list[CountingPublisher] = []
        self.refused_inputs: dict[str, int] = {}
        self.callback_errors = 0
        self.started = time.time()
        gc_pauses()
        self.extra = None  # optional () -> dict merged into as_dict (node specifics)
        from std_srvs.srv import Trigger

        node.create_service(Trigger, '~/stats', self._on_stats)

    def publisher(self, msg_type, topic: str, qos):
        pub = CountingPublisher(self.node.create_publisher(msg_type, topic, qos))
        self.publishers.append(pub)
        return pub

    def flush(self, timeout_s: float) -> bool:
        """Wait (at most ``timeout_s`` in all) until every reliable subscriber has
        acknowledged what was published: the last messages (a final zero twist, a final
        diagnostic) are delivered before the node goes away."""
        from rclpy.duration import Duration

        end = time.monotonic() + timeout_s
        ok = True
        for p in self.publishers:
            left = end - time.monotonic()
            if left <= 0:
                return False
            try:
                ok = p.wait_for_all_acked(Duration(nanoseconds=int(left * 1e9))) and ok
            except Exception:  # noqa: BLE001 - best effort on the way out
                ok = False
        return ok

    def refused(self, what: str) -> int:
        self.refused_inputs[what] = self.refused_inputs.get(what, 0) + 1
        return self.refused_inputs[what]

    @property
    def n_refused(self) -> int:
        return sum(self.refused_inputs.values())

    def published(self) -> dict[str, int]:
        out: dict[str, int] = {}
        for p in self.publishers:
            out[p.topic_name] = out.get(p.topic_name, 0) + p.count
        return out

    def as_dict(self) -> dict:
        return {
            'node': self.node.get_name(),
            'pid': os.getpid(),
            'time': time.time(),
            'published': self.published(),
            'refused_inputs': dict(self.refused_inputs),
            'callback_errors': self.callback_errors,
            'rss_mb': round(rss_mb(), 2),
            'uptime_s': round(time.time() - self.started, 3),
            'gc': gc_pauses().summary(),
            **(self.extra() if self.extra is not None else {}),
        }

    def _on_stats(self, request, response):
        response.success, response.message = True, jsonsafe.dumps(self.as_dict())
        return response


class Deferred:
    """Run ``callback`` once, soon, after the callbacks already waiting: ``trigger()``
    from a callback; triggers before it runs merge into one run.

    A one-shot timer on the steady clock (so it fires with ``use_sim_time`` too, where
    /clock may be slower than the wall), cancelled until triggered: every executor of
    ``make_executor`` runs timers, where the EventsExecutor has no guard conditions.
    Events already queued (the images that came in while a pair was processed) are
    dispatched before it fires, so a drain sees the newest input."""

    def __init__(self, node, callback, delay_s: float = 1e-4):
        from rclpy.clock import Clock, ClockType

        def fire():
            self._timer.cancel()
            callback()

        self._timer = node.create_timer(delay_s, fire, clock=Clock(clock_type=ClockType.STEADY_TIME))
        self._timer.cancel()

    def trigger(self) -> None:
        if self._timer.is_canceled():
            self._timer.reset()


def guarded(node, what: str, fn, on_error=None, throttle_s: float = 1.0):
    """``fn`` wrapped so that an exception does not end the node: it is counted
    (``node.stats.callback_errors`` if the node has ``stats``), logged at ERROR
    (throttled; the first traceback in full) and handed to ``on_error(what, exc)`` (e.g.
    publish a diagnostic, command a zero twist). The input that caused it is dropped."""
    state = {'tracebacks': 0}

    def wrapper(*args):
        try:
            return fn(*args)
        except Exception as e:  # noqa: BLE001 - the point: one bad input never kills the node
            stats = getattr(node, 'stats', None)
            if stats is not None:
                stats.callback_errors += 1
            text = f'{what}: {type(e).__name__}: {e} (input dropped, node running)'
            if state['tracebacks'] == 0:
                state['tracebacks'] += 1
                text += '\n' + traceback.format_exc()
            node.get_logger().error(text, throttle_duration_sec=throttle_s)
            if on_error is not None:
                try:
                    on_error(what, e)
                except Exception:  # noqa: BLE001
                    pass
            return None

    return wrapper


def make_executor(kind: str | None = None):
    """The executor a node spins on: ``kind`` or ``$NEEDLE_EXECUTOR``, default ``events``.

    ``events`` is rclpy's EventsExecutor (rclpy.experimental, in Jazzy's rclpy 7.1): the
    middleware's events are dispatched from C++ instead of rebuilding a wait set in Python
    on every ``spin_once``; ``single`` is the SingleThreadedExecutor. Anything else is a
    SetupError naming the variable and the allowed values."""
    kind = (kind if kind is not None else os.environ.get(EXECUTOR_ENV, '')).strip() or 'events'
    if kind not in EXECUTORS:
        raise SetupError(f'environment {EXECUTOR_ENV}={kind!r}: allowed one of {list(EXECUTORS)}')
    if kind == 'events':
        from rclpy.experimental import EventsExecutor

        return EventsExecutor()
    return SingleThreadedExecutor()


class StartupInterrupted(BaseException):
    """SIGINT or SIGTERM during a node's start-up (``run_node``), raised by its signal
    handler where the start-up is (an import, numba compiling a kernel, the node's
    constructor). A BaseException, as KeyboardInterrupt, so that no ``except
    Exception`` on the way (numba's compiler, a guarded callback) holds it."""

    def __init__(self, sig: int):
        super().__init__(sig)
        self.sig = int(sig)


#: s a refused or crashed start may take to shut down before the process exits anyway
SHUTDOWN_WATCHDOG_S = 5.0


def run_node(factory, name: str, args=None, setup_errors=(SetupError,)) -> None:
    """init, construct (``factory()``), spin, shut down; exit 2 if the start is refused.

    ``factory`` returns the node; a node may define ``on_shutdown()`` (called before
    destroy, with the context still valid, so it can still publish: e.g. stop a robot).
    Signals: SIGINT or SIGTERM during the start-up (rclpy's init, the node's
    construction: its kernels loading or compiling, up to ~20 s without numba's cache)
    ends it at once, with a one-line message, no traceback and exit code 128 + the
    signal's number (130 for SIGINT, 143 for SIGTERM; ``startup.exit_code``). Once the
    node is constructed, SIGINT and SIGTERM end the spin (or keep it from starting) and
    the node shuts down cleanly, exit code 0 (a second one interrupts the shutdown
    itself). A node with ``stats``
    (NodeStats) prints ``needle_cell_stats {json}`` on its way out.
    Discovery defaults to this host (``localhost_defaults``); glibc's malloc reuses its
    heap for image-sized blocks (``edge.tune_malloc``). An exception escaping a
    callback ends the node with exit code 1 and its traceback. After construction the
    start-up objects are frozen for the garbage collector (``gc.freeze``; set
    ``NEEDLE_GC_FREEZE=0`` to leave it as Python sets it), and ``~/stats`` reports the
    collector's pauses of the run (``edge.GcPauses``).
    """
    state = {'phase': 'starting', 'signals': 0, 'interrupted': 0}

    def on_signal(sig, _frame):
        if state['phase'] == 'starting':
            state['phase'], state['interrupted'] = 'interrupted', int(sig)
            raise StartupInterrupted(sig)
        if state['phase'] == 'interrupted':
            exit_now(sig)  # a second signal while the interrupted start cleans up
        state['signals'] += 1
        if state['signals'] > 1:
            raise KeyboardInterrupt

    def exit_now(sig: int) -> None:
        print(interrupted_message(name, sig), file=sys.stderr, flush=True)
        os._exit(exit_code(sig))

    unraisable = sys.unraisablehook

    def on_unraisable(u) -> None:
        # the signal landed where Python ignores exceptions (a gc callback, a __del__):
        # nothing up the stack sees it, so the start-up ends here, at once
        if isinstance(u.exc_value, StartupInterrupted):
            exit_now(u.exc_value.sig)
        unraisable(u)

    sys.unraisablehook = on_unraisable
    for sig in (signal.SIGINT, signal.SIGTERM):
        signal.signal(sig, on_signal)
    node = None
    code = 0
    log = rclpy.logging.get_logger(name)
    profile = None
    if os.environ.get(PROFILE_ENV):
        # developer aid: NEEDLE_PROFILE=DIR writes DIR/<node>.prof (cProfile of the spin)
        import cProfile

        profile = cProfile.Profile()
    try:
        localhost_defaults()
        tune_malloc()
        from rclpy.signals import SignalHandlerOptions

        rclpy.init(args=args, signal_handler_options=SignalHandlerOptions.NO)
        executor = make_executor()
        node = factory()
        if state['interrupted']:  # the signal's exception was held on the way
            raise StartupInterrupted(state['interrupted'])
        state['phase'] = 'running'  # constructed: from now on a signal stops it cleanly
        executor.add_node(node)
        if os.environ.get(GC_FREEZE_ENV, '1') != '0':
            # the objects of the start-up (modules, the node, its publishers) live as long
            # as the process: frozen, a full collection no longer walks them (~110 000
            # objects, 35-65 ms measured in the running cell, at an unpredictable moment)
            gc.collect()
            gc.freeze()
        gc_pauses().reset()  # ~/stats: the pauses of the run, not of the start
        if profile is not None:
            profile.enable()
        while not state['signals'] and rclpy.ok():
            executor.spin_once(timeout_sec=0.1)
    except StartupInterrupted as e:
        print(interrupted_message(name, e.sig), file=sys.stderr, flush=True)
        code = exit_code(e.sig)
    except setup_errors as e:
        log.fatal(f'cannot start: {e}')
        code = 2
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    except Exception:  # noqa: BLE001 - report, then the same clean shutdown
        log.fatal(f'crashed:\n{traceback.format_exc()}')
        code = 1
    finally:
        if state['phase'] == 'starting':
            state['phase'] = 'interrupted'  # a refused or crashed start: a signal now exits
        if code in (1, 2):
            # the exit code is how a supervisor learns of the refusal, so the clean-up
            # may not hold it back (a refused node's DDS shutdown has been seen to hang
            # under load, its cause unknown)
            watchdog = threading.Timer(SHUTDOWN_WATCHDOG_S, os._exit, args=(code,))
            watchdog.daemon = True
            watchdog.start()
        if profile is not None:
            profile.disable()
            out = pathlib.Path(os.environ[PROFILE_ENV])
            out.mkdir(parents=True, exist_ok=True)
            profile.dump_stats(str(out / f'{name}.prof'))
        if node is not None:
            hook = getattr(node, 'on_shutdown', None)
            if hook is not None:
                try:
                    hook()
                except Exception as e:  # noqa: BLE001 - shutdown must go on
                    log.error(f'shutdown hook failed: {e}')
            stats = getattr(node, 'stats', None)
            if isinstance(stats, NodeStats):
                stats.flush(0.5)
                print(STATS_PREFIX + jsonsafe.dumps(stats.as_dict()), flush=True)
            node.destroy_node()
        rclpy.try_shutdown()
        sys.unraisablehook = unraisable
    sys.exit(code)
