"""Suite aggregation over a results table (one row per task = route x variant x seed).

Rules (docs/METRICS.md): a crashed or missing task counts 0 in DS and SR (missing tasks are
filled in from the expected task list, status ``"Missing"``); efficiency averages the routes
that have a value; comfort = mean share x 100; metrics are computed per variant and training
seed, then mean ± std (ddof=1) over seeds; 95% bootstrap CIs resample routes after averaging
each route over its seeds.
"""

from __future__ import annotations

import json
import math
from collections.abc import Iterable
from typing import Any

import numpy as np
import pandas as pd

from lcs_sumo.core.commands import COMMANDS
from lcs_sumo.core.errors import LcsError, MetricInputError
from lcs_sumo.metrics import adherence, comfort, efficiency, route, stats
from lcs_sumo.core.records import INFRACTION_KINDS, EpisodeResult

CMD_NAMES: tuple[str, ...] = tuple(c.name for c in COMMANDS)
RESULT_COLUMNS: tuple[str, ...] = (
    "route_id", "town", "scenario", "variant", "seed", "status", "rc", "penalty", "ds",
    "success", "efficiency", "comfort", "comfort_mode", "latency_ms_mean", "latency_ms_p50",
    "latency_ms_p95", "held_out", "outside_lanes_pct",
    *(f"n_{k}" for k in INFRACTION_KINDS),
    *(f"ev_{c}_{x}" for c in CMD_NAMES for x in ("n", "ok")),
    "confusion",
)
TASK_KEY: tuple[str, ...] = ("route_id", "variant", "seed")
PARAM_PREFIX = "param_"
METRICS: tuple[str, ...] = ("ds", "sr", "efficiency", "comfort", "adherence", "latency_ms")
#: Variants in the paper's order; others follow alphabetically.
VARIANT_ORDER: tuple[str, ...] = ("none", "cfg_action", "cfg_latent", "lcs", "lcs_uncond")


def _held_out(result: EpisodeResult) -> bool:
    if "held_out" in result.meta:
        return as_bool(result.meta["held_out"])
    try:  # towns belong to another module; a town it does not know is "seen"
        from lcs_sumo.towns import is_held_out

        return bool(is_held_out(result.town))
    except (ImportError, LookupError, OSError, ValueError, LcsError):
        return False


def row_from_result(result: EpisodeResult, variant: str, seed: int, params: dict | None = None,
                    comfort_mode: str = "physical") -> dict[str, Any]:
    """One results-table row for a finished (or crashed) task; params become ``param_<key>``."""
    if comfort_mode not in comfort.COMFORT_MODES:
        raise MetricInputError(f"expected comfort mode in {comfort.COMFORT_MODES}, got {comfort_mode!r}")
    crashed = route.is_crashed(result.status)
    lat = np.asarray(result.latency_ms, dtype=float)
    lat = lat[np.isfinite(lat)]
    row: dict[str, Any] = {
        "route_id": result.route_id, "town": result.town, "scenario": result.scenario,
        "variant": str(variant), "seed": int(seed), "status": result.status,
        "rc": route.route_completion(result),
        "penalty": 0.0 if crashed else route.penalty(result),
        "ds": route.driving_score(result),
        "success": int(route.is_success(result)),
        "efficiency": float("nan") if crashed else efficiency.route_efficiency(result.trace, result.route_length_m or 1.0),
        "comfort": float("nan") if crashed else comfort.route_comfort(result.trace, comfort_mode),
        "comfort_mode": comfort_mode,
        "latency_ms_mean": float(lat.mean()) if lat.size else float("nan"),
        "latency_ms_p50": float(np.percentile(lat, 50)) if lat.size else float("nan"),
        "latency_ms_p95": float(np.percentile(lat, 95)) if lat.size else float("nan"),
        "held_out": _held_out(result),
        "outside_lanes_pct": route.outside_lanes_pct(result.distance_outside_lanes_m, result.distance_driven_m),
    }
    for kind, n in route.infraction_counts(result.infractions).items():
        row[f"n_{kind}"] = n
    for name, (n, ok) in adherence.adherence_counts(result.events).items():
        row[f"ev_{name}_n"], row[f"ev_{name}_ok"] = n, ok
    for key, (n, ok) in adherence.conflict_counts(result.events).items():
        row[f"{key}_n"], row[f"{key}_ok"] = n, ok
    row["confusion"] = json.dumps(adherence.confusion_matrix(result.events).tolist())
    for key, value in sorted((params or {}).items()):
        row[PARAM_PREFIX + str(key)] = value
    return row


def _expected_frame(expected) -> pd.DataFrame:
    exp = pd.DataFrame(list(expected) if not isinstance(expected, pd.DataFrame) else expected)
    exp = fold_policy(exp)  # a "policy" column names the rows as the results' are named
    if exp.empty:
        return pd.DataFrame(columns=list(TASK_KEY))
    if exp.columns.tolist() == [0, 1, 2]:
        exp.columns = list(TASK_KEY)
    missing = [c for c in TASK_KEY if c not in exp.columns]
    if missing:
        raise MetricInputError(f"expected task list with columns {TASK_KEY}, got {exp.columns.tolist()}")
    exp = exp.copy()
    exp["seed"] = exp["seed"].astype(int)
    exp["route_id"] = exp["route_id"].astype(str)
    return exp.drop_duplicates(list(TASK_KEY))


def complete_frame(df: pd.DataFrame, expected=None) -> pd.DataFrame:
    """One row per expected task; missing ones filled as ``status="Missing"``, ds/success 0.

    ``expected``: rows (dicts, (route_id, variant, seed) tuples or a DataFrame) of the tasks the
    suite should hold, optionally with town/scenario/held_out. None = every route of the table
    crossed with every (variant, seed) in it. Duplicate tasks keep the last row.
    """
    df = fold_policy(df)
    missing_cols = [c for c in TASK_KEY if c not in df.columns]
    if missing_cols and not df.empty:
        raise MetricInputError(f"expected results columns {TASK_KEY}, got {df.columns.tolist()}")
    for c in TASK_KEY:
        if c not in df.columns:
            df[c] = pd.Series(dtype=object)
    df["seed"] = df["seed"].astype(int)
    df["route_id"] = df["route_id"].astype(str)
    params = [c for c in df.columns if c.startswith(PARAM_PREFIX)]  # a sweep: same name, new params
    df = df.drop_duplicates(list(TASK_KEY) + params, keep="last")
    if expected is None:
        pairs = df[["variant", "seed", *params]].drop_duplicates()
        routes = df[["route_id"]].drop_duplicates()
        exp = routes.merge(pairs, how="cross")
    else:
        exp = _expected_frame(expected)
    keys = list(TASK_KEY) + [c for c in params if c in exp.columns]
    meta_cols = [c for c in exp.columns if c in ("town", "scenario", "held_out")
                 or (c.startswith(PARAM_PREFIX) and c not in keys)]
    out = exp[keys + meta_cols].merge(df, on=keys, how="left", suffixes=("_exp", ""))
    for c in meta_cols:
        if c in df.columns:
            out[c] = out[c].where(out[c].notna(), out.pop(c + "_exp"))
        else:
            out[c] = out.pop(c + "_exp")
    absent = out["status"].isna() if "status" in out.columns else pd.Series(True, index=out.index)
    known = df.drop_duplicates("route_id").set_index("route_id")
    for c in ("town", "scenario", "held_out"):
        if c not in out.columns:
            out[c] = np.nan
        if c in known.columns:
            out[c] = out[c].where(out[c].notna(), out["route_id"].map(known[c]))
    out["status"] = out.get("status").where(~absent, "Missing") if "status" in out.columns else "Missing"
    zero_cols = ["rc", "penalty", "ds", "success"] + [c for c in out.columns if c.startswith(("n_", "ev_"))]
    for c in zero_cols:
        if c not in out.columns:
            out[c] = 0
        out[c] = pd.to_numeric(out[c], errors="coerce").fillna(0)
    for c in ("efficiency", "comfort", "latency_ms_mean", "latency_ms_p50", "latency_ms_p95"):
        out[c] = pd.to_numeric(out[c], errors="coerce") if c in out.columns else np.nan
    crashed = out["status"].astype(str).str.startswith("Crashed")
    out.loc[crashed, ["ds", "success"]] = 0
    out["held_out"] = out["held_out"].map(as_bool)
    for c in (c for c in out.columns if c.startswith(PARAM_PREFIX)):  # missing tasks inherit
        single = out.groupby("variant")[c].agg(lambda x: x.dropna().iloc[0] if x.nunique() == 1 else np.nan)
        out[c] = out[c].where(out[c].notna() | ~absent, out["variant"].map(single))
    out["label"] = variant_labels(out)
    return out.reset_index(drop=True)


def as_bool(v) -> bool:
    """A results cell as a bool: True/False, 1/0, or their text (a CSV read back)."""
    if isinstance(v, str):
        return v.strip().lower() in ("1", "true", "yes")
    return bool(v) if v is not None and not (isinstance(v, float) and math.isnan(v)) else False


#: How tables name the rows of a policy other than the shipped model (the expert is the
#: ceiling row, as Bench2Drive reports its PDM-Lite expert beside the models).
POLICY_LABELS: dict[str, str] = {"expert": "Expert (privileged)"}


def policy_label(policy: Any, variant_label: str) -> str:
    """The row label of ``variant_label`` driven by ``policy``: the plain variant label for
    the shipped model, else the policy's label (plus ``/variant`` unless ``none``)."""
    if not isinstance(policy, str) or policy in ("", "default"):
        return variant_label
    base = POLICY_LABELS.get(policy, policy)
    return base if variant_label == "none" else f"{base}/{variant_label}"


def fold_policy(df: pd.DataFrame) -> pd.DataFrame:
    """Rows of another policy than the shipped model become their own variant (the
    :func:`policy_label`), so the expert's ``none`` rows never merge with the model's; the
    ``policy`` column goes. A table without one is returned as is."""
    if "policy" not in df.columns:
        return df
    out = df.copy()
    out["variant"] = [policy_label(p, str(v)) for p, v in zip(out["policy"], out["variant"])]
    return out.drop(columns=["policy"])


def variant_labels(df: pd.DataFrame) -> pd.Series:
    """Variant name, plus ``[k=v,...]`` for params that differ between rows of that variant.

    A parameter that only some rows set (one left at its default is not recorded, e.g. lcs
    beside ``lcs:centroids=speed``) splits them too: the rows without it keep the plain name.
    A missing task without params (nan) keeps the plain name unless the variant's params vary.
    """
    params = [c for c in df.columns if c.startswith(PARAM_PREFIX)]
    labels = df["variant"].astype(str).copy()
    ran = df["status"].astype(str) != "Missing" if "status" in df.columns else None
    for name, group in df.groupby("variant", sort=False):
        seen = group if ran is None else group[ran.loc[group.index]]
        varying = [c for c in params if group[c].nunique(dropna=True) > 1
                   or (seen[c].notna().any() and seen[c].isna().any())]
        if varying:
            idx = group.index
            labels.loc[idx] = [_label(name, {c: r[c] for c in varying}) for _, r in group.iterrows()]
    return labels


def _label(name: str, values: dict[str, Any]) -> str:
    shown = [f"{c[len(PARAM_PREFIX):]}={_param_str(v)}" for c, v in values.items()
             if not (isinstance(v, float) and math.isnan(v))]
    return f"{name}[{','.join(shown)}]" if shown else name


def _param_str(v) -> str:
    """``{v:g}`` for numbers (as the runner labels sweeps), ``str`` otherwise."""
    try:
        return f"{float(v):g}" if not isinstance(v, (str, bool)) else str(v)
    except (TypeError, ValueError):
        return str(v)


def order_labels(labels: Iterable[str]) -> list[str]:
    """Paper order for known variants, the rest alphabetically."""
    labels = list(dict.fromkeys(labels))
    base = {v: i for i, v in enumerate(VARIANT_ORDER)}
    return sorted(labels, key=lambda s: (base.get(s.split("[")[0], len(base)), s))


def per_seed(frame: pd.DataFrame, keys: list[str]) -> pd.DataFrame:
    """Metrics per group x seed: ds, sr [%], efficiency, comfort [%], adherence [%], latency_ms."""
    f = frame.copy()
    f["_ev_n"] = f[[f"ev_{c}_n" for c in CMD_NAMES if f"ev_{c}_n" in f]].sum(axis=1)
    f["_ev_ok"] = f[[f"ev_{c}_ok" for c in CMD_NAMES if f"ev_{c}_ok" in f]].sum(axis=1)
    g = f.groupby(keys + ["seed"], sort=False, dropna=False)
    out = g.agg(n_routes=("route_id", "nunique"), ds=("ds", "mean"), sr=("success", "mean"),
                efficiency=("efficiency", "mean"), comfort=("comfort", "mean"),
                latency_ms=("latency_ms_mean", "mean"), ev_n=("_ev_n", "sum"),
                ev_ok=("_ev_ok", "sum")).reset_index()
    out["sr"] *= 100.0
    out["comfort"] *= 100.0
    out["adherence"] = np.where(out["ev_n"] > 0, out["ev_ok"] / out["ev_n"].where(out["ev_n"] > 0) * 100.0, np.nan)
    return out


def over_seeds(seeds: pd.DataFrame, keys: list[str]) -> pd.DataFrame:
    """Mean and std (ddof=1; 0 for one seed) of :data:`METRICS` over seeds per group."""
    rows = []
    for key, g in seeds.groupby(keys, sort=False, dropna=False):
        key = key if isinstance(key, tuple) else (key,)
        row = dict(zip(keys, key))
        row["n_seeds"] = int(g["seed"].nunique())
        row["n_routes"] = int(g["n_routes"].max())
        for m in METRICS:
            row[m], row[m + "_std"] = stats.mean_std(g[m])
        rows.append(row)
    return pd.DataFrame(rows)


def per_route(frame: pd.DataFrame, label: str, column: str) -> pd.Series:
    """Per-route mean over seeds of one column, for one variant label (index route_id)."""
    f = frame[frame["label"] == label]
    return f.groupby("route_id")[column].mean().astype(float)


def paired_differences(frame: pd.DataFrame, reference: str | None = None) -> list[dict[str, Any]]:
    """Each label minus the reference (default ``none``, else the first) on shared routes.

    A steered row of another policy (``imbalanced/lcs``) is paired with that policy's own
    unsteered row (``imbalanced``) when the frame has it, never with another model's."""
    labels = order_labels(frame["label"])
    if len(labels) < 2:
        return []
    ref = reference if reference is not None else ("none" if "none" in labels else labels[0])
    if ref not in labels:
        raise MetricInputError(f"expected a reference variant among {labels}, got {ref!r}")
    out = []
    for lab in labels:
        own = lab.split("/")[0] if "/" in lab else None
        base = own if reference is None and own in labels else ref
        if lab == base:
            continue
        entry: dict[str, Any] = {"variant": lab, "reference": base}
        for metric, col, scale in (("ds", "ds", 1.0), ("sr", "success", 100.0)):
            a, b = per_route(frame, lab, col), per_route(frame, base, col)
            shared = a.index.intersection(b.index)
            d = stats.paired_difference(a[shared].to_numpy() * scale, b[shared].to_numpy() * scale)
            entry.update({f"{metric}_diff": d["diff"], f"{metric}_ci": [d["ci_lo"], d["ci_hi"]],
                          "n_routes": d["n_routes"]})
        out.append(entry)
    return out


def _clean(v):
    if isinstance(v, dict):
        return {str(k): _clean(x) for k, x in v.items()}
    if isinstance(v, (list, tuple)):
        return [_clean(x) for x in v]
    if isinstance(v, (np.integer,)):
        return int(v)
    if isinstance(v, (float, np.floating)):
        return None if not math.isfinite(float(v)) else float(v)
    if isinstance(v, np.bool_):
        return bool(v)
    return v


def summarize(df: pd.DataFrame, expected=None) -> dict[str, Any]:
    """The suite summary (JSON-able; nan -> None): completeness counts and per-variant scores."""
    frame = complete_frame(df, expected)
    n_missing = int((frame["status"] == "Missing").sum())
    crashed = int(frame["status"].astype(str).str.startswith("Crashed").sum())
    modes = sorted(set(frame.get("comfort_mode", pd.Series(dtype=str)).dropna().astype(str)))
    summary: dict[str, Any] = {
        "complete": n_missing == 0, "tasks": int(len(frame) - n_missing),
        "tasks_expected": int(len(frame)), "missing": n_missing, "crashed": crashed,
        "comfort_mode": ",".join(modes) if modes else None,
        "missing_tasks": frame.loc[frame["status"] == "Missing", list(TASK_KEY) + [
            c for c in frame.columns if c.startswith(PARAM_PREFIX)]].to_dict("records"),
        "variants": {}, "paired": paired_differences(frame) if len(frame) else [],
    }
    if frame.empty:
        return _clean(summary)
    seeds = per_seed(frame, ["label"])
    agg = over_seeds(seeds, ["label"]).set_index("label")
    for lab in order_labels(frame["label"]):
        r = agg.loc[lab]
        v = {m: r[m] for m in METRICS} | {m + "_std": r[m + "_std"] for m in METRICS}
        v["ds_ci"] = list(stats.bootstrap_ci(per_route(frame, lab, "ds").to_numpy()))
        v["sr_ci"] = list(stats.bootstrap_ci(per_route(frame, lab, "success").to_numpy() * 100.0))
        v["n_seeds"], v["n_routes"] = int(r["n_seeds"]), int(r["n_routes"])
        sub = frame[frame["label"] == lab]
        v["variant"] = str(sub["variant"].iloc[0])
        v["params"] = {c[len(PARAM_PREFIX):]: sub[c].iloc[0] for c in sub.columns
                       if c.startswith(PARAM_PREFIX) and sub[c].notna().any()}
        v["missing"] = int((sub["status"] == "Missing").sum())
        v["crashed"] = int(sub["status"].astype(str).str.startswith("Crashed").sum())
        v["seeds"] = {str(s["seed"]): {m: s[m] for m in METRICS}
                      for _, s in seeds[seeds["label"] == lab].iterrows()}
        summary["variants"][lab] = v
    return _clean(summary)


#: Bench2Drive abilities from our scenario tags (a route counts for each ability listed).
ABILITIES: dict[str, tuple[str, ...]] = {
    "Merging": ("highway_merge", "lane_change_turn_lane"),
    "Overtaking": ("cut_in",),
    "Emergency_Brake": ("lead_brake", "pedestrian_crossing"),
    "Give_Way": ("unprotected_left", "roundabout"),
    "Traffic_Signs": ("red_light", "turn_left", "turn_right", "straight"),
}


def _breakdown(frame: pd.DataFrame, key: str) -> pd.DataFrame:
    """Per label x ``key`` metrics, mean ± std over seeds."""
    if frame.empty:
        return pd.DataFrame()
    return over_seeds(per_seed(frame, ["label", key]), ["label", key])


def scenario_breakdown(frame: pd.DataFrame) -> pd.DataFrame:
    """DS, SR, ... per variant label and scenario tag (missing/crashed routes count 0)."""
    return _breakdown(frame, "scenario")


def town_split_breakdown(frame: pd.DataFrame) -> pd.DataFrame:
    """Seen vs held-out towns: column ``split`` with values ``seen``/``held_out``."""
    f = frame.assign(split=np.where(frame["held_out"].map(as_bool), "held_out", "seen"))
    return _breakdown(f, "split")


def ability_breakdown(frame: pd.DataFrame) -> pd.DataFrame:
    """Ability score = success share [%] of that ability's routes (``sr`` column); scenarios
    outside :data:`ABILITIES` count for none."""
    parts = []
    for ability, tags in ABILITIES.items():
        sub = frame[frame["scenario"].isin(tags)]
        if not sub.empty:
            parts.append(sub.assign(ability=ability))
    if not parts:
        return pd.DataFrame()
    return _breakdown(pd.concat(parts, ignore_index=True), "ability")


def command_adherence_table(frame: pd.DataFrame) -> pd.DataFrame:
    """Pooled over routes and seeds per label: ``<CMD>`` adherence [%] and ``<CMD>_n`` reached."""
    rows = []
    for lab in order_labels(frame["label"]):
        sub = frame[frame["label"] == lab]
        row: dict[str, Any] = {"label": lab}
        for c in CMD_NAMES:
            n = float(sub.get(f"ev_{c}_n", pd.Series(0.0)).sum())
            ok = float(sub.get(f"ev_{c}_ok", pd.Series(0.0)).sum())
            row[c], row[c + "_n"] = (ok / n * 100.0 if n else float("nan")), int(n)
        rows.append(row)
    return pd.DataFrame(rows)


def confusion_by_label(frame: pd.DataFrame) -> dict[str, np.ndarray]:
    """Summed commanded-vs-executed matrices (6 x 8) per label from the ``confusion`` column."""
    shape = (len(adherence.CONFUSION_ROWS), len(adherence.CONFUSION_COLUMNS))
    out: dict[str, np.ndarray] = {}
    for lab in order_labels(frame["label"]):
        m = np.zeros(shape, dtype=np.int64)
        for cell in frame.loc[frame["label"] == lab, "confusion"] if "confusion" in frame else []:
            if isinstance(cell, str) and cell:
                arr = np.asarray(json.loads(cell), dtype=np.int64)
                if arr.shape != shape:
                    raise MetricInputError(f"expected a {shape} confusion matrix, got {arr.shape}")
                m += arr
        out[lab] = m
    return out


#: The decision-event kinds of lcs_sumo.routes.priors (conflict: the command fights the
#: approach's prior; control: it does not).
EVENT_KINDS: tuple[str, ...] = ("conflict", "control")


def conflict_breakdown(frame: pd.DataFrame) -> pd.DataFrame:
    """Per label, pooled over routes and seeds: adherence [%] on conflict and control events
    with a 95% route-bootstrap CI, per command on conflict events, and the DS of the routes
    that hold a conflict event (reached by any row of the frame, so that every label splits
    the routes alike) and of the others. Empty when no row has the tags (results written
    before conflict events existed)."""
    if "conflict_n" not in frame.columns:
        return pd.DataFrame()
    with_conflict = set(frame.loc[frame["conflict_n"].fillna(0) > 0, "route_id"])
    rows = []
    for lab in order_labels(frame["label"]):
        sub = frame[frame["label"] == lab]
        by_route = sub.groupby("route_id")
        row: dict[str, Any] = {"label": lab, "n_seeds": int(sub["seed"].nunique())}
        for kind in EVENT_KINDS:
            n = by_route[f"{kind}_n"].sum().astype(float)
            ok = by_route[f"{kind}_ok"].sum().astype(float)
            total = float(n.sum())
            row[f"{kind}_n"] = int(total)
            row[kind] = float(ok.sum()) / total * 100.0 if total else float("nan")
            lo, hi = stats.bootstrap_ratio_ci(ok.to_numpy(), n.to_numpy())
            row[f"{kind}_lo"], row[f"{kind}_hi"] = lo * 100.0, hi * 100.0
            for c in adherence.DECISION_NAMES:
                cn = float(sub.get(f"{kind}_{c}_n", pd.Series(0.0)).sum())
                cok = float(sub.get(f"{kind}_{c}_ok", pd.Series(0.0)).sum())
                row[f"{kind}_{c}"] = cok / cn * 100.0 if cn else float("nan")
                row[f"{kind}_{c}_n"] = int(cn)
        has = sub["route_id"].isin(with_conflict)
        row["ds_conflict_routes"] = float(sub.loc[has, "ds"].mean()) if has.any() else float("nan")
        row["ds_other_routes"] = float(sub.loc[~has, "ds"].mean()) if (~has).any() else float("nan")
        row["n_conflict_routes"] = int(sub.loc[has, "route_id"].nunique())
        row["n_other_routes"] = int(sub.loc[~has, "route_id"].nunique())
        rows.append(row)
    return pd.DataFrame(rows)
