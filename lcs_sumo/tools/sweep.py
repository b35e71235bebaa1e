"""Sweep one steering parameter over values: DS and SR against gamma (LCS), w (CFG), ...

    python -m lcs_sumo.sweep --param gamma --values 0.05,0.1,0.3,0.5 --routes town_all
    python -m lcs_sumo.sweep --param w --values 1,2,3,5 --routes smoke --seeds 0
    python -m lcs_sumo.sweep --param w --values 1,3 --steering cfg_action:batched=true

Any parameter the chosen variants declare can be swept; without --steering, the variants of
the default run that declare it are swept (gamma: lcs; w: cfg_action, cfg_latent).

All values share one run folder (default reports/sweeps/<suite>_<param>), so --resume
continues an interrupted sweep and a value added later runs only its own tasks. Writes the
usual results.csv / summary.json plus sweep.csv (one row per variant x value: DS, SR, ... mean
and std over seeds, completeness) and plots/sweep_<param>.png.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from lcs_sumo.evaluate.store import atomic_write
from lcs_sumo.evaluate.sweep import parse_values, plot_sweep_table, sweep_specs, sweep_table


def build_parser() -> argparse.ArgumentParser:
    from lcs_sumo.tools.run import add_run_arguments

    p = argparse.ArgumentParser(prog="python -m lcs_sumo.sweep", description=__doc__.split("\n")[0])
    p.add_argument("--param", required=True, help="a parameter the variants declare, e.g. "
                   "gamma or w (python -m lcs_sumo.run --list-steering)")
    p.add_argument("--values", required=True, help="comma-separated values, e.g. 0.05,0.1,0.3")
    p.add_argument("--steering", default=None, metavar="NAME[:KEY=VALUE,...]",
                   help="variant specs to sweep, as in run (NAME:KEY=VALUE), e.g. "
                   "cfg_action:batched=true (default: the default run's variants that declare "
                   "--param)")
    add_run_arguments(p, out_default="reports/sweeps/<suite>_<param>")
    return p


def main(argv: list[str] | None = None) -> int:
    from lcs_sumo.evaluate.runner import results_frame, run_tasks
    from lcs_sumo.evaluate.store import RecordStore
    from lcs_sumo.paths import reports_dir
    from lcs_sumo.policy.registry import PolicyRegistry
    from lcs_sumo.evaluate.plan import plan, print_dry_run, suite_label
    from lcs_sumo.tools.run import request_from_args
    from lcs_sumo.steering.registry import SteeringRegistry

    args = build_parser().parse_args(argv)
    values = parse_values(args.values)
    registry = SteeringRegistry()
    variants = sweep_specs(args.param, values, args.steering, registry)
    if args.out is None:
        args.out = str(reports_dir() / "sweeps" / f"{suite_label(args.routes or '')}_{args.param}")
    policy_registry = PolicyRegistry()
    config = plan(request_from_args(args, variants), registry, policy_registry,
                  reports_dir() / "sweeps",
                  {"sweep": {"param": args.param, "values": values}, "command": sys.argv[1:]})
    if args.dry_run:
        print_dry_run(config)
        return 0
    outcome = run_tasks(config)
    df = results_frame(RecordStore(config.out_dir), config.tasks)
    table = sweep_table(df, config.tasks, args.param)
    out = Path(config.out_dir)
    atomic_write(out / "sweep.csv", lambda f: f.write(table.to_csv(index=False).encode()))
    plot_sweep_table(table, args.param, out / "plots" / f"sweep_{args.param}.png", df)
    print(table.to_string(index=False))
    return 130 if outcome.interrupted else 0
