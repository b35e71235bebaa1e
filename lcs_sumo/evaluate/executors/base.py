"""One abstract worker pool (as nuPlan's worker_pool): public ``map`` checks, ``_map`` runs.

Every implementation returns one :class:`TaskOutcome` per item, in item order. A Python
exception inside a task never escapes ``map``: it becomes a failed outcome carrying the error
type, message and traceback, so one broken item never stops the others. Pools that run items
in other processes also turn a dying worker (segfault, SIGKILL) into a failed outcome for the
item it was running and carry on with a fresh worker.
"""

from __future__ import annotations

import abc
import os
import traceback
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

from lcs_sumo.core.errors import LcsError

#: Called in the parent process as each item finishes (for records and progress bars).
OutcomeCallback = Callable[["TaskOutcome"], None]


@dataclass(frozen=True)
class Task:
    """What to run on every item, and what one call needs.

    fn: a picklable callable (module-level function or instance of a module-level class);
    a pool keeps one copy per worker for the worker's lifetime, so an instance may cache
    (e.g. loaded policies) across the items that worker runs. num_cpus / num_gpus: resources
    one call needs [cores] / [GPUs]; the Ray pool schedules by them.
    """

    fn: Callable[[Any], Any]
    num_cpus: float = 1.0
    num_gpus: float = 0.0

    def __post_init__(self) -> None:
        if not callable(self.fn):
            raise TypeError(f"expected a callable fn, got {type(self.fn).__name__}")
        if not self.num_cpus > 0:
            raise ValueError(f"expected num_cpus > 0, got {self.num_cpus}")
        if self.num_gpus < 0:
            raise ValueError(f"expected num_gpus >= 0, got {self.num_gpus}")


@dataclass(frozen=True)
class TaskOutcome:
    """The result of one item: ``value`` when ok, else the error ("Type: message")."""

    index: int
    ok: bool
    value: Any = None
    error_type: str = ""
    error: str = ""
    traceback: str = ""
    worker_died: bool = False

    @property
    def status(self) -> str:
        return "ok" if self.ok else f"Crashed: {self.error_type}: {self.error}"

    @property
    def machine_failure(self) -> bool:
        """Lost to the machine, not to the task: its worker was killed by a signal (the OOM
        killer's SIGKILL, a scheduler's stop) or lost (a Ray actor), or it ran out of memory.
        A worker that exited with a code, or a task that raised, is the task's own result."""
        if self.ok:
            return False
        if self.error_type == "MemoryError":
            return True
        return self.worker_died and not self.error.startswith("exited with code")


def run_item(fn: Callable[[Any], Any], index: int, item: Any) -> TaskOutcome:
    """Call ``fn(item)`` and capture any exception as a failed outcome (used by all pools)."""
    try:
        return TaskOutcome(index=index, ok=True, value=fn(item))
    except Exception as exc:  # noqa: BLE001 - a failure becomes a row, never a stop
        return TaskOutcome(
            index=index,
            ok=False,
            error_type=type(exc).__name__,
            error=str(exc).splitlines()[0] if str(exc) else "",
            traceback=traceback.format_exc(),
        )


def died_outcome(index: int, detail: str) -> TaskOutcome:
    """Failed outcome for an item whose worker process died under it."""
    return TaskOutcome(
        index=index,
        ok=False,
        error_type="WorkerDied",
        error=detail,
        traceback=f"worker process died while running item {index}: {detail}\n",
        worker_died=True,
    )


class WorkerPool(abc.ABC):
    """Runs a :class:`Task` over items with up to ``max_workers`` workers."""

    name: str = "abstract"

    def __init__(self, max_workers: int | None = None):
        if max_workers is None:
            max_workers = os.cpu_count() or 1
        if not isinstance(max_workers, int) or isinstance(max_workers, bool) or max_workers < 1:
            raise ValueError(f"expected max_workers >= 1, got {max_workers!r}")
        self._max_workers = max_workers

    @classmethod
    def check_available(cls) -> None:
        """Raise a one-line LcsError when an optional dependency of this pool is missing."""

    @property
    def max_workers(self) -> int:
        return self._max_workers

    def map(
        self, task: Task, items: Sequence[Any], on_outcome: OutcomeCallback | None = None
    ) -> list[TaskOutcome]:
        """Run ``task.fn`` on every item; outcomes in item order.

        ``on_outcome`` is called in this process as each item ends (completion order).
        KeyboardInterrupt stops the pool (running items are lost) and propagates.
        """
        if not isinstance(task, Task):
            raise TypeError(f"expected a Task, got {type(task).__name__}")
        if isinstance(items, (str, bytes)) or not isinstance(items, Sequence):
            raise TypeError(f"expected a sequence of items, got {type(items).__name__}")
        if on_outcome is not None and not callable(on_outcome):
            raise TypeError(f"expected a callable on_outcome, got {type(on_outcome).__name__}")
        if len(items) == 0:
            return []
        outcomes = self._map(task, list(items), on_outcome or (lambda _o: None))
        if len(outcomes) != len(items) or [o.index for o in outcomes] != list(range(len(items))):
            raise LcsError(f"{self.name} pool returned outcomes out of order or incomplete")
        return outcomes

    @abc.abstractmethod
    def _map(self, task: Task, items: list[Any], on_outcome: OutcomeCallback) -> list[TaskOutcome]:
        """Run all items; return outcomes sorted by index; call on_outcome for each."""

    @abc.abstractmethod
    def close(self) -> None:
        """Release workers and whatever the pool started (idempotent)."""

    def __enter__(self) -> "WorkerPool":
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def __repr__(self) -> str:
        return f"{type(self).__name__}(max_workers={self._max_workers})"
