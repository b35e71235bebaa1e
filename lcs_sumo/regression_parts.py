"""The parts of the regression suite that do not depend on the CPU kind (lcs_sumo.regression).

A learned policy's closed-loop figures move with the CPU's vector instructions (ONNX Runtime
picks its kernels by them), so on a machine kind without a recorded set they can only be
checked at the suite level. What the learned rows cannot check there, these parts do exactly,
on any machine:

- **judge scenes**: scripted drivers (no model) on a built grid: a red light run, a green
  pass through a lane without the link, the oncoming lanes of the right road, a wrong exit,
  a drive off the road. Their infraction lists are the judges' rules;
- **pinned outputs**: the shipped seed-0 model's path and speed waypoints under every
  built-in steering variant on committed observations (``tests/golden/pinned_obs.npz``),
  within OUTPUT_TOLERANCE_M: the model, the backends, the formulas and the centroid table.

The expert's closed-loop tasks (lcs_sumo.regression) cover the world, the actors, the
controller and the metrics the same way: the expert runs no model.
"""

from __future__ import annotations

import math
import tempfile
from pathlib import Path
from typing import Any

import numpy as np

#: Waypoints of the pinned outputs may move this much [m] between CPU kinds.
OUTPUT_TOLERANCE_M = 1e-3
#: The built-in variants whose outputs are pinned (steered with their default parameters).
PINNED_VARIANTS = ("none", "cfg_action", "cfg_latent", "lcs", "lcs_uncond", "lcs_path")


def pinned_path() -> Path:
    from lcs_sumo.paths import repo_root

    return repo_root() / "tests" / "golden" / "pinned_obs.npz"


def judge_scenes() -> dict[str, list[str]]:
    """Infraction kinds of each scripted scene, in order."""
    from lcs_sumo.evaluate.episode import run_episode
    from lcs_sumo.routes.plan import load_net
    from lcs_sumo.testing.fixtures import (FixedWaypointsDriver, RouteFollowDriver,
                                           WorldPathDriver, arc_path, build_grid_net,
                                           fixture_route)

    out: dict[str, list[str]] = {}
    with tempfile.TemporaryDirectory(prefix="lcs_judges_") as tmp:
        net = build_grid_net(tmp)
        right = ("A0A1", "A1B1")
        red = fixture_route(net, right, scenario="red_light", params={"trigger_s": 0.0})
        n = load_net(net)
        conn = n.getEdge("A0A1").getOutgoing()[n.getEdge("A1A2")][0]
        straight = list(n.getLane(conn.getViaLaneID()).getShape()) + list(
            conn.getToLane().getShape())
        arc = [(16.8 - 12.0 * math.cos(a), 89.6 + 12.0 * math.sin(a))
               for a in np.linspace(0, math.pi / 2, 20)]
        oncoming = [(4.8, 40.0), (4.8, 89.6)] + arc[1:] + [(190.0, 101.6)]
        scenes = {
            "red_light_run": (red, RouteFollowDriver(8.0)),
            "green_from_the_straight_lane": (fixture_route(net, right),
                                             RouteFollowDriver(8.0, offset_m=1.8)),
            "oncoming_lanes_of_the_exit": (fixture_route(net, right),
                                           WorldPathDriver(oncoming, 6.0, from_s=30.0)),
            "wrong_exit": (fixture_route(net, right), WorldPathDriver(straight, 6.0, from_s=60.0)),
            "off_the_road": (fixture_route(net, ("A0A1", "A1A2")),
                             FixedWaypointsDriver(arc_path(-1 / 40.0), 6.0, from_s=20.0)),
        }
        for name, (route, driver) in scenes.items():
            res = run_episode(route, driver)
            out[name] = [res.status] + [i.kind for i in res.infractions]
    return out


def pinned_outputs(registry: Any, obs: dict[str, np.ndarray] | None = None
                   ) -> dict[str, np.ndarray]:
    """{variant: [N, 30, 2] path (20) and speed (10) waypoints} on the pinned observations,
    every variant from the caller's steering ``registry``."""
    import torch

    from lcs_sumo.policy.models.centroid_table import CentroidTable
    from lcs_sumo.policy.models.checkpoint import load_checkpoint
    from lcs_sumo.policy.navigation import Navigation
    from lcs_sumo.policy.models.shipped import ModelPolicy, default_checkpoints

    obs = obs if obs is not None else load_pinned()
    _, ck_path, tb_path = default_checkpoints(existing_only=True)[0]
    ck = load_checkpoint(ck_path)
    table = CentroidTable.load(tb_path, expected_ckpt_hash=ck.sha256)
    model = ModelPolicy(ck.model.eval())
    nav = Navigation(torch.from_numpy(obs["command"]), torch.from_numpy(obs["distance"]))
    args = [torch.from_numpy(obs["bev"]), torch.from_numpy(obs["speed"]), nav]
    out = {}
    with torch.inference_mode():
        for name in PINNED_VARIANTS:
            path, spd = registry.create(name).predict(model, *args, table)
            out[name] = np.concatenate([path.numpy(), spd.numpy()], axis=1)
    return out


def load_pinned() -> dict[str, np.ndarray]:
    with np.load(pinned_path(), allow_pickle=False) as z:
        return {k: z[k] for k in z.files}


def write_pinned(data_dir: str | Path, registry: Any, n: int = 24) -> Path:
    """Pick ``n`` observations spread over a data set (every command) and store them with
    the outputs of today's code (``python -m lcs_sumo.regression --update-pinned DIR``)."""
    from lcs_sumo.policy.training.data import load_expert_data

    data = load_expert_data(data_dir)
    idx = []
    for c in sorted(set(data.command.tolist())):
        rows = np.flatnonzero(data.command == c)
        idx += rows[np.linspace(0, len(rows) - 1, max(1, n // 6)).astype(int)].tolist()
    b = data.batch(np.asarray(sorted(idx)))
    obs = {"bev": b["bev"].numpy(), "speed": b["speed"].numpy(),
           "command": b["command"].numpy(), "distance": b["distance"].numpy()}
    outs = pinned_outputs(registry, obs)
    path = pinned_path()
    np.savez_compressed(path, **obs, **{f"out_{k}": v for k, v in outs.items()})
    return path


def compare_outputs(pinned: dict[str, np.ndarray], current: dict[str, np.ndarray]) -> list[str]:
    """One line per variant whose waypoints moved beyond OUTPUT_TOLERANCE_M."""
    diffs = []
    for name in PINNED_VARIANTS:
        want = pinned.get(f"out_{name}")
        if want is None:
            diffs.append(f"pinned outputs: no golden outputs for {name}")
            continue
        err = float(np.abs(current[name] - want).max())
        if not err <= OUTPUT_TOLERANCE_M:
            diffs.append(f"pinned outputs: {name} moved {err:.4f} m "
                         f"(tolerance {OUTPUT_TOLERANCE_M} m)")
    return diffs


def compare_scenes(golden: dict[str, list[str]], current: dict[str, list[str]]) -> list[str]:
    return [f"judge scene {k}: {golden.get(k)} -> {current.get(k)}"
            for k in sorted(set(golden) | set(current)) if golden.get(k) != current.get(k)]

