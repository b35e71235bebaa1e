"""The bench's parts and their Markdown: per-variant decision latency per runtime, the
deterministic runtime's cost, BEV and SUMO step timings, the closed-loop sample and the main
job's estimate (:func:`run_bench`); the tool is lcs_sumo.tools.bench (``python -m lcs_sumo.bench``).
"""

from __future__ import annotations

import platform
import time
from typing import TYPE_CHECKING, Any

from lcs_sumo.core.errors import CheckpointError
if TYPE_CHECKING:
    from lcs_sumo.policy.registry import PolicyRegistry
    from lcs_sumo.steering.registry import SteeringRegistry


VARIANTS = ("none", "cfg_action", "cfg_latent", "lcs")


def _default_policy() -> tuple[list, Any, Any]:
    from lcs_sumo.evaluate.tasks import PolicySpec
    from lcs_sumo.policy.models.centroid_table import CentroidTable
    from lcs_sumo.policy.models.checkpoint import load_checkpoint
    from lcs_sumo.policy.models.shipped import default_checkpoints

    found = default_checkpoints(existing_only=True)
    if not found:
        raise CheckpointError("no shipped model under models/default/seed*/ (see "
                              "models/default/MODEL_CARD.md for the commands that build it)")
    seed, ck, tb = found[0]
    loaded = load_checkpoint(ck)
    table = CentroidTable.load(tb, loaded.sha256)
    policies = [PolicySpec(s, str(c), str(t)) for s, c, t in found]
    return policies, loaded.model, table


def _latency(model: Any, table: Any, n: int, backend: str,
             reg: SteeringRegistry) -> dict[str, Any]:
    """Per-variant decision latency on ``backend`` (wrapped as load_policy wraps it)."""
    from lcs_sumo.policy.runtimes.backends import wrap_model
    from lcs_sumo.steering.latency import latency_ratios, measure_latency

    variants = {v: reg.create(v) for v in VARIANTS}
    wrapped = wrap_model(model, backend)
    out: dict[str, Any] = {}
    for mode, batched in (("sequential", False), ("batched", True)):
        ms = measure_latency(wrapped, variants, n=n, threads=1, batched_cfg=batched, table=table)
        out[mode] = {"latency_ms": ms, "ratios": latency_ratios(ms)}
    return out


def deterministic_cost(model: Any, table: Any, n: int, registry: Any) -> dict[str, Any]:
    """ms per decision (wall and CPU) of the default runtime, the eager module and
    ``--deterministic``, interleaved in one run (none and lcs), and the deterministic one's
    ratio to each in CPU time (the wall time's ratio grows with the machine's load);
    ``registry`` is the bench's steering registry."""
    from lcs_sumo.policy.runtimes.backends import wrap_model
    from lcs_sumo.steering.latency import measure_backend_cost

    default = _backends()[0]
    runtimes = list(dict.fromkeys((default, "eager", "deterministic")))
    ms = measure_backend_cost({b: wrap_model(model, b) for b in runtimes},
                              {v: registry.create(v) for v in ("none", "lcs")}, table, n=n)
    cpu = ms["cpu_ms"]
    det = cpu["deterministic"]
    return {"default": default, "latency_ms": ms["wall_ms"], "cpu_ms": cpu,
            "ratio": {v: det[v] / cpu[default][v] for v in det},
            "ratio_to_eager": {v: det[v] / cpu["eager"][v] for v in det}}


def _backends() -> list[str]:
    """The default runtime first (what the runner uses), then TorchScript for comparison."""
    from lcs_sumo.policy.runtimes import onnx_backend

    return ["onnxruntime", "torchscript"] if onnx_backend.available() else ["torchscript"]


def run_bench(quick: bool, registry: SteeringRegistry, policy_registry: PolicyRegistry
              ) -> dict[str, Any]:
    """Every part of the bench, with the caller's steering and policy registries."""
    from lcs_sumo.bench.closed_loop import bench_closed_loop
    from lcs_sumo.bench.sim_step import bench_sim_step
    from lcs_sumo.observe.benchmark import bench_bev
    from lcs_sumo.towns import town_net_path

    t0 = time.perf_counter()
    policies, model, table = _default_policy()
    from lcs_sumo.evaluate.machine import machine_info

    info = machine_info()  # the record run.json keeps: timings, like results, depend on it
    res: dict[str, Any] = {
        "date": time.strftime("%Y-%m-%d %H:%M:%S %Z"), "quick": quick,
        "machine": ", ".join(x for x in (info["cpu"], info["arch"], info["isa"]) if x),
        "machine_info": info, "python": platform.python_version(), "cpus": info["cpus"],
    }
    by_backend = {b: _latency(model, table, 100 if quick else 300, b, registry)
                  for b in _backends()}
    res["backend"], lat = next(iter(by_backend.items()))
    res["latency_ms"] = lat["sequential"]["latency_ms"]
    res["ratios"] = lat["sequential"]["ratios"]
    res["latency_batched_cfg"] = lat["batched"]
    res["latency_by_backend"] = by_backend
    res["deterministic_cost"] = deterministic_cost(model, table, 100 if quick else 300, registry)
    bev_net = town_net_path("spider_town")
    res["bev"] = bench_bev(bev_net, n_vehicles=100, frames=200 if quick else 500)
    res["sim_step"] = bench_sim_step(town_net_path("highway_town"), counts=(50, 100, 200),
                                     steps=150 if quick else 400)
    from lcs_sumo.evaluate.request import DEFAULT_DECISION_EVERY
    from lcs_sumo.evaluate.plan import episode_kwargs

    res["closed_loop"] = bench_closed_loop(
        "town_all", n_routes=3 if quick else 8, variants=list(VARIANTS), policies=policies,
        registry=registry, policy_registry=policy_registry,
        episode=episode_kwargs(DEFAULT_DECISION_EVERY, media=True))
    from lcs_sumo.bench.closed_loop import bench_main_job_estimate

    res["main_job"] = bench_main_job_estimate(
        "town_all", list(VARIANTS), policies, n_seeds=len(policies), registry=registry,
        policy_registry=policy_registry, episode=episode_kwargs(DEFAULT_DECISION_EVERY, media=True))
    # where a step's time goes: the sample's records (every row, 2 workers, media), the job's mix
    res["step_breakdown"] = breakdown = res["main_job"].pop("phases")
    breakdown["routes"] = res["main_job"]["sample_routes"]
    # the same ratios as the sample's episodes paid them (beside `ratios`, the isolated loop)
    res["ratios_closed_loop"] = breakdown.get("decision_latency", {}).get("ratios", {})
    at50 = next((s["step_ms_mean"] for s in res["sim_step"] if s["vehicles_target"] == 50), None)
    if at50:
        breakdown["sumo_step_ms_at_50_vehicles"] = at50
        breakdown["harness_over_sumo_50"] = breakdown["harness_ms"] / at50
    if "floor_s" in breakdown:  # the sample's floor share, applied to the estimate
        share = breakdown["floor_s"] / breakdown["episodes_over_workers_s"]
        res["main_job"]["main_job_floor_s"] = share * res["main_job"]["main_job_estimate_s"]
    res["bench_wall_s"] = time.perf_counter() - t0
    return res


def to_markdown(r: dict[str, Any]) -> str:
    lines = [f"# lcs_sumo benchmark ({r['date']}, {r['machine']}, {r['cpus']} CPUs"
             f"{', quick' if r['quick'] else ''})", "",
             "## Decision latency [ms per decision, batch 1, 1 thread, median]", "",
             f"The runner uses `{r.get('backend', 'torchscript')}` (`--backend auto`).", "",
             "| backend | CFG passes | " + " | ".join(VARIANTS) + " | lcs/none | cfg_action/none | "
             "cfg_latent/none | lcs/cfg_action |", "|---" * (len(VARIANTS) + 6) + "|"]
    by_backend = r.get("latency_by_backend") or {r.get("backend", "torchscript"): {
        "sequential": {"latency_ms": r["latency_ms"], "ratios": r["ratios"]},
        "batched": r["latency_batched_cfg"]}}
    for backend, modes in by_backend.items():
        for mode in ("sequential", "batched"):
            ms, ra = modes[mode]["latency_ms"], modes[mode]["ratios"]
            lines.append(f"| {backend} | {mode} | " + " | ".join(f"{ms[v]:.2f}" for v in VARIANTS)
                         + " | " + " | ".join(f"{ra.get(k, float('nan')):.2f}" for k in (
                             "lcs/none", "cfg_action/none", "cfg_latent/none", "lcs/cfg_action"))
                         + " |")
    det = r.get("deterministic_cost")
    if det:
        ms, ra = det["cpu_ms"], det["ratio"]
        lines += ["", f"`--deterministic` against `{det['default']}` (CPU ms per decision, "
                  "interleaved): " + ", ".join(
            f"{v} {ms['deterministic'][v]:.2f} vs {ms[det['default']][v]:.2f} ms ({ra[v]:.1f}x; "
            f"{det['ratio_to_eager'][v]:.1f}x the eager module's)" for v in ra) + "."]
    cl = r.get("ratios_closed_loop")
    if cl:
        lines += ["", "Inside the closed loop (every decision of the main-job sample's episodes, "
                  "2 workers, `onnxruntime`, CFG sequential): " + ", ".join(
                      f"{k} {v:.2f}" for k, v in cl.items()) + "."]
    b = r["bev"]
    lines += ["", "## BEV render [ms per frame, 100 vehicles]", "",
              f"mean {b['ms_per_frame_mean']:.3f}, p50 {b['ms_per_frame_p50']:.3f}, "
              f"p95 {b['ms_per_frame_p95']:.3f}", "",
              "## SUMO simulationStep [ms]", "", "| vehicles (target) | vehicles (mean) | p50 | "
              "mean |", "|---|---|---|---|"]
    for s in r["sim_step"]:
        lines.append(f"| {s['vehicles_target']} | {s['vehicles_mean']:.0f} | "
                     f"{s['step_ms_p50']:.3f} | {s['step_ms_mean']:.3f} |")
    sb = r.get("step_breakdown")
    if sb:
        from lcs_sumo.bench.breakdown import breakdown_markdown

        lines += ["", breakdown_markdown(
            {k: v for k, v in sb.items() if k != "floor_s"},
            f"One closed-loop step, by phase (the main-job sample: {len(sb['routes'])} "
            f"routes, every row, {sb.get('workers', 2)} workers, media written)").rstrip()]
        if "harness_over_sumo_50" in sb:
            lines += ["", f"Harness Python per step / SUMO step at 50 vehicles "
                      f"({sb['sumo_step_ms_at_50_vehicles']:.3f} ms): "
                      f"{sb['harness_over_sumo_50']:.2f}"]
    c = r["closed_loop"]
    lines += ["", "## Closed loop (real SUMO + shipped policy, all four variants)", "",
              "| workers | episodes | wall [s] | steps/s per worker | real-time factor per "
              "worker |", "|---|---|---|---|---|"]
    for run in c["runs"]:
        lines.append(f"| {run['workers']} | {run['episodes']} | {run['wall_s']:.1f} | "
                     f"{run['steps_per_s_per_worker']:.0f} | {run['rtf_per_worker']:.1f} |")
    if "scaling_2_over_1" in c:
        lines += ["", f"Scaling 2 workers / 1 worker: {c['scaling_2_over_1']:.2f}"]
        if "episode_time_2_over_1" in c:
            lines[-1] += (f" (the same episodes took {c['episode_time_2_over_1']:.2f}x their "
                          "wall time with two at once: the rest is the workers' start-up and "
                          "the run's idle tail)")
    mj = r.get("main_job")
    if mj:
        lines += ["", f"Default main job (`python -m lcs_sumo.run --routes town_all`, "
                  f"{mj['job_episodes']} episodes), estimated: "
                  f"**{mj['main_job_estimate_s'] / 60:.1f} min** ({mj['basis']}; the sample "
                  f"ran {mj['sample_episodes']} episodes in {mj['sample_wall_s']:.0f} s, "
                  f"{mj.get('sample_tail_idle_worker_s', 0.0):.0f} s of it idle worker time "
                  f"at its end, left out)."
                  + (f" Every episode at its scenario's sample time instead: "
                     f"{mj['main_job_estimate_by_scenario_s'] / 60:.1f} min."
                     if "main_job_estimate_by_scenario_s" in mj else ""), "",
                  "Sample: " + ", ".join(f"`{x}`" for x in mj["sample_routes"])]
        lines += [f"Note: {n}" for n in mj.get("estimate_notes") or []]
        if "main_job_floor_s" in mj:
            lines += ["", f"Of it, SUMO's steps and the drivers alone (the job's floor were the "
                      f"harness's Python free): {mj['main_job_floor_s'] / 60:.1f} min."]
    lines += ["", f"Benchmark wall time: {r['bench_wall_s']:.0f} s", ""]
    return "\n".join(lines)
