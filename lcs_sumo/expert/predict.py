"""Short-horizon conflict check: the ego's planned motion against other vehicles' predicted
motion (constant speed and yaw rate), as PDM-Lite brakes for predicted collisions.

Catches what the path corridor misses: a vehicle beside the ego that converges on it in a
double turn lane, or one that cuts in from the side.
"""

from __future__ import annotations

import math

import numpy as np


def boxes(cx: np.ndarray, cy: np.ndarray, yaw: np.ndarray, length: np.ndarray,
          width: np.ndarray) -> np.ndarray:
    """Corners (..., 4, 2) [m] of boxes given by broadcastable centre, yaw, size arrays."""
    c, s = np.cos(yaw), np.sin(yaw)
    hl, hw = 0.5 * length, 0.5 * width
    out = []
    for a, b in ((1, 1), (1, -1), (-1, -1), (-1, 1)):
        out.append(np.stack([cx + a * hl * c - b * hw * s, cy + a * hl * s + b * hw * c], -1))
    return np.stack(out, axis=-2)


def overlap(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Separating-axis test of rectangles a, b (..., 4, 2) (broadcast) -> bool (...)."""
    a, b = np.broadcast_arrays(a, b)
    hit = np.ones(a.shape[:-2], dtype=bool)
    for poly in (a, b):
        for e in range(2):
            edge = poly[..., e + 1, :] - poly[..., e, :]
            ax = np.stack([-edge[..., 1], edge[..., 0]], -1)[..., None, :]
            pa, pb = (a * ax).sum(-1), (b * ax).sum(-1)
            hit &= ~((pa.max(-1) < pb.min(-1)) | (pb.max(-1) < pa.min(-1)))
    return hit


def first_conflict_s(ego_xy: np.ndarray, ego_yaw: np.ndarray, t_s: np.ndarray,
                     ego_len_m: float, ego_w_m: float, xy: np.ndarray, yaw: np.ndarray,
                     yaw_rate: np.ndarray, length: np.ndarray, width: np.ndarray,
                     speed: np.ndarray, margin_m: float = 0.3) -> int:
    """Index into t_s of the first predicted overlap (-1 if none).

    ego_xy (T, 2), ego_yaw (T,): the ego's box centre and heading at times t_s (T,) [s];
    others: current box centre (K, 2), yaw, yaw rate [rad/s], size, speed [m/s].
    """
    if len(xy) == 0:
        return -1
    t = t_s[None, :]
    w = np.clip(yaw_rate, -1.0, 1.0)[:, None]
    hyaw = yaw[:, None] + 0.5 * w * t  # mean heading over [0, t]
    ox = xy[:, 0, None] + speed[:, None] * t * np.cos(hyaw)
    oy = xy[:, 1, None] + speed[:, None] * t * np.sin(hyaw)
    ob = boxes(ox, oy, yaw[:, None] + w * t, length[:, None], width[:, None])  # (K, T, 4, 2)
    eb = boxes(ego_xy[:, 0], ego_xy[:, 1], ego_yaw, np.float64(ego_len_m + 2 * margin_m),
               np.float64(ego_w_m + 2 * margin_m))  # (T, 4, 2)
    hit = overlap(eb[None], ob).any(axis=0)  # (T,)
    return int(np.argmax(hit)) if hit.any() else -1


def yaw_rates(ids, yaw: np.ndarray, t_s: float, prev: dict) -> tuple[np.ndarray, dict]:
    """Yaw rates [rad/s] from the previous call's headings (0 for new ids)."""
    out = np.zeros(len(ids))
    for k, vid in enumerate(ids):
        old = prev.get(vid)
        if old is not None and 0.0 < t_s - old[1] <= 0.5:
            d = (yaw[k] - old[0] + math.pi) % (2 * math.pi) - math.pi
            out[k] = d / (t_s - old[1])
    return out, {vid: (float(yaw[k]), t_s) for k, vid in enumerate(ids)}
