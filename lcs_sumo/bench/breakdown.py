"""Where a run's time went, from its records: each episode's per-phase wall time.

Every record keeps ``phase_ms_per_step`` (lcs_sumo.evaluate.episode.PHASES) and its steps, so
a finished run folder, the main job's included, says what a step cost it in every phase and
row, with no rerun. Two parts are not the harness's own: SUMO's ``simulationStep`` and the
driver (the model's decisions, or the expert's planning). Their sum over the run, divided by
the workers, is the job's floor: its wall time if the rest of the loop cost nothing.

    python -m lcs_sumo.bench --breakdown reports/runs/town_all
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from lcs_sumo.core.errors import LcsError

#: Phases that are not the harness's own Python: the simulator's step and the driver.
NOT_HARNESS = ("sumo_step", "driver")


def row_key(policy: str | None, variant: str) -> str:
    """The job row an episode belongs to: its variant, or ``expert``."""
    return "expert" if policy == "expert" else str(variant)


def _summary(phase_s: dict[str, float], steps: int, episodes: int,
             wall_s: float) -> dict[str, Any]:
    per = {k: 1e3 * v / max(steps, 1) for k, v in phase_s.items()}
    return {"episodes": episodes, "steps": steps, "episode_wall_s": wall_s,
            "ms_per_step": per,
            "harness_ms": sum(v for k, v in per.items() if k not in NOT_HARNESS),
            "sumo_and_driver_ms": sum(per[k] for k in NOT_HARNESS if k in per),
            "total_ms": sum(per.values()),
            "wall_ms": 1e3 * wall_s / max(steps, 1)}


def phase_breakdown(records: list[dict[str, Any]], workers: int | None = None
                    ) -> dict[str, Any]:
    """Per-phase time per step over ``records`` (run-store records), overall and per row;
    with ``workers``, the floor [s]: SUMO's and the drivers' time over the workers. Records
    without phase times (crashed episodes, older versions) are counted as skipped."""
    totals: dict[str, float] = {}
    rows: dict[str, dict[str, Any]] = {}
    steps = episodes = skipped = 0
    wall = 0.0
    latency: dict[str, list[float]] = {}
    for rec in records:
        result = rec.get("result") or {}
        key = row_key(rec["row"].get("policy"), rec["row"]["variant"])
        if key != "expert" and result.get("latency_ms"):
            latency.setdefault(key, []).extend(result["latency_ms"])
        phases = (result.get("meta") or {}).get("phase_ms_per_step")
        n = int(result.get("steps") or 0)
        if not phases or n <= 0:
            skipped += 1
            continue
        row = rows.setdefault(key, {"phase_s": {}, "steps": 0, "episodes": 0, "wall_s": 0.0})
        for k, ms in phases.items():
            totals[k] = totals.get(k, 0.0) + ms * n / 1e3
            row["phase_s"][k] = row["phase_s"].get(k, 0.0) + ms * n / 1e3
        w = float(result.get("wall_time_s") or 0.0)
        steps, episodes, wall = steps + n, episodes + 1, wall + w
        row["steps"] += n
        row["episodes"] += 1
        row["wall_s"] += w
    if not episodes:
        raise LcsError("expected records with per-phase step times, got none")
    out = _summary(totals, steps, episodes, wall)
    out["skipped_records"] = skipped
    out["by_row"] = {k: _summary(r["phase_s"], r["steps"], r["episodes"], r["wall_s"])
                     for k, r in sorted(rows.items())}
    if latency:
        out["decision_latency"] = decision_latency(latency)
    if workers:
        out["workers"] = workers
        out["floor_s"] = sum(totals.get(k, 0.0) for k in NOT_HARNESS) / workers
        out["episodes_over_workers_s"] = wall / workers
    return out


def decision_latency(latency_ms: dict[str, list[float]]) -> dict[str, Any]:
    """Median ms per decision of each learned row over all its episodes' decisions, and the
    steering ratios (lcs/none, lcs/cfg_action, ...): the cost as the closed loop pays it,
    with SUMO, the BEV and the other worker running between two decisions."""
    import numpy as np

    from lcs_sumo.steering.latency import latency_ratios

    ms = {k: float(np.median(v)) for k, v in sorted(latency_ms.items())}
    return {"latency_ms": ms, "ratios": latency_ratios(ms),
            "decisions": {k: len(v) for k, v in sorted(latency_ms.items())}}


def run_breakdown(run_dir: str | Path) -> dict[str, Any]:
    """:func:`phase_breakdown` of a run folder's valid records, its workers from run.json."""
    from lcs_sumo.evaluate.store import RecordStore

    run_dir = Path(run_dir)
    if not (run_dir / "records").is_dir():
        raise LcsError(f"expected a run folder with records/, got '{run_dir}'")
    try:
        workers = int(json.loads((run_dir / "run.json").read_text()).get("workers") or 0)
    except (OSError, ValueError, TypeError):
        workers = 0
    out = phase_breakdown(RecordStore(run_dir).load_records(), workers or None)
    out["run"] = run_dir.name
    return out


def breakdown_markdown(b: dict[str, Any], title: str) -> str:
    """A table of ms per step by phase and row, the harness's share and the floor."""
    phases = list(b["ms_per_step"])
    lines = [f"## {title}", "",
             f"{b['episodes']} episodes, {b['steps']:,} steps of 0.05 s; ms per step, each "
             f"row's mean over its steps. Harness = every phase but SUMO's step and the "
             f"driver.", "",
             "| row | " + " | ".join(phases) + " | harness | total | episode wall |",
             "|---" * (len(phases) + 4) + "|"]
    for name, s in [*b["by_row"].items(), ("all", b)]:
        lines.append(f"| {name} | " + " | ".join(f"{s['ms_per_step'].get(k, 0.0):.3f}"
                                                 for k in phases)
                     + f" | {s['harness_ms']:.3f} | {s['total_ms']:.3f} | {s['wall_ms']:.3f} |")
    if "floor_s" in b:
        lines += ["", f"Sum of episode wall times over {b['workers']} workers: "
                  f"{b['episodes_over_workers_s'] / 60:.1f} min. SUMO's steps and the drivers "
                  f"alone over {b['workers']} workers (the floor, with the harness's Python at "
                  f"zero): **{b['floor_s'] / 60:.1f} min**."]
    lat = b.get("decision_latency")
    if lat:
        lines += ["", "Decision latency inside the closed loop [ms, median over every decision "
                  "of the row]: " + ", ".join(f"{k} {v:.3f}" for k, v in lat["latency_ms"].items())
                  + ("; " + ", ".join(f"{k} {v:.3f}" for k, v in lat["ratios"].items())
                     if lat["ratios"] else "") + "."]
    if b.get("skipped_records"):
        lines += ["", f"{b['skipped_records']} records without phase times were left out."]
    return "\n".join(lines) + "\n"
