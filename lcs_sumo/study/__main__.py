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
import json
import os
import sys
import time
from pathlib import Path
from typing import Any

from lcs_sumo.cli import check_out_folder, main_guard
from lcs_sumo.core.errors import CheckpointError, LcsError
from lcs_sumo.evaluate.store import atomic_write_json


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
    from lcs_sumo.run import int_list

    seeds = tuple(int_list(text, "--seeds"))
    if not seeds:
        raise LcsError("expected at least one seed in --seeds, got none")
    return seeds


def shipped_checkpoints(seeds: tuple[int, ...]) -> list[tuple[int, Path, Path, str]]:
    """(seed, checkpoint, table, checkpoint sha256) of the requested shipped seeds."""
    from lcs_sumo.core.hashing import sha256_file
    from lcs_sumo.policy.models.shipped import default_checkpoints

    shipped = {int(s): (Path(c), Path(t)) for s, c, t in default_checkpoints()}
    unknown = [s for s in seeds if s not in shipped]
    if unknown:
        raise CheckpointError(f"expected seeds among {sorted(shipped)}, got {unknown}")
    out = []
    for s in seeds:
        ckpt, table = shipped[s]
        if not ckpt.is_file():
            raise CheckpointError(f"expected a checkpoint file, got missing '{ckpt}'")
        out.append((s, ckpt, table, sha256_file(ckpt)))
    return out


def check_study_dir(out: Path, resume: bool, identity: dict[str, Any],
                    rerun_changed: bool = False) -> dict[int, str]:
    """A study folder holds one design on one set of checkpoints. With ``rerun_changed``, a
    seed whose checkpoint changed is allowed: returns {seed: the sha256 its results have}."""
    meta = out / "study.json"
    if not meta.is_file():
        return {}
    if not resume:
        raise LcsError(f"{out} already holds a study; pass --resume to continue it or choose "
                       f"another --out")
    try:
        old = json.loads(meta.read_text())
    except (OSError, json.JSONDecodeError) as exc:
        raise LcsError(f"{meta}: cannot read it ({exc})") from None
    if old.get("design") != identity["design"]:
        raise LcsError(f"{out} was made with another design ({old.get('design')}); use a new "
                       f"--out")
    was, now = old.get("checkpoints") or {}, identity["checkpoints"]
    changed = {int(s): str(was.get(s)) for s in now if was.get(s) != now[s]}
    if changed and not rerun_changed:
        seeds = ", ".join(f"seed {s} ({sha[:12]} -> {now[str(s)][:12]})"
                          for s, sha in sorted(changed.items()))
        raise LcsError(f"{out} was made with other checkpoints: {seeds}; pass "
                       f"--rerun-changed-seeds to rerun those seeds' tasks, or use a new --out")
    return changed


def _reuse_dirs(args: argparse.Namespace) -> tuple[Path, ...]:
    """The --reuse-runs folders, each checked to exist."""
    dirs = tuple(Path(d) for d in (args.reuse_runs or "").split(",") if d.strip())
    for d in dirs:
        if not d.is_dir():
            raise LcsError(f"expected a run folder in --reuse-runs, got missing '{d}'")
    return dirs


def _read_json(path: Path) -> dict[str, Any] | None:
    """A cached result, or None when it is missing or unreadable (then it is remade)."""
    try:
        return json.loads(path.read_text()) if path.is_file() else None
    except (OSError, json.JSONDecodeError):
        return None


def _load_seed(ckpt_path: Path, table_path: Path) -> tuple[Any, Any]:
    """(checkpoint, its centroid table), the table checked against the checkpoint."""
    from lcs_sumo.policy.models.centroid_table import CentroidTable
    from lcs_sumo.policy.models.checkpoint import load_checkpoint

    ck = load_checkpoint(ckpt_path)
    return ck, CentroidTable.load(table_path, expected_ckpt_hash=ck.sha256)


def offline_part(args: argparse.Namespace, ckpts: list, design: Any, out: Path, registry: Any
                 ) -> dict[str, Any] | None:
    """offline.json: computed with --data, else kept from an earlier run on these weights
    (variants from the steering ``registry``)."""
    shas = [c[3] for c in ckpts]
    cache = out / "offline.json"
    old = _read_json(cache)
    if args.data is None:
        if old and old.get("fingerprint", {}).get("checkpoints") == shas:
            return old
        print("study: no --data and no offline results for these checkpoints: Table II, the "
              "command gap, the steering scale and Fig. 3 are skipped", file=sys.stderr)
        return None
    import numpy as np
    import torch

    from lcs_sumo.policy.training.data import load_expert_data
    from lcs_sumo.study import offline

    data = load_expert_data(args.data)
    fingerprint = {"checkpoints": shas, "data_sha256": data.sha256,
                   "max_samples": args.max_samples}
    if old and old.get("fingerprint") == fingerprint:
        return old
    torch.set_num_threads(2)
    seeds, per_seed_ol = [], []
    for seed, ckpt_path, table_path, _ in ckpts:
        ck, table = _load_seed(ckpt_path, table_path)
        idx = offline.held_out(data, ck, args.max_samples)
        if len(idx) == 0:
            raise LcsError(f"{args.data}: no held-out samples of {ckpt_path}'s validation routes")
        passes = offline.paired_passes(ck.model, data, idx)
        entry: dict[str, Any] = {
            "seed": seed, "samples": int(len(idx)),
            "gap": offline.command_gap(passes, data, idx),
            "scale": offline.steering_scale(passes, table, data, idx, design.gamma_values,
                                            design.w_values)}
        if seed == ckpts[0][0]:
            entry["latents"] = offline.latent_figure(
                passes["zc"], data.command[idx], out / "figures" / f"latents_seed{seed}.png")
        ol = offline.openloop_rows(ck.model, table, data, idx, registry)
        per_seed_ol.append(ol)
        entry["openloop"] = {s: {k: v for k, v in m.items() if k != "per_sample_l2_avg"}
                             for s, m in ol.items()}
        seeds.append(entry)
        print(f"study: offline seed {seed} done ({len(idx)} samples)", file=sys.stderr)
    result = {"fingerprint": fingerprint, "seeds": seeds,
              "openloop": offline.summarize_openloop(per_seed_ol, registry),
              "definitions": "lcs_sumo/study/offline.py"}
    result = json.loads(json.dumps(result, default=lambda o: np.asarray(o).tolist()))
    atomic_write_json(cache, result)
    return _read_json(cache)  # as a resume reads it (sorted keys): the same files either way


def latency_part(ckpts: list, out: Path, registry: Any) -> dict[str, Any]:
    """latency.json: per seed on the default runtime (variants from the steering
    ``registry``); kept while the checkpoints are."""
    import platform

    shas = [c[3] for c in ckpts]
    cached = _read_json(out / "latency.json")
    if cached is not None and cached.get("fingerprint") == {"checkpoints": shas}:
        return cached
    from lcs_sumo.study import offline

    busy0, own0, t0 = _busy_cpu_s(), time.process_time(), time.monotonic()
    seeds = []
    for seed, ckpt_path, table_path, _ in ckpts:
        ck, table = _load_seed(ckpt_path, table_path)
        seeds.append({"seed": seed, **offline.latency(ck, table, registry)})
    busy1, own1, t1 = _busy_cpu_s(), time.process_time(), time.monotonic()
    other = (None if busy0 is None or busy1 is None else
             round(max(0.0, (busy1 - busy0) - (own1 - own0)) / max(t1 - t0, 1e-9), 2))
    result = {"fingerprint": {"checkpoints": shas}, "backend": seeds[0]["backend"],
              "machine": f"{platform.machine()}, {os.cpu_count()} CPUs",
              "threads": 1, "other_cpus_busy": other, "seeds": seeds}
    atomic_write_json(out / "latency.json", result)
    return _read_json(out / "latency.json")  # as a resume reads it


def _busy_cpu_s() -> float | None:
    """CPU seconds the whole machine has spent busy (user, nice, system, irq, softirq; not
    idle, iowait or a hypervisor's steal), from /proc/stat; None where there is none."""
    try:
        fields = Path("/proc/stat").read_text().split("\n", 1)[0].split()
        user, nice, system, _idle, _iowait, irq, softirq = (int(v) for v in fields[1:8])
    except (OSError, ValueError, IndexError):
        return None
    return (user + nice + system + irq + softirq) / os.sysconf("SC_CLK_TCK")


def _other_cpus_text(latency: dict[str, Any]) -> str:
    other = latency.get("other_cpus_busy")
    return "" if other is None else (f", while other processes used {other:g} CPUs on "
                                     f"average")


def offline_markdown(offline: dict[str, Any] | None, latency: dict[str, Any]) -> str:
    """Table II, the gap, the scale and latency as markdown."""
    from lcs_sumo.study.closed_loop import fmt

    lines = ["## Latency (per decision, model only)", "",
             f"{latency['backend']}, {latency['machine']}, {latency['threads']} thread, median "
             f"of 300 interleaved decisions per variant, measured by the study run itself"
             f"{_other_cpus_text(latency)} (a busy machine inflates the spread; "
             f"`python -m lcs_sumo.bench` measures it alone).", "",
             "| seed | none [ms] | cfg_action | cfg_latent | lcs | lcs/none | lcs/cfg_action |",
             "|---|---|---|---|---|---|---|"]
    for s in latency["seeds"]:
        ms, r = s["latency_ms"], s["ratios"]
        lines.append(f"| {s['seed']} | {fmt(ms['none'], 3)} | {fmt(ms['cfg_action'], 3)} | "
                     f"{fmt(ms['cfg_latent'], 3)} | {fmt(ms['lcs'], 3)} | "
                     f"{fmt(r.get('lcs/none'), 3)} | {fmt(r.get('lcs/cfg_action'), 3)} |")
    if not offline:
        return "\n".join(lines + ["", "(No offline measurements: run with --data.)"]) + "\n"
    lines += ["", "## Table II: open loop (held-out samples, mean ± std over seeds)", "",
              "Horizon 2.5 s: the speed waypoints end there, so the paper's 3 s column is "
              "2.5 s here.", "",
              "| setting | L2 1 s [m] | L2 2 s | L2 2.5 s | L2 avg | collision rate |",
              "|---|---|---|---|---|---|"]
    for s, r in offline["openloop"]["rows"].items():
        lines.append(f"| {s} | " + " | ".join(
            f"{fmt(r[c][0], 3)} ± {fmt(r[c][1], 3)}"
            for c in ("l2_1s", "l2_2s", "l2_2.5s", "l2_avg", "collision_rate")) + " |")
    d = offline["openloop"]["lcs_vs_none_l2_avg"]
    lines += ["", f"lcs - none, average L2: {fmt(d['diff'], 4)} m, 95% CI "
              f"[{fmt(d['ci95'][0], 4)}, {fmt(d['ci95'][1], 4)}] over {d['n_samples']} "
              f"samples.", "", "## Command-following gap at decision events", "",
              "Path distances [m] (mean L2 over the 20 path points); definitions in "
              "docs/STUDY.md.", "",
              "| seed | command | events | sensitivity | expert separation | ratio | "
              "error F(I, null) | error F(I, c) | need the command | of those, ignored [%] | "
              "mean bias |", "|---" * 11 + "|"]
    for s in offline["seeds"]:
        for c, v in s["gap"]["by_command"].items():
            lines.append(f"| {s['seed']} | {c} | {v['events']} | {fmt(v['sensitivity_m'])} | "
                         f"{fmt(v['expert_separation_m'])} | {fmt(v['ratio'])} | "
                         f"{fmt(v['null_error_m'])} | {fmt(v['cond_error_m'])} | "
                         f"{v['needs_command']} | {fmt(100 * v['ignored_share'], 1)} | "
                         f"{fmt(v['mean_bias_m'])} |")
    lines += ["", "## Steering scale (medians over held-out samples)", "",
              "| seed | gamma | LCS shift / abs(z) (all) | (decision) |", "|---|---|---|---|"]
    for s in offline["seeds"]:
        sc = s["scale"]
        for g, v in sc.get("lcs_shift_over_z_all", {}).items():
            dec = sc.get("lcs_shift_over_z_decision", {}).get(g)
            lines.append(f"| {s['seed']} | {g} | {fmt(v, 3)} | {fmt(dec, 3)} |")
    lines += ["", "| seed | w | latent CFG shift / abs(z) | action CFG shift [m] |",
              "|---|---|---|---|"]
    for s in offline["seeds"]:
        sc = s["scale"]
        for w, v in sc["cfg_latent_shift_over_z"].items():
            lines.append(f"| {s['seed']} | {w} | {fmt(v, 3)} | "
                         f"{fmt(sc['cfg_action_shift_m'][w], 3)} |")
    return "\n".join(lines) + "\n"


def design_command(args: argparse.Namespace) -> str:
    """The study's command line with its design options only (no folder, no --resume), so
    the files it writes are the same on every machine and every resume."""
    defaults = build_parser().parse_args([])
    parts = ["python -m lcs_sumo.study"]
    for flag in ("routes", "seeds", "limit", "w_values", "gamma_values", "max_samples"):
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
    from lcs_sumo.sweep import parse_values

    args = build_parser().parse_args(argv)
    registry, policy_registry = SteeringRegistry(), PolicyRegistry()  # one of each, passed down
    if args.limit is not None and args.limit < 1:
        raise LcsError(f"expected --limit >= 1, got {args.limit}")
    if args.max_samples < 1:
        raise LcsError(f"expected --max-samples >= 1, got {args.max_samples}")
    design = StudyDesign(suite=args.routes, seeds=_seeds(args.seeds),
                         w_values=tuple(parse_values(args.w_values, "--w-values")),
                         gamma_values=tuple(parse_values(args.gamma_values, "--gamma-values")),
                         limit=args.limit)
    reuse = _reuse_dirs(args)
    out = check_out_folder(args.out or reports_dir() / "study")
    ckpts = shipped_checkpoints(design.seeds)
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
    # the paper's study drives the shipped default model; the gap study adds other policies
    claims = [{**c, "policy": "default", "suite": design.suite}
              for c in build_claims(tables, offline, latency)]
    n_done = int(rows["task_id"].nunique())
    header = (f"# Claims of the paper, checked\n\nSuite `{design.suite}`"
              f"{'' if design.limit is None else f' (first {design.limit} routes)'}, shipped "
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


if __name__ == "__main__":
    sys.exit(main_guard(main))
