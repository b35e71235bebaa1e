"""The navigation input (command + distance), the navigation model and its plumbing:
lane changes given in their window, the null command dropping the distance, every runtime
and steering path passing the distance on, checkpoints naming their architecture."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from lcs_sumo.core.commands import NAV_FAR_M, Command
from lcs_sumo.policy.nav_model import NavPolicy, NavPolicyConfig
from lcs_sumo.policy.navigation import NavigationBound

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


def test_bound_distance_reaches_every_row_and_the_stacked_cfg_pair(model):
    bev, speed, command, distance = _inputs()
    with torch.no_grad():
        direct = model.encode(bev, speed, command, distance)
        bound = NavigationBound(model).bind(distance)
        np.testing.assert_allclose(bound.encode(bev, speed, command), direct, atol=1e-6)
        pair = bound.encode(torch.cat([bev, bev]), torch.cat([speed, speed]),
                            torch.cat([command, command]))
        np.testing.assert_allclose(pair[3:], direct, atol=1e-5)
        one = NavigationBound(model).bind(float(distance[1]))
        np.testing.assert_allclose(one.encode(bev[1:2], speed[1:2], command[1:2]),
                                   direct[1:2], atol=1e-6)
        with pytest.raises(ValueError, match="k x 3"):
            bound.encode(bev[:2], speed[:2], command[:2])


@pytest.mark.parametrize("backend", ["torchscript", "onnxruntime"])
def test_runtimes_pass_the_distance(model, backend):
    from lcs_sumo.policy.backends import wrap_model
    from lcs_sumo.policy.onnx_backend import available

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
    from lcs_sumo.policy.checkpoint import load_checkpoint, save_checkpoint
    from lcs_sumo.policy.model import DrivingPolicy, PolicyConfig
    from lcs_sumo.policy.shipped import model_observation

    save_checkpoint(tmp_path / "nav.pt", model, "d" * 64, {})
    ck = load_checkpoint(tmp_path / "nav.pt")
    assert isinstance(ck.model, NavPolicy) and ck.config == model.config
    spec = model_observation(ck.model)
    assert spec.bev_channels == CHANNELS and spec.navigation == "command+distance"
    bev, speed, command, distance = _inputs()
    with torch.no_grad():
        np.testing.assert_array_equal(ck.model.encode(bev, speed, command, distance),
                                      model.encode(bev, speed, command, distance))
    film = DrivingPolicy(PolicyConfig(hidden=16, n_heads=2, channels=(8, 8, 8, 8)))
    save_checkpoint(tmp_path / "film.pt", film, "d" * 64, {})
    old = load_checkpoint(tmp_path / "film.pt")
    assert isinstance(old.model, DrivingPolicy)
    assert model_observation(old.model).navigation == "command"


def test_policy_driver_feeds_the_observation_distance(model):
    from lcs_sumo.core.driving import Observation
    from lcs_sumo.steering.none import NoSteering
    from lcs_sumo.steering.steered_driver import PolicyDriver

    driver = PolicyDriver(model, NoSteering())
    assert driver.observation.navigation == "command+distance"
    bev, speed, _, _ = _inputs(batch=1)
    obs = [Observation(bev[0].numpy(), float(speed[0]), Command.LEFT, distance_m=d)
           for d in (35.0, 5.0)]
    far, near = driver.act(obs[0]), driver.act(obs[1])
    with torch.no_grad():
        ref = model(bev, speed, torch.tensor([1]), torch.tensor([5.0]))
    np.testing.assert_allclose(near.path_m, ref[0][0].numpy(), atol=1e-5)
    assert np.abs(far.path_m - near.path_m).max() > 1e-4
