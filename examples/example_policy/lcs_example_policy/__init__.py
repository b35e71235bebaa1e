"""An example policy plugin for lcs_sumo: ``LaneKeeper``, a hand-written rule, no training.

It reads the harness's BEV (channel ``lane_lines`` and ``vehicles``) and drives straight
along the ego's heading, steering gently toward the middle between the nearest lane lines
left and right, at a target speed that drops when vehicle pixels are ahead. It ignores the
navigation command, so it shows how a policy without a latent plugs in, not how to drive
well: ``none`` and ``cfg_action`` run on it, latent variants are refused.

    pip install -e examples/example_policy
    python -m lcs_sumo.run --list-policies
    python -m lcs_sumo.run --routes smoke --policy example_lane_keeper --steering none
"""

from __future__ import annotations

import torch

from lcs_sumo.policy.base import ActionPolicy
from lcs_sumo.policy.navigation import Navigation

#: BEV geometry of the harness (lcs_sumo.observe.bev.BevSpec defaults).
_EGO_ROW, _EGO_COL, _M_PER_PX = 84, 48, 0.5
_LANE_LINES, _VEHICLES = 1, 2


class LaneKeeper(ActionPolicy):
    """Keep the lane at up to ``cruise_mps`` [m/s]; slow down for vehicles ahead."""

    name = "example_lane_keeper"
    cruise_mps = 7.0

    def act(self, bev: torch.Tensor, speed: torch.Tensor, navigation: Navigation
            ) -> tuple[torch.Tensor, torch.Tensor]:
        batch = bev.shape[0]
        lines = bev[:, _LANE_LINES, _EGO_ROW - 10:_EGO_ROW - 2].float().mean(dim=1)  # (B, W)
        cols = torch.arange(lines.shape[1], dtype=torch.float32)
        left = torch.where(lines[:, :_EGO_COL] > 0, cols[:_EGO_COL], torch.tensor(-1.0)).amax(1)
        right = torch.where(lines[:, _EGO_COL:] > 0, cols[_EGO_COL:], torch.tensor(1e9)).amin(1)
        both = (left >= 0) & (right < 1e9)
        centre_col = torch.where(both, 0.5 * (left + right), torch.tensor(float(_EGO_COL)))
        offset_m = (_EGO_COL - centre_col) * _M_PER_PX  # + = lane centre to the left
        offset_m = offset_m.clamp(-1.5, 1.5)
        ahead = bev[:, _VEHICLES, _EGO_ROW - 30:_EGO_ROW - 6, _EGO_COL - 3:_EGO_COL + 4]
        blocked = (ahead > 0).flatten(1).any(dim=1)
        target = torch.where(blocked, torch.tensor(0.0), torch.tensor(self.cruise_mps))
        x = torch.arange(1, 21, dtype=torch.float32)  # path points 1 m apart
        y = offset_m[:, None] * torch.clamp(x / 10.0, max=1.0)[None]
        path = torch.stack([x.expand(batch, -1), y], dim=-1)
        t = torch.arange(1, 11, dtype=torch.float32) * 0.25  # speed points 0.25 s apart
        s = target[:, None] * t[None]
        spd = torch.stack([s, torch.zeros_like(s)], dim=-1)
        return path, spd
