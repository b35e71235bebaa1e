"""DS per route of each variant against no steering, and the routes steering broke or fixed.

The paired differences table gives the mean change and its CI; this shows where it comes
from: one point per route (mean over seeds), and the routes whose outcome flipped. A route
*succeeds* for a variant when it succeeded on most of its seeds; steering *broke* a route
that succeeds without steering and not with the variant, and *fixed* the reverse.
"""

from __future__ import annotations

from pathlib import Path

import pandas as pd
from matplotlib.figure import Figure

from lcs_sumo.metrics.aggregate import POLICY_LABELS, order_labels

REFERENCE = "none"
#: Point colours of the scatter, by change.
COLOURS = {"broke": "#c0392b", "fixed": "#1e8449", "same outcome": "#7f8c8d"}


def compared_labels(frame: pd.DataFrame) -> list[str]:
    """Labels compared with no steering: every one but the reference and the expert's."""
    skip = {REFERENCE, *POLICY_LABELS.values()}
    return [lab for lab in order_labels(frame["label"]) if lab not in skip]


def route_outcomes(frame: pd.DataFrame) -> pd.DataFrame:
    """One row per (label, route) shared with the reference: ``ds_ref``, ``ds`` (means over
    seeds), ``ok_ref``, ``ok`` (succeeded on most seeds) and ``change``."""
    if "label" not in frame or REFERENCE not in set(frame["label"]):
        return pd.DataFrame(columns=["label", "route_id", "ds_ref", "ds", "ok_ref", "ok", "change"])
    per = frame.groupby(["label", "route_id"]).agg(ds=("ds", "mean"), sr=("success", "mean"))
    ref = per.loc[REFERENCE]
    rows = []
    for lab in compared_labels(frame):
        mine = per.loc[lab] if lab in per.index.get_level_values(0) else per.iloc[0:0]
        for route in sorted(set(mine.index) & set(ref.index)):
            ok_ref, ok = bool(ref.loc[route, "sr"] > 0.5), bool(mine.loc[route, "sr"] > 0.5)
            change = "broke" if ok_ref and not ok else "fixed" if ok and not ok_ref else "same outcome"
            rows.append({"label": lab, "route_id": route, "ds_ref": float(ref.loc[route, "ds"]),
                         "ds": float(mine.loc[route, "ds"]), "ok_ref": ok_ref, "ok": ok,
                         "change": change})
    return pd.DataFrame(rows, columns=["label", "route_id", "ds_ref", "ds", "ok_ref", "ok", "change"])


def plot_paired_ds(outcomes: pd.DataFrame, out_path, display=str) -> Path | None:
    """One scatter per compared label: DS with no steering (x) against DS with it (y), the
    diagonal, and the broke / fixed routes coloured; None when nothing is compared."""
    from lcs_sumo.report.plots import _save

    labels = list(dict.fromkeys(outcomes["label"]))
    if not labels:
        return None
    cols = min(3, len(labels))
    rows = -(-len(labels) // cols)
    fig = Figure(figsize=(4.2 * cols, 4.2 * rows))
    for k, lab in enumerate(labels):
        ax = fig.add_subplot(rows, cols, k + 1)
        sub = outcomes[outcomes["label"] == lab]
        for change, colour in COLOURS.items():
            pts = sub[sub["change"] == change]
            ax.scatter(pts["ds_ref"], pts["ds"], s=14, c=colour, alpha=0.8,
                       label=f"{change} ({len(pts)})")
        ax.plot([0, 100], [0, 100], ls="--", lw=1, c="#333", label="equal DS")
        ax.set_xlim(-3, 103)
        ax.set_ylim(-3, 103)
        ax.set_aspect("equal")
        ax.set_xlabel(f"DS, {display(REFERENCE)}")
        ax.set_ylabel(f"DS, {display(lab)}")
        ax.set_title(f"{display(lab)}: {len(sub)} routes", fontsize=10)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.16), ncol=2)
    fig.suptitle("DS per route against no steering (mean over seeds)")
    return _save(fig, out_path)
