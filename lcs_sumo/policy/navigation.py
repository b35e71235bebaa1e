"""The navigation input a policy encodes: the command and the distance to its decision point.

``Policy.encode(bev, speed, navigation)`` takes one :class:`Navigation` for the batch, as a
navigation system says "in 40 m, turn left". A steering variant only ever switches the
command (CFG's null pass, LCS's centroid of the command); :meth:`Navigation.null` is the one
null input (the dropout token: a model drops the whole navigation input on it, distance
included), and :meth:`Navigation.cat` stacks the inputs of a batched pair.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import torch


@dataclass(frozen=True)
class Navigation:
    """command: int64 [B] (0 = null); distance_m: float32 [B] [m] to each command's
    decision point, or None where the policy reads the command only (the harness then
    gives no distance; a model that reads one takes lcs_sumo.core.commands.NAV_FAR_M)."""

    command: torch.Tensor
    distance_m: torch.Tensor | None = None

    @classmethod
    def of(cls, command: int, distance_m: float | None = None) -> "Navigation":
        """One decision's input (batch 1)."""
        dist = None if distance_m is None else torch.tensor([float(distance_m)],
                                                             dtype=torch.float32)
        return cls(torch.tensor([int(command)], dtype=torch.long), dist)

    def __len__(self) -> int:
        return int(self.command.shape[0])

    def null(self) -> "Navigation":
        """The null input for every row: command 0. The distance rides along unchanged (a
        model masks it under the null command, so F(I, null) does not depend on it)."""
        return Navigation(torch.zeros_like(self.command), self.distance_m)

    def with_command(self, command: torch.Tensor) -> "Navigation":
        """The same rows with another command [B]."""
        return Navigation(command, self.distance_m)

    @staticmethod
    def cat(parts: Sequence["Navigation"]) -> "Navigation":
        """The rows of ``parts`` stacked, as ``torch.cat`` stacks their BEVs."""
        dists = [p.distance_m for p in parts]
        dist = None if any(d is None for d in dists) else torch.cat(dists)  # type: ignore[arg-type]
        return Navigation(torch.cat([p.command for p in parts]), dist)
