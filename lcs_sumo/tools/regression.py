"""Regression suite: a pinned small suite driven by the shipped model, against golden figures.

    python -m lcs_sumo.regression            # run, compare with the goldens, exit 1 on a diff
    python -m lcs_sumo.regression --update   # run, show the diff, then rewrite the goldens

What the suite runs and how each part is compared: lcs_sumo.regression.
"""

from __future__ import annotations

import argparse
import json
import tempfile
from pathlib import Path
from typing import Any

from lcs_sumo.regression import (check, default_pinned_routes, golden_path, load_golden, run_suite,
                                 with_set)


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m lcs_sumo.regression", description=__doc__.split("\n")[0])
    p.add_argument("--update", action="store_true", help="replace or add this CPU kind's set of "
                   "goldens (shows the diff)")
    p.add_argument("--workers", type=int, default=2, help="parallel episodes (default 2)")
    p.add_argument("--update-pinned", metavar="DATA_DIR", default=None,
                   help="pick new pinned observations from this data set and store today's "
                        "outputs on them (before the run)")
    return p


def main(argv: list[str] | None = None) -> int:
    a = build_parser().parse_args(argv)
    path = golden_path()
    from lcs_sumo.evaluate.machine import machine_info
    from lcs_sumo.policy.registry import PolicyRegistry
    from lcs_sumo.regression_parts import judge_scenes, pinned_outputs, write_pinned
    from lcs_sumo.steering.registry import SteeringRegistry

    registry, policy_registry = SteeringRegistry(), PolicyRegistry()  # one of each for every part
    if a.update_pinned:
        print(f"wrote {write_pinned(a.update_pinned, registry)}")
    if a.update and not path.exists():
        golden: dict[str, Any] = {"routes": default_pinned_routes(), "sets": []}
    else:
        golden = load_golden(path)
    with tempfile.TemporaryDirectory(prefix="lcs_regression_") as tmp:
        current = run_suite(golden["routes"], Path(tmp) / "run", registry, policy_registry,
                            workers=a.workers)
    scenes = judge_scenes()
    machine = machine_info()
    how, diffs = check(golden, current, machine, scenes, pinned_outputs(registry))
    print(how)
    for d in diffs:
        print(d)
    if a.update:
        path.parent.mkdir(parents=True, exist_ok=True)
        golden = with_set(golden, current, machine, scenes)
        path.write_text(json.dumps(golden, indent=1, sort_keys=True) + "\n")
        print(f"{len(diffs)} difference(s); goldens written to {path}")
        return 0
    print(f"regression: {len(current)} tasks, {len(scenes)} judge scenes, pinned outputs; "
          f"{len(diffs)} difference(s) outside tolerance")
    return 1 if diffs else 0
