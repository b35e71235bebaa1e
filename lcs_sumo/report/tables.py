"""The paper's tables from a results DataFrame and its summary, as Markdown, LaTeX and CSV.

Each builder returns a :class:`Table` (display cells + a numeric frame for CSV) or None when
the data holds nothing for it. Cells show mean ± std over training seeds (just the mean for
one seed). An incomplete suite gets a visible ``INCOMPLETE: x of y tasks`` header in every
format.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from lcs_sumo.metrics import aggregate
from lcs_sumo.metrics.aggregate import ABILITIES, CMD_NAMES, order_labels

#: Method names as the paper prints them.
DISPLAY: dict[str, str] = {
    "none": "No steering (SimLingo-style)", "cfg_action": "Action-Space CFG",
    "cfg_latent": "Latent-Space CFG", "lcs": "LCS", "lcs_uncond": "LCS, unconditional base",
    "lcs_path": "LCS, path queries only",
}
DEFAULT_GAMMA = 0.1  # lcs / lcs_uncond default (the paper's; docs/DESIGN.md, Steering)
#: Where the comfort signals come from (the trace's accel_lon / accel_lat / yaw_rate).
COMFORT_SIGNAL = ("comfort signals: motion-model acceleration and yaw rate (lateral = speed × "
                  "yaw rate), not differentiated positions")


@dataclass(frozen=True)
class MeanStd:
    mean: float | None
    std: float | None = None
    n: int = 1
    digits: int = 2


@dataclass(frozen=True)
class Diff:
    diff: float | None
    lo: float | None
    hi: float | None


@dataclass
class Table:
    name: str
    title: str
    columns: list[str]
    rows: list[list[Any]]
    raw: pd.DataFrame
    notes: list[str] = field(default_factory=list)


def display_name(label: str) -> str:
    base, _, rest = label.partition("[")
    return DISPLAY.get(base, base) + (f" [{rest}" if rest else "")


def _num(v) -> float | None:
    if v is None:
        return None
    v = float(v)
    return v if np.isfinite(v) else None


def format_cell(cell: Any, tex: bool) -> str:
    """One table cell as text: a MeanStd as "m ± s", a Diff with its CI, "--" when missing
    (``tex``: LaTeX's $\\pm$)."""
    pm = "$\\pm$" if tex else " ± "
    if isinstance(cell, MeanStd):
        if _num(cell.mean) is None:
            return "--"
        s = f"{cell.mean:.{cell.digits}f}"
        if cell.n > 1 and _num(cell.std) is not None:
            s += f"{pm}{cell.std:.{cell.digits}f}"
        return s
    if isinstance(cell, Diff):
        if _num(cell.diff) is None:
            return "--"
        ci = f"[{cell.lo:+.2f}, {cell.hi:+.2f}]" if _num(cell.lo) is not None else ""
        return f"{cell.diff:+.2f} {ci}".strip()
    if isinstance(cell, float):
        return "--" if not np.isfinite(cell) else f"{cell:.2f}"
    return _tex_escape(str(cell)) if tex else str(cell)


def _tex_escape(s: str) -> str:
    for a, b in (("\\", "\\textbackslash{}"), ("&", "\\&"), ("%", "\\%"), ("$", "\\$"), ("#", "\\#"),
                 ("_", "\\_"), ("{", "\\{"), ("}", "\\}"), ("~", "\\~{}"), ("^", "\\^{}")):
        s = s.replace(a, b) if a != "\\" else s.replace(a, "\x00")
    s = s.replace("\x00", "\\textbackslash{}")
    for a, b in (("↑", "$\\uparrow$"), ("↓", "$\\downarrow$"), ("±", "$\\pm$"), ("γ", "$\\gamma$"),
                 ("Δ", "$\\Delta$"), ("<-", "$\\leftarrow$")):
        s = s.replace(a, b)
    return s


def incomplete_header(summary: dict) -> str | None:
    if summary.get("complete", True):
        return None
    return f"INCOMPLETE: {summary.get('tasks')} of {summary.get('tasks_expected')} tasks"


def to_markdown(table: Table, summary: dict | None = None) -> str:
    lines = []
    head = incomplete_header(summary or {})
    if head:
        lines += [f"**{head}**", ""]
    lines += [f"**{table.title}**", ""]
    lines.append("| " + " | ".join(table.columns) + " |")
    lines.append("|" + "|".join(["---"] + [":---:"] * (len(table.columns) - 1)) + "|")
    for row in table.rows:
        lines.append("| " + " | ".join(format_cell(c, False) for c in row) + " |")
    lines += [""] + [f"_{n}_" for n in table.notes]
    return "\n".join(lines).rstrip() + "\n"


def to_latex(table: Table, summary: dict | None = None) -> str:
    head = incomplete_header(summary or {})
    caption = (f"\\textbf{{{head}.}} " if head else "") + _tex_escape(table.title)
    cols = "l" + "c" * (len(table.columns) - 1)
    out = [f"% {head}" if head else "% complete suite", "\\begin{table}[t]", "\\centering", "\\small",
           f"\\caption{{{caption}}}", f"\\label{{tab:{table.name}}}", f"\\begin{{tabular}}{{{cols}}}",
           "\\toprule", " & ".join(_tex_escape(c) for c in table.columns) + " \\\\", "\\midrule"]
    out += [" & ".join(format_cell(c, True) for c in row) + " \\\\" for row in table.rows]
    out += ["\\bottomrule", "\\end{tabular}", "\\end{table}"]
    return "\n".join(out) + "\n"


def to_csv(table: Table, summary: dict | None = None) -> str:
    head = incomplete_header(summary or {})
    body = table.raw.to_csv(index=False)
    return (f"# {head}\n" if head else "") + body


def _ms(v: dict, m: str, digits: int = 2) -> MeanStd:
    return MeanStd(_num(v.get(m)), _num(v.get(m + "_std")), int(v.get("n_seeds") or 1), digits)


def _ordered(variants: dict) -> list[tuple[str, dict]]:
    """Paper order regardless of the JSON writer's key order."""
    return [(lab, variants[lab]) for lab in order_labels(variants)]


def main_table(summary: dict) -> Table | None:
    variants = summary.get("variants", {})
    if not variants:
        return None
    mode = summary.get("comfort_mode") or "physical"
    cols = ["Method", "DS ↑", "SR ↑", "Efficiency ↑", "Comfortness ↑"]
    rows, raw = [], []
    for lab, v in _ordered(variants):
        rows.append([display_name(lab)] + [_ms(v, m) for m in ("ds", "sr", "efficiency", "comfort")])
        raw.append({"variant": lab, **{k: v.get(k) for k in ("ds", "ds_std", "sr", "sr_std", "efficiency",
                    "efficiency_std", "comfort", "comfort_std", "n_seeds", "n_routes")}, "comfort_mode": mode})
    return Table("main", f"Closed-loop results (mean ± std over training seeds; comfort mode: {mode}; "
                 f"{COMFORT_SIGNAL})", cols, rows, pd.DataFrame(raw))


def latency_table(summary: dict) -> Table | None:
    variants = summary.get("variants", {})
    if not variants:
        return None
    rows, raw = [], []
    for lab, v in _ordered(variants):
        rows.append([display_name(lab), _ms(v, "ds"), _ms(v, "sr"), _ms(v, "latency_ms")])
        raw.append({"variant": lab, **{k: v.get(k) for k in ("ds", "ds_std", "sr", "sr_std", "latency_ms",
                                                              "latency_ms_std")}})
    return Table("latency", "DS, SR and per-decision latency [ms] (observation in, waypoints out)",
                 ["Method", "DS ↑", "SR ↑", "Latency [ms] ↓"], rows, pd.DataFrame(raw))


def adherence_table(frame: pd.DataFrame) -> Table | None:
    t = aggregate.command_adherence_table(frame)
    if t.empty:
        return None
    rows = [[display_name(r["label"])] + [f"{r[c]:.1f} ({r[c + '_n']})" if np.isfinite(r[c]) else "--"
                                          for c in CMD_NAMES] for _, r in t.iterrows()]
    return Table("adherence", "Command adherence [%] per command (reached events in brackets)",
                 ["Method", *CMD_NAMES], rows, t.rename(columns={"label": "variant"}))


def _pct(value: float, n: int | None = None) -> str:
    if not np.isfinite(value):
        return "--"
    return f"{value:.1f}" + ("" if n is None else f" ({n})")


def gap_table(frame: pd.DataFrame) -> Table | None:
    """The command-following gap: adherence on conflict events (the command fights the
    approach's manoeuvre prior) beside control events, per command, and DS by route kind."""
    t = aggregate.conflict_breakdown(frame)
    if t.empty or not (t["conflict_n"] > 0).any():
        return None
    cols = ["Method", "Conflict [%] (95% CI)", "Control [%] (95% CI)",
            *(f"Conflict {c}" for c in aggregate.adherence.DECISION_NAMES),
            "DS, routes with conflict", "DS, other routes"]
    rows = []
    for _, r in t.iterrows():
        ci = {k: (f"{_pct(r[k])} [{r[k + '_lo']:.1f}, {r[k + '_hi']:.1f}] ({int(r[k + '_n'])})"
                  if np.isfinite(r[k]) else "--") for k in aggregate.EVENT_KINDS}
        rows.append([display_name(r["label"]), ci["conflict"], ci["control"],
                     *(_pct(r[f"conflict_{c}"], int(r[f"conflict_{c}_n"]))
                       for c in aggregate.adherence.DECISION_NAMES),
                     _pct(r["ds_conflict_routes"]) + f" ({int(r['n_conflict_routes'])} routes)",
                     _pct(r["ds_other_routes"]) + f" ({int(r['n_other_routes'])} routes)"])
    tab = Table("gap", "Command-following gap: adherence [%] on conflict and control events "
                "(reached events in brackets; 95% CI resamples routes)", cols, rows,
                t.rename(columns={"label": "variant"}))
    tab.notes.append("A conflict event's command has a manoeuvre prior under 0.2 from the ego's "
                     "approach lane (docs/METRICS.md, Conflict and control events); every other "
                     "decision event is a control event.")
    return tab


def _pivot_table(name: str, title: str, br: pd.DataFrame, key: str, keys: list[str],
                 metrics: list[str], key_names: dict[str, str] | None = None) -> Table | None:
    if br.empty:
        return None
    key_names = key_names or {}
    cols = ["Method"] + [f"{key_names.get(k, k)} {m.upper()}" for k in keys for m in metrics]
    rows = []
    idx = br.set_index(["label", key])
    for lab in order_labels(br["label"]):
        row: list[Any] = [display_name(lab)]
        for k in keys:
            for m in metrics:
                if (lab, k) in idx.index:
                    r = idx.loc[(lab, k)]
                    row.append(MeanStd(_num(r[m]), _num(r[m + "_std"]), int(r["n_seeds"])))
                else:
                    row.append("--")
        rows.append(row)
    raw = br.rename(columns={"label": "variant"})
    return Table(name, title, cols, rows, raw)


def abilities_table(frame: pd.DataFrame) -> Table | None:
    br = aggregate.ability_breakdown(frame)
    if br.empty:
        return None
    keys = [a for a in ABILITIES if a in set(br["ability"])]
    mapping = "; ".join(f"{a} <- {', '.join(t)}" for a, t in ABILITIES.items())
    t = _pivot_table("abilities", "Bench2Drive abilities: success rate [%] of each ability's routes",
                     br, "ability", keys, ["sr"])
    t.columns = ["Method"] + keys
    t.notes.append(f"Scenario tags per ability: {mapping}")
    return t


def town_split_table(frame: pd.DataFrame) -> Table | None:
    br = aggregate.town_split_breakdown(frame)
    keys = [k for k in ("seen", "held_out") if not br.empty and k in set(br["split"])]
    return _pivot_table("towns", "Seen vs held-out towns", br, "split", keys, ["ds", "sr"],
                        {"seen": "Seen", "held_out": "Held-out"}) if keys else None


def scenario_table(frame: pd.DataFrame) -> Table | None:
    br = aggregate.scenario_breakdown(frame)
    if br.empty:
        return None
    rows = []
    for lab in order_labels(br["label"]):
        for _, r in br[br["label"] == lab].sort_values("scenario").iterrows():
            n = int(r["n_seeds"])
            rows.append([display_name(lab), str(r["scenario"]), int(r["n_routes"]),
                         MeanStd(_num(r["ds"]), _num(r["ds_std"]), n), MeanStd(_num(r["sr"]), _num(r["sr_std"]), n)])
    return Table("scenarios", "Scenario breakdown", ["Method", "Scenario", "Routes", "DS ↑", "SR ↑"], rows,
                 br.rename(columns={"label": "variant"}))


def ablation_table(frame: pd.DataFrame) -> Table | None:
    """Paper Table III: lcs_uncond vs lcs per gamma (only the rows and gammas present)."""
    f = frame.copy()
    f["_base"] = f["variant"].astype(str).str.split(r"[\[@:(]", regex=True).str[0]
    f = f[f["_base"].isin(["lcs", "lcs_uncond"])]
    if f.empty:
        return None
    gamma = pd.to_numeric(f["param_gamma"], errors="coerce") if "param_gamma" in f else pd.Series(np.nan, f.index)
    f["_gamma"] = gamma.fillna(DEFAULT_GAMMA).round(6)
    br = aggregate.over_seeds(aggregate.per_seed(f, ["_base", "_gamma"]), ["_base", "_gamma"])
    gammas = sorted(br["_gamma"].unique())
    names = {"lcs_uncond": "z_uncond + γΔ_cmd", "lcs": "z_cond + γΔ_cmd (LCS)"}
    cols = ["Steering setting"] + [f"γ={g:g} {m}" for g in gammas for m in ("DS", "SR")]
    rows = []
    idx = br.set_index(["_base", "_gamma"])
    for base in ("lcs_uncond", "lcs"):
        if base not in set(br["_base"]):
            continue
        row: list[Any] = [names[base]]
        for g in gammas:
            for m in ("ds", "sr"):
                if (base, g) in idx.index:
                    r = idx.loc[(base, g)]
                    row.append(MeanStd(_num(r[m]), _num(r[m + "_std"]), int(r["n_seeds"])))
                else:
                    row.append("--")
        rows.append(row)
    raw = br.rename(columns={"_base": "variant", "_gamma": "gamma"})
    return Table("ablation_base", "Steering base ablation across γ", cols, rows, raw)


def paired_table(summary: dict) -> Table | None:
    rank = {lab: i for i, lab in enumerate(order_labels(summary.get("variants", {})))}
    pairs = sorted(summary.get("paired") or [], key=lambda p: rank.get(p.get("variant"), len(rank)))
    if not pairs:
        return None
    rows, raw = [], []
    for p in pairs:
        ds_ci, sr_ci = p.get("ds_ci") or [None, None], p.get("sr_ci") or [None, None]
        rows.append([display_name(p["variant"]), display_name(p["reference"]), int(p.get("n_routes", 0)),
                     Diff(_num(p.get("ds_diff")), _num(ds_ci[0]), _num(ds_ci[1])),
                     Diff(_num(p.get("sr_diff")), _num(sr_ci[0]), _num(sr_ci[1]))])
        raw.append({"variant": p["variant"], "reference": p["reference"], "n_routes": p.get("n_routes"),
                    "ds_diff": p.get("ds_diff"), "ds_ci_lo": ds_ci[0], "ds_ci_hi": ds_ci[1],
                    "sr_diff": p.get("sr_diff"), "sr_ci_lo": sr_ci[0], "sr_ci_hi": sr_ci[1]})
    notes = [few_routes_note(min(int(p.get("n_routes") or 0) for p in pairs))]
    return Table("paired", "Paired differences over the same routes (95% bootstrap CI over routes)",
                 ["Method", "Reference", "Routes", "ΔDS", "ΔSR"], rows, pd.DataFrame(raw),
                 [n for n in notes if n])


#: Below this many routes a bootstrap CI is flagged: it understates the uncertainty.
MIN_CI_ROUTES = 20


def few_routes_note(n_routes: int) -> str:
    """The caveat for a CI over fewer than MIN_CI_ROUTES routes ("" otherwise)."""
    if n_routes >= MIN_CI_ROUTES:
        return ""
    return (f"Caution: CIs over {n_routes} route(s), fewer than {MIN_CI_ROUTES}; a bootstrap "
            f"over so few routes understates the uncertainty.")


def paired_routes_table(frame: pd.DataFrame) -> Table | None:
    """The routes steering broke or fixed (lcs_sumo.report.paired); None when there are none."""
    from lcs_sumo.report.paired import REFERENCE, route_outcomes

    out = route_outcomes(frame)
    out = out[out["change"] != "same outcome"]
    if out.empty:
        return None
    rank = {lab: i for i, lab in enumerate(order_labels(out["label"]))}
    out = out.sort_values(["label", "change", "route_id"], key=lambda c: c.map(rank)
                          if c.name == "label" else c)
    rows = [[display_name(r.label), r.route_id, r.change, MeanStd(r.ds_ref, digits=1),
             MeanStd(r.ds, digits=1)] for r in out.itertuples()]
    return Table("paired_routes", "Routes steering broke or fixed (success on most seeds with "
                 f"{display_name(REFERENCE)} and not with the method: broke; the reverse: fixed)",
                 ["Method", "Route", "Change", f"DS {display_name(REFERENCE)}", "DS method"], rows,
                 out.rename(columns={"label": "variant"}))


def build_tables(df: pd.DataFrame, summary: dict) -> list[Table]:
    """Every table the data supports (missing tasks from ``summary['missing_tasks']`` count 0)."""
    df = aggregate.fold_policy(df)
    frame = aggregate.complete_frame(df, _expected(df, summary))
    tables = [main_table(summary), latency_table(summary), adherence_table(frame), gap_table(frame),
              abilities_table(frame),
              town_split_table(frame), scenario_table(frame), ablation_table(frame), paired_table(summary),
              paired_routes_table(frame)]
    return [t for t in tables if t is not None]


def _expected(df: pd.DataFrame, summary: dict) -> pd.DataFrame | None:
    missing = summary.get("missing_tasks") or []
    if not missing:
        return None
    missing = pd.DataFrame(missing)
    known = set(df["variant"].astype(str)) if "variant" in df else set()
    for i, lab in missing["variant"].astype(str).items():  # a sweep label "lcs[gamma=0.3]" -> params
        base, _, rest = lab.partition("[")
        if rest and base in known and lab not in known:
            missing.loc[i, "variant"] = base
            for kv in rest.rstrip("]").split(","):
                k, _, v = kv.partition("=")
                col = aggregate.PARAM_PREFIX + k
                if col not in missing.columns:
                    missing[col] = np.nan
                if pd.isna(missing.loc[i, col]):
                    missing[col] = missing[col].astype(object)
                    missing.loc[i, col] = v
    keys = list(aggregate.TASK_KEY) + [c for c in missing.columns if c.startswith(aggregate.PARAM_PREFIX)
                                       and c in df.columns]
    present = df[keys].copy() if not df.empty else pd.DataFrame(columns=keys)
    for c in keys[3:]:
        if pd.api.types.is_numeric_dtype(df[c]):
            missing[c] = pd.to_numeric(missing[c], errors="coerce")
    return pd.concat([present, missing[keys]], ignore_index=True)


def write_tables(df: pd.DataFrame, summary: dict, out_dir) -> list[Path]:
    """Write ``out_dir/tables/<name>.{md,tex,csv}``; returns the paths written."""
    out = Path(out_dir) / "tables"
    out.mkdir(parents=True, exist_ok=True)
    written = []
    for t in build_tables(df, summary):
        for ext, render in (("md", to_markdown), ("tex", to_latex), ("csv", to_csv)):
            p = out / f"{t.name}.{ext}"
            p.write_text(render(t, summary), encoding="utf-8")
            written.append(p)
    return written
