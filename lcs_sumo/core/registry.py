"""Names -> ``"module:attr"`` targets, imported only when a name is first used.

One registry style for everything the command line picks by name: steering variants
(lcs_sumo.steering.registry), executors (lcs_sumo.evaluate.executors), model backends
(lcs_sumo.policy.runtimes.backends) and scenario tags (lcs_sumo.world.scenario_actors). A look-up
of an unknown name raises UnknownNameError with the nearest valid names; a target is imported
on ``get`` only, so listing or checking names imports nothing. A ``Registry`` is immutable
(its entries are fixed at construction), so a module may hold one as a constant.
"""

from __future__ import annotations

import importlib
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from importlib import metadata
from types import MappingProxyType
from typing import Any

from lcs_sumo.core.errors import LcsError, UnknownNameError


def import_target(target: str, what: str = "target",
                  error: type[LcsError] = LcsError) -> Any:
    """Import ``"pkg.mod:Attr"`` (dots after the colon walk attributes); ``what`` names the
    kind of module in the one-line ``error`` raised when it cannot be imported."""
    module_name, sep, attr = target.partition(":")
    if not sep or not module_name or not attr:
        raise error(f"expected 'module:attr', got {target!r}")
    try:
        obj: Any = importlib.import_module(module_name)
    except ImportError as exc:
        raise error(f"cannot import {what} module '{module_name}' ({exc})") from None
    for part in attr.split("."):
        if not hasattr(obj, part):
            raise error(f"module '{module_name}' has no attribute '{attr}'")
        obj = getattr(obj, part)
    return obj


class Registry:
    """An immutable name -> target table; a target is a ``"module:attr"`` string, an object
    (returned as is) or None (a known name with nothing to load)."""

    def __init__(self, kind: str, entries: Mapping[str, Any]):
        self.kind = kind
        self._entries: Mapping[str, Any] = MappingProxyType(dict(entries))

    def entries(self) -> Mapping[str, Any]:
        """Every name and its target (subclasses may add names, e.g. from entry points)."""
        return self._entries

    def names(self) -> list[str]:
        return sorted(self.entries())

    def __contains__(self, name: object) -> bool:
        return name in self.entries()

    def check(self, name: str) -> str:
        """``name`` if it is known, else UnknownNameError with the nearest valid names."""
        if name not in self.entries():
            raise UnknownNameError(self.kind, name, self.entries())
        return name

    def get(self, name: str) -> Any:
        """The object behind ``name``, imported now if its target is a string."""
        target = self.entries()[self.check(name)]
        return self._load(target) if isinstance(target, str) else target

    def _load(self, target: str) -> Any:
        return import_target(target, self.kind)

    def __repr__(self) -> str:
        return f"{type(self).__name__}({self.kind!r}, {self.names()})"

    def __getstate__(self) -> dict[str, Any]:
        # a registry travels to workers (spawned processes, Ray) with the tasks' function
        state = dict(self.__dict__)
        state["_entries"] = dict(self._entries)
        return state

    def __setstate__(self, state: dict[str, Any]) -> None:
        self.__dict__.update(state)
        self._entries = MappingProxyType(dict(state["_entries"]))


@dataclass(frozen=True)
class PluginEntry:
    """One name of an :class:`EntryPointRegistry`: its target and where it comes from."""

    name: str
    target: Any  # "module:attr" or the object itself
    distribution: str
    version: str


class EntryPointRegistry(Registry):
    """Names from an entry-point group of every installed distribution (read on first use)
    plus names registered on this object; a ``"module:attr"`` string that is not a name
    imports that object directly, without registration (as Gymnasium's specs)."""

    def __init__(self, kind: str, group: str, entry_points: bool = True,
                 error: type[LcsError] = LcsError):
        super().__init__(kind, {})
        self.group = group
        self.error = error
        self._use_entry_points = entry_points
        self._found: dict[str, PluginEntry] | None = None
        self._extra: dict[str, PluginEntry] = {}
        self._objects: dict[str, Any] = {}

    def plugins(self) -> dict[str, PluginEntry]:
        if self._found is None:
            found: dict[str, PluginEntry] = {}
            if self._use_entry_points:
                for ep in sorted(metadata.entry_points(group=self.group),
                                 key=lambda e: (e.name, getattr(e.dist, "name", "") or "")):
                    if ep.name in found:  # same name twice (e.g. stale install): keep first
                        continue
                    dist = ep.dist
                    found[ep.name] = PluginEntry(ep.name, ep.value,
                                                 getattr(dist, "name", "?") or "?",
                                                 getattr(dist, "version", "?") or "?")
            self._found = found
        return {**self._found, **self._extra}

    def entries(self) -> Mapping[str, Any]:
        return {n: e.target for n, e in self.plugins().items()}

    def refresh(self) -> None:
        """Re-read entry points (after installing a plugin in this process)."""
        self._found = None
        self._objects.clear()

    def __getstate__(self) -> dict[str, Any]:
        # entry points are read again and targets imported again where it lands
        state = super().__getstate__()
        state["_found"], state["_objects"] = None, {}
        return state

    def register(self, name: str, target: Any, distribution: str = "(registered)",
                 version: str = "") -> None:
        """Add a name on this registry object only (e.g. a class defined in a script)."""
        self._extra[name] = PluginEntry(name, target, distribution, version)
        self._objects.pop(name, None)

    def _load(self, target: str) -> Any:
        return import_target(target, self.kind, self.error)

    def get(self, name_or_target: str) -> Any:
        """The object by registered name or ``"module:attr"`` (imported only now), checked
        by :meth:`validate`."""
        if name_or_target in self._objects:
            return self._objects[name_or_target]
        if name_or_target in self.entries():
            obj = super().get(name_or_target)
        elif ":" in name_or_target:
            obj = self._load(name_or_target)
        else:
            raise UnknownNameError(self.kind, name_or_target, self.entries())
        self.validate(name_or_target, obj)
        self._objects[name_or_target] = obj
        return obj

    def validate(self, name: str, obj: Any) -> None:
        """Raise ``self.error`` when ``obj`` is not what this registry holds."""

    def describe(self) -> list[tuple[str, str, str]]:
        """(name, distribution, version) of every known name, sorted by name."""
        found = self.plugins()
        return [(n, found[n].distribution, found[n].version) for n in sorted(found)]

    def format_table(self, detail: Callable[[Any], str]) -> str:
        """One line per name: name, distribution and version, then ``detail(object)``; an
        entry that fails to load says why instead (a broken plugin hides no other)."""
        rows = self.describe()
        if not rows:
            return f"(no {self.kind} found in entry-point group {self.group})"
        width = max(len(n) for n, _, _ in rows)
        origin = [f"{d} {v}".rstrip() for _, d, v in rows]
        pad = max(len(o) for o in origin)
        lines = []
        for (name, _, _), where in zip(rows, origin):
            try:
                what = detail(self.get(name))
            except Exception as exc:  # noqa: BLE001 - a plugin's own failure, in one line
                what = f"(cannot load: {(str(exc).splitlines() or [''])[0]})"
            lines.append(f"{name:<{width}}  {where:<{pad}}  {what}")
        return "\n".join(lines)
