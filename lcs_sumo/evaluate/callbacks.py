"""Hooks into the episode loop (:class:`lcs_sumo.evaluate.episode.Episode`).

A callback overrides only the hooks it needs; every hook is a no-op by default. The loop
calls them in a fixed order each step (``ep`` is the running Episode, read its public
attributes)::

    on_episode_start(ep)                      once, after reset (world, monitor, driver ready)
    per step:
      on_step_start(ep)                       ep.snapshot, ep.route_s_m, ep.command are set
      on_decision(ep, obs, waypoints)         decision steps only, after the driver acted
      on_control(ep, state)                   the controller's next ego state, before SUMO
      on_step_end(ep, snapshot, reason)       after simulate + monitor; ep.stop() ends here
    on_episode_end(ep, result)                once, with the EpisodeResult

``on_decision`` and ``on_control`` may return a replacement (waypoints, EgoState); None
keeps what they got. Callbacks run in list order and each sees its predecessors' changes.
A callback that needs a second opinion (DAgger: the expert labels the states a policy
visits) calls that driver on the same ``obs`` in ``on_decision``; only the returned
waypoints steer.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np

if TYPE_CHECKING:  # imported for hints only: episode imports this module
    from lcs_sumo.core.driving import Observation, Waypoints
    from lcs_sumo.core.records import EpisodeResult
    from lcs_sumo.core.snapshot import EgoState, Snapshot
    from lcs_sumo.evaluate.episode import Episode


class EpisodeCallback:
    """Base class of episode hooks; see the module doc for when each one runs."""

    def on_episode_start(self, ep: Episode) -> None:
        """The world is reset and the driver too; ep.snapshot is the first snapshot."""

    def on_step_start(self, ep: Episode) -> None:
        """A step begins from ep.snapshot (command and route progress already chosen)."""

    def on_decision(self, ep: Episode, obs: Observation, waypoints: Waypoints
                    ) -> Waypoints | None:
        """The driver (or the caller of Episode.step) decided ``waypoints`` for ``obs``;
        return other waypoints to steer with those instead."""
        return None

    def on_control(self, ep: Episode, state: EgoState) -> EgoState | None:
        """The controller produced ``state`` (the ego's next pose); return another state to
        place that one in the world instead (a perturbation)."""
        return None

    def on_step_end(self, ep: Episode, snapshot: Snapshot, reason: str | None) -> None:
        """The world stepped to ``snapshot`` and the monitor scored it (``reason``: its
        terminal infraction or None). ``ep.stop(status)`` ends the episode after this step."""

    def on_episode_end(self, ep: Episode, result: EpisodeResult) -> None:
        """The episode ended with ``result`` (the world is closed)."""


class FrameCapture(EpisodeCallback):
    """BEV frames every ``every`` steps for videos; only the newest ``max_frames`` when set.

    A frame holds the step, time [s], BEV, command, speed [m/s] and the path [m] steering
    that step; they land in ``result.meta["frames"]`` (not serialised: the runner writes it).
    """

    def __init__(self, every: int, max_frames: int | None = None):
        from collections import deque

        self.every = every
        self.frames: Any = deque(maxlen=max_frames) if max_frames is not None else []

    def on_episode_start(self, ep: Episode) -> None:
        self.frames.clear()

    def on_control(self, ep: Episode, state: EgoState) -> None:
        if ep.step_index % self.every == 0:
            snap = ep.snapshot
            self.frames.append({"step": ep.step_index, "t": snap.time_s, "bev": ep.bev(),
                                "command": int(ep.command), "speed_mps": float(snap.ego.speed_mps),
                                "path_m": np.asarray(ep.waypoints.path_m).copy()})

    def on_episode_end(self, ep: Episode, result: EpisodeResult) -> None:
        result.meta["frames"] = list(self.frames)
