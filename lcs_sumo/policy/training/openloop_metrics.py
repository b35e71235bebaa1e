"""Open-loop metrics on held-out expert samples (docs/METRICS.md, paper Table II).

Definitions (all in the ego frame [m]):
- ``l2_1s``, ``l2_2s``, ``l2_2.5s``: L2 distance between predicted and expert speed
  waypoints at t = 1.0, 2.0 and 2.5 s (indices 3, 7, 9 of the 0.25 s grid). Our horizon is
  2.5 s, so the paper's "3 s" column is reported as 2.5 s; ``l2_avg`` = mean of the three.
- ``speed_ade``: mean L2 over all 10 speed waypoints; ``path_ade``/``path_fde``: mean / last
  (20 m) L2 over the 20 path waypoints.
- ``collision_rate``: share of samples whose predicted trajectory (an ego box at each speed
  waypoint, heading from consecutive points) covers the centre of a pixel of the BEV
  ``vehicles`` channel. The raster is the current frame, so other vehicles are static here;
  the same check on the expert trajectory (``expert_collision_rate``) gives the floor.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import torch

from lcs_sumo.core.vehicle import EGO_VEHICLE

T_INDEX = {"l2_1s": 3, "l2_2s": 7, "l2_2.5s": 9}
V1_VEHICLE_CHANNEL = 2  # data sets that name no channels hold the v1 raster
M_PER_PX = 0.5
EGO_ROW, EGO_COL = 84, 48
EGO_LENGTH_M, EGO_WIDTH_M = EGO_VEHICLE.length_m, EGO_VEHICLE.width_m
EGO_REAR_OVERHANG_M = EGO_VEHICLE.rear_overhang_m


def boxes_hit_pixels(traj_m: np.ndarray, vehicle_mask: np.ndarray) -> bool:
    """True if an ego box at any trajectory point (K, 2) covers a vehicle pixel centre."""
    rows, cols = np.nonzero(vehicle_mask)
    if rows.size == 0:
        return False
    px = np.stack([(EGO_ROW - rows) * M_PER_PX, (EGO_COL - cols) * M_PER_PX], axis=1)  # fwd, left
    pts = np.concatenate([np.zeros((1, 2)), np.asarray(traj_m, np.float64)])
    d = np.diff(pts, axis=0)
    yaw = np.arctan2(d[:, 1], d[:, 0])
    still = np.hypot(d[:, 0], d[:, 1]) < 1e-3  # standing: keep the previous heading
    for k in np.flatnonzero(still):
        yaw[k] = yaw[k - 1] if k > 0 else 0.0
    c, s = np.cos(yaw), np.sin(yaw)
    centre = pts[1:] + (EGO_LENGTH_M / 2 - EGO_REAR_OVERHANG_M) * np.stack([c, s], axis=1)
    rel = px[None, :, :] - centre[:, None, :]  # [K, P, 2]
    u = rel[..., 0] * c[:, None] + rel[..., 1] * s[:, None]
    v = -rel[..., 0] * s[:, None] + rel[..., 1] * c[:, None]
    return bool(np.any((np.abs(u) <= EGO_LENGTH_M / 2) & (np.abs(v) <= EGO_WIDTH_M / 2)))


def predict_all(model: Any, variant: Any, table: Any, data: Any, idx: np.ndarray,
                batch_size: int = 256) -> tuple[np.ndarray, np.ndarray]:
    """Predicted (path [N, 20, 2], speed waypoints [N, 10, 2]) for data rows ``idx``."""
    from lcs_sumo.policy.navigation import Navigation
    from lcs_sumo.policy.models.shipped import as_policy

    paths, speeds = [], []
    policy = as_policy(model)
    with torch.inference_mode():
        for start in range(0, len(idx), batch_size):
            b = data.batch(idx[start:start + batch_size])
            nav = Navigation(b["command"], b["distance"])
            p, s = variant.predict(policy, b["bev"], b["speed"], nav, table)
            paths.append(p.numpy())
            speeds.append(s.numpy())
    return np.concatenate(paths), np.concatenate(speeds)


def vehicle_channel(data: Any) -> int:
    """Index of the ``vehicles`` channel in ``data``'s raster (found by name: the channel
    order differs between observations, e.g. v1 and nav)."""
    names = tuple(data.bev_channels)
    if not names:
        return V1_VEHICLE_CHANNEL
    if "vehicles" not in names:
        raise ValueError(f"expected a raster with a 'vehicles' channel, got {list(names)}")
    return names.index("vehicles")


def openloop_metrics(pred_path: np.ndarray, pred_speed: np.ndarray, data: Any,
                     idx: np.ndarray, batch_size: int = 512) -> dict[str, float]:
    """The metrics of the module docstring for predictions on rows ``idx``."""
    gt_path, gt_speed = data.path[idx], data.speed_wps[idx]
    err_s = np.linalg.norm(pred_speed - gt_speed, axis=-1)  # [N, 10]
    err_p = np.linalg.norm(pred_path - gt_path, axis=-1)  # [N, 20]
    out = {k: float(err_s[:, i].mean()) for k, i in T_INDEX.items()}
    out["l2_avg"] = float(np.mean([out[k] for k in T_INDEX]))
    out["speed_ade"] = float(err_s.mean())
    out["path_ade"] = float(err_p.mean())
    out["path_fde"] = float(err_p[:, -1].mean())
    hits = hits_expert = 0
    channel = vehicle_channel(data)
    for start in range(0, len(idx), batch_size):
        chunk = idx[start:start + batch_size]
        veh = data.bev(chunk)[:, channel]
        for j in range(len(chunk)):
            hits += boxes_hit_pixels(pred_speed[start + j], veh[j])
            hits_expert += boxes_hit_pixels(gt_speed[start + j], veh[j])
    out["collision_rate"] = hits / max(1, len(idx))
    out["expert_collision_rate"] = hits_expert / max(1, len(idx))
    out["n_samples"] = int(len(idx))
    return out
