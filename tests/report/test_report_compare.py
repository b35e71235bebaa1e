"""``report --compare`` on two real runs of the shipped model (libsumo): one as shipped, one
with the lateral PID gain x 1.2; and its one-line errors."""

from __future__ import annotations

import dataclasses
import json
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest

from lcs_sumo.paths import models_dir, routes_dir

pytestmark = pytest.mark.skipif(
    not (routes_dir() / "smoke.rou.xml").is_file()
    or not (models_dir() / "default" / "seed0" / "model.pt").is_file(),
    reason="smoke suite or shipped model missing")

ARGS = ["--routes", "smoke", "--limit", "3", "--steering", "none", "--seeds", "0",
        "--policy", "default", "--time-cap-s", "20", "--no-media", "--no-report",
        "--no-progress"]


def _report(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "lcs_sumo.report", *args],
                          capture_output=True, text=True, timeout=300)


@pytest.fixture(scope="module")
def runs(tmp_path_factory) -> tuple[Path, Path]:
    root = tmp_path_factory.mktemp("compare")
    a, b = root / "shipped", root / "gain"
    proc = subprocess.run([sys.executable, "-m", "lcs_sumo.run", *ARGS, "--workers", "2",
                           "--out", str(a)], capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr[-2000:]
    # the same run with the lateral gain raised 20%, in this process (sequential executor)
    from lcs_sumo.control import tracker
    from lcs_sumo.tools.run import main

    shipped = tracker.TrackerConfig()
    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(tracker, "TrackerConfig", lambda: dataclasses.replace(
            shipped, lat_kp=shipped.lat_kp * 1.2))
        assert main([*ARGS, "--executor", "sequential", "--out", str(b)]) == 0
    assert tracker.PIDTracker().config.lat_kp == shipped.lat_kp
    return a, b


def test_compare_names_the_differing_tasks_rows_and_machines(runs):
    from lcs_sumo.report.compare import compare_runs

    a, b = runs
    c = compare_runs(a, b)
    assert c["tasks"] == [3, 3] and c["shared"] == 3 and not c["only_a"] and not c["only_b"]
    assert c["differ"], "a 20% higher steering gain changed no result column"
    for cols in c["differ"].values():
        assert cols and not set(cols) & {"wall_time_s", "latency_ms_mean"}
    assert any({"steps", "comfort", "rc", "ds"} & set(cols) for cols in c["differ"].values())
    (row,) = c["paired"]
    assert row["row"] == "none" and row["n_routes"] == 3
    da, db = (pd.read_csv(x / "results.csv") for x in (a, b))
    assert row["ds_a"] == pytest.approx(da["ds"].mean()) and row["ds_b"] == pytest.approx(
        db["ds"].mean())
    assert row["ds_diff"] == pytest.approx(row["ds_b"] - row["ds_a"])
    assert row["ds_ci"][0] <= row["ds_diff"] <= row["ds_ci"][1]
    assert row["sr_a"] == pytest.approx(100 * da["success"].mean())
    assert c["same_machine_kind"] and len(c["machines"][0]) == 1
    assert c["deterministic"] == [False, False]
    assert c["machines"][0][0]["packages"]["onnxruntime"]
    same = compare_runs(a, a)  # a run against itself: nothing differs, every CI is [0, 0]
    assert same["differ"] == {} and same["paired"][0]["ds_diff"] == 0.0
    assert same["paired"][0]["ds_ci"] == [0.0, 0.0]


def test_compare_cli_prints_the_comparison_and_json(runs):
    a, b = runs
    proc = _report("--compare", str(a), str(b))
    assert proc.returncode == 0, proc.stderr
    out = proc.stdout
    assert "same machine kind: yes" in out and "onnxruntime" in out and "eclipse-sumo" in out
    assert "  --deterministic: A no, B no\n" in out  # run.json says how each run was made
    from lcs_sumo.report.compare import compare_runs

    c = compare_runs(a, b)
    assert f"{len(c['differ'])} differ, 0 only in A, 0 only in B" in out
    for tid, cols in c["differ"].items():
        assert f"  {tid}: {', '.join(cols)}" in out
    assert "paired differences B - A" in out and "\n  none " in out
    as_json = json.loads(_report("--compare", str(a), str(b), "--json").stdout)
    assert as_json["differ"] == c["differ"]


def test_compare_bad_input_is_one_error_line(tmp_path, runs):
    empty = tmp_path / "empty"
    empty.mkdir()
    for args, needle in (((str(tmp_path / "nope"), str(runs[0])), "missing"),
                         ((str(runs[0]), str(empty)), "expected results")):
        proc = _report("--compare", *args)
        assert proc.returncode == 2 and proc.stdout == ""
        lines = proc.stderr.strip().splitlines()
        assert len(lines) == 1 and lines[0].startswith("error:") and needle in lines[0], lines
