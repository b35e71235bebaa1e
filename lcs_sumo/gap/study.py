"""The study where the gap exists: every shipped policy on every suite, from run results.

    python -m lcs_sumo.gap study --suite town_conflict=reports/runs/gap_conflict/results.csv \\
        --suite town_all=reports/reference/results.csv,reports/runs/gap_all/results.csv \\
        --flip reports/gap/flip_default.json,reports/gap/flip_imbalanced.json --out reports/gap

The runs themselves are ``python -m lcs_sumo.run`` commands (reports/gap/build.sh holds the
ones behind the committed study); this step only reads their results, so several runs of one
suite (the main job's and a later one) combine, the last row of a task winning. Per (policy,
suite) it writes Table I (DS, SR, efficiency, comfort, latency), the gap table (adherence on
conflict and control events) and the manoeuvre-or-speed table (the paper's LCS beside the
speed-matched centroids and the path-only shift), and claims.json, every entry naming its
policy and suite, with three claims of the gap: LCS raises conflict adherence; LCS closes the
gap at least as well as two-pass CFG (non-inferior within NONINFERIORITY_POINTS); and the
mechanism, steering's adherence gain grows with the measured gap (slope over the (policy,
suite, command) cells, route-bootstrap CI).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from lcs_sumo.core.errors import InputFileError
from lcs_sumo.metrics import aggregate, stats
from lcs_sumo.metrics.adherence import DECISION_NAMES
from lcs_sumo.study.claims import _claim, diff_verdict

EXPERT = "expert"
#: "At least as well": LCS's conflict adherence may trail CFG's by at most this many points.
NONINFERIORITY_POINTS = 5.0
#: A (policy, suite, command) cell enters the mechanism fit with this many conflict events.
MIN_CELL_EVENTS = 10
#: Rows of the manoeuvre-or-speed table: the paper's LCS and the two that drop its speed part.
SPEED_ROWS = ("none", "lcs", "lcs[centroids=speed]", "lcs_path")
#: The paper's Table I gains in DS over no steering (its CARLA Bench2Drive numbers).
PAPER_DS_GAIN = {"cfg_action": "86.08 -> 86.87 (+0.79)", "cfg_latent": "86.08 -> 87.07 (+0.99)",
                 "lcs": "86.08 -> 87.18 (+1.10)"}


def load_results(paths: list[str]) -> pd.DataFrame:
    """The rows of several results.csv files; a task in more than one keeps its last row."""
    frames = []
    for p in paths:
        if not Path(p).is_file():
            raise InputFileError(f"expected a results file, got missing '{p}'")
        frames.append(pd.read_csv(p))
    df = pd.concat(frames, ignore_index=True)
    key = "task_id" if "task_id" in df.columns else None
    return df.drop_duplicates(key, keep="last") if key else df


def policy_frame(df: pd.DataFrame, policy: str) -> pd.DataFrame:
    """``policy``'s rows (labelled by variant, as the default model's are) and the expert's,
    completed (a missing task counts 0) and labelled."""
    sub = df[df["policy"].astype(str).isin([policy, EXPERT])].copy()
    sub.loc[sub["policy"] == policy, "policy"] = "default"
    return aggregate.complete_frame(sub)


def route_counts(frame: pd.DataFrame, label: str, kind: str, command: str | None = None
                 ) -> pd.DataFrame:
    """Per route (summed over seeds): reached ``kind`` events (n) and those made (ok)."""
    col = kind if command is None else f"{kind}_{command}"
    sub = frame[frame["label"] == label]
    g = sub.groupby("route_id")
    return pd.DataFrame({"n": g[f"{col}_n"].sum().astype(float),
                         "ok": g[f"{col}_ok"].sum().astype(float)})


def rate(c: pd.DataFrame) -> float:
    n = float(c["n"].sum())
    return float(c["ok"].sum()) / n * 100.0 if n else float("nan")


def paired_rate_difference(a: pd.DataFrame, b: pd.DataFrame, seed: int = stats.BOOTSTRAP_SEED
                           ) -> dict[str, Any]:
    """rate(a) - rate(b) [points] on their shared routes; percentile CI resampling routes (one
    draw for both)."""
    shared = a.index.intersection(b.index)
    a, b = a.loc[shared], b.loc[shared]
    diff = rate(a) - rate(b)
    if not len(shared) or not np.isfinite(diff):
        return {"diff": float("nan"), "ci95": None, "n_routes": int(len(shared))}
    rng = np.random.default_rng(seed)
    idx = rng.integers(0, len(shared), size=(stats.N_RESAMPLES, len(shared)))
    with np.errstate(invalid="ignore", divide="ignore"):
        ra = a["ok"].to_numpy()[idx].sum(1) / a["n"].to_numpy()[idx].sum(1)
        rb = b["ok"].to_numpy()[idx].sum(1) / b["n"].to_numpy()[idx].sum(1)
    lo, hi = np.nanquantile((ra - rb) * 100.0, [0.025, 0.975])
    return {"diff": diff, "ci95": [float(lo), float(hi)], "n_routes": int(len(shared))}


def blocked_pct(rows: pd.DataFrame) -> float:
    """Share [%] of ``rows`` (tasks) that ended blocked."""
    return float(rows["status"].astype(str).str.contains("agent_blocked").mean() * 100.0)


def speed_table(frame: pd.DataFrame, gap: pd.DataFrame | None = None) -> list[dict[str, Any]]:
    """Manoeuvre or speed: conflict / control adherence, blocked share of the tasks, DS and
    efficiency of the unsteered row, the paper's LCS and the two LCS rows without its speed
    signal, on the training seeds all of those rows have (a row run on fewer seeds would
    otherwise be compared with others' seed means). ``gap``: the frame's
    :func:`aggregate.conflict_breakdown` by label, when the caller has it already."""
    present = frame[frame["label"].isin(SPEED_ROWS)]
    if present.empty:
        return []
    seeds = sorted(set.intersection(*(set(g["seed"].astype(int))
                                      for _, g in present.groupby("label"))))
    if gap is None or seeds != sorted(set(present["seed"].astype(int))):
        shared = frame[frame["seed"].astype(int).isin(seeds)]
        gap = aggregate.conflict_breakdown(shared).set_index("label")
    rows = []
    for label in SPEED_ROWS:
        sub = present[(present["label"] == label) & present["seed"].astype(int).isin(seeds)]
        if sub.empty:
            continue
        rows.append({"label": label, "conflict": float(gap.loc[label, "conflict"]),
                     "control": float(gap.loc[label, "control"]),
                     "blocked_pct": blocked_pct(sub), "ds": float(sub["ds"].mean()),
                     "efficiency": float(pd.to_numeric(sub["efficiency"]).mean()),
                     "n_tasks": int(len(sub)), "seeds": seeds})
    return rows


def _closed(frame: pd.DataFrame, label: str) -> float:
    """Share [%] of the conflict gap (expert - none) that ``label`` closes."""
    none, expert = (rate(route_counts(frame, lab, "conflict")) for lab in ("none", EXPERT_LABEL))
    gap = expert - none
    got = rate(route_counts(frame, label, "conflict"))
    return (got - none) / gap * 100.0 if gap > 0 else float("nan")


EXPERT_LABEL = aggregate.policy_label(EXPERT, "none")
RAISES_CLAIM = "LCS raises adherence on conflict events"
CLOSES_CLAIM = "LCS closes the gap at least as well as two-pass CFG"


def gap_claims(frame: pd.DataFrame, policy: str, suite: str) -> list[dict[str, Any]]:
    """The per-(policy, suite) claims of the gap."""
    labels = set(frame["label"])
    tag = {"policy": policy, "suite": suite}
    out = []
    conflict = {lab: route_counts(frame, lab, "conflict") for lab in labels}
    if not any(float(c["n"].sum()) for c in conflict.values()):
        # a control suite (town_control): no conflict event to follow, nothing to measure
        why = "no conflict events on this suite"
        return [{**_claim(c, "", "n/a", None, "not measured", why), **tag}
                for c in (RAISES_CLAIM, CLOSES_CLAIM)] + _ds_claims(frame, tag, why)
    none_rate = rate(conflict["none"]) if "none" in labels else float("nan")
    expert_rate = rate(conflict[EXPERT_LABEL]) if EXPERT_LABEL in labels else float("nan")
    gap_text = (f"conflict adherence: none {none_rate:.1f}%, expert {expert_rate:.1f}% "
                f"(gap {expert_rate - none_rate:.1f} points)")
    claim = RAISES_CLAIM
    if {"lcs", "none"} <= labels:
        d = paired_rate_difference(conflict["lcs"], conflict["none"])
        verdict = diff_verdict(d["ci95"])
        out.append({**_claim(claim, "conditional collapse: steering restores the command",
                             f"{d['diff']:+.1f} points over {d['n_routes']} routes "
                             f"({_closed(frame, 'lcs'):.0f}% of the gap closed)", d["ci95"],
                             verdict, "as claimed" if verdict == "reproduced" else gap_text), **tag})
    else:
        out.append({**_claim(claim, "", "n/a", None, "not measured", "no lcs and none rows"), **tag})
    claim = CLOSES_CLAIM
    if {"lcs", "cfg_action"} <= labels:
        d = paired_rate_difference(conflict["lcs"], conflict["cfg_action"])
        ci = d["ci95"]
        if not ci:
            verdict = "not measured"
        elif ci[1] < 0:
            verdict = "opposite"
        elif ci[0] > -NONINFERIORITY_POINTS:
            verdict = "reproduced"
        else:
            verdict = "not reproduced"
        reason = (f"lcs closes {_closed(frame, 'lcs'):.0f}% of the gap, cfg_action "
                  f"{_closed(frame, 'cfg_action'):.0f}%; reproduced = the CI of lcs - cfg_action "
                  f"lies above -{NONINFERIORITY_POINTS:g} points, opposite = below 0; {gap_text}")
        out.append({**_claim(claim, "LCS matches CFG's command following in one pass",
                             f"{d['diff']:+.1f} points (lcs - cfg_action) over {d['n_routes']} "
                             "routes", ci, verdict, reason), **tag})
    else:
        out.append({**_claim(claim, "", "n/a", None, "not measured", "no lcs and cfg_action rows"),
                    **tag})
    return out + _ds_claims(frame, tag, gap_text)


def _ds_claims(frame: pd.DataFrame, tag: dict[str, str], context: str) -> list[dict[str, Any]]:
    """"VARIANT raises the Driving Score over no steering", per variant with paired rows;
    ``context`` is the reason given where the claim is not reproduced."""
    out = []
    summary = aggregate.summarize(frame.drop(columns=["label"]))
    for p in summary.get("paired", []):
        if p["variant"] in PAPER_DS_GAIN and p["reference"] == "none":
            ci = p.get("ds_ci")
            verdict = diff_verdict(ci)
            out.append({**_claim(f"{p['variant']} raises the Driving Score over no steering",
                                 PAPER_DS_GAIN[p["variant"]], f"{p['ds_diff']:+.2f} DS over "
                                 f"{p['n_routes']} routes", ci, verdict,
                                 "as claimed" if verdict == "reproduced" else context), **tag})
    return out


def cell_counts(frames: dict[tuple[str, str], pd.DataFrame], variant: str
                ) -> dict[tuple[str, str, str], dict[str, pd.DataFrame]]:
    """Per (policy, suite, command) with a ``variant``, none and expert row: the per-route
    conflict counts of the three."""
    out = {}
    for (policy, suite), frame in frames.items():
        if not {variant, "none", EXPERT_LABEL} <= set(frame["label"]):
            continue
        for c in DECISION_NAMES:
            out[(policy, suite, c)] = {k: route_counts(frame, lab, "conflict", c) for k, lab in
                                       (("variant", variant), ("none", "none"),
                                        ("expert", EXPERT_LABEL))}
    return out


def mechanism_cells(frames: dict[tuple[str, str], pd.DataFrame], variant: str,
                    counts: dict | None = None) -> list[dict[str, Any]]:
    """Per (policy, suite, command): the gap (expert - none conflict adherence) and the gain
    (``variant`` - none); ``counts``: the :func:`cell_counts` of the frames, when already
    computed (the bootstrap resamples them in :func:`_resampled_slopes`)."""
    cells = []
    for (policy, suite, c), by in (counts or cell_counts(frames, variant)).items():
        cell = _gap_and_gain({k: (float(v["n"].sum()), float(v["ok"].sum()))
                              for k, v in by.items()})
        if cell is not None:
            cells.append({"policy": policy, "suite": suite, "command": c, **cell,
                          "n": int(by["none"]["n"].sum())})
    return cells


def _gap_and_gain(sums: dict[str, tuple[float, float]]) -> dict[str, float] | None:
    """A cell's gap (expert - none) and gain (variant - none) [points] from the (reached,
    made) conflict events of ``variant``, ``none`` and ``expert``; None when one of the three
    has fewer than MIN_CELL_EVENTS."""
    if min(n for n, _ in sums.values()) < MIN_CELL_EVENTS:
        return None
    r = {k: ok / n * 100.0 for k, (n, ok) in sums.items()}
    return {"gap": r["expert"] - r["none"], "gain": r["variant"] - r["none"]}


def _slope(cells: list[dict[str, Any]]) -> float:
    if len(cells) < 3:
        return float("nan")
    x = np.array([c["gap"] for c in cells])
    y = np.array([c["gain"] for c in cells])
    if np.ptp(x) == 0:
        return float("nan")
    return float(np.polyfit(x, y, 1)[0])


def _resampled_slopes(counts: dict, suite_routes: dict[str, np.ndarray],
                      rng: np.random.Generator, n_resamples: int) -> list[float]:
    """The slope of :func:`mechanism_cells` on ``n_resamples`` route resamples of each suite
    (the same draws as resampling the route ids; the per-route counts are summed with each
    route's multiplicity in the resample, which keeps 2,000 draws fast)."""
    cells = []
    for (_, suite, _), by in counts.items():
        if suite in suite_routes:
            ids = suite_routes[suite]
            cells.append((suite, {k: (v["n"].reindex(ids).fillna(0.0).to_numpy(float),
                                      v["ok"].reindex(ids).fillna(0.0).to_numpy(float))
                                  for k, v in by.items()}))
    slopes = []
    for _ in range(n_resamples):
        weight = {s: np.bincount(rng.integers(0, len(ids), len(ids)),
                                 minlength=len(ids)).astype(float)
                  for s, ids in suite_routes.items()}
        picked = [_gap_and_gain({k: (float(weight[suite] @ n), float(weight[suite] @ ok))
                                 for k, (n, ok) in arrays.items()}) for suite, arrays in cells]
        slopes.append(_slope([c for c in picked if c is not None]))
    return slopes


def mechanism_claim(frames: dict[tuple[str, str], pd.DataFrame], variant: str = "lcs",
                    seed: int = stats.BOOTSTRAP_SEED, n_resamples: int = stats.N_RESAMPLES
                    ) -> dict[str, Any]:
    """"Steering's adherence gain grows with the measured gap": the least-squares slope of the
    gain on the gap over the cells, CI from resampling the routes of each suite that has
    cells (in name order, so a suite without cells added to the study leaves the draws as
    they were)."""
    claim = f"{variant}: steering's adherence gain grows with the measured gap"
    counts = cell_counts(frames, variant)
    cells = mechanism_cells(frames, variant, counts=counts)
    slope = _slope(cells)
    tag = {"policy": ",".join(sorted({c["policy"] for c in cells})) or "-",
           "suite": ",".join(sorted({c["suite"] for c in cells})) or "-", "cells": cells}
    if not np.isfinite(slope):
        return {**_claim(claim, "collapse is what steering repairs", "n/a", None, "not measured",
                         f"{len(cells)} cells with >= {MIN_CELL_EVENTS} conflict events "
                         "(3 needed, with different gaps)"), **tag}
    suite_routes: dict[str, np.ndarray] = {}
    with_cells = {c["suite"] for c in cells}
    for (_, suite), frame in sorted(frames.items(), key=lambda kv: kv[0]):
        if suite not in with_cells:
            continue
        ids = np.array(sorted(set(frame["route_id"])))
        suite_routes[suite] = ids if suite not in suite_routes else \
            np.intersect1d(suite_routes[suite], ids)
    draws = _resampled_slopes(counts, suite_routes, np.random.default_rng(seed), n_resamples)
    draws = np.array([d for d in draws if np.isfinite(d)])
    ci = [float(v) for v in np.quantile(draws, [0.025, 0.975])] if draws.size else None
    verdict = diff_verdict(ci)
    ours = f"slope {slope:+.2f} points of gain per point of gap over {len(cells)} cells: " + \
        "; ".join(f"{c['policy']}/{c['suite']}/{c['command']} gap {c['gap']:.1f} gain "
                  f"{c['gain']:+.1f}" for c in cells)
    reason = {"reproduced": "as claimed",
              "opposite": "the gain falls as the gap grows across the cells",
              "not reproduced": f"the slope's 95% CI holds 0 over {len(cells)} cells: no trend "
                                "resolved"}.get(verdict, "no bootstrap slope")
    return {**_claim(claim, "collapse is what steering repairs (Sec. III)", ours, ci, verdict,
                     reason), **tag}


def _md_table(columns: list[str], rows: list[list[Any]]) -> str:
    lines = ["| " + " | ".join(columns) + " |", "|---" * len(columns) + "|"]
    lines += ["| " + " | ".join(str(c) for c in r) + " |" for r in rows]
    return "\n".join(lines)


def _fmt(v: Any, digits: int = 1) -> str:
    return "--" if v is None or (isinstance(v, float) and not np.isfinite(v)) else f"{v:.{digits}f}"


def build_study(suites: dict[str, list[str]], out: str | Path, flips: list[str] | None = None,
                policies: tuple[str, ...] = ("default", "imbalanced"),
                dropout: dict[float, list[str]] | None = None,
                tune: list[str] | None = None,
                tuned: tuple[str, list[str]] | None = None) -> dict[str, Any]:
    """Read the suites' results, write OUT/GAP.md, OUT/claims.json and OUT/gap.json,
    OUT/<suite>/results.csv (the combined rows, from which the study rebuilds alone) and
    OUT/<suite>/<policy>/tables/ (every table of the run report); with ``dropout`` (p_drop
    -> results files) also the dropout figure, OUT/dropout.png; with ``tune`` (results files
    of the tuning suite) the strengths tuned on held-apart routes (lcs_sumo.gap.tune), and
    with ``tuned`` (a suite of ``suites``, results files of the picked strengths there) how
    they drive there; returns gap.json's data."""
    import json

    from lcs_sumo.evaluate.store import atomic_write_json
    from lcs_sumo.report.tables import build_tables, to_markdown, write_tables

    out = Path(out)
    frames: dict[tuple[str, str], pd.DataFrame] = {}
    claims: list[dict[str, Any]] = []
    parts, numbers = [], {"suites": {}, "flip": []}
    for suite, paths in suites.items():
        df = load_results(paths)
        (out / suite).mkdir(parents=True, exist_ok=True)
        rows = out / suite / "results.csv"  # the combined rows: rebuild from them alone
        tmp = rows.with_suffix(".csv.tmp")
        df.to_csv(tmp, index=False)
        tmp.replace(rows)
        for policy in policies:
            if not (df["policy"].astype(str) == policy).any():
                continue
            frame = policy_frame(df, policy)
            frames[(policy, suite)] = frame
            raw = frame.drop(columns=["label"])
            summary = aggregate.summarize(raw)
            write_tables(raw, summary, out / suite / policy)
            tables = {t.name: t for t in build_tables(raw, summary)}
            gap = tables["gap"].raw.set_index("variant") if "gap" in tables else None
            speed = speed_table(frame, gap)
            claims += gap_claims(frame, policy, suite)
            numbers["suites"].setdefault(suite, {})[policy] = {
                "variants": summary["variants"], "tasks": summary["tasks"],
                "complete": summary["complete"], "speed": speed,
                "gap": tables["gap"].raw.to_dict("records") if "gap" in tables else []}
            parts.append(f"## {policy} on {suite}\n")
            for name in ("main", "latency", "gap"):
                if name in tables:
                    parts.append(to_markdown(tables[name], summary))
            if speed:
                parts.append("**Manoeuvre or speed: the paper's LCS beside LCS without its "
                             "speed signal**\n\n" + _md_table(
                                 ["Method", "Conflict [%]", "Control [%]", "Blocked [% of tasks]",
                                  "DS", "Efficiency", "Seeds", "Tasks"],
                                 [[r["label"], _fmt(r["conflict"]), _fmt(r["control"]),
                                   _fmt(r["blocked_pct"]), _fmt(r["ds"], 2),
                                   _fmt(r["efficiency"]), ", ".join(map(str, r["seeds"])),
                                   r["n_tasks"]] for r in speed]) + "\n")
    for variant in ("lcs", "cfg_action"):
        claims.append(mechanism_claim(frames, variant))
    for path in flips or []:
        if not Path(path).is_file():
            raise InputFileError(f"expected a flip report (python -m lcs_sumo.gap flip --json), "
                                 f"got missing '{path}'")
        numbers["flip"].append(json.loads(Path(path).read_text()))
    if dropout:
        pts, table = write_dropout(dropout, out)
        numbers["dropout"] = pts.to_dict("records")
        parts.append("## Dropout ratio (the paper's Fig. 2, left; `dropout.png`)\n\nOne "
                     "policy per training p_drop, same data and recipe otherwise; DS and SR "
                     "mean ± std over seeds.\n\n" + table + "\n")
    if tune:
        from lcs_sumo.gap.tune import write_tune

        evaluated = None
        if tuned:
            if tuned[0] not in suites:
                raise InputFileError(f"expected --tuned SUITE=CSV with a suite given in "
                                     f"--suite, got '{tuned[0]}'")
            evaluated = (tuned[0], load_results(suites[tuned[0]]), tuned[1])
        numbers["tune"], table = write_tune(tune, out, evaluated)
        parts.append("## Steering strengths tuned on held-apart routes\n\n" + table)
    if numbers["flip"]:
        from lcs_sumo.gap.flip import format_flip

        parts.append("## Open-loop collapse meters (flip test and command sensitivity)\n\n" +
                     "\n\n".join(format_flip(r) for r in numbers["flip"]) + "\n")
    from lcs_sumo.study.claims import claims_markdown

    header = ("# Claims of the gap study, per policy and suite\n\nVerdicts: a difference is "
              "reproduced when its 95% CI lies above 0, opposite when below; \"at least as well "
              f"as CFG\" is reproduced when the CI of lcs - cfg_action lies above "
              f"-{NONINFERIORITY_POINTS:g} points.")
    rows = [{k: v for k, v in c.items() if k != "cells"} for c in claims]
    text = claims_markdown([{**c, "claim": f"[{c['policy']} / {c['suite']}] {c['claim']}"}
                            for c in rows], header)
    out.mkdir(parents=True, exist_ok=True)
    (out / "GAP.md").write_text("# The gap study\n\n" + "\n\n".join(parts) + "\n\n" + text,
                                encoding="utf-8")
    atomic_write_json(out / "claims.json", claims)
    atomic_write_json(out / "gap.json", aggregate._clean(numbers))
    return numbers


#: The dropout figure's variants (the paper's Fig. 2, left): no steering and the two it compares.
DROPOUT_VARIANTS = ("none", "cfg_action", "lcs")


def dropout_rows(runs: dict[float, list[str]]) -> pd.DataFrame:
    """The rows behind the dropout figure: ``runs`` maps each training p_drop to the
    results.csv files of the policy trained with it (one policy per p_drop); the expert's rows
    and variants outside DROPOUT_VARIANTS are left out, and so are rows that a parameter sets
    apart from their variant's others (``lcs:centroids=speed`` beside ``lcs``); a ``p_drop``
    column is added."""
    if not runs:
        raise InputFileError("expected at least one --dropout P=CSV, got none")
    frames = []
    for p_drop, paths in sorted(runs.items()):
        df = load_results(paths)
        df = df[df["policy"].astype(str) != EXPERT]
        df = df[aggregate.variant_labels(df).isin(DROPOUT_VARIANTS)]  # not lcs[centroids=...]
        if df["policy"].nunique() > 1:
            raise InputFileError(f"expected the rows of one policy for --dropout {p_drop:g}, "
                                 f"got {sorted(df['policy'].astype(str).unique())}")
        frames.append(df.assign(p_drop=float(p_drop)))
    df = pd.concat(frames, ignore_index=True)
    df["success"] = pd.to_numeric(df["success"], errors="coerce").fillna(0.0)
    return df


def dropout_points(df: pd.DataFrame) -> pd.DataFrame:
    """The paper's dropout figure as numbers (``dropout_rows`` in): per p_drop and variant,
    DS and SR (mean ± std over seeds) and conflict/control adherence [%] over reached events."""
    from lcs_sumo.report.plots import sweep_points

    pts = sweep_points(df, "p_drop")
    for kind in ("conflict", "control"):
        sums = df.groupby(["variant", "p_drop"])[[f"{kind}_n", f"{kind}_ok"]].sum()
        share = (sums[f"{kind}_ok"] / sums[f"{kind}_n"].where(sums[f"{kind}_n"] > 0) * 100.0)
        pts = pts.merge(share.rename(kind).reset_index(), on=["variant", "p_drop"], how="left")
    tasks = df.groupby(["variant", "p_drop"]).size().rename("tasks").reset_index()
    pts = pts.merge(tasks, on=["variant", "p_drop"], how="left")
    pts["_order"] = pts["variant"].map({v: k for k, v in enumerate(DROPOUT_VARIANTS)})
    return pts.sort_values(["_order", "p_drop"]).drop(columns="_order").reset_index(drop=True)


def write_dropout(runs: dict[float, list[str]], out: str | Path) -> tuple[pd.DataFrame, str]:
    """OUT/dropout.png (DS and SR against p_drop, one line per variant, std over seeds),
    OUT/dropout/p<P>.csv (its rows) and the figure's numbers as a markdown table."""
    from lcs_sumo.report.plots import plot_sweep
    from lcs_sumo.report.tables import display_name

    rows = dropout_rows(runs)
    pts = dropout_points(rows)
    plot_sweep(rows, "p_drop", Path(out) / "dropout.png")
    (Path(out) / "dropout").mkdir(parents=True, exist_ok=True)
    for p_drop, sub in rows.groupby("p_drop"):  # the rows, from which the figure rebuilds alone
        sub.drop(columns="p_drop").to_csv(Path(out) / "dropout" / f"p{p_drop:g}.csv", index=False)
    table = _md_table(["Method", "p_drop", "DS", "SR [%]", "Conflict [%]", "Control [%]",
                       "Seeds", "Tasks"],
                      [[display_name(r["variant"]), f"{r['p_drop']:g}",
                        f"{_fmt(r['ds'], 2)} ± {_fmt(r['ds_std'], 2)}",
                        f"{_fmt(r['sr'])} ± {_fmt(r['sr_std'])}", _fmt(r["conflict"]),
                        _fmt(r["control"]), int(r["n_seeds"]), int(r["tasks"])]
                       for r in pts.to_dict("records")])
    return pts, table
