"""What the ego did on a route: lanes of the town in grey, the planned route, the driven
trace and the infractions, in SUMO network coordinates [m]."""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from lcs_sumo.core.errors import MetricInputError
from lcs_sumo.core.records import Infraction

MARGIN_M = 40.0


def _read_net(net: Any) -> Any:
    if not isinstance(net, (str, Path)):
        return net  # already a sumolib net
    from lcs_sumo.routes.netinfo import load_net  # per-process cache, internal lanes

    return load_net(net)


def lane_shapes(net: Any, bbox: tuple[float, float, float, float] | None = None) -> list[np.ndarray]:
    """(K, 2) shapes [m] of every lane (internal ones included) overlapping ``bbox``."""
    shapes = []
    for edge in net.getEdges(withInternal=True) if _takes_internal(net) else net.getEdges():
        for lane in edge.getLanes():
            s = np.asarray(lane.getShape(), dtype=float)[:, :2]
            if bbox is not None:
                x0, y0, x1, y1 = bbox
                if s[:, 0].max() < x0 or s[:, 0].min() > x1 or s[:, 1].max() < y0 or s[:, 1].min() > y1:
                    continue
            shapes.append(s)
    return shapes


def _takes_internal(net: Any) -> bool:
    import inspect

    try:
        return "withInternal" in inspect.signature(net.getEdges).parameters
    except (TypeError, ValueError):
        return False


#: Raster of the trajectory figure [px per m] and its size cap [px per side].
PX_PER_M = 3.0
MAX_SIDE_PX = 1400
_KIND_COLOURS = {"collision": (0, 0, 220), "red_light": (0, 0, 160), "route_deviation": (160, 0, 160),
                 "agent_blocked": (0, 120, 220), "route_timeout": (90, 90, 90),
                 "wrong_way": (0, 90, 200), "unconnected_movement": (120, 120, 120)}
_TITLE_FONT_SCALE = 0.5
_TITLE_LINE_PX = 18


def _colour(kind: str) -> tuple[int, int, int]:
    return next((c for k, c in _KIND_COLOURS.items() if kind.startswith(k)), (0, 0, 0))


def wrap_title(title: str, width_px: int, font_scale: float = _TITLE_FONT_SCALE) -> list[str]:
    """``title`` broken at spaces into lines no wider than width_px [px] in OpenCV's simplex
    font (a word wider than the line is cut into pieces that fit)."""
    import cv2

    def fits(text: str) -> bool:
        return cv2.getTextSize(text, cv2.FONT_HERSHEY_SIMPLEX, font_scale, 1)[0][0] <= width_px

    lines: list[str] = []
    cur = ""
    for word in title.split():
        while not fits(word):  # cut an over-long word
            n = len(word)
            while n > 1 and not fits(word[:n]):
                n -= 1
            if cur:
                lines.append(cur)
                cur = ""
            lines.append(word[:n])
            word = word[n:]
        cand = f"{cur} {word}" if cur else word
        if fits(cand):
            cur = cand
        else:
            lines.append(cur)
            cur = word
    if cur:
        lines.append(cur)
    return lines


def plot_trajectory(net: Any, route_xy: np.ndarray, trace: dict[str, np.ndarray],
                    infractions: Iterable[Infraction], out_path, title: str = "",
                    events: Sequence[Any] = ()) -> Path:
    """PNG of one route: grey lanes, planned polyline (blue), ego trace (yellow -> red over
    time), infractions (labelled markers) and command events (green ok, red wrong, grey not
    reached), with a 50 m scale bar. Drawn with OpenCV: the runner writes one per failed
    route, and a matplotlib figure cost 1-3 s each on the 2-core machine."""
    import cv2

    route_xy = np.asarray(route_xy, dtype=float)
    if route_xy.ndim != 2 or route_xy.shape[1] < 2:
        raise MetricInputError(f"expected a route polyline of shape (N, 2), got {route_xy.shape}")
    x = np.asarray(trace.get("x", []), dtype=float)
    y = np.asarray(trace.get("y", []), dtype=float)
    pts = np.concatenate([route_xy[:, :2], np.stack([x, y], axis=1)]) if x.size else route_xy[:, :2]
    pts = pts[np.isfinite(pts).all(axis=1)]
    lo, hi = pts.min(axis=0) - MARGIN_M, pts.max(axis=0) + MARGIN_M
    scale = min(PX_PER_M, MAX_SIDE_PX / max(float((hi - lo).max()), 1.0))
    w, h = int((hi[0] - lo[0]) * scale) + 1, int((hi[1] - lo[1]) * scale) + 1
    title_lines = wrap_title(title, max(w - 16, 40), _TITLE_FONT_SCALE)
    top = 14 + _TITLE_LINE_PX * max(len(title_lines), 1) + 8  # title band [px]
    img = np.full((h + top, w, 3), 255, np.uint8)

    def px(xy: np.ndarray) -> np.ndarray:  # network [m] -> pixel (y up)
        xy = np.asarray(xy, dtype=float).reshape(-1, 2)
        return np.stack([(xy[:, 0] - lo[0]) * scale, top + (hi[1] - xy[:, 1]) * scale],
                        axis=1).round().astype(np.int32)

    lanes = [px(s) for s in lane_shapes(_read_net(net), (lo[0], lo[1], hi[0], hi[1]))]
    cv2.polylines(img, lanes, False, (190, 190, 190), 1, cv2.LINE_AA)
    cv2.polylines(img, [px(route_xy[:, :2])], False, (200, 120, 30), 5, cv2.LINE_AA)
    cv2.circle(img, tuple(int(v) for v in px(route_xy[0, :2])[0]), 7, (200, 120, 30), -1)
    if x.size:
        tp = px(np.stack([x, y], axis=1))
        n = len(tp)
        for i in range(0, n - 1, max(1, n // 400)):  # colour by time: yellow -> red
            f = i / max(n - 1, 1)
            j = min(i + max(1, n // 400), n - 1)
            cv2.line(img, tuple(int(v) for v in tp[i]), tuple(int(v) for v in tp[j]),
                     (0, int(220 * (1 - f)), 255), 2, cv2.LINE_AA)
    for ev in events:
        ex = getattr(ev, "x_m", None)  # NaN in memory, None after a JSON round trip
        if ex is not None and np.isfinite(float(ex)):
            ok = getattr(ev, "success", None)
            col = (0, 160, 0) if ok else ((0, 0, 220) if ok is False else (128, 128, 128))
            cv2.circle(img, tuple(int(v) for v in px([ex, ev.y_m])[0]), 8, col, 2, cv2.LINE_AA)
    for inf in infractions:
        c = tuple(int(v) for v in px([inf.x_m, inf.y_m])[0])
        cv2.drawMarker(img, c, _colour(inf.kind), cv2.MARKER_TILTED_CROSS, 18, 3)
        cv2.putText(img, inf.kind, (c[0] + 10, c[1] - 8), cv2.FONT_HERSHEY_SIMPLEX, 0.45,
                    _colour(inf.kind), 1, cv2.LINE_AA)
    bar = int(50 * scale)
    cv2.line(img, (10, h + top - 15), (10 + bar, h + top - 15), (0, 0, 0), 3)
    cv2.putText(img, "50 m", (14, h + top - 22), cv2.FONT_HERSHEY_SIMPLEX, 0.45, (0, 0, 0), 1)
    for k, line in enumerate(title_lines):
        cv2.putText(img, line, (8, 26 + k * _TITLE_LINE_PX), cv2.FONT_HERSHEY_SIMPLEX,
                    _TITLE_FONT_SCALE, (0, 0, 0), 1, cv2.LINE_AA)
    out = Path(out_path)
    out.parent.mkdir(parents=True, exist_ok=True)
    if not cv2.imwrite(str(out), img):
        raise OSError(f"could not write {out}")
    return out
