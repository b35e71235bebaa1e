"""Failure media for the runner: trajectory figure and BEV video of one task."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

from lcs_sumo.core.records import EpisodeResult
from lcs_sumo.report import trajectory, video


def plot_trajectory(result: EpisodeResult, route: Any, out_path) -> Path:
    """Trajectory PNG of ``result`` on its ``RouteSpec`` (planned polyline from its plan)."""
    plan = route.plan()
    title = f"{result.route_id} ({result.town}, {result.scenario}): {result.status}, RC {result.rc:.1f}"
    return trajectory.plot_trajectory(route.net_path, plan.polyline_m, result.trace, result.infractions,
                                      out_path, title=title, events=result.events)


def write_video(frames: Sequence[dict], out_path, fps: float = 20.0) -> Path:
    """BEV video (WebM; mp4, then GIF fallback); returns the path written."""
    return video.write_video(frames, out_path, fps=fps)
