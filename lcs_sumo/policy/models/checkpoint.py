"""Policy checkpoints: plain tensors + JSON-able metadata, read with weights_only=True only.

Layout of the saved dict::

    {"format": "lcs_sumo.policy", "format_version": 1,
     "config": the model config's to_dict() (``arch`` names the architecture; the
     navigation model's config also holds the observation's BEV channel names),
     "state_dict": {name: tensor},
     "data_sha256": sha256 of the dataset manifest, "summary": training summary (JSON-able)}
"""

from __future__ import annotations

import json
import os
import warnings
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import torch

from lcs_sumo.core.errors import CheckpointError
from lcs_sumo.core.hashing import sha256_file
from lcs_sumo.policy.models.model import DrivingPolicy, PolicyConfig
from lcs_sumo.policy.models.nav_model import ARCH as NAV_ARCH, NavPolicy, NavPolicyConfig

FORMAT = "lcs_sumo.policy"
FORMAT_VERSION = 1


def checkpoint_hash(path: str | Path) -> str:
    """sha256 of the checkpoint file (ties centroid tables and results to it)."""
    path = Path(path)
    if not path.is_file():
        raise CheckpointError(f"expected a checkpoint file, got missing path {path}")
    return sha256_file(path)


def atomic_torch_save(obj: Any, path: str | Path) -> None:
    """torch.save to a temporary file, then rename (no half-written checkpoints)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.tmp{os.getpid()}")
    torch.save(obj, tmp)
    os.replace(tmp, path)


def safe_torch_load(path: str | Path, what: str = "checkpoint") -> dict:
    """torch.load(weights_only=True); any failure -> CheckpointError (one line)."""
    path = Path(path)
    if not path.is_file():
        raise CheckpointError(f"expected a {what} file, got missing path {path}")
    try:
        with warnings.catch_warnings():  # torch warns on foreign pickles before refusing them
            warnings.simplefilter("ignore")
            obj = torch.load(path, map_location="cpu", weights_only=True)
    except Exception as exc:  # noqa: BLE001 - garbage bytes raise any builtin error
        # (weights_only never runs code from the file, so catching everything is safe)
        msg = str(exc).strip().splitlines()[0] if str(exc).strip() else type(exc).__name__
        if "Weights only load failed" in msg:
            msg = "holds objects that torch.load(weights_only=True) refuses"
        raise CheckpointError(f"{path}: not a readable {what} ({msg[:160]})") from None
    if not isinstance(obj, dict):
        raise CheckpointError(f"{path}: expected a {what} dict, got {type(obj).__name__}")
    return obj


def build_model(config: dict) -> Any:
    """The architecture a checkpoint's config names: ``arch`` "nav_transformer"
    (:class:`NavPolicy`), or the FiLM model (:class:`DrivingPolicy`) of configs without one."""
    if config.get("arch") == NAV_ARCH:
        return NavPolicy(NavPolicyConfig.from_dict(config))
    return DrivingPolicy(PolicyConfig.from_dict(config))


@dataclass
class LoadedCheckpoint:
    model: Any  # DrivingPolicy or NavPolicy
    config: Any
    data_sha256: str
    summary: dict = field(default_factory=dict)
    sha256: str = ""
    path: str = ""


def to_plain(obj: Any) -> Any:
    """JSON round trip (numpy scalars/arrays -> Python types) so weights_only loading accepts it."""
    def default(o: Any) -> Any:
        if hasattr(o, "tolist"):
            return o.tolist()
        raise TypeError(f"expected JSON-able metadata, got {type(o).__name__}")
    return json.loads(json.dumps(obj, default=default))


def save_checkpoint(path: str | Path, model: Any, data_sha256: str,
                    summary: dict, extra: dict | None = None) -> str:
    """Write the checkpoint atomically; returns its sha256."""
    state = {k: v.detach().cpu().clone() for k, v in model.state_dict().items()}
    atomic_torch_save({
        "format": FORMAT, "format_version": FORMAT_VERSION, "config": model.config.to_dict(),
        "state_dict": state, "data_sha256": str(data_sha256), "summary": to_plain(summary),
        **(extra or {}),
    }, path)
    return checkpoint_hash(path)


def load_checkpoint(path: str | Path) -> LoadedCheckpoint:
    """Rebuild the model in eval mode; a missing/corrupt/foreign file -> CheckpointError."""
    obj = safe_torch_load(path, "checkpoint")
    if obj.get("format") != FORMAT:
        raise CheckpointError(f"{path}: expected a '{FORMAT}' checkpoint, got format "
                              f"{obj.get('format')!r}")
    if obj.get("format_version") != FORMAT_VERSION:
        raise CheckpointError(f"{path}: expected format_version {FORMAT_VERSION}, got "
                              f"{obj.get('format_version')!r}")
    try:
        model = build_model(dict(obj["config"]))
        config = model.config
        model.load_state_dict(obj["state_dict"])
    except (KeyError, TypeError, ValueError, RuntimeError) as exc:
        # load_state_dict puts the missing/unexpected keys on later lines: keep them, one line
        msg = " ".join(str(exc).split()) or type(exc).__name__
        raise CheckpointError(f"{path}: checkpoint does not fit the model ({msg[:240]})") from None
    model.eval()
    return LoadedCheckpoint(model=model, config=config, data_sha256=str(obj.get("data_sha256", "")),
                            summary=dict(obj.get("summary") or {}), sha256=checkpoint_hash(path),
                            path=str(path))
