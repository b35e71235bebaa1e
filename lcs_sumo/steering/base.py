"""One interface for every steering variant, shaped like a diffusers guider.

A variant turns a policy ``model`` (anything with ``encode(bev, speed, command) -> z`` and
``decode(z) -> (path, speed_wps)``, see lcs_sumo.policy.model) and, if it needs one, a
centroid table into guided waypoints. Constructor arguments are checked against the class's
``defaults`` (an unknown key is an error naming the valid ones) and frozen into ``config``,
which the runner saves with every result. ``num_passes`` is the number of encoder passes per
decision; it drops to 1 where the method would change nothing (CFG at w = 1 equals the
conditional output), so the wasted pass is skipped. Stateful variants clear state only in
``reset()``. Paper: "Latent-Centroid Steering: Single-Pass Classifier-Free Guidance for
Command-Aligned Autonomous Driving" (Hu, Wang, Wang and Tao); formulas in docs/DESIGN.md.
"""

from __future__ import annotations

import difflib
import math
from abc import ABC, abstractmethod
from typing import Any, ClassVar

import torch

from lcs_sumo.core.errors import SteeringError


def _coerce(variant: str, key: str, default: Any, value: Any) -> Any:
    """Type-check ``value`` against the type of its default (bool, int, float, str)."""
    if isinstance(default, bool):
        if not isinstance(value, bool):
            raise SteeringError(f"{variant}: expected {key} to be true/false, got {value!r}")
        return value
    if isinstance(default, (int, float)):
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise SteeringError(f"{variant}: expected {key} to be a number, got {value!r}")
        if isinstance(default, float):
            return float(value)
        if not float(value).is_integer():
            raise SteeringError(f"{variant}: expected {key} to be an integer, got {value!r}")
        return int(value)
    if isinstance(default, str) and not isinstance(value, str):
        raise SteeringError(f"{variant}: expected {key} to be a string, got {value!r}")
    return value


class SteeringVariant(ABC):
    """Base class; subclasses set ``name``, ``defaults`` (known params) and ``predict``."""

    name: ClassVar[str] = ""
    #: Known constructor parameters and their defaults (JSON-able scalars).
    defaults: ClassVar[dict[str, Any]] = {}
    #: Whether ``predict`` reads the centroid table (lcs_sumo.policy.centroid_table).
    needs_table: ClassVar[bool] = False

    def __init__(self, **params: Any):
        label = self.name or type(self).__name__
        unknown = sorted(set(params) - set(self.defaults))
        if unknown:
            valid = ", ".join(sorted(self.defaults)) or "(none)"
            close = difflib.get_close_matches(unknown[0], list(self.defaults), n=1)
            hint = f"; did you mean '{close[0]}'?" if close else ""
            raise SteeringError(f"unknown parameter '{unknown[0]}' for steering variant "
                                f"'{label}'; valid parameters: {valid}{hint}")
        merged = dict(self.defaults)
        for key, value in params.items():
            merged[key] = _coerce(label, key, self.defaults[key], value)
        self._params = merged
        self.validate()

    def validate(self) -> None:
        """Hook for range checks on ``self._params`` (raise SteeringError)."""

    def _require_finite(self, *keys: str) -> None:
        for key in keys:
            if not math.isfinite(self._params[key]):
                raise SteeringError(f"{self.name}: expected a finite {key}, got {self._params[key]}")

    @property
    def config(self) -> dict[str, Any]:
        """Frozen configuration: a fresh JSON-able dict {"name": ..., **params} each call."""
        return {"name": self.name, **self._params}

    @property
    def num_passes(self) -> int:
        """Encoder passes per decision (batch 1)."""
        return 1

    @abstractmethod
    def predict(self, model: Any, bev: torch.Tensor, speed: torch.Tensor, command: torch.Tensor,
                table: Any = None) -> tuple[torch.Tensor, torch.Tensor]:
        """bev uint8 [B, 8, 96, 96], speed [B] [m/s], command [B] long ->
        (path [B, 20, 2], speed_wps [B, 10, 2]) [m], ego frame."""

    def reset(self) -> None:
        """Clear per-episode state (the built-in variants are stateless)."""

    def _require_table(self, table: Any) -> Any:
        if table is None:
            raise SteeringError(f"steering variant '{self.name}' needs a centroid table "
                                f"(python -m lcs_sumo.centroids), got none")
        return table

    def __repr__(self) -> str:
        args = ", ".join(f"{k}={v!r}" for k, v in self._params.items())
        return f"{type(self).__name__}({args})"


def null_like(command: torch.Tensor) -> torch.Tensor:
    """The null command (0) for every row of ``command``."""
    return torch.zeros_like(command)


def encode_pair(model: Any, bev: torch.Tensor, speed: torch.Tensor, command: torch.Tensor,
                batched: bool) -> tuple[torch.Tensor, torch.Tensor]:
    """(z_0, z_c) = (f(I, 0), f(I, c)): two sequential passes, or one batch of two."""
    null = null_like(command)
    if not batched:
        return model.encode(bev, speed, null), model.encode(bev, speed, command)
    z = model.encode(torch.cat([bev, bev]), torch.cat([speed, speed]), torch.cat([null, command]))
    return z.chunk(2, dim=0)


class GuidanceScaleVariant(SteeringVariant):
    """Shared rules of the two-pass CFG variants: parameters ``w`` and ``batched``, and one
    pass at w = 1 (both formulas then reduce to g(f(I, c)), so the second pass is skipped)."""

    defaults: ClassVar[dict[str, Any]] = {"w": 3.0, "batched": False}

    def validate(self) -> None:
        self._require_finite("w")

    @property
    def num_passes(self) -> int:
        return 1 if self._params["w"] == 1.0 else 2

    def predict(self, model: Any, bev: torch.Tensor, speed: torch.Tensor, command: torch.Tensor,
                table: Any = None) -> tuple[torch.Tensor, torch.Tensor]:
        if self._params["w"] == 1.0:
            return model.decode(model.encode(bev, speed, command))
        z0, zc = encode_pair(model, bev, speed, command, self._params["batched"])
        return self.combine(model, z0, zc, self._params["w"])

    @abstractmethod
    def combine(self, model: Any, z0: torch.Tensor, zc: torch.Tensor, w: float
                ) -> tuple[torch.Tensor, torch.Tensor]:
        """Waypoints (path, speed) from the unconditional and conditional latents."""
