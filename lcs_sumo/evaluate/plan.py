"""Planning a run: a RunRequest (lcs_sumo.evaluate.request) checked against the suite, the
policies, the steering specs and the output folder, and turned into the RunConfig of its tasks.

:func:`plan` takes the caller's steering and policy registries; the command line reaches it
through lcs_sumo.tools.run (``python -m lcs_sumo.run``), the study and the sweep build their
requests themselves.
"""

from __future__ import annotations

import dataclasses
import os
import re
import sys
from pathlib import Path
from typing import Any

from lcs_sumo.cli import check_out_folder
from lcs_sumo.core.errors import CheckpointError, LcsError, UsageError
from lcs_sumo.evaluate.executors import check_executor
from lcs_sumo.evaluate.request import RunRequest
from lcs_sumo.evaluate.tasks import PolicySpec, make_tasks
from lcs_sumo.steering.spec import SteeringSpec


DEFAULT_STEERING = "none,cfg_action,cfg_latent,lcs"
#: Who drives when --policy is not given: the shipped model and the expert beside it.
DEFAULT_POLICIES = "default,expert"
#: Frame capture for failure videos: every 4th step (the worker keeps the last 30 s).
FRAME_EVERY_STEPS = 4


def csv_items(text: str) -> list[str]:
    """``a, b,,c`` -> ['a', 'b', 'c']."""
    return [p.strip() for p in text.split(",") if p.strip()]


def suite_label(name: str) -> str:
    base = Path(name).name
    for suffix in (".rou.xml", ".xml"):
        if base.endswith(suffix):
            base = base[: -len(suffix)]
    return re.sub(r"[^A-Za-z0-9._-]+", "-", base) or "suite"


def load_routes(request: RunRequest) -> list[Any]:
    from lcs_sumo.routes.suite import load_suite

    if not request.suite:
        raise LcsError("expected --routes SUITE (e.g. --routes town_all), got none")
    routes = list(load_suite(request.suite))
    if request.limit is not None:
        if request.limit < 1:
            raise LcsError(f"expected --limit >= 1, got {request.limit}")
        routes = routes[: request.limit]
    if not routes:
        raise LcsError(f"expected at least one route in suite '{request.suite}', got none")
    return routes


def resolve_policies(request: RunRequest, policy_registry: Any,
                     default: str = "default") -> list[PolicySpec]:
    """Who drives: ``--policy`` (or ``default``) resolved to PolicySpecs; files must exist.

    A shipped family (``default``, ``imbalanced``) gives one spec per training seed (or, with
    ``NAME:PATH`` or --ckpt for the default, that checkpoint, seed label 0); any other
    policy one spec, seed label 0.
    """
    from lcs_sumo.policy.runtimes.backends import BACKENDS
    from lcs_sumo.policy.models.shipped import ShippedPolicy

    backend = BACKENDS.check(request.backend)
    specs: list[PolicySpec] = []
    for text in request.policies or csv_items(default):
        name, ckpt = policy_registry.parse(text)
        cls = policy_registry.get(name)  # importable and a policy: checked now
        if isinstance(cls, type) and issubclass(cls, ShippedPolicy):
            given = ckpt or (request.ckpt if name == "default" else None)
            specs += [dataclasses.replace(s, name=name)
                      for s in _shipped_specs(request, given, cls)]
        else:
            if ckpt and not Path(ckpt).exists():
                raise CheckpointError(f"expected a checkpoint for policy '{name}', got missing "
                                      f"'{ckpt}'")
            specs.append(PolicySpec(0, ckpt or "", "", name=name))
    if (request.ckpt or request.table) and not any(s.name == "default" for s in specs):
        raise LcsError("expected --ckpt/--table only with the default policy in --policy")
    return [dataclasses.replace(s, backend=backend) for s in specs]


def _shipped_specs(request: RunRequest, ckpt_arg: str | None,
                   cls: Any = None) -> list[PolicySpec]:
    """A shipped family's (seed, checkpoint, table) triples (``cls``: its ShippedPolicy
    class; the default family when None)."""
    from lcs_sumo.policy.models.shipped import ShippedPolicy, family_checkpoints

    family = (cls or ShippedPolicy).family
    if ckpt_arg:
        ckpt = Path(ckpt_arg)
        table = Path(request.table) if request.table else ckpt.with_name("centroids.pt")
        if request.seeds not in (None, (0,)):
            seeds = ",".join(str(s) for s in request.seeds or ())
            raise LcsError(f"expected no --seeds with --ckpt (its seed label is 0), got '{seeds}'")
        specs = [PolicySpec(0, str(ckpt), str(table))]
    else:
        if request.table:
            raise LcsError("expected --table only together with --ckpt")
        wanted = None if request.seeds is None else list(request.seeds)
        shipped = {int(s): PolicySpec(int(s), str(c), str(t))
                   for s, c, t in family_checkpoints(family)}
        if not any(Path(s.ckpt).is_file() for s in shipped.values()):
            raise CheckpointError(f"expected shipped checkpoints in models/{family}, got none; "
                                  "train them or pass --ckpt PATH")
        # without --seeds: every seed the family ships (a family may ship fewer than three)
        wanted = sorted(s for s, v in shipped.items() if Path(v.ckpt).is_file()) \
            if wanted is None else wanted
        unknown = [s for s in wanted if s not in shipped]
        if unknown:
            raise CheckpointError(f"expected seeds among {sorted(shipped)}, got {unknown}")
        specs = [shipped[s] for s in wanted]
    for spec in specs:
        for what, path in (("checkpoint", spec.ckpt), ("centroid table", spec.table)):
            if not Path(path).is_file():
                raise CheckpointError(f"expected a {what} file, got missing '{path}'")
    return specs


def episode_kwargs(decision_every: int | None, media: bool, time_cap_s: float | None = None
                   ) -> dict[str, Any]:
    """EpisodeConfig keyword arguments of a run (media: frame capture for failure videos)."""
    kw: dict[str, Any] = {}
    if decision_every is not None:
        if decision_every < 1:
            raise LcsError(f"expected --decision-every >= 1, got {decision_every}")
        kw["decision_every"] = decision_every
    if time_cap_s is not None:
        if not time_cap_s > 0:
            raise LcsError(f"expected --time-cap-s > 0, got {time_cap_s}")
        kw["time_cap_s"] = float(time_cap_s)
    if media:
        from lcs_sumo.evaluate.tasks import FRAME_WINDOW_S

        kw.update({"capture_frames": True, "frame_every": FRAME_EVERY_STEPS,
                   "frame_window_s": FRAME_WINDOW_S})
    return kw


def validate_policies(policies: list[PolicySpec], variants: list[SteeringSpec],
                      registry: Any, policy_registry: Any) -> None:
    """Load every (policy, variant) once here, so a bad checkpoint, table or parameter, or a
    variant the policy cannot run, fails before SUMO starts."""
    import cv2
    import torch

    from lcs_sumo.policy.base import Policy
    from lcs_sumo.steering.steered_driver import build_driver

    # the parent forks workers later: no intra-op thread pools here; forked workers inherit
    # these caps (1 thread each: 2 workers on 2 cores, no oversubscription)
    torch.set_num_threads(1)
    cv2.setNumThreads(1)
    cache: dict = {}  # one load per checkpoint here too; no runtime sessions are built
    for spec in policies:
        if not issubclass(policy_registry.get(spec.name), Policy):
            continue  # a privileged driver: nothing to load, steering does not apply
        for steering in variants:
            build_driver(spec.name, spec.ckpt or None, spec.table or None, spec.backend,
                         steering, registry, policy_registry, cache=cache, check_only=True)


def privileged_steering(policies: list[PolicySpec], variants: list[SteeringSpec],
                        policy_registry: Any, steering_given: bool) -> list[SteeringSpec]:
    """The variants to run when only privileged drivers drive: they take no steering, so a
    variant named for them alone is an error naming the one they accept (``none``), and the
    run's default list shrinks to it. With a learned policy the variants stay as they are."""
    from lcs_sumo.policy.base import Policy

    if any(issubclass(policy_registry.get(s.name), Policy) for s in policies):
        return variants
    steered = [str(v) for v in variants if v.name != "none"]
    if steered and steering_given:
        names = ", ".join(sorted({s.name for s in policies}))
        raise UsageError(f"expected --steering none with --policy {names} (a privileged driver "
                         f"accepts only the variant none), got {', '.join(steered)}; add a "
                         f"learned policy to steer, e.g. --policy default,{names}")
    return [SteeringSpec("none")]


def make_policy_tasks(routes: list[Any], variants: list[SteeringSpec],
                      policies: list[PolicySpec], episode: dict[str, Any],
                      policy_registry: Any) -> list[Any]:
    """Learned policies x every variant; a privileged driver once per route (``none``)."""
    from lcs_sumo.policy.base import Policy

    learned = [s for s in policies if issubclass(policy_registry.get(s.name), Policy)]
    privileged = [s for s in policies if s not in learned]
    tasks = make_tasks(routes, variants, learned, episode) if learned else []
    if privileged:
        tasks += make_tasks(routes, [SteeringSpec("none")], privileged, episode)
    return sorted(tasks, key=lambda t: t.task_id)


def weight_hashes(policies: list[PolicySpec]) -> dict[str, str]:
    """sha256 of every checkpoint and centroid table the run reads (path -> hash)."""
    from lcs_sumo.paths import repo_relative_paths
    from lcs_sumo.core.hashing import sha256_file

    files = sorted({f for s in policies for f in (s.ckpt, s.table) if f and Path(f).is_file()})
    return {str(repo_relative_paths(f)): sha256_file(f) for f in files}


def old_run_meta(out: Path) -> dict[str, Any]:
    """A folder's earlier run.json, {} when there is none or it cannot be read (the records
    themselves are still checked one by one)."""
    import json

    try:
        meta = json.loads((out / "run.json").read_text())
    except (OSError, ValueError):
        return {}
    return meta if isinstance(meta, dict) else {}


def check_same_weights(out: Path, old_meta: dict[str, Any], weights: dict[str, str]) -> None:
    """A resumed folder's records must come from the same files: a retrained checkpoint (or
    recomputed table) at the same path would otherwise mix two models in one table.
    ``old_meta`` is the folder's earlier run.json (:func:`old_run_meta`)."""
    old = old_meta.get("weights") or {}
    if not isinstance(old, dict):
        return
    for path, sha in weights.items():
        if path in old and old[path] != sha:
            raise LcsError(f"expected {out} to hold results of {path} sha256 {sha[:12]}, got "
                           f"records made with sha256 {old[path][:12]}; use a new --out")


def plan(request: RunRequest, registry: Any, policy_registry: Any, default_root: Path,
         extra: dict[str, Any], default_policies: str = "default"):
    """Validate everything ``request`` names; the RunConfig to execute. ``registry``: the
    steering registry; ``policy_registry``: the policy registry (both the caller's)."""
    from lcs_sumo.evaluate.runner import RunConfig, check_out_dir

    check_executor(request.executor)
    if request.ray_address is not None and request.executor != "ray":
        raise UsageError(f"expected --ray-address only with --executor ray, got --executor "
                         f"{request.executor}")
    workers = (os.cpu_count() or 1) if request.workers is None else request.workers
    if workers < 1:
        raise LcsError(f"expected --workers >= 1, got {workers}")
    if request.retry_crashed and not request.resume:
        raise LcsError("expected --retry-crashed together with --resume")
    routes = load_routes(request)
    policies = resolve_policies(request, policy_registry, default_policies)
    variants = privileged_steering(policies, list(request.steering), policy_registry,
                                   request.steering_given)
    episode = episode_kwargs(request.decision_every, request.media, request.time_cap_s)
    from lcs_sumo.routes.suite import check_routes

    check_routes(routes, request.suite)  # bad edges/town: one line now, not Crashed records
    out = check_out_folder(request.out or default_root / suite_label(request.suite))
    check_out_dir(out, request.resume)
    weights, old_meta = weight_hashes(policies), old_run_meta(out)
    check_same_weights(out, old_meta, weights)
    from lcs_sumo.evaluate.machine import machine_change_note, machine_info, machines_of

    machine = machine_info()
    earlier = old_meta if request.resume else {}  # a fresh folder: no machines to carry or warn of
    note = machine_change_note(earlier, machine)
    if note:
        print(note, file=sys.stderr)
    validate_policies(policies, variants, registry, policy_registry)
    tasks = make_policy_tasks(routes, variants, policies, episode, policy_registry)
    return RunConfig(
        steering_registry=registry, policy_registry=policy_registry,
        suite=request.suite, tasks=tasks, out_dir=out, executor=request.executor,
        workers=workers, ray_address=request.ray_address,
        resume=request.resume, retry_crashed=request.retry_crashed, progress=request.progress,
        report=request.report, media=request.media,
        extra={"variants": [[v.name, v.params_dict] for v in variants],
               "steering": [str(v) for v in variants], "policies": [s.name for s in policies],
               "seeds": sorted({s.seed for s in policies if s.table}),
               "checkpoints": [dataclasses.asdict(s) for s in policies], "weights": weights,
               "machines": machines_of(earlier, machine), "episode": episode,
               "limit": request.limit, "deterministic": request.backend == "deterministic",
               **extra},
    )


def print_dry_run(config: Any) -> None:
    """The tasks a run would execute (what a --resume still has to run), their count and the
    estimated time, on stdout; nothing is written."""
    from lcs_sumo.evaluate.estimate import estimate_run
    from lcs_sumo.evaluate.runner import tasks_to_run
    from lcs_sumo.evaluate.store import RecordStore

    todo = config.tasks
    if config.resume:
        todo = tasks_to_run(RecordStore(config.out_dir), todo, config.retry_crashed)
    for t in todo:
        print(t.task_id)
    done = len(config.tasks) - len(todo)
    routes = len({t.route.route_id for t in todo})
    print(f"{len(todo)} tasks on {routes} routes into {config.out_dir}"
          + (f" ({done} already recorded)" if done else ""))
    estimate = estimate_run(todo, config.workers) if todo else None
    print(estimate.line() if estimate else "no time estimate (no reference run to base it on)")
