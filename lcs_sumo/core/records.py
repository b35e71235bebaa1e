"""What one closed-loop episode produces, shared by world, evaluate, metrics and report.

A record is plain data: JSON-able fields plus a per-step trace of numpy arrays.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field
from typing import Any

import numpy as np

#: Infraction kinds. Penalised (a Bench2Drive penalty factor each):
PENALTY_KINDS: tuple[str, ...] = (
    "collision_pedestrian",
    "collision_vehicle",
    "collision_layout",
    "red_light",
    "stop_sign",
    "scenario_timeout",
    "yield_emergency",
)
#: End a route (status Failed).
TERMINAL_KINDS: tuple[str, ...] = ("route_deviation", "agent_blocked", "route_timeout")
#: Lane infractions: fail Success, no factor of their own (wrong-way driving costs DS through
#: the outside-route-lanes share, like Bench2Drive's outside_route_lanes entry).
LANE_KINDS: tuple[str, ...] = ("wrong_way",)
#: Information only: counted, no effect on DS or Success (a movement through a lane pair
#: without a connection; CARLA has no such test).
INFO_KINDS: tuple[str, ...] = ("unconnected_movement",)
INFRACTION_KINDS: tuple[str, ...] = PENALTY_KINDS + TERMINAL_KINDS + LANE_KINDS + INFO_KINDS

#: Trace columns, one value per simulation step.
TRACE_COLUMNS: tuple[str, ...] = (
    "t",  # [s]
    "x",  # rear-axle centre [m]
    "y",  # [m]
    "yaw",  # ENU [rad]
    "speed",  # [m/s]
    "accel_lon",  # [m/s^2], from the motion model
    "accel_lat",  # [m/s^2] = speed * yaw_rate
    "yaw_rate",  # [rad/s]
    "command",  # Command id fed to the driver this step
    "route_s",  # progress along the route polyline [m]
    "bg_mean_speed",  # mean speed of background vehicles (not scenario actors) [m/s], nan: none
    "on_route_lanes",  # 1 if the ego is on a lane of its route (or its junction), else 0
)


@dataclass
class Infraction:
    kind: str
    time_s: float
    x_m: float
    y_m: float
    other: str = ""  # the other actor's id, or a detail


@dataclass
class CommandOutcome:
    """One command event and what the ego actually did there.

    executed: Command id of the maneuver performed, equal to ``command`` exactly when
    ``success`` (see :func:`lcs_sumo.core.commands.executed_command`); 0 for a movement of
    the commanded name that is not the planned one; -1 when the ego never got there (route
    ended before). success is None when not reached. conflict: True for a conflict event,
    False for a control event, None for an event that is neither (not a junction or ramp
    decision; lcs_sumo.routes.priors) or a record from before the tag.
    """

    index: int
    command: int
    executed: int
    success: bool | None
    decision_s_m: float
    time_s: float = float("nan")
    x_m: float = float("nan")
    y_m: float = float("nan")
    conflict: bool | None = None


@dataclass
class EpisodeResult:
    route_id: str
    town: str
    scenario: str
    status: str  # "Completed" | "Failed: <reason>" | "Crashed: <error>"
    rc: float  # route completion 0..100
    route_length_m: float
    distance_driven_m: float
    distance_outside_lanes_m: float
    infractions: list[Infraction] = field(default_factory=list)
    events: list[CommandOutcome] = field(default_factory=list)
    latency_ms: list[float] = field(default_factory=list)  # per driver decision
    sim_time_s: float = 0.0
    wall_time_s: float = 0.0
    steps: int = 0
    meta: dict[str, Any] = field(default_factory=dict)  # density, seed, split, held_out, ...
    trace: dict[str, np.ndarray] = field(default_factory=dict, repr=False)

    def to_dict(self) -> dict[str, Any]:
        """JSON-able dict without the trace (write the trace with :meth:`save_trace`)."""
        d = asdict(self)
        d.pop("trace")
        return d

    @staticmethod
    def from_dict(d: dict[str, Any], trace: dict[str, np.ndarray] | None = None) -> "EpisodeResult":
        d = dict(d)
        d["infractions"] = [Infraction(**i) for i in d.get("infractions", [])]
        d["events"] = [CommandOutcome(**e) for e in d.get("events", [])]
        d.pop("trace", None)
        return EpisodeResult(**d, trace=trace or {})

    def save_trace(self, path) -> None:
        np.savez_compressed(path, **{k: np.asarray(v) for k, v in self.trace.items()})

    @staticmethod
    def load_trace(path) -> dict[str, np.ndarray]:
        with np.load(path, allow_pickle=False) as z:
            return {k: z[k] for k in z.files}
