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


def plot_adherence(df: pd.DataFrame, out_path) -> Path:
    """Grouped bars: adherence [%] per command, one bar per variant."""
    t = aggregate.command_adherence_table(_frame(df))
    fig = Figure(figsize=(9, 4))
    ax = fig.add_subplot(1, 1, 1)
    n = max(len(t), 1)
    width = 0.8 / n
    x = np.arange(len(CMD_NAMES))
    for i, (_, r) in enumerate(t.iterrows()):
        vals = np.array([r[c] for c in CMD_NAMES], dtype=float)
        ax.bar(x + (i - (n - 1) / 2) * width, np.nan_to_num(vals), width, label=str(r["label"]))
    ax.set_xticks(x, [c.replace("CHANGELANE", "CL_") for c in CMD_NAMES])
    ax.set_ylabel("adherence [%]")
    ax.set_ylim(0, 105)
    ax.set_title("Command adherence per command")
    if len(t):
        ax.legend(fontsize=8)
    return _save(fig, out_path)


def plot_confusion(matrix: np.ndarray, title: str, out_path) -> Path:
    """Commanded (rows) vs executed (columns) counts, annotated."""
    m = np.asarray(matrix)
    if m.shape != (len(CONFUSION_ROWS), len(CONFUSION_COLUMNS)):
        raise MetricInputError(f"expected a {(len(CONFUSION_ROWS), len(CONFUSION_COLUMNS))} matrix, got {m.shape}")
    fig = Figure(figsize=(7, 5))
    ax = fig.add_subplot(1, 1, 1)
    im = ax.imshow(m, cmap="Blues")
    fig.colorbar(im, ax=ax)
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
    return [plot_confusion(m, f"Commanded vs executed: {lab}", Path(out_dir) / f"confusion_{_slug(lab)}.png")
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
    pts = sweep_points(df, param)
    fig = Figure(figsize=(9, 3.6))
    for k, (metric, name) in enumerate((("ds", "DS"), ("sr", "SR [%]"))):
        ax = fig.add_subplot(1, 2, k + 1)
        for variant, g in pts.groupby("variant", sort=False):
            g = g.sort_values(param)
            ax.errorbar(g[param], g[metric], yerr=g[metric + "_std"], marker="o", capsize=3, label=str(variant))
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
    frame = aggregate.complete_frame(df)
    written = [plot_adherence(frame, out / "adherence.png"), *plot_confusions(frame, out)]
    for c in (c for c in df.columns if c.startswith(PARAM_PREFIX)):
        values = pd.to_numeric(df[c], errors="coerce").dropna().unique()
        if len(values) > 1:
            written.append(plot_sweep(df, c[len(PARAM_PREFIX):], out / f"sweep_{_slug(c[len(PARAM_PREFIX):])}.png"))
    return written
