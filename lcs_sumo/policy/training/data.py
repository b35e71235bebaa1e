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

from lcs_sumo.core.commands import NAV_DISTANCE_V1
from lcs_sumo.core.errors import InputFileError
from lcs_sumo.core.hashing import sha256_file

BEV_SHAPE = (8, 96, 96)  # the "v1" raster of data sets without bev_channels
_KEYS = ("bev", "speed", "command", "path", "speed_wps", "route_id", "town")
#: optional per-sample arrays: distance to the command's decision point [m] (navigation
#: input; NAV_FAR_M where a data set has none) and the sample's origin (expert or dagger)
_OPTIONAL = ("distance", "source")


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
    channels = manifest.get("bev_channels")
    if not (isinstance(shape, list) and len(shape) == 3 and all(isinstance(v, int) and v > 0
                                                                for v in shape)):
        raise InputFileError(f"{path}: expected bev_shape [C, H, W], got {shape!r}")
    if channels is not None and len(channels) != shape[0]:
        raise InputFileError(f"{path}: expected {shape[0]} bev_channels for bev_shape {shape}, "
                             f"got {len(channels)}")
    if not manifest["shards"]:
        raise InputFileError(f"{path}: expected at least one shard, got none")
    return manifest


def manifest_sha256(data_dir: str | Path) -> str:
    """Hash of manifest.json, which lists every shard's sha256: identifies the data."""
    read_manifest(data_dir)
    return sha256_file(Path(data_dir) / "manifest.json")


@dataclass
class ExpertData:
    """All samples of a dataset; ``bev_store`` is [N, C*96*96/8] bits (``packed``) or
    [N, C, 96, 96], C the data set's BEV channels (10 for the default ``nav`` raster, 8 for
    ``v1``)."""

    bev_store: np.ndarray
    packed: bool
    speed: np.ndarray  # (N,) float32 [m/s]
    command: np.ndarray  # (N,) int64
    path: np.ndarray  # (N, 20, 2) float32 [m]
    speed_wps: np.ndarray  # (N, 10, 2) float32 [m]
    route_id: np.ndarray  # (N,) str
    town: np.ndarray  # (N,) str
    sha256: str
    distance: np.ndarray | None = None  # (N,) float32 [m]
    bev_shape: tuple[int, int, int] = BEV_SHAPE
    bev_channels: tuple[str, ...] = ()  # names in order ('' tuple: the v1 raster)
    source: np.ndarray | None = None  # (N,) str: "expert" or "dagger"
    #: the navigation input the distances were recorded with (lcs_sumo.core.commands)
    navigation: str = NAV_DISTANCE_V1

    def __len__(self) -> int:
        return int(self.speed.shape[0])

    def bev(self, idx: np.ndarray) -> np.ndarray:
        """uint8 [len(idx), C, H, W] (0/255) for sample indices ``idx``."""
        idx = np.asarray(idx)
        if not self.packed:
            return self.bev_store[idx]
        bits = np.unpackbits(self.bev_store[idx], axis=1)
        return (bits * np.uint8(255)).reshape(len(idx), *self.bev_shape)

    def batch(self, idx: np.ndarray) -> dict[str, torch.Tensor]:
        """Tensors for one batch (command is the recorded one; dropout is the trainer's)."""
        idx = np.asarray(idx)
        return {
            "bev": torch.from_numpy(self.bev(idx)),
            "speed": torch.from_numpy(self.speed[idx]),
            "command": torch.from_numpy(self.command[idx]),
            "path": torch.from_numpy(self.path[idx]),
            "speed_wps": torch.from_numpy(self.speed_wps[idx]),
            "distance": torch.from_numpy(self.distances[idx]),
        }

    @property
    def distances(self) -> np.ndarray:
        """(N,) float32 [m]; NAV_FAR_M for a data set recorded without distances."""
        if self.distance is None:
            from lcs_sumo.core.commands import NAV_FAR_M

            self.distance = np.full(len(self), NAV_FAR_M, dtype=np.float32)
        return self.distance


def _load_shard(path: Path, expected_n: int | None,
                bev_shape: tuple[int, ...] = BEV_SHAPE) -> dict[str, np.ndarray]:
    try:
        with np.load(path, allow_pickle=False) as npz:
            missing = [k for k in _KEYS if k not in npz.files]
            if missing:
                raise InputFileError(f"{path}: expected arrays {list(_KEYS)}, missing {missing}")
            arrays = {k: npz[k] for k in _KEYS + _OPTIONAL if k in npz.files}
    except (OSError, ValueError, zipfile.BadZipFile, EOFError) as exc:
        raise InputFileError(f"{path}: cannot read shard ({exc})") from None
    n = arrays["bev"].shape[0]
    want = {"bev": (n, *bev_shape), "speed": (n,), "command": (n,), "path": (n, 20, 2),
            "speed_wps": (n, 10, 2), "route_id": (n,), "town": (n,), "distance": (n,),
            "source": (n,)}
    for key, shape in want.items():
        if key in arrays and arrays[key].shape != shape:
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
    bev_shape = tuple(int(v) for v in manifest.get("bev_shape", BEV_SHAPE))
    parts: dict[str, list[np.ndarray]] = {k: [] for k in _KEYS + _OPTIONAL}
    all_binary = pack
    for entry in manifest["shards"]:
        shard = data_dir / str(entry.get("file", ""))
        if not shard.is_file():
            raise InputFileError(f"expected shard {shard} listed in the manifest, not found")
        if verify and entry.get("sha256") and sha256_file(shard) != entry["sha256"]:
            raise InputFileError(f"{shard}: sha256 does not match the manifest (corrupt shard)")
        arrays = _load_shard(shard, entry.get("n"), bev_shape)
        bev = arrays["bev"]
        if all_binary and not np.all((bev == 0) | (bev == 255)):
            all_binary = False
        parts["bev"].append(np.packbits(bev.reshape(len(bev), -1) > 127, axis=1)
                            if all_binary else bev)
        for k in _KEYS[1:]:
            parts[k].append(arrays[k])
        n = len(arrays["speed"])
        from lcs_sumo.core.commands import NAV_FAR_M

        parts["distance"].append(arrays.get("distance", np.full(n, NAV_FAR_M, np.float32)))
        parts["source"].append(arrays.get("source", np.full(n, "expert")).astype(str))
    if not all_binary and pack:  # some shard was not 0/255: unpack the ones packed so far
        parts["bev"] = [b if b.ndim == 4 else
                        (np.unpackbits(b, axis=1) * np.uint8(255)).reshape(len(b), *bev_shape)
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
        distance=np.concatenate(parts["distance"]).astype(np.float32),
        bev_shape=bev_shape,  # type: ignore[arg-type]
        bev_channels=tuple(manifest.get("bev_channels") or ()),
        source=np.concatenate(parts["source"]).astype(str),
        navigation=manifest_navigation(manifest),
    )


def manifest_navigation(manifest: dict) -> str:
    """The navigation input a data set's distances were recorded with; a manifest without
    the key is from before roundabout exits were counted down to ("v1")."""
    return str(manifest.get("navigation", NAV_DISTANCE_V1))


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


def combined_sha256(part_sha256s: list[str]) -> str:
    """The identity of data sets trained on together, in order: one set keeps its manifest
    hash; several hash their manifest hashes (what :func:`concat_data` records)."""
    if len(part_sha256s) == 1:
        return part_sha256s[0]
    return hashlib.sha256("".join(part_sha256s).encode()).hexdigest()


def concat_data(parts: list[ExpertData]) -> ExpertData:
    """One data set from several (the expert's and DAgger rounds'): same raster required;
    its sha256 hashes the parts' manifest hashes in order."""
    if not parts:
        raise InputFileError("expected at least one data set, got none")
    if len(parts) == 1:
        return parts[0]
    first = parts[0]
    for p in parts[1:]:
        if p.bev_shape != first.bev_shape or p.bev_channels != first.bev_channels:
            raise InputFileError(f"expected data sets of one raster, got {list(first.bev_channels)}"
                                 f" {first.bev_shape} and {list(p.bev_channels)} {p.bev_shape}")
        if p.navigation != first.navigation:
            raise InputFileError(f"expected data sets of one navigation input, got "
                                 f"'{first.navigation}' and '{p.navigation}'")
    packed = all(p.packed for p in parts)

    def store(p: ExpertData) -> np.ndarray:
        if packed or not p.packed:
            return p.bev_store
        return p.bev(np.arange(len(p)))

    return ExpertData(
        bev_store=np.concatenate([store(p) for p in parts]), packed=packed,
        speed=np.concatenate([p.speed for p in parts]),
        command=np.concatenate([p.command for p in parts]),
        path=np.concatenate([p.path for p in parts]),
        speed_wps=np.concatenate([p.speed_wps for p in parts]),
        route_id=np.concatenate([p.route_id for p in parts]),
        town=np.concatenate([p.town for p in parts]),
        sha256=combined_sha256([p.sha256 for p in parts]),
        distance=np.concatenate([p.distances for p in parts]),
        bev_shape=first.bev_shape, bev_channels=first.bev_channels,
        source=np.concatenate([p.source if p.source is not None
                               else np.full(len(p), "expert") for p in parts]).astype(str),
        navigation=first.navigation,
    )
