"""What the ego did on a route: lanes of the town in grey, the planned route, the driven
trace and the infractions, in SUMO network coordinates [m]."""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from pathlib import Path
from typing import Any

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from lcs_sumo.metrics.route import MetricInputError
from lcs_sumo.records import Infraction

MARGIN_M = 40.0
INFRACTION_MARKERS: dict[str, str] = {
    "collision_pedestrian": "X", "collision_vehicle": "X", "collision_layout": "X", "red_light": "s",
    "stop_sign": "s", "scenario_timeout": "D", "yield_emergency": "D", "route_deviation": "^",
    "agent_blocked": "v", "route_timeout": "P",
}


def _read_net(net: Any) -> Any:
    if not isinstance(net, (str, Path)):
        return net  # already a sumolib net
    try:
        from lcs_sumo.routes.netinfo import load_net  # per-process cache, internal lanes

        return load_net(net)
    except ImportError:
        import sumolib

        return sumolib.net.readNet(str(net), withInternal=True)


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


def plot_trajectory(net: Any, route_xy: np.ndarray, trace: dict[str, np.ndarray],
                    infractions: Iterable[Infraction], out_path, title: str = "",
                    events: Sequence[Any] = ()) -> Path:
    """PNG of one route: grey lanes, planned polyline (blue), ego trace (coloured by time),
    infraction markers by kind and, optionally, command events (``CommandOutcome``)."""
    route_xy = np.asarray(route_xy, dtype=float)
    if route_xy.ndim != 2 or route_xy.shape[1] < 2:
        raise MetricInputError(f"expected a route polyline of shape (N, 2), got {route_xy.shape}")
    x = np.asarray(trace.get("x", []), dtype=float)
    y = np.asarray(trace.get("y", []), dtype=float)
    pts = np.concatenate([route_xy[:, :2], np.stack([x, y], axis=1)]) if x.size else route_xy[:, :2]
    pts = pts[np.isfinite(pts).all(axis=1)]
    lo, hi = pts.min(axis=0) - MARGIN_M, pts.max(axis=0) + MARGIN_M
    fig = Figure(figsize=(8, 8))
    ax = fig.add_subplot(1, 1, 1)
    for s in lane_shapes(_read_net(net), (lo[0], lo[1], hi[0], hi[1])):
        ax.plot(s[:, 0], s[:, 1], color="0.75", lw=0.8, zorder=1)
    ax.plot(route_xy[:, 0], route_xy[:, 1], color="tab:blue", lw=2.5, alpha=0.6, label="planned route", zorder=2)
    ax.plot(route_xy[0, 0], route_xy[0, 1], "o", color="tab:blue", ms=7, zorder=3)
    if x.size:
        t = np.asarray(trace.get("t", np.arange(x.size)), dtype=float)
        sc = ax.scatter(x, y, c=t, cmap="autumn", s=4, zorder=4, label="ego trace")
        fig.colorbar(sc, ax=ax, shrink=0.7, label="t [s]")
    seen: set[str] = set()
    for inf in infractions:
        lab = inf.kind if inf.kind not in seen else None
        seen.add(inf.kind)
        ax.scatter([inf.x_m], [inf.y_m], marker=INFRACTION_MARKERS.get(inf.kind, "*"), s=90, color="black",
                   edgecolor="white", zorder=6, label=lab)
    for ev in events:
        if np.isfinite(getattr(ev, "x_m", np.nan)):
            ok = getattr(ev, "success", None)
            ax.scatter([ev.x_m], [ev.y_m], marker="o", s=50, zorder=5, facecolor="none",
                       edgecolor="green" if ok else ("red" if ok is False else "grey"))
    ax.set_xlim(lo[0], hi[0])
    ax.set_ylim(lo[1], hi[1])
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title(title)
    ax.legend(loc="best", fontsize=8)
    out = Path(out_path)
    out.parent.mkdir(parents=True, exist_ok=True)
    FigureCanvasAgg(fig)
    fig.savefig(out, dpi=110, bbox_inches="tight")
    return out
