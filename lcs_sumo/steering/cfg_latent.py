"""``cfg_latent``: classifier-free guidance in latent space (paper Sec. III-B, "Latent Space CFG").

z = f(I, 0) + w (f(I, c) - f(I, 0)); Y = g(z); w = 3 by default. Two encoder passes
(sequential or ``batched=True``); at w = 1, z = f(I, c), so one pass.
"""

from __future__ import annotations

from typing import Any

import torch

from lcs_sumo.steering.base import SteeringVariant, encode_pair


class CfgLatent(SteeringVariant):
    """Latent-space CFG: g(z_0 + w (z_c - z_0))."""

    name = "cfg_latent"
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
        return model.decode(z0 + w * (zc - z0))
