"""Per-route scores from one :class:`~lcs_sumo.core.records.EpisodeResult` (docs/METRICS.md).

Bench2Drive's definitions: DS = RC x P with P the product of the penalty factors of the
route's infractions times (1 - pct/100), pct = share of the driven distance outside route
lanes [%]. Success = RC 100, a non-failed status and no infraction of any kind except the
information-only kinds (:data:`~lcs_sumo.core.records.INFO_KINDS`).

Choice (documented): driving outside the route lanes counts as an infraction for the
success rule only when pct > 0 (Bench2Drive records ``outside_route_lanes`` as an event
exactly then).
"""

from __future__ import annotations

import math
from collections.abc import Iterable

from lcs_sumo.core.errors import MetricInputError
from lcs_sumo.core.records import INFO_KINDS, INFRACTION_KINDS, EpisodeResult, Infraction

#: Bench2Drive penalty factor per penalised infraction kind.
PENALTY_FACTORS: dict[str, float] = {
    "collision_pedestrian": 0.50,
    "collision_vehicle": 0.60,
    "collision_layout": 0.65,
    "red_light": 0.70,
    "stop_sign": 0.80,
    "scenario_timeout": 0.70,
    "yield_emergency": 0.70,
}

#: RC at or above this counts as a completed route (float noise tolerance) [%].
RC_COMPLETE = 100.0 - 1e-6


def _check_kind(kind: str) -> None:
    if kind not in INFRACTION_KINDS:
        raise MetricInputError(f"expected an infraction kind in {INFRACTION_KINDS}, got {kind!r}")


def is_crashed(status: str) -> bool:
    """True for a task whose episode crashed (it scores 0 everywhere)."""
    return str(status).startswith("Crashed")


def outside_lanes_pct(distance_outside_m: float, distance_driven_m: float) -> float:
    """Share of the driven distance spent outside the route lanes [%], 0 when nothing driven."""
    if not distance_driven_m or distance_driven_m <= 0 or not math.isfinite(distance_driven_m):
        return 0.0
    out = max(0.0, float(distance_outside_m or 0.0))
    return min(100.0, out / float(distance_driven_m) * 100.0)


def infraction_factor(infractions: Iterable[Infraction]) -> float:
    """Product of the penalty factors; terminal kinds (route end) multiply by 1."""
    p = 1.0
    for inf in infractions:
        _check_kind(inf.kind)
        p *= PENALTY_FACTORS.get(inf.kind, 1.0)
    return p


def penalty(result: EpisodeResult) -> float:
    """P = product of infraction factors x (1 - pct/100)."""
    pct = outside_lanes_pct(result.distance_outside_lanes_m, result.distance_driven_m)
    return infraction_factor(result.infractions) * (1.0 - pct / 100.0)


def route_completion(result: EpisodeResult) -> float:
    """RC in 0..100; 0 for a crashed task."""
    if is_crashed(result.status):
        return 0.0
    rc = float(result.rc)
    if not math.isfinite(rc):
        raise MetricInputError(f"expected a finite rc in 0..100, got {result.rc!r}")
    return min(100.0, max(0.0, rc))


def driving_score(result: EpisodeResult) -> float:
    """DS = RC x P, in 0..100; 0 for a crashed task."""
    if is_crashed(result.status):
        return 0.0
    return route_completion(result) * penalty(result)


def is_success(result: EpisodeResult) -> bool:
    """RC 100, not Failed/Crashed, no infraction (information-only kinds aside), nothing
    driven off route lanes."""
    if is_crashed(result.status) or str(result.status).startswith("Failed"):
        return False
    for inf in result.infractions:
        _check_kind(inf.kind)
    if any(inf.kind not in INFO_KINDS for inf in result.infractions):
        return False
    if outside_lanes_pct(result.distance_outside_lanes_m, result.distance_driven_m) > 0.0:
        return False
    return route_completion(result) >= RC_COMPLETE


def infraction_counts(infractions: Iterable[Infraction]) -> dict[str, int]:
    """Count per kind, every kind in :data:`INFRACTION_KINDS` present (zeros included)."""
    counts = {k: 0 for k in INFRACTION_KINDS}
    for inf in infractions:
        _check_kind(inf.kind)
        counts[inf.kind] += 1
    return counts
