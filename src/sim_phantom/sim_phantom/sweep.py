"""One sweep runner for many independent runs (trade study, reachability maps).

``run_sweep(fn, list_of_kwargs, workers=None, scheduler=None, cache_dir=None,
progress=True)`` calls ``fn(**kwargs)`` for every entry and returns the results in the
order of the list. It is written against the ``concurrent.futures.Executor``
interface only (``submit`` + ``as_completed``), so the same sweep runs

* in local worker processes (``ProcessPoolExecutor``, the default; ``workers``
  processes, default ``os.cpu_count()``; ``workers=0`` runs in this process, handy
  for debugging), or
* on a Dask distributed cluster when ``scheduler`` is given (``tcp://HOST:PORT`` or a
  ``distributed.LocalCluster``/``Client``): ``distributed.Client(scheduler)
  .get_executor()``, a ``concurrent.futures`` executor. The workers must be able to
  import ``fn`` (the same checkout / venv on every node); ``dask.distributed`` is
  imported only then.

``fn`` must be a module-level function (picklable) and deterministic for its kwargs
(seeds are passed in the kwargs): then the cluster's results are identical to the
local ones (tested with a LocalCluster in ``test/test_sweep.py``).

Cache: with ``cache_dir`` every result is stored as ``<key>.pkl``, key = SHA-256 of
(the function's module and name, the kwargs as canonical JSON, the code version).
The code version is the hash of the source files of the packages the runs use
(``needle_model``, ``sim_phantom``, ``needle_controller``, ``stereo_tracker``,
``viper_driver``) and of ``fn``'s module, so editing any of them recomputes; a rerun
with unchanged code computes only the entries that are new. ``code_version`` may be
passed explicitly instead.

Progress: a one-line bar on stderr (done/total, cached count, elapsed, ETA); no
dependency.
"""

from __future__ import annotations

import concurrent.futures as cf
import hashlib
import inspect
import json
import os
import pathlib
import pickle
import sys
import time

__all__ = ['run_sweep', 'code_version', 'cache_key']

_PACKAGES = ('needle_model', 'sim_phantom', 'needle_controller', 'stereo_tracker', 'viper_driver')
_VERSION_CACHE: dict = {}


def code_version(extra_files=()) -> str:
    """Hash of the source of the cell's packages (and of ``extra_files``)."""
    key = tuple(sorted(str(f) for f in extra_files))
    if key in _VERSION_CACHE:
        return _VERSION_CACHE[key]
    import importlib

    h = hashlib.sha256()
    files = []
    for pkg in _PACKAGES:
        try:
            mod = importlib.import_module(pkg)
        except ImportError:
            continue
        root = pathlib.Path(mod.__file__).parent
        files += sorted(root.glob('*.py'))
    files += [pathlib.Path(f) for f in key]
    for f in files:
        try:
            h.update(f.name.encode())
            h.update(f.read_bytes())
        except OSError:
            pass
    _VERSION_CACHE[key] = h.hexdigest()[:16]
    return _VERSION_CACHE[key]


def _canon(obj):
    return json.dumps(obj, sort_keys=True, default=repr, separators=(',', ':'))


def cache_key(fn, kwargs, version) -> str:
    name = f'{fn.__module__}.{fn.__qualname__}'
    return hashlib.sha256(f'{name}|{_canon(kwargs)}|{version}'.encode()).hexdigest()[:24]


class _Bar:
    def __init__(self, total, enabled, label='sweep'):
        self.total, self.enabled, self.label = total, enabled, label
        self.done = self.cached = 0
        self.t0 = time.perf_counter()
        self._last = 0.0

    def tick(self, cached=False, force=False):
        self.done += 1
        self.cached += int(cached)
        self.draw(force)

    def draw(self, force=False):
        if not self.enabled:
            return
        now = time.perf_counter()
        if not force and now - self._last < 0.2 and self.done < self.total:
            return
        self._last = now
        el = now - self.t0
        computed = self.done - self.cached
        left = self.total - self.done
        eta = el / computed * left if computed else 0.0
        w = 30
        fill = int(w * self.done / max(self.total, 1))
        sys.stderr.write(
            f'\r{self.label} [{"#" * fill}{"." * (w - fill)}] {self.done}/{self.total}'
            f' ({self.cached} cached) {el:6.1f}s eta {eta:6.1f}s'
        )
        if self.done >= self.total:
            sys.stderr.write('\n')
        sys.stderr.flush()


def _executor(workers, scheduler):
    """(executor, closer) for the local pool or a Dask cluster."""
    if scheduler is not None:
        from distributed import Client

        client = scheduler if isinstance(scheduler, Client) else Client(scheduler)
        ex = client.get_executor(pure=False)

        def close():
            if client is not scheduler:
                client.close()

        return ex, close
    n = workers or os.cpu_count() or 1
    import multiprocessing as mp

    ex = cf.ProcessPoolExecutor(max_workers=n, mp_context=mp.get_context('spawn'))
    return ex, lambda: ex.shutdown(wait=True, cancel_futures=True)


def run_sweep(
    fn,
    list_of_kwargs,
    workers=None,
    scheduler=None,
    cache_dir=None,
    progress=True,
    code_version_str=None,
    label='sweep',
):
    """Run ``fn(**kw)`` for each kw; results in input order (see the module docstring)."""
    kws = [dict(k) for k in list_of_kwargs]
    results = [None] * len(kws)
    bar = _Bar(len(kws), progress, label)
    todo = list(range(len(kws)))
    paths = {}
    if cache_dir is not None:
        cache = pathlib.Path(cache_dir)
        cache.mkdir(parents=True, exist_ok=True)
        try:
            src = inspect.getsourcefile(fn)
        except TypeError:
            src = None
        ver = code_version_str or code_version([src] if src else [])
        todo = []
        for i, kw in enumerate(kws):
            p = cache / f'{cache_key(fn, kw, ver)}.pkl'
            paths[i] = p
            if p.exists():
                try:
                    results[i] = pickle.loads(p.read_bytes())
                    bar.tick(cached=True)
                    continue
                except Exception:
                    pass
            todo.append(i)

    def store(i, r):
        results[i] = r
        if i in paths:
            tmp = paths[i].with_suffix(f'.tmp{os.getpid()}')
            tmp.write_bytes(pickle.dumps(r))
            os.replace(tmp, paths[i])
        bar.tick()

    if todo and workers == 0 and scheduler is None:
        for i in todo:
            store(i, fn(**kws[i]))
    elif todo:
        ex, close = _executor(workers, scheduler)
        try:
            futs = {ex.submit(fn, **kws[i]): i for i in todo}
            for f in cf.as_completed(futs):
                store(futs[f], f.result())
        finally:
            close()
    bar.draw(force=True) if bar.done < bar.total else None
    return results
