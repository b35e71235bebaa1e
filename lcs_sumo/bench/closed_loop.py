"""Closed-loop throughput with 1 and 2 workers, and the main job's extrapolated duration.

The same sample of tasks (routes x variants, training seed 0) runs through the real runner
(process pool, real SUMO, the shipped policy) once per worker count, into throw-away folders.
Per-worker steps/s and real-time factor come from the records.

The main job estimate (:func:`bench_main_job_estimate`) runs a stratified sample instead:
two routes of every scenario, plus one of every town the scenarios left out, with every
variant and the expert, as the main job runs them (2 workers, failure media written). The
sample measures this machine's time per step of every row at every traffic density (the
number of vehicles is what a step's cost depends on most). How many steps each of the job's
episodes takes is known where the committed study (reports/study/results.csv) holds it on
the same checkpoints, since the same seeds give the same episodes. An episode without a
committed length is predicted by the mean of its scenario in the sample (the fallback, also
reported alone: two routes of a scenario say little of the others' length).
The sample's wall time, less the idle worker time at its end (a short run's last episodes
leave workers idle; a long job's hardly do), scaled by (predicted episode time of the whole
job) / (episode time of the sample), is the estimate, so media writing and the time between
episodes scale with it.
"""

from __future__ import annotations

import sys
import tempfile
import time
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from lcs_sumo.bench.breakdown import row_key, phase_breakdown

if TYPE_CHECKING:
    from lcs_sumo.policy.registry import PolicyRegistry
    from lcs_sumo.steering.registry import SteeringRegistry


def sample_routes(suite: str, k: int, seed: int = 0) -> list[Any]:
    """k routes drawn without replacement by a seeded generator."""
    from lcs_sumo.routes.suite import load_suite

    routes = load_suite(suite)
    idx = np.random.default_rng(seed).choice(len(routes), size=min(k, len(routes)), replace=False)
    return [routes[i] for i in sorted(idx)]


def stratified_routes(suite: str, seed: int = 0, per_scenario: int = 2
                      ) -> tuple[list[Any], list[Any]]:
    """(sample, suite routes): ``per_scenario`` seeded routes of every scenario, each
    preferring a town and then a traffic density the sample lacks, then one per town still
    missing, so every scenario, town and density is in it."""
    from lcs_sumo.routes.suite import load_suite

    routes = load_suite(suite)
    rng = np.random.default_rng(seed)
    chosen: list[Any] = []

    def pick(pool: list[Any]) -> None:
        pool = [r for r in pool if r not in chosen] or pool
        towns, densities = {c.town for c in chosen}, {c.density for c in chosen}
        fresh = [r for r in pool if r.town not in towns] or pool
        fresh = [r for r in fresh if r.density not in densities] or fresh
        chosen.append(fresh[int(rng.integers(len(fresh)))])

    for scenario in sorted({r.scenario for r in routes}):
        for _ in range(per_scenario):
            pick([r for r in routes if r.scenario == scenario])
    for town in sorted({r.town for r in routes} - {c.town for c in chosen}):
        pick([r for r in routes if r.town == town])
    return sorted(chosen, key=lambda r: r.route_id), routes


def _run(tasks: list, workers: int, out: Path, registry: SteeringRegistry,
         policy_registry: PolicyRegistry, media: bool = False) -> tuple[dict[str, Any], list[dict]]:
    """Run ``tasks`` into ``out`` (drivers from the two registries): (throughput figures, the
    records' rows)."""
    from lcs_sumo.evaluate.runner import RunConfig, run_tasks
    from lcs_sumo.evaluate.store import RecordStore

    t0 = time.perf_counter()
    run_tasks(RunConfig(suite="bench", tasks=tasks, out_dir=out, workers=workers,
                        progress=False, report=False, media=media,
                        steering_registry=registry, policy_registry=policy_registry))
    wall = time.perf_counter() - t0
    store = RecordStore(out)
    records = store.load_records()
    rows = [r["row"] for r in records]
    steps = sum(int(r["steps"]) for r in rows)
    done = sorted(store.record_path(r["task_id"]).stat().st_mtime for r in rows)
    # the pool's last moments, when fewer tasks are left than workers: idle worker time a
    # long job hardly has (records are written as episodes end, so their times say when)
    tail_idle = sum(done[-1] - done[-1 - i] for i in range(1, min(workers, len(done))))
    sim = sum(float(r["sim_time_s"]) for r in rows)
    return {"workers": workers, "episodes": len(rows), "wall_s": wall, "steps": steps,
            "sim_time_s": sim, "steps_per_s_per_worker": steps / wall / workers,
            "rtf_per_worker": sim / wall / workers,
            "crashed": sum(str(r["status"]).startswith("Crashed") for r in rows),
            "tail_idle_worker_s": tail_idle,
            "phases": phase_breakdown(records, workers),
            "episode_wall_s": {v: float(np.mean([r["wall_time_s"] for r in rows
                                                 if r["variant"] == v]))
                               for v in sorted({r["variant"] for r in rows})}}, rows


def bench_closed_loop(suite: str, n_routes: int, variants: list[str], policies: list,
                      registry: SteeringRegistry, policy_registry: PolicyRegistry,
                      workers=(1, 2), episode: dict | None = None) -> dict[str, Any]:
    """Run the sample once per worker count; return per-run figures and the 2/1 scaling.

    ``variants`` are resolved in ``registry``, policies in ``policy_registry``; ``episode``:
    EpisodeConfig keyword arguments (the main job's defaults, frame capture included, so the figures cover what
    ``python -m lcs_sumo.run`` really does)."""
    from lcs_sumo.evaluate.tasks import make_tasks
    from lcs_sumo.steering.spec import resolve_steering

    routes = sample_routes(suite, n_routes)
    var_params = resolve_steering(",".join(variants), registry)
    tasks = make_tasks(routes, var_params, policies[:1], episode=episode)
    with tempfile.TemporaryDirectory(prefix="lcs_bench_") as tmp:
        runs = [_run(tasks, w, Path(tmp) / f"w{w}", registry, policy_registry)[0]
                for w in workers]
    return {"sample_routes": [r.route_id for r in routes], "runs": runs,
            "episode": dict(episode or {}), **scaling_figures(runs)}


def scaling_figures(runs: list[dict[str, Any]]) -> dict[str, float]:
    """``scaling_2_over_1``: steps per second of wall time with 2 workers over 1 (the same
    tasks); ``episode_time_2_over_1``: the summed wall time of those episodes themselves with
    two at once over one at a time, the part of the loss that is the two cores slowing each
    other, apart from the workers' start-up (model exports) and a short run's idle tail."""
    by_w = {r["workers"]: r for r in runs}
    if 1 not in by_w or 2 not in by_w:
        return {}
    out = {"scaling_2_over_1": (by_w[2]["steps"] / by_w[2]["wall_s"]) / (
        by_w[1]["steps"] / by_w[1]["wall_s"])}
    one, two = (by_w[w]["phases"]["episode_wall_s"] for w in (1, 2))
    if one > 0:
        out["episode_time_2_over_1"] = two / one
    return out


def scale_sample_wall(rows: list[dict], routes: list[Any], rows_for: list[tuple[str, int]],
                      wall_s: float, steps: dict[tuple[str, str], int] | None = None,
                      notes: list[str] | None = None) -> float:
    """The job's wall time [s] from a sample run's records and wall time: each of ``routes``
    runs every (row key, times) of ``rows_for`` (a variant name times the seeds, or
    ``expert`` once). Where ``steps`` gives the steps of a (row key, route id) (all its
    episodes together, known from committed results on the same checkpoints), that work
    costs the sample's time per step of the key at the route's traffic density (the
    strongest factor of a step's cost: more vehicles); elsewhere a route's
    episode time is the mean of its scenario's sample episodes of that key. The sample's
    wall time is scaled by predicted / sampled episode time. A (key, scenario) the sample
    lacks (its episodes lost on a loaded machine) falls back to the key's mean over the
    sample, then to every sample episode's mean (:func:`_fallback_means`), and one line
    saying so goes to ``notes``; no sample episode at all gives nan."""
    times: dict[tuple[str, str], list[float]] = {}
    per_density: dict[tuple[str, str], list[float]] = {}
    for row in rows:
        key = row_key(row.get("policy"), row["variant"])
        times.setdefault((key, row["scenario"]), []).append(float(row["wall_time_s"]))
        if steps:
            acc = per_density.setdefault((key, row["density"]), [0.0, 0.0])
            acc[0] += float(row["wall_time_s"])
            acc[1] += float(row["steps"])
    mean = {k: float(np.mean(v)) for k, v in times.items()}
    step_s = {k: w / n for k, (w, n) in per_density.items() if n > 0}

    def known(key: str, r: Any) -> float | None:
        """Seconds of the committed steps of (key, route), None where not committed."""
        if not steps or (key, r.route_id) not in steps or (key, r.density) not in step_s:
            return None
        return steps[(key, r.route_id)] * step_s[(key, r.density)]

    plan = [(key, n, r, known(key, r)) for r in routes for key, n in rows_for]
    missing = sorted({(k, r.scenario) for k, _, r, s in plan if s is None} - set(mean))
    if missing:
        if not rows:
            if notes is not None:
                notes.append("main-job estimate: no sample episode finished, no estimate")
            return float("nan")
        mean.update(_fallback_means(rows, missing, notes))
    predicted = sum(mean[(k, r.scenario)] * n if s is None else s for k, n, r, s in plan)
    sampled = sum(float(row["wall_time_s"]) for row in rows)
    return wall_s * predicted / sampled


def _fallback_means(rows: list[dict], missing: list[tuple[str, str]],
                    notes: list[str] | None) -> dict[tuple[str, str], float]:
    """Episode times for the (row key, scenario) pairs the sample lacks: the key's mean over
    its sample episodes, else the mean of every sample episode; one line in ``notes``."""
    by_key: dict[str, list[float]] = {}
    for row in rows:
        by_key.setdefault(row_key(row.get("policy"), row["variant"]), []).append(
            float(row["wall_time_s"]))
    overall = float(np.mean([w for ws in by_key.values() for w in ws]))
    out = {(k, sc): float(np.mean(by_key[k])) if k in by_key else overall for k, sc in missing}
    if notes is not None:
        shown = ", ".join(f"{k}/{sc}" for k, sc in missing[:3])
        more = f" and {len(missing) - 3} more" if len(missing) > 3 else ""
        notes.append(f"main-job estimate: no sample episode for {len(missing)} (row, scenario) "
                     f"pairs ({shown}{more}); they take their row's sample mean "
                     f"({sum(k in by_key for k, _ in missing)}) or every sample episode's "
                     f"mean ({sum(k not in by_key for k, _ in missing)})")
    return out


def committed_steps(tasks: list[Any], study_dir: Path | None = None
                    ) -> dict[tuple[str, str], int]:
    """{(row key, route id): steps of all its seeds' episodes} for the job ``tasks`` whose
    every episode the committed study ledger holds on the same checkpoints. An episode's
    length is a property of the model and the route (the same seeds give the same results),
    so with it only the speed per step has to be measured; empty without a study."""
    import json

    import pandas as pd

    from lcs_sumo.paths import reports_dir
    from lcs_sumo.core.hashing import sha256_file

    study_dir = study_dir or reports_dir() / "study"
    try:
        shas = json.loads((study_dir / "study.json").read_text()).get("checkpoints") or {}
        ledger = pd.read_csv(study_dir / "results.csv", usecols=["task_id", "steps"])
    except (OSError, ValueError, KeyError):
        return {}
    have = dict(zip(ledger["task_id"].astype(str), ledger["steps"]))
    same: dict[str, bool] = {}
    totals: dict[tuple[str, str], int] = {}
    unknown: set[tuple[str, str]] = set()
    for t in tasks:
        key = (row_key(t.policy.name, t.variant), t.route.route_id)
        if t.policy.name != "expert":
            if t.policy.ckpt not in same:
                same[t.policy.ckpt] = shas.get(str(t.seed)) == sha256_file(t.policy.ckpt)
            if not same[t.policy.ckpt]:
                unknown.add(key)
                continue
        n = have.get(t.task_id)
        if n is None or n != n:  # missing or NaN
            unknown.add(key)
            continue
        totals[key] = totals.get(key, 0) + int(n)
    return {k: v for k, v in totals.items() if k not in unknown}


def job_tasks(routes: list[Any], variants: list[str], policies: list, episode: dict | None,
              registry: SteeringRegistry, expert: bool = True) -> list[Any]:
    """The main job's tasks on ``routes``: every variant (resolved in ``registry``) on every
    policy, and the expert."""
    from lcs_sumo.evaluate.tasks import PolicySpec, make_tasks
    from lcs_sumo.steering.spec import SteeringSpec, resolve_steering

    specs = resolve_steering(",".join(variants), registry)
    tasks = make_tasks(routes, specs, policies, episode=episode)
    if expert:
        tasks += make_tasks(routes, [SteeringSpec("none")],
                            [PolicySpec(0, "", "", name="expert")], episode=episode)
    return sorted(tasks, key=lambda t: t.task_id)


def bench_main_job_estimate(suite: str, variants: list[str], policies: list, n_seeds: int,
                            registry: SteeringRegistry, policy_registry: PolicyRegistry,
                            episode: dict | None = None,
                            workers: int = 2,
                            expert: bool = True, seed: int = 0) -> dict[str, Any]:
    """The default main job's wall time [s] from a stratified sample (module doc): every
    variant on training seed 0 and the expert once per route, media written, ``workers``
    processes. The job's episodes cost the sample's time per step of their row and density
    times their steps where the committed study holds them on the same checkpoints
    (:func:`committed_steps`), else their scenario's sample episode time; ``n_seeds`` seeds."""
    sample, routes = stratified_routes(suite, seed)
    tasks = job_tasks(sample, variants, policies[:1], episode, registry, expert)
    rows_for = [(v, n_seeds) for v in variants] + ([("expert", 1)] if expert else [])
    steps = committed_steps(job_tasks(routes, variants, policies[:n_seeds], episode, registry,
                                      expert))
    with tempfile.TemporaryDirectory(prefix="lcs_bench_") as tmp:
        run, rows = _run(tasks, workers, Path(tmp) / "sample", registry, policy_registry,
                         media=True)
    # a job of thousands of episodes has no idle tail to speak of: leave the sample's out
    busy_wall = run["wall_s"] - run["tail_idle_worker_s"] / workers
    notes: list[str] = []
    estimate = scale_sample_wall(rows, routes, rows_for, busy_wall, steps, notes)
    by_scenario = scale_sample_wall(rows, routes, rows_for, busy_wall)
    for note in notes:
        print(f"warning: {note}", file=sys.stderr)
    n_episodes = len(routes) * sum(seeds for _, seeds in rows_for)
    n_known = len(steps)
    return {"sample_routes": [r.route_id for r in sample], "phases": run["phases"],
            "sample_scenarios": sorted({r.scenario for r in sample}),
            "sample_towns": sorted({r.town for r in sample}),
            "sample_episodes": run["episodes"], "sample_wall_s": run["wall_s"],
            "sample_tail_idle_worker_s": run["tail_idle_worker_s"],
            "workers": workers, "job_episodes": n_episodes,
            "main_job_estimate_s": estimate,
            "main_job_estimate_by_scenario_s": by_scenario,
            "routes_rows_with_committed_steps": n_known,
            "estimate_notes": notes,
            "basis": (f"{len(sample)} of {len(routes)} {suite} routes (every scenario and "
                      f"town) x {len(variants)} variants{' + expert' if expert else ''}, "
                      f"{workers} workers, media written; {n_known} of "
                      f"{len(routes) * len(rows_for)} (route, row) pairs at their committed "
                      f"steps (reports/study) x the sample's time per step at their density, the "
                      f"rest at their scenario's sample episode time, x {n_seeds} seeds")}
