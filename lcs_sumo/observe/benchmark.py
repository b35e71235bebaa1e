"""BEV cost per frame with N vehicles in view: ``python -m lcs_sumo.observe.benchmark``.

Places the ego on a car lane of the network and scatters vehicles, persons (both moving, so
the motion channel has lines to draw) and stop lines (seeded) around it inside the raster,
moving the ego a little each frame. Each frame is rendered with every preset asked for, in
turn, so a comparison between presets sees the same frames and the same machine load.
"""

from __future__ import annotations

import math
import sys
import time
from pathlib import Path

import numpy as np

from lcs_sumo.core.errors import NetworkError
from lcs_sumo.observe.bev import DEFAULT_PRESET, BevRenderer, BevSpec
from lcs_sumo.core.snapshot import Actors, EgoState, Snapshot, StopLine


def _lane_pose(net_path: str) -> tuple[float, float, float]:
    """Middle of the longest passenger-car lane: (x [m], y [m], yaw [rad])."""
    import sumolib

    net = sumolib.net.readNet(net_path)
    lanes = [l for e in net.getEdges() for l in e.getLanes() if l.allows("passenger")]
    if not lanes:
        raise NetworkError(f"expected a car lane in '{net_path}', got none")
    lane = max(lanes, key=lambda l: (l.getLength(), l.getID()))
    shape = np.asarray(lane.getShape(), dtype=np.float64)
    i = max(0, len(shape) // 2 - 1)
    d = shape[i + 1] - shape[i]
    mid = (shape[i] + shape[i + 1]) / 2
    return float(mid[0]), float(mid[1]), math.atan2(d[1], d[0])


def _actors(rng: np.random.Generator, n: int, ego: EgoState, length_m: float,
            width_m: float, max_speed_mps: float) -> Actors:
    fwd = rng.uniform(-5.0, 40.0, n)
    left = rng.uniform(-22.0, 22.0, n)
    c, s = math.cos(ego.yaw_rad), math.sin(ego.yaw_rad)
    xy = np.stack([ego.x_m + c * fwd - s * left, ego.y_m + s * fwd + c * left], axis=1)
    return Actors(tuple(f"v{i}" for i in range(n)), xy, rng.uniform(-math.pi, math.pi, n),
                  np.full(n, length_m), np.full(n, width_m), rng.uniform(0.0, max_speed_mps, n))


def bench_bev(net_path: str | Path, n_vehicles: int = 100, frames: int = 500,
              n_persons: int = 20, n_stop_lines: int = 8, seed: int = 0,
              preset: str = DEFAULT_PRESET) -> dict:
    """Time ``BevRenderer.render`` for one preset [ms/frame]; see :func:`bench_presets`."""
    return bench_presets(net_path, (preset,), n_vehicles, frames, n_persons, n_stop_lines,
                         seed)[preset]


def bench_presets(net_path: str | Path, presets: tuple[str, ...] = ("v1", DEFAULT_PRESET),
                  n_vehicles: int = 100, frames: int = 500, n_persons: int = 20,
                  n_stop_lines: int = 8, seed: int = 0) -> dict[str, dict]:
    """Time ``BevRenderer.render`` [ms/frame] per preset on the same frames, interleaved;
    the static map is built before timing. A route preset gets the ego's lane line as route."""
    net_path = str(net_path)
    specs = {name: BevSpec.preset(name) for name in presets}  # unknown names fail first
    rng = np.random.default_rng(seed)
    t0 = time.perf_counter()
    renderers = {name: BevRenderer(net_path, spec) for name, spec in specs.items()}
    static_s = time.perf_counter() - t0
    x, y, yaw = _lane_pose(net_path)
    c, s = math.cos(yaw), math.sin(yaw)
    for r in renderers.values():
        r.set_route(np.array([[x - 50 * c, y - 50 * s], [x + 100 * c, y + 100 * s]]))
    ego0 = EgoState(x, y, yaw, 8.0)
    vehicles = _actors(rng, n_vehicles, ego0, 4.6, 1.9, 15.0)
    persons = _actors(rng, n_persons, ego0, 0.5, 0.5, 2.0)
    states = "rGyu"
    across = lambda k: (x + 30 * c + 3.2 * k * s, y + 30 * s - 3.2 * k * c)  # noqa: E731
    stops = tuple(StopLine(f"l{i}", "", "", states[i % 4], np.array([across(i - 1), across(i)]))
                  for i in range(n_stop_lines))
    times = {name: np.empty(frames) for name in renderers}
    last = {}
    for k in range(frames):
        ego = EgoState(x + 0.05 * k * c, y + 0.05 * k * s, yaw + 0.002 * k, 8.0)
        snap = Snapshot(0.05 * k, k, ego, 4.6, 1.9, "", 0.0, vehicles, persons, stops)
        for name, renderer in renderers.items():
            t = time.perf_counter()
            last[name] = renderer.render(snap)
            times[name][k] = time.perf_counter() - t
    out = {}
    for name, renderer in renderers.items():
        ms = times[name] * 1e3
        out[name] = {
            "net": net_path, "preset": name, "channels": list(renderer.spec.channels),
            "n_vehicles": n_vehicles, "frames": frames,
            "ms_per_frame_mean": float(ms.mean()), "ms_per_frame_p50": float(np.median(ms)),
            "ms_per_frame_p95": float(np.percentile(ms, 95)), "static_map_s": static_s,
            "map_px": list(renderer.static.image.shape[:2]),
            "vehicle_px_last_frame": int(np.count_nonzero(
                last[name][renderer.spec.index("vehicles")]))}
    return out


if __name__ == "__main__":
    from lcs_sumo.cli import run_tool

    sys.exit(run_tool("lcs_sumo.observe.benchmark"))
