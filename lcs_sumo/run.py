"""Closed-loop evaluation of steering variants on a route suite.

    python -m lcs_sumo.run                      # = --routes town_all, all defaults
    python -m lcs_sumo.run --routes smoke --steering none,lcs --seeds 0 --workers 2
    python -m lcs_sumo.run --routes smoke --steering lcs:gamma=0.2,cfg_action:w=2,none
    python -m lcs_sumo.run --list-steering      # variants and their parameters
    python -m lcs_sumo.run --routes smoke --policy expert          # the privileged expert
    python -m lcs_sumo.run --routes smoke --policy my_pkg:CKPT     # a plugin policy
    python -m lcs_sumo.run --list-policies      # installed policies and what they read

By default the shipped model (every training seed x every steering variant) and the
privileged expert (one run per route, the ceiling row of every table) drive. Every task
(route x policy x variant x training seed) writes OUT/records/<task_id>.json as it ends;
OUT defaults to reports/runs/<suite>. Rerunning into a folder with records needs --resume
(runs only what is missing) or a new --out. Everything the command line names is checked
before the first simulation starts; errors are one line, exit 2. Ctrl-C keeps finished
records, writes partial results flagged incomplete and exits 130.
"""

from __future__ import annotations

import argparse
import dataclasses
import os
import re
import sys
from pathlib import Path
from typing import Any

from lcs_sumo.cli import check_out_folder, main_guard
from lcs_sumo.core.errors import CheckpointError, LcsError, UsageError
from lcs_sumo.evaluate.executors import EXECUTORS, check_executor
from lcs_sumo.evaluate.request import DEFAULT_DECISION_EVERY, RunRequest
from lcs_sumo.evaluate.tasks import PolicySpec, make_tasks
from lcs_sumo.steering.spec import SteeringSpec

DEFAULT_STEERING = "none,cfg_action,cfg_latent,lcs"
#: Who drives when --policy is not given: the shipped model and the expert beside it.
DEFAULT_POLICIES = "default,expert"
#: Frame capture for failure videos: every 4th step (the worker keeps the last 30 s).
FRAME_EVERY_STEPS = 4


def _csv(text: str) -> list[str]:
    return [p.strip() for p in text.split(",") if p.strip()]


def int_list(text: str, what: str) -> list[int]:
    try:
        return [int(p) for p in _csv(text)]
    except ValueError:
        raise LcsError(f"expected comma-separated integers for {what}, got '{text}'") from None


def add_run_arguments(p: argparse.ArgumentParser,
                      out_default: str = "reports/runs/<suite>") -> None:
    """Options shared by run and sweep (``out_default``: the --out default the help names)."""
    p.add_argument("--routes", default="town_all", help="suite name (routes/<name>.rou.xml) "
                   "or path (default: town_all, the full evaluation suite)")
    p.add_argument("--seeds", default=None, help="training seeds of the shipped models "
                   "(default: all shipped, e.g. 0,1,2)")
    p.add_argument("--policy", default=None, help="comma-separated policies, each NAME or "
                   "NAME:CHECKPOINT (default, the shipped model; expert, the privileged driver; "
                   "a plugin of the lcs_sumo.policies group; or module:Class[:CHECKPOINT]); "
                   f"run's default: {DEFAULT_POLICIES}")
    p.add_argument("--ckpt", default=None, help="the default policy's checkpoint instead of the "
                   "shipped ones (seed label 0)")
    p.add_argument("--table", default=None, help="centroid table (default: centroids.pt next "
                   "to --ckpt)")
    p.add_argument("--workers", type=int, default=None, help="parallel episodes (default: CPUs)")
    p.add_argument("--executor", default="process", help=f"one of {', '.join(EXECUTORS.names())}")
    p.add_argument("--ray-address", default=None, metavar="HOST:PORT",
                   help="with --executor ray: join this running cluster (`ray start --head` "
                        "prints it) instead of starting a local instance")
    p.add_argument("--out", default=None, help=f"run folder (default: {out_default})")
    p.add_argument("--resume", action="store_true", help="run only tasks without a valid record")
    p.add_argument("--retry-crashed", action="store_true", help="with --resume, also rerun "
                   "tasks recorded as Crashed")
    p.add_argument("--limit", type=int, default=None, help="keep the first K routes of the suite")
    p.add_argument("--decision-every", type=int, default=DEFAULT_DECISION_EVERY,
                   help="policy decision every K 0.05 s simulation steps (default "
                   f"{DEFAULT_DECISION_EVERY}: 10 Hz decisions, 20 Hz control)")
    p.add_argument("--time-cap-s", type=float, default=None, help="episode time cap [s] "
                   "(default: the route's, Bench2Drive-style)")
    p.add_argument("--backend", default="auto", help="model runtime: auto (ONNX Runtime when "
                   "installed, else TorchScript), onnxruntime, torchscript, eager or "
                   "deterministic (see --deterministic)")
    p.add_argument("--deterministic", action="store_true", help="the same closed-loop results "
                   "on any CPU kind (= --backend deterministic): the shipped model in float64 on "
                   "one thread, waypoints rounded to 0.1 mm; about 3x the default backend's CPU "
                   "time per decision (python -m lcs_sumo.bench measures it); run.json records "
                   "it")
    p.add_argument("--no-media", action="store_true", help="no videos/trajectory plots of "
                   "failed routes (and no frame capture)")
    p.add_argument("--no-report", action="store_true", help="skip tables/ and plots/")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.add_argument("--dry-run", action="store_true", help="check everything, print the task "
                   "list, its count and the estimated time, run nothing")


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m lcs_sumo.run", description=__doc__.split("\n")[0])
    add_run_arguments(p)
    p.add_argument("--steering", default=None, metavar="NAME[:KEY=VALUE,...]",
                   help="comma-separated variants, each a name or module:attr with optional "
                   "parameters NAME:KEY=VALUE (a bare KEY=VALUE adds to the variant before it), "
                   f"e.g. lcs:gamma=0.2,cfg_action:w=2,batched=true,none (default: "
                   f"{DEFAULT_STEERING}; a privileged driver alone: none)")
    p.add_argument("--gamma", type=float, default=None, help="shorthand: gamma of every variant "
                   "that declares it (LCS strength)")
    p.add_argument("--w", type=float, default=None, help="shorthand: w of every variant that "
                   "declares it (CFG guidance scale)")
    p.add_argument("--list-steering", action="store_true", help="list installed variants and "
                   "their parameters, exit")
    p.add_argument("--list-policies", action="store_true", help="list installed policies "
                   "(name, distribution, version, observation), exit")
    return p


def suite_label(name: str) -> str:
    base = Path(name).name
    for suffix in (".rou.xml", ".xml"):
        if base.endswith(suffix):
            base = base[: -len(suffix)]
    return re.sub(r"[^A-Za-z0-9._-]+", "-", base) or "suite"


def request_from_args(args: argparse.Namespace, variants: list[SteeringSpec],
                      steering_given: bool = True) -> RunRequest:
    """The one translation of a parsed run command line (:func:`add_run_arguments`) into a
    RunRequest; ``variants``: its checked steering specs (see :func:`resolve_variants`);
    ``steering_given``: they were named, not the run's default list."""
    return RunRequest(
        steering=tuple(variants), suite=args.routes, steering_given=steering_given,
        policies=None if args.policy is None else tuple(_csv(args.policy)),
        seeds=None if args.seeds is None else tuple(int_list(args.seeds, "--seeds")),
        ckpt=args.ckpt, table=args.table, workers=args.workers, executor=args.executor,
        ray_address=args.ray_address, out=args.out, resume=args.resume,
        retry_crashed=args.retry_crashed, limit=args.limit, decision_every=args.decision_every,
        time_cap_s=args.time_cap_s, backend=run_backend(args), media=not args.no_media,
        report=not args.no_report, progress=not args.no_progress)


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


def run_backend(args: argparse.Namespace) -> str:
    """The model runtime ``--backend`` and ``--deterministic`` name together (one line when
    they disagree)."""
    if not args.deterministic:
        return args.backend
    if args.backend not in ("auto", "deterministic"):
        raise UsageError(f"expected --deterministic alone or with --backend deterministic, got "
                         f"--backend {args.backend}")
    return "deterministic"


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
    for text in request.policies or _csv(default):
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


def resolve_variants(args: argparse.Namespace, registry: Any) -> list[SteeringSpec]:
    """The checked steering specs of ``--steering``, with ``--gamma`` / ``--w`` applied to
    every variant that declares them (a key set in the spec itself wins)."""
    from lcs_sumo.steering.spec import resolve_steering

    return resolve_steering(args.steering or DEFAULT_STEERING, registry,
                            {"gamma": args.gamma, "w": args.w})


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


def main(argv: list[str] | None = None) -> int:
    from lcs_sumo.paths import reports_dir
    from lcs_sumo.steering.registry import SteeringRegistry, format_steering_list

    from lcs_sumo.policy.registry import PolicyRegistry, format_policy_list

    args = build_parser().parse_args(argv)
    registry, policy_registry = SteeringRegistry(), PolicyRegistry()
    if args.list_steering:
        print(format_steering_list(registry))
        return 0
    if args.list_policies:
        print(format_policy_list(policy_registry))
        return 0
    request = request_from_args(args, resolve_variants(args, registry),
                                steering_given=args.steering is not None)
    config = plan(request, registry, policy_registry, reports_dir() / "runs",
                  {"command": sys.argv[1:]}, DEFAULT_POLICIES)
    if args.dry_run:
        print_dry_run(config)
        return 0
    from lcs_sumo.evaluate.runner import run_tasks

    outcome = run_tasks(config)
    return 130 if outcome.interrupted else 0


if __name__ == "__main__":
    sys.exit(main_guard(main))
