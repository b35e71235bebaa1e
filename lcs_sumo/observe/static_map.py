"""Static BEV layers of one town, rasterised once at the BEV's resolution (Roach's pattern).

The map image is north-up: pixel (row, col) has its centre at network coordinates
(x0 + col * m_per_px, y1 - row * m_per_px). sumolib returns shapes in network coordinates,
i.e. already shifted by netconvert's location offset, the same frame libsumo reports, so no
offset is applied. Besides the binary drivable area and lane boundaries, two heading layers
encode the travel direction of every normal car lane (:func:`encode_heading`), so a frame can
tell the ego's own lanes from oncoming ones with one lookup per pixel. Loading is a pure
function of (file, mtime, resolution) cached with ``functools.lru_cache``, so every renderer
for a town in a process shares one read-only map.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np

from lcs_sumo.core.errors import NetworkError

STATIC_CHANNELS = ("drivable", "lane_lines", "heading_cos", "heading_sin")
MAX_MAP_PX = 16384  # per side: 8.2 km at 0.5 m/px
SHIFT = 3  # sub-pixel bits for cv2 drawing
LANE_LINE_PX = 2  # a 1 px line breaks up under the nearest-neighbour rotated crop
_SCALE = 1 << SHIFT
HEADING_ZERO = 128  # heading-layer value of a zero cosine/sine; 0 = no lane
HEADING_HALF = 127  # heading-layer value step from a zero to a unit cosine/sine


def encode_heading(yaw_rad: np.ndarray) -> np.ndarray:
    """Lane heading(s) [rad] -> (..., 2) uint8 (cos, sin) layer values in 1..255.

    Each component c in [-1, 1] is stored as 1 + round(127 * (c + 1)), so 0 stays free for
    "no lane" and ``value - HEADING_ZERO`` is proportional to the component.
    """
    yaw = np.asarray(yaw_rad, dtype=np.float64)
    cs = np.stack([np.cos(yaw), np.sin(yaw)], axis=-1)
    return (1 + np.round(HEADING_HALF * (cs + 1.0))).astype(np.uint8)


@dataclass(frozen=True)
class StaticMap:
    """North-up raster of the static channels: ``image`` (H, W, 4) uint8, read-only.

    Channels as :data:`STATIC_CHANNELS`: drivable and lane_lines are 0/255; heading_cos and
    heading_sin hold the travel direction of the normal car lane covering the pixel
    (:func:`encode_heading`), 0 off those lanes.

    x0_m, y1_m: network coordinates [m] of the centre of pixel (0, 0); m_per_px [m/px].
    """

    image: np.ndarray
    x0_m: float
    y1_m: float
    m_per_px: float
    net_path: str

    def world_to_px(self, xy_m: np.ndarray) -> np.ndarray:
        """Network coordinates (N, 2) [m] -> map pixel (col, row) floats."""
        xy = np.asarray(xy_m, dtype=np.float64)
        return np.stack([(xy[..., 0] - self.x0_m) / self.m_per_px,
                         (self.y1_m - xy[..., 1]) / self.m_per_px], axis=-1)


def _offset_polyline(pts: np.ndarray, offset_m: float) -> np.ndarray:
    """Shift a polyline (N, 2) sideways by ``offset_m`` [m] (left positive), vertex normals."""
    d = np.diff(pts, axis=0)
    n = np.linalg.norm(d, axis=1, keepdims=True)
    d = d / np.maximum(n, 1e-9)
    seg_normal = np.stack([-d[:, 1], d[:, 0]], axis=1)
    normal = np.empty_like(pts)
    normal[0], normal[-1] = seg_normal[0], seg_normal[-1]
    if len(pts) > 2:
        mid = seg_normal[:-1] + seg_normal[1:]
        mid /= np.maximum(np.linalg.norm(mid, axis=1, keepdims=True), 1e-9)
        normal[1:-1] = mid
    return pts + offset_m * normal


def _car_lanes(net) -> tuple[list, list]:
    """(normal, internal) lanes that allow passenger cars."""
    normal, internal = [], []
    for edge in net.getEdges(withInternal=True):
        target = internal if edge.getFunction() == "internal" else normal
        if edge.getFunction() not in ("", "normal", "internal"):
            continue  # connectors, crossings, walking areas
        target.extend(lane for lane in edge.getLanes() if lane.allows("passenger"))
    return normal, internal


def _junction_shapes(net, car_lanes: list) -> list[np.ndarray]:
    """Polygons of junctions that a car lane enters or leaves."""
    nodes = {}
    for lane in car_lanes:
        edge = lane.getEdge()
        for node in (edge.getFromNode(), edge.getToNode()):
            nodes[node.getID()] = node
    shapes = []
    for node_id in sorted(nodes):
        shape = nodes[node_id].getShape()
        if shape is not None and len(shape) >= 3:
            shapes.append(np.asarray(shape, dtype=np.float64)[:, :2])
    return shapes


def rasterise_net(net_path: str | Path, m_per_px: float, margin_m: float = 60.0) -> StaticMap:
    """Read a SUMO network and draw the drivable area and the car-lane boundaries."""
    import sumolib  # lazy: the package imports without SUMO tools

    path = Path(net_path)
    if not path.is_file():
        raise NetworkError(f"expected a SUMO .net.xml file, got missing path '{path}'")
    try:
        net = sumolib.net.readNet(str(path), withInternal=True)
    except Exception as exc:  # sumolib raises bare exceptions on bad XML
        raise NetworkError(f"expected a readable SUMO network at '{path}', got {exc}") from exc
    normal, internal = _car_lanes(net)
    if not normal:
        raise NetworkError(f"expected lanes that allow passenger cars in '{path}', got none")
    lane_shapes = [(np.asarray(l.getShape(), dtype=np.float64)[:, :2], l.getWidth())
                   for l in normal + internal]
    junctions = _junction_shapes(net, normal)
    all_pts = np.concatenate([s for s, _ in lane_shapes] + junctions, axis=0)
    (bx0, by0), (bx1, by1) = net.getBBoxXY()
    x0 = min(all_pts[:, 0].min(), bx0) - margin_m
    x1 = max(all_pts[:, 0].max(), bx1) + margin_m
    y0 = min(all_pts[:, 1].min(), by0) - margin_m
    y1 = max(all_pts[:, 1].max(), by1) + margin_m
    w_px = int(np.ceil((x1 - x0) / m_per_px)) + 1
    h_px = int(np.ceil((y1 - y0) / m_per_px)) + 1
    if max(w_px, h_px) > MAX_MAP_PX:
        raise NetworkError(
            f"expected a network under {MAX_MAP_PX * m_per_px:.0f} m per side, got "
            f"{x1 - x0:.0f} x {y1 - y0:.0f} m in '{path}'")
    smap = StaticMap(np.zeros((h_px, w_px, len(STATIC_CHANNELS)), np.uint8), float(x0), float(y1),
                     float(m_per_px), str(path))
    drivable = np.zeros((h_px, w_px), np.uint8)
    lines = np.zeros((h_px, w_px), np.uint8)

    def px(pts: np.ndarray) -> np.ndarray:
        return np.round(smap.world_to_px(pts) * _SCALE).astype(np.int32)

    for poly in junctions:
        cv2.fillPoly(drivable, [px(poly)], 255, lineType=cv2.LINE_8, shift=SHIFT)
    for pts, width_m in lane_shapes:
        if len(pts) < 2:
            continue
        thick = max(1, int(round(width_m / m_per_px)))
        cv2.polylines(drivable, [px(pts)], False, 255, thickness=thick, lineType=cv2.LINE_8,
                      shift=SHIFT)
    for lane in normal:
        pts = np.asarray(lane.getShape(), dtype=np.float64)[:, :2]
        if len(pts) < 2:
            continue
        half = lane.getWidth() / 2.0
        for side in (-half, half):
            cv2.polylines(lines, [px(_offset_polyline(pts, side))], False, 255,
                          thickness=LANE_LINE_PX,
                          lineType=cv2.LINE_8, shift=SHIFT)
    heading = _heading_layers((h_px, w_px), normal, px, m_per_px)
    image = np.ascontiguousarray(np.concatenate([np.stack([drivable, lines], axis=-1), heading],
                                                axis=-1))
    image.setflags(write=False)
    return StaticMap(image, smap.x0_m, smap.y1_m, smap.m_per_px, smap.net_path)


def _heading_layers(hw_px: tuple[int, int], lanes: list, px, m_per_px: float) -> np.ndarray:
    """(H, W, 2) heading layers: each lane segment drawn lane-width thick in its heading's
    (cos, sin) code; where lanes overlap, the one drawn last (sorted by lane id) wins."""
    heading = np.zeros((*hw_px, 2), np.uint8)
    for lane in sorted(lanes, key=lambda l: l.getID()):
        pts = np.asarray(lane.getShape(), dtype=np.float64)[:, :2]
        d = np.diff(pts, axis=0)
        keep = np.hypot(d[:, 0], d[:, 1]) > 1e-6
        if not keep.any():
            continue
        codes = encode_heading(np.arctan2(d[keep, 1], d[keep, 0])).tolist()
        ends = px(pts)
        thick = max(1, int(round(lane.getWidth() / m_per_px)))
        for i, (hc, hs) in zip(np.flatnonzero(keep).tolist(), codes):
            cv2.line(heading, ends[i].tolist(), ends[i + 1].tolist(), (hc, hs), thickness=thick,
                     lineType=cv2.LINE_8, shift=SHIFT)
    return heading


@functools.lru_cache(maxsize=8)
def _load_cached(resolved: str, mtime_ns: int, m_per_px: float) -> StaticMap:
    return rasterise_net(resolved, m_per_px)


def load_static_map(net_path: str | Path, m_per_px: float) -> StaticMap:
    """The town's static map, rasterised on first use in this process and shared after.

    Keyed by the resolved path, the file's mtime and the resolution, so a rebuilt network is
    rasterised again.
    """
    path = Path(net_path)
    if not path.is_file():
        raise NetworkError(f"expected a SUMO .net.xml file, got missing path '{path}'")
    resolved = path.resolve()
    return _load_cached(str(resolved), resolved.stat().st_mtime_ns, float(m_per_px))
