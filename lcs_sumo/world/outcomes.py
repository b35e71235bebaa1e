"""What the ego actually did at each command event (per-command adherence).

One rule for adherence and the confusion matrix (:func:`lcs_sumo.core.commands.executed_command`):
an event succeeds when the ego did what the plan asked, and ``executed`` equals the command
exactly then. Otherwise ``executed`` names the movement made (SUMO's connection direction,
the heading change where no connection exists), or 0 ("other") when that movement bears the
commanded name but is not the planned one.

Turns: success = the exit ROAD taken is the planned one: its edge, or the same road's
opposite-direction edge (the ego turned the commanded way and landed in the oncoming lanes;
that is judged separately, as wrong-way driving). Roundabouts: judged at the ring exit by
the same road rule, movement = overall heading change. Lane changes: success = the target lane index was
reached on the event's edge before the window ended. Follow-the-road: success if the ego
stayed on the route through it.
"""

from __future__ import annotations

import math
from typing import Any

from lcs_sumo.core.commands import Command, executed_command, heading_command, movement_command
from lcs_sumo.core.records import CommandOutcome

LANE_CHANGES = (Command.CHANGELANELEFT, Command.CHANGELANERIGHT)


class CommandTracker:
    """Resolves plan.events into CommandOutcome as the ego drives (see module doc)."""

    def __init__(self, plan: Any, static: Any, libsumo: Any):
        self.events = list(plan.events)
        self.static = static
        self.out: dict[int, CommandOutcome] = {}
        self.lc_reached: dict[int, bool] = {}
        self.lc_first: dict[int, int] = {}
        self.lc_last: dict[int, int] = {}
        self.dirs: dict[str, dict[str, str]] = {}  # from_edge -> {to_edge: dir char}
        edges = list(plan.edges)
        self.rings: dict[int, set] = {}
        self.ring_yaw: dict[int, float] = {}
        for ev in self.events:
            if ev.kind == "roundabout" and ev.from_edge in edges and ev.to_edge in edges:
                i, j = edges.index(ev.from_edge), edges.index(ev.to_edge)
                self.rings[ev.index] = set(edges[i + 1:j])
            elif ev.kind == "roundabout":
                self.rings[ev.index] = set()
        for ev in self.events:
            if ev.from_edge in self.dirs or ev.from_edge not in static.edge_lanes:
                continue
            d: dict[str, str] = {}
            for lane in static.edge_lanes[ev.from_edge]:
                for link in libsumo.lane.getLinks(lane):
                    to_edge = static.lane_edge.get(link[0], "")
                    d.setdefault(to_edge, link[6])
            self.dirs[ev.from_edge] = d

    def _resolve(self, ev: Any, movement: Command | int, success: bool, t: float, x: float,
                 y: float) -> None:
        if ev.index not in self.out:
            executed = executed_command(ev.command, success, movement)
            self.out[ev.index] = CommandOutcome(ev.index, int(ev.command), executed, success,
                                                float(ev.decision_s_m), t, x, y)

    def planned_road(self, ev: Any, edge: str) -> bool:
        """Whether ``edge`` is on the event's exit road (its edge or an opposite twin)."""
        return edge == ev.to_edge or edge in self.static.edge_twins.get(ev.to_edge, ())

    def movement(self, from_edge: str, to_edge: str, yaw_in: float, yaw_out: float) -> Command:
        """The command of the movement from ``from_edge`` to ``to_edge`` (link, else heading)."""
        dy = (yaw_out - yaw_in + math.pi) % (2 * math.pi) - math.pi
        return movement_command(self.dirs.get(from_edge, {}).get(to_edge), dy)

    def on_edge_change(self, prev_edge: str, new_edge: str, yaw_in: float, yaw_out: float,
                       t: float, x: float, y: float) -> None:
        """The ego went from normal edge prev_edge to normal edge new_edge."""
        for ev in self.events:
            if ev.index in self.out or ev.command in LANE_CHANGES:
                continue
            if ev.kind == "roundabout":
                ring = self.rings[ev.index]
                if ev.from_edge == prev_edge and new_edge in ring:
                    self.ring_yaw[ev.index] = yaw_in  # entered the ring: judged at the exit
                    continue
                if ev.index in self.ring_yaw and prev_edge in ring:
                    if new_edge in ring:
                        continue
                    dy = (yaw_out - self.ring_yaw[ev.index] + math.pi) % (2 * math.pi) - math.pi
                    self._resolve(ev, heading_command(dy), self.planned_road(ev, new_edge),
                                  t, x, y)
                    continue
            if ev.from_edge != prev_edge:
                continue
            taken = self.movement(prev_edge, new_edge, yaw_in, yaw_out)
            self._resolve(ev, taken, self.planned_road(ev, new_edge), t, x, y)

    def on_step(self, route_s: float, lane_id: str, on_route: bool, t: float, x: float,
                y: float) -> None:
        """Lane-change windows and follow events resolved by progress."""
        st = self.static
        for ev in self.events:
            if ev.index in self.out or route_s < ev.announce_s_m:
                continue
            if ev.command in LANE_CHANGES:
                if st.lane_edge.get(lane_id) == ev.from_edge:
                    idx = st.lane_index[lane_id]
                    self.lc_first.setdefault(ev.index, idx)
                    self.lc_last[ev.index] = idx
                    if idx == ev.to_lane_index:
                        self.lc_reached[ev.index] = True
                left_edge = lane_id and st.lane_edge.get(lane_id) != ev.from_edge and route_s > ev.decision_s_m
                if route_s >= ev.end_s_m or left_edge:
                    ok = self.lc_reached.get(ev.index, False)
                    first, last = self.lc_first.get(ev.index), self.lc_last.get(ev.index)
                    if first is None or last == first:
                        moved = Command.LANEFOLLOW
                    else:
                        moved = Command.CHANGELANELEFT if last > first else Command.CHANGELANERIGHT
                    self._resolve(ev, moved, ok, t, x, y)
            elif ev.command == Command.LANEFOLLOW and ev.kind != "roundabout":
                if route_s >= ev.end_s_m and on_route:
                    self._resolve(ev, Command.LANEFOLLOW, True, t, x, y)

    def outcomes(self) -> list[CommandOutcome]:
        """One outcome per event, in order; never reached -> executed -1, success None."""
        res = []
        for ev in self.events:
            o = self.out.get(ev.index)
            res.append(o if o is not None else
                       CommandOutcome(ev.index, int(ev.command), -1, None, float(ev.decision_s_m)))
        return res
