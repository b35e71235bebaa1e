"""Open-loop evaluation: ``python -m lcs_sumo.openloop --data DIR [--ckpt CKPT ...]``.

Variants and their parameters are named as in run: ``--steering none,cfg_action:w=2,lcs``.
Scores each steering variant on the held-out (validation-route) expert samples of every
checkpoint; metric definitions in lcs_sumo.policy.training.openloop_metrics. Prints a table (mean
+- std over checkpoints) and writes OUT/openloop.json and OUT/openloop.md.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any

from lcs_sumo.cli import check_out_folder
from lcs_sumo.core.errors import InputFileError, SteeringError


COLUMNS = ("l2_1s", "l2_2s", "l2_2.5s", "l2_avg", "path_ade", "collision_rate")


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m lcs_sumo.openloop",
                                description=__doc__.split("\n")[0])
    p.add_argument("--data", required=True, help="dataset directory")
    p.add_argument("--ckpt", nargs="+", default=None,
                   help="checkpoint(s); default: models/default/seed*/model.pt")
    p.add_argument("--steering", default="none,cfg_action,cfg_latent,lcs",
                   metavar="NAME[:KEY=VALUE,...]",
                   help="comma-separated variants, each once, as in run: a name or module:attr "
                   "with optional parameters NAME:KEY=VALUE, e.g. none,cfg_action:w=2,lcs:gamma=0.2 "
                   "(default: none,cfg_action,cfg_latent,lcs)")
    p.add_argument("--set", action="append", default=[], metavar="VARIANT.KEY=VALUE",
                   help="deprecated: use --steering NAME:KEY=VALUE (still read, with a warning)")
    p.add_argument("--out", default=None, help="output directory (default reports/openloop)")
    p.add_argument("--batch-size", type=int, default=256, help="samples per model pass "
                   "(default 256)")
    p.add_argument("--threads", type=int, default=2, help="torch CPU threads (default 2)")
    p.add_argument("--max-samples", type=int, default=0, help="cap held-out samples (0 = all)")
    return p


def parse_sets(items: list[str]) -> list[tuple[str, str, str]]:
    """The deprecated ``--set VARIANT.KEY=VALUE`` items -> [(variant, key, value text)]."""
    out = []
    for item in items:
        key, sep, raw = item.partition("=")
        name, dot, param = key.rpartition(".")
        if not sep or not dot or not name or not param:
            raise InputFileError(f"expected --steering NAME:KEY=VALUE (or the deprecated --set "
                                 f"VARIANT.KEY=VALUE), got --set {item!r}")
        out.append((name, param, raw))
    return out


def openloop_variants(steering: str, sets: list[str], registry: Any) -> dict[str, Any]:
    """{variant name: built variant} from the run's spec syntax (plus deprecated --set items);
    each variant once, since the tables are keyed by its name."""
    from lcs_sumo.steering.params import parse_steering
    from lcs_sumo.steering.spec import variant_class

    items = parse_steering(steering)
    texts = {}
    for name, params in items:
        if name in texts:
            raise SteeringError(f"expected each variant once in --steering, got '{name}' twice")
        texts[name] = params
    deprecated = parse_sets(sets)
    for name, key, raw in deprecated:
        if name not in texts:
            raise SteeringError(f"expected --set for a variant in --steering "
                                f"({', '.join(texts)}), got '{name}'")
        if key in texts[name]:
            raise SteeringError(f"expected {key} once for '{name}', got it twice")
        texts[name][key] = raw
    variants = {name: (cls := variant_class(registry, name))(**cls.parse_params(params))
                for name, params in texts.items()}
    if deprecated:  # after the checks, so a bad input stays one line
        name, key, raw = deprecated[0]
        print(f"warning: --set VARIANT.KEY=VALUE is deprecated; use --steering "
              f"{name}:{key}={raw}", file=sys.stderr)
    return variants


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
    from lcs_sumo.policy.models.centroid_table import CentroidTable
    from lcs_sumo.policy.models.checkpoint import load_checkpoint
    from lcs_sumo.policy.training.data import load_expert_data, split_indices
    from lcs_sumo.policy.models.shipped import default_checkpoints
    from lcs_sumo.policy.training.openloop_metrics import openloop_metrics, predict_all
    from lcs_sumo.steering.registry import SteeringRegistry

    torch.set_num_threads(max(1, args.threads))
    ckpts = [Path(c) for c in args.ckpt] if args.ckpt else [
        ck for _, ck, _ in default_checkpoints(existing_only=True)]
    if not ckpts:
        raise InputFileError("expected --ckpt or trained models under models/default/, got none")
    registry = SteeringRegistry()
    variants = openloop_variants(args.steering, args.set, registry)
    out = check_out_folder(args.out or reports_dir() / "openloop")
    names = list(variants)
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
    out.mkdir(parents=True, exist_ok=True)
    (out / "openloop.json").write_text(json.dumps(repo_relative_paths(
        {"data": str(args.data), "data_sha256": data.sha256, "checkpoints": per_ckpt,
         "summary": summary, "definitions": "see lcs_sumo/policy/training/openloop_metrics.py"}), indent=1))
    expert = np.mean([per_ckpt[c][names[0]]["expert_collision_rate"] for c in per_ckpt])
    (out / "openloop.md").write_text(
        f"# Open-loop results\n\nHeld-out (validation-route) samples of {args.data}; mean ± std "
        f"over {len(per_ckpt)} checkpoint(s). L2 [m] of speed waypoints at 1, 2, 2.5 s "
        f"(horizon 2.5 s), path ADE [m] over 20 path points, collision rate = predicted ego "
        f"boxes over current-frame vehicle pixels (expert trajectories: {expert:.3f}).\n\n"
        f"{table_md}\n")
    print(f"wrote {out / 'openloop.json'} and {out / 'openloop.md'}", file=sys.stderr)
    return 0
