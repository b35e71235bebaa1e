"""Towns: the committed networks rebuild exactly and really have the features they claim."""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from collections import defaultdict
from functools import lru_cache

import pytest
import sumolib

from lcs_sumo import towns
from lcs_sumo.tools import towns as towns_tool
from lcs_sumo.cli import main_guard
from lcs_sumo.core.errors import UnknownNameError

TOWNS = towns.list_towns()
REQUIRED = set(towns.FEATURES)


@lru_cache(maxsize=None)
def net_of(town: str):
    return sumolib.net.readNet(str(towns.town_net_path(town)), withPedestrianConnections=True, withPrograms=True)


@lru_cache(maxsize=None)
def xml_of(town: str) -> ET.Element:
    return ET.parse(towns.town_net_path(town)).getroot()


def road_edges(net) -> list:
    """Normal (non-internal) edges a passenger car may use."""
    return [e for e in net.getEdges() if not e.getID().startswith(":") and e.allows("passenger")]


def car_lanes(edge) -> list:
    return [lane for lane in edge.getLanes() if lane.allows("passenger")]


def lane_dirs(lane) -> set[str]:
    return {c.getDirection() for c in lane.getOutgoing() if c.getTo().allows("passenger")}


def heading(shape, at_end: bool) -> float:
    (x0, y0), (x1, y1) = (shape[-2], shape[-1]) if at_end else (shape[0], shape[1])
    return math.atan2(y1 - y0, x1 - x0)


def angle_between(a: float, b: float) -> float:
    return abs((a - b + math.pi) % (2 * math.pi) - math.pi)


# ---------------------------------------------------------------- feature detectors
def has_protected_left(town: str) -> bool:
    """Some phase: a left link green 'G' while the opposite approach's straight link is red."""
    net = net_of(town)
    for tls in net.getTrafficLights():
        links = []  # (link index, direction, approach heading [rad])
        for in_lane, out_lane, index in tls.getConnections():
            for c in in_lane.getOutgoing():
                if c.getToLane() == out_lane:
                    links.append((index, c.getDirection(), heading(in_lane.getShape(), True)))
        for program in tls.getPrograms().values():
            for phase in program.getPhases():
                s = phase.state
                for li, ld, lh in links:
                    if ld != "l" or s[li] != "G":
                        continue
                    opposite = [si for si, sd, sh in links if sd == "s" and angle_between(sh, lh) > 2.5]
                    if opposite and all(s[si] == "r" for si in opposite):
                        return True
    return False


def has_roundabout(town: str) -> bool:
    return any(len(r.getNodes()) >= 3 for r in net_of(town).getRoundabouts())


def arm_count(node) -> int:
    """Road arms of a junction: distinct bearings [rad] of its car edges, seen from the node."""
    bearings = []
    for edge in node.getIncoming() + node.getOutgoing():
        if edge.getID().startswith(":") or not edge.allows("passenger"):
            continue
        shape = edge.getShape()
        if edge.getFromNode() is node:
            bearings.append(heading(shape, False))
        else:
            bearings.append(heading(shape, True) + math.pi)
    arms: list[float] = []
    for b in bearings:
        if all(angle_between(a, b) > 0.35 for a in arms):
            arms.append(b)
    return len(arms)


def has_t_junction(town: str) -> bool:
    return any(arm_count(n) == 3 for n in net_of(town).getNodes())


def has_priority(town: str) -> bool:
    """An unsignalised priority junction with at least three arms and a yielding (minor) link."""
    root = xml_of(town)
    minor_from = {c.get("from") for c in root.iter("connection") if c.get("state") == "m"}
    for node in net_of(town).getNodes():
        if node.getType() == "priority" and arm_count(node) >= 3:
            if any(e.getID() in minor_from for e in node.getIncoming()):
                return True
    return False


def has_multilane_turn_lanes(town: str) -> bool:
    """An edge with >= 3 car lanes, one of them left-only and one without any left turn."""
    for edge in road_edges(net_of(town)):
        lanes = car_lanes(edge)
        if len(lanes) < 3:
            continue
        dirs = [lane_dirs(lane) for lane in lanes]
        left_only = any(d and d <= {"l", "L"} for d in dirs)
        no_left = any(d and not (d & {"l", "L"}) for d in dirs)
        if left_only and no_left:
            return True
    return False


def has_highway_ramps(town: str) -> bool:
    """A fast (>= 22 m/s) multi-lane road that a slower ramp merges into and one diverges from."""
    net = net_of(town)
    fast = {e.getID() for e in road_edges(net) if e.getSpeed() >= 22.0 and len(car_lanes(e)) >= 3}
    merge = diverge = False
    for edge in road_edges(net):
        if edge.getID() in fast or edge.getSpeed() >= 22.0:
            continue
        outs = {c.getTo().getID() for lane in edge.getLanes() for c in lane.getOutgoing()}
        ins = {e.getID() for e in edge.getIncoming()}
        if outs & fast and any(e.getID() in fast for e in edge.getToNode().getIncoming()):
            merge = True
        if ins & fast and any(e.getID() in fast for e in edge.getFromNode().getOutgoing()):
            diverge = True
    return merge and diverge


def has_sidewalks(town: str) -> bool:
    edges = road_edges(net_of(town))
    with_walk = [e for e in edges if any(lane.allows("pedestrian") and not lane.allows("passenger")
                                         for lane in e.getLanes())]
    return len(with_walk) >= 0.8 * len(edges)


def has_crossings(town: str) -> bool:
    crossings = [e for e in xml_of(town).iter("edge") if e.get("function") == "crossing"]
    nodes = {e.get("id")[1:].rsplit("_c", 1)[0] for e in crossings}
    return len(crossings) >= 8 and len(nodes) >= 3


def edge_geometry_counts(town: str) -> tuple[int, int, int]:
    """(road edges, edges with a segment > 10 deg off the axes, curved edges of >= 3 points)."""
    edges = road_edges(net_of(town))
    off_axis = curved = 0
    for edge in edges:
        shape = edge.getShape()
        angles = [math.degrees(math.atan2(y1 - y0, x1 - x0)) % 90 for (x0, y0), (x1, y1) in zip(shape, shape[1:])]
        off_axis += any(10 < a < 80 for a in angles)
        curved += len(shape) >= 3
    return len(edges), off_axis, curved


def has_irregular(town: str) -> bool:
    """Many road segments off the grid axes."""
    n, off_axis, _ = edge_geometry_counts(town)
    return off_axis >= 0.3 * n


DETECTORS = {
    "tls_protected_left": has_protected_left,
    "priority": has_priority,
    "t_junction": has_t_junction,
    "roundabout": has_roundabout,
    "multilane_turn_lanes": has_multilane_turn_lanes,
    "highway_ramps": has_highway_ramps,
    "sidewalks": has_sidewalks,
    "crossings": has_crossings,
    "irregular": has_irregular,
}


# ---------------------------------------------------------------- catalogue and API
def test_catalogue_covers_all_features_and_holds_one_out():
    assert len(TOWNS) >= 6
    claimed = set()
    for town in TOWNS:
        info = towns.town_info(town)
        assert set(info["features"]) <= REQUIRED, town
        assert info["build"]["tool"] in towns.TOOLS
        claimed |= set(info["features"])
    assert claimed == REQUIRED
    held = [t for t in TOWNS if towns.is_held_out(t)]
    assert len(held) >= 1 and len(held) < len(TOWNS)
    assert set(DETECTORS) == REQUIRED


def test_unknown_town_raises_with_suggestion():
    with pytest.raises(UnknownNameError, match="did you mean 'old_town'"):
        towns.town_net_path("old_twn")
    with pytest.raises(UnknownNameError):
        towns.is_held_out("nowhere")
    assert main_guard(towns_tool.main, ["build", "nowhere"]) == 2


def test_rebuild_equals_committed(tmp_path):
    built = towns.build_all(tmp_path)
    assert [p.name for p in built] == [f"{t}.net.xml" for t in TOWNS]
    for town, path in zip(TOWNS, built):
        assert towns.nets_equal(path, towns.town_net_path(town)), f"{town} differs from committed"
    # the comparison really looks past the header: a changed coordinate is caught
    text = built[0].read_text().replace('<location netOffset="', '<location netOffset="1', 1)
    built[0].write_text(text)
    assert not towns.nets_equal(built[0], towns.town_net_path(TOWNS[0]))


def test_check_cli_passes_on_committed():
    assert main_guard(towns_tool.main, ["build", "--check", TOWNS[0]]) == 0


# ---------------------------------------------------------------- features and sanity
@pytest.mark.parametrize("town", TOWNS)
def test_claimed_features_present(town):
    for feature in towns.town_info(town)["features"]:
        assert DETECTORS[feature](town), f"{town} claims {feature} but the net lacks it"


def test_some_irregular_town_has_curved_streets():
    curvy = [t for t in TOWNS if "irregular" in towns.town_info(t)["features"]
             and edge_geometry_counts(t)[2] >= 0.2 * edge_geometry_counts(t)[0]]
    assert curvy


def test_detectors_reject_towns_without_the_feature():
    """The detectors discriminate: a plain single-lane grid has none of the rich features."""
    assert not has_protected_left("grid_priority")
    assert not has_roundabout("grid_priority")
    assert not has_highway_ramps("grid_priority")
    assert not has_sidewalks("grid_priority")
    assert not has_crossings("grid_priority")
    assert not has_irregular("grid_priority")
    assert not has_multilane_turn_lanes("grid_priority")
    net = net_of("grid_priority")  # 5x4 grid: inner nodes have 4 arms, border 3, corners 2
    assert [arm_count(net.getNode(n)) for n in ("B1", "A1", "A0")] == [4, 3, 2]


@pytest.mark.parametrize("town", TOWNS)
def test_town_is_small_clean_and_drivable(town):
    net = net_of(town)
    (x0, y0), (x1, y1) = net.getBBoxXY()
    assert 250 <= max(x1 - x0, y1 - y0) <= 900, "town should be roughly 300-800 m across"
    edges = road_edges(net)
    for edge in edges:
        assert edge.getLength() >= 10.0, f"tiny edge {edge.getID()}"
        for lane in car_lanes(edge):
            assert lane.getWidth() >= 3.2, f"narrow lane {lane.getID()}"
            assert "t" not in lane_dirs(lane), f"turnaround on {lane.getID()}"
    # strongly connected core over car connections: most edges reach each other
    succ = defaultdict(set)
    for edge in edges:
        for lane in car_lanes(edge):
            for c in lane.getOutgoing():
                succ[edge.getID()].add(c.getTo().getID())
    core = largest_scc([e.getID() for e in edges], succ)
    assert len(core) >= 0.7 * len(edges)
    # many decisions: edges in the core with >= 2 successors, and left/right/straight all occur
    choices = [e for e in core if len(succ[e]) >= 2]
    assert len(choices) >= 10
    dirs = {c.getDirection() for e in edges for lane in car_lanes(e) for c in lane.getOutgoing()}
    assert {"l", "r", "s"} <= dirs


def largest_scc(nodes: list[str], succ: dict[str, set[str]]) -> set[str]:
    """Kosaraju on the edge graph (iterative)."""
    order, seen = [], set()
    for start in nodes:
        if start in seen:
            continue
        stack = [(start, iter(succ[start]))]
        seen.add(start)
        while stack:
            node, it = stack[-1]
            nxt = next((n for n in it if n not in seen), None)
            if nxt is None:
                order.append(node)
                stack.pop()
            else:
                seen.add(nxt)
                stack.append((nxt, iter(succ[nxt])))
    pred = defaultdict(set)
    for a, bs in succ.items():
        for b in bs:
            pred[b].add(a)
    best, assigned = set(), set()
    for start in reversed(order):
        if start in assigned:
            continue
        comp, stack = set(), [start]
        assigned.add(start)
        while stack:
            node = stack.pop()
            comp.add(node)
            for p in pred[node]:
                if p not in assigned:
                    assigned.add(p)
                    stack.append(p)
        best = max(best, comp, key=len)
    return best
