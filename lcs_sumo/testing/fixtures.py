"""Helpers for closed-loop tests and driver authors: a fixture network, routes, simple drivers.

``RouteFollowDriver`` follows the route centreline at a constant speed (privileged, ignores
everyone); ``FixedWaypointsDriver`` replays fixed ego-frame waypoints, optionally only after a
route progress, so a test can steer the ego into a wrong exit, off the road or into a car.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path
from typing import Any

import numpy as np

from lcs_sumo.core.driving import N_PATH, N_SPEED, SPEED_DT_S, Driver, Observation, Waypoints
from lcs_sumo.core.snapshot import EgoState


def build_grid_net(out_dir: str | Path, name: str = "grid", lanes: int = 2, length_m: float = 100.0,
                   number: int = 3, extra: tuple[str, ...] = ()) -> Path:
    """A netgenerate grid: junction ids A0.. (x = letter*length, y = digit*length), edges
    like 'A0A1' (A0 -> A1, northwards); lane 0 is the rightmost; signals at every junction."""
    out = Path(out_dir) / f"{name}.net.xml"
    exe = os.path.join(os.path.dirname(sys.executable), "netgenerate")
    cmd = [exe if os.path.exists(exe) else "netgenerate", "--grid", "--grid.number", str(number),
           "--grid.length", str(length_m), "--default.lanenumber", str(lanes),
           "--default.lanewidth", "3.2", "--tls.guess", "--tls.guess.threshold", "0",
           "--no-turnarounds", "--seed", "1", "-o", str(out), *extra]
    subprocess.run(cmd, check=True, capture_output=True)
    return out


def fixture_route(net_path: str | Path, edges: tuple[str, ...], scenario: str = "none",
                  density: str = "none", seed: int = 1, params: dict | None = None,
                  route_id: str = "fixture") -> Any:
    """A RouteSpec on an explicit network (town 'fixture')."""
    from lcs_sumo.routes.suite import RouteSpec

    return RouteSpec(route_id=route_id, town="fixture", edges=tuple(edges), scenario=scenario,
                     density=density, seed=seed, split="eval", params=dict(params or {}),
                     net=str(net_path))


def centreline_state(plan: Any, s_m: float, speed: float, lateral_m: float = 0.0) -> EgoState:
    """An ego state on the route plan's centreline at progress ``s_m`` [m], heading along it,
    ``lateral_m`` to its left: what a test places the ego at to pose a scene."""
    import math

    p, s = plan.polyline_m, plan.s_m
    x, y = np.interp(s_m, s, p[:, 0]), np.interp(s_m, s, p[:, 1])
    x2, y2 = np.interp(s_m + 1, s, p[:, 0]), np.interp(s_m + 1, s, p[:, 1])
    yaw = math.atan2(y2 - y, x2 - x)
    return EgoState(float(x - lateral_m * math.sin(yaw)), float(y + lateral_m * math.cos(yaw)),
                    yaw, speed)


def speed_waypoints(speed_mps: float) -> np.ndarray:
    """(10, 2) speed waypoints for a constant speed straight ahead."""
    t = np.arange(1, N_SPEED + 1) * SPEED_DT_S
    return np.stack([t * speed_mps, np.zeros(N_SPEED)], axis=1)


def arc_path(curvature_per_m: float, spacing_m: float = 1.0) -> np.ndarray:
    """(20, 2) ego-frame path along a circle of signed curvature [1/m] (positive = left)."""
    s = np.arange(1, N_PATH + 1) * spacing_m
    k = curvature_per_m
    if abs(k) < 1e-9:
        return np.stack([s, np.zeros(N_PATH)], axis=1)
    return np.stack([np.sin(k * s) / k, (1.0 - np.cos(k * s)) / k], axis=1)


class RouteFollowDriver(Driver):
    """Follows the route centreline (plus a lateral offset [m], left positive) at speed_mps."""

    def __init__(self, speed_mps: float = 8.0, offset_m: float = 0.0, offset_from_s: float = 0.0):
        self.speed_mps, self.offset_m, self.offset_from_s = speed_mps, offset_m, offset_from_s
        self.calls = 0

    def reset(self, route: Any) -> None:
        self.calls = 0

    def _route_path(self, obs: Observation, offset_m: float) -> np.ndarray:
        from lcs_sumo.core.geometry import world_to_ego

        pr = obs.privileged
        ego, plan = pr.snapshot.ego, pr.plan
        s = pr.route_s_m + np.arange(1, N_PATH + 3, dtype=np.float64)
        pts = np.stack([np.interp(s, plan.s_m, plan.polyline_m[:, i]) for i in (0, 1)], axis=1)
        if offset_m:
            d = np.gradient(pts, axis=0)
            d /= np.maximum(np.linalg.norm(d, axis=1, keepdims=True), 1e-9)
            pts = pts + offset_m * np.stack([-d[:, 1], d[:, 0]], axis=1)
        path = world_to_ego(pts, ego.x_m, ego.y_m, ego.yaw_rad)
        return path[path[:, 0] > 0.5][:N_PATH] if (path[:, 0] > 0.5).sum() >= N_PATH else path[:N_PATH]

    def act(self, obs: Observation) -> Waypoints:
        self.calls += 1
        off = self.offset_m if obs.privileged.route_s_m >= self.offset_from_s else 0.0
        return Waypoints(self._route_path(obs, off), speed_waypoints(self.speed_mps))


class FixedWaypointsDriver(RouteFollowDriver):
    """Fixed ego-frame path (20, 2) [m] once route progress >= from_s [m]; before, follows
    the route. Speed waypoints for a constant speed_mps."""

    def __init__(self, path_m: np.ndarray, speed_mps: float = 8.0, from_s: float = 0.0):
        super().__init__(speed_mps)
        self.path_m, self.from_s = np.asarray(path_m, dtype=np.float64), from_s
        self.latency_ms: list[float] = []

    def act(self, obs: Observation) -> Waypoints:
        self.calls += 1
        self.latency_ms.append(0.0)
        if obs.privileged.route_s_m >= self.from_s:
            return Waypoints(self.path_m, speed_waypoints(self.speed_mps))
        return Waypoints(self._route_path(obs, 0.0), speed_waypoints(self.speed_mps))


class WorldPathDriver(RouteFollowDriver):
    """Follows the route until progress from_s [m], then a fixed world polyline (K, 2) [m]
    (e.g. the lanes of a wrong exit) at speed_mps."""

    def __init__(self, points_m: np.ndarray, speed_mps: float = 8.0, from_s: float = 0.0):
        super().__init__(speed_mps)
        pts = np.asarray(points_m, dtype=np.float64)
        seg = np.hypot(*np.diff(pts, axis=0).T)
        s = np.concatenate([[0.0], np.cumsum(seg)])
        grid = np.arange(0.0, s[-1], 0.5)
        self.points = np.stack([np.interp(grid, s, pts[:, i]) for i in (0, 1)], axis=1)
        self.from_s = from_s
        self.active = False

    def reset(self, route: Any) -> None:
        super().reset(route)
        self.active = False

    def act(self, obs: Observation) -> Waypoints:
        from lcs_sumo.core.geometry import world_to_ego

        self.calls += 1
        self.active = self.active or obs.privileged.route_s_m >= self.from_s
        if not self.active:
            return Waypoints(self._route_path(obs, 0.0), speed_waypoints(self.speed_mps))
        ego = obs.privileged.snapshot.ego
        local = world_to_ego(self.points, ego.x_m, ego.y_m, ego.yaw_rad)
        ahead = local[local[:, 0] > 1.0]
        i0 = int(np.argmin(np.hypot(*local.T)))
        pts = local[i0:][local[i0:, 0] > 0.5][::2]
        if len(pts) < N_PATH:  # extend straight past the polyline's end
            last = pts[-1] if len(pts) else (ahead[-1] if len(ahead) else np.array([1.0, 0.0]))
            extra = last + np.arange(1, N_PATH + 1)[:, None] * np.array([1.0, 0.0])
            pts = np.concatenate([pts, extra])[:N_PATH] if len(pts) else extra
        return Waypoints(pts[:N_PATH], speed_waypoints(self.speed_mps))
