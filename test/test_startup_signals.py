"""SIGINT and SIGTERM at each stage of a node process (needle_model.startup,
common_node.run_node), on real processes: before the node spins (its imports, its
kernels compiling) a signal ends it at once with exit code 128 + the signal's number
(130, 143), a one-line message and no traceback; once it spins, SIGINT or SIGTERM ends
it cleanly (exit code 0, its final stats line). Plus the console-script entry points
of the packages, which start every node in needle_model.startup."""

from __future__ import annotations

import ast
import importlib.util
import os
import pathlib
import re
import signal
import subprocess
import sys
import time
from importlib.metadata import EntryPoint

import pytest
from rosgraph import RosGraph, signal_caught
from std_srvs.srv import Trigger

from needle_model.startup import NodeEntry, exit_code, node

ROOT = pathlib.Path(__file__).resolve().parents[1]
NODE_MODULES = (
    'needle_model.model_update_node',
    'needle_controller.controller_node',
    'stereo_tracker.tracker_node',
    'stereo_tracker.capture_node',
    'viper_driver.driver_node',
    'sim_phantom.phantom_node',
)


def _wait_for(predicate, timeout: float, what: str, process) -> None:
    end = time.monotonic() + timeout
    while not predicate():
        assert process.poll() is None, f'the process ended ({process.poll()}) before {what}:\n{process.log()}'
        assert time.monotonic() < end, f'timed out after {timeout:g} s waiting for {what}'
        time.sleep(0.005)


def _signal_and_wait(process, sig: int, timeout: float) -> int:
    """Send ``sig`` to the process group; its exit code (AssertionError if it does not end)."""
    os.killpg(process.pid, sig)
    try:
        return process.wait(timeout=timeout)
    except subprocess.TimeoutExpired:
        raise AssertionError(
            f'no exit within {timeout:g} s of {signal.Signals(sig).name}:\n{process.log()}'
        ) from None


def test_exit_codes_are_128_plus_the_signal():
    assert exit_code(signal.SIGINT) == 130 and exit_code(signal.SIGTERM) == 143


@pytest.mark.parametrize('sig', [signal.SIGINT, signal.SIGTERM], ids=['SIGINT', 'SIGTERM'])
def test_a_signal_while_the_kernels_compile_ends_the_start(tmp_path, sig):
    """The model-update node with an empty numba cache (NUMBA_CACHE_DIR of its own)
    compiles its kernels in its constructor, tens of seconds: the signal, sent once
    the first kernel's cache index is written (so inside that compile), ends it
    without waiting for the rest, with 128 + the signal and no traceback."""
    cache = tmp_path / 'numba_cache'
    graph = RosGraph(tmp_path / 'logs', env={'NUMBA_CACHE_DIR': str(cache)})
    with graph:
        p = graph.start('model_update', [sys.executable, '-m', 'needle_model.model_update_node'])
        _wait_for(lambda: any(cache.rglob('*.nbi')), 300, 'the first compiled kernel', p)
        code = _signal_and_wait(p, sig, 120)
        out = p.log()
    assert code == exit_code(sig), out
    assert f'model_update: start-up interrupted by {signal.Signals(sig).name}' in out, out
    assert 'Traceback' not in out, out
    assert 'model update ready' not in out, out


@pytest.mark.parametrize('sig', [signal.SIGINT, signal.SIGTERM], ids=['SIGINT', 'SIGTERM'])
def test_a_signal_during_the_imports_ends_the_start(ros_graph, sig):  # noqa: F811
    """``python -m needle_model.startup MODULE`` (as the console scripts start): the
    signal as soon as the start-up guard holds SIGTERM, while the node's modules
    (rclpy, numpy, scipy, cv2...) still import, ends it with 128 + the signal, no
    traceback."""
    argv = [sys.executable, '-m', 'needle_model.startup', 'stereo_tracker.tracker_node']
    p = ros_graph.start('tracker', argv)
    _wait_for(lambda: signal_caught(p.pid, signal.SIGTERM), 60, 'the start-up guard', p)
    code = _signal_and_wait(p, sig, 60)
    out = p.log()
    assert code == exit_code(sig), out
    assert f'start-up interrupted by {signal.Signals(sig).name}' in out, out
    assert 'Traceback' not in out and 'tracking the needle' not in out, out


@pytest.mark.parametrize('sig', [signal.SIGINT, signal.SIGTERM], ids=['SIGINT', 'SIGTERM'])
def test_a_signal_once_the_node_spins_ends_it_cleanly(ros_graph, sig):  # noqa: F811
    """The driver answering its ~/stats service (so it spins): the signal ends the
    spin, the node shuts down (its final stats line), exit code 0, no traceback."""
    p = ros_graph.start('driver', [sys.executable, '-m', 'needle_model.startup', 'viper_driver.driver_node'])
    assert ros_graph.probe().call(Trigger, '/viper_driver/stats', timeout=120.0).success
    code = _signal_and_wait(p, sig, 30)
    out = p.log()
    assert code == 0, out
    assert 'needle_cell_stats' in out and 'Traceback' not in out, out


def test_the_usage_of_the_startup_module_is_explained():
    run = subprocess.run(
        [sys.executable, '-m', 'needle_model.startup'], capture_output=True, text=True, timeout=60
    )
    assert run.returncode == 2 and 'usage: python -m needle_model.startup MODULE' in run.stderr, run.stderr
    assert 'Traceback' not in run.stderr


def test_entry_points_resolve_to_the_node_modules():
    """Every node executable of the five setup.py files names
    needle_model.startup:node.<module>; resolved as setuptools and pip resolve an entry
    point, it runs that module, which exists and defines main()."""
    found = {}
    for setup_py in sorted((ROOT / 'src').glob('*/setup.py')):
        for exe, target in re.findall(r"'(\w+) = (needle_model\.startup:[\w.]+)'", setup_py.read_text()):
            found[exe] = target
    assert set(found) == {
        'model_update',
        'needle_controller',
        'stereo_tracker',
        'stereo_capture',
        'viper_driver',
        'sim_phantom',
    }, found
    modules = set()
    for exe, target in found.items():
        entry = EntryPoint(exe, target, 'console_scripts').load()
        assert isinstance(entry, NodeEntry), (exe, entry)
        module = target.split(':node.', 1)[1]
        assert repr(entry) == f'NodeEntry({module!r})'
        spec = importlib.util.find_spec(module)
        assert spec is not None and spec.origin, module
        tree = ast.parse(pathlib.Path(spec.origin).read_text())
        assert any(isinstance(n, ast.FunctionDef) and n.name == 'main' for n in tree.body), module
        modules.add(module)
    assert modules == set(NODE_MODULES)
    with pytest.raises(AttributeError):
        node._private  # noqa: B018
    with pytest.raises(TypeError, match='name the node module'):
        node()
