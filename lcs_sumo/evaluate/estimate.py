"""A run's duration before it starts, from the episode wall times of a committed run.

``--dry-run`` prints it. A task found in the ledger (the committed reference main job,
reports/reference/results.csv) costs its recorded wall time; any other task the mean of its
row (policy and variant) there, or of the whole ledger for a row it lacks. The ledger was made
on another machine, so the figure is a guide to within a factor, not a measurement:
``python -m lcs_sumo.bench --quick`` measures this machine.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any


@dataclass(frozen=True)
class RunEstimate:
    """Estimated wall time of a list of tasks on ``workers`` processes."""

    seconds: float
    tasks: int
    matched: int  # tasks whose own episode the ledger holds
    workers: int
    ledger: str

    def line(self) -> str:
        """One line for the terminal, with its basis."""
        return (f"estimated {self.seconds / 60:.1f} min on {self.workers} worker(s), from the "
                f"episode wall times in {self.ledger}, made on another machine ({self.matched} "
                f"of {self.tasks} tasks at their own time there, the rest at their row's mean)")


def default_ledger() -> Path:
    from lcs_sumo.paths import reports_dir

    return reports_dir() / "reference" / "results.csv"


def estimate_run(tasks: Sequence[Any], workers: int, ledger: Path | None = None
                 ) -> RunEstimate | None:
    """The wall time of ``tasks`` (EvalTasks) on ``workers`` processes; None without a
    readable ledger."""
    import pandas as pd

    from lcs_sumo.paths import repo_relative_paths

    path = ledger or default_ledger()
    try:
        df = pd.read_csv(path, usecols=["task_id", "policy", "variant", "wall_time_s"])
    except (OSError, ValueError):
        return None
    df = df[pd.to_numeric(df["wall_time_s"], errors="coerce").notna()]
    if df.empty:
        return None
    by_task = dict(zip(df["task_id"].astype(str), df["wall_time_s"].astype(float)))
    by_row = df.groupby(["policy", "variant"])["wall_time_s"].mean().to_dict()
    overall = float(df["wall_time_s"].mean())
    total, matched = 0.0, 0
    for t in tasks:
        if t.task_id in by_task:
            total += by_task[t.task_id]
            matched += 1
        else:
            total += float(by_row.get((t.policy.name, t.variant), overall))
    used = max(1, min(workers, len(tasks)))
    return RunEstimate(total / used, len(tasks), matched, used, str(repo_relative_paths(path)))
