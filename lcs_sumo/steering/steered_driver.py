"""PolicyDriver: a policy + a steering variant behind the episode loop's Driver.

It sits above both the policy and the steering layer: it composes them.

Each ``act`` converts the observation to tensors (the navigation input as a
lcs_sumo.policy.navigation.Navigation), runs ``variant.predict`` on the policy under
``torch.inference_mode`` (on ONNX Runtime with a ``traceable`` variant: the whole decision as
one runtime call, lcs_sumo.policy.runtimes.onnx_backend.FusedDecision, fed numpy arrays
straight from the observation; a runtime with a ``finish`` method, the deterministic backend, has it applied
to the variant's outputs) and returns ego-frame Waypoints (float32) [m].
It appends the decision latency [ms] (observation in to waypoints out, perf_counter) to
``latency_ms`` and counts encoder passes in ``encoder_calls`` (the variant's declared
passes per decision, batch 1; a batched two-pass CFG counts 2). ``reset`` clears both and
resets the variant.
"""

from __future__ import annotations

import time
from pathlib import Path
from typing import Any

import numpy as np
import torch

from lcs_sumo.core.driving import Driver, Observation, ObservationSpec, Waypoints
from lcs_sumo.core.errors import CheckpointError, ObservationError, PolicyError
from lcs_sumo.core.commands import reads_distance
from lcs_sumo.policy.navigation import Navigation
from lcs_sumo.steering.base import SteeringVariant


class PolicyDriver(Driver):
    """Implements lcs_sumo.core.driving.Driver for a Policy (or one of the harness's torch
    models, wrapped as lcs_sumo.policy.models.shipped.ModelPolicy) and a SteeringVariant.

    ``observation``: what the policy reads (its ``reads()`` unless given); the episode
    renders it. ``table``: the centroid table (default: the policy's own)."""

    def __init__(self, policy: Any, variant: SteeringVariant, table: Any = None,
                 info: dict | None = None, observation: ObservationSpec | None = None):
        from lcs_sumo.policy.models.shipped import as_policy

        policy = as_policy(policy)  # a Policy, or one of the harness's models
        if not isinstance(variant, SteeringVariant):
            raise TypeError(f"expected a SteeringVariant, got {type(variant).__name__}")
        if variant.needs_table and table is None:
            raise CheckpointError(f"steering variant '{variant.name}' needs a centroid table, "
                                  f"got none")
        if table is not None:
            table.check_model(policy)
        self.policy = policy.eval()
        self.variant = variant
        self.table = table
        self.info = dict(info or {})
        #: what this driver reads (lcs_sumo.core.driving.ObservationSpec): the episode renders it
        self.observation = observation or self.policy.reads()
        self.bev_shape = tuple(self.observation.bev_shape)
        self._uses_distance = reads_distance(self.observation.navigation)
        #: the whole decision as one runtime call, where the runtime and variant allow it
        self._fused = self.policy.fuse(variant, table)
        self.latency_ms: list[float] = []
        self._decisions = 0

    @property
    def encoder_calls(self) -> int:
        """Encoder passes since the last reset: the variant's declared passes per decision
        (batch 1; check_variant holds every variant to its ``num_passes``)."""
        return self._decisions * self.variant.num_passes

    def reset(self, route: Any = None) -> None:
        self.latency_ms.clear()
        self._decisions = 0
        self.variant.reset()

    def act(self, obs: Observation) -> Waypoints:
        t0 = time.perf_counter()
        bev = obs.bev
        if not isinstance(bev, np.ndarray) or bev.shape != self.bev_shape or bev.dtype != np.uint8:
            raise ObservationError(f"expected bev uint8 {self.bev_shape}, got "
                                   f"{getattr(bev, 'dtype', type(bev).__name__)} "
                                   f"{getattr(bev, 'shape', '')}")
        self._decisions += 1
        if self._fused is not None:  # the one-call graph, numpy in and out
            dist = float(obs.distance_m) if self._uses_distance else None
            out = self._fused.run_arrays(np.ascontiguousarray(bev), float(obs.speed_mps),
                                         int(obs.command), dist)
            if out is not None:
                # fresh runtime outputs, owned by nobody else: no copy needed
                wp = Waypoints(path_m=out[0][0], speed_m=out[1][0])
                self.latency_ms.append((time.perf_counter() - t0) * 1e3)
                return wp
        with torch.inference_mode():
            bev_t = torch.from_numpy(np.ascontiguousarray(bev))[None]
            speed_t = torch.tensor([float(obs.speed_mps)], dtype=torch.float32)
            nav = Navigation.of(int(obs.command),
                                float(obs.distance_m) if self._uses_distance else None)
            path, spd = self.policy.finish(*self.variant.predict(self.policy, bev_t, speed_t,
                                                                 nav, self.table))
            wp = Waypoints(path_m=path[0].numpy().astype(np.float32, copy=True),
                           speed_m=spd[0].numpy().astype(np.float32, copy=True))
        self.latency_ms.append((time.perf_counter() - t0) * 1e3)
        return wp

    def warmup(self, n: int = 3) -> None:
        """A few throw-away decisions (first torch calls are slow), then reset the counters."""
        from lcs_sumo.core.commands import Command

        obs = Observation(bev=np.zeros(self.bev_shape, np.uint8), speed_mps=0.0,
                          command=Command.LANEFOLLOW)
        for _ in range(n):
            self.act(obs)
        self.reset()

    def describe(self) -> dict:
        """JSON-able identity of what drives: variant config + checkpoint/table hashes."""
        return {"steering": self.variant.config, **self.info}


def load_policy(ckpt_path: str | Path, table_path: str | Path | None, variant_name: str,
                registry: Any, backend: str = "auto", cache: dict | None = None,
                warm: bool = True, **params: Any) -> PolicyDriver:
    """Checkpoint + centroid table (verified to belong to it) + the variant ``variant_name``
    of the caller's steering ``registry`` (lcs_sumo.steering.registry) -> PolicyDriver; the
    rest as :func:`drive_checkpoint`."""
    return drive_checkpoint(ckpt_path, table_path, registry.create(variant_name, **params),
                            backend, cache, warm)


def drive_checkpoint(ckpt_path: str | Path, table_path: str | Path | None,
                     variant: SteeringVariant, backend: str = "auto", cache: dict | None = None,
                     warm: bool = True) -> PolicyDriver:
    """Checkpoint + centroid table (verified to belong to it) + a variant -> PolicyDriver.

    ``table_path`` may be None only for variants that do not need the table; ``backend``
    picks the runtime (a BACKENDS name). ``cache`` (a dict the caller keeps, e.g. one per
    worker) shares one loaded model and runtime per (checkpoint, table, backend) among all
    variants; ``warm`` False skips the warm-up decisions (a check that builds no runtime
    sessions).
    """
    from lcs_sumo.policy.models.shipped import ShippedPolicy

    key = (str(ckpt_path), None if table_path is None else str(table_path), backend)
    policy = None if cache is None else cache.get(key)
    if policy is None:
        policy = ShippedPolicy.load(str(ckpt_path), backend=backend,
                                    table=None if table_path is None else str(table_path))
        if table_path is None:  # an explicit None: no table, even when one lies beside it
            policy = ShippedPolicy(policy.model, None, {**policy.describe(), "centroids": None,
                                                        "centroids_sha256": None})
        if cache is not None:
            cache[key] = policy
    driver = PolicyDriver(policy, variant, policy.centroid_table(), info=policy.describe())
    if warm:
        driver.warmup()
    return driver


def build_driver(policy_name: str, checkpoint: str | None, table: str | None, backend: str,
                 steering: Any, steering_registry: Any, registry: Any,
                 cache: dict | None = None, check_only: bool = False) -> Any:
    """The episode's driver: a PolicyDriver (learned policy + steering variant, warmed up)
    or the privileged driver itself; ``steering_registry`` and ``registry`` (the policy
    registry) are the caller's. ``cache``: see :func:`load_policy`; ``check_only``
    loads and checks the shipped model's checkpoint, table and variant on the eager module
    (no runtime built, no warm-up), for a parent process that only validates."""
    from lcs_sumo.policy.base import Policy
    from lcs_sumo.policy.registry import check_compatible
    from lcs_sumo.policy.models.shipped import ShippedPolicy

    cls = registry.get(policy_name)
    check_compatible(policy_name, cls, steering_registry.get(steering.name))
    if not issubclass(cls, Policy):
        return cls()
    if issubclass(cls, ShippedPolicy):  # checkpoint, table and runtime shared per worker
        if not checkpoint:
            raise PolicyError("expected a checkpoint for the default policy "
                              "(--policy default:PATH or --ckpt PATH), got none")
        driver = load_policy(checkpoint, table or None, steering.name, steering_registry,
                             backend="eager" if check_only else backend, cache=cache,
                             warm=not check_only, **steering.params_dict)
        driver.info = {"policy": policy_name, **driver.info}
        return driver
    if table:
        raise PolicyError(f"policy '{policy_name}' brings its own centroid table, got "
                          f"--table '{table}'")
    policy = cls.load(checkpoint, backend=backend)
    variant = steering_registry.create(steering.name, **steering.params_dict)
    info = {"policy": policy_name, **policy.describe()}
    driver = PolicyDriver(policy, variant, policy.centroid_table(), info=info)
    driver.warmup()
    return driver
