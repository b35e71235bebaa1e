"""Scenario actors triggered by the ego's route progress (route.params / scenario_params).

Every actor reads ``trigger_s`` [m] of route progress. lead_brake: a car kept ``gap_m`` ahead
of the ego that brakes at ``decel_mps2`` once the ego passes the trigger. cut_in: a car in the
adjacent lane (``side`` it comes from) that changes into the ego's lane close ahead. pedestrian_
crossing: a person that walks across the road at (``edge``, ``pos_m``). red_light: the ego's
next signal (or ``tls_id``) forced red when the ego gets within ~40 m. ``SCENARIO_TAGS``
maps every known tag to its actor class ("module:attr", imported on first use) or to None for
the tags whose route is defined by its maneuver alone; an unknown tag is an UnknownNameError
naming the nearest known tags.
"""

from __future__ import annotations

import json
import logging
import math
from typing import TYPE_CHECKING, Any

import numpy as np

from lcs_sumo.core.projection import RouteProjector
from lcs_sumo.core.registry import Registry
from lcs_sumo.world.static import StaticNet

if TYPE_CHECKING:
    from lcs_sumo.routes.suite import RouteSpec

log = logging.getLogger(__name__)

#: Maneuver-only tags (the route's own turn, merge or traffic is the scenario): no actor.
MANEUVER_TAGS = ("none", "turn_left", "turn_right", "straight", "unprotected_left",
                 "highway_merge", "lane_change_turn_lane", "roundabout", "dense_traffic")
SCENARIO_TAGS = Registry("scenario tag", {
    **dict.fromkeys(MANEUVER_TAGS),
    "lead_brake": f"{__name__}:LeadBrake",
    "cut_in": f"{__name__}:CutIn",
    "pedestrian_crossing": f"{__name__}:PedestrianCrossing",
    "red_light": f"{__name__}:RedLight",
})


def scenario_params(route: RouteSpec) -> dict:
    """route.params, with a JSON ``scenario_params`` string merged in if present."""
    p = dict(route.params or {})
    sp = p.pop("scenario_params", None)
    if isinstance(sp, str) and sp.strip():
        p.update(json.loads(sp))
    elif isinstance(sp, dict):
        p.update(sp)
    return p


def route_position(plan: Any, s_m: float) -> tuple[str, int, float] | None:
    """(edge, lane index, lane position [m]) of route progress s on a normal edge, or None."""
    for st in plan.lanes:
        if s_m <= st.s_end_m:
            pos = max(s_m - st.s_start_m, 0.0)
            return st.edge_id, st.lane_index, min(pos, max(st.s_end_m - st.s_start_m - 0.5, 0.0))
    return None


class ScenarioActor:
    """Base: ``start(ego)`` at reset, ``update(step, route_s, ego, ego_lane_id)`` every step."""

    tag = ""

    def __init__(self, route: Any, plan: Any, static: StaticNet, params: dict,
                 api: Any = None):
        if api is None:  # the session's SUMO API object; None: the libsumo module
            import libsumo as api
        self.ls = api
        self.route, self.plan, self.static, self.params = route, plan, static, params
        self.trigger_s = float(params.get("trigger_s", 60.0))
        self.triggered = False
        self.projector = RouteProjector(plan.polyline_m, plan.s_m)
        self._seg = 0

    def start(self, ego: Any) -> None:
        pass

    def update(self, step: int, route_s: float, ego: Any, ego_lane_id: str) -> None:
        pass

    def _actor_s(self, vid: str) -> float | None:
        """Route progress [m] of another vehicle's front (None once it left the simulation)."""
        try:
            xy = self.ls.vehicle.getPosition(vid)
        except Exception:
            return None
        s, _, self._seg = self.projector.project(xy, self._seg)
        return s

    def _add_car(self, vid: str, s_m: float, lane_offset: int = 0) -> bool:
        where = route_position(self.plan, s_m)
        if where is None:
            log.warning("%s: route too short for an actor at s=%.0f m", self.tag, s_m)
            return False
        edge, lane, pos = where
        lane += lane_offset
        lanes = self.static.edge_lanes.get(edge, ())
        if not (0 <= lane < len(lanes)) or lanes[lane] in self.static.sidewalk_lanes:
            log.warning("%s: no lane %d on edge %s", self.tag, lane, edge)
            return False
        edges = list(self.route.edges)
        rest = edges[edges.index(edge):]
        self.ls.route.add(f"r_{vid}", rest)
        self.ls.vehicle.add(vid, f"r_{vid}", depart="now", departLane=str(lane),
                            departPos=f"{pos:.2f}", departSpeed="0")
        self._seg = int(np.searchsorted(self.plan.s_m, s_m))
        return True


class LeadBrake(ScenarioActor):
    tag = "lead_brake"

    def start(self, ego: Any) -> None:
        self.gap_m = float(self.params.get("gap_m", 20.0))
        self.decel = float(self.params.get("decel_mps2", 6.0))
        # After stopping, the lead waits hold_s [s] and drives on (as Bench2Drive's hard-brake
        # lead does): a lead that never moves again would end every route as agent_blocked.
        self.hold_steps = int(float(self.params.get("hold_s", 5.0)) / 0.05)
        self.stopped_at: int | None = None
        self.released = False
        s0 = float(self.plan.s_m[0]) + 3.0 + 4.0  # about the ego's front at a base start
        ego_s = self.projector.project_global((ego.x_m, ego.y_m))[0]
        if ego_s > s0:  # a start part-way along (collect --starts mixed): ahead of the ego
            s0 = ego_s + 4.0
        self.ok = self._add_car("scn_lead", s0 + self.gap_m + 5.0)
        if self.ok:
            self.ls.vehicle.setColor("scn_lead", (255, 160, 0, 255))

    def update(self, step: int, route_s: float, ego: Any, ego_lane_id: str) -> None:
        if not self.ok or self.released:
            return
        if self.triggered:
            self._maybe_release(step)
            return
        lead_s = self._actor_s("scn_lead")
        if lead_s is None:
            self.ok = False
            return
        if route_s >= self.trigger_s:
            self.triggered = True
            v = self.ls.vehicle
            v.setDecel("scn_lead", self.decel)
            v.setEmergencyDecel("scn_lead", max(self.decel, 9.0))
            v.setSpeedMode("scn_lead", 30)  # ignore the follower, respect own decel
            v.setSpeed("scn_lead", 0.0)
            return
        gap = lead_s - 5.0 - (route_s + 2.3)  # lead rear to ego front
        self.ls.vehicle.setSpeed("scn_lead", max(0.0, ego.speed_mps + 0.5 * (self.gap_m - gap)))


    def _maybe_release(self, step: int) -> None:
        v = self.ls.vehicle
        try:
            speed = v.getSpeed("scn_lead")
        except Exception:  # the lead left the simulation
            self.released = True
            return
        if self.stopped_at is None:
            if speed < 0.1:
                self.stopped_at = step
            return
        if step - self.stopped_at >= self.hold_steps:
            v.setSpeedMode("scn_lead", 31)
            v.setSpeed("scn_lead", -1.0)  # back to SUMO's own car following
            self.released = True


class CutIn(ScenarioActor):
    tag = "cut_in"

    def start(self, ego: Any) -> None:
        self.side = str(self.params.get("side", "left")).lower()
        if self.side not in ("left", "right"):
            log.warning("cut_in: expected side left|right, got %r; using left", self.side)
            self.side = "left"
        edge = self.params.get("edge")
        if edge and "trigger_s" not in self.params:
            for st in self.plan.lanes:
                if st.edge_id == edge:
                    self.trigger_s = st.s_start_m + 15.0
                    break
        self.spawned = self.ok = False
        self.release_step = None

    def update(self, step: int, route_s: float, ego: Any, ego_lane_id: str) -> None:
        v = self.ls.vehicle
        if not self.spawned and route_s >= self.trigger_s - 40.0:
            self.spawned = True
            off = 1 if self.side == "left" else -1
            self.ok = self._add_car("scn_cut", route_s + 20.0, off)
            if self.ok:
                v.setLaneChangeMode("scn_cut", 0)
                v.setColor("scn_cut", (255, 160, 0, 255))
            return
        if not self.ok:
            return
        cut_s = self._actor_s("scn_cut")
        if cut_s is None:
            self.ok = False
            return
        if not self.triggered:
            if route_s >= self.trigger_s:
                self.triggered = True
                target = self._ego_lane_index(ego_lane_id, route_s)
                v.changeLane("scn_cut", target, 2.0)
                v.setSpeed("scn_cut", max(ego.speed_mps * 0.7, 1.0))
                self.release_step = step + 80
                return
            gap = cut_s - 5.0 - (route_s + 2.3)
            v.setSpeed("scn_cut", max(0.0, ego.speed_mps + 0.5 * (8.0 - gap)))
        elif self.release_step is not None and step >= self.release_step:
            v.setSpeed("scn_cut", -1)
            v.setLaneChangeMode("scn_cut", 1621)
            self.release_step = None

    def _ego_lane_index(self, ego_lane_id: str, route_s: float) -> int:
        if ego_lane_id and not ego_lane_id.startswith(":"):
            return self.static.lane_index.get(ego_lane_id, 0)
        where = route_position(self.plan, route_s)
        return where[1] if where else 0


class PedestrianCrossing(ScenarioActor):
    tag = "pedestrian_crossing"
    speed_mps = 1.4

    def start(self, ego: Any) -> None:
        st, ls = self.static, self.ls
        edge = self.params.get("edge")
        if edge and edge in st.edge_lanes:
            lanes = st.edge_lanes[edge]
            pos = float(self.params.get("pos_m", st.lane_length_m[lanes[-1]] / 2.0))
        else:
            where = route_position(self.plan, self.trigger_s + 20.0)
            if where is None:
                self.ok = False
                log.warning("pedestrian_crossing: route too short")
                return
            edge, _, pos = where
            lanes = st.edge_lanes[edge]
        car = [ln for ln in lanes if ln not in st.sidewalk_lanes]
        right, left = car[0], car[-1]
        pos = min(max(pos, 0.5), st.lane_length_m[right] - 0.5)
        p_r = np.array(ls.simulation.convert2D(edge, pos, st.lane_index[right]))
        p_l = np.array(ls.simulation.convert2D(edge, pos, st.lane_index[left]))
        shape = np.asarray(ls.lane.getShape(right))
        d = shape[-1] - shape[0]
        d = d / (np.hypot(*d) or 1.0)
        n_left = np.array([-d[1], d[0]])  # unit normal to the left of travel
        half = ls.lane.getWidth(right) / 2.0
        self.p0 = p_r - n_left * (half + 1.5)
        self.p1 = p_l + n_left * (ls.lane.getWidth(left) / 2.0 + 4.0)
        self.dir = (self.p1 - self.p0) / (np.hypot(*(self.p1 - self.p0)) or 1.0)
        self.nav = (90.0 - math.degrees(math.atan2(self.dir[1], self.dir[0]))) % 360.0
        self.edge = edge
        ls.person.add("scn_ped", edge, pos)
        ls.person.appendWaitingStage("scn_ped", 100000.0)
        self.walked = 0.0
        self.ok = True
        self.place(self.p0)

    def place(self, xy: np.ndarray) -> None:
        self.ls.person.moveToXY("scn_ped", self.edge, float(xy[0]), float(xy[1]), self.nav,
                                keepRoute=2)

    def update(self, step: int, route_s: float, ego: Any, ego_lane_id: str) -> None:
        if not self.ok:
            return
        if not self.triggered:
            self.place(self.p0)
            self.triggered = route_s >= self.trigger_s
            return
        total = float(np.hypot(*(self.p1 - self.p0)))
        self.walked = min(self.walked + self.speed_mps * 0.05, total)
        self.place(self.p0 + self.dir * self.walked)


class RedLight(ScenarioActor):
    tag = "red_light"

    def start(self, ego: Any) -> None:
        want = self.params.get("tls_id")
        self.hold_steps = int(float(self.params.get("hold_s", 20.0)) / 0.05)
        self.target = None
        steps = list(self.plan.lanes)
        for a, b in zip(steps, steps[1:]):
            if a.s_end_m < min(self.params.get("trigger_s", 0.0), 1e9) - 40.0:
                continue
            links = [sl for sl in self.static.stop_lines
                     if self.static.lane_edge[sl.lane_id] == a.edge_id
                     and self.static.lane_edge.get(sl.to_lane_id) == b.edge_id
                     and (want is None or sl.tls_id == want)]
            if links:
                idx = sorted({sl.link_index for sl in links})
                self.target = (links[0].tls_id, idx, a.s_end_m)
                break
        if self.target is None:
            log.warning("red_light: no signal on route %s%s", self.route.route_id,
                        f" named {want}" if want else "")
        self.forced_at = None

    def update(self, step: int, route_s: float, ego: Any, ego_lane_id: str) -> None:
        if self.target is None:
            return
        tls, idx, stop_s = self.target
        tl = self.ls.trafficlight
        if self.forced_at is None and stop_s - 40.0 <= route_s < stop_s:
            self.program = tl.getProgram(tls)
            state = list(tl.getRedYellowGreenState(tls))
            for k in idx:
                state[k] = "r"
            tl.setRedYellowGreenState(tls, "".join(state))
            self.forced_at = step
            self.triggered = True
        elif self.forced_at is not None and self.forced_at >= 0 and step - self.forced_at > self.hold_steps:
            tl.setProgram(tls, self.program)
            self.forced_at = -1


def make_scenario(route: Any, plan: Any, static: StaticNet, api: Any = None
                  ) -> ScenarioActor | None:
    """The actor for route.scenario; None for a maneuver-only tag (an empty tag is "none");
    UnknownNameError for a tag SCENARIO_TAGS does not know."""
    tag = (route.scenario or "none").strip().lower()
    cls = SCENARIO_TAGS.get(tag)
    return None if cls is None else cls(route, plan, static, scenario_params(route), api)
