"""Steering variants by name, loaded like Gymnasium specs.

Names come from the entry-point group ``lcs_sumo.steering`` of every installed distribution
(read lazily, on first use) plus names registered on the object; a ``"module:attr"`` string
imports that class directly, without registration. The same registry style as executors,
backends and scenario tags (lcs_sumo.core.registry); the table lives in a registry object
that is passed around, there is no module-level registry.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from importlib import metadata
from typing import Any

from lcs_sumo.core.errors import LcsError, UnknownNameError
from lcs_sumo.core.registry import Registry, import_target as _import_target
from lcs_sumo.steering.base import SteeringError, SteeringVariant
from lcs_sumo.steering.spec import format_value

GROUP = "lcs_sumo.steering"


@dataclass(frozen=True)
class _Spec:
    name: str
    target: str | type  # "module:attr" or a class
    distribution: str
    version: str


def import_target(target: str) -> Any:
    """Import ``"pkg.mod:Attr"``; failures are one-line SteeringErrors."""
    return _import_target(target, "steering", SteeringError)


class SteeringRegistry(Registry):
    """Name -> SteeringVariant class, from entry points and explicit registrations."""

    def __init__(self, group: str = GROUP, entry_points: bool = True):
        super().__init__("steering variant", {})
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

    def entries(self) -> Mapping[str, Any]:
        return {n: s.target for n, s in self._load_specs().items()}

    def refresh(self) -> None:
        """Re-read entry points (after installing a plugin in this process)."""
        self._specs = None
        self._classes.clear()

    def register(self, name: str, target: str | type, distribution: str = "(registered)",
                 version: str = "") -> None:
        """Add a name on this registry object only (e.g. a class defined in a script)."""
        self._extra[name] = _Spec(name, target, distribution, version)
        self._classes.pop(name, None)

    def _load(self, target: str) -> Any:
        return import_target(target)

    def get(self, name_or_target: str) -> type[SteeringVariant]:
        """A variant class by registered name or ``"module:attr"`` (imported only now)."""
        if name_or_target in self._classes:
            return self._classes[name_or_target]
        if name_or_target in self.entries():
            cls = super().get(name_or_target)
        elif ":" in name_or_target:
            cls = import_target(name_or_target)
        else:
            raise UnknownNameError(self.kind, name_or_target, self.entries())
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


def describe_parameters(cls: type[SteeringVariant]) -> str:
    """``gamma: float = 0.1, ...`` for a variant class ("-" when it declares none)."""
    return ", ".join(f"{k}: {p.type_name} = {format_value(p.default)}"
                     for k, p in cls.parameters.items()) or "-"


def format_steering_list(registry: SteeringRegistry) -> str:
    """One line per installed variant: name, distribution and version, declared parameters
    (a variant that fails to load says why instead)."""
    rows = registry.describe()
    if not rows:
        return f"(no steering variants found in entry-point group {registry.group})"
    width = max(len(n) for n, _, _ in rows)
    origin = [f"{d} {v}".rstrip() for _, d, v in rows]
    pad = max(len(o) for o in origin)
    lines = []
    for (name, _, _), where in zip(rows, origin):
        try:
            params = describe_parameters(registry.get(name))
        except LcsError as exc:
            params = f"(cannot load: {exc})"
        lines.append(f"{name:<{width}}  {where:<{pad}}  {params}")
    return "\n".join(lines)
