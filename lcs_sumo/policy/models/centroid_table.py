"""Stage II: command centroids and the shift table delta_c = mu_c - mu_g (paper Alg. 1, 5-12).

One offline pass over the training samples with their recorded commands:
mu_c = mean of f(I_i, c_i) over samples with c_i = c; mu_g = mean over all samples;
delta_c = mu_c - mu_g. Rows are indexed by Command id; delta[NULL] = 0, and a command
with no samples gets delta 0 and a warning. The table records the sha256 of its checkpoint
and refuses to load for another one.

A second shift table, ``delta_decision``, is taken over decision-window samples only
(:func:`decision_mask`: a junction command within DECISION_WINDOW_M of its decision point,
any lane-change command, every lane-follow sample): the paper's centroids average over all
samples, most of them far from where the command acts, so their shift is diluted by
straight driving; ``lcs:centroids=decision`` steers with the other one.

A third, ``delta_speed``, is matched on speed: turn commands occur at low speed in the data
(many routes start at a stop line), so the paper's delta_c also carries "slow down". Here each
command's centroid is the mean over SPEED_BINS of its per-bin mean latent, weighted by the
global share of samples in each bin (the command's samples reweighted to the global speed
distribution; bins it has no sample in are left out and the weights renormalised), minus the
global mean: the manoeuvre without the speed signal (``lcs:centroids=speed``).
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch

from lcs_sumo.core.commands import Command, NUM_COMMAND_TOKENS
from lcs_sumo.core.errors import CheckpointError
from lcs_sumo.policy.models.checkpoint import atomic_torch_save, safe_torch_load
from lcs_sumo.policy.navigation import Navigation

FORMAT = "lcs_sumo.centroids"
#: A junction command's samples count as its decision window within this distance [m] of
#: the decision point (the announcement starts at 40 m).
DECISION_WINDOW_M = 20.0
#: Which centroids a shift reads: every training sample (the paper) or decision windows only.
CENTROID_SETS = ("all", "decision", "speed")
#: Speed bin edges [m/s] of the speed-matched centroids.
SPEED_BINS = (1.0, 3.0, 5.0, 7.0, 9.0, 11.0, 14.0)


def decision_mask(command: np.ndarray, distance: np.ndarray,
                  window_m: float = DECISION_WINDOW_M) -> np.ndarray:
    """bool [N]: the samples where the command is being acted on (module docstring)."""
    command = np.asarray(command)
    junction = np.isin(command, [int(Command.LEFT), int(Command.RIGHT), int(Command.STRAIGHT)])
    near = np.asarray(distance, dtype=float) <= window_m
    other = np.isin(command, [int(Command.LANEFOLLOW), int(Command.CHANGELANELEFT),
                              int(Command.CHANGELANERIGHT)])
    return (junction & near) | other


@dataclass(frozen=True)
class CentroidTable:
    """delta [7, 30, H], mu [7, 30, H], mu_g [30, H] (float32), counts per command id."""

    delta: torch.Tensor
    mu: torch.Tensor
    mu_g: torch.Tensor
    counts: tuple[int, ...]
    ckpt_sha256: str
    meta: dict | None = None
    #: The decision-window shift table (module docstring); None in tables made before it.
    delta_decision: torch.Tensor | None = None
    #: The speed-matched shift table (module docstring); None in tables made before it.
    delta_speed: torch.Tensor | None = None

    @property
    def latent_shape(self) -> tuple[int, int]:
        return tuple(self.delta.shape[1:])  # type: ignore[return-value]

    def delta_for(self, command: torch.Tensor, centroids: str = "all") -> torch.Tensor:
        """Shift vectors for a batch of command ids: [B] long -> [B, 30, H], from every
        training sample's centroids (``all``) or the decision windows' (``decision``)."""
        return self.shifts(centroids).index_select(0, command.long().reshape(-1))

    def shifts(self, centroids: str = "all") -> torch.Tensor:
        """The whole shift table [7, 30, H] of one centroid set."""
        if centroids == "all":
            return self.delta
        if centroids not in CENTROID_SETS:
            raise CheckpointError(f"expected centroids in {CENTROID_SETS}, got {centroids!r}")
        table = self.delta_decision if centroids == "decision" else self.delta_speed
        if table is None:
            what = "decision-window" if centroids == "decision" else "speed-matched"
            raise CheckpointError(f"expected a centroid table with {what} centroids "
                                  "(recompute it with python -m lcs_sumo.centroids), got one "
                                  "without")
        return table

    def save(self, path: str | Path) -> None:
        atomic_torch_save({
            "format": FORMAT, "format_version": 1,
            "delta": self.delta.contiguous(), "mu": self.mu.contiguous(),
            "mu_g": self.mu_g.contiguous(), "counts": list(self.counts),
            "commands": [c.name for c in Command], "latent_shape": list(self.latent_shape),
            "ckpt_sha256": self.ckpt_sha256, "meta": dict(self.meta or {}),
            **({} if self.delta_decision is None
               else {"delta_decision": self.delta_decision.contiguous()}),
            **({} if self.delta_speed is None
               else {"delta_speed": self.delta_speed.contiguous()}),
        }, path)

    @classmethod
    def load(cls, path: str | Path, expected_ckpt_hash: str | None = None) -> "CentroidTable":
        """Read with weights_only=True; refuse a table computed for another checkpoint."""
        obj = safe_torch_load(path, "centroid table")
        if obj.get("format") != FORMAT:
            raise CheckpointError(f"{path}: expected a '{FORMAT}' table, got format "
                                  f"{obj.get('format')!r}")
        try:
            table = cls(delta=obj["delta"].float(), mu=obj["mu"].float(), mu_g=obj["mu_g"].float(),
                        counts=tuple(int(c) for c in obj["counts"]),
                        ckpt_sha256=str(obj["ckpt_sha256"]), meta=dict(obj.get("meta") or {}),
                        delta_decision=(None if obj.get("delta_decision") is None
                                        else obj["delta_decision"].float()),
                        delta_speed=(None if obj.get("delta_speed") is None
                                     else obj["delta_speed"].float()))
        except (KeyError, AttributeError, TypeError, ValueError) as exc:
            raise CheckpointError(f"{path}: malformed centroid table ({exc})") from None
        if table.delta.ndim != 3 or table.delta.shape[0] != NUM_COMMAND_TOKENS:
            raise CheckpointError(f"{path}: expected delta [{NUM_COMMAND_TOKENS}, 30, H], got "
                                  f"{list(table.delta.shape)}")
        for name in ("delta_decision", "delta_speed"):
            other = getattr(table, name)
            if other is not None and other.shape != table.delta.shape:
                raise CheckpointError(f"{path}: expected {name} of delta's shape "
                                      f"{list(table.delta.shape)}, got {list(other.shape)}")
        if expected_ckpt_hash is not None and table.ckpt_sha256 != expected_ckpt_hash:
            raise CheckpointError(f"centroid table {path} was computed for checkpoint "
                                  f"{table.ckpt_sha256}, not {expected_ckpt_hash}")
        return table

    def check_model(self, model: torch.nn.Module) -> None:
        shape = tuple(model.latent_shape)
        if shape != self.latent_shape:
            raise CheckpointError(f"expected a model with latent shape {self.latent_shape} for "
                                  f"this centroid table, got {shape}")


@torch.inference_mode()
def compute_centroids(model: torch.nn.Module, data, idx: np.ndarray, ckpt_sha256: str,
                      batch_size: int = 256, progress: bool = False) -> CentroidTable:
    """One pass of f(I_i, c_i) over ``data`` rows ``idx`` (the training split)."""
    from tqdm import tqdm

    if isinstance(model, torch.nn.Module):
        model.eval()
    from lcs_sumo.policy.models.shipped import as_policy

    policy = as_policy(model)
    idx = np.asarray(idx)
    if len(idx) == 0:
        raise CheckpointError("expected training samples to compute centroids from, got none")
    sums: torch.Tensor | None = None
    dsums: torch.Tensor | None = None
    counts = torch.zeros(NUM_COMMAND_TOKENS, dtype=torch.float64)
    dcounts = torch.zeros(NUM_COMMAND_TOKENS, dtype=torch.float64)
    window = torch.from_numpy(decision_mask(data.command[idx], data.distances[idx]))
    bins = torch.from_numpy(np.digitize(data.speed[idx], SPEED_BINS)).long()
    n_bins = len(SPEED_BINS) + 1
    bsums: torch.Tensor | None = None
    bcounts = torch.zeros((NUM_COMMAND_TOKENS, n_bins), dtype=torch.float64)
    for start in tqdm(range(0, len(idx), batch_size), disable=not progress, desc="centroids"):
        b = data.batch(idx[start:start + batch_size])
        cmd = b["command"].long()
        if int(cmd.min()) < 0 or int(cmd.max()) >= NUM_COMMAND_TOKENS:
            raise CheckpointError(f"expected command ids 0..{NUM_COMMAND_TOKENS - 1}, got "
                                  f"{int(cmd.min())}..{int(cmd.max())}")
        z = policy.encode(b["bev"], b["speed"], Navigation(cmd, b["distance"])).double()
        if sums is None:
            sums = torch.zeros((NUM_COMMAND_TOKENS, *z.shape[1:]), dtype=torch.float64)
            dsums = torch.zeros_like(sums)
            bsums = torch.zeros((NUM_COMMAND_TOKENS * n_bins, *z.shape[1:]), dtype=torch.float64)
        sums.index_add_(0, cmd, z)
        cell = cmd * n_bins + bins[start:start + batch_size]
        bsums.index_add_(0, cell, z)
        bcounts.view(-1).index_add_(0, cell, torch.ones(len(cell), dtype=torch.float64))
        counts += torch.bincount(cmd, minlength=NUM_COMMAND_TOKENS).double()
        keep = window[start:start + batch_size]
        dsums.index_add_(0, cmd[keep], z[keep])
        dcounts += torch.bincount(cmd[keep], minlength=NUM_COMMAND_TOKENS).double()
    assert sums is not None and dsums is not None
    mu, mu_g, delta, missing = _shift_table(sums, counts)
    if missing:
        warnings.warn(f"no training samples for command(s) {', '.join(missing)}; "
                      f"their shift delta is 0", stacklevel=2)
    delta_decision = None
    if dcounts[1:].sum() > 0:  # else no decision-window sample at all: no second table
        delta_decision = _shift_table(dsums, dcounts)[2].float()
    delta_speed = speed_matched_shifts(bsums.view(NUM_COMMAND_TOKENS, n_bins, *z.shape[1:]),
                                       bcounts, mu_g)
    return CentroidTable(delta=delta.float(), mu=mu.float(), mu_g=mu_g.float(),
                         counts=tuple(int(c) for c in counts), ckpt_sha256=ckpt_sha256,
                         meta={"n_samples": int(len(idx)), "missing_commands": missing,
                               "decision_counts": [int(c) for c in dcounts],
                               "decision_window_m": DECISION_WINDOW_M},
                         delta_decision=delta_decision, delta_speed=delta_speed.float())


def speed_matched_shifts(bin_sums: torch.Tensor, bin_counts: torch.Tensor,
                         mu_g: torch.Tensor) -> torch.Tensor:
    """delta_speed [7, 30, H] from per-(command, speed bin) latent sums [7, B, 30, H] and
    counts [7, B]: each command's per-bin means weighted by the global bin shares (over the
    bins it has samples in, renormalised), minus ``mu_g``; 0 for NULL and absent commands."""
    real = bin_counts.clone()
    real[int(Command.NULL)] = 0
    share = real.sum(0) / real.sum().clamp(min=1)  # global speed distribution [B]
    means = bin_sums / bin_counts.clamp(min=1)[:, :, None, None]
    w = share[None, :] * (bin_counts > 0)  # [7, B]
    w = w / w.sum(1, keepdim=True).clamp(min=1e-12)
    out = (means * w[:, :, None, None]).sum(1) - mu_g
    out[int(Command.NULL)] = 0
    out[real.sum(1) == 0] = 0
    return out


def _shift_table(sums: torch.Tensor, counts: torch.Tensor
                 ) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor, list[str]]:
    """(mu, mu_g, delta, commands without samples) from per-command latent sums."""
    real = counts.clone()
    real[int(Command.NULL)] = 0  # null-command samples (if any) are not a command cluster
    if real.sum() == 0:
        raise CheckpointError("expected samples with real commands, got only null commands")
    mu = sums / counts.clamp(min=1)[:, None, None]
    mu_g = (sums * (real > 0)[:, None, None]).sum(0) / real.sum()
    delta = mu - mu_g
    delta[int(Command.NULL)] = 0
    missing = [Command(i).name for i in range(1, NUM_COMMAND_TOKENS) if real[i] == 0]
    for i in range(1, NUM_COMMAND_TOKENS):
        if real[i] == 0:
            delta[i] = 0
            mu[i] = mu_g
    return mu, mu_g, delta, missing
