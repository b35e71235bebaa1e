"""Executors behind one pool interface: sequential, process, ray (optional).

``make_pool(name, max_workers)`` picks one by name; ``POOL_NAMES`` lists them.
"""

from __future__ import annotations

from lcs_sumo.core.errors import UnknownNameError
from lcs_sumo.evaluate.executors.base import Task, TaskOutcome, WorkerPool, run_item
from lcs_sumo.evaluate.executors.process import ProcessPool
from lcs_sumo.evaluate.executors.sequential import SequentialPool

POOL_NAMES: tuple[str, ...] = ("sequential", "process", "ray")


def make_pool(name: str, max_workers: int | None = None) -> WorkerPool:
    """A pool by name; 'ray' raises a one-line LcsError when ray is not installed."""
    if name == "sequential":
        return SequentialPool(max_workers)
    if name == "process":
        return ProcessPool(max_workers)
    if name == "ray":
        from lcs_sumo.evaluate.executors.ray_pool import RayPool

        return RayPool(max_workers)
    raise UnknownNameError("executor", name, POOL_NAMES)


__all__ = [
    "POOL_NAMES",
    "ProcessPool",
    "SequentialPool",
    "Task",
    "TaskOutcome",
    "WorkerPool",
    "make_pool",
    "run_item",
]
