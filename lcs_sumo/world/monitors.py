"""Infractions, route progress and termination, judged from snapshots (docs/METRICS.md).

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
from dataclasses import dataclass
from typing import Any

import numpy as np

from lcs_sumo.core.records import Infraction
from lcs_sumo.world.collision import corner_points, overlaps
from lcs_sumo.world.lane_match import CentreLane, centre_lane, heading_diff_deg
from lcs_sumo.world.outcomes import CommandTracker
from lcs_sumo.core.snapshot import Snapshot
from lcs_sumo.world.signals import RED, Links, entry_links, movement_exit, movement_state
from lcs_sumo.world.static import StaticNet, is_internal, junction_of_lane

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


def default_time_cap_s(plan: Any, static: StaticNet) -> float:
    """CARLA's cap: 300 s + route length / (10% of the mean speed limit on the route)."""
    limits = [static.edge_speed_mps.get(e, 13.89) for e in plan.edges]
    v = max(float(np.mean(limits)) if limits else 13.89, 1.0)
    return 300.0 + float(plan.length_m) / (0.1 * v)


def route_junctions(plan: Any, static: StaticNet) -> frozenset[str]:
    """Junctions the route passes (the end node of every route edge, the junctions of the
    plan's internal lanes). Inside them every internal lane counts as on the route."""
    out = {static.edge_to.get(e, "") for e in plan.edges}
    out |= {junction_of_lane(f"{j.edge_id}_{j.lane_index}") for j in getattr(plan, "junctions", [])}
    out.discard("")
    return frozenset(out)


def start_edge_index(plan: Any, edges: list[str], start_s_m: float) -> int:
    """Index in ``edges`` of the route edge under route progress ``start_s_m`` [m]: the last
    normal lane step that begins at or before it (0 for a start on the first edge)."""
    index = 0
    for step in getattr(plan, "lanes", ()):
        if step.s_start_m > start_s_m:
            break
        if step.edge_id in edges[index:]:
            index = edges.index(step.edge_id, index)
    return index


class EpisodeMonitor:
    """``update(snapshot) -> terminal reason or None``; read results from attributes."""

    def __init__(self, plan: Any, static: StaticNet, libsumo: Any, dt_s: float,
                 config: MonitorConfig | None = None, t0_s: float = 0.0,
                 start_s_m: float = 0.0):
        self.plan, self.static, self.ls, self.dt = plan, static, libsumo, dt_s
        self.t0_s = t0_s  # simulation time of the reset snapshot [s]; the cap counts from it
        self.c = config or MonitorConfig()
        self.edges = list(plan.edges)
        self.edge_set = frozenset(self.edges)
        self.junctions = route_junctions(plan, static)
        #: the opposite-direction edges of the route's roads (the median between them is on it)
        self.route_twins = frozenset(t for e in self.edges for t in static.edge_twins.get(e, ()))
        self.length_m = float(plan.length_m)
        self.time_cap_s = self.c.time_cap_s or default_time_cap_s(plan, static)
        self.commands = CommandTracker(plan, static, libsumo)
        self.infractions: list[Infraction] = []
        # progress counts from the start: a route started part-way along (a collection start at
        # a stop line or on a ring) would otherwise never pass the progress jump limit
        self.progress_m = max(float(start_s_m), 0.0)
        self.rc = 0.0
        self.distance_m = 0.0
        self.outside_m = 0.0
        self.far_m = 0.0
        self.blocked_s = 0.0
        self.on_route = True
        self.terminal: str | None = None
        self._last_hit_id: str | None = None  # CARLA: only the last counted collision
        self._last_hit_t = 0.0
        self._last_hit_xy: tuple[float, float] | None = None
        self._ww_frames = 0  # consecutive wrong-way frames / right-way frames
        self._rw_frames = 0
        self._ww_active = False
        self._lane_diff_deg = 0.0  # ego heading vs its normal lane's direction [deg]
        self._hold_via = False  # keep _via_junction while on the twin of the road just driven
        self._seen_junctions: set[str] = set()  # of the internal lanes since the last normal one
        self._off_frames = 0
        self._out_frames = 0  # consecutive frames outside route lanes, their distance
        self._out_pending_m = 0.0
        self._centre: tuple[int, CentreLane] | None = None  # (step, lane under the box centre)
        self._reports: dict[str, float] = {}  # SUMO-reported actor -> time of the report
        self._no_lane = 0
        self._on_frames = 0
        self._offroad = False
        self._ei = start_edge_index(plan, self.edges, start_s_m)  # last route edge the ego was on
        self._last_normal = self.edges[self._ei] if self.edges else ""
        self._last_normal_yaw = 0.0
        self._last_normal_lane = ""
        self._via_junction = False
        self._entry: tuple[str, Links | None] | None = None  # (entry lane, its edge's links)
        self._entry_via = ""  # the first internal lane after the entry lane ('' if none seen)
        self._wrong: tuple[str, int] | None = None

    # -- helpers ----------------------------------------------------------------------------
    def _add(self, kind: str, snap: Snapshot, other: str = "") -> None:
        self.infractions.append(Infraction(kind, float(snap.time_s), float(snap.ego.x_m),
                                           float(snap.ego.y_m), other))

    def end(self, kind: str, snap: Snapshot, other: str = "") -> str:
        """End the episode with the terminal infraction ``kind`` (recorded); returns kind. An
        outside stretch still shorter than the hold counts: the episode ended inside it."""
        self.outside_m += self._out_pending_m
        self._out_pending_m = 0.0
        self._add(kind, snap, other)
        self.terminal = kind
        return kind

    # -- per step ---------------------------------------------------------------------------
    def update(self, snap: Snapshot) -> str | None:
        ego, prog = snap.ego, snap.progress
        speed = max(ego.speed_mps, 0.0)
        ds = speed * self.dt
        self.distance_m += ds
        lane = snap.ego_lane_id
        self._progress(prog.s_m, prog.distance_m)
        self._collisions(snap, speed)
        self._layout(snap, speed)
        against = self._wrong_way(snap)
        t = self._lanes(snap)
        if not lane:  # hold the last verdict through short lane losses (see _layout)
            on = self.on_route and self._no_lane < self.c.no_lane_frames
        elif is_internal(lane):  # CARLA skips junctions: any lane of a route junction is on it
            on = junction_of_lane(lane) in self.junctions
        else:
            on = self.static.lane_edge.get(lane) in self.edge_set and not against
        if not on and lane and not against:  # SUMO's bumper match says outside: ask the box
            on = self._centre_on_route(snap)
        self.on_route = on
        self._outside(on, ds)
        self.commands.on_step(prog.s_m, lane, on, snap.time_s, ego.x_m, ego.y_m)
        if t:
            return t
        # termination
        dist = prog.distance_m
        if dist >= self.c.deviation_m:
            return self.end("route_deviation", snap, f"{dist:.0f} m from route")
        if dist > self.c.far_m:
            self.far_m += ds
            if self.far_m > self.c.far_share * self.length_m:
                return self.end("route_deviation", snap, "driven far from route")
        if speed >= self.c.blocked_speed_mps:
            self.blocked_s = 0.0
        elif not self._waiting(snap):  # standing at a red or in a queue pauses the count
            self.blocked_s += self.dt
        if self.blocked_s >= self.c.blocked_s:
            return self.end("agent_blocked", snap)
        if snap.time_s - self.t0_s >= self.time_cap_s - 1e-9:
            return self.end("route_timeout", snap, f"cap {self.time_cap_s:.0f} s")
        return None

    def _centre_lane(self, snap: Snapshot) -> CentreLane:
        """The lane under the box centre this frame (looked up once per frame, on demand)."""
        if self._centre is None or self._centre[0] != snap.step:
            cx, cy = snap.ego_box_xy_m or (snap.ego.x_m, snap.ego.y_m)
            self._centre = (snap.step, centre_lane(self.ls, cx, cy))
        return self._centre[1]

    def _centre_on_route(self, snap: Snapshot) -> bool:
        """The box centre is on the route: in a route junction, in a route lane with the
        heading along it, or in the gap between a route road's two directions (nearest lane an
        oncoming one of the route's road, centre outside its width)."""
        c = self._centre_lane(snap)
        if not c.lane_id:
            return False
        if is_internal(c.lane_id):
            return junction_of_lane(c.lane_id) in self.junctions
        edge = self.static.lane_edge.get(c.lane_id, "")
        if edge in self.edge_set:
            return heading_diff_deg(snap.ego.yaw_rad, c.lane_deg) <= WRONG_WAY_DEG
        return not c.inside and edge in self.route_twins

    def _outside(self, on: bool, ds: float) -> None:
        """Distance outside route lanes: a stretch counts, whole, once it lasts
        outside_frames frames (one- or two-frame lane matches are noise)."""
        if on:
            self._out_frames, self._out_pending_m = 0, 0.0
            return
        self._out_frames += 1
        self._out_pending_m += ds
        if self._out_frames >= self.c.outside_frames:
            self.outside_m += self._out_pending_m
            self._out_pending_m = 0.0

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

    def _progress(self, s: float, dist: float) -> None:
        if dist <= self.c.progress_max_dist_m and s <= self.progress_m + self.c.progress_max_jump_m:
            self.progress_m = max(self.progress_m, s)
        rc = 100.0 * min(self.progress_m / max(self.length_m, 1e-6), 1.0)
        if rc > 99.0 and self.length_m - self.progress_m < 10.0:
            rc = 100.0
        self.rc = max(self.rc, rc)

    def _collisions(self, snap: Snapshot, speed: float) -> None:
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
            near = self.near_boxes(snap, cx, cy, COLLISION_TOLERANCE_M)
            for other in unseen:
                if other in near:
                    contacts[other] = near[other]
        self._count_collisions(contacts, snap, speed, cx, cy)

    def _count_collisions(self, contacts: dict[str, str], snap: Snapshot, speed: float,
                          cx: float, cy: float) -> None:
        """CARLA's CollisionTest de-duplication: a contact with the actor of the last counted
        collision within dedupe_s of it, or within dedupe_m of its spot, is the same one; the
        spot is forgotten once the ego is farther than dedupe_m from it."""
        t = snap.time_s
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
            if speed < self.c.min_speed_mps:
                continue
            self._last_hit_id, self._last_hit_t, self._last_hit_xy = other, t, (cx, cy)
            self._add(kind, snap, other)

    @staticmethod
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

    def _layout(self, snap: Snapshot, speed: float) -> None:
        ego, lane = snap.ego, snap.ego_lane_id
        cx, cy = snap.ego_box_xy_m
        dr = self.static.drivable
        corners = corner_points(cx, cy, ego.yaw_rad, snap.ego_length_m, snap.ego_width_m)
        out_c = sum(not dr.contains(x, y, dilated=True) for x, y in corners)
        centre_ok = dr.contains(cx, cy)
        if not centre_ok and lane and lane not in self.static.sidewalk_lanes:
            c = self._centre_lane(snap)  # a sliver between lane shapes is still the road
            centre_ok = bool(c.lane_id) and c.offset_m <= c.half_width_m + OFFROAD_MARGIN_M
        # moveToXY loses the lane for a few frames at some junction exits: '' alone counts
        # only when it lasts (then the ego is > match threshold from every lane)
        self._no_lane = self._no_lane + 1 if not lane else 0
        off = (lane in self.static.sidewalk_lanes or not centre_ok or out_c >= 2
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
            if speed >= self.c.min_speed_mps:
                self._offroad = True
                why = "off every lane" if not lane else ("sidewalk" if lane in self.static.sidewalk_lanes
                                                          else "off the drivable area")
                self._add("collision_layout", snap, why)

    def _wrong_way(self, snap: Snapshot) -> bool:
        """True while the ego heads more than WRONG_WAY_DEG away from its (normal) lane's
        direction; one ``wrong_way`` per stretch of wrong_way_frames such frames (a stretch
        ends after as many frames on a lane the right way; junctions and lane losses hold)."""
        lane = snap.ego_lane_id
        if not lane or is_internal(lane):
            return False
        length = self.static.lane_length_m.get(lane, 0.0)
        pos = min(max(float(snap.ego_lane_pos_m), 0.0), length)
        diff = heading_diff_deg(snap.ego.yaw_rad, self.ls.lane.getAngle(lane, pos))
        self._lane_diff_deg = diff
        against = diff > WRONG_WAY_DEG
        if against:
            # SUMO's bumper match alone is not believed: the box centre must lie inside a
            # lane that the ego heads against. A centre in a junction or between lanes (the
            # gap between a road's directions) holds the stretch, as a junction lane does.
            c = self._centre_lane(snap)
            if not c.inside or is_internal(c.lane_id):
                return False
            against = heading_diff_deg(snap.ego.yaw_rad, c.lane_deg) > WRONG_WAY_DEG
        if against:
            self._ww_frames, self._rw_frames = self._ww_frames + 1, 0
        else:
            self._ww_frames, self._rw_frames = 0, self._rw_frames + 1
        if self._ww_frames >= self.c.wrong_way_frames and not self._ww_active:
            self._ww_active = True
            self._add("wrong_way", snap, f"{lane}: heading {diff:.0f} deg from the lane")
        if self._rw_frames >= self.c.wrong_way_frames:
            self._ww_active = False
        return against

    def _lanes(self, snap: Snapshot) -> str | None:
        """Junction passages: red lights, wrong exits, command outcomes."""
        lane, st, ego = snap.ego_lane_id, self.static, snap.ego
        if not lane or is_internal(lane):
            if self._entry is None and self._last_normal_lane:
                self._entry = self._entry_links(self._last_normal_lane)
                self._entry_via = lane  # '' when the lane was lost at the stop line
            if lane:
                self._seen_junctions.add(junction_of_lane(lane))
            self._via_junction = True
            return None
        edge = st.lane_edge.get(lane, "")
        prev_edge = self._last_normal
        if edge != prev_edge:
            if self._entry is None and self._last_normal_lane:  # lane to lane, no internal lane
                self._entry = self._entry_links(self._last_normal_lane)
                self._entry_via = ""
            self._junction_exit(snap, lane, edge)
            self.commands.on_edge_change(prev_edge, edge, self._last_normal_yaw, ego.yaw_rad,
                                         snap.time_s, ego.x_m, ego.y_m)
        self._entry = None
        self._seen_junctions.clear()
        result = self._route_edge(snap, edge)
        self._last_normal, self._last_normal_lane = edge, lane
        self._last_normal_yaw = ego.yaw_rad
        self._via_junction = self._via_junction and self._hold_via
        return result

    def _entry_links(self, entry_lane: str) -> tuple[str, Links | None]:
        return entry_lane, entry_links(self.static, self.ls, entry_lane)

    def _junction_exit(self, snap: Snapshot, lane: str, edge: str) -> None:
        """Red light: judged only at the junction that ends the entry lane, with the signal of
        the ego's own lane's link it crossed the stop line on (the internal lane it entered),
        else of the movement from the entry lane to the exit edge taken (a mid-block split
        node or an unsignalised junction has none). A movement the entry lane has no link for is an
        ``unconnected_movement`` (information); red only if the entry edge's link is red."""
        if self._entry is None:
            return
        prev, links = self._entry
        st = self.static
        junction = st.edge_to.get(st.lane_edge.get(prev, ""), "")
        if links is None or not junction or not self._passed(junction, snap, edge):
            return
        exit_edge = movement_exit(st, junction, edge)
        if exit_edge is None:
            if st.edge_to.get(edge) == junction:  # into a road that has no edge leaving here
                self._add("unconnected_movement", snap, f"{prev} -> {lane}: no such road")
            return
        state, connected = movement_state(prev, lane, frozenset(st.edge_lanes.get(exit_edge, ())),
                                          links, self._entry_via)
        if not connected:
            self._add("unconnected_movement", snap, f"{prev} -> {exit_edge} has no link")
        if state is not None and state in RED:
            self._add("red_light", snap, f"{prev} -> {exit_edge} was '{state}'")

    def _passed(self, junction: str, snap: Snapshot, edge: str) -> bool:
        """The ego crossed ``junction`` to reach ``edge``: it was on one of the junction's
        internal lanes, or (lane lost or jumped lane to lane) it is now within
        JUNCTION_REACH_M of the junction's end of the new lane."""
        if self._seen_junctions:
            return junction in self._seen_junctions
        st, lane, pos = self.static, snap.ego_lane_id, float(snap.ego_lane_pos_m)
        if st.edge_from.get(edge) == junction:
            return pos <= JUNCTION_REACH_M
        if st.edge_to.get(edge) == junction:
            return st.lane_length_m.get(lane, 0.0) - pos <= JUNCTION_REACH_M
        return False

    def _route_edge(self, snap: Snapshot, edge: str) -> str | None:
        """Follows the route edge by edge; ends the route at a wrong exit road: a normal edge
        after the junction that is neither a coming route edge nor the opposite direction
        of one (oncoming lanes of the right road are wrong-way driving, not a deviation)."""
        edges, i, st = self.edges, self._ei, self.static
        self._hold_via = False
        if edge == edges[i]:
            self._wrong = None
            return None
        window = range(i + 1, min(i + 4, len(edges)))
        along = self._lane_diff_deg <= ALONG_DEG  # heading along the matched lane
        for j in window:
            if edges[j] == edge:
                if along:  # a match across the heading never moves the index
                    self._ei, self._wrong = j, None
                return None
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
                return None
            if not behind:
                return None
        at_junction = j_end in (st.edge_from.get(edge), st.edge_to.get(edge))
        if self._wrong is None:
            if not (at_junction and self._via_junction):
                return None
            self._wrong = (edge, 0)
        w_edge, n = self._wrong
        if w_edge != edge:
            self._wrong = None
            return None
        self._wrong = (edge, n + 1)
        if n + 1 >= self.c.wrong_exit_frames:
            nxt = edges[i + 1] if i + 1 < len(edges) else "(route end)"
            return self.end("route_deviation", snap, f"wrong exit {edge}, expected {nxt}")
        return None

    def outcomes(self) -> list:
        return self.commands.outcomes()
