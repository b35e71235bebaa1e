"""Regression suite: a pinned small suite driven by the shipped model, against golden figures.

    python -m lcs_sumo.regression            # run, compare with the goldens, exit 1 on a diff
    python -m lcs_sumo.regression --update   # run, show the diff, then rewrite the goldens

The suite is every ``smoke`` route plus the ``town_all`` routes pinned in the golden file,
evaluated for ``none`` and ``lcs`` with shipped training seed 0. Figures per task: status,
RC, DS, infraction counts and per-command event counts/adherence. Status and counts must
match exactly; RC and DS within :data:`TOLERANCE`.

The goldens hold one set of figures per kind of CPU they were made on: the model's kernels
round differently on, say, AVX-512 and AVX2 machines, and the closed loop turns that into
other episodes on a few routes (3 of 26 tasks between the two kinds recorded so far). A run
passes when it matches one set; ``--update`` replaces the set of this machine's kind, or adds
one, and keeps the others.
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
from pathlib import Path
from typing import Any

from lcs_sumo.cli import main_guard
from lcs_sumo.core.errors import LcsError

VARIANTS: tuple[str, ...] = ("none", "lcs")
SEED = 0
#: Absolute tolerance of the float figures [RC and DS points, 0..100].
TOLERANCE: dict[str, float] = {"rc": 1.0, "ds": 1.0}
_EXACT_PREFIXES = ("n_", "ev_")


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


def run_suite(pinned: list[str], out_dir: Path, workers: int = 2) -> dict[str, dict[str, Any]]:
    """Run the regression tasks into ``out_dir``; figures keyed by task id."""
    import pandas as pd

    from lcs_sumo.evaluate.runner import RunConfig, run_tasks
    from lcs_sumo.evaluate.tasks import PolicySpec, make_tasks
    from lcs_sumo.policy.shipped import default_checkpoints
    from lcs_sumo.steering.registry import SteeringRegistry
    from lcs_sumo.steering.spec import resolve_steering

    shipped = {s: (c, t) for s, c, t in default_checkpoints(existing_only=True)}
    if SEED not in shipped:
        raise LcsError(f"expected the shipped model seed {SEED} under models/default, got none")
    ck, tb = shipped[SEED]
    variants = resolve_steering(",".join(VARIANTS), SteeringRegistry())
    from lcs_sumo.run import DEFAULT_DECISION_EVERY, episode_kwargs

    tasks = make_tasks(regression_routes(pinned), variants, [PolicySpec(SEED, str(ck), str(tb))],
                       episode=episode_kwargs(DEFAULT_DECISION_EVERY, media=False))
    run_tasks(RunConfig(suite="regression", tasks=tasks, out_dir=out_dir, workers=workers,
                        progress=False, report=False, media=False))
    return figures(pd.read_csv(out_dir / "results.csv"))


def figures(df: Any) -> dict[str, dict[str, Any]]:
    """The compared figures of each task row."""
    out: dict[str, dict[str, Any]] = {}
    keep = [c for c in df.columns if c.startswith(_EXACT_PREFIXES)]
    for row in df.to_dict("records"):
        fig = {"status": str(row["status"]), "rc": round(float(row["rc"]), 3),
               "ds": round(float(row["ds"]), 3)}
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
            if key in TOLERANCE and a is not None and b is not None:
                if abs(float(a) - float(b)) > TOLERANCE[key]:
                    diffs.append(f"{tid}: {key} {a} -> {b} (tolerance {TOLERANCE[key]})")
            elif a != b:
                diffs.append(f"{tid}: {key} {a} -> {b}")
    return diffs


def _kind_label(machine: dict[str, Any]) -> str:
    from lcs_sumo.evaluate.machine import machine_label

    return machine_label(machine) + (f", {machine['made']}" if machine.get("made") else "")


def match_golden(golden: dict[str, Any], current: dict[str, dict[str, Any]]) -> list[str]:
    """Empty when ``current`` matches one of the golden sets; otherwise the differences from
    the closest set, after a line naming the sets tried."""
    sets = golden["sets"]
    if not sets:
        return [f"no golden sets yet: {len(current)} new task(s)"]
    tried = [(compare(s["figures"], current), s) for s in sets]
    for diffs, _ in tried:
        if not diffs:
            return []
    diffs, closest = min(tried, key=lambda t: len(t[0]))
    kinds = "; ".join(_kind_label(s.get("machine") or {}) for s in sets)
    return [f"matches none of the {len(sets)} golden set(s) ({kinds}); differences from the "
            f"closest, made on {_kind_label(closest.get('machine') or {})}:", *diffs]


def with_set(golden: dict[str, Any], current: dict[str, dict[str, Any]],
             machine: dict[str, Any]) -> dict[str, Any]:
    """The goldens with this machine kind's set replaced by (or extended with) ``current``."""
    from lcs_sumo.evaluate.machine import same_kind

    sets = [s for s in golden.get("sets", []) if not same_kind(s.get("machine") or {}, machine)]
    return {"routes": golden["routes"], "variants": list(VARIANTS), "seed": SEED,
            "tolerance": TOLERANCE, "sets": [*sets, {"machine": machine, "figures": current}]}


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


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m lcs_sumo.regression", description=__doc__.split("\n")[0])
    p.add_argument("--update", action="store_true", help="replace or add this CPU kind's set of "
                   "goldens (shows the diff)")
    p.add_argument("--workers", type=int, default=2, help="parallel episodes (default 2)")
    return p


def main(argv: list[str] | None = None) -> int:
    a = build_parser().parse_args(argv)
    path = golden_path()
    from lcs_sumo.evaluate.machine import machine_info

    if a.update and not path.exists():
        golden: dict[str, Any] = {"routes": default_pinned_routes(), "sets": []}
    else:
        golden = load_golden(path)
    with tempfile.TemporaryDirectory(prefix="lcs_regression_") as tmp:
        current = run_suite(golden["routes"], Path(tmp) / "run", workers=a.workers)
    diffs = match_golden(golden, current)
    for d in diffs:
        print(d)
    if a.update:
        path.parent.mkdir(parents=True, exist_ok=True)
        golden = with_set(golden, current, machine_info())
        path.write_text(json.dumps(golden, indent=1, sort_keys=True) + "\n")
        print(f"{len(diffs)} difference(s); goldens written to {path}")
        return 0
    print(f"regression: {len(current)} tasks, {len(diffs)} difference(s) outside tolerance")
    return 1 if diffs else 0


if __name__ == "__main__":
    sys.exit(main_guard(main))
