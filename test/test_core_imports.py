"""The cell's cores do not know the simulator: no module of stereo_tracker,
needle_controller, needle_model or viper_driver but the node files (``*_node.py``)
imports sim_phantom, checked twice: importing them all in a fresh interpreter leaves no
``sim_phantom`` module in ``sys.modules``, and no source line imports it (an ``import``
or ``from`` statement anywhere, inside functions included, or ``importlib.import_module``
/ ``__import__`` with a literal name), so an import hidden in a function that the first
check never calls is found too."""

import ast
import pathlib
import subprocess
import sys

SRC = pathlib.Path(__file__).resolve().parents[1] / 'src'
CELL_PACKAGES = ('stereo_tracker', 'needle_controller', 'needle_model', 'viper_driver')
SIMULATOR = 'sim_phantom'


def core_files() -> list[pathlib.Path]:
    """The core modules' files of the cell packages (node files and __init__ left out)."""
    return sorted(
        p
        for pkg in CELL_PACKAGES
        for p in (SRC / pkg / pkg).glob('*.py')
        if not p.stem.endswith('_node') and p.stem != '__init__'
    )


def simulator_imports(source: str, filename: str = '<source>') -> list[str]:
    """Every place in ``source`` that imports the simulator package: ``line: statement``."""
    found = []
    for node in ast.walk(ast.parse(source, filename)):
        names: list[str] = []
        if isinstance(node, ast.Import):
            names = [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            names = [node.module]
        elif isinstance(node, ast.Call) and node.args and isinstance(node.args[0], ast.Constant):
            f = node.func
            name = f.id if isinstance(f, ast.Name) else f.attr if isinstance(f, ast.Attribute) else ''
            if name in ('import_module', '__import__') and isinstance(node.args[0].value, str):
                names = [node.args[0].value]
        for n in names:
            if n == SIMULATOR or n.startswith(SIMULATOR + '.'):
                found.append(f'{node.lineno}: {ast.unparse(node)}')
    return found


def test_the_source_scan_finds_every_form_of_import():
    """The scanner itself, on a snippet with each form (so a clean result below means
    something): top level, inside a function, from-import, importlib; a relative import
    and a mere mention in a string are not imports of the package."""
    snippet = (
        'import numpy as np\n'
        'import sim_phantom.scene\n'
        'def bench():\n'
        '    from sim_phantom.render import StereoRenderer\n'
        '    import importlib\n'
        "    importlib.import_module('sim_phantom.physics')\n"
        "    __import__('sim_phantom')\n"
        "    doc = 'the sim_phantom renderer'\n"
        'from .sim_phantom_like import x\n'
        'import sim_phantomish\n'
    )
    found = simulator_imports(snippet)
    assert [f.split(':')[0] for f in found] == ['2', '4', '6', '7'], found


def test_no_cell_core_imports_the_simulator_in_its_source():
    files = core_files()
    names = {f'{p.parent.name}.{p.stem}' for p in files}
    assert {
        'stereo_tracker.tracker',
        'stereo_tracker.detect',
        'needle_controller.control',
        'needle_model.model',
        'viper_driver.driver',
    } <= names, names
    bad = {str(p.relative_to(SRC)): hits for p in files if (hits := simulator_imports(p.read_text(), str(p)))}
    assert not bad, f'cell cores importing {SIMULATOR}: {bad}'


def test_no_cell_core_brings_the_simulator_into_a_fresh_interpreter():
    mods = sorted(f'{p.parent.name}.{p.stem}' for p in core_files())
    assert len(mods) >= 25
    code = (
        'import importlib, sys\n'
        f'for m in {mods!r}:\n'
        '    importlib.import_module(m)\n'
        f'print(sorted(k for k in sys.modules if k.split(".")[0] == {SIMULATOR!r}))\n'
    )
    out = subprocess.run([sys.executable, '-c', code], capture_output=True, text=True, timeout=180)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == '[]', f'{SIMULATOR} modules loaded by the cell cores: {out.stdout}'
