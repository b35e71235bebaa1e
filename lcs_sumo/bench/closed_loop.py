"""Closed-loop throughput with 1 and 2 workers, and the main job's extrapolated duration.

The same sample of tasks (routes x variants, training seed 0) runs through the real runner
(process pool, real SUMO, the shipped policy) once per worker count, into throw-away folders.
Per-worker steps/s and real-time factor come from the records.

The main job estimate (:func:`bench_main_job_estimate`) runs a stratified sample instead: one
route of every scenario, plus one of every town the scenarios left out, with every variant
and the expert, as the main job runs them (2 workers, failure media written). Each suite
route's episode time is predicted by the mean of its scenario in the sample; the sample's
wall time, scaled by (predicted episode time of the whole job) / (episode time of the
sample), is the estimate, so media writing and start-up scale with it.
"""

from __future__ import annotations

import tempfile
import time
from pathlib import Path
from typing import Any

import numpy as np


def sample_routes(suite: str, k: int, seed: int = 0) -> list[Any]:
    """k routes drawn without replacement by a seeded generator."""
    from lcs_sumo.routes.suite import load_suite

    routes = load_suite(suite)
    idx = np.random.default_rng(seed).choice(len(routes), size=min(k, len(routes)), replace=False)
    return [routes[i] for i in sorted(idx)]


def stratified_routes(suite: str, seed: int = 0) -> tuple[list[Any], list[Any]]:
    """(sample, suite routes): one seeded route per scenario, preferring a town the sample
    lacks, then one per town still missing, so every scenario and every town is in it."""
    from lcs_sumo.routes.suite import load_suite

    routes = load_suite(suite)
    rng = np.random.default_rng(seed)
    chosen: list[Any] = []

    def pick(pool: list[Any]) -> None:
        have = {c.town for c in chosen}
        fresh = [r for r in pool if r.town not in have] or pool
        chosen.append(fresh[int(rng.integers(len(fresh)))])

    for scenario in sorted({r.scenario for r in routes}):
        pick([r for r in routes if r.scenario == scenario])
    for town in sorted({r.town for r in routes} - {c.town for c in chosen}):
        pick([r for r in routes if r.town == town])
    return sorted(chosen, key=lambda r: r.route_id), routes


def _run(tasks: list, workers: int, out: Path,
         media: bool = False) -> tuple[dict[str, Any], list[dict]]:
    """Run ``tasks`` into ``out``: (throughput figures, the records' rows)."""
    from lcs_sumo.evaluate.runner import RunConfig, run_tasks
    from lcs_sumo.evaluate.store import RecordStore

    t0 = time.perf_counter()
    run_tasks(RunConfig(suite="bench", tasks=tasks, out_dir=out, workers=workers,
                        progress=False, report=False, media=media))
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
                               for v in sorted({r["variant"] for r in rows})}}, rows


def bench_closed_loop(suite: str, n_routes: int, variants: list[str], policies: list,
                      workers=(1, 2), episode: dict | None = None) -> dict[str, Any]:
    """Run the sample once per worker count; return per-run figures and the 2/1 scaling.

    ``episode``: EpisodeConfig keyword arguments (the main job's defaults, frame capture
    included, so the figures cover what ``python -m lcs_sumo.run`` really does)."""
    from lcs_sumo.evaluate.tasks import make_tasks
    from lcs_sumo.steering.registry import SteeringRegistry
    from lcs_sumo.steering.spec import resolve_steering

    routes = sample_routes(suite, n_routes)
    var_params = resolve_steering(",".join(variants), SteeringRegistry())
    tasks = make_tasks(routes, var_params, policies[:1], episode=episode)
    with tempfile.TemporaryDirectory(prefix="lcs_bench_") as tmp:
        runs = [_run(tasks, w, Path(tmp) / f"w{w}")[0] for w in workers]
    by_w = {r["workers"]: r for r in runs}
    out: dict[str, Any] = {"sample_routes": [r.route_id for r in routes], "runs": runs,
                           "episode": dict(episode or {})}
    if 1 in by_w and 2 in by_w:
        out["scaling_2_over_1"] = (by_w[2]["steps"] / by_w[2]["wall_s"]) / (
            by_w[1]["steps"] / by_w[1]["wall_s"])
    return out


def scale_sample_wall(rows: list[dict], routes: list[Any], rows_for: list[tuple[str, int]],
                      wall_s: float) -> float:
    """The job's wall time [s] from a sample run's records and wall time: each of ``routes``
    runs every (row key, times) of ``rows_for`` (a variant name times the seeds, or
    ``expert`` once), its episode time the mean of its scenario's sample episodes of that
    key; the sample's wall time is scaled by predicted / sampled episode time."""
    times: dict[tuple[str, str], list[float]] = {}
    for row in rows:
        key = "expert" if row.get("policy") == "expert" else row["variant"]
        times.setdefault((key, row["scenario"]), []).append(float(row["wall_time_s"]))
    mean = {k: float(np.mean(v)) for k, v in times.items()}
    missing = sorted({(k, r.scenario) for r in routes for k, _ in rows_for} - set(mean))
    if missing:
        raise ValueError(f"expected a sample episode for every (row, scenario), got none for "
                         f"{missing[:3]}")
    predicted = sum(mean[(key, r.scenario)] * n for r in routes for key, n in rows_for)
    sampled = sum(float(row["wall_time_s"]) for row in rows)
    return wall_s * predicted / sampled


def bench_main_job_estimate(suite: str, variants: list[str], policies: list, n_seeds: int,
                            episode: dict | None = None, workers: int = 2,
                            expert: bool = True, seed: int = 0) -> dict[str, Any]:
    """The default main job's wall time [s] from a stratified sample (module doc): every
    variant on training seed 0 and the expert once per route, media written, ``workers``
    processes; the suite's episode times predicted per scenario, ``n_seeds`` seeds."""
    from lcs_sumo.evaluate.tasks import PolicySpec, make_tasks
    from lcs_sumo.steering.registry import SteeringRegistry
    from lcs_sumo.steering.spec import SteeringSpec, resolve_steering

    sample, routes = stratified_routes(suite, seed)
    specs = resolve_steering(",".join(variants), SteeringRegistry())
    tasks = make_tasks(sample, specs, policies[:1], episode=episode)
    rows_for = [(v, n_seeds) for v in variants]
    if expert:
        tasks += make_tasks(sample, [SteeringSpec("none")],
                            [PolicySpec(0, "", "", name="expert")], episode=episode)
        rows_for.append(("expert", 1))
    with tempfile.TemporaryDirectory(prefix="lcs_bench_") as tmp:
        run, rows = _run(sorted(tasks, key=lambda t: t.task_id), workers,
                         Path(tmp) / "sample", media=True)
    estimate = scale_sample_wall(rows, routes, rows_for, run["wall_s"])
    n_episodes = len(routes) * sum(seeds for _, seeds in rows_for)
    return {"sample_routes": [r.route_id for r in sample],
            "sample_scenarios": sorted({r.scenario for r in sample}),
            "sample_towns": sorted({r.town for r in sample}),
            "sample_episodes": run["episodes"], "sample_wall_s": run["wall_s"],
            "workers": workers, "job_episodes": n_episodes,
            "main_job_estimate_s": estimate,
            "basis": (f"{len(sample)} of {len(routes)} {suite} routes (every scenario and "
                      f"town) x {len(variants)} variants{' + expert' if expert else ''}, "
                      f"{workers} workers, media written; episode times per scenario, x "
                      f"{n_seeds} seeds")}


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

    routes = sample_routes(suite, n_routes, seed=seed)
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
