"""One closed-loop episode: observe, act, control, simulate, monitor, in that fixed order.

The driver is asked every ``decision_every`` steps; its last waypoints are reused in between.
Any SUMO failure surfaces as :class:`lcs_sumo.core.errors.SimulationError` (the runner records it
as "Crashed: ..."); a route that fails is a normal result with status "Failed: <reason>".
"""

from __future__ import annotations

import math
import time
from collections import deque
from dataclasses import dataclass
from typing import Any

import numpy as np

from lcs_sumo.core.commands import Command
from lcs_sumo.core.errors import LcsError, SimulationError
from lcs_sumo.core.driving import Observation, Waypoints
from lcs_sumo.core.records import TRACE_COLUMNS, EpisodeResult
from lcs_sumo.core.snapshot import Snapshot


@dataclass(frozen=True)
class EpisodeConfig:
    """dt_s [s] simulation step; decision_every: steps per driver call; time_cap_s [s]
    overrides the route's cap; capture_frames keeps BEV frames every frame_every steps, only
    the last frame_window_s [s] of them when set (a 500 s route would hold ~180 MB otherwise);
    density overrides the route's traffic density ('none' = no background traffic)."""

    dt_s: float = 0.05
    decision_every: int = 1
    time_cap_s: float | None = None
    capture_frames: bool = False
    frame_every: int = 2
    frame_window_s: float | None = None
    density: str | None = None
    pedestrians: bool = True
    scenarios: bool = True

    def __post_init__(self) -> None:
        if not (isinstance(self.decision_every, int) and self.decision_every >= 1):
            raise ValueError(f"expected decision_every >= 1, got {self.decision_every!r}")
        if not (isinstance(self.frame_every, int) and self.frame_every >= 1):
            raise ValueError(f"expected frame_every >= 1, got {self.frame_every!r}")
        if not (self.dt_s > 0):
            raise ValueError(f"expected dt_s > 0, got {self.dt_s!r}")


@dataclass(frozen=True)
class Privileged:
    """What the expert may see besides the BEV: the live snapshot, the route plan, progress."""

    snapshot: Snapshot
    plan: Any
    route: Any
    route_s_m: float
    step: int


def end_status(reason: str | None, rc: float) -> str | None:
    """The status an episode ends with after a step, or None while it goes on: a terminal
    infraction ("Failed: <reason>") first, then route completion (RC 100, "Completed")."""
    if reason is not None:
        return f"Failed: {reason}"
    return "Completed" if rc >= 100.0 else None


def _reframe(wp: Waypoints, pose: tuple[float, float, float], ego: Any) -> Waypoints:
    """Waypoints decided at ``pose`` (x [m], y [m], yaw [rad]) in the current ego frame."""
    from lcs_sumo.core.geometry import ego_to_world, world_to_ego

    # both sets in one pair of transforms (every point is transformed on its own: same numbers)
    pts = np.concatenate([np.asarray(wp.path_m, dtype=np.float64),
                          np.asarray(wp.speed_m, dtype=np.float64)])
    moved = world_to_ego(ego_to_world(pts, *pose), ego.x_m, ego.y_m, ego.yaw_rad)
    n = len(wp.path_m)
    return Waypoints(moved[:n], moved[n:])


def _default_controller() -> Any:
    from lcs_sumo.control import TwoStageController

    return TwoStageController()


def _world_config(controller: Any, config: EpisodeConfig) -> Any:
    from lcs_sumo.world.session import WorldConfig

    wheelbase = getattr(getattr(getattr(controller, "motion", None), "config", None), "wheelbase_m", 2.7)
    return WorldConfig(step_length_s=config.dt_s, wheelbase_m=float(wheelbase),
                       density=config.density, pedestrians=config.pedestrians,
                       scenarios=config.scenarios)


def run_episode(route: Any, driver: Any, config: EpisodeConfig | None = None,
                bev_renderer: Any = None, controller: Any = None, plan: Any = None) -> EpisodeResult:
    """Drive ``route`` with ``driver`` until completion, a terminal infraction or the cap."""
    from lcs_sumo.towns import is_held_out
    from lcs_sumo.world.monitors import EpisodeMonitor, MonitorConfig
    from lcs_sumo.world.session import WorldSession

    config = config or EpisodeConfig()
    controller = controller or _default_controller()
    if bev_renderer is None:
        from lcs_sumo.observe.bev import BevRenderer

        bev_renderer = BevRenderer(route.net_path)
    wall0 = time.perf_counter()
    world = WorldSession(route, _world_config(controller, config), plan=plan)
    plan = world.plan
    rows: list[tuple] = []  # one TRACE_COLUMNS row per step, split into columns at the end
    edges_seen: list[str] = []
    frames: Any = []
    if config.capture_frames and config.frame_window_s is not None:
        frames = deque(maxlen=int(math.ceil(config.frame_window_s / (config.dt_s * config.frame_every))) + 1)
    status, steps = "Failed: route_timeout", 0
    try:
        snap = world.reset()
        monitor = EpisodeMonitor(plan, world.static, world.libsumo, config.dt_s,
                                 MonitorConfig(time_cap_s=config.time_cap_s), t0_s=snap.time_s)
        if hasattr(controller, "reset"):
            controller.reset()
        driver.reset(route)
        ego = snap.ego
        waypoints = None
        cap_steps = int(math.ceil(monitor.time_cap_s / config.dt_s)) + 2
        for step in range(cap_steps):
            route_s = monitor.progress_m
            command = plan.command_at(route_s)
            decide = step % config.decision_every == 0 or waypoints is None
            grab = config.capture_frames and step % config.frame_every == 0
            if decide or grab:
                bev = bev_renderer.render(snap)
            if decide:  # 1. observe, 2. act
                obs = Observation(bev, float(ego.speed_mps), Command(command),
                                  Privileged(snap, plan, route, route_s, step))
                decided = driver.act(obs)
                waypoints, decided_at = decided, (ego.x_m, ego.y_m, ego.yaw_rad)
            elif config.decision_every > 1:  # held waypoints, seen from where the ego is now
                waypoints = _reframe(decided, decided_at, ego)
            if grab:
                frames.append({"step": step, "t": snap.time_s, "bev": bev, "command": int(command),
                               "speed_mps": float(ego.speed_mps),
                               "path_m": np.asarray(waypoints.path_m).copy()})
            new_ego, accel = controller.step(ego, waypoints, config.dt_s)  # 3. control
            snap = world.step(new_ego)  # 4. simulate
            reason = monitor.update(snap)  # 5. monitor
            yaw_rate = (((new_ego.yaw_rad - ego.yaw_rad + math.pi) % (2 * math.pi)) - math.pi) / config.dt_s
            ex = snap.extra
            row = (snap.time_s, new_ego.x_m, new_ego.y_m, new_ego.yaw_rad, new_ego.speed_mps,
                   accel, new_ego.speed_mps * yaw_rate, yaw_rate, int(command), monitor.progress_m,
                   ex["bg_mean_speed_mps"], 1 if monitor.on_route else 0)
            rows.append(row)
            edges_seen.append(snap.ego_lane_id)
            ego = new_ego
            steps = step + 1
            status = end_status(reason, monitor.rc)
            if status is not None:
                break
        else:
            monitor._end("route_timeout", snap, f"cap {monitor.time_cap_s:.0f} s")
            status = "Failed: route_timeout"
    except LcsError:
        raise
    except Exception as e:  # a driver/controller bug is not a SUMO crash: keep its type
        if type(e).__module__.startswith("libsumo"):
            raise SimulationError(str(e)) from e
        raise
    finally:
        world.close()
    cols = list(zip(*rows)) if rows else [()] * len(TRACE_COLUMNS)
    trace = {k: np.asarray(v, dtype=np.float64 if k not in ("command", "on_route_lanes") else np.int64)
             for k, v in zip(TRACE_COLUMNS, cols)}
    meta = {"density": config.density or route.density, "seed": int(route.seed),
            "split": route.split, "held_out": bool(_held_out(is_held_out, route.town)),
            "time_cap_s": monitor.time_cap_s, "decision_every": config.decision_every,
            "params": dict(getattr(route, "params", {}) or {}), "lanes": edges_seen}
    if config.capture_frames:
        meta["frames"] = list(frames)
    result = EpisodeResult(
        route_id=route.route_id, town=route.town, scenario=route.scenario, status=status,
        rc=float(monitor.rc), route_length_m=float(plan.length_m),
        distance_driven_m=float(monitor.distance_m),
        distance_outside_lanes_m=float(monitor.outside_m), infractions=list(monitor.infractions),
        events=monitor.outcomes(), latency_ms=[float(x) for x in getattr(driver, "latency_ms", []) or []],
        sim_time_s=float(steps * config.dt_s), wall_time_s=time.perf_counter() - wall0,
        steps=steps, meta=meta, trace=trace)
    return result


def _held_out(fn: Any, town: str) -> bool:
    try:
        return fn(town)
    except LcsError:
        return False
