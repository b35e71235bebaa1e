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
from typing import Any

import pandas as pd

from lcs_sumo.cli import main_guard
from lcs_sumo.core.errors import LcsError, UnknownNameError
from lcs_sumo.evaluate.store import atomic_write
from lcs_sumo.steering.spec import SteeringSpec


def build_parser() -> argparse.ArgumentParser:
    from lcs_sumo.run import add_run_arguments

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


def parse_values(text: str, flag: str = "--values") -> list[float]:
    """Comma-separated numbers -> sorted distinct floats (one-line errors naming ``flag``)."""
    try:
        values = [float(v) for v in text.split(",") if v.strip()]
    except ValueError:
        raise LcsError(f"expected comma-separated numbers for {flag}, got '{text}'") from None
    if not values:
        raise LcsError(f"expected at least one value in {flag}, got none")
    return sorted(set(values))


def sweep_specs(param: str, values: list[float], steering: str | None, registry: Any
                ) -> list[SteeringSpec]:
    """One checked SteeringSpec per (variant, value); every variant must declare ``param``."""
    from lcs_sumo.run import DEFAULT_STEERING
    from lcs_sumo.steering.params import parse_steering
    from lcs_sumo.steering.spec import build_spec, variant_class

    items = parse_steering(steering or DEFAULT_STEERING)
    chosen = [(name, variant_class(registry, name), texts) for name, texts in items]
    if steering is None:
        known = {k for _, cls, _ in chosen for k in cls.parameters}
        if param not in known:
            raise UnknownNameError("sweep parameter", param, known)
        chosen = [c for c in chosen if param in c[1].parameters]
    specs = []
    for name, cls, texts in chosen:
        if param not in cls.parameters:
            raise LcsError(f"expected variants that take '{param}', got '{name}'")
        if param in texts:
            raise LcsError(f"expected {param} only in --values, got it in --steering '{name}'")
        fixed = cls.parse_params(texts)
        specs += [build_spec(registry, name, {**fixed, param: v}, record=(param,))
                  for v in values]
    return specs


def sweep_table(df: pd.DataFrame, tasks: list, param: str) -> pd.DataFrame:
    """One row per (variant, value) from the run's results; missing tasks count 0."""
    from lcs_sumo.evaluate.runner import summarize_tasks

    rows = []
    groups: dict[tuple[str, float], list] = {}
    for t in tasks:
        groups.setdefault((t.variant, t.params_dict[param]), []).append(t)
    for (variant, value), group in sorted(groups.items()):
        ids = {t.task_id for t in group}
        part = df[df["task_id"].isin(ids)] if len(df) else df
        s = summarize_tasks(part, group)
        v = s["variants"].get(variant, {})
        row: dict[str, Any] = {"variant": variant, param: value, "complete": s["complete"],
                               "tasks": s["tasks"], "tasks_expected": s["tasks_expected"],
                               "crashed": s["crashed"]}
        for m in ("ds", "sr", "efficiency", "comfort", "adherence", "latency_ms"):
            row[m], row[f"{m}_std"] = v.get(m), v.get(f"{m}_std")
        rows.append(row)
    return pd.DataFrame(rows)


def plot_sweep_table(table: pd.DataFrame, param: str, path: Path,
                     results: pd.DataFrame | None = None) -> Path:
    """DS and SR against the parameter, one line per variant: the report's plot_sweep over
    the results rows when available, else a plot of the sweep table itself."""
    if results is not None and len(results):
        from lcs_sumo.report.plots import plot_sweep

        return plot_sweep(results, param, path)
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    path.parent.mkdir(parents=True, exist_ok=True)
    fig, axes = plt.subplots(1, 2, figsize=(9, 3.5))
    for ax, metric, label in zip(axes, ("ds", "sr"), ("Driving Score", "Success Rate [%]")):
        for variant, g in table.groupby("variant"):
            y = pd.to_numeric(g[metric], errors="coerce")
            err = pd.to_numeric(g[f"{metric}_std"], errors="coerce").fillna(0.0)
            ax.errorbar(g[param], y, yerr=err, marker="o", capsize=3, label=variant)
        ax.set_xlabel(param)
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    axes[0].legend()
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


def main(argv: list[str] | None = None) -> int:
    from lcs_sumo.evaluate.runner import results_frame, run_tasks
    from lcs_sumo.evaluate.store import RecordStore
    from lcs_sumo.paths import reports_dir
    from lcs_sumo.policy.registry import PolicyRegistry
    from lcs_sumo.run import plan, print_dry_run, request_from_args, suite_label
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


if __name__ == "__main__":
    sys.exit(main_guard(main))
