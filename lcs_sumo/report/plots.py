"""PNG figures from a results table: adherence bars, confusion matrices, parameter sweeps.

Figures are drawn on ``matplotlib.figure.Figure`` with the Agg canvas (no pyplot state).
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pandas as pd
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from lcs_sumo.metrics import aggregate
from lcs_sumo.metrics.adherence import CONFUSION_COLUMNS, CONFUSION_ROWS
from lcs_sumo.metrics.aggregate import CMD_NAMES, PARAM_PREFIX
from lcs_sumo.core.errors import MetricInputError


def _save(fig: Figure, out_path) -> Path:
    out = Path(out_path)
    out.parent.mkdir(parents=True, exist_ok=True)
    FigureCanvasAgg(fig)
    fig.savefig(out, dpi=120, bbox_inches="tight")
    return out


def _frame(df: pd.DataFrame) -> pd.DataFrame:
    return df if "label" in df.columns else aggregate.complete_frame(df)


def adherence_points(frame: pd.DataFrame) -> pd.DataFrame:
    """Per label and command: adherence [%] pooled over routes and seeds, its 95% bootstrap
    CI over routes, the reached events ``n`` and the routes; nan where none was reached."""
    from lcs_sumo.metrics import stats

    rows = []
    for lab in aggregate.order_labels(frame["label"]):
        sub = frame[frame["label"] == lab]
        for c in CMD_NAMES:
            cols = [f"ev_{c}_n", f"ev_{c}_ok"]
            per = (sub.groupby("route_id")[cols].sum() if all(k in sub for k in cols)
                   else pd.DataFrame(columns=cols, dtype=float))
            n, ok = float(per[cols[0]].sum()), float(per[cols[1]].sum())
            lo, hi = stats.bootstrap_ratio_ci(per[cols[1]], per[cols[0]]) if n else (np.nan, np.nan)
            rows.append({"label": lab, "command": c, "adherence": ok / n * 100.0 if n else np.nan,
                         "ci_lo": lo * 100.0, "ci_hi": hi * 100.0, "n": int(n),
                         "routes": int((per[cols[0]] > 0).sum())})
    return pd.DataFrame(rows)


def plot_adherence(df: pd.DataFrame, out_path) -> Path:
    """Grouped bars: adherence [%] per command, one bar per variant (the tables' names), with
    95% CIs over routes and each bar's reached events n; a command a variant never reached
    is a hatched "not reached" bar, not a 0%."""
    from lcs_sumo.report.tables import display_name, few_routes_note

    pts = adherence_points(_frame(df))
    labels = list(dict.fromkeys(pts["label"])) if len(pts) else []
    fig = Figure(figsize=(12, 4.8))
    ax = fig.add_subplot(1, 1, 1)
    n = max(len(labels), 1)
    width = 0.8 / n
    x = np.arange(len(CMD_NAMES))
    colours = [f"C{i}" for i in range(10)]
    for i, lab in enumerate(labels):
        sub = pts[pts["label"] == lab].set_index("command").loc[list(CMD_NAMES)]
        pos = x + (i - (n - 1) / 2) * width
        vals = sub["adherence"].to_numpy(dtype=float)
        reached = np.isfinite(vals)
        err = np.vstack([vals - sub["ci_lo"].to_numpy(float), sub["ci_hi"].to_numpy(float) - vals])
        ax.bar(pos[reached], vals[reached], width, color=colours[i % 10], label=display_name(lab),
               yerr=err[:, reached], capsize=2, error_kw={"lw": 0.8})
        for px_, v, k in zip(pos[reached], vals[reached], sub["n"].to_numpy()[reached]):
            ax.text(px_, 2, f"n={k}", rotation=90, ha="center", va="bottom", fontsize=6,
                    color="white")
        for px_ in pos[~reached]:
            ax.bar(px_, 100, width, fill=False, hatch="//", edgecolor=colours[i % 10], lw=0.5)
            ax.text(px_, 50, "not reached", rotation=90, ha="center", va="center", fontsize=6)
    ax.set_xticks(x, list(CMD_NAMES), fontsize=8)
    ax.set_ylabel("adherence [%]")
    ax.set_ylim(0, 105)
    routes = int(pts["routes"][pts["n"] > 0].min()) if (pts["n"] > 0).any() else 0
    note = few_routes_note(routes)
    ax.set_title("Command adherence per command (95% bootstrap CI over routes; n = reached "
                 "events)" + (f"\n{note}" if note else ""), fontsize=9)
    if labels:
        ax.legend(fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.08), ncol=min(n, 5))
    return _save(fig, out_path)


def plot_confusion(matrix: np.ndarray, title: str, out_path) -> Path:
    """Commanded (rows) vs executed (columns) counts, annotated; the colour bar ticks are
    whole counts."""
    from matplotlib.ticker import MaxNLocator

    m = np.asarray(matrix)
    if m.shape != (len(CONFUSION_ROWS), len(CONFUSION_COLUMNS)):
        raise MetricInputError(f"expected a {(len(CONFUSION_ROWS), len(CONFUSION_COLUMNS))} matrix, got {m.shape}")
    fig = Figure(figsize=(7, 5))
    ax = fig.add_subplot(1, 1, 1)
    im = ax.imshow(m, cmap="Blues", vmin=0, vmax=max(int(m.max()) if m.size else 0, 1))
    bar = fig.colorbar(im, ax=ax, ticks=MaxNLocator(integer=True))
    bar.set_label("events")
    ax.set_xticks(range(m.shape[1]), CONFUSION_COLUMNS, rotation=45, ha="right", fontsize=8)
    ax.set_yticks(range(m.shape[0]), CONFUSION_ROWS, fontsize=8)
    ax.set_xlabel("executed")
    ax.set_ylabel("commanded")
    ax.set_title(title)
    top = m.max() if m.size else 0
    for (i, j), v in np.ndenumerate(m):
        ax.text(j, i, str(v), ha="center", va="center", fontsize=7,
                color="white" if top and v > top / 2 else "black")
    return _save(fig, out_path)


def _slug(s: str) -> str:
    return re.sub(r"[^A-Za-z0-9_.=-]+", "_", s).strip("_") or "variant"


def plot_confusions(df: pd.DataFrame, out_dir) -> list[Path]:
    """One ``confusion_<variant>.png`` per variant label."""
    from lcs_sumo.report.tables import display_name

    return [plot_confusion(m, f"Commanded vs executed: {display_name(lab)}",
                           Path(out_dir) / f"confusion_{_slug(lab)}.png")
            for lab, m in aggregate.confusion_by_label(_frame(df)).items()]


def _param_column(df: pd.DataFrame, param: str) -> str:
    for c in (param, PARAM_PREFIX + param):
        if c in df.columns:
            return c
    raise MetricInputError(f"expected a column {param!r} or {PARAM_PREFIX + param!r}, got {df.columns.tolist()}")


def sweep_points(df: pd.DataFrame, param: str) -> pd.DataFrame:
    """Per variant and param value: DS and SR mean ± std over seeds (results rows in)."""
    col = _param_column(df, param)
    f = df.copy()
    f["_value"] = pd.to_numeric(f[col], errors="coerce")
    if f["_value"].isna().all():
        raise MetricInputError(f"expected numeric values in {col!r}, got {f[col].unique()[:5].tolist()}")
    if "success" not in f and "sr" in f:
        f["success"] = f["sr"] / 100.0
    f["_variant"] = f["variant"] if "variant" in f else "all"
    if "seed" not in f:
        f["seed"] = 0
    seed = f.groupby(["_variant", "_value", "seed"]).agg(ds=("ds", "mean"), sr=("success", "mean")).reset_index()
    seed["sr"] *= 100.0
    g = seed.groupby(["_variant", "_value"])
    out = g.agg(ds=("ds", "mean"), ds_std=("ds", "std"), sr=("sr", "mean"), sr_std=("sr", "std"),
                n_seeds=("seed", "nunique")).reset_index().fillna({"ds_std": 0.0, "sr_std": 0.0})
    return out.rename(columns={"_variant": "variant", "_value": param})


def plot_sweep(df: pd.DataFrame, param: str, out_path) -> Path:
    """DS and SR against ``param`` (column ``param`` or ``param_<param>``), error bars = std over seeds."""
    from lcs_sumo.report.tables import display_name

    pts = sweep_points(df, param)
    fig = Figure(figsize=(9, 3.6))
    for k, (metric, name) in enumerate((("ds", "DS"), ("sr", "SR [%]"))):
        ax = fig.add_subplot(1, 2, k + 1)
        for variant, g in pts.groupby("variant", sort=False):
            g = g.sort_values(param)
            ax.errorbar(g[param], g[metric], yerr=g[metric + "_std"], marker="o", capsize=3, label=display_name(str(variant)))
        ax.set_xlabel(param)
        ax.set_ylabel(name)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle(f"Sweep over {param}")
    return _save(fig, out_path)


def write_plots(df: pd.DataFrame, out_dir) -> list[Path]:
    """Write ``out_dir/plots/``: adherence bars, confusions, and a sweep per varying param."""
    out = Path(out_dir) / "plots"
    if df.empty:
        return []
    from lcs_sumo.report.paired import plot_paired_ds, route_outcomes
    from lcs_sumo.report.tables import display_name

    frame = aggregate.complete_frame(df)
    written = [plot_adherence(frame, out / "adherence.png"), *plot_confusions(frame, out)]
    paired = plot_paired_ds(route_outcomes(frame), out / "paired_ds.png", display_name)
    written += [paired] if paired else []
    for c in (c for c in df.columns if c.startswith(PARAM_PREFIX)):
        values = pd.to_numeric(df[c], errors="coerce").dropna().unique()
        if len(values) > 1:
            written.append(plot_sweep(df, c[len(PARAM_PREFIX):], out / f"sweep_{_slug(c[len(PARAM_PREFIX):])}.png"))
    return written
