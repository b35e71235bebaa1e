"""``none``: the plain conditional policy, g(f(I, c)); one encoder pass."""

from __future__ import annotations

from typing import Any

import torch

from lcs_sumo.policy.base import Policy
from lcs_sumo.policy.navigation import Navigation
from lcs_sumo.steering.base import SteeringVariant


class NoSteering(SteeringVariant):
    """Y = g(f(I, c)): no guidance (the baseline of paper Table I)."""

    name = "none"
    traceable = True
    needs_latent = False

    def predict(self, model: Policy, bev: torch.Tensor, speed: torch.Tensor,
                navigation: Navigation, table: Any = None) -> tuple[torch.Tensor, torch.Tensor]:
        return model.decode(model.encode(bev, speed, navigation))
