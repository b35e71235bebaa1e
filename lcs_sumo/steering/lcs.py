"""``lcs``: Latent-Centroid Steering (paper Sec. III-C, Algorithm 1 Stage III).

z_LCS = f(I, c) + gamma * delta_c, delta_c = mu_c - mu_g from the centroid table
(lcs_sumo.policy.models.centroid_table); Y = g(z_LCS); gamma = 0.1 by default. One encoder pass.
``centroids=decision`` takes delta_c from decision-window samples only (the table's second set).
"""

from __future__ import annotations

from typing import Any

import torch

from lcs_sumo.policy.base import Policy
from lcs_sumo.policy.navigation import Navigation
from lcs_sumo.steering.base import CENTROID_SHIFT_PARAMETERS, SteeringVariant


class LatentCentroidSteering(SteeringVariant):
    """Single-pass class-level steering from the conditional latent."""

    name = "lcs"
    traceable = True
    parameters = CENTROID_SHIFT_PARAMETERS
    needs_table = True

    def predict(self, model: Policy, bev: torch.Tensor, speed: torch.Tensor,
                navigation: Navigation, table: Any = None) -> tuple[torch.Tensor, torch.Tensor]:
        delta = self._require_table(table).delta_for(navigation.command,
                                                     self._params["centroids"])
        return model.decode(model.encode(bev, speed, navigation) + self._params["gamma"] * delta)
