"""What the ego did on a route: lanes of the town in grey, the planned route, the driven
trace and the infractions, in SUMO network coordinates [m]."""

from __future__ import annotations

import math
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


_ROUTE_BGR = (200, 120, 30)
_LEGEND_FONT = 0.42
_LEGEND_ROW_PX = 20
_EVENT_BGR = {"command followed": (0, 160, 0), "command not followed": (0, 0, 220),
              "command not reached": (128, 128, 128)}


def _event_key(ok: Any) -> str:
    return "command followed" if ok else ("command not followed" if ok is False else
                                          "command not reached")


def legend_entries(infractions: Iterable[Infraction], events: Sequence[Any] = ()
                   ) -> list[tuple[str, str, tuple[int, int, int]]]:
    """(text, swatch: line / trace / circle / cross, BGR colour) of what a figure shows:
    the route and trace always, then the event outcomes and infraction kinds present."""
    out = [("planned route", "line", _ROUTE_BGR), ("driven (start yellow, end red)", "trace",
                                                   (0, 110, 255))]
    seen = {_event_key(getattr(ev, "success", None)) for ev in events
            if getattr(ev, "x_m", None) is not None and np.isfinite(float(ev.x_m))}
    out += [(k, "circle", c) for k, c in _EVENT_BGR.items() if k in seen]
    kinds = dict.fromkeys(inf.kind for inf in infractions)
    out += [(k, "cross", _colour(k)) for k in kinds]
    return out


def _legend_rows(entries: Sequence[tuple[str, str, tuple]], width_px: int) -> list[list[int]]:
    """Entry indices per legend row, filled left to right within ``width_px``."""
    import cv2

    rows: list[list[int]] = [[]]
    used = 8
    for i, (text, _, _) in enumerate(entries):
        w = 34 + cv2.getTextSize(text, cv2.FONT_HERSHEY_SIMPLEX, _LEGEND_FONT, 1)[0][0] + 16
        if rows[-1] and used + w > width_px:
            rows.append([])
            used = 8
        rows[-1].append(i)
        used += w
    return rows


def _draw_legend(img: np.ndarray, entries: Sequence[tuple[str, str, tuple]], y0: int) -> None:
    """The legend rows from pixel row ``y0`` down (the band :func:`plot_trajectory` adds)."""
    import cv2

    for r, row in enumerate(_legend_rows(entries, img.shape[1])):
        x, y = 8, y0 + 14 + r * _LEGEND_ROW_PX
        for i in row:
            text, swatch, colour = entries[i]
            if swatch == "line":
                cv2.line(img, (x, y - 4), (x + 26, y - 4), colour, 5, cv2.LINE_AA)
            elif swatch == "trace":
                cv2.line(img, (x, y - 4), (x + 13, y - 4), (0, 220, 255), 2, cv2.LINE_AA)
                cv2.line(img, (x + 13, y - 4), (x + 26, y - 4), (0, 0, 255), 2, cv2.LINE_AA)
            elif swatch == "circle":
                cv2.circle(img, (x + 13, y - 4), 6, colour, 2, cv2.LINE_AA)
            else:
                cv2.drawMarker(img, (x + 13, y - 4), colour, cv2.MARKER_TILTED_CROSS, 12, 2)
            cv2.putText(img, text, (x + 34, y), cv2.FONT_HERSHEY_SIMPLEX, _LEGEND_FONT,
                        (0, 0, 0), 1, cv2.LINE_AA)
            x += 34 + cv2.getTextSize(text, cv2.FONT_HERSHEY_SIMPLEX, _LEGEND_FONT, 1)[0][0] + 16


def label_groups(infractions: Sequence[Infraction], radius_m: float = 5.0
                 ) -> list[tuple[str, tuple[float, float], int]]:
    """(kind, first position, count): infractions of one kind within ``radius_m`` of the
    first of them share one label ("collision_vehicle x3")."""
    groups: list[list] = []
    for inf in infractions:
        g = next((g for g in groups if g[0] == inf.kind
                  and math.hypot(g[1][0] - inf.x_m, g[1][1] - inf.y_m) <= radius_m), None)
        if g is None:
            groups.append([inf.kind, (float(inf.x_m), float(inf.y_m)), 1])
        else:
            g[2] += 1
    return [(k, xy, n) for k, xy, n in groups]


def place_labels(anchors: Sequence[tuple[int, int]], sizes: Sequence[tuple[int, int]],
                 bounds: tuple[int, int, int, int]) -> list[tuple[int, int]]:
    """Text origins (bottom-left, px) for labels of ``sizes`` (w, h) beside ``anchors``, none
    overlapping another: the first free spot of the four around the anchor, then further
    down in steps of a line. ``bounds``: (x0, y0, x1, y1) the labels stay within."""
    placed: list[tuple[int, int, int, int]] = []
    out = []
    x0, y0, x1, y1 = bounds
    for (ax, ay), (w, h) in zip(anchors, sizes):
        spots = [(ax + 10, ay - 8), (ax + 10, ay + h + 8), (ax - 10 - w, ay - 8),
                 (ax - 10 - w, ay + h + 8)]
        spots += [(ax + 10, ay - 8 + k * (h + 4)) for k in range(2, 60)]
        best = spots[0]
        for sx, sy in spots:
            sx, sy = min(max(sx, x0), x1 - w), min(max(sy, y0 + h), y1)
            box = (sx - 2, sy - h - 2, sx + w + 2, sy + 4)
            if not any(box[0] < b[2] and b[0] < box[2] and box[1] < b[3] and b[1] < box[3]
                       for b in placed):
                best = (sx, sy)
                break
        bx, by = best
        placed.append((bx - 2, by - h - 2, bx + w + 2, by + 4))
        out.append(best)
    return out


def plot_trajectory(net: Any, route_xy: np.ndarray, trace: dict[str, np.ndarray],
                    infractions: Iterable[Infraction], out_path, title: str = "",
                    events: Sequence[Any] = ()) -> Path:
    """PNG of one route: grey lanes, planned polyline (blue), ego trace (yellow -> red over
    time), infractions (labelled markers) and command events (green ok, red wrong, grey not
    reached), with a 50 m scale bar, labels that do not overlap and a legend band below the
    map (:func:`legend_entries`). Drawn with OpenCV: the runner writes one per failed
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
    infractions = list(infractions)
    entries = legend_entries(infractions, events)
    legend_h = 10 + _LEGEND_ROW_PX * len(_legend_rows(entries, w))
    img = np.full((h + top + legend_h, w, 3), 255, np.uint8)

    def px(xy: np.ndarray) -> np.ndarray:  # network [m] -> pixel (y up)
        xy = np.asarray(xy, dtype=float).reshape(-1, 2)
        return np.stack([(xy[:, 0] - lo[0]) * scale, top + (hi[1] - xy[:, 1]) * scale],
                        axis=1).round().astype(np.int32)

    lanes = [px(s) for s in lane_shapes(_read_net(net), (lo[0], lo[1], hi[0], hi[1]))]
    cv2.polylines(img, lanes, False, (190, 190, 190), 1, cv2.LINE_AA)
    cv2.polylines(img, [px(route_xy[:, :2])], False, _ROUTE_BGR, 5, cv2.LINE_AA)
    cv2.circle(img, tuple(int(v) for v in px(route_xy[0, :2])[0]), 7, _ROUTE_BGR, -1)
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
            col = _EVENT_BGR[_event_key(getattr(ev, "success", None))]
            cv2.circle(img, tuple(int(v) for v in px([ex, ev.y_m])[0]), 8, col, 2, cv2.LINE_AA)
    for inf in infractions:
        c = tuple(int(v) for v in px([inf.x_m, inf.y_m])[0])
        cv2.drawMarker(img, c, _colour(inf.kind), cv2.MARKER_TILTED_CROSS, 18, 3)
    groups = label_groups(infractions)
    texts = [kind if n == 1 else f"{kind} x{n}" for kind, _, n in groups]
    anchors = [tuple(int(v) for v in px(xy)[0]) for _, xy, _ in groups]
    sizes = [cv2.getTextSize(t, cv2.FONT_HERSHEY_SIMPLEX, 0.45, 1)[0] for t in texts]
    for (kind, _, _), text, spot in zip(groups, texts, place_labels(anchors, sizes,
                                                                    (2, top, w - 2, h + top - 30))):
        cv2.putText(img, text, spot, cv2.FONT_HERSHEY_SIMPLEX, 0.45, _colour(kind), 1, cv2.LINE_AA)
    bar = int(50 * scale)
    cv2.line(img, (10, h + top - 15), (10 + bar, h + top - 15), (0, 0, 0), 3)
    cv2.putText(img, "50 m", (14, h + top - 22), cv2.FONT_HERSHEY_SIMPLEX, 0.45, (0, 0, 0), 1)
    cv2.line(img, (0, h + top), (w, h + top), (200, 200, 200), 1)
    _draw_legend(img, entries, h + top)
    for k, line in enumerate(title_lines):
        cv2.putText(img, line, (8, 26 + k * _TITLE_LINE_PX), cv2.FONT_HERSHEY_SIMPLEX,
                    _TITLE_FONT_SCALE, (0, 0, 0), 1, cv2.LINE_AA)
    out = Path(out_path)
    out.parent.mkdir(parents=True, exist_ok=True)
    if not cv2.imwrite(str(out), img):
        raise OSError(f"could not write {out}")
    return out
