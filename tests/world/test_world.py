"""WorldSession on real SUMO (libsumo): placement, snapshots, restart, traffic, scenarios."""

from __future__ import annotations

import math

import numpy as np
import pytest

from lcs_sumo.core.errors import SimulationError, UnknownNameError
from lcs_sumo.world.session import WorldConfig, WorldSession
from lcs_sumo.core.snapshot import EgoState
from lcs_sumo.testing.fixtures import build_grid_net, centreline_state, fixture_route


@pytest.fixture(scope="module")
def net(tmp_path_factory):
    return build_grid_net(tmp_path_factory.mktemp("net"))


def _ghost(world: WorldSession, s_m: float, speed: float = 8.0) -> EgoState:
    return centreline_state(world.plan, s_m, speed)


def test_reset_places_ego_front_bumper_and_reports_lane(net):
    import libsumo

    route = fixture_route(net, ("A0A1", "A1A2"))
    with WorldSession(route, WorldConfig()) as world:
        snap = world.reset()
        assert snap.ego_lane_id == "A0A1_0"
        ego = _ghost(world, 20.0)
        snap = world.step(ego)
        fx, fy = libsumo.vehicle.getPosition("ego")
        d = world.config.rear_to_front_m
        assert fx == pytest.approx(ego.x_m + d * math.cos(ego.yaw_rad), abs=0.05)
        assert fy == pytest.approx(ego.y_m + d * math.sin(ego.yaw_rad), abs=0.05)
        assert snap.progress.s_m == pytest.approx(20.0 + d - 2.3, abs=0.3)
        assert snap.progress.distance_m < 0.2
        # a signal ahead is visible with a state char
        assert snap.stop_lines and all(sl.state in "rRyYgGuoO" for sl in snap.stop_lines)


def test_vehicle_box_is_centre_not_front(net):
    import libsumo

    route = fixture_route(net, ("A0A1", "A1A2"))
    with WorldSession(route) as world:
        world.reset()
        libsumo.route.add("r_block", ["A0A1"])
        libsumo.vehicle.add("block", "r_block", departLane="1", departPos="40", departSpeed="0")
        libsumo.vehicle.setSpeed("block", 0.0)
        snap = world.step(_ghost(world, 5.0, 0.0))
        snap = world.step(_ghost(world, 5.0, 0.0))
        k = snap.vehicles.ids.index("block")
        fx, fy = libsumo.vehicle.getPosition("block")
        assert snap.vehicles.xy_m[k][1] == pytest.approx(fy - 2.5, abs=0.05)  # northbound, 5 m car
        assert snap.vehicles.yaw_rad[k] == pytest.approx(math.pi / 2, abs=1e-3)


def test_close_restart_and_second_session_refused(net):
    route = fixture_route(net, ("A0A1", "A1A2"))
    first = WorldSession(route)
    first.reset()
    second = WorldSession(route)
    with pytest.raises(SimulationError, match="already loaded"):
        second.reset()
    first.step(_ghost(first, 5.0))
    first.close()
    first.close()  # idempotent
    with pytest.raises(SimulationError, match="closed"):
        first.step(_ghost(first, 5.0))
    snap = second.reset()  # a new session in the same process works
    assert snap.step == 1
    second.close()


def _positions(net, seed: int, steps: int = 60) -> dict:
    route = fixture_route(net, ("A0A1", "A1A2"), density="medium", seed=seed)
    with WorldSession(route, WorldConfig(actor_radius_m=1000.0)) as world:
        world.reset()
        for k in range(steps):
            snap = world.step(_ghost(world, 3.0, 0.0))
        return {i: tuple(np.round(snap.vehicles.xy_m[j], 6)) for j, i in enumerate(snap.vehicles.ids)}


def test_background_traffic_reproducible_by_seed(net):
    a, b, c = _positions(net, 5), _positions(net, 5), _positions(net, 6)
    assert len(a) >= 5
    assert a == b
    assert a != c


def test_lead_brake_actor_stops_after_trigger(net):
    import libsumo

    route = fixture_route(net, ("A0A1", "A1A2"), scenario="lead_brake",
                          params={"trigger_s": 30.0, "gap_m": 15.0, "decel_mps2": 6.0})
    with WorldSession(route) as world:
        world.reset()
        s = 3.0
        speeds = []
        for k in range(140):
            s += 6.0 * 0.05
            snap = world.step(_ghost(world, s, 6.0))
            if "scn_lead" in libsumo.vehicle.getIDList():
                speeds.append((snap.progress.s_m, libsumo.vehicle.getSpeed("scn_lead")))
        before = [v for rs, v in speeds if 15.0 < rs < 29.0]
        after = [v for rs, v in speeds if rs > 36.0]
        assert before and max(before) > 3.0  # kept pace with the ego
        assert after and after[-1] < 0.5  # braked to a stop


def test_lead_brake_lead_spawns_ahead_of_a_start_part_way_along(net):
    """A collection start part-way along the route (a stop line): the lead car appears
    gap + 5 m ahead of the ego's front, not behind it where a base start's lead would be."""
    import libsumo

    from lcs_sumo.core.projection import RouteProjector

    route = fixture_route(net, ("A0A1", "A1A2"), scenario="lead_brake",
                          params={"trigger_s": 90.0, "gap_m": 15.0, "decel_mps2": 6.0})
    for offset in (3.0, 40.0):
        with WorldSession(route, WorldConfig(start_offset_m=offset)) as world:
            snap = world.reset()
            proj = RouteProjector(world.plan.polyline_m, world.plan.s_m)
            lead_s = proj.project_global(libsumo.vehicle.getPosition("scn_lead"))[0]
            ego_s = proj.project_global((snap.ego.x_m, snap.ego.y_m))[0]
            assert ego_s == pytest.approx(offset, abs=1.0)
            assert lead_s - (max(ego_s, 3.0) + 4.0) == pytest.approx(15.0 + 5.0, abs=1.0)


def test_unknown_scenario_tag_is_an_error_naming_the_nearest(net):
    import libsumo

    route = fixture_route(net, ("A0A1", "A1A2"), scenario="lead_brak")
    with WorldSession(route) as world:
        with pytest.raises(UnknownNameError, match="unknown scenario tag 'lead_brak'; "
                                                   "did you mean 'lead_brake'"):
            world.reset()
        assert not libsumo.simulation.isLoaded()  # the failed reset closed SUMO


def test_scenario_tags_cover_every_route_file_tag():
    """The actor registry knows every tag a route file may hold (and nothing else), each
    actor tag loads its class, the maneuver-only tags have none."""
    import re

    from lcs_sumo.paths import routes_dir
    from lcs_sumo.routes.suite import SCENARIOS
    from lcs_sumo.world.scenario_actors import MANEUVER_TAGS, SCENARIO_TAGS, ScenarioActor

    assert SCENARIO_TAGS.names() == sorted(SCENARIOS)
    used = {m for f in routes_dir().glob("*.rou.xml")
            for m in re.findall(r'key="scenario" value="([^"]*)"', f.read_text())}
    assert used and used <= set(SCENARIO_TAGS.names())
    for tag in SCENARIO_TAGS.names():
        cls = SCENARIO_TAGS.get(tag)
        if tag in MANEUVER_TAGS:
            assert cls is None
        else:
            assert issubclass(cls, ScenarioActor) and cls.tag == tag
