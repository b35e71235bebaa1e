"""Frame and angle conversions shared by the controller, the world session and the BEV.

Conventions (docs/ARCHITECTURE.md): ENU yaw [rad] (0 = +x/east, CCW positive) everywhere,
SUMO navigational degrees (0 = north, clockwise) only at the libsumo boundary; the ego
reference point is the rear-axle centre, SUMO's ``moveToXY`` wants the front bumper centre.
"""

from __future__ import annotations

import math

import numpy as np



def wrap_angle_rad(angle_rad: float) -> float:
    """Wrap an angle to [-pi, pi) [rad]."""
    return (angle_rad + math.pi) % (2.0 * math.pi) - math.pi


def yaw_to_nav_deg(yaw_rad: float) -> float:
    """ENU yaw [rad] -> SUMO navigational angle [deg] in [0, 360): (90 - deg(yaw)) mod 360."""
    return (90.0 - math.degrees(yaw_rad)) % 360.0


def nav_deg_to_yaw(nav_deg: float) -> float:
    """SUMO navigational angle [deg] -> ENU yaw [rad] in [-pi, pi)."""
    return wrap_angle_rad(math.radians(90.0 - nav_deg))


def ahead_xy(x_m: float, y_m: float, yaw_rad: float, d_m: float) -> tuple[float, float]:
    """The point ``d_m`` [m] ahead of (x_m, y_m) along ``yaw_rad`` [rad]."""
    return (x_m + d_m * math.cos(yaw_rad), y_m + d_m * math.sin(yaw_rad))


def front_bumper_xy(state, vehicle) -> tuple[float, float]:
    """Front bumper centre [m] of a car (a :class:`~lcs_sumo.core.vehicle.VehicleSpec`) whose
    ``state`` (EgoState) is at the rear axle: the point ``moveToXY`` places."""
    return ahead_xy(state.x_m, state.y_m, state.yaw_rad, vehicle.rear_to_front_m)


def box_centre_xy(state, vehicle) -> tuple[float, float]:
    """Box centre [m] of a car whose ``state`` (EgoState) is at the rear axle."""
    return ahead_xy(state.x_m, state.y_m, state.yaw_rad, vehicle.rear_to_centre_m)


def world_to_ego(xy_m: np.ndarray, x_m: float, y_m: float, yaw_rad: float) -> np.ndarray:
    """Points (N, 2) in network coordinates [m] -> ego frame (x forward, y left) [m]."""
    c, s = math.cos(yaw_rad), math.sin(yaw_rad)
    d = np.asarray(xy_m, dtype=np.float64) - (x_m, y_m)
    dx, dy = d[..., 0], d[..., 1]
    out = np.empty(d.shape)  # filled per column: cheaper than np.stack on small arrays
    out[..., 0] = c * dx + s * dy
    out[..., 1] = -s * dx + c * dy
    return out


def ego_to_world(xy_m: np.ndarray, x_m: float, y_m: float, yaw_rad: float) -> np.ndarray:
    """Points (N, 2) in the ego frame [m] -> network coordinates [m]."""
    c, s = math.cos(yaw_rad), math.sin(yaw_rad)
    p = np.asarray(xy_m, dtype=np.float64)
    px, py = p[..., 0], p[..., 1]
    out = np.empty(p.shape[:-1] + (2,))
    out[..., 0] = x_m + c * px - s * py
    out[..., 1] = y_m + s * px + c * py
    return out
