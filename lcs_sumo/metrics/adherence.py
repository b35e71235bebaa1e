"""Command adherence: did the ego do what each reached command asked?

An event is *reached* when the world recorded what the ego did there (``executed != -1``
and ``success`` not None); adherence per command = successes / reached. The world records
``executed == command`` exactly for successes (one rule, in
:func:`lcs_sumo.core.commands.executed_command`), so the matrix's diagonal is adherence's
numerator.
The confusion matrix has rows commanded 1..6 (LEFT..CHANGELANERIGHT) and columns executed
1..6, then ``other`` (an executed id outside 1..6, e.g. 0 when no maneuver was recognised),
then ``not_reached`` (excluded from adherence).
"""

from __future__ import annotations

from collections.abc import Iterable

import numpy as np

from lcs_sumo.core.commands import COMMANDS, Command
from lcs_sumo.core.errors import MetricInputError
from lcs_sumo.core.records import CommandOutcome

#: Column labels of :func:`confusion_matrix`.
CONFUSION_COLUMNS: tuple[str, ...] = tuple(c.name for c in COMMANDS) + ("other", "not_reached")
CONFUSION_ROWS: tuple[str, ...] = tuple(c.name for c in COMMANDS)


def is_reached(event: CommandOutcome) -> bool:
    return event.success is not None and int(event.executed) != -1


def _command(event: CommandOutcome) -> Command:
    cmd = int(event.command)
    if cmd not in [int(c) for c in COMMANDS]:
        raise MetricInputError(f"expected a commanded id in 1..6, got {event.command!r}")
    return Command(cmd)


def adherence_counts(events: Iterable[CommandOutcome]) -> dict[str, tuple[int, int]]:
    """Per command name: (reached, executed as commanded); every command present."""
    counts = {c.name: [0, 0] for c in COMMANDS}
    for ev in events:
        cmd = _command(ev)
        if is_reached(ev):
            counts[cmd.name][0] += 1
            counts[cmd.name][1] += int(bool(ev.success))
    return {k: (n, ok) for k, (n, ok) in counts.items()}


#: Commands of the decision events that are split into conflict and control events.
DECISION_NAMES = (Command.LEFT.name, Command.RIGHT.name, Command.STRAIGHT.name)


def conflict_counts(events: Iterable[CommandOutcome]) -> dict[str, tuple[int, int]]:
    """(reached, executed as commanded) of conflict and control events (lcs_sumo.routes.priors):
    keys ``conflict``, ``control`` and per command ``conflict_LEFT``, ``control_LEFT``, ...;
    every key present, events with no tag left out."""
    counts = {k: [0, 0] for k in ("conflict", "control")}
    counts.update({f"{k}_{c}": [0, 0] for k in ("conflict", "control") for c in DECISION_NAMES})
    for ev in events:
        if ev.conflict is None or not is_reached(ev):
            continue
        kind = "conflict" if ev.conflict else "control"
        for key in (kind, f"{kind}_{_command(ev).name}"):
            if key in counts:
                counts[key][0] += 1
                counts[key][1] += int(bool(ev.success))
    return {k: (n, ok) for k, (n, ok) in counts.items()}


def confusion_matrix(events: Iterable[CommandOutcome]) -> np.ndarray:
    """Counts (6, 8): rows commanded 1..6, columns :data:`CONFUSION_COLUMNS`."""
    m = np.zeros((len(CONFUSION_ROWS), len(CONFUSION_COLUMNS)), dtype=np.int64)
    for ev in events:
        row = int(_command(ev)) - 1
        if not is_reached(ev):
            col = len(CONFUSION_COLUMNS) - 1
        elif 1 <= int(ev.executed) <= 6:
            col = int(ev.executed) - 1
        else:
            col = len(CONFUSION_COLUMNS) - 2
        m[row, col] += 1
    return m
