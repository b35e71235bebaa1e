"""Open-loop evaluation: ``python -m lcs_sumo.openloop --data DIR [--ckpt CKPT ...]``.

Scores each steering variant on the held-out (validation-route) expert samples of every
checkpoint; metric definitions in lcs_sumo.policy.openloop_metrics. Prints a table (mean
+- std over checkpoints) and writes OUT/openloop.json and OUT/openloop.md.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from lcs_sumo.cli import main_guard
from lcs_sumo.core.errors import InputFileError

COLUMNS = ("l2_1s", "l2_2s", "l2_2.5s", "l2_avg", "path_ade", "collision_rate")


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m lcs_sumo.openloop",
                                description=__doc__.split("\n")[0])
    p.add_argument("--data", required=True, help="dataset directory")
    p.add_argument("--ckpt", nargs="+", default=None,
                   help="checkpoint(s); default: models/default/seed*/model.pt")
    p.add_argument("--steering", default="none,cfg_action,cfg_latent,lcs",
                   help="comma-separated variant names or module:attr strings")
    p.add_argument("--set", action="append", default=[], metavar="VARIANT.KEY=VALUE",
                   help="variant parameter, e.g. --set cfg_action.w=2 (repeatable)")
    p.add_argument("--out", default=None, help="output directory (default reports/openloop)")
    p.add_argument("--batch-size", type=int, default=256)
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--max-samples", type=int, default=0, help="cap held-out samples (0 = all)")
    return p


def parse_sets(items: list[str]) -> dict[str, dict]:
    """["cfg_action.w=2", ...] -> {"cfg_action": {"w": 2.0}} (JSON values, else strings)."""
    out: dict[str, dict] = {}
    for item in items:
        key, sep, raw = item.partition("=")
        name, dot, param = key.rpartition(".")
        if not sep or not dot or not name or not param:
            raise InputFileError(f"expected --set VARIANT.KEY=VALUE, got {item!r}")
        try:
            value = json.loads(raw)
        except json.JSONDecodeError:
            value = raw
        out.setdefault(name, {})[param] = value
    return out


def _table_for(ckpt: Path) -> Path:
    return ckpt.with_name("centroids.pt")


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    for flag, value, low in (("--batch-size", args.batch_size, 1), ("--threads", args.threads, 1),
                             ("--max-samples", args.max_samples, 0)):
        if value < low:
            raise InputFileError(f"expected {flag} >= {low}, got {value}")
    import numpy as np
    import torch

    from lcs_sumo.paths import reports_dir, repo_relative_paths
    from lcs_sumo.policy.centroid_table import CentroidTable
    from lcs_sumo.policy.checkpoint import load_checkpoint
    from lcs_sumo.policy.data import load_expert_data, split_indices
    from lcs_sumo.policy.shipped import default_checkpoints
    from lcs_sumo.policy.openloop_metrics import openloop_metrics, predict_all
    from lcs_sumo.steering.registry import SteeringRegistry

    torch.set_num_threads(max(1, args.threads))
    ckpts = [Path(c) for c in args.ckpt] if args.ckpt else [
        ck for _, ck, _ in default_checkpoints(existing_only=True)]
    if not ckpts:
        raise InputFileError("expected --ckpt or trained models under models/default/, got none")
    registry = SteeringRegistry()
    params = parse_sets(args.set)
    names = [n.strip() for n in args.steering.split(",") if n.strip()]
    variants = {n: registry.create(n, **params.get(n, {})) for n in names}
    data = load_expert_data(args.data)
    per_ckpt: dict[str, dict[str, dict]] = {}
    for ck_path in ckpts:
        ck = load_checkpoint(ck_path)
        _, val_idx = split_indices(data, list(ck.summary.get("val_routes", [])))
        if len(val_idx) == 0:
            raise InputFileError(f"{ck_path}: no held-out samples of its validation routes in "
                                 f"{args.data}")
        if args.max_samples:
            val_idx = val_idx[np.linspace(0, len(val_idx) - 1,
                                          min(args.max_samples, len(val_idx))).astype(int)]
        table = None
        if any(v.needs_table for v in variants.values()):
            table = CentroidTable.load(_table_for(ck_path), expected_ckpt_hash=ck.sha256)
        per_ckpt[str(ck_path)] = {}
        for name, v in variants.items():
            pp, ps = predict_all(ck.model, v, table, data, val_idx, args.batch_size)
            per_ckpt[str(ck_path)][name] = {**openloop_metrics(pp, ps, data, val_idx),
                                            "steering": v.config}
            print(f"{ck_path} {name}: " + ", ".join(
                f"{k}={per_ckpt[str(ck_path)][name][k]:.3f}" for k in COLUMNS), file=sys.stderr)
    summary = {}
    for name in variants:
        rows = [per_ckpt[c][name] for c in per_ckpt]
        summary[name] = {k: {"mean": float(np.mean([r[k] for r in rows])),
                             "std": float(np.std([r[k] for r in rows]))}
                         for k in (*COLUMNS, "speed_ade", "path_fde", "expert_collision_rate")}
    lines = ["| variant | " + " | ".join(COLUMNS) + " |", "|---" * (len(COLUMNS) + 1) + "|"]
    for name, s in summary.items():
        lines.append(f"| {name} | " + " | ".join(
            f"{s[k]['mean']:.3f} ± {s[k]['std']:.3f}" for k in COLUMNS) + " |")
    table_md = "\n".join(lines)
    print(table_md)
    out = Path(args.out) if args.out else reports_dir() / "openloop"
    out.mkdir(parents=True, exist_ok=True)
    (out / "openloop.json").write_text(json.dumps(repo_relative_paths(
        {"data": str(args.data), "data_sha256": data.sha256, "checkpoints": per_ckpt,
         "summary": summary, "definitions": "see lcs_sumo/policy/openloop_metrics.py"}), indent=1))
    expert = np.mean([per_ckpt[c][names[0]]["expert_collision_rate"] for c in per_ckpt])
    (out / "openloop.md").write_text(
        f"# Open-loop results\n\nHeld-out (validation-route) samples of {args.data}; mean ± std "
        f"over {len(per_ckpt)} checkpoint(s). L2 [m] of speed waypoints at 1, 2, 2.5 s "
        f"(horizon 2.5 s), path ADE [m] over 20 path points, collision rate = predicted ego "
        f"boxes over current-frame vehicle pixels (expert trajectories: {expert:.3f}).\n\n"
        f"{table_md}\n")
    print(f"wrote {out / 'openloop.json'} and {out / 'openloop.md'}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main_guard(main))
