"""Navigation commands: CARLA RoadOption ids, SimLingo phrases, the null command.

``Command.NULL`` (0) is the dropout token: it means "no command" to the policy.
Which command a route gives where (its command events) is derived from the network in
:mod:`lcs_sumo.routes.plan`.
"""

from __future__ import annotations

from enum import IntEnum

from lcs_sumo.core.errors import UnknownNameError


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


def parse_command(value: str | int) -> Command:
    """Accept an id, a name (case-insensitive) or a phrase."""
    if isinstance(value, int) or (isinstance(value, str) and value.isdigit()):
        try:
            return Command(int(value))
        except ValueError:
            raise UnknownNameError("command id", str(value), [str(int(c)) for c in Command]) from None
    key = value.strip().upper()
    if key in Command.__members__:
        return Command[key]
    for cmd, phrase in PHRASES.items():
        if phrase and phrase == value.strip().lower():
            return cmd
    raise UnknownNameError("command", value, Command.__members__)
