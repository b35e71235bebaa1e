"""Ego-state perturbations for data collection: the expert's labels from a perturbed state
teach recovery (lateral offset, heading error, speed error).

Deterministic: one numpy Generator per route, seeded from the collection seed, the route's
seed and a CRC of its id; the draw sequence does not depend on whether a draw was applied.
:class:`PerturbCallback` applies a Perturber inside the episode loop.
"""

from __future__ import annotations

import math
import zlib
from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from lcs_sumo.core.snapshot import EgoState
from lcs_sumo.evaluate.callbacks import EpisodeCallback

if TYPE_CHECKING:
    from lcs_sumo.evaluate.episode import Episode

KINDS = ("lateral", "heading", "speed")


@dataclass(frozen=True)
class PerturbConfig:
    """prob: chance per segment of segment_s [s]; lateral_m [m], heading_deg [deg] and
    speed_mps [m/s] are (min, max) magnitudes with a random sign; clear_m [m]: no other
    actor may be this close to the perturbed ego; min_speed_mps [m/s]: only perturb a moving
    ego; end_margin_m [m]: none this close to the route end; in_junctions: also inside
    junctions (where turns go wrong). Lateral offsets reach a full lane (3.5 m)."""

    prob: float = 0.5
    segment_s: float = 5.0
    lateral_m: tuple[float, float] = (0.5, 3.5)
    heading_deg: tuple[float, float] = (5.0, 15.0)
    speed_mps: tuple[float, float] = (1.5, 4.0)
    clear_m: float = 9.0
    min_speed_mps: float = 1.0
    end_margin_m: float = 25.0
    in_junctions: bool = True

    def __post_init__(self) -> None:
        if not 0.0 <= self.prob <= 1.0:
            raise ValueError(f"expected perturbation prob in [0, 1], got {self.prob}")
        if not self.segment_s > 0:
            raise ValueError(f"expected segment_s > 0 [s], got {self.segment_s}")


def route_rng(seed: int, route_seed: int, route_id: str, stream: int | None = None
              ) -> np.random.Generator:
    """The route's own generator; ``stream`` names an independent one (e.g. the start draw)
    beside the perturbations' (None), which stays what it always was."""
    key = [int(seed) & 0xFFFFFFFF, int(route_seed) & 0xFFFFFFFF, zlib.crc32(route_id.encode())]
    return np.random.default_rng(key if stream is None else key + [int(stream)])


class Perturber:
    """``maybe(ego, snapshot, route_s_m, route_len_m) -> (EgoState, kind or '')`` once per
    segment; call it at every segment boundary (:class:`PerturbCallback` does so)."""

    def __init__(self, config: PerturbConfig, rng: np.random.Generator):
        self.config = config
        self.rng = rng

    def maybe(self, ego: EgoState, snap, route_s_m: float, route_len_m: float,
              valid=None) -> tuple[EgoState, str]:
        """``valid(EgoState) -> bool`` (optional) vetoes states, e.g. off the drivable area."""
        c, r = self.config, self.rng
        u, k, mag, sign = r.random(), int(r.integers(3)), r.random(), 1.0 if r.random() < 0.5 else -1.0
        if u >= c.prob or ego.speed_mps < c.min_speed_mps:
            return ego, ""
        in_junction = str(snap.ego_lane_id).startswith(":")
        if route_s_m > route_len_m - c.end_margin_m or (in_junction and not c.in_junctions):
            return ego, ""
        kind = KINDS[k]
        for sgn in (sign, -sign):  # the other side when the first one is vetoed
            new = self._apply(ego, kind, sgn * mag)
            if self._clear(new, snap) and (valid is None or valid(new)):
                return new, kind
        return ego, ""

    def _apply(self, ego: EgoState, kind: str, u: float) -> EgoState:
        """u in [-1, 1]: signed position within the configured magnitude range."""
        c, sign, mag = self.config, math.copysign(1.0, u), abs(u)
        if kind == "lateral":
            d = sign * (c.lateral_m[0] + mag * (c.lateral_m[1] - c.lateral_m[0]))
            return EgoState(ego.x_m - d * math.sin(ego.yaw_rad), ego.y_m + d * math.cos(ego.yaw_rad),
                            ego.yaw_rad, ego.speed_mps, ego.steer_rad)
        if kind == "heading":
            d = sign * math.radians(c.heading_deg[0] + mag * (c.heading_deg[1] - c.heading_deg[0]))
            return EgoState(ego.x_m, ego.y_m, ego.yaw_rad + d, ego.speed_mps, ego.steer_rad)
        d = sign * (c.speed_mps[0] + mag * (c.speed_mps[1] - c.speed_mps[0]))
        return EgoState(ego.x_m, ego.y_m, ego.yaw_rad, max(ego.speed_mps + d, 0.0), ego.steer_rad)

    def _clear(self, ego: EgoState, snap) -> bool:
        for actors in (snap.vehicles, snap.persons):
            if len(actors):
                d = np.hypot(*(np.asarray(actors.xy_m, dtype=np.float64) - (ego.x_m, ego.y_m)).T)
                if float(d.min()) < self.config.clear_m:
                    return False
        return True


class PerturbCallback(EpisodeCallback):
    """Perturbs the controller's next state at the end of every segment of
    ``segment_steps`` steps that is followed by a step of the ``every``-step sampling grid,
    so the next sample sees the new state. ``valid(episode, EgoState) -> bool`` vetoes
    states; ``count`` is the number applied this episode."""

    def __init__(self, perturber: Perturber, segment_steps: int, every: int,
                 valid: Callable[[Episode, EgoState], bool] | None = None):
        self.perturber, self.segment_steps, self.every = perturber, segment_steps, every
        self.valid = valid
        self.count = 0

    def on_episode_start(self, ep: Episode) -> None:
        self.count = 0

    def on_control(self, ep: Episode, state: EgoState) -> EgoState | None:
        k, seg = ep.step_index, self.segment_steps
        if k % seg != seg - 1 or (k + 1) % self.every != 0:
            return None
        valid = None if self.valid is None else (lambda e: self.valid(ep, e))
        new, kind = self.perturber.maybe(state, ep.snapshot, ep.route_s_m, ep.plan.length_m, valid)
        self.count += bool(kind)
        return new
