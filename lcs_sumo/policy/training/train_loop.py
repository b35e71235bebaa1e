"""Stage I: train F = g . f with command dropout (paper Algorithm 1, lines 1-4).

Loss = w_path * smoothL1(path) + w_speed * smoothL1(speed waypoints); with probability p_drop
a sample's command is replaced by the null token 0 so one network learns f(I, c) and f(I, 0)
(the navigation model masks the distance with it: the whole navigation input is dropped).
Each epoch visits every training sample once plus ``oversample - 1`` extra times each sample
where the expert brakes or starts from standstill, or a lane change is commanded (the rare,
costly moments; :func:`rare_samples`). Training stops
after ``epochs`` or when the validation loss has not improved for ``patience`` epochs; the
returned model is the best-validation one. Deterministic by seed: weight init
(torch.manual_seed), data order (numpy Generator) and the dropout mask (torch Generator) all
derive from it; deterministic algorithms are requested. ``resume`` (the state ``on_epoch``
received) continues an interrupted run from its last finished epoch, with the same numbers.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass
from typing import Any

import numpy as np
import torch
import torch.nn.functional as F
from tqdm import tqdm

from lcs_sumo.core.commands import Command
from lcs_sumo.policy.training.data import ExpertData, split_indices, split_routes
from lcs_sumo.policy.models.model import DrivingPolicy
from lcs_sumo.policy.models.nav_model import NavPolicy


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
    oversample: int = 2  # visits of braking, starting and lane-change samples (1 = once)
    patience: int = 0  # epochs without a better val loss before stopping (0 = never)
    #: an epoch is better only when its val loss is below the best so far by this share of it
    min_delta: float = 0.0
    #: regular expression on parameter names: only the matching ones train, the rest stay
    #: frozen (e.g. "^(cmd_emb|dist_proj)\\." trains the navigation token alone, a small
    #: conditional adapter on a frozen backbone); "" trains everything
    trainable: str = ""

    def __post_init__(self) -> None:
        checks = [("epochs", self.epochs >= 1), ("batch_size", self.batch_size >= 1),
                  ("lr", self.lr > 0), ("p_drop", 0.0 <= self.p_drop <= 1.0),
                  ("w_path", self.w_path >= 0), ("w_speed", self.w_speed >= 0),
                  ("val_frac", 0.0 <= self.val_frac < 1.0), ("max_steps", self.max_steps >= 0),
                  ("oversample", self.oversample >= 1), ("patience", self.patience >= 0),
                  ("min_delta", 0.0 <= self.min_delta < 1.0)]
        for name, ok in checks:
            if not ok:
                raise ValueError(f"expected a valid {name}, got {getattr(self, name)!r}")

    def to_dict(self) -> dict:
        """The recorded config; ``min_delta`` only when set, so that runs from before it
        existed still resume and still count as finished."""
        d = asdict(self)
        for key, unset in (("min_delta", 0.0), ("trainable", "")):
            if d[key] == unset:
                del d[key]
        return d


def apply_command_dropout(command: torch.Tensor, p_drop: float,
                          generator: torch.Generator) -> torch.Tensor:
    """Replace each command by Command.NULL (0) with probability p_drop (new tensor)."""
    drop = torch.rand(command.shape, generator=generator) < p_drop
    return torch.where(drop, torch.full_like(command, int(Command.NULL)), command)


def policy_forward(model: torch.nn.Module, batch: dict[str, torch.Tensor],
                   command: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
    """F(I, c) on a data batch: the distance goes to a model whose navigation input has it."""
    if isinstance(model, NavPolicy):  # its navigation input always has the distance
        return model(batch["bev"], batch["speed"], command, batch["distance"])
    return model(batch["bev"], batch["speed"], command)


def rare_samples(data: ExpertData, idx: np.ndarray) -> np.ndarray:
    """The samples of ``idx`` where the expert brakes (plans under 75% of the distance that
    constant speed covers in 2.5 s, above 2 m/s) or starts (under 0.5 m/s, plans > 2 m), or
    that carry a lane-change command (given only inside the short change windows)."""
    speed = data.speed[idx]
    travel = np.hypot(*data.speed_wps[idx, -1].T)
    braking = (speed > 2.0) & (travel < 0.75 * speed * 2.5)
    starting = (speed < 0.5) & (travel > 2.0)
    lane_change = np.isin(data.command[idx], (int(Command.CHANGELANELEFT),
                                               int(Command.CHANGELANERIGHT)))
    return idx[braking | starting | lane_change]


def waypoint_loss(model: Any, batch: dict[str, torch.Tensor], command: torch.Tensor,
                  w_path: float, w_speed: float) -> tuple[torch.Tensor, float, float]:
    path, spd = policy_forward(model, batch, command)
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
def evaluate_loss(model: torch.nn.Module, data: ExpertData, idx: np.ndarray, cfg: TrainConfig,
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


def build_policy(model_cfg: Any, data: ExpertData) -> torch.nn.Module:
    """A fresh model for ``model_cfg``: the navigation model (NavPolicyConfig; its BEV
    channels default to the data's) or the FiLM model (PolicyConfig or None)."""
    from dataclasses import replace

    from lcs_sumo.policy.models.nav_model import NavPolicy, NavPolicyConfig

    if isinstance(model_cfg, NavPolicyConfig):
        if not model_cfg.bev_channels:
            if not data.bev_channels:
                raise ValueError("expected a data set that names its bev_channels for the "
                                 "navigation model, got none")
            model_cfg = replace(model_cfg, bev_channels=tuple(data.bev_channels))
        if tuple(model_cfg.bev_channels) != tuple(data.bev_channels):
            raise ValueError(f"expected data with the model's channels "
                             f"{list(model_cfg.bev_channels)}, got {list(data.bev_channels)}")
        if (model_cfg.in_channels, model_cfg.image_size, model_cfg.image_size) != data.bev_shape:
            raise ValueError(f"expected data of shape {data.bev_shape} to match the model's "
                             f"({model_cfg.in_channels}, {model_cfg.image_size}, "
                             f"{model_cfg.image_size})")
        return NavPolicy(model_cfg)
    if data.bev_shape != (8, 96, 96):
        raise ValueError(f"expected the 8x96x96 raster for the FiLM model, got {data.bev_shape}")
    return DrivingPolicy(model_cfg)


def train_policy(data: ExpertData, cfg: TrainConfig, model_cfg: Any = None,
                 progress: bool = True,
                 on_epoch: Callable[[torch.nn.Module, dict, dict], None] | None = None,
                 resume: dict | None = None,
                 init: tuple[dict, str] | None = None) -> tuple[torch.nn.Module, dict]:
    """Train on the training routes of ``data``; returns (best model in eval mode, summary).

    ``on_epoch(model, partial_summary, state)`` runs after every epoch with the state to
    resume from (the CLI saves both, so an interrupted run keeps its last finished epoch);
    ``resume`` is such a state. ``init`` = (state_dict, its checkpoint's sha256): fine-tuning,
    the weights start there (``model_cfg`` must be that checkpoint's) with a fresh optimiser
    and schedule; the summary records the sha256 as ``init_checkpoint_sha256``.
    """
    was_deterministic = torch.are_deterministic_algorithms_enabled()
    torch.use_deterministic_algorithms(True, warn_only=True)
    try:
        return _train(data, cfg, model_cfg, progress, on_epoch, resume, init)
    finally:
        torch.use_deterministic_algorithms(was_deterministic)


def _summary(model: torch.nn.Module, cfg: TrainConfig, data: ExpertData, history: list[dict],
             step: int, wall: float, n_seen: int, n_train: int, n_val: int,
             val_routes: list[str], complete: bool) -> dict:
    return {
        "train_config": cfg.to_dict(), "model_config": model.config.to_dict(),
        "epochs_run": len(history), "steps": step, "history": list(history),
        "wall_time_s": wall, "samples_per_s": n_seen / wall if wall > 0 else 0.0,
        "n_samples": len(data), "n_train": n_train, "n_val": n_val,
        "val_routes": val_routes, "n_parameters": model.num_parameters(),
        "torch_version": torch.__version__, "torch_threads": torch.get_num_threads(),
        "complete": complete, "best_epoch": min(
            (h for h in history if h.get("val_loss") is not None),
            key=lambda h: h["val_loss"], default={"epoch": len(history) - 1})["epoch"],
        "n_dagger": int(np.sum(data.source == "dagger")) if data.source is not None else 0,
    }


def trainable_parameters(model: torch.nn.Module, pattern: str) -> list[torch.nn.Parameter]:
    """The parameters whose names match ``pattern`` (all when empty); the others are frozen
    (requires_grad False). A pattern that matches nothing is an error, not a no-op run."""
    import re

    if not pattern:
        return list(model.parameters())
    rx = re.compile(pattern)
    chosen = []
    for name, p in model.named_parameters():
        p.requires_grad_(bool(rx.search(name)))
        if p.requires_grad:
            chosen.append(p)
    if not chosen:
        tops = dict.fromkeys(n.split(".")[0] for n, _ in model.named_parameters())
        raise ValueError(f"expected --trainable to match some parameter, got '{pattern}' "
                         f"(parameter names start with: {', '.join(tops)})")
    return chosen


def _train(data: ExpertData, cfg: TrainConfig, model_cfg: Any, progress: bool,
           on_epoch: Callable[[torch.nn.Module, dict, dict], None] | None,
           resume: dict | None, init: tuple[dict, str] | None) -> tuple[torch.nn.Module, dict]:
    torch.manual_seed(cfg.seed)
    val_routes = split_routes(data.route_id, cfg.val_frac, cfg.seed)
    train_idx, val_idx = split_indices(data, val_routes)
    if len(train_idx) == 0:
        raise ValueError(f"expected training samples after the route split, got 0 "
                         f"(val_frac={cfg.val_frac}, {len(set(data.route_id))} routes)")
    model = build_policy(model_cfg, data)
    init_sha = None if init is None else init[1]
    if init is not None:
        model.load_state_dict(init[0])
    opt = torch.optim.AdamW(trainable_parameters(model, cfg.trainable), lr=cfg.lr,
                            weight_decay=cfg.weight_decay)
    rare = rare_samples(data, train_idx)
    epoch_idx = np.concatenate([train_idx] + [rare] * (cfg.oversample - 1))
    steps_per_epoch = math.ceil(len(epoch_idx) / cfg.batch_size)
    total = steps_per_epoch * cfg.epochs
    if cfg.max_steps:
        total = min(total, cfg.max_steps)
    sched = torch.optim.lr_scheduler.LambdaLR(
        opt, _lr_lambda(total, max(1, int(cfg.warmup_frac * total))))
    order_rng = np.random.default_rng(cfg.seed)
    drop_gen = torch.Generator().manual_seed(cfg.seed + 7919)
    history: list[dict] = []
    step, wall0, n_seen = 0, 0.0, 0
    best: tuple[float, dict] | None = None
    if resume is not None:
        if (resume.get("train_config") != cfg.to_dict() or resume.get("data_sha256") != data.sha256
                or resume.get("init_checkpoint_sha256") != init_sha):
            raise ValueError("expected the same training config and data to resume, got "
                             "another (train to a new --out)")
        model.load_state_dict(resume["model"])
        opt.load_state_dict(resume["optimizer"])
        sched.load_state_dict(resume["scheduler"])
        order_rng.bit_generator.state = resume["order_rng"]
        drop_gen.set_state(resume["drop_gen"])
        history, step = list(resume["history"]), int(resume["step"])
        wall0, n_seen = float(resume["wall_s"]), int(resume["n_seen"])
        if resume.get("best_state") is not None:
            best = (float(resume["best_val"]), resume["best_state"])
    # a fine-tuning with early stopping competes with where it started: patience counts
    # against the start checkpoint, and an epoch must beat it to replace it (without
    # patience a fine-tuning returns its own best epoch, as the shipped model's stages did)
    start_val = None
    if init is not None and cfg.patience > 0:
        start_val = (resume.get("init_val_loss") if resume is not None
                     else evaluate_loss(model, data, val_idx, cfg))
        if resume is None and start_val is not None:
            best = (start_val, {k: v.detach().clone() for k, v in model.state_dict().items()})
    t0 = time.perf_counter() - wall0
    bar = tqdm(total=total, initial=step, disable=not progress, desc="train", unit="step",
               dynamic_ncols=True)
    for epoch in range(len(history), cfg.epochs):
        if _stalled(history, cfg.patience, cfg.min_delta, start_val) or step >= total:
            break
        model.train()
        perm = epoch_idx[order_rng.permutation(len(epoch_idx))]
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
        if cfg.p_drop == 1.0:  # an unconditional model: the null-command loss is its own
            val = val_null
        history.append({"epoch": epoch, "train_loss": float(sums[0] / n_ep),
                        "train_path_loss": float(sums[1] / n_ep),
                        "train_speed_loss": float(sums[2] / n_ep),
                        "val_loss": val, "val_loss_null_command": val_null, "steps": step})
        if val is not None and (best is None or val < best[0]):
            best = (val, {k: v.detach().clone() for k, v in model.state_dict().items()})
        if on_epoch is not None:
            state = {"train_config": cfg.to_dict(), "data_sha256": data.sha256,
                     "init_checkpoint_sha256": init_sha,
                     "model": model.state_dict(), "optimizer": opt.state_dict(),
                     "scheduler": sched.state_dict(), "order_rng": order_rng.bit_generator.state,
                     "drop_gen": drop_gen.get_state(), "history": history, "step": step,
                     "wall_s": time.perf_counter() - t0, "n_seen": n_seen,
                     "best_val": None if best is None else best[0],
                     "best_state": None if best is None else best[1],
                     "init_val_loss": start_val}
            partial = _summary(model, cfg, data, history, step, time.perf_counter() - t0,
                               n_seen, len(train_idx), len(val_idx), val_routes, False)
            on_epoch(_best_model(model, best), _with_init(partial, init_sha, start_val), state)
            model.train()
        if progress:
            val_txt = "n/a" if val is None else f"{val:.4f}"
            null_txt = "n/a" if val_null is None else f"{val_null:.4f}"
            bar.write(f"epoch {epoch}: train {sums[0] / n_ep:.4f}  val {val_txt}  "
                      f"val(null command) {null_txt}")
    bar.close()
    wall = time.perf_counter() - t0
    model = _best_model(model, best)
    model.eval()
    summary = _summary(model, cfg, data, history, step, wall, n_seen, len(train_idx),
                       len(val_idx), val_routes, True)
    summary["n_oversampled"] = int(len(rare))
    return model, _with_init(summary, init_sha, start_val)


def _with_init(summary: dict, init_sha: str | None, init_val: float | None = None) -> dict:
    """The summary, naming the checkpoint a fine-tuning started from and, when it stops on
    patience, that checkpoint's val loss and whether no epoch beat it (``kept_init``: the
    weights returned are the start's); all absent for a run from scratch, which keeps the
    summary it always had."""
    if init_sha is None:
        return summary
    if init_val is None:
        return {**summary, "init_checkpoint_sha256": init_sha}
    kept = all(h["val_loss"] >= init_val for h in summary["history"]
               if h.get("val_loss") is not None)
    return {**summary, "init_checkpoint_sha256": init_sha, "init_val_loss": init_val,
            "kept_init": kept}


def _stalled(history: list[dict], patience: int, min_delta: float = 0.0,
             start_val: float | None = None) -> bool:
    """True when the last ``patience`` epochs brought no validation loss below the best
    before them (``start_val``, a fine-tuning's starting checkpoint, included) by at least
    ``min_delta`` of it."""
    vals = ([] if start_val is None else [start_val]) + [
        h["val_loss"] for h in history if h.get("val_loss") is not None]
    if patience <= 0 or len(vals) <= patience:
        return False
    return min(vals[-patience:]) >= min(vals[:-patience]) * (1.0 - min_delta)


def _best_model(model: torch.nn.Module, best: tuple[float, dict] | None) -> torch.nn.Module:
    """A copy of ``model`` with the best-validation weights (``model`` itself when none)."""
    if best is None:
        return model
    import copy

    out = copy.deepcopy(model)
    out.load_state_dict(best[1])
    return out.eval()
