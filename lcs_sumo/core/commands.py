"""Navigation commands: CARLA RoadOption ids, SimLingo phrases, the null command.

``Command.NULL`` (0) is the dropout token: it means "no command" to the policy.
Which command a route gives where (its command events) is derived from the network in
:mod:`lcs_sumo.routes.plan`.
"""

from __future__ import annotations

import math
from enum import IntEnum


class Command(IntEnum):
    NULL = 0
    LEFT = 1
    RIGHT = 2
    STRAIGHT = 3
    LANEFOLLOW = 4
    CHANGELANELEFT = 5
    CHANGELANERIGHT = 6


#: The six real commands, in id order (NULL excluded).
COMMANDS: tuple[Command, ...] = tuple(c for c in Command if c is not Command.NULL)

PHRASES: dict[Command, str] = {
    Command.NULL: "",
    Command.LEFT: "go left at the next intersection",
    Command.RIGHT: "go right at the next intersection",
    Command.STRAIGHT: "go straight at the next intersection",
    Command.LANEFOLLOW: "follow the road",
    Command.CHANGELANELEFT: "do a lane change to the left",
    Command.CHANGELANERIGHT: "do a lane change to the right",
}

#: Number of embedding slots a model needs (six commands + null).
NUM_COMMAND_TOKENS = len(Command)
#: The navigation distance [m] while no event is in force: beyond any announcement (40 m).
NAV_FAR_M = 60.0

#: The navigation inputs a policy may read (``ObservationSpec.navigation``), by name:
#: the command id only (the FiLM model); the command and the distance to its decision point
#: [m] with a roundabout's distance measured to its entry all the way round the ring (the
#: first navigation models; on the ring it reads 0 m at every exit, so which exit is meant
#: cannot be seen); and the same with the distance on the ring counting down to the end of
#: the ring edge where the commanded exit leaves it (the default since 2026-12-19).
NAV_COMMAND = "command"
NAV_DISTANCE_V1 = "command+distance"
NAV_DISTANCE = "command+distance/v2"
NAVIGATION_INPUTS = (NAV_COMMAND, NAV_DISTANCE_V1, NAV_DISTANCE)
#: The inputs that carry a distance (what a navigation system says: "in 40 m, turn left").
NAV_WITH_DISTANCES = (NAV_DISTANCE_V1, NAV_DISTANCE)
#: A late navigation input is NAV_DISTANCE with its junction and roundabout commands
#: announced only L metres before their decision point, LANEFOLLOW before: named
#: ``command+distance/v2@Lm`` (e.g. ``command+distance/v2@10m``), as a navigation system
#: that speaks at the last moment. Lane changes are given as in NAV_DISTANCE.
LATE_MARK = "@"


def late_navigation(announce_m: float) -> str:
    """The name of the late input announcing ``announce_m`` [m] before the decision point."""
    if not (math.isfinite(announce_m) and 0.0 < announce_m):
        raise ValueError(f"expected a late announcement distance > 0 m, got {announce_m!r}")
    return f"{NAV_DISTANCE}{LATE_MARK}{announce_m:g}m"


def late_announce_m(navigation: str) -> float | None:
    """L of a late input ``command+distance/v2@Lm``; None for any other name."""
    base, mark, rest = str(navigation).partition(LATE_MARK)
    if not mark or base != NAV_DISTANCE or not rest.endswith("m"):
        return None
    try:
        value = float(rest[:-1])
    except ValueError:
        return None
    return value if math.isfinite(value) and value > 0.0 and rest == f"{value:g}m" else None


def is_navigation_input(navigation: str) -> bool:
    """Whether the harness gives this navigation input (NAVIGATION_INPUTS or a late one)."""
    return navigation in NAVIGATION_INPUTS or late_announce_m(navigation) is not None


def reads_distance(navigation: str) -> bool:
    """Whether the input carries the distance to the decision point."""
    return navigation in NAV_WITH_DISTANCES or late_announce_m(navigation) is not None


# -- the command rule: which command a junction movement is ---------------------------------
#: SUMO connection direction -> command (``t``, a U-turn, counts as LEFT in right-hand traffic).
DIRECTION_COMMANDS: dict[str, Command] = {
    "s": Command.STRAIGHT, "l": Command.LEFT, "L": Command.LEFT,
    "r": Command.RIGHT, "R": Command.RIGHT, "t": Command.LEFT,
}
#: A heading change within this bound [rad] is STRAIGHT (45 deg).
STRAIGHT_BOUND_RAD = math.radians(45.0)


def heading_command(dyaw_rad: float) -> Command:
    """The command of a heading change [rad] (left positive): within +-45 deg STRAIGHT."""
    if abs(dyaw_rad) <= STRAIGHT_BOUND_RAD:
        return Command.STRAIGHT
    return Command.LEFT if dyaw_rad > 0 else Command.RIGHT


def movement_command(direction: str | None, dyaw_rad: float) -> Command:
    """The command of a junction movement: SUMO's direction char, else the heading change."""
    return DIRECTION_COMMANDS.get(direction or "") or heading_command(dyaw_rad)


def executed_command(commanded: Command | int, as_planned: bool, movement: Command | int) -> int:
    """What the ego did at an event, consistent with success: ``commanded`` exactly when it
    did what the plan asked; otherwise the movement it made, or 0 ("other") where that
    movement has the commanded name but is not the planned one (another exit of the same
    direction, a lane change that did not reach the target lane)."""
    if as_planned:
        return int(commanded)
    return 0 if int(movement) == int(commanded) else int(movement)
