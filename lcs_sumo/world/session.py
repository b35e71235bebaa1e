"""One SUMO simulation with a physically placed ego: the closed-loop world.

The ego is a SUMO vehicle that SUMO never drives: each step the harness places its front
bumper with ``moveToXY(keepRoute=2)`` (so it may leave its route and the road), then SUMO
moves everyone else. Every SUMO call goes through one API object (lcs_sumo.world.sumo_api):
libsumo by default, which holds one simulation per process, so a second live libsumo
session in the same process is refused instead of silently replacing the first
(docs/DESIGN.md); ``sumo="traci"`` or ``"auto"`` give further sessions a traci connection each.
"""

from __future__ import annotations

import math
import os
import sys
import time
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from lcs_sumo.core.errors import LcsError, SimulationError, require_positive
from lcs_sumo.core.projection import RouteProjector
from lcs_sumo.core.snapshot import Actors, EgoState, RouteProgress, Snapshot, StopLine
from lcs_sumo.core.vehicle import EGO_VEHICLE, VehicleSpec
from lcs_sumo.world.static import StaticNet, build_static

if TYPE_CHECKING:
    from lcs_sumo.routes.plan import RoutePlan
    from lcs_sumo.routes.suite import RouteSpec

EGO_ID = "ego"
#: A start further along than a quarter of the route leaves at least this much of it [m].
START_LEFT_M = 30.0
#: Id prefix of scenario actors (lcs_sumo.world.scenario_actors): not background traffic.
SCENARIO_ID_PREFIX = "scn_"


@dataclass(frozen=True)
class WorldConfig:
    """Simulation and ego parameters.

    vehicle: the ego's dimensions (the motion model's VehicleSpec); the reference point is the
    rear axle and SUMO gets the front bumper (``vehicle.rear_to_front_m`` along the heading).
    start_offset_m: route progress [m] of the ego's rear axle at reset. actor_radius_m: actors
    within this box half-size [m] of the ego front appear in snapshots. density: override of
    route.density ('none' disables background traffic). sumo: the backend (see the field).
    """

    step_length_s: float = 0.05
    vehicle: VehicleSpec = EGO_VEHICLE
    start_offset_m: float = 3.0
    initial_speed_mps: float = 0.0
    actor_radius_m: float = 60.0
    stop_line_radius_m: float = 60.0
    match_threshold_m: float = 5.0
    time_to_teleport_s: float = 200.0
    #: SUMO's --time-to-impatience [s]: how long a car waits at a yield entry before it takes
    #: gaps by force. SUMO's default; 30 s ended one expert queue sooner but made another
    #: episode's background car force into the ego (docs/DESIGN.md)
    time_to_impatience_s: float = 180.0
    density: str | None = None
    pedestrians: bool = True
    scenarios: bool = True
    sumo_binary: str | None = None
    #: SUMO backend (lcs_sumo.world.sumo_api): "libsumo" (in-process, one per process),
    #: "traci" (a sumo process per session) or "auto" (libsumo when free, else traci)
    sumo: str = "libsumo"

    def __post_init__(self) -> None:
        from lcs_sumo.world.sumo_api import check_backend

        check_backend(self.sumo)
        if not isinstance(self.vehicle, VehicleSpec):
            raise ValueError(f"expected a VehicleSpec, got {type(self.vehicle).__name__}")
        require_positive(self, ("step_length_s", "actor_radius_m", "match_threshold_m"))

    @property
    def rear_to_front_m(self) -> float:
        return self.vehicle.rear_to_front_m


def sumo_binary() -> str:
    """The `sumo` binary of this venv (eclipse-sumo), else sumolib's lookup."""
    cand = os.path.join(os.path.dirname(sys.executable), "sumo")
    if os.path.exists(cand):
        return cand
    import sumolib

    return sumolib.checkBinary("sumo")


def _plan_for(route: RouteSpec) -> RoutePlan:
    return route.plan()


def _actors(ids: list[str], xy: list, yaw: list, ln: list, wd: list, sp: list) -> Actors:
    if not ids:
        return Actors.empty()
    return Actors(tuple(ids), np.asarray(xy, dtype=np.float64), np.asarray(yaw, dtype=np.float64),
                  np.asarray(ln, dtype=np.float64), np.asarray(wd, dtype=np.float64),
                  np.asarray(sp, dtype=np.float64))


class WorldSession:
    """``reset() -> Snapshot``, ``step(EgoState) -> Snapshot``, ``close()``; see module doc.

    ``plan`` (a RoutePlan) is built from the route when not given. Background traffic and
    scenario actors are driven from here; monitors read the snapshots.
    """

    def __init__(self, route: Any, config: WorldConfig | None = None, plan: Any = None):
        self.route = route
        self.config = config or WorldConfig()
        self.plan = plan if plan is not None else _plan_for(route)
        self.projector = RouteProjector(self.plan.polyline_m, self.plan.s_m)
        self.static: StaticNet | None = None
        self.traffic = None
        self.scenario = None
        self._ls: Any = None  # the SUMO API object (libsumo module or traci connection)
        self.backend: str | None = None  # "libsumo" or "traci" while running
        self._step = 0
        self.sumo_step_s = 0.0
        self._seg = 0
        self._route_s = 0.0
        self._sizes: dict[str, tuple[float, float]] = {}
        self._stop_x: np.ndarray | None = None  # static.stop_line_xy_m columns (per reset)
        self._stop_y: np.ndarray | None = None
        self._stop_cache: dict[tuple[int, str], StopLine] = {}
        self._ego: EgoState | None = None

    # -- lifecycle -------------------------------------------------------------------------
    def _start(self) -> None:
        from lcs_sumo.world.sumo_api import open_sumo

        c = self.config
        cmd = [c.sumo_binary or sumo_binary(), "-n", str(self.route.net_path),
               "--step-length", str(c.step_length_s), "--seed", str(int(self.route.seed)),
               "--collision.action", "warn", "--collision.mingap-factor", "0",
               "--collision.check-junctions", "--no-step-log", "--no-warnings",
               "--duration-log.disable", "--time-to-teleport", str(c.time_to_teleport_s),
               "--time-to-impatience", str(c.time_to_impatience_s),
               "--default.speeddev", "0.1"]
        self._ls, self.backend = open_sumo(cmd, c.sumo)

    def reset(self) -> Snapshot:
        """(Re)start the simulation, insert the ego at the route start and the actors."""
        from lcs_sumo.world.scenario_actors import make_scenario
        from lcs_sumo.world.traffic import BackgroundTraffic

        self.close()
        self.sumo_step_s = 0.0  # wall time [s] inside SUMO's simulationStep this episode
        try:
            self._start()
            ls = self._ls
            self.static = build_static(str(self.route.net_path), api=ls)
            self._add_ego_type()
            ls.route.add("ego_route", list(self.route.edges))
            self._ego = self.initial_state()
            self._add_ego()
            self._step, self._seg, self._route_s = 0, 0, 0.0
            self._sizes = {}
            self._stop_x = self._stop_y = None
            self._stop_cache = {}
            density = self.config.density or self.route.density
            self.traffic = BackgroundTraffic(self.static, self.route, self.plan, density,
                                             pedestrians=self.config.pedestrians)
            self.traffic.start(self._ego, self.config, ls)
            self.scenario = (make_scenario(self.route, self.plan, self.static, ls)
                             if self.config.scenarios else None)
            if self.scenario is not None:
                self.scenario.start(self._ego)
            return self._advance(self._ego)
        except LcsError:
            self.close()
            raise
        except Exception as e:  # libsumo's or traci's TraCIException and friends
            self.close()
            raise SimulationError(f"SUMO failed at reset of {self.route.route_id}: {e}") from e

    def close(self) -> None:
        """Close the simulation (idempotent); a new session may start afterwards."""
        if self._ls is not None:
            from lcs_sumo.world.sumo_api import close_sumo

            try:
                close_sumo(self._ls, self.backend)
            finally:
                self._ls, self.backend = None, None

    def __enter__(self) -> "WorldSession":
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    # -- ego -------------------------------------------------------------------------------
    def initial_state(self) -> EgoState:
        """Rear axle `start_offset_m` along the route polyline, heading along it [rad]; at most
        a quarter of the route, or all but START_LEFT_M of it when that is more (a collection
        start at a stop line or on a ring, lcs_sumo.expert.starts)."""
        p, s = self.plan.polyline_m, self.plan.s_m
        s0 = min(self.config.start_offset_m, max(float(s[-1]) / 4, float(s[-1]) - START_LEFT_M))
        i = int(np.searchsorted(s, s0))
        i = min(max(i, 0), len(p) - 2)
        j = min(i + 3, len(p) - 1)
        d = p[j] - p[i]
        yaw = math.atan2(d[1], d[0])
        return EgoState(float(p[i][0]), float(p[i][1]), yaw, self.config.initial_speed_mps, 0.0)

    def _add_ego_type(self) -> None:
        vt, c = self._ls.vehicletype, self.config
        vt.copy("DEFAULT_VEHTYPE", "ego")
        vt.setSpeedFactor("ego", 3.0)
        vt.setSpeedDeviation("ego", 0.0)
        vt.setLength("ego", c.vehicle.length_m)
        vt.setWidth("ego", c.vehicle.width_m)
        vt.setMinGap("ego", 0.5)
        vt.setColor("ego", (255, 0, 0, 255))

    def _add_ego(self) -> None:
        ls = self._ls
        lane0 = self.plan.lanes[0].lane_index if self.plan.lanes else 0
        ls.vehicle.add(EGO_ID, "ego_route", typeID="ego", depart="now", departLane=str(lane0),
                       departPos="base", departSpeed="0")
        ls.vehicle.setSpeedMode(EGO_ID, 0)
        ls.vehicle.setLaneChangeMode(EGO_ID, 0)

    def front_xy(self, ego: EgoState) -> tuple[float, float]:
        d = self.config.rear_to_front_m
        return ego.x_m + d * math.cos(ego.yaw_rad), ego.y_m + d * math.sin(ego.yaw_rad)

    # -- stepping --------------------------------------------------------------------------
    def step(self, ego: EgoState) -> Snapshot:
        """Place the ego (front bumper), advance SUMO one step, return what it sees."""
        if self._ls is None:
            raise SimulationError("expected a running session, got a closed one (call reset())")
        try:
            return self._advance(ego)
        except LcsError:
            raise
        except Exception as e:
            raise SimulationError(f"SUMO failed at step {self._step}: {e}") from e

    def _advance(self, ego: EgoState) -> Snapshot:
        ls, c = self._ls, self.config
        fx, fy = self.front_xy(ego)
        nav = (90.0 - math.degrees(ego.yaw_rad)) % 360.0
        ls.vehicle.moveToXY(EGO_ID, "", -1, fx, fy, nav, keepRoute=2,
                            matchThreshold=c.match_threshold_m)
        ls.vehicle.setSpeed(EGO_ID, max(ego.speed_mps, 0.0))
        t0 = time.perf_counter()
        ls.simulationStep()
        self.sumo_step_s += time.perf_counter() - t0
        self._step += 1
        self._ego = ego
        # progress first: scenario triggers use it
        l2 = c.vehicle.rear_to_centre_m
        cx, cy = ego.x_m + l2 * math.cos(ego.yaw_rad), ego.y_m + l2 * math.sin(ego.yaw_rad)
        s, dist, self._seg = self.projector.project((cx, cy), self._seg)
        ids = ls.vehicle.getIDList()
        if EGO_ID not in ids:  # SUMO let the ego arrive (end of its guessed route): re-add
            self._add_ego()
            lane_id, lane_pos = "", 0.0
        else:
            lane_id, lane_pos = ls.vehicle.getLaneID(EGO_ID), ls.vehicle.getLanePosition(EGO_ID)
        if self.traffic is not None:
            self.traffic.update(self._step, ids, (fx, fy))
        if self.scenario is not None:
            self.scenario.update(self._step, s, ego, lane_id)
        vehicles, bg_mean = self._vehicles(ids, fx, fy)
        persons = self._persons(fx, fy)
        return Snapshot(
            time_s=ls.simulation.getTime(), step=self._step, ego=ego,
            ego_length_m=c.vehicle.length_m, ego_width_m=c.vehicle.width_m, ego_lane_id=lane_id,
            ego_lane_pos_m=lane_pos, vehicles=vehicles, persons=persons,
            stop_lines=self._stop_lines(fx, fy), sumo_collisions=self._collisions(),
            progress=RouteProgress(s, dist, self._seg), ego_front_xy_m=(fx, fy),
            ego_box_xy_m=(cx, cy), bg_mean_speed_mps=bg_mean, n_vehicles=len(ids) - 1,
        )

    def _size(self, domain: Any, aid: str) -> tuple[float, float]:
        sz = self._sizes.get(aid)
        if sz is None:
            sz = self._sizes[aid] = (domain.getLength(aid), domain.getWidth(aid))
        return sz

    def _vehicles(self, ids: tuple[str, ...], fx: float, fy: float) -> tuple[Actors, float]:
        # ~2-3 libsumo getters per background vehicle per step: the getters are bound once
        # (variable subscriptions were measured slower: they cost more inside simulationStep
        # and in building their result dicts than they save here)
        v, r, sizes = self._ls.vehicle, self.config.actor_radius_m, self._sizes
        get_speed, get_position, get_angle = v.getSpeed, v.getPosition, v.getAngle
        out_ids, xy, yaw, ln, wd, sp = [], [], [], [], [], []
        tot, n = 0.0, 0
        for aid in ids:
            if aid == EGO_ID:
                continue
            speed = get_speed(aid)
            if not aid.startswith(SCENARIO_ID_PREFIX):  # background mean: no scenario actors
                tot += speed
                n += 1
            x, y = get_position(aid)
            if abs(x - fx) > r or abs(y - fy) > r:
                continue
            a = math.radians(90.0 - get_angle(aid))
            length, width = sizes.get(aid) or self._size(v, aid)
            out_ids.append(aid)
            xy.append((x - 0.5 * length * math.cos(a), y - 0.5 * length * math.sin(a)))
            yaw.append(a)
            ln.append(length)
            wd.append(width)
            sp.append(speed)
        return _actors(out_ids, xy, yaw, ln, wd, sp), (tot / n if n else float("nan"))

    def _persons(self, fx: float, fy: float) -> Actors:
        p, r = self._ls.person, self.config.actor_radius_m
        out_ids, xy, yaw, ln, wd, sp = [], [], [], [], [], []
        for aid in p.getIDList():
            x, y = p.getPosition(aid)
            if abs(x - fx) > r or abs(y - fy) > r:
                continue
            a = math.radians(90.0 - p.getAngle(aid))
            length, width = self._size(p, aid)
            out_ids.append(aid)
            xy.append((x - 0.5 * length * math.cos(a), y - 0.5 * length * math.sin(a)))
            yaw.append(a)
            ln.append(max(length, 0.3))
            wd.append(max(width, 0.5))
            sp.append(p.getSpeed(aid))
        return _actors(out_ids, xy, yaw, ln, wd, sp)

    def _stop_lines(self, fx: float, fy: float) -> tuple[StopLine, ...]:
        st = self.static
        if not st.stop_lines:
            return ()
        if self._stop_x is None:  # the midpoints as 1-D columns: no (K, 2) temporaries per step
            self._stop_x = st.stop_line_xy_m[:, 0].copy()
            self._stop_y = st.stop_line_xy_m[:, 1].copy()
        r = self.config.stop_line_radius_m
        near = np.flatnonzero((np.abs(self._stop_x - fx) <= r) & (np.abs(self._stop_y - fy) <= r))
        states: dict[str, str] = {}
        out = []
        for k in near.tolist():
            info = st.stop_lines[k]
            sig = states.get(info.tls_id)
            if sig is None:
                sig = states[info.tls_id] = self._ls.trafficlight.getRedYellowGreenState(info.tls_id)
            ch = sig[info.link_index] if info.link_index < len(sig) else "o"
            line = self._stop_cache.get((k, ch))  # StopLine is frozen: reuse it per state
            if line is None:
                line = self._stop_cache[(k, ch)] = StopLine(
                    info.lane_id, info.via_lane_id, info.to_lane_id, ch, info.xy_m)
            out.append(line)
        return tuple(out)

    def _collisions(self) -> tuple[tuple[str, str, str], ...]:
        seen: dict[tuple[str, str], tuple[str, str, str]] = {}
        for col in self._ls.simulation.getCollisions():
            if EGO_ID in (col.collider, col.victim):
                key = (col.collider, col.victim)
                if key not in seen:
                    seen[key] = (col.collider, col.victim, col.type)
        return tuple(seen.values())

    # -- helpers for monitors and scenarios ------------------------------------------------
    @property
    def api(self) -> Any:
        """The live SUMO API object (libsumo or a traci connection; for monitors that need
        link states), None when closed."""
        return self._ls

    @property
    def libsumo(self) -> Any:
        """The live SUMO API object (the name predates traci sessions; see ``api``)."""
        return self._ls
