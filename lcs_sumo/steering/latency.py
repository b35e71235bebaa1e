"""Per-decision latency of steering variants, measured as the episode loop sees it.

Each variant runs inside a PolicyDriver (observation in -> waypoints out, perf_counter), all
variants interleaved decision by decision in one run (round-robin with a rotating start) so
background load hits them alike; the figure per variant is the median over ``n`` decisions.
"""

from __future__ import annotations

import copy
import statistics
import time
from typing import Any

import numpy as np
import torch

from lcs_sumo.core.commands import COMMANDS
from lcs_sumo.core.driving import Observation
from lcs_sumo.steering.steered_driver import PolicyDriver
from lcs_sumo.steering.base import SteeringVariant

RATIOS = (("lcs", "none"), ("cfg_action", "none"), ("cfg_latent", "none"),
          ("lcs", "cfg_action"))


def _observations(k: int, seed: int, observation: Any) -> list[Observation]:
    """``k`` rasters of the driver's observation: a road (channel 0) and scattered
    vehicle pixels, speeds, commands and navigation distances."""
    rng = np.random.default_rng(seed)
    names = tuple(observation.bev_channels)
    shape = observation.bev_shape
    cars = names.index("vehicles") if "vehicles" in names else min(1, shape[0] - 1)
    obs = []
    for i in range(k):
        bev = np.zeros(shape, np.uint8)
        bev[0, :, 28:68] = 255
        bev[cars] = (rng.random(shape[1:]) > 0.97) * np.uint8(255)
        obs.append(Observation(bev=bev, speed_mps=float(rng.uniform(0, 12)),
                               command=COMMANDS[i % len(COMMANDS)],
                               distance_m=float(rng.uniform(0, 40))))
    return obs


def _zero_table(model: Any) -> Any:
    from lcs_sumo.policy.models.centroid_table import CentroidTable

    shape = tuple(model.latent_shape)
    return CentroidTable(delta=torch.zeros(7, *shape), mu=torch.zeros(7, *shape),
                         mu_g=torch.zeros(shape), counts=(0,) * 7, ckpt_sha256="bench")


def measure_latency(model: Any, variants: dict[str, SteeringVariant], n: int = 300,
                    threads: int = 1, batched_cfg: bool = False, table: Any = None,
                    warmup: int = 20, seed: int = 0) -> dict[str, float]:
    """Median ms per decision per variant (name -> ms); torch threads restored afterwards.

    ``batched_cfg`` rebuilds every variant that has a ``batched`` parameter with batched=True.
    """
    if n < 1 or threads < 1:
        raise ValueError(f"expected n >= 1 and threads >= 1, got n={n}, threads={threads}")
    drivers: dict[str, PolicyDriver] = {}
    tbl = table if table is not None else _zero_table(model)
    for name, v in variants.items():
        if batched_cfg and "batched" in type(v).defaults:
            params = {k: val for k, val in v.config.items() if k != "name"}
            v = type(v)(**{**params, "batched": True})
        drivers[name] = PolicyDriver(model, v, tbl)
    return _interleaved(drivers, n, threads, warmup, seed)[0]


def measure_backend_cost(models: dict[str, Any], variants: dict[str, SteeringVariant],
                         table: Any = None, n: int = 300, threads: int = 1,
                         warmup: int = 20, seed: int = 0) -> dict[str, dict[str, dict]]:
    """Median ms per decision of each (runtime, variant), all interleaved in one run, as
    wall time and as the calling thread's CPU time (on a loaded machine the wall time of a
    longer call takes more of other processes' time slices; the CPU time does not):
    {"wall_ms"|"cpu_ms": {runtime label: {variant: ms}}} for ``models`` {label: a wrapped
    model} (one model under several runtimes, e.g. the default and the deterministic one;
    each runtime's calls stay on the calling thread at ``threads`` = 1)."""
    if n < 1 or threads < 1:
        raise ValueError(f"expected n >= 1 and threads >= 1, got n={n}, threads={threads}")
    drivers = {}
    for label, model in models.items():
        tbl = table if table is not None else _zero_table(model)
        for name, v in variants.items():
            drivers[(label, name)] = PolicyDriver(model, copy.deepcopy(v), tbl)
    wall, cpu = _interleaved(drivers, n, threads, warmup, seed)
    return {key: {label: {name: ms[(label, name)] for name in variants} for label in models}
            for key, ms in (("wall_ms", wall), ("cpu_ms", cpu))}


def _interleaved(drivers: dict[Any, PolicyDriver], n: int, threads: int, warmup: int,
                 seed: int) -> tuple[dict[Any, float], dict[Any, float]]:
    """Median ms per decision of each driver, round-robin with a rotating start: the
    drivers' own (wall) latency and the calling thread's CPU time."""
    old = torch.get_num_threads()
    torch.set_num_threads(threads)
    try:
        obs = _observations(16, seed, next(iter(drivers.values())).observation)
        for d in drivers.values():
            for i in range(warmup):
                d.act(obs[i % len(obs)])
            d.reset()
        names = list(drivers)
        cpu: dict[Any, list[float]] = {name: [] for name in names}
        for i in range(n):
            start = i % len(names)
            for name in names[start:] + names[:start]:
                t0 = time.thread_time()
                drivers[name].act(obs[i % len(obs)])
                cpu[name].append((time.thread_time() - t0) * 1e3)
        return ({name: statistics.median(d.latency_ms) for name, d in drivers.items()},
                {name: statistics.median(v) for name, v in cpu.items()})
    finally:
        torch.set_num_threads(old)


def latency_ratios(ms: dict[str, float]) -> dict[str, float]:
    """lcs/none, cfg_action/none, cfg_latent/none, lcs/cfg_action (those present)."""
    return {f"{a}/{b}": ms[a] / ms[b] for a, b in RATIOS if a in ms and b in ms and ms[b] > 0}
