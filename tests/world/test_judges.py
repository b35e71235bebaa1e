"""Judging rules on hand-built scenes with real SUMO: red lights judged by the movement made,
wrong-way driving vs a wrong exit road, SUMO collision reports checked against the boxes,
CARLA's collision de-duplication, junction areas on the route. Grid fixture: junctions A0..C2
100 m apart, A1/B0/B1/B2/C1 signalised, two 3.2 m lanes per direction (lane 0 rightmost)."""

from __future__ import annotations

import dataclasses
import itertools
import math

import numpy as np
import pytest

from lcs_sumo.core.commands import Command
from lcs_sumo.core.snapshot import Actors, EgoState
from lcs_sumo.evaluate.episode import run_episode
from lcs_sumo.metrics.route import is_success
from lcs_sumo.testing.fixtures import (RouteFollowDriver, WorldPathDriver, build_grid_net,
                                       fixture_route)
from lcs_sumo.world.monitors import EpisodeMonitor
from lcs_sumo.world.session import WorldSession
from lcs_sumo.world.signals import movement_state
from lcs_sumo.world.static import reverse_twins


@pytest.fixture(scope="module")
def net(tmp_path_factory):
    return build_grid_net(tmp_path_factory.mktemp("net"))


def _kinds(res) -> list[str]:
    return [i.kind for i in res.infractions]


def _lanes(res) -> list[str]:
    return [k for k, _ in itertools.groupby(res.meta["lanes"])]


def _last_before(lanes: list[str], prefix: str) -> str:
    """The last normal lane before the first lane that starts with ``prefix``."""
    k = next(i for i, lane in enumerate(lanes) if lane.startswith(prefix))
    return next(lane for lane in reversed(lanes[:k]) if lane and not lane.startswith(":"))


# -- twins (pure) ------------------------------------------------------------------------------
def test_reverse_twins_follow_roads_through_split_nodes():
    # road J1-J2 split mid-block at its own node per direction (S1 northwards, S2 southwards);
    # J1, J2 real junctions (3 neighbours each); J3 touches only J2 and U: a bend, so the road
    # J2-J3 goes on to U
    edges = {"a": ("J1", "S1"), "a2": ("S1", "J2"), "b": ("J2", "S2"), "b2": ("S2", "J1"),
             "c": ("J2", "J3"), "d": ("J3", "J2"), "x": ("J1", "X"), "y": ("X", "J1"),
             "z": ("J2", "Z"), "w": ("Z", "J2"), "u": ("J3", "U"), "v": ("U", "J3")}
    tw = reverse_twins({e: a for e, (a, _) in edges.items()}, {e: b for e, (_, b) in edges.items()})
    assert tw["a"] == tw["a2"] == {"b", "b2"}
    assert tw["b"] == {"a", "a2"}
    assert tw["c"] == {"d", "v"} and tw["u"] == {"d", "v"}
    assert tw["d"] == {"c", "u"}
    assert "x" in tw and tw["x"] == {"y"}


# -- A: red lights -----------------------------------------------------------------------------
def test_movement_state_prefers_the_exact_link_then_the_entry_lane_then_any_green():
    links = {"in_0": (("out_0", "G", ":J_0_0"), ("left_0", "r", ":J_1_0")),
             "in_1": (("out_1", "r", ":J_2_0"), ("out_0", "G", ":J_3_0"))}
    out = frozenset({"out_0", "out_1"})
    assert movement_state("in_1", "out_1", out, links) == ("r", True)  # exact pair: its signal
    assert movement_state("in_0", "out_1", out, links) == ("G", True)  # own link into the edge
    # in_0 has no link into the left exit's other lane; in_1 none at all: any lane's link
    assert movement_state("in_1", "left_1", frozenset({"left_0", "left_1"}), links) == ("r", False)
    assert movement_state("in_0", "x_0", frozenset({"x_0"}), links) == (None, False)
    # the link the ego crossed its stop line on decides, wherever it went after: in_0 entered
    # on its green straight link and cut across to the left exit, whose link is red
    left = frozenset({"left_0", "left_1"})
    assert movement_state("in_0", "left_1", left, links, ":J_0_0") == ("G", True)
    assert movement_state("in_0", "left_1", left, links, ":J_1_0") == ("r", True)
    # an internal lane that is no link of the ego's lane: the tiers as before
    assert movement_state("in_1", "left_1", left, links, ":J_0_0") == ("r", False)


def test_green_movement_through_unconnected_lane_pair_is_no_red_light(net):
    # 1.8 m left of the right-turn lane: the ego enters A1 from A0A1_1 (straight only) and
    # leaves on A1B1_1; lane 0's right turn is green
    res = run_episode(fixture_route(net, ("A0A1", "A1B1")), RouteFollowDriver(8.0, offset_m=1.8))
    lanes = _lanes(res)
    assert _last_before(lanes, ":A1") == "A0A1_1" and "A1B1_1" in lanes
    assert res.status == "Completed"
    assert _kinds(res) == ["unconnected_movement"]
    assert is_success(res)  # information only


def test_red_light_is_judged_on_the_link_the_ego_crossed_its_stop_line_on(net):
    # same movement while the scenario holds the route's link A0A1_0 -> A1B1_0 red: the ego
    # crossed the stop line of A0A1_1 onto that lane's straight link, green, then cut across
    # the junction to the right exit. CARLA judges the stop line crossed: no red light.
    route = fixture_route(net, ("A0A1", "A1B1"), scenario="red_light", params={"trigger_s": 0.0})
    res = run_episode(route, RouteFollowDriver(8.0, offset_m=1.8))
    assert _last_before(_lanes(res), ":A1") == "A0A1_1"
    assert _kinds(res) == ["unconnected_movement"]


def test_genuine_red_light_is_exactly_one(net):
    res = run_episode(fixture_route(net, ("A0A1", "A1B1"), scenario="red_light",
                                    params={"trigger_s": 0.0}), RouteFollowDriver(8.0))
    assert _kinds(res) == ["red_light"]
    assert res.status == "Completed"


# -- B: wrong way vs wrong exit road -----------------------------------------------------------
def test_oncoming_lanes_of_the_correct_exit_road_are_wrong_way_not_deviation(net):
    # right turn at A1 into B1A1_1, the oncoming lane of the planned exit A1B1 (y 101.6)
    arc = [(16.8 - 12.0 * math.cos(a), 89.6 + 12.0 * math.sin(a))
           for a in np.linspace(0, math.pi / 2, 20)]
    pts = [(4.8, 40.0), (4.8, 89.6)] + arc[1:] + [(190.0, 101.6)]
    res = run_episode(fixture_route(net, ("A0A1", "A1B1")), WorldPathDriver(pts, 6.0, from_s=30.0))
    assert "B1A1_1" in _lanes(res)
    assert res.status == "Completed" and res.rc == 100.0
    assert _kinds(res) == ["wrong_way"]  # no route_deviation, no red light (A0A1_0 -> A1B1 green)
    assert res.distance_outside_lanes_m > 60.0  # wrong-way driving is outside route lanes
    assert not is_success(res)
    # the command (RIGHT) was followed: right road, wrong lanes; executed == commanded
    (ev,) = [e for e in res.events if e.command == int(Command.RIGHT)]
    assert ev.success is True and ev.executed == int(Command.RIGHT)


def test_oncoming_lanes_of_own_road_through_a_junction_is_one_wrong_way(net):
    # mid-block into A1A0 (oncoming lanes of A0A1), through A1, on in A2A1 (those of A1A2)
    pts = [(4.8, 30.0), (-1.6, 55.0), (-1.6, 195.0)]
    res = run_episode(fixture_route(net, ("A0A1", "A1A2")), WorldPathDriver(pts, 6.0, from_s=25.0))
    lanes = _lanes(res)
    assert "A1A0_1" in lanes and "A2A1_1" in lanes
    assert res.status == "Completed"
    assert _kinds(res) == ["wrong_way"]
    assert res.distance_outside_lanes_m > 100.0


def test_wrong_exit_road_ends_the_route(net):
    from lcs_sumo.routes.plan import load_net

    n = load_net(net)
    conn = n.getEdge("A0A1").getOutgoing()[n.getEdge("A1A2")][0]  # straight on; route turns right
    pts = list(n.getLane(conn.getViaLaneID()).getShape()) + list(conn.getToLane().getShape())
    res = run_episode(fixture_route(net, ("A0A1", "A1B1")), WorldPathDriver(pts, 6.0, from_s=60.0))
    assert res.status == "Failed: route_deviation"
    assert "wrong exit A1A2, expected A1B1" in res.infractions[-1].other
    assert "red_light" not in _kinds(res) and "wrong_way" not in _kinds(res)
    (ev,) = [e for e in res.events if e.command == int(Command.RIGHT)]
    assert ev.success is False and ev.executed == int(Command.STRAIGHT)


# -- E: junction areas -------------------------------------------------------------------------
def test_neighbouring_internal_lane_of_a_route_junction_is_on_route(net):
    # 1 m left of the right turn: SUMO matches the ego to A1's straight-on internal lane for
    # a while (CARLA skips junctions: not outside route lanes)
    res = run_episode(fixture_route(net, ("A0A1", "A1B1")), RouteFollowDriver(8.0, offset_m=1.0))
    assert ":A1_7_0" in _lanes(res)  # A0A1_0 -> A1A2_0, not the route's connection
    assert res.distance_outside_lanes_m == 0.0
    assert res.status == "Completed" and res.infractions == [] and is_success(res)


# -- D: SUMO's collision reports against the boxes ---------------------------------------------
def _parked(libsumo, vid: str, edge: str, lane: int, pos: float) -> None:
    libsumo.route.add(f"r_{vid}", [edge])
    libsumo.vehicle.add(vid, f"r_{vid}", departLane=str(lane), departPos=str(pos), departSpeed="0")
    libsumo.vehicle.setSpeedMode(vid, 0)
    libsumo.vehicle.setLaneChangeMode(vid, 0)
    libsumo.vehicle.setSpeed(vid, 0.0)


@pytest.mark.parametrize("front_stop_y, n_collisions", [(37.6, 0), (41.0, 1)])
def test_sumo_report_with_mirrored_ego_box_needs_touching_boxes(net, front_stop_y, n_collisions):
    """The ego drives north in A1A0_0 (a southbound lane) towards a car parked there with its
    front at y 39.6 [m]. SUMO puts the ego's body ahead of its front bumper along the lane, so
    it reports a collision from 4.6 m before contact; the boxes decide."""
    import libsumo

    with WorldSession(fixture_route(net, ("A0A1", "A1A2"))) as world:
        world.reset()
        mon = EpisodeMonitor(world.plan, world.static, world.libsumo, 0.05)
        _parked(libsumo, "parked", "A1A0", 0, 50.0)
        front, reports = 25.0, 0
        for _ in range(200):
            front = min(front + 0.1, front_stop_y)
            rear_y = front - world.config.rear_to_front_m
            snap = world.step(EgoState(-4.8, rear_y, math.pi / 2, 2.0))
            mon.update(snap)
            reports += any("parked" in c for c in snap.sumo_collisions)
        assert reports > 50  # SUMO saw a collision for many frames in both cases
        assert [i.kind for i in mon.infractions].count("collision_vehicle") == n_collisions


def _with(snap, cars: list[tuple[str, float, float]], report: tuple[str, ...] = ()):
    """The snapshot with these 5 x 1.8 m cars (id, x, y), heading like the ego, and SUMO
    reports against the given ids."""
    if cars:
        ids, xs, ys = zip(*cars)
        n = len(ids)
        actors = Actors(tuple(ids), np.stack([xs, ys], axis=1).astype(float),
                        np.full(n, snap.ego.yaw_rad), np.full(n, 5.0), np.full(n, 1.8), np.zeros(n))
    else:
        actors = Actors.empty()
    return dataclasses.replace(snap, vehicles=actors,
                               sumo_collisions=tuple((o, "ego", "collision") for o in report))


@pytest.mark.parametrize("gap_m, report, counted", [(0.2, True, True), (1.0, True, False),
                                                    (0.2, False, False), (-0.5, False, True)])
def test_report_counts_only_within_the_box_tolerance(net, gap_m, report, counted):
    with WorldSession(fixture_route(net, ("A0A1", "A1A2"))) as world:
        world.reset()
        mon = EpisodeMonitor(world.plan, world.static, world.libsumo, 0.05)
        p = world.plan.polyline_m
        snap = world.step(EgoState(float(p[0][0]), 20.0, math.pi / 2, 5.0))
        cx, cy = snap.ego_box_xy_m
        ahead = cy + 2.3 + 2.5 + gap_m  # ego half length + other half length + gap
        mon.update(_with(snap, [("car", cx, ahead)], ("car",) if report else ()))
        assert [i.kind for i in mon.infractions] == (["collision_vehicle"] if counted else [])


def test_collision_dedupe_compares_with_the_last_collision_only(net):
    """CARLA's CollisionTest: the actor of the LAST counted collision within 5 s, or a contact
    within 5 m of ITS spot, is the same collision; earlier spots and actors are forgotten."""
    with WorldSession(fixture_route(net, ("A0A1", "A1A2"))) as world:
        world.reset()
        mon = EpisodeMonitor(world.plan, world.static, world.libsumo, 0.05)
        x = float(world.plan.polyline_m[0][0])
        plan = {0: (10.0, "A"), 10: (11.0, "B"), 20: (20.0, "A"), 30: (21.0, "B"),
                40: (30.0, "A"), 50: (12.0, "C")}
        y = 10.0
        for k in range(60):
            y, other = plan.get(k, (y, None))
            snap = world.step(EgoState(x, y, math.pi / 2, 5.0))
            cx, cy = snap.ego_box_xy_m
            mon.update(_with(snap, [(other, cx + 1.5, cy)] if other else []))
        assert [(i.kind, i.other) for i in mon.infractions] == [
            ("collision_vehicle", "A"),  # t0 at y 10
            # B at y 11: within 5 m of the last spot; A at y 20: the last actor, within 5 s
            ("collision_vehicle", "B"),  # y 21: another actor, away from the last spot
            ("collision_vehicle", "A"),  # y 30: A is no longer the last actor
            ("collision_vehicle", "C"),  # y 12: near an earlier spot, not the last one
        ]


# -- minor: efficiency samples, trajectory titles ----------------------------------------------
def test_efficiency_averages_the_ego_only_where_background_was_sampled():
    from lcs_sumo.metrics import efficiency

    n = 101
    s = np.linspace(0.0, 100.0, n)
    ego = np.where(np.arange(n) % 2 == 0, 0.0, 10.0)  # waits on frames without a sample
    bg = np.where(np.arange(n) % 2 == 0, np.nan, 10.0)
    trace = {"speed": ego, "route_s": s, "bg_mean_speed": bg}
    assert efficiency.checkpoint_values(trace, 100.0) == pytest.approx([100.0] * 20)
    still = {"speed": np.full(n, 5.0), "route_s": s, "bg_mean_speed": np.zeros(n)}
    assert efficiency.route_efficiency(still, 100.0) == pytest.approx(100.0)  # Bench2Drive: 100


def test_scenario_actors_are_not_background_traffic(net):
    route = fixture_route(net, ("A0A1", "A1A2"), scenario="lead_brake",
                          params={"trigger_s": 1000.0, "gap_m": 15.0, "decel_mps2": 6.0})
    with WorldSession(route) as world:
        snap = world.reset()
        for _ in range(20):
            snap = world.step(snap.ego)
        assert "scn_lead" in snap.vehicles.ids  # the scenario's lead car drives there
        assert math.isnan(snap.bg_mean_speed_mps)  # but no background vehicle


def test_trajectory_title_wraps_inside_the_image(net, tmp_path):
    import cv2

    from lcs_sumo.report.trajectory import plot_trajectory, wrap_title

    title = "grid_tls_eval_7_053 | none | seed 0 | Failed: route_deviation | " * 4
    lines = wrap_title(title, 300)
    assert len(lines) > 2 and " ".join(lines) == " ".join(title.split())
    assert all(cv2.getTextSize(t, cv2.FONT_HERSHEY_SIMPLEX, 0.5, 1)[0][0] <= 300 for t in lines)
    route = np.array([[0.0, 0.0], [60.0, 0.0]])
    trace = {"x": np.linspace(0.0, 60.0, 30), "y": np.zeros(30)}
    short = cv2.imread(str(plot_trajectory(net, route, trace, [], tmp_path / "s.png", title="x")))
    long_ = cv2.imread(str(plot_trajectory(net, route, trace, [], tmp_path / "l.png", title=title)))
    n_lines = len(wrap_title(title, long_.shape[1] - 16))
    assert n_lines > 1 and long_.shape[0] - short.shape[0] == 18 * (n_lines - 1)
