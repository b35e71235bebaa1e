"""Compare two run folders: which tasks differ, the paired DS / SR change per row, and the
machines and package versions each run was made on.

A learned policy's per-route results move between CPU kinds (lcs_sumo.evaluate.machine), so a
difference means a change of code or weights only when both runs name the same machine kind;
the paired CIs say whether a difference is larger than the route-to-route noise.
"""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from lcs_sumo.core.errors import LcsError

#: Columns that say how a row was made, not what it measured: never a difference.
_NOT_RESULTS = ("wall_time_s", "latency_ms_mean", "latency_ms_p50", "latency_ms_p95")


def load_run(folder: str | Path) -> tuple[pd.DataFrame, dict[str, Any]]:
    """(results.csv, run.json) of a run folder; run.json is {} when absent or unreadable."""
    path = Path(folder)
    if not path.is_dir():
        raise LcsError(f"expected a run folder, got missing '{folder}'")
    try:
        df = pd.read_csv(path / "results.csv", low_memory=False)
    except (OSError, ValueError, pd.errors.EmptyDataError):
        raise LcsError(f"expected results in {path / 'results.csv'}, got none") from None
    if df.empty or "task_id" not in df.columns:
        raise LcsError(f"expected results in {path / 'results.csv'}, got none")
    try:
        meta = json.loads((path / "run.json").read_text())
    except (OSError, ValueError):
        meta = {}
    df["task_id"] = df["task_id"].astype(str)
    return df.drop_duplicates("task_id", keep="last").set_index("task_id"), (
        meta if isinstance(meta, dict) else {})


def _same(x: Any, y: Any) -> bool:
    if pd.isna(x) and pd.isna(y):
        return True
    try:
        return bool(np.isclose(float(x), float(y), rtol=1e-12, atol=0.0))
    except (TypeError, ValueError):
        return str(x) == str(y)


def differing_tasks(a: pd.DataFrame, b: pd.DataFrame) -> dict[str, list[str]]:
    """Shared task id -> the result columns in which the two rows differ (only those that
    differ; a column only one run has counts as a difference)."""
    cols = sorted((set(a.columns) | set(b.columns)) - set(_NOT_RESULTS))
    out = {}
    for tid in sorted(a.index.intersection(b.index)):
        bad = [c for c in cols if not _same(a.at[tid, c] if c in a.columns else np.nan,
                                            b.at[tid, c] if c in b.columns else np.nan)]
        if bad:
            out[tid] = bad
    return out


def _labelled(df: pd.DataFrame) -> pd.DataFrame:
    """Rows with the summary's row label (policy, variant [params]); Crashed rows score 0."""
    from lcs_sumo.metrics.aggregate import fold_policy, variant_labels

    frame = fold_policy(df.reset_index())
    frame["label"] = variant_labels(frame)
    crashed = frame["status"].astype(str).str.startswith("Crashed")
    for c in ("ds", "success"):
        frame[c] = pd.to_numeric(frame[c], errors="coerce").fillna(0.0).where(~crashed, 0.0)
    return frame


def paired_rows(a: pd.DataFrame, b: pd.DataFrame) -> list[dict[str, Any]]:
    """Per row label both runs hold: DS and SR of each on the routes both have (means over
    seeds) and B - A with its paired bootstrap 95% CI (lcs_sumo.metrics.stats)."""
    from lcs_sumo.metrics import stats
    from lcs_sumo.metrics.aggregate import order_labels, per_route

    fa, fb = _labelled(a), _labelled(b)
    labels = [lab for lab in order_labels(fa["label"]) if lab in set(fb["label"])]
    out = []
    for lab in labels:
        entry: dict[str, Any] = {"row": lab}
        for metric, col, scale in (("ds", "ds", 1.0), ("sr", "success", 100.0)):
            ra, rb = per_route(fa, lab, col), per_route(fb, lab, col)
            shared = ra.index.intersection(rb.index)
            d = stats.paired_difference(rb[shared].to_numpy() * scale,
                                        ra[shared].to_numpy() * scale)
            entry.update({f"{metric}_a": float(ra[shared].mean() * scale),
                          f"{metric}_b": float(rb[shared].mean() * scale),
                          f"{metric}_diff": d["diff"], f"{metric}_ci": [d["ci_lo"], d["ci_hi"]],
                          "n_routes": d["n_routes"]})
        out.append(entry)
    return out


def compare_runs(run_a: str | Path, run_b: str | Path) -> dict[str, Any]:
    """Everything ``report --compare`` prints, JSON-able."""
    from lcs_sumo.core.machine_kind import same_kind

    (a, meta_a), (b, meta_b) = load_run(run_a), load_run(run_b)
    machines = [[m for m in meta.get("machines") or [] if isinstance(m, dict)]
                for meta in (meta_a, meta_b)]
    same = bool(machines[0] and machines[1]) and all(
        same_kind(x, y) for x in machines[0] for y in machines[1])
    return {
        "runs": [str(run_a), str(run_b)], "tasks": [len(a), len(b)],
        "shared": int(len(a.index.intersection(b.index))),
        "only_a": sorted(a.index.difference(b.index)), "only_b": sorted(b.index.difference(a.index)),
        "differ": differing_tasks(a, b), "paired": paired_rows(a, b),
        "machines": machines, "same_machine_kind": same,
        "deterministic": [bool(meta.get("deterministic")) for meta in (meta_a, meta_b)],
        "lcs_sumo_versions": [sorted(set(df["lcs_sumo_version"].dropna().astype(str)))
                              if "lcs_sumo_version" in df.columns else [] for df in (a, b)],
    }


def _machine_line(m: dict[str, Any]) -> str:
    from lcs_sumo.core.machine_kind import machine_label

    packages = ", ".join(f"{k} {v or '-'}" for k, v in sorted((m.get("packages") or {}).items()))
    return f"{machine_label(m)}, {m.get('cpus', '?')} CPUs, Python {m.get('python', '?')}; {packages}"


def _fmt(x: float, digits: int = 2) -> str:
    return "nan" if x is None or not math.isfinite(x) else f"{x:+.{digits}f}"


def format_comparison(c: dict[str, Any]) -> str:
    """The comparison as plain text (B - A throughout)."""
    name_a, name_b = c["runs"]
    lines = [f"A: {name_a}", f"B: {name_b}", "", "machines:"]
    for tag, machines, versions in zip("AB", c["machines"], c["lcs_sumo_versions"]):
        version = f" (lcs_sumo {', '.join(versions)})" if versions else ""
        if not machines:
            lines.append(f"  {tag}: not recorded{version}")
        for m in machines:
            lines.append(f"  {tag}: {_machine_line(m)}{version}")
    lines.append("  same machine kind: " + ("yes" if c["same_machine_kind"] else
                 "no - a learned policy's rows may differ from the CPU alone"))
    det = c.get("deterministic") or [False, False]
    lines.append(f"  --deterministic: A {'yes' if det[0] else 'no'}, B {'yes' if det[1] else 'no'}"
                 + (" (both: the CPU kind alone changes no result)" if all(det) else ""))
    differ = c["differ"]
    lines += ["", f"tasks: {c['tasks'][0]} in A, {c['tasks'][1]} in B, {c['shared']} in both; "
              f"{len(differ)} differ, {len(c['only_a'])} only in A, {len(c['only_b'])} only in B"]
    for tid, cols in differ.items():
        lines.append(f"  {tid}: {', '.join(cols)}")
    for tag, ids in (("A", c["only_a"]), ("B", c["only_b"])):
        if ids:
            lines.append(f"  only in {tag}: {', '.join(ids)}")
    lines += ["", "paired differences B - A per row (routes in both, 95% bootstrap CI):",
              f"  {'row':<28} {'routes':>6} {'DS A':>7} {'DS B':>7} {'dDS [95% CI]':>26} "
              f"{'SR A':>6} {'SR B':>6} {'dSR [95% CI]':>26}"]
    for r in c["paired"]:
        ds = f"{_fmt(r['ds_diff'])} [{_fmt(r['ds_ci'][0])}, {_fmt(r['ds_ci'][1])}]"
        sr = f"{_fmt(r['sr_diff'], 1)} [{_fmt(r['sr_ci'][0], 1)}, {_fmt(r['sr_ci'][1], 1)}]"
        lines.append(f"  {r['row']:<28} {r['n_routes']:>6} {r['ds_a']:>7.2f} {r['ds_b']:>7.2f} "
                     f"{ds:>26} {r['sr_a']:>6.1f} {r['sr_b']:>6.1f} {sr:>26}")
    if not c["paired"]:
        lines.append("  (no row in both runs)")
    return "\n".join(lines)
