"""The gap study's claims on a built results table: two policies, one with a large conflict gap
that steering closes, one with a small gap, and the expert."""

from __future__ import annotations

import json
import subprocess
import sys

import pandas as pd
import pytest

from lcs_sumo.core.commands import Command
from lcs_sumo.core.records import CommandOutcome, EpisodeResult
from lcs_sumo.gap import study
from lcs_sumo.metrics import aggregate

CMDS = ("LEFT", "RIGHT", "STRAIGHT")
#: conflict events missed of the 10 per command, by (policy, variant)
MISSED = {("default", "none"): (2, 0, 1), ("default", "lcs"): (1, 0, 0),
          ("default", "cfg_action"): (1, 0, 0),
          ("imbalanced", "none"): (6, 4, 5), ("imbalanced", "lcs"): (2, 1, 2),
          ("imbalanced", "cfg_action"): (10, 4, 5), ("expert", "none"): (0, 0, 0)}


def _result(route: int, made: bool, conflict: bool = True) -> EpisodeResult:
    cmd = Command[CMDS[route % 3]]
    ev = CommandOutcome(0, int(cmd), int(cmd) if made else 0, made, 30.0, conflict=conflict)
    ctl = CommandOutcome(1, int(Command.LEFT), int(Command.LEFT), True, 80.0, conflict=False)
    return EpisodeResult(route_id=f"r{route:02d}", town="t0", scenario="turn_left",
                         status="Completed" if made else "Failed: route_deviation",
                         rc=100.0 if made else 40.0, route_length_m=100.0,
                         distance_driven_m=100.0, distance_outside_lanes_m=0.0, infractions=[],
                         events=[ev, ctl], latency_ms=[1.0], meta={"held_out": False}, trace={})


def results_table(conflict: bool = True) -> pd.DataFrame:
    """``conflict=False``: every event a control event, as on town_control."""
    rows = []
    for (policy, variant), missed in MISSED.items():
        for route in range(30):
            c = route % 3
            made = route // 3 >= missed[c]  # the first `missed` routes of each command fail
            params = {"gamma": 0.1} if variant == "lcs" else {"w": 3.0} if variant != "none" else {}
            row = aggregate.row_from_result(_result(route, made, conflict), variant, 0, params)
            row.update(policy=policy, task_id=f"{policy}-{variant}-{route}")
            rows.append(row)
    return pd.DataFrame(rows)


def test_conflict_rates_and_the_paired_difference():
    frame = study.policy_frame(results_table(), "imbalanced")
    none = study.route_counts(frame, "none", "conflict")
    lcs = study.route_counts(frame, "lcs", "conflict")
    assert study.rate(none) == pytest.approx(100 * 15 / 30)
    assert study.rate(lcs) == pytest.approx(100 * 25 / 30)
    d = study.paired_rate_difference(lcs, none)
    assert d["diff"] == pytest.approx(100 * 10 / 30) and d["n_routes"] == 30
    assert 0 < d["ci95"][0] < d["diff"] < d["ci95"][1]
    # the expert's rows are in every policy's frame, labelled apart
    assert study.rate(study.route_counts(frame, study.EXPERT_LABEL, "conflict")) == 100.0


def test_claims_name_policy_and_suite_and_follow_the_verdict_rules():
    df = results_table()
    claims = study.gap_claims(study.policy_frame(df, "imbalanced"), "imbalanced", "town_x")
    by = {c["claim"]: c for c in claims}
    assert all(c["policy"] == "imbalanced" and c["suite"] == "town_x" for c in claims)
    assert by["LCS raises adherence on conflict events"]["verdict"] == "reproduced"
    # lcs makes 25 of 30, cfg_action 11 of 30: lcs is at least as good
    assert by["LCS closes the gap at least as well as two-pass CFG"]["verdict"] == "reproduced"
    default = {c["claim"]: c for c in study.gap_claims(study.policy_frame(df, "default"),
                                                       "default", "town_x")}
    # the default makes 27 of 30 unsteered and 29 with lcs: 2 routes, no resolved effect
    assert default["LCS raises adherence on conflict events"]["verdict"] == "not reproduced"


def test_a_suite_without_conflict_events_measures_no_adherence_claim_but_its_ds():
    """town_control: nothing to say about closing a conflict gap (not "+nan points"), while
    the DS claims stand, with a reason that names why there is no gap."""
    frame = study.policy_frame(results_table(conflict=False), "imbalanced")
    claims = {c["claim"]: c for c in study.gap_claims(frame, "imbalanced", "town_c")}
    for name in ("LCS raises adherence on conflict events",
                 "LCS closes the gap at least as well as two-pass CFG"):
        assert claims[name]["verdict"] == "not measured"
        assert claims[name]["reason"] == "no conflict events on this suite"
    ds = claims["lcs raises the Driving Score over no steering"]
    assert ds["verdict"] in ("reproduced", "not reproduced", "opposite") and ds["ci95"]
    assert not any("nan" in str(c[k]) for c in claims.values() for k in ("ours", "reason"))


def test_the_mechanism_slope_over_policy_and_command_cells():
    df = results_table()
    frames = {(p, "town_x"): study.policy_frame(df, p) for p in ("default", "imbalanced")}
    cells = study.mechanism_cells(frames, "lcs")
    assert len(cells) == 6
    big = next(c for c in cells if c["policy"] == "imbalanced" and c["command"] == "LEFT")
    assert big["gap"] == pytest.approx(60.0) and big["gain"] == pytest.approx(40.0)
    claim = study.mechanism_claim(frames, "lcs", n_resamples=200)
    assert claim["verdict"] == "reproduced" and claim["ci95"][0] > 0
    # cfg_action's gain does not grow with the gap: the fit says so
    assert study.mechanism_claim(frames, "cfg_action", n_resamples=200)["verdict"] != "reproduced"
    # a suite without cells (no conflict events) added to the study leaves the draws as they were
    quiet = {}
    for (p, _), f in frames.items():
        q = f.copy()
        q[[c for c in q.columns if c.startswith("conflict_")]] = 0
        quiet[(p, "town_y")] = q
    more = study.mechanism_claim({**quiet, **frames}, "lcs", n_resamples=200)
    assert more["ci95"] == claim["ci95"] and more["suite"] == "town_x"


def test_the_study_command_writes_claims_and_refuses_bad_input(tmp_path):
    csv = tmp_path / "results.csv"
    results_table().to_csv(csv, index=False)
    out = tmp_path / "gap"
    cmd = [sys.executable, "-m", "lcs_sumo.gap", "study", "--suite", f"town_x={csv}",
           "--out", str(out)]
    done = subprocess.run(cmd, capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    claims = json.loads((out / "claims.json").read_text())
    assert {c["suite"] for c in claims} >= {"town_x"} and all("policy" in c for c in claims)
    assert (out / "town_x" / "imbalanced" / "tables" / "gap.md").is_file()
    assert "Manoeuvre or speed" in (out / "GAP.md").read_text()
    # the combined rows it wrote rebuild the same claims
    again = tmp_path / "again"
    done = subprocess.run(cmd[:5] + [f"town_x={out / 'town_x' / 'results.csv'}", "--out",
                                     str(again)], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert json.loads((again / "claims.json").read_text()) == claims
    for bad, what in ((f"town_x={tmp_path / 'nope.csv'}", "missing"), ("town_x", "NAME=CSV")):
        done = subprocess.run(cmd[:5] + [bad, "--out", str(out)], capture_output=True, text=True)
        assert done.returncode != 0 and what in done.stderr
        assert "Traceback" not in done.stderr and len(done.stderr.strip().splitlines()) == 1


def test_the_dropout_figure_per_p_drop_and_variant(tmp_path):
    """Two 'trainings': at p_drop 0.3 the imbalanced rows, at 0.7 the default rows; the figure's
    numbers are each policy's own DS, SR and conflict adherence, and the expert is left out."""
    df = results_table()
    files = {}
    for p_drop, policy in ((0.3, "imbalanced"), (0.7, "default")):
        files[p_drop] = tmp_path / f"p{p_drop}.csv"
        rows = df[df["policy"].isin([policy, "expert"])]
        # a parameter set apart (lcs:centroids=speed beside lcs) is not the plain variant
        speed = rows[rows["variant"] == "lcs"].assign(**{aggregate.PARAM_PREFIX + "centroids":
                                                         "speed", "ds": 0.0})
        speed["task_id"] = speed["task_id"] + "-speed"
        pd.concat([rows, speed]).to_csv(files[p_drop], index=False)
    pts = study.dropout_points(study.dropout_rows({k: [str(v)] for k, v in files.items()}))
    assert list(pts["variant"]) == ["none", "none", "cfg_action", "cfg_action", "lcs", "lcs"]
    got = pts.set_index(["variant", "p_drop"])
    for p_drop, policy in ((0.3, "imbalanced"), (0.7, "default")):
        for variant in study.DROPOUT_VARIANTS:
            rows = df[(df["policy"] == policy) & (df["variant"] == variant)]
            assert got.loc[(variant, p_drop), "ds"] == pytest.approx(rows["ds"].mean())
            assert got.loc[(variant, p_drop), "sr"] == pytest.approx(rows["success"].mean() * 100)
            assert got.loc[(variant, p_drop), "conflict"] == pytest.approx(
                100 * rows["conflict_ok"].sum() / rows["conflict_n"].sum())
            assert got.loc[(variant, p_drop), "tasks"] == 30
    assert got.loc[("lcs", 0.3), "conflict"] == pytest.approx(100 * 25 / 30)
    # through the command: the figure, its table in GAP.md and its numbers in gap.json
    csv = tmp_path / "results.csv"
    df.to_csv(csv, index=False)
    out = tmp_path / "gap"
    cmd = [sys.executable, "-m", "lcs_sumo.gap", "study", "--suite", f"town_x={csv}",
           "--out", str(out)] + [a for k, v in files.items() for a in ("--dropout", f"{k}={v}")]
    done = subprocess.run(cmd, capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert (out / "dropout.png").stat().st_size > 10_000
    assert "## Dropout ratio" in (out / "GAP.md").read_text()
    numbers = json.loads((out / "gap.json").read_text())["dropout"]
    assert len(numbers) == 6
    # the rows it wrote rebuild the same figure numbers
    again = tmp_path / "again"
    done = subprocess.run(cmd[:6] + ["--out", str(again), "--dropout",
                                     f"0.3={out / 'dropout' / 'p0.3.csv'}", "--dropout",
                                     f"0.7={out / 'dropout' / 'p0.7.csv'}"],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert json.loads((again / "gap.json").read_text())["dropout"] == numbers
    done = subprocess.run(cmd[:8] + ["--dropout", f"high={csv}"], capture_output=True, text=True)
    assert done.returncode == 2 and "with a number P" in done.stderr
    assert "Traceback" not in done.stderr
    done = subprocess.run(cmd[:8] + ["--dropout", f"0.3={csv}"], capture_output=True, text=True)
    assert done.returncode != 0 and "one policy for --dropout 0.3" in done.stderr
    assert "Traceback" not in done.stderr


def test_strengths_are_tuned_on_the_tuning_rows_by_ds_with_the_smaller_on_a_tie(tmp_path):
    """Tuning rows of one policy at three strengths per variant: the pick is the highest mean
    DS (w = 1.5 here), the smaller strength on a tie (gamma 0.05 against 0.2); the table marks
    the pick and the paper's default; the rows it writes rebuild the same numbers; two policies
    are a one-line error."""
    from lcs_sumo.gap import tune

    base = results_table()
    base = base[base["policy"] == "imbalanced"]
    ds_shift = {("cfg_action", 1.5): 5.0, ("cfg_action", 3.0): 0.0, ("cfg_action", 5.0): -5.0,
                ("lcs", 0.05): 2.0, ("lcs", 0.1): 1.0, ("lcs", 0.2): 2.0}
    frames = [base[base["variant"] == "none"]]
    for (variant, value), shift in ds_shift.items():
        col = aggregate.PARAM_PREFIX + tune.STRENGTH[variant]
        rows = base[base["variant"] == variant].assign(**{col: value})
        rows = rows.assign(ds=rows["ds"] + shift, task_id=rows["task_id"] + f"-{value:g}")
        frames.append(rows)
    df = pd.concat(frames, ignore_index=True)
    pts = tune.tune_points(df)
    assert len(pts) == 7 and pts["tasks"].eq(30).all()
    assert tune.picked(pts) == {"cfg_action": 1.5, "lcs": 0.05}
    got = pts.set_index(["variant", "strength"])
    lcs = base[base["variant"] == "lcs"]
    assert got.loc[("lcs", 0.2), "ds"] == pytest.approx(lcs["ds"].mean() + 2.0)
    assert got.loc[("lcs", 0.2), "conflict"] == pytest.approx(100 * 25 / 30)
    csv = tmp_path / "tune.csv"
    df.to_csv(csv, index=False)
    suite = tmp_path / "suite.csv"
    results_table().to_csv(suite, index=False)
    out = tmp_path / "gap"
    cmd = [sys.executable, "-m", "lcs_sumo.gap", "study", "--suite", f"town_x={suite}",
           "--out", str(out), "--tune", str(csv)]
    done = subprocess.run(cmd, capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    numbers = json.loads((out / "gap.json").read_text())["tune"]
    assert numbers["picked"] == {"cfg_action": 1.5, "lcs": 0.05}
    assert numbers["paper_default"] == {"cfg_action": 3.0, "lcs": 0.1}
    text = (out / "GAP.md").read_text()
    assert "## Steering strengths tuned on held-apart routes" in text
    assert "| w = 1.5 |" in text and "picked" in text and "paper's default" in text
    again = tmp_path / "again"
    done = subprocess.run(cmd[:6] + ["--out", str(again), "--tune", str(out / "tune" / "results.csv")],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert json.loads((again / "gap.json").read_text())["tune"] == numbers
    two = tmp_path / "two.csv"
    pd.concat([df, df.assign(policy="default", task_id=df["task_id"] + "-d")]).to_csv(two)
    done = subprocess.run(cmd[:9] + [str(two)], capture_output=True, text=True)
    assert done.returncode != 0 and "tuning rows of one policy" in done.stderr
    assert "Traceback" not in done.stderr


def test_the_manoeuvre_or_speed_rows_are_compared_on_the_seeds_they_share():
    """none and lcs on seeds 0 and 1, lcs_path on seed 0 only: every row of the table is its
    seed-0 rows (DS and conflict adherence), not a two-seed mean beside a one-seed one."""
    base = results_table()
    base = base[base["policy"].isin(["imbalanced", "expert"])]
    s1 = base[base["variant"].isin(["none", "lcs"]) & (base["policy"] == "imbalanced")]
    s1 = s1.assign(seed=1, ds=0.0, conflict_ok=0, task_id=s1["task_id"] + "-s1")
    path = base[base["variant"] == "lcs"].assign(variant="lcs_path", ds=50.0)
    path["task_id"] = path["task_id"] + "-path"
    frame = study.policy_frame(pd.concat([base, s1, path], ignore_index=True), "imbalanced")
    rows = {r["label"]: r for r in study.speed_table(frame)}
    assert set(rows) == {"none", "lcs", "lcs_path"}
    for label, variant in (("none", "none"), ("lcs", "lcs")):
        seed0 = base[(base["policy"] == "imbalanced") & (base["variant"] == variant)]
        assert rows[label]["seeds"] == [0] and rows[label]["n_tasks"] == 30
        assert rows[label]["ds"] == pytest.approx(seed0["ds"].mean())
        assert rows[label]["conflict"] == pytest.approx(
            100 * seed0["conflict_ok"].sum() / seed0["conflict_n"].sum())
    assert rows["lcs_path"]["ds"] == pytest.approx(50.0)


def test_the_picked_strengths_are_reported_beside_the_defaults_on_the_evaluation_suite(tmp_path):
    """--tuned town_x=CSV: on the suite's seeds the picked rows have, none, each variant at the
    paper's default and at the picked strength, with their own DS and conflict adherence; a
    suite not given with --suite is a one-line error."""
    from lcs_sumo.gap import tune

    suite_rows = results_table()
    imb = suite_rows[suite_rows["policy"] == "imbalanced"]
    picked_rows = []
    for variant, value, ds in (("cfg_action", 1.5, 11.0), ("lcs", 0.05, 22.0)):
        col = aggregate.PARAM_PREFIX + tune.STRENGTH[variant]
        rows = imb[imb["variant"] == variant].assign(**{col: value, "ds": ds})
        rows["task_id"] = rows["task_id"] + f"-{value:g}"
        picked_rows.append(rows)
    tuned = pd.concat(picked_rows, ignore_index=True)
    # lcs:centroids=speed at gamma 0.1 beside the plain lcs: not the paper's default row
    speed = imb[imb["variant"] == "lcs"].assign(**{aggregate.PARAM_PREFIX + "centroids": "speed",
                                                   "ds": 0.0})
    speed["task_id"] = speed["task_id"] + "-speed"
    suite_rows = pd.concat([suite_rows, speed], ignore_index=True)
    got = tune.tuned_rows(suite_rows, tuned, "imbalanced", {"cfg_action": 1.5, "lcs": 0.05})
    assert [(r["variant"], r["role"]) for r in got] == [
        ("none", ""), ("cfg_action", "paper's default"), ("cfg_action", "picked"),
        ("lcs", "paper's default"), ("lcs", "picked")]
    by = {(r["variant"], r["strength"]): r for r in got}
    assert by[("lcs", 0.05)]["ds"] == 22.0 and by[("cfg_action", 1.5)]["ds"] == 11.0
    lcs = imb[imb["variant"] == "lcs"]
    assert by[("lcs", 0.1)]["ds"] == pytest.approx(lcs["ds"].mean())
    assert by[("lcs", 0.1)]["conflict"] == pytest.approx(100 * 25 / 30)
    assert by[("lcs", 0.1)]["tasks"] == 30
    suite_csv, tuned_csv, tune_csv = (tmp_path / f"{n}.csv" for n in ("suite", "tuned", "tune"))
    suite_rows.to_csv(suite_csv, index=False)
    tuned.to_csv(tuned_csv, index=False)
    high = tuned.assign(ds=100.0, task_id=tuned["task_id"] + "-tune")  # the picks there
    pd.concat([imb, high], ignore_index=True).to_csv(tune_csv, index=False)
    out = tmp_path / "gap"
    cmd = [sys.executable, "-m", "lcs_sumo.gap", "study", "--suite", f"town_x={suite_csv}",
           "--out", str(out), "--tune", str(tune_csv), "--tuned", f"town_x={tuned_csv}"]
    done = subprocess.run(cmd, capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    entry = json.loads((out / "gap.json").read_text())["tune"]["evaluated"]
    assert entry["suite"] == "town_x" and len(entry["rows"]) == 5
    assert "at the paper's default and at the picked strength" in (out / "GAP.md").read_text()
    done = subprocess.run(cmd[:-1] + [f"town_y={tuned_csv}"], capture_output=True, text=True)
    assert done.returncode != 0 and "--tuned SUITE=CSV with a suite given" in done.stderr
    assert "Traceback" not in done.stderr
