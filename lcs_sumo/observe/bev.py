"""Bird's-eye-view raster of the ego's surroundings: binary uint8 channels, heading up.

The channels come from a fixed vocabulary (:data:`CHANNELS`); a :class:`BevSpec` picks an
ordered subset, usually a named preset (:data:`OBSERVATION_PRESETS`: ``v1``, the 8 channels
of the first checkpoints; ``nav``, the default, adds the ego-direction lanes and motion;
``route`` adds the planned route for ablations). Static layers (drivable area, lane
boundaries, lane headings) come from a per-town map rasterised once
(:mod:`lcs_sumo.observe.static_map`); each frame is one ``cv2.warpAffine`` crop of that map
in the ego frame plus cv2 polygons and lines for actors, drawn only for the spec's channels.
Only the read-only :class:`~lcs_sumo.core.snapshot.Snapshot` is used; the route, when the
spec draws it, is handed in with :meth:`BevRenderer.set_route`.
"""

from __future__ import annotations

import math
from pathlib import Path

import cv2
import numpy as np

from lcs_sumo.core.errors import BevSpecError
from lcs_sumo.core.snapshot import Actors, EgoState, Snapshot
from lcs_sumo.observe.bev_spec import (BEV_CHANNELS, CHANNELS, DEFAULT_CHANNELS, DEFAULT_PRESET,
                                       OBSERVATION_PRESETS, BevSpec)
from lcs_sumo.observe.static_map import (HEADING_ZERO, STATIC_CHANNELS, StaticMap,
                                         load_static_map)

__all__ = ["BEV_CHANNELS", "CHANNELS", "DEFAULT_CHANNELS", "DEFAULT_PRESET",
           "OBSERVATION_PRESETS", "BevRenderer", "BevSpec", "BevSpecError"]

_STATE_CHANNEL = {"r": "tl_red", "R": "tl_red", "u": "tl_red", "y": "tl_yellow",
                  "Y": "tl_yellow", "g": "tl_green", "G": "tl_green"}  # 'o'/'O' (off): none
_TL_CHANNELS = ("tl_red", "tl_yellow", "tl_green")
# lanes_ego_dir threshold on the heading dot product in layer code units (127 = parallel):
# half a code step, so a lane perpendicular to the ego (dot 0 up to float error) stays 0
_DOT_MIN = 0.5
_SHIFT = 2  # sub-pixel bits for actor polygons and lines
_SCALE = 1 << _SHIFT
_CORNER_L = np.array([1.0, 1.0, -1.0, -1.0])  # box corners in units of half length / width
_CORNER_W = np.array([1.0, -1.0, -1.0, 1.0])


class BevRenderer:
    """``render(snapshot) -> (C, H, W) uint8`` in {0, 255}; ``spec`` names the C channels."""

    def __init__(self, net_path: str | Path, spec: BevSpec | None = None,
                 static_map: StaticMap | None = None):
        self.spec = spec or BevSpec()
        self.static = static_map or load_static_map(net_path, self.spec.m_per_px)
        if abs(self.static.m_per_px - self.spec.m_per_px) > 1e-9:
            raise BevSpecError(f"expected a static map at {self.spec.m_per_px} m/px, got "
                               f"{self.static.m_per_px}")
        s = self.spec
        self._ch = {name: s.index(name) for name in s.channels}
        # (output index, static-map channel) for every static channel copied verbatim
        self._static_copy = [(self._ch[n], STATIC_CHANNELS.index(n))
                             for n in ("drivable", "lane_lines") if n in self._ch]
        self._heading = [STATIC_CHANNELS.index(n) for n in ("heading_cos", "heading_sin")]
        self._warp = bool(self._static_copy) or "lanes_ego_dir" in self._ch
        image = self.static.image
        if image.ndim != 3 or image.shape[2] != len(STATIC_CHANNELS) or image.dtype != np.uint8:
            raise BevSpecError(f"expected a static map image (H, W, {len(STATIC_CHANNELS)}) "
                               f"uint8, got {image.shape} {image.dtype}")
        self._map_u16 = np.ascontiguousarray(image).view(np.uint16)
        self._tl = any(n in self._ch for n in _TL_CHANNELS)
        self._ego_cache: dict[tuple[float, float], np.ndarray | None] = {}
        self._route_m: np.ndarray | None = None

    def set_route(self, polyline_m: np.ndarray | None) -> None:
        """The planned route's centreline (N, 2) [m] in network coordinates for the route
        channel (None clears it); kept until the next call."""
        if polyline_m is None:
            self._route_m = None
            return
        pts = np.asarray(polyline_m, dtype=np.float64)
        if pts.ndim != 2 or pts.shape[1] != 2 or len(pts) < 2 or not np.isfinite(pts).all():
            raise BevSpecError(f"expected a finite (N >= 2, 2) route polyline [m], got shape "
                               f"{pts.shape}")
        self._route_m = pts

    def _crop_matrix(self, x_m: float, y_m: float, yaw_rad: float) -> np.ndarray:
        """Affine map from output pixel (col, row) to static-map pixel (col, row)."""
        s, m = self.spec, self.static
        c, n = math.cos(yaw_rad), math.sin(yaw_rad)
        a = (x_m - m.x0_m) / m.m_per_px
        b = (m.y1_m - y_m) / m.m_per_px
        return np.array([[n, -c, a + c * s.ego_row - n * s.ego_col],
                         [c, n, b - n * s.ego_row - c * s.ego_col]], dtype=np.float64)

    def _crop(self, ego: EgoState) -> np.ndarray:
        """The static map in the ego frame, (H, W, 4) uint8: one nearest-neighbour
        ``cv2.warpAffine`` of the map's 4 uint8 channels viewed as 2 uint16 channels.

        Nearest neighbour copies whole elements, so the view changes no value; it keeps cv2
        on its 2-channel path, which picks the same source pixel for every output pixel as a
        crop of the drivable and lane_lines channels alone (cv2's 4-channel uint8 path rounds
        some source coordinates differently, which would move boundary pixels).
        """
        s = self.spec
        pairs = cv2.warpAffine(self._map_u16, self._crop_matrix(ego.x_m, ego.y_m, ego.yaw_rad),
                               (s.width_px, s.height_px),
                               flags=cv2.INTER_NEAREST | cv2.WARP_INVERSE_MAP,
                               borderMode=cv2.BORDER_CONSTANT, borderValue=0)
        return pairs.view(np.uint8).reshape(s.height_px, s.width_px, -1)

    def _to_px_f(self, pts_m: np.ndarray, x_m: float, y_m: float, yaw_rad: float) -> np.ndarray:
        """Network coordinates (..., 2) [m] -> output pixel (col, row) floats."""
        s = self.spec
        c, n = math.cos(yaw_rad), math.sin(yaw_rad)
        dx = pts_m[..., 0] - x_m
        dy = pts_m[..., 1] - y_m
        fwd = c * dx + n * dy
        left = -n * dx + c * dy
        return np.stack([s.ego_col - left / s.m_per_px, s.ego_row - fwd / s.m_per_px], axis=-1)

    def _to_px(self, pts_m: np.ndarray, x_m: float, y_m: float, yaw_rad: float) -> np.ndarray:
        """Network coordinates (..., 2) [m] -> output pixel (col, row) as fixed-point ints."""
        return np.round(self._to_px_f(pts_m, x_m, y_m, yaw_rad) * _SCALE).astype(np.int32)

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

    def _lanes_ego_dir(self, layer: np.ndarray, crop: np.ndarray, yaw_rad: float) -> None:
        """Mark pixels of lanes whose heading is within 90 deg of the ego's (dot > 0)."""
        hc, hs = crop[:, :, self._heading[0]], crop[:, :, self._heading[1]]
        c, n = math.cos(yaw_rad), math.sin(yaw_rad)
        # (hc - HEADING_ZERO) * cos(yaw) + (hs - HEADING_ZERO) * sin(yaw), in one cv2 pass
        dot = cv2.addWeighted(hc, c, hs, n, -HEADING_ZERO * (c + n), dtype=cv2.CV_32F)
        cv2.bitwise_and(cv2.compare(dot, _DOT_MIN, cv2.CMP_GT), cv2.compare(hc, 0, cv2.CMP_GT),
                        dst=layer)

    def _motion(self, layer: np.ndarray, groups: tuple[Actors, ...], ego: EgoState) -> None:
        """Lines from each moving actor's box centre along its heading, speed x horizon long
        (one ``cv2.polylines`` call: the same pixels as a ``cv2.line`` per actor)."""
        s = self.spec
        groups = tuple(g for g in groups if len(g))
        if not groups:
            return
        speed = np.concatenate([np.asarray(g.speed_mps, dtype=np.float64) for g in groups])
        moving = speed > s.motion_min_speed_mps
        if not moving.any():
            return
        xy = np.concatenate([np.asarray(g.xy_m, dtype=np.float64) for g in groups])[moving]
        rel = np.concatenate([np.asarray(g.yaw_rad, dtype=np.float64)
                              for g in groups])[moving] - ego.yaw_rad
        reach_px = speed[moving] * (s.motion_horizon_s / s.m_per_px)
        c, n = math.cos(ego.yaw_rad), math.sin(ego.yaw_rad)
        dx, dy = xy[:, 0] - ego.x_m, xy[:, 1] - ego.y_m
        col = s.ego_col - (c * dy - n * dx) / s.m_per_px  # left -> columns decrease
        row = s.ego_row - (c * dx + n * dy) / s.m_per_px  # forward -> rows decrease
        ends = np.empty((len(col), 2, 2), dtype=np.float64)  # (line, start/end, col/row)
        ends[:, 0, 0], ends[:, 0, 1] = col, row
        ends[:, 1, 0] = col - reach_px * np.sin(rel)
        ends[:, 1, 1] = row - reach_px * np.cos(rel)
        pad = reach_px + s.motion_px
        seen = ((col + pad > 0) & (col - pad < s.width_px)
                & (row + pad > 0) & (row - pad < s.height_px))
        if seen.any():
            fixed = np.round(ends[seen] * _SCALE).astype(np.int32)
            cv2.polylines(layer, fixed, False, 255, thickness=s.motion_px,
                          lineType=cv2.LINE_8, shift=_SHIFT)

    def _route(self, layer: np.ndarray, ego: EgoState) -> None:
        """The route centreline ``route_width_m`` wide; only the parts near the view."""
        if self._route_m is None:
            raise BevSpecError("the BEV spec draws 'route' but no route is set; call "
                               "BevRenderer.set_route(polyline_m) first")
        s, pts = self.spec, self._route_m
        a, d = pts[:-1], np.diff(pts, axis=0)
        rel = np.array([ego.x_m, ego.y_m]) - a
        t = np.clip((rel * d).sum(axis=1) / np.maximum((d * d).sum(axis=1), 1e-12), 0.0, 1.0)
        gap = np.hypot(*(rel - t[:, None] * d).T)  # ego to each segment [m]
        seg = gap < s.view_radius_m + s.route_width_m
        if not seg.any():
            return
        near = np.zeros(len(pts), dtype=bool)
        near[:-1] |= seg
        near[1:] |= seg
        idx = np.flatnonzero(near)
        runs = np.split(idx, np.flatnonzero(np.diff(idx) > 1) + 1)
        px = self._to_px(pts, ego.x_m, ego.y_m, ego.yaw_rad)
        thick = max(1, int(round(s.route_width_m / s.m_per_px)))
        cv2.polylines(layer, [px[r] for r in runs if len(r) >= 2], False, 255, thickness=thick,
                      lineType=cv2.LINE_8, shift=_SHIFT)

    def render(self, snapshot: Snapshot) -> np.ndarray:
        """Rasterise one snapshot -> (C, H, W) uint8, values 0 or 255, channels per spec."""
        s, ego, ch = self.spec, snapshot.ego, self._ch
        out = np.zeros(s.shape, dtype=np.uint8)
        if self._warp:
            crop = self._crop(ego)
            for idx, k in self._static_copy:
                out[idx] = crop[:, :, k]
            if "lanes_ego_dir" in ch:
                self._lanes_ego_dir(out[ch["lanes_ego_dir"]], crop, ego.yaw_rad)
        v, p = snapshot.vehicles, snapshot.persons
        if "vehicles" in ch:
            self._boxes(out[ch["vehicles"]], v.xy_m, v.yaw_rad, v.length_m, v.width_m, ego)
        if "motion" in ch:
            self._motion(out[ch["motion"]], (v, p), ego)
        if "pedestrians" in ch:
            self._boxes(out[ch["pedestrians"]], p.xy_m, p.yaw_rad, p.length_m, p.width_m, ego,
                        s.min_person_m)
        if self._tl and snapshot.stop_lines:
            segs = self._to_px(np.array([line.xy_m for line in snapshot.stop_lines],
                                        dtype=np.float64), ego.x_m, ego.y_m, ego.yaw_rad)
            for line, seg in zip(snapshot.stop_lines, segs.tolist()):
                name = _STATE_CHANNEL.get(line.state)
                if name in ch:
                    cv2.line(out[ch[name]], seg[0], seg[1], 255,
                             thickness=s.stop_line_px, lineType=cv2.LINE_8, shift=_SHIFT)
        if "route" in ch:
            self._route(out[ch["route"]], ego)
        if "ego" in ch:
            self._ego(out[ch["ego"]], snapshot)
        return out

    def _ego(self, layer: np.ndarray, snapshot: Snapshot) -> None:
        """The ego box: the cached pixels, or drawn at the pose when the cache declined."""
        ego_polys = self._ego_polys(snapshot.ego_length_m, snapshot.ego_width_m)
        if ego_polys is not None:
            self._fill(layer, ego_polys)
            return
        ego = snapshot.ego
        centre_fwd = snapshot.ego_length_m / 2.0 - self.spec.ego_rear_overhang_m
        c, n = math.cos(ego.yaw_rad), math.sin(ego.yaw_rad)
        self._boxes(layer, np.array([[ego.x_m + centre_fwd * c, ego.y_m + centre_fwd * n]]),
                    np.array([ego.yaw_rad]), np.array([snapshot.ego_length_m]),
                    np.array([snapshot.ego_width_m]), ego)
