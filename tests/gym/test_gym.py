"""The Gymnasium env on real SUMO: API conformance, the expert through the env scores what
the runner scores, control actions reach the motion model, rewards sum to the DS."""

from __future__ import annotations

import gymnasium
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import lcs_sumo.gym
from lcs_sumo.core.errors import UnknownNameError
from lcs_sumo.evaluate.episode import EpisodeConfig, run_episode
from lcs_sumo.expert.expert_driver import ExpertDriver
from lcs_sumo.gym.env import CommandDriveEnv, driver_observation, to_waypoints
from lcs_sumo.metrics.route import driving_score, penalty
from lcs_sumo.policy.base import harness_observation
from lcs_sumo.routes.suite import load_suite

SHORT = "smoke_00_grid_tls"  # 15 s of driving for the expert
TURN = "smoke_01_grid_tls"


def test_registered_and_spaces_follow_the_harness_observation():
    spec = harness_observation()
    assert gymnasium.spec(lcs_sumo.gym.ENV_ID).entry_point == "lcs_sumo.gym.env:CommandDriveEnv"
    env = gymnasium.make("lcs_sumo.gym:lcs_sumo/CommandDrive-v0", action_type="waypoints_flat")
    space = env.observation_space
    from lcs_sumo.observe.bev import DEFAULT_CHANNELS

    assert space["bev"].shape == spec.bev_shape == (len(DEFAULT_CHANNELS), 96, 96)
    assert space["distance"].shape == (1,) and space["distance"].high[0] == 60.0
    assert space["bev"].dtype == np.uint8 and space["command"].n == 7
    assert space["speed"].shape == (1,) and space["speed"].low[0] == 0.0
    flat = env.action_space.sample()
    wp = to_waypoints(flat, "waypoints_flat")
    np.testing.assert_array_equal(wp.path_m, flat[:40].reshape(20, 2))
    np.testing.assert_array_equal(wp.speed_m, flat[40:].reshape(10, 2))
    env.close()  # constructed only: no SUMO session to end
    with pytest.raises(UnknownNameError, match="did you mean 'control'"):
        CommandDriveEnv(routes="smoke", action_type="controls")


def test_check_env_passes_with_random_waypoint_actions():
    env = CommandDriveEnv(routes="smoke", render_mode="rgb_array")
    try:
        check_env(env)
        obs, info = env.reset(seed=1, options={"route_id": SHORT})
        assert info["route_id"] == SHORT and info["status"] is None and info["rc"] == 0.0
        assert "privileged" not in info
        image = env.render()
        assert image.dtype == np.uint8 and image.ndim == 3 and image.shape[2] == 3
        with pytest.raises(UnknownNameError, match="unknown route 'smoke_00'"):
            env.reset(options={"route_id": "smoke_00"})
    finally:
        env.close()


def test_expert_through_the_env_scores_what_the_runner_scores():
    route = next(r for r in load_suite("smoke") if r.route_id == SHORT)
    ref = run_episode(route, ExpertDriver(), EpisodeConfig(decision_every=2))
    env = gymnasium.make(lcs_sumo.gym.ENV_ID, routes="smoke", privileged=True)
    try:
        obs, info = env.reset(options={"route_id": SHORT})
        expert = ExpertDriver()
        expert.reset(info["privileged"].route)
        rewards, done = [], False
        while not done:
            wp = expert.act(driver_observation(obs, info))
            obs, reward, terminated, truncated, info = env.step(
                {"path": wp.path_m, "speed": wp.speed_m})
            rewards.append(reward)
            done = terminated or truncated
        got = env.unwrapped.result
    finally:
        env.close()
    assert ref.status == got.status == info["status"] == "Completed"
    assert terminated and not truncated
    assert got.steps == ref.steps and len(rewards) == ref.steps // 2
    for column, values in ref.trace.items():
        np.testing.assert_array_equal(got.trace[column], values, err_msg=column)
    assert got.rc == ref.rc == info["rc"]
    assert driving_score(got) == driving_score(ref) == info["ds"]
    assert sum(rewards) == pytest.approx(driving_score(ref), abs=1e-9)


def test_control_actions_drive_the_motion_model_and_rewards_sum_to_the_ds():
    env = CommandDriveEnv(routes="smoke", action_type="control")
    try:
        obs, info = env.reset(seed=0, options={"route_id": TURN})
        assert obs["speed"][0] == 0.0 and env.observation_space.contains(obs)
        assert obs["distance"][0] == np.float32(env.episode.nav_distance_m)
        rewards = []
        for _ in range(5):  # 10 simulation steps at 1 m/s^2 from standstill
            obs, reward, terminated, truncated, info = env.step(np.array([0.0, 1.0]))
            rewards.append(reward)
        assert obs["speed"][0] == pytest.approx(0.5, abs=1e-6)
        done = False
        while not done:  # full throttle in a tight circle: off the road, off the route
            obs, reward, terminated, truncated, info = env.step(np.array([0.3, 3.0]))
            rewards.append(reward)
            done = terminated or truncated
        result = env.result
    finally:
        env.close()
    assert terminated and not truncated and info["status"] == result.status
    assert result.status.startswith("Failed: ")
    kinds = [i["kind"] for i in info["infractions"]]
    assert "collision_layout" in kinds and kinds == [i.kind for i in result.infractions]
    assert info["penalty"] == penalty(result) < 0.65 + 1e-12
    assert info["ds"] == driving_score(result) > 0.0
    assert sum(rewards) == pytest.approx(driving_score(result), abs=1e-9)
    assert min(rewards) < 0.0  # the collision's step costs DS
