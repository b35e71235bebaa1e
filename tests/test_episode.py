"""run_episode end to end on real SUMO: order, trace, determinism, decisions, frames."""

from __future__ import annotations

import numpy as np
import pytest

from lcs_sumo.core.commands import Command
from lcs_sumo.core.errors import SimulationError
from lcs_sumo.evaluate.episode import EpisodeConfig, run_episode
from lcs_sumo.core.records import TRACE_COLUMNS, EpisodeResult
from lcs_sumo.testing.fixtures import FixedWaypointsDriver, RouteFollowDriver, arc_path, build_grid_net, fixture_route


@pytest.fixture(scope="module")
def net(tmp_path_factory):
    return build_grid_net(tmp_path_factory.mktemp("net"))


def test_completed_route_fills_result_and_trace(net):
    route = fixture_route(net, ("A0A1", "A1B1"), density="light", seed=2)
    res = run_episode(route, RouteFollowDriver(8.0))
    assert res.status == "Completed" and res.rc == 100.0
    assert tuple(res.trace) == TRACE_COLUMNS
    assert all(len(v) == res.steps for v in res.trace.values())
    assert np.all(np.diff(res.trace["t"]) == pytest.approx(0.05))
    assert np.all(np.diff(res.trace["route_s"]) >= 0)  # progress is monotonic
    cmds = set(res.trace["command"].tolist())
    assert int(Command.RIGHT) in cmds and int(Command.LANEFOLLOW) in cmds
    assert [(e.command, e.executed, e.success) for e in res.events] == [(2, 2, True)]
    assert res.distance_driven_m == pytest.approx(np.sum(res.trace["speed"]) * 0.05)
    assert res.meta["seed"] == 2 and res.meta["density"] == "light" and res.meta["held_out"] is False
    assert len(res.meta["lanes"]) == res.steps and "frames" not in res.meta
    back = EpisodeResult.from_dict(res.to_dict())
    assert back.events == res.events


def test_same_seed_same_trace_in_one_process(net):
    route = fixture_route(net, ("A0A1", "A1A2"), density="dense", seed=11)
    a = run_episode(route, RouteFollowDriver(9.0))
    b = run_episode(route, RouteFollowDriver(9.0))
    assert a.steps == b.steps
    for k in TRACE_COLUMNS:
        np.testing.assert_array_equal(a.trace[k], b.trace[k])
    assert np.isfinite(a.trace["bg_mean_speed"]).any()
    c = run_episode(fixture_route(net, ("A0A1", "A1A2"), density="dense", seed=12), RouteFollowDriver(9.0))
    assert not np.array_equal(np.nan_to_num(a.trace["bg_mean_speed"]),
                              np.nan_to_num(c.trace["bg_mean_speed"][:a.steps]))


def test_decision_every_frames_and_latency(net):
    driver = FixedWaypointsDriver(arc_path(0.0), 6.0, from_s=1e9)  # route following, records latency
    cfg = EpisodeConfig(decision_every=4, capture_frames=True, frame_every=10, time_cap_s=3.0)
    res = run_episode(fixture_route(net, ("A0A1", "A1A2")), driver, cfg)
    assert res.steps == 60
    assert driver.calls == 15 and len(res.latency_ms) == 15
    frames = res.meta["frames"]
    assert [f["step"] for f in frames] == list(range(0, 60, 10))
    assert frames[0]["bev"].shape[0] == 8 and frames[0]["path_m"].shape == (20, 2)
    # a frame window keeps only the last frames (1.0 s at one frame per 0.5 s: 2 + 1)
    windowed = EpisodeConfig(decision_every=4, capture_frames=True, frame_every=10,
                             time_cap_s=3.0, frame_window_s=1.0)
    res = run_episode(fixture_route(net, ("A0A1", "A1A2")), driver, windowed)
    assert [f["step"] for f in res.meta["frames"]] == [30, 40, 50]


def test_bad_config_and_sumo_failure(net):
    with pytest.raises(ValueError, match="decision_every"):
        EpisodeConfig(decision_every=0)
    bad = fixture_route(net, ("A0A1", "A1A2"))
    object.__setattr__(bad, "seed", "x")  # SUMO refuses the seed option
    with pytest.raises((SimulationError, ValueError)):
        run_episode(bad, RouteFollowDriver(5.0))
    # the process is usable afterwards
    assert run_episode(fixture_route(net, ("A0A1", "A1A2")), RouteFollowDriver(8.0),
                       EpisodeConfig(time_cap_s=1.0)).steps == 20
