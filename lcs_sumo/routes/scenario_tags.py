"""Scenario tags and ``scenario_params`` a route's geometry supports.

Contract with the world's scenario actors (every value is route progress [m] of the ego,
except ``pos_m``, a position [m] along ``edge``):

* every tag: ``{"trigger_s": float}``; for the maneuver tags (turn_left, turn_right,
  straight, unprotected_left, highway_merge, lane_change_turn_lane, roundabout) it is the
  announce point of the tagged maneuver, for dense_traffic 0.
* ``lead_brake``: + ``gap_m`` 20.0, ``decel_mps2`` 8.0: a lead vehicle placed gap_m ahead of
  the ego on the route brakes hard when the ego passes trigger_s.
* ``cut_in``: + ``side`` ("left"|"right"), ``edge``: trigger_s lies on ``edge``, where the
  ego's planned lane has a passenger lane on that side for >= 50 m.
* ``pedestrian_crossing``: + ``edge``, ``pos_m``: a person steps onto the road at pos_m of
  route edge ``edge``, 25 m ahead of the ego when it passes trigger_s.
* ``red_light``: + ``tls_id``: the ego's next signal (at the route's first signalised
  junction) is forced red when the ego passes trigger_s (50 m before its stop line).
"""

from __future__ import annotations

import math
import random
from typing import Any

from lcs_sumo.core.commands import Command
from lcs_sumo.routes import netinfo

LEAD_GAP_M = 20.0
LEAD_DECEL_MPS2 = 8.0
HIGHWAY_SPEED_MPS = 16.0


def _conn_of(plan: Any, ev: Any) -> Any:
    for c in plan.conns:
        if c is not None and c.getFrom().getID() == ev.from_edge and c.getTo().getID() == ev.to_edge:
            return c
    return None


def _permissive(net: Any, conn: Any) -> bool:
    """A signalised connection that has a green-yield ('g') phase."""
    try:
        tls = net.getTLS(conn.getTLSID())
        idx = conn.getTLLinkIndex()
        for prog in tls.getPrograms().values():
            if any(len(ph.state) > idx and ph.state[idx] == "g" for ph in prog.getPhases()):
                return True
    except Exception:
        return False
    return False


def _has_oncoming(net: Any, ev: Any) -> bool:
    e = net.getEdge(ev.from_edge)
    h = netinfo.end_heading_rad(e.getShape())
    for other in e.getToNode().getIncoming():
        if other is e or not netinfo.drivable(other):
            continue
        d = abs(netinfo.wrap_rad(netinfo.end_heading_rad(other.getShape()) - h))
        if d > math.radians(135) and netinfo.successors(other):
            return True
    return False


def scenario_candidates(net: Any, plan: Any, has_crossings: bool) -> dict[str, dict]:
    """``{tag: scenario_params}`` for every tag this route supports."""
    out: dict[str, dict] = {"dense_traffic": {"trigger_s": 0.0}}
    evs = plan.events
    for j, ev in enumerate(evs):
        trig = {"trigger_s": round(ev.announce_s_m, 1)}
        conn = _conn_of(plan, ev) if ev.kind in ("turn", "follow") else None
        tls = conn.getTLSID() if conn is not None else ""
        if ev.kind == "turn" and tls:
            tag = {Command.LEFT: "turn_left", Command.RIGHT: "turn_right",
                   Command.STRAIGHT: "straight"}.get(ev.command)
            if tag:
                out.setdefault(tag, trig)
            out.setdefault("red_light", {"trigger_s": round(max(0.0, ev.decision_s_m - 50.0), 1),
                                         "tls_id": tls})
        if ev.kind == "turn" and ev.command is Command.LEFT and _has_oncoming(net, ev):
            if not tls or _permissive(net, conn):
                out.setdefault("unprotected_left", trig)
        if ev.kind == "roundabout":
            out.setdefault("roundabout", trig)
        if ev.kind == "follow" and conn is not None:
            to = net.getEdge(ev.to_edge)
            feeders = [e for e in to.getIncoming() if netinfo.drivable(e)]
            if len(feeders) >= 2 and to.getSpeed() >= HIGHWAY_SPEED_MPS:
                out.setdefault("highway_merge", trig)
        if ev.kind == "lane_change" and j + 1 < len(evs) and evs[j + 1].kind == "turn" \
                and evs[j + 1].command in (Command.LEFT, Command.RIGHT):
            out.setdefault("lane_change_turn_lane", trig)
    if plan.length_m >= 80.0:
        hi = min(plan.length_m - LEAD_GAP_M - 30.0, 80.0)
        out["lead_brake"] = {"trigger_s": round(min(15.0, hi), 1), "gap_m": LEAD_GAP_M,
                             "decel_mps2": LEAD_DECEL_MPS2}
    for st in plan.lanes:
        if st.s_end_m - st.s_start_m < 50.0 or st.s_start_m + 5.0 > plan.length_m - 40.0:
            continue
        lanes = netinfo.passenger_lanes(net.getEdge(st.edge_id))
        for side, nb in (("left", st.lane_index + 1), ("right", st.lane_index - 1)):
            if nb in lanes and "cut_in" not in out:
                out["cut_in"] = {"trigger_s": round(st.s_start_m + 5.0, 1), "side": side,
                                 "edge": st.edge_id}
    if has_crossings:
        for eid, (s0, s1) in plan.edge_s_m.items():
            if s1 - s0 >= 50.0 and s0 + 0.6 * (s1 - s0) < plan.length_m - 20.0:
                pos = round(0.6 * (s1 - s0), 1)
                out["pedestrian_crossing"] = {"trigger_s": round(max(0.0, s0 + pos - 25.0), 1),
                                              "edge": eid, "pos_m": pos}
                break
    return out


def pick_scenario(net: Any, plan: Any, rng: random.Random, has_crossings: bool,
                  weights: dict[str, float] | None = None) -> tuple[str, dict]:
    """One supported tag drawn with ``weights`` (default 1 each; 0 disables a tag)."""
    cands = scenario_candidates(net, plan, has_crossings)
    tags = sorted(cands)
    w = [max(0.0, (weights or {}).get(t, 1.0)) for t in tags]
    if sum(w) <= 0:
        return "dense_traffic", cands["dense_traffic"]
    tag = rng.choices(tags, weights=w)[0]
    return tag, cands[tag]
