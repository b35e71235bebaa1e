"""What a BEV raster holds: the channel vocabulary, the named presets and :class:`BevSpec`.

A spec is an ordered subset of :data:`CHANNELS` plus the raster's size, resolution and
drawing sizes; a policy's :class:`~lcs_sumo.core.driving.ObservationSpec` names the same
channels, so :meth:`BevSpec.from_observation` rebuilds the spec a checkpoint was trained on.
The renderer is :class:`lcs_sumo.observe.bev.BevRenderer`.
"""

from __future__ import annotations

import difflib
import math
import types
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from lcs_sumo.core.driving import ObservationSpec
from lcs_sumo.core.errors import BevSpecError, UnknownNameError
from lcs_sumo.core.vehicle import EGO_VEHICLE

#: Every channel a spec may ask for (see docs/ARCHITECTURE.md, Observation).
CHANNELS = ("drivable", "lane_lines", "lanes_ego_dir", "vehicles", "motion", "pedestrians",
            "tl_red", "tl_yellow", "tl_green", "ego", "route")
BEV_CHANNELS = ("drivable", "lane_lines", "vehicles", "pedestrians", "tl_red", "tl_yellow",
                "tl_green", "ego")
DEFAULT_CHANNELS = ("drivable", "lane_lines", "lanes_ego_dir", "vehicles", "motion",
                    "pedestrians", "tl_red", "tl_yellow", "tl_green", "ego")
#: Named channel sets, read-only: "v1" (old checkpoints), "nav" (default), "route" (ablation).
OBSERVATION_PRESETS: Mapping[str, tuple[str, ...]] = types.MappingProxyType({
    "v1": BEV_CHANNELS, "nav": DEFAULT_CHANNELS, "route": DEFAULT_CHANNELS + ("route",)})
DEFAULT_PRESET = "nav"


@dataclass(frozen=True)
class BevSpec:
    """Channels, shape and geometry of the raster (docs/ARCHITECTURE.md, Observation).

    height_px x width_px pixels of m_per_px [m/px]; the ego's rear-axle centre is the centre
    of pixel (ego_row, ego_col); heading points up (row decreasing), left is col decreasing.
    Defaults: the "nav" channels, 96 x 96 at 0.5 m/px, ego at row 84, col 48 -> 42 m ahead,
    6 m behind, 24 m to each side. The ego box is drawn from ``Snapshot.ego_length_m``/
    ``ego_width_m`` with its rear edge ``ego_rear_overhang_m`` [m] behind the rear axle.
    Persons are drawn at least ``min_person_m`` [m] on a side so that they span 2 pixels;
    stop lines are ``stop_line_px`` thick. The motion channel draws, for every road user
    faster than ``motion_min_speed_mps`` [m/s], a ``motion_px`` thick line from its box centre
    along its heading, as long as the distance it covers in ``motion_horizon_s`` [s]. The
    route channel draws the route centreline ``route_width_m`` [m] wide.
    """

    height_px: int = 96
    width_px: int = 96
    m_per_px: float = 0.5
    ego_row: int = 84
    ego_col: int = 48
    channels: tuple[str, ...] = DEFAULT_CHANNELS
    ego_rear_overhang_m: float = EGO_VEHICLE.rear_overhang_m
    min_person_m: float = 1.0
    stop_line_px: int = 2
    motion_horizon_s: float = 1.0
    motion_min_speed_mps: float = 0.5
    motion_px: int = 2
    route_width_m: float = 3.2

    def __post_init__(self) -> None:
        if isinstance(self.channels, str) or not isinstance(self.channels, (tuple, list)):
            raise BevSpecError(f"expected channels as a tuple of names, got {self.channels!r}")
        object.__setattr__(self, "channels", tuple(self.channels))
        if not self.channels:
            raise BevSpecError(f"expected at least one channel of {', '.join(CHANNELS)}, got none")
        for name in self.channels:
            if name not in CHANNELS:
                close = difflib.get_close_matches(str(name), CHANNELS, n=1)
                hint = f" (did you mean '{close[0]}'?)" if close else ""
                raise BevSpecError(f"unknown BEV channel '{name}'{hint}; expected one of "
                                   f"{', '.join(CHANNELS)}")
        dupes = sorted({n for n in self.channels if self.channels.count(n) > 1})
        if dupes:
            raise BevSpecError(f"expected each channel once, got {', '.join(dupes)} repeated")
        if not (self.height_px > 0 and self.width_px > 0 and self.m_per_px > 0):
            raise BevSpecError(
                f"expected positive size and resolution, got {self.height_px}x{self.width_px} "
                f"px at {self.m_per_px} m/px")
        if not (0 <= self.ego_row < self.height_px and 0 <= self.ego_col < self.width_px):
            raise BevSpecError(f"expected the ego pixel inside the raster, got "
                               f"({self.ego_row}, {self.ego_col})")
        if not (self.motion_horizon_s > 0 and self.motion_px > 0 and self.route_width_m > 0):
            raise BevSpecError(
                f"expected a positive motion horizon, motion thickness and route width, got "
                f"{self.motion_horizon_s} s, {self.motion_px} px, {self.route_width_m} m")

    @classmethod
    def preset(cls, name: str, **geometry) -> BevSpec:
        """The spec of a named channel set (:data:`OBSERVATION_PRESETS`); ``geometry``
        overrides the other fields."""
        if name not in OBSERVATION_PRESETS:
            raise UnknownNameError("BEV preset", str(name), OBSERVATION_PRESETS)
        return cls(channels=OBSERVATION_PRESETS[name], **geometry)

    @classmethod
    def from_observation(cls, obs: ObservationSpec, **geometry) -> BevSpec:
        """The spec whose :meth:`observation` is ``obs`` (channels, size, resolution); the
        ego pixel and drawing sizes keep their defaults unless given in ``geometry``."""
        h, w = (int(v) for v in obs.bev_hw_px)
        return cls(height_px=h, width_px=w, m_per_px=float(obs.m_per_px),
                   channels=tuple(obs.bev_channels), **geometry)

    @property
    def preset_name(self) -> str | None:
        """The preset with exactly these channels in this order, None if there is none."""
        return next((k for k, v in OBSERVATION_PRESETS.items() if v == self.channels), None)

    @property
    def shape(self) -> tuple[int, int, int]:
        return (len(self.channels), self.height_px, self.width_px)

    @property
    def dtype(self) -> np.dtype:
        return np.dtype(np.uint8)

    def observation(self) -> ObservationSpec:
        """The observation spec a policy must declare to read this raster."""
        return ObservationSpec(tuple(self.channels), (self.height_px, self.width_px),
                               float(self.m_per_px))

    def index(self, channel: str) -> int:
        """Channel index by name."""
        return self.channels.index(channel)

    @property
    def view_radius_m(self) -> float:
        """Distance [m] from the ego pixel to the farthest raster corner."""
        rows = max(self.ego_row, self.height_px - 1 - self.ego_row) + 1
        cols = max(self.ego_col, self.width_px - 1 - self.ego_col) + 1
        return math.hypot(rows, cols) * self.m_per_px
