"""One route of expert data: a thin closed loop in run_episode's order (observe, act,
control, simulate, check) that also perturbs the ego and keeps a sample every K steps.

It reuses the world (WorldSession), the controller (TwoStageController) and the BEV
(BevRenderer); the BEV is only rendered on sampled steps, since the expert does not use it.
Collisions are checked here (SUMO's list plus an oriented-box test) because a route that ends
in a collision is dropped from the data set.
"""

from __future__ import annotations

import math
import time
from dataclasses import asdict, dataclass, field
from typing import Any

import numpy as np

from lcs_sumo.core.commands import Command
from lcs_sumo.core.driving import N_PATH, N_SPEED, Observation
from lcs_sumo.expert.expert_driver import ExpertDriver
from lcs_sumo.expert.perturb import PerturbConfig, Perturber, route_rng


@dataclass(frozen=True)
class CollectConfig:
    """every: sample every K simulation steps (5 -> 4 Hz at 0.05 s); seed: collection seed
    (perturbations); perturb: on/off; once the ego has stood still for still_after_s [s],
    only every still_thin-th sample is kept (long red lights and blocked routes would
    otherwise flood the set with identical frames). Episodes end as run_episode's do (EpisodeMonitor:
    completion, terminal infractions, time cap) or at the first collision."""

    every: int = 5
    seed: int = 0
    perturb: bool = True
    perturbation: PerturbConfig = field(default_factory=PerturbConfig)
    still_after_s: float = 5.0
    still_thin: int = 4

    def __post_init__(self) -> None:
        if not (isinstance(self.every, int) and self.every >= 1):
            raise ValueError(f"expected every >= 1 (steps), got {self.every!r}")
        if not (isinstance(self.still_thin, int) and self.still_thin >= 1):
            raise ValueError(f"expected still_thin >= 1, got {self.still_thin!r}")

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


@dataclass
class RouteData:
    """Samples of one route plus how the route ended (status as EpisodeResult's)."""

    route_id: str
    town: str
    status: str
    arrays: dict[str, np.ndarray]
    steps: int = 0
    sim_time_s: float = 0.0
    wall_time_s: float = 0.0
    perturbations: int = 0
    collision: str = ""
    infractions: list = field(default_factory=list)

    @property
    def n(self) -> int:
        return int(len(self.arrays.get("speed", ())))


def _corners(xy, yaw, length, width) -> np.ndarray:
    c, s = np.cos(yaw), np.sin(yaw)
    out = np.empty((len(xy), 4, 2))
    for k, (a, b) in enumerate(((0.5, 0.5), (0.5, -0.5), (-0.5, -0.5), (-0.5, 0.5))):
        out[:, k, 0] = xy[:, 0] + a * length * c - b * width * s
        out[:, k, 1] = xy[:, 1] + a * length * s + b * width * c
    return out


def box_overlaps(ego_c: np.ndarray, others: np.ndarray) -> np.ndarray:
    """Separating-axis test: ego corners (4, 2) vs others (K, 4, 2) -> (K,) bool."""
    if len(others) == 0:
        return np.zeros(0, dtype=bool)
    hit = np.ones(len(others), dtype=bool)
    polys = [np.broadcast_to(ego_c, others.shape), others]
    for poly in polys:
        for e in range(2):  # two edge directions per rectangle
            ax = poly[:, e + 1] - poly[:, e]
            ax = np.stack([-ax[:, 1], ax[:, 0]], axis=1)
            pa = np.einsum("kij,kj->ki", np.broadcast_to(ego_c, others.shape), ax)
            pb = np.einsum("kij,kj->ki", others, ax)
            hit &= ~((pa.max(1) < pb.min(1)) | (pb.max(1) < pa.min(1)))
    return hit


def ego_collision(snap: Any, rear_to_centre_m: float) -> str:
    """Id of an actor the ego touches ('' if none): SUMO's report, else box overlap.

    SUMO's 'junction' reports are skipped: for the moved ego SUMO uses its own shape along
    the matched internal lane, and it reports contacts there while the boxes are ~1 m apart
    (seen on ped_grid/grid_tls double turn lanes); the box test below still catches real ones.
    """
    for col in snap.sumo_collisions:
        if str(col[2]).lower() != "junction":
            return col[1] if col[0] == "ego" else col[0]
    e = snap.ego
    if e.speed_mps < 0.1:
        return ""  # Bench2Drive ignores contacts while the ego stands
    cxy = np.array([[e.x_m + rear_to_centre_m * math.cos(e.yaw_rad),
                     e.y_m + rear_to_centre_m * math.sin(e.yaw_rad)]])
    ego_c = _corners(cxy, np.array([e.yaw_rad]), np.array([snap.ego_length_m]),
                     np.array([snap.ego_width_m]))[0]
    for actors in (snap.vehicles, snap.persons):
        if not len(actors):
            continue
        xy = np.asarray(actors.xy_m, dtype=np.float64)
        near = np.hypot(*(xy - cxy[0]).T) < 12.0
        if not near.any():
            continue
        oc = _corners(xy[near], np.asarray(actors.yaw_rad)[near], np.asarray(actors.length_m)[near],
                      np.asarray(actors.width_m)[near])
        hit = box_overlaps(ego_c, oc)
        if hit.any():
            return np.asarray(actors.ids)[near][int(np.argmax(hit))]
    return ""


def _on_road(static: Any, ego: Any, wc: Any, margin_m: float = 0.2,
             ahead_s: tuple[float, ...] = (0.0, 0.5, 1.0)) -> bool:
    """The ego box, grown by margin_m [m] on every side, lies on the drivable area now and
    after ahead_s [s] of straight motion (a heading error must not aim it off the road)."""
    from lcs_sumo.world.collision import box_corners

    d = wc.wheelbase_m + wc.front_overhang_m - 0.5 * wc.ego_length_m
    c, s = math.cos(ego.yaw_rad), math.sin(ego.yaw_rad)
    pts = []
    for t_s in ahead_s:
        fwd = d + ego.speed_mps * t_s
        pts.append(box_corners(ego.x_m + fwd * c, ego.y_m + fwd * s, ego.yaw_rad,
                               wc.ego_length_m + 2 * margin_m, wc.ego_width_m + 2 * margin_m))
    return bool(np.all(static.drivable.lookup(np.concatenate(pts).astype(np.float64))))


def drive_route(route: Any, config: CollectConfig, world_config: Any = None,
                renderer: Any = None) -> RouteData:
    """Run the expert on ``route`` once and return its samples (see module doc).

    Mirrors :func:`lcs_sumo.evaluate.episode.run_episode`: command from the monitor's
    progress, observe, act, control, (perturb), simulate, monitor. The route ends at the
    first collision (its samples are then dropped by the caller) or when run_episode's
    would: completion, a terminal infraction or the time cap. "Collision" here means
    contact with a vehicle or person (:func:`ego_collision`); leaving the drivable area
    (the monitor's collision_layout) is logged in the status record but keeps the samples,
    whose labels lead back to the lane.
    """
    from lcs_sumo.control import TwoStageController
    from lcs_sumo.evaluate.episode import Privileged, end_status
    from lcs_sumo.observe.bev import BevRenderer
    from lcs_sumo.world.monitors import EpisodeMonitor, MonitorConfig
    from lcs_sumo.world.session import WorldConfig, WorldSession

    wc = world_config or WorldConfig()
    t0 = time.perf_counter()
    bev_r = renderer or BevRenderer(route.net_path)
    blank = np.zeros(bev_r.spec.shape, dtype=np.uint8)
    drv, ctl = ExpertDriver(), TwoStageController()
    pert = Perturber(config.perturbation, route_rng(config.seed, route.seed, route.route_id))
    seg_steps = max(1, int(round(config.perturbation.segment_s / wc.step_length_s)))
    rear_to_centre = wc.wheelbase_m + wc.front_overhang_m - 0.5 * wc.ego_length_m
    bufs: dict[str, list] = {k: [] for k in ("bev", "speed", "command", "path", "speed_wps")}
    status, collision, n_pert, steps, sim_t = "Failed: route_timeout", "", 0, 0, 0.0
    infractions: list = []
    world = WorldSession(route, wc)
    try:
        snap = world.reset()
        plan = world.plan
        monitor = EpisodeMonitor(plan, world.static, world.libsumo, wc.step_length_s,
                                 MonitorConfig(), t0_s=snap.time_s)
        ctl.reset()
        drv.reset(route)
        cap_steps = int(math.ceil(monitor.time_cap_s / wc.step_length_s)) + 2
        still_s = 0.0
        for step in range(cap_steps):
            route_s = monitor.progress_m
            command = int(plan.command_at(route_s))
            still_s = still_s + wc.step_length_s if snap.ego.speed_mps < 0.1 else 0.0
            every = config.every * (config.still_thin if still_s > config.still_after_s else 1)
            sample = step % every == 0
            bev = bev_r.render(snap) if sample else blank  # the expert never reads the BEV
            obs = Observation(bev, float(snap.ego.speed_mps), Command(command),
                              Privileged(snap, plan, route, route_s, step))
            wp = drv.act(obs)
            if sample:
                bufs["bev"].append(bev)
                bufs["speed"].append(snap.ego.speed_mps)
                bufs["command"].append(command)
                bufs["path"].append(wp.path_m)
                bufs["speed_wps"].append(wp.speed_m)
            nxt, _ = ctl.step(snap.ego, wp, wc.step_length_s)
            # perturb right before a sampled step, so the next sample sees the new state
            if config.perturb and step % seg_steps == seg_steps - 1 and \
                    (step + 1) % config.every == 0:
                nxt, kind = pert.maybe(nxt, snap, route_s, plan.length_m,
                                       lambda e: _on_road(world.static, e, wc))
                n_pert += bool(kind)
            snap = world.step(nxt)
            reason = monitor.update(snap)
            steps = step + 1
            collision = ego_collision(snap, rear_to_centre)
            if collision:
                status = "Failed: collision"
                break
            ended = end_status(reason, monitor.rc)
            if ended is not None:
                status = ended
                break
        sim_t = steps * wc.step_length_s
        infractions = list(monitor.infractions)
    finally:
        world.close()
    n = len(bufs["speed"])
    arrays = {
        "bev": np.asarray(bufs["bev"], dtype=np.uint8).reshape((n,) + tuple(bev_r.spec.shape)),
        "speed": np.asarray(bufs["speed"], dtype=np.float32).reshape(n),
        "command": np.asarray(bufs["command"], dtype=np.int64).reshape(n),
        "path": np.asarray(bufs["path"], dtype=np.float32).reshape(n, N_PATH, 2),
        "speed_wps": np.asarray(bufs["speed_wps"], dtype=np.float32).reshape(n, N_SPEED, 2),
        "route_id": np.asarray([route.route_id] * n, dtype=str).reshape(n),
        "town": np.asarray([route.town] * n, dtype=str).reshape(n),
    }
    return RouteData(route.route_id, route.town, status, arrays, steps, sim_t,
                     time.perf_counter() - t0, n_pert, collision or "",
                     [(i.kind, round(float(i.time_s), 2), str(i.other)) for i in infractions])
