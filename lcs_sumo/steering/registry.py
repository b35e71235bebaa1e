"""Steering variants by name, loaded like Gymnasium specs.

Names come from the entry-point group ``lcs_sumo.steering`` of every installed distribution
(read lazily, on first use) plus names registered on the object; a ``"module:attr"`` string
imports that class directly, without registration. The table lives in a registry object that
is passed around; there is no module-level registry.
"""

from __future__ import annotations

import importlib
from dataclasses import dataclass
from importlib import metadata
from typing import Any

from lcs_sumo.core.errors import UnknownNameError
from lcs_sumo.steering.base import SteeringError, SteeringVariant

GROUP = "lcs_sumo.steering"


@dataclass(frozen=True)
class _Spec:
    name: str
    target: str | type  # "module:attr" or a class
    distribution: str
    version: str


def import_target(target: str) -> Any:
    """Import ``"pkg.mod:Attr"`` (dots after the colon walk attributes)."""
    module_name, sep, attr = target.partition(":")
    if not sep or not module_name or not attr:
        raise SteeringError(f"expected 'module:attr', got {target!r}")
    try:
        obj: Any = importlib.import_module(module_name)
    except ImportError as exc:
        raise SteeringError(f"cannot import steering module '{module_name}' ({exc})") from None
    for part in attr.split("."):
        if not hasattr(obj, part):
            raise SteeringError(f"module '{module_name}' has no attribute '{attr}'")
        obj = getattr(obj, part)
    return obj


class SteeringRegistry:
    """Name -> SteeringVariant class, from entry points and explicit registrations."""

    def __init__(self, group: str = GROUP, entry_points: bool = True):
        self.group = group
        self._use_entry_points = entry_points
        self._specs: dict[str, _Spec] | None = None
        self._extra: dict[str, _Spec] = {}
        self._classes: dict[str, type[SteeringVariant]] = {}

    def _load_specs(self) -> dict[str, _Spec]:
        if self._specs is None:
            specs: dict[str, _Spec] = {}
            if self._use_entry_points:
                for ep in sorted(metadata.entry_points(group=self.group),
                                 key=lambda e: (e.name, getattr(e.dist, "name", "") or "")):
                    if ep.name in specs:  # same name twice (e.g. stale install): keep first
                        continue
                    dist = ep.dist
                    specs[ep.name] = _Spec(ep.name, ep.value, getattr(dist, "name", "?") or "?",
                                           getattr(dist, "version", "?") or "?")
            self._specs = specs
        return {**self._specs, **self._extra}

    def refresh(self) -> None:
        """Re-read entry points (after installing a plugin in this process)."""
        self._specs = None
        self._classes.clear()

    def register(self, name: str, target: str | type, distribution: str = "(registered)",
                 version: str = "") -> None:
        """Add a name on this registry object only (e.g. a class defined in a script)."""
        self._extra[name] = _Spec(name, target, distribution, version)
        self._classes.pop(name, None)

    def names(self) -> list[str]:
        return sorted(self._load_specs())

    def get(self, name_or_target: str) -> type[SteeringVariant]:
        """A variant class by registered name or ``"module:attr"`` (imported only now)."""
        if name_or_target in self._classes:
            return self._classes[name_or_target]
        specs = self._load_specs()
        if name_or_target in specs:
            target = specs[name_or_target].target
            cls = import_target(target) if isinstance(target, str) else target
        elif ":" in name_or_target:
            cls = import_target(name_or_target)
        else:
            raise UnknownNameError("steering variant", name_or_target, specs)
        if not (isinstance(cls, type) and issubclass(cls, SteeringVariant)):
            raise SteeringError(f"expected '{name_or_target}' to be a SteeringVariant subclass, "
                                f"got {cls!r}")
        self._classes[name_or_target] = cls
        return cls

    def create(self, name_or_target: str, **params: Any) -> SteeringVariant:
        return self.get(name_or_target)(**params)

    def describe(self) -> list[tuple[str, str, str]]:
        """(name, distribution, version) of every known variant, sorted by name."""
        specs = self._load_specs()
        return [(n, specs[n].distribution, specs[n].version) for n in sorted(specs)]


def format_steering_list(registry: SteeringRegistry) -> str:
    """One line per installed variant: name, then distribution and version."""
    rows = registry.describe()
    if not rows:
        return f"(no steering variants found in entry-point group {registry.group})"
    width = max(len(n) for n, _, _ in rows)
    return "\n".join(f"{n:<{width}}  {d} {v}".rstrip() for n, d, v in rows)
