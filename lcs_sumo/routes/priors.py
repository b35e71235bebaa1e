"""Manoeuvre priors per approach road and the conflict-event rule (docs/METRICS.md,
"Conflict and control events").

The paper's failure mode is a policy that follows the visual prior of an approach (the lane
layout, the dominant traffic flow) instead of its command. The prior of an approach road
(the edge entering a junction, keyed ``junction|edge``) is the share of each manoeuvre (LEFT,
RIGHT, STRAIGHT: a turn at a junction, keeping or leaving at a ramp or lane split) made from
it in the training world, by two drivers whose behaviour the policy sees:

- the expert on the ``train`` routes (the labels it learns from), and
- the background traffic, whose flow the BEV's motion lines show. Background vehicles drive
  the fastest path between two passenger edges drawn uniformly (lcs_sumo.world.traffic), so
  their passages are sampled the same way from the network alone.

The prior is the mean of the two drivers' shares (each driver's passages counted once;
an approach only one of them passes takes that one's shares). A decision event (kind
``turn``, command LEFT/RIGHT/STRAIGHT) is a *conflict* event when its command's prior from its
approach is under CONFLICT_PRIOR, else a *control* event; other events (lane follow, lane
changes, roundabout exits) are neither. An approach with no passages has no prior: its
events are control events. ``python -m lcs_sumo.routes priors`` writes the table that
``networks/priors.json`` ships.
"""

from __future__ import annotations

import functools
import json
import random
from collections import Counter
from pathlib import Path
from typing import TYPE_CHECKING, Any, Iterable

from lcs_sumo.core.commands import Command
from lcs_sumo.core.errors import InputFileError

if TYPE_CHECKING:
    from lcs_sumo.routes.plan import CommandEvent

#: A command whose prior from the approach is under this share makes a conflict event.
CONFLICT_PRIOR = 0.2
DECISIONS = (Command.LEFT, Command.RIGHT, Command.STRAIGHT)
#: Background trips sampled per town for the traffic's side of the prior.
BACKGROUND_TRIPS = 3000
PRIORS_NAME = "priors.json"
VERSION = 1


def approach_key(junction_id: str, from_edge: str) -> str:
    return f"{junction_id}|{from_edge}"


def is_decision(event: CommandEvent) -> bool:
    """A junction or ramp decision (the events priors speak about)."""
    return event.kind == "turn" and Command(int(event.command)) in DECISIONS


def plan_passages(plan: Any) -> list[tuple[str, str]]:
    """(approach key, command name) of every decision event of a route plan."""
    return [(approach_key(ev.junction_id, ev.from_edge), Command(int(ev.command)).name)
            for ev in plan.events if is_decision(ev)]


def background_passages(net: Any, trips: int, seed: int) -> list[tuple[str, str]]:
    """Decisions along ``trips`` fastest paths between uniformly drawn passenger edges (the
    background traffic's rule), each junction command named as a route plan names it."""
    from lcs_sumo.routes import netinfo
    from lcs_sumo.routes.plan import _junction_command

    edges = sorted((e for e in net.getEdges() if netinfo.drivable(e)), key=lambda e: e.getID())
    rng = random.Random(f"{seed}:background")
    out: list[tuple[str, str]] = []
    if len(edges) < 2:
        return out
    for _ in range(trips):
        a, b = rng.choice(edges), rng.choice(edges)
        if a is b:
            continue
        path, _ = net.getFastestPath(a, b, vClass="passenger")
        for e, nxt in zip(path or [], (path or [])[1:]):
            conns = e.getOutgoing().get(nxt)
            if not conns:
                break
            res = _junction_command(net, e, conns[0])
            if res is not None and res[0] in DECISIONS:
                out.append((approach_key(e.getToNode().getID(), e.getID()), res[0].name))
    return out


def shares(passages: Iterable[tuple[str, str]]) -> dict[str, dict[str, float]]:
    counts: dict[str, Counter] = {}
    for key, cmd in passages:
        counts.setdefault(key, Counter())[cmd] += 1
    return {k: {d.name: cnt[d.name] / sum(cnt.values()) for d in DECISIONS}
            for k, cnt in counts.items()}


def combine(expert: dict[str, dict[str, float]], background: dict[str, dict[str, float]]
            ) -> dict[str, dict[str, float]]:
    """Mean of the two drivers' shares per approach (one driver's where only it passes)."""
    out = {}
    for key in sorted(set(expert) | set(background)):
        parts = [s[key] for s in (expert, background) if key in s]
        out[key] = {d.name: round(sum(p[d.name] for p in parts) / len(parts), 4)
                    for d in DECISIONS}
    return out


def build_priors(train_routes: list[Any], towns: list[str], trips: int = BACKGROUND_TRIPS,
                 seed: int = 0) -> dict[str, Any]:
    """The prior table of every town: {"version", "conflict_prior", "towns": {town:
    {"approaches": {key: {LEFT, RIGHT, STRAIGHT}}, "expert_passages", "background_passages"}}}."""
    from lcs_sumo.routes.plan import load_net
    from lcs_sumo.towns import town_net_path

    table: dict[str, Any] = {"version": VERSION, "conflict_prior": CONFLICT_PRIOR,
                             "background_trips": trips, "seed": seed, "towns": {}}
    for town in towns:
        mine = [r for r in train_routes if r.town == town]
        exp = [p for r in mine for p in plan_passages(r.plan())]
        bg = background_passages(load_net(town_net_path(town)), trips, seed)
        table["towns"][town] = {"approaches": combine(shares(exp), shares(bg)),
                                "expert_passages": len(exp), "background_passages": len(bg)}
    return table


def priors_path() -> Path:
    from lcs_sumo.paths import networks_dir

    return networks_dir() / PRIORS_NAME


@functools.lru_cache(maxsize=4)
def _load(path: str, mtime: float) -> dict[str, Any]:
    try:
        table = json.loads(Path(path).read_text())
    except (OSError, json.JSONDecodeError) as exc:
        raise InputFileError(f"{path}: expected the manoeuvre prior table ({exc})") from None
    if not isinstance(table, dict) or table.get("version") != VERSION:
        raise InputFileError(f"{path}: expected a prior table of version {VERSION}")
    return table


def load_priors(path: str | Path | None = None) -> dict[str, Any]:
    """The shipped prior table (cached per file version)."""
    p = Path(path) if path else priors_path()
    if not p.is_file():
        raise InputFileError(f"expected the manoeuvre prior table {p} "
                             "(python -m lcs_sumo.routes priors writes it)")
    return _load(str(p), p.stat().st_mtime)


def approach_share(table: dict[str, Any], town: str, approach: str) -> dict[str, float] | None:
    """The manoeuvre shares of one approach (``junction|edge``) of a town; None without any."""
    return table.get("towns", {}).get(town, {}).get("approaches", {}).get(approach)


def dominant(table: dict[str, Any], town: str, approach: str) -> str | None:
    """The manoeuvre with the highest prior from the approach (None: no prior there)."""
    share = approach_share(table, town, approach)
    if not share:
        return None
    return max((d.name for d in DECISIONS), key=lambda name: (share[name], name))


def prior_of(table: dict[str, Any], town: str, event: Any) -> float | None:
    """The prior of the event's command from its approach; None without one."""
    share = approach_share(table, town, approach_key(event.junction_id, event.from_edge))
    return None if share is None else float(share[Command(int(event.command)).name])


def tag_events(outcomes: list[Any], plan: Any, town: str,
               table: dict[str, Any] | None = None) -> list[Any]:
    """The outcomes with ``conflict`` set from their plan events (True conflict, False
    control, None neither)."""
    import dataclasses

    table = load_priors() if table is None else table
    by_index = {ev.index: ev for ev in plan.events}
    out = []
    for o in outcomes:
        ev = by_index.get(o.index)
        kind = event_kind(table, town, ev) if ev is not None else None
        out.append(dataclasses.replace(o, conflict=None if kind is None else kind == "conflict"))
    return out


def event_kind(table: dict[str, Any], town: str, event: Any) -> str | None:
    """'conflict', 'control' or None (not a decision event): the one rule."""
    if not is_decision(event):
        return None
    prior = prior_of(table, town, event)
    return "conflict" if prior is not None and prior < CONFLICT_PRIOR else "control"
