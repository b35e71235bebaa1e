"""``python -m lcs_sumo.bench [--quick] [--json] [--out reports/bench]``: measure, print a table.

Writes OUT/bench.json and OUT/bench.md. ``--breakdown RUN_DIR`` instead reads a finished
run's records and prints where its time went (lcs_sumo.bench.breakdown). ``--quick``
shrinks every sample so the whole run stays under about 2 minutes; ``--json`` prints one
JSON object instead of the table.
"""

from __future__ import annotations

import argparse
import json

from lcs_sumo.bench.suite import run_bench, to_markdown
from lcs_sumo.cli import check_out_folder


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m lcs_sumo.bench", description=__doc__)
    p.add_argument("--quick", action="store_true", help="small samples, under ~2 minutes")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.add_argument("--out", default=None, help="folder for bench.json/bench.md "
                   "(default reports/bench)")
    p.add_argument("--breakdown", metavar="RUN_DIR", default=None,
                   help="no benchmark: where a finished run's time went, by phase and row, "
                   "from its records (e.g. reports/runs/town_all); prints it, writes nothing")
    return p


def main(argv: list[str] | None = None) -> int:
    a = build_parser().parse_args(argv)
    from lcs_sumo.paths import reports_dir, repo_relative_paths

    if a.breakdown:
        from lcs_sumo.bench.breakdown import breakdown_markdown, run_breakdown

        b = run_breakdown(a.breakdown)
        print(json.dumps(b, sort_keys=True) if a.json
              else breakdown_markdown(b, f"Where the time of run `{b['run']}` went"))
        return 0

    out = check_out_folder(a.out or reports_dir() / "bench")
    from lcs_sumo.policy.registry import PolicyRegistry
    from lcs_sumo.steering.registry import SteeringRegistry

    # one registry of each for every part of the bench; no machine paths in committed outputs
    res = repo_relative_paths(run_bench(a.quick, SteeringRegistry(), PolicyRegistry()))
    out.mkdir(parents=True, exist_ok=True)
    (out / "bench.json").write_text(json.dumps(res, indent=1, sort_keys=True) + "\n")
    md = to_markdown(res)
    (out / "bench.md").write_text(md)
    print(json.dumps(res, sort_keys=True) if a.json else md)
    return 0
