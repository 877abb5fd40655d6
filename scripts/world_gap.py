#!/usr/bin/env python3
"""The gap between the two worlds: the same scenes in the springs world and the continuum world.

    scripts/world_gap.py --springs-paper DIR --continuum-paper DIR
                         [--springs-suite DIR --continuum-suite DIR] --out DIR

Reads the results of ``paper_table.py --out DIR`` (``--world springs`` and ``--world
continuum``) and, optionally, of ``scene_suite.py`` with one seed in both worlds (a
scene of a seed is the same scene whatever ``--count``, so a short continuum suite pairs
with the first scenes of a long springs one), and writes DIR/gap.md and DIR/gap.json:
per scene the final lateral error, the outcome, the final K_T estimate against the
world's true K_T (the springs' layer value; the continuum gel's Winkler equivalent) and
the tissue-safety peaks from each world's truth, side by side; for the suites also the
success rate and lateral percentiles over the paired scenes. No ROS; reads JSON only.
"""

from __future__ import annotations

import argparse
import json
import pathlib
import sys

import numpy as np

SAFETY = (
    ('surface_stretch_max_mm', 'surface stretch mm'),
    ('d_m_max_mm', 'd_m mm'),
    ('base_lateral_speed_max_mm_s', 'lateral base speed mm/s'),
    ('base_tilt_max_deg', 'tilt deg'),
)


def _f(v, fmt='.2f') -> str:
    return 'n/a' if v is None else format(v, fmt)


def _row(r: dict) -> dict:
    """The compared quantities of one run record (paper_table or scene_suite)."""
    sf = r.get('safety') or {}
    return {
        'outcome': r.get('outcome'),
        'reachable': r.get('reachable'),
        'lateral_mm': r.get('lateral_mm'),
        'axial_mm': r.get('axial_mm'),
        'k_t_final': r.get('k_t_final'),
        'k_t_true': r.get('k_t_true'),
        **{k: sf.get(k) for k, _ in SAFETY},
        'violations': sf.get('violations'),
    }


def paper_pairs(springs: dict, continuum: dict) -> list[dict]:
    out = []
    for scene in ('paper_aligned', 'paper_shifted'):
        for st in ('none', 'fused'):
            out.append(
                {
                    'scene': f'{scene} / {st}',
                    'springs': _row(springs[scene][st]),
                    'continuum': _row(continuum[scene][st]),
                }
            )
    return out


def true_k_t(r: dict) -> float | None:
    """A suite run's true K_T from its drawn parameters, for records that do not carry
    ``k_t_true``: the continuum gel's Winkler equivalent (Vesic, the default needle), or
    the springs layer at the final tip depth (along the surface normal: the depth along
    the tilted start axis times cos(tilt))."""
    if r.get('k_t_true') is not None:
        return r['k_t_true']
    p = r.get('params') or {}
    if p.get('world') == 'continuum':
        from sim_phantom.continuum import needle_ei
        from sim_phantom.gel import vesic_k
        from sim_phantom.scene import NeedleSpec

        n = NeedleSpec()
        return vesic_k(p['young_pa'], p['poisson'], needle_ei(n), n.d_out)
    layers, depth = p.get('layers'), r.get('depth_mm')
    if not layers or depth is None:
        return None
    h = depth * float(np.cos(np.radians(p.get('tilt_deg', 0.0))))
    edges = np.cumsum([t for t, _ in layers])
    return float(layers[min(int(np.searchsorted(edges, h)), len(layers) - 1)][1])


def suite_pairs(springs: dict, continuum: dict) -> list[dict]:
    by_index = {r['index']: r for r in springs['runs']}
    out = []
    for c in continuum['runs']:
        s = by_index.get(c['index'])
        if s is None:
            continue
        rows = {}
        for w, r in (('springs', s), ('continuum', c)):
            rows[w] = _row(r)
            rows[w]['k_t_true'] = true_k_t(r)
        out.append({'scene': f'{c["index"]:03d}', **rows})
    return out


def summary(pairs: list[dict], world: str) -> dict:
    """Over the paired runs: success (reached, no bound exceeded) of all, and of the scenes
    the springs world's verdict found reachable (the continuum's own verdict is the fused
    law on the true tip in that world: a scene its law misses there would drop out of its
    own denominator, so the springs verdict, a property of the scene, is the one compared)."""
    rows = [p[world] for p in pairs]
    lat = [r['lateral_mm'] for r in rows if r['lateral_mm'] is not None]
    ok = [r['outcome'] == 'reached' and r['violations'] == [] for r in rows]
    reach = [bool(p['springs'].get('reachable')) for p in pairs]
    ok_reach = [o for o, r in zip(ok, reach) if r]
    return {
        'runs': len(rows),
        'reachable_own_verdict': int(sum(bool(r.get('reachable')) for r in rows)),
        'reachable_springs_verdict': int(sum(reach)),
        'success': int(sum(ok)),
        'success_rate': (sum(ok) / len(ok)) if ok else None,
        'success_of_springs_reachable': int(sum(ok_reach)),
        'success_rate_of_springs_reachable': (sum(ok_reach) / len(ok_reach)) if ok_reach else None,
        'lateral_median_mm': float(np.median(lat)) if lat else None,
        'lateral_p95_mm': float(np.percentile(lat, 95)) if lat else None,
        'lateral_max_mm': max(lat) if lat else None,
        'surface_stretch_max_mm': max((r['surface_stretch_max_mm'] or 0.0) for r in rows) if rows else None,
    }


def table(pairs: list[dict]) -> list[str]:
    names = ' | '.join(n for _, n in SAFETY)
    head = f'| scene | outcome | lateral mm | K_T final (true) N/m^2 | {names} |'
    lines = [head, '| ' + ' | '.join(['---'] * (4 + len(SAFETY))) + ' |']
    for p in pairs:
        s, c = p['springs'], p['continuum']
        cells = [
            f'{s["outcome"]} / {c["outcome"]}',
            f'{_f(s["lateral_mm"])} / {_f(c["lateral_mm"])}',
            f'{_f(s["k_t_final"], ".0f")} ({_f(s["k_t_true"], ".0f")}) / '
            f'{_f(c["k_t_final"], ".0f")} ({_f(c["k_t_true"], ".0f")})',
        ] + [f'{_f(s[k])} / {_f(c[k])}' for k, _ in SAFETY]
        lines.append(f'| {p["scene"]} | ' + ' | '.join(cells) + ' |')
    return lines


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('--springs-paper', type=pathlib.Path, required=True)
    ap.add_argument('--continuum-paper', type=pathlib.Path, required=True)
    ap.add_argument('--springs-suite', type=pathlib.Path, default=None)
    ap.add_argument('--continuum-suite', type=pathlib.Path, default=None)
    ap.add_argument('--out', type=pathlib.Path, required=True)
    args = ap.parse_args(argv)
    if (args.springs_suite is None) != (args.continuum_suite is None):
        ap.error('--springs-suite and --continuum-suite go together')

    def load(d: pathlib.Path) -> dict:
        f = d / 'results.json'
        try:
            return json.loads(f.read_text())
        except (OSError, ValueError) as e:
            ap.error(f'{f}: {e}')

    gap = {'paper': paper_pairs(load(args.springs_paper), load(args.continuum_paper))}
    md = [
        '# The gap between the worlds: springs / continuum',
        '',
        'Each cell: springs world / continuum world (the same scene, the same cell). K_T: the '
        "cell's final estimate, in brackets the world's true K_T (springs: the layer's; continuum: "
        "Vesic's Winkler equivalent of the gel). Safety: peaks from each world's truth.",
        '',
        '## Table I scenes (paper_table.py, rendered images)',
        '',
        *table(gap['paper']),
    ]
    if args.springs_suite is not None:
        cs, ss = load(args.continuum_suite), load(args.springs_suite)
        seeds = [(d.get('settings') or {}).get('seed') for d in (ss, cs)]
        if seeds[0] != seeds[1]:
            # scene i of seed S is drawn from (S, i): other seeds, other scenes
            ap.error(
                f'the suites are of seeds {seeds[0]} (springs) and {seeds[1]} (continuum): '
                'not the same scenes; run both worlds with one --seed'
            )
        pairs = suite_pairs(ss, cs)
        gap['suite'] = pairs
        gap['suite_summary'] = {w: summary(pairs, w) for w in ('springs', 'continuum')}
        gap['suite_command'] = cs.get('command')
        sm = gap['suite_summary']
        md += [
            '',
            f'## Random scenes ({len(pairs)} paired scenes of the suite; continuum: `{cs.get("command")}`)',
            '',
            '| world | runs | reachable (own verdict) | success | success rate '
            '| success of the springs-reachable | lateral median / p95 / max mm | surface stretch max mm |',
            '| --- | --- | --- | --- | --- | --- | --- | --- |',
        ]
        for w in ('springs', 'continuum'):
            m = sm[w]
            md.append(
                f'| {w} | {m["runs"]} | {m["reachable_own_verdict"]} | {m["success"]} | '
                f'{_f(m["success_rate"], ".2f")} | {m["success_of_springs_reachable"]} / '
                f'{m["reachable_springs_verdict"]} ({_f(m["success_rate_of_springs_reachable"], ".2f")}) | '
                f'{_f(m["lateral_median_mm"])} / {_f(m["lateral_p95_mm"])} / {_f(m["lateral_max_mm"])} | '
                f'{_f(m["surface_stretch_max_mm"])} |'
            )
        md += ['', *table(pairs)]
    args.out.mkdir(parents=True, exist_ok=True)
    text = '\n'.join(md) + '\n'
    (args.out / 'gap.md').write_text(text)
    (args.out / 'gap.json').write_text(json.dumps(gap, indent=1, allow_nan=False) + '\n')
    print(text)
    return 0


if __name__ == '__main__':
    sys.exit(main())
