"""ament_python package needle_controller: installs with colcon and with pip."""
from setuptools import find_packages, setup

PACKAGE = 'needle_controller'

setup(
    name=PACKAGE,
    version='0.1.0',
    packages=find_packages(exclude=['test']),
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/' + PACKAGE]),
        ('share/' + PACKAGE, ['package.xml']),
    ],
    install_requires=['setuptools'],
    zip_safe=True,
    maintainer='Needle cell engineers',
    maintainer_email='cell@needle-cell.invalid',
    description=open('package.xml').read().split('<description>')[1].split('</description>')[0],
    license='Apache-2.0',
    entry_points={'console_scripts': [
        'needle_controller = needle_controller.controller_node:main',
    ]},
)
