"""Runs items on Ray actors (optional extra: ``pip install ".[ray]"``).

Ray is set up only here, only when this pool is chosen, and only from explicit arguments: a
new local instance on loopback (``address="local"``) with ``num_cpus = max_workers``, no
dashboard; cluster environment variables are not read. A local instance's workers get this
process's ``sys.path`` (as forked process-pool workers do), so task functions from modules
that are importable here but not installed (a script folder, a test directory) load there.
A Ray that was already initialised by the caller is used as is and never shut down by us.
One actor per worker keeps the task function (and its caches) for its lifetime, like a
process-pool worker; an actor that dies under an item turns that item into a
``WorkerDied`` outcome and is replaced.
"""

from __future__ import annotations

import importlib
import os
import sys
from typing import Any

from lcs_sumo.core.errors import LcsError
from lcs_sumo.evaluate.executors.base import (
    OutcomeCallback,
    Task,
    TaskOutcome,
    WorkerPool,
    died_outcome,
    run_item,
)


def import_ray() -> Any:
    """The ray module, or a one-line LcsError saying how to install it."""
    try:
        return importlib.import_module("ray")
    except ImportError:
        raise LcsError("the ray executor needs `pip install .[ray]`") from None


class _RayWorker:
    """Actor body: holds the task function, runs one item per call."""

    def __init__(self, fn: Any):
        self._fn = fn

    def run(self, index: int, item: Any) -> TaskOutcome:
        return run_item(self._fn, index, item)


class RayPool(WorkerPool):
    name = "ray"

    def __init__(self, max_workers: int | None = None, address: str = "local"):
        super().__init__(max_workers)
        self._ray = import_ray()
        self._address = address
        self._started_here = False

    @classmethod
    def check_available(cls) -> None:
        import_ray()

    def _ensure_ray(self) -> None:
        ray = self._ray
        if not ray.is_initialized():
            path = os.pathsep.join(p for p in sys.path if p)
            extra: dict[str, Any] = {"runtime_env": {"env_vars": {"PYTHONPATH": path}}}
            if self._address == "local":  # a new instance: this machine, max_workers CPUs
                extra.update(num_cpus=self._max_workers, include_dashboard=False)
            ray.init(address=self._address, log_to_driver=False, **extra)
            self._started_here = True

    def _map(self, task: Task, items: list[Any], on_outcome: OutcomeCallback) -> list[TaskOutcome]:
        ray = self._ray
        ray_error = importlib.import_module("ray.exceptions").RayError
        self._ensure_ray()
        actor_cls = ray.remote(
            num_cpus=task.num_cpus, num_gpus=task.num_gpus, max_restarts=0, max_task_retries=0
        )(_RayWorker)
        results: list[TaskOutcome | None] = [None] * len(items)
        pending = list(range(len(items)))[::-1]  # pop() from the end = item order
        in_flight: dict[Any, tuple[Any, int]] = {}

        def submit(actor: Any) -> None:
            if not pending:
                ray.kill(actor)
                return
            index = pending.pop()
            in_flight[actor.run.remote(index, items[index])] = (actor, index)

        try:
            for _ in range(min(self._max_workers, len(items))):
                submit(actor_cls.remote(task.fn))
            while in_flight:
                ready, _ = ray.wait(list(in_flight), num_returns=1)
                actor, index = in_flight.pop(ready[0])
                try:
                    outcome = ray.get(ready[0])
                except ray_error as exc:
                    first = (str(exc).strip().splitlines() or [type(exc).__name__])[0]
                    outcome = died_outcome(index, f"{type(exc).__name__}: {first}")
                    ray.kill(actor)
                    actor = actor_cls.remote(task.fn)
                results[index] = outcome
                on_outcome(outcome)
                submit(actor)
        except BaseException:
            for actor, _index in in_flight.values():
                ray.kill(actor)
            raise
        return [r for r in results if r is not None]

    def close(self) -> None:
        """Shut Ray down only if this pool started it."""
        if self._started_here and self._ray.is_initialized():
            self._ray.shutdown()
        self._started_here = False
