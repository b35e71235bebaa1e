"""SUMO ``simulationStep`` cost [ms] at a given number of vehicles, in a child process.

libsumo allows one simulation per process, so each measurement forks a child that starts
SUMO on a town, fills it to ``n`` vehicles (respawning arrivals), and times steps of 0.05 s.
"""

from __future__ import annotations

import multiprocessing as mp
import statistics
import time
from pathlib import Path

import numpy as np


def _measure(net_path: str, n: int, steps: int, seed: int, queue) -> None:
    import libsumo

    from lcs_sumo.world.session import sumo_binary

    libsumo.start([sumo_binary(), "-n", net_path, "--step-length", "0.05", "--no-step-log",
                   "--no-warnings", "--seed", str(seed), "--time-to-teleport", "-1"])
    try:
        rng = np.random.default_rng(seed)
        edges = [e for e in libsumo.edge.getIDList() if not e.startswith(":")]
        counter = 0

        def add_one() -> None:
            nonlocal counter
            for _ in range(20):
                a, b = rng.choice(len(edges), 2, replace=False)
                route = libsumo.simulation.findRoute(edges[a], edges[b], vType="DEFAULT_VEHTYPE")
                if len(route.edges) >= 2:
                    rid = f"r{counter}"
                    libsumo.route.add(rid, list(route.edges))
                    libsumo.vehicle.add(f"v{counter}", rid, departLane="best", departPos="random")
                    counter += 1
                    return

        for _ in range(n):
            add_one()
        def top_up() -> None:  # running + waiting to depart, so pending ones are not doubled
            for _ in range(max(0, n - libsumo.simulation.getMinExpectedNumber())):
                add_one()

        for _ in range(400):  # let them in
            libsumo.simulationStep()
            top_up()
        times, counts = [], []
        for _ in range(steps):
            top_up()
            t0 = time.perf_counter()
            libsumo.simulationStep()
            times.append((time.perf_counter() - t0) * 1e3)
            counts.append(libsumo.vehicle.getIDCount())
        queue.put({"vehicles_target": n, "vehicles_mean": float(np.mean(counts)),
                   "step_ms_p50": statistics.median(times), "step_ms_mean": float(np.mean(times))})
    finally:
        libsumo.close()


def bench_sim_step(net_path: str | Path, counts=(50, 100, 200), steps: int = 400,
                   seed: int = 0) -> list[dict]:
    """One child process per vehicle count; returns one dict per count."""
    ctx = mp.get_context("fork")
    out = []
    for n in counts:
        q = ctx.Queue()
        p = ctx.Process(target=_measure, args=(str(net_path), n, steps, seed, q))
        p.start()
        res = q.get(timeout=600)
        p.join()
        out.append(res)
    return out
