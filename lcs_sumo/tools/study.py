"""The paper's study: ``python -m lcs_sumo.study [--out reports/study] [--resume]``.

    python -m lcs_sumo.study --data data/nav2_mixed          # everything, from scratch
    python -m lcs_sumo.study --resume                        # finish / rebuild from the ledger
    python -m lcs_sumo.study --routes smoke --seeds 0 --limit 2 --out quick_study   # a quick look

Runs, on the shipped seeds: Table I (none, cfg_action, cfg_latent, lcs, lcs with decision
centroids, and the expert), the w and gamma sweeps (Fig. 2 and Fig. 4), Table III (lcs vs
lcs_uncond), the per-decision latency, and, with ``--data`` (an expert data set with the
checkpoints' validation routes), Table II (open loop), the command-following gap, the
steering scale and Fig. 3 (latent PCA and t-SNE). Writes OUT/tables.md, OUT/figures/,
OUT/study.json, OUT/CLAIMS.md and OUT/claims.json. Every part resumes: closed-loop tasks
with a row in OUT/results.csv (the committed ledger) or a record in OUT/runs are not rerun,
and the offline parts are kept while the checkpoints (and data) are the same.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

from lcs_sumo.cli import check_out_folder
from lcs_sumo.core.errors import LcsError
from lcs_sumo.evaluate.store import atomic_write_json
from lcs_sumo.study.pipeline import (check_study_dir, latency_part, offline_markdown, offline_part,
                                     shipped_checkpoints)


def build_parser() -> argparse.ArgumentParser:
    from lcs_sumo.study.design import GAMMA_VALUES, W_VALUES

    p = argparse.ArgumentParser(prog="python -m lcs_sumo.study",
                                description=__doc__.split("\n")[0])
    p.add_argument("--out", default=None, help="study folder (default reports/study)")
    p.add_argument("--resume", action="store_true", help="continue / rebuild an existing study")
    p.add_argument("--rerun-changed-seeds", action="store_true",
                   help="with --resume: a seed whose shipped checkpoint changed has its results "
                        "moved aside (OUT/runs/stale/) and its tasks run again; the others stay")
    p.add_argument("--rejudge", action="store_true",
                   help="with --resume, once after a change of the judges that withdraws or "
                        "corrects verdicts: every ledger row with an infraction, an outside-lane "
                        "share or a status other than Completed is moved aside "
                        "(OUT/runs/stale/rejudged/) and its task run again; the clean rows stay")
    p.add_argument("--routes", default="town_all", help="route suite (default town_all)")
    p.add_argument("--seeds", default="0,1,2", help="shipped training seeds (default 0,1,2)")
    p.add_argument("--policy", default="default",
                   help="shipped policy whose seeds drive (default: the paper's, `default`; "
                        "`imbalanced` is the gap study's, with --routes town_conflict)")
    p.add_argument("--limit", type=int, default=None, help="first K routes only (a quick look)")
    p.add_argument("--w-values", default=",".join(f"{w:g}" for w in W_VALUES),
                   help="comma-separated w of the cfg_action and cfg_latent sweeps (Fig. 2; "
                   f"default {','.join(f'{w:g}' for w in W_VALUES)})")
    p.add_argument("--gamma-values", default=",".join(f"{g:g}" for g in GAMMA_VALUES),
                   help="comma-separated gamma of the lcs sweep (Fig. 4; default "
                   f"{','.join(f'{g:g}' for g in GAMMA_VALUES)})")
    p.add_argument("--data", default=None, help="expert data set for the offline parts "
                   "(e.g. data/nav2_mixed, which holds the shipped seeds' validation routes); "
                   "without it they are kept from an earlier run or skipped")
    p.add_argument("--max-samples", type=int, default=3000,
                   help="held-out samples per seed for the offline parts")
    p.add_argument("--workers", type=int, default=None, help="parallel episodes (default: CPUs)")
    p.add_argument("--executor", default="process", help="process, sequential or ray")
    p.add_argument("--no-run", action="store_true",
                   help="run no episode: write the tables and claims of the tasks done so far "
                   "(a partial study says so in CLAIMS.md and study.json)")
    p.add_argument("--media", action="store_true", help="videos / plots of failed routes")
    p.add_argument("--reuse-runs", default=None, metavar="DIR[,DIR]",
                   help="run folders of `python -m lcs_sumo.run` (e.g. the main job's) whose "
                        "records of study tasks, made on the same checkpoints, are taken "
                        "instead of running those tasks again")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    return p


def _seeds(text: str) -> tuple[int, ...]:
    from lcs_sumo.tools.run import int_list

    seeds = tuple(int_list(text, "--seeds"))
    if not seeds:
        raise LcsError("expected at least one seed in --seeds, got none")
    return seeds


def _reuse_dirs(args: argparse.Namespace) -> tuple[Path, ...]:
    """The --reuse-runs folders, each checked to exist."""
    dirs = tuple(Path(d) for d in (args.reuse_runs or "").split(",") if d.strip())
    for d in dirs:
        if not d.is_dir():
            raise LcsError(f"expected a run folder in --reuse-runs, got missing '{d}'")
    return dirs


def _check_family(policy: str) -> None:
    """The study drives a shipped learned policy: one with models/<policy>/."""
    from lcs_sumo.policy.models.shipped import shipped_families

    families = shipped_families()
    if policy not in families:
        raise LcsError(f"expected --policy among the shipped learned policies "
                       f"({', '.join(families)}), got '{policy}'")


def design_command(args: argparse.Namespace) -> str:
    """The study's command line with its design options only (no folder, no --resume), so
    the files it writes are the same on every machine and every resume."""
    defaults = build_parser().parse_args([])
    parts = ["python -m lcs_sumo.study"]
    for flag in ("policy", "routes", "seeds", "limit", "w_values", "gamma_values", "max_samples"):
        value = getattr(args, flag)
        if value != getattr(defaults, flag):
            parts.append(f"--{flag.replace('_', '-')} {value}")
    return " ".join(parts)


def main(argv: list[str] | None = None) -> int:
    from lcs_sumo.paths import reports_dir, repo_relative_paths
    from lcs_sumo.study.claims import build_claims, claims_markdown
    from lcs_sumo.study.closed_loop import (closed_loop_tables, plot_sweeps, retire_judged,
                                            retire_seed, run_settings, tables_markdown)
    from lcs_sumo.policy.registry import PolicyRegistry
    from lcs_sumo.steering.registry import SteeringRegistry
    from lcs_sumo.study.design import StudyDesign
    from lcs_sumo.evaluate.sweep import parse_values

    args = build_parser().parse_args(argv)
    registry, policy_registry = SteeringRegistry(), PolicyRegistry()  # one of each, passed down
    if args.limit is not None and args.limit < 1:
        raise LcsError(f"expected --limit >= 1, got {args.limit}")
    if args.max_samples < 1:
        raise LcsError(f"expected --max-samples >= 1, got {args.max_samples}")
    design = StudyDesign(suite=args.routes, policy=args.policy, seeds=_seeds(args.seeds),
                         w_values=tuple(parse_values(args.w_values, "--w-values")),
                         gamma_values=tuple(parse_values(args.gamma_values, "--gamma-values")),
                         limit=args.limit)
    _check_family(design.policy)
    reuse = _reuse_dirs(args)
    out = check_out_folder(args.out or reports_dir() / "study")
    ckpts = shipped_checkpoints(design.seeds, design.policy)
    identity = {"design": design.describe(),
                "checkpoints": {str(s): sha for s, _, _, sha in ckpts}}
    changed = check_study_dir(out, args.resume, identity, args.rerun_changed_seeds)
    out.mkdir(parents=True, exist_ok=True)
    for seed, old_sha in sorted(changed.items()):
        stale = out / "runs" / "stale" / f"seed{seed}_{old_sha[:12]}"
        weights = tuple(str(f) for s, ckpt, table, _ in ckpts if s == seed for f in (ckpt, table))
        rows_moved, files = retire_seed(out, seed, stale, weights)
        print(f"study: seed {seed} has a new checkpoint; its {rows_moved} ledger rows and "
              f"{files} run files of checkpoint {old_sha[:12]} moved to {stale}, to run again",
              file=sys.stderr)
    if args.rejudge:
        if not args.resume:
            raise LcsError("--rejudge reruns rows of an existing study: pass --resume with it")
        stale = out / "runs" / "stale" / "rejudged"
        rows_moved, files = retire_judged(out, stale)
        print(f"study: {rows_moved} ledger rows with a verdict and {files} run files moved to "
              f"{stale}, to run again under the current judges", file=sys.stderr)
    atomic_write_json(out / "study.json", {**identity, "complete": False})
    rows, tasks, interrupted = run_settings(design, out, registry, policy_registry,
                                            args.workers, args.executor, args.media,
                                            not args.no_progress, run=not args.no_run,
                                            reuse=reuse)
    if interrupted:
        print("study: interrupted; finished tasks are in the ledger, rerun with --resume",
              file=sys.stderr)
        return 130
    tables = closed_loop_tables(rows, design, registry)
    plot_sweeps(tables["sweeps"], out / "figures" / "sweeps.png")
    offline = offline_part(args, ckpts, design, out, registry)
    latency = latency_part(ckpts, out, registry)
    claims = [{**c, "policy": design.policy, "suite": design.suite}
              for c in build_claims(tables, offline, latency)]
    n_done = int(rows["task_id"].nunique())
    header = (f"# Claims of the paper, checked\n\nSuite `{design.suite}`"
              f"{'' if design.limit is None else f' (first {design.limit} routes)'}, "
              f"{'' if design.policy == 'default' else f'policy `{design.policy}`, '}shipped "
              f"seeds {', '.join(map(str, design.seeds))}, {n_done} of {len(tasks)} closed-loop "
              f"tasks; rules in lcs_sumo/study/claims.py. Command: `{design_command(args)}`.")
    if n_done < len(tasks):
        done = set(rows["task_id"].astype(str))
        open_routes = {t.route.route_id for t in tasks if t.task_id not in done}
        n_full = len({t.route.route_id for t in tasks} - open_routes)
        header += (f"\n\n**Partial study: {len(tasks) - n_done} tasks have not run; "
                   f"{n_full} routes have every setting.** The closed-loop verdicts below are "
                   f"preliminary: each comparison rests on the routes both of its settings "
                   f"have (the study runs routes drawn evenly from every town, so a partial "
                   f"study is a proportional sample of the suite). `python -m lcs_sumo.study "
                   f"--resume` finishes it.")
    from lcs_sumo.evaluate.store import atomic_write_text

    atomic_write_text(out / "tables.md", "# Study tables\n\n" + tables_markdown(tables) + "\n"
                      + offline_markdown(offline, latency))
    atomic_write_text(out / "CLAIMS.md", claims_markdown(claims, header))
    atomic_write_json(out / "claims.json", claims)
    atomic_write_json(out / "study.json", repo_relative_paths({
        **identity, "complete": n_done == len(tasks), "tasks": len(tasks), "tasks_done": n_done,
        "tables": tables, "written": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime())}))
    print(claims_markdown(claims, header))
    return 0
