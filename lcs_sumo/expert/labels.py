"""Label geometry: the expert's path and speed waypoints from a route centreline.

Pure numpy, no simulator. The path leaves the ego's rear axle and blends into the planned
lane-level centreline over the first few metres, so an ego that is off the line (perturbed
during collection) gets labels that lead back to it.
"""

from __future__ import annotations

import math

import numpy as np

from lcs_sumo.core.driving import N_PATH, N_SPEED, PATH_SPACING_M

#: Default distance [m] over which the path blends from the ego position into the centreline.
BLEND_M = 7.0


def sample_line(poly_m: np.ndarray, s_m: np.ndarray, query_s_m: np.ndarray) -> np.ndarray:
    """Points (K, 2) [m] of the polyline at arc lengths ``query_s_m``; past either end the
    line is extended straight along its first/last segment (keeps 1 m spacing at route end)."""
    q = np.asarray(query_s_m, dtype=np.float64)
    x = np.interp(q, s_m, poly_m[:, 0])
    y = np.interp(q, s_m, poly_m[:, 1])
    out = np.stack([x, y], axis=1)
    if len(s_m) >= 2:
        hi = q > s_m[-1]
        if np.any(hi):
            d = poly_m[-1] - poly_m[-2]
            d = d / max(float(np.hypot(*d)), 1e-9)
            out[hi] = poly_m[-1] + (q[hi] - s_m[-1])[:, None] * d
        lo = q < s_m[0]
        if np.any(lo):
            d = poly_m[1] - poly_m[0]
            d = d / max(float(np.hypot(*d)), 1e-9)
            out[lo] = poly_m[0] + (q[lo] - s_m[0])[:, None] * d
    return out


def blended_path(poly_m: np.ndarray, s_m: np.ndarray, ego_xy_m: np.ndarray, ego_s_m: float,
                 length_m: float, blend_m: float = BLEND_M, step_m: float = 0.5) -> np.ndarray:
    """World-frame path (K, 2) [m] from the ego position, resampled every ``step_m`` [m] of
    arc length and starting at the ego (index 0). The lateral offset between the ego and the
    centreline point at ``ego_s_m`` fades out with a raised cosine over ``blend_m`` [m]."""
    d = np.arange(0.0, length_m + blend_m + 2.0 * step_m, step_m)
    centre = sample_line(poly_m, s_m, ego_s_m + d)
    offset = np.asarray(ego_xy_m, dtype=np.float64) - centre[0]
    w = np.where(d < blend_m, 0.5 * (1.0 + np.cos(np.pi * d / blend_m)), 0.0)
    raw = centre + w[:, None] * offset
    return resample_arc(raw, step_m, length_m)


def resample_arc(pts_m: np.ndarray, step_m: float, length_m: float) -> np.ndarray:
    """Resample a polyline (K, 2) at arc lengths 0, step, ... length [m] (extrapolated)."""
    seg = np.hypot(*np.diff(pts_m, axis=0).T)
    s = np.concatenate([[0.0], np.cumsum(seg)])
    keep = np.concatenate([[True], seg > 1e-9])
    return sample_line(pts_m[keep], s[keep], np.arange(0.0, length_m + 1e-9, step_m))


def to_ego_frame(pts_m: np.ndarray, x_m: float, y_m: float, yaw_rad: float) -> np.ndarray:
    """World points (K, 2) [m] -> ego frame (x forward, y left) [m]."""
    c, s = math.cos(yaw_rad), math.sin(yaw_rad)
    dx = pts_m[:, 0] - x_m
    dy = pts_m[:, 1] - y_m
    return np.stack([c * dx + s * dy, -s * dx + c * dy], axis=1)


def path_waypoints(path_ego_m: np.ndarray, step_m: float) -> np.ndarray:
    """The 20 path waypoints (1 m, 2 m, ... 20 m of arc ahead) from a path sampled every
    ``step_m`` [m] that starts at the ego."""
    stride = int(round(PATH_SPACING_M / step_m))
    idx = stride * np.arange(1, N_PATH + 1)
    return path_ego_m[idx].astype(np.float32)


def speed_waypoints(path_ego_m: np.ndarray, step_m: float, dist_m: np.ndarray) -> np.ndarray:
    """The 10 speed waypoints: positions (10, 2) [m] on the path after travelling ``dist_m``
    [m] (one per 0.25 s), extrapolated straight past the path's end."""
    s = np.arange(len(path_ego_m)) * step_m
    dist = np.asarray(dist_m, dtype=np.float64)[:N_SPEED]
    return sample_line(path_ego_m, s, dist).astype(np.float32)
