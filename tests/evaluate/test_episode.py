"""run_episode end to end on real SUMO: order, trace, determinism, decisions, frames, hooks,
and an Episode stepped from outside."""

from __future__ import annotations

import numpy as np
import pytest

from lcs_sumo.core.commands import Command
from lcs_sumo.core.errors import SimulationError
from lcs_sumo.core.driving import Waypoints
from lcs_sumo.evaluate.callbacks import EpisodeCallback
from lcs_sumo.evaluate.episode import Episode, EpisodeConfig, run_episode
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


def test_step_phases_are_timed_and_account_for_the_wall_time(net):
    """Every phase of the loop is timed (the benchmark's per-step breakdown): the rendered
    BEV, the driver, SUMO's own step; their sum fits inside the episode's wall time."""
    from lcs_sumo.evaluate.episode import PHASES

    route = fixture_route(net, ("A0A1", "A1B1"), density="light", seed=2)
    res = run_episode(route, RouteFollowDriver(8.0), EpisodeConfig(capture_frames=True))
    ms = res.meta["phase_ms_per_step"]
    assert tuple(ms) == PHASES and all(v >= 0.0 for v in ms.values())
    for phase in ("bev", "driver", "control", "sumo_step", "world", "monitors", "records",
                  "callbacks"):
        assert ms[phase] > 0.0, phase
    assert sum(ms.values()) * res.steps / 1e3 <= res.wall_time_s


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
    from lcs_sumo.observe.bev import DEFAULT_CHANNELS  # a driver that declares none gets it

    assert frames[0]["bev"].shape[0] == len(DEFAULT_CHANNELS)
    assert frames[0]["path_m"].shape == (20, 2)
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


class _HookLog(EpisodeCallback):
    """Logs every hook as (name, step_index) and checks what each one is handed."""

    def __init__(self):
        self.log: list[tuple[str, int]] = []

    def on_episode_start(self, ep):
        self.log.append(("episode_start", ep.step_index))

    def on_step_start(self, ep):
        self.log.append(("step_start", ep.step_index))

    def on_decision(self, ep, obs, waypoints):
        assert obs is ep.observation and obs.privileged.step == ep.step_index
        self.log.append(("decision", ep.step_index))

    def on_control(self, ep, state):
        assert ep.waypoints is not None
        self.log.append(("control", ep.step_index))

    def on_step_end(self, ep, snapshot, reason):
        assert snapshot is ep.snapshot and snapshot.progress is not None
        self.log.append(("step_end", ep.step_index))
        self.reason = reason

    def on_episode_end(self, ep, result):
        self.log.append(("episode_end", result.steps))


def test_hooks_run_in_a_fixed_order(net):
    hooks = _HookLog()
    cfg = EpisodeConfig(decision_every=2, time_cap_s=1.0)
    res = run_episode(fixture_route(net, ("A0A1", "A1A2")), RouteFollowDriver(8.0), cfg,
                      callbacks=[hooks])
    assert res.steps == 20 and res.status == "Failed: route_timeout"
    want = [("episode_start", 0)]
    for k in range(20):
        want += [("step_start", k)] + [("decision", k)] * (k % 2 == 0)
        want += [("control", k), ("step_end", k + 1)]
    assert hooks.log == want + [("episode_end", 20)]
    assert hooks.reason == "route_timeout"  # the monitor's verdict on the last step


class _StopAfter(EpisodeCallback):
    """Overrides one hook only: ends the episode after n steps."""

    def __init__(self, n):
        self.n = n

    def on_step_end(self, ep, snapshot, reason):
        if ep.step_index == self.n:
            ep.stop("Failed: stopped_by_test")


def test_a_callback_with_one_hook_can_end_the_episode(net):
    res = run_episode(fixture_route(net, ("A0A1", "A1A2")), RouteFollowDriver(8.0),
                      callbacks=[_StopAfter(7)])
    assert res.status == "Failed: stopped_by_test" and res.steps == 7
    assert all(len(v) == 7 for v in res.trace.values())
    assert res.infractions == []  # a callback's stop is not a monitor infraction


class _SteerLeft(EpisodeCallback):
    """Replaces the driver's path by a left arc at every decision."""

    def on_decision(self, ep, obs, waypoints):
        return Waypoints(arc_path(0.05), waypoints.speed_m)


def test_on_decision_replaces_the_waypoints_that_steer(net):
    route = fixture_route(net, ("A0A1", "A1A2"))
    cfg = EpisodeConfig(time_cap_s=5.0, capture_frames=True, frame_every=5)
    plain = run_episode(route, RouteFollowDriver(8.0), cfg)
    left = run_episode(route, RouteFollowDriver(8.0), cfg, callbacks=[_SteerLeft()])
    for f in left.meta["frames"]:  # the frames show the path that steered
        np.testing.assert_array_equal(f["path_m"], arc_path(0.05))
    # A0A1 runs north (+y): turning left moves the ego west (-x) of the straight run
    assert left.trace["x"][-1] < plain.trace["x"][-1] - 1.0
    assert abs(left.trace["yaw"][-1] - plain.trace["yaw"][-1]) > 0.2


def test_an_outside_agent_steps_the_episode_like_run_episode(net):
    route = fixture_route(net, ("A0A1", "A1B1"), density="light", seed=2)
    cfg = EpisodeConfig(decision_every=2, time_cap_s=8.0)
    ref = run_episode(route, RouteFollowDriver(8.0), cfg)
    agent = RouteFollowDriver(8.0)
    agent.reset(route)
    ep = Episode(route, None, cfg)
    try:
        obs = ep.start()
        with pytest.raises(ValueError, match="no driver"):
            ep.step()
        while not ep.done:
            ep.step(agent.act(obs) if obs is not None else None)
            obs = ep.observe()
            if obs is None and not ep.done:  # between decisions: no waypoints accepted
                with pytest.raises(ValueError, match="between decisions"):
                    ep.step(Waypoints(arc_path(0.0), ref.trace["x"][:20].reshape(10, 2)))
    finally:
        ep.close()
    res = ep.finish()
    assert res.status == ref.status and res.steps == ref.steps
    assert agent.calls == (ref.steps + 1) // 2
    for k in TRACE_COLUMNS:
        np.testing.assert_array_equal(res.trace[k], ref.trace[k])
