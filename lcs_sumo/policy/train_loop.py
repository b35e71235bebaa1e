"""Stage I: train F = g . f with command dropout (paper Algorithm 1, lines 1-4).

Loss = w_path * smoothL1(path) + w_speed * smoothL1(speed waypoints); with probability p_drop
a sample's command is replaced by the null token 0 so one network learns f(I, c) and f(I, 0).
Deterministic by seed: weight init (torch.manual_seed), data order (numpy Generator) and the
dropout mask (torch Generator) all derive from it; deterministic algorithms are requested.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass

import numpy as np
import torch
import torch.nn.functional as F
from tqdm import tqdm

from lcs_sumo.core.commands import Command
from lcs_sumo.policy.data import ExpertData, split_indices, split_routes
from lcs_sumo.policy.model import DrivingPolicy, PolicyConfig


@dataclass(frozen=True)
class TrainConfig:
    epochs: int = 20
    batch_size: int = 64
    lr: float = 1e-3
    weight_decay: float = 1e-4
    p_drop: float = 0.3
    w_path: float = 1.0
    w_speed: float = 1.0
    val_frac: float = 0.1
    seed: int = 0
    warmup_frac: float = 0.03
    grad_clip: float = 1.0
    max_steps: int = 0  # 0 = no cap (tests use a cap)

    def __post_init__(self) -> None:
        checks = [("epochs", self.epochs >= 1), ("batch_size", self.batch_size >= 1),
                  ("lr", self.lr > 0), ("p_drop", 0.0 <= self.p_drop <= 1.0),
                  ("w_path", self.w_path >= 0), ("w_speed", self.w_speed >= 0),
                  ("val_frac", 0.0 <= self.val_frac < 1.0), ("max_steps", self.max_steps >= 0)]
        for name, ok in checks:
            if not ok:
                raise ValueError(f"expected a valid {name}, got {getattr(self, name)!r}")


def apply_command_dropout(command: torch.Tensor, p_drop: float,
                          generator: torch.Generator) -> torch.Tensor:
    """Replace each command by Command.NULL (0) with probability p_drop (new tensor)."""
    drop = torch.rand(command.shape, generator=generator) < p_drop
    return torch.where(drop, torch.full_like(command, int(Command.NULL)), command)


def waypoint_loss(model: DrivingPolicy, batch: dict[str, torch.Tensor], command: torch.Tensor,
                  w_path: float, w_speed: float) -> tuple[torch.Tensor, float, float]:
    path, spd = model(batch["bev"], batch["speed"], command)
    lp = F.smooth_l1_loss(path, batch["path"])
    ls = F.smooth_l1_loss(spd, batch["speed_wps"])
    return w_path * lp + w_speed * ls, float(lp.detach()), float(ls.detach())


def _lr_lambda(total: int, warmup: int):
    def f(step: int) -> float:
        if step < warmup:
            return (step + 1) / warmup
        t = (step - warmup) / max(1, total - warmup)
        return 0.5 * (1.0 + math.cos(math.pi * min(1.0, t)))
    return f


@torch.no_grad()
def evaluate_loss(model: DrivingPolicy, data: ExpertData, idx: np.ndarray, cfg: TrainConfig,
                  batch_size: int = 256, null_command: bool = False) -> float | None:
    """Mean weighted loss with the recorded commands (or all null with ``null_command``);
    None when idx is empty."""
    if len(idx) == 0:
        return None
    model.eval()
    total, n = 0.0, 0
    for start in range(0, len(idx), batch_size):
        b = data.batch(idx[start:start + batch_size])
        cmd = torch.zeros_like(b["command"]) if null_command else b["command"]
        loss, _, _ = waypoint_loss(model, b, cmd, cfg.w_path, cfg.w_speed)
        total += float(loss) * len(b["speed"])
        n += len(b["speed"])
    return total / n


def train_policy(data: ExpertData, cfg: TrainConfig, model_cfg: PolicyConfig | None = None,
                 progress: bool = True,
                 on_epoch: Callable[[DrivingPolicy, dict], None] | None = None,
                 ) -> tuple[DrivingPolicy, dict]:
    """Train on the training routes of ``data``; returns (model in eval mode, summary dict).

    ``on_epoch(model, partial_summary)`` runs after every epoch (the CLI saves a checkpoint
    there, so an interrupted run keeps its last finished epoch).
    """
    was_deterministic = torch.are_deterministic_algorithms_enabled()
    torch.use_deterministic_algorithms(True, warn_only=True)
    try:
        return _train(data, cfg, model_cfg, progress, on_epoch)
    finally:
        torch.use_deterministic_algorithms(was_deterministic)


def _summary(model: DrivingPolicy, cfg: TrainConfig, data: ExpertData, history: list[dict],
             step: int, wall: float, n_seen: int, n_train: int, n_val: int,
             val_routes: list[str], complete: bool) -> dict:
    return {
        "train_config": asdict(cfg), "model_config": model.config.to_dict(),
        "epochs_run": len(history), "steps": step, "history": list(history),
        "wall_time_s": wall, "samples_per_s": n_seen / wall if wall > 0 else 0.0,
        "n_samples": len(data), "n_train": n_train, "n_val": n_val,
        "val_routes": val_routes, "n_parameters": model.num_parameters(),
        "torch_version": torch.__version__, "torch_threads": torch.get_num_threads(),
        "complete": complete,
    }


def _train(data: ExpertData, cfg: TrainConfig, model_cfg: PolicyConfig | None, progress: bool,
           on_epoch: Callable[[DrivingPolicy, dict], None] | None) -> tuple[DrivingPolicy, dict]:
    torch.manual_seed(cfg.seed)
    val_routes = split_routes(data.route_id, cfg.val_frac, cfg.seed)
    train_idx, val_idx = split_indices(data, val_routes)
    if len(train_idx) == 0:
        raise ValueError(f"expected training samples after the route split, got 0 "
                         f"(val_frac={cfg.val_frac}, {len(set(data.route_id))} routes)")
    model = DrivingPolicy(model_cfg)
    opt = torch.optim.AdamW(model.parameters(), lr=cfg.lr, weight_decay=cfg.weight_decay)
    steps_per_epoch = math.ceil(len(train_idx) / cfg.batch_size)
    total = steps_per_epoch * cfg.epochs
    if cfg.max_steps:
        total = min(total, cfg.max_steps)
    sched = torch.optim.lr_scheduler.LambdaLR(
        opt, _lr_lambda(total, max(1, int(cfg.warmup_frac * total))))
    order_rng = np.random.default_rng(cfg.seed)
    drop_gen = torch.Generator().manual_seed(cfg.seed + 7919)
    history: list[dict] = []
    step, t0, n_seen = 0, time.perf_counter(), 0
    bar = tqdm(total=total, disable=not progress, desc="train", unit="step", dynamic_ncols=True)
    for epoch in range(cfg.epochs):
        model.train()
        perm = train_idx[order_rng.permutation(len(train_idx))]
        sums, n_ep = np.zeros(3), 0
        for start in range(0, len(perm), cfg.batch_size):
            if step >= total:
                break
            b = data.batch(np.sort(perm[start:start + cfg.batch_size]))
            cmd = apply_command_dropout(b["command"], cfg.p_drop, drop_gen)
            loss, lp, ls = waypoint_loss(model, b, cmd, cfg.w_path, cfg.w_speed)
            opt.zero_grad(set_to_none=True)
            loss.backward()
            if cfg.grad_clip > 0:
                torch.nn.utils.clip_grad_norm_(model.parameters(), cfg.grad_clip)
            opt.step()
            sched.step()
            k = len(b["speed"])
            sums += np.array([float(loss.detach()), lp, ls]) * k
            n_ep += k
            n_seen += k
            step += 1
            bar.update(1)
            bar.set_postfix(loss=f"{float(loss.detach()):.3f}", epoch=epoch)
        if n_ep == 0:
            break
        val = evaluate_loss(model, data, val_idx, cfg)
        val_null = evaluate_loss(model, data, val_idx, cfg, null_command=True)
        history.append({"epoch": epoch, "train_loss": float(sums[0] / n_ep),
                        "train_path_loss": float(sums[1] / n_ep),
                        "train_speed_loss": float(sums[2] / n_ep),
                        "val_loss": val, "val_loss_null_command": val_null, "steps": step})
        if on_epoch is not None:
            on_epoch(model, _summary(model, cfg, data, history, step, time.perf_counter() - t0,
                                     n_seen, len(train_idx), len(val_idx), val_routes, False))
            model.train()
        if progress:
            val_txt = "n/a" if val is None else f"{val:.4f}"
            null_txt = "n/a" if val_null is None else f"{val_null:.4f}"
            bar.write(f"epoch {epoch}: train {sums[0] / n_ep:.4f}  val {val_txt}  "
                      f"val(null command) {null_txt}")
    bar.close()
    wall = time.perf_counter() - t0
    model.eval()
    summary = _summary(model, cfg, data, history, step, wall, n_seen, len(train_idx),
                       len(val_idx), val_routes, True)
    return model, summary
