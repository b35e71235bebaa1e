"""One interface for every steering variant, shaped like a diffusers guider.

A variant turns a policy ``model`` (a :class:`~lcs_sumo.policy.base.Policy`:
``encode(bev, speed, navigation) -> z`` and ``decode(z) -> (path, speed_wps)``) and, if it
needs one, a centroid table into guided waypoints; it only ever switches the navigation's
command (``navigation.null()``, the centroid of ``navigation.command``). Each class declares its parameters once, in
``parameters`` (name -> :class:`Param`: type, default, check); that declaration is the only
table of them: constructor arguments, ``--steering lcs:gamma=0.2`` specs
(lcs_sumo.steering.spec), task ids and ``--list-steering`` all read it. Arguments are checked
against it (an unknown key is an error naming the valid ones) and frozen into ``config``,
which the runner saves with every result. ``num_passes`` is the number of encoder passes per
decision; it drops to 1 where the method would change nothing (CFG at w = 1 equals the
conditional output), so the wasted pass is skipped. Stateful variants clear state only in
``reset()``. Paper: "Latent-Centroid Steering: Single-Pass Classifier-Free Guidance for
Command-Aligned Autonomous Driving" (Hu, Wang, Wang and Tao), Sec. III; formulas in
docs/DESIGN.md.
"""

from __future__ import annotations

import difflib
import inspect
import math
from abc import ABC, abstractmethod
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from types import MappingProxyType
from typing import Any, ClassVar

import torch

from lcs_sumo.core.errors import SteeringError
from lcs_sumo.policy.base import Policy
from lcs_sumo.policy.navigation import Navigation
from lcs_sumo.policy.centroid_table import CENTROID_SETS
from lcs_sumo.steering.spec import format_value

_TRUE = ("true", "1", "yes", "on")
_FALSE = ("false", "0", "no", "off")


@dataclass(frozen=True)
class Param:
    """One declared variant parameter.

    type: bool, int, float or str. check: optional test of a typed value; ``expect`` says
    what it wants ("finite"), for the error. recorded: part of the task id and the results
    row even at its default (the tuning knobs, gamma and w); a switch that leaves the
    waypoints alone (``batched``), or an option added later whose default is what earlier
    results ran (``centroids``), appears there only when set to something else.
    """

    type: type
    default: Any
    help: str = ""
    check: Callable[[Any], bool] | None = None
    expect: str = ""
    recorded: bool = True

    def __post_init__(self) -> None:
        if self.type not in (bool, int, float, str):
            raise TypeError(f"expected Param type bool, int, float or str, got {self.type!r}")

    @property
    def type_name(self) -> str:
        return self.type.__name__


def finite(default: float, help: str = "") -> Param:
    """A float parameter that must be finite (gamma, w)."""
    return Param(float, default, help, check=math.isfinite, expect="finite")


def coerce(variant: str, key: str, param: Param, value: Any) -> Any:
    """``value`` as ``param.type`` (no text parsing: that is :func:`parse_value`), checked."""
    kind = param.type
    if kind is bool:
        if not isinstance(value, bool):
            raise SteeringError(f"{variant}: expected {key} to be true/false, got {value!r}")
    elif kind in (int, float):
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise SteeringError(f"{variant}: expected {key} to be a number, got {value!r}")
        if kind is int:
            if not (math.isfinite(value) and float(value).is_integer()):
                raise SteeringError(f"{variant}: expected {key} to be an integer, got {value!r}")
            value = int(value)
        else:
            value = float(value)
    elif not isinstance(value, str):
        raise SteeringError(f"{variant}: expected {key} to be a string, got {value!r}")
    if param.check is not None and not param.check(value):
        raise SteeringError(f"{variant}: expected {key} to be {param.expect or 'valid'}, "
                            f"got {format_value(value)}")
    return value


def parse_value(variant: str, key: str, param: Param, text: str) -> Any:
    """Command-line text for ``param`` -> a typed, checked value."""
    kind, raw = param.type, text.strip()
    value: Any = raw
    if kind is bool:
        low = raw.lower()
        if low not in _TRUE + _FALSE:
            raise SteeringError(f"{variant}: expected {key} to be true/false, got '{text}'")
        value = low in _TRUE
    elif kind in (int, float):
        try:
            value = float(raw)
        except ValueError:
            raise SteeringError(f"{variant}: expected {key} to be a number, got '{text}'") from None
    return coerce(variant, key, param, value)


def unknown_parameter(variant: str, key: str, known: Mapping[str, Any]) -> SteeringError:
    """The one-line error for a key the variant does not declare."""
    valid = ", ".join(sorted(known)) or "(none)"
    close = difflib.get_close_matches(key, list(known), n=1)
    hint = f"; did you mean '{close[0]}'?" if close else ""
    return SteeringError(f"unknown parameter '{key}' for steering variant '{variant}'; "
                         f"valid parameters: {valid}{hint}")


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
    #: Whether ``predict`` reads the centroid table (lcs_sumo.policy.centroid_table).
    needs_table: ClassVar[bool] = False
    #: Whether ``predict`` works on the policy's latent z (not only on decoded outputs); a
    #: policy without a latent (lcs_sumo.policy.base.ActionPolicy) refuses such variants.
    needs_latent: ClassVar[bool] = True
    #: Whether ``predict`` is a pure tensor function of its inputs and frozen parameters (no
    #: state, no data-dependent Python branches), so a runtime may compile the whole decision
    #: (encode, steering, decode) into one graph (lcs_sumo.policy.onnx_backend). Plugins opt in.
    traceable: ClassVar[bool] = False

    def __init_subclass__(cls, **kwargs: Any) -> None:
        super().__init_subclass__(**kwargs)
        own = cls.__dict__
        label = own.get("name") or cls.__name__
        if "parameters" not in own and "defaults" in own:
            legacy = dict(own["defaults"])
            bad = {k: v for k, v in legacy.items() if type(v) not in (bool, int, float, str)}
            if bad:
                raise TypeError(f"{label}: expected bool/int/float/str defaults, got {bad}")
            cls.parameters = {k: Param(type(v), v) for k, v in legacy.items()}
        params = {}
        for key, p in dict(cls.parameters).items():
            if not isinstance(p, Param):
                raise TypeError(f"{label}: expected parameters[{key!r}] to be a Param, got {p!r}")
            try:
                coerce(label, key, p, p.default)  # a default must pass its own check
            except SteeringError as exc:
                raise TypeError(f"bad default: {exc}") from None
            params[key] = p
        cls.parameters = MappingProxyType(params)
        cls.defaults = MappingProxyType({k: p.default for k, p in params.items()})

    @classmethod
    def label(cls) -> str:
        return cls.name or cls.__name__

    @classmethod
    def parse_params(cls, texts: Mapping[str, str]) -> dict[str, Any]:
        """{key: command-line text} -> typed, checked values (unknown keys are errors)."""
        out = {}
        for key, text in texts.items():
            if key not in cls.parameters:
                raise unknown_parameter(cls.label(), key, cls.parameters)
            out[key] = parse_value(cls.label(), key, cls.parameters[key], text)
        return out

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
#: only; lcs_sumo.policy.centroid_table).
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
