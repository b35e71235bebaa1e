"""Observations: the BEV raster (static layers per town + per-step crop and actors), its
channel vocabulary and named presets."""

from lcs_sumo.observe.bev import (BEV_CHANNELS, CHANNELS, DEFAULT_CHANNELS, OBSERVATION_PRESETS,
                                  BevRenderer, BevSpec, BevSpecError)
from lcs_sumo.observe.static_map import StaticMap, load_static_map, rasterise_net

__all__ = ["BEV_CHANNELS", "CHANNELS", "DEFAULT_CHANNELS", "OBSERVATION_PRESETS", "BevRenderer",
           "BevSpec", "BevSpecError", "StaticMap", "load_static_map", "rasterise_net"]
