"""``cfg_latent``: classifier-free guidance in latent space (paper Sec. III-B, "Latent Space CFG").

z = f(I, 0) + w (f(I, c) - f(I, 0)); Y = g(z); w = 3 by default. Two encoder passes
(sequential or ``batched=True``); at w = 1, z = f(I, c), so one pass.
"""

from __future__ import annotations

from typing import Any

import torch

from lcs_sumo.steering.base import GuidanceScaleVariant


class CfgLatent(GuidanceScaleVariant):
    """Latent-space CFG: g(z_0 + w (z_c - z_0))."""

    name = "cfg_latent"

    def combine(self, model: Any, z0: torch.Tensor, zc: torch.Tensor, w: float
                ) -> tuple[torch.Tensor, torch.Tensor]:
        return model.decode(z0 + w * (zc - z0))
