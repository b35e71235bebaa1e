"""Infractions, route progress and termination, judged from snapshots (docs/METRICS.md).

One class per rule behind :class:`Rule` (as CARLA's criteria: ``update(step) -> list of
Infraction``, ``summary()``); :class:`EpisodeMonitor` runs them in a fixed order each step.
Per step: collisions (own oriented-box check against vehicles and persons; a SUMO collision
report counts only where the two boxes touch), layout collisions (off the drivable area / on
a sidewalk / off every lane), red lights (the signal of the movement made, judged at the
junction that ends the entry lane), wrong-way driving (heading against the matched lane),
route deviation (distance from the route, share driven far from it, a wrong exit road after
a junction), agent blocked, time cap, distance outside route lanes (junction areas of the
route count as on it), route completion and command outcomes. docs/METRICS.md lists each
rule with the Bench2Drive/CARLA rule it follows.
"""

from __future__ import annotations

import math
from abc import ABC, abstractmethod
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from lcs_sumo.core.records import TERMINAL_KINDS, CommandOutcome, Infraction
from lcs_sumo.world.collision import corner_points, overlaps
from lcs_sumo.world.lane_match import CentreLane, centre_lane, heading_diff_deg
from lcs_sumo.world.outcomes import CommandTracker
from lcs_sumo.core.snapshot import Snapshot
from lcs_sumo.world.signals import RED, Links, entry_links, movement_exit, movement_state
from lcs_sumo.world.static import StaticNet, is_internal, junction_of_lane

if TYPE_CHECKING:
    from lcs_sumo.routes.plan import RoutePlan

EGO_ID = "ego"

#: Growth of both boxes [m] in the data collector's contact check (lcs_sumo.expert.collector),
#: which ends a collection route early and generously.
REPORT_MARGIN_M = 0.3
#: Growth of both boxes [m] when a SUMO collision report is checked against them: the report is
#: only a trigger (SUMO's ego box is mirrored when it matches the ego to a lane facing the other
#: way); a collision counts where the two boxes come within 2 x this of each other at some frame
#: of the report's window.
COLLISION_TOLERANCE_M = 0.15
#: How long after a SUMO report [s] the boxes may still close in for it to count.
REPORT_WINDOW_S = 3.0
#: Link states that hold an approaching ego (red, red-yellow, yellow): standing before one is
#: waiting, not being blocked.
HOLDING_STATES = frozenset("rRuyY")
#: Angle between the ego's heading and its lane's direction above which it drives the wrong
#: way [deg] (CARLA's OutsideRouteLanesTest.MAX_VEHICLE_ANGLE).
WRONG_WAY_DEG = 120.0
#: A lane match whose lane runs across the ego's heading by more than this [deg] never moves the
#: route index (a car crossing the oncoming lanes of its planned road in a turn is not on it).
ALONG_DEG = 90.0
#: Without an internal lane seen, the ego crossed a junction only if its front is this close
#: to the junction on the new lane [m].
JUNCTION_REACH_M = 10.0
#: A box centre off the drivable raster but this close beyond a lane's edge [m] is on the road
#: (CARLA's off-road margin: half a lane width + 0.5 m): the raster leaves slivers between the
#: lane shapes where a ramp leaves or joins a road.
OFFROAD_MARGIN_M = 0.5


@dataclass(frozen=True)
class MonitorConfig:
    """Thresholds. time_cap_s None -> 300 s + length / (10% of the route's speed limit)."""

    deviation_m: float = 30.0
    far_m: float = 15.0
    far_share: float = 0.30
    blocked_speed_mps: float = 0.1
    blocked_s: float = 60.0
    time_cap_s: float | None = None
    dedupe_m: float = 5.0
    dedupe_s: float = 5.0
    min_speed_mps: float = 0.1
    offroad_frames: int = 3
    no_lane_frames: int = 20
    wrong_exit_frames: int = 5
    wrong_way_frames: int = 5
    #: frames in a row outside route lanes before the stretch's distance counts (0.25 s)
    outside_frames: int = 5
    #: a stopped vehicle whose rear is this close ahead of the ego's front [m] excuses standing
    queue_gap_m: float = 8.0
    #: a holding signal on the ego's lane this close to its front [m] excuses standing
    stop_line_m: float = 15.0
    progress_max_dist_m: float = 10.0
    progress_max_jump_m: float = 20.0


def default_time_cap_s(plan: RoutePlan, static: StaticNet) -> float:
    """CARLA's cap: 300 s + route length / (10% of the mean speed limit on the route)."""
    limits = [static.edge_speed_mps.get(e, 13.89) for e in plan.edges]
    v = max(float(np.mean(limits)) if limits else 13.89, 1.0)
    return 300.0 + float(plan.length_m) / (0.1 * v)


def route_junctions(plan: RoutePlan, static: StaticNet) -> frozenset[str]:
    """Junctions the route passes (the end node of every route edge, the junctions of the
    plan's internal lanes). Inside them every internal lane counts as on the route."""
    out = {static.edge_to.get(e, "") for e in plan.edges}
    out |= {junction_of_lane(f"{j.edge_id}_{j.lane_index}") for j in plan.junctions}
    out.discard("")
    return frozenset(out)


def start_edge_index(plan: RoutePlan, edges: list[str], start_s_m: float) -> int:
    """Index in ``edges`` of the route edge under route progress ``start_s_m`` [m]: the last
    normal lane step that begins at or before it (0 for a start on the first edge)."""
    index = 0
    for step in plan.lanes:
        if step.s_start_m > start_s_m:
            break
        if step.edge_id in edges[index:]:
            index = edges.index(step.edge_id, index)
    return index


def near_boxes(snap: Snapshot, cx: float, cy: float,
               margin_m: float = REPORT_MARGIN_M) -> dict[str, str]:
    """Vehicles and persons whose boxes touch the ego's when both grow by ``margin_m``
    -> their collision kind."""
    m, out = 2.0 * margin_m, {}
    for actors, kind in ((snap.vehicles, "collision_vehicle"),
                         (snap.persons, "collision_pedestrian")):
        if not len(actors):
            continue
        hit = overlaps(cx, cy, snap.ego.yaw_rad, snap.ego_length_m + m, snap.ego_width_m + m,
                       actors.xy_m, actors.yaw_rad, actors.length_m + m, actors.width_m + m)
        out.update({actors.ids[k]: kind for k in np.nonzero(hit)[0]})
    return out


class Step:
    """One frame as the rules see it: the snapshot, the lane passage (the last normal lane
    before this frame), and what the rules before it in the monitor's order found. A field
    is read only by rules after the one that writes it: ``lane_lost_frames``
    (:class:`LayoutRule`), ``against`` and ``lane_diff_deg`` (:class:`WrongWayRule`),
    ``on_route`` (:class:`OutsideLanesRule`), ``ended`` (the monitor)."""

    def __init__(self, snap: Snapshot, libsumo: Any, dt_s: float, static: StaticNet,
                 last_edge: str, last_lane: str, last_yaw_rad: float):
        self.snap, self.ls = snap, libsumo
        self.lane: str = snap.ego_lane_id
        self.speed_mps = max(snap.ego.speed_mps, 0.0)
        self.ds_m = self.speed_mps * dt_s
        #: the last normal edge and lane before this frame, the heading on it
        self.last_edge, self.last_lane, self.last_yaw_rad = last_edge, last_lane, last_yaw_rad
        normal = bool(self.lane) and not is_internal(self.lane)
        #: this frame's normal edge ('' on a junction-internal lane or none)
        self.edge = static.lane_edge.get(self.lane, "") if normal else ""
        #: on a normal lane of another edge than the last normal one
        self.new_edge = normal and self.edge != last_edge
        self.lane_lost_frames = 0
        self.lane_diff_deg = 0.0
        self.against = False
        self.on_route = True
        self.ended = False
        self._centre: CentreLane | None = None

    @property
    def normal(self) -> bool:
        """On a normal (not junction-internal) lane."""
        return bool(self.lane) and not is_internal(self.lane)

    def centre_lane(self) -> CentreLane:
        """The lane under the box centre this frame (looked up once, on demand)."""
        if self._centre is None:
            snap = self.snap
            cx, cy = snap.ego_box_xy_m or (snap.ego.x_m, snap.ego.y_m)
            self._centre = centre_lane(self.ls, cx, cy)
        return self._centre

    def infraction(self, kind: str, other: str = "") -> Infraction:
        """``kind`` at this frame's time and ego position."""
        snap = self.snap
        return Infraction(kind, float(snap.time_s), float(snap.ego.x_m), float(snap.ego.y_m),
                          other)


class Rule(ABC):
    """One judge (CARLA's criterion): sees every step, returns the infractions it counts
    there. A rule that ``ends`` the episode returns a TERMINAL_KINDS infraction to end it;
    it is not asked once another rule ended the episode that step."""

    #: the infraction kinds it counts
    kinds: tuple[str, ...] = ()
    #: it can end the episode
    ends: bool = False

    @abstractmethod
    def update(self, step: Step) -> list[Infraction]:
        """Judge one step."""

    def summary(self) -> dict[str, float]:
        """Its running figures (empty where it only counts infractions)."""
        return {}


class RouteCompletionRule(Rule):
    """Route progress and completion (RC [%]): progress moves while the ego is within
    progress_max_dist_m of the route and jumps no more than progress_max_jump_m; RC is 100
    within 10 m of the end."""

    def __init__(self, config: MonitorConfig, length_m: float, start_s_m: float):
        self.c, self.length_m = config, length_m
        # progress counts from the start: a route started part-way along (a collection start at
        # a stop line or on a ring) would otherwise never pass the progress jump limit
        self.progress_m = max(float(start_s_m), 0.0)
        self.rc = 0.0

    def update(self, step: Step) -> list[Infraction]:
        s, dist = step.snap.progress.s_m, step.snap.progress.distance_m
        if dist <= self.c.progress_max_dist_m and s <= self.progress_m + self.c.progress_max_jump_m:
            self.progress_m = max(self.progress_m, s)
        rc = 100.0 * min(self.progress_m / max(self.length_m, 1e-6), 1.0)
        if rc > 99.0 and self.length_m - self.progress_m < 10.0:
            rc = 100.0
        self.rc = max(self.rc, rc)
        return []

    def summary(self) -> dict[str, float]:
        return {"rc": self.rc, "progress_m": self.progress_m}


class CollisionRule(Rule):
    """Collisions with vehicles and persons (CARLA's CollisionTest): the harness's own box
    check; a SUMO collision report is only a trigger."""

    kinds = ("collision_vehicle", "collision_pedestrian")

    def __init__(self, config: MonitorConfig):
        self.c = config
        self._last_hit_id: str | None = None  # CARLA: only the last counted collision
        self._last_hit_t = 0.0
        self._last_hit_xy: tuple[float, float] | None = None
        self._reports: dict[str, float] = {}  # SUMO-reported actor -> time of the report

    def update(self, step: Step) -> list[Infraction]:
        snap = step.snap
        ego = snap.ego
        cx, cy = snap.ego_box_xy_m
        contacts: dict[str, str] = {}
        for actors, kind in ((snap.vehicles, "collision_vehicle"), (snap.persons, "collision_pedestrian")):
            if len(actors):
                hit = overlaps(cx, cy, ego.yaw_rad, snap.ego_length_m, snap.ego_width_m,
                               actors.xy_m, actors.yaw_rad, actors.length_m, actors.width_m)
                for k in np.nonzero(hit)[0]:
                    contacts[actors.ids[k]] = kind
        t = float(snap.time_s)
        for collider, victim, _ in snap.sumo_collisions:
            self._reports[victim if collider == EGO_ID else collider] = t
        self._reports = {o: t0 for o, t0 in self._reports.items() if t - t0 <= REPORT_WINDOW_S}
        unseen = [o for o in self._reports if o not in contacts]
        if unseen:
            # SUMO's report alone is not believed (mirrored ego box, junction checks of a
            # moved ego): it is a trigger, and counts only at a frame of its window where the
            # harness's boxes, grown by COLLISION_TOLERANCE_M, touch.
            near = near_boxes(snap, cx, cy, COLLISION_TOLERANCE_M)
            for other in unseen:
                if other in near:
                    contacts[other] = near[other]
        return self._count(contacts, step, cx, cy)

    def _count(self, contacts: dict[str, str], step: Step, cx: float,
               cy: float) -> list[Infraction]:
        """CARLA's CollisionTest de-duplication: a contact with the actor of the last counted
        collision within dedupe_s of it, or within dedupe_m of its spot, is the same one; the
        spot is forgotten once the ego is farther than dedupe_m from it."""
        t, out = step.snap.time_s, []
        if self._last_hit_xy is not None and math.hypot(
                cx - self._last_hit_xy[0], cy - self._last_hit_xy[1]) > self.c.dedupe_m:
            self._last_hit_xy = None
        if self._last_hit_id is not None and t - self._last_hit_t > self.c.dedupe_s:
            self._last_hit_id = None
        for other, kind in contacts.items():
            if other == self._last_hit_id:
                continue
            if self._last_hit_xy is not None and math.hypot(
                    cx - self._last_hit_xy[0], cy - self._last_hit_xy[1]) <= self.c.dedupe_m:
                continue
            if step.speed_mps < self.c.min_speed_mps:
                continue
            self._last_hit_id, self._last_hit_t, self._last_hit_xy = other, t, (cx, cy)
            out.append(step.infraction(kind, other))
        return out


class LayoutRule(Rule):
    """Off the road (``collision_layout``): on a sidewalk, the box centre off the drivable
    area (a sliver between lane shapes within OFFROAD_MARGIN_M of a lane is road), two box
    corners off it, or no SUMO lane for no_lane_frames frames; one per stretch of
    offroad_frames such frames, the next after 10 frames back on the road. Writes
    ``step.lane_lost_frames``."""

    kinds = ("collision_layout",)

    def __init__(self, config: MonitorConfig, static: StaticNet):
        self.c, self.static = config, static
        self._no_lane = 0
        self._off_frames = 0
        self._on_frames = 0
        self._offroad = False

    def update(self, step: Step) -> list[Infraction]:
        snap, lane, st = step.snap, step.lane, self.static
        cx, cy = snap.ego_box_xy_m
        dr = st.drivable
        corners = corner_points(cx, cy, snap.ego.yaw_rad, snap.ego_length_m, snap.ego_width_m)
        out_c = sum(not dr.contains(x, y, dilated=True) for x, y in corners)
        centre_ok = dr.contains(cx, cy)
        if not centre_ok and lane and lane not in st.sidewalk_lanes:
            c = step.centre_lane()  # a sliver between lane shapes is still the road
            centre_ok = bool(c.lane_id) and c.offset_m <= c.half_width_m + OFFROAD_MARGIN_M
        # moveToXY loses the lane for a few frames at some junction exits: '' alone counts
        # only when it lasts (then the ego is > match threshold from every lane)
        self._no_lane = self._no_lane + 1 if not lane else 0
        step.lane_lost_frames = self._no_lane
        off = (lane in st.sidewalk_lanes or not centre_ok or out_c >= 2
               or self._no_lane >= self.c.no_lane_frames)
        if off:
            self._off_frames += 1
            self._on_frames = 0
        else:
            self._on_frames += 1
            self._off_frames = 0
            if self._on_frames >= 10:
                self._offroad = False
        if off and self._off_frames >= self.c.offroad_frames and not self._offroad:
            if step.speed_mps >= self.c.min_speed_mps:
                self._offroad = True
                why = "off every lane" if not lane else ("sidewalk" if lane in st.sidewalk_lanes
                                                          else "off the drivable area")
                return [step.infraction("collision_layout", why)]
        return []


class WrongWayRule(Rule):
    """Wrong-way driving: the ego heads more than WRONG_WAY_DEG away from its (normal) lane's
    direction; one ``wrong_way`` per stretch of wrong_way_frames such frames (a stretch ends
    after as many frames on a lane the right way; junctions and lane losses hold). Writes
    ``step.against`` and ``step.lane_diff_deg``."""

    kinds = ("wrong_way",)

    def __init__(self, config: MonitorConfig, static: StaticNet, libsumo: Any):
        self.c, self.static, self.ls = config, static, libsumo
        self._ww_frames = 0  # consecutive wrong-way frames / right-way frames
        self._rw_frames = 0
        self._ww_active = False

    def update(self, step: Step) -> list[Infraction]:
        lane, snap = step.lane, step.snap
        if not step.normal:
            return []
        length = self.static.lane_length_m.get(lane, 0.0)
        pos = min(max(float(snap.ego_lane_pos_m), 0.0), length)
        diff = heading_diff_deg(snap.ego.yaw_rad, self.ls.lane.getAngle(lane, pos))
        step.lane_diff_deg = diff
        against = diff > WRONG_WAY_DEG
        if against:
            # SUMO's bumper match alone is not believed: the box centre must lie inside a
            # lane that the ego heads against. A centre in a junction or between lanes (the
            # gap between a road's directions) holds the stretch, as a junction lane does.
            c = step.centre_lane()
            if not c.inside or is_internal(c.lane_id):
                return []
            against = heading_diff_deg(snap.ego.yaw_rad, c.lane_deg) > WRONG_WAY_DEG
        step.against = against
        if against:
            self._ww_frames, self._rw_frames = self._ww_frames + 1, 0
        else:
            self._ww_frames, self._rw_frames = 0, self._rw_frames + 1
        out = []
        if self._ww_frames >= self.c.wrong_way_frames and not self._ww_active:
            self._ww_active = True
            out.append(step.infraction("wrong_way", f"{lane}: heading {diff:.0f} deg from the lane"))
        if self._rw_frames >= self.c.wrong_way_frames:
            self._ww_active = False
        return out


class RedLightRule(Rule):
    """Red lights, once per junction passage (docs/METRICS.md "Red lights"): judged only at
    the junction that ends the entry lane, with the signal of the ego's own lane's link it
    crossed the stop line on (the internal lane it entered), else of the movement from the
    entry lane to the exit edge taken (a mid-block split node or an unsignalised junction has
    none). A movement the entry lane has no link for is an ``unconnected_movement``
    (information); red only if the entry edge's link is red."""

    kinds = ("red_light", "unconnected_movement")

    def __init__(self, static: StaticNet, libsumo: Any):
        self.static, self.ls = static, libsumo
        self._entry: tuple[str, Links | None] | None = None  # (entry lane, its edge's links)
        self._entry_via = ""  # the first internal lane after the entry lane ('' if none seen)
        self._seen_junctions: set[str] = set()  # of the internal lanes since the last normal one

    def update(self, step: Step) -> list[Infraction]:
        lane = step.lane
        if not step.normal:
            if self._entry is None and step.last_lane:
                self._entry = self._entry_links(step.last_lane)
                self._entry_via = lane  # '' when the lane was lost at the stop line
            if lane:
                self._seen_junctions.add(junction_of_lane(lane))
            return []
        out: list[Infraction] = []
        if step.new_edge:
            if self._entry is None and step.last_lane:  # lane to lane, no internal lane
                self._entry = self._entry_links(step.last_lane)
                self._entry_via = ""
            out = self._junction_exit(step)
        self._entry = None
        self._seen_junctions.clear()
        return out

    def _entry_links(self, entry_lane: str) -> tuple[str, Links | None]:
        return entry_lane, entry_links(self.static, self.ls, entry_lane)

    def _junction_exit(self, step: Step) -> list[Infraction]:
        if self._entry is None:
            return []
        prev, links = self._entry
        st, lane, edge = self.static, step.lane, step.edge
        junction = st.edge_to.get(st.lane_edge.get(prev, ""), "")
        if links is None or not junction or not self._passed(junction, step):
            return []
        exit_edge = movement_exit(st, junction, edge)
        if exit_edge is None:
            if st.edge_to.get(edge) == junction:  # into a road that has no edge leaving here
                return [step.infraction("unconnected_movement", f"{prev} -> {lane}: no such road")]
            return []
        state, connected = movement_state(prev, lane, frozenset(st.edge_lanes.get(exit_edge, ())),
                                          links, self._entry_via)
        out = []
        if not connected:
            out.append(step.infraction("unconnected_movement", f"{prev} -> {exit_edge} has no link"))
        if state is not None and state in RED:
            out.append(step.infraction("red_light", f"{prev} -> {exit_edge} was '{state}'"))
        return out

    def _passed(self, junction: str, step: Step) -> bool:
        """The ego crossed ``junction`` to reach this frame's edge: it was on one of the
        junction's internal lanes, or (lane lost or jumped lane to lane) it is now within
        JUNCTION_REACH_M of the junction's end of the new lane."""
        if self._seen_junctions:
            return junction in self._seen_junctions
        st, lane, edge, pos = self.static, step.lane, step.edge, float(step.snap.ego_lane_pos_m)
        if st.edge_from.get(edge) == junction:
            return pos <= JUNCTION_REACH_M
        if st.edge_to.get(edge) == junction:
            return st.lane_length_m.get(lane, 0.0) - pos <= JUNCTION_REACH_M
        return False


class WrongExitRule(Rule):
    """Route deviation by a wrong exit road: follows the route edge by edge and ends the
    route at a normal edge after the junction that is neither a coming route edge nor the
    opposite direction of one (oncoming lanes of the right road are wrong-way driving, not a
    deviation), for wrong_exit_frames frames. Reads ``step.lane_diff_deg``."""

    kinds = ("route_deviation",)
    ends = True

    def __init__(self, config: MonitorConfig, static: StaticNet, edges: list[str],
                 start_index: int):
        self.c, self.static, self.edges = config, static, edges
        self._ei = start_index  # last route edge the ego was on
        self._via_junction = False
        self._hold_via = False  # keep _via_junction while on the twin of the road just driven
        self._wrong: tuple[str, int] | None = None

    def update(self, step: Step) -> list[Infraction]:
        if not step.normal:
            self._via_junction = True
            return []
        out = self._route_edge(step)
        self._via_junction = self._via_junction and self._hold_via
        return out

    def _route_edge(self, step: Step) -> list[Infraction]:
        edges, i, st, edge = self.edges, self._ei, self.static, step.edge
        self._hold_via = False
        if edge == edges[i]:
            self._wrong = None
            return []
        window = range(i + 1, min(i + 4, len(edges)))
        along = step.lane_diff_deg <= ALONG_DEG  # heading along the matched lane
        for j in window:
            if edges[j] == edge:
                if along:  # a match across the heading never moves the index
                    self._ei, self._wrong = j, None
                return []
        j_end = st.edge_to.get(edges[i])  # the junction at the end of the last route edge
        # the opposite direction of a route road in reach: the right road in its oncoming
        # lanes. Only its edge leaving j_end right after the junction may also be a U-turn
        # onto the road just driven: the heading against that lane tells them apart.
        twin_of = [k for k in range(i, window.stop) if edge in st.edge_twins.get(edges[k], ())]
        if twin_of:
            # driving the route road in its oncoming lanes heads against them; a match with
            # the heading across them (a turn crossing the planned road's oncoming lanes)
            # moves nothing, and a U-turn onto the road just driven heads along them
            behind = twin_of[-1] == i and st.edge_from.get(edge) == j_end
            if not along:
                self._ei, self._wrong = twin_of[-1], None
                self._hold_via = behind
                return []
            if not behind:
                return []
        at_junction = j_end in (st.edge_from.get(edge), st.edge_to.get(edge))
        if self._wrong is None:
            if not (at_junction and self._via_junction):
                return []
            self._wrong = (edge, 0)
        w_edge, n = self._wrong
        if w_edge != edge:
            self._wrong = None
            return []
        self._wrong = (edge, n + 1)
        if n + 1 >= self.c.wrong_exit_frames:
            nxt = edges[i + 1] if i + 1 < len(edges) else "(route end)"
            return [step.infraction("route_deviation", f"wrong exit {edge}, expected {nxt}")]
        return []


class OutsideLanesRule(Rule):
    """Distance outside route lanes (CARLA's OutsideRouteLanesTest): on a route edge's lane
    not heading against it, on any lane of a route junction, else where the box centre says
    so; through a short lane loss the last verdict holds. A stretch outside counts, whole,
    once it lasts outside_frames frames. Reads ``step.lane_lost_frames`` and
    ``step.against``; writes ``step.on_route``."""

    def __init__(self, config: MonitorConfig, static: StaticNet, edges: list[str],
                 junctions: frozenset[str]):
        self.c, self.static = config, static
        self.edge_set = frozenset(edges)
        self.junctions = junctions
        #: the opposite-direction edges of the route's roads (the median between them is on it)
        self.route_twins = frozenset(t for e in edges for t in static.edge_twins.get(e, ()))
        self.on_route = True
        self.outside_m = 0.0
        self._out_frames = 0  # consecutive frames outside route lanes, their distance
        self._out_pending_m = 0.0

    def update(self, step: Step) -> list[Infraction]:
        lane = step.lane
        if not lane:  # hold the last verdict through short lane losses (see LayoutRule)
            on = self.on_route and step.lane_lost_frames < self.c.no_lane_frames
        elif is_internal(lane):  # CARLA skips junctions: any lane of a route junction is on it
            on = junction_of_lane(lane) in self.junctions
        else:
            on = self.static.lane_edge.get(lane) in self.edge_set and not step.against
        if not on and lane and not step.against:  # SUMO's bumper match says outside: ask the box
            on = self._centre_on_route(step)
        self.on_route = step.on_route = on
        if on:
            self._out_frames, self._out_pending_m = 0, 0.0
            return []
        self._out_frames += 1
        self._out_pending_m += step.ds_m
        if self._out_frames >= self.c.outside_frames:
            self.outside_m += self._out_pending_m
            self._out_pending_m = 0.0
        return []

    def flush(self) -> None:
        """The episode ends: an outside stretch still shorter than the hold counts."""
        self.outside_m += self._out_pending_m
        self._out_pending_m = 0.0

    def _centre_on_route(self, step: Step) -> bool:
        """The box centre is on the route: in a route junction, in a route lane with the
        heading along it, or in the gap between a route road's two directions (nearest lane an
        oncoming one of the route's road, centre outside its width)."""
        c = step.centre_lane()
        if not c.lane_id:
            return False
        if is_internal(c.lane_id):
            return junction_of_lane(c.lane_id) in self.junctions
        edge = self.static.lane_edge.get(c.lane_id, "")
        if edge in self.edge_set:
            return heading_diff_deg(step.snap.ego.yaw_rad, c.lane_deg) <= WRONG_WAY_DEG
        return not c.inside and edge in self.route_twins

    def summary(self) -> dict[str, float]:
        return {"outside_m": self.outside_m}


class CommandRule(Rule):
    """Command outcomes (lcs_sumo.world.outcomes.CommandTracker): what the ego did at each
    command event; no infractions. Reads ``step.on_route``."""

    def __init__(self, tracker: CommandTracker):
        self.tracker = tracker

    def update(self, step: Step) -> list[Infraction]:
        snap, ego = step.snap, step.snap.ego
        if step.new_edge:
            self.tracker.on_edge_change(step.last_edge, step.edge, step.last_yaw_rad, ego.yaw_rad,
                                        snap.time_s, ego.x_m, ego.y_m)
        self.tracker.on_step(snap.progress.s_m, step.lane, step.on_route, snap.time_s, ego.x_m,
                             ego.y_m)
        return []


class DeviationRule(Rule):
    """Route deviation by distance (CARLA's InRouteTest): the box centre deviation_m or more
    from the route, or the distance driven farther than far_m from it above far_share of the
    route's length."""

    kinds = ("route_deviation",)
    ends = True

    def __init__(self, config: MonitorConfig, length_m: float):
        self.c = config
        #: the distance driven far from the route that ends it [m]
        self.far_limit_m = config.far_share * length_m
        self.far_m = 0.0  # driven so far farther than far_m from the route [m]

    def update(self, step: Step) -> list[Infraction]:
        dist = step.snap.progress.distance_m
        if dist >= self.c.deviation_m:
            return [step.infraction("route_deviation", f"{dist:.0f} m from route")]
        if dist > self.c.far_m:
            self.far_m += step.ds_m
            if self.far_m > self.far_limit_m:
                return [step.infraction("route_deviation", "driven far from route")]
        return []

    def summary(self) -> dict[str, float]:
        return {"far_m": self.far_m}


class BlockedRule(Rule):
    """Agent blocked (CARLA's ActorBlockedTest): standing below blocked_speed_mps for
    blocked_s; standing at a holding signal or in a queue pauses the count."""

    kinds = ("agent_blocked",)
    ends = True

    def __init__(self, config: MonitorConfig, dt_s: float):
        self.c, self.dt = config, dt_s
        self.blocked_s = 0.0

    def update(self, step: Step) -> list[Infraction]:
        if step.speed_mps >= self.c.blocked_speed_mps:
            self.blocked_s = 0.0
        elif not self._waiting(step.snap):
            self.blocked_s += self.dt
        if self.blocked_s >= self.c.blocked_s:
            return [step.infraction("agent_blocked")]
        return []

    def _waiting(self, snap: Snapshot) -> bool:
        """Standing that is not the ego's doing: a holding signal on its own lane within
        stop_line_m of its front, or a stopped vehicle right ahead (a queue). A vehicle the
        ego's box overlaps (one it ran into, which SUMO then keeps standing) excuses
        nothing."""
        lane = snap.ego_lane_id
        fx, fy = snap.ego_front_xy_m or (snap.ego.x_m, snap.ego.y_m)
        for line in snap.stop_lines:
            if line.lane_id == lane and line.state in HOLDING_STATES:
                mx, my = line.xy_m.mean(axis=0)
                if math.hypot(float(mx) - fx, float(my) - fy) <= self.c.stop_line_m:
                    return True
        veh = snap.vehicles
        if not len(veh):
            return False
        c, s = math.cos(snap.ego.yaw_rad), math.sin(snap.ego.yaw_rad)
        dx, dy = veh.xy_m[:, 0] - fx, veh.xy_m[:, 1] - fy
        ahead = dx * c + dy * s - 0.5 * veh.length_m  # gap from the ego's front to its rear
        side = np.abs(-dx * s + dy * c)
        near = ((ahead > -0.5) & (ahead <= self.c.queue_gap_m)
                & (side <= 0.5 * (snap.ego_width_m + veh.width_m))
                & (veh.speed_mps < self.c.blocked_speed_mps))
        return bool(near.any())

    def summary(self) -> dict[str, float]:
        return {"blocked_s": self.blocked_s}


class TimeoutRule(Rule):
    """Route timeout (CARLA's RouteTimeoutTest): time_cap_s since the reset snapshot."""

    kinds = ("route_timeout",)
    ends = True

    def __init__(self, time_cap_s: float, t0_s: float):
        self.time_cap_s, self.t0_s = time_cap_s, t0_s

    def update(self, step: Step) -> list[Infraction]:
        if step.snap.time_s - self.t0_s >= self.time_cap_s - 1e-9:
            return [step.infraction("route_timeout", f"cap {self.time_cap_s:.0f} s")]
        return []


class RuleFigure:
    """A monitor attribute that is one of its rules' running figures (read only)."""

    def __init__(self, rule: str, name: str):
        self.rule, self.name = rule, name

    def __get__(self, monitor: Any, owner: type | None = None) -> Any:
        if monitor is None:
            return self
        return getattr(getattr(monitor, self.rule), self.name)

    def __set__(self, monitor: Any, value: Any) -> None:
        raise AttributeError(f"{self.name} is the {self.rule} rule's; it is read only")


class EpisodeMonitor:
    """``update(snapshot) -> terminal reason or None``: runs its rules in their fixed order
    (``rules``; see :class:`Step` for what each reads from the ones before) and keeps the
    infractions; read results from its attributes and properties."""

    def __init__(self, plan: RoutePlan, static: StaticNet, libsumo: Any, dt_s: float,
                 config: MonitorConfig | None = None, t0_s: float = 0.0,
                 start_s_m: float = 0.0):
        self.plan, self.static, self.ls, self.dt = plan, static, libsumo, dt_s
        self.t0_s = t0_s  # simulation time of the reset snapshot [s]; the cap counts from it
        self.c = c = config or MonitorConfig()
        self.edges = list(plan.edges)
        self.length_m = float(plan.length_m)
        self.time_cap_s = c.time_cap_s or default_time_cap_s(plan, static)
        self.commands = CommandTracker(plan, static, libsumo)
        self.infractions: list[Infraction] = []
        self.distance_m = 0.0
        self.terminal: str | None = None
        start = start_edge_index(plan, self.edges, start_s_m)
        # the last normal edge and lane the ego was on, its heading there
        self._last = (self.edges[start] if self.edges else "", "", 0.0)
        self.completion = RouteCompletionRule(c, self.length_m, start_s_m)
        self.outside = OutsideLanesRule(c, static, self.edges, route_junctions(plan, static))
        self.deviation = DeviationRule(c, self.length_m)
        self.blocked = BlockedRule(c, dt_s)
        self.rules: list[Rule] = [
            self.completion, CollisionRule(c), LayoutRule(c, static),
            WrongWayRule(c, static, libsumo), RedLightRule(static, libsumo),
            WrongExitRule(c, static, self.edges, start), self.outside,
            CommandRule(self.commands), self.deviation, self.blocked,
            TimeoutRule(self.time_cap_s, t0_s)]

    rc = RuleFigure("completion", "rc")
    progress_m = RuleFigure("completion", "progress_m")
    on_route = RuleFigure("outside", "on_route")
    outside_m = RuleFigure("outside", "outside_m")
    far_m = RuleFigure("deviation", "far_m")
    blocked_s = RuleFigure("blocked", "blocked_s")

    def summary(self) -> dict[str, float]:
        """Every rule's running figures and the distance driven."""
        out = {"distance_m": self.distance_m}
        for rule in self.rules:
            out.update(rule.summary())
        return out

    def end(self, kind: str, snap: Snapshot, other: str = "") -> str:
        """End the episode with the terminal infraction ``kind`` (recorded); returns kind. An
        outside stretch still shorter than the hold counts: the episode ended inside it."""
        return self._end(Infraction(kind, float(snap.time_s), float(snap.ego.x_m),
                                    float(snap.ego.y_m), other))

    def _end(self, infraction: Infraction) -> str:
        self.outside.flush()
        self.infractions.append(infraction)
        self.terminal = infraction.kind
        return infraction.kind

    def update(self, snap: Snapshot) -> str | None:
        step = Step(snap, self.ls, self.dt, self.static, *self._last)
        if step.normal:
            self._last = (step.edge, step.lane, snap.ego.yaw_rad)
        self.distance_m += step.ds_m
        reason = None
        for rule in self.rules:
            if rule.ends and step.ended:
                continue
            for infraction in rule.update(step):
                if infraction.kind in TERMINAL_KINDS:
                    reason, step.ended = self._end(infraction), True
                else:
                    self.infractions.append(infraction)
        return reason

    def outcomes(self) -> list[CommandOutcome]:
        return self.commands.outcomes()
