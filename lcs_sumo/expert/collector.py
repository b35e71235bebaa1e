"""One route of training data: run_episode with three callbacks.

:class:`SampleRecorder` keeps a sample every K steps (the BEV, speed, navigation input and
the labels: the driven waypoints, or a labelling driver's for the same observation),
:class:`lcs_sumo.expert.perturb.PerturbCallback` perturbs the ego state before sampled
steps, and :class:`CollisionStop` ends the route at the first contact (SUMO's list plus an
oriented-box test), because an expert route that ends in a collision is dropped from the
data set. The expert drives with a blank BEV (it never reads it); the BEV is only rendered
for sampled steps. DAgger (:func:`drive_route` with a ``policy``): the policy drives, mixed
with the expert (:class:`MixedDriver`), and the expert labels every visited state.
"""

from __future__ import annotations

import math
import time
from dataclasses import asdict, dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np

from lcs_sumo.core.commands import Command
from lcs_sumo.core.driving import N_PATH, N_SPEED, Driver, Observation, Waypoints
from lcs_sumo.evaluate.callbacks import EpisodeCallback
from lcs_sumo.expert.expert_driver import ExpertDriver
from lcs_sumo.expert.perturb import PerturbCallback, PerturbConfig, Perturber, route_rng

LANE_CHANGES = (Command.CHANGELANELEFT, Command.CHANGELANERIGHT)

if TYPE_CHECKING:
    from lcs_sumo.core.snapshot import Snapshot
    from lcs_sumo.evaluate.episode import Episode


@dataclass(frozen=True)
class CollectConfig:
    """every: sample every K simulation steps (5 -> 4 Hz at 0.05 s); seed: collection seed
    (perturbations); perturb: on/off; once the ego has stood still for still_after_s [s],
    only every still_thin-th sample is kept (1, the default, keeps standstill frames at the
    full rate: a policy must learn when to start again). Episodes end as run_episode's do
    (EpisodeMonitor: completion, terminal infractions, time cap) or at the first collision.
    dagger_beta: in a DAgger run, the chance per decision that the expert's waypoints steer
    instead of the policy's. lane_change_every: the sampling step while a lane-change
    command is in force (given only in its short window, it would otherwise yield about 4
    samples per change at 2 Hz). starts: ``base`` (every route at its base, as evaluation) or
    ``mixed`` (each route at its base, standing at its first stop line or on its first
    roundabout ring: lcs_sumo.expert.starts)."""

    every: int = 5
    seed: int = 0
    perturb: bool = True
    perturbation: PerturbConfig = field(default_factory=PerturbConfig)
    still_after_s: float = 5.0
    still_thin: int = 1
    dagger_beta: float = 0.5
    lane_change_every: int = 1
    starts: str = "base"

    def __post_init__(self) -> None:
        if not (isinstance(self.every, int) and self.every >= 1):
            raise ValueError(f"expected every >= 1 (steps), got {self.every!r}")
        if not (isinstance(self.still_thin, int) and self.still_thin >= 1):
            raise ValueError(f"expected still_thin >= 1, got {self.still_thin!r}")
        if not (isinstance(self.lane_change_every, int) and self.lane_change_every >= 1):
            raise ValueError(f"expected lane_change_every >= 1, got {self.lane_change_every!r}")
        if not 0.0 <= self.dagger_beta <= 1.0:
            raise ValueError(f"expected dagger_beta in [0, 1], got {self.dagger_beta!r}")
        from lcs_sumo.expert.starts import START_MODES

        if self.starts not in START_MODES:
            raise ValueError(f"expected starts in {START_MODES}, got {self.starts!r}")

    def to_dict(self) -> dict[str, Any]:
        """The manifest's config; ``starts`` only when not ``base``, so data sets collected
        before the option existed resume with the same config."""
        d = asdict(self)
        if d["starts"] == "base":
            del d["starts"]
        return d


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
    start: str = "base"

    @property
    def n(self) -> int:
        return int(len(self.arrays.get("speed", ())))


def ego_collision(snap: Any, rear_to_centre_m: float) -> str:
    """Id of an actor the ego touches ('' if none), by the judges' rule
    (lcs_sumo.world.monitors): a SUMO collision report of any type counts only where the two
    boxes, grown by the monitor's report margin, touch (SUMO mirrors the moved ego's box when
    it matches it to a lane facing the other way, and checks junctions with its own shape
    along the matched internal lane); otherwise the plain box test decides. Contacts while
    the ego stands do not count (Bench2Drive ignores them; so does the monitor)."""
    e = snap.ego
    if e.speed_mps < 0.1:
        return ""
    cx = e.x_m + rear_to_centre_m * math.cos(e.yaw_rad)
    cy = e.y_m + rear_to_centre_m * math.sin(e.yaw_rad)
    reported = [victim if collider == "ego" else collider
                for collider, victim, _ in snap.sumo_collisions]
    if reported:
        from lcs_sumo.world.monitors import near_boxes

        near = near_boxes(snap, cx, cy)
        for other in reported:
            if other in near:
                return other
    from lcs_sumo.world.collision import overlaps

    for actors in (snap.vehicles, snap.persons):
        if not len(actors):
            continue
        hit = overlaps(cx, cy, e.yaw_rad, snap.ego_length_m,
                       snap.ego_width_m, np.asarray(actors.xy_m, dtype=np.float64),
                       np.asarray(actors.yaw_rad, dtype=np.float64),
                       np.asarray(actors.length_m, dtype=np.float64),
                       np.asarray(actors.width_m, dtype=np.float64))
        if hit.any():
            return str(np.asarray(actors.ids)[int(np.argmax(hit))])
    return ""


def _on_road(static: Any, ego: Any, wc: Any, margin_m: float = 0.2,
             ahead_s: tuple[float, ...] = (0.0, 0.5, 1.0)) -> bool:
    """The ego box, grown by margin_m [m] on every side, lies on the drivable area now and
    after ahead_s [s] of straight motion (a heading error must not aim it off the road)."""
    from lcs_sumo.world.collision import box_corners

    d = wc.vehicle.rear_to_centre_m
    c, s = math.cos(ego.yaw_rad), math.sin(ego.yaw_rad)
    pts = []
    for t_s in ahead_s:
        fwd = d + ego.speed_mps * t_s
        pts.append(box_corners(ego.x_m + fwd * c, ego.y_m + fwd * s, ego.yaw_rad,
                               wc.vehicle.length_m + 2 * margin_m, wc.vehicle.width_m + 2 * margin_m))
    return bool(np.all(static.drivable.lookup(np.concatenate(pts).astype(np.float64))))


class SampleRecorder(EpisodeCallback):
    """Training samples of one episode: every ``config.every`` steps, every
    ``config.still_thin``-th of those once the ego has stood for ``config.still_after_s``.

    A sample is the step's BEV, speed [m/s], command and labels: the waypoints that steer
    (the driver is the expert), or ``labeller``'s for the same observation when given
    (DAgger: a policy drives, the expert labels). The labeller is reset with the route and
    asked at every decision, sampled or not, so its state follows the episode. Samples are
    taken on decision steps only.
    """

    KEYS = ("bev", "speed", "command", "distance", "path", "speed_wps", "route_s")

    def __init__(self, config: CollectConfig, labeller: Any = None):
        self.config, self.labeller = config, labeller
        self.bufs: dict[str, list] = {k: [] for k in self.KEYS}
        self.still_s = 0.0

    def on_episode_start(self, ep: Episode) -> None:
        self.bufs = {k: [] for k in self.KEYS}
        self.still_s = 0.0
        if self.labeller is not None:
            self.labeller.reset(ep.route)

    def on_step_start(self, ep: Episode) -> None:
        still = ep.snapshot.ego.speed_mps < 0.1
        self.still_s = self.still_s + ep.config.dt_s if still else 0.0

    def on_decision(self, ep: Episode, obs: Observation, waypoints: Waypoints) -> None:
        c = self.config
        labels = waypoints if self.labeller is None else self.labeller.act(obs)
        every = c.every * (c.still_thin if self.still_s > c.still_after_s else 1)
        if obs.command in LANE_CHANGES:
            every = c.lane_change_every
        if ep.step_index % every == 0:
            b = self.bufs
            b["bev"].append(ep.bev())
            b["speed"].append(ep.snapshot.ego.speed_mps)
            b["command"].append(int(obs.command))
            b["distance"].append(float(obs.distance_m))
            b["path"].append(labels.path_m)
            b["speed_wps"].append(labels.speed_m)
            # route progress: maps the sample to its decision event (lcs_sumo.gap.imbalance)
            b["route_s"].append(float(ep.snapshot.progress.s_m))

    def arrays(self, route: Any, bev_shape: tuple[int, ...], source: str = "expert"
               ) -> dict[str, np.ndarray]:
        """The samples as the shard arrays of docs/ARCHITECTURE.md (Dataset)."""
        b, n = self.bufs, len(self.bufs["speed"])
        return {
            "bev": np.asarray(b["bev"], dtype=np.uint8).reshape((n,) + tuple(bev_shape)),
            "speed": np.asarray(b["speed"], dtype=np.float32).reshape(n),
            "command": np.asarray(b["command"], dtype=np.int64).reshape(n),
            "distance": np.asarray(b["distance"], dtype=np.float32).reshape(n),
            "path": np.asarray(b["path"], dtype=np.float32).reshape(n, N_PATH, 2),
            "speed_wps": np.asarray(b["speed_wps"], dtype=np.float32).reshape(n, N_SPEED, 2),
            "route_s": np.asarray(b["route_s"], dtype=np.float32).reshape(n),
            "route_id": np.asarray([route.route_id] * n, dtype=str).reshape(n),
            "town": np.asarray([route.town] * n, dtype=str).reshape(n),
            "source": np.asarray([source] * n, dtype=str).reshape(n),
        }


class CollisionStop(EpisodeCallback):
    """Ends the episode ("Failed: collision") at the first contact of :func:`ego_collision`;
    ``collision`` holds the other actor's id ('' while there is none)."""

    def __init__(self) -> None:
        self.collision = ""
        self._rear_to_centre_m = 0.0

    def on_episode_start(self, ep: Episode) -> None:
        wc = ep.world.config
        self._rear_to_centre_m = wc.vehicle.rear_to_centre_m
        self.collision = ""

    def on_step_end(self, ep: Episode, snapshot: Snapshot, reason: str | None) -> None:
        self.collision = ego_collision(snapshot, self._rear_to_centre_m)
        if self.collision:
            ep.stop("Failed: collision")


class MixedDriver(Driver):
    """DAgger's driver: at each decision the expert's waypoints steer with probability
    ``beta`` (a seeded draw), else the policy's; both are asked every time, so either one's
    state follows the episode. ``observation`` is the policy's (what the episode renders).
    ``labels()`` is the run's labeller: the expert's waypoints of the same decision, which a
    second expert would only compute again."""

    def __init__(self, policy: Any, expert: Any, beta: float, rng: np.random.Generator):
        self.policy, self.expert, self.beta, self.rng = policy, expert, float(beta), rng
        self.observation = policy.observation
        self._last: tuple[Observation, Waypoints] | None = None

    def reset(self, route: Any) -> None:
        self.policy.reset(route)
        self.expert.reset(route)
        self._last = None

    def act(self, obs: Observation) -> Waypoints:
        own, expert = self.policy.act(obs), self.expert.act(obs)
        self._last = (obs, expert)
        return expert if self.rng.random() < self.beta else own

    def labels(self) -> Any:
        return _ExpertLabels(self)


class _ExpertLabels(Driver):
    """SampleRecorder's labeller for a MixedDriver: its expert's waypoints for the decision
    just made (the recorder asks right after the driver acted on the same observation)."""

    def __init__(self, mixed: MixedDriver):
        self.mixed = mixed

    def reset(self, route: Any) -> None:
        """Nothing: the episode resets the mixed driver, and with it the expert."""

    def act(self, obs: Observation) -> Waypoints:
        last = self.mixed._last
        if last is None or last[0] is not obs:
            raise ValueError("expected the labels of the decision the mixed driver just made")
        return last[1]


def drive_route(route: Any, config: CollectConfig, world_config: Any = None,
                renderer: Any = None, policy: Any = None) -> RouteData:
    """Run the expert on ``route`` once and return its samples (see module doc). With a
    ``policy`` (a Driver, e.g. a PolicyDriver): DAgger, the policy drives mixed with the
    expert (``config.dagger_beta``), the expert labels every sample, nothing is perturbed,
    and a collision keeps the samples before it (their labels show the way out).

    The route ends at the first collision (its samples are then dropped by the caller) or
    when any episode would: completion, a terminal infraction or the time cap. "Collision"
    here means contact with a vehicle or person (:func:`ego_collision`); leaving the
    drivable area (the monitor's collision_layout) is logged in the status record but keeps
    the samples, whose labels lead back to the lane.
    """
    from lcs_sumo.evaluate.episode import EpisodeConfig, run_episode
    from lcs_sumo.observe.bev import BevRenderer
    from lcs_sumo.world.session import WorldConfig

    wc = world_config or WorldConfig()
    t0 = time.perf_counter()
    plan, start = None, "base"
    if config.starts != "base":
        import dataclasses

        from lcs_sumo.expert.starts import choose_start
        from lcs_sumo.routes.netinfo import load_net, roundabout_of
        from lcs_sumo.routes.plan import RoutePlan

        net = load_net(route.net_path)
        plan = RoutePlan.build(net, route.edges)
        start, s0 = choose_start(route, plan, frozenset(roundabout_of(net)), config.seed,
                                 config.starts)
        wc = dataclasses.replace(wc, start_offset_m=s0, initial_speed_mps=0.0)
    bev_r = renderer or BevRenderer(route.net_path)
    rng = route_rng(config.seed, route.seed, route.route_id)
    driver: Any = ExpertDriver()
    labeller = None
    if policy is not None:
        driver = MixedDriver(policy, ExpertDriver(), config.dagger_beta, rng)
        labeller = driver.labels()
        declared = driver.observation
        if declared is not None and tuple(declared.bev_channels) != tuple(bev_r.spec.channels):
            from lcs_sumo.core.errors import ObservationError

            raise ObservationError(f"expected the policy to read the collected raster "
                                   f"{list(bev_r.spec.channels)}, got {list(declared.bev_channels)}")
    samples, stop = SampleRecorder(config, labeller), CollisionStop()
    callbacks: list[EpisodeCallback] = [samples]
    pert = None
    if config.perturb and policy is None:
        pert = PerturbCallback(
            Perturber(config.perturbation, rng),
            segment_steps=max(1, int(round(config.perturbation.segment_s / wc.step_length_s))),
            every=config.every, valid=lambda ep, e: _on_road(ep.world.static, e, wc))
        callbacks.append(pert)
    callbacks.append(stop)
    res = run_episode(route, driver, EpisodeConfig(dt_s=wc.step_length_s,
                                                   driver_bev=policy is not None),
                      bev_renderer=bev_r, plan=plan, callbacks=callbacks, world_config=wc)
    n_pert = pert.count if pert is not None else 0
    source = "expert" if policy is None else "dagger"
    return RouteData(route.route_id, route.town, res.status,
                     samples.arrays(route, bev_r.spec.shape, source), res.steps, res.sim_time_s,
                     time.perf_counter() - t0, n_pert, stop.collision,
                     [(i.kind, round(float(i.time_s), 2), str(i.other)) for i in res.infractions],
                     start)
