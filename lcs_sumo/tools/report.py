"""``python -m lcs_sumo.report --run DIR``: rebuild tables/, plots/, REPORT.md and the
self-contained report.html of a run folder. ``--compare RUN_A RUN_B``: the tasks whose
results differ, the paired DS / SR differences per row (B - A, 95% CIs) and both runs'
machines and package versions (``--json`` for the same as JSON)."""

from __future__ import annotations

import argparse
import json


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m lcs_sumo.report", description=__doc__)
    what = p.add_mutually_exclusive_group(required=True)
    what.add_argument("--run", help="run folder with results.csv and summary.json")
    what.add_argument("--compare", nargs=2, metavar=("RUN_A", "RUN_B"),
                      help="compare two run folders (differences are B - A)")
    p.add_argument("--json", action="store_true", help="with --compare: print JSON")
    return p


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    if args.compare:
        from lcs_sumo.report.compare import compare_runs, format_comparison

        result = compare_runs(*args.compare)
        print(json.dumps(result, indent=1, default=str) if args.json
              else format_comparison(result))
        return 0
    from lcs_sumo.report.build import build_report

    out = build_report(args.run)
    print(f"wrote {len(out['tables'])} table files, {len(out['plots'])} plots, {out['report'][0]}, "
          f"{out['html'][0]}")
    return 0
