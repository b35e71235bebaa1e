"""Read-only helpers over a sumolib network: passenger lanes, successors, junction kinds.

Everything here works on normal edges (``edge.getFunction() == ""``) and on lanes that allow
the ``passenger`` vClass, so sidewalks, bike lanes, bus lanes and internal/walking-area edges
never become part of an ego route.
"""

from __future__ import annotations

import math
from functools import lru_cache
from pathlib import Path
from typing import Any

from lcs_sumo.core.errors import NetworkError

VCLASS = "passenger"


@lru_cache(maxsize=16)
def _load_net_cached(path: str) -> Any:
    import sumolib

    return sumolib.net.readNet(path, withInternal=True)


def load_net(path: str | Path) -> Any:
    """Read a SUMO network with internal lanes, cached per process by resolved path."""
    p = Path(path).resolve()
    if not p.is_file():
        raise NetworkError(f"expected a SUMO network file, got missing path '{path}'")
    try:
        return _load_net_cached(str(p))
    except Exception as exc:  # sumolib raises plain xml/sax errors
        raise NetworkError(f"cannot read network '{path}': {exc}") from None


def is_normal(edge: Any) -> bool:
    return edge.getFunction() == ""


def passenger_lanes(edge: Any) -> list[int]:
    """Indices (0 = rightmost) of the lanes of ``edge`` that allow passenger cars."""
    return [ln.getIndex() for ln in edge.getLanes() if ln.allows(VCLASS)]


def drivable(edge: Any) -> bool:
    return is_normal(edge) and bool(passenger_lanes(edge))


def connections_to(edge: Any, to_edge: Any) -> list[Any]:
    """Connections from passenger lanes of ``edge`` to passenger lanes of ``to_edge``."""
    out = []
    for ln in edge.getLanes():
        if not ln.allows(VCLASS):
            continue
        for c in ln.getOutgoing():
            if c.getTo() is to_edge and c.getToLane().allows(VCLASS):
                out.append(c)
    return out


def successors(edge: Any, include_uturn: bool = False) -> dict[str, list[Any]]:
    """Passenger successor edges of ``edge``: ``{to_edge_id: [connections]}``.

    U-turns (direction ``t``) are left out unless ``include_uturn``; they never count as a
    choice when deciding whether a junction is a decision point (docs/DESIGN.md, Commands).
    """
    out: dict[str, list[Any]] = {}
    for ln in edge.getLanes():
        if not ln.allows(VCLASS):
            continue
        for c in ln.getOutgoing():
            to = c.getTo()
            if not is_normal(to) or not c.getToLane().allows(VCLASS):
                continue
            if c.getDirection() == "t" and not include_uturn:
                continue
            out.setdefault(to.getID(), []).append(c)
    return out


def _raw_neighbours(node: Any) -> set[Any]:
    out = {e.getFromNode() for e in node.getIncoming() if drivable(e)}
    out |= {e.getToNode() for e in node.getOutgoing() if drivable(e)}
    out.discard(node)
    return out


def _arm_end(node: Any, first: Any) -> str:
    """Walk from ``node`` through ``first`` and on through pass-through nodes (<= 2 roads)."""
    prev, cur = node, first
    for _ in range(32):
        nb = _raw_neighbours(cur)
        if len(nb) != 2:
            break
        nxt = next(iter(nb - {prev}), None)
        if nxt is None or nxt is node:
            break
        prev, cur = cur, nxt
    return cur.getID()


def is_real_junction(node: Any) -> bool:
    """A node where at least three distinct roads meet (for passenger cars).

    Neighbouring nodes are followed through pass-through nodes (two neighbours: geometry
    points, the lane-count split nodes of ``netgenerate --turn-lanes``), so a road whose two
    directions were split at different places still counts as one arm.
    """
    nb = _raw_neighbours(node)
    if len(nb) < 3:
        return False
    return len({_arm_end(node, m) for m in nb}) >= 3


def heading_rad(p0: tuple[float, float], p1: tuple[float, float]) -> float:
    return math.atan2(p1[1] - p0[1], p1[0] - p0[0])


def wrap_rad(a: float) -> float:
    return (a + math.pi) % (2.0 * math.pi) - math.pi


def end_heading_rad(shape: list) -> float:
    """Heading [rad] of the last segment of a lane shape."""
    return heading_rad(shape[-2][:2], shape[-1][:2])


def start_heading_rad(shape: list) -> float:
    """Heading [rad] of the first segment of a lane shape."""
    return heading_rad(shape[0][:2], shape[1][:2])


def turn_angle_rad(from_edge: Any, to_edge: Any) -> float:
    """Heading change [rad] (CCW positive) from the end of one edge to the start of another."""
    return wrap_rad(start_heading_rad(to_edge.getShape()) - end_heading_rad(from_edge.getShape()))


def roundabout_of(net: Any) -> dict[str, Any]:
    """``{edge_id: roundabout}`` for every edge that lies on a roundabout."""
    out = {}
    for rb in net.getRoundabouts():
        for eid in rb.getEdges():
            out[eid] = rb
    return out


def roundabout_exits(net: Any, rb: Any) -> tuple[str, ...]:
    """Edges by which a passenger car can leave a roundabout."""
    ring = set(rb.getEdges())
    exits = set()
    for eid in rb.getEdges():
        for to in successors(net.getEdge(eid), include_uturn=True):
            if to not in ring:
                exits.add(to)
    return tuple(sorted(exits))


def internal_chain(net: Any, conn: Any) -> list[Any]:
    """Internal lanes a connection drives through (empty if the net has no internal links)."""
    lanes = []
    via = conn.getViaLaneID()
    target = conn.getToLane()
    guard = 0
    while via and guard < 8:
        guard += 1
        try:
            lane = net.getLane(via)
        except Exception:
            break
        lanes.append(lane)
        nxt = ""
        for c in lane.getOutgoing():
            if c.getToLane() is target:
                nxt = c.getViaLaneID()
                break
        via = nxt
    return lanes
