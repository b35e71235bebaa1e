"""The two stages of the controller (nuPlan's split): a tracker, then a motion model.

A tracker turns ego-frame waypoints into commands and never touches the simulator; a motion
model turns state + commands + dt into the next state. The world session places that state.
"""

from __future__ import annotations

from abc import ABC, abstractmethod

import numpy as np

from lcs_sumo.core.snapshot import EgoState
from lcs_sumo.core.vehicle import VehicleSpec


class AbstractTracker(ABC):
    """Waypoints (ego frame: x forward, y left [m]) -> (front-wheel angle [rad], accel [m/s^2])."""

    @abstractmethod
    def track(self, path_m: np.ndarray, speed_m: np.ndarray, speed_mps: float,
              dt_s: float) -> tuple[float, float]:
        """One control step."""

    @abstractmethod
    def reset(self) -> None:
        """Forget internal state (start of an episode)."""


class AbstractMotionModel(ABC):
    """State + (steer [rad], acceleration [m/s^2]) + dt [s] -> next state."""

    @abstractmethod
    def step(self, state: EgoState, steer_rad: float, accel_mps2: float,
             dt_s: float) -> EgoState:
        """Advance the state by dt_s."""

    @property
    @abstractmethod
    def vehicle(self) -> VehicleSpec:
        """The car it moves (the world gives SUMO the same box)."""
