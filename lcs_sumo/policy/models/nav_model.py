"""The navigation policy F = g . f, shaped like SimLingo's action head (paper Sec. III).

``encode`` is f: (BEV raster, ego speed [m/s], command, distance to the command's decision
point [m]) -> latent z [B, 30, H]: the hidden states of 20 path and 10 speed action queries.
``decode`` is g: z -> (path [B, 20, 2], speed waypoints [B, 10, 2]) in the ego frame [m].

Unlike the FiLM model (lcs_sumo.policy.models.model), the BEV encoder never sees the navigation
input: a small CNN (a 4x4 patch stem, two stride-2 stages) turns the raster into 36 feature
tokens; the navigation token (command
embedding plus, for a real command, an embedding of the distance), a speed token and the 30
learned queries then run through a few pre-norm transformer layers (self-attention over the
queries and the two input tokens, cross-attention to the feature tokens, MLP). The null
command (0) of the dropout replaces the whole navigation input: its distance is masked out,
so F(I, null) does not depend on it. Heads predict per-step offsets that are summed, which
keeps the waypoint sequences smooth.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import torch
import torch.nn.functional as F
from torch import nn

from lcs_sumo.core.commands import (NAV_DISTANCE, NAV_DISTANCE_V1, NAV_FAR_M,
                                    NAV_WITH_DISTANCES, NUM_COMMAND_TOKENS, reads_distance)
from lcs_sumo.core.errors import CheckpointError
from lcs_sumo.policy.models.model import N_PATH_TOKENS, N_TOKENS, SPEED_SCALE_MPS, config_from_dict

ARCH = "nav_transformer"
_DIST_SCALE_M = 20.0  # distances are fed as d / 20 m and exp(-d / 10 m)


@dataclass(frozen=True)
class NavPolicyConfig:
    """Plain JSON-able hyper-parameters (saved in every checkpoint), with the observation the
    model was trained on: ``bev_channels`` (names, in order), ``image_size`` [px] and
    ``navigation``, the navigation input its distances were recorded with
    (lcs_sumo.core.commands; a config without it is one of the first models': "v1")."""

    bev_channels: tuple[str, ...] = ()
    image_size: int = 96
    conv_channels: tuple[int, ...] = (32, 64, 96)  # a 4x4 patch stem, then 3x3 stride 2
    hidden: int = 64  # H, latent width per token
    n_heads: int = 4
    layers: int = 2
    n_commands: int = NUM_COMMAND_TOKENS
    arch: str = ARCH
    navigation: str = NAV_DISTANCE

    @property
    def in_channels(self) -> int:
        return len(self.bev_channels)

    def to_dict(self) -> dict:
        d = asdict(self)
        d["bev_channels"] = list(self.bev_channels)
        d["conv_channels"] = list(self.conv_channels)
        return d

    @classmethod
    def from_dict(cls, d: dict) -> "NavPolicyConfig":
        # a config saved without the key is one of the first models': their input is "v1"
        cfg = config_from_dict(cls, {"navigation": NAV_DISTANCE_V1, **d},
                               ("bev_channels", "conv_channels"))
        if cfg.arch != ARCH or not cfg.bev_channels:
            raise CheckpointError(f"expected a '{ARCH}' config with bev_channels, got arch "
                                  f"{cfg.arch!r} and {len(cfg.bev_channels)} channels")
        if not reads_distance(cfg.navigation):
            raise CheckpointError(f"expected a navigation input of {list(NAV_WITH_DISTANCES)} "
                                  f"or a late one, got {cfg.navigation!r}")
        return cfg


class _Block(nn.Module):
    """Pre-norm: self-attention over the query tokens, cross-attention to the BEV, MLP."""

    def __init__(self, h: int, n_heads: int):
        super().__init__()
        self.n_heads = n_heads
        self.norm1, self.norm2, self.norm3 = nn.LayerNorm(h), nn.LayerNorm(h), nn.LayerNorm(h)
        self.qkv = nn.Linear(h, 3 * h)
        self.self_out = nn.Linear(h, h)
        self.q = nn.Linear(h, h)
        self.kv = nn.Linear(h, 2 * h)
        self.cross_out = nn.Linear(h, h)
        self.mlp1 = nn.Linear(h, 2 * h)
        self.mlp2 = nn.Linear(2 * h, h)

    def _heads(self, x: torch.Tensor) -> torch.Tensor:
        b, n, h = x.shape
        return x.view(b, n, self.n_heads, h // self.n_heads).transpose(1, 2)

    def _merge(self, x: torch.Tensor) -> torch.Tensor:
        b, nh, n, d = x.shape
        return x.transpose(1, 2).reshape(b, n, nh * d)

    def forward(self, tok: torch.Tensor, feat: torch.Tensor) -> torch.Tensor:
        q, k, v = self.qkv(self.norm1(tok)).chunk(3, dim=-1)
        att = F.scaled_dot_product_attention(self._heads(q), self._heads(k), self._heads(v))
        tok = tok + self.self_out(self._merge(att))
        k, v = self.kv(feat).chunk(2, dim=-1)
        att = F.scaled_dot_product_attention(self._heads(self.q(self.norm2(tok))),
                                             self._heads(k), self._heads(v))
        tok = tok + self.cross_out(self._merge(att))
        return tok + self.mlp2(F.gelu(self.mlp1(self.norm3(tok))))


class NavPolicy(nn.Module):
    """f (encode) and g (decode) of the paper; see the module docstring."""

    def __init__(self, config: NavPolicyConfig):
        super().__init__()
        cfg = self.config = config
        #: the navigation input (lcs_sumo.core.commands) the model reads, as trained
        self.navigation = cfg.navigation
        if not reads_distance(cfg.navigation):
            raise ValueError(f"expected a navigation input of {list(NAV_WITH_DISTANCES)} or a "
                             f"late one, got {cfg.navigation!r}")
        h = cfg.hidden
        if h % cfg.n_heads:
            raise ValueError(f"expected hidden divisible by n_heads, got {h} and {cfg.n_heads}")
        if not cfg.bev_channels:
            raise ValueError("expected the observation's bev_channels, got none")
        chans = (cfg.in_channels, *cfg.conv_channels)
        # a patch stem (4x4, stride 4) costs 2.4x less to train than 3x3 stride-2 stages
        # at full resolution (measured on the dev machine), and a 2 px lane line still
        # lies inside every patch it crosses
        self.convs = nn.ModuleList(
            [nn.Conv2d(chans[0], chans[1], 4, stride=4)]
            + [nn.Conv2d(chans[i], chans[i + 1], 3, stride=2, padding=1)
               for i in range(1, len(cfg.conv_channels))])
        self.refine = nn.Conv2d(chans[-1], chans[-1], 3, padding=1)
        side = cfg.image_size // (4 * 2 ** (len(cfg.conv_channels) - 1))
        self.n_feat = side * side
        self.feat_proj = nn.Linear(chans[-1], h)
        self.feat_pos = nn.Parameter(torch.randn(self.n_feat, h) * 0.02)
        self.queries = nn.Parameter(torch.randn(N_TOKENS, h) * 0.02)
        self.cmd_emb = nn.Embedding(cfg.n_commands, h)
        self.dist_proj = nn.Linear(2, h)
        self.speed_proj = nn.Linear(1, h)
        self.blocks = nn.ModuleList(_Block(h, cfg.n_heads) for _ in range(cfg.layers))
        self.norm = nn.LayerNorm(h)
        self.path_head1, self.path_head2 = nn.Linear(h, h), nn.Linear(h, 2)
        self.speed_head1, self.speed_head2 = nn.Linear(h, h), nn.Linear(h, 2)
        with torch.no_grad():  # prior: 1 m forward per path step, ~1.5 m per speed step
            self.path_head2.bias.copy_(torch.tensor([1.0, 0.0]))
            self.speed_head2.bias.copy_(torch.tensor([1.5, 0.0]))

    # -- f -------------------------------------------------------------------------------
    def encode(self, bev: torch.Tensor, speed: torch.Tensor, command: torch.Tensor,
               distance: torch.Tensor | None = None) -> torch.Tensor:
        """f(I, c, d): bev uint8 [B, C, S, S] (0/255), speed [B] [m/s], command [B] long,
        distance [B] [m] (None: NAV_FAR_M) -> z [B, 30, H]."""
        dt = self.queries.dtype  # float32; float64 under the deterministic backend
        if dt == torch.float32:  # channels_last: faster (mkldnn) convs at batch 1
            x = bev.contiguous(memory_format=torch.channels_last).float().mul_(1.0 / 255.0)
        else:  # float64 convs (no mkldnn) are faster on the plain layout
            x = bev.to(dt) * (1.0 / 255.0)
        for conv in self.convs:
            x = F.relu(conv(x))
        x = F.relu(x + self.refine(x))
        b = x.shape[0]
        feat = self.feat_proj(x.flatten(2).transpose(1, 2)) + self.feat_pos  # [B, 36, H]
        command = command.long()
        if distance is None:
            distance = torch.full((b,), NAV_FAR_M)
        d = distance.to(dt).reshape(b, 1).clamp(0.0, NAV_FAR_M)
        dist_feat = torch.cat([d * (1.0 / _DIST_SCALE_M), torch.exp(d * -0.1)], dim=1)
        real = (command != 0).to(dt).reshape(b, 1)
        nav = self.cmd_emb(command) + real * self.dist_proj(dist_feat)  # [B, H]
        spd = self.speed_proj(speed.to(dt).reshape(b, 1) * (1.0 / SPEED_SCALE_MPS))
        tok = torch.cat([self.queries.expand(b, -1, -1), nav[:, None], spd[:, None]], dim=1)
        for block in self.blocks:
            tok = block(tok, feat)
        return self.norm(tok[:, :N_TOKENS])

    # -- g -------------------------------------------------------------------------------
    def decode(self, z: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """g(z): z [B, 30, H] -> path [B, 20, 2] [m], speed waypoints [B, 10, 2] [m]."""
        zp, zs = z[:, :N_PATH_TOKENS], z[:, N_PATH_TOKENS:]
        path = self.path_head2(F.gelu(self.path_head1(zp))).cumsum(dim=1)
        spd = self.speed_head2(F.gelu(self.speed_head1(zs))).cumsum(dim=1)
        return path, spd

    def forward(self, bev: torch.Tensor, speed: torch.Tensor, command: torch.Tensor,
                distance: torch.Tensor | None = None) -> tuple[torch.Tensor, torch.Tensor]:
        return self.decode(self.encode(bev, speed, command, distance))

    @property
    def latent_shape(self) -> tuple[int, int]:
        return (N_TOKENS, self.config.hidden)

    def num_parameters(self) -> int:
        return sum(p.numel() for p in self.parameters())
