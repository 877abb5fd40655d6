"""Where a node process of the cell starts: a signal during its start-up ends it cleanly.

A node's start-up takes seconds before it spins: its modules import (rclpy, numpy,
scipy, numba: 0.5-2.3 s measured on this project's 2-core machine) and its numba
kernels load from the cache or compile (``common_node.run_node``). Python's default
SIGINT handler would end an import with a ``KeyboardInterrupt`` traceback. So the
cell's executables start here: their console scripts name
``needle_model.startup:node.<package>.<module>``, which takes SIGINT and SIGTERM over
before anything heavy is imported, then imports ``<package>.<module>`` and calls its
``main()``. Until ``run_node`` takes the signals over for the node's construction and
spin, a signal ends the process at once: a one-line message on stderr and exit code
``exit_code(sig)`` (130 for SIGINT, 143 for SIGTERM), nothing to clean up yet.

``python -m needle_model.startup MODULE [ARGS...]`` does the same for a node module run
by name (where ``python -m MODULE [ARGS...]`` has Python's default handlers until
``run_node``). Standard library only: this module is imported first, so it must be
cheap, and it imports no ROS module itself.
"""

from __future__ import annotations

import importlib
import os
import signal
import sys

SIGNALS = (signal.SIGINT, signal.SIGTERM)
_started = {'target': ''}


def exit_code(sig: int) -> int:
    """The exit code of a node whose start-up signal ``sig`` ended: 128 + its number, as
    a shell reports a process that signal ended (130 for SIGINT, 143 for SIGTERM)."""
    return 128 + int(sig)


def interrupted_message(target: str, sig: int) -> str:
    return f'{target or "node"}: start-up interrupted by {signal.Signals(sig).name}, exiting'


def _exit_now(sig: int, _frame) -> None:
    try:
        sys.stdout.flush()
        sys.stderr.write(interrupted_message(_started['target'], sig) + '\n')
        sys.stderr.flush()
    except (OSError, ValueError):  # a closed stream: the exit code still says it
        pass
    os._exit(exit_code(sig))


def guard(target: str = '') -> None:
    """From now on SIGINT and SIGTERM end this process at once with ``exit_code`` (call
    it from the main thread, before the heavy imports; ``run_node`` replaces it)."""
    _started['target'] = target
    for sig in SIGNALS:
        signal.signal(sig, _exit_now)


def run(target: str) -> None:
    """``guard``, then import ``module[:function]`` (default ``main``) and exit with
    what the function returns (``run_node`` exits by itself)."""
    module, _, function = target.partition(':')
    guard(module)
    main = getattr(importlib.import_module(module), function or 'main')
    sys.exit(main())


class NodeEntry:
    """``node.<package>.<module>``: a console-script entry point (setuptools and pip
    resolve its dotted attribute path one name at a time) that ``run``s
    ``<package>.<module>:main``."""

    def __init__(self, path: str = ''):
        self._path = path

    def __getattr__(self, name: str) -> NodeEntry:
        if name.startswith('_'):
            raise AttributeError(name)
        return NodeEntry(f'{self._path}.{name}' if self._path else name)

    def __call__(self) -> None:
        if not self._path:
            raise TypeError('name the node module: needle_model.startup:node.<package>.<module>')
        run(self._path)

    def __repr__(self) -> str:
        return f'NodeEntry({self._path!r})'


node = NodeEntry()


def main(argv: list[str] | None = None) -> None:
    """``python -m needle_model.startup MODULE [ARGS...]``: ``run(MODULE)`` with
    ``sys.argv`` = ``[MODULE, ARGS...]`` (rclpy reads ``--ros-args`` from it)."""
    argv = sys.argv[1:] if argv is None else list(argv)
    if not argv or argv[0].startswith('-'):
        sys.stderr.write(
            'usage: python -m needle_model.startup MODULE [ARGS...] '
            '(MODULE: a node module, e.g. sim_phantom.phantom_node)\n'
        )
        sys.exit(2)
    sys.argv = argv
    run(argv[0])


if __name__ == '__main__':
    guard()
    main()
