"""Which checkpoint and which machine made each ledger row.

The ledger outlives the run folders it was filled from (it is committed; runs/ is not), and a
learned policy's per-route figures hold for one checkpoint on one kind of CPU only
(lcs_sumo.evaluate.machine), so each row says both itself.
"""

from __future__ import annotations

from typing import Any

import pandas as pd

#: Ledger columns beside the run's result columns.
PROVENANCE_COLUMNS = ("ckpt_sha256", "machine")


def stamp_rows(rows: pd.DataFrame, tasks: list[Any], store: Any,
               weights: dict[str, str]) -> pd.DataFrame:
    """``rows`` (results of ``store``'s records) with the checkpoint sha256 each task ran
    (``weights``: run.json's path -> sha256; '' for a policy without one, e.g. the expert) and
    the machine kind its record names ('' for a record made before records named it)."""
    from lcs_sumo.paths import repo_relative_paths

    if rows.empty:
        return rows
    by_id = {t.task_id: t for t in tasks}
    out = rows.copy()
    shas, machines = [], []
    for tid in out["task_id"].astype(str):
        ckpt = by_id[tid].policy.ckpt if tid in by_id else ""
        shas.append(weights.get(str(repo_relative_paths(ckpt)), "") if ckpt else "")
        machines.append(str((store.read_record(tid) or {}).get("machine") or ""))
    out["ckpt_sha256"], out["machine"] = shas, machines
    return out
