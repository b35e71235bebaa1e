"""Control: PID waypoint tracker (SimLingo's), kinematic bicycle, and the two-stage controller.

Nothing here touches the simulator; the world session places the resulting state.
"""

from lcs_sumo.control.base import AbstractMotionModel, AbstractTracker
from lcs_sumo.control.bicycle import BicycleConfig, KinematicBicycle
from lcs_sumo.control.controller import TwoStageController
from lcs_sumo.control.geometry import (
    ControlInputError,
    ego_to_world,
    front_bumper_xy,
    nav_deg_to_yaw,
    world_to_ego,
    wrap_angle_rad,
    yaw_to_nav_deg,
)
from lcs_sumo.control.tracker import PIDTracker, TrackerConfig, aim_index, target_speed_mps

__all__ = [
    "AbstractMotionModel", "AbstractTracker",
    "BicycleConfig", "KinematicBicycle", "TwoStageController", "ControlInputError",
    "ego_to_world", "front_bumper_xy", "nav_deg_to_yaw", "world_to_ego", "wrap_angle_rad",
    "yaw_to_nav_deg", "PIDTracker", "TrackerConfig", "aim_index", "target_speed_mps",
]
