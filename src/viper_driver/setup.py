"""ament_python package viper_driver: installs with colcon and with pip.

Installs its config files (``config/``, the real files; the repository's root
``config/`` links to them) to ``share/viper_driver/config``.
"""

import os

from setuptools import find_packages, setup

PACKAGE = 'viper_driver'


def config_files() -> list[tuple[str, list[str]]]:
    """data_files of ``config/``: each of its folders to ``share/{PACKAGE}/config/...``."""
    out = []
    for folder, _, files in sorted(os.walk('config')):
        if files:
            out.append(
                (os.path.join('share', PACKAGE, folder), sorted(os.path.join(folder, f) for f in files))
            )
    return out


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
    entry_points={
        'console_scripts': [
            'viper_driver = needle_model.startup:node.viper_driver.driver_node',
        ]
    },
)
