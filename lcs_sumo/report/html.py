"""One self-contained ``report.html`` per run folder: the tables, the plots and a gallery of
failed routes with filters.

Self-contained means it opens from disk with no server and no network: CSS and JS are inline,
nothing is fetched from elsewhere, and the plots are embedded as base64 PNG data URIs. The
failure videos (``videos/<task>.webm``) and trajectory figures
(``plots/trajectories/<task>.png``) are referenced by relative path instead, since they sit
beside ``report.html``: a full suite has hundreds of failed routes, and embedding them would
make the page hundreds of MB. Move the run folder, not the page alone.

The gallery's filters (variant, town, scenario, status) take their first state from the URL
fragment, e.g. ``report.html#variant=lcs&status=Failed%3A+route_timeout``, and write it back
on every change, so a filtered view can be bookmarked or opened by a headless browser.
"""

from __future__ import annotations

import base64
import html
import json
from collections.abc import Iterable, Sequence
from pathlib import Path
from urllib.parse import quote

import numpy as np
import pandas as pd

from lcs_sumo.metrics import aggregate
from lcs_sumo.report import tables

#: Card fields the gallery filters on (each a ``<select id="filter-<key>">``).
FILTERS: tuple[str, ...] = ("variant", "town", "scenario", "status")
REPORT_NAME = "report.html"
VIDEO_SUFFIXES: tuple[str, ...] = (".webm", ".mp4", ".gif")  # the video writer's preference order

_CSS = """
body { font-family: system-ui, sans-serif; margin: 1.5rem auto; max-width: 1200px; color: #222;
       padding: 0 1rem; }
h1 { font-size: 1.6rem; } h2 { margin-top: 2rem; border-bottom: 1px solid #ccc; }
.incomplete { background: #fde2e1; border: 2px solid #c0392b; color: #8e1b10; padding: .6rem 1rem;
              font-weight: bold; }
table { border-collapse: collapse; margin: 1rem 0; font-size: .9rem; }
caption { text-align: left; font-weight: bold; padding: .3rem 0; }
caption .incomplete-tag { color: #c0392b; margin-right: .5rem; }
th, td { border: 1px solid #bbb; padding: .25rem .6rem; text-align: center; }
th { background: #eef1f5; } td:first-child { text-align: left; }
tbody tr:nth-child(even) { background: #f8f8f8; }
.note { font-size: .8rem; color: #555; font-style: italic; }
.plots { display: flex; flex-wrap: wrap; gap: 1rem; }
.plots figure { margin: 0; flex: 0 1 560px; } .plots img { width: 100%; height: auto; }
.filters { display: flex; flex-wrap: wrap; gap: 1rem; align-items: center; margin: 1rem 0;
           position: sticky; top: 0; background: #fff; padding: .5rem 0; z-index: 1; }
#shown-count { font-weight: bold; }
.gallery { display: grid; grid-template-columns: repeat(auto-fill, minmax(340px, 1fr)); gap: 1rem; }
.card { border: 1px solid #ccc; border-radius: 6px; padding: .6rem; background: #fafafa; }
.card[hidden] { display: none; }
.card h3 { font-size: 1rem; margin: 0 0 .4rem; word-break: break-all; }
.card dl { display: grid; grid-template-columns: auto 1fr; gap: .1rem .6rem; margin: 0 0 .5rem;
           font-size: .85rem; }
.card dt { font-weight: bold; } .card dd { margin: 0; }
.card video, .card img { width: 100%; height: auto; display: block; margin-top: .2rem; }
.card figure.media { margin: .5rem 0 0; }
.card figcaption { font-size: .8rem; color: #444; }
.card img { max-height: 420px; object-fit: contain; }
.missing, .video-note { font-size: .8rem; color: #8e1b10; }
"""

_JS = """
(function () {
  "use strict";
  var keys = %(keys)s;
  var cards = Array.prototype.slice.call(document.querySelectorAll(".card"));
  var count = document.getElementById("shown-count");
  function select(k) { return document.getElementById("filter-" + k); }
  function apply() {
    var shown = 0;
    cards.forEach(function (card) {
      var ok = keys.every(function (k) {
        var v = select(k).value;
        return v === "" || card.getAttribute("data-" + k) === v;
      });
      card.hidden = !ok;
      if (ok) { shown += 1; }
    });
    count.setAttribute("data-shown", String(shown));
    count.textContent = shown + " of " + cards.length + " tasks shown";
  }
  function fromHash() {
    var params = new URLSearchParams(window.location.hash.slice(1));
    keys.forEach(function (k) {
      var v = params.get(k), s = select(k);
      var known = v !== null && Array.prototype.some.call(s.options, function (o) { return o.value === v; });
      s.value = known ? v : "";
    });
  }
  function toHash() {
    var params = new URLSearchParams();
    keys.forEach(function (k) { if (select(k).value !== "") { params.set(k, select(k).value); } });
    var hash = params.toString() ? "#" + params.toString() : "";
    try {
      history.replaceState(null, "", hash || window.location.pathname + window.location.search);
    } catch (e) { window.location.hash = hash; }
  }
  if (count) {
    keys.forEach(function (k) {
      select(k).addEventListener("change", function () { toHash(); apply(); });
    });
    window.addEventListener("hashchange", function () {
      // a section link (#plots) scrolls; only a filter fragment (or none) changes the filters
      var params = new URLSearchParams(window.location.hash.slice(1));
      if (window.location.hash.length <= 1 || keys.some(function (k) { return params.has(k); })) {
        fromHash();
        apply();
      }
    });
    fromHash();
    apply();
  }
  // A video this browser cannot decode says so on its card (and in data-video-error).
  Array.prototype.forEach.call(document.querySelectorAll("video"), function (v) {
    var note = v.parentElement.querySelector(".video-note");
    function ok() { v.setAttribute("data-video-width", String(v.videoWidth)); }
    function bad() {
      v.setAttribute("data-video-error", String(v.error ? v.error.code : "unknown"));
      if (note) { note.hidden = false; }
    }
    v.addEventListener("loadedmetadata", ok);
    v.addEventListener("error", bad);
    if (v.readyState >= 1) { ok(); }
    if (v.error) { bad(); }
  });
})();
"""


def _e(value: object) -> str:
    return html.escape(str(value), quote=True)


def _href(rel_path: str) -> str:
    """Relative URL of a file in the run folder, percent-encoded, then HTML-escaped."""
    return _e(quote(rel_path, safe="/"))


def table_html(table: tables.Table, head: str | None = None) -> str:
    """One ``<table>`` with the display cells of a :class:`tables.Table` (as in Markdown)."""
    tag = f'<span class="incomplete-tag">{_e(head)}</span>' if head else ""
    out = [f'<table id="table-{_e(table.name)}">', f"<caption>{tag}{_e(table.title)}</caption>",
           "<thead><tr>" + "".join(f"<th>{_e(c)}</th>" for c in table.columns) + "</tr></thead>", "<tbody>"]
    out += ["<tr>" + "".join(f"<td>{_e(tables.format_cell(c, False))}</td>" for c in row) + "</tr>"
            for row in table.rows]
    out.append("</tbody></table>")
    out += [f'<p class="note">{_e(n)}</p>' for n in table.notes]
    return "\n".join(out)


def data_uri_png(path: Path) -> str:
    """The PNG file inline (``data:image/png;base64,...``), so the page needs no plots/ folder."""
    return "data:image/png;base64," + base64.b64encode(Path(path).read_bytes()).decode("ascii")


#: What each plot shows, by file stem prefix (the caption above it).
PLOT_CAPTIONS: dict[str, str] = {
    "adherence": "Command adherence per command and method, with 95% bootstrap CIs over routes "
                 "and each bar's reached events (n); hatched: never reached",
    "confusion": "Commanded (rows) against executed (columns) manoeuvres, in events",
    "paired_ds": "DS per route of each method against no steering (mean over seeds); the "
                 "routes steering broke or fixed are listed in the table above",
    "sweep": "DS and SR against the swept parameter (mean ± std over seeds)",
}


def plot_caption(stem: str) -> str:
    return next((f"{text} ({stem})" for key, text in PLOT_CAPTIONS.items()
                 if stem.startswith(key)), stem)


def plots_html(plot_paths: Iterable[Path]) -> str:
    """The run's plots as embedded figures, each captioned above with what it shows."""
    figs = [f'<figure><figcaption>{_e(plot_caption(p.stem))}</figcaption><img alt="{_e(p.stem)}" '
            f'src="{data_uri_png(p)}"></figure>' for p in plot_paths if Path(p).suffix.lower() == ".png"]
    return '<div class="plots">' + "\n".join(figs) + "</div>" if figs else "<p>No plots.</p>"


def failed_rows(df: pd.DataFrame) -> pd.DataFrame:
    """Rows with ``success == 0`` (failed or crashed), with the variant label as ``variant``
    (a sweep's ``lcs[gamma=0.3]``), in task order."""
    if df.empty or "success" not in df:
        return df.iloc[0:0]
    out = df.assign(variant=aggregate.variant_labels(df))
    out = out[pd.to_numeric(out["success"], errors="coerce") == 0]
    return out.sort_values("task_id") if "task_id" in out else out


#: The two galleries: routes that did not complete, and completed ones with an infraction.
GROUPS: tuple[tuple[str, str, str], ...] = (
    ("failed", "Failed routes", "the route did not complete (an infraction that ends it, a "
     "deviation, blocked, the time cap, or a crash)"),
    ("infraction", "Routes with infractions", "the route completed, but with an infraction, so "
     "it is not a success"))


def group_of(row: pd.Series) -> str:
    """``infraction`` for a completed route that is no success, else ``failed``."""
    return "infraction" if str(row.get("status", "")).startswith("Completed") else "failed"


def task_media(run: Path, task_id: str) -> tuple[str | None, str | None]:
    """Relative paths (from the run folder) of a task's video and trajectory figure, or None."""
    videos = [f"videos/{task_id}{s}" for s in VIDEO_SUFFIXES]
    video = next((v for v in videos if (run / v).is_file()), None)
    traj = f"plots/trajectories/{task_id}.png"
    return video, traj if (run / traj).is_file() else None


def _fmt_ds(v: object) -> str:
    try:
        x = float(v)  # type: ignore[arg-type]
    except (TypeError, ValueError):
        return "--"
    return f"{x:.1f}" if np.isfinite(x) else "--"


def card_html(row: pd.Series, run: Path) -> str:
    """One failed task: its fields, failure video and trajectory figure."""
    tid = str(row.get("task_id", ""))
    attrs = " ".join(f'data-{k}="{_e(row.get(k, ""))}"' for k in FILTERS)
    attrs += f' data-group="{group_of(row)}"'
    fields = [("route", row.get("route_id", "")), ("variant", row.get("variant", "")),
              ("seed", row.get("seed", "")), ("town", row.get("town", "")),
              ("scenario", row.get("scenario", "")), ("status", row.get("status", "")),
              ("DS", _fmt_ds(row.get("ds")))]
    out = [f'<article class="card" data-task="{_e(tid)}" {attrs}>', f"<h3>{_e(tid)}</h3>", "<dl>"]
    out += [f"<dt>{_e(k)}</dt><dd>{_e(tables.display_name(str(v)) if k == 'variant' else v)}</dd>"
            for k, v in fields]
    out.append("</dl>")
    video, traj = task_media(run, tid)
    caption = ("<figcaption>BEV video of the last seconds: the command, the speed and the "
               "predicted waypoints</figcaption>")
    if video is None:
        out.append('<p class="missing">no failure video</p>')
    elif video.endswith(".gif"):
        out.append(f'<figure class="media">{caption}<img class="video" alt="BEV video of '
                   f'{_e(tid)}" src="{_href(video)}" loading="lazy"></figure>')
    else:
        out.append(f'<figure class="media">{caption}'
                   f'<video controls preload="metadata" src="{_href(video)}"></video>'
                   f'<p class="video-note" hidden>This browser cannot play this video; open '
                   f'<a href="{_href(video)}">{_e(video)}</a> in a video player.</p></figure>')
    out.append(f'<figure class="media"><figcaption>Trajectory over the town map (legend in the '
               f'figure)</figcaption><img alt="trajectory of {_e(tid)}" src="{_href(traj)}" '
               f'loading="lazy"></figure>' if traj else '<p class="missing">no trajectory figure</p>')
    out.append("</article>")
    return "\n".join(out)


def _filter_select(key: str, values: Sequence[str]) -> str:
    """A ``<select>`` whose option values equal the cards' ``data-<key>`` values."""
    shown = tables.display_name if key == "variant" else str
    opts = ['<option value="">all</option>'] + [f'<option value="{_e(v)}">{_e(shown(v))}</option>'
                                                for v in values]
    return f'<label>{_e(key)} <select id="filter-{_e(key)}">' + "".join(opts) + "</select></label>"


def gallery_html(df: pd.DataFrame, run: Path) -> str:
    """Filter controls, the shown-card count and one card per unsuccessful task, in two
    galleries: failed routes, and completed routes with an infraction."""
    failed = failed_rows(df)
    if failed.empty:
        return "<p>No failed routes and no routes with infractions.</p>"
    selects = [_filter_select(k, sorted({str(v) for v in failed[k]}) if k in failed else []) for k in FILTERS]
    groups = failed.apply(group_of, axis=1) if len(failed) else pd.Series(dtype=str)
    out = ['<div class="filters">', *selects,
           f'<span id="shown-count" data-shown="{len(failed)}" data-total="{len(failed)}">'
           f"{len(failed)} of {len(failed)} tasks shown</span>", "</div>"]
    for key, title, what in GROUPS:
        rows = failed[groups == key]
        out += [f'<h3 id="{key}-routes">{_e(title)} ({len(rows)})</h3>', f'<p class="note">{_e(what)}.</p>',
                f'<div class="gallery" id="gallery-{key}">', *[card_html(r, run) for _, r in rows.iterrows()],
                "</div>"]
    return "\n".join(out)


def render_report(run_dir: str | Path, df: pd.DataFrame, summary: dict, plot_paths: Iterable[Path]) -> str:
    """The whole page as one string."""
    run = Path(run_dir)
    head = tables.incomplete_header(summary)
    status = (f'<p class="incomplete">{_e(head)} (missing {_e(summary.get("missing"))}, crashed '
              f'{_e(summary.get("crashed"))})</p>') if head else \
        f"<p>Complete: {_e(summary.get('tasks'))} tasks, crashed {_e(summary.get('crashed'))}.</p>"
    built = tables.build_tables(df, summary) if len(df) or summary.get("missing") else []
    body = "\n".join(table_html(t, head) for t in built) or "<p>No tables (no results).</p>"
    js = _JS % {"keys": json.dumps(list(FILTERS))}
    unsuccessful = failed_rows(df)
    n_groups = unsuccessful.apply(group_of, axis=1).value_counts().to_dict() if len(unsuccessful) else {}
    return "\n".join([
        "<!DOCTYPE html>", '<html lang="en">', "<head>", '<meta charset="utf-8">',
        '<meta name="viewport" content="width=device-width, initial-scale=1">',
        f"<title>Report: {_e(run.name)}</title>", f"<style>{_CSS}</style>", "</head>", "<body>",
        f"<h1>Report: {_e(run.name)}</h1>", status,
        '<nav><a href="#tables">Tables</a> · <a href="#plots">Plots</a> · '
        f'<a href="#failed-routes">Failed routes ({n_groups.get("failed", 0)})</a> · '
        f'<a href="#infraction-routes">Routes with infractions ({n_groups.get("infraction", 0)})</a></nav>',
        '<h2 id="tables">Tables</h2>', body, '<h2 id="plots">Plots</h2>', plots_html(plot_paths),
        '<h2 id="failed">Failed routes and routes with infractions</h2>', gallery_html(df, run), f"<script>{js}</script>",
        "</body>", "</html>", ""])


def write_html_report(run_dir: str | Path, df: pd.DataFrame, summary: dict,
                      plot_paths: Iterable[Path] | None = None) -> Path:
    """Write ``run_dir/report.html`` (atomically); ``plot_paths`` default to the folder's
    ``plots/*.png``."""
    run = Path(run_dir)
    plot_paths = sorted((run / "plots").glob("*.png")) if plot_paths is None else list(plot_paths)
    out = run / REPORT_NAME
    tmp = out.with_name(out.name + ".tmp")
    tmp.write_text(render_report(run, df, summary, plot_paths), encoding="utf-8")
    tmp.replace(out)
    return out
