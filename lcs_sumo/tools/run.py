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
import sys
from typing import Any

from lcs_sumo.core.errors import LcsError, UsageError
from lcs_sumo.evaluate.executors import EXECUTORS
from lcs_sumo.evaluate.plan import (DEFAULT_POLICIES, DEFAULT_STEERING, csv_items, plan,
                                    print_dry_run)
from lcs_sumo.evaluate.request import DEFAULT_DECISION_EVERY, RunRequest
from lcs_sumo.steering.spec import SteeringSpec


def int_list(text: str, what: str) -> list[int]:
    try:
        return [int(p) for p in csv_items(text)]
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


def request_from_args(args: argparse.Namespace, variants: list[SteeringSpec],
                      steering_given: bool = True) -> RunRequest:
    """The one translation of a parsed run command line (:func:`add_run_arguments`) into a
    RunRequest; ``variants``: its checked steering specs (see :func:`resolve_variants`);
    ``steering_given``: they were named, not the run's default list."""
    return RunRequest(
        steering=tuple(variants), suite=args.routes, steering_given=steering_given,
        policies=None if args.policy is None else tuple(csv_items(args.policy)),
        seeds=None if args.seeds is None else tuple(int_list(args.seeds, "--seeds")),
        ckpt=args.ckpt, table=args.table, workers=args.workers, executor=args.executor,
        ray_address=args.ray_address, out=args.out, resume=args.resume,
        retry_crashed=args.retry_crashed, limit=args.limit, decision_every=args.decision_every,
        time_cap_s=args.time_cap_s, backend=run_backend(args), media=not args.no_media,
        report=not args.no_report, progress=not args.no_progress)


def run_backend(args: argparse.Namespace) -> str:
    """The model runtime ``--backend`` and ``--deterministic`` name together (one line when
    they disagree)."""
    if not args.deterministic:
        return args.backend
    if args.backend not in ("auto", "deterministic"):
        raise UsageError(f"expected --deterministic alone or with --backend deterministic, got "
                         f"--backend {args.backend}")
    return "deterministic"


def resolve_variants(args: argparse.Namespace, registry: Any) -> list[SteeringSpec]:
    """The checked steering specs of ``--steering``, with ``--gamma`` / ``--w`` applied to
    every variant that declares them (a key set in the spec itself wins)."""
    from lcs_sumo.steering.spec import resolve_steering

    return resolve_steering(args.steering or DEFAULT_STEERING, registry,
                            {"gamma": args.gamma, "w": args.w})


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
