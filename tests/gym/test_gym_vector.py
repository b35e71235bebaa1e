"""Several CommandDrive envs on real SUMO: ``check_env`` on ``gymnasium.make`` (a second env
from the spec), envs side by side in one process, Sync and Async vector envs giving the same
episodes; the normalised Box actions and the finite observation bounds RL libraries expect."""

from __future__ import annotations

import gymnasium
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import lcs_sumo.gym
from lcs_sumo.core.errors import UnknownNameError
from lcs_sumo.gym.env import CommandDriveEnv, denormalize

TURN = "smoke_01_grid_tls"
RL_KW = {"routes": "smoke", "action_type": "control", "normalize_actions": True}


def test_check_env_passes_on_gymnasium_make():
    """check_env makes a second env from the spec and resets it while the first holds
    libsumo: the second gets a traci connection."""
    env = gymnasium.make(lcs_sumo.gym.ENV_ID)
    try:
        check_env(env, skip_render_check=True)
        check_env(env.unwrapped, skip_render_check=True)
        env.reset(seed=0)
        other = gymnasium.make(lcs_sumo.gym.ENV_ID, **RL_KW)
        try:
            check_env(other, skip_render_check=True)
            other.reset(seed=0)
            assert {env.unwrapped.sumo_backend, other.unwrapped.sumo_backend} == {"libsumo",
                                                                                 "traci"}
        finally:
            other.close()
    finally:
        env.close()


def _drive(env, steps: int, action) -> list:
    out = []
    for _ in range(steps):
        obs, reward, terminated, truncated, info = env.step(action)
        out.append((obs, reward, terminated, truncated, info["rc"]))
        if terminated or truncated:
            break
    return out


def _same(a: list, b: list) -> None:
    assert len(a) == len(b)
    for (oa, ra, ta, ua, ca), (ob, rb, tb, ub, cb) in zip(a, b):
        for key in oa:
            np.testing.assert_array_equal(oa[key], ob[key], err_msg=key)
        assert (ra, ta, ua, ca) == (rb, tb, ub, cb)


def test_three_envs_side_by_side_give_the_same_episode():
    """Interleaved steps on one route: libsumo and traci, the same observations (BEV pixels
    included), rewards and progress at every step, and an episode that goes somewhere; a
    third env (a second traci connection) restarting meanwhile disturbs neither."""
    a, b, c = (CommandDriveEnv(**RL_KW) for _ in range(3))
    try:
        a.reset(seed=0, options={"route_id": TURN})
        b.reset(seed=0, options={"route_id": TURN})
        c.reset(seed=0, options={"route_id": "smoke_04_roundabout_town"})
        assert (a.sumo_backend, b.sumo_backend, c.sumo_backend) == ("libsumo", "traci", "traci")
        ra, rb = [], []
        for k in range(60):
            action = np.array([0.2 * np.sin(k / 8.0), 0.6])
            ra += _drive(a, 1, action)
            rb += _drive(b, 1, action)
            _drive(c, 1, -action)
            if k == 20:
                c.reset(seed=1)  # closes its connection, opens another
                assert c.sumo_backend == "traci"
            if ra[-1][2] or ra[-1][3]:
                break
        _same(ra, rb)
        assert ra[-1][4] > 10.0  # RC [%]: it drove
    finally:
        for env in (a, b, c):
            env.close()


def _vector_rollout(vec, steps: int = 25) -> list:
    obs, _ = vec.reset(seed=5)
    out = [obs]
    action = np.tile(np.array([0.05, 0.5], dtype=np.float32), (vec.num_envs, 1))
    for _ in range(steps):
        obs, reward, terminated, truncated, _ = vec.step(action)
        out.append((obs, reward, terminated, truncated))
    return out


def test_sync_and_async_vector_envs_give_the_same_episodes():
    """SyncVectorEnv (libsumo + traci in this process) and AsyncVectorEnv (libsumo in each
    forkserver worker) from the same seeds: the same batches, step for step."""
    fns = [lambda: gymnasium.make(lcs_sumo.gym.ENV_ID, **RL_KW) for _ in range(2)]
    sync = gymnasium.vector.SyncVectorEnv(fns)
    try:
        assert sync.single_action_space == gymnasium.spaces.Box(-1.0, 1.0, (2,), np.float32)
        got_sync = _vector_rollout(sync)
        backends = [e.unwrapped.sumo_backend for e in sync.envs]
    finally:
        sync.close()
    assert sorted(backends) == ["libsumo", "traci"]
    vec = gymnasium.vector.AsyncVectorEnv(fns, context="forkserver")
    try:
        got_async = _vector_rollout(vec)
    finally:
        vec.close()
    for key in got_sync[0]:
        np.testing.assert_array_equal(got_sync[0][key], got_async[0][key], err_msg=key)
    assert got_sync[0]["bev"].shape == (2, 10, 96, 96)
    for (os_, rs, ts, us), (oa, ra, ta, ua) in zip(got_sync[1:], got_async[1:]):
        for key in os_:
            np.testing.assert_array_equal(os_[key], oa[key], err_msg=key)
        np.testing.assert_array_equal(rs, ra)
        np.testing.assert_array_equal(ts, ta)
        np.testing.assert_array_equal(us, ua)
    assert float(np.sum([r for _, r, _, _ in got_sync[1:]])) > 0.0  # progress was rewarded


def test_normalised_actions_scale_each_side_to_its_bound():
    env = CommandDriveEnv(**RL_KW)
    unit = env.unit_action_space
    assert env.action_space == gymnasium.spaces.Box(-1.0, 1.0, (2,), np.float32)
    np.testing.assert_allclose(unit.low, [-0.6, -8.0], rtol=1e-6)
    np.testing.assert_allclose(unit.high, [0.6, 3.0], rtol=1e-6)
    np.testing.assert_allclose(denormalize([1.0, 1.0], unit), [0.6, 3.0], rtol=1e-6)
    np.testing.assert_allclose(denormalize([-1.0, -1.0], unit), [-0.6, -8.0], rtol=1e-6)
    np.testing.assert_allclose(denormalize([-0.5, -0.25], unit), [-0.3, -2.0], rtol=1e-6)
    np.testing.assert_array_equal(denormalize([0.0, 0.0], unit), [0.0, 0.0])  # 0 = coast
    np.testing.assert_allclose(denormalize([7.0, -3.0], unit), [0.6, -8.0], rtol=1e-6)
    flat = CommandDriveEnv(routes="smoke", action_type="waypoints_flat", normalize_actions=True)
    assert flat.action_space.shape == (60,) and flat.action_space.high.max() == 1.0
    np.testing.assert_allclose(denormalize(np.full(60, 0.25), flat.unit_action_space), 25.0)
    with pytest.raises(ValueError, match=r"expected a finite normalised action"):
        denormalize([np.nan, 0.0], unit)
    with pytest.raises(ValueError, match=r"expected a normalised action of shape \(2,\)"):
        denormalize([0.0, 0.0, 0.0], unit)
    with pytest.raises(ValueError, match="expected normalize_actions with an action type in"):
        CommandDriveEnv(routes="smoke", action_type="waypoints", normalize_actions=True)
    with pytest.raises(UnknownNameError, match="unknown SUMO backend 'tracy'; did you mean"):
        CommandDriveEnv(routes="smoke", sumo="tracy")


def test_a_normalised_control_drives_as_its_unit_action():
    """a1 = 1/3 is 1 m/s^2: ten simulation steps from standstill reach 0.5 m/s, exactly what
    the unnormalised env gives for 1 m/s^2; speed stays inside its finite bound."""
    norm = CommandDriveEnv(**RL_KW)
    unit = CommandDriveEnv(routes="smoke", action_type="control")
    try:
        assert norm.observation_space["speed"].high[0] == 40.0
        assert all(np.all(np.isfinite(s.high)) for s in norm.observation_space.values()
                   if isinstance(s, gymnasium.spaces.Box))
        norm.reset(seed=0, options={"route_id": TURN})
        unit.reset(seed=0, options={"route_id": TURN})
        got_n = _drive(norm, 5, np.array([0.0, 1.0 / 3.0]))
        got_u = _drive(unit, 5, np.array([0.0, 1.0]))
        _same(got_n, got_u)
        assert got_n[-1][0]["speed"][0] == pytest.approx(0.5, abs=1e-6)
        obs, *_ = norm.step(np.array([0.0, -1.0]))  # full brake: 8 m/s^2 stops it in 0.1 s
        assert obs["speed"][0] == 0.0 and norm.observation_space.contains(obs)
    finally:
        norm.close()
        unit.close()
