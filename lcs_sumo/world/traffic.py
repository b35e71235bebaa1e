"""Background vehicles and pedestrians: SUMO's own drivers, reproducible by the route's seed.

Counts follow the route's density and scale with the network's lane length; vehicles get
random origin/destination routes (`simulation.findRoute`), start spread over the network
(away from the ego) and are respawned once a second to keep the count. All randomness comes
from one numpy Generator seeded by the route, so a route replays identically.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from lcs_sumo.core.errors import RouteFileError
from lcs_sumo.world.static import StaticNet

VEHICLES = {"none": 0, "light": 15, "medium": 40, "dense": 80}
PEDESTRIANS = {"none": 0, "light": 4, "medium": 10, "dense": 20}
REF_LANE_LENGTH_M = 12000.0  # a network with this much car lane gets the nominal counts
RESPAWN_EVERY = 20  # steps between count checks (1 s at 0.05 s)
CLEAR_RADIUS_M = 25.0  # no background spawn this close to the ego front [m]


def scaled_counts(static: StaticNet, density: str) -> tuple[int, int]:
    """(vehicles, pedestrians) for a density on this network."""
    if density not in VEHICLES:
        raise RouteFileError(f"expected density in {sorted(VEHICLES)}, got {density!r}")
    scale = float(np.clip(static.total_lane_length_m / REF_LANE_LENGTH_M, 0.4, 1.5))
    nv = int(round(VEHICLES[density] * scale))
    npd = int(round(PEDESTRIANS[density] * scale)) if static.sidewalk_edges else 0
    return nv, npd


class BackgroundTraffic:
    """Adds and maintains background vehicles ('bg<k>') and pedestrians ('ped<k>')."""

    def __init__(self, static: StaticNet, route: Any, plan: Any, density: str,
                 pedestrians: bool = True):
        self.static = static
        self.rng = np.random.default_rng(int(route.seed) + 7919)
        self.n_veh, n_ped = scaled_counts(static, density)
        self.n_ped = n_ped if pedestrians else 0
        self._k = 0
        self._kp = 0
        self._ls = None
        self._front = (0.0, 0.0)

    def start(self, ego: Any, config: Any, api: Any = None) -> None:
        """Spawn the initial counts through ``api`` (the session's SUMO API object; None:
        the libsumo module)."""
        if api is None:
            import libsumo as api
        self._ls = api
        d = config.rear_to_front_m
        self._front = (ego.x_m + d * math.cos(ego.yaw_rad), ego.y_m + d * math.sin(ego.yaw_rad))
        for _ in range(self.n_veh):
            self._spawn_vehicle()
        for _ in range(self.n_ped):
            self._spawn_person()

    def _far_from_ego(self, edge: str, pos: float) -> bool:
        x, y = self._ls.simulation.convert2D(edge, pos, 0)
        return math.hypot(x - self._front[0], y - self._front[1]) > CLEAR_RADIUS_M

    def _pick_pair(self, edges: tuple[str, ...]) -> tuple[str, str]:
        i, j = self.rng.integers(0, len(edges), size=2)
        return edges[int(i)], edges[int(j)]

    def _spawn_vehicle(self) -> bool:
        st, ls = self.static, self._ls
        edges = st.passenger_edges
        if len(edges) < 2:
            return False
        for _ in range(8):
            a, b = self._pick_pair(edges)
            length = st.lane_length_m[st.edge_lanes[a][-1]]
            pos = float(self.rng.uniform(0.0, max(length - 1.0, 0.0)))
            if a == b or not self._far_from_ego(a, pos):
                continue
            r = ls.simulation.findRoute(a, b, "DEFAULT_VEHTYPE")
            if not r.edges:
                continue
            vid = f"bg{self._k}"
            self._k += 1
            ls.route.add(f"r_{vid}", list(r.edges))
            ls.vehicle.add(vid, f"r_{vid}", depart="now", departLane="best",
                           departPos=f"{pos:.2f}", departSpeed="max")
            return True
        return False

    def _spawn_person(self) -> bool:
        st, ls = self.static, self._ls
        edges = st.sidewalk_edges
        if len(edges) < 2:
            return False
        for _ in range(8):
            a, b = self._pick_pair(edges)
            length = st.lane_length_m[st.edge_lanes[a][0]]
            pos = float(self.rng.uniform(0.0, max(length - 0.5, 0.0)))
            if a == b or not self._far_from_ego(a, pos):
                continue
            stages = ls.simulation.findIntermodalRoute(a, b, modes="")
            if not stages or not any(s.edges for s in stages):
                continue
            pid = f"ped{self._kp}"
            self._kp += 1
            ls.person.add(pid, a, pos)
            for s in stages:
                ls.person.appendStage(pid, s)
            return True
        return False

    def update(self, step: int, vehicle_ids: tuple[str, ...], front_xy: tuple[float, float]) -> None:
        """Respawn what arrived, once every RESPAWN_EVERY steps."""
        if step % RESPAWN_EVERY:
            return
        self._front = front_xy
        ls = self._ls
        if self.n_veh:
            alive = sum(1 for v in vehicle_ids if v.startswith("bg"))
            alive += sum(1 for v in ls.simulation.getPendingVehicles() if v.startswith("bg"))
            for _ in range(self.n_veh - alive):
                self._spawn_vehicle()
        if self.n_ped:
            alive = ls.person.getIDCount()
            for _ in range(self.n_ped - alive):
                self._spawn_person()
