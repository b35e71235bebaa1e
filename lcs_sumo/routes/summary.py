"""Suite statistics: routes, towns, command events, lengths, scenarios, splits."""

from __future__ import annotations

from collections import Counter
from typing import Any

import numpy as np

from lcs_sumo.core.commands import COMMANDS
from lcs_sumo.routes.suite import RouteSpec


def summarize(routes: list[RouteSpec]) -> dict[str, Any]:
    """Summary dict; ``commands`` counts the command events the ego must execute,
    ``conflict_events`` / ``control_events`` the decision events of each kind per command
    (lcs_sumo.routes.priors)."""
    from lcs_sumo.routes.priors import DECISIONS, event_kind, load_priors

    table = load_priors()
    cmds: Counter = Counter()
    kinds: dict[str, Counter] = {"conflict": Counter(), "control": Counter()}
    lengths = []
    with_conflict = 0
    for r in routes:
        plan = r.plan()
        lengths.append(plan.length_m)
        cmds.update(ev.command.name for ev in plan.events)
        here = [(event_kind(table, r.town, ev), ev.command.name) for ev in plan.events]
        for kind, name in here:
            if kind:
                kinds[kind][name] += 1
        with_conflict += any(kind == "conflict" for kind, _ in here)
    arr = np.asarray(lengths) if lengths else np.zeros(1)
    return {
        "routes": len(routes),
        "towns": sorted({r.town for r in routes}),
        "commands": {c.name: int(cmds.get(c.name, 0)) for c in COMMANDS},
        "routes_with_conflict": with_conflict,
        **{f"{k}_events": {d.name: int(kinds[k].get(d.name, 0)) for d in DECISIONS}
           for k in ("conflict", "control")},
        "length_m": {"min": round(float(arr.min()), 1), "median": round(float(np.median(arr)), 1),
                     "max": round(float(arr.max()), 1)},
        "scenarios": dict(sorted(Counter(r.scenario for r in routes).items())),
        "splits": dict(sorted(Counter(r.split for r in routes).items())),
    }


def format_summary(s: dict[str, Any]) -> str:
    """Human-readable multi-line text of :func:`summarize`'s dict."""
    lines = [f"routes: {s['routes']}", f"towns: {', '.join(s['towns'])}",
             "commands: " + ", ".join(f"{k} {v}" for k, v in s["commands"].items()),
             f"routes with a conflict event: {s['routes_with_conflict']}",
             "conflict events: " + ", ".join(f"{k} {v}" for k, v in s["conflict_events"].items()),
             "control events: " + ", ".join(f"{k} {v}" for k, v in s["control_events"].items()),
             "length_m: " + ", ".join(f"{k} {v}" for k, v in s["length_m"].items()),
             "scenarios: " + ", ".join(f"{k} {v}" for k, v in s["scenarios"].items()),
             "splits: " + ", ".join(f"{k} {v}" for k, v in s["splits"].items())]
    return "\n".join(lines)
