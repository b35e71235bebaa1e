"""Closed-loop throughput with 1 and 2 workers, and the main job's extrapolated duration.

The same sample of tasks (routes x variants, training seed 0) runs through the real runner
(process pool, real SUMO, the shipped policy) once per worker count, into throw-away folders.
Per-worker steps/s and real-time factor come from the records; the main job estimate is
sum over variants of (mean episode wall time with 2 workers) x routes x seeds / 2 workers.
"""

from __future__ import annotations

import tempfile
import time
from pathlib import Path
from typing import Any

import numpy as np


def sample_routes(suite: str, k: int, seed: int = 0) -> tuple[list[Any], int]:
    """k routes drawn without replacement by a seeded generator, and the suite size."""
    from lcs_sumo.routes.suite import load_suite

    routes = load_suite(suite)
    idx = np.random.default_rng(seed).choice(len(routes), size=min(k, len(routes)), replace=False)
    return [routes[i] for i in sorted(idx)], len(routes)


def _run(tasks: list, workers: int, out: Path) -> dict[str, Any]:
    from lcs_sumo.evaluate.runner import RunConfig, run_tasks
    from lcs_sumo.evaluate.store import RecordStore

    t0 = time.perf_counter()
    run_tasks(RunConfig(suite="bench", tasks=tasks, out_dir=out, workers=workers,
                        progress=False, report=False, media=False))
    wall = time.perf_counter() - t0
    rows = [r["row"] for r in RecordStore(out).load_records()]
    steps = sum(int(r["steps"]) for r in rows)
    sim = sum(float(r["sim_time_s"]) for r in rows)
    return {"workers": workers, "episodes": len(rows), "wall_s": wall, "steps": steps,
            "sim_time_s": sim, "steps_per_s_per_worker": steps / wall / workers,
            "rtf_per_worker": sim / wall / workers,
            "crashed": sum(str(r["status"]).startswith("Crashed") for r in rows),
            "episode_wall_s": {v: float(np.mean([r["wall_time_s"] for r in rows
                                                 if r["variant"] == v]))
                               for v in sorted({r["variant"] for r in rows})}}


def bench_closed_loop(suite: str, n_routes: int, variants: list[str], policies: list,
                      n_seeds: int, workers=(1, 2), episode: dict | None = None) -> dict[str, Any]:
    """Run the sample once per worker count; return per-run figures and the estimate.

    ``episode``: EpisodeConfig keyword arguments (the main job's defaults, frame capture
    included, so the estimate covers what ``python -m lcs_sumo.run`` really does)."""
    from lcs_sumo.evaluate.tasks import make_tasks
    from lcs_sumo.steering.registry import SteeringRegistry
    from lcs_sumo.steering.spec import resolve_steering

    routes, suite_size = sample_routes(suite, n_routes)
    var_params = resolve_steering(",".join(variants), SteeringRegistry())
    tasks = make_tasks(routes, var_params, policies[:1], episode=episode)
    runs = []
    with tempfile.TemporaryDirectory(prefix="lcs_bench_") as tmp:
        for w in workers:
            runs.append(_run(tasks, w, Path(tmp) / f"w{w}"))
    by_w = {r["workers"]: r for r in runs}
    out: dict[str, Any] = {"sample_routes": [r.route_id for r in routes], "runs": runs,
                           "episode": dict(episode or {})}
    if 1 in by_w and 2 in by_w:
        out["scaling_2_over_1"] = (by_w[2]["steps"] / by_w[2]["wall_s"]) / (
            by_w[1]["steps"] / by_w[1]["wall_s"])
        # Episode times from the 2-worker run already include the two workers' contention;
        # a long suite has no idle tail, so wall = sum of episode times / 2 (+ start-up).
        per_route_s = sum(by_w[2]["episode_wall_s"].values())  # one route, every variant
        out["main_job_estimate_s"] = per_route_s * suite_size * n_seeds / 2
        out["main_job_basis"] = (f"{len(routes)} of {suite_size} {suite} routes x "
                                 f"{len(variants)} variants, episode times with 2 workers; x "
                                 f"{n_seeds} seeds / 2 workers; a small sample, so a rough guide")
    return out


def bench_step_breakdown(suite: str, n_routes: int, policy: Any, episode: dict | None = None,
                         seed: int = 1) -> dict[str, Any]:
    """Where a closed-loop step's time goes: ``n_routes`` sampled routes driven in this
    process by ``policy`` (a PolicySpec) with no steering, each phase's mean wall time [ms]
    per step (lcs_sumo.evaluate.episode.PHASES), over all steps of the sample. ``harness_ms``
    is the loop's own work: every phase but SUMO's simulationStep and the driver's model."""
    from lcs_sumo.evaluate.episode import PHASES, EpisodeConfig, run_episode
    from lcs_sumo.steering.registry import SteeringRegistry
    from lcs_sumo.steering.spec import SteeringSpec
    from lcs_sumo.steering.steered_driver import build_driver

    routes, _ = sample_routes(suite, n_routes, seed=seed)
    reg = SteeringRegistry()
    driver = build_driver(policy.name, policy.ckpt or None, policy.table or None,
                          policy.backend, SteeringSpec("none"), reg)
    totals, steps = dict.fromkeys(PHASES, 0.0), 0
    for route in routes:
        res = run_episode(route, driver, EpisodeConfig(**dict(episode or {})))
        n = int(res.steps)
        for k, ms in res.meta["phase_ms_per_step"].items():
            totals[k] += ms * n
        steps += n
    per = {k: v / max(steps, 1) for k, v in totals.items()}
    return {"routes": [r.route_id for r in routes], "steps": steps, "ms_per_step": per,
            "harness_ms": sum(v for k, v in per.items() if k not in ("sumo_step", "driver")),
            "total_ms": sum(per.values())}
