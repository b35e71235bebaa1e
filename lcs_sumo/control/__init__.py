"""Control: PID waypoint tracker (SimLingo's), kinematic bicycle, and the two-stage controller.

Nothing here touches the simulator; the world session places the resulting state. Frame and
angle conversions live in :mod:`lcs_sumo.core.geometry`.
"""

from lcs_sumo.control.base import AbstractMotionModel, AbstractTracker
from lcs_sumo.control.bicycle import BicycleConfig, KinematicBicycle
from lcs_sumo.control.controller import TwoStageController
from lcs_sumo.control.tracker import PIDTracker, TrackerConfig, aim_index, target_speed_mps

__all__ = [
    "AbstractMotionModel", "AbstractTracker", "BicycleConfig", "KinematicBicycle",
    "TwoStageController", "PIDTracker", "TrackerConfig", "aim_index", "target_speed_mps",
]
