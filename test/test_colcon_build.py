"""A colcon workspace build of src/ (colcon from PyPI): executables under
install/<pkg>/lib/<pkg>/ where `ros2 run` looks, the ament index markers, the config
files installed under share/, and an installed node that starts from the install
alone (its config found under share/, not in this checkout)."""
import os
import pathlib
import shutil
import subprocess
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]
EXECUTABLES = {
    'needle_model': ['model_update', 'needle_demo'],
    'needle_controller': ['needle_controller'],
    'stereo_tracker': ['stereo_tracker', 'stereo_capture'],
    'viper_driver': ['viper_driver'],
    'sim_phantom': ['sim_phantom'],
}


@pytest.fixture(scope='module')
def workspace(tmp_path_factory):
    colcon = shutil.which('colcon', path=str(pathlib.Path(sys.executable).parent))
    assert colcon, 'colcon (requirements.txt) is not installed in this environment'
    ws = tmp_path_factory.mktemp('ws')
    env = dict(os.environ, AMENT_PREFIX_PATH=str(pathlib.Path(sys.executable).parents[1]))
    run = subprocess.run([colcon, 'build', '--base-paths', str(ROOT / 'src'),
                          '--build-base', str(ws / 'build'), '--install-base', str(ws / 'install')],
                         cwd=ws, env=env, capture_output=True, text=True, timeout=600)
    assert run.returncode == 0, run.stdout[-3000:] + run.stderr[-3000:]
    return ws / 'install'


def test_every_executable_is_where_ros2_run_looks(workspace):
    for pkg, exes in EXECUTABLES.items():
        for exe in exes:
            path = workspace / pkg / 'lib' / pkg / exe
            assert path.is_file() and os.access(path, os.X_OK), path
        marker = workspace / pkg / 'share' / 'ament_index' / 'resource_index' / 'packages' / pkg
        assert marker.is_file(), marker
        assert (workspace / pkg / 'share' / pkg / 'package.xml').is_file()
    assert (workspace / 'viper_driver' / 'share' / 'viper_driver' / 'config' / 'viper_s650.yaml').is_file()
    assert (workspace / 'sim_phantom' / 'share' / 'sim_phantom' / 'config' / 'scenes' / 'default.yaml').is_file()


def test_an_installed_node_runs_from_the_install_alone(workspace, tmp_path):
    """The driver from install/, its config from share/: a bad parameter is refused with
    the message naming it (the node got as far as reading its config)."""
    site = sorted(str(p) for p in workspace.glob('*/lib/python3.11/site-packages'))
    env = dict(os.environ)
    env.pop('NEEDLE_CELL_CONFIG_DIR', None)
    env['PYTHONPATH'] = os.pathsep.join(site)
    env['AMENT_PREFIX_PATH'] = os.pathsep.join([str(workspace / p) for p in EXECUTABLES]
                                               + [str(pathlib.Path(sys.executable).parents[1])])
    env['ROS_AUTOMATIC_DISCOVERY_RANGE'] = 'LOCALHOST'
    env['ROS_DOMAIN_ID'] = str(1 + os.getpid() % 100)
    exe = workspace / 'viper_driver' / 'lib' / 'viper_driver' / 'viper_driver'
    run = subprocess.run([sys.executable, str(exe), '--ros-args', '-p', 'rate:=-5.0'], cwd=tmp_path,
                         env=env, capture_output=True, text=True, timeout=60)
    out = run.stdout + run.stderr
    assert run.returncode == 2, out
    assert 'rate' in out and '[1, 1000]' in out
    probe = subprocess.run([sys.executable, '-c', 'import viper_driver, sys; print(viper_driver.__file__)'],
                           cwd=tmp_path, env=env, capture_output=True, text=True, timeout=60)
    assert str(workspace) in probe.stdout, probe.stdout + probe.stderr
