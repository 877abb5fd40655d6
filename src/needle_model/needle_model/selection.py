"""Model only what a scene requires, and the cheapest model that meets its accuracy.

The measured trade (``scripts/trade_study.py``, committed as
``bench/trade/model_table.json``) gives, per model configuration, the time per control
step (``cost_ms``: model update + Jacobian) and the tip-prediction error over the next
5 mm of insertion against the phantom's truth (``err_max_mm``: the worst over the
study's scenes, depths and base motions). ``choose_model(tolerance_mm, scene)`` returns
the cheapest configuration whose ``err_max_mm`` is within the tolerance
(``SelectionError`` naming the best achievable error if none is).

Only configurations the cell can build are candidates: the virtual-springs model with
the dual-cell weights (the ``uniform`` rule exists only in the study) and the fast
Jacobian or finite differences; the kinematic model is a candidate only when
``allow_kinematic`` (the model-update node and the controller need the springs).

``build_cell_model(scene)`` turns a scene's declarations into the cell's settings:

* ``scene.contains`` (optional scene key): ``tip`` (``bevel`` | ``symmetric``),
  ``layers`` (count), ``tracking`` (``cameras`` | ``truth``), ``tissue_motion`` (bool).
  Missing entries are inferred from the scene (needle.beveled, phantom.layers).
* ``scene.model_request`` (optional scene key ``model: {tolerance_mm: ...}``).

What it returns (``CellModelPlan``): ``model`` = VirtualSpringsModel keyword overrides
(spacing, plane_update, and ``cut_rule='axis'`` for a symmetric tip: no bevel load, no
bevel-edge cut geometry; the springs are created only along the inserted part, which the
model does anyway), ``updater`` = UpdaterConfig overrides (the same spacing), ``jacobian``
method, ``build_tracker`` (False when truth is fed), ``homogeneous`` (True: one K_T, the
cell's estimator fits one stiffness; with several layers the report says the cell still
fits one K_T, tracking the local one by its drift), and ``report``, the one-line choice
to log at start. Without a tolerance the cell's defaults are kept (2.5 mm, converged).
"""

from __future__ import annotations

import json
import pathlib
from dataclasses import dataclass, field

__all__ = [
    'SelectionError',
    'load_table',
    'choose_from_table',
    'choose_model',
    'build_cell_model',
    'CellModelPlan',
    'DEFAULT_TABLE',
]

_HERE = pathlib.Path(__file__).resolve()
DEFAULT_TABLE = _HERE.parents[3] / 'bench' / 'trade' / 'model_table.json'
DEFAULT_CONFIG = {'kind': 'springs', 'spacing_mm': 2.5, 'rule': 'dual', 'plane': 'converged', 'jac': 'fast'}


class SelectionError(ValueError):
    """No configuration of the measured table meets the requested tolerance."""


def load_table(path=None) -> list:
    p = pathlib.Path(path) if path is not None else DEFAULT_TABLE
    try:
        data = json.loads(p.read_text())
    except OSError as e:
        raise SelectionError(
            f'cannot read the model trade table {p}: {e} '
            '(run scripts/trade_study.py --out DIR and copy DIR/model_table.json)'
        ) from None
    return data['rows'] if isinstance(data, dict) else data


def _buildable(cfg, allow_kinematic):
    if cfg.get('kind') == 'kinematic':
        return allow_kinematic
    return cfg.get('rule', 'dual') == 'dual'


def choose_from_table(table, tolerance_mm, allow_kinematic=False):
    """(config dict, expected error mm, cost ms) of the cheapest row meeting the tolerance."""
    if not (isinstance(tolerance_mm, (int, float)) and tolerance_mm > 0):
        raise SelectionError(f'tolerance_mm must be a number > 0, got {tolerance_mm!r}')
    rows = [r for r in table if _buildable(r['config'], allow_kinematic)]
    if not rows:
        raise SelectionError('the model trade table has no configuration the cell can build')
    ok = [r for r in rows if r['err_max_mm'] <= tolerance_mm]
    if not ok:
        best = min(rows, key=lambda r: r['err_max_mm'])
        raise SelectionError(
            f'no measured model configuration predicts the tip within {tolerance_mm:g} mm over '
            f'the next 5 mm: the best is {best["err_max_mm"]:.3f} mm ({best.get("label", best["config"])}, '
            f'{best["cost_ms"]:.2f} ms per step); loosen model.tolerance_mm or extend the study'
        )
    r = min(ok, key=lambda r: (r['cost_ms'], r['err_max_mm']))
    return dict(r['config']), float(r['err_max_mm']), float(r['cost_ms'])


def choose_model(tolerance_mm, scene=None, table=None, allow_kinematic=False):
    """The cheapest configuration meeting ``tolerance_mm`` (see the module docstring).

    ``scene`` is accepted for what it contains (a symmetric tip needs no bevel load,
    which only lowers the cost; the measured errors, from beveled needles, stay an upper
    bound)."""
    tab = load_table(table) if table is None or isinstance(table, (str, pathlib.Path)) else table
    return choose_from_table(tab, tolerance_mm, allow_kinematic)


@dataclass
class CellModelPlan:
    model: dict = field(default_factory=dict)  # VirtualSpringsModel keyword overrides
    updater: dict = field(default_factory=dict)  # UpdaterConfig overrides
    jacobian: str = 'fast'
    build_tracker: bool = True
    homogeneous: bool = True
    beveled: bool = True
    config: dict = field(default_factory=lambda: dict(DEFAULT_CONFIG))
    expected_err_mm: float | None = None
    cost_ms: float | None = None
    report: str = ''


def _contains(scene) -> dict:
    c = dict(getattr(scene, 'contains', None) or {})
    c.setdefault('tip', 'bevel' if scene.needle.beveled else 'symmetric')
    c.setdefault('layers', len(scene.phantom.layers))
    c.setdefault('tracking', 'cameras')
    c.setdefault('tissue_motion', False)
    return c


def build_cell_model(scene, table=None, truth_tracking=None) -> CellModelPlan:
    """The parts of the cell this scene needs and the model configuration to build."""
    c = _contains(scene)
    req = dict(getattr(scene, 'model_request', None) or {})
    tol = req.get('tolerance_mm')
    plan = CellModelPlan()
    if tol is not None:
        cfg, err, cost = choose_model(tol, scene, table)
        plan.config, plan.expected_err_mm, plan.cost_ms = cfg, err, cost
    cfg = plan.config
    plan.model = {'spacing': cfg['spacing_mm'] * 1e-3, 'plane_update': cfg['plane']}
    plan.updater = {'spacing': cfg['spacing_mm'] * 1e-3}
    plan.jacobian = cfg.get('jac', 'fast')
    plan.beveled = c['tip'] == 'bevel'
    if not plan.beveled:
        plan.model['cut_rule'] = 'axis'
    plan.homogeneous = int(c['layers']) <= 1
    tracking = ('truth' if truth_tracking else 'cameras') if truth_tracking is not None else c['tracking']
    plan.build_tracker = tracking != 'truth'
    parts = [f'model: springs {cfg["spacing_mm"]:g} mm, planes {cfg["plane"]}, Jacobian {plan.jacobian}']
    if tol is not None:
        parts.append(
            f'chosen for tolerance {tol:g} mm (expected {plan.expected_err_mm:.3f} mm, '
            f'{plan.cost_ms:.2f} ms/step)'
        )
    else:
        parts.append('defaults (no model.tolerance_mm)')
    parts.append('bevel load' if plan.beveled else 'symmetric tip: no bevel load')
    parts.append(
        'one K_T' if plan.homogeneous else f'{c["layers"]} layers: one K_T fitted, tracks the local one'
    )
    parts.append('tracker' if plan.build_tracker else 'tracker skipped (truth fed)')
    if c.get('tissue_motion'):
        parts.append('tissue motion declared: not modelled')
    plan.report = '; '.join(parts)
    return plan
