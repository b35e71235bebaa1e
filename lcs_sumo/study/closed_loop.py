"""The study's closed-loop part: one run folder for every setting, a committed ledger, tables.

Every (route, setting, seed) task runs through the ordinary runner into ``OUT/runs`` (its
records, traces and logs stay local: 20 KB a record, 13 000 tasks). What is committed is the
ledger ``OUT/results.csv``: one row per finished task, the same columns as a run's
results.csv. On ``--resume`` a task with a ledger row or a valid record is not run again, so
a clean clone with the committed ledger rebuilds every table without a simulator.

Statistics: per setting, mean +- std over training seeds of the seed means (as the paper
reports), and 95% bootstrap intervals over routes (each route's mean over seeds) and over
route x seed episodes. Paired differences resample routes (or episodes) jointly.
"""

from __future__ import annotations

import dataclasses
import sys
from pathlib import Path
from typing import Any, Callable

import numpy as np
import pandas as pd

from lcs_sumo.core.commands import COMMANDS
from lcs_sumo.evaluate.request import RunRequest
from lcs_sumo.evaluate.store import atomic_write
from lcs_sumo.metrics import stats
from lcs_sumo.metrics.aggregate import as_bool
from lcs_sumo.policy.registry import DEFAULT_POLICY
from lcs_sumo.study.design import StudyDesign, study_specs

EXPERT = "expert"
LEDGER = "results.csv"


def setting_of(task: Any, main: str = DEFAULT_POLICY) -> str:
    """A task's setting text: the steering spec of the study's policy ``main``
    (``lcs:gamma=0.1``), another policy's name (``expert``, ``imbalanced``) or that policy's
    name and spec (``imbalanced/lcs:gamma=0.1``)."""
    from lcs_sumo.steering.spec import SteeringSpec

    spec = str(SteeringSpec(task.variant, tuple(task.params)))
    if task.policy.name == main:
        return spec
    return task.policy.name if spec == "none" else f"{task.policy.name}/{spec}"


def run_request(design: StudyDesign, specs: list[Any], out: Path, workers: int | None,
                executor: str, media: bool, progress: bool) -> RunRequest:
    """The run request the study's tasks are planned with (every setting, resumed into
    OUT/runs, no per-run report)."""
    return RunRequest(steering=tuple(specs), suite=design.suite, seeds=tuple(design.seeds),
                      out=str(out / "runs"), resume=True, report=False, executor=executor,
                      decision_every=design.decision_every, workers=workers,
                      limit=design.limit, media=media, progress=progress)


def read_ledger(path: Path) -> pd.DataFrame:
    """The committed rows (empty frame when there is none)."""
    if not path.is_file():
        return pd.DataFrame(columns=["task_id"])
    return pd.read_csv(path, low_memory=False)


def write_ledger(path: Path, rows: pd.DataFrame) -> None:
    """Write ledger rows (atomically: a kill leaves the old file or the new one)."""
    atomic_write(path, lambda f: f.write(rows.to_csv(index=False).encode()))


def stratified_order(tasks: list[Any]) -> list[Any]:
    """The tasks in the order a stopped study is most useful in: route by route (every
    setting and seed of a route together, so partial tables are paired), the routes drawn
    evenly from every town (the k-th of a town's n routes at k / n), so the routes finished
    when a long study is cut short are a proportional sample of the suite, not its first
    towns in alphabetical order. Results do not depend on the order."""
    by_town: dict[str, set[str]] = {}
    for t in tasks:
        by_town.setdefault(t.route.town, set()).add(t.route.route_id)
    rank = {}
    for town, ids in by_town.items():
        for k, rid in enumerate(sorted(ids)):
            rank[rid] = ((k + 0.5) / len(ids), town, rid)
    return sorted(tasks, key=lambda t: (rank[t.route.route_id], t.task_id))


def run_order(tasks: list[Any], registry: Any, main: str = "default") -> list[Any]:
    """Table I's settings (the default main job's rows: none, cfg_action and cfg_latent at
    w = 3, lcs at gamma = 0.1, the expert; texts from the steering ``registry``) on every
    route first, then the rest; each part in :func:`stratified_order`. A study stopped
    half-way then has a complete Table I (and the main job's records) before any sweep is
    complete."""
    from lcs_sumo.study.design import TABLE1

    first = {spec_text(registry, name, **params) for name, params in TABLE1} | {EXPERT}
    in_first = [setting_of(t, main) in first for t in tasks]
    head = [t for t, f in zip(tasks, in_first) if f]
    tail = [t for t, f in zip(tasks, in_first) if not f]
    return stratified_order(head) + stratified_order(tail)


def run_settings(design: StudyDesign, out: Path, registry: Any, policy_registry: Any,
                 workers: int | None = None, executor: str = "process", media: bool = False,
                 progress: bool = True, run: bool = True, reuse: tuple[Path, ...] = ()
                 ) -> tuple[pd.DataFrame, list[Any], bool]:
    """Run what the ledger and the records lack (nothing when ``run`` is False: the tables
    of a partial study), after taking in the matching records of the run folders ``reuse``
    (lcs_sumo.study.reuse); (rows with a ``setting`` column, tasks, interrupted). The ledger
    is rewritten with every row there is, also when interrupted. ``registry`` and
    ``policy_registry``: the caller's steering and policy registries."""
    from lcs_sumo.evaluate.runner import results_frame, run_tasks
    from lcs_sumo.evaluate.store import RecordStore
    from lcs_sumo.evaluate.plan import plan

    request = run_request(design, study_specs(design, registry), out, workers, executor, media,
                          progress)
    config = plan(request, registry, policy_registry, out, {"study": design.describe()},
                  f"{design.policy},{EXPERT}")
    tasks = config.tasks
    ledger = read_ledger(out / LEDGER)
    known = set(ledger["task_id"].astype(str))
    store = RecordStore(out / "runs")
    recorded = store.valid_ids()
    if reuse:
        recorded |= _reuse(reuse, tasks, store, known | recorded, ledger, config.extra["weights"])
    missing = [t for t in tasks if t.task_id not in known and t.task_id not in recorded]
    interrupted = False
    if missing:
        print(f"study: {len(tasks)} tasks, {len(tasks) - len(missing)} done, "
              f"{len(missing)} {'to run' if run else 'left out (--no-run)'}", file=sys.stderr)
    if missing and run:
        outcome = run_tasks(dataclasses.replace(config, tasks=run_order(missing, registry,
                                                                        design.policy),
                                                resume=True,
                                                report=False))
        interrupted = outcome.interrupted
    from lcs_sumo.study.provenance import stamp_rows

    fresh = stamp_rows(results_frame(store, [t for t in tasks if t.task_id not in known]),
                       tasks, store, config.extra["weights"])
    ids = {t.task_id for t in tasks}
    kept = ledger[ledger["task_id"].astype(str).isin(ids)]
    rows = pd.concat([kept, fresh], ignore_index=True) if len(fresh) else kept.copy()
    rows = rows.drop_duplicates("task_id", keep="last").sort_values("task_id", kind="stable")
    rows = rows.reset_index(drop=True)
    write_ledger(out / LEDGER, rows)
    by_id = {t.task_id: setting_of(t, design.policy) for t in tasks}
    rows["setting"] = rows["task_id"].astype(str).map(by_id)
    return rows, tasks, interrupted


def _reuse(sources: tuple[Path, ...], tasks: list[Any], store: Any, have: set[str],
           ledger: pd.DataFrame, weights: dict[str, str]) -> set[str]:
    """Import the study records of ``sources`` and say what was taken; the imported ids."""
    from lcs_sumo.study.reuse import reuse_records

    got = reuse_records(list(sources), tasks, store, have, ledger, weights)
    skipped = ", ".join(f"{n} {why}" for why, n in got["skipped"].items()) or "none"
    print(f"study: {len(got['imported'])} records taken from {', '.join(map(str, sources))} "
          f"(not taken: {skipped})", file=sys.stderr)
    if got["differ"]:
        print(f"study: warning: {len(got['differ'])} of {got['compared']} records of tasks the "
              f"study already has give other results there, e.g. {got['differ'][:3]}; the "
              f"study keeps its own", file=sys.stderr)
    elif got["compared"]:
        print(f"study: {got['compared']} records of tasks the study already has give the same "
              f"results", file=sys.stderr)
    return set(got["imported"])


def retire_seed(out: Path, seed: int, stale_dir: Path,
                weight_files: tuple[str, ...] = ()) -> tuple[int, int]:
    """Move the learned policy's ledger rows of training seed ``seed`` (to
    ``stale_dir/results.csv``) and its run files (records, traces, logs, media: to
    ``stale_dir/<same subfolder>``) out of the study, so that those tasks run again on the
    seed's new checkpoint; the expert's and other seeds' results stay. The run folder then
    forgets the hashes of ``weight_files`` (the seed's checkpoint and table), which it holds
    no result of any more. (rows, files) moved."""
    import json

    from lcs_sumo.evaluate.store import atomic_write_json
    from lcs_sumo.paths import repo_relative_paths

    def rows_of_seed(ledger: pd.DataFrame) -> pd.Series | None:
        if not {"policy", "seed"} <= set(ledger.columns):  # no ledger yet
            return None
        return (ledger["policy"].astype(str) != EXPERT) & (ledger["seed"].astype(int) == seed)

    def record_of_seed(rec: dict[str, Any]) -> bool:
        return rec["task"].get("policy") != EXPERT and int(rec["task"].get("seed", -1)) == seed

    moved = retire_rows(out, rows_of_seed, record_of_seed, stale_dir)
    meta_path = out / "runs" / "run.json"
    if weight_files and meta_path.is_file():
        meta = json.loads(meta_path.read_text())
        for f in weight_files:
            (meta.get("weights") or {}).pop(str(repo_relative_paths(str(f))), None)
        atomic_write_json(meta_path, meta)
    return moved


def judged_rows(ledger: pd.DataFrame) -> pd.Series:
    """The rows a change of the judges can alter: any infraction count, an outside-lane share
    or a status other than Completed. A row with none of them drove an episode no judge
    interrupted or marked, which a judge that only withdraws or corrects verdicts leaves as
    it is (the second audit's judges: all 1803 such tasks of the main job came out the same)."""
    counts = [c for c in ledger.columns if c.startswith("n_")]
    marked = ledger[counts].fillna(0).astype(float).gt(0).any(axis=1)
    marked |= ledger.get("outside_lanes_pct", pd.Series(0.0, index=ledger.index)).fillna(0) > 0
    return marked | (ledger.get("status", pd.Series("Completed", index=ledger.index))
                     .astype(str) != "Completed")


def retire_judged(out: Path, stale_dir: Path) -> tuple[int, int]:
    """Move the ledger rows of :func:`judged_rows` and their run files to ``stale_dir``, so
    their tasks run again under changed judges (once per change: afterwards the rows are the
    new judges' own). (rows, files) moved."""
    def record_marked(rec: dict[str, Any]) -> bool:
        return bool(judged_rows(pd.DataFrame([rec.get("row") or {}])).iloc[0])

    return retire_rows(out, judged_rows, record_marked, stale_dir)


def retire_rows(out: Path, rows_gone: Callable[[pd.DataFrame], pd.Series | None],
                record_gone: Callable[[dict[str, Any]], bool], stale_dir: Path
                ) -> tuple[int, int]:
    """Move the ledger rows that ``rows_gone(ledger)`` marks (a boolean Series, or None for
    none) to ``stale_dir/results.csv`` and the run files (records, traces, logs, media) of
    those tasks and of the records ``record_gone(record)`` marks to ``stale_dir/<same
    subfolder>``; earlier retirements under runs/stale stay. (rows, files) moved."""
    import os

    from lcs_sumo.evaluate.store import RecordStore

    ledger = read_ledger(out / LEDGER)
    gone = rows_gone(ledger)
    if gone is None:
        gone = pd.Series(False, index=ledger.index)
    ids = set(ledger.loc[gone, "task_id"].astype(str))
    runs = out / "runs"
    ids |= {r["task_id"] for r in RecordStore(runs).load_records()  # unreadable ones rerun anyway
            if record_gone(r)}
    stale_dir.mkdir(parents=True, exist_ok=True)
    if gone.any():
        old = read_ledger(stale_dir / LEDGER)
        write_ledger(stale_dir / LEDGER, pd.concat([old, ledger[gone]], ignore_index=True))
    moved = 0
    for path in sorted(p for p in runs.rglob("*") if p.is_file() and p.stem in ids
                       and runs / "stale" not in p.parents):
        dest = stale_dir / path.relative_to(runs)
        dest.parent.mkdir(parents=True, exist_ok=True)
        os.replace(path, dest)
        moved += 1
    write_ledger(out / LEDGER, ledger[~gone])
    return int(gone.sum()), moved


# -- statistics ---------------------------------------------------------------------------------
def _episodes(frame: pd.DataFrame, setting: str) -> pd.DataFrame:
    return frame[frame["setting"] == setting]


def episode_values(frame: pd.DataFrame) -> pd.DataFrame:
    """Per-episode ds, sr [0/100], efficiency, comfort [%], event counts."""
    f = pd.DataFrame({"route_id": frame["route_id"].astype(str),
                      "seed": frame["seed"].astype(int),
                      "ds": pd.to_numeric(frame["ds"], errors="coerce").fillna(0.0),
                      "sr": frame["success"].map(as_bool).to_numpy(float) * 100.0,
                      "efficiency": pd.to_numeric(frame.get("efficiency"), errors="coerce"),
                      "comfort": pd.to_numeric(frame.get("comfort"), errors="coerce") * 100.0})
    for c in COMMANDS:
        for k in ("n", "ok"):
            col = f"ev_{c.name}_{k}"
            f[col] = pd.to_numeric(frame[col], errors="coerce").fillna(0.0) if col in frame else 0.0
    f["ev_n"] = f[[f"ev_{c.name}_n" for c in COMMANDS]].sum(axis=1)
    f["ev_ok"] = f[[f"ev_{c.name}_ok" for c in COMMANDS]].sum(axis=1)
    for col in EVENT_KIND_COLUMNS:  # rows made since events were tagged conflict or control
        if col in frame:
            f[col] = pd.to_numeric(frame[col], errors="coerce").fillna(0.0).to_numpy()
    return f.reset_index(drop=True)


#: The conflict and control event counts of a results row (docs/METRICS.md).
EVENT_KINDS = ("conflict", "control")
EVENT_KIND_COLUMNS = tuple(f"{k}_{c}" for k in EVENT_KINDS for c in ("n", "ok"))


def setting_stats(frame: pd.DataFrame, setting: str) -> dict[str, Any]:
    """The study's numbers for one setting (module docstring)."""
    ep = episode_values(_episodes(frame, setting))
    out: dict[str, Any] = {"setting": setting, "episodes": int(len(ep)),
                           "n_routes": int(ep["route_id"].nunique()),
                           "n_seeds": int(ep["seed"].nunique())}
    if ep.empty:
        return out
    seeds = ep.groupby("seed")
    for m in ("ds", "sr", "efficiency", "comfort"):
        out[m], out[f"{m}_std"] = stats.mean_std(seeds[m].mean())
        per_route = ep.groupby("route_id")[m].mean().dropna().to_numpy()
        out[f"{m}_ci_routes"] = list(stats.bootstrap_ci(per_route))
        out[f"{m}_ci_episodes"] = list(stats.bootstrap_ci(ep[m].dropna().to_numpy()))
    adh = seeds["ev_ok"].sum() / seeds["ev_n"].sum().replace(0, np.nan) * 100.0
    out["adherence"], out["adherence_std"] = stats.mean_std(adh)
    routes = ep.groupby("route_id")[["ev_ok", "ev_n"]].sum()
    out["adherence_ci_routes"] = [100.0 * v for v in stats.bootstrap_ratio_ci(
        routes["ev_ok"].to_numpy(), routes["ev_n"].to_numpy())]
    per_cmd = {}
    for c in COMMANDS:
        n = float(ep[f"ev_{c.name}_n"].sum())
        per_cmd[c.name] = float(ep[f"ev_{c.name}_ok"].sum()) / n * 100.0 if n else None
    out["adherence_by_command"] = per_cmd
    for kind in EVENT_KINDS:  # where the rows carry them: adherence on each kind of event
        if f"{kind}_n" in ep:
            share = seeds[f"{kind}_ok"].sum() / seeds[f"{kind}_n"].sum().replace(0, np.nan)
            out[f"{kind}_adherence"], out[f"{kind}_adherence_std"] = stats.mean_std(
                share * 100.0)
    return out


def paired(frame: pd.DataFrame, a: str, b: str, metric: str) -> dict[str, Any]:
    """mean(a - b) of ``metric`` (ds, sr, adherence) on shared routes, with bootstrap CIs
    over routes and over route x seed episodes."""
    ea, eb = episode_values(_episodes(frame, a)), episode_values(_episodes(frame, b))
    key = ["route_id", "seed"]
    if metric == "adherence":
        ra = ea.groupby("route_id")[["ev_ok", "ev_n"]].sum()
        rb = eb.groupby("route_id")[["ev_ok", "ev_n"]].sum()
        shared = ra.index.intersection(rb.index)
        ra, rb = ra.loc[shared], rb.loc[shared]
        keep = (ra["ev_n"] > 0) & (rb["ev_n"] > 0)
        da = (ra["ev_ok"] / ra["ev_n"])[keep] * 100.0
        db = (rb["ev_ok"] / rb["ev_n"])[keep] * 100.0
        d = stats.paired_difference(da.to_numpy(), db.to_numpy())
        return {"a": a, "b": b, "metric": metric, "diff": d["diff"],
                "ci95": [d["ci_lo"], d["ci_hi"]], "n_routes": d["n_routes"]}
    ma = ea.groupby("route_id")[metric].mean()
    mb = eb.groupby("route_id")[metric].mean()
    shared = ma.index.intersection(mb.index)
    d = stats.paired_difference(ma[shared].to_numpy(), mb[shared].to_numpy())
    both = ea.merge(eb, on=key, suffixes=("_a", "_b"))
    e = stats.paired_difference(both[f"{metric}_a"].to_numpy(), both[f"{metric}_b"].to_numpy())
    return {"a": a, "b": b, "metric": metric, "diff": d["diff"],
            "ci95": [d["ci_lo"], d["ci_hi"]], "ci95_episodes": [e["ci_lo"], e["ci_hi"]],
            "n_routes": d["n_routes"], "n_episodes": e["n_routes"]}


# -- the paper's closed-loop tables -------------------------------------------------------------
def spec_text(registry: Any, name: str, **params: Any) -> str:
    """The setting text of a built-in spec in the steering ``registry``, e.g.
    spec_text(registry, 'lcs', gamma=0.1)."""
    from lcs_sumo.steering.spec import build_spec

    return str(build_spec(registry, name, params, tuple(params)))


def table1_settings(registry: Any) -> list[tuple[str, str]]:
    """(row label, setting) of Table I, the expert last."""
    from lcs_sumo.study.design import DECISION_ROW, TABLE1

    rows = [(name, spec_text(registry, name, **params)) for name, params in TABLE1]
    rows.append(("lcs (decision centroids)",
                 spec_text(registry, DECISION_ROW[0], **DECISION_ROW[1])))
    return rows + [("Expert (privileged)", EXPERT)]


def sweep_settings(design: StudyDesign, registry: Any) -> list[tuple[str, str, float, str]]:
    """(variant, parameter, value, setting) of the Fig. 2 / Fig. 4 sweeps."""
    out = [(v, "w", w, spec_text(registry, v, w=w)) for v in ("cfg_action", "cfg_latent")
           for w in design.w_values]
    return out + [("lcs", "gamma", g, spec_text(registry, "lcs", gamma=g))
                  for g in design.gamma_values]


def shared_routes(frame: pd.DataFrame, settings: list[str]) -> pd.DataFrame:
    """The rows of ``settings`` on the routes every one of them has: the points of a sweep
    (or a Table III pair) are compared on the same routes, also in a partial study (where
    a sweep's w = 3 point, a Table I setting, has more routes than its other points)."""
    rows = frame[frame["setting"].isin(settings)]
    per = [set(rows.loc[rows["setting"] == s, "route_id"].astype(str)) for s in settings]
    common = set.intersection(*per) if per else set()
    return rows[rows["route_id"].astype(str).isin(common)]


def closed_loop_tables(frame: pd.DataFrame, design: StudyDesign, registry: Any
                       ) -> dict[str, Any]:
    """Table I, the sweeps, Table III and the paired comparisons the claims read (setting
    texts from the steering ``registry``)."""
    table1 = [{"row": label, **setting_stats(frame, s)}
              for label, s in table1_settings(registry)]
    points = sweep_settings(design, registry)
    sweeps = []
    for variant in dict.fromkeys(v for v, _, _, _ in points):
        mine = [(v, p, x, s) for v, p, x, s in points if v == variant]
        shared = shared_routes(frame, [s for _, _, _, s in mine])
        sweeps += [{"variant": v, "param": p, "value": x, **setting_stats(shared, s)}
                   for v, p, x, s in mine]
    table3 = []
    for g in design.base_gammas:
        cond = spec_text(registry, "lcs", gamma=g)
        uncond = spec_text(registry, "lcs_uncond", gamma=g)
        pair = shared_routes(frame, [cond, uncond])
        table3.append({"gamma": g, "cond": setting_stats(pair, cond),
                       "uncond": setting_stats(pair, uncond),
                       "ds_diff": paired(frame, cond, uncond, "ds"),
                       "sr_diff": paired(frame, cond, uncond, "sr")})
    none, lcs = spec_text(registry, "none"), spec_text(registry, "lcs", gamma=0.1)
    cfg_a = spec_text(registry, "cfg_action", w=3.0)
    cfg_l = spec_text(registry, "cfg_latent", w=3.0)
    comparisons = {
        "lcs_vs_none_ds": paired(frame, lcs, none, "ds"),
        "lcs_vs_none_sr": paired(frame, lcs, none, "sr"),
        "cfg_action_vs_none_ds": paired(frame, cfg_a, none, "ds"),
        "cfg_latent_vs_none_ds": paired(frame, cfg_l, none, "ds"),
        "lcs_vs_cfg_action_adherence": paired(frame, lcs, cfg_a, "adherence"),
        "lcs_vs_cfg_latent_adherence": paired(frame, lcs, cfg_l, "adherence"),
        "lcs_vs_none_adherence": paired(frame, lcs, none, "adherence"),
    }
    return {"table1": table1, "sweeps": sweeps, "table3": table3, "comparisons": comparisons}


def fmt(v: Any, digits: int = 2) -> str:
    """A table cell: ``v`` with ``digits`` decimals, '-' for a missing or non-finite value."""
    return "-" if v is None or (isinstance(v, float) and not np.isfinite(v)) else f"{v:.{digits}f}"


def _pm(s: dict, m: str) -> str:
    return f"{fmt(s.get(m))} ± {fmt(s.get(m + '_std'))}"


def _ci(ci: Any) -> str:
    return "-" if not ci else f"[{fmt(ci[0])}, {fmt(ci[1])}]"


def tables_markdown(tables: dict[str, Any]) -> str:
    """Table I, Table III and the sweep table as markdown."""
    kinds = [k for k in EVENT_KINDS
             if any(f"{k}_adherence" in r for r in tables["table1"] + tables["sweeps"])]
    head = "".join(f" {k} adherence [%] |" for k in kinds)

    def by_kind(r: dict[str, Any]) -> str:
        return "".join(f" {_pm(r, f'{k}_adherence')} |" for k in kinds)

    lines = ["## Table I: closed loop", "",
             "Mean ± std over training seeds; 95% bootstrap CI of DS over routes and over "
             "route x seed episodes." + (" Conflict and control adherence: on the decision "
                                         "events of each kind (docs/METRICS.md)."
                                         if kinds else ""), "",
             "| setting | DS | DS CI routes | DS CI episodes | SR [%] | Efficiency | "
             "Comfortness [%] | adherence [%] |" + head + " episodes |",
             "|---" * (9 + len(kinds)) + "|"]
    for r in tables["table1"]:
        lines.append(f"| {r['row']} | {_pm(r, 'ds')} | {_ci(r.get('ds_ci_routes'))} | "
                     f"{_ci(r.get('ds_ci_episodes'))} | {_pm(r, 'sr')} | "
                     f"{_pm(r, 'efficiency')} | {_pm(r, 'comfort')} | {_pm(r, 'adherence')} |"
                     f"{by_kind(r)} {r['episodes']} |")
    cmds = [c.name for c in COMMANDS]
    lines += ["", "### Adherence by command [%]", "", "| setting | " + " | ".join(cmds) + " |",
              "|---" * (len(cmds) + 1) + "|"]
    for r in tables["table1"]:
        by = r.get("adherence_by_command") or {}
        lines.append(f"| {r['row']} | " + " | ".join(fmt(by.get(c), 1) for c in cmds) + " |")
    lines += ["", "## Table III: steering base", "",
              "Both bases on the routes both have.", "",
              "| gamma | base | DS | SR [%] | DS diff cond - uncond (CI routes) | routes |",
              "|---|---|---|---|---|---|"]
    for r in tables["table3"]:
        d = r["ds_diff"]
        lines.append(f"| {r['gamma']:g} | z_uncond + gamma delta | {_pm(r['uncond'], 'ds')} | "
                     f"{_pm(r['uncond'], 'sr')} | | {r['uncond'].get('n_routes', 0)} |")
        lines.append(f"| {r['gamma']:g} | z_cond + gamma delta (LCS) | {_pm(r['cond'], 'ds')} | "
                     f"{_pm(r['cond'], 'sr')} | {fmt(d.get('diff'))} {_ci(d.get('ci95'))} | "
                     f"{r['cond'].get('n_routes', 0)} |")
    lines += ["", "## Sweeps (Fig. 2 and Fig. 4)", "",
              "Each sweep on the routes all of its points have.", "",
              "| variant | param | value | DS | DS CI routes | SR [%] | SR CI routes | "
              "adherence [%] |" + head + " routes |", "|---" * (9 + len(kinds)) + "|"]
    for r in tables["sweeps"]:
        lines.append(f"| {r['variant']} | {r['param']} | {r['value']:g} | {_pm(r, 'ds')} | "
                     f"{_ci(r.get('ds_ci_routes'))} | {_pm(r, 'sr')} | "
                     f"{_ci(r.get('sr_ci_routes'))} | {_pm(r, 'adherence')} |{by_kind(r)} "
                     f"{r.get('n_routes', 0)} |")
    return "\n".join(lines) + "\n"


def plot_sweeps(sweeps: list[dict[str, Any]], path: Path) -> Path:
    """DS and SR against w (both CFG variants) and gamma (lcs), 95% CI bands over routes."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(2, 2, figsize=(10, 7))
    for col, param in enumerate(("w", "gamma")):
        for row, metric in enumerate(("ds", "sr")):
            ax = axes[row][col]
            for variant in sorted({r["variant"] for r in sweeps if r["param"] == param}):
                pts = [r for r in sweeps if r["param"] == param and r["variant"] == variant
                       and r.get(metric) is not None]
                if not pts:
                    continue
                x = [p["value"] for p in pts]
                y = [p[metric] for p in pts]
                lo = [p[f"{metric}_ci_routes"][0] for p in pts]
                hi = [p[f"{metric}_ci_routes"][1] for p in pts]
                ax.plot(x, y, marker="o", label=variant)
                ax.fill_between(x, lo, hi, alpha=0.2)
            ax.set_xlabel(param)
            ax.set_ylabel("Driving Score" if metric == "ds" else "Success Rate [%]")
            ax.grid(alpha=0.3)
            ax.legend(fontsize=8)
    fig.suptitle("Steering strength sweeps (95% CI over routes)")
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path
