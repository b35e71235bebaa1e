"""Navigation commands: CARLA RoadOption ids, SimLingo phrases, the null command.

``Command.NULL`` (0) is the dropout token: it means "no command" to the policy.
Route -> command events derivation lives in :mod:`lcs_sumo.routes.plan` and is re-exported
here as :func:`command_events`.
"""

from __future__ import annotations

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


def parse_command(value: str | int) -> Command:
    """Accept an id, a name (case-insensitive) or a phrase."""
    from lcs_sumo.errors import UnknownNameError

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


def __getattr__(name: str):  # lazy re-export, keeps this module import-light
    if name in ("command_events", "CommandEvent"):
        from lcs_sumo.routes import plan

        return getattr(plan, "command_events" if name == "command_events" else "CommandEvent")
    raise AttributeError(name)
