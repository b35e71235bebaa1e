"""One interface for every steering variant, shaped like a diffusers guider.

A variant turns a policy ``model`` (a :class:`~lcs_sumo.policy.base.Policy`:
``encode(bev, speed, navigation) -> z`` and ``decode(z) -> (path, speed_wps)``) and, if it
needs one, a centroid table into guided waypoints; it only ever switches the navigation's
command (``navigation.null()``, the centroid of ``navigation.command``). Each class declares its parameters once, in
``parameters`` (name -> :class:`Param`: type, default, check); that declaration is the only
table of them: constructor arguments, ``--steering lcs:gamma=0.2`` specs
(lcs_sumo.steering.spec), task ids and ``--list-steering`` all read it through
lcs_sumo.steering.params, the parameter machinery. Arguments are checked
against it (an unknown key is an error naming the valid ones) and frozen into ``config``,
which the runner saves with every result. ``num_passes`` is the number of encoder passes per
decision; it drops to 1 where the method would change nothing (CFG at w = 1 equals the
conditional output), so the wasted pass is skipped. Stateful variants clear state only in
``reset()``. Paper: "Latent-Centroid Steering: Single-Pass Classifier-Free Guidance for
Command-Aligned Autonomous Driving" (Hu, Wang, Wang and Tao), Sec. III; formulas in
docs/DESIGN.md.
"""

from __future__ import annotations

import inspect
from abc import ABC, abstractmethod
from collections.abc import Mapping
from types import MappingProxyType
from typing import Any, ClassVar

import torch

from lcs_sumo.core.errors import SteeringError
from lcs_sumo.policy.base import Policy
from lcs_sumo.policy.navigation import Navigation
from lcs_sumo.policy.models.centroid_table import CENTROID_SETS
from lcs_sumo.steering.params import (Param, coerce, declare_parameters, finite, parse_params,
                                      unknown_parameter)

# Param and finite (lcs_sumo.steering.params) are the plugin API (README) from here too
__all__ = ["CENTROID_SHIFT_PARAMETERS", "GuidanceScaleVariant", "Param", "SteeringVariant",
           "encode_pair", "finite"]


class SteeringVariant(ABC):
    """Base class; subclasses set ``name``, ``parameters`` and ``predict``.

    A class that sets only ``defaults`` (a dict of JSON-able scalars) gets ``parameters``
    derived from it, each typed by its default; ``defaults`` is always the derived view
    {name: default} of ``parameters``.
    """

    name: ClassVar[str] = ""
    #: The declared parameters: name -> Param (the single source of truth).
    parameters: ClassVar[Mapping[str, Param]] = MappingProxyType({})
    #: {name: default}, derived from ``parameters``.
    defaults: ClassVar[Mapping[str, Any]] = MappingProxyType({})
    #: Whether ``predict`` reads the centroid table (lcs_sumo.policy.models.centroid_table).
    needs_table: ClassVar[bool] = False
    #: Whether ``predict`` works on the policy's latent z (not only on decoded outputs); a
    #: policy without a latent (lcs_sumo.policy.base.ActionPolicy) refuses such variants.
    needs_latent: ClassVar[bool] = True
    #: Whether ``predict`` is a pure tensor function of its inputs and frozen parameters (no
    #: state, no data-dependent Python branches), so a runtime may compile the whole decision
    #: (encode, steering, decode) into one graph (lcs_sumo.policy.runtimes.onnx_backend).
    #: Plugins opt in.
    traceable: ClassVar[bool] = False

    def __init_subclass__(cls, **kwargs: Any) -> None:
        super().__init_subclass__(**kwargs)
        own = cls.__dict__
        cls.parameters = declare_parameters(own.get("name") or cls.__name__, cls.parameters,
                                            own["defaults"] if "parameters" not in own
                                            and "defaults" in own else None)
        cls.defaults = MappingProxyType({k: p.default for k, p in cls.parameters.items()})

    @classmethod
    def label(cls) -> str:
        return cls.name or cls.__name__

    @classmethod
    def parse_params(cls, texts: Mapping[str, str]) -> dict[str, Any]:
        """{key: command-line text} -> typed, checked values (unknown keys are errors)."""
        return parse_params(cls.label(), cls.parameters, texts)

    def __init__(self, **params: Any):
        label = self.label()
        names = list(inspect.signature(type(self).predict).parameters)
        if len(names) > 4 and names[4] == "command":
            raise SteeringError(f"steering variant '{label}': predict(model, bev, speed, "
                                f"command, table) is the old signature; expected predict(model, "
                                f"bev, speed, navigation, table) with a "
                                f"lcs_sumo.policy.navigation.Navigation")
        unknown = sorted(set(params) - set(self.parameters))
        if unknown:
            raise unknown_parameter(label, unknown[0], self.parameters)
        merged = dict(self.defaults)
        for key, value in params.items():
            merged[key] = coerce(label, key, self.parameters[key], value)
        self._params = merged
        self.validate()

    def validate(self) -> None:
        """Hook for checks across parameters on ``self._params`` (raise SteeringError)."""

    @property
    def config(self) -> dict[str, Any]:
        """Frozen configuration: a fresh JSON-able dict {"name": ..., **params} each call."""
        return {"name": self.name, **self._params}

    @property
    def num_passes(self) -> int:
        """Encoder passes per decision (batch 1)."""
        return 1

    @abstractmethod
    def predict(self, model: Policy, bev: torch.Tensor, speed: torch.Tensor,
                navigation: Navigation, table: Any = None) -> tuple[torch.Tensor, torch.Tensor]:
        """bev uint8 [B, C, 96, 96] (C = 10 for the shipped model's ``nav`` raster), speed [B]
        [m/s], navigation of B rows -> (path [B, 20, 2], speed_wps [B, 10, 2]) [m], ego
        frame."""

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


#: The parameters of the centroid-shift variants (lcs, lcs_uncond): the strength, and which
#: centroids the shift comes from (every training sample, the paper's, or decision windows
#: only; lcs_sumo.policy.models.centroid_table).
CENTROID_SHIFT_PARAMETERS = {
    "gamma": finite(0.1, "centroid shift strength"),
    "centroids": Param(str, "all", "centroid set: all (every training sample, the paper) or "
                       "decision (decision-window samples only) or speed (matched on speed: the "
                       "manoeuvre without the slow-down)",
                       check=lambda v: v in CENTROID_SETS, expect=" or ".join(CENTROID_SETS),
                       recorded=False),
}


def encode_pair(model: Policy, bev: torch.Tensor, speed: torch.Tensor, navigation: Navigation,
                batched: bool) -> tuple[torch.Tensor, torch.Tensor]:
    """(z_0, z_c) = (f(I, 0), f(I, c)): two sequential passes, or one batch of two."""
    null = navigation.null()
    if not batched:
        return model.encode(bev, speed, null), model.encode(bev, speed, navigation)
    z = model.encode(torch.cat([bev, bev]), torch.cat([speed, speed]),
                     Navigation.cat([null, navigation]))
    return z.chunk(2, dim=0)


class GuidanceScaleVariant(SteeringVariant):
    """Shared rules of the two-pass CFG variants: parameters ``w`` and ``batched``, and one
    pass at w = 1 (both formulas then reduce to g(f(I, c)), so the second pass is skipped)."""

    parameters = {
        "w": finite(3.0, "guidance scale (1 = the conditional policy)"),
        "batched": Param(bool, False, "both encoder passes as one batch of two",
                         recorded=False),
    }

    @property
    def num_passes(self) -> int:
        return 1 if self._params["w"] == 1.0 else 2

    @property
    def traceable(self) -> bool:  # type: ignore[override]
        """One graph for one pass (w = 1) or the batched pair; sequential CFG stays what it
        is, two passes as two runtime calls (the two-pass cost LCS is compared with)."""
        return bool(self._params["batched"]) or self._params["w"] == 1.0

    def predict(self, model: Policy, bev: torch.Tensor, speed: torch.Tensor,
                navigation: Navigation, table: Any = None) -> tuple[torch.Tensor, torch.Tensor]:
        if self._params["w"] == 1.0:
            return model.decode(model.encode(bev, speed, navigation))
        z0, zc = encode_pair(model, bev, speed, navigation, self._params["batched"])
        return self.combine(model, z0, zc, self._params["w"])

    @abstractmethod
    def combine(self, model: Any, z0: torch.Tensor, zc: torch.Tensor, w: float
                ) -> tuple[torch.Tensor, torch.Tensor]:
        """Waypoints (path, speed) from the unconditional and conditional latents."""
