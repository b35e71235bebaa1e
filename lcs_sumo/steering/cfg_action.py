"""``cfg_action``: classifier-free guidance on the output waypoints (paper Sec. III-B).

Y = g(f(I, 0)) + w (g(f(I, c)) - g(f(I, 0))), applied to path and speed waypoints alike;
w = 3 by default (paper Fig. 4). Two encoder passes (sequential, as the paper's code, or one
batch of two with ``batched=True``); at w = 1 the formula is g(f(I, c)), so one pass.
"""

from __future__ import annotations

from typing import Any

import torch

from lcs_sumo.steering.base import SteeringVariant, encode_pair


class CfgAction(SteeringVariant):
    """Action-space CFG: Y_0 + w (Y_c - Y_0)."""

    name = "cfg_action"
    defaults: dict[str, Any] = {"w": 3.0, "batched": False}

    def validate(self) -> None:
        self._require_finite("w")

    @property
    def num_passes(self) -> int:
        return 1 if self._params["w"] == 1.0 else 2

    def predict(self, model: Any, bev: torch.Tensor, speed: torch.Tensor, command: torch.Tensor,
                table: Any = None) -> tuple[torch.Tensor, torch.Tensor]:
        w = self._params["w"]
        if w == 1.0:
            return model.decode(model.encode(bev, speed, command))
        z0, zc = encode_pair(model, bev, speed, command, self._params["batched"])
        if self._params["batched"]:
            path, spd = model.decode(torch.cat([z0, zc]))
            (p0, pc), (s0, sc) = path.chunk(2), spd.chunk(2)
        else:
            (p0, s0), (pc, sc) = model.decode(z0), model.decode(zc)
        return p0 + w * (pc - p0), s0 + w * (sc - s0)
