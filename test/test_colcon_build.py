"""A colcon workspace of the five packages alone (copies in ws/src, no checkout beside
them; colcon from PyPI): executables under install/<pkg>/lib/<pkg>/ where `ros2 run`
looks, the ament index markers, every config file installed under share/ and found
there, the numba kernels compiled at build time into the install tree (a new process
loads them from the cache, compiles none), and installed nodes that start from the
install alone and end cleanly on a signal. Plus, without a build: the checkout's root
config/ is made of relative links to the packages' own config files."""

from __future__ import annotations

import json
import os
import pathlib
import shutil
import signal
import subprocess
import sys
import time

import pytest
from rosgraph import Probe, domain_id, signal_caught
from std_srvs.srv import Trigger

pytestmark = pytest.mark.filterwarnings('ignore:module .sre_:DeprecationWarning')

ROOT = pathlib.Path(__file__).resolve().parents[1]
VENV = pathlib.Path(sys.executable).parents[1]
EXECUTABLES = {
    'needle_model': ['model_update', 'needle_demo'],
    'needle_controller': ['needle_controller'],
    'stereo_tracker': ['stereo_tracker', 'stereo_capture'],
    'viper_driver': ['viper_driver'],
    'sim_phantom': ['sim_phantom'],
}
PACKAGES = list(EXECUTABLES)
#: the packages with numba kernels (``<pkg>.warmup``), compiled at install
KERNEL_PACKAGES = ('needle_model', 'needle_controller', 'stereo_tracker', 'sim_phantom')
#: what the nodes look up with ``needle_model.edge.find_config`` and the package owning each
NODE_CONFIG = {
    'scenes/default.yaml': 'sim_phantom',
    'viper_s650.yaml': 'viper_driver',
    'fastdds.xml': 'needle_model',
    'cell.yaml': 'needle_model',
}
#: variables that would point a process at the checkout or at another Fast DDS set-up
CHECKOUT_ENVS = (
    'NEEDLE_CELL_CONFIG_DIR',
    'FASTRTPS_DEFAULT_PROFILES_FILE',
    'FASTDDS_DEFAULT_PROFILES_FILE',
    'FASTDDS_BUILTIN_TRANSPORTS',
    'PYTHONPATH',
    'NUMBA_CACHE_DIR',
)


def package_config_files(pkg: str) -> list[str]:
    """Every file of the checkout's src/<pkg>/config, relative to that folder."""
    base = ROOT / 'src' / pkg / 'config'
    return sorted(str(p.relative_to(base)) for p in base.rglob('*') if p.is_file())


# --------------------------------------------------------------------------- no build


def test_the_root_config_links_to_the_packages_files():
    """Each file under config/ is a relative link to a file in src/<pkg>/config (same
    path below it), and each package config file has its link: one copy of each file,
    in the package that installs it."""
    linked = set()
    for path in sorted((ROOT / 'config').rglob('*')):
        if path.is_dir() and not path.is_symlink():
            continue
        rel = path.relative_to(ROOT / 'config')
        assert path.is_symlink(), f'config/{rel} is a file, not a link into a package (src/<pkg>/config)'
        target = os.readlink(path)
        assert not os.path.isabs(target), f'config/{rel} -> {target}: not relative'
        real = (path.parent / target).resolve()
        assert real.is_file(), f'config/{rel} -> {target}: no such file'
        pkg = real.relative_to(ROOT / 'src').parts[0]
        assert real == ROOT / 'src' / pkg / 'config' / rel, f'config/{rel} -> {target}'
        linked.add((pkg, str(rel)))
    owned = {(pkg, rel) for pkg in PACKAGES for rel in package_config_files(pkg)}
    assert owned == linked, f'package config files without a link in config/: {sorted(owned - linked)}'
    for rel, pkg in NODE_CONFIG.items():
        assert (pkg, rel) in owned, (pkg, rel)


def test_find_config_in_the_checkout_gives_the_root_config_path():
    """In the checkout the lookup answers with the root config/ path (the one the docs
    and scripts name), which is the package's file."""
    from needle_model.edge import find_config

    env = os.environ.pop('NEEDLE_CELL_CONFIG_DIR', None)
    try:
        for rel, pkg in NODE_CONFIG.items():
            path = pathlib.Path(find_config(rel))
            assert path == ROOT / 'config' / rel, (rel, path)
            assert path.resolve() == ROOT / 'src' / pkg / 'config' / rel
    finally:
        if env is not None:
            os.environ['NEEDLE_CELL_CONFIG_DIR'] = env


# --------------------------------------------------------------------------- the build


@pytest.fixture(scope='module')
def workspace(tmp_path_factory):
    """ws/src holds copies of the five packages (links followed, no caches); `colcon
    build` there. Returns install/."""
    colcon = shutil.which('colcon', path=str(pathlib.Path(sys.executable).parent))
    assert colcon, 'colcon (requirements.txt) is not installed in this environment'
    ws = tmp_path_factory.mktemp('ws')
    for pkg in PACKAGES:
        shutil.copytree(
            ROOT / 'src' / pkg,
            ws / 'src' / pkg,
            symlinks=False,
            ignore=shutil.ignore_patterns('__pycache__', '*.egg-info'),
        )
    env = {k: v for k, v in os.environ.items() if k not in CHECKOUT_ENVS}
    env['AMENT_PREFIX_PATH'] = str(VENV)
    run = subprocess.run([colcon, 'build'], cwd=ws, env=env, capture_output=True, text=True, timeout=1800)
    assert run.returncode == 0, run.stdout[-3000:] + run.stderr[-3000:]
    return ws / 'install'


def installed_env(install: pathlib.Path) -> dict[str, str]:
    """What `export AMENT_PREFIX_PATH=$VIRTUAL_ENV; . install/setup.sh` gives (the
    install's site-packages first on PYTHONPATH, its prefixes and the venv on
    AMENT_PREFIX_PATH), nothing pointing at the checkout, a private localhost graph."""
    script = f'export AMENT_PREFIX_PATH="{VENV}"; . "{install}/setup.sh"; env -0'
    base = {k: v for k, v in os.environ.items() if k not in CHECKOUT_ENVS}
    out = subprocess.run(['sh', '-c', script], env=base, capture_output=True, check=True, timeout=60).stdout
    env = dict(item.split('=', 1) for item in out.decode().split('\0') if '=' in item)
    env.update(
        ROS_DOMAIN_ID=str(domain_id()), ROS_AUTOMATIC_DISCOVERY_RANGE='LOCALHOST', PYTHONUNBUFFERED='1'
    )
    assert str(install) in env['PYTHONPATH'].split(os.pathsep)[0], env['PYTHONPATH']
    return env


def run_installed(install: pathlib.Path, code: str, cwd: pathlib.Path) -> dict:
    """``code`` (prints one JSON line last) in a new interpreter of the installed env."""
    run = subprocess.run(
        [sys.executable, '-c', code],
        cwd=cwd,
        env=installed_env(install),
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert run.returncode == 0, run.stdout[-3000:] + run.stderr[-3000:]
    return json.loads(run.stdout.strip().splitlines()[-1])


def test_every_executable_is_where_ros2_run_looks(workspace, tmp_path):
    """`ros2 run PKG EXE` runs <prefix>/lib/PKG/EXE, prefix from the ament index
    (ament_index_python.get_package_prefix, what ros2run calls)."""
    for pkg, exes in EXECUTABLES.items():
        for exe in exes:
            path = workspace / pkg / 'lib' / pkg / exe
            assert path.is_file() and os.access(path, os.X_OK), path
        marker = workspace / pkg / 'share' / 'ament_index' / 'resource_index' / 'packages' / pkg
        assert marker.is_file(), marker
        assert (workspace / pkg / 'share' / pkg / 'package.xml').is_file()
    code = (
        'import json; from ament_index_python.packages import get_package_prefix\n'
        f'print(json.dumps({{p: get_package_prefix(p) for p in {PACKAGES!r}}}))'
    )
    prefixes = run_installed(workspace, code, tmp_path)
    assert prefixes == {pkg: str(workspace / pkg) for pkg in PACKAGES}


def test_every_config_file_is_installed_under_share_and_found_there(workspace, tmp_path):
    """Each package installs its whole config/ (byte for byte) to share/<pkg>/config;
    a process of the install, no checkout on its paths, finds what the nodes look up
    there (find_config), and the Fast DDS profile the nodes default to is the installed
    one."""
    for pkg in PACKAGES:
        for rel in package_config_files(pkg):
            installed = workspace / pkg / 'share' / pkg / 'config' / rel
            assert installed.is_file(), installed
            assert installed.read_bytes() == (ROOT / 'src' / pkg / 'config' / rel).read_bytes(), installed
    code = (
        'import json; from needle_model import edge\n'
        f'found = {{r: edge.find_config(r) for r in {list(NODE_CONFIG)!r}}}\n'
        'env = {"ROS_AUTOMATIC_DISCOVERY_RANGE": "LOCALHOST"}\n'
        'edge.localhost_defaults(env)\n'
        'print(json.dumps({"found": found, "profile": env.get("FASTRTPS_DEFAULT_PROFILES_FILE"),'
        ' "edge": edge.__file__}))'
    )
    got = run_installed(workspace, code, tmp_path)
    assert got['edge'].startswith(str(workspace / 'needle_model')), got['edge']
    for rel, pkg in NODE_CONFIG.items():
        assert got['found'][rel] == str(workspace / pkg / 'share' / pkg / 'config' / rel), (rel, got)
    share = workspace / 'needle_model' / 'share' / 'needle_model' / 'config'
    assert got['profile'] == str(share / 'fastdds.xml')


def test_the_kernels_are_compiled_at_build_time_into_the_install(workspace, tmp_path):
    """numba's cache index files sit beside the installed kernels, and a new process of
    the install running every package's warm-up loads each kernel from that cache
    (numba's own counters: cache hits, no miss, i.e. nothing compiled)."""
    for pkg in KERNEL_PACKAGES:
        cache = workspace / pkg / 'lib' / 'python3.11' / 'site-packages' / pkg / '__pycache__'
        assert sorted(cache.glob('*.nbi')), f'no numba cache index in {cache}'
    code = (
        'import contextlib, importlib, io, json, sys\n'
        'from numba.core.dispatcher import Dispatcher\n'
        f'pkgs = {list(KERNEL_PACKAGES)!r}\n'
        'with contextlib.redirect_stdout(io.StringIO()):\n'
        '    for p in pkgs:\n'
        '        importlib.import_module(p + ".warmup").main()\n'
        'out = {}\n'
        'for name, mod in list(sys.modules.items()):\n'
        '    top = name.split(".")[0]\n'
        '    if top not in pkgs:\n'
        '        continue\n'
        '    for attr, f in list(vars(mod).items()):\n'
        '        if isinstance(f, Dispatcher) and f.signatures:\n'
        '            s = f.stats\n'
        '            out[f"{name}.{attr}"] = {"file": mod.__file__, "hits": sum(s.cache_hits.values()),\n'
        '                                    "misses": sum(s.cache_misses.values())}\n'
        'print(json.dumps(out))'
    )
    kernels = run_installed(workspace, code, tmp_path)
    for pkg in KERNEL_PACKAGES:
        assert any(k.startswith(pkg + '.') for k in kernels), f'no kernel of {pkg} ran: {sorted(kernels)}'
    for name, k in kernels.items():
        assert k['file'].startswith(str(workspace)), (name, k['file'])
        assert k['misses'] == 0 and k['hits'] >= 1, f'{name} was compiled, not loaded from the cache: {k}'


def _start_installed(workspace, tmp_path, pkg: str, exe: str, *args: str):
    log = open(tmp_path / f'{exe}.log', 'wb')
    proc = subprocess.Popen(
        [str(workspace / pkg / 'lib' / pkg / exe), *args],
        cwd=tmp_path,
        env=installed_env(workspace),
        stdin=subprocess.DEVNULL,
        stdout=log,
        stderr=subprocess.STDOUT,
        start_new_session=True,
    )
    return proc, log


def _wait_for(predicate, timeout: float, what: str, proc) -> None:
    end = time.monotonic() + timeout
    while not predicate():
        assert proc.poll() is None, f'the process ended (exit code {proc.returncode}) before {what}'
        assert time.monotonic() < end, f'timed out waiting for {what}'
        time.sleep(0.005)


def _finish(proc, log, timeout: float = 60.0) -> int:
    try:
        return proc.wait(timeout=timeout)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait(timeout=10)
        raise AssertionError(f'no exit within {timeout:g} s of the signal') from None
    finally:
        log.close()


def test_an_installed_node_runs_from_the_install_alone(workspace, tmp_path):
    """The driver from install/ (cwd outside the checkout): its modules from the
    install, its robot config from share/ (its start-up log names the file), a bad
    parameter refused with the message naming it (exit 2), and SIGINT while it spins
    ends it cleanly (exit 0, its final stats line, no traceback)."""
    share = workspace / 'viper_driver' / 'share' / 'viper_driver' / 'config' / 'viper_s650.yaml'
    exe = workspace / 'viper_driver' / 'lib' / 'viper_driver' / 'viper_driver'
    run = subprocess.run(
        [str(exe), '--ros-args', '-p', 'rate:=-5.0'],
        cwd=tmp_path,
        env=installed_env(workspace),
        capture_output=True,
        text=True,
        timeout=120,
    )
    out = run.stdout + run.stderr
    assert run.returncode == 2, out
    assert 'rate' in out and '[1, 1000]' in out
    assert 'Traceback' not in out, out
    code = (
        'import importlib, json\n'
        f'print(json.dumps({{p: importlib.import_module(p).__file__ for p in {PACKAGES!r}}}))'
    )
    files = run_installed(workspace, code, tmp_path)
    for pkg, f in files.items():
        assert f.startswith(str(workspace / pkg)), f'{pkg} imported from {f}, not from the install'

    proc, log = _start_installed(workspace, tmp_path, 'viper_driver', 'viper_driver')
    text = lambda: (tmp_path / 'viper_driver.log').read_text(errors='replace')  # noqa: E731
    try:
        with Probe(domain_id()) as probe:  # it answers ~/stats: it spins
            assert probe.call(Trigger, '/viper_driver/stats', timeout=120.0).success
    finally:
        os.killpg(proc.pid, signal.SIGINT)
        code = _finish(proc, log)
    out = text()
    assert f'config {share}' in out, out
    assert code == 0, out
    assert 'needle_cell_stats' in out and 'Traceback' not in out, out


def test_an_installed_executable_ends_cleanly_on_sigint_during_its_imports(workspace, tmp_path):
    """The console script starts in needle_model.startup, which takes SIGINT and
    SIGTERM over before the heavy imports: SIGINT as soon as that is done (the imports
    of rclpy, numpy, scipy... still running) ends the process with exit code 130, a
    one-line message and no traceback."""
    proc, log = _start_installed(workspace, tmp_path, 'sim_phantom', 'sim_phantom')
    try:
        _wait_for(lambda: signal_caught(proc.pid, signal.SIGTERM), 60, 'the start-up guard', proc)
    finally:
        os.killpg(proc.pid, signal.SIGINT)
        code = _finish(proc, log)
    out = (tmp_path / 'sim_phantom.log').read_text(errors='replace')
    assert code == 130, out
    assert 'start-up interrupted by SIGINT' in out and 'Traceback' not in out, out
    assert 'ready' not in out, out
