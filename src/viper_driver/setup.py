"""ament_python package viper_driver: installs with colcon and with pip."""
from setuptools import find_packages, setup

PACKAGE = 'viper_driver'

setup(
    name=PACKAGE,
    version='0.1.0',
    packages=find_packages(exclude=['test']),
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/' + PACKAGE]),
        ('share/' + PACKAGE, ['package.xml']),
        ('share/' + PACKAGE + '/config', ['../../config/viper_s650.yaml']),
    ],
    install_requires=['setuptools'],
    zip_safe=True,
    maintainer='Needle cell engineers',
    maintainer_email='cell@needle-cell.invalid',
    description=open('package.xml').read().split('<description>')[1].split('</description>')[0],
    license='Apache-2.0',
    entry_points={'console_scripts': [
        'viper_driver = viper_driver.driver_node:main',
    ]},
)
