"""The judges' second audit on hand-built scenes with real SUMO: lane membership by the box
centre (not SUMO's bumper match), the outside-lane hold, collisions that need the boxes to
touch, and standing that is waiting (a red, a queue) rather than being blocked. Grid fixture:
junctions A0..C2 100 m apart, signals at every junction, two 3.2 m lanes per direction; A0A1
runs north at x 1.6 / 4.8, its oncoming A1A0 at x -1.6 / -4.8."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from lcs_sumo.core.snapshot import Actors, EgoState
from lcs_sumo.testing.fixtures import build_grid_net, fixture_route
from lcs_sumo.world.lane_match import centre_lane
from lcs_sumo.world.monitors import EpisodeMonitor
from lcs_sumo.world.session import WorldSession

NORTH = math.pi / 2


@pytest.fixture(scope="module")
def net(tmp_path_factory):
    return build_grid_net(tmp_path_factory.mktemp("net"))


def _kinds(mon: EpisodeMonitor) -> list[str]:
    return [i.kind for i in mon.infractions]


def _drive(world, mon, xs, y0: float, yaw: float, speed: float, lane_match: str = "") -> float:
    """Rear axle at (x, y0 + travel) for each x in xs, heading yaw; with ``lane_match``, SUMO's
    lane match is replaced by that lane (what SUMO does to the bumper in a turn). -> end y."""
    y = y0
    for x in xs:
        y += speed * 0.05
        snap = world.step(EgoState(float(x), y, yaw, speed))
        if lane_match:
            snap = dataclasses.replace(snap, ego_lane_id=lane_match, ego_lane_pos_m=40.0)
        mon.update(snap)
    return y


def test_centre_lane_tells_lanes_junctions_and_the_gap_apart(net):
    with WorldSession(fixture_route(net, ("A0A1", "A1A2"))) as world:
        world.reset()
        ls = world.libsumo
        assert centre_lane(ls, 1.6, 40.0).lane_id == "A0A1_1"
        assert centre_lane(ls, 1.6, 40.0).inside
        assert centre_lane(ls, -4.8, 40.0).lane_id == "A1A0_0"
        assert centre_lane(ls, 2.0, 100.0).lane_id.startswith(":A1_")
        off = centre_lane(ls, 9.0, 40.0)  # beyond the outer lane's edge (x 6.4)
        assert off.lane_id == "A0A1_0" and not off.inside


@pytest.mark.parametrize("yaw_deg, x", [(90.0, 1.2), (140.0, 2.2)])
def test_bumper_matched_to_the_oncoming_lane_is_neither_outside_nor_wrong_way(net, yaw_deg, x):
    """The box centre stays in A0A1_1 while SUMO's match says A1A0_1 for 12 frames: straight
    on, and 50 deg into a left turn (heading 130 deg from the oncoming lane)."""
    with WorldSession(fixture_route(net, ("A0A1", "A1A2"))) as world:
        world.reset()
        mon = EpisodeMonitor(world.plan, world.static, world.libsumo, 0.05)
        y = _drive(world, mon, [1.6] * 20, 20.0, NORTH, 5.0)
        _drive(world, mon, [x] * 12, y, math.radians(yaw_deg), 5.0, lane_match="A1A0_1")
        assert _kinds(mon) == []
        assert mon.outside_m == 0.0


@pytest.mark.parametrize("frames, outside", [(3, False), (12, True)])
def test_outside_route_lanes_needs_a_held_stretch_and_then_counts_whole(net, frames, outside):
    """The box really in the oncoming lane A1A0_1, heading north: 3 frames are a lane-match
    blip (nothing counts), 12 are driving there (all 12 frames' distance and one wrong way)."""
    with WorldSession(fixture_route(net, ("A0A1", "A1A2"))) as world:
        world.reset()
        mon = EpisodeMonitor(world.plan, world.static, world.libsumo, 0.05)
        y = _drive(world, mon, [1.6] * 20, 20.0, NORTH, 5.0)
        y = _drive(world, mon, [-1.6] * frames, y, NORTH, 5.0)
        _drive(world, mon, [1.6] * 20, y, NORTH, 5.0)
        if outside:
            assert mon.outside_m == pytest.approx(frames * 5.0 * 0.05, abs=0.3)
            assert _kinds(mon) == ["wrong_way"]
        else:
            assert mon.outside_m == 0.0 and _kinds(mon) == []


def _with_car(snap, gap_m: float, report: bool):
    """The snapshot with one 5 x 1.8 m car 'car' gap_m ahead of the ego's box, heading like it
    (and a SUMO report against it when ``report``)."""
    cx, cy = snap.ego_box_xy_m
    ahead = cy + 0.5 * snap.ego_length_m + 2.5 + gap_m
    car = Actors(("car",), np.array([[cx, ahead]]), np.array([snap.ego.yaw_rad]),
                 np.array([5.0]), np.array([1.8]), np.array([0.0]))
    return dataclasses.replace(snap, vehicles=car,
                               sumo_collisions=(("car", "ego", "collision"),) if report else ())


@pytest.mark.parametrize("gaps, counted", [
    ([0.5] * 40, False),  # reported, never closer than 0.5 m (the audit's 0.47-0.62 m)
    ([0.5] * 20 + [0.2] * 5, True),  # reported, the boxes touch (tolerance) 1 s later
    ([0.5] + [2.0] * 70 + [0.2], False),  # touching 3.6 s after the report: no longer its window
])
def test_sumo_report_is_a_trigger_and_the_boxes_decide(net, gaps, counted):
    with WorldSession(fixture_route(net, ("A0A1", "A1A2"))) as world:
        world.reset()
        mon = EpisodeMonitor(world.plan, world.static, world.libsumo, 0.05)
        y = 20.0
        for k, gap in enumerate(gaps):
            y += 0.25
            snap = world.step(EgoState(4.8, y, NORTH, 5.0))
            mon.update(_with_car(snap, gap, report=k == 0))
        assert _kinds(mon) == (["collision_vehicle"] if counted else [])


def _stand(net, setup, front_y: float = 87.6, seconds: float = 70.0) -> EpisodeMonitor:
    """The ego stands in A0A1_0 with its front at front_y (A1's stop line is at y 89.6) for
    ``seconds``; ``setup(libsumo)`` prepares the scene first."""
    with WorldSession(fixture_route(net, ("A0A1", "A1A2"))) as world:
        world.reset()
        setup(world.libsumo)
        mon = EpisodeMonitor(world.plan, world.static, world.libsumo, 0.05)
        rear_y = front_y - world.config.rear_to_front_m
        for _ in range(int(seconds / 0.05)):
            if mon.update(world.step(EgoState(4.8, rear_y, NORTH, 0.0))):
                break
        return mon


def _signal(state: str):
    def setup(ls) -> None:
        n = len(ls.trafficlight.getRedYellowGreenState("A1"))
        ls.trafficlight.setRedYellowGreenState("A1", state * n)
    return setup


def test_standing_at_a_green_is_blocked_and_at_a_red_is_waiting(net):
    assert _kinds(_stand(net, _signal("G"))) == ["agent_blocked"]
    waited = _stand(net, _signal("r"))
    assert _kinds(waited) == [] and waited.blocked_s == 0.0


def _stopped_car(vid: str):
    """A car stopped in A0A1_0 with its rear at y 78 (front at 83, departPos from y 6.4) under
    a green at A1."""
    def setup(ls) -> None:
        _signal("G")(ls)
        ls.route.add(f"r_{vid}", ["A0A1", "A1A2"])
        ls.vehicle.add(vid, f"r_{vid}", departLane="0", departPos="76.6", departSpeed="0")
        ls.vehicle.setSpeedMode(vid, 0)
        ls.vehicle.setSpeed(vid, 0.0)
    return setup


@pytest.mark.parametrize("vid", ["bg7", "scn_lead"])
def test_queued_behind_a_stopped_car_is_waiting_in_it_is_blocked(net, vid):
    """A stopped car 3 m ahead (background or a scenario's lead) makes the ego's standing
    waiting (a queue); standing with the box 2 m into that car (the ego ran into it, and
    SUMO keeps it standing) is being blocked."""
    queued = _stand(net, _stopped_car(vid), front_y=75.0)
    assert _kinds(queued) == [] and queued.blocked_s == 0.0
    assert _kinds(_stand(net, _stopped_car(vid), front_y=80.0)) == ["agent_blocked"]


def test_a_sliver_between_lane_shapes_is_road_a_metre_beyond_the_edge_is_not():
    """highway_town's ramp at E3_ES leaves a sliver off the drivable raster between the lane
    shapes (the expert's box centre crossed it on two town_all routes); 1.5 m beyond the
    outer lane's edge is off the road."""
    from lcs_sumo.routes.suite import load_suite

    route = next(r for r in load_suite("town_all") if r.route_id == "highway_town_eval_7_003")

    def layout(point: str) -> list[str]:
        with WorldSession(route) as world:
            world.reset()
            ls = world.libsumo
            mon = EpisodeMonitor(world.plan, world.static, ls, 0.05)
            nav = ls.lane.getAngle("E3_ES_2", 94.7)
            yaw = math.radians(90.0 - nav)
            if point == "sliver":
                cx, cy = 795.55, 187.0  # 0.18 m beyond E3_ES_2, off the raster
            else:  # 1.5 m beyond the right edge of the outer lane
                x0, y0 = ls.simulation.convert2D("E3_ES", 94.7, 0)
                out = 0.5 * ls.lane.getWidth("E3_ES_0") + 1.5
                cx, cy = x0 + out * math.sin(yaw), y0 - out * math.cos(yaw)
            assert not world.static.drivable.contains(cx, cy)
            back = world.config.vehicle.rear_to_centre_m
            for _ in range(8):
                mon.update(world.step(EgoState(cx - back * math.cos(yaw), cy - back * math.sin(yaw),
                                               yaw, 5.0)))
            return _kinds(mon)

    assert "collision_layout" not in layout("sliver")
    assert "collision_layout" in layout("beyond")
