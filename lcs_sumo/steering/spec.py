"""Steering specs: ``--steering lcs:gamma=0.1,cfg_action:w=3,batched=true,none``.

A spec names a variant (registry name or ``module:attr``) and sets any parameter the variant
declares (lcs_sumo.steering.base.Param). Text is parsed and checked once, against the
variant's declaration, into a :class:`SteeringSpec`: plain frozen data that tasks carry to
the workers, which rebuild the variant from it. An unknown key or a bad value is a one-line
SteeringError naming the valid keys.

Grammar: comma-separated items; ``NAME`` or ``NAME:KEY=VALUE`` starts a variant, a bare
``KEY=VALUE`` adds a parameter to the variant before it. Values cannot contain commas.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from lcs_sumo.core.errors import SteeringError
from lcs_sumo.steering.params import format_value, parse_steering

if TYPE_CHECKING:  # base imports torch; tasks and the CLIs read specs without it
    from lcs_sumo.steering.base import SteeringVariant


@dataclass(frozen=True)
class SteeringSpec:
    """A checked steering choice. ``params``: sorted (key, value) pairs of every recorded
    parameter (Param.recorded) and every other one set to a non-default value, which is
    what task ids and results carry; the variant's other parameters are at their defaults."""

    name: str
    params: tuple[tuple[str, Any], ...] = ()

    @property
    def params_dict(self) -> dict[str, Any]:
        return dict(self.params)

    def __str__(self) -> str:
        """The spec as command-line text, e.g. ``lcs:gamma=0.1``."""
        if not self.params:
            return self.name
        items = ",".join(f"{k}={format_value(v)}" for k, v in self.params)
        return f"{self.name}:{items}"


def variant_class(registry: Any, name: str) -> type[SteeringVariant]:
    """The class behind a spec name; ``lcs:gamma`` (no value) is a KEY=VALUE error."""
    prefix, colon, rest = name.partition(":")
    if colon and ":" not in rest and prefix in registry.names():
        raise SteeringError(f"expected KEY=VALUE after '{prefix}:', got '{rest}'")
    return registry.get(name)


def build_spec(registry: Any, name: str, values: Mapping[str, Any] | None = None,
               record: Iterable[str] = ()) -> SteeringSpec:
    """The checked spec of variant ``name`` with typed ``values``; the variant is built once
    here, so its own ``validate`` runs too. ``record``: keys kept in ``params`` even at their
    default (a sweep's parameter)."""
    cls = variant_class(registry, name)
    config = cls(**dict(values or {})).config
    config.pop("name", None)
    keep = set(record) | {k for k, p in cls.parameters.items()
                          if p.recorded or config.get(k, p.default) != p.default}
    return SteeringSpec(name, tuple(sorted((k, config[k]) for k in keep if k in config)))


def resolve_steering(text: str, registry: Any, shorthands: Mapping[str, Any] | None = None,
                     record: Iterable[str] = ()) -> list[SteeringSpec]:
    """Spec text -> checked specs. ``shorthands`` ({"gamma": 0.3}, None values ignored) set a
    parameter on every variant that declares it, unless its spec sets that key itself."""
    record = tuple(record)
    specs = []
    for name, texts in parse_steering(text):
        cls = variant_class(registry, name)
        values = cls.parse_params(texts)
        for key, value in (shorthands or {}).items():
            if value is not None and key in cls.parameters and key not in values:
                values[key] = value
        specs.append(build_spec(registry, name, values, record))
    return specs
