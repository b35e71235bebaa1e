"""Stage I CLI: ``python -m lcs_sumo.train --data DIR --out CKPT --p-drop 0.3 --seed S``.

Loads all shards into memory, splits train/val by route (seeded), trains with command
dropout and writes a checkpoint (lcs_sumo.policy.checkpoint) plus CKPT.summary.json.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from lcs_sumo.cli import main_guard
from lcs_sumo.core.errors import InputFileError


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m lcs_sumo.train", description=__doc__.split("\n")[0])
    p.add_argument("--data", required=True, help="dataset directory (manifest.json + shards)")
    p.add_argument("--out", required=True, help="checkpoint path to write (e.g. .../model.pt)")
    p.add_argument("--p-drop", type=float, default=0.3, help="command dropout probability")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--epochs", type=int, default=20)
    p.add_argument("--batch-size", type=int, default=64)
    p.add_argument("--lr", type=float, default=1e-3)
    p.add_argument("--weight-decay", type=float, default=1e-4)
    p.add_argument("--w-path", type=float, default=1.0)
    p.add_argument("--w-speed", type=float, default=1.0)
    p.add_argument("--val-frac", type=float, default=0.1, help="share of routes held out")
    p.add_argument("--threads", type=int, default=2, help="torch CPU threads")
    p.add_argument("--max-steps", type=int, default=0, help="cap on optimiser steps (0 = none)")
    p.add_argument("--hidden", type=int, default=None, help="latent width H (default 48)")
    p.add_argument("--no-verify", action="store_true", help="skip shard sha256 checks")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    return p


def check_out_path(out: str, flag: str) -> None:
    """Fail before any work when a file cannot be written at ``out``."""
    p = Path(out)
    if p.is_dir():
        raise InputFileError(f"expected {flag} to be a file path, got the directory '{out}'")
    for parent in p.parents:
        if parent.exists():
            if not parent.is_dir():
                raise InputFileError(f"expected {flag} inside a directory, got '{out}' under "
                                     f"the file '{parent}'")
            break


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    import torch

    from lcs_sumo.policy.checkpoint import save_checkpoint
    from lcs_sumo.policy.data import load_expert_data
    from lcs_sumo.policy.model import PolicyConfig
    from lcs_sumo.policy.train_loop import TrainConfig, train_policy

    if args.threads < 1:
        raise InputFileError(f"expected --threads >= 1, got {args.threads}")
    heads = PolicyConfig().n_heads
    if args.hidden is not None and (args.hidden < 1 or args.hidden % heads):
        raise InputFileError(f"expected --hidden >= 1 and divisible by {heads}, got {args.hidden}")
    check_out_path(args.out, "--out")
    torch.set_num_threads(args.threads)
    try:
        cfg = TrainConfig(epochs=args.epochs, batch_size=args.batch_size, lr=args.lr,
                          weight_decay=args.weight_decay, p_drop=args.p_drop,
                          w_path=args.w_path, w_speed=args.w_speed, val_frac=args.val_frac,
                          seed=args.seed, max_steps=args.max_steps)
        model_cfg = PolicyConfig(hidden=args.hidden) if args.hidden else PolicyConfig()
    except ValueError as exc:
        raise InputFileError(str(exc)) from None
    data = load_expert_data(args.data, verify=not args.no_verify)
    print(f"loaded {len(data)} samples from {args.data} "
          f"({data.bev_store.nbytes / 2**20:.0f} MiB bev{' bit-packed' if data.packed else ''})",
          file=sys.stderr)
    def save_partial(model, partial: dict) -> None:  # keep the last finished epoch
        save_checkpoint(args.out, model, data.sha256, {**partial, "data_dir": str(args.data)})

    try:
        model, summary = train_policy(data, cfg, model_cfg, progress=not args.quiet,
                                      on_epoch=save_partial)
    except ValueError as exc:
        raise InputFileError(str(exc)) from None
    summary["data_dir"] = str(args.data)
    digest = save_checkpoint(args.out, model, data.sha256, summary)
    Path(str(args.out) + ".summary.json").write_text(json.dumps(
        {**summary, "checkpoint_sha256": digest, "data_sha256": data.sha256}, indent=1))
    last = summary["history"][-1] if summary["history"] else {}
    print(f"wrote {args.out} (sha256 {digest[:12]}); {summary['steps']} steps, "
          f"{summary['samples_per_s']:.0f} samples/s, train loss {last.get('train_loss', float('nan')):.4f}, "
          f"val loss {last.get('val_loss')}")
    return 0


if __name__ == "__main__":
    sys.exit(main_guard(main))
