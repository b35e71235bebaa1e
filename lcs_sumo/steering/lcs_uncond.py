"""``lcs_uncond``: the paper's Table III ablation, steering from the unconditional latent.

z = f(I, 0) + gamma * delta_c; Y = g(z); gamma = 0.1 by default. One encoder pass (the
command enters only through delta_c).
"""

from __future__ import annotations

from typing import Any

import torch

from lcs_sumo.policy.base import Policy
from lcs_sumo.policy.navigation import Navigation
from lcs_sumo.steering.base import CENTROID_SHIFT_PARAMETERS, SteeringVariant


class LatentCentroidSteeringUncond(SteeringVariant):
    """Centroid shift applied to z_0 = f(I, 0) instead of z_c."""

    name = "lcs_uncond"
    traceable = True
    parameters = CENTROID_SHIFT_PARAMETERS
    needs_table = True

    def predict(self, model: Policy, bev: torch.Tensor, speed: torch.Tensor,
                navigation: Navigation, table: Any = None) -> tuple[torch.Tensor, torch.Tensor]:
        delta = self._require_table(table).delta_for(navigation.command,
                                                     self._params["centroids"])
        z0 = model.encode(bev, speed, navigation.null())
        return model.decode(z0 + self._params["gamma"] * delta)
