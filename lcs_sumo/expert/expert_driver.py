"""The privileged expert (in the spirit of PDM-Lite): route centreline + IDM + rules.

Each decision: project the ego on the plan, build the path that blends from the ego into the
lane-level centreline, collect obstacles on it (leaders in the corridor, persons, red/yellow
stop lines, crossing traffic at unsignalised junctions), integrate IDM over 2.5 s and read
the speed waypoints off the path. It drives through the same controller as a policy.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from lcs_sumo.core.driving import Driver, Observation, Waypoints
from lcs_sumo.core.projection import RouteProjector
from lcs_sumo.core.vehicle import EGO_VEHICLE, VehicleSpec
from lcs_sumo.expert import hazards as hz
from lcs_sumo.expert import predict as pr
from lcs_sumo.expert.idm import IdmParams, Obstacle, rollout
from lcs_sumo.expert.labels import BLEND_M, blended_path, path_waypoints, speed_waypoints, to_ego_frame
from lcs_sumo.expert.planview import PlanView, ProfileParams


@dataclass(frozen=True)
class ExpertConfig:
    """vehicle: the ego's dimensions (the world's and the bicycle's), step_m [m] path resolution, blend_m [m] recovery
    blend length, yield_zone_m [m] distance to a junction entry within which the yield rule
    runs, creep_after_s [s] waiting time after which the yield rule relaxes, predict_s [s]
    horizon and predict_margin_m [m] box margin of the predicted-conflict check."""

    vehicle: VehicleSpec = EGO_VEHICLE
    step_m: float = 0.5
    blend_m: float = BLEND_M
    yield_zone_m: float = 30.0
    creep_after_s: float = 4.0
    near_m: float = 70.0
    predict_s: float = 2.0
    predict_margin_m: float = 0.3
    idm: IdmParams = field(default_factory=IdmParams)
    profile: ProfileParams = field(default_factory=ProfileParams)
    hazards: hz.HazardParams = field(default_factory=hz.HazardParams)


def _get(priv: Any, key: str, default: Any = None) -> Any:
    if isinstance(priv, dict):
        return priv.get(key, default)
    return getattr(priv, key, default)


def _edge(lane_id: str) -> str:
    return lane_id.rsplit("_", 1)[0] if "_" in lane_id else lane_id


class ExpertDriver(Driver):
    """Privileged driver; implements :class:`lcs_sumo.core.driving.Driver`.

    Needs ``obs.privileged`` with ``snapshot`` (Snapshot) and ``plan`` (RoutePlan); ``net``
    (sumolib) is optional (speed limits, signalised nodes) and otherwise loaded from the
    route's network in :meth:`reset`. ``last`` holds the binding obstacle of the last
    decision for debugging and traces.
    """

    name = "expert"
    #: A privileged driver of the policy registry (``--policy expert``): no steering.
    learned = False
    #: It plans from ``obs.privileged`` only: the episode skips rendering a BEV for it.
    reads_bev = False
    observation_description = "privileged: world snapshot + route plan"

    def __init__(self, config: ExpertConfig | None = None):
        self.config = config or ExpertConfig()
        self.reset(None)

    def reset(self, route: Any) -> None:
        self._route = route
        self._net = None
        self._view: PlanView | None = None
        self._plan_key: int | None = None
        self._projector: RouteProjector | None = None
        self._seg: int | None = None
        self._committed: set[int] = set()
        self._wait_s = 0.0
        self._last_t: float | None = None
        self._persons_prev: dict[str, tuple[float, float, float]] = {}
        self._veh_prev: dict[str, tuple[float, float]] = {}
        self.last: dict[str, Any] = {}
        if route is not None:
            try:
                from lcs_sumo.routes.plan import load_net

                self._net = load_net(route.net_path)
            except Exception:  # no net: unsignalised everywhere, speed cap only
                self._net = None

    # -- per-plan ---------------------------------------------------------------------------
    def view_for(self, plan: Any, net: Any = None) -> PlanView:
        if self._view is None or self._plan_key != id(plan):
            self._view = PlanView(plan, net if net is not None else self._net, self.config.profile)
            self._plan_key = id(plan)
            # the plan polyline is 1 m apart: search 10 m back and 40 m ahead of the last match
            self._projector = RouteProjector(self._view.poly_m, self._view.s_m, back=10, ahead=40)
            self._seg = None
        return self._view

    def _project(self, xy: np.ndarray) -> float:
        """Arc length [m] of the ego on the plan, searched near the previous match."""
        if self._seg is None:
            s, _, self._seg = self._projector.project_global(xy)
        else:
            s, _, self._seg = self._projector.project(xy, self._seg)
        return s

    # -- decision ---------------------------------------------------------------------------
    def act(self, obs: Observation) -> Waypoints:
        priv = obs.privileged
        snap, plan = _get(priv, "snapshot"), _get(priv, "plan")
        if snap is None or plan is None:
            raise ValueError("expected obs.privileged with 'snapshot' and 'plan', got "
                             f"{type(priv).__name__}")
        return self.plan_waypoints(snap, plan, net=_get(priv, "net"))

    def plan_waypoints(self, snap: Any, plan: Any, net: Any = None) -> Waypoints:
        """Labels for the ego state in ``snap`` (works for perturbed states too)."""
        c, p = self.config, self.config.hazards
        view = self.view_for(plan, net)
        ego = snap.ego
        v = max(float(ego.speed_mps), 0.0)
        xy = np.array([ego.x_m, ego.y_m], dtype=np.float64)
        s_ego = self._project(xy)
        dt = 0.0 if self._last_t is None else max(float(snap.time_s) - self._last_t, 0.0)
        self._last_t = float(snap.time_s)

        length, width = float(snap.ego_length_m), float(snap.ego_width_m)
        front = c.vehicle.rear_to_front_m
        half_w = 0.5 * width
        look = float(np.clip(4.0 * v + 12.0, 40.0, 70.0))
        step = c.step_m
        path_w = blended_path(view.poly_m, view.s_m, xy, s_ego, look, c.blend_m, step)
        d = np.diff(path_w, axis=0)
        head = np.arctan2(d[:, 1], d[:, 0])
        head = np.concatenate([head, head[-1:]])
        path_s = s_ego + np.arange(len(path_w)) * step  # plan arc length of each path point

        obstacles: list[Obstacle] = []
        veh = snap.vehicles
        if len(veh):
            keep = np.hypot(*(np.asarray(veh.xy_m, dtype=np.float64) - xy).T) < c.near_m
            rid = None if self._route is None else self._route.route_id
            if rid is not None:
                keep &= np.array([i != rid for i in veh.ids], dtype=bool)
            vxy = np.asarray(veh.xy_m, dtype=np.float64)[keep]
            vyaw = np.asarray(veh.yaw_rad, dtype=np.float64)[keep]
            vl = np.asarray(veh.length_m, dtype=np.float64)[keep]
            vw = np.asarray(veh.width_m, dtype=np.float64)[keep]
            vv = np.asarray(veh.speed_mps, dtype=np.float64)[keep]
            vids = [veh.ids[i] for i in np.nonzero(keep)[0]]
        else:
            vxy = np.zeros((0, 2)); vyaw = vl = vw = vv = np.zeros(0)
            vids = []
        vrate, self._veh_prev = pr.yaw_rates(vids, vyaw, float(snap.time_s), self._veh_prev)
        obstacles += hz.vehicle_obstacles(path_w, step, head, front, half_w, vxy, vyaw, vl, vw,
                                          vv, p)
        per = snap.persons
        ped_caution = None
        if len(per):
            pxy_all = np.asarray(per.xy_m, dtype=np.float64)
            pk = np.nonzero(np.hypot(*(pxy_all - xy).T) < 50.0)[0]
            pxy, pyaw = pxy_all[pk], np.asarray(per.yaw_rad, dtype=np.float64)[pk]
            myaw, mv = self._person_motion([per.ids[i] for i in pk], pxy, pyaw,
                                           np.asarray(per.speed_mps, dtype=np.float64)[pk],
                                           float(snap.time_s))
            obstacles += hz.person_obstacles(path_w, step, front, half_w, pxy, myaw, mv, p)
            ped_caution = hz.crossing_caution(path_w, step, head, half_w, pxy, pyaw, myaw, mv, p)
        obstacles += self._junction_obstacles(view, snap, path_w, path_s, s_ego + front, v,
                                              length, vxy, vyaw, vv, dt)

        n_ahead = int(look) + 2
        v_des = view.v_des_ahead(s_ego, n_ahead)
        if ped_caution is not None:  # slow down toward a person about to cross [m/s]
            d_stop = np.maximum(ped_caution - front - np.arange(n_ahead), 0.0)
            v_des = np.minimum(v_des, np.sqrt(p.caution_speed_mps ** 2
                                              + 2.0 * c.profile.decel_mps2 * d_stop))
        dist = rollout(v, v_des, obstacles, c.idm)
        conflict = self._predicted_conflict(path_w, step, dist, ego, length, width, vxy, vyaw,
                                            vrate, vl, vw, vv)
        if conflict is not None:
            obstacles.append(conflict)
            dist = rollout(v, v_des, obstacles, c.idm)
        path_e = to_ego_frame(path_w, ego.x_m, ego.y_m, ego.yaw_rad)
        binding = min(obstacles, key=lambda o: o.gap_m - 3.0 * o.speed_mps, default=None)
        self.last = {"s_m": s_ego, "n_obstacles": len(obstacles),
                     "binding": None if binding is None else binding.kind,
                     "binding_gap_m": None if binding is None else binding.gap_m,
                     "wait_s": self._wait_s}
        return Waypoints(path_waypoints(path_e, step), speed_waypoints(path_e, step, dist))

    def _junction_obstacles(self, view: PlanView, snap: Any, path_w: np.ndarray,
                            path_s: np.ndarray, front_s: float, v: float, length: float,
                            vxy, vyaw, vv, dt: float) -> list[Obstacle]:
        c, p = self.config, self.config.hazards
        out: list[Obstacle] = []
        yielding = False
        for k, j in enumerate(view.junctions):
            if j.s_exit_m < front_s - length - 2.0:
                continue
            gap = j.s_entry_m - front_s
            if gap > path_s[-1] - path_s[0]:
                break
            if gap < -0.3:  # front already inside: committed, no stopping in the box
                self._committed.add(k)
                continue
            state = self._link_state(snap, j)
            if state and k not in self._committed:
                ob = hz.signal_obstacle(state, gap, v, p)
                if ob is not None:
                    out.append(ob)
                    break
                if state in "yY":
                    self._committed.add(k)  # too close to stop for yellow: go through
            needs_yield = (not j.signalised and not state) or (state in ("g",))
            if needs_yield and gap < c.yield_zone_m:
                m = (path_s >= j.s_entry_m - 1.0) & (path_s <= j.s_exit_m + 3.0)
                waited = self._wait_s > c.creep_after_s
                pp = hz.HazardParams(**{**p.__dict__, "yield_gap_s": 0.0}) if waited else p
                if hz.must_yield(path_w[m], path_s[m], front_s, v, length, vxy, vyaw, vv, pp,
                                 min_speed_mps=2.0 if waited else 0.5):
                    out.append(Obstacle(max(gap, 0.0), 0.0, 1.0, "yield"))
                    yielding = True
            break  # only the next junction
        if yielding and v < 0.3:
            self._wait_s += dt
        elif not yielding:
            self._wait_s = 0.0
        return out

    def _predicted_conflict(self, path_w: np.ndarray, step: float, dist: np.ndarray, ego: Any,
                            length: float, width: float, xy, yaw, rate, vl, vw, vv
                            ) -> Obstacle | None:
        """A stop short of where the planned motion would meet a vehicle within
        predict_s [s] (vehicles behind the rear axle are left out: they must yield)."""
        c = self.config
        if len(xy) == 0:
            return None
        rel = xy - (ego.x_m, ego.y_m)
        fwd = rel[:, 0] * math.cos(ego.yaw_rad) + rel[:, 1] * math.sin(ego.yaw_rad)
        k = (np.hypot(rel[:, 0], rel[:, 1]) < 25.0) & (fwd > -1.0)
        if not k.any():
            return None
        n_t = int(round(c.predict_s / 0.25))
        d = np.concatenate([[0.0], dist[:n_t]])
        t = 0.25 * np.arange(n_t + 1)
        s = np.arange(len(path_w)) * step
        px, py = np.interp(d, s, path_w[:, 0]), np.interp(d, s, path_w[:, 1])
        i1 = np.minimum((d / step).astype(int) + 1, len(path_w) - 1)
        i0 = np.maximum(i1 - 1, 0)
        pyaw = np.arctan2(path_w[i1, 1] - path_w[i0, 1], path_w[i1, 0] - path_w[i0, 0])
        pyaw[0] = ego.yaw_rad
        off = self.config.vehicle.rear_to_centre_m
        centre = np.stack([px + off * np.cos(pyaw), py + off * np.sin(pyaw)], 1)
        hit = pr.first_conflict_s(centre, pyaw, t, length, width, xy[k], yaw[k], rate[k],
                                  vl[k], vw[k], vv[k], c.predict_margin_m)
        if hit < 0:
            return None
        return Obstacle(max(float(d[hit]) - 1.0, 0.0), 0.0, 0.5, "predicted")

    def _person_motion(self, ids: list[str], xy: np.ndarray, yaw: np.ndarray, speed: np.ndarray,
                       t_s: float) -> tuple[np.ndarray, np.ndarray]:
        """Heading [rad] and speed [m/s] of persons from their last positions: scenario
        walkers are moved by moveToXY and report speed 0."""
        prev = self._persons_prev
        myaw, mv = yaw.copy(), speed.copy()
        for k, pid in enumerate(ids):
            old = prev.get(pid)
            if old is not None and 0.0 < t_s - old[2] <= 0.5:
                vx, vy = (xy[k, 0] - old[0]) / (t_s - old[2]), (xy[k, 1] - old[1]) / (t_s - old[2])
                sp = math.hypot(vx, vy)
                if sp > 0.2 and sp > mv[k]:
                    myaw[k], mv[k] = math.atan2(vy, vx), sp
        self._persons_prev = {pid: (xy[k, 0], xy[k, 1], t_s) for k, pid in enumerate(ids)}
        return myaw, mv

    @staticmethod
    def _link_state(snap: Any, j) -> str:
        """Signal state of the plan's link through junction ``j`` ('' when none is known).

        With no planned exit (the route ends at the junction) the most restrictive state of
        the lane's links counts, so the expert still stops for red at the route's end.
        """
        worst = ""
        for sl in snap.stop_lines:
            if _edge(sl.lane_id) != j.in_edge:
                continue
            if j.out_edge and _edge(sl.to_lane_id) == j.out_edge:
                return sl.state
            if not j.out_edge and (not worst or _rank(sl.state) > _rank(worst)):
                worst = sl.state
        return worst


def _rank(state: str) -> int:
    return 3 if state in "rRu" else 2 if state in "yY" else 1 if state == "g" else 0
