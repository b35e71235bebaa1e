"""Regression suite: a pinned small suite driven by the shipped model, against golden figures.

    python -m lcs_sumo.regression            # run, compare with the goldens, exit 1 on a diff
    python -m lcs_sumo.regression --update   # run, show the diff, then rewrite the goldens

The suite is every ``smoke`` route plus the ``town_all`` routes pinned in the golden file,
evaluated for ``none`` and ``lcs`` with shipped training seed 0. Figures per task: status,
RC, DS, infraction counts and per-command event counts/adherence. Status and counts must
match exactly; RC and DS within :data:`TOLERANCE`.

Three parts hold on any machine and are compared exactly (lcs_sumo.regression_parts): the
privileged expert's closed-loop tasks on the same routes (status, RC, DS, steps, infraction
and event counts: the world, the actors, the monitors, the controller and the metrics; the
expert runs no model), scripted judge scenes on a built grid, and the shipped model's outputs
under every built-in variant on pinned observations (within 1 mm).

The learned rows' figures depend on the CPU kind: the model's kernels round differently on,
say, AVX-512 and AVX2 machines, and the closed loop turns that into other episodes on a few
routes. The goldens hold one set of them per CPU kind; on a recorded kind the run must match
its set (within TOLERANCE), on any other kind the learned rows are compared at the suite level
(SUITE_BOUNDS, from the spread measured between the recorded kinds), and one line says which
comparison ran. ``LCS_SUMO_MACHINE_KIND=unknown`` treats this machine as unrecorded.
``--update`` rewrites the machine-independent parts and replaces (or adds) this kind's set.
"""

from __future__ import annotations

import json
import os
import statistics
import sys
from pathlib import Path
from typing import Any

from lcs_sumo.core.errors import LcsError

VARIANTS: tuple[str, ...] = ("none", "lcs")
SEED = 0
#: Absolute tolerance of the float figures [RC and DS points, 0..100].
TOLERANCE: dict[str, float] = {"rc": 1.0, "ds": 1.0}
_EXACT_PREFIXES = ("n_", "ev_")
#: The learned rows on an unrecorded CPU kind, per variant, against the range of the recorded
#: sets: mean DS within ds_mean points, Completed count, infraction count (information kinds
#: left out) and commands executed as commanded within these counts. Between the three kinds
#: recorded on 2026-12-20/21 the mean DS moved by up to 3.07 points (none) and the counts not
#: at all; the bounds are about twice that.
SUITE_BOUNDS: dict[str, float] = {"ds_mean": 6.0, "completed": 1, "infractions": 2,
                                  "adherent": 1}
EXPERT_TAG = "__expert__"
#: Set to "unknown" to compare as on a CPU kind with no recorded set.
KIND_ENV = "LCS_SUMO_MACHINE_KIND"


def golden_path() -> Path:
    from lcs_sumo.paths import repo_root

    return repo_root() / "tests" / "golden" / "regression.json"


def default_pinned_routes() -> list[str]:
    """The first town_all route of every town: a spread of towns, fixed by the suite file."""
    from lcs_sumo.routes.suite import load_suite

    seen: dict[str, str] = {}
    for r in load_suite("town_all"):
        seen.setdefault(r.town, r.route_id)
    return [seen[t] for t in sorted(seen)]


def regression_routes(pinned: list[str]) -> list[Any]:
    from lcs_sumo.routes.suite import load_suite

    by_id = {r.route_id: r for r in load_suite("town_all")}
    missing = [p for p in pinned if p not in by_id]
    if missing:
        raise LcsError(f"expected pinned routes in town_all, got unknown {missing}; "
                       "refresh the goldens with --update")
    return list(load_suite("smoke")) + [by_id[p] for p in pinned]


def run_suite(pinned: list[str], out_dir: Path, registry: Any, policy_registry: Any,
              workers: int = 2, expert_only: bool = False) -> dict[str, dict[str, Any]]:
    """Run the regression tasks into ``out_dir`` with the caller's steering and policy
    registries; figures keyed by task id. ``expert_only``: only the expert's tasks, in this
    process (so a patched module drives them)."""
    import pandas as pd

    from lcs_sumo.evaluate.runner import RunConfig, run_tasks
    from lcs_sumo.evaluate.tasks import PolicySpec, make_tasks
    from lcs_sumo.policy.models.shipped import default_checkpoints
    from lcs_sumo.steering.spec import resolve_steering

    shipped = {s: (c, t) for s, c, t in default_checkpoints(existing_only=True)}
    if SEED not in shipped:
        raise LcsError(f"expected the shipped model seed {SEED} under models/default, got none")
    ck, tb = shipped[SEED]
    variants = resolve_steering(",".join(VARIANTS), registry)
    from lcs_sumo.evaluate.request import DEFAULT_DECISION_EVERY
    from lcs_sumo.evaluate.plan import episode_kwargs

    routes = regression_routes(pinned)
    episode = episode_kwargs(DEFAULT_DECISION_EVERY, media=False)
    tasks = [] if expert_only else make_tasks(routes, variants,
                                              [PolicySpec(SEED, str(ck), str(tb))], episode=episode)
    tasks += make_tasks(routes, resolve_steering("none", registry),
                        [PolicySpec(0, "", "", name="expert")], episode=episode)
    run_tasks(RunConfig(suite="regression", tasks=tasks, out_dir=out_dir, workers=workers,
                        executor="sequential" if expert_only else "process",
                        progress=False, report=False, media=False,
                        steering_registry=registry, policy_registry=policy_registry))
    return figures(pd.read_csv(out_dir / "results.csv"))


def figures(df: Any) -> dict[str, dict[str, Any]]:
    """The compared figures of each task row."""
    out: dict[str, dict[str, Any]] = {}
    keep = [c for c in df.columns if c.startswith(_EXACT_PREFIXES)]
    for row in df.to_dict("records"):
        fig = {"status": str(row["status"]), "rc": round(float(row["rc"]), 3),
               "ds": round(float(row["ds"]), 3), "steps": int(row["steps"])}
        fig.update({c: int(row[c]) for c in keep if row[c] == row[c]})  # skip NaN
        out[str(row["task_id"])] = fig
    return out


def compare(golden: dict[str, dict[str, Any]], current: dict[str, dict[str, Any]]) -> list[str]:
    """One line per difference that leaves its tolerance (empty list = pass)."""
    diffs = []
    for tid in sorted(set(golden) | set(current)):
        g, c = golden.get(tid), current.get(tid)
        if g is None or c is None:
            diffs.append(f"{tid}: {'new task' if g is None else 'task missing'}")
            continue
        for key in sorted(set(g) | set(c)):
            a, b = g.get(key), c.get(key)
            if key == "steps" and a is None:  # a set recorded before steps were compared
                continue
            if key in TOLERANCE and a is not None and b is not None:
                if abs(float(a) - float(b)) > TOLERANCE[key]:
                    diffs.append(f"{tid}: {key} {a} -> {b} (tolerance {TOLERANCE[key]})")
            elif a != b:
                diffs.append(f"{tid}: {key} {a} -> {b}")
    return diffs


def _kind_label(machine: dict[str, Any]) -> str:
    from lcs_sumo.evaluate.machine import machine_label

    return machine_label(machine) + (f", {machine['made']}" if machine.get("made") else "")


def split(current: dict[str, dict[str, Any]]) -> tuple[dict, dict]:
    """(learned tasks, expert tasks) of a run's figures."""
    learned = {k: v for k, v in current.items() if EXPERT_TAG not in k}
    return learned, {k: v for k, v in current.items() if EXPERT_TAG in k}


def recorded_set(golden: dict[str, Any], machine: dict[str, Any]) -> dict[str, Any] | None:
    """This machine kind's learned set, None on an unrecorded kind (or with KIND_ENV=unknown)."""
    from lcs_sumo.evaluate.machine import same_kind

    if os.environ.get(KIND_ENV, "").strip().lower() == "unknown":
        return None
    for s in golden.get("sets", []):
        if same_kind(s.get("machine") or {}, machine):
            return s
    return None


def suite_stats(figures: dict[str, dict[str, Any]]) -> dict[str, dict[str, float]]:
    """Per variant: mean DS, Completed count, infraction count, adherent events."""
    out: dict[str, dict[str, float]] = {}
    for variant in VARIANTS:
        rows = [f for k, f in figures.items() if f"__{variant}__" in k]
        if not rows:
            continue
        out[variant] = {
            "ds_mean": statistics.fmean(f["ds"] for f in rows),
            "completed": sum(f["status"] == "Completed" for f in rows),
            "infractions": sum(v for f in rows for k, v in f.items()
                               if k.startswith("n_") and k != "n_unconnected_movement"),
            "adherent": sum(v for f in rows for k, v in f.items()
                            if k.startswith("ev_") and k.endswith("_ok"))}
    return out


def compare_suite(sets: list[dict[str, Any]], current: dict[str, dict[str, Any]]) -> list[str]:
    """The learned rows against the range of the recorded sets, widened by SUITE_BOUNDS."""
    recorded = [suite_stats(s["figures"]) for s in sets]
    now = suite_stats(current)
    diffs = []
    for variant in VARIANTS:
        got = now.get(variant)
        if got is None:
            diffs.append(f"suite {variant}: no tasks")
            continue
        for key, bound in SUITE_BOUNDS.items():
            seen = [r[variant][key] for r in recorded if variant in r]
            lo, hi = min(seen) - bound, max(seen) + bound
            if not lo <= got[key] <= hi:
                diffs.append(f"suite {variant}: {key} {got[key]:.2f} outside "
                             f"[{lo:.2f}, {hi:.2f}] (recorded {min(seen):.2f}..{max(seen):.2f})")
    return diffs


def check(golden: dict[str, Any], current: dict[str, dict[str, Any]],
          machine: dict[str, Any], scenes: dict | None = None,
          outputs: dict | None = None) -> tuple[str, list[str]]:
    """(which comparison ran, the differences): expert tasks, judge scenes and pinned outputs
    exactly; the learned rows exactly on a recorded kind, at the suite level otherwise."""
    from lcs_sumo.regression_parts import compare_outputs, compare_scenes, load_pinned

    learned, expert = split(current)
    diffs = compare(golden.get("expert", {}), expert) if golden.get("expert") else [
        "no golden expert tasks yet (run --update)"]
    if scenes is not None:
        diffs += compare_scenes(golden.get("judge_scenes", {}), scenes)
    if outputs is not None:
        diffs += compare_outputs(load_pinned(), outputs)
    own = recorded_set(golden, machine)
    if own is not None:
        how = (f"learned tasks compared task by task with the set recorded on "
               f"{_kind_label(own.get('machine') or {})}")
        diffs += compare(own["figures"], learned)
    else:
        how = (f"learned tasks compared at the suite level ({_kind_label(machine)} has no "
               f"recorded set of the {len(golden.get('sets', []))}"
               + (f"; {KIND_ENV}=unknown" if os.environ.get(KIND_ENV) else "") + ")")
        diffs += compare_suite(golden.get("sets", []), learned)
    return how, diffs


def match_golden(golden: dict[str, Any], current: dict[str, dict[str, Any]]) -> list[str]:
    """The differences of a run's closed-loop figures on this machine (empty = pass)."""
    from lcs_sumo.evaluate.machine import machine_info

    if not golden.get("sets"):
        return [f"no golden sets yet: {len(current)} new task(s)"]
    return check(golden, current, machine_info())[1]


def with_set(golden: dict[str, Any], current: dict[str, dict[str, Any]],
             machine: dict[str, Any], scenes: dict | None = None) -> dict[str, Any]:
    """The goldens with this machine kind's learned set replaced by (or extended with)
    ``current``'s learned tasks, and its expert tasks (and judge scenes) as the exact parts."""
    from lcs_sumo.evaluate.machine import same_kind

    learned, expert = split(current)
    sets = [s for s in golden.get("sets", []) if not same_kind(s.get("machine") or {}, machine)]
    out = {"routes": golden["routes"], "variants": list(VARIANTS), "seed": SEED,
           "tolerance": TOLERANCE, "suite_bounds": SUITE_BOUNDS,
           "expert": expert or golden.get("expert", {}),
           "judge_scenes": scenes if scenes is not None else golden.get("judge_scenes", {}),
           "sets": [*sets, {"machine": machine, "figures": learned}]}
    return out


def load_golden(path: Path | None = None) -> dict[str, Any]:
    path = path or golden_path()
    try:
        golden = json.loads(path.read_text())
        if not golden.get("sets"):
            raise ValueError("no golden sets")
        return golden
    except FileNotFoundError:
        raise LcsError(f"expected golden figures at {path}, got none; create them with "
                       "`python -m lcs_sumo.regression --update`") from None
    except (json.JSONDecodeError, ValueError, AttributeError, TypeError) as exc:
        raise LcsError(f"expected JSON golden figures with 'sets' in {path}, got: {exc}") from None


if __name__ == "__main__":
    from lcs_sumo.cli import run_tool

    sys.exit(run_tool("lcs_sumo.regression"))
