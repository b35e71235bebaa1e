"""Expert dataset in memory (format: docs/ARCHITECTURE.md "Dataset") and the route split.

BEV rasters are 0/255 masks, so they are kept bit-packed in memory (8x smaller: a
100k-sample set takes ~0.9 GB instead of 7.4 GB) and unpacked per batch; a shard with other
values is kept as plain uint8.
"""

from __future__ import annotations

import hashlib
import json
import zipfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch

from lcs_sumo.core.errors import InputFileError

BEV_SHAPE = (8, 96, 96)
_KEYS = ("bev", "speed", "command", "path", "speed_wps", "route_id", "town")


def sha256_file(path: str | Path, chunk: int = 1 << 20) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as fh:
        while block := fh.read(chunk):
            h.update(block)
    return h.hexdigest()


def read_manifest(data_dir: str | Path) -> dict:
    """Parse and sanity-check DIR/manifest.json."""
    path = Path(data_dir) / "manifest.json"
    if not path.is_file():
        raise InputFileError(f"expected a dataset directory with manifest.json, got {data_dir}")
    try:
        manifest = json.loads(path.read_text())
    except (json.JSONDecodeError, UnicodeDecodeError) as exc:
        raise InputFileError(f"{path}: not valid JSON ({exc})") from None
    if not isinstance(manifest, dict) or not isinstance(manifest.get("shards"), list):
        raise InputFileError(f"{path}: expected an object with a 'shards' list")
    shape = manifest.get("bev_shape", list(BEV_SHAPE))
    if list(shape) != list(BEV_SHAPE):
        raise InputFileError(f"{path}: expected bev_shape {list(BEV_SHAPE)}, got {shape}")
    if not manifest["shards"]:
        raise InputFileError(f"{path}: expected at least one shard, got none")
    return manifest


def manifest_sha256(data_dir: str | Path) -> str:
    """Hash of manifest.json, which lists every shard's sha256: identifies the data."""
    read_manifest(data_dir)
    return sha256_file(Path(data_dir) / "manifest.json")


@dataclass
class ExpertData:
    """All samples of a dataset; ``bev_packed`` is [N, 8*96*96/8] bits or [N, 8, 96, 96]."""

    bev_store: np.ndarray
    packed: bool
    speed: np.ndarray  # (N,) float32 [m/s]
    command: np.ndarray  # (N,) int64
    path: np.ndarray  # (N, 20, 2) float32 [m]
    speed_wps: np.ndarray  # (N, 10, 2) float32 [m]
    route_id: np.ndarray  # (N,) str
    town: np.ndarray  # (N,) str
    sha256: str

    def __len__(self) -> int:
        return int(self.speed.shape[0])

    def bev(self, idx: np.ndarray) -> np.ndarray:
        """uint8 [len(idx), 8, 96, 96] (0/255) for sample indices ``idx``."""
        idx = np.asarray(idx)
        if not self.packed:
            return self.bev_store[idx]
        bits = np.unpackbits(self.bev_store[idx], axis=1)
        return (bits * np.uint8(255)).reshape(len(idx), *BEV_SHAPE)

    def batch(self, idx: np.ndarray) -> dict[str, torch.Tensor]:
        """Tensors for one batch (command is the recorded one; dropout is the trainer's)."""
        idx = np.asarray(idx)
        return {
            "bev": torch.from_numpy(self.bev(idx)),
            "speed": torch.from_numpy(self.speed[idx]),
            "command": torch.from_numpy(self.command[idx]),
            "path": torch.from_numpy(self.path[idx]),
            "speed_wps": torch.from_numpy(self.speed_wps[idx]),
        }


def _load_shard(path: Path, expected_n: int | None) -> dict[str, np.ndarray]:
    try:
        with np.load(path, allow_pickle=False) as npz:
            missing = [k for k in _KEYS if k not in npz.files]
            if missing:
                raise InputFileError(f"{path}: expected arrays {list(_KEYS)}, missing {missing}")
            arrays = {k: npz[k] for k in _KEYS}
    except (OSError, ValueError, zipfile.BadZipFile, EOFError) as exc:
        raise InputFileError(f"{path}: cannot read shard ({exc})") from None
    n = arrays["bev"].shape[0]
    want = {"bev": (n, *BEV_SHAPE), "speed": (n,), "command": (n,), "path": (n, 20, 2),
            "speed_wps": (n, 10, 2), "route_id": (n,), "town": (n,)}
    for key, shape in want.items():
        if arrays[key].shape != shape:
            raise InputFileError(f"{path}: expected {key} shape {shape}, got {arrays[key].shape}")
    if arrays["bev"].dtype != np.uint8:
        raise InputFileError(f"{path}: expected bev dtype uint8, got {arrays['bev'].dtype}")
    if expected_n is not None and n != expected_n:
        raise InputFileError(f"{path}: manifest says n={expected_n}, shard has {n}")
    return arrays


def load_expert_data(data_dir: str | Path, verify: bool = True, pack: bool = True) -> ExpertData:
    """Load every shard listed in the manifest into memory (verify = check shard sha256)."""
    data_dir = Path(data_dir)
    manifest = read_manifest(data_dir)
    parts: dict[str, list[np.ndarray]] = {k: [] for k in _KEYS}
    all_binary = pack
    for entry in manifest["shards"]:
        shard = data_dir / str(entry.get("file", ""))
        if not shard.is_file():
            raise InputFileError(f"expected shard {shard} listed in the manifest, not found")
        if verify and entry.get("sha256") and sha256_file(shard) != entry["sha256"]:
            raise InputFileError(f"{shard}: sha256 does not match the manifest (corrupt shard)")
        arrays = _load_shard(shard, entry.get("n"))
        bev = arrays["bev"]
        if all_binary and not np.all((bev == 0) | (bev == 255)):
            all_binary = False
        parts["bev"].append(np.packbits(bev.reshape(len(bev), -1) > 127, axis=1)
                            if all_binary else bev)
        for k in _KEYS[1:]:
            parts[k].append(arrays[k])
    if not all_binary and pack:  # some shard was not 0/255: unpack the ones packed so far
        parts["bev"] = [b if b.ndim == 4 else
                        (np.unpackbits(b, axis=1) * np.uint8(255)).reshape(len(b), *BEV_SHAPE)
                        for b in parts["bev"]]
    return ExpertData(
        bev_store=np.concatenate(parts["bev"]),
        packed=all_binary,
        speed=np.concatenate(parts["speed"]).astype(np.float32),
        command=np.concatenate(parts["command"]).astype(np.int64),
        path=np.concatenate(parts["path"]).astype(np.float32),
        speed_wps=np.concatenate(parts["speed_wps"]).astype(np.float32),
        route_id=np.concatenate(parts["route_id"]).astype(str),
        town=np.concatenate(parts["town"]).astype(str),
        sha256=sha256_file(data_dir / "manifest.json"),
    )


def split_routes(route_ids: np.ndarray, val_frac: float, seed: int) -> list[str]:
    """Validation routes: a seeded shuffle of the sorted unique route ids, ``val_frac`` of them.

    At least one route is held out when there are two or more and val_frac > 0.
    """
    if not 0.0 <= val_frac < 1.0:
        raise ValueError(f"expected 0 <= val_frac < 1, got {val_frac}")
    routes = sorted(set(np.asarray(route_ids).astype(str).tolist()))
    n_val = int(round(val_frac * len(routes)))
    if val_frac > 0 and len(routes) >= 2:
        n_val = min(max(n_val, 1), len(routes) - 1)
    order = np.random.default_rng(seed).permutation(len(routes))
    return sorted(routes[i] for i in order[:n_val])


def split_indices(data: ExpertData, val_routes: list[str]) -> tuple[np.ndarray, np.ndarray]:
    """(train indices, val indices) for a list of validation route ids."""
    is_val = np.isin(data.route_id, np.asarray(val_routes, dtype=str))
    return np.flatnonzero(~is_val), np.flatnonzero(is_val)
