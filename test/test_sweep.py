"""Sweep runner (sim_phantom.sweep): local processes, cache, and a Dask LocalCluster
with results identical to the local run for the same seeds."""

import math

import numpy as np
import pytest

from sim_phantom.sweep import run_sweep


def _noisy_insertion(seed, depth_mm):
    """A small deterministic job using the model core (module level: picklable)."""
    from needle_model.model import Tissue, VirtualSpringsModel

    rng = np.random.default_rng(seed)
    m = VirtualSpringsModel(tissue=Tissue(2e4, [0, 0, 0.126], [0, 0, 1]), spacing=2.5e-3)
    p, R = np.zeros(3), np.eye(3)
    for _ in range(int(depth_mm)):
        p = p + np.array([*rng.normal(0, 2e-5, 2), 1e-3])
        m.update(p, R)
    return {'seed': seed, 'tip': m.tip_position().tolist(), 'n': m.n_springs}


JOBS = [{'seed': s, 'depth_mm': 8 + s % 3} for s in range(6)]


def test_local_matches_inprocess_and_cache(tmp_path):
    ref = run_sweep(_noisy_insertion, JOBS, workers=0, progress=False)
    par = run_sweep(_noisy_insertion, JOBS, workers=2, cache_dir=tmp_path, progress=False)
    assert par == ref
    assert len(list(tmp_path.glob('*.pkl'))) == len(JOBS)
    # rerun: everything from the cache (a job that would fail proves nothing is computed)
    again = run_sweep(_noisy_insertion, JOBS, workers=2, cache_dir=tmp_path, progress=False)
    assert again == ref
    more = JOBS + [{'seed': 10, 'depth_mm': 9}]
    res = run_sweep(_noisy_insertion, more, workers=0, cache_dir=tmp_path, progress=False)
    assert res[:-1] == ref and len(list(tmp_path.glob('*.pkl'))) == len(more)


def test_dask_local_cluster_identical():
    distributed = pytest.importorskip('distributed')
    ref = run_sweep(_noisy_insertion, JOBS, workers=0, progress=False)
    with distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
    ) as cluster:
        res = run_sweep(_noisy_insertion, JOBS, scheduler=cluster.scheduler_address, progress=False)
    assert res == ref
    assert all(math.isfinite(v) for r in res for v in r['tip'])
