"""Route plans: lane-level centreline, lane steps and navigation-command events of a route.

Command rules (docs/DESIGN.md, Commands; right-hand traffic; the direction table and the
45 deg heading rule are :func:`lcs_sumo.core.commands.movement_command`, shared with adherence):

* Junction with more than one non-U-turn passenger successor of the incoming edge: the
  connection direction of the planned lane gives the command (``s`` STRAIGHT, ``l``/``L``
  LEFT, ``r``/``R`` RIGHT, a taken U-turn ``t`` LEFT). If two exits would both be STRAIGHT
  (a Y fork), the leftmost by heading change becomes LEFT and the rightmost RIGHT.
  Off-ramps are a diverge like any other: RIGHT (``r``/``R``), preceded by CHANGELANERIGHT
  events when the ego is not yet on a lane that connects to the ramp.
* Junction with one successor: LANEFOLLOW, but only at real junctions (>= 3 roads meet,
  :func:`netinfo.is_real_junction`) or where the road bends by >= 30 deg at the node (a
  corner the ego must follow); the split nodes of ``netgenerate --turn-lanes``, lane-count
  changes and straight geometry nodes carry no event. On-ramp merges are real junctions
  with one successor: LANEFOLLOW.
* Roundabout (sumolib ``net.getRoundabouts()``): ONE event per traversal, decided at the
  entry (end of the approach edge) and held until the ego is on the exit edge. Its command
  is the overall heading change from the approach edge to the exit edge: within +-45 deg
  STRAIGHT, more to the left LEFT (incl. a full U-turn), more to the right RIGHT. The ring
  nodes passed inside produce no further events. ``to_edge`` is the exit edge taken and
  ``allowed_exits`` all exits of the roundabout.
* Lane changes where the planned lane has no connection to the next route edge:
  CHANGELANELEFT (target index larger, 0 = rightmost) / CHANGELANERIGHT, one event per lane,
  in windows of ``LC_LEN_M`` ending ``LC_MARGIN_M`` before the edge's end.

Every event is announced ``announce_m`` (default 40 m) before its decision point, clipped at
the route start and at the previous event's end, and lasts until ``end_s_m`` (the ego has left
the junction, or the lane-change window has ended). Junction and roundabout commands are
given from the announcement; a lane change only in its execution window (``given_s_m``, the
window start, to its end) and only until the ego is on the target lane
(:meth:`RoutePlan.navigation_at`): given earlier, a policy starts drifting at the
announcement. Between events the command is LANEFOLLOW. The navigation input a policy gets is
the command and the distance to its decision point [m] (``NAV_FAR_M`` when no event is in
force), what a navigation system says ("in 40 m, turn left"). A roundabout has two decision
points: its entry, then, once on the ring, the end of the ring edge where the commanded exit
leaves (``exit_s_m``): the distance counts down to the entry, then to that exit ("take the
exit in 25 m"). Without the second, the input on the ring reads 0 m at every exit and says
nothing of which one to take (the "command+distance" input of the first navigation models,
still given to them: ``navigation_at(..., navigation=)``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from lcs_sumo.core.commands import (NAV_DISTANCE, NAV_FAR_M, Command, heading_command,
                                    late_announce_m,
                                    movement_command)
from lcs_sumo.routes import netinfo
from lcs_sumo.routes.lanes import change_windows, check_edges, edge_points, plan_lanes
from lcs_sumo.routes.netinfo import load_net

__all__ = ["CommandEvent", "LaneStep", "RoutePlan", "command_events", "load_net"]

ANNOUNCE_M = 40.0
_BEND_RAD = math.radians(30.0)  # a one-successor node bending this much is a LANEFOLLOW event


@dataclass(frozen=True)
class LaneStep:
    """The ego's lane on a stretch of the route [s_start_m, s_end_m) [m]."""

    edge_id: str
    lane_index: int
    s_start_m: float
    s_end_m: float


@dataclass(frozen=True)
class CommandEvent:
    """One navigation decision. ``kind``: turn | follow | roundabout | lane_change."""

    index: int
    command: Command
    announce_s_m: float
    decision_s_m: float
    end_s_m: float
    junction_id: str
    from_edge: str
    to_edge: str
    to_lane_index: int
    allowed_exits: tuple[str, ...]
    kind: str = "turn"
    ambiguous: bool = False  # another allowed exit maps to the same command
    #: roundabout: route progress [m] where the ring edge ends from which the commanded exit
    #: leaves (where the ego turns off); None for other events and for a route ending on it
    exit_s_m: float | None = None

    @property
    def given_s_m(self) -> float:
        """Route progress [m] from which the command is given: the announcement, or for a
        lane change the start of its execution window."""
        return self.decision_s_m if self.kind == "lane_change" else self.announce_s_m


def _junction_command(net: Any, edge: Any, conn: Any) -> tuple[Command, tuple[str, ...], bool] | None:
    """(command, allowed exits, ambiguous) at the end of ``edge``; None if no event."""
    succ = netinfo.successors(edge)
    direction = conn.getDirection()
    exits = tuple(sorted(succ))
    if len(succ) <= 1 and direction != "t":
        bend = abs(netinfo.turn_angle_rad(edge, conn.getTo())) >= _BEND_RAD
        if bend or netinfo.is_real_junction(edge.getToNode()):
            return Command.LANEFOLLOW, exits, False
        return None
    angles = {to: netinfo.turn_angle_rad(edge, net.getEdge(to)) for to in succ}
    cmds = {}
    for to, conns in succ.items():
        d = conns[0].getDirection()
        cmds[to] = movement_command(d, angles[to])
    chosen = conn.getTo().getID()
    cmd = movement_command(direction, netinfo.turn_angle_rad(edge, conn.getTo()))
    if direction == "t":
        return Command.LEFT, exits, False
    straight = [to for to, c in cmds.items() if c is Command.STRAIGHT]
    if cmd is Command.STRAIGHT and len(straight) > 1:
        order = sorted(straight, key=lambda to: angles[to])
        cmd = Command.RIGHT if chosen == order[0] else Command.LEFT if chosen == order[-1] else cmd
        cmds = dict(cmds)
        cmds[order[0]], cmds[order[-1]] = Command.RIGHT, Command.LEFT
    ambiguous = sum(1 for to, c in cmds.items() if c is cmd and to != chosen) > 0
    return cmd, exits, ambiguous


@dataclass
class RoutePlan:
    """Everything the world, the expert and the monitors need to know about one route."""

    edges: tuple[str, ...]
    lanes: list[LaneStep]
    polyline_m: np.ndarray
    s_m: np.ndarray
    length_m: float
    events: list[CommandEvent]
    junctions: list[LaneStep] = field(default_factory=list)  # internal lanes, ids start ':'
    edge_s_m: dict[str, tuple[float, float]] = field(default_factory=dict)  # first occurrence
    conns: list = field(default_factory=list, repr=False)  # sumolib Connection per transition

    @classmethod
    def build(cls, net: Any, edges: list[str] | tuple[str, ...], start_lane: int | None = None,
              announce_m: float = ANNOUNCE_M) -> "RoutePlan":
        """Plan a route on a sumolib net (read with internal lanes, see :func:`load_net`)."""
        if not (isinstance(announce_m, (int, float)) and announce_m > 0):
            raise ValueError(f"expected announce_m > 0 [m], got {announce_m!r}")
        objs = check_edges(net, list(edges))
        steps = plan_lanes(objs, start_lane)
        raw: list[np.ndarray] = []
        n_raw = 0
        marks = []  # per edge: (start idx, end idx, [(w0 idx, w1 idx)], [(lane, s0 idx, s1 idx)])
        for e, st in zip(objs, steps):
            pts, wins = edge_points(e, st)
            start = n_raw
            raw.append(pts)
            n_raw += len(pts)
            internal = []
            if st.conn is not None:
                for ln in netinfo.internal_chain(net, st.conn):
                    shp = np.asarray([p[:2] for p in ln.getShape()], dtype=float)
                    internal.append((ln.getID(), n_raw - 1, n_raw + len(shp) - 1))
                    raw.append(shp)
                    n_raw += len(shp)
            marks.append((start, start + len(pts) - 1, [(start + a, start + b) for a, b in wins],
                          internal))
        pts = np.concatenate(raw)
        seg = np.hypot(*np.diff(pts, axis=0).T)
        cum = np.concatenate([[0.0], np.cumsum(seg)])
        length = float(cum[-1])
        n = max(2, int(math.floor(length)) + 1)
        s = np.arange(n, dtype=float)
        if s[-1] < length - 1e-6:
            s = np.append(s, length)
        keep = np.concatenate([[True], seg > 1e-9])
        cs, px, py = cum[keep], pts[keep, 0], pts[keep, 1]
        poly = np.stack([np.interp(s, cs, px), np.interp(s, cs, py)], axis=1)

        lane_steps, junctions, edge_s = [], [], {}
        for e, st, (i0, i1, wins, internal) in zip(objs, steps, marks):
            s0, s1 = float(cum[i0]), float(cum[i1])
            edge_s.setdefault(e.getID(), (s0, s1))
            sgn = 1 if st.exit >= st.entry else -1
            cuts = [s0] + [0.5 * (cum[a] + cum[b]) for a, b in wins] + [s1]
            for j in range(len(cuts) - 1):
                lane_steps.append(LaneStep(e.getID(), st.entry + sgn * j, float(cuts[j]),
                                           float(cuts[j + 1])))
            for lid, a, b in internal:
                eid, li = lid.rsplit("_", 1)
                junctions.append(LaneStep(eid, int(li), float(cum[a]), float(cum[b])))

        raw_events = _raw_events(net, objs, steps, marks, cum)
        events, prev_end = [], 0.0
        for k, ev in enumerate(sorted(raw_events, key=lambda x: x["decision_s_m"])):
            d = ev["decision_s_m"]
            ann = min(d, max(d - announce_m, prev_end, 0.0))
            events.append(CommandEvent(index=k, announce_s_m=float(ann), **ev))
            prev_end = max(prev_end, ev["end_s_m"])
        return cls(tuple(edges), lane_steps, poly, s, length, events, junctions, edge_s,
                   [st.conn for st in steps[:-1]])

    # ---- queries -------------------------------------------------------------------------
    def event_at(self, s_m: float) -> CommandEvent | None:
        """The event in force at route progress ``s_m`` [m] (given and not yet ended)."""
        for ev in self.events:
            if ev.given_s_m <= s_m < ev.end_s_m:
                return ev
        return None

    def command_at(self, s_m: float) -> Command:
        ev = self.event_at(s_m)
        return ev.command if ev is not None else Command.LANEFOLLOW

    def navigation_at(self, s_m: float, lane_id: str = "",
                      navigation: str = NAV_DISTANCE) -> tuple[Command, float]:
        """(command, distance to its decision point [m]) at progress ``s_m`` [m] with the ego
        on ``lane_id``: a lane change ends for the ego once it is on the target lane (then
        LANEFOLLOW); no event in force gives (LANEFOLLOW, NAV_FAR_M). ``navigation`` names
        the input (lcs_sumo.core.commands): past a roundabout's entry, NAV_DISTANCE counts
        down to the commanded exit (``exit_s_m``); NAV_DISTANCE_V1 stays at 0 m; a late input
        (``command+distance/v2@Lm``) gives a junction or roundabout command only from L m
        before its decision point, LANEFOLLOW before."""
        ev = self.event_at(s_m)
        if ev is None:
            return Command.LANEFOLLOW, NAV_FAR_M
        if ev.kind == "lane_change" and lane_id == f"{ev.to_edge}_{ev.to_lane_index}":
            return Command.LANEFOLLOW, NAV_FAR_M
        late = late_announce_m(navigation)
        if late is not None:
            if ev.kind != "lane_change" and s_m < ev.decision_s_m - late:
                return Command.LANEFOLLOW, NAV_FAR_M  # not announced yet
            navigation = NAV_DISTANCE
        target = ev.decision_s_m
        if (navigation == NAV_DISTANCE and ev.exit_s_m is not None
                and s_m >= ev.decision_s_m):
            target = ev.exit_s_m
        return ev.command, float(min(max(target - s_m, 0.0), NAV_FAR_M))

    def next_event(self, s_m: float) -> CommandEvent | None:
        """The first event whose end lies ahead of ``s_m`` [m]."""
        for ev in self.events:
            if ev.end_s_m > s_m:
                return ev
        return None

    def point_at(self, s_m: float) -> np.ndarray:
        """Centreline position [m] at route progress ``s_m`` [m] (clipped to the route)."""
        s_m = float(np.clip(s_m, 0.0, self.length_m))
        return np.array([np.interp(s_m, self.s_m, self.polyline_m[:, 0]),
                         np.interp(s_m, self.s_m, self.polyline_m[:, 1])])

    def lane_at(self, s_m: float) -> LaneStep | None:
        """The lane (normal or internal) the ego should be on at ``s_m`` [m]."""
        for st in self.lanes + self.junctions:
            if st.s_start_m <= s_m < st.s_end_m:
                return st
        return self.lanes[-1] if s_m >= self.length_m else None



def _raw_events(net: Any, objs: list, steps: list, marks: list, cum: np.ndarray) -> list[dict]:
    """Event fields (all but index/announce) in route order."""
    rb_of = netinfo.roundabout_of(net)
    out: list[dict] = []
    n = len(objs)
    skip_until = -1
    for i, (e, st, (i0, i1, wins, _)) in enumerate(zip(objs, steps, marks)):
        node = e.getToNode().getID()
        sgn = 1 if st.exit >= st.entry else -1
        for j, (a, b) in enumerate(wins):
            out.append(dict(command=Command.CHANGELANELEFT if sgn > 0 else Command.CHANGELANERIGHT,
                            decision_s_m=float(cum[a]), end_s_m=float(cum[b]), junction_id=node,
                            from_edge=e.getID(), to_edge=e.getID(),
                            to_lane_index=st.entry + sgn * (j + 1), allowed_exits=(),
                            kind="lane_change"))
        if i >= n - 1 or i < skip_until:
            continue
        nxt = objs[i + 1]
        decision, after = float(cum[i1]), float(cum[marks[i + 1][0]])
        rb = rb_of.get(nxt.getID())
        if rb is not None and rb_of.get(e.getID()) is not rb:
            ring = set(rb.getEdges())
            k = i + 1
            while k < n and objs[k].getID() in ring:
                k += 1
            if k < n:
                cmd = heading_command(netinfo.turn_angle_rad(e, objs[k]))
                exit_edge, end = objs[k].getID(), float(cum[marks[k][0]])
                lane = steps[k].entry
                # the ego turns off at the end of the last ring edge before the exit edge
                exit_s = float(cum[marks[k - 1][1]])  # objs[i + 1] is a ring edge: k > i + 1
            else:  # route ends on the ring: follow it
                cmd, exit_edge, end, lane = Command.LANEFOLLOW, objs[-1].getID(), float(cum[-1]), 0
                exit_s = None
            out.append(dict(command=cmd, decision_s_m=decision, end_s_m=end, junction_id=node,
                            from_edge=e.getID(), to_edge=exit_edge, to_lane_index=lane,
                            allowed_exits=netinfo.roundabout_exits(net, rb), kind="roundabout",
                            exit_s_m=exit_s))
            skip_until = k
            continue
        res = _junction_command(net, e, st.conn)
        if res is None:
            continue
        cmd, exits, amb = res
        out.append(dict(command=cmd, decision_s_m=decision, end_s_m=after, junction_id=node,
                        from_edge=e.getID(), to_edge=nxt.getID(),
                        to_lane_index=st.conn.getToLane().getIndex(), allowed_exits=exits,
                        kind="follow" if cmd is Command.LANEFOLLOW else "turn", ambiguous=amb))
    return out


def command_events(net: Any, edges: list[str] | tuple[str, ...]) -> list[CommandEvent]:
    """The command events of a route (``RoutePlan.build(net, edges).events``)."""
    return RoutePlan.build(net, edges).events


# keep the helper importable from here for callers that plan windows themselves
__all__ += ["change_windows"]
