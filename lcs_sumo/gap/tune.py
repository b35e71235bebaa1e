"""Steering strengths tuned on held-apart routes (``town_conflict_tune``), never on the suite
they are reported on.

A run of one policy at several strengths of each steered variant on the tuning suite (plus
``none``) gives, per (variant, strength), DS, SR and conflict/control adherence; the strength
picked for a variant is the one with the highest mean DS, the smaller strength on a tie (DS is
the paper's headline number, and the smaller strength costs less when it buys nothing). The
picked strengths then run on the evaluation suite beside the paper's defaults (w = 3,
gamma = 0.1), which are always reported.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pandas as pd

from lcs_sumo.core.errors import InputFileError
from lcs_sumo.gap.study import EXPERT, _fmt, _md_table, blocked_pct, load_results

#: The strength parameter of each tuned variant (the results' param_<name> column).
STRENGTH = {"cfg_action": "w", "cfg_latent": "w", "lcs": "gamma"}
#: The paper's defaults, reported whatever the tuning picks.
PAPER_DEFAULT = {"cfg_action": 3.0, "cfg_latent": 3.0, "lcs": 0.1}


def tune_points(df: pd.DataFrame) -> pd.DataFrame:
    """Per (variant, strength) of one policy's rows (the expert's left out): mean DS, SR [%],
    conflict and control adherence [%] over reached events, tasks. ``none`` has strength NaN.
    Rows with parameters besides the strength (``lcs:centroids=speed``) are left out."""
    df = df[df["policy"].astype(str) != EXPERT]
    if df["policy"].nunique() > 1:
        raise InputFileError(f"expected the tuning rows of one policy, got "
                             f"{sorted(df['policy'].astype(str).unique())}")
    df = _plain(df)
    rows = []
    for variant, group in df.groupby("variant", sort=False):
        if variant != "none" and variant not in STRENGTH:
            continue
        col = f"param_{STRENGTH.get(variant, '')}"
        keys = group[col] if col in group.columns else pd.Series(float("nan"), group.index)
        for strength, sub in group.groupby(keys.fillna(-1.0)):
            rows.append({
                "variant": str(variant),
                "strength": float("nan") if strength == -1.0 else float(strength),
                "ds": float(sub["ds"].mean()),
                "sr": float(pd.to_numeric(sub["success"], errors="coerce").fillna(0).mean()
                            * 100.0),
                **_event_shares(sub), "tasks": int(len(sub))})
    if not rows:
        raise InputFileError("expected tuning rows of none and a tuned variant "
                             f"({', '.join(STRENGTH)}), got none")
    out = pd.DataFrame(rows)
    out["_first"] = out["variant"] != "none"  # the unsteered row leads the table
    return out.sort_values(["_first", "variant", "strength"]).drop(columns="_first"
                                                                  ).reset_index(drop=True)


def _plain(df: pd.DataFrame) -> pd.DataFrame:
    """Rows with no parameter besides the strength (not ``lcs:centroids=speed``)."""
    extra = [c for c in df.columns if c.startswith("param_")
             and c[len("param_"):] not in set(STRENGTH.values())]
    return df[df[extra].isna().all(axis=1)] if extra else df


def _event_shares(rows: pd.DataFrame) -> dict[str, float]:
    """Conflict and control adherence [%] over the events ``rows`` reached (NaN for none)."""
    sums = rows[["conflict_n", "conflict_ok", "control_n", "control_ok"]].sum()
    return {kind: float(sums[f"{kind}_ok"]) / float(sums[f"{kind}_n"]) * 100.0
            if sums[f"{kind}_n"] > 0 else float("nan") for kind in ("conflict", "control")}


def _strength_text(row: dict[str, Any]) -> str:
    """``w = 2`` / ``gamma = 0.05``; empty for the unsteered row."""
    if pd.isna(row["strength"]):
        return ""
    return f"{STRENGTH[row['variant']]} = {row['strength']:g}"


def picked(points: pd.DataFrame) -> dict[str, float]:
    """Variant -> its strength with the highest mean DS (the smaller one on a tie)."""
    out = {}
    for variant, group in points[points["variant"] != "none"].groupby("variant"):
        best = group.sort_values(["ds", "strength"], ascending=[False, True]).iloc[0]
        out[str(variant)] = float(best["strength"])
    return out


def write_tune(paths: list[str], out: str | Path,
               evaluated: tuple[str, pd.DataFrame, list[str]] | None = None
               ) -> tuple[dict[str, Any], str]:
    """OUT/tune/results.csv (the tuning rows, from which this rebuilds alone) and the tuning
    table; with ``evaluated`` (suite name, its rows, results files of the picked strengths
    there) also :func:`tuned_rows` and OUT/tune/<suite>.csv (those files' rows); (gap.json's
    ``tune`` entry, the tables as markdown)."""
    from lcs_sumo.report.tables import display_name

    df = load_results(paths)
    points = tune_points(df)
    best = picked(points)
    (Path(out) / "tune").mkdir(parents=True, exist_ok=True)
    df.to_csv(Path(out) / "tune" / "results.csv", index=False)
    policy = sorted(set(df["policy"].astype(str)) - {EXPERT})[0]
    table = _md_table(
        ["Method", "Strength", "DS", "SR [%]", "Conflict [%]", "Control [%]", "Tasks", ""],
        [[display_name(r["variant"]), _strength_text(r), _fmt(r["ds"], 2), _fmt(r["sr"]), _fmt(r["conflict"]), _fmt(r["control"]), r["tasks"],
          " ".join(filter(None, [
              "picked" if best.get(r["variant"]) == r["strength"] else "",
              "paper's default" if PAPER_DEFAULT.get(r["variant"]) == r["strength"] else ""]))]
         for r in points.to_dict("records")])
    text = (f"Policy `{policy}` on the held-apart tuning routes (`town_conflict_tune`, "
            f"{df['route_id'].nunique()} routes of {df['town'].nunique()} towns, seeds "
            f"{', '.join(str(s) for s in sorted(df['seed'].unique()))}); the picked strength "
            f"has the highest mean DS (the smaller on a tie).\n\n" + table + "\n")
    entry = {"policy": policy, "points": points.to_dict("records"), "picked": best,
             "paper_default": {v: PAPER_DEFAULT[v] for v in best}}
    if evaluated:
        suite, suite_rows, files = evaluated
        tuned = load_results(files)
        tuned.to_csv(Path(out) / "tune" / f"{suite}.csv", index=False)
        rows = tuned_rows(suite_rows, tuned, policy, best)
        entry["evaluated"] = {"suite": suite, "rows": rows}
        seeds = ", ".join(str(s) for s in rows[0]["seeds"]) if rows else ""
        text += (f"\nOn `{suite}` (seeds {seeds}), unsteered, at the paper's default and at "
                 f"the picked strength:\n\n" + _md_table(
                     ["Method", "Strength", "", "Conflict [%]", "Control [%]",
                      "Blocked [% of tasks]", "DS", "Tasks"],
                     [[display_name(r["variant"]), _strength_text(r), r["role"],
                       _fmt(r["conflict"]), _fmt(r["control"]), _fmt(r["blocked_pct"]),
                       _fmt(r["ds"], 2), r["tasks"]] for r in rows]) + "\n")
    return entry, text


def tuned_rows(suite_rows: pd.DataFrame, tuned: pd.DataFrame, policy: str,
               best: dict[str, float]) -> list[dict[str, Any]]:
    """On the evaluation suite, on the seeds the picked-strength rows (``tuned``) have:
    ``policy`` unsteered, each variant at the paper's default and at its picked strength;
    conflict and control adherence [%] over reached events, blocked share [% of tasks], mean
    DS and tasks."""
    df = pd.concat([suite_rows, tuned], ignore_index=True).drop_duplicates("task_id",
                                                                          keep="last")
    df = df[df["policy"].astype(str) == policy]
    seeds = sorted(set(tuned.loc[tuned["policy"].astype(str) == policy, "seed"].astype(int)))
    df = _plain(df[df["seed"].astype(int).isin(seeds)])
    wanted = [("none", float("nan"), "")]
    for variant, value in sorted(best.items()):
        wanted += [(variant, PAPER_DEFAULT[variant], "paper's default"),
                   (variant, value, "picked")]
    rows = []
    for variant, value, role in wanted:
        sub = df[df["variant"].astype(str) == variant]
        if variant != "none":
            sub = sub[pd.to_numeric(sub[f"param_{STRENGTH[variant]}"]) == value]
        if sub.empty or (rows and role == "picked" and value == PAPER_DEFAULT[variant]):
            continue
        rows.append({"variant": variant, "strength": value, "role": role,
                     **_event_shares(sub), "blocked_pct": blocked_pct(sub),
                     "ds": float(sub["ds"].mean()), "tasks": int(len(sub)), "seeds": seeds})
    return rows
