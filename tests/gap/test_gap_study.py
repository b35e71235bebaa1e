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


def _result(route: int, made: bool) -> EpisodeResult:
    cmd = Command[CMDS[route % 3]]
    ev = CommandOutcome(0, int(cmd), int(cmd) if made else 0, made, 30.0, conflict=True)
    ctl = CommandOutcome(1, int(Command.LEFT), int(Command.LEFT), True, 80.0, conflict=False)
    return EpisodeResult(route_id=f"r{route:02d}", town="t0", scenario="turn_left",
                         status="Completed" if made else "Failed: route_deviation",
                         rc=100.0 if made else 40.0, route_length_m=100.0,
                         distance_driven_m=100.0, distance_outside_lanes_m=0.0, infractions=[],
                         events=[ev, ctl], latency_ms=[1.0], meta={"held_out": False}, trace={})


def results_table() -> pd.DataFrame:
    rows = []
    for (policy, variant), missed in MISSED.items():
        for route in range(30):
            c = route % 3
            made = route // 3 >= missed[c]  # the first `missed` routes of each command fail
            params = {"gamma": 0.1} if variant == "lcs" else {"w": 3.0} if variant != "none" else {}
            row = aggregate.row_from_result(_result(route, made), variant, 0, params)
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
