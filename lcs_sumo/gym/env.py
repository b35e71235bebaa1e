"""``CommandDriveEnv``: the harness's episode loop (lcs_sumo.evaluate.episode) as a Gymnasium env.

One ``step`` is one decision of the runner: ``decision_every`` simulation steps (default 2,
10 Hz at dt 0.05 s), the same controller, world, monitors and time cap as ``lcs_sumo.run``,
so an agent scored here gets the runner's RC, penalty and DS. Envs default to
``sumo="auto"``, so several of them run in one process (vector envs, ``check_env``).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import gymnasium
import numpy as np
from gymnasium import spaces

from lcs_sumo.core.commands import NAV_FAR_M, Command
from lcs_sumo.core.driving import N_PATH, N_SPEED, Observation, ObservationSpec, Waypoints
from lcs_sumo.core.errors import UnknownNameError

#: Bound [m] of every waypoint coordinate in the waypoint action spaces (2.5 s at 40 m/s).
WAYPOINT_BOUND_M = 100.0
ACTION_TYPES = ("waypoints", "waypoints_flat", "control")
#: The action types with a Box space, which ``normalize_actions`` rescales to [-1, 1].
BOX_ACTION_TYPES = ("waypoints_flat", "control")
_TIMEOUT = "Failed: route_timeout"


def max_speed_mps() -> float:
    """The observation's speed bound [m/s]: the motion model's cap (the ego never exceeds it)."""
    from lcs_sumo.control.bicycle import BicycleConfig

    return float(BicycleConfig().max_speed_mps)


def observation_space(spec: ObservationSpec | None = None) -> spaces.Dict:
    """The Gymnasium space of a policy observation spec (the harness's by default); every
    bound is finite, as RL libraries that normalise observations need."""
    if spec is None:
        from lcs_sumo.policy.base import harness_observation

        spec = harness_observation()
    return spaces.Dict({
        "bev": spaces.Box(0, 255, spec.bev_shape, dtype=np.uint8),
        "speed": spaces.Box(0.0, max_speed_mps(), (1,), dtype=np.float32),  # [m/s]
        "command": spaces.Discrete(len(Command)),  # command id, 0 = null
        "distance": spaces.Box(0.0, NAV_FAR_M, (1,), dtype=np.float32),  # to its decision [m]
    })


def action_space(action_type: str) -> spaces.Space:
    """Waypoints [m] (ego frame; a Dict, or one flat Box of path then speed points) or
    control: [front-wheel angle target [rad], acceleration [m/s^2]] within the bicycle's
    limits."""
    if action_type == "waypoints":
        b = WAYPOINT_BOUND_M
        return spaces.Dict({"path": spaces.Box(-b, b, (N_PATH, 2), dtype=np.float32),
                            "speed": spaces.Box(-b, b, (N_SPEED, 2), dtype=np.float32)})
    if action_type == "waypoints_flat":
        return spaces.Box(-WAYPOINT_BOUND_M, WAYPOINT_BOUND_M, (2 * (N_PATH + N_SPEED),),
                          dtype=np.float32)
    if action_type == "control":
        from lcs_sumo.control.bicycle import BicycleConfig

        c = BicycleConfig()
        return spaces.Box(np.array([-c.max_steer_rad, -c.max_brake_mps2], dtype=np.float32),
                          np.array([c.max_steer_rad, c.max_accel_mps2], dtype=np.float32),
                          dtype=np.float32)
    raise UnknownNameError("action type", str(action_type), ACTION_TYPES)


def normalized_space(space: spaces.Box) -> spaces.Box:
    """[-1, 1] in every component of ``space`` (see :func:`denormalize`)."""
    return spaces.Box(-1.0, 1.0, space.shape, dtype=np.float32)


def denormalize(action: Any, space: spaces.Box) -> np.ndarray:
    """A normalised action in ``space``'s units: per component, linear on each side of 0,
    so 0 -> 0, +1 -> the upper bound, -1 -> the lower bound (``a * high`` for a >= 0,
    ``-a * low`` below). 0 stays "no steer, no acceleration" though the control bounds are
    asymmetric (3 m/s^2 up, 8 m/s^2 down); an affine map would make 0 a brake. Values are
    clipped to [-1, 1] first, as SB3 clips a Gaussian policy's samples to the space."""
    a = np.asarray(action, dtype=np.float64)
    if a.shape != space.shape:
        raise ValueError(f"expected a normalised action of shape {space.shape}, got {a.shape}")
    if not np.all(np.isfinite(a)):
        raise ValueError("expected a finite normalised action, got NaN or inf")
    a = np.clip(a, -1.0, 1.0)
    return np.where(a >= 0.0, a * space.high.astype(np.float64),
                    -a * space.low.astype(np.float64))


def to_waypoints(action: Any, action_type: str) -> Waypoints:
    """A waypoint action (Dict or flat) as float64 Waypoints; values pass unclipped."""
    if action_type == "waypoints":
        if not isinstance(action, dict) or set(action) != {"path", "speed"}:
            raise ValueError(f"expected a dict with keys 'path' and 'speed', got {action!r:.80}")
        return Waypoints(np.asarray(action["path"], dtype=np.float64),
                         np.asarray(action["speed"], dtype=np.float64))
    flat = np.asarray(action, dtype=np.float64)
    if flat.shape != (2 * (N_PATH + N_SPEED),):
        raise ValueError(f"expected a flat action of shape ({2 * (N_PATH + N_SPEED)},), "
                         f"got {flat.shape}")
    return Waypoints(flat[:2 * N_PATH].reshape(N_PATH, 2), flat[2 * N_PATH:].reshape(N_SPEED, 2))


def driver_observation(obs: dict, info: dict) -> Observation:
    """The Observation a :class:`~lcs_sumo.core.driving.Driver` gets in the runner, from a
    step's obs and info (needs ``privileged=True``): a privileged driver drives through the
    env with ``driver.act(driver_observation(obs, info))``."""
    priv = info.get("privileged")
    if priv is None:
        raise ValueError("expected info['privileged'], got none (make the env with "
                         "privileged=True)")
    return Observation(obs["bev"], float(priv.snapshot.ego.speed_mps), Command(int(obs["command"])),
                       priv)


def running_penalty(monitor: Any) -> float:
    """Bench2Drive's P so far: the infractions' factors x (1 - share outside route lanes)."""
    from lcs_sumo.metrics.route import infraction_factor, outside_lanes_pct

    pct = outside_lanes_pct(monitor.outside_m, monitor.distance_m)
    return infraction_factor(monitor.infractions) * (1.0 - pct / 100.0)


class CommandDriveEnv(gymnasium.Env):
    """Closed-loop command-conditioned driving on a route suite, one decision per step.

    Observation (the harness's policy observation): ``bev`` (10, 96, 96) uint8 (the ``nav``
    raster), ``speed`` (1,) float32 in [0, 40] [m/s] (the motion model's cap),
    ``command`` the command id (0 = null), ``distance`` (1,) float32 in [0, 60] to the
    command's decision point [m]. Action (``action_type``): ``"waypoints"`` {"path": (20, 2),
    "speed": (10, 2)} [m] in the ego frame, each coordinate within +-100 m, driven through
    the harness's controller exactly as a policy's waypoints; ``"waypoints_flat"`` the same
    as one (60,) vector (path then speed points, x then y); ``"control"`` [steer [rad] within
    +-0.6, accel [m/s^2] within [-8, 3]] applied through the motion model on every
    simulation step of the decision.

    ``normalize_actions=True`` (Box types only) makes the action space [-1, 1] in every
    component, as RL libraries expect: per component, linear on each side of 0, so 0 -> 0,
    +1 -> the upper bound and -1 -> the lower bound (control: ``steer = 0.6 a0`` rad,
    ``accel = 3 a1`` m/s^2 for a1 >= 0 and ``8 a1`` below; waypoints: ``100 a`` m), values
    outside [-1, 1] clipped. :func:`denormalize` is the map.

    Reward: ``DS_t - DS_{t-1}`` with ``DS_t = RC_t x P_t`` (RC [%] of the route completed so
    far, P the running Bench2Drive penalty: infraction factors x (1 - share driven outside
    route lanes)), i.e. RC progress weighted by the penalty minus the DS an infraction
    costs when it happens; an episode's rewards sum to its final DS (0..100).
    ``terminated``: the route ended Completed or Failed (infraction, deviation, blocked);
    ``truncated``: the time cap (``Failed: route_timeout``).

    info: ``route_id``, ``status`` (None while running), ``rc``, ``penalty``, ``ds``,
    ``infractions`` (list of dicts kind, time_s, other, x_m, y_m) and, when ``privileged``,
    ``privileged`` (the snapshot, plan and route the expert reads; off by default since a
    learned agent must not read it and it is neither comparable nor cheap to pickle).
    ``result`` holds the EpisodeResult of the last finished episode.

    ``sumo`` (lcs_sumo.world.sumo_api): ``"auto"`` (default) drives an episode through
    libsumo when no other simulation holds it in this process, else through its own traci
    connection, so several envs run side by side in one process (``check_env`` on
    ``gymnasium.make``, ``SyncVectorEnv``, SB3's ``DummyVecEnv``) and ``AsyncVectorEnv``'s
    worker processes each get libsumo; ``"traci"`` always a connection, ``"libsumo"``
    refuses a second one. Both backends give the same episodes step for step; traci costs
    a socket round trip per SUMO call. It replaces ``config.sumo`` when ``config`` is given.
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 10}

    def __init__(self, routes: str | Sequence[Any] = "smoke", action_type: str = "waypoints",
                 decision_every: int = 2, render_mode: str | None = None,
                 privileged: bool = False, config: Any = None, sumo: str = "auto",
                 normalize_actions: bool = False):
        import dataclasses

        from lcs_sumo.evaluate.episode import EpisodeConfig
        from lcs_sumo.world.sumo_api import check_backend

        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise UnknownNameError("render mode", str(render_mode), self.metadata["render_modes"])
        if isinstance(routes, str):
            from lcs_sumo.routes.suite import load_suite

            routes = load_suite(routes)
        self.routes = list(routes)
        if not self.routes:
            raise ValueError("expected at least one route, got none")
        self._by_id = {r.route_id: r for r in self.routes}
        check_backend(sumo)
        self.config = dataclasses.replace(config or EpisodeConfig(decision_every=decision_every),
                                          sumo=sumo)
        self.action_type = action_type
        #: the space actions are in units of (the action space unless normalised)
        self.unit_action_space = action_space(action_type)
        self.normalize_actions = bool(normalize_actions)
        if self.normalize_actions:
            if action_type not in BOX_ACTION_TYPES:
                raise ValueError(f"expected normalize_actions with an action type in "
                                 f"{list(BOX_ACTION_TYPES)}, got {action_type!r}")
            self.action_space = normalized_space(self.unit_action_space)
        else:
            self.action_space = self.unit_action_space
        self.observation_space = observation_space()
        self._max_speed = float(self.observation_space["speed"].high[0])
        self.render_mode = render_mode
        self.privileged = privileged
        self.metadata = {**self.metadata,
                         "render_fps": 1.0 / (self.config.dt_s * self.config.decision_every)}
        self.episode: Any = None
        self.result: Any = None
        self._renderers: dict[str, Any] = {}  # BEV renderer per network path
        self._ds = 0.0
        self._obs: dict | None = None

    # -- Gymnasium API ----------------------------------------------------------------------
    def reset(self, *, seed: int | None = None, options: dict | None = None
              ) -> tuple[dict, dict]:
        """Start an episode on ``options["route_id"]`` or on a route the seeded RNG picks."""
        from lcs_sumo.evaluate.episode import Episode
        from lcs_sumo.observe.bev import BevRenderer

        super().reset(seed=seed)
        self.close()
        route_id = (options or {}).get("route_id")
        if route_id is None:
            route = self.routes[int(self.np_random.integers(len(self.routes)))]
        elif route_id in self._by_id:
            route = self._by_id[route_id]
        else:
            raise UnknownNameError("route", str(route_id), self._by_id)
        key = str(route.net_path)
        if key not in self._renderers:
            self._renderers[key] = BevRenderer(route.net_path)
        self.episode = ep = Episode(route, None, self.config, bev_renderer=self._renderers[key])
        obs = ep.start()
        self._ds = self._score()
        return self._observation(obs), self._info()

    def step(self, action: Any) -> tuple[dict, float, bool, bool, dict]:
        """One decision: ``decision_every`` simulation steps under ``action``."""
        ep = self.episode
        if ep is None or ep.done:
            raise ValueError("expected a running episode, got none (call reset())")
        if self.normalize_actions:
            action = denormalize(action, self.unit_action_space)
        if self.action_type == "control":
            a = np.asarray(action, dtype=np.float64)
            if a.shape != (2,):
                raise ValueError(f"expected a control action of shape (2,), got {a.shape}")
            control, waypoints = (float(a[0]), float(a[1])), None
        else:
            control, waypoints = None, to_waypoints(action, self.action_type)
        for k in range(self.config.decision_every):
            if control is not None:
                ep.step(control=control)
            else:
                ep.step(waypoints if k == 0 else None)
            if ep.done:
                break
        ds = self._score()
        reward, self._ds = ds - self._ds, ds
        if ep.done:
            obs = self._final_observation()
            info = self._info()
            self.result = ep.finish()
        else:
            obs, info = self._observation(ep.observe()), self._info()
        truncated = ep.done and ep.status == _TIMEOUT
        return obs, float(reward), bool(ep.done and not truncated), bool(truncated), info

    def render(self) -> np.ndarray | None:
        """The current BEV in colour (lcs_sumo.report.video), with the last waypoint path."""
        if self.render_mode is None or self.episode is None or self._obs is None:
            return None
        from lcs_sumo.report.video import compose_frame

        ep = self.episode
        path = None if ep.waypoints is None else np.asarray(ep.waypoints.path_m)
        return compose_frame({"bev": self._obs["bev"], "command": int(self._obs["command"]),
                              "speed": float(self._obs["speed"][0]), "path": path,
                              "t": ep.step_index * self.config.dt_s})

    def close(self) -> None:
        """End the SUMO session of the current episode (idempotent)."""
        if self.episode is not None:
            self.episode.close()

    @property
    def sumo_backend(self) -> str | None:
        """"libsumo" or "traci": what the running episode's world talks to; None between."""
        return None if self.episode is None else self.episode.world.backend

    # -- helpers ------------------------------------------------------------------------------
    def _observation(self, obs: Observation | None) -> dict:
        if obs is None:
            raise ValueError("expected an observation at a decision step, got none")
        return self._pack(obs.bev, obs.speed_mps, obs.command, obs.distance_m)

    def _final_observation(self) -> dict:
        ep = self.episode
        command, distance = ep.plan.navigation_at(ep.monitor.progress_m,
                                                  ep.snapshot.ego_lane_id, ep.navigation)
        return self._pack(ep.bev(), ep.snapshot.ego.speed_mps, Command(command), distance)

    def _pack(self, bev: np.ndarray, speed_mps: float, command: Command,
              distance_m: float) -> dict:
        self._obs = {"bev": np.array(bev, dtype=np.uint8, copy=True),
                     "speed": np.array([min(max(float(speed_mps), 0.0), self._max_speed)],
                                       dtype=np.float32),
                     "command": np.int64(int(command)),
                     "distance": np.array([float(distance_m)], dtype=np.float32)}
        return self._obs

    def _score(self) -> float:
        """DS so far = RC [%] x P (metrics.route's definitions on the running monitor)."""
        m = self.episode.monitor
        rc = float(m.rc)
        rc = min(100.0, max(0.0, rc)) if math.isfinite(rc) else 0.0
        return rc * running_penalty(m)

    def _info(self) -> dict:
        ep = self.episode
        m = ep.monitor
        rc = min(100.0, max(0.0, float(m.rc)))
        info = {"route_id": ep.route.route_id, "status": ep.status, "rc": rc,
                "penalty": running_penalty(m), "ds": self._ds,
                "infractions": [{"kind": i.kind, "time_s": float(i.time_s), "other": i.other,
                                 "x_m": float(i.x_m), "y_m": float(i.y_m)}
                                for i in m.infractions]}
        if self.privileged:
            info["privileged"] = None if ep.done else ep.observation.privileged
        return info
