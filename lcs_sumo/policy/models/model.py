"""The command-conditioned driving policy F = g . f (paper Sec. III).

``encode`` is f: (BEV raster, ego speed [m/s], command) -> latent z [B, 30, H], the final
hidden state of 20 path query tokens and 10 speed query tokens (SimLingo's action queries).
``decode`` is g: z -> (path [B, 20, 2], speed waypoints [B, 10, 2]) in the ego frame [m].
Steering variants (lcs_sumo.steering) only ever call these two methods.

Design for a ~1 ms CPU decision at batch 1 (one thread): a 4-stage strided CNN (96 -> 6 px),
FiLM-conditioned on the command at every stage so f(I, c) depends on c strongly, then one
cross-attention from the 30 query tokens (learned + command + speed embeddings) to the 36
feature tokens, and a per-token MLP. The heads predict per-step offsets that are summed
(cumulative), which keeps the waypoint sequences smooth.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, fields
from typing import Any

import torch
import torch.nn.functional as F
from torch import nn

from lcs_sumo.core.commands import NUM_COMMAND_TOKENS
from lcs_sumo.core.errors import CheckpointError

N_PATH_TOKENS = 20
N_SPEED_TOKENS = 10
N_TOKENS = N_PATH_TOKENS + N_SPEED_TOKENS
SPEED_SCALE_MPS = 10.0  # input speed is divided by this before embedding
SPEED_DT_S = 0.25  # speed waypoints are 0.25 s apart


@dataclass(frozen=True)
class PolicyConfig:
    """Plain JSON-able hyper-parameters (saved in every checkpoint)."""

    in_channels: int = 8
    image_size: int = 96
    channels: tuple[int, ...] = (16, 32, 48, 64)
    hidden: int = 48  # H, latent width per token
    n_heads: int = 4
    n_commands: int = NUM_COMMAND_TOKENS  # 6 commands + null (index 0)

    def to_dict(self) -> dict:
        d = asdict(self)
        d["channels"] = list(self.channels)
        return d

    @classmethod
    def from_dict(cls, d: dict) -> "PolicyConfig":
        return config_from_dict(cls, d, ("channels",))


def config_from_dict(cls: type, d: dict, tuple_keys: tuple[str, ...]) -> Any:
    """A model config dataclass from its JSON dict: unknown keys are a CheckpointError, the
    ``tuple_keys`` (JSON lists) become tuples."""
    known = {f.name for f in fields(cls)}
    unknown = set(d) - known
    if unknown:
        raise CheckpointError(
            f"expected model config keys {sorted(known)}, got unknown {sorted(unknown)}")
    d = dict(d)
    for key in tuple_keys:
        if key in d:
            d[key] = tuple(d[key])
    return cls(**d)


class _FilmConv(nn.Module):
    """Strided 3x3 conv + FiLM from the command embedding + ReLU."""

    def __init__(self, c_in: int, c_out: int, n_commands: int):
        super().__init__()
        self.conv = nn.Conv2d(c_in, c_out, 3, stride=2, padding=1)
        self.film = nn.Embedding(n_commands, 2 * c_out)
        nn.init.zeros_(self.film.weight)  # start as identity: scale 1 + 0, shift 0

    def forward(self, x: torch.Tensor, command: torch.Tensor) -> torch.Tensor:
        x = self.conv(x)
        scale, shift = self.film(command)[:, :, None, None].chunk(2, dim=1)
        return F.relu(torch.addcmul(shift, x, scale + 1.0))


class DrivingPolicy(nn.Module):
    """f (encode) and g (decode) of the paper; see the module docstring."""

    def __init__(self, config: PolicyConfig | None = None):
        super().__init__()
        cfg = config or PolicyConfig()
        self.config = cfg
        h = cfg.hidden
        if h % cfg.n_heads:
            raise ValueError(f"expected hidden divisible by n_heads, got {h} and {cfg.n_heads}")
        chans = (cfg.in_channels, *cfg.channels)
        self.stages = nn.ModuleList(
            _FilmConv(chans[i], chans[i + 1], cfg.n_commands) for i in range(len(cfg.channels))
        )
        side = cfg.image_size // 2 ** len(cfg.channels)
        self.n_feat = side * side
        self.feat_proj = nn.Linear(cfg.channels[-1], h)
        self.feat_pos = nn.Parameter(torch.randn(self.n_feat, h) * 0.02)
        self.queries = nn.Parameter(torch.randn(N_TOKENS, h) * 0.02)
        self.cmd_emb = nn.Embedding(cfg.n_commands, h)
        self.speed_emb = nn.Linear(1, h)
        self.q_proj = nn.Linear(h, h)
        self.kv_proj = nn.Linear(h, 2 * h)
        self.out_proj = nn.Linear(h, h)
        self.mlp1 = nn.Linear(h, 2 * h)
        self.mlp2 = nn.Linear(2 * h, h)
        self.path_head1 = nn.Linear(h, h)
        self.path_head2 = nn.Linear(h, 2)
        self.speed_head1 = nn.Linear(h, h)
        self.speed_head2 = nn.Linear(h, 2)
        with torch.no_grad():  # prior: 1 m forward per path step, ~1.5 m per speed step
            self.path_head2.bias.copy_(torch.tensor([1.0, 0.0]))
            self.speed_head2.bias.copy_(torch.tensor([1.5, 0.0]))

    # -- f -------------------------------------------------------------------------------
    def encode(self, bev: torch.Tensor, speed: torch.Tensor, command: torch.Tensor) -> torch.Tensor:
        """f(I, c): bev uint8 [B, C, 96, 96] (0/255), speed [B] [m/s], command [B] long -> z [B, 30, H]."""
        # channels_last: ~35% faster small convs on CPU (mkldnn) at batch 1
        dt = self.queries.dtype  # float32; float64 under the deterministic backend
        x = bev.contiguous(memory_format=torch.channels_last).to(dt) * (1.0 / 255.0)
        command = command.long()
        for stage in self.stages:
            x = stage(x, command)
        b = x.shape[0]
        feat = self.feat_proj(x.flatten(2).transpose(1, 2)) + self.feat_pos  # [B, 36, H]
        spd = (speed.to(dt).reshape(b, 1) * (1.0 / SPEED_SCALE_MPS))
        cond = self.cmd_emb(command) + self.speed_emb(spd)  # [B, H]
        q_tok = self.queries + cond[:, None, :]  # [B, 30, H]
        nh, h = self.config.n_heads, self.config.hidden
        q = self.q_proj(q_tok).view(b, N_TOKENS, nh, h // nh).transpose(1, 2)
        k, v = self.kv_proj(feat).view(b, self.n_feat, 2, nh, h // nh).permute(2, 0, 3, 1, 4)
        att = F.scaled_dot_product_attention(q, k, v)  # [B, nh, 30, h/nh]
        z = q_tok + self.out_proj(att.transpose(1, 2).reshape(b, N_TOKENS, h))
        return z + self.mlp2(F.gelu(self.mlp1(z)))

    # -- g -------------------------------------------------------------------------------
    def decode(self, z: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """g(z): z [B, 30, H] -> path [B, 20, 2] [m], speed waypoints [B, 10, 2] [m]."""
        zp, zs = z[:, :N_PATH_TOKENS], z[:, N_PATH_TOKENS:]
        path = self.path_head2(F.gelu(self.path_head1(zp))).cumsum(dim=1)
        spd = self.speed_head2(F.gelu(self.speed_head1(zs))).cumsum(dim=1)
        return path, spd

    def forward(
        self, bev: torch.Tensor, speed: torch.Tensor, command: torch.Tensor
    ) -> tuple[torch.Tensor, torch.Tensor]:
        return self.decode(self.encode(bev, speed, command))

    @property
    def latent_shape(self) -> tuple[int, int]:
        return (N_TOKENS, self.config.hidden)

    def num_parameters(self) -> int:
        return sum(p.numel() for p in self.parameters())
