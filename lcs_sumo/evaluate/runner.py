"""Runs a suite of tasks through a worker pool into a run folder, then aggregates it.

Order (every step resumable from the folder alone):
1. plan: tasks = routes x variants x seeds, sorted by id; refuse a folder with records unless
   resuming; with ``resume`` only tasks without a valid record run (a corrupt or partial
   record counts as missing; ``retry_crashed`` also reruns Crashed ones);
2. run: the pool maps :class:`EpisodeWorker` over the tasks; each writes its own record as it
   ends; a worker that exits with a code gets a Crashed record written here, one killed by a
   signal or out of memory (the machine's failure) gets none: the task stays without a result,
   the run incomplete, and ``resume`` reruns it; Ctrl-C or SIGTERM (a scheduler's or
   ``kill``'s stop) stops the pool and keeps every finished record;
3. finalize: results.csv / results.parquet (sorted by task id), summary.json (complete flag,
   counts), then the report (tables/, plots/). Partial runs are finalized too, flagged.
"""

from __future__ import annotations

import signal
import sys
import threading
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import pandas as pd

from lcs_sumo.core.errors import LcsError
from lcs_sumo.evaluate.executors import Task, TaskOutcome, make_pool
from lcs_sumo.evaluate.store import RecordStore, atomic_write, atomic_write_json
from lcs_sumo.evaluate.tasks import EpisodeWorker, EvalTask, crash_record, is_machine_failure

#: Columns that measure time and legitimately differ between two identical runs.
TIMING_COLUMNS: tuple[str, ...] = (
    "wall_time_s", "latency_ms_mean", "latency_ms_p50", "latency_ms_p95",
)
_FIRST_COLUMNS: tuple[str, ...] = (
    "task_id", "route_id", "town", "scenario", "density", "policy", "variant", "seed", "status",
)


@dataclass
class RunConfig:
    """Everything one run needs; ``describe`` goes into OUT/run.json."""

    suite: str
    tasks: list[EvalTask]
    out_dir: Path
    executor: str = "process"
    workers: int = 1
    ray_address: str | None = None  # an existing Ray cluster (``ray start``) for --executor ray
    resume: bool = False
    retry_crashed: bool = False
    progress: bool = True
    report: bool = True
    media: bool = True
    episode_fn: Callable[[EvalTask], Any] | None = None  # tests of the machinery only
    extra: dict[str, Any] = field(default_factory=dict)
    #: the caller's registries (lcs_sumo.steering.registry, lcs_sumo.policy.registry): the
    #: workers build every driver from them (not needed with ``episode_fn``)
    steering_registry: Any = None
    policy_registry: Any = None

    def describe(self) -> dict[str, Any]:
        """JSON-able run description; paths inside the repository are written relative to it."""
        from lcs_sumo.paths import repo_relative_paths

        return repo_relative_paths({
            "suite": self.suite, "executor": self.executor, "workers": self.workers,
            "n_tasks": len(self.tasks), "task_ids": [t.task_id for t in self.tasks], **self.extra,
        })


@dataclass
class RunOutcome:
    out_dir: Path
    summary: dict[str, Any]
    ran: int
    skipped: int
    interrupted: bool

    @property
    def complete(self) -> bool:
        return bool(self.summary.get("complete"))


def check_out_dir(out_dir: Path, resume: bool) -> None:
    """Refuse to mix a new run into a folder that already holds records."""
    store = RecordStore(out_dir)
    if store.record_ids() and not resume:
        raise LcsError(
            f"expected an empty output folder, got {out_dir} with "
            f"{len(store.record_ids())} records; pass --resume to continue it or a new --out"
        )


def tasks_to_run(store: RecordStore, tasks: list[EvalTask], retry_crashed: bool) -> list[EvalTask]:
    """Tasks without a result: no valid record, or one that says the machine failed (written
    by earlier versions); with ``retry_crashed`` also those recorded as Crashed."""
    todo = []
    for t in tasks:
        rec = store.read_record(t.task_id)
        if rec is None or is_machine_failure(rec["status"]) or (
                retry_crashed and rec["status"].startswith("Crashed")):
            todo.append(t)
    return todo


def _progress(total: int, initial: int, enabled: bool) -> Any:
    from tqdm import tqdm

    return tqdm(total=total, initial=initial, unit="ep", desc="episodes", file=sys.stderr,
                disable=not enabled, dynamic_ncols=True, smoothing=0.1)


@contextmanager
def _sigterm_interrupts() -> Iterator[None]:
    """While the pool runs, SIGTERM stops it like Ctrl-C, so the finalize step (results,
    summary, the study's ledger) still runs; outside, and off the main thread, it is left be."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return

    def interrupt(signum: int, frame: Any) -> None:
        raise KeyboardInterrupt(f"signal {signal.Signals(signum).name}")

    previous = signal.signal(signal.SIGTERM, interrupt)
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, previous)


def run_tasks(config: RunConfig) -> RunOutcome:
    """Steps 1-3 of the module docstring; returns the summary and whether it was cut short."""
    out = Path(config.out_dir)
    check_out_dir(out, config.resume)
    store = RecordStore(out)
    out.mkdir(parents=True, exist_ok=True)
    atomic_write_json(out / "run.json", config.describe())
    todo = tasks_to_run(store, config.tasks, config.retry_crashed)
    skipped = len(config.tasks) - len(todo)
    for t in todo:  # stale (corrupt, or crashed and retried): a record now means "this run"
        store.record_path(t.task_id).unlink(missing_ok=True)
    worker = EpisodeWorker(str(out), episode_fn=config.episode_fn, media=config.media,
                           steering_registry=config.steering_registry,
                           policy_registry=config.policy_registry)
    crashed = sum(
        1 for t in config.tasks if t not in todo
        and (store.read_record(t.task_id) or {}).get("status", "").startswith("Crashed")
    )
    bar = _progress(len(config.tasks), skipped, config.progress)
    bar.set_postfix(crashed=crashed)
    ran = 0
    lost: list[str] = []  # tasks the machine lost (killed worker, out of memory): no record

    def on_outcome(outcome: TaskOutcome) -> None:
        nonlocal crashed, ran
        task = todo[outcome.index]
        status = outcome.value["status"] if outcome.ok else None
        if not outcome.ok:  # the worker died or the record could not be written there
            store.write_log(task.task_id, f"task {task.task_id}\n{outcome.traceback}")
            record = store.read_record(task.task_id)  # died after its record: keep that
            if record is None and outcome.machine_failure:
                lost.append(f"{task.task_id} ({outcome.status.removeprefix('Crashed: ')})")
                bar.update(1)
                return
            if record is None:
                record = crash_record(task, outcome.error_type, outcome.error)
                store.write_record(task.task_id, record)
            status = record["status"]
        crashed += status.startswith("Crashed")
        ran += 1
        bar.set_postfix(crashed=crashed)
        bar.update(1)

    interrupted = False
    t0 = time.perf_counter()
    try:
        with _sigterm_interrupts(), make_pool(config.executor, config.workers,
                                              config.ray_address) as pool:
            pool.map(Task(worker, num_cpus=1), todo, on_outcome)
    except KeyboardInterrupt:
        interrupted = True
    finally:
        bar.close()
    elapsed_s = time.perf_counter() - t0
    summary = finalize(out, config.tasks, report=config.report)
    summary_note = f"{ran} episodes in {elapsed_s:.1f} s"
    if ran and elapsed_s > 0:
        summary_note += f" ({ran / elapsed_s * 60.0:.1f} episodes/min)"
    print(f"{summary_note}; results in {out}", file=sys.stderr)
    if lost:
        print(f"warning: {len(lost)} tasks lost to the machine, not the policy (no result; "
              f"--resume reruns them): {', '.join(lost)}", file=sys.stderr)
    if not summary.get("complete"):
        print(
            f"warning: INCOMPLETE suite: {summary.get('missing')} of "
            f"{summary.get('tasks_expected')} tasks have no result"
            + (" (interrupted)" if interrupted else "")
            + "; rerun the same command with --resume to finish it",
            file=sys.stderr,
        )
    return RunOutcome(out, summary, ran, skipped, interrupted)


def results_frame(store: RecordStore, tasks: list[EvalTask]) -> pd.DataFrame:
    """One row per task that has a valid record, sorted by task id, stable column order."""
    rows = [rec["row"] for rec in store.load_records([t.task_id for t in tasks])
            if not is_machine_failure(rec["status"])]
    df = pd.DataFrame(rows)
    if df.empty:
        return pd.DataFrame(columns=list(_FIRST_COLUMNS))
    df = df.sort_values("task_id", kind="stable").reset_index(drop=True)
    first = [c for c in _FIRST_COLUMNS if c in df.columns]
    timing = [c for c in df.columns if c in TIMING_COLUMNS]
    rest = sorted(c for c in df.columns if c not in first and c not in timing)
    return df[first + rest + timing]


def expected_tasks(tasks: list[EvalTask]) -> list[dict[str, Any]]:
    return [
        {"route_id": t.route.route_id, "variant": t.variant, "seed": t.seed,
         "town": t.route.town, "scenario": t.route.scenario}
        for t in tasks
    ]


def variant_labels(tasks: list[EvalTask]) -> dict[str, str]:
    """task id -> summary label: the variant, plus ``[k=v]`` where a run holds several
    parameter settings of one variant (a sweep), so they are summarised separately."""
    from lcs_sumo.steering.params import format_value

    settings: dict[str, set] = {}
    for t in tasks:
        settings.setdefault(t.variant, set()).add(t.params)
    from lcs_sumo.metrics.aggregate import policy_label

    labels = {}
    for t in tasks:
        label = t.variant
        if len(settings[t.variant]) > 1:
            label += "[" + ",".join(f"{k}={format_value(v)}" for k, v in t.params) + "]"
        labels[t.task_id] = policy_label(t.policy.name, label)
    return labels


def summarize_tasks(df: pd.DataFrame, tasks: list[EvalTask]) -> dict[str, Any]:
    """E's suite summary over the expected tasks, one entry per variant (x param setting)."""
    from lcs_sumo.metrics import summarize

    labels = variant_labels(tasks)
    frame = df.drop(columns=["policy"], errors="ignore")  # the labels already name it
    if len(frame):
        frame["variant"] = frame["task_id"].map(labels)
    expected = expected_tasks(tasks)
    for row, t in zip(expected, tasks):
        row["variant"] = labels[t.task_id]
    return summarize(frame, expected)


def finalize(out_dir: Path, tasks: list[EvalTask], report: bool = True) -> dict[str, Any]:
    """results.csv/.parquet + summary.json (+ report) from the records of ``tasks``."""
    out = Path(out_dir)
    store = RecordStore(out)
    df = results_frame(store, tasks)
    atomic_write(out / "results.csv", lambda f: f.write(df.to_csv(index=False).encode()))
    atomic_write(out / "results.parquet", lambda f: df.to_parquet(f, index=False))
    summary = summarize_tasks(df, tasks)
    atomic_write_json(out / "summary.json", summary)
    if report:
        build_report_safely(out)
    return summary


def build_report_safely(out_dir: Path) -> None:
    """The report is derived data: a failure there is reported, results stay written."""
    from lcs_sumo.report import build_report

    try:
        build_report(out_dir)
    except LcsError as exc:
        print(f"warning: report not built: {exc}", file=sys.stderr)
