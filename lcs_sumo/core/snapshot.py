"""A read-only picture of the world at one step: what observations, drivers and monitors see.

Coordinates are SUMO network coordinates [m] (x east, y north, after netconvert's offset).
Headings are ENU yaw [rad]: 0 = east (+x), counter-clockwise positive. SUMO's navigational
angle (0 north, clockwise, degrees) is converted at the libsumo boundary only.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class EgoState:
    """Kinematic state of the ego, tracked by the harness (never read back from SUMO).

    x_m, y_m: centre of the rear axle [m]; yaw_rad: ENU heading [rad]; speed_mps [m/s];
    steer_rad: current front-wheel angle [rad].
    """

    x_m: float
    y_m: float
    yaw_rad: float
    speed_mps: float
    steer_rad: float = 0.0


@dataclass(frozen=True)
class Actors:
    """Boxes of other road users, one row each (arrays of equal length).

    xy_m: (N, 2) box centres [m]; yaw_rad: (N,); length_m, width_m: (N,); speed_mps: (N,).
    """

    ids: tuple[str, ...]
    xy_m: np.ndarray
    yaw_rad: np.ndarray
    length_m: np.ndarray
    width_m: np.ndarray
    speed_mps: np.ndarray

    @staticmethod
    def empty() -> "Actors":
        z = np.zeros((0,), dtype=np.float32)
        return Actors((), np.zeros((0, 2), dtype=np.float32), z, z, z, z)

    def __len__(self) -> int:
        return len(self.ids)


@dataclass(frozen=True)
class StopLine:
    """A traffic-light controlled link at one step: where to stop and the signal state.

    state is SUMO's link state char: 'r'/'R' red, 'y'/'Y' yellow, 'g'/'G' green, 'u' red-yellow,
    'o'/'O' off. xy_m: (2, 2) segment across the incoming lane's end [m].
    """

    lane_id: str
    via_lane_id: str
    to_lane_id: str
    state: str
    xy_m: np.ndarray


@dataclass(frozen=True)
class RouteProgress:
    """Where the ego box centre projects onto the route polyline, computed once per step.

    s_m: arc length along the route [m] (raw: not monotone); distance_m: distance of the box
    centre to the polyline [m]; index: polyline segment of the match (the next search's hint).
    """

    s_m: float
    distance_m: float
    index: int


@dataclass(frozen=True)
class Snapshot:
    """Everything a step exposes. ``ego_lane_id`` is '' off-road, ':...' inside a junction.

    The world fills the fields after ``sumo_collisions``: ``progress`` (route projection),
    ``ego_front_xy_m`` (front bumper centre [m], what SUMO places), ``ego_box_xy_m`` (box
    centre [m], what collision and layout checks use), ``bg_mean_speed_mps`` (mean speed of
    all background vehicles [m/s], nan when there are none) and ``n_vehicles`` (background
    vehicles in the simulation). Snapshots built by hand may leave them at their defaults.
    """

    time_s: float
    step: int
    ego: EgoState
    ego_length_m: float
    ego_width_m: float
    ego_lane_id: str
    ego_lane_pos_m: float
    vehicles: Actors
    persons: Actors
    stop_lines: tuple[StopLine, ...]
    sumo_collisions: tuple[tuple[str, str, str], ...] = ()  # (collider, victim, type)
    progress: RouteProgress | None = None
    ego_front_xy_m: tuple[float, float] | None = None
    ego_box_xy_m: tuple[float, float] | None = None
    bg_mean_speed_mps: float = math.nan
    n_vehicles: int = 0
