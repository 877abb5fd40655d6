"""The benchmark's own arithmetic (scripts/bench_graph.py), without a graph."""

import importlib.util
import pathlib

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[1]


def _bench_graph():
    spec = importlib.util.spec_from_file_location('bench_graph', ROOT / 'scripts' / 'bench_graph.py')
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_latency_against_stalls_splits_the_periods_a_stall_met():
    """30 Hz periods of 12 ms latency, and one stall of 100 ms: the periods whose way from
    stamp to twist it overlaps (or that start within the shadow after it) are late by the
    stall; they, and only they, are counted as met by it."""
    bg = _bench_graph()
    t_img = 100.0 + np.arange(300) / 30.0  # image stamps, wall seconds
    lat = np.full(t_img.size, 0.012)
    s, e = 103.0, 103.1
    hit = (t_img < e) & (t_img + lat > s)  # in flight during the stall
    lat[hit] = e - t_img[hit] + 0.012  # delivered after it
    series = [[float(a + b), float(b)] for a, b in zip(t_img, lat)]
    shadow = (t_img >= e) & (t_img < e + bg.STALL_SHADOW_S)
    out = bg.latency_against_stalls(series, [(s, e)], 1e3 / 30.0)
    met, clear = out['met_by_stalls'], out['clear_of_stalls']
    assert met['n'] == int((hit | shadow).sum()) and met['n'] + clear['n'] == 300
    assert clear['p50'] == clear['p95'] == 12.0 and clear['over_bound'] == 0
    assert met['over_bound'] == int((lat * 1e3 > 1e3 / 30.0).sum()) >= 2
    assert bg.latency_against_stalls([], [(s, e)], 33.3) == {}


def test_a_variant_is_parsed_and_applied_to_the_cell_parameters(tmp_path):
    """``--variant NODE.PARAM=VALUE``: values read as YAML, merged into config/cell.yaml
    for the variant's runs only; a malformed item is refused naming it."""
    import pytest
    import yaml

    bg = _bench_graph()
    v = bg.parse_variant(
        ['sim_phantom.noise_delay=0.0', 'stereo_tracker.drain=all', 'sim_phantom.catch_up=0.25']
    )
    assert v == {'sim_phantom': {'noise_delay': 0.0, 'catch_up': 0.25}, 'stereo_tracker': {'drain': 'all'}}
    base = yaml.safe_load((ROOT / 'config' / 'cell.yaml').read_text())
    d = yaml.safe_load(bg.params_file(60.0, tmp_path / 'p.yaml', v).read_text())
    assert d['sim_phantom']['ros__parameters']['noise_delay'] == 0.0
    assert d['sim_phantom']['ros__parameters']['rate'] == 60.0
    assert d['stereo_tracker']['ros__parameters']['drain'] == 'all'
    # everything else as the file has it
    assert d['viper_driver'] == base['viper_driver']
    assert d['sim_phantom']['ros__parameters']['speed'] == base['sim_phantom']['ros__parameters']['speed']
    assert yaml.safe_load(bg.params_file(None, tmp_path / 'q.yaml').read_text()) == base
    for bad in ('sim_phantom.noise_delay', 'noise_delay=0', '.x=1', 'a.=1', 'a.b='):
        with pytest.raises(ValueError, match='expected NODE.PARAM=VALUE'):
            bg.parse_variant([bad])


def test_paired_ratios_compare_each_run_with_the_one_beside_it():
    bg = _bench_graph()
    base = [{'m': 20.0}, {'m': 30.0}, {'m': None}]
    var = [{'m': 17.0}, {'m': 24.0}, {'m': 10.0}]
    assert bg.paired_ratios(base, var, 'm') == [0.85, 0.8]
    assert bg.host_probe_ms(repeat=3, n=10_000) > 0.0
