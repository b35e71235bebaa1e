"""Stable-Baselines3 on real SUMO (the optional ``[rl]`` extra; skipped without it): SB3's own
env checker accepts the normalised spaces, DummyVecEnv (several envs in one process) and
SubprocVecEnv give the same episodes, and examples/train_ppo.py trains and writes its curve."""

from __future__ import annotations

import csv
import subprocess
import sys
import warnings
from pathlib import Path

import gymnasium
import numpy as np
import pytest

pytest.importorskip("stable_baselines3")

import lcs_sumo.gym  # noqa: E402  (registers the env)

ROOT = Path(__file__).resolve().parents[2]
RL_KW = {"routes": "smoke", "action_type": "control", "normalize_actions": True}


def _sb3_warnings(env) -> list[str]:
    from stable_baselines3.common.env_checker import check_env

    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        check_env(env.unwrapped)
    return [str(w.message) for w in caught]


def test_sb3_checker_accepts_the_normalised_box_actions():
    for kw, clean in ((RL_KW, True),
                      ({"routes": "smoke", "action_type": "waypoints_flat",
                        "normalize_actions": True}, True),
                      ({"routes": "smoke", "action_type": "control"}, False)):
        env = gymnasium.make(lcs_sumo.gym.ENV_ID, **kw)
        try:
            got = _sb3_warnings(env)
        finally:
            env.close()
        if clean:
            assert got == [], (kw, got)
        else:  # the unnormalised control box is what SB3 warns about
            assert any("normalized Box action space" in m for m in got), got


def _rollout(vec, steps: int = 20) -> list:
    vec.seed(7)
    out = [vec.reset()]
    action = np.tile(np.array([-0.05, 0.5], dtype=np.float32), (vec.num_envs, 1))
    for _ in range(steps):
        obs, reward, done, _ = vec.step(action)
        out.append((obs, reward, done))
    return out


def test_dummy_and_subproc_vec_envs_give_the_same_episodes():
    from stable_baselines3.common.vec_env import DummyVecEnv, SubprocVecEnv

    fns = [lambda: gymnasium.make(lcs_sumo.gym.ENV_ID, **RL_KW) for _ in range(2)]
    dummy = DummyVecEnv(fns)
    try:
        got_dummy = _rollout(dummy)
        backends = sorted(e.unwrapped.sumo_backend for e in dummy.envs)
    finally:
        dummy.close()
    assert backends == ["libsumo", "traci"]  # two envs in this process
    sub = SubprocVecEnv(fns, start_method="forkserver")
    try:
        got_sub = _rollout(sub)
    finally:
        sub.close()
    assert got_dummy[0]["bev"].shape == (2, 10, 96, 96)
    for key in got_dummy[0]:
        np.testing.assert_array_equal(got_dummy[0][key], got_sub[0][key], err_msg=key)
    for (od, rd, dd), (os_, rs, ds) in zip(got_dummy[1:], got_sub[1:]):
        for key in od:
            np.testing.assert_array_equal(od[key], os_[key], err_msg=key)
        # DummyVecEnv buffers rewards as float32, SubprocVecEnv stacks Python floats
        np.testing.assert_array_equal(rd, np.asarray(rs, dtype=np.float32))
        np.testing.assert_array_equal(dd, ds)
    assert float(np.sum([r for _, r, _ in got_dummy[1:]])) > 0.0


def _train(out: Path, *extra: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, str(ROOT / "examples" / "train_ppo.py"),
                           "--out", str(out), *extra], capture_output=True, text=True,
                          timeout=300)


def test_train_ppo_example_writes_its_learning_curve(tmp_path):
    """A short run (256 steps, two rollouts of 2 x 64, 5 s episodes): PPO updates, every
    finished episode is a CSV row whose return is a DS, the PNG and the model are written."""
    out = tmp_path / "ppo"
    done = _train(out, "--timesteps", "256", "--n-steps", "64", "--time-cap-s", "5")
    assert done.returncode == 0, done.stderr[-2000:]
    with open(out / "learning_curve.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    assert list(rows[0]) == ["timesteps", "episode", "return_ds", "length", "route_id",
                             "status"]
    assert len(rows) >= 4  # 2 envs x 128 decisions, episodes of at most 50
    assert [int(r["episode"]) for r in rows] == list(range(len(rows)))
    steps = [int(r["timesteps"]) for r in rows]
    assert steps == sorted(steps) and 0 < steps[-1] <= 256
    assert all(0.0 <= float(r["return_ds"]) <= 100.0 for r in rows)
    assert all(1 <= int(r["length"]) <= 50 for r in rows)
    assert all(r["route_id"].startswith("smoke_") and r["status"].startswith(("Failed", "Completed"))
               for r in rows)
    png = (out / "learning_curve.png").read_bytes()
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and len(png) > 5000
    assert (out / "ppo_model.zip").stat().st_size > 10000
    assert f"{len(rows)} episodes" in done.stdout


def test_train_ppo_example_rejects_bad_input_in_one_line(tmp_path):
    done = _train(tmp_path / "x", "--timesteps", "0")
    assert done.returncode == 2 and "expected --timesteps >= 1, got 0" in done.stderr
    (tmp_path / "file").write_text("")
    done = _train(tmp_path / "file")
    assert done.returncode == 2
    assert done.stderr.strip().splitlines() == [
        f"error: expected --out to be a folder, got a file: {tmp_path / 'file'}"]
