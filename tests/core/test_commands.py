"""Command derivation on small hand-made networks (netconvert in tmp_path)."""

from __future__ import annotations

import math
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from lcs_sumo.core.commands import Command, executed_command, heading_command, movement_command
from lcs_sumo.core.errors import NetworkError
from lcs_sumo.core.projection import RouteProjector
from lcs_sumo.routes.plan import RoutePlan, command_events, load_net

NETCONVERT = os.path.join(os.path.dirname(sys.executable), "netconvert")


def _net(tmp: Path, name: str, nodes: str, edges: str, cons: str = "", extra=()) -> object:
    (tmp / f"{name}.nod.xml").write_text(f"<nodes>{nodes}</nodes>")
    (tmp / f"{name}.edg.xml").write_text(f"<edges>{edges}</edges>")
    cmd = [NETCONVERT, "-n", str(tmp / f"{name}.nod.xml"), "-e", str(tmp / f"{name}.edg.xml"),
           "-o", str(tmp / f"{name}.net.xml"), "--no-turnarounds", *extra]
    if cons:
        (tmp / f"{name}.con.xml").write_text(f"<connections>{cons}</connections>")
        cmd += ["-x", str(tmp / f"{name}.con.xml")]
    subprocess.run(cmd, check=True, capture_output=True)
    return load_net(tmp / f"{name}.net.xml")


def _two_way(a: str, b: str, lanes: int = 1) -> str:
    return (f'<edge id="{a}{b}" from="{a}" to="{b}" numLanes="{lanes}"/>'
            f'<edge id="{b}{a}" from="{b}" to="{a}" numLanes="{lanes}"/>')


@pytest.fixture(scope="module")
def cross(tmp_path_factory):
    """4-way priority junction C with 200 m arms N, S, E, W."""
    nodes = ('<node id="C" x="0" y="0" type="priority"/><node id="N" x="0" y="200"/>'
             '<node id="S" x="0" y="-200"/><node id="E" x="200" y="0"/>'
             '<node id="W" x="-200" y="0"/>')
    edges = "".join(_two_way(x, "C") for x in "NSEW")
    return _net(tmp_path_factory.mktemp("cross"), "cross", nodes, edges)


@pytest.mark.parametrize("exit_edge,cmd", [("CE", Command.RIGHT), ("CN", Command.STRAIGHT),
                                           ("CW", Command.LEFT)])
def test_four_way(cross, exit_edge, cmd):
    (ev,) = command_events(cross, ["SC", exit_edge])
    assert ev.command is cmd and ev.kind == "turn"
    assert ev.to_edge == exit_edge and ev.from_edge == "SC" and ev.junction_id == "C"
    assert set(ev.allowed_exits) == {"CE", "CN", "CW"}


def test_announce_and_command_at(cross):
    plan = RoutePlan.build(cross, ["SC", "CW"])
    (ev,) = plan.events
    assert ev.decision_s_m == pytest.approx(cross.getEdge("SC").getLength(), abs=0.5)
    assert ev.announce_s_m == pytest.approx(ev.decision_s_m - 40.0)
    assert ev.end_s_m > ev.decision_s_m + 5.0  # through the junction's internal lane
    assert plan.command_at(ev.announce_s_m - 1.0) is Command.LANEFOLLOW
    assert plan.command_at(ev.announce_s_m + 0.1) is Command.LEFT
    assert plan.command_at(ev.end_s_m - 0.1) is Command.LEFT
    assert plan.command_at(ev.end_s_m + 0.1) is Command.LANEFOLLOW
    short = RoutePlan.build(cross, ["SC", "CW"], announce_m=30.0)
    assert short.events[0].announce_s_m == pytest.approx(ev.decision_s_m - 30.0)


def test_polyline_and_project(cross):
    plan = RoutePlan.build(cross, ["SC", "CW"])
    steps = np.diff(plan.s_m)
    assert np.allclose(steps[:-1], 1.0) and plan.s_m[-1] == pytest.approx(plan.length_m)
    assert plan.polyline_m.shape == (len(plan.s_m), 2)
    p = plan.point_at(100.0)
    projector = RouteProjector(plan.polyline_m, plan.s_m)
    q = p + np.array([1.5, 0.0])  # SC runs north: x is lateral
    for s, d, _ in (projector.project(q, 95), projector.project_global(q)):
        assert s == pytest.approx(100.0, abs=0.2) and d == pytest.approx(1.5, abs=0.05)
    # the centreline ends on the exit lane, heading west
    assert plan.polyline_m[-1, 0] < plan.polyline_m[-20, 0]
    assert [st.edge_id for st in plan.lanes] == ["SC", "CW"]


def test_t_junction(tmp_path):
    nodes = ('<node id="C" x="0" y="0" type="priority"/><node id="S" x="0" y="-200"/>'
             '<node id="E" x="200" y="0"/><node id="W" x="-200" y="0"/>')
    net = _net(tmp_path, "t", nodes, "".join(_two_way(x, "C") for x in "SEW"))
    assert [e.command for e in command_events(net, ["SC", "CW"])] == [Command.LEFT]
    assert [e.command for e in command_events(net, ["SC", "CE"])] == [Command.RIGHT]
    assert [e.command for e in command_events(net, ["EC", "CW"])] == [Command.STRAIGHT]
    assert [e.command for e in command_events(net, ["WC", "CS"])] == [Command.RIGHT]


@pytest.fixture(scope="module")
def turn_lanes(tmp_path_factory):
    """3-lane approach SC whose lanes turn only right (0), straight (1), left (2)."""
    nodes = ('<node id="C" x="0" y="0" type="priority"/><node id="N" x="0" y="200"/>'
             '<node id="S" x="0" y="-200"/><node id="E" x="200" y="0"/>'
             '<node id="W" x="-200" y="0"/>')
    edges = ('<edge id="SC" from="S" to="C" numLanes="3"/>'
             + "".join(f'<edge id="C{x}" from="C" to="{x}" numLanes="1"/>'
                       f'<edge id="{x}C" from="{x}" to="C" numLanes="1"/>' for x in "NEW"))
    cons = ('<connection from="SC" to="CE" fromLane="0" toLane="0"/>'
            '<connection from="SC" to="CN" fromLane="1" toLane="0"/>'
            '<connection from="SC" to="CW" fromLane="2" toLane="0"/>')
    return _net(tmp_path_factory.mktemp("tl"), "tl", nodes, edges, cons)


def test_forced_lane_change_left(turn_lanes):
    plan = RoutePlan.build(turn_lanes, ["SC", "CW"], start_lane=0)
    cmds = [e.command for e in plan.events]
    assert cmds == [Command.CHANGELANELEFT, Command.CHANGELANELEFT, Command.LEFT]
    lc1, lc2, turn = plan.events
    assert (lc1.to_lane_index, lc2.to_lane_index) == (1, 2)
    assert lc1.end_s_m <= lc2.decision_s_m and lc2.end_s_m < turn.decision_s_m
    assert [(s.edge_id, s.lane_index) for s in plan.lanes] == [("SC", 0), ("SC", 1), ("SC", 2),
                                                              ("CW", 0)]
    # announcements never overlap: each starts when the previous event ends at the earliest
    assert lc2.announce_s_m >= lc1.end_s_m and turn.announce_s_m >= lc2.end_s_m
    # the centreline really moves two lanes (~6.4 m) to the left (-x) along SC
    x_start = plan.point_at(5.0)[0]
    x_before = plan.point_at(turn.decision_s_m - 2.0)[0]
    assert x_start - x_before == pytest.approx(2 * 3.2, abs=0.5)


def test_forced_lane_change_right_and_default_start(turn_lanes):
    plan = RoutePlan.build(turn_lanes, ["SC", "CE"], start_lane=2)
    assert [e.command for e in plan.events] == [Command.CHANGELANERIGHT,
                                                Command.CHANGELANERIGHT, Command.RIGHT]
    straight = RoutePlan.build(turn_lanes, ["SC", "CN"])  # default: rightmost lane
    assert [e.command for e in straight.events] == [Command.CHANGELANELEFT, Command.STRAIGHT]


@pytest.fixture(scope="module")
def roundabout(tmp_path_factory):
    nodes = ('<node id="N" x="0" y="150"/><node id="S" x="0" y="-150"/>'
             '<node id="E" x="150" y="0"/><node id="W" x="-150" y="0"/>'
             '<node id="rn" x="0" y="20"/><node id="rs" x="0" y="-20"/>'
             '<node id="re" x="20" y="0"/><node id="rw" x="-20" y="0"/>')
    edges = "".join(f'<edge id="{x}in" from="{x}" to="r{x.lower()}"/>'
                    f'<edge id="{x}out" from="r{x.lower()}" to="{x}"/>' for x in "NSEW")
    ring = [("r1", "rs", "re", "0,-20 14,-14 20,0"), ("r2", "re", "rn", "20,0 14,14 0,20"),
            ("r3", "rn", "rw", "0,20 -14,14 -20,0"), ("r4", "rw", "rs", "-20,0 -14,-14 0,-20")]
    edges += "".join(f'<edge id="{i}" from="{a}" to="{b}" shape="{s}"/>' for i, a, b, s in ring)
    return _net(tmp_path_factory.mktemp("rb"), "rb", nodes, edges,
                extra=("--roundabouts.guess",))


@pytest.mark.parametrize("route,cmd", [(["Sin", "r1", "Eout"], Command.RIGHT),
                                       (["Sin", "r1", "r2", "Nout"], Command.STRAIGHT),
                                       (["Sin", "r1", "r2", "r3", "Wout"], Command.LEFT),
                                       (["Win", "r4", "Sout"], Command.RIGHT)])
def test_roundabout_exit(roundabout, route, cmd):
    plan = RoutePlan.build(roundabout, route)
    (ev,) = plan.events  # one decision per traversal, none at the ring nodes passed
    assert ev.kind == "roundabout" and ev.command is cmd
    assert ev.to_edge == route[-1] and ev.from_edge == route[0]
    assert set(ev.allowed_exits) == {"Nout", "Sout", "Eout", "Wout"}
    assert ev.end_s_m == pytest.approx(plan.edge_s_m[route[-1]][0])
    assert plan.command_at(ev.end_s_m - 1.0) is cmd


def test_split_node_and_merge(tmp_path):
    """A lane-count split node gives no event; a one-way merge junction gives LANEFOLLOW."""
    nodes = ('<node id="A" x="0" y="0"/><node id="B" x="150" y="0" type="priority"/>'
             '<node id="M" x="300" y="0" type="priority"/><node id="Z" x="500" y="0"/>'
             '<node id="R" x="150" y="-100"/>')
    edges = ('<edge id="AB" from="A" to="B" numLanes="1"/>'
             '<edge id="BM" from="B" to="M" numLanes="2"/>'
             '<edge id="RM" from="R" to="M" numLanes="1"/>'
             '<edge id="MZ" from="M" to="Z" numLanes="2"/>')
    net = _net(tmp_path, "merge", nodes, edges)
    evs = command_events(net, ["AB", "BM", "MZ"])
    assert [(e.command, e.junction_id) for e in evs] == [(Command.LANEFOLLOW, "M")]
    assert [e.command for e in command_events(net, ["RM", "MZ"])] == [Command.LANEFOLLOW]


def test_bad_routes_raise(cross):
    with pytest.raises(NetworkError, match="not connected"):
        command_events(cross, ["SC", "NC"])
    with pytest.raises(NetworkError, match="not in the network"):
        command_events(cross, ["SC", "nope"])
    with pytest.raises(NetworkError, match="empty"):
        command_events(cross, [])


@pytest.mark.parametrize("direction,dyaw_deg,expected", [
    ("s", 80.0, Command.STRAIGHT),  # the link's direction wins over the heading change
    ("l", 0.0, Command.LEFT), ("L", 0.0, Command.LEFT), ("t", 0.0, Command.LEFT),
    ("r", 0.0, Command.RIGHT), ("R", 0.0, Command.RIGHT),
    (None, 45.0, Command.STRAIGHT), (None, 46.0, Command.LEFT), (None, -46.0, Command.RIGHT),
    ("", -30.0, Command.STRAIGHT),
])
def test_movement_command_direction_table_then_heading(direction, dyaw_deg, expected):
    assert movement_command(direction, math.radians(dyaw_deg)) is expected
    if direction is None:
        assert heading_command(math.radians(dyaw_deg)) is expected


def test_executed_command_equals_commanded_exactly_on_success():
    L, R, S = Command.LEFT, Command.RIGHT, Command.STRAIGHT
    assert executed_command(L, True, R) == int(L)  # as planned wins over the heading class
    assert executed_command(L, False, R) == int(R)
    assert executed_command(L, False, L) == 0  # another exit of the same direction: "other"
    assert executed_command(Command.CHANGELANELEFT, False, Command.CHANGELANELEFT) == 0
    for cmd in (L, R, S):
        for moved in (L, R, S):
            for ok in (True, False):
                assert (executed_command(cmd, ok, moved) == int(cmd)) == ok
