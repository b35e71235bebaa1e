"""Bird's-eye-view raster of the ego's surroundings: 8 binary uint8 channels, heading up.

Static layers (drivable area, lane boundaries) come from a per-town map rasterised once
(:mod:`lcs_sumo.observe.static_map`); each frame is one ``cv2.warpAffine`` crop of that map
in the ego frame plus ``cv2.fillConvexPoly`` for actors. Only the read-only
:class:`~lcs_sumo.core.snapshot.Snapshot` is used. No route is drawn.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np

from lcs_sumo.core.driving import ObservationSpec
from lcs_sumo.core.errors import BevSpecError
from lcs_sumo.observe.static_map import STATIC_CHANNELS, StaticMap, load_static_map
from lcs_sumo.core.snapshot import EgoState, Snapshot
from lcs_sumo.core.vehicle import EGO_VEHICLE

BEV_CHANNELS = ("drivable", "lane_lines", "vehicles", "pedestrians", "tl_red", "tl_yellow",
                "tl_green", "ego")
_STATE_CHANNEL = {"r": "tl_red", "R": "tl_red", "u": "tl_red", "y": "tl_yellow",
                  "Y": "tl_yellow", "g": "tl_green", "G": "tl_green"}  # 'o'/'O' (off): none
_SHIFT = 2  # sub-pixel bits for actor polygons
_SCALE = 1 << _SHIFT
_CORNER_L = np.array([1.0, 1.0, -1.0, -1.0])  # box corners in units of half length / width
_CORNER_W = np.array([1.0, -1.0, -1.0, 1.0])


@dataclass(frozen=True)
class BevSpec:
    """Shape and geometry of the raster (docs/ARCHITECTURE.md, Observation).

    height_px x width_px pixels of m_per_px [m/px]; the ego's rear-axle centre is the centre
    of pixel (ego_row, ego_col); heading points up (row decreasing), left is col decreasing.
    Defaults: 96 x 96 at 0.5 m/px, ego at row 84, col 48 -> 42 m ahead, 6 m behind, 24 m to
    each side. The ego box is drawn from ``Snapshot.ego_length_m``/``ego_width_m`` with its
    rear edge ``ego_rear_overhang_m`` [m] behind the rear axle. Persons are drawn at least
    ``min_person_m`` [m] on a side so that they span 2 pixels; stop lines are
    ``stop_line_px`` thick.
    """

    height_px: int = 96
    width_px: int = 96
    m_per_px: float = 0.5
    ego_row: int = 84
    ego_col: int = 48
    channels: tuple[str, ...] = BEV_CHANNELS
    ego_rear_overhang_m: float = EGO_VEHICLE.rear_overhang_m
    min_person_m: float = 1.0
    stop_line_px: int = 2

    def __post_init__(self) -> None:
        if self.channels != BEV_CHANNELS:
            raise BevSpecError(f"expected channels {BEV_CHANNELS}, got {self.channels}")
        if not (self.height_px > 0 and self.width_px > 0 and self.m_per_px > 0):
            raise BevSpecError(
                f"expected positive size and resolution, got {self.height_px}x{self.width_px} "
                f"px at {self.m_per_px} m/px")
        if not (0 <= self.ego_row < self.height_px and 0 <= self.ego_col < self.width_px):
            raise BevSpecError(f"expected the ego pixel inside the raster, got "
                               f"({self.ego_row}, {self.ego_col})")

    @property
    def shape(self) -> tuple[int, int, int]:
        return (len(self.channels), self.height_px, self.width_px)

    @property
    def dtype(self) -> np.dtype:
        return np.dtype(np.uint8)

    def observation(self) -> ObservationSpec:
        """The observation spec a policy must declare to read this raster."""
        return ObservationSpec(tuple(self.channels), (self.height_px, self.width_px),
                               float(self.m_per_px))

    def index(self, channel: str) -> int:
        """Channel index by name."""
        return self.channels.index(channel)

    @property
    def view_radius_m(self) -> float:
        """Distance [m] from the ego pixel to the farthest raster corner."""
        rows = max(self.ego_row, self.height_px - 1 - self.ego_row) + 1
        cols = max(self.ego_col, self.width_px - 1 - self.ego_col) + 1
        return math.hypot(rows, cols) * self.m_per_px


class BevRenderer:
    """``render(snapshot) -> (8, H, W) uint8`` in {0, 255}; ``spec`` describes the output."""

    def __init__(self, net_path: str | Path, spec: BevSpec | None = None,
                 static_map: StaticMap | None = None):
        self.spec = spec or BevSpec()
        self.static = static_map or load_static_map(net_path, self.spec.m_per_px)
        if abs(self.static.m_per_px - self.spec.m_per_px) > 1e-9:
            raise BevSpecError(f"expected a static map at {self.spec.m_per_px} m/px, got "
                               f"{self.static.m_per_px}")
        s = self.spec
        self._ch = {name: s.index(name) for name in s.channels}
        self._static_idx = [self._ch[n] for n in STATIC_CHANNELS]
        self._ego_cache: dict[tuple[float, float], np.ndarray | None] = {}

    def _crop_matrix(self, x_m: float, y_m: float, yaw_rad: float) -> np.ndarray:
        """Affine map from output pixel (col, row) to static-map pixel (col, row)."""
        s, m = self.spec, self.static
        c, n = math.cos(yaw_rad), math.sin(yaw_rad)
        a = (x_m - m.x0_m) / m.m_per_px
        b = (m.y1_m - y_m) / m.m_per_px
        return np.array([[n, -c, a + c * s.ego_row - n * s.ego_col],
                         [c, n, b - n * s.ego_row - c * s.ego_col]], dtype=np.float64)

    def _to_px(self, pts_m: np.ndarray, x_m: float, y_m: float, yaw_rad: float) -> np.ndarray:
        """Network coordinates (..., 2) [m] -> output pixel (col, row) as fixed-point ints."""
        s = self.spec
        c, n = math.cos(yaw_rad), math.sin(yaw_rad)
        dx = pts_m[..., 0] - x_m
        dy = pts_m[..., 1] - y_m
        fwd = c * dx + n * dy
        left = -n * dx + c * dy
        col = s.ego_col - left / s.m_per_px
        row = s.ego_row - fwd / s.m_per_px
        return np.round(np.stack([col, row], axis=-1) * _SCALE).astype(np.int32)

    def _box_px(self, xy_m: np.ndarray, yaw_rad: np.ndarray, length_m: np.ndarray,
                width_m: np.ndarray, ego, min_side_m: float = 0.0) -> np.ndarray | None:
        """Corners (K, 4, 2) of the oriented boxes in view, in fixed-point output pixels
        (col, row) before rounding; None when no box is in view."""
        if len(xy_m) == 0:
            return None
        s = self.spec
        c, n = math.cos(ego.yaw_rad), math.sin(ego.yaw_rad)
        xy = np.asarray(xy_m, dtype=np.float64)
        dx, dy = xy[:, 0] - ego.x_m, xy[:, 1] - ego.y_m
        fwd, left = c * dx + n * dy, -n * dx + c * dy
        half_l = np.maximum(np.asarray(length_m, dtype=np.float64), min_side_m) * 0.5
        half_w = np.maximum(np.asarray(width_m, dtype=np.float64), min_side_m) * 0.5
        reach = np.hypot(half_l, half_w)
        near = ((fwd - reach < s.ego_row * s.m_per_px + s.m_per_px)
                & (fwd + reach > (s.ego_row - s.height_px) * s.m_per_px)
                & (np.abs(left) - reach < max(s.ego_col, s.width_px - s.ego_col) * s.m_per_px))
        if not near.any():
            return None
        rel = np.asarray(yaw_rad, dtype=np.float64)[near] - ego.yaw_rad
        ca, sa = np.cos(rel)[:, None], np.sin(rel)[:, None]
        corner_l = half_l[near][:, None] * _CORNER_L
        corner_w = half_w[near][:, None] * _CORNER_W
        scale = _SCALE / s.m_per_px
        pts = np.empty((len(rel), 4, 2), dtype=np.float64)
        pts[..., 0] = ((s.ego_col - left[near][:, None] / s.m_per_px) * _SCALE
                       - (sa * corner_l + ca * corner_w) * scale)
        pts[..., 1] = ((s.ego_row - fwd[near][:, None] / s.m_per_px) * _SCALE
                       - (ca * corner_l - sa * corner_w) * scale)
        return pts

    def _boxes(self, layer: np.ndarray, xy_m: np.ndarray, yaw_rad: np.ndarray,
               length_m: np.ndarray, width_m: np.ndarray, ego, min_side_m: float = 0.0) -> None:
        """Fill oriented boxes (centres (N, 2) [m], yaw [rad], sizes [m]) into ``layer``."""
        pts = self._box_px(xy_m, yaw_rad, length_m, width_m, ego, min_side_m)
        if pts is not None:
            self._fill(layer, np.rint(pts).astype(np.int32))

    @staticmethod
    def _fill(layer: np.ndarray, polys: np.ndarray) -> None:
        for poly in polys:
            cv2.fillConvexPoly(layer, poly, 255, lineType=cv2.LINE_8, shift=_SHIFT)

    def _ego_polys(self, length_m: float, width_m: float) -> np.ndarray | None:
        """The ego box's pixels, the same in every frame (heading up at the ego pixel):
        computed once per ego size at the origin pose, where the frame change is exact.
        None (draw it per frame) if a corner lies within 1e-6 fixed-point px of a rounding
        boundary, where a pose's float error could round it differently."""
        key = (length_m, width_m)
        if key not in self._ego_cache:
            centre_fwd = length_m / 2.0 - self.spec.ego_rear_overhang_m
            origin = EgoState(0.0, 0.0, 0.0, 0.0)
            pts = self._box_px(np.array([[centre_fwd, 0.0]]), np.array([0.0]),
                               np.array([length_m]), np.array([width_m]), origin)
            safe = pts is not None and np.abs(pts - np.floor(pts) - 0.5).min() > 1e-6
            self._ego_cache[key] = np.rint(pts).astype(np.int32) if safe else None
        return self._ego_cache[key]

    def render(self, snapshot: Snapshot) -> np.ndarray:
        """Rasterise one snapshot -> (8, H, W) uint8, values 0 or 255."""
        s, ego = self.spec, snapshot.ego
        out = np.zeros(s.shape, dtype=np.uint8)
        crop = cv2.warpAffine(self.static.image, self._crop_matrix(ego.x_m, ego.y_m, ego.yaw_rad),
                              (s.width_px, s.height_px),
                              flags=cv2.INTER_NEAREST | cv2.WARP_INVERSE_MAP,
                              borderMode=cv2.BORDER_CONSTANT, borderValue=0)
        for k, idx in enumerate(self._static_idx):
            out[idx] = crop[:, :, k]
        v, p = snapshot.vehicles, snapshot.persons
        self._boxes(out[self._ch["vehicles"]], v.xy_m, v.yaw_rad, v.length_m, v.width_m, ego)
        self._boxes(out[self._ch["pedestrians"]], p.xy_m, p.yaw_rad, p.length_m, p.width_m, ego,
                    s.min_person_m)
        if snapshot.stop_lines:
            segs = self._to_px(np.array([line.xy_m for line in snapshot.stop_lines],
                                        dtype=np.float64), ego.x_m, ego.y_m, ego.yaw_rad)
            for line, seg in zip(snapshot.stop_lines, segs.tolist()):
                name = _STATE_CHANNEL.get(line.state)
                if name is not None:
                    cv2.line(out[self._ch[name]], seg[0], seg[1], 255,
                             thickness=s.stop_line_px, lineType=cv2.LINE_8, shift=_SHIFT)
        ego_polys = self._ego_polys(snapshot.ego_length_m, snapshot.ego_width_m)
        if ego_polys is not None:
            self._fill(out[self._ch["ego"]], ego_polys)
        else:
            centre_fwd = snapshot.ego_length_m / 2.0 - s.ego_rear_overhang_m
            c, n = math.cos(ego.yaw_rad), math.sin(ego.yaw_rad)
            self._boxes(out[self._ch["ego"]],
                        np.array([[ego.x_m + centre_fwd * c, ego.y_m + centre_fwd * n]]),
                        np.array([ego.yaw_rad]), np.array([snapshot.ego_length_m]),
                        np.array([snapshot.ego_width_m]), ego)
        return out
