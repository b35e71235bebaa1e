"""What the expert must react to on its path: leaders, persons, signals, crossing traffic.

Everything is expressed as an :class:`~lcs_sumo.expert.idm.Obstacle` whose gap is measured
from the ego's front bumper along the ego's intended path (arc length from the rear axle
minus the front offset). Pure numpy over the snapshot's actor arrays.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from lcs_sumo.expert.idm import Obstacle

_RED = "rRu"
_YELLOW = "yY"


@dataclass(frozen=True)
class HazardParams:
    """Margins: veh_margin_m [m] added to the ego half-width for the vehicle corridor,
    ped_margin_m [m] for persons, ped_horizon_s [s] how far persons are extrapolated,
    yield_gap_s [s] time gap a crossing vehicle must leave, yield_horizon_s [s] how far
    crossing vehicles are extrapolated, conflict_m [m] distance that counts as a conflict,
    yellow_decel_mps2 [m/s^2] deceleration that still stops for yellow; a person within
    caution_lat_m [m] of the corridor edge facing or walking across the path slows the ego
    to caution_speed_mps [m/s] there."""

    veh_margin_m: float = 0.35
    ped_margin_m: float = 1.0
    ped_horizon_s: float = 2.5
    yield_gap_s: float = 1.5
    yield_horizon_s: float = 6.0
    conflict_m: float = 2.2
    yellow_decel_mps2: float = 3.5
    stop_gap_m: float = 1.5
    caution_lat_m: float = 3.0
    caution_speed_mps: float = 4.0


def box_samples(xy_m: np.ndarray, yaw_rad: np.ndarray, length_m: np.ndarray,
                width_m: np.ndarray, n_len: int = 9) -> np.ndarray:
    """Points (K, 3 * n_len, 2) [m] spread over each box (3 rows across, n_len along)."""
    fl = np.linspace(-0.5, 0.5, n_len)
    fw = np.array([-0.5, 0.0, 0.5])
    a = (fl[None, :, None] * length_m[:, None, None]).repeat(3, axis=2)  # (K, n_len, 3)
    b = (fw[None, None, :] * width_m[:, None, None]).repeat(n_len, axis=1)
    c, s = np.cos(yaw_rad)[:, None, None], np.sin(yaw_rad)[:, None, None]
    x = xy_m[:, 0, None, None] + c * a - s * b
    y = xy_m[:, 1, None, None] + s * a + c * b
    return np.stack([x, y], axis=-1).reshape(len(xy_m), 3 * n_len, 2)


def corridor_hits(path_m: np.ndarray, pts_m: np.ndarray, half_width_m: float) -> np.ndarray:
    """For points (K, P, 2): the first path index (K,) whose disc of radius half_width_m
    contains one of an actor's points, or -1. path_m: (M, 2) world-frame path."""
    k, p = pts_m.shape[:2]
    if k == 0:
        return np.zeros(0, dtype=np.int64)
    d2 = ((pts_m.reshape(-1, 1, 2) - path_m[None, :, :]) ** 2).sum(-1)  # (K*P, M)
    inside = (d2 < half_width_m ** 2).reshape(k, p, -1).any(axis=1)  # (K, M)
    first = np.where(inside.any(axis=1), inside.argmax(axis=1), -1)
    return first


def vehicle_obstacles(path_m: np.ndarray, step_m: float, path_heading: np.ndarray,
                      front_m: float, ego_half_w_m: float, xy, yaw, length, width, speed,
                      p: HazardParams) -> list[Obstacle]:
    """Vehicles whose boxes overlap the corridor of the path ahead of the ego's front."""
    if len(xy) == 0:
        return []
    reach = ego_half_w_m + p.veh_margin_m + 0.5 * np.maximum(length, width) + 0.5
    # cheap prefilter on centres against a sparse path
    sparse = path_m[:: max(1, int(2.0 / step_m))]
    dc = np.sqrt(((xy[:, None, :] - sparse[None]) ** 2).sum(-1)).min(axis=1)
    near = np.nonzero(dc < reach + 1.0)[0]
    if len(near) == 0:
        return []
    pts = box_samples(xy[near], yaw[near], length[near], width[near])
    first = corridor_hits(path_m, pts, ego_half_w_m + p.veh_margin_m)
    out = []
    for j, idx in zip(near, first):
        if idx < 0:
            continue
        gap = idx * step_m - front_m
        if gap < -0.5 * front_m:  # beside or behind the ego: not a leader
            continue
        v_along = float(speed[j]) * math.cos(float(yaw[j]) - float(path_heading[idx]))
        out.append(Obstacle(max(gap, 0.0), max(v_along, 0.0), 2.5, "vehicle"))
    return out


def person_obstacles(path_m: np.ndarray, step_m: float, front_m: float, ego_half_w_m: float,
                     xy, yaw, speed, p: HazardParams) -> list[Obstacle]:
    """Persons in the corridor now or within ped_horizon_s on their current heading."""
    if len(xy) == 0:
        return []
    t = np.linspace(0.0, p.ped_horizon_s, 6)
    vx, vy = speed * np.cos(yaw), speed * np.sin(yaw)
    pts = np.stack([xy[:, 0, None] + vx[:, None] * t, xy[:, 1, None] + vy[:, None] * t], -1)
    first = corridor_hits(path_m, pts, ego_half_w_m + p.ped_margin_m)
    out = []
    for idx in first:
        if idx < 0:
            continue
        gap = idx * step_m - front_m
        if gap < -0.3 * front_m:
            continue
        out.append(Obstacle(max(gap, 0.0), 0.0, 3.0, "person"))
    return out


def signal_obstacle(state: str, gap_to_line_m: float, speed_mps: float,
                    p: HazardParams) -> Obstacle | None:
    """A stop at the line for red, and for yellow when it can still be done comfortably."""
    if gap_to_line_m < -0.2:
        return None
    if state and state in _RED:
        return Obstacle(max(gap_to_line_m, 0.0), 0.0, p.stop_gap_m, "red")
    if state and state in _YELLOW:
        need = speed_mps ** 2 / (2.0 * p.yellow_decel_mps2)
        if gap_to_line_m > need + 1.0:
            return Obstacle(gap_to_line_m, 0.0, p.stop_gap_m, "yellow")
    return None


def time_to_cover_s(dist_m: float, v_mps: float, a_mps2: float = 1.2,
                    v_max_mps: float = 9.0) -> float:
    """Time [s] to cover dist [m] from speed v accelerating at a up to v_max."""
    if dist_m <= 0:
        return 0.0
    v = max(v_mps, 0.0)
    if v >= v_max_mps:
        return dist_m / v
    d_acc = (v_max_mps ** 2 - v ** 2) / (2 * a_mps2)
    if dist_m <= d_acc:
        return (-v + math.sqrt(v * v + 2 * a_mps2 * dist_m)) / a_mps2
    return (v_max_mps - v) / a_mps2 + (dist_m - d_acc) / v_max_mps


def must_yield(conflict_m: np.ndarray, conflict_s_m: np.ndarray, front_s_m: float,
               ego_speed_mps: float, ego_len_m: float, xy, yaw, speed,
               p: HazardParams, min_speed_mps: float = 0.5) -> bool:
    """Time-gap rule at a junction: does a moving vehicle reach our conflict zone before we
    have cleared it (plus yield_gap_s)? conflict_m: (C, 2) our path points inside the
    junction, conflict_s_m: (C,) their arc length [m] from the rear axle."""
    if len(xy) == 0 or len(conflict_m) == 0:
        return False
    mov = np.nonzero(speed > min_speed_mps)[0]
    if len(mov) == 0:
        return False
    n = 40
    for j in mov:
        v = float(speed[j])
        reach = min(v * p.yield_horizon_s, 60.0)
        d = np.linspace(0.0, reach, n)
        pred = xy[j][None, :] + d[:, None] * np.array([math.cos(yaw[j]), math.sin(yaw[j])])
        d2 = ((pred[:, None, :] - conflict_m[None]) ** 2).sum(-1)  # (n, C)
        hit = d2 < p.conflict_m ** 2
        if not hit.any():
            continue
        k = int(np.argmax(hit.any(axis=1)))
        t_other = d[k] / v
        c_idx = np.nonzero(hit[k])[0]
        s_far = float(conflict_s_m[c_idx].max())
        t_clear = time_to_cover_s(s_far - front_s_m + ego_len_m + 1.0, ego_speed_mps)
        if t_other < t_clear + p.yield_gap_s:
            return True
    return False


def crossing_caution(path_m: np.ndarray, step_m: float, path_heading: np.ndarray,
                     ego_half_w_m: float, xy, facing_yaw, move_yaw, speed,
                     p: HazardParams) -> float | None:
    """Arc length [m] from the rear axle of the nearest person close to the path who faces
    across it (or walks toward it), else None."""
    if len(xy) == 0:
        return None
    d2 = ((xy[:, None, :] - path_m[None]) ** 2).sum(-1)
    idx = d2.argmin(axis=1)
    near = np.sqrt(d2[np.arange(len(xy)), idx]) < ego_half_w_m + p.caution_lat_m
    best = None
    for k in np.nonzero(near)[0]:
        i = int(idx[k])
        if i == 0:  # closest to the ego itself: beside or behind
            continue
        across = abs(math.cos(float(facing_yaw[k]) - float(path_heading[i]))) < 0.6
        to_path = path_m[i] - xy[k]
        walking_in = speed[k] > 0.3 and (math.cos(float(move_yaw[k])) * to_path[0]
                                         + math.sin(float(move_yaw[k])) * to_path[1]) > 0
        if across or walking_in:
            s = i * step_m
            best = s if best is None else min(best, s)
    return best
