"""Train Stable-Baselines3 PPO on ``lcs_sumo/CommandDrive-v0`` and write its learning curve.

    pip install -e ".[rl]"
    python examples/train_ppo.py --out reports/runs/ppo               # 4096 steps on smoke
    python examples/train_ppo.py --out ppo_quick --timesteps 512 --n-steps 128 --time-cap-s 10

The agent sees the harness's observation (the 10-channel BEV through SB3's CNN, speed,
command, distance to its decision) and drives with normalised control actions
([-1, 1]: steer x 0.6 rad, acceleration x 3 m/s^2 up / x 8 m/s^2 down). The reward is
the driving score's increment, so an episode's return is its DS (0..100). Each of
``--n-envs`` envs runs in its own process (SubprocVecEnv, libsumo in each) or, with
``--vec dummy``, all in this one (DummyVecEnv: libsumo for one, traci for the others).

Writes to ``--out``: ``learning_curve.csv`` (one row per finished episode: timesteps so
far, episode, return = DS, length in decisions, route, status), ``learning_curve.png``
(the returns and their running mean against timesteps) and ``ppo_model.zip``. A few
thousand steps are a smoke test of the pipeline, not a driving agent.

The ``if __name__ == "__main__":`` guard is required: SubprocVecEnv starts its workers with
forkserver (or spawn), which import this file again.
"""

from __future__ import annotations

import argparse
import csv
import sys
from pathlib import Path
from typing import Any

#: The env id with its module: a worker process imports lcs_sumo.gym from it (registration).
ENV_ID = "lcs_sumo.gym:lcs_sumo/CommandDrive-v0"
CSV_COLUMNS = ("timesteps", "episode", "return_ds", "length", "route_id", "status")


def parse_args(argv: list[str] | None = None) -> argparse.Namespace:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--out", required=True, help="folder for the learning curve and the model")
    p.add_argument("--routes", default="smoke", help="route suite name or route file")
    p.add_argument("--timesteps", type=int, default=4096, help="env steps in all (decisions)")
    p.add_argument("--n-envs", type=int, default=2, help="envs stepped side by side")
    p.add_argument("--n-steps", type=int, default=256,
                   help="PPO rollout length per env between updates")
    p.add_argument("--vec", choices=("subproc", "dummy"), default="subproc",
                   help="SubprocVecEnv (a process per env) or DummyVecEnv (one process)")
    p.add_argument("--time-cap-s", type=float, default=30.0,
                   help="episode cap [s simulated], below the routes' own: an agent that "
                        "stalls still finishes episodes")
    p.add_argument("--seed", type=int, default=0, help="seed of PPO and of the envs")
    p.add_argument("--torch-threads", type=int, default=1,
                   help="torch intra-op threads: more only oversubscribe the cores the env "
                        "workers and SUMO use (on a busy 2-core machine 2 threads made "
                        "PPO 5x slower than 1)")
    args = p.parse_args(argv)
    for name in ("timesteps", "n_envs", "n_steps", "torch_threads"):
        if getattr(args, name) < 1:
            p.error(f"expected --{name.replace('_', '-')} >= 1, got {getattr(args, name)}")
    if not args.time_cap_s > 0:
        p.error(f"expected --time-cap-s > 0, got {args.time_cap_s}")
    return args


def make_env(args: argparse.Namespace) -> Any:
    """The vectorised, monitored env (Monitor fills info["episode"] at each episode's end)."""
    from stable_baselines3.common.env_util import make_vec_env
    from stable_baselines3.common.vec_env import DummyVecEnv, SubprocVecEnv

    from lcs_sumo.evaluate.episode import EpisodeConfig

    config = EpisodeConfig(decision_every=2, time_cap_s=args.time_cap_s)
    return make_vec_env(ENV_ID, n_envs=args.n_envs, seed=args.seed,
                        vec_env_cls=SubprocVecEnv if args.vec == "subproc" else DummyVecEnv,
                        env_kwargs={"routes": args.routes, "action_type": "control",
                                    "normalize_actions": True, "config": config})


def curve_callback(rows: list[dict]) -> Any:
    """An SB3 callback that appends a CSV_COLUMNS row per finished episode to ``rows``."""
    from stable_baselines3.common.callbacks import BaseCallback

    class LearningCurve(BaseCallback):
        def _on_step(self) -> bool:
            for info in self.locals["infos"]:
                if "episode" in info:
                    rows.append({"timesteps": self.num_timesteps, "episode": len(rows),
                                 "return_ds": round(float(info["episode"]["r"]), 6),
                                 "length": int(info["episode"]["l"]),
                                 "route_id": info.get("route_id", ""),
                                 "status": info.get("status", "")})
            return True

    return LearningCurve()


def write_curve(rows: list[dict], out: Path, total: int) -> None:
    """learning_curve.csv and .png (returns, and their running mean over 10 episodes)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    with open(out / "learning_curve.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=CSV_COLUMNS)
        w.writeheader()
        w.writerows(rows)
    fig, ax = plt.subplots(figsize=(6, 3.5))
    if rows:
        t = np.array([r["timesteps"] for r in rows])
        ret = np.array([r["return_ds"] for r in rows])
        mean = np.array([ret[max(0, i - 9):i + 1].mean() for i in range(len(ret))])
        ax.scatter(t, ret, s=8, alpha=0.5, label="episode return (DS)")
        ax.plot(t, mean, color="C1", label="running mean (10 episodes)")
        ax.legend(loc="upper left")
    else:
        ax.text(0.5, 0.5, "no episode finished", ha="center", transform=ax.transAxes)
    ax.set_xlim(0, total)
    ax.set_xlabel("timesteps (decisions)")
    ax.set_ylabel("return = driving score")
    ax.set_title(f"PPO on CommandDrive-v0: {len(rows)} episodes")
    fig.tight_layout()
    fig.savefig(out / "learning_curve.png", dpi=100)
    plt.close(fig)


def main(argv: list[str] | None = None) -> int:
    args = parse_args(argv)
    try:
        import torch
        from stable_baselines3 import PPO
    except ImportError:
        print("error: stable-baselines3 is not installed (pip install -e \".[rl]\")",
              file=sys.stderr)
        return 2
    out = Path(args.out)
    if out.exists() and not out.is_dir():
        print(f"error: expected --out to be a folder, got a file: {out}", file=sys.stderr)
        return 2
    out.mkdir(parents=True, exist_ok=True)
    torch.set_num_threads(args.torch_threads)
    env = make_env(args)
    rows: list[dict] = []
    try:
        rollout = args.n_steps * args.n_envs  # a batch size dividing it: SB3 warns otherwise
        batch = max(d for d in range(1, 65) if rollout % d == 0)
        model = PPO("MultiInputPolicy", env, n_steps=args.n_steps, batch_size=batch,
                    seed=args.seed, verbose=0)
        model.learn(total_timesteps=args.timesteps, callback=curve_callback(rows))
        model.save(out / "ppo_model.zip")
    finally:
        env.close()
    write_curve(rows, out, max(args.timesteps, model.num_timesteps))
    returns = [r["return_ds"] for r in rows]
    mean = f"{sum(returns) / len(returns):.2f}" if returns else "n/a"
    print(f"{model.num_timesteps} timesteps, {len(rows)} episodes, mean return {mean}; "
          f"learning curve in {out / 'learning_curve.csv'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
