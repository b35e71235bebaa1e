"""Random ego routes on any SUMO network, with at least one commanded maneuver each.

A route is a random walk over passenger successors (no U-turns, no repeated edge) from a
random start edge until a sampled target length is reached; it is kept only if its plan is
100-600 m long, contains a non-LANEFOLLOW command, every command is unambiguous (no two
exits share the command), every lane change has room, and the last maneuver ends >= 15 m
before the route end. Among ``candidates`` valid walks the one scoring highest under the
per-command ``weights`` wins, which lets a suite builder bias towards rare commands.
Scenario tags and their ``scenario_params`` come from the route's geometry
(:mod:`lcs_sumo.routes.scenario_tags`). Everything is drawn from one ``random.Random`` seeded by
(seed, town), so the same arguments give the same routes.
"""

from __future__ import annotations

import random
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from lcs_sumo.core.commands import Command
from lcs_sumo.core.errors import NetworkError
from lcs_sumo.routes import netinfo
from lcs_sumo.routes.plan import RoutePlan, load_net
from lcs_sumo.routes.scenario_tags import pick_scenario
from lcs_sumo.routes.suite import RouteSpec, SPLITS


#: default draw weights of scenario tags (1 for tags not named); dense_traffic fits any route
DEFAULT_SCENARIO_WEIGHTS = {"dense_traffic": 0.3, "lead_brake": 0.6}


@dataclass(frozen=True)
class GenConfig:
    """Acceptance rules and sampling of generated routes (lengths [m])."""

    min_len_m: float = 100.0
    max_len_m: float = 600.0
    target_len_m: tuple[float, float, float] = (60.0, 350.0, 90.0)  # triangular lo, hi, mode
    candidates: int = 4  # valid walks drawn per route; the best under the weights wins
    max_attempts: int = 400  # walks tried per route before giving up
    depart_lane_p: float = 0.3  # share of routes starting on a random non-rightmost lane
    min_lane_change_m: float = 8.0  # shortest lane-change window [m]
    end_margin_m: float = 15.0  # last maneuver ends this far before the route end [m]
    first_decision_m: float = 10.0  # first decision point at least this far in [m]


def random_walk(net: Any, rng: random.Random, start: Any, target_m: float) -> list[str]:
    """Edge ids of a walk over passenger successors (no U-turn, no repeated edge)."""
    route, seen, total = [start.getID()], {start.getID()}, start.getLength()
    cur = start
    while total < target_m:
        nxt = [e for e in sorted(netinfo.successors(cur)) if e not in seen]
        if not nxt:
            break
        eid = rng.choice(nxt)
        cur = net.getEdge(eid)
        route.append(eid)
        seen.add(eid)
        total += cur.getLength()
    return route


def route_problem(plan: RoutePlan, cfg: GenConfig) -> str:
    """Why a plan is not a usable evaluation route ('' when it is)."""
    if not cfg.min_len_m <= plan.length_m <= cfg.max_len_m:
        return "length"
    if not any(ev.command is not Command.LANEFOLLOW for ev in plan.events):
        return "no maneuver"
    if any(c is not None and c.getDirection() == "t" for c in plan.conns):
        return "u-turn"
    for ev in plan.events:
        if ev.ambiguous:
            return "ambiguous"
        if ev.kind == "roundabout" and ev.command is Command.LANEFOLLOW:
            return "ends in roundabout"
        if ev.kind == "lane_change" and ev.end_s_m - ev.decision_s_m < cfg.min_lane_change_m:
            return "short lane change"
    if plan.events[0].decision_s_m < cfg.first_decision_m:
        return "early decision"
    if plan.events[-1].end_s_m > plan.length_m - cfg.end_margin_m:
        return "late maneuver"
    return ""


def _score(plan: RoutePlan, weights: dict[Command, float] | None, rng: random.Random) -> float:
    w = weights or {}
    return sum(w.get(ev.command, 0.0) for ev in plan.events) + rng.random() * 1e-3


def generate_routes(net_path: str | Path, n: int, seed: int, town: str | None = None,
                    split: str = "eval", prefix: str | None = None,
                    weights: dict[Command, float] | None = None,
                    scenario_weights: dict[str, float] | None = None,
                    exclude: set[tuple[str, ...]] | None = None,
                    config: GenConfig | None = None, keep_net: bool = False,
                    partial: bool = False) -> list[RouteSpec]:
    """``n`` random routes on a network; see the module docstring.

    ``town`` names the town (default: the file stem without ``.net``); routes whose edge
    list is in ``exclude`` are never produced; ``keep_net`` stores the explicit network path
    in each route (for networks that are not committed towns). ``partial`` returns the routes
    found so far when a small network runs out of new ones (else that is a NetworkError).
    """
    if split not in SPLITS:
        raise ValueError(f"expected split in {SPLITS}, got {split!r}")
    if not isinstance(n, int) or n < 1:
        raise ValueError(f"expected n >= 1 routes, got {n!r}")
    cfg = config or GenConfig()
    scenario_weights = {**DEFAULT_SCENARIO_WEIGHTS, **(scenario_weights or {})}
    net_path = Path(net_path)
    net = load_net(net_path)
    town = town or net_path.name.split(".")[0]
    prefix = prefix or f"{town}_{split}"
    rng = random.Random(f"{seed}:{town}:{split}")
    drivable = [e for e in net.getEdges() if netinfo.drivable(e)]
    if not drivable:
        raise NetworkError(f"expected passenger-drivable edges in '{net_path}', got none")
    starts = [e for e in drivable if netinfo.successors(e)]
    if not starts:
        raise NetworkError(f"expected junctions joining passenger edges in '{net_path}', got "
                           f"{len(drivable)} drivable edge(s) with no successors")
    has_crossings = any(e.getFunction() == "crossing" for e in net.getEdges())
    used = set(exclude or ())
    out: list[RouteSpec] = []
    for k in range(n):
        best: tuple[float, RoutePlan, int | None] | None = None
        found = 0
        for _ in range(cfg.max_attempts):
            start = rng.choice(starts)
            edges = random_walk(net, rng, start, rng.triangular(*cfg.target_len_m))
            if tuple(edges) in used:
                continue
            lanes0 = netinfo.passenger_lanes(start)
            lane = None
            if len(lanes0) > 1 and rng.random() < cfg.depart_lane_p:
                lane = rng.choice(lanes0[1:])
            try:
                plan = RoutePlan.build(net, edges, start_lane=lane)
            except NetworkError:
                continue
            if route_problem(plan, cfg):
                continue
            sc = _score(plan, weights, rng)
            if best is None or sc > best[0]:
                best = (sc, plan, lane)
            found += 1
            if found >= cfg.candidates:
                break
        if best is None and partial and out:
            break
        if best is None:
            raise NetworkError(
                f"could not generate route {k + 1} of {n} on '{net_path}' after "
                f"{cfg.max_attempts} attempts (expected 100-600 m routes with a maneuver)")
        _, plan, lane = best
        scenario, params = pick_scenario(net, plan, rng, has_crossings, scenario_weights)
        if scenario == "dense_traffic":
            density = "dense"
        else:
            density = rng.choices(("light", "medium", "dense"), weights=(0.4, 0.4, 0.2))[0]
        used.add(tuple(plan.edges))
        out.append(RouteSpec(
            route_id=f"{prefix}_{seed}_{k:03d}", town=town, edges=tuple(plan.edges),
            scenario=scenario, density=density, seed=rng.randrange(1_000_000), split=split,
            params=params, depart_lane=lane,
            net=str(net_path.resolve()) if keep_net else None))
    return out
