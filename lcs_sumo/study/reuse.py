"""Records of ordinary runs taken into the study, so a task the main job ran is not run twice.

``python -m lcs_sumo.run --routes town_all`` runs Table I's rows (none, cfg_action and
cfg_latent at w = 3, lcs at gamma = 0.1, the expert) with the study's decision interval, so
its records are study records when they were made by the same task on the same files:

- the same task id and the same task description, apart from where the checkpoint lies
  (another checkout) and whether failure media were captured (frames are drawn after the
  step and never feed the policy, so media do not change a result);
- the same sha256 for the task's checkpoint and centroid table, as the source run's
  ``run.json`` recorded them;
- not crashed (a crash is rerun, not imported).

Such records (and their traces) are copied into the study's run folder; nothing else is
copied and the source is not changed. A source record of a task the study already has is
compared with it instead: the two must agree on every result column (not the timings), and
a disagreement is reported, since the same seeds must give the same results.
"""

from __future__ import annotations

import io
import json
import shutil
from collections import Counter
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from lcs_sumo.core.errors import LcsError

#: Episode options that only decide what media are captured; they leave results unchanged.
MEDIA_EPISODE_KEYS = ("capture_frames", "frame_every", "frame_window_s")
_PATH_KEYS = ("ckpt", "table")


def comparable_task(description: dict[str, Any]) -> dict[str, Any]:
    """A task description without file locations and media options."""
    d = {k: v for k, v in description.items() if k not in _PATH_KEYS}
    d["episode"] = {k: v for k, v in (d.get("episode") or {}).items()
                    if k not in MEDIA_EPISODE_KEYS}
    return d


def _source_meta(src: Path) -> dict[str, Any]:
    meta_path = src / "run.json"
    try:
        meta = json.loads(meta_path.read_text())
    except FileNotFoundError:
        raise LcsError(f"expected a run folder with run.json in --reuse-runs, got {src}") from None
    except (OSError, ValueError) as exc:
        raise LcsError(f"{meta_path}: cannot read it ({exc})") from None
    if not isinstance(meta, dict):
        raise LcsError(f"{meta_path}: expected a JSON object")
    return meta


def _source_hashes(meta: dict[str, Any]) -> dict[tuple[str, int], tuple[str | None, str | None]]:
    """(policy name, seed) -> (checkpoint sha256, table sha256) as the source run recorded."""
    weights = meta.get("weights") or {}
    out = {}
    for c in meta.get("checkpoints") or []:
        out[(str(c.get("name")), int(c.get("seed", 0)))] = (
            weights.get(c.get("ckpt")) if c.get("ckpt") else "",
            weights.get(c.get("table")) if c.get("table") else "")
    return out


def _normalised(rows: list[dict[str, Any]]) -> pd.DataFrame:
    """Rows as the ledger holds them (through CSV), indexed by task id."""
    frame = pd.DataFrame(rows)
    return pd.read_csv(io.StringIO(frame.to_csv(index=False)), low_memory=False
                       ).set_index("task_id")


def disagreeing(source_rows: list[dict[str, Any]], known: pd.DataFrame,
                ignore: tuple[str, ...]) -> list[str]:
    """Task ids whose source row differs from ``known`` (ledger rows) in a result column.
    A cell the known row leaves empty is not compared: the ledger keeps rows written before
    a column existed (e.g. the conflict counts) beside newer ones, so its frame has the
    column and that row no value; a changed episode shows in the columns both have."""
    if not source_rows or known.empty:
        return []
    a = _normalised(source_rows)
    b = known.astype({"task_id": str}).set_index("task_id")
    b = b[~b.index.duplicated(keep="last")]
    ids = a.index.intersection(b.index)
    cols = [c for c in a.columns.intersection(b.columns) if c not in ignore]
    bad = []
    for tid in ids:
        for c in cols:
            x, y = a.at[tid, c], b.at[tid, c]
            if pd.isna(y):  # both empty, or a column the known row was written before
                continue
            try:
                same = bool(np.isclose(float(x), float(y), rtol=1e-9, atol=1e-9))
            except (TypeError, ValueError):
                same = str(x) == str(y)
            if not same:
                bad.append(str(tid))
                break
    return bad


def reuse_records(sources: list[Path], tasks: list[Any], store: Any, have: set[str],
                  ledger: pd.DataFrame, weights: dict[str, str]) -> dict[str, Any]:
    """Copy the records of ``sources`` (run folders) that are study records into ``store``
    (the study's RecordStore); ``have``: the task ids the study has already, ``ledger``: its
    rows, ``weights``: repo-relative path -> sha256 of the study's files. Returns what was
    imported and, per reason, what was not."""
    from lcs_sumo.evaluate.runner import TIMING_COLUMNS
    from lcs_sumo.evaluate.store import RecordStore, atomic_write
    from lcs_sumo.paths import repo_relative_paths

    by_id = {t.task_id: t for t in tasks}
    counts: Counter[str] = Counter()
    imported: set[str] = set()
    overlap: list[dict[str, Any]] = []
    for src in sources:
        src = Path(src)
        hashes = _source_hashes(_source_meta(src))
        source = RecordStore(src)
        for rec in source.load_records():
            tid = rec["task_id"]
            task = by_id.get(tid)
            if task is None:
                counts["not a study task"] += 1
                continue
            if comparable_task(rec["task"]) != comparable_task(task.describe()):
                counts["other task settings"] += 1
                continue
            ours = tuple(weights.get(str(repo_relative_paths(f))) if f else ""
                         for f in (task.policy.ckpt, task.policy.table))
            if hashes.get((task.policy.name, task.seed)) != ours:
                counts["other checkpoints"] += 1
                continue
            if tid in have or tid in imported:
                overlap.append(rec["row"])
                counts["already in the study"] += 1
                continue
            if str(rec["status"]).startswith("Crashed"):
                counts["crashed"] += 1
                continue
            trace = source.trace_path(tid)
            if trace.is_file():
                with trace.open("rb") as fin:
                    atomic_write(store.trace_path(tid), lambda f, fin=fin: shutil.copyfileobj(fin, f))
            store.write_record(tid, rec)
            imported.add(tid)
    in_ledger = set(ledger["task_id"].astype(str))
    only_recorded = [r["row"] for r in store.load_records(sorted((have | imported) - in_ledger))]
    known = ledger
    if only_recorded:
        known = pd.concat([ledger, _normalised(only_recorded).reset_index()], ignore_index=True)
    differ = disagreeing(overlap, known, TIMING_COLUMNS)
    return {"imported": sorted(imported), "skipped": dict(sorted(counts.items())),
            "compared": len(overlap), "differ": differ}
