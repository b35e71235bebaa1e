"""Infractions, route progress and termination, judged from snapshots (docs/METRICS.md).

Per step: collisions (SUMO's reports + own oriented-box check against vehicles and persons),
layout collisions (off the drivable area / on a sidewalk / off every lane), red lights (judged
at the link used through a signalised junction), route deviation (distance from the route,
share driven far from it, wrong exit at the first normal edge after a junction), agent
blocked, time cap, distance outside route lanes, route completion and command outcomes.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from lcs_sumo.core.records import Infraction
from lcs_sumo.world.collision import corner_points, overlaps
from lcs_sumo.world.outcomes import CommandTracker
from lcs_sumo.core.snapshot import Snapshot
from lcs_sumo.world.static import StaticNet, is_internal

RED = frozenset("rRu")


#: Growth of both boxes [m] before a SUMO "junction" collision report is believed.
JUNCTION_MARGIN_M = 0.3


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
    progress_max_dist_m: float = 10.0
    progress_max_jump_m: float = 20.0


def default_time_cap_s(plan: Any, static: StaticNet) -> float:
    """CARLA's cap: 300 s + route length / (10% of the mean speed limit on the route)."""
    limits = [static.edge_speed_mps.get(e, 13.89) for e in plan.edges]
    v = max(float(np.mean(limits)) if limits else 13.89, 1.0)
    return 300.0 + float(plan.length_m) / (0.1 * v)


def route_internal_lanes(plan: Any, static: StaticNet, libsumo: Any) -> frozenset[str]:
    """Internal lanes of every connection between consecutive route edges (all lanes)."""
    out = {f"{j.edge_id}_{j.lane_index}" for j in getattr(plan, "junctions", [])}
    edges = list(plan.edges)
    for a, b in zip(edges, edges[1:] + [None]):  # past the last edge: any connection
        for lane in static.edge_lanes.get(a, ()):
            for link in libsumo.lane.getLinks(lane):
                if b is not None and static.lane_edge.get(link[0]) != b:
                    continue
                cur, seen = link[4], 0
                while cur and is_internal(cur) and seen < 8:
                    out.add(cur)
                    nxt = libsumo.lane.getLinks(cur)
                    cur = nxt[0][4] or nxt[0][0] if nxt else ""
                    seen += 1
    return frozenset(out)


class EpisodeMonitor:
    """``update(snapshot) -> terminal reason or None``; read results from attributes."""

    def __init__(self, plan: Any, static: StaticNet, libsumo: Any, dt_s: float,
                 config: MonitorConfig | None = None, t0_s: float = 0.0):
        self.plan, self.static, self.ls, self.dt = plan, static, libsumo, dt_s
        self.t0_s = t0_s  # simulation time of the reset snapshot [s]; the cap counts from it
        self.c = config or MonitorConfig()
        self.edges = list(plan.edges)
        self.edge_set = frozenset(self.edges)
        self.internal = route_internal_lanes(plan, static, libsumo)
        self.length_m = float(plan.length_m)
        self.time_cap_s = self.c.time_cap_s or default_time_cap_s(plan, static)
        self.commands = CommandTracker(plan, static, libsumo)
        self.infractions: list[Infraction] = []
        self.progress_m = 0.0
        self.rc = 0.0
        self.distance_m = 0.0
        self.outside_m = 0.0
        self.far_m = 0.0
        self.blocked_s = 0.0
        self.on_route = True
        self.terminal: str | None = None
        self._contact_t: dict[str, float] = {}
        self._hits: list[tuple[float, float]] = []
        self._off_frames = 0
        self._no_lane = 0
        self._on_frames = 0
        self._offroad = False
        self._ei = 0  # index of the last route edge the ego was on
        self._last_normal = self.edges[0] if self.edges else ""
        self._last_normal_yaw = 0.0
        self._last_normal_lane = ""
        self._via_junction = False
        self._entry: tuple[str, dict[str, str]] | None = None
        self._wrong: tuple[str, int] | None = None

    # -- helpers ----------------------------------------------------------------------------
    def _add(self, kind: str, snap: Snapshot, other: str = "") -> None:
        self.infractions.append(Infraction(kind, float(snap.time_s), float(snap.ego.x_m),
                                           float(snap.ego.y_m), other))

    def end(self, kind: str, snap: Snapshot, other: str = "") -> str:
        """End the episode with the terminal infraction ``kind`` (recorded); returns kind."""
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
        t = self._lanes(snap)
        if lane:
            on = ((not is_internal(lane) and self.static.lane_edge.get(lane) in self.edge_set)
                  or (is_internal(lane) and lane in self.internal))
        else:  # hold the last verdict through short lane losses (see _layout)
            on = self.on_route and self._no_lane < self.c.no_lane_frames
        self.on_route = on
        if not on:
            self.outside_m += ds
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
        self.blocked_s = self.blocked_s + self.dt if speed < self.c.blocked_speed_mps else 0.0
        if self.blocked_s >= self.c.blocked_s:
            return self.end("agent_blocked", snap)
        if snap.time_s - self.t0_s >= self.time_cap_s - 1e-9:
            return self.end("route_timeout", snap, f"cap {self.time_cap_s:.0f} s")
        return None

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
        persons = set(snap.persons.ids)
        near: set[str] | None = None
        for collider, victim, typ in snap.sumo_collisions:
            other = victim if collider == "ego" else collider
            if typ == "junction" and other not in contacts:
                # SUMO's junction check fires for a moved ego ~1 m clear of the other car:
                # believe it only if the boxes, grown by JUNCTION_MARGIN_M, touch.
                if near is None:
                    near = self._near_boxes(snap, cx, cy)
                if other not in near:
                    continue
            is_ped = other in persons or other.startswith(("ped", "scn_ped")) or "ped" in typ.lower()
            contacts.setdefault(other, "collision_pedestrian" if is_ped else "collision_vehicle")
        t = snap.time_s
        for other, kind in contacts.items():
            last = self._contact_t.get(other)
            self._contact_t[other] = t
            if speed < self.c.min_speed_mps:
                continue
            if last is not None and t - last <= self.c.dedupe_s:
                continue
            if any(math.hypot(ego.x_m - x, ego.y_m - y) <= self.c.dedupe_m for x, y in self._hits):
                continue
            self._hits.append((ego.x_m, ego.y_m))
            self._add(kind, snap, other)

    @staticmethod
    def _near_boxes(snap: Snapshot, cx: float, cy: float) -> set[str]:
        """Ids of vehicles whose boxes touch the ego's when both grow by JUNCTION_MARGIN_M."""
        v, m = snap.vehicles, 2.0 * JUNCTION_MARGIN_M
        if not len(v):
            return set()
        hit = overlaps(cx, cy, snap.ego.yaw_rad, snap.ego_length_m + m, snap.ego_width_m + m,
                       v.xy_m, v.yaw_rad, v.length_m + m, v.width_m + m)
        return {v.ids[k] for k in np.nonzero(hit)[0]}

    def _layout(self, snap: Snapshot, speed: float) -> None:
        ego, lane = snap.ego, snap.ego_lane_id
        cx, cy = snap.ego_box_xy_m
        dr = self.static.drivable
        corners = corner_points(cx, cy, ego.yaw_rad, snap.ego_length_m, snap.ego_width_m)
        out_c = sum(not dr.contains(x, y, dilated=True) for x, y in corners)
        centre_ok = dr.contains(cx, cy)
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

    def _lanes(self, snap: Snapshot) -> str | None:
        """Junction passages: red lights, wrong exits, command outcomes."""
        lane, st, ego = snap.ego_lane_id, self.static, snap.ego
        if not lane or is_internal(lane):
            if self._entry is None and self._last_normal_lane:
                prev = self._last_normal_lane
                states = {link[0]: link[5] for link in self.ls.lane.getLinks(prev)}
                self._entry = (prev, states)
            self._via_junction = True
            return None
        edge = st.lane_edge.get(lane, "")
        prev_edge = self._last_normal
        if edge != prev_edge:
            if self._entry is None:  # jumped lane to lane without an internal lane
                prev = self._last_normal_lane
                states = {link[0]: link[5] for link in self.ls.lane.getLinks(prev)} if prev else {}
                self._entry = (prev, states)
            self._junction_exit(snap, lane, edge)
            self.commands.on_edge_change(prev_edge, edge, self._last_normal_yaw, ego.yaw_rad,
                                         snap.time_s, ego.x_m, ego.y_m)
        self._entry = None
        result = self._route_edge(snap, edge, prev_edge)
        self._last_normal, self._last_normal_lane = edge, lane
        self._last_normal_yaw = ego.yaw_rad
        self._via_junction = False
        return result

    def _junction_exit(self, snap: Snapshot, lane: str, edge: str) -> None:
        prev, states = self._entry
        if not prev or prev not in self.static.tls_lanes:
            return
        state = states.get(lane)
        if state is None:
            cands = [s for to, s in states.items() if self.static.lane_edge.get(to) == edge]
            state = min(cands, key=lambda s: s not in RED) if cands else None
        if state is None:
            self._add("red_light", snap, f"no connection {prev} -> {lane}")
        elif state in RED:
            self._add("red_light", snap, f"{prev} -> {lane} was '{state}'")

    def _route_edge(self, snap: Snapshot, edge: str, prev_edge: str) -> str | None:
        edges, i = self.edges, self._ei
        if edge == edges[i]:
            self._wrong = None
            return None
        for j in range(i + 1, min(i + 4, len(edges))):
            if edges[j] == edge:
                self._ei, self._wrong = j, None
                return None
        st = self.static
        j = st.edge_to.get(edges[i])  # the junction just passed (either end of the new edge)
        at_junction = j in (st.edge_from.get(edge), st.edge_to.get(edge))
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
