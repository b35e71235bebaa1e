"""Intelligent Driver Model (Treiber et al. 2000) and a short look-ahead rollout.

The expert's speed labels come from integrating IDM over the 2.5 s speed-waypoint horizon
against the obstacles it sees (a leader moving at constant speed, a stop line, a person),
with the desired speed read from a per-plan speed profile along the path.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class IdmParams:
    """IDM parameters: a_max_mps2 [m/s^2] comfortable acceleration, b_mps2 [m/s^2] comfortable
    deceleration, headway_s [s] desired time gap, delta the free-road exponent, max_brake_mps2
    [m/s^2] hard limit of the rollout's deceleration."""

    a_max_mps2: float = 1.5
    b_mps2: float = 2.5
    headway_s: float = 1.2
    delta: float = 4.0
    max_brake_mps2: float = 6.0


@dataclass(frozen=True)
class Obstacle:
    """Something ahead on the path: gap_m [m] from the ego's front bumper to its rear along
    the path, speed_mps [m/s] along the path (0 for stop lines), s0_m [m] standstill gap."""

    gap_m: float
    speed_mps: float = 0.0
    s0_m: float = 2.0
    kind: str = "vehicle"


def idm_accel(v_mps: float, v_des_mps: float, obstacles: Sequence[tuple[float, float, float]],
              p: IdmParams) -> float:
    """IDM acceleration [m/s^2] for ego speed v and desired speed v_des, obstacles as
    (gap [m], speed [m/s], s0 [m]) tuples; the most restrictive obstacle wins."""
    v_des = max(v_des_mps, 0.1)
    free = 1.0 - (max(v_mps, 0.0) / v_des) ** p.delta
    inter = 0.0
    root_ab = 2.0 * math.sqrt(p.a_max_mps2 * p.b_mps2)
    for gap, v_lead, s0 in obstacles:
        s_star = s0 + max(0.0, v_mps * p.headway_s + v_mps * (v_mps - v_lead) / root_ab)
        g = max(gap, 0.05)
        inter = max(inter, (s_star / g) ** 2)
    a = p.a_max_mps2 * (free - inter)
    return max(a, -p.max_brake_mps2)


def rollout(v0_mps: float, v_des_at: np.ndarray, obstacles: Sequence[Obstacle], p: IdmParams,
            horizon_s: float = 2.5, sample_dt_s: float = 0.25, dt_s: float = 0.125) -> np.ndarray:
    """Distances [m] travelled at sample_dt, 2*sample_dt, ... horizon_s under IDM.

    v_des_at: desired speed [m/s] per metre of path ahead (index = distance [m] ahead of the
    ego, clipped at the end). Obstacles keep their speed; the ego never reverses.
    """
    n_sub = int(round(sample_dt_s / dt_s))
    n_samples = int(round(horizon_s / sample_dt_s))
    last = len(v_des_at) - 1
    obs = [(o.gap_m, o.speed_mps, o.s0_m) for o in obstacles]
    s, v, t = 0.0, max(v0_mps, 0.0), 0.0
    out = np.empty(n_samples, dtype=np.float64)
    for k in range(n_samples):
        for _ in range(n_sub):
            v_des = float(v_des_at[min(int(s), last)])
            cur = [(g + vl * t - s, vl, s0) for g, vl, s0 in obs]
            a = idm_accel(v, v_des, cur, p)
            v_new = max(v + a * dt_s, 0.0)
            s += 0.5 * (v + v_new) * dt_s
            v = v_new
            t += dt_s
        out[k] = s
    return out
