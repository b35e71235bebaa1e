"""One closed-loop episode: act, control, simulate and observe, score, check termination.

This is the package's only step loop: evaluation drives it through :func:`run_episode`,
data collection adds callbacks (lcs_sumo.evaluate.callbacks) that sample, label and
perturb, and :class:`Episode` lets an outside agent step it. The driver is asked every
``decision_every`` steps; its last waypoints are reused in between.
Any SUMO failure surfaces as :class:`lcs_sumo.core.errors.SimulationError` (the runner records it
as "Crashed: ..."); a route that fails is a normal result with status "Failed: <reason>".
"""

from __future__ import annotations

import math
import time
from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from dataclasses import dataclass
from typing import Any

import numpy as np

from lcs_sumo.core.commands import NAV_DISTANCE, NAV_FAR_M, Command
from lcs_sumo.core.errors import LcsError, SimulationError
from lcs_sumo.core.driving import Driver, Observation, Waypoints
from lcs_sumo.core.records import TRACE_COLUMNS, EpisodeResult
from lcs_sumo.core.snapshot import EgoState, Snapshot
from lcs_sumo.evaluate.callbacks import EpisodeCallback, FrameCapture
from lcs_sumo.routes.priors import tag_events


#: The phases of one step, timed: the BEV raster, the driver's decision (the model), the
#: tracker and motion model, SUMO's own simulationStep, the rest of the world step (moving
#: the ego, reading actors, projecting onto the route), the monitors (judges), the trace
#: row, and the callbacks (frame capture, data collection).
PHASES = ("bev", "driver", "control", "sumo_step", "world", "monitors", "records", "callbacks")


@dataclass(frozen=True)
class EpisodeConfig:
    """dt_s [s] simulation step; decision_every: steps per driver call; time_cap_s [s]
    overrides the route's cap; capture_frames keeps BEV frames every frame_every steps, only
    the last frame_window_s [s] of them when set (a 500 s route would hold ~180 MB otherwise);
    density overrides the route's traffic density ('none' = no background traffic);
    driver_bev False hands the driver a blank BEV (a privileged driver that never reads it
    then costs no rendering; callbacks still get the real one from Episode.bev()); a driver
    whose ``reads_bev`` is False gets the blank one whatever driver_bev says. sumo: the SUMO
    backend of the world (WorldConfig.sumo; the runner and collector keep "libsumo")."""

    dt_s: float = 0.05
    decision_every: int = 1
    time_cap_s: float | None = None
    capture_frames: bool = False
    frame_every: int = 2
    frame_window_s: float | None = None
    density: str | None = None
    pedestrians: bool = True
    scenarios: bool = True
    driver_bev: bool = True
    sumo: str = "libsumo"

    def __post_init__(self) -> None:
        from lcs_sumo.world.sumo_api import check_backend

        check_backend(self.sumo)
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

    return WorldConfig(step_length_s=config.dt_s, vehicle=controller.motion.vehicle,
                       density=config.density, pedestrians=config.pedestrians,
                       scenarios=config.scenarios, sumo=config.sumo)


@contextmanager
def _sumo_errors() -> Iterator[None]:
    """SUMO's exceptions (libsumo's or traci's) become SimulationError; a driver/controller
    bug keeps its type."""
    from lcs_sumo.world.sumo_api import is_sumo_error

    try:
        yield
    except LcsError:
        raise
    except Exception as e:
        if is_sumo_error(e):
            raise SimulationError(str(e)) from e
        raise


class Episode:
    """One closed-loop episode, stepped by :func:`run_episode` or from outside.

    ``start()`` resets the world; each ``step(waypoints=None)`` runs the fixed sequence
    act (the driver, or the given waypoints; then ``on_decision``), control (then
    ``on_control``), simulate + observe (``world.step``), score (monitor, trace row) and
    check termination (``on_step_end``, a callback's ``stop``, the monitor, the time cap),
    until ``done``; ``finish()`` closes the world and returns the EpisodeResult.
    ``observe()`` returns the current step's Observation before acting on it (None between
    decisions), so an outside agent can drive: ``obs = ep.observe(); ep.step(agent(obs))``.

    Attributes callbacks may read: ``route``, ``plan``, ``world``, ``monitor``, ``config``,
    ``driver``; ``step_index`` (steps done), ``snapshot`` (the world now), ``route_s_m``
    [m] and ``command`` (chosen when the current step began, from the monitor's progress),
    ``observation`` (the current step's, None between decisions), ``waypoints`` (steering
    the current step), ``done`` and ``status``.
    """

    def __init__(self, route: Any, driver: Driver | None = None, config: EpisodeConfig | None = None,
                 callbacks: Sequence[EpisodeCallback] = (), bev_renderer: Any = None,
                 controller: Any = None, plan: Any = None, world_config: Any = None):
        from lcs_sumo.world.session import WorldSession

        self.wall0 = time.perf_counter()
        self.route, self.driver = route, driver
        self.config = config = config or EpisodeConfig()
        self.controller = controller or _default_controller()
        if world_config is None:
            world_config = _world_config(self.controller, config)
        elif world_config.step_length_s != config.dt_s:
            raise ValueError(f"expected world_config.step_length_s == dt_s ({config.dt_s} s), "
                             f"got {world_config.step_length_s} s")
        if bev_renderer is None:  # the raster the driver declares, else the default one
            from lcs_sumo.observe.bev import BevRenderer, BevSpec

            declared = None if driver is None else driver.observation
            bev_renderer = BevRenderer(route.net_path, None if declared is None
                                       else BevSpec.from_observation(declared))
        self.bev_renderer = bev_renderer
        #: the navigation input given (the driver's declared one; a driver that declares
        #: none, as the expert, gets the default)
        declared = None if driver is None else driver.observation
        self.navigation = (declared.navigation if declared is not None else "") or NAV_DISTANCE
        self.callbacks: list[EpisodeCallback] = []
        if config.capture_frames:  # first: later callbacks see meta["frames"] at the end
            window = None
            if config.frame_window_s is not None:
                per_frame_s = config.dt_s * config.frame_every
                window = int(math.ceil(config.frame_window_s / per_frame_s)) + 1
            self.callbacks.append(FrameCapture(config.frame_every, window))
        self.callbacks += list(callbacks)
        self.world = WorldSession(route, world_config, plan=plan)
        self.plan = self.world.plan
        if "route" in bev_renderer.spec.channels:  # the ablation observation draws the plan
            bev_renderer.set_route(self.plan.polyline_m)
        self.monitor: Any = None
        self.snapshot: Snapshot | None = None
        self.step_index = 0
        self.route_s_m = 0.0
        self.command = Command.LANEFOLLOW
        self.nav_distance_m = NAV_FAR_M
        self.observation: Observation | None = None
        self.waypoints: Waypoints | None = None
        self.done = False
        self.status: str | None = None
        self._cap_steps = 0
        self._begun = False  # on_step_start ran for the current step
        self._bev: tuple[int, np.ndarray] | None = None  # (step_index, BEV of that step)
        self._blank: np.ndarray | None = None
        self._decided: Waypoints | None = None
        self._decided_at = (0.0, 0.0, 0.0)
        self._stop: str | None = None
        self._rows: list[tuple] = []  # one TRACE_COLUMNS row per step
        self._lanes: list[str] = []
        self._result: EpisodeResult | None = None
        #: wall time [s] per phase of the loop this episode (see ``phase_ms_per_step``)
        self.phase_s: dict[str, float] = dict.fromkeys(PHASES, 0.0)

    # -- lifecycle -------------------------------------------------------------------------
    def start(self) -> Observation | None:
        """Reset the world, monitor, controller and driver; returns the first observation."""
        from lcs_sumo.world.monitors import EpisodeMonitor, MonitorConfig

        c = self.config
        with _sumo_errors():
            self.snapshot = snap = self.world.reset()
            self.monitor = EpisodeMonitor(self.plan, self.world.static, self.world.api, c.dt_s,
                                          MonitorConfig(time_cap_s=c.time_cap_s), t0_s=snap.time_s,
                                          start_s_m=snap.progress.s_m)
            self.controller.reset()
            if self.driver is not None:
                self.driver.reset(self.route)
            self._cap_steps = int(math.ceil(self.monitor.time_cap_s / c.dt_s)) + 2
            for cb in self.callbacks:
                cb.on_episode_start(self)
            return self.observe()

    def close(self) -> None:
        """Close the world (idempotent)."""
        self.world.close()

    def finish(self) -> EpisodeResult:
        """Close the world and return the result of the finished episode (built once)."""
        if self._result is not None:
            return self._result
        if not self.done:
            raise ValueError("expected a finished episode, got one running at step "
                             f"{self.step_index}")
        self.close()
        self._result = self._build_result()
        for cb in self.callbacks:
            cb.on_episode_end(self, self._result)
        return self._result

    def stop(self, status: str) -> None:
        """End the episode with ``status`` once the current step is done (call it from any
        hook of the step); it takes precedence over the monitor's verdict on that step."""
        self._stop = self._stop or status

    # -- per step --------------------------------------------------------------------------
    def bev(self) -> np.ndarray:
        """The BEV of ``snapshot``, rendered at most once per step."""
        if self._bev is None or self._bev[0] != self.step_index:
            t0 = time.perf_counter()
            self._bev = (self.step_index, self.bev_renderer.render(self.snapshot))
            self.phase_s["bev"] += time.perf_counter() - t0
        return self._bev[1]

    def _charge_callbacks(self, elapsed_s: float, bev_before_s: float) -> None:
        """Callback time, less the BEV they had rendered (Episode.bev() already charged it
        to "bev"; counted twice, a BEV-free driver's frames looked like costly callbacks)."""
        self.phase_s["callbacks"] += elapsed_s - (self.phase_s["bev"] - bev_before_s)

    def phase_ms_per_step(self) -> dict[str, float]:
        """Mean wall time [ms] per step of each phase (PHASES) so far."""
        n = max(self.step_index, 1)
        return {k: 1e3 * v / n for k, v in self.phase_s.items()}

    def observe(self) -> Observation | None:
        """Begin the current step (``on_step_start`` runs once) and return its Observation,
        or None when no decision is due (the last waypoints are held)."""
        if self.done or self.snapshot is None:
            return None
        if self._begun:
            return self.observation
        c, snap = self.config, self.snapshot
        self.route_s_m = self.monitor.progress_m
        command, self.nav_distance_m = self.plan.navigation_at(self.route_s_m, snap.ego_lane_id,
                                                                self.navigation)
        self.command = Command(command)
        t0, bev0 = time.perf_counter(), self.phase_s["bev"]
        for cb in self.callbacks:
            cb.on_step_start(self)
        self._charge_callbacks(time.perf_counter() - t0, bev0)
        self._begun = True
        self.observation = None
        if self.step_index % c.decision_every == 0 or self._decided is None:
            if c.driver_bev and (self.driver is None or self.driver.reads_bev):
                bev = self.bev()
            else:  # a privileged driver never reads it: callbacks render on demand
                if self._blank is None:
                    self._blank = np.zeros(self.bev_renderer.spec.shape, dtype=np.uint8)
                bev = self._blank
            self.observation = Observation(bev, float(snap.ego.speed_mps), self.command,
                                           Privileged(snap, self.plan, self.route, self.route_s_m,
                                                      self.step_index), self.nav_distance_m)
        return self.observation

    def step(self, waypoints: Waypoints | None = None,
             control: tuple[float, float] | None = None) -> Snapshot:
        """Run one step (see class doc) and return the new snapshot. ``waypoints`` act
        instead of the driver on a decision step (required when there is no driver);
        ``control`` = (front-wheel angle target [rad], acceleration [m/s^2]) replaces act
        and the tracker on any step: the controller's motion model applies it directly
        (``waypoints`` is then None and ``on_decision`` does not run)."""
        if self.done or self.snapshot is None:
            raise ValueError("expected a started, unfinished episode (call start())")
        if control is not None and waypoints is not None:
            raise ValueError("expected waypoints or control, got both")
        c = self.config
        with _sumo_errors():
            obs = self.observe()
            ego = self.snapshot.ego
            if control is not None:
                self.waypoints = None
                new_ego = self.controller.motion.step(ego, float(control[0]),
                                                      float(control[1]), c.dt_s)
                return self._finish_step(ego, new_ego, (new_ego.speed_mps - ego.speed_mps) / c.dt_s)
            if obs is not None:  # 1. act
                if waypoints is None:
                    if self.driver is None:
                        raise ValueError(f"expected waypoints for step {self.step_index}, "
                                         "got None and the episode has no driver")
                    t0 = time.perf_counter()
                    waypoints = self.driver.act(obs)
                    self.phase_s["driver"] += time.perf_counter() - t0
                t0, bev0 = time.perf_counter(), self.phase_s["bev"]
                for cb in self.callbacks:
                    other = cb.on_decision(self, obs, waypoints)
                    waypoints = waypoints if other is None else other
                self._charge_callbacks(time.perf_counter() - t0, bev0)
                self._decided, self._decided_at = waypoints, (ego.x_m, ego.y_m, ego.yaw_rad)
            elif waypoints is not None:
                raise ValueError(f"expected no waypoints between decisions (step "
                                 f"{self.step_index}, decision_every={c.decision_every})")
            else:  # held waypoints, seen from where the ego is now
                waypoints = _reframe(self._decided, self._decided_at, ego)
            self.waypoints = waypoints
            t0 = time.perf_counter()
            new_ego, accel = self.controller.step(ego, waypoints, c.dt_s)  # 2. control
            self.phase_s["control"] += time.perf_counter() - t0
            return self._finish_step(ego, new_ego, accel)

    def _finish_step(self, ego: EgoState, new_ego: EgoState, accel: float) -> Snapshot:
        """Steps 2 (``on_control``) to 5 of :meth:`step` for the controlled state ``new_ego``."""
        ph, clock = self.phase_s, time.perf_counter
        t0, bev0 = clock(), ph["bev"]
        for cb in self.callbacks:
            other = cb.on_control(self, new_ego)
            new_ego = new_ego if other is None else other
        t1 = clock()
        self._charge_callbacks(t1 - t0, bev0)
        with _sumo_errors():
            sumo0 = self.world.sumo_step_s
            snap = self.world.step(new_ego)  # 3. simulate and observe
            t2 = clock()
            sumo = self.world.sumo_step_s - sumo0
            reason = self.monitor.update(snap)  # 4. score
            t3 = clock()
            self._record(ego, new_ego, accel, snap)
            t4, bev0 = clock(), ph["bev"]
            self.snapshot, self.step_index, self._begun = snap, self.step_index + 1, False
            for cb in self.callbacks:  # 5. check termination
                cb.on_step_end(self, snap, reason)
            self._charge_callbacks(clock() - t4, bev0)
            ph["sumo_step"] += sumo
            ph["world"] += (t2 - t1) - sumo
            ph["monitors"] += t3 - t2
            ph["records"] += t4 - t3
            status = self._stop or end_status(reason, self.monitor.rc)
            if status is None and self.step_index >= self._cap_steps:
                self.monitor.end("route_timeout", snap, f"cap {self.monitor.time_cap_s:.0f} s")
                status = "Failed: route_timeout"
            if status is not None:
                self.done, self.status = True, status
            return snap

    def _record(self, ego: EgoState, new_ego: EgoState, accel: float, snap: Snapshot) -> None:
        m, dt = self.monitor, self.config.dt_s
        yaw_rate = (((new_ego.yaw_rad - ego.yaw_rad + math.pi) % (2 * math.pi)) - math.pi) / dt
        self._rows.append((snap.time_s, new_ego.x_m, new_ego.y_m, new_ego.yaw_rad,
                           new_ego.speed_mps, accel, new_ego.speed_mps * yaw_rate, yaw_rate,
                           int(self.command), m.progress_m, snap.bg_mean_speed_mps,
                           1 if m.on_route else 0))
        self._lanes.append(snap.ego_lane_id)

    def _build_result(self) -> EpisodeResult:
        from lcs_sumo.towns import is_held_out

        route, config, monitor, steps = self.route, self.config, self.monitor, self.step_index
        cols = list(zip(*self._rows)) if self._rows else [()] * len(TRACE_COLUMNS)
        ints = ("command", "on_route_lanes")
        trace = {k: np.asarray(v, dtype=np.int64 if k in ints else np.float64)
                 for k, v in zip(TRACE_COLUMNS, cols)}
        meta = {"density": config.density or route.density, "seed": int(route.seed),
                "split": route.split, "held_out": bool(_held_out(is_held_out, route.town)),
                "time_cap_s": monitor.time_cap_s, "decision_every": config.decision_every,
                "params": dict(route.params or {}), "lanes": self._lanes,
                "phase_ms_per_step": self.phase_ms_per_step()}
        return EpisodeResult(
            route_id=route.route_id, town=route.town, scenario=route.scenario, status=self.status,
            rc=float(monitor.rc), route_length_m=float(self.plan.length_m),
            distance_driven_m=float(monitor.distance_m),
            distance_outside_lanes_m=float(monitor.outside_m),
            infractions=list(monitor.infractions),
            events=tag_events(monitor.outcomes(), self.plan, route.town),
            latency_ms=[] if self.driver is None else [float(x) for x in self.driver.latency_ms],
            sim_time_s=float(steps * config.dt_s), wall_time_s=time.perf_counter() - self.wall0,
            steps=steps, meta=meta, trace=trace)


def run_episode(route: Any, driver: Driver, config: EpisodeConfig | None = None,
                bev_renderer: Any = None, controller: Any = None, plan: Any = None,
                callbacks: Sequence[EpisodeCallback] = (), world_config: Any = None
                ) -> EpisodeResult:
    """Drive ``route`` with ``driver`` until completion, a terminal infraction, a callback's
    stop or the cap. ``world_config`` replaces the WorldConfig built from ``config`` and the
    controller (its step length must equal config.dt_s)."""
    ep = Episode(route, driver, config, callbacks, bev_renderer, controller, plan, world_config)
    try:
        ep.start()
        while not ep.done:
            ep.step()
    finally:
        ep.close()
    return ep.finish()


def _held_out(fn: Any, town: str) -> bool:
    try:
        return fn(town)
    except LcsError:
        return False
