"""The unit of evaluation work: one (route, steering spec, training seed).

A task is plain, frozen, picklable data, so it can be sent to any worker and written into its
record; its id is deterministic, so a rerun or ``--resume`` finds the same record again. The
steering part is a lcs_sumo.steering.spec.SteeringSpec, checked against the variant's declared
parameters before any task exists; its recorded parameters are what the id carries: ``none``
has no gamma, so the ``none`` tasks of a gamma sweep are shared, not duplicated.
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from typing import Any

from lcs_sumo.core.errors import LcsError
from lcs_sumo.steering.params import format_value
from lcs_sumo.steering.spec import SteeringSpec

_UNSAFE = re.compile(r"[^A-Za-z0-9._-]+")


@dataclass(frozen=True)
class PolicySpec:
    """Who drives: the policy's registry name (lcs_sumo.policy.registry; ``default`` is the
    shipped model, ``expert`` the privileged driver), its training seed label, checkpoint
    and centroid table ('' when it has none), and the runtime that executes it (a name in
    lcs_sumo.policy.runtimes.backends.BACKENDS)."""

    seed: int
    ckpt: str
    table: str
    backend: str = "auto"
    name: str = "default"


@dataclass(frozen=True)
class EvalTask:
    """One episode to run. ``route`` is a RouteSpec, ``steering`` the checked variant spec."""

    route: Any
    steering: SteeringSpec
    policy: PolicySpec
    episode: tuple[tuple[str, Any], ...] = ()  # EpisodeConfig keyword arguments

    @property
    def seed(self) -> int:
        return self.policy.seed

    @property
    def variant(self) -> str:
        return self.steering.name

    @property
    def params(self) -> tuple[tuple[str, Any], ...]:
        """The spec's recorded parameters, sorted (key, value) pairs."""
        return self.steering.params

    @property
    def params_dict(self) -> dict[str, Any]:
        return dict(self.steering.params)

    @property
    def task_id(self) -> str:
        return task_id(self.route.route_id, self.variant, self.params_dict, self.policy.seed,
                       self.policy.name)

    def describe(self) -> dict[str, Any]:
        """JSON-able description saved in the record (enough to rerun the task)."""
        r = self.route
        return {
            "task_id": self.task_id,
            "route_id": r.route_id,
            "town": r.town,
            "scenario": r.scenario,
            "density": r.density,
            "route_seed": r.seed,
            "split": r.split,
            "policy": self.policy.name,
            "variant": self.variant,
            "params": self.params_dict,
            "steering": str(self.steering),
            "seed": self.policy.seed,
            "ckpt": self.policy.ckpt,
            "table": self.policy.table,
            "backend": self.policy.backend,
            "episode": dict(self.episode),
        }


def task_id(route_id: str, variant: str, params: Mapping[str, Any], seed: int,
            policy: str = "default") -> str:
    """Deterministic, file-name-safe id, e.g. ``r003__lcs__gamma0.1__s0``; a policy other
    than the shipped model is named after the route: ``r003__expert__none__s0``."""
    parts = [route_id] + ([] if policy == "default" else [policy]) + [variant]
    if params:
        parts.append("_".join(f"{k}{format_value(v)}" for k, v in sorted(params.items())))
    parts.append(f"s{int(seed)}")
    return "__".join(_UNSAFE.sub("-", p) for p in parts)


def make_tasks(
    routes: Iterable[Any],
    variants: Iterable[SteeringSpec | tuple[str, Mapping[str, Any]]],
    policies: Iterable[PolicySpec],
    episode: Mapping[str, Any] | None = None,
) -> list[EvalTask]:
    """The cross product routes x variants x policies, sorted by task id, without duplicates.

    ``variants``: SteeringSpecs (lcs_sumo.steering.spec.resolve_steering), or (name, params)
    pairs taken as given (the worker checks them when it builds the variant)."""
    episode_items = tuple(sorted((episode or {}).items()))
    tasks: dict[str, EvalTask] = {}
    policies = list(policies)
    specs = [v if isinstance(v, SteeringSpec) else SteeringSpec(v[0], tuple(sorted(v[1].items())))
             for v in variants]
    for route in routes:
        for spec in specs:
            for policy in policies:
                t = EvalTask(route, spec, policy, episode_items)
                other = tasks.get(t.task_id)
                if other is not None and other != t:
                    raise LcsError(
                        f"expected distinct task ids, got '{t.task_id}' twice for different "
                        "tasks (duplicate route ids or seed labels?)"
                    )
                tasks[t.task_id] = t
    return [tasks[k] for k in sorted(tasks)]


# -- the task function that workers run ------------------------------------------------------
#: Policies kept per worker: (checkpoint, table, backend, variant, params) -> PolicyDriver,
#: least recently used dropped first. Tasks come route by route, each route cycling through
#: every (variant, seed): the default job has 12 such pairs, and a cache smaller than the
#: cycle reloads (checkpoint + ONNX export, ~0.12 s) before every task.
_MAX_CACHED_DRIVERS = 32
#: Failure videos show the last 15 s before the route ended [s] (short, and each one
#: costs encoding time in the worker).
FRAME_WINDOW_S = 15.0


def _versions() -> dict[str, str]:
    from importlib import metadata

    import lcs_sumo

    try:
        sumo = metadata.version("eclipse-sumo")
    except metadata.PackageNotFoundError:
        sumo = "unknown"
    return {"sumo_version": sumo, "lcs_sumo_version": lcs_sumo.__version__}


def crashed_result(task: EvalTask, status: str) -> Any:
    """An EpisodeResult for a task that produced none (scores 0 everywhere)."""
    from lcs_sumo.core.records import EpisodeResult

    r = task.route
    return EpisodeResult(
        route_id=r.route_id, town=r.town, scenario=r.scenario, status=status, rc=0.0,
        route_length_m=0.0, distance_driven_m=0.0, distance_outside_lanes_m=0.0,
        meta={"density": r.density, "seed": r.seed},
    )


def build_record(task: EvalTask, result: Any, extra: dict[str, Any] | None = None) -> dict:
    """The record of one task: its description, the metrics row and the result (no trace)."""
    from lcs_sumo.metrics import row_from_result

    row = row_from_result(result, task.variant, task.seed, task.params_dict)
    row.update(
        task_id=task.task_id,
        policy=task.policy.name,
        density=task.route.density,
        route_seed=task.route.seed,
        wall_time_s=float(result.wall_time_s),
        sim_time_s=float(result.sim_time_s),
        steps=int(result.steps),
        **_versions(),
        **(extra or {}),
    )
    result_dict = result.to_dict()
    result_dict["meta"] = {k: v for k, v in result_dict["meta"].items() if k != "frames"}
    from lcs_sumo.evaluate.machine import this_machine_label

    return {"task": task.describe(), "status": result.status, "row": row, "result": result_dict,
            "machine": this_machine_label()}


#: Statuses earlier versions wrote for a task lost to the machine (a worker killed by a signal,
#: out of memory): no result of the task, so resume reruns them.
_MACHINE_FAILURE = re.compile(r"^Crashed: (MemoryError\b|WorkerDied: (?!exited with code))")


def is_machine_failure(status: str) -> bool:
    """Whether a record's status says the machine, not the task, failed (see
    ``TaskOutcome.machine_failure``); such a record counts as no result."""
    return bool(_MACHINE_FAILURE.match(status))


def crash_record(task: EvalTask, error_type: str, message: str) -> dict:
    status = f"Crashed: {error_type}: {message}".rstrip(": ")
    return build_record(task, crashed_result(task, status))


class EpisodeWorker:
    """The picklable task function: run one EvalTask, write its record, return its status.

    One instance lives in each worker for the worker's lifetime and caches loaded policies.
    Records, traces, logs and failure videos are written here, in the worker, so frames never
    cross process boundaries. ``episode_fn(task) -> EpisodeResult`` replaces policy loading +
    ``run_episode`` (tests of the machinery); ``media`` writes video + trajectory for failures.
    """

    def __init__(self, out_dir: str, episode_fn: Any = None, media: bool = True,
                 threads: int = 1, steering_registry: Any = None, policy_registry: Any = None):
        self.out_dir = str(out_dir)
        self.episode_fn = episode_fn
        self.media = media
        self.threads = threads
        self.steering_registry = steering_registry
        self.policy_registry = policy_registry
        self._drivers: dict[tuple, Any] = {}
        self._policies: dict[tuple, Any] = {}  # loaded models, shared by every variant
        self._threads_set = False

    def __getstate__(self) -> dict:
        state = dict(self.__dict__)
        state["_drivers"], state["_threads_set"] = {}, False
        state["_policies"] = {}
        return state

    def _setup(self) -> None:
        if not self._threads_set:
            import torch

            torch.set_num_threads(self.threads)
            # (not cv2.setNumThreads here: in a forked worker whose parent already ran
            # OpenCV's pool it hangs; evaluate.plan caps OpenCV in the parent before forking)
            self._threads_set = True

    def driver(self, task: EvalTask) -> Any:
        """The driver for (policy, steering spec), built once per worker; the model (and its
        runtime) is loaded once per (checkpoint, table, backend) and shared by every
        variant; the variant is rebuilt from the spec's parameters."""
        from lcs_sumo.steering.steered_driver import build_driver

        key = (task.policy, task.steering)
        if key in self._drivers:
            self._drivers[key] = self._drivers.pop(key)  # most recently used last
        else:
            if self.steering_registry is None or self.policy_registry is None:
                raise LcsError("expected the run's steering and policy registries in the "
                               "EpisodeWorker (RunConfig.steering_registry, policy_registry), "
                               "got none")
            if len(self._drivers) >= _MAX_CACHED_DRIVERS:
                self._drivers.pop(next(iter(self._drivers)))
            p = task.policy
            self._drivers[key] = build_driver(p.name, p.ckpt or None, p.table or None,
                                              p.backend, task.steering, self.steering_registry,
                                              self.policy_registry, cache=self._policies)
        return self._drivers[key]

    def run(self, task: EvalTask) -> Any:
        if self.episode_fn is not None:
            return self.episode_fn(task)
        from lcs_sumo.evaluate.episode import EpisodeConfig, run_episode

        driver = self.driver(task)
        result = run_episode(task.route, driver, EpisodeConfig(**dict(task.episode)))
        identity = driver.describe()  # variant config + checkpoint/table hashes
        if identity:
            result.meta.setdefault("driver", identity)
        return result

    def __call__(self, task: EvalTask) -> dict[str, str]:
        import traceback

        from lcs_sumo.evaluate.store import RecordStore

        store = RecordStore(self.out_dir)
        tid = task.task_id
        try:
            self._setup()
            result = self.run(task)
        except MemoryError:  # the machine's failure: no record, the runner says it was lost
            store.write_log(tid, f"task {tid}\n{traceback.format_exc()}")
            raise
        except Exception as exc:  # noqa: BLE001 - a failed task becomes a Crashed row
            message = (str(exc).strip().splitlines() or [""])[0]
            store.write_log(tid, f"task {tid}\n{traceback.format_exc()}")
            record = crash_record(task, type(exc).__name__, message)
            store.write_record(tid, record)
            return {"task_id": tid, "status": record["status"]}
        frames = result.meta.pop("frames", None)
        store.write_trace(tid, result.trace)
        record = build_record(task, result)
        store.write_record(tid, record)
        if self.media and not record["row"].get("success"):
            self._failure_media(store, task, result, frames)
        return {"task_id": tid, "status": record["status"]}

    def _failure_media(self, store: Any, task: EvalTask, result: Any, frames: Any) -> None:
        """Trajectory plot and BEV video of a failed route; problems go to the task log only."""
        import traceback

        tid = task.task_id
        episode = dict(task.episode)
        dt_s = float(episode.get("dt_s", 0.05))
        fps = 1.0 / (dt_s * int(episode.get("frame_every", 1)))  # real-time playback
        if frames:
            last = frames[-1].get("step", len(frames))
            frames = [f for f in frames if f.get("step", last) >= last - FRAME_WINDOW_S / dt_s]
        try:
            from lcs_sumo.report import media

            media.plot_trajectory(result, task.route, store.trajectory_path(tid))
            if frames is not None and len(frames):
                media.write_video(frames, store.video_path(tid), fps=fps)
        except Exception:  # noqa: BLE001 - media are a convenience, never a crash
            store.write_log(tid, f"task {tid}: failure media not written\n{traceback.format_exc()}")
