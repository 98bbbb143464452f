"""Parameter studies: many runs of one model over a design, in parallel on Dask.

    import odyn
    table = odyn.study("models/cvt_powertrain.yaml",
                       parameters=odyn.grid({"clutch.mu": [0.06, 0.08], "driver.pedal": [0.5, 1.0]}),
                       outputs={"lock_time": odyn.time_to_reach("clutch.mode", 1),
                                "t_0_100": odyn.time_to_reach("vehicle.speed_kmh", 100)},
                       run={"t_end": 20})

Each run is a row of a pandas DataFrame: its parameters, its outputs, its status ("ok",
"failed": the run stopped early, with the reason; "error": the model could not be built or
run) and its wall time. A failed run is a row with its error, never a lost study. Runs go to
a Dask client: the one given, else a LocalCluster of `workers` processes on this machine
(workers=0: one after the other in this process). On a cluster, pass any
dask.distributed.Client (e.g. from dask-jobqueue's SLURMCluster, docs/python.md).
"""
from __future__ import annotations

import itertools
import math
import os
import time as _time
from typing import Callable, Iterable, Mapping, Optional, Sequence, Union

import numpy as np


# ---- designs ---------------------------------------------------------------------------

def grid(axes: Mapping[str, Sequence]) -> list:
    """The full factorial design: every combination of the axes' values, the last axis
    varying fastest."""
    names = list(axes)
    return [dict(zip(names, values)) for values in itertools.product(*(list(axes[n]) for n in names))]


def latin_hypercube(ranges: Mapping[str, Sequence[float]], samples: int, seed: int = 0) -> list:
    """A Latin-hypercube sample: `samples` points, each parameter's range cut in `samples`
    equal strata with one point in each, strata paired at random (numpy's default_rng(seed),
    so a seed gives the same design everywhere)."""
    if samples < 1:
        raise ValueError("latin_hypercube: samples must be >= 1")
    rng = np.random.default_rng(seed)
    design = [dict() for _ in range(samples)]
    for name, (lo, hi) in ranges.items():
        u = (rng.permutation(samples) + rng.random(samples)) / samples
        for k in range(samples):
            design[k][name] = float(lo + (hi - lo) * u[k])
    return design


# ---- metrics -----------------------------------------------------------------------------

class _Metric:
    """A scalar from one result channel; picklable, so it travels to Dask workers."""

    def __init__(self, channel: str):
        self.channel = channel

    def __call__(self, result) -> float:
        return self.compute(result.time, result[self.channel])


class value_at(_Metric):
    """The channel's value at time t (linear interpolation between outputs); NaN past the
    run's end."""

    def __init__(self, channel: str, t: float):
        super().__init__(channel)
        self.t = t

    def compute(self, time, y):
        if len(time) == 0 or self.t > time[-1] + 1e-12 or self.t < time[0] - 1e-12:
            return math.nan
        return float(np.interp(self.t, time, y))


class maximum(_Metric):
    """The channel's largest value over the run."""

    def compute(self, time, y):
        return float(np.max(y)) if len(y) else math.nan


class minimum(_Metric):
    """The channel's smallest value over the run."""

    def compute(self, time, y):
        return float(np.min(y)) if len(y) else math.nan


class final(_Metric):
    """The channel's value at the run's last output."""

    def compute(self, time, y):
        return float(y[-1]) if len(y) else math.nan


class time_to_reach(_Metric):
    """The first time the channel reaches `value` from below (linear interpolation between
    outputs), e.g. the 0-100 km/h time or a clutch's lock (mode 0 -> 1); NaN if never."""

    def __init__(self, channel: str, value: float):
        super().__init__(channel)
        self.value = value

    def compute(self, time, y):
        above = np.nonzero(y >= self.value)[0]
        if len(above) == 0:
            return math.nan
        k = int(above[0])
        if k == 0:
            return float(time[0])
        t0, t1, y0, y1 = time[k - 1], time[k], y[k - 1], y[k]
        return float(t0 + (self.value - y0) / (y1 - y0) * (t1 - t0))


Metric = Union[_Metric, Callable]


# ---- runs ----------------------------------------------------------------------------------

def _run_one(model_path: str, overrides: dict, run: dict, outputs: Mapping[str, Metric]) -> dict:
    """One run of the study, as a row (on a worker)."""
    from . import Error, load

    row = {name: value for name, value in overrides.items()}
    start = _time.perf_counter()
    try:
        channels = None
        if all(isinstance(m, _Metric) for m in outputs.values()):
            channels = sorted({m.channel for m in outputs.values()})
        result = load(model_path, overrides).run(channels=channels, **run)
        for name, metric in outputs.items():
            row[name] = float(metric(result))
        row["status"] = "ok" if result.completed else "failed"
        row["error"] = "" if result.completed else result.summary["message"]
    except (Error, ValueError, KeyError) as e:
        for name in outputs:
            row.setdefault(name, math.nan)
        row["status"], row["error"] = "error", f"{type(e).__name__}: {e}"
    row["wall_seconds"] = _time.perf_counter() - start
    return row


def _designs(parameters) -> list:
    if isinstance(parameters, Mapping):
        return grid(parameters)
    design = [dict(p) for p in parameters]
    if not design:
        raise ValueError("study: the design has no runs")
    return design


def study(model: Union[str, os.PathLike], parameters, outputs: Mapping[str, Metric], client=None,
          workers: Optional[int] = None, run: Optional[dict] = None, parquet: Optional[str] = None):
    """Runs `model` once per point of `parameters` and returns a pandas DataFrame, one row
    per run in the design's order.

    parameters: a list of {"element.key": value} (odyn.grid, odyn.latin_hypercube), or a
      mapping of axes, taken as a grid.
    outputs: {column: metric}, a metric being odyn.value_at / maximum / minimum / final /
      time_to_reach, or any callable of an odyn.Result returning a number.
    client: a dask.distributed.Client; None makes a LocalCluster of `workers` processes
      (default: the machine's cores), closed at the end; workers=0 runs in this process.
    run: keyword arguments of Model.run (t_end, integrator, rtol, ...).
    parquet: also write the table to this Parquet file (pyarrow).
    """
    import pandas as pd

    model_path = os.fspath(model)
    design = _designs(parameters)
    run = dict(run or {})
    if client is None and workers == 0:
        rows = [_run_one(model_path, p, run, outputs) for p in design]
    else:
        rows = _on_dask(model_path, design, run, outputs, client, workers)
    table = pd.DataFrame(rows)
    if parquet:
        table.to_parquet(parquet, index=False)
    return table


def _on_dask(model_path, design, run, outputs, client, workers):
    from dask.distributed import Client, LocalCluster

    own = client is None
    if own:
        cluster = LocalCluster(n_workers=workers or os.cpu_count() or 1, threads_per_worker=1, processes=True,
                               dashboard_address=None)
        client = Client(cluster)
    try:
        futures = [client.submit(_run_one, model_path, p, run, outputs, pure=False) for p in design]
        return client.gather(futures)
    finally:
        if own:
            client.close()
            cluster.close()
