"""``check_policy(MyPolicy)``: the contract tests for a (third-party) policy.

Like gymnasium's env checker and :func:`lcs_sumo.steering.checker.check_variant`: loads the
policy (with ``checkpoint`` when given) and checks what the harness relies on, on random
observations of the declared spec. Raises PolicyCheckError naming the first broken rule;
returns the loaded policy on success.
"""

from __future__ import annotations

from typing import Any

import torch

from lcs_sumo.core.commands import NAV_FAR_M, Command, reads_distance
from lcs_sumo.core.driving import N_PATH, N_SPEED, ObservationSpec
from lcs_sumo.core.errors import LcsError, PolicyCheckError
from lcs_sumo.policy.base import Policy, unrenderable
from lcs_sumo.policy.navigation import Navigation


def _fail(cls: type, msg: str) -> None:
    raise PolicyCheckError(f"policy {cls.__name__}: {msg}")


def _inputs(spec: ObservationSpec, batch: int, seed: int
            ) -> tuple[torch.Tensor, torch.Tensor, Navigation]:
    g = torch.Generator().manual_seed(seed)
    bev = (torch.rand((batch, *spec.bev_shape), generator=g) > 0.9).to(torch.uint8) * 255
    speed = torch.rand(batch, generator=g) * 12.0
    command = torch.randint(1, len(Command), (batch,), generator=g)
    distance = (torch.rand(batch, generator=g) * NAV_FAR_M
                if reads_distance(spec.navigation) else None)
    return bev, speed, Navigation(command, distance)


def _row(nav: Navigation, i: int) -> Navigation:
    """Row ``i`` of ``nav`` as a batch of one."""
    dist = None if nav.distance_m is None else nav.distance_m[i:i + 1]
    return Navigation(nav.command[i:i + 1], dist)


def _check_outputs(cls: type, out: Any, batch: int) -> None:
    if not (isinstance(out, tuple) and len(out) == 2):
        _fail(cls, f"expected decode to return (path, speed), got {type(out).__name__}")
    path, spd = out
    for what, t, n in (("path", path, N_PATH), ("speed waypoints", spd, N_SPEED)):
        if not isinstance(t, torch.Tensor) or tuple(t.shape) != (batch, n, 2):
            _fail(cls, f"expected {what} of shape {(batch, n, 2)}, got "
                       f"{getattr(t, 'shape', type(t).__name__)}")
        if not torch.isfinite(t).all():
            _fail(cls, f"expected finite {what}, got NaN/inf")


def check_policy(cls: type, checkpoint: str | None = None, seed: int = 0,
                 atol: float = 1e-4) -> Policy:
    """Run the contract checks on policy class ``cls``; the loaded policy on success."""
    if not (isinstance(cls, type) and issubclass(cls, Policy)):
        raise PolicyCheckError(f"expected a Policy subclass, got {cls!r}")
    spec = cls.observation_spec()
    if not isinstance(spec, ObservationSpec):
        _fail(cls, f"expected observation to be an ObservationSpec, got {spec!r}")
    why = unrenderable(spec)
    if why:
        _fail(cls, f"expected an observation the harness renders, got {spec.describe()}: {why}")
    if not isinstance(cls.has_latent, bool):
        _fail(cls, f"expected has_latent to be a bool, got {cls.has_latent!r}")
    try:
        policy = cls.load(checkpoint)
    except LcsError:
        raise
    except Exception as exc:  # noqa: BLE001 - a plugin's own failure, reported in one line
        _fail(cls, f"load({checkpoint!r}) raised {type(exc).__name__}: {exc}")
    policy = policy.eval()
    spec = policy.reads()  # a checkpoint may decide the raster
    why = unrenderable(spec)
    if why:
        _fail(cls, f"expected a loaded policy to read what the harness renders, got "
                   f"{spec.describe()}: {why}")
    shape = tuple(policy.latent_shape)
    with torch.inference_mode():
        for batch in (1, 2):
            bev, speed, nav = _inputs(spec, batch, seed)
            z = policy.encode(bev, speed, nav)
            if not isinstance(z, torch.Tensor) or tuple(z.shape) != (batch, *shape):
                _fail(cls, f"expected encode to give z of shape {(batch, *shape)}, got "
                           f"{getattr(z, 'shape', type(z).__name__)}")
            if not torch.isfinite(z).all():
                _fail(cls, "expected a finite latent, got NaN/inf")
            _check_outputs(cls, policy.decode(z), batch)
            again = policy.encode(bev, speed, nav)
            if not torch.allclose(z, again, atol=atol):
                _fail(cls, "expected the same latent for the same input (deterministic)")
            null = policy.encode(bev, speed, nav.null())  # the dropout token
            _check_outputs(cls, policy.decode(null), batch)
        bev, speed, nav = _inputs(spec, 2, seed + 1)
        both = policy.encode(bev, speed, nav)
        one = torch.cat([policy.encode(bev[i:i + 1], speed[i:i + 1], _row(nav, i))
                         for i in range(2)])
        if not torch.allclose(both, one, atol=atol):
            _fail(cls, "expected rows of a batch to be encoded independently (batch of 2 "
                       "differs from two batches of 1)")
    return policy
