"""A sweep of one steering parameter: its checked specs (one per variant and value), the
sweep table (DS, SR, ... per variant x value from a run's results) and its plot; the tool
is lcs_sumo.tools.sweep (``python -m lcs_sumo.sweep``).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pandas as pd

from lcs_sumo.core.errors import LcsError, UnknownNameError
from lcs_sumo.steering.spec import SteeringSpec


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
    from lcs_sumo.evaluate.plan import DEFAULT_STEERING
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
