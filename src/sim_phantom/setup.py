"""ament_python package sim_phantom: installs with colcon and with pip.

Installs its config files (``config/``, the real files; the repository's root
``config/`` links to them) to ``share/sim_phantom/config``.

``setup.py install`` into a prefix (what ``colcon build`` runs) then compiles the
package's numba kernels against the installed copy (``sim_phantom.warmup`` in a new
interpreter whose first path is the installed site-packages), so numba's cache lands
beside the installed modules and no node compiles them at its start. A wheel build
(``pip install``, ``bdist_wheel``: ``install`` into a staging root) skips that step, and
so does ``NEEDLE_CELL_WARM=0``.
"""

import os
import subprocess
import sys

from setuptools import find_packages, setup
from setuptools.command.install import install

PACKAGE = 'sim_phantom'
WARM_ENV = 'NEEDLE_CELL_WARM'


def config_files() -> list[tuple[str, list[str]]]:
    """data_files of ``config/``: each of its folders to ``share/{PACKAGE}/config/...``."""
    out = []
    for folder, _, files in sorted(os.walk('config')):
        if files:
            out.append(
                (os.path.join('share', PACKAGE, folder), sorted(os.path.join(folder, f) for f in files))
            )
    return out


class InstallAndWarm(install):
    """``install``, then the package's kernels compiled in the install tree (see above)."""

    def run(self) -> None:
        super().run()
        if self.root is not None or os.environ.get(WARM_ENV, '1') == '0':
            return
        lib = os.path.abspath(self.install_lib)
        code = (
            'import importlib, sys\n'
            'm = importlib.import_module(sys.argv[1])\n'
            'if not m.__file__.startswith(sys.argv[2]):\n'
            '    sys.exit(f"{m.__name__} imported from {m.__file__}, not from {sys.argv[2]}")\n'
            'sys.exit(m.main())\n'
        )
        path = os.pathsep.join(p for p in (lib, os.environ.get('PYTHONPATH')) if p)
        env = dict(os.environ, PYTHONPATH=path)
        print(f'{PACKAGE}: compiling the numba kernels of the installed copy in {lib}', flush=True)
        done = subprocess.run([sys.executable, '-c', code, PACKAGE + '.warmup', lib], cwd=lib, env=env)
        if done.returncode:
            raise SystemExit(
                f'{PACKAGE}: compiling the kernels of the installed copy failed '
                f'(exit code {done.returncode}); {WARM_ENV}=0 skips this step'
            )


setup(
    name=PACKAGE,
    version='0.1.0',
    packages=find_packages(exclude=['test']),
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/' + PACKAGE]),
        ('share/' + PACKAGE, ['package.xml']),
        *config_files(),
    ],
    install_requires=['setuptools'],
    zip_safe=True,
    maintainer='Needle cell engineers',
    maintainer_email='cell@needle-cell.invalid',
    description=open('package.xml').read().split('<description>')[1].split('</description>')[0],
    license='Apache-2.0',
    cmdclass={'install': InstallAndWarm},
    entry_points={
        'console_scripts': [
            'sim_phantom = needle_model.startup:node.sim_phantom.phantom_node',
        ]
    },
)
