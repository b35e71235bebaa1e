"""``lcs_path``: LCS with the shift on the 20 path queries only (beyond the paper).

z = f(I, c) + gamma * delta_c with delta_c's 10 speed-query rows set to 0; Y = g(z). The
paper's delta_c moves both the path and the speed tokens, and in this data its speed part is
mostly "slow down" (turn commands occur at low speed); shifting the path queries alone keeps
the manoeuvre and leaves the speed to the conditional latent. One encoder pass.
"""

from __future__ import annotations

from typing import Any

import torch

from lcs_sumo.policy.base import Policy
from lcs_sumo.policy.navigation import Navigation
from lcs_sumo.policy.models.model import N_PATH_TOKENS
from lcs_sumo.steering.lcs import LatentCentroidSteering


class PathOnlyCentroidSteering(LatentCentroidSteering):
    """LCS whose shift leaves the speed queries as encoded (same parameters and table)."""

    name = "lcs_path"

    def predict(self, model: Policy, bev: torch.Tensor, speed: torch.Tensor,
                navigation: Navigation, table: Any = None) -> tuple[torch.Tensor, torch.Tensor]:
        delta = self._require_table(table).delta_for(navigation.command,
                                                     self._params["centroids"])
        mask = torch.zeros(delta.shape[1], 1, dtype=delta.dtype)
        mask[:N_PATH_TOKENS] = 1.0
        return model.decode(model.encode(bev, speed, navigation)
                            + self._params["gamma"] * delta * mask)
