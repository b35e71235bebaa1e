"""``python -m lcs_sumo.report --run DIR``: rebuild tables/, plots/, REPORT.md and the
self-contained report.html of a run folder."""

from __future__ import annotations

import argparse
import sys

from lcs_sumo.cli import main_guard


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m lcs_sumo.report", description=__doc__)
    p.add_argument("--run", required=True, help="run folder with results.csv and summary.json")
    return p


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    from lcs_sumo.report.build import build_report

    out = build_report(args.run)
    print(f"wrote {len(out['tables'])} table files, {len(out['plots'])} plots, {out['report'][0]}, "
          f"{out['html'][0]}")
    return 0


if __name__ == "__main__":
    sys.exit(main_guard(main))
