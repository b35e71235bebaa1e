"""The one interface between the episode loop and whoever drives: the expert or a policy.

Waypoints are in the ego frame: origin at the rear-axle centre, x forward, y left [m].
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any, ClassVar

import numpy as np

from lcs_sumo.core.commands import NAV_FAR_M, Command

N_PATH = 20  # path waypoints, 1 m apart
N_SPEED = 10  # speed waypoints, 0.25 s apart (0.25 .. 2.5 s)
PATH_SPACING_M = 1.0
SPEED_DT_S = 0.25


@dataclass(frozen=True)
class ObservationSpec:
    """What a policy reads each decision, declared by the policy and checked against what
    the harness renders before a run starts.

    bev_channels: the raster's channel names, in order; bev_hw_px: (height, width) [px];
    m_per_px [m/px]; navigation: the navigation input (lcs_sumo.core.commands:
    "command": the command id, 0 = the null command of the dropout; "command+distance/v2":
    also the distance to the command's decision point [m], dropped with the command, on a
    roundabout ring counting down to the commanded exit; "command+distance": the same with
    the ring's distance held at 0 m, the first navigation models'); speed: whether the ego
    speed [m/s] is an input.
    """

    bev_channels: tuple[str, ...]
    bev_hw_px: tuple[int, int]
    m_per_px: float
    navigation: str = "command"
    speed: bool = True

    @property
    def bev_shape(self) -> tuple[int, int, int]:
        return (len(self.bev_channels), *self.bev_hw_px)

    def describe(self) -> str:
        """One line, e.g. ``bev 8x96x96 @ 0.5 m/px + speed + command``."""
        c, h, w = self.bev_shape
        parts = [f"bev {c}x{h}x{w} @ {self.m_per_px:g} m/px"]
        parts += ["speed"] if self.speed else []
        parts += [self.navigation] if self.navigation else []
        return " + ".join(parts)


@dataclass(frozen=True)
class Observation:
    """What a driver gets each decision.

    bev: (C, H, W) uint8 raster (see lcs_sumo.observe.bev); speed_mps: ego speed [m/s];
    command: the navigation command in force; distance_m: distance to its decision point [m]
    (NAV_FAR_M when no event is in force). ``privileged`` carries the world snapshot and
    the route plan for the expert; a learned policy must not read it.
    """

    bev: np.ndarray
    speed_mps: float
    command: Command
    privileged: Any = None
    distance_m: float = NAV_FAR_M


@dataclass(frozen=True)
class Waypoints:
    path_m: np.ndarray  # (20, 2)
    speed_m: np.ndarray  # (10, 2)

    def __post_init__(self) -> None:
        if np.shape(self.path_m) != (N_PATH, 2) or np.shape(self.speed_m) != (N_SPEED, 2):
            raise ValueError(
                f"expected path (20, 2) and speed (10, 2) waypoints, got "
                f"{np.shape(self.path_m)} and {np.shape(self.speed_m)}"
            )


class Driver(ABC):
    """What an episode drives with: the one contract the episode loop and the runner read.

    Subclasses implement :meth:`reset` and :meth:`act`; the class attributes say what the
    loop should render and record, and keep their defaults where they fit:

    - ``observation``: the ObservationSpec the driver reads (the episode renders exactly
      that raster and gives that navigation input); None: the harness's default raster and
      navigation input (lcs_sumo.observe.bev ``nav``, ``command+distance/v2``).
    - ``reads_bev``: False says the driver plans from ``obs.privileged`` only, so the
      episode skips rendering its BEV (callbacks still render on demand).
    - ``latency_ms``: per-decision latency [ms] since the last reset, for drivers that time
      their decisions (empty otherwise); copied into the episode's result.
    - ``observation_description``: one line for ``--list-policies`` when the driver is a
      privileged class of the policy registry.
    """

    observation: ObservationSpec | None = None
    reads_bev: ClassVar[bool] = True
    latency_ms: Sequence[float] = ()
    observation_description: ClassVar[str] = "privileged world state"

    @abstractmethod
    def reset(self, route: Any) -> None:
        """Called once before an episode with its RouteSpec."""

    @abstractmethod
    def act(self, obs: Observation) -> Waypoints:
        """One decision: observation in, waypoints out."""

    def describe(self) -> dict[str, Any]:
        """JSON-able identity saved with the episode's result (``meta["driver"]``) when not
        empty: a steered policy's variant config and checkpoint hashes; {} by default."""
        return {}
