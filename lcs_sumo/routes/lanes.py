"""Lane plan of a route: which lane on each edge, where lane changes happen, the centreline.

The plan minimises the number of lane changes (dynamic programming over (edge, lane));
a lane change on an edge too short for it costs extra, so changes move to an earlier edge
when one can take them. The ego starts on ``start_lane`` (default: the rightmost lane that
allows passenger cars, index 0 = rightmost).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from lcs_sumo.core.errors import NetworkError
from lcs_sumo.routes import netinfo

LC_LEN_M = 15.0  # length of one lane change [m]
LC_MARGIN_M = 10.0  # lane changes end this far before an edge's end (stop line) [m]
_SHORT_PENALTY = 5.0


@dataclass(frozen=True)
class EdgeLanes:
    """Lane use on one route edge: enter on ``entry``, leave on ``exit``; ``conn`` to next."""

    edge_id: str
    entry: int
    exit: int
    conn: Any  # sumolib Connection from (edge, exit) to the next edge, None on the last edge


def _changes_ok(lanes_ok: set[int], a: int, b: int) -> bool:
    lo, hi = min(a, b), max(a, b)
    return all(i in lanes_ok for i in range(lo, hi + 1))


def _change_cost(edge_len_m: float, k: int) -> float:
    if k == 0:
        return 0.0
    short = (edge_len_m - LC_MARGIN_M) < k * LC_LEN_M
    return k * (1.0 + (_SHORT_PENALTY if short else 0.0))


def check_edges(net: Any, edges: list[str] | tuple[str, ...]) -> list[Any]:
    """Edge objects of a route; NetworkError if missing, not drivable or not connected."""
    if not edges:
        raise NetworkError("expected a route with at least one edge, got an empty edge list")
    objs = []
    for eid in edges:
        if not net.hasEdge(eid):
            raise NetworkError(f"route edge '{eid}' is not in the network")
        e = net.getEdge(eid)
        if not netinfo.drivable(e):
            raise NetworkError(f"expected edges drivable by passenger cars, got '{eid}'")
        objs.append(e)
    for a, b in zip(objs, objs[1:]):
        if not netinfo.connections_to(a, b):
            raise NetworkError(
                f"route edge '{a.getID()}' is not connected to '{b.getID()}' for passenger cars"
            )
    return objs


def plan_lanes(edges: list[Any], start_lane: int | None = None) -> list[EdgeLanes]:
    """Lane per edge minimising lane changes; see the module docstring."""
    n = len(edges)
    ok = [set(netinfo.passenger_lanes(e)) for e in edges]
    if start_lane is None:
        start_lane = min(ok[0])
    elif start_lane not in ok[0]:
        raise NetworkError(
            f"expected a passenger start lane of '{edges[0].getID()}' in {sorted(ok[0])}, "
            f"got {start_lane}"
        )
    # best[i][a]: cost to the end when entering edge i on lane a; choice[i][a] = (b, conn)
    best: list[dict[int, float]] = [dict() for _ in range(n)]
    choice: list[dict[int, tuple[int, Any]]] = [dict() for _ in range(n)]
    best[n - 1] = {a: _change_cost(0.0, 0) for a in ok[n - 1]}
    for i in range(n - 2, -1, -1):
        conns = netinfo.connections_to(edges[i], edges[i + 1])
        length = edges[i].getLength()
        for a in sorted(ok[i]):
            cand = None
            for c in conns:
                b, t = c.getFromLane().getIndex(), c.getToLane().getIndex()
                if t not in best[i + 1] or not _changes_ok(ok[i], a, b):
                    continue
                cost = _change_cost(length, abs(a - b)) + best[i + 1][t]
                key = (cost, abs(a - b), abs(t - b))
                if cand is None or key < cand[0]:
                    cand = (key, b, c)
            if cand is not None:
                best[i][a] = cand[0][0]
                choice[i][a] = (cand[1], cand[2])
    if start_lane not in best[0]:
        raise NetworkError(
            f"no lane sequence from lane {start_lane} of '{edges[0].getID()}' follows the route"
        )
    out, a = [], start_lane
    for i in range(n - 1):
        b, c = choice[i][a]
        out.append(EdgeLanes(edges[i].getID(), a, b, c))
        a = c.getToLane().getIndex()
    last = edges[-1]
    out.append(EdgeLanes(last.getID(), a, a, None))
    return out


def change_windows(length_m: float, k: int) -> list[tuple[float, float]]:
    """``k`` consecutive lane-change windows [m from edge start], as late as fits."""
    if k == 0:
        return []
    usable = length_m - LC_MARGIN_M
    if usable < 0.5 * length_m:
        usable = 0.8 * length_m
    width = min(LC_LEN_M, usable / k)
    start = max(0.0, usable - k * width)
    return [(start + j * width, start + (j + 1) * width) for j in range(k)]


def _resample_lane(shape: list, n: int) -> np.ndarray:
    """``n`` points at equal fractions of a lane shape's length."""
    pts = np.asarray([p[:2] for p in shape], dtype=float)
    seg = np.hypot(*np.diff(pts, axis=0).T)
    cum = np.concatenate([[0.0], np.cumsum(seg)])
    u = np.linspace(0.0, cum[-1], n)
    return np.stack([np.interp(u, cum, pts[:, 0]), np.interp(u, cum, pts[:, 1])], axis=1)


def edge_points(edge: Any, step: EdgeLanes) -> tuple[np.ndarray, list[tuple[int, int]]]:
    """Centreline points across one edge, blending lanes through the change windows.

    Returns points and, per lane change, the (start, end) point indices of its window.
    """
    length = edge.getLength()
    n = max(2, int(math.ceil(length / 0.5)) + 1)
    pos = np.linspace(0.0, length, n)
    k = abs(step.exit - step.entry)
    sgn = 1 if step.exit >= step.entry else -1
    lanes = [step.entry + sgn * j for j in range(k + 1)]
    pts_by_lane = {li: _resample_lane(edge.getLane(li).getShape(), n) for li in lanes}
    frac = np.zeros(n)  # lane progress 0..k along the edge
    windows = change_windows(length, k)
    idx = []
    for j, (w0, w1) in enumerate(windows):
        t = np.clip((pos - w0) / max(w1 - w0, 1e-6), 0.0, 1.0)
        frac += 0.5 - 0.5 * np.cos(np.pi * t)  # smooth blend
        idx.append((int(np.searchsorted(pos, w0)), int(np.searchsorted(pos, w1))))
    lo = np.clip(np.floor(frac).astype(int), 0, k)
    hi = np.clip(lo + 1, 0, k)
    w = (frac - lo)[:, None]
    stack = np.stack([pts_by_lane[li] for li in lanes])  # (k+1, n, 2)
    ar = np.arange(n)
    pts = (1.0 - w) * stack[lo, ar] + w * stack[hi, ar]
    return pts, idx
