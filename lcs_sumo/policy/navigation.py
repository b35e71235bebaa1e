"""The navigation input beyond the command id, bound to a model for steering variants.

A steering variant calls ``encode(bev, speed, command)`` and only ever switches the command
(CFG's null pass, LCS's centroids). The navigation model also reads the distance to the
command's decision point [m]; :class:`NavigationBound` carries it for the rows being
encoded, so variants (and plugins) stay unchanged, and the null command drops the whole
navigation input inside the model.
"""

from __future__ import annotations

from typing import Any

import torch

from lcs_sumo.core.commands import NAV_COMMAND, NAV_WITH_DISTANCES


def uses_distance(model: Any) -> bool:
    """Whether ``model.encode`` takes the distance (its ``navigation`` says so)."""
    return getattr(model, "navigation", NAV_COMMAND) in NAV_WITH_DISTANCES


class NavigationBound:
    """``encode(bev, speed, command)`` with the bound distance [m] passed on to a model that
    reads it: a float (every row) or a [B] tensor (one per row; a batch of k * B rows, as
    CFG's stacked pair, gets it k times). Unbound (None), or for a model without it, the
    call is the model's own."""

    def __init__(self, model: Any):
        self.model = model
        self._distance: torch.Tensor | float | None = None
        self._reads = uses_distance(model)

    def bind(self, distance_m: torch.Tensor | float | None) -> "NavigationBound":
        self._distance = distance_m
        return self

    def encode(self, bev: torch.Tensor, speed: torch.Tensor, command: torch.Tensor) -> torch.Tensor:
        if self._distance is None or not self._reads:
            return self.model.encode(bev, speed, command)
        n = int(bev.shape[0])
        d = self._distance
        if isinstance(d, torch.Tensor):
            d = d.float().reshape(-1)
            if n != len(d):
                if len(d) == 0 or n % len(d):
                    raise ValueError(f"expected a batch of k x {len(d)} rows, got {n}")
                d = d.repeat(n // len(d))
        else:
            d = torch.full((n,), float(d), dtype=torch.float32)
        return self.model.encode(bev, speed, command, d)

    def decode(self, z: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        return self.model.decode(z)

    def __getattr__(self, item: str) -> Any:  # latent_shape, config, ...
        return getattr(self.model, item)
