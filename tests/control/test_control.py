"""Controller tests: PID tracker alone, bicycle limits, and a pure-python closed loop."""

from __future__ import annotations

import math

import numpy as np
import pytest

from lcs_sumo.control import (
    BicycleConfig,
    KinematicBicycle,
    PIDTracker,
    TrackerConfig,
    TwoStageController,
    aim_index,
    target_speed_mps,
)
from lcs_sumo.core.errors import ConfigValueError, ControlInputError
from lcs_sumo.core.geometry import (
    ego_to_world,
    front_bumper_xy,
    nav_deg_to_yaw,
    world_to_ego,
    yaw_to_nav_deg,
)
from lcs_sumo.core.driving import Waypoints
from lcs_sumo.core.snapshot import EgoState
from lcs_sumo.core.vehicle import VehicleSpec

DT = 0.05


def straight_speed_wps(v_mps: float) -> np.ndarray:
    t = 0.25 * np.arange(1, 11)
    return np.stack([v_mps * t, np.zeros(10)], axis=1)


def arc_path(radius_m: float, left: bool, n: int = 20) -> np.ndarray:
    """Ego-frame points 1 m apart on a circle tangent to the x axis at the origin."""
    s = np.arange(1, n + 1, dtype=float)
    ang = s / radius_m
    y = radius_m * (1 - np.cos(ang))
    return np.stack([radius_m * np.sin(ang), y if left else -y], axis=1)


def test_straight_path_gives_zero_steer():
    tr = PIDTracker()
    path = np.stack([np.arange(1, 21, dtype=float), np.zeros(20)], axis=1)
    for _ in range(10):
        steer, _ = tr.track(path, straight_speed_wps(5.0), 5.0, DT)
    assert abs(steer) < 1e-9


def test_left_curve_positive_right_curve_negative():
    left, _ = PIDTracker().track(arc_path(20.0, True), straight_speed_wps(5), 5.0, DT)
    right, _ = PIDTracker().track(arc_path(20.0, False), straight_speed_wps(5), 5.0, DT)
    assert left > 0.01 and right < -0.01
    assert left == pytest.approx(-right)


def test_aim_index_rule():
    c = TrackerConfig()
    assert aim_index(0.0, c) == 24  # clipped low: 2.4 m
    assert aim_index(100.0, c) == 105  # clipped high: 10.5 m
    v = 40 / 3.6  # 40 km/h -> 0.9755 * 40 + 1.915 = 40.935
    assert aim_index(v, c) == 40
    tr = PIDTracker()
    tr.track(arc_path(15.0, True), straight_speed_wps(v), v, DT)
    assert math.hypot(tr.last["aim_x_m"], tr.last["aim_y_m"]) == pytest.approx(4.0, abs=0.1)


def test_target_speed_definition():
    wps = straight_speed_wps(8.0)
    assert target_speed_mps(wps, TrackerConfig()) == pytest.approx(8.0)


def test_brakes_when_target_collapses_or_too_fast():
    tr = PIDTracker()
    _, a = tr.track(arc_path(50, True), np.zeros((10, 2)), 5.0, DT)
    assert a == -TrackerConfig().brake_decel_mps2
    _, a = PIDTracker().track(arc_path(50, True), straight_speed_wps(5.0), 5.6, DT)
    assert a == -TrackerConfig().brake_decel_mps2  # 5.6 / 5 > 1.1
    _, a = PIDTracker().track(arc_path(50, True), straight_speed_wps(5.0), 3.0, DT)
    assert a > 0


def test_creeps_out_of_the_standstill_trap_only_when_the_far_path_says_go():
    """Near speed points under the brake threshold (0.36 m/s), 3 m planned in 2.5 s: creep at
    1 m/s instead of braking forever; a plan that stays put, or a moving ego, still brakes."""
    slow = np.stack([np.array([0.09, 0.18, 0.27, 0.5, 0.8, 1.2, 1.6, 2.1, 2.5, 3.0]),
                     np.zeros(10)], axis=1)
    assert target_speed_mps(slow, TrackerConfig()) < TrackerConfig().brake_speed_mps
    tr = PIDTracker()
    _, a = tr.track(arc_path(50, True), slow, 0.0, DT)
    assert a > 0 and tr.last["creep"] == 1.0 and tr.last["target_speed_mps"] == 1.0
    stay = slow * (1.5 / 3.0)  # 1.5 m in 2.5 s: under creep_far_m
    _, a = PIDTracker().track(arc_path(50, True), stay, 0.0, DT)
    assert a == -TrackerConfig().brake_decel_mps2
    _, a = PIDTracker().track(arc_path(50, True), slow, 2.0, DT)  # moving: brake as before
    assert a == -TrackerConfig().brake_decel_mps2
    off = PIDTracker(TrackerConfig(creep_far_m=0.0))
    _, a = off.track(arc_path(50, True), slow, 0.0, DT)
    assert a == -TrackerConfig().brake_decel_mps2


def test_bad_inputs_raise():
    tr = PIDTracker()
    with pytest.raises(ControlInputError, match="expected path_m"):
        tr.track(np.zeros((20, 3)), straight_speed_wps(1), 1.0, DT)
    with pytest.raises(ControlInputError, match="expected dt_s > 0"):
        tr.track(arc_path(10, True), straight_speed_wps(1), 1.0, 0.0)
    with pytest.raises(ConfigValueError, match="expected wheelbase_m > 0"):
        BicycleConfig(vehicle=VehicleSpec(wheelbase_m=0.0))
    with pytest.raises(ConfigValueError, match="expected wheelbase"):
        VehicleSpec(length_m=3.0, wheelbase_m=2.7, front_overhang_m=0.95)
    car = VehicleSpec()
    assert car.rear_overhang_m + car.rear_to_front_m == pytest.approx(car.length_m)
    assert car.rear_to_centre_m == pytest.approx(car.length_m / 2 - car.rear_overhang_m)


def test_bicycle_limits():
    cfg = BicycleConfig()
    bike = KinematicBicycle(cfg)
    s = EgoState(0.0, 0.0, 0.0, 10.0, 0.0)
    n = bike.step(s, steer_rad=1.0, accel_mps2=100.0, dt_s=DT)
    assert n.steer_rad == pytest.approx(cfg.max_steer_rate_radps * DT)
    assert n.speed_mps == pytest.approx(10.0 + cfg.max_accel_mps2 * DT)
    n = bike.step(s, steer_rad=0.0, accel_mps2=-100.0, dt_s=DT)
    assert n.speed_mps == pytest.approx(10.0 - cfg.max_brake_mps2 * DT)
    for _ in range(200):  # steer saturates at the max angle; speed never reverses
        s = bike.step(s, 5.0, -100.0, DT)
    assert s.steer_rad == pytest.approx(cfg.max_steer_rad)
    assert s.speed_mps == 0.0
    x0 = s.x_m
    s = bike.step(s, 0.0, -5.0, DT)
    assert s.x_m == x0 and s.speed_mps == 0.0


def test_bicycle_turns_left_with_positive_steer():
    bike = KinematicBicycle()
    s = EgoState(0.0, 0.0, 0.0, 5.0, 0.3)
    for _ in range(20):
        s = bike.step(s, 0.3, 0.0, DT)
    assert s.yaw_rad > 0.1 and s.y_m > 0.1


def _waypoints_on_circle(state: EgoState, radius_m: float, v_mps: float) -> Waypoints:
    """Reference: CCW circle of radius R about the origin; waypoints ahead of the ego."""
    phi = math.atan2(state.y_m, state.x_m)
    s_ahead = np.arange(1, 21, dtype=float)
    ang = phi + s_ahead / radius_m
    path_w = np.stack([radius_m * np.cos(ang), radius_m * np.sin(ang)], axis=1)
    t = 0.25 * np.arange(1, 11)
    ang_v = phi + v_mps * t / radius_m
    spd_w = np.stack([radius_m * np.cos(ang_v), radius_m * np.sin(ang_v)], axis=1)
    ex, ey, yaw = state.x_m, state.y_m, state.yaw_rad
    return Waypoints(world_to_ego(path_w, ex, ey, yaw), world_to_ego(spd_w, ex, ey, yaw))


@pytest.mark.parametrize("v_target", [4.0, 10.0])
def test_closed_loop_follows_circular_arc(v_target):
    radius = 40.0
    ctl = TwoStageController(PIDTracker(), KinematicBicycle())
    # start 1.5 m outside the circle, tangent (heading north at the +x point), at rest
    s = EgoState(radius + 1.5, 0.0, math.pi / 2, 0.0, 0.0)
    errors, speeds, accels = [], [], []
    for _ in range(int(40 / DT)):
        s, a = ctl.step(s, _waypoints_on_circle(s, radius, v_target), DT)
        errors.append(abs(math.hypot(s.x_m, s.y_m) - radius))
        speeds.append(s.speed_mps)
        accels.append(a)
    tail = int(10 / DT)
    assert max(errors[-tail:]) < 0.15, max(errors[-tail:])
    assert abs(np.mean(speeds[-tail:]) - v_target) < 0.1 * v_target
    assert min(accels) >= -BicycleConfig().max_brake_mps2 - 1e-9
    assert max(accels) <= BicycleConfig().max_accel_mps2 + 1e-9


def test_closed_loop_stops_when_speed_waypoints_collapse():
    ctl = TwoStageController()
    s = EgoState(0.0, 0.0, 0.0, 8.0, 0.0)
    path = np.stack([np.arange(1, 21, dtype=float), np.zeros(20)], axis=1)
    wps = Waypoints(path, np.zeros((10, 2)))
    for _ in range(int(5 / DT)):
        s, a = ctl.step(s, wps, DT)
        assert s.speed_mps >= 0.0
    assert s.speed_mps == 0.0


def test_geometry_conversions():
    assert yaw_to_nav_deg(0.0) == pytest.approx(90.0)  # east
    assert yaw_to_nav_deg(math.pi / 2) == pytest.approx(0.0, abs=1e-9)  # north
    assert yaw_to_nav_deg(math.pi) == pytest.approx(270.0)  # west
    assert yaw_to_nav_deg(-math.pi / 2) == pytest.approx(180.0)  # south
    for yaw in (-3.0, -1.0, 0.0, 0.5, 2.9):
        assert nav_deg_to_yaw(yaw_to_nav_deg(yaw)) == pytest.approx(yaw)
    fx, fy = front_bumper_xy(EgoState(1.0, 2.0, math.pi / 2, 0.0), VehicleSpec(4.6, 1.9, 2.7, 0.9))
    assert (fx, fy) == pytest.approx((1.0, 5.6))
    pts = np.array([[3.0, 4.0], [-1.0, 2.0]])
    ego = world_to_ego(pts, 1.0, 1.0, 0.7)
    assert ego_to_world(ego, 1.0, 1.0, 0.7) == pytest.approx(pts)
    assert world_to_ego(np.array([[1.0, 3.0]]), 1.0, 1.0, math.pi / 2) == pytest.approx(
        np.array([[2.0, 0.0]]))
