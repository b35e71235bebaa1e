"""Per-plan precomputation for the expert: headings, curvature speed profile, junction spans.

Built once per route (a few ms) so that each decision only indexes arrays.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

#: Node types that SUMO controls with a traffic light.
_TLS_TYPES = ("traffic_light", "traffic_light_right_on_red", "traffic_light_unregulated")


@dataclass(frozen=True)
class JunctionSpan:
    """Where the planned path is inside a junction: s_entry_m..s_exit_m [m] along the plan;
    in_edge/out_edge the normal edges before and after; signalised when a traffic light
    controls the node."""

    s_entry_m: float
    s_exit_m: float
    in_edge: str
    out_edge: str
    node_id: str = ""
    signalised: bool = False


@dataclass(frozen=True)
class ProfileParams:
    """Speed profile: speed_cap_mps [m/s] overall cap, junction_cap_mps [m/s] inside
    junctions, a_lat_mps2 [m/s^2] allowed lateral acceleration in curves, decel_mps2 [m/s^2]
    comfortable deceleration used to slow down ahead of curves, smooth_m [m] curvature
    smoothing window, min_speed_mps [m/s] floor of the profile, max_curvature_1pm [1/m]:
    sharper corners of the centreline are rounded (the car's turning circle is ~3.9 m)."""

    speed_cap_mps: float = 13.9
    junction_cap_mps: float = 9.0
    a_lat_mps2: float = 2.0
    decel_mps2: float = 1.5
    smooth_m: int = 5
    min_speed_mps: float = 2.5
    max_curvature_1pm: float = 0.2


def menger_curvature(p: np.ndarray) -> np.ndarray:
    """Unsigned curvature [1/m] at each interior point of a polyline (0 at the ends)."""
    a, b, c = p[:-2], p[1:-1], p[2:]
    cross = (b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (c[:, 0] - a[:, 0])
    den = (np.hypot(*(b - a).T) * np.hypot(*(c - b).T) * np.hypot(*(c - a).T))
    k = 2.0 * np.abs(cross) / np.maximum(den, 1e-9)
    return np.concatenate([[0.0], k, [0.0]])


def smooth_corners(poly_m: np.ndarray, max_curvature_1pm: float, iters: int = 300,
                   grow: int = 2) -> np.ndarray:
    """Round the corners of a 1 m polyline sharper than max_curvature_1pm [1/m] by local
    Laplacian smoothing (corners are cut toward their inside); the rest is untouched."""
    p = poly_m.copy()
    if len(p) < 5:
        return p
    kernel = np.ones(2 * grow + 1)
    for _ in range(iters):
        bad = menger_curvature(p) > max_curvature_1pm
        if not bad.any():
            break
        m = np.convolve(bad.astype(float), kernel, mode="same") > 0
        m[0] = m[-1] = False
        q = p.copy()
        q[1:-1] = 0.5 * p[1:-1] + 0.25 * (p[:-2] + p[2:])
        p[m] = q[m]
    return p


class PlanView:
    """Arrays along a RoutePlan's polyline (1 m resolution), plus its junction spans.

    poly_m (N, 2), s_m (N,), heading_rad (N,), curvature_1pm (N,) [1/m], v_max_mps (N,) the
    speed profile after curvature, limits and look-ahead braking; junctions: list of
    :class:`JunctionSpan`. ``net`` (sumolib) is optional: without it speed limits are the cap
    and every junction counts as unsignalised.
    """

    def __init__(self, plan: Any, net: Any = None, params: ProfileParams | None = None):
        self.plan = plan
        self.params = p = params or ProfileParams()
        self.poly_m = np.asarray(plan.polyline_m, dtype=np.float64)
        self.s_m = np.asarray(plan.s_m, dtype=np.float64)
        if self.poly_m.ndim != 2 or self.poly_m.shape[1] != 2 or len(self.poly_m) < 2:
            raise ValueError(f"expected a plan polyline of shape (N>=2, 2), got {self.poly_m.shape}")
        self.poly_m = smooth_corners(self.poly_m, p.max_curvature_1pm)
        self.length_m = float(self.s_m[-1])
        d = np.diff(self.poly_m, axis=0)
        head = np.arctan2(d[:, 1], d[:, 0])
        self.heading_rad = np.concatenate([head, head[-1:]])
        self.curvature_1pm = self._curvature(head, np.hypot(d[:, 0], d[:, 1]), p.smooth_m)
        self.junctions = self._junctions(plan, net)
        self.v_max_mps = self._profile(plan, net)

    @staticmethod
    def _curvature(head: np.ndarray, seg_m: np.ndarray, smooth_m: int) -> np.ndarray:
        dh = np.diff(np.unwrap(head))
        ds = np.maximum(0.5 * (seg_m[1:] + seg_m[:-1]), 1e-3)
        k = np.concatenate([[0.0], dh / ds, [0.0]])
        if smooth_m > 1 and len(k) > smooth_m:
            k = np.convolve(k, np.ones(smooth_m) / smooth_m, mode="same")
        return k

    def _junctions(self, plan: Any, net: Any) -> list[JunctionSpan]:
        steps = [st for st in plan.lanes if not str(st.edge_id).startswith(":")]
        spans: list[JunctionSpan] = []
        for a, b in zip(steps[:-1], steps[1:]):
            if a.edge_id == b.edge_id:
                continue  # a lane change within an edge, not a junction
            node_id, signalised = "", False
            if net is not None:
                try:
                    node = net.getEdge(a.edge_id).getToNode()
                    node_id, signalised = node.getID(), node.getType() in _TLS_TYPES
                except Exception:  # an edge the net lacks: keep the conservative default
                    pass
            spans.append(JunctionSpan(float(a.s_end_m), float(max(b.s_start_m, a.s_end_m)),
                                      a.edge_id, b.edge_id, node_id, signalised))
        if steps and net is not None:  # the route ends at a junction: stop there for red
            last = steps[-1]
            try:
                node = net.getEdge(last.edge_id).getToNode()
                if node.getType() in _TLS_TYPES:
                    spans.append(JunctionSpan(float(last.s_end_m), float(last.s_end_m) + 10.0,
                                              last.edge_id, "", node.getID(), True))
            except Exception:
                pass
        return spans

    def _limits(self, plan: Any, net: Any) -> np.ndarray:
        p = self.params
        lim = np.full(len(self.s_m), p.speed_cap_mps)
        if net is not None:
            for st in plan.lanes:
                if str(st.edge_id).startswith(":"):
                    continue
                try:
                    v = float(net.getEdge(st.edge_id).getLane(int(st.lane_index)).getSpeed())
                except Exception:
                    continue
                m = (self.s_m >= st.s_start_m) & (self.s_m <= st.s_end_m)
                lim[m] = np.minimum(lim[m], v)
        for j in self.junctions:
            if not j.out_edge:
                continue
            m = (self.s_m >= j.s_entry_m - 1.0) & (self.s_m <= j.s_exit_m + 1.0)
            lim[m] = np.minimum(lim[m], p.junction_cap_mps)
        return np.minimum(lim, p.speed_cap_mps)

    def _profile(self, plan: Any, net: Any) -> np.ndarray:
        p = self.params
        v_curve = np.sqrt(p.a_lat_mps2 / np.maximum(np.abs(self.curvature_1pm), 1e-4))
        v = np.maximum(np.minimum(self._limits(plan, net), v_curve), p.min_speed_mps)
        ds = np.diff(self.s_m)
        out = v.copy()
        for i in range(len(out) - 2, -1, -1):  # brake ahead of curves at decel_mps2
            out[i] = min(out[i], math.sqrt(out[i + 1] ** 2 + 2.0 * p.decel_mps2 * ds[i]))
        return out

    def index_at(self, s_m: float) -> int:
        """Index of the polyline point at or before arc length s [m] (clipped)."""
        return int(np.clip(np.searchsorted(self.s_m, s_m, side="right") - 1, 0, len(self.s_m) - 1))

    def v_des_ahead(self, s_m: float, n_m: int) -> np.ndarray:
        """Desired speed [m/s] per metre from s [m] over n_m metres (held past the end)."""
        q = s_m + np.arange(n_m, dtype=np.float64)
        return np.interp(q, self.s_m, self.v_max_mps)
