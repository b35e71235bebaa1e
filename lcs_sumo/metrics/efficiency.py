"""Efficiency (Bench2Drive): ego speed relative to the background traffic, per route.

Twenty checkpoints at route length x k/20 (k = 1..20) along the trace's ``route_s``. When
the ego passes one, the window since the last checkpoint gives mean ego speed / mean
background speed x 100, both averaged over the window's frames that have a background sample
(Bench2Drive's MinimumSpeedRouteTest records the ego's speed only on such frames), or 100
when no frame has one or the background stood still; values over 1000 are dropped. Route
value = mean of the checkpoint values (nan when none reached). The trace's ``bg_mean_speed``
counts background traffic only (scenario actors are not background).
"""

from __future__ import annotations

import numpy as np

from lcs_sumo.core.errors import MetricInputError

N_CHECKPOINTS = 20
MAX_VALUE = 1000.0


def checkpoint_values(trace: dict[str, np.ndarray], route_length_m: float,
                      n_checkpoints: int = N_CHECKPOINTS) -> list[float]:
    """Efficiency [%] at each checkpoint reached (values over 1000 already dropped)."""
    for name in ("speed", "route_s", "bg_mean_speed"):
        if name not in trace:
            raise MetricInputError(f"expected trace column {name!r}, got columns {sorted(trace)}")
    if not route_length_m > 0:
        raise MetricInputError(f"expected a positive route length [m], got {route_length_m!r}")
    ego = np.asarray(trace["speed"], dtype=float)
    s = np.asarray(trace["route_s"], dtype=float)
    bg = np.asarray(trace["bg_mean_speed"], dtype=float)
    if not (ego.shape == s.shape == bg.shape):
        raise MetricInputError(f"expected equal trace lengths, got {ego.shape}, {s.shape}, {bg.shape}")
    checkpoints = route_length_m * np.arange(1, n_checkpoints + 1) / n_checkpoints
    values: list[float] = []
    k, start = 0, 0
    for i in range(s.size):
        if k >= n_checkpoints or not s[i] >= checkpoints[k] - 1e-9:
            continue
        window = slice(start, i + 1)
        ego_w, bg_w = ego[window], bg[window]
        sampled = np.isfinite(bg_w) & np.isfinite(ego_w)
        bg_mean = float(bg_w[sampled].mean()) if sampled.any() else 0.0
        if bg_mean > 0:
            value = float(ego_w[sampled].mean()) / bg_mean * 100.0
        else:
            value = 100.0
        if np.isfinite(value) and value <= MAX_VALUE:
            values.append(value)
        start = i + 1
        while k < n_checkpoints and s[i] >= checkpoints[k] - 1e-9:  # a jump passes several
            k += 1
    return values


def route_efficiency(trace: dict[str, np.ndarray], route_length_m: float) -> float:
    """Mean of the checkpoint values [%]; nan when the trace reached no checkpoint."""
    if not trace or np.asarray(trace.get("speed", [])).size == 0:
        return float("nan")
    values = checkpoint_values(trace, route_length_m)
    return float(np.mean(values)) if values else float("nan")
