"""Kinematic bicycle about the rear axle: state + (steer, acceleration) + dt -> next state.

SUMO has no vehicle dynamics for a moved vehicle, so the ego's motion is integrated here and
then placed with ``moveToXY``. No simulator access.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from lcs_sumo.control.base import AbstractMotionModel
from lcs_sumo.core.errors import ControlInputError, require_positive
from lcs_sumo.core.geometry import wrap_angle_rad
from lcs_sumo.core.snapshot import EgoState
from lcs_sumo.core.vehicle import EGO_VEHICLE, VehicleSpec


@dataclass(frozen=True)
class BicycleConfig:
    """Limits of a mid-size passenger car.

    vehicle: the car's dimensions (its wheelbase_m [m] sets the turning rate); max_accel_mps2 / max_brake_mps2 [m/s^2] (positive numbers; 8 m/s^2 is
    about a full stop on dry asphalt); max_steer_rad [rad] front-wheel angle (0.6 rad = 34 deg,
    a ~3.9 m rear-axle turning radius at 2.7 m wheelbase); max_steer_rate_radps [rad/s] of the
    front-wheel angle (1.2 rad/s, a quick evasive steering-wheel rate; 0.7 rad/s made
    SimLingo's short-lookahead lateral PID oscillate above ~8 m/s); max_speed_mps [m/s].
    Speed never goes negative (no reverse).
    """

    vehicle: VehicleSpec = EGO_VEHICLE
    max_accel_mps2: float = 3.0
    max_brake_mps2: float = 8.0
    max_steer_rad: float = 0.6
    max_steer_rate_radps: float = 1.2
    max_speed_mps: float = 40.0

    def __post_init__(self) -> None:
        if not isinstance(self.vehicle, VehicleSpec):
            raise ControlInputError(f"expected a VehicleSpec, got {type(self.vehicle).__name__}")
        require_positive(self, ("max_accel_mps2", "max_brake_mps2", "max_steer_rad",
                                "max_steer_rate_radps", "max_speed_mps"))


class KinematicBicycle(AbstractMotionModel):
    """Rear-axle kinematic bicycle with acceleration, braking, steer angle and rate limits.

    Each step:
      1. steer moves toward the command by at most max_steer_rate * dt, then is clipped to
         +-max_steer;
      2. acceleration is clipped to [-max_brake, max_accel]; speed = clip(v + a dt, 0, vmax);
      3. yaw rate = v_mean tan(steer) / wheelbase; position advances along the mean heading
         (midpoint rule) with the mean speed.
    """

    def __init__(self, config: BicycleConfig | None = None):
        self.config = config or BicycleConfig()

    @property
    def vehicle(self) -> VehicleSpec:
        return self.config.vehicle

    def step(self, state: EgoState, steer_rad: float, accel_mps2: float, dt_s: float) -> EgoState:
        """Advance ``state`` by ``dt_s`` [s] under a steer [rad] and acceleration [m/s^2]."""
        c = self.config
        if not (math.isfinite(dt_s) and dt_s > 0):
            raise ControlInputError(f"expected dt_s > 0, got {dt_s}")
        if not (math.isfinite(steer_rad) and math.isfinite(accel_mps2)):
            raise ControlInputError(
                f"expected finite steer and acceleration, got {steer_rad}, {accel_mps2}")
        max_dsteer = c.max_steer_rate_radps * dt_s
        steer = state.steer_rad + min(max(steer_rad - state.steer_rad, -max_dsteer), max_dsteer)
        steer = min(max(steer, -c.max_steer_rad), c.max_steer_rad)
        accel = min(max(accel_mps2, -c.max_brake_mps2), c.max_accel_mps2)
        v0 = max(state.speed_mps, 0.0)
        v1 = min(max(v0 + accel * dt_s, 0.0), c.max_speed_mps)
        v_mean = 0.5 * (v0 + v1)
        dyaw = v_mean * math.tan(steer) / c.vehicle.wheelbase_m * dt_s
        heading = state.yaw_rad + 0.5 * dyaw
        return EgoState(
            x_m=state.x_m + v_mean * dt_s * math.cos(heading),
            y_m=state.y_m + v_mean * dt_s * math.sin(heading),
            yaw_rad=wrap_angle_rad(state.yaw_rad + dyaw),
            speed_mps=v1,
            steer_rad=steer,
        )
