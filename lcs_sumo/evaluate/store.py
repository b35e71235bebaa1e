"""Per-task records on disk: the run folder is the source of truth for results and resume.

Layout of a run folder ``OUT``::

    records/<task_id>.json   one record per finished task (written last, atomically)
    traces/<task_id>.npz     the per-step trace (written before its record)
    logs/<task_id>.log       traceback of a crashed task
    videos/<task_id>.webm (.mp4/.gif where VP8 is missing), plots/trajectories/<task_id>.png  failed routes

Every file is written to a temporary name in the same folder and moved into place with
``os.replace``, so a crash or kill leaves either the old file, the new file or a stray
``.tmp`` that is ignored; a record that does not parse counts as missing and is rerun.
"""

from __future__ import annotations

import json
import math
import os
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import IO, Any

import numpy as np

RECORD_VERSION = 1
_REQUIRED = ("version", "task_id", "status", "task", "row")


def _json_default(obj: Any) -> Any:
    if isinstance(obj, np.generic):
        return obj.item()
    if isinstance(obj, np.ndarray):
        return obj.tolist()
    if isinstance(obj, Path):
        return str(obj)
    raise TypeError(f"expected JSON-able data, got {type(obj).__name__}")


def _clean(obj: Any) -> Any:
    """NaN/inf -> None so records are strict JSON."""
    if isinstance(obj, float) and not math.isfinite(obj):
        return None
    if isinstance(obj, dict):
        return {k: _clean(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_clean(v) for v in obj]
    return obj


def atomic_write(path: Path, write: Callable[[IO[bytes]], None]) -> Path:
    """Write through ``write(fileobj)`` to a temporary file, fsync, then rename over ``path``."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    try:
        with open(tmp, "wb") as f:
            write(f)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    finally:
        if tmp.exists():
            tmp.unlink()
    return path


def atomic_write_text(path: Path, text: str) -> Path:
    return atomic_write(path, lambda f: f.write(text.encode("utf-8")))


def atomic_write_json(path: Path, data: Any) -> Path:
    text = json.dumps(_clean(data), indent=1, sort_keys=True, default=_json_default)
    return atomic_write_text(path, text + "\n")


class RecordStore:
    """Reads and writes the records, traces and logs of one run folder."""

    def __init__(self, root: str | os.PathLike):
        self.root = Path(root)

    # -- paths -------------------------------------------------------------------------
    @property
    def records_dir(self) -> Path:
        return self.root / "records"

    def record_path(self, task_id: str) -> Path:
        return self.records_dir / f"{task_id}.json"

    def trace_path(self, task_id: str) -> Path:
        return self.root / "traces" / f"{task_id}.npz"

    def log_path(self, task_id: str) -> Path:
        return self.root / "logs" / f"{task_id}.log"

    def video_path(self, task_id: str) -> Path:
        return self.root / "videos" / f"{task_id}.mp4"

    def trajectory_path(self, task_id: str) -> Path:
        return self.root / "plots" / "trajectories" / f"{task_id}.png"

    # -- records -----------------------------------------------------------------------
    def write_record(self, task_id: str, record: Mapping[str, Any]) -> Path:
        """Write one task's record atomically; fills in version and task_id."""
        data = dict(record)
        data["version"], data["task_id"] = RECORD_VERSION, task_id
        missing = [k for k in _REQUIRED if k not in data]
        if missing:
            raise ValueError(f"expected record keys {list(_REQUIRED)}, missing {missing}")
        return atomic_write_json(self.record_path(task_id), data)

    def read_record(self, task_id: str) -> dict[str, Any] | None:
        """The record, or None when missing, partial, corrupt or of another version."""
        try:
            data = json.loads(self.record_path(task_id).read_text(encoding="utf-8"))
        except (OSError, ValueError, UnicodeDecodeError):
            return None
        if not isinstance(data, dict) or any(k not in data for k in _REQUIRED):
            return None
        if data["version"] != RECORD_VERSION or data["task_id"] != task_id:
            return None
        if not isinstance(data["row"], dict) or not isinstance(data["status"], str):
            return None
        return data

    def record_ids(self) -> list[str]:
        """Ids with a record file (valid or not), sorted."""
        if not self.records_dir.is_dir():
            return []
        return sorted(p.stem for p in self.records_dir.glob("*.json"))

    def valid_ids(self) -> set[str]:
        return {t for t in self.record_ids() if self.read_record(t) is not None}

    def load_records(self, task_ids: list[str] | None = None) -> list[dict[str, Any]]:
        """Valid records, sorted by task id (optionally only those ids)."""
        ids = self.record_ids() if task_ids is None else sorted(task_ids)
        return [r for r in (self.read_record(t) for t in ids) if r is not None]

    # -- traces and logs ---------------------------------------------------------------
    def write_trace(self, task_id: str, trace: Mapping[str, np.ndarray]) -> Path:
        arrays = {k: np.asarray(v) for k, v in trace.items()}
        return atomic_write(self.trace_path(task_id), lambda f: np.savez_compressed(f, **arrays))

    def read_trace(self, task_id: str) -> dict[str, np.ndarray] | None:
        try:
            with np.load(self.trace_path(task_id), allow_pickle=False) as z:
                return {k: z[k] for k in z.files}
        except (OSError, ValueError, EOFError):
            return None

    def write_log(self, task_id: str, text: str) -> Path:
        return atomic_write_text(self.log_path(task_id), text)
