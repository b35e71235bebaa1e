"""The study's parts around the closed loop: the shipped checkpoints of its seeds, the check of
its folder, the offline part (offline.json) and the latency part (latency.json), cached on
the checkpoints they were made with, and their Markdown; the tool is lcs_sumo.tools.study
(``python -m lcs_sumo.study``).
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
from pathlib import Path
from typing import Any

from lcs_sumo.core.errors import CheckpointError, LcsError
from lcs_sumo.evaluate.store import atomic_write_json


def shipped_checkpoints(seeds: tuple[int, ...], family: str = "default"
                        ) -> list[tuple[int, Path, Path, str]]:
    """(seed, checkpoint, table, checkpoint sha256) of the requested shipped seeds of a
    policy family (models/<family>/)."""
    from lcs_sumo.core.hashing import sha256_file
    from lcs_sumo.policy.models.shipped import family_checkpoints

    shipped = {int(s): (Path(c), Path(t)) for s, c, t in family_checkpoints(family)}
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
