"""Stage I CLI: ``python -m lcs_sumo.train --data DIR [DIR ...] --out CKPT --seed S``.

Loads all shards of every data set (the expert's and DAgger rounds') into memory, splits
train/val by route (seeded), trains with command dropout and writes the best-validation
checkpoint (lcs_sumo.policy.models.checkpoint) plus CKPT.summary.json after every epoch, and the
state to resume from in CKPT.state.pt: ``--resume`` continues an interrupted run there.
"""

from __future__ import annotations

import argparse
import json
import sys
from dataclasses import replace
from pathlib import Path

from lcs_sumo.core.errors import InputFileError


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m lcs_sumo.train", description=__doc__.split("\n")[0])
    p.add_argument("--data", required=True, nargs="+",
                   help="dataset directories (manifest.json + shards), trained on together")
    p.add_argument("--out", required=True, help="checkpoint path to write (e.g. .../model.pt)")
    p.add_argument("--p-drop", type=float, default=0.3, help="command dropout probability")
    p.add_argument("--seed", type=int, default=0, help="training seed: initial weights, the "
                   "train/val route split, sample order and command dropout (default 0)")
    p.add_argument("--epochs", type=int, default=20, help="passes over the training samples "
                   "(default 20; --patience may stop earlier)")
    p.add_argument("--batch-size", type=int, default=64, help="samples per optimiser step "
                   "(default 64)")
    p.add_argument("--lr", type=float, default=1e-3, help="peak AdamW learning rate of the "
                   "linear warm-up then cosine decay schedule (default 1e-3)")
    p.add_argument("--weight-decay", type=float, default=1e-4, help="AdamW weight decay "
                   "(default 1e-4)")
    p.add_argument("--w-path", type=float, default=1.0, help="weight of the path waypoints' "
                   "smooth L1 loss (default 1)")
    p.add_argument("--w-speed", type=float, default=1.0, help="weight of the speed waypoints' "
                   "smooth L1 loss (default 1)")
    p.add_argument("--val-frac", type=float, default=0.1, help="share of routes held out")
    p.add_argument("--threads", type=int, default=2, help="torch CPU threads")
    p.add_argument("--max-steps", type=int, default=0, help="cap on optimiser steps (0 = none)")
    p.add_argument("--hidden", type=int, default=None,
                   help="latent width H (default 64 nav, 48 film)")
    p.add_argument("--arch", choices=("nav", "film"), default="nav",
                   help="nav: the navigation transformer (default); film: the FiLM CNN")
    p.add_argument("--patience", type=int, default=0,
                   help="stop after this many epochs without a better val loss (0 = never); "
                        "with --init, the starting checkpoint's val loss counts as the first, "
                        "and its weights are kept when no epoch beats it")
    p.add_argument("--min-delta", type=float, default=0.0,
                   help="an epoch is better only when it lowers the best val loss by at least "
                        "this share of it (e.g. 0.005 = 0.5%%)")
    p.add_argument("--trainable", default="", metavar="REGEX",
                   help="train only the parameters whose names match (the rest frozen), e.g. "
                        "'^(cmd_emb|dist_proj)\\.' for a navigation-token adapter on a frozen "
                        "backbone; default: all. --p-drop 1 trains an unconditional model "
                        "(best epoch by the null-command val loss)")
    p.add_argument("--oversample", type=int, default=2,
                   help="times per epoch a braking, starting or lane-change sample is seen "
                        "(1 = once)")
    p.add_argument("--init", metavar="CKPT", default=None,
                   help="fine-tune: start from this checkpoint's weights and model config, "
                        "with a fresh optimiser and learning-rate schedule over --epochs")
    p.add_argument("--resume", action="store_true",
                   help="continue from CKPT.state.pt (same data and settings)")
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

    from lcs_sumo.policy.models.checkpoint import (atomic_torch_save, safe_torch_load,
                                                   save_checkpoint)
    from lcs_sumo.policy.training.data import (combined_sha256, concat_data, load_expert_data,
                                      manifest_sha256)
    from lcs_sumo.policy.models.model import PolicyConfig
    from lcs_sumo.policy.models.nav_model import NavPolicyConfig
    from lcs_sumo.policy.training.train_loop import TrainConfig, train_policy

    if args.threads < 1:
        raise InputFileError(f"expected --threads >= 1, got {args.threads}")
    base = NavPolicyConfig() if args.arch == "nav" else PolicyConfig()
    heads = base.n_heads
    if args.hidden is not None and (args.hidden < 1 or args.hidden % heads):
        raise InputFileError(f"expected --hidden >= 1 and divisible by {heads}, got {args.hidden}")
    check_out_path(args.out, "--out")
    torch.set_num_threads(args.threads)
    init = None
    if args.init is not None:
        from lcs_sumo.policy.models.checkpoint import load_checkpoint

        start = load_checkpoint(args.init)  # a missing or foreign file: one-line CheckpointError
        if Path(args.init).resolve() == Path(args.out).resolve():
            raise InputFileError(f"expected --out to differ from --init, got '{args.out}' twice")
        init = (start.model.state_dict(), start.sha256)
    try:
        cfg = TrainConfig(epochs=args.epochs, batch_size=args.batch_size, lr=args.lr,
                          weight_decay=args.weight_decay, p_drop=args.p_drop,
                          w_path=args.w_path, w_speed=args.w_speed, val_frac=args.val_frac,
                          seed=args.seed, max_steps=args.max_steps, oversample=args.oversample,
                          patience=args.patience, min_delta=args.min_delta,
                          trainable=args.trainable)
        model_cfg = replace(base, hidden=args.hidden) if args.hidden else base
        if init is not None:
            model_cfg = start.config
    except ValueError as exc:
        raise InputFileError(str(exc)) from None
    state_path = Path(str(args.out) + ".state.pt")
    summary_path = Path(str(args.out) + ".summary.json")
    # checked on the manifests' hashes, before the samples are loaded (about 1 GB)
    if args.resume and _finished(args.out, summary_path, cfg,
                                 combined_sha256([manifest_sha256(d) for d in args.data]),
                                 None if init is None else init[1]):
        print(f"{args.out}: already trained with this config and data; left as it is",
              file=sys.stderr)
        return 0
    data = concat_data([load_expert_data(d, verify=not args.no_verify) for d in args.data])
    if isinstance(model_cfg, NavPolicyConfig):  # the model reads the input its data recorded
        model_cfg = replace(model_cfg, navigation=data.navigation)  # (concat_data: only one)
    print(f"loaded {len(data)} samples from {' + '.join(args.data)} "
          f"({data.bev_store.nbytes / 2**20:.0f} MiB bev{' bit-packed' if data.packed else ''})",
          file=sys.stderr)
    resume = None
    if args.resume and state_path.is_file():
        resume = safe_torch_load(state_path, "training state")
        print(f"resuming after epoch {len(resume.get('history', []))} from {state_path}",
              file=sys.stderr)
    data_dirs = [str(d) for d in args.data]

    def save_epoch(model, partial: dict, state: dict) -> None:  # keep the last finished epoch
        save_checkpoint(args.out, model, data.sha256, {**partial, "data_dir": data_dirs})
        atomic_torch_save(state, state_path)

    try:
        model, summary = train_policy(data, cfg, model_cfg, progress=not args.quiet,
                                      on_epoch=save_epoch, resume=resume, init=init)
    except ValueError as exc:
        raise InputFileError(str(exc)) from None
    summary["data_dir"] = data_dirs
    digest = save_checkpoint(args.out, model, data.sha256, summary)
    summary_path.write_text(json.dumps(
        {**summary, "checkpoint_sha256": digest, "data_sha256": data.sha256}, indent=1))
    last = summary["history"][-1] if summary["history"] else {}
    print(f"wrote {args.out} (sha256 {digest[:12]}); {summary['steps']} steps, "
          f"{summary['samples_per_s']:.0f} samples/s, best epoch {summary['best_epoch']}, "
          f"last train loss {last.get('train_loss', float('nan')):.4f}, "
          f"val loss {last.get('val_loss')}")
    if summary.get("kept_init"):
        print(f"no epoch beat the start checkpoint (val loss {summary['init_val_loss']:.4f}): "
              f"{args.out} has its weights", file=sys.stderr)
    return 0


def _finished(out: str, summary: Path, cfg, data_sha256: str,
              init_sha256: str | None = None) -> bool:
    """True when OUT is the finished result of this config on this data (its SUMMARY says
    complete and names OUT's own sha256): a rerun with --resume, as build.sh makes, must not
    rewrite it (a new summary would change the checkpoint's sha256 and orphan its results)."""

    from lcs_sumo.policy.models.checkpoint import checkpoint_hash

    if not (summary.is_file() and Path(out).is_file()):
        return False
    try:
        done = json.loads(summary.read_text())
    except (OSError, ValueError):
        return False
    return (isinstance(done, dict) and done.get("complete") is True
            and done.get("train_config") == json.loads(json.dumps(cfg.to_dict()))
            and done.get("data_sha256") == data_sha256
            and done.get("init_checkpoint_sha256") == init_sha256
            and done.get("checkpoint_sha256") == checkpoint_hash(out))
