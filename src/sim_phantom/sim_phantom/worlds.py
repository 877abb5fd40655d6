"""The worlds a scene runs in: one scene file, the springs truth or the continuum truth.

``apply_world(raw, world)`` returns a copy of a scene's raw dict (``Scene.raw`` or the
YAML's mapping) set up for ``world``:

* ``springs``: a springs scene unchanged; a continuum scene's ``physics`` becomes
  ``model: springs`` with its ``max_depth`` kept (E, nu and friction dropped: the
  springs truth has none; its layers' K_T, or the phantom's, apply).
* ``continuum``: ``physics.model: continuum`` with the gel's E and nu (defaults: 10 %
  gelatin, 15 kPa, 0.475), the scene's ``max_depth`` and ``friction`` kept, its springs
  settings (``spacing``, ``cut_rule``) dropped for the continuum's own defaults. The
  continuum gel is homogeneous: layers of different K_T become one gel slab of their
  total thickness (a layered continuum would need a layered half-space kernel; the
  scene's ``contains.layers`` says 1 then). With
  ``realism`` the cameras' image realism is switched on (``cameras.realism``) as well:
  an independent world for the tracker too.

The scripts' ``--world`` option (paper_table, scene_suite, run_experiment) uses it. No
rclpy.
"""

from __future__ import annotations

import copy

__all__ = ['WORLDS', 'CONTINUUM_GEL', 'apply_world']

WORLDS = ('springs', 'continuum')
#: the continuum gel of the paper's scenes: 10 % gelatin
CONTINUUM_GEL = {'young': 15e3, 'poisson': 0.475}


def apply_world(
    raw: dict,
    world: str,
    young: float | None = None,
    poisson: float | None = None,
    realism: bool = False,
) -> dict:
    """A copy of ``raw`` for ``world`` (see the module doc); ``young``/``poisson``
    override the continuum gel's defaults. Raises ValueError for an unknown world."""
    if world not in WORLDS:
        raise ValueError(f'world {world!r}: allowed {", ".join(WORLDS)}')
    d = copy.deepcopy(raw)
    old = dict(d.get('physics') or {})
    if world == 'springs':
        if old.get('model', 'springs') != 'springs':
            keep = {'max_depth': old['max_depth']} if 'max_depth' in old else {}
            d['physics'] = {'model': 'springs', **keep}
        return d
    physics = {
        'model': 'continuum',
        'young': float(CONTINUUM_GEL['young'] if young is None else young),
        'poisson': float(CONTINUUM_GEL['poisson'] if poisson is None else poisson),
    }
    for k in ('max_depth', 'friction'):
        if k in old:
            physics[k] = old[k]
    d['physics'] = physics
    layers = (d.get('phantom') or {}).get('layers') or []
    if len({float(l['k_t']) for l in layers}) > 1:
        total = sum(float(l['thickness']) for l in layers)
        d['phantom']['layers'] = [{'thickness': total, 'k_t': float(layers[0]['k_t'])}]
        if isinstance(d.get('contains'), dict) and 'layers' in d['contains']:
            d['contains'] = dict(d['contains'], layers=1)  # what the scene declares it holds
    if realism:
        cams = dict(d.get('cameras') or {})
        cams['realism'] = dict(cams.get('realism') or {}, enabled=True)
        d['cameras'] = cams
    return d
