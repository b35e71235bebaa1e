"""The policy interface: what any driving model must offer to be evaluated and steered.

A policy is F(I, c) = g(f(I, c)), split where the steering variants need it:
``encode(bev, speed, navigation) -> z`` and ``decode(z) -> (path, speed waypoints)``, on
batched torch tensors; ``navigation`` is a :class:`~lcs_sumo.policy.navigation.Navigation`
(the command and the distance to its decision point). Its null input (command 0) is the
dropout token: ``encode`` with ``navigation.null()`` is F(I, null). A policy declares the observation it reads (:class:`ObservationSpec`) and whether
it has a latent; one without (:class:`ActionPolicy`) still runs ``none`` and ``cfg_action``,
which only combine outputs. Third-party policies register in the entry-point group
``lcs_sumo.policies`` (see :mod:`lcs_sumo.policy.registry`); ``check_policy`` in
:mod:`lcs_sumo.policy.checker` tests one against this contract.

Policies written against the first signature, ``encode(bev, speed, command)`` (or an
``ActionPolicy``'s ``act(bev, speed, command)``), keep working: a subclass whose method's
third parameter is named ``command`` is adapted once, when the class is defined
(:func:`legacy_command_adapter`), and is handed ``navigation.command``.
"""

from __future__ import annotations

import functools
import inspect
from abc import ABC, abstractmethod
from collections.abc import Callable
from typing import Any, ClassVar

import torch

from lcs_sumo.core.driving import N_PATH, N_SPEED, ObservationSpec
from lcs_sumo.core.errors import PolicyError
# the navigation inputs the harness gives (their meanings: lcs_sumo.core.commands)
from lcs_sumo.core.commands import NAVIGATION_INPUTS  # noqa: F401 - re-exported
from lcs_sumo.core.commands import NAV_DISTANCE, is_navigation_input
from lcs_sumo.policy.navigation import Navigation


def harness_observation() -> ObservationSpec:
    """The harness's default observation (the ``nav`` BEV of lcs_sumo.observe.bev, speed,
    command): what a policy that declares none reads."""
    from lcs_sumo.observe.bev import BevSpec

    return BevSpec().observation()


def unrenderable(spec: ObservationSpec) -> str | None:
    """Why the harness cannot give a policy ``spec`` (None: it can). It renders any ordered
    set of its BEV channels at any size that holds the ego pixel, with speed and either
    navigation input."""
    from lcs_sumo.core.errors import BevSpecError
    from lcs_sumo.observe.bev import BevSpec

    if not is_navigation_input(spec.navigation):
        return (f"navigation input '{spec.navigation}' (the harness gives {NAVIGATION_INPUTS}, "
                f"or a late {NAV_DISTANCE}@Lm)")
    try:
        BevSpec.from_observation(spec)
    except BevSpecError as exc:
        return str(exc)
    return None


def legacy_command_adapter(method: Callable[..., Any]) -> Callable[..., Any]:
    """``method(self, bev, speed, command)`` (the first policy signature) as
    ``method(self, bev, speed, navigation)``: the old method gets ``navigation.command``.
    Applied by :class:`Policy` to a subclass's ``encode`` (an ActionPolicy's ``act``) whose
    third parameter is named ``command``; new code takes the Navigation itself."""

    @functools.wraps(method)
    def adapted(self: Any, bev: torch.Tensor, speed: torch.Tensor, navigation: Navigation
                ) -> Any:
        return method(self, bev, speed, navigation.command)

    adapted.legacy_command = True  # type: ignore[attr-defined]
    return adapted


def _takes_command(method: Callable[..., Any]) -> bool:
    """Whether ``method``'s third parameter (after self, bev, speed) is ``command``."""
    names = list(inspect.signature(method).parameters)
    return len(names) >= 4 and names[3] == "command"


class Policy(ABC):
    """A command-conditioned driving policy the harness can drive with and steer.

    Tensors: bev uint8 [B, C, H, W] as the observation spec says, speed float32 [B] [m/s],
    navigation a Navigation of B rows (command int64 [B], 0 = null; distance [B] [m] when
    the observation's navigation input has one); z [B, *latent_shape]; path [B, 20, 2] and speed
    waypoints [B, 10, 2] [m] in the ego frame (x forward, y left).
    """

    #: Name shown in results (the registry name overrides it for registered policies).
    name: ClassVar[str] = ""
    #: What the policy reads; checked against the harness's observation before a run.
    observation: ClassVar[ObservationSpec | None] = None  # None: the harness's own
    #: False when encode/decode only carry the output (latent steering variants refuse it).
    has_latent: ClassVar[bool] = True
    #: False: a privileged driver (reads the world, not the observation); steering n/a.
    learned: ClassVar[bool] = True

    #: Adapted encode/act methods: see legacy_command_adapter.
    _ADAPTED: ClassVar[tuple[str, ...]] = ("encode",)

    def __init_subclass__(cls, **kwargs: Any) -> None:
        super().__init_subclass__(**kwargs)
        for name in cls._ADAPTED:
            method = cls.__dict__.get(name)
            if callable(method) and _takes_command(method):
                setattr(cls, name, legacy_command_adapter(method))

    @classmethod
    def load(cls, checkpoint: str | None = None, backend: str = "auto") -> "Policy":
        """Build the policy from ``checkpoint`` (the text after ``NAME:`` on the command line).

        The default takes no checkpoint; ``backend`` (a model runtime name) may be ignored.
        """
        if checkpoint:
            raise PolicyError(f"policy '{cls.name or cls.__name__}' takes no checkpoint, "
                              f"got '{checkpoint}'")
        return cls()

    @classmethod
    def observation_spec(cls) -> ObservationSpec:
        """What the class reads (its ``observation``, else the harness's default)."""
        return cls.observation if cls.observation is not None else harness_observation()

    def reads(self) -> ObservationSpec:
        """What this loaded policy reads; the class's spec unless a checkpoint decides."""
        return type(self).observation_spec()

    @abstractmethod
    def encode(self, bev: torch.Tensor, speed: torch.Tensor, navigation: Navigation
               ) -> torch.Tensor:
        """z = f(I, c) [B, *latent_shape]."""

    @abstractmethod
    def decode(self, z: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """(path [B, 20, 2], speed waypoints [B, 10, 2]) = g(z)."""

    @property
    @abstractmethod
    def latent_shape(self) -> tuple[int, ...]:
        """Shape of one row of z."""

    def centroid_table(self) -> Any:
        """The command-centroid table latent-centroid steering needs (None: no table)."""
        return None

    def describe(self) -> dict[str, Any]:
        """JSON-able identity saved with every result (checkpoint hashes, runtime...)."""
        return {}

    def fuse(self, variant: Any, table: Any) -> Any:
        """The whole decision (encode, ``variant``, decode) as one runtime call, where the
        policy's runtime compiles it (lcs_sumo.policy.runtimes.onnx_backend.FusedDecision);
        None (the default): the driver calls ``variant.predict`` on the policy."""
        return None

    def finish(self, path: torch.Tensor, speed: torch.Tensor
               ) -> tuple[torch.Tensor, torch.Tensor]:
        """The runtime's last step on a decision's outputs, after the steering variant (the
        deterministic backend rounds them to its grid); the outputs as they are by default."""
        return path, speed

    def eval(self) -> "Policy":
        return self


class ActionPolicy(Policy):
    """A policy without a latent: implement :meth:`act`. Its ``z`` is the output itself
    (path and speed waypoints stacked, [B, 30, 2]), so ``none`` and ``cfg_action`` (which
    combine decoded outputs) work unchanged; latent variants refuse it."""

    has_latent = False
    _ADAPTED = ("encode", "act")

    @abstractmethod
    def act(self, bev: torch.Tensor, speed: torch.Tensor, navigation: Navigation
            ) -> tuple[torch.Tensor, torch.Tensor]:
        """(path [B, 20, 2], speed waypoints [B, 10, 2]) [m]."""

    def encode(self, bev: torch.Tensor, speed: torch.Tensor, navigation: Navigation
               ) -> torch.Tensor:
        path, spd = self.act(bev, speed, navigation)
        return torch.cat([path, spd], dim=1)

    def decode(self, z: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        return z[:, :N_PATH], z[:, N_PATH:]

    @property
    def latent_shape(self) -> tuple[int, ...]:
        return (N_PATH + N_SPEED, 2)
