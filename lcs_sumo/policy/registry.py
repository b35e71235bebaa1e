"""Policies by name: ``--policy NAME[:CHECKPOINT]``, loaded like steering variants.

Names come from the entry-point group ``lcs_sumo.policies`` (the built-ins ``default``, the
shipped model, and ``expert``, the privileged driver, are registered by this package) plus a
``"module:Class"`` string for an unregistered class. A registered object is either a
:class:`~lcs_sumo.policy.base.Policy` subclass (learned: driven through a steering variant)
or a privileged :class:`~lcs_sumo.core.driving.Driver` subclass (reads the world; steering
does not apply). :func:`lcs_sumo.steering.steered_driver.build_driver` turns a policy choice and a steering
spec into the episode's driver; :func:`check_compatible` checks first that the two fit.
"""

from __future__ import annotations

from typing import Any

from lcs_sumo.core.driving import Driver
from lcs_sumo.core.errors import PolicyError, UnknownNameError
from lcs_sumo.core.registry import EntryPointRegistry
from lcs_sumo.policy.base import Policy, unrenderable

GROUP = "lcs_sumo.policies"
DEFAULT_POLICY = "default"


class PolicyRegistry(EntryPointRegistry):
    """Name -> Policy subclass (or privileged driver class)."""

    def __init__(self, group: str = GROUP, entry_points: bool = True):
        super().__init__("policy", group, entry_points, PolicyError)

    def validate(self, name: str, obj: Any) -> None:
        if isinstance(obj, type) and issubclass(obj, Policy):
            return
        if isinstance(obj, type) and issubclass(obj, Driver):
            return
        raise PolicyError(f"expected '{name}' to be a Policy subclass (or a privileged "
                          f"Driver subclass), got {obj!r}")

    def parse(self, text: str) -> tuple[str, str | None]:
        """``NAME[:CHECKPOINT]`` or ``module:Class[:CHECKPOINT]`` -> (name, checkpoint)."""
        text = text.strip()
        if text in self.entries():
            return text, None
        head, sep, rest = text.partition(":")
        if head in self.entries():
            return head, rest or None
        # module:Class[:CHECKPOINT]: a dotted module, or a name followed by a class name (an
        # unknown name followed by a path is a misspelt registered name, not a module)
        if sep and ("." in head or (rest and not rest.startswith(("/", ".")))):
            attr, _, ckpt = rest.partition(":")
            if head and attr:
                return f"{head}:{attr}", ckpt or None
        raise UnknownNameError(self.kind, head, self.entries())


def observation_line(cls: Any) -> str:
    """What a policy class reads, in one line."""
    if isinstance(cls, type) and issubclass(cls, Policy):
        return cls.observation_spec().describe()
    return cls.observation_description


def check_compatible(name: str, cls: Any, variant_cls: Any) -> None:
    """One-line PolicyError when ``variant_cls`` cannot steer policy ``cls``."""
    if not (isinstance(cls, type) and issubclass(cls, Policy)):
        if variant_cls.name != "none":
            raise PolicyError(f"policy '{name}' is a privileged driver: steering does not apply "
                              f"(use --steering none), got '{variant_cls.name}'")
        return
    if variant_cls.needs_latent and not cls.has_latent:
        raise PolicyError(f"steering variant '{variant_cls.name}' needs the policy's latent "
                          f"(encode/decode), and policy '{name}' has none: it runs only "
                          "variants that combine outputs, e.g. none and cfg_action")
    want = cls.observation_spec()
    why = unrenderable(want)
    if why:
        raise PolicyError(f"policy '{name}' reads '{want.describe()}', which the harness "
                          f"cannot render: {why}")


def format_policy_list(registry: PolicyRegistry) -> str:
    """One line per installed policy: name, distribution and version, observation."""

    def detail(cls: Any) -> str:
        if not issubclass(cls, Policy):
            return f"{observation_line(cls)}  (privileged)"
        return f"{observation_line(cls)}  ({'latent' if cls.has_latent else 'no latent'})"

    return registry.format_table(detail)
