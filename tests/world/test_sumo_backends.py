"""The world's two SUMO backends on real SUMO: traci gives libsumo's episodes on ``smoke``
row for row, several worlds run side by side in one process, bad input is one line."""

from __future__ import annotations

import numpy as np
import pytest

from lcs_sumo.core.errors import SimulationError, UnknownNameError
from lcs_sumo.core.snapshot import EgoState
from lcs_sumo.evaluate.episode import EpisodeConfig, run_episode
from lcs_sumo.expert.expert_driver import ExpertDriver
from lcs_sumo.routes.suite import load_suite
from lcs_sumo.testing.fixtures import build_grid_net, centreline_state, fixture_route
from lcs_sumo.world.session import WorldConfig, WorldSession

#: Result fields that measure this machine, not the episode.
_TIMING = ("wall_time_s", "latency_ms")


def _comparable(result) -> dict:
    d = result.to_dict()
    for key in _TIMING:
        d.pop(key)
    d["meta"].pop("phase_ms_per_step")
    return d


@pytest.mark.parametrize("route", load_suite("smoke"), ids=lambda r: r.route_id)
def test_traci_gives_the_libsumo_episode_row_for_row(route):
    """The expert on every smoke route (traffic lights, pedestrians, roundabouts, a braking
    lead): the same trace at every step and the same result, whichever backend."""
    got = {sumo: run_episode(route, ExpertDriver(), EpisodeConfig(decision_every=2, sumo=sumo))
           for sumo in ("libsumo", "traci")}
    lib, tra = got["libsumo"], got["traci"]
    assert lib.steps > 100 and set(lib.trace) == set(tra.trace)
    for column, values in lib.trace.items():
        np.testing.assert_array_equal(tra.trace[column], values, err_msg=column)
    assert _comparable(tra) == _comparable(lib)


@pytest.fixture(scope="module")
def net(tmp_path_factory):
    return build_grid_net(tmp_path_factory.mktemp("net"))


def _ghost(world: WorldSession, s_m: float, speed: float = 6.0) -> EgoState:
    return centreline_state(world.plan, s_m, speed)


def test_auto_worlds_run_side_by_side_and_end_their_sumo(net):
    import libsumo
    import traci

    route = fixture_route(net, ("A0A1", "A1A2"), density="medium", seed=3)
    first = WorldSession(route, WorldConfig(sumo="auto", actor_radius_m=1000.0))
    second = WorldSession(route, WorldConfig(sumo="auto", actor_radius_m=1000.0))
    try:
        first.reset()
        second.reset()
        assert (first.backend, second.backend) == ("libsumo", "traci")
        assert first.api is libsumo and first.libsumo is libsumo
        label = second.api.getLabel()
        assert traci.getConnection(label) is second.api
        for k in range(40):  # interleaved steps: neither simulation sees the other
            a, b = first.step(_ghost(first, 3.0 + 0.3 * k)), second.step(_ghost(second, 3.0 + 0.3 * k))
            assert a.vehicles.ids == b.vehicles.ids and len(a.vehicles.ids) >= 5
            np.testing.assert_array_equal(a.vehicles.xy_m, b.vehicles.xy_m)
            assert (a.time_s, a.ego_lane_id, a.progress) == (b.time_s, b.ego_lane_id, b.progress)
        proc = second.api._process
        second.close()
        second.close()  # idempotent
        assert proc.poll() is not None  # its sumo process has ended
        assert not traci.connection.has(label)
        with pytest.raises(SimulationError, match="closed"):
            second.step(_ghost(second, 20.0))
        first.close()
        third = WorldSession(route, WorldConfig(sumo="auto"))
        third.reset()  # libsumo is free again: auto takes it
        assert third.backend == "libsumo"
        third.close()
        assert not libsumo.simulation.isLoaded()
    finally:
        first.close()
        second.close()


def test_explicit_traci_beside_a_strict_libsumo_session(net):
    route = fixture_route(net, ("A0A1", "A1A2"))
    with WorldSession(route, WorldConfig(sumo="libsumo")) as lib:
        lib.reset()
        with pytest.raises(SimulationError, match="already loaded.*sumo='auto' or 'traci'"):
            WorldSession(route, WorldConfig(sumo="libsumo")).reset()
        with WorldSession(route, WorldConfig(sumo="traci")) as tra:
            assert tra.reset().ego_lane_id == "A0A1_0" and tra.backend == "traci"
            assert lib.step(_ghost(lib, 3.0, 0.0)).step == tra.step(_ghost(tra, 3.0, 0.0)).step == 2


def test_unknown_backend_is_one_line_naming_the_nearest():
    with pytest.raises(UnknownNameError, match="unknown SUMO backend 'tracy'; did you mean 'traci'"):
        WorldConfig(sumo="tracy")
    with pytest.raises(UnknownNameError, match="unknown SUMO backend 'lib'"):
        EpisodeConfig(sumo="lib")


def test_a_sumo_that_never_accepts_is_a_simulation_error(net):
    """A binary that exits at once (here ``false``): retried on fresh ports, then one error."""
    route = fixture_route(net, ("A0A1", "A1A2"))
    world = WorldSession(route, WorldConfig(sumo="traci", sumo_binary="false"))
    with pytest.raises(SimulationError, match=r"expected sumo to accept a traci connection, "
                                              r"got none after 5 tries \(sumo exit code 1\)"):
        world.reset()
    assert world.api is None and world.backend is None
