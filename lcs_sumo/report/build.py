"""Rebuild a run's report (tables/, plots/, REPORT.md, report.html) from results.csv and
summary.json."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pandas as pd

from lcs_sumo.core.errors import InputFileError
from lcs_sumo.metrics import aggregate
from lcs_sumo.report import html, plots, tables


def read_results(run_dir) -> pd.DataFrame:
    """results.csv (or results.parquet) of a run folder."""
    run = Path(run_dir)
    csv, parquet = run / "results.csv", run / "results.parquet"
    if csv.is_file():
        try:
            return pd.read_csv(csv)
        except pd.errors.EmptyDataError:
            return pd.DataFrame(columns=list(aggregate.TASK_KEY))
    if parquet.is_file():
        return pd.read_parquet(parquet)
    raise InputFileError(f"expected results.csv or results.parquet in '{run}', got neither")


def read_summary(run_dir, df: pd.DataFrame) -> dict[str, Any]:
    """summary.json; without one, a summary of the table alone (expected = what it holds)."""
    p = Path(run_dir) / "summary.json"
    if not p.is_file():
        return aggregate.summarize(df)
    try:
        return json.loads(p.read_text(encoding="utf-8"))
    except json.JSONDecodeError as exc:
        raise InputFileError(f"expected JSON in '{p}', got a parse error: {exc}") from None


def build_report(run_dir) -> dict[str, list[str]]:
    """Write ``tables/``, ``plots/``, ``REPORT.md`` and ``report.html`` into ``run_dir``;
    returns the written paths."""
    run = Path(run_dir)
    if not run.is_dir():
        raise InputFileError(f"expected a run folder, got missing path '{run}'")
    df = read_results(run)
    summary = read_summary(run, df)
    written_tables = tables.write_tables(df, summary, run) if len(df) or summary.get("missing") else []
    written_plots = plots.write_plots(df, run) if len(df) else []
    parts = [f"# Report: {run.name}", ""]
    head = tables.incomplete_header(summary)
    parts += [f"**{head}** (missing {summary.get('missing')}, crashed {summary.get('crashed')})", ""] if head \
        else [f"Complete: {summary.get('tasks')} tasks, crashed {summary.get('crashed')}.", ""]
    for p in written_tables:
        if p.suffix == ".md":
            text = p.read_text(encoding="utf-8")
            parts.append(text.replace(f"**{head}**\n\n", "") if head else text)
    parts += [f"![{p.stem}](plots/{p.name})" for p in written_plots]
    (run / "REPORT.md").write_text("\n".join(parts) + "\n", encoding="utf-8")
    page = html.write_html_report(run, df, summary, written_plots)
    return {"tables": [str(p) for p in written_tables], "plots": [str(p) for p in written_plots],
            "report": [str(run / "REPORT.md")], "html": [str(page)]}
