"""``cfg_action``: classifier-free guidance on the output waypoints (paper Sec. III-B).

Y = g(f(I, 0)) + w (g(f(I, c)) - g(f(I, 0))), applied to path and speed waypoints alike;
w = 3 by default (paper Fig. 4). Two encoder passes (sequential, as the paper's code, or one
batch of two with ``batched=True``); at w = 1 the formula is g(f(I, c)), so one pass.
"""

from __future__ import annotations

from typing import Any

import torch

from lcs_sumo.steering.base import GuidanceScaleVariant


class CfgAction(GuidanceScaleVariant):
    """Action-space CFG: Y_0 + w (Y_c - Y_0)."""

    name = "cfg_action"
    needs_latent = False

    def combine(self, model: Any, z0: torch.Tensor, zc: torch.Tensor, w: float
                ) -> tuple[torch.Tensor, torch.Tensor]:
        if self._params["batched"]:
            path, spd = model.decode(torch.cat([z0, zc]))
            (p0, pc), (s0, sc) = path.chunk(2), spd.chunk(2)
        else:
            (p0, s0), (pc, sc) = model.decode(z0), model.decode(zc)
        return p0 + w * (pc - p0), s0 + w * (sc - s0)
