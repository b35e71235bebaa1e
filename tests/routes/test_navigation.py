"""The navigation input (command + distance), the navigation model and its plumbing:
lane changes given in their window, the null command dropping the distance, every runtime
and steering path passing the distance on, checkpoints naming their architecture."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from lcs_sumo.core.commands import NAV_FAR_M, Command
from lcs_sumo.policy.models.nav_model import NavPolicy, NavPolicyConfig
from lcs_sumo.policy.navigation import Navigation

CHANNELS = ("drivable", "lane_lines", "vehicles", "pedestrians", "tl_red", "tl_yellow",
            "tl_green", "ego")


@pytest.fixture(scope="module")
def model():
    torch.manual_seed(0)
    m = NavPolicy(NavPolicyConfig(bev_channels=CHANNELS, conv_channels=(8, 16, 16), hidden=32,
                                  layers=1))
    with torch.no_grad():  # make the navigation input matter at init
        m.cmd_emb.weight.mul_(5.0)
        m.dist_proj.weight.mul_(20.0)
    return m.eval()


def _inputs(batch: int = 3, seed: int = 0):
    g = torch.Generator().manual_seed(seed)
    bev = (torch.rand((batch, 8, 96, 96), generator=g) > 0.9).to(torch.uint8) * 255
    speed = torch.rand(batch, generator=g) * 10
    command = torch.randint(1, 7, (batch,), generator=g)
    distance = torch.rand(batch, generator=g) * 40
    return bev, speed, command, distance


def test_plan_gives_a_lane_change_only_in_its_window_and_until_the_target_lane():
    from lcs_sumo.routes.suite import load_suite

    route = next(r for r in load_suite("town_all") if r.route_id == "grid_tls_eval_7_002")
    plan = route.plan()
    lc = next(e for e in plan.events if e.kind == "lane_change")
    turn = next(e for e in plan.events if e.kind == "turn" and e.announce_s_m > lc.end_s_m)
    assert lc.announce_s_m < lc.decision_s_m  # announced (scenario triggers) but not given
    before = plan.navigation_at(lc.decision_s_m - 5.0, f"{lc.to_edge}_0")
    assert before == (Command.LANEFOLLOW, NAV_FAR_M)
    inside = plan.navigation_at(lc.decision_s_m + 2.0, f"{lc.to_edge}_0")
    assert inside == (lc.command, 0.0)
    assert plan.navigation_at(lc.decision_s_m + 2.0, f"{lc.to_edge}_{lc.to_lane_index}") == (
        Command.LANEFOLLOW, NAV_FAR_M)  # on the target lane: done
    # a turn: from the announcement, with the distance to its decision point
    cmd, d = plan.navigation_at(turn.announce_s_m + 1.0, "")
    assert cmd == turn.command
    assert d == pytest.approx(turn.decision_s_m - turn.announce_s_m - 1.0)
    assert plan.navigation_at(turn.decision_s_m + 1.0, "")[1] == 0.0  # inside the junction


def _roundabout(route_id: str):
    from lcs_sumo.routes.suite import load_suite

    route = next(r for r in load_suite("town_all") if r.route_id == route_id)
    plan = route.plan()
    return route, plan, next(e for e in plan.events if e.kind == "roundabout")


def test_on_a_roundabout_ring_the_distance_counts_down_to_the_commanded_exit():
    """Two routes enter the same roundabout from the same approach, one to turn off at the
    first exit (RIGHT), one to go on to the second (STRAIGHT). Before the entry both inputs
    count down to it. On the ring the first input reads 0 m for both, so the two cannot be
    told apart at the first exit; the current one counts down to each route's own exit."""
    from lcs_sumo.core.commands import NAV_DISTANCE, NAV_DISTANCE_V1

    _, p_right, right = _roundabout("roundabout_town_eval_7_019")
    route, p_straight, straight = _roundabout("roundabout_town_eval_7_042")
    assert (right.command, straight.command) == (Command.RIGHT, Command.STRAIGHT)
    assert right.from_edge == straight.from_edge
    assert right.decision_s_m == pytest.approx(straight.decision_s_m)
    for plan, ev in ((p_right, right), (p_straight, straight)):
        assert ev.decision_s_m < ev.exit_s_m < ev.end_s_m
        s = ev.decision_s_m - 10.0
        for nav in (NAV_DISTANCE, NAV_DISTANCE_V1):
            cmd, d = plan.navigation_at(s, "", nav)
            assert cmd is ev.command and d == pytest.approx(10.0)
        ring = np.linspace(ev.decision_s_m + 0.5, ev.exit_s_m - 0.5, 25)
        assert all(plan.navigation_at(s, "", NAV_DISTANCE_V1)[1] == 0.0 for s in ring)
        d = np.array([plan.navigation_at(s, "", NAV_DISTANCE)[1] for s in ring])
        assert np.all(np.diff(d) <= 0.0) and d[-1] == pytest.approx(0.5)
        np.testing.assert_allclose(d[d < NAV_FAR_M], ev.exit_s_m - ring[d < NAV_FAR_M])
        assert plan.navigation_at(ev.exit_s_m + 1.0, "", NAV_DISTANCE) == (ev.command, 0.0)
    # where the RIGHT route turns off, the STRAIGHT one is still told its exit lies ahead
    first_exit = right.exit_s_m - 0.5
    assert p_right.navigation_at(first_exit, "", NAV_DISTANCE)[1] == pytest.approx(0.5)
    assert p_straight.navigation_at(first_exit, "", NAV_DISTANCE)[1] > 20.0
    assert p_straight.navigation_at(first_exit, "", NAV_DISTANCE_V1)[1] == 0.0
    # the exit point is where the ring meets the exit road: that edge's start node
    net_exit = route.plan().point_at(straight.exit_s_m)
    from lcs_sumo.routes.netinfo import load_net

    node = load_net(route.net_path).getEdge(straight.to_edge).getFromNode().getCoord()
    assert np.hypot(*(net_exit - np.asarray(node[:2]))) < 8.0


def test_the_episode_gives_a_driver_the_navigation_input_it_declares():
    """Closed loop on a real roundabout (the expert steers, a recorder declares the input):
    a driver of the first input reads 0 m all round the ring, one of the current input a
    countdown to its exit, and a driver that declares nothing gets the current input."""
    from lcs_sumo.core.commands import NAV_DISTANCE, NAV_DISTANCE_V1
    from lcs_sumo.evaluate.episode import run_episode
    from lcs_sumo.expert.expert_driver import ExpertDriver
    from lcs_sumo.observe.bev import BevSpec

    route, plan, ev = _roundabout("roundabout_town_eval_7_019")

    class Recorder(ExpertDriver):
        def __init__(self, navigation):
            super().__init__()
            if navigation:
                self.observation = dataclasses.replace(BevSpec().observation(),
                                                       navigation=navigation)
            self.seen: list[tuple[float, float]] = []

        def act(self, obs):
            self.seen.append((obs.privileged.route_s_m, obs.distance_m))
            return super().act(obs)

    import dataclasses

    on_ring = {}
    for nav in (NAV_DISTANCE_V1, NAV_DISTANCE, None):
        rec = Recorder(nav)
        run_episode(route, rec)
        ring = [(s, d) for s, d in rec.seen if ev.decision_s_m + 1.0 < s < ev.exit_s_m - 1.0]
        assert len(ring) > 20, nav  # the expert drove round the ring
        on_ring[nav] = np.array(ring)
    assert np.all(on_ring[NAV_DISTANCE_V1][:, 1] == 0.0)
    s, d = on_ring[NAV_DISTANCE].T
    np.testing.assert_allclose(d, np.minimum(ev.exit_s_m - s, NAV_FAR_M), atol=1e-4)
    np.testing.assert_array_equal(on_ring[None], on_ring[NAV_DISTANCE])


def test_null_command_drops_the_distance_and_a_real_one_reads_it(model):
    bev, speed, command, distance = _inputs()
    null = torch.zeros_like(command)
    with torch.no_grad():
        z0a = model.encode(bev, speed, null, distance)
        z0b = model.encode(bev, speed, null, distance + 17.0)
        zca = model.encode(bev, speed, command, distance)
        zcb = model.encode(bev, speed, command, distance + 17.0)
    assert torch.equal(z0a, z0b)
    assert (zca - zcb).abs().amax(dim=(1, 2)).min() > 1e-3
    assert (zca - z0a).abs().amax(dim=(1, 2)).min() > 1e-3


def test_the_policy_gives_the_distance_to_every_row_and_the_stacked_cfg_pair(model):
    from lcs_sumo.policy.models.shipped import ModelPolicy

    bev, speed, command, distance = _inputs()
    policy = ModelPolicy(model)
    nav = Navigation(command, distance)
    with torch.no_grad():
        direct = model.encode(bev, speed, command, distance)
        np.testing.assert_allclose(policy.encode(bev, speed, nav), direct, atol=1e-6)
        pair = policy.encode(torch.cat([bev, bev]), torch.cat([speed, speed]),
                             Navigation.cat([nav.null(), nav]))
        np.testing.assert_allclose(pair[3:], direct, atol=1e-5)
        np.testing.assert_allclose(pair[:3], model.encode(bev, speed, command * 0, distance),
                                   atol=1e-5)
        one = Navigation.of(int(command[1]), float(distance[1]))
        np.testing.assert_allclose(policy.encode(bev[1:2], speed[1:2], one), direct[1:2],
                                   atol=1e-6)
        far = policy.encode(bev, speed, Navigation(command))  # no distance: NAV_FAR_M
        np.testing.assert_allclose(far, model.encode(bev, speed, command), atol=1e-6)


@pytest.mark.parametrize("backend", ["torchscript", "onnxruntime"])
def test_runtimes_pass_the_distance(model, backend):
    from lcs_sumo.policy.runtimes.backends import wrap_model
    from lcs_sumo.policy.runtimes.onnx_backend import available

    if backend == "onnxruntime" and not available():
        pytest.skip("onnxruntime not installed")
    bev, speed, command, distance = _inputs(batch=1, seed=4)
    wrapped = wrap_model(model, backend)
    with torch.no_grad():
        ref = model.encode(bev, speed, command, distance)
        got = wrapped.encode(bev, speed, command, distance)
        far = wrapped.encode(bev, speed, command, distance + 20.0)
    np.testing.assert_allclose(got, ref, atol=1e-4)
    assert (far - got).abs().max() > 1e-3  # not a graph with the distance baked in
    if backend == "onnxruntime":
        assert wrapped.fallback_reason is None


def test_checkpoint_names_its_architecture_and_observation(model, tmp_path):
    from lcs_sumo.policy.models.checkpoint import load_checkpoint, save_checkpoint
    from lcs_sumo.policy.models.model import DrivingPolicy, PolicyConfig
    from lcs_sumo.policy.models.shipped import model_observation

    save_checkpoint(tmp_path / "nav.pt", model, "d" * 64, {})
    ck = load_checkpoint(tmp_path / "nav.pt")
    assert isinstance(ck.model, NavPolicy) and ck.config == model.config
    spec = model_observation(ck.model)
    assert spec.bev_channels == CHANNELS and spec.navigation == "command+distance/v2"
    bev, speed, command, distance = _inputs()
    with torch.no_grad():
        np.testing.assert_array_equal(ck.model.encode(bev, speed, command, distance),
                                      model.encode(bev, speed, command, distance))
    film = DrivingPolicy(PolicyConfig(hidden=16, n_heads=2, channels=(8, 8, 8, 8)))
    save_checkpoint(tmp_path / "film.pt", film, "d" * 64, {})
    old = load_checkpoint(tmp_path / "film.pt")
    assert isinstance(old.model, DrivingPolicy)
    assert model_observation(old.model).navigation == "command"


def test_a_checkpoint_keeps_the_navigation_input_it_was_trained_on(model, tmp_path):
    """A config saved before the input was recorded is one of the first models' (the ring
    distance held at 0 m): it loads as such and its driver is given that input; an input
    the harness does not know is a one-line CheckpointError."""
    import dataclasses

    from lcs_sumo.core.errors import CheckpointError
    from lcs_sumo.policy.models.checkpoint import load_checkpoint, save_checkpoint
    from lcs_sumo.policy.models.shipped import model_observation
    from lcs_sumo.steering.none import NoSteering
    from lcs_sumo.steering.steered_driver import PolicyDriver

    save_checkpoint(tmp_path / "nav.pt", model, "d" * 64, {})
    obj = torch.load(tmp_path / "nav.pt", weights_only=True)
    assert obj["config"]["navigation"] == "command+distance/v2"
    del obj["config"]["navigation"]
    torch.save(obj, tmp_path / "old.pt")
    old = load_checkpoint(tmp_path / "old.pt")
    assert old.model.navigation == "command+distance"
    assert model_observation(old.model).navigation == "command+distance"
    assert PolicyDriver(old.model, NoSteering()).observation.navigation == "command+distance"
    np.testing.assert_array_equal(old.model.state_dict()["dist_proj.weight"],
                                  model.state_dict()["dist_proj.weight"])
    obj["config"]["navigation"] = "command+eta"
    torch.save(obj, tmp_path / "bad.pt")
    with pytest.raises(CheckpointError, match="navigation input") as exc:
        load_checkpoint(tmp_path / "bad.pt")
    assert "\n" not in str(exc.value)
    with pytest.raises(ValueError, match="navigation input"):
        NavPolicy(dataclasses.replace(model.config, navigation="command"))


def test_policy_driver_feeds_the_observation_distance(model):
    from lcs_sumo.core.driving import Observation
    from lcs_sumo.steering.none import NoSteering
    from lcs_sumo.steering.steered_driver import PolicyDriver

    driver = PolicyDriver(model, NoSteering())
    assert driver.observation.navigation == "command+distance/v2"
    bev, speed, _, _ = _inputs(batch=1)
    obs = [Observation(bev[0].numpy(), float(speed[0]), Command.LEFT, distance_m=d)
           for d in (35.0, 5.0)]
    far, near = driver.act(obs[0]), driver.act(obs[1])
    with torch.no_grad():
        ref = model(bev, speed, torch.tensor([1]), torch.tensor([5.0]))
    np.testing.assert_allclose(near.path_m, ref[0][0].numpy(), atol=1e-5)
    assert np.abs(far.path_m - near.path_m).max() > 1e-4


def test_a_late_navigation_input_names_its_distance_and_is_given_by_the_harness():
    from lcs_sumo.core.commands import (NAV_DISTANCE, NAV_DISTANCE_V1, is_navigation_input,
                                        late_announce_m, late_navigation, reads_distance)
    from lcs_sumo.policy.base import unrenderable
    import dataclasses

    from lcs_sumo.core.driving import ObservationSpec

    late = late_navigation(10)
    assert late == "command+distance/v2@10m" and late_announce_m(late) == 10.0
    assert late_announce_m(late_navigation(2.5)) == 2.5
    for bad in (NAV_DISTANCE, NAV_DISTANCE_V1, "command+distance@10m",
                "command+distance/v2@10", "command+distance/v2@-3m", "command+distance/v2@010m",
                "command+distance/v2@nanm", "command+distance/v2@0m"):
        assert late_announce_m(bad) is None, bad
    assert is_navigation_input(late) and reads_distance(late)
    assert not is_navigation_input("command+distance/v2@10") and not reads_distance("command")
    with pytest.raises(ValueError):
        late_navigation(0.0)
    spec = ObservationSpec(bev_channels=CHANNELS, bev_hw_px=(96, 96), m_per_px=0.5,
                           navigation=late)
    assert unrenderable(spec) is None
    assert "navigation input" in unrenderable(dataclasses.replace(spec, navigation="late"))
    m = NavPolicy(NavPolicyConfig(bev_channels=CHANNELS, conv_channels=(8, 16, 16), hidden=32,
                                  layers=1, navigation=late))
    assert NavPolicyConfig.from_dict(m.config.to_dict()).navigation == late


def test_a_late_input_gives_junction_commands_only_from_its_distance_on():
    from lcs_sumo.core.commands import NAV_DISTANCE, late_navigation

    from lcs_sumo.routes.suite import load_suite

    route = next(r for r in load_suite("town_all") if r.route_id == "grid_tls_eval_7_002")
    plan = route.plan()
    late = late_navigation(10)
    lc = next(e for e in plan.events if e.kind == "lane_change")
    turn = next(e for e in plan.events if e.kind == "turn" and e.announce_s_m > lc.end_s_m
                and e.decision_s_m - e.announce_s_m > 15.0)
    # announced at 40 m on the default input, only from 10 m on the late one
    s = turn.decision_s_m - 15.0
    assert plan.navigation_at(s, "", NAV_DISTANCE) == (turn.command, pytest.approx(15.0))
    assert plan.navigation_at(s, "", late) == (Command.LANEFOLLOW, NAV_FAR_M)
    s = turn.decision_s_m - 9.0
    assert plan.navigation_at(s, "", late) == plan.navigation_at(s, "", NAV_DISTANCE)
    assert plan.navigation_at(turn.decision_s_m + 1.0, "", late) == (turn.command, 0.0)
    # lane changes are given as on the default input
    for s in (lc.decision_s_m + 2.0, lc.decision_s_m - 5.0):
        assert (plan.navigation_at(s, f"{lc.to_edge}_0", late)
                == plan.navigation_at(s, f"{lc.to_edge}_0", NAV_DISTANCE))
    # a roundabout's command from L m before its entry; on the ring it counts to the exit
    _, rplan, ring = _roundabout("roundabout_town_eval_7_042")
    assert rplan.navigation_at(ring.decision_s_m - 12.0, "", late)[0] == Command.LANEFOLLOW
    mid = (ring.decision_s_m + ring.exit_s_m) / 2
    assert rplan.navigation_at(mid, "", late) == rplan.navigation_at(mid, "", NAV_DISTANCE)
