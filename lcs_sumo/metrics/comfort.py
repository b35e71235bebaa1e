"""Comfortness (nuPlan thresholds, Bench2Drive chunking) and a numpy Savitzky-Golay filter.

A route's frames are split into 20-frame chunks (last partial chunk dropped); a chunk is
comfortable when all six bounds hold on every frame; the route value is the comfortable share
(nan when the route has no full chunk).

Two modes, named in every table:
- ``"physical"`` (default): derivatives taken with the trace's true time step, yaw rate in
  [rad/s], yaw acceleration = d(yaw rate)/dt [rad/s^2]; every signal Savitzky-Golay smoothed.
- ``"b2d"``: Bench2Drive's script as written: first differences divided by 0.1 s on 0.05 s
  frames, yaw rate fed in [deg/s], and its "yaw acceleration" is the smoothed yaw rate.
"""

from __future__ import annotations

import math

import numpy as np

from lcs_sumo.core.errors import MetricInputError

COMFORT_MODES: tuple[str, ...] = ("physical", "b2d")
SAVGOL_WINDOW = 7
SAVGOL_ORDER = 2
CHUNK_FRAMES = 20
B2D_DT_S = 0.1  # Bench2Drive's difference step on 0.05 s frames

# nuPlan bounds
MIN_LON_ACCEL = -4.05  # [m/s^2]
MAX_LON_ACCEL = 2.40  # [m/s^2]
MAX_ABS_LAT_ACCEL = 4.89  # [m/s^2]
MAX_ABS_MAG_JERK = 8.37  # [m/s^3]
MAX_ABS_LON_JERK = 4.13  # [m/s^3]
MAX_ABS_YAW_ACCEL = 1.93  # [rad/s^2]
MAX_ABS_YAW_RATE = 0.95  # [rad/s]


def savgol_coeffs(window: int, order: int, deriv: int = 0, delta: float = 1.0) -> np.ndarray:
    """Least-squares polynomial weights giving the smoothed value (or derivative) at the centre.

    ``np.dot(coeffs, y[i-h:i+h+1])`` is the ``deriv``-th derivative at ``i`` of the order-``order``
    polynomial fitted to the window; ``delta`` is the sample spacing [s].
    """
    if window < 1 or window % 2 == 0:
        raise MetricInputError(f"expected an odd positive window, got {window}")
    if not 0 <= order < window:
        raise MetricInputError(f"expected 0 <= order < window ({window}), got {order}")
    if deriv > order:
        return np.zeros(window)
    h = window // 2
    x = np.arange(-h, h + 1, dtype=float)
    design = np.vander(x, order + 1, increasing=True)  # columns x^0 .. x^order
    pinv = np.linalg.pinv(design)  # row j -> coefficient of x^j
    return pinv[deriv] * math.factorial(deriv) / (delta**deriv)


def savgol(y: np.ndarray, window: int = SAVGOL_WINDOW, order: int = SAVGOL_ORDER,
           deriv: int = 0, delta: float = 1.0) -> np.ndarray:
    """Savitzky-Golay filter with scipy's ``mode="interp"`` edges (edge windows' own polyfit).

    Exact for polynomials up to ``order``. Signals shorter than the window use the longest
    odd window that fits (and a lower order if needed).
    """
    y = np.asarray(y, dtype=float)
    if y.ndim != 1:
        raise MetricInputError(f"expected a 1-D signal, got shape {y.shape}")
    n = y.size
    if n == 0:
        return y.copy()
    if n < window:
        window = n if n % 2 else n - 1
    order = min(order, window - 1)
    if deriv > order:
        return np.zeros(n)
    h = window // 2
    coeffs = savgol_coeffs(window, order, deriv, delta)
    out = np.empty(n)
    if n > 2 * h:
        out[h:n - h] = np.correlate(y, coeffs, mode="valid")
    pos = np.arange(window, dtype=float)
    for seg, idx in ((slice(0, window), np.arange(0, h)), (slice(n - window, n), np.arange(n - h, n))):
        poly = np.polyder(np.polyfit(pos, y[seg], order), deriv) if deriv else np.polyfit(pos, y[seg], order)
        local = idx - seg.start
        out[idx] = np.polyval(poly, local.astype(float)) / (delta**deriv)
    return out


def _column(trace: dict[str, np.ndarray], name: str) -> np.ndarray:
    if name not in trace:
        raise MetricInputError(f"expected trace column {name!r}, got columns {sorted(trace)}")
    return np.asarray(trace[name], dtype=float)


def trace_dt_s(trace: dict[str, np.ndarray], default_s: float = 0.05) -> float:
    """Median step of the trace's time column [s] (``default_s`` when it has < 2 samples)."""
    t = np.asarray(trace.get("t", []), dtype=float)
    if t.size < 2:
        return default_s
    dt = float(np.median(np.diff(t)))
    if not dt > 0:
        raise MetricInputError(f"expected increasing trace times, got median step {dt}")
    return dt


def comfort_signals(trace: dict[str, np.ndarray], mode: str = "physical") -> dict[str, np.ndarray]:
    """The six smoothed signals compared with the bounds, one value per frame."""
    if mode not in COMFORT_MODES:
        raise MetricInputError(f"expected comfort mode in {COMFORT_MODES}, got {mode!r}")
    a_lon = _column(trace, "accel_lon")
    a_lat = _column(trace, "accel_lat")
    yaw_rate = _column(trace, "yaw_rate")
    a_mag = np.hypot(a_lon, a_lat)
    if mode == "physical":
        dt = trace_dt_s(trace)
        return {
            "lon_accel": savgol(a_lon),
            "lat_accel": savgol(a_lat),
            "jerk": savgol(a_mag, deriv=1, delta=dt),
            "lon_jerk": savgol(a_lon, deriv=1, delta=dt),
            "yaw_accel": savgol(yaw_rate, deriv=1, delta=dt),
            "yaw_rate": savgol(yaw_rate),
        }

    def diff(x: np.ndarray) -> np.ndarray:
        return np.diff(x, prepend=x[:1]) / B2D_DT_S

    yaw_rate_deg = savgol(np.degrees(yaw_rate))
    return {
        "lon_accel": savgol(a_lon),
        "lat_accel": savgol(a_lat),
        "jerk": savgol(diff(a_mag)),
        "lon_jerk": savgol(diff(a_lon)),
        "yaw_accel": yaw_rate_deg,  # Bench2Drive's quirk: smoothed yaw rate, not its derivative
        "yaw_rate": yaw_rate_deg,
    }


def comfortable_frames(signals: dict[str, np.ndarray]) -> np.ndarray:
    """Per frame: all six bounds hold (nan fails)."""
    ok = (signals["lon_accel"] > MIN_LON_ACCEL) & (signals["lon_accel"] < MAX_LON_ACCEL)
    ok &= np.abs(signals["lat_accel"]) < MAX_ABS_LAT_ACCEL
    ok &= np.abs(signals["jerk"]) < MAX_ABS_MAG_JERK
    ok &= np.abs(signals["lon_jerk"]) < MAX_ABS_LON_JERK
    ok &= np.abs(signals["yaw_accel"]) < MAX_ABS_YAW_ACCEL
    ok &= np.abs(signals["yaw_rate"]) < MAX_ABS_YAW_RATE
    return ok


def chunk_share(frame_ok: np.ndarray, chunk: int = CHUNK_FRAMES) -> float:
    """Share of full ``chunk``-frame chunks whose frames are all ok; nan without a full chunk."""
    frame_ok = np.asarray(frame_ok, dtype=bool)
    n_chunks = frame_ok.size // chunk
    if n_chunks == 0:
        return float("nan")
    chunks = frame_ok[: n_chunks * chunk].reshape(n_chunks, chunk)
    return float(chunks.all(axis=1).mean())


def route_comfort(trace: dict[str, np.ndarray], mode: str = "physical") -> float:
    """Comfortable chunk share of one route in 0..1 (nan when too short or no trace)."""
    if not trace or np.asarray(trace.get("accel_lon", [])).size == 0:
        if mode not in COMFORT_MODES:
            raise MetricInputError(f"expected comfort mode in {COMFORT_MODES}, got {mode!r}")
        return float("nan")
    return chunk_share(comfortable_frames(comfort_signals(trace, mode)))
