"""Names -> ``"module:attr"`` targets, imported only when a name is first used.

One registry style for everything the command line picks by name: steering variants
(lcs_sumo.steering.registry), executors (lcs_sumo.evaluate.executors), model backends
(lcs_sumo.policy.policy_driver) and scenario tags (lcs_sumo.world.scenario_actors). A look-up
of an unknown name raises UnknownNameError with the nearest valid names; a target is imported
on ``get`` only, so listing or checking names imports nothing. A ``Registry`` is immutable
(its entries are fixed at construction), so a module may hold one as a constant.
"""

from __future__ import annotations

import importlib
from collections.abc import Mapping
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
