"""Runs items in worker processes, one item per worker at a time, surviving dead workers.

Each worker is a process with its own pipe, so the parent always knows which item a worker
is running: when a worker dies (segfault in SUMO, SIGKILL, OOM) exactly that item becomes a
failed ``WorkerDied`` outcome and a fresh worker takes the remaining items. (A
``concurrent.futures.ProcessPoolExecutor`` would instead fail every pending future with
``BrokenProcessPool`` and not say which item killed it.) Workers can be recycled after
``max_tasks_per_worker`` items to bound leaks in native code. The ``fork`` start method is the
default (fast start, scaled linearly on 2 cores); the parent must not have started
libsumo or torch worker threads before forking.
"""

from __future__ import annotations

import multiprocessing as mp
import signal
from collections import deque
from dataclasses import dataclass, field
from multiprocessing.connection import Connection, wait
from typing import Any

from lcs_sumo.evaluate.executors.base import (
    OutcomeCallback,
    Task,
    TaskOutcome,
    WorkerPool,
    died_outcome,
    run_item,
)

_JOIN_TIMEOUT_S = 5.0


def _worker_main(conn: Connection, fn: Any) -> None:
    """Worker loop: receive (index, item), send the outcome; None or EOF ends it."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is the parent's to handle
    signal.signal(signal.SIGTERM, signal.SIG_DFL)  # not the parent's "stop the pool" handler
    while True:
        try:
            msg = conn.recv()
        except (EOFError, OSError):
            return
        if msg is None:
            return
        index, item = msg
        outcome = run_item(fn, index, item)
        try:
            conn.send(outcome)
        except Exception as exc:  # noqa: BLE001 - e.g. an unpicklable return value
            conn.send(
                TaskOutcome(index=index, ok=False, error_type=type(exc).__name__, error=str(exc))
            )


def _describe_exit(code: int | None) -> str:
    if code is None:
        return "worker vanished"
    if code < 0:
        try:
            return f"killed by signal {signal.Signals(-code).name}"
        except ValueError:
            return f"killed by signal {-code}"
    return f"exited with code {code}"


@dataclass
class _Worker:
    proc: Any
    conn: Connection
    index: int | None = None
    done: int = 0
    alive: bool = field(default=True)


class ProcessPool(WorkerPool):
    name = "process"

    def __init__(
        self,
        max_workers: int | None = None,
        start_method: str = "fork",
        max_tasks_per_worker: int | None = None,
    ):
        super().__init__(max_workers)
        if start_method not in mp.get_all_start_methods():
            raise ValueError(
                f"expected a start method in {mp.get_all_start_methods()}, got {start_method!r}"
            )
        if max_tasks_per_worker is not None and max_tasks_per_worker < 1:
            raise ValueError(f"expected max_tasks_per_worker >= 1, got {max_tasks_per_worker}")
        self._ctx = mp.get_context(start_method)
        self._max_tasks = max_tasks_per_worker
        self._workers: list[_Worker] = []

    # -- worker management -------------------------------------------------------------
    def _start_worker(self, fn: Any) -> _Worker:
        parent, child = self._ctx.Pipe(duplex=True)
        proc = self._ctx.Process(target=_worker_main, args=(child, fn), daemon=True)
        proc.start()
        child.close()
        worker = _Worker(proc=proc, conn=parent)
        self._workers.append(worker)
        return worker

    def _retire(self, worker: _Worker) -> None:
        """Ask a worker to exit and reap it."""
        if worker.alive:
            try:
                worker.conn.send(None)
            except (OSError, BrokenPipeError):
                pass
            worker.proc.join(_JOIN_TIMEOUT_S)
            if worker.proc.is_alive():
                worker.proc.kill()
                worker.proc.join()
        worker.alive = False
        worker.conn.close()
        self._workers.remove(worker)

    def _kill_all(self) -> None:
        for worker in list(self._workers):
            if worker.proc.is_alive():
                worker.proc.kill()
            worker.proc.join()
            worker.alive = False
            worker.conn.close()
        self._workers.clear()

    # -- the map -------------------------------------------------------------------------
    def _map(self, task: Task, items: list[Any], on_outcome: OutcomeCallback) -> list[TaskOutcome]:
        results: list[TaskOutcome | None] = [None] * len(items)
        pending = deque(range(len(items)))
        remaining = len(items)

        def assign(worker: _Worker) -> None:
            if not pending:
                self._retire(worker)
                return
            index = pending.popleft()
            worker.index = index
            worker.conn.send((index, items[index]))

        def finish(outcome: TaskOutcome) -> None:
            nonlocal remaining
            results[outcome.index] = outcome
            remaining -= 1
            on_outcome(outcome)

        try:
            for _ in range(min(self._max_workers, len(items))):
                assign(self._start_worker(task.fn))
            while remaining:
                busy = [w for w in self._workers if w.index is not None]
                by_handle = {w.conn: w for w in busy} | {w.proc.sentinel: w for w in busy}
                for handle in wait(list(by_handle)):
                    worker = by_handle[handle]
                    if worker.index is None or not worker.alive:
                        continue  # already handled through its other handle this round
                    outcome = None
                    if worker.conn.poll():
                        try:
                            outcome = worker.conn.recv()
                        except (EOFError, OSError):
                            outcome = None
                    if outcome is not None:
                        worker.index, worker.done = None, worker.done + 1
                        finish(outcome)
                        if self._max_tasks is not None and worker.done >= self._max_tasks:
                            self._retire(worker)
                            if pending:
                                assign(self._start_worker(task.fn))
                        else:
                            assign(worker)
                        continue
                    # no message: the worker died under its item
                    worker.proc.join(_JOIN_TIMEOUT_S)
                    index = worker.index
                    worker.index, worker.alive = None, False
                    worker.conn.close()
                    self._workers.remove(worker)
                    finish(died_outcome(index, _describe_exit(worker.proc.exitcode)))
                    if pending:
                        assign(self._start_worker(task.fn))
        except BaseException:
            self._kill_all()  # Ctrl-C or a failing callback: stop at once
            raise
        for worker in list(self._workers):
            self._retire(worker)
        return [r for r in results if r is not None]

    def close(self) -> None:
        """Kill any worker still alive (only after an interrupted map)."""
        self._kill_all()
