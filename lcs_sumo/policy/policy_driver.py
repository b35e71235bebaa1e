"""PolicyDriver: a trained policy + a steering variant behind the episode loop's Driver.

Each ``act`` converts the observation to tensors, runs ``variant.predict`` under
``torch.inference_mode`` and returns ego-frame Waypoints (float32) [m]. It appends the
decision latency [ms] (observation in to waypoints out, perf_counter) to ``latency_ms`` and
counts encoder passes in ``encoder_calls`` (encoded rows; batch 1, so passes per decision
sum up; a batched two-pass CFG counts 2). ``reset`` clears both and resets the variant.
"""

from __future__ import annotations

import time
from pathlib import Path
from typing import Any

import numpy as np
import torch

from lcs_sumo.core.errors import CheckpointError, LcsError, ObservationError
from lcs_sumo.core.driving import Observation, Waypoints
from lcs_sumo.core.registry import Registry
from lcs_sumo.steering.base import SteeringVariant
from lcs_sumo.steering.checker import EncoderCounter

BEV_SHAPE = (8, 96, 96)
DEFAULT_SEEDS = (0, 1, 2)
#: How the network runs: name -> wrapper factory ``f(model) -> encode/decode module``;
#: "auto" is ONNX Runtime when installed, else TorchScript.
BACKENDS = Registry("model backend", {
    "auto": f"{__name__}:auto_backend",
    "onnxruntime": f"{__name__}:onnxruntime_backend",
    "torchscript": "lcs_sumo.policy.traced:TracedPolicy",
    "eager": f"{__name__}:eager_backend",
})


class PolicyDriver:
    """Implements lcs_sumo.core.driving.Driver for a DrivingPolicy and a SteeringVariant."""

    def __init__(self, model: Any, variant: SteeringVariant, table: Any = None,
                 info: dict | None = None, bev_shape: tuple[int, int, int] = BEV_SHAPE):
        if not isinstance(variant, SteeringVariant):
            raise TypeError(f"expected a SteeringVariant, got {type(variant).__name__}")
        if variant.needs_table and table is None:
            raise CheckpointError(f"steering variant '{variant.name}' needs a centroid table, "
                                  f"got none")
        if table is not None:
            table.check_model(model)
        self.model = model.eval()
        self.variant = variant
        self.table = table
        self.info = dict(info or {})
        self.bev_shape = tuple(bev_shape)
        self._counter = EncoderCounter(self.model)
        self.latency_ms: list[float] = []

    @property
    def encoder_calls(self) -> int:
        """Encoder passes since the last reset (rows encoded)."""
        return self._counter.rows

    def reset(self, route: Any = None) -> None:
        self.latency_ms.clear()
        self._counter.reset_counts()
        self.variant.reset()

    def act(self, obs: Observation) -> Waypoints:
        t0 = time.perf_counter()
        bev = obs.bev
        if not isinstance(bev, np.ndarray) or bev.shape != self.bev_shape or bev.dtype != np.uint8:
            raise ObservationError(f"expected bev uint8 {self.bev_shape}, got "
                                   f"{getattr(bev, 'dtype', type(bev).__name__)} "
                                   f"{getattr(bev, 'shape', '')}")
        with torch.inference_mode():
            path, spd = self.variant.predict(
                self._counter, torch.from_numpy(np.ascontiguousarray(bev))[None],
                torch.tensor([float(obs.speed_mps)], dtype=torch.float32),
                torch.tensor([int(obs.command)], dtype=torch.long), self.table)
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


def onnxruntime_backend(model: torch.nn.Module) -> Any:
    """ONNX Runtime (lcs_sumo.policy.onnx_backend); a one-line LcsError when not installed."""
    from lcs_sumo.policy import onnx_backend

    if not onnx_backend.available():
        raise LcsError("expected onnxruntime and onnx for --backend onnxruntime, got them "
                       "missing (pip install -e .)")
    return onnx_backend.OrtPolicy(model)


def auto_backend(model: torch.nn.Module) -> Any:
    """ONNX Runtime when installed, else TorchScript."""
    from lcs_sumo.policy import onnx_backend

    name = "onnxruntime" if onnx_backend.available() else "torchscript"
    return BACKENDS.get(name)(model)


def eager_backend(model: torch.nn.Module) -> torch.nn.Module:
    """The module itself, in eval mode."""
    return model.eval()


def wrap_model(model: torch.nn.Module, backend: str = "auto") -> Any:
    """The module behind ``backend`` (a BACKENDS name); all keep DrivingPolicy's
    encode/decode."""
    return BACKENDS.get(backend)(model)


def backend_name(model: Any) -> str:
    """Which runtime a wrapped model uses ("onnxruntime", "torchscript" or "eager")."""
    from lcs_sumo.policy.traced import TracedPolicy

    return getattr(model, "backend", "torchscript" if isinstance(model, TracedPolicy) else "eager")


def load_policy(ckpt_path: str | Path, table_path: str | Path | None, variant_name: str,
                registry: Any = None, backend: str = "auto", **params: Any) -> PolicyDriver:
    """Checkpoint + centroid table (verified to belong to it) + variant -> PolicyDriver.

    ``table_path`` may be None only for variants that do not need the table; ``backend``
    picks the runtime (a BACKENDS name).
    """
    from lcs_sumo.policy.shipped import ShippedPolicy
    from lcs_sumo.steering.registry import SteeringRegistry

    registry = registry or SteeringRegistry()
    variant = registry.create(variant_name, **params)
    policy = ShippedPolicy.load(str(ckpt_path), backend=backend,
                                table=None if table_path is None else str(table_path))
    if table_path is None:  # an explicit None: no table, even when one lies beside it
        policy = ShippedPolicy(policy.model, None, {**policy.describe(), "centroids": None,
                                                    "centroids_sha256": None})
    driver = PolicyDriver(policy.model, variant, policy.centroid_table(), info=policy.describe())
    driver.warmup()
    return driver


def default_checkpoints(existing_only: bool = False) -> list[tuple[int, Path, Path]]:
    """(seed, model.pt, centroids.pt) under models/default/seed{0,1,2}/."""
    from lcs_sumo.paths import models_dir

    rows = []
    for seed in DEFAULT_SEEDS:
        d = models_dir() / "default" / f"seed{seed}"
        ck, tb = d / "model.pt", d / "centroids.pt"
        if not existing_only or (ck.is_file() and tb.is_file()):
            rows.append((seed, ck, tb))
    return rows
