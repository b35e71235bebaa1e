"""Executors behind one pool interface: sequential, process, ray (optional).

``EXECUTORS`` maps each name to its pool class ("module:attr", imported on first use, so
ray's module loads only when chosen); ``make_pool(name, max_workers)`` builds one,
``check_executor(name)`` fails fast on an unknown name or a missing optional dependency.
"""

from __future__ import annotations

from lcs_sumo.core.registry import Registry
from lcs_sumo.evaluate.executors.base import Task, TaskOutcome, WorkerPool, run_item
from lcs_sumo.evaluate.executors.process import ProcessPool
from lcs_sumo.evaluate.executors.sequential import SequentialPool

EXECUTORS = Registry("executor", {
    "sequential": "lcs_sumo.evaluate.executors.sequential:SequentialPool",
    "process": "lcs_sumo.evaluate.executors.process:ProcessPool",
    "ray": "lcs_sumo.evaluate.executors.ray_pool:RayPool",
})
POOL_NAMES: tuple[str, ...] = tuple(EXECUTORS.names())


def check_executor(name: str) -> type[WorkerPool]:
    """The pool class for ``name``, its optional dependencies importable (else a one-line
    LcsError, e.g. for ray without ``pip install .[ray]``)."""
    cls = EXECUTORS.get(name)
    cls.check_available()
    return cls


def make_pool(name: str, max_workers: int | None = None, address: str | None = None
              ) -> WorkerPool:
    """A pool by name (UnknownNameError with the nearest names for an unknown one);
    ``address``: the Ray cluster to join (``ray``'s only: others refuse one)."""
    cls = EXECUTORS.get(name)
    if address is None:
        return cls(max_workers)
    if name != "ray":
        from lcs_sumo.core.errors import UsageError

        raise UsageError(f"expected --ray-address only with --executor ray, got --executor {name}")
    return cls(max_workers, address=address)


__all__ = [
    "EXECUTORS",
    "POOL_NAMES",
    "ProcessPool",
    "SequentialPool",
    "Task",
    "TaskOutcome",
    "WorkerPool",
    "check_executor",
    "make_pool",
    "run_item",
]
