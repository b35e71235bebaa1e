"""``check_variant(MyVariant)``: the contract tests for a (third-party) steering variant.

Like gymnasium's env checker: builds the variant with its defaults, a small random policy and
a random centroid table, and checks what the harness relies on. Raises VariantCheckError
naming the first broken rule; returns the variant instance on success.
"""

from __future__ import annotations

import json
from typing import Any

import torch

from lcs_sumo.core.commands import NUM_COMMAND_TOKENS
from lcs_sumo.core.errors import LcsError, VariantCheckError
from lcs_sumo.policy.base import Policy
from lcs_sumo.policy.navigation import Navigation
from lcs_sumo.steering.base import SteeringVariant


class EncoderCounter(Policy):
    """A policy that counts the encode() calls and encoded rows (passes x batch) of the
    policy it wraps: how the checker holds a variant to its declared ``num_passes``."""

    def __init__(self, policy: Policy):
        self.policy = policy
        self.calls = 0
        self.rows = 0

    def encode(self, bev: torch.Tensor, speed: torch.Tensor, navigation: Navigation
               ) -> torch.Tensor:
        self.calls += 1
        self.rows += int(bev.shape[0])
        return self.policy.encode(bev, speed, navigation)

    def decode(self, z: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        return self.policy.decode(z)

    @property
    def latent_shape(self) -> tuple[int, ...]:
        return self.policy.latent_shape


def _fail(cls: type, msg: str) -> None:
    raise VariantCheckError(f"steering variant {cls.__name__}: {msg}")


def check_variant(cls: type, params: dict[str, Any] | None = None, batch: int = 2,
                  seed: int = 0) -> SteeringVariant:
    """Run the contract checks on ``cls`` (constructed with ``params`` or its defaults)."""
    from lcs_sumo.policy.models.centroid_table import CentroidTable
    from lcs_sumo.policy.models.model import DrivingPolicy, PolicyConfig
    from lcs_sumo.policy.models.shipped import ModelPolicy

    if not (isinstance(cls, type) and issubclass(cls, SteeringVariant)):
        raise VariantCheckError(f"expected a SteeringVariant subclass, got {cls!r}")
    if not isinstance(cls.name, str) or not cls.name:
        _fail(cls, f"expected a non-empty class attribute 'name', got {cls.name!r}")
    if not isinstance(cls.needs_table, bool):
        _fail(cls, f"expected needs_table to be a bool, got {cls.needs_table!r}")
    try:
        variant = cls(**(params or {}))
    except Exception as exc:  # noqa: BLE001 - report any constructor failure
        _fail(cls, f"constructing with {params or {}} failed: {exc}")
    passes = variant.num_passes
    if isinstance(passes, bool) or not isinstance(passes, int) or passes < 1:
        _fail(cls, f"expected num_passes to be an int >= 1, got {passes!r}")
    config = variant.config
    try:
        text = json.dumps(config, sort_keys=True)
    except (TypeError, ValueError) as exc:
        _fail(cls, f"expected a JSON-able config, got {config!r} ({exc})")
    if not isinstance(config, dict) or config.get("name") != cls.name:
        _fail(cls, f"expected config to be a dict with name '{cls.name}', got {config!r}")
    try:
        cls(**{k: v for k, v in config.items() if k != "name"})
    except Exception as exc:  # noqa: BLE001
        _fail(cls, f"cannot be rebuilt from its own config {config!r}: {exc}")
    try:
        cls(definitely_not_a_parameter=1)
    except LcsError:
        pass
    except Exception as exc:  # noqa: BLE001
        _fail(cls, f"unknown parameters must raise an LcsError, got {type(exc).__name__}")
    else:
        _fail(cls, "accepted an unknown parameter 'definitely_not_a_parameter'")

    torch.manual_seed(seed)
    model = ModelPolicy(DrivingPolicy(PolicyConfig(hidden=16, n_heads=2,
                                                   channels=(8, 8, 8, 8))).eval())
    shape = model.latent_shape
    gen = torch.Generator().manual_seed(seed)
    delta = torch.randn((NUM_COMMAND_TOKENS, *shape), generator=gen)
    delta[0] = 0
    table = CentroidTable(delta=delta, mu=delta.clone(), mu_g=torch.zeros(shape),
                          counts=(0,) + (1,) * (NUM_COMMAND_TOKENS - 1), ckpt_sha256="check")
    bev = (torch.rand(batch, 8, 96, 96, generator=gen) > 0.8).to(torch.uint8) * 255
    speed = torch.rand(batch, generator=gen) * 10
    command = torch.randint(1, NUM_COMMAND_TOKENS, (batch,), generator=gen)
    counter = EncoderCounter(model)
    navigation = Navigation(command)
    outs = []
    for _ in range(2):
        with torch.inference_mode():
            out = variant.predict(counter, bev, speed, navigation, table)
        if not (isinstance(out, tuple) and len(out) == 2):
            _fail(cls, f"expected predict to return (path, speed_wps), got {type(out).__name__}")
        path, swp = out
        for nm, t, want in (("path", path, (batch, 20, 2)), ("speed_wps", swp, (batch, 10, 2))):
            if not isinstance(t, torch.Tensor) or tuple(t.shape) != want:
                _fail(cls, f"expected {nm} tensor of shape {want}, got "
                           f"{getattr(t, 'shape', type(t).__name__)}")
            if not t.dtype.is_floating_point or not bool(torch.isfinite(t).all()):
                _fail(cls, f"expected finite floating-point {nm}, got dtype {t.dtype}")
        outs.append(out)
        variant.reset()
    if not (torch.equal(outs[0][0], outs[1][0]) and torch.equal(outs[0][1], outs[1][1])):
        _fail(cls, "predict is not deterministic for the same inputs after reset()")
    if counter.rows != 2 * passes * batch:
        _fail(cls, f"num_passes says {passes} encoder pass(es), predict encoded "
                   f"{counter.rows / (2 * batch):g} per decision")
    if json.dumps(variant.config, sort_keys=True) != text:
        _fail(cls, "config changed during predict; it must be frozen")
    return variant
