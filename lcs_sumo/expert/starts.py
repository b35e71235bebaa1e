"""Where a collected route starts: at the route's base, standing at a stop line, or on a
roundabout ring.

A policy trained only on starts at the base of a route's first edge never sees itself
standing at a stop line with a junction ahead, or standing on a ring with traffic around
(the shipped model's never-started routes all began on a ring). With ``starts="mixed"`` each
route draws one of the kinds available to it, from its own seed:
- ``base``: STANDARD_OFFSET_M along the route (the evaluation's start);
- ``stop_line``: the rear axle STOP_LINE_BACK_M before the first junction's decision point
  (the front bumper just behind the stop line), at standstill;
- ``ring``: RING_IN_M into the first roundabout edge of the route, at standstill.
A kind is available only with at least MIN_LEFT_M of route after it. The evaluation suites
always start at the base.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from lcs_sumo.expert.perturb import route_rng
from lcs_sumo.world.session import START_LEFT_M, WorldConfig

START_MODES = ("base", "mixed")
START_KINDS = ("base", "stop_line", "ring")
#: Draw weights: rings are rare on the training routes (only where one lies on the route),
#: and the never-started routes began there, so a ring start, where possible, is drawn as
#: often as the other two together.
START_WEIGHTS = {"base": 1.0, "stop_line": 1.0, "ring": 2.0}
#: The evaluation's start (WorldConfig's default rear-axle progress) [m].
STANDARD_OFFSET_M = WorldConfig.start_offset_m
STOP_LINE_BACK_M = 5.0
RING_IN_M = 2.0
#: The world keeps at least this much route ahead of any start [m].
MIN_LEFT_M = START_LEFT_M
#: The start draw's stream beside the route's perturbation stream.
START_STREAM = 0x57A27


def start_options(plan: Any, ring_edges: set[str] | frozenset[str]) -> dict[str, float]:
    """{kind: rear-axle route progress [m]} of the kinds this route allows."""
    length = float(plan.length_m)
    out = {"base": STANDARD_OFFSET_M}
    junctions = [e for e in plan.events if e.kind != "lane_change"]
    if junctions:
        s = float(junctions[0].decision_s_m) - STOP_LINE_BACK_M
        if STANDARD_OFFSET_M < s <= length - MIN_LEFT_M:
            out["stop_line"] = s
    for step in plan.lanes:
        if step.edge_id in ring_edges:
            s = max(float(step.s_start_m) + RING_IN_M, STANDARD_OFFSET_M)
            if s <= length - MIN_LEFT_M:
                out["ring"] = s
            break
    return out


def choose_start(route: Any, plan: Any, ring_edges: set[str] | frozenset[str], seed: int,
                 mode: str) -> tuple[str, float]:
    """(kind, rear-axle progress [m]) for ``route``: the base for mode ``base``, else one of
    its available kinds (START_WEIGHTS), from a stream of its own (the perturbations' draws stay
    what they are)."""
    if mode not in START_MODES:
        raise ValueError(f"expected a start mode in {START_MODES}, got {mode!r}")
    options = start_options(plan, ring_edges)
    if mode == "base":
        return "base", options["base"]
    rng = route_rng(seed, route.seed, route.route_id, stream=START_STREAM)
    kinds = [k for k in START_KINDS if k in options]
    w = np.array([START_WEIGHTS[k] for k in kinds])
    kind = kinds[int(rng.choice(len(kinds), p=w / w.sum()))]
    return kind, options[kind]
