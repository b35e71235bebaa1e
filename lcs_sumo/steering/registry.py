"""Steering variants by name, loaded like Gymnasium specs.

Names come from the entry-point group ``lcs_sumo.steering`` of every installed distribution
(read lazily, on first use) plus names registered on the object; a ``"module:attr"`` string
imports that class directly, without registration. The same registry style as executors,
backends and scenario tags (lcs_sumo.core.registry); the table lives in a registry object
that is passed around, there is no module-level registry.
"""

from __future__ import annotations

from typing import Any

from lcs_sumo.core.registry import EntryPointRegistry, import_target as _import_target
from lcs_sumo.steering.base import SteeringError, SteeringVariant
from lcs_sumo.steering.params import format_value

GROUP = "lcs_sumo.steering"


def import_target(target: str) -> Any:
    """Import ``"pkg.mod:Attr"``; failures are one-line SteeringErrors."""
    return _import_target(target, "steering", SteeringError)


class SteeringRegistry(EntryPointRegistry):
    """Name -> SteeringVariant class, from entry points and explicit registrations."""

    def __init__(self, group: str = GROUP, entry_points: bool = True):
        super().__init__("steering variant", group, entry_points, SteeringError)

    def _load(self, target: str) -> Any:
        return import_target(target)

    def validate(self, name: str, obj: Any) -> None:
        if not (isinstance(obj, type) and issubclass(obj, SteeringVariant)):
            raise SteeringError(f"expected '{name}' to be a SteeringVariant subclass, got {obj!r}")

    def get(self, name_or_target: str) -> type[SteeringVariant]:
        """A variant class by registered name or ``"module:attr"`` (imported only now)."""
        return super().get(name_or_target)

    def create(self, name_or_target: str, **params: Any) -> SteeringVariant:
        return self.get(name_or_target)(**params)


def describe_parameters(cls: type[SteeringVariant]) -> str:
    """``gamma: float = 0.1, ...`` for a variant class ("-" when it declares none)."""
    return ", ".join(f"{k}: {p.type_name} = {format_value(p.default)}"
                     for k, p in cls.parameters.items()) or "-"


def format_steering_list(registry: SteeringRegistry) -> str:
    """One line per installed variant: name, distribution and version, declared parameters
    (a variant that fails to load says why instead)."""
    return registry.format_table(describe_parameters)
