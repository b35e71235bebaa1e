"""The harness's own trained models: a checkpoint, its centroid table and the runtime that
executes it, behind the :class:`~lcs_sumo.policy.base.Policy` interface.

Two families ship, each as three training seeds under ``models/<family>/seed{0,1,2}``:
``default`` (``--policy default``, the balanced model) and ``imbalanced`` (``--policy
imbalanced``, the same architecture trained on data in which one manoeuvre dominates each
approach: a policy with a command-following gap, see ``models/imbalanced/MODEL_CARD.md``)."""

from __future__ import annotations

import functools
from pathlib import Path
from typing import Any

import torch

from lcs_sumo.core.commands import NAV_COMMAND, reads_distance
from lcs_sumo.core.driving import ObservationSpec
from lcs_sumo.policy.base import Policy
from lcs_sumo.policy.navigation import Navigation

DEFAULT_SEEDS = (0, 1, 2)


def model_observation(model: Any) -> ObservationSpec:
    """The ObservationSpec one of the harness's models reads (the module or its runtime,
    which keeps the module's ``config``): the navigation model's config records its BEV
    channels and its command + distance input; the FiLM model reads the 8-channel "v1"
    raster with the command only."""
    from lcs_sumo.observe.bev import BEV_CHANNELS, BevSpec
    from lcs_sumo.policy.models.nav_model import NavPolicyConfig

    cfg = model.config
    m_per_px = BevSpec().m_per_px
    if isinstance(cfg, NavPolicyConfig):
        size = int(cfg.image_size)
        return ObservationSpec(tuple(cfg.bev_channels), (size, size), m_per_px,
                               navigation=str(cfg.navigation))
    return ObservationSpec(tuple(BEV_CHANNELS), (96, 96), m_per_px, navigation=NAV_COMMAND)


@functools.lru_cache(maxsize=4)
def _recorded_observation(path: str, mtime_ns: int) -> Any:
    """model_observation of the checkpoint at ``path`` (keyed by its mtime too)."""
    from lcs_sumo.policy.models.checkpoint import load_checkpoint

    return model_observation(load_checkpoint(path).model)


class ModelPolicy(Policy):
    """One of the harness's torch models (the FiLM or the navigation model, eager or in a
    runtime of policy.runtimes.backends.BACKENDS) behind the Policy interface: ``encode`` hands the
    model the command, and the distance where the model's navigation input has one. Every
    caller of the shipped models (the driver, centroids, open-loop metrics, the study)
    goes through it, so the tensor signatures of the modules stay in one place."""

    def __init__(self, model: Any, table: Any = None, info: dict[str, Any] | None = None):
        self._model = model
        self._table = table
        self._info = dict(info or {})
        self._observation = model_observation(model)
        self._reads_distance = reads_distance(self._observation.navigation)

    def reads(self) -> ObservationSpec:
        return self._observation

    def encode(self, bev: torch.Tensor, speed: torch.Tensor, navigation: Navigation
               ) -> torch.Tensor:
        if self._reads_distance and navigation.distance_m is not None:
            distance = navigation.distance_m.float().reshape(-1)
            return self._model.encode(bev, speed, navigation.command, distance)
        return self._model.encode(bev, speed, navigation.command)

    def decode(self, z: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        return self._model.decode(z)

    @property
    def latent_shape(self) -> tuple[int, ...]:
        return tuple(self._model.latent_shape)

    @property
    def model(self) -> Any:
        """The runtime wrapper (ONNX Runtime, TorchScript) or the eager module."""
        return self._model

    def centroid_table(self) -> Any:
        return self._table

    def describe(self) -> dict[str, Any]:
        return dict(self._info)

    def eval(self) -> "ModelPolicy":
        self._model.eval()
        return self

    def fuse(self, variant: Any, table: Any) -> Any:
        from lcs_sumo.policy.runtimes.onnx_backend import fuse

        return fuse(self._model, variant, table)

    def finish(self, path: torch.Tensor, speed: torch.Tensor
               ) -> tuple[torch.Tensor, torch.Tensor]:
        from lcs_sumo.policy.runtimes.deterministic import DeterministicPolicy

        if isinstance(self._model, DeterministicPolicy):
            return self._model.finish(path, speed)
        return path, speed


def as_policy(model: Any) -> Policy:
    """``model`` behind the Policy interface: a Policy as it is, one of the harness's torch
    models (or its runtime) as a :class:`ModelPolicy`. For the tools that take either (the
    centroid pass, open-loop metrics, the latency benchmark, PolicyDriver)."""
    return model if isinstance(model, Policy) else ModelPolicy(model)


class ShippedPolicy(ModelPolicy):
    """A ``weights_only`` checkpoint of the harness's models + the centroid table next to it.

    ``load(checkpoint, backend, table)``: ``table`` defaults to ``centroids.pt`` beside the
    checkpoint when that file exists (latent-centroid variants need it; the others do not).
    """

    name = "default"
    #: the folder under models/ that holds this family's seeds
    family = "default"

    @classmethod
    def load(cls, checkpoint: str | None = None, backend: str = "auto",
             table: str | None = None) -> "ShippedPolicy":
        from lcs_sumo.core.errors import CheckpointError
        from lcs_sumo.policy.models.centroid_table import CentroidTable
        from lcs_sumo.policy.models.checkpoint import checkpoint_hash, load_checkpoint
        from lcs_sumo.policy.runtimes.backends import backend_name, wrap_model
        from lcs_sumo.policy.runtimes.onnx_backend import OrtPolicy

        if not checkpoint:
            raise CheckpointError(f"expected a checkpoint path for the {cls.name} policy "
                                  f"(--policy {cls.name}:PATH), got none")
        ck = load_checkpoint(checkpoint)
        if table is None and Path(checkpoint).with_name("centroids.pt").is_file():
            table = str(Path(checkpoint).with_name("centroids.pt"))
        tab = CentroidTable.load(table, expected_ckpt_hash=ck.sha256) if table else None
        model = wrap_model(ck.model, backend)
        info = {"checkpoint": str(checkpoint), "checkpoint_sha256": ck.sha256,
                "centroids": table, "centroids_sha256": checkpoint_hash(table) if table else None,
                "training_seed": ck.summary.get("train_config", {}).get("seed"),
                "backend": backend_name(model)}
        if isinstance(model, OrtPolicy) and model.fallback_reason:  # a batch size fell back
            info["backend_fallback"] = model.fallback_reason
        return cls(model, tab, info)

    @classmethod
    def observation_spec(cls) -> Any:
        """What the family's first shipped checkpoint reads (a checkpoint records its
        raster), else the harness's default. Asked for every (policy, variant) a run builds:
        the file is read once per version."""
        found = family_checkpoints(cls.family, existing_only=True)
        if not found:
            return super().observation_spec()
        path = found[0][1].resolve()
        return _recorded_observation(str(path), path.stat().st_mtime_ns)



class ImbalancedPolicy(ShippedPolicy):
    """The shipped architecture trained on log-like data (one manoeuvre dominates each
    approach), so that its commands lose against the visual prior: the policy on which
    steering has a command-following gap to close."""

    name = "imbalanced"
    family = "imbalanced"


def family_checkpoints(family: str = "default", existing_only: bool = False
                       ) -> list[tuple[int, Path, Path]]:
    """(seed, model.pt, centroids.pt) under models/<family>/seed{0,1,2}/."""
    from lcs_sumo.paths import models_dir

    rows = []
    for seed in DEFAULT_SEEDS:
        d = models_dir() / family / f"seed{seed}"
        ck, tb = d / "model.pt", d / "centroids.pt"
        if not existing_only or (ck.is_file() and tb.is_file()):
            rows.append((seed, ck, tb))
    return rows


def shipped_families() -> list[str]:
    """The names of the families under models/ with a seed 0 checkpoint, sorted: the learned
    policies a study can drive (``default``, ``imbalanced``)."""
    from lcs_sumo.paths import models_dir

    return sorted(d.name for d in models_dir().iterdir()
                  if family_checkpoints(d.name)[0][1].is_file())


def default_checkpoints(existing_only: bool = False) -> list[tuple[int, Path, Path]]:
    """(seed, model.pt, centroids.pt) of the default family."""
    return family_checkpoints("default", existing_only)
