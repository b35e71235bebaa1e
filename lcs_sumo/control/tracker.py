"""Waypoint tracker: ego-frame path and speed waypoints -> (front-wheel angle, acceleration).

SimLingo's controller (docs/DESIGN.md, Controller), free of the simulator, so it is tested alone.
The PIDs work per call, as SimLingo's do: the integral is the mean of a window of past errors
(initialised with zeros) and the derivative the difference of the last two, so the gains
assume one call per 0.05 s simulation step (20 Hz), SimLingo's rate.
"""

from __future__ import annotations

import bisect
import math
from collections import deque
from dataclasses import dataclass

import numpy as np

from lcs_sumo.control.base import AbstractTracker
from lcs_sumo.core.errors import ConfigValueError, ControlInputError, require_positive
from lcs_sumo.core.geometry import wrap_angle_rad


class WindowPID:
    """PID over a window of the last ``window`` errors (SimLingo/TransFuser style).

    ``zero_filled``: the window starts full of zeros (SimLingo's speed PID) instead of empty
    (its lateral PID, where the first derivative is 0).
    """

    def __init__(self, kp: float, ki: float, kd: float, window: int, zero_filled: bool):
        if window < 2:
            raise ControlInputError(f"expected a PID window >= 2, got {window}")
        self.kp, self.ki, self.kd, self.window = kp, ki, kd, window
        self.zero_filled = zero_filled
        self.reset()

    def reset(self) -> None:
        self._errors: deque[float] = deque([0.0] * self.window if self.zero_filled else [],
                                           maxlen=self.window)

    def step(self, error: float) -> float:
        self._errors.append(float(error))
        integral = sum(self._errors) / len(self._errors)
        derivative = self._errors[-1] - self._errors[-2] if len(self._errors) > 1 else 0.0
        return self.kp * error + self.ki * integral + self.kd * derivative


@dataclass(frozen=True)
class TrackerConfig:
    """Gains and limits of :class:`PIDTracker` (SimLingo's defaults).

    Lateral: the error is the heading angle to the aim point [rad] times ``lat_error_scale``
    (SimLingo's 180 / pi / 90, i.e. 90 deg -> 1, which its gains were tuned on); the PID output is
    SimLingo's normalised steer, clipped to [-1, 1] and mapped to a front-wheel angle by
    ``max_steer_rad`` [rad] (CARLA maps steer = 1 to the vehicle's maximum wheel angle; ours is
    the bicycle's). Aim index on the path resampled every ``resample_m`` [m] (origin
    prepended): clip(aim_gain * v[km/h] + aim_offset, aim_min, aim_max).

    Longitudinal: target speed = |speed_wp[0] - speed_wp[2]| / (2 * speed_wp_dt_s) [m/s]
    (the mean speed between 0.25 s and 0.75 s ahead). Error = clip(target - v, 0, clip_delta)
    [m/s]; throttle = clip(PID, 0, clip_throttle); acceleration = throttle *
    ``accel_per_throttle`` - ``coast_decel`` [m/s^2]; brake (``brake_decel`` [m/s^2]) when
    target < ``brake_speed`` [m/s] or v / target > ``brake_ratio``.
    """

    lat_kp: float = 3.118
    lat_ki: float = 0.641
    lat_kd: float = 1.378
    lat_window: int = 6
    lat_error_scale: float = 2.0 / math.pi  # per rad: SimLingo's 180 / pi / 90
    resample_m: float = 0.1
    aim_gain: float = 0.9755  # index per km/h
    aim_offset: float = 1.915
    aim_min: int = 24  # 2.4 m at 0.1 m spacing
    aim_max: int = 105  # 10.5 m
    max_steer_rad: float = 0.6  # steer = 1 -> 0.6 rad (34 deg) front-wheel angle
    lon_kp: float = 1.75
    lon_ki: float = 1.0
    lon_kd: float = 2.0
    lon_window: int = 20
    speed_wp_dt_s: float = 0.25
    clip_delta_mps: float = 0.25
    clip_throttle: float = 0.75
    accel_per_throttle_mps2: float = 3.0  # throttle 1 -> 3 m/s^2
    coast_decel_mps2: float = 0.3  # rolling resistance / engine braking at throttle 0
    brake_decel_mps2: float = 6.0  # full brake
    brake_speed_mps: float = 0.4
    brake_ratio: float = 1.1
    creep_far_m: float = 2.0
    creep_mps: float = 1.0

    def __post_init__(self) -> None:
        require_positive(self, ("resample_m", "max_steer_rad", "speed_wp_dt_s",
                                "accel_per_throttle_mps2"))
        if not 1 <= self.aim_min <= self.aim_max:
            raise ConfigValueError(
                f"expected 1 <= aim_min <= aim_max, got {self.aim_min}, {self.aim_max}")
        for name in ("coast_decel_mps2", "brake_decel_mps2", "clip_delta_mps", "clip_throttle"):
            if getattr(self, name) < 0:
                raise ConfigValueError(f"expected {name} >= 0, got {getattr(self, name)}")


def resample_path(path_m: np.ndarray, spacing_m: float) -> np.ndarray:
    """Prepend the origin and resample the polyline every ``spacing_m`` [m] -> (K, 2)."""
    pts = np.concatenate([np.zeros((1, 2)), np.asarray(path_m, dtype=np.float64)], axis=0)
    seg = np.linalg.norm(np.diff(pts, axis=0), axis=1)
    keep = np.concatenate([[True], seg > 1e-9])  # drop repeated points
    pts = pts[keep]
    if len(pts) < 2:
        return pts
    s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(pts, axis=0), axis=1))])
    q = np.arange(0.0, s[-1] + 1e-9, spacing_m)
    return np.stack([np.interp(q, s, pts[:, 0]), np.interp(q, s, pts[:, 1])], axis=1)


def aim_point(path_m: np.ndarray, index: int, spacing_m: float) -> tuple[int, tuple[float, float]]:
    """``resample_path(path_m, spacing_m)[min(index, last)]`` without building the whole
    resampled path (one interpolation instead of ~200 points per control step).

    Pure Python on the ~20 points: numpy's per-call overhead dominated at this size. Every
    float operation mirrors ``resample_path`` (norm as sqrt(dx*dx + dy*dy), sequential cumsum,
    ``np.interp``'s rule), so the result is bitwise the same.
    """
    px, py, s = [0.0], [0.0], [0.0]
    prev_x, prev_y = 0.0, 0.0
    for x, y in np.asarray(path_m, dtype=np.float64).tolist():
        dx, dy = x - prev_x, y - prev_y
        seg = math.sqrt(dx * dx + dy * dy)
        prev_x, prev_y = x, y
        if seg > 1e-9:  # drop repeated points, as resample_path does
            px.append(x)
            py.append(y)
            s.append(s[-1] + seg)
    if len(s) < 2:
        return 0, (px[0], py[0])
    last = math.ceil((s[-1] + 1e-9) / spacing_m) - 1  # len(np.arange(0, s[-1] + 1e-9, spacing)) - 1
    idx = min(index, last)
    q = idx * spacing_m
    return idx, (_interp(q, s, px), _interp(q, s, py))


def _interp(x: float, xp: list[float], fp: list[float]) -> float:
    """``np.interp(x, xp, fp)`` for one point on increasing ``xp`` (numpy's exact formula)."""
    if x < xp[0]:
        return fp[0]
    if x > xp[-1]:
        return fp[-1]
    j = bisect.bisect_right(xp, x) - 1
    if j == len(xp) - 1 or xp[j] == x:
        return fp[j]
    slope = (fp[j + 1] - fp[j]) / (xp[j + 1] - xp[j])
    return slope * (x - xp[j]) + fp[j]


def _clip(x: float, lo: float, hi: float) -> float:
    """``np.clip`` on a scalar without numpy's call overhead (same rule: NaN propagates, a
    value equal to a bound is kept, so -0.0 stays -0.0)."""
    x = lo if (x < lo or lo != lo) else x
    return hi if (x > hi or hi != hi) else x


def aim_index(speed_mps: float, config: TrackerConfig) -> int:
    """SimLingo's aim index on the resampled path: clip(0.9755 * v_kmh + 1.915, 24, 105)."""
    raw = config.aim_gain * speed_mps * 3.6 + config.aim_offset
    return int(_clip(raw, config.aim_min, config.aim_max))


def target_speed_mps(speed_m: np.ndarray, config: TrackerConfig) -> float:
    """Target speed [m/s] = |wp[0] - wp[2]| / (2 dt) on the speed waypoints (SimLingo's rule)."""
    wp = np.asarray(speed_m, dtype=np.float64)
    d = wp[0] - wp[2]
    return math.sqrt(d.dot(d)) / (2.0 * config.speed_wp_dt_s)  # = np.linalg.norm(d), bitwise


def _check_waypoints(name: str, arr: np.ndarray, min_rows: int) -> np.ndarray:
    a = np.asarray(arr, dtype=np.float64)
    if a.ndim != 2 or a.shape[1] != 2 or a.shape[0] < min_rows:
        raise ControlInputError(f"expected {name} of shape (N>={min_rows}, 2), got {a.shape}")
    if not np.isfinite(a).all():
        raise ControlInputError(f"expected finite {name}, got NaN/inf values")
    return a


class PIDTracker(AbstractTracker):
    """SimLingo's lateral and longitudinal PIDs on ego-frame waypoints.

    Control law, each call:
      1. resample the path every 0.1 m with the origin prepended;
      2. aim point = resampled[min(aim_index(v), last)];
      3. heading error = atan2(aim_y, aim_x) [rad] (left positive), times 2 / pi;
      4. steer = clip(lateral PID(scaled error), -1, 1) * max_steer_rad [rad];
      5. target speed = |speed_wp[0] - speed_wp[2]| / 0.5 s [m/s];
      6. creep: target = 1 m/s when it is under 0.4 m/s, v < 1 m/s and the last speed
         waypoint is over 2 m ahead (see TrackerConfig);
         brake if target < 0.4 m/s or v / target > 1.1 -> accel = -brake_decel;
      7. else throttle = clip(longitudinal PID(clip(target - v, 0, 0.25)), 0, 0.75)
         -> accel = throttle * accel_per_throttle - coast_decel [m/s^2].
    """

    def __init__(self, config: TrackerConfig | None = None):
        self.config = config or TrackerConfig()
        c = self.config
        self._lat = WindowPID(c.lat_kp, c.lat_ki, c.lat_kd, c.lat_window, zero_filled=False)
        self._lon = WindowPID(c.lon_kp, c.lon_ki, c.lon_kd, c.lon_window, zero_filled=True)
        self.last: dict[str, float] = {}

    def reset(self) -> None:
        """Clear the PID windows (start of an episode)."""
        self._lat.reset()
        self._lon.reset()
        self.last = {}

    def steer(self, path_m: np.ndarray, speed_mps: float) -> float:
        """Front-wheel angle [rad] toward the aim point on ``path_m`` (N, 2) [m]."""
        c = self.config
        idx, aim = aim_point(_check_waypoints("path_m", path_m, 1), aim_index(speed_mps, c),
                             c.resample_m)
        error = 0.0 if idx == 0 else wrap_angle_rad(math.atan2(aim[1], aim[0]))
        steer_norm = float(_clip(self._lat.step(error * c.lat_error_scale), -1.0, 1.0))
        self.last.update(aim_x_m=float(aim[0]), aim_y_m=float(aim[1]), heading_error_rad=error,
                         steer_norm=steer_norm)
        return steer_norm * c.max_steer_rad

    def accel(self, speed_m: np.ndarray, speed_mps: float) -> float:
        """Longitudinal acceleration [m/s^2] from speed waypoints (N>=3, 2) [m]."""
        c = self.config
        wps = _check_waypoints("speed_m", speed_m, 3)
        target = target_speed_mps(wps, c)
        creep = (c.creep_far_m > 0 and target < c.brake_speed_mps and speed_mps < c.creep_mps
                 and math.hypot(*wps[-1]) > c.creep_far_m)
        if creep:
            target = c.creep_mps
        brake = target < c.brake_speed_mps or speed_mps / max(target, 1e-6) > c.brake_ratio
        delta = float(_clip(target - speed_mps, 0.0, c.clip_delta_mps))
        throttle = float(_clip(self._lon.step(delta), 0.0, c.clip_throttle))
        if brake:
            throttle = 0.0
            accel = -c.brake_decel_mps2
        else:
            accel = throttle * c.accel_per_throttle_mps2 - c.coast_decel_mps2
        self.last.update(target_speed_mps=target, throttle=throttle, brake=float(brake),
                         creep=float(creep))
        return accel

    def track(self, path_m: np.ndarray, speed_m: np.ndarray, speed_mps: float,
              dt_s: float) -> tuple[float, float]:
        """One control step -> (front-wheel angle [rad], acceleration [m/s^2]).

        ``dt_s`` is checked but the PIDs are per call (gains tuned for 20 Hz, see module doc).
        """
        if not dt_s > 0:
            raise ControlInputError(f"expected dt_s > 0, got {dt_s}")
        if not math.isfinite(speed_mps) or speed_mps < 0:
            raise ControlInputError(f"expected a finite speed_mps >= 0, got {speed_mps}")
        return self.steer(path_m, speed_mps), self.accel(speed_m, speed_mps)
