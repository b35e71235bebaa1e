"""Infraction monitors on real SUMO: collisions (SUMO's and own box check), layout, red light,
wrong exit, blocked, command outcomes. Ghost egos are placed exactly; drivers go through
run_episode where the controller matters."""

from __future__ import annotations

import math

import numpy as np
import pytest

from lcs_sumo.core.commands import Command
from lcs_sumo.evaluate.episode import EpisodeConfig, run_episode
from lcs_sumo.world.collision import overlaps
from lcs_sumo.world.monitors import EpisodeMonitor, MonitorConfig
from lcs_sumo.world.session import WorldSession
from lcs_sumo.core.snapshot import EgoState
from lcs_sumo.testing.fixtures import (FixedWaypointsDriver, RouteFollowDriver, WorldPathDriver,
                                    arc_path, build_grid_net, centreline_state, fixture_route)


@pytest.fixture(scope="module")
def net(tmp_path_factory):
    return build_grid_net(tmp_path_factory.mktemp("net"))


def _ghost(world, s_m: float, speed: float, lateral_m: float = 0.0) -> EgoState:
    return centreline_state(world.plan, s_m, speed, lateral_m)


def _parked(libsumo, vid: str, edge: str, lane: int, pos: float) -> None:
    libsumo.route.add(f"r_{vid}", [edge])
    libsumo.vehicle.add(vid, f"r_{vid}", departLane=str(lane), departPos=str(pos), departSpeed="0")
    libsumo.vehicle.setSpeedMode(vid, 0)
    libsumo.vehicle.setSpeed(vid, 0.0)


def test_sat_overlap_geometry():
    # ego 4.6 x 1.9 at the origin heading east; others 5 x 1.8
    xy = np.array([[4.0, 0.0], [4.9, 0.0], [0.0, 1.8], [0.0, 1.95], [0.0, 3.4]])
    yaw = np.array([0.0, 0.0, 0.0, 0.0, math.pi / 2])
    hit = overlaps(0.0, 0.0, 0.0, 4.6, 1.9, xy, yaw, np.full(5, 5.0), np.full(5, 1.8))
    assert hit.tolist() == [True, False, True, False, True]


def _drive_ghost(net, lateral_m: float, parked_lane: int, speed: float = 5.0, steps: int = 200):
    import libsumo

    route = fixture_route(net, ("A0A1", "A1A2"))
    with WorldSession(route) as world:
        world.reset()
        mon = EpisodeMonitor(world.plan, world.static, world.libsumo, 0.05)
        _parked(libsumo, "parked", "A0A1", parked_lane, 45.0)
        s = 5.0
        for _ in range(steps):
            s += speed * 0.05
            snap = world.step(_ghost(world, s, speed, lateral_m))
            mon.update(snap)
            assert snap.ego_lane_id in ("A0A1_0", ":A1_0_0", "") or snap.ego_lane_id.startswith(("A", ":"))
        return mon


def test_rear_end_into_stopped_car_is_one_vehicle_collision(net):
    mon = _drive_ghost(net, 0.0, parked_lane=0, steps=160)
    kinds = [(i.kind, i.other) for i in mon.infractions]
    assert kinds.count(("collision_vehicle", "parked")) == 1  # deduplicated while overlapping


def test_side_swipe_caught_by_own_box_check(net):
    # ego centre 1.5 m left of its lane centre (lane 3.2 m wide: still in its lane), a car
    # parked in the left lane: boxes overlap by ~0.25 m, SUMO does not see it
    mon = _drive_ghost(net, 1.5, parked_lane=1, steps=160)
    assert [(i.kind, i.other) for i in mon.infractions] == [("collision_vehicle", "parked")]
    mon = _drive_ghost(net, 0.6, parked_lane=1, steps=160)
    assert mon.infractions == []  # a clean pass is not a collision


def test_collision_ignored_while_ego_stopped(net):
    import libsumo

    route = fixture_route(net, ("A0A1", "A1A2"))
    with WorldSession(route) as world:
        world.reset()
        mon = EpisodeMonitor(world.plan, world.static, world.libsumo, 0.05)
        _parked(libsumo, "parked", "A0A1", 0, 12.0)
        for _ in range(40):
            mon.update(world.step(_ghost(world, 5.0, 0.0)))
        assert not [i for i in mon.infractions if i.kind.startswith("collision")]


def test_red_light_run_is_recorded(net):
    route = fixture_route(net, ("A0A1", "A1A2"), scenario="red_light", params={"trigger_s": 0.0})
    res = run_episode(route, RouteFollowDriver(8.0), EpisodeConfig())
    assert res.status == "Completed"
    reds = [i for i in res.infractions if i.kind == "red_light"]
    assert len(reds) == 1 and "A0A1_0" in reds[0].other


def test_green_light_pass_is_clean(net):
    res = run_episode(fixture_route(net, ("A0A1", "A1A2")), RouteFollowDriver(8.0))
    assert res.status == "Completed" and res.rc == 100.0
    assert res.infractions == []
    assert res.events and res.events[0].success is True
    assert res.distance_outside_lanes_m == pytest.approx(0.0, abs=0.5)


def test_wrong_exit_is_route_deviation_and_failed_command(net):
    from lcs_sumo.routes.plan import load_net

    n = load_net(net)
    conn = n.getEdge("A0A1").getOutgoing()[n.getEdge("A1B1")][0]
    pts = list(n.getLane(conn.getViaLaneID()).getShape()) + list(conn.getToLane().getShape())
    res = run_episode(fixture_route(net, ("A0A1", "A1A2")), WorldPathDriver(pts, 6.0, from_s=60.0))
    assert res.status == "Failed: route_deviation"
    assert "wrong exit A1B1" in res.infractions[-1].other
    ev = res.events[0]
    assert (ev.command, ev.executed, ev.success) == (int(Command.STRAIGHT), int(Command.RIGHT), False)
    # the wrong exit is judged from SUMO's lane match of the front bumper; the box centre is
    # still in the route's junction A1 when the route ends, so nothing counts as outside yet
    assert res.distance_outside_lanes_m == 0.0
    assert res.trace["on_route_lanes"][-1] == 1


def test_leaving_the_road_is_layout_collision(net):
    res = run_episode(fixture_route(net, ("A0A1", "A1A2")),
                      FixedWaypointsDriver(arc_path(-1 / 40.0), 6.0, from_s=20.0))
    kinds = [i.kind for i in res.infractions]
    assert kinds.count("collision_layout") == 1
    assert res.status == "Failed: route_deviation"
    assert res.events[0].success is None  # never reached the junction


def test_blocked_agent_ends_route(net):
    res = run_episode(fixture_route(net, ("A0A1", "A1A2")), RouteFollowDriver(0.0),
                      EpisodeConfig())
    assert res.status == "Failed: agent_blocked"
    assert res.sim_time_s == pytest.approx(60.0, abs=0.2)
    assert res.rc < 5.0


def test_time_cap_override(net):
    res = run_episode(fixture_route(net, ("A0A1", "A1A2")), RouteFollowDriver(2.0),
                      EpisodeConfig(time_cap_s=5.0))
    assert res.status == "Failed: route_timeout" and res.sim_time_s <= 5.1
    assert res.infractions[-1].kind == "route_timeout"


def test_default_time_cap_follows_carla_formula(net):
    route = fixture_route(net, ("A0A1", "A1A2"))
    with WorldSession(route) as world:
        world.reset()
        mon = EpisodeMonitor(world.plan, world.static, world.libsumo, 0.05, MonitorConfig())
        limit = world.static.edge_speed_mps["A0A1"]
        assert mon.time_cap_s == pytest.approx(300.0 + world.plan.length_m / (0.1 * limit))
