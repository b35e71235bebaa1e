"""Two-stage controller: tracker (waypoints -> commands), then motion model (-> next state).

Mirrors nuPlan's TwoStageController: neither stage touches the simulator; the caller places
the returned state in SUMO.
"""

from __future__ import annotations

from lcs_sumo.control.base import AbstractMotionModel, AbstractTracker
from lcs_sumo.control.bicycle import KinematicBicycle
from lcs_sumo.core.errors import ControlInputError
from lcs_sumo.control.tracker import PIDTracker
from lcs_sumo.core.driving import Waypoints
from lcs_sumo.core.snapshot import EgoState


class TwoStageController:
    """``step(state, waypoints, dt_s) -> (next EgoState, realised longitudinal accel [m/s^2])``.

    The acceleration returned is (v_next - v) / dt after the motion model's limits and the
    no-reverse clamp, i.e. what the ego actually did (for comfort metrics and traces).
    """

    def __init__(self, tracker: AbstractTracker | None = None,
                 motion: AbstractMotionModel | None = None):
        self.tracker = tracker or PIDTracker()
        self.motion = motion or KinematicBicycle()

    def reset(self) -> None:
        """Clear the tracker's PID state (start of an episode)."""
        self.tracker.reset()

    def step(self, state: EgoState, waypoints: Waypoints, dt_s: float) -> tuple[EgoState, float]:
        if not isinstance(waypoints, Waypoints):
            raise ControlInputError(f"expected Waypoints, got {type(waypoints).__name__}")
        steer, accel = self.tracker.track(waypoints.path_m, waypoints.speed_m,
                                          max(state.speed_mps, 0.0), dt_s)
        nxt = self.motion.step(state, steer, accel, dt_s)
        return nxt, (nxt.speed_mps - state.speed_mps) / dt_s
