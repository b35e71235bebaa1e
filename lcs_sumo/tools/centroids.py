"""Stage II CLI: ``python -m lcs_sumo.centroids --ckpt CKPT --data DIR --out TABLE``.

Uses the training split recorded in the checkpoint (its validation routes are excluded), so
the table is computed from training samples only, as in the paper.
"""

from __future__ import annotations

import argparse
import sys
import warnings

from lcs_sumo.core.errors import LcsError


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m lcs_sumo.centroids",
                                description=__doc__.split("\n")[0])
    p.add_argument("--ckpt", required=True, help="checkpoint from python -m lcs_sumo.train")
    p.add_argument("--data", required=True, help="the dataset directory it was trained on")
    p.add_argument("--out", required=True, help="table path to write (e.g. .../centroids.pt)")
    p.add_argument("--batch-size", type=int, default=256, help="samples per model pass "
                   "(default 256)")
    p.add_argument("--threads", type=int, default=2, help="torch CPU threads (default 2)")
    p.add_argument("--no-verify", action="store_true", help="skip shard sha256 checks")
    p.add_argument("--add-speed-set", action="store_true",
                   help="keep the table already at --out and only add (or replace) its "
                        "speed-matched centroids, computed from --data")
    return p


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    for flag, value in (("--batch-size", args.batch_size), ("--threads", args.threads)):
        if value < 1:
            raise LcsError(f"expected {flag} >= 1, got {value}")
    from lcs_sumo.tools.train import check_out_path

    check_out_path(args.out, "--out")
    import torch

    from lcs_sumo.core.commands import Command
    from lcs_sumo.policy.models.centroid_table import compute_centroids
    from lcs_sumo.policy.models.checkpoint import load_checkpoint
    from lcs_sumo.policy.training.data import load_expert_data, split_indices

    torch.set_num_threads(max(1, args.threads))
    ck = load_checkpoint(args.ckpt)
    if ck.summary.get("complete") is False:
        print(f"warning: {args.ckpt} is a partial checkpoint (training stopped after epoch "
              f"{ck.summary.get('epochs_run')})", file=sys.stderr)
    data = load_expert_data(args.data, verify=not args.no_verify)
    if ck.data_sha256 and ck.data_sha256 != data.sha256:
        print(f"warning: {args.data} is not the dataset {args.ckpt} was trained on "
              f"(manifest sha256 {data.sha256[:12]} vs {ck.data_sha256[:12]})", file=sys.stderr)
    train_idx, _ = split_indices(data, list(ck.summary.get("val_routes", [])))
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        table = compute_centroids(ck.model, data, train_idx, ck.sha256,
                                  batch_size=args.batch_size, progress=True)
    for w in caught:
        print(f"warning: {w.message}", file=sys.stderr)
    table.meta.update({"data_sha256": data.sha256, "checkpoint": str(args.ckpt)})
    if args.add_speed_set:
        import dataclasses

        from lcs_sumo.policy.models.centroid_table import CentroidTable

        old = CentroidTable.load(args.out, expected_ckpt_hash=ck.sha256)
        meta = dict(old.meta or {}, speed_data_sha256=data.sha256,
                    speed_n_samples=int(len(train_idx)))
        table = dataclasses.replace(old, delta_speed=table.delta_speed, meta=meta)
    table.save(args.out)
    counts = ", ".join(f"{Command(i).name}={n}" for i, n in enumerate(table.counts) if i)
    norms = ", ".join(f"{Command(i).name}={float(table.delta[i].norm()):.3f}"
                      for i in range(1, len(table.counts)))
    print(f"wrote {args.out} for checkpoint {ck.sha256[:12]}: {len(train_idx)} training samples "
          f"({counts}); |delta|: {norms}")
    return 0
