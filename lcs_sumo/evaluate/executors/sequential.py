"""Runs items one after the other in this process (debugging, profiling, tiny suites).

Exceptions become failed outcomes as in every pool; a crash of the process itself (segfault)
cannot be survived here: use the process pool for that.
"""

from __future__ import annotations

from typing import Any

from lcs_sumo.evaluate.executors.base import OutcomeCallback, Task, TaskOutcome, WorkerPool, run_item


class SequentialPool(WorkerPool):
    name = "sequential"

    def __init__(self, max_workers: int | None = 1):
        super().__init__(1 if max_workers is None else max_workers)
        self._max_workers = 1  # one worker whatever was asked: it is this process

    def _map(self, task: Task, items: list[Any], on_outcome: OutcomeCallback) -> list[TaskOutcome]:
        outcomes = []
        for index, item in enumerate(items):
            outcome = run_item(task.fn, index, item)
            on_outcome(outcome)
            outcomes.append(outcome)
        return outcomes

    def close(self) -> None:
        """Nothing to release: no workers were started."""
