"""Static facts about the loaded network, read once per network through the SUMO API.

Everything per-step code needs about lanes, signals and the drivable area is precomputed here
so a step never searches geometry. Built while a simulation of that network is loaded; cached
per process by (path, mtime) because a network never changes under a running evaluation.
"""

from __future__ import annotations

import dataclasses
import math
import os
import re
from dataclasses import dataclass
from typing import Any

import numpy as np

_WALKINGAREA = re.compile(r"_w\d+$")
_CROSSING = re.compile(r"_c\d+$")
RASTER_RES_M = 0.25  # drivable-area raster resolution [m/px]


@dataclass(frozen=True)
class StopLineInfo:
    """One signalised link: incoming lane, via (internal) lane, outgoing lane, its signal."""

    lane_id: str
    via_lane_id: str
    to_lane_id: str
    tls_id: str
    link_index: int
    xy_m: np.ndarray  # (2, 2) segment across the incoming lane's end [m]


@dataclass(frozen=True)
class DrivableRaster:
    """Drivable area (vehicle lanes + junctions, minus walking areas) at RASTER_RES_M."""

    x0_m: float
    y0_m: float
    res_m: float
    mask: np.ndarray  # (H, W) bool, row = (y - y0) / res, col = (x - x0) / res
    mask_dilated: np.ndarray  # mask grown by `dilate_m`
    dilate_m: float

    def lookup(self, xy_m: np.ndarray, dilated: bool = False) -> np.ndarray:
        """Bool per point (N, 2) [m]: inside the drivable area (outside the raster -> False)."""
        m = self.mask_dilated if dilated else self.mask
        c = ((xy_m[:, 0] - self.x0_m) / self.res_m).astype(np.int64)
        r = ((xy_m[:, 1] - self.y0_m) / self.res_m).astype(np.int64)
        ok = (r >= 0) & (r < m.shape[0]) & (c >= 0) & (c < m.shape[1])
        out = np.zeros(len(xy_m), dtype=bool)
        out[ok] = m[r[ok], c[ok]]
        return out

    def contains(self, x_m: float, y_m: float, dilated: bool = False) -> bool:
        """``lookup`` for one point, without numpy's per-call overhead (monitors ask 5 points
        a step). Same cells: the float index is truncated toward zero like ``astype``."""
        m = self.mask_dilated if dilated else self.mask
        c = (x_m - self.x0_m) / self.res_m
        r = (y_m - self.y0_m) / self.res_m
        if not (-1.0 < c < m.shape[1] and -1.0 < r < m.shape[0]):  # also NaN -> outside
            return False
        return bool(m[int(r), int(c)])


@dataclass(frozen=True)
class StaticNet:
    """Per-network tables. Lane ids map to (edge id, index); edges to their junctions."""

    net_path: str
    lane_edge: dict[str, str]
    lane_index: dict[str, int]
    lane_length_m: dict[str, float]
    sidewalk_lanes: frozenset[str]  # pedestrian-only lanes of normal edges
    passenger_edges: tuple[str, ...]  # normal edges with a lane passenger cars may use
    sidewalk_edges: tuple[str, ...]  # normal edges with a sidewalk
    edge_from: dict[str, str]  # normal edge -> from-junction id
    edge_to: dict[str, str]
    edge_lanes: dict[str, tuple[str, ...]]  # normal edge -> its lane ids, index order
    edge_speed_mps: dict[str, float]
    stop_lines: tuple[StopLineInfo, ...]
    stop_line_xy_m: np.ndarray  # (K, 2) midpoints of stop_lines, for radius queries
    tls_lanes: frozenset[str]  # incoming lanes controlled by a signal
    drivable: DrivableRaster
    total_lane_length_m: float
    #: normal edge -> the edges of the same road in the opposite direction (see reverse_twins)
    edge_twins: dict[str, frozenset[str]] = dataclasses.field(default_factory=dict)


def is_internal(lane_or_edge_id: str) -> bool:
    return lane_or_edge_id.startswith(":")


def junction_of_lane(lane_id: str) -> str:
    """The junction of an internal lane (':J_3_0' -> 'J'; SUMO names internal lanes
    ':<junction>_<edge index>_<lane index>'), '' for a lane of a normal edge."""
    if not is_internal(lane_id):
        return ""
    parts = lane_id[1:].rsplit("_", 2)
    return parts[0] if len(parts) == 3 else ""


def reverse_twins(edge_from: dict[str, str], edge_to: dict[str, str]) -> dict[str, frozenset[str]]:
    """Normal edge -> the edges of the same road in the opposite direction.

    A road is a chain of edges through pass-through nodes (nodes that touch at most two other
    nodes: mid-block split nodes where a lane count changes, bends), so an edge split at a
    node of its own still finds the opposite edges of its road, whichever their split. The
    twins of an edge are the edges of the chains that run between the same two end nodes the
    other way round."""
    nbrs: dict[str, set[str]] = {}
    out_of: dict[str, list[str]] = {}
    into: dict[str, list[str]] = {}
    for e, a in edge_from.items():
        b = edge_to.get(e, "")
        if not a or not b or a == b:
            continue
        nbrs.setdefault(a, set()).add(b)
        nbrs.setdefault(b, set()).add(a)
        out_of.setdefault(a, []).append(e)
        into.setdefault(b, []).append(e)

    def passing(node: str) -> bool:
        return len(nbrs.get(node, ())) == 2

    def walk(e: str, forward: bool) -> str:
        """The end node of e's chain in one direction."""
        seen = {e}
        node = edge_to[e] if forward else edge_from[e]
        came = edge_from[e] if forward else edge_to[e]
        while passing(node):
            nxt = [x for x in (out_of if forward else into).get(node, ())
                   if x not in seen and (edge_to[x] if forward else edge_from[x]) != came]
            if len(nxt) != 1:
                break
            seen.add(nxt[0])
            came, node = node, (edge_to[nxt[0]] if forward else edge_from[nxt[0]])
        return node

    road = {e: (walk(e, False), walk(e, True)) for e in edge_from if e in edge_to
            and edge_from[e] and edge_to[e] and edge_from[e] != edge_to[e]}
    by_ends: dict[tuple[str, str], set[str]] = {}
    for e, ends in road.items():
        by_ends.setdefault(ends, set()).add(e)
    return {e: frozenset(by_ends.get((b, a), ())) for e, (a, b) in road.items()
            if by_ends.get((b, a))}


def _edge_of_lane(lane_id: str) -> str:
    return lane_id.rsplit("_", 1)[0]


def _stop_segment(shape: np.ndarray, width_m: float) -> np.ndarray:
    p, q = shape[-1], shape[-2]
    d = p - q
    n = np.hypot(*d) or 1.0
    nrm = np.array([-d[1], d[0]]) / n * (width_m / 2.0)
    return np.stack([p + nrm, p - nrm])


def _raster(shapes: list[tuple[np.ndarray, float]], junctions: list[np.ndarray],
            walkingareas: list[np.ndarray], dilate_m: float) -> DrivableRaster:
    import cv2

    pts = [s for s, _ in shapes] + junctions
    allp = np.concatenate(pts) if pts else np.zeros((1, 2))
    x0, y0 = allp.min(axis=0) - 20.0
    x1, y1 = allp.max(axis=0) + 20.0
    res = RASTER_RES_M
    h, w = int(math.ceil((y1 - y0) / res)), int(math.ceil((x1 - x0) / res))
    mask = np.zeros((h, w), dtype=np.uint8)

    def px(a: np.ndarray) -> np.ndarray:
        return np.round((a - (x0, y0)) / res).astype(np.int32).reshape(-1, 1, 2)

    for poly in junctions:
        if len(poly) >= 3:
            cv2.fillPoly(mask, [px(poly)], 1)
    for poly in walkingareas:
        if len(poly) >= 3:
            cv2.fillPoly(mask, [px(poly)], 0)
    for shape, width in shapes:
        thick = max(1, int(round(width / res)))
        cv2.polylines(mask, [px(shape)], False, 1, thickness=thick)
    k = max(1, int(round(2 * dilate_m / res)) + 1)
    dil = cv2.dilate(mask, cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (k, k)))
    return DrivableRaster(float(x0), float(y0), res, mask.astype(bool), dil.astype(bool), dilate_m)


#: StaticNet per (path, mtime, dilate_m), at most _CACHE_SIZE, least recently used dropped
#: first. A dict, not lru_cache: the API object a network is read through is not part of
#: the key (libsumo and traci read the same facts).
_CACHE: dict[tuple[str, float, float], StaticNet] = {}
_CACHE_SIZE = 16


def build_static(net_path: str, dilate_m: float = 0.5, api: Any = None) -> StaticNet:
    """Read the loaded simulation's network through ``api`` (a SUMO API object running on
    ``net_path``; None: the libsumo module), once per process per network version."""
    key = (os.path.abspath(net_path), os.path.getmtime(net_path), dilate_m)
    hit = _CACHE.pop(key, None)
    if hit is None:
        if api is None:
            import libsumo as api
        hit = _build(key[0], dilate_m, api)
        while len(_CACHE) >= _CACHE_SIZE:
            del _CACHE[next(iter(_CACHE))]
    _CACHE[key] = hit  # (re)inserted last: the most recently used
    return hit


def _build(net_path: str, dilate_m: float, ls: Any) -> StaticNet:

    lane_edge, lane_index, lane_len = {}, {}, {}
    sidewalks: set[str] = set()
    edge_lanes: dict[str, list[tuple[int, str]]] = {}
    passenger: set[str] = set()
    side_edges: set[str] = set()
    veh_shapes: list[tuple[np.ndarray, float]] = []
    walk_polys: list[np.ndarray] = []
    speed: dict[str, float] = {}
    tls_lanes: set[str] = set()
    total_len = 0.0
    for lane in ls.lane.getIDList():
        edge = _edge_of_lane(lane)
        idx = int(lane.rsplit("_", 1)[1])
        lane_edge[lane], lane_index[lane] = edge, idx
        lane_len[lane] = ls.lane.getLength(lane)
        allowed = ls.lane.getAllowed(lane)
        shape = np.asarray(ls.lane.getShape(lane), dtype=np.float64)
        ped_only = allowed == ("pedestrian",)
        car = (not allowed) or ("passenger" in allowed)
        if is_internal(edge):
            if _WALKINGAREA.search(edge):
                walk_polys.append(shape)
            elif car:
                veh_shapes.append((shape, ls.lane.getWidth(lane)))
            continue
        edge_lanes.setdefault(edge, []).append((idx, lane))
        if ped_only:
            sidewalks.add(lane)
            side_edges.add(edge)
        if car:
            passenger.add(edge)
            veh_shapes.append((shape, ls.lane.getWidth(lane)))
            speed[edge] = max(speed.get(edge, 0.0), ls.lane.getMaxSpeed(lane))
            total_len += lane_len[lane]
    edges = sorted(edge_lanes)
    edge_from = {e: ls.edge.getFromJunction(e) for e in edges}
    edge_to = {e: ls.edge.getToJunction(e) for e in edges}
    junction_polys = []
    for j in ls.junction.getIDList():
        if not j.startswith(":"):
            junction_polys.append(np.asarray(ls.junction.getShape(j), dtype=np.float64))
    stop_lines: list[StopLineInfo] = []
    for tls in ls.trafficlight.getIDList():
        for k, links in enumerate(ls.trafficlight.getControlledLinks(tls)):
            for frm, to, via in links:
                if frm in sidewalks or _CROSSING.search(_edge_of_lane(to)) or not frm:
                    continue
                shape = np.asarray(ls.lane.getShape(frm), dtype=np.float64)
                seg = _stop_segment(shape, ls.lane.getWidth(frm))
                stop_lines.append(StopLineInfo(frm, via, to, tls, k, seg))
                tls_lanes.add(frm)
    mids = (np.array([s.xy_m.mean(axis=0) for s in stop_lines]) if stop_lines
            else np.zeros((0, 2)))
    raster = _raster(veh_shapes, junction_polys, walk_polys, dilate_m)
    return StaticNet(
        net_path=net_path, lane_edge=lane_edge, lane_index=lane_index, lane_length_m=lane_len,
        sidewalk_lanes=frozenset(sidewalks), passenger_edges=tuple(e for e in edges if e in passenger),
        sidewalk_edges=tuple(e for e in edges if e in side_edges), edge_from=edge_from,
        edge_to=edge_to, edge_lanes={e: tuple(l for _, l in sorted(v)) for e, v in edge_lanes.items()},
        edge_speed_mps=speed, stop_lines=tuple(stop_lines), stop_line_xy_m=mids,
        tls_lanes=frozenset(tls_lanes), drivable=raster, total_lane_length_m=total_len,
        edge_twins=reverse_twins({e: edge_from[e] for e in passenger},
                                 {e: edge_to[e] for e in passenger}),
    )
