"""A small synthetic expert dataset in the real Dataset format (for tests and smoke runs).

The waypoints depend on the command (left/right arcs, lane-change offsets, straight) and on
the speed; the BEV shows a drivable corridor and a few vehicle boxes. Nothing here is
claimed to look like SUMO data: it only exercises training, centroids and steering.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from lcs_sumo.core.commands import Command
from lcs_sumo.core.hashing import sha256_file
from lcs_sumo.policy.training.data import BEV_SHAPE

_CURVATURE = {Command.LEFT: 0.08, Command.RIGHT: -0.08}  # [1/m]
_LATERAL = {Command.CHANGELANELEFT: 3.5, Command.CHANGELANERIGHT: -3.5}  # [m]


def expert_waypoints(command: int, speed_mps: float) -> tuple[np.ndarray, np.ndarray]:
    """Path (20, 2) every 1 m and speed waypoints (10, 2) every 0.25 s for a command."""
    cmd = Command(command)
    s = np.arange(1, 21, dtype=np.float64)  # arc length [m]
    k = _CURVATURE.get(cmd, 0.0)
    if k:
        x, y = np.sin(k * s) / k, (1 - np.cos(k * s)) / k
    else:
        lat = _LATERAL.get(cmd, 0.0)
        x, y = s, lat / (1 + np.exp(-(s - 8.0) / 2.0))
    path = np.stack([x, y], axis=1)
    t = np.arange(1, 11) * 0.25
    dist = np.clip(speed_mps * t, 0, 19.99)
    px = np.interp(dist, np.r_[0, s], np.r_[0, x])
    py = np.interp(dist, np.r_[0, s], np.r_[0, y])
    return path.astype(np.float32), np.stack([px, py], axis=1).astype(np.float32)


def _bev(rng: np.random.Generator, command: int) -> np.ndarray:
    bev = np.zeros(BEV_SHAPE, np.uint8)
    bev[0, :, 36:60] = 255  # drivable corridor
    if command in (Command.LEFT, Command.RIGHT, Command.STRAIGHT):
        bev[0, 30:50, :] = 255  # a crossing road ahead
    bev[1, :, 47:49] = 255
    for _ in range(rng.integers(0, 4)):
        r, c = rng.integers(0, 80), rng.integers(36, 56)
        bev[2, r:r + 8, c:c + 4] = 255
    bev[7, 80:88, 46:50] = 255  # ego box
    return bev


def write_synthetic_dataset(
    out_dir: str | Path, n_routes: int = 6, samples_per_route: int = 40, seed: int = 0,
    samples_per_shard: int = 100,
) -> Path:
    """Write DIR/manifest.json + shard_*.npz; returns DIR."""
    rng = np.random.default_rng(seed)
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    rows: dict[str, list] = {k: [] for k in
                             ("bev", "speed", "command", "path", "speed_wps", "route_id", "town")}
    for r in range(n_routes):
        for i in range(samples_per_route):
            cmd = int(rng.integers(1, 7))
            spd = float(rng.uniform(0.0, 10.0))
            path, swp = expert_waypoints(cmd, spd)
            rows["bev"].append(_bev(rng, cmd))
            rows["speed"].append(spd)
            rows["command"].append(cmd)
            rows["path"].append(path)
            rows["speed_wps"].append(swp)
            rows["route_id"].append(f"synth_{r:03d}")
            rows["town"].append("synth")
    n = len(rows["speed"])
    shards, routes_done = [], sorted(set(rows["route_id"]))
    for k, start in enumerate(range(0, n, samples_per_shard)):
        sl = slice(start, start + samples_per_shard)
        name = f"shard_{k:05d}.npz"
        np.savez(
            out / name,
            bev=np.stack(rows["bev"][sl]), speed=np.asarray(rows["speed"][sl], np.float32),
            command=np.asarray(rows["command"][sl], np.int64),
            path=np.stack(rows["path"][sl]), speed_wps=np.stack(rows["speed_wps"][sl]),
            route_id=np.asarray(rows["route_id"][sl]), town=np.asarray(rows["town"][sl]),
        )
        shards.append({"file": name, "n": len(rows["speed"][sl]), "sha256": sha256_file(out / name),
                       "routes": sorted(set(rows["route_id"][sl]))})
    manifest = {"version": 1, "bev_channels": ["drivable", "lane_lines", "vehicles", "pedestrians",
                                               "tl_red", "tl_yellow", "tl_green", "ego"],
                "bev_shape": list(BEV_SHAPE), "shards": shards, "done_routes": routes_done,
                "suite": "synthetic"}
    (out / "manifest.json").write_text(json.dumps(manifest, indent=1))
    return out
