"""End to end: real SUMO (libsumo) + a real torch policy through `python -m lcs_sumo.run`.

Uses models/default/seed0 when shipped, else a random-init DrivingPolicy with a random
centroid table made here through the policy API (weights random, machinery real). Kept short:
two smoke routes, two variants, a 15 s time cap.
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest

from lcs_sumo.evaluate.runner import TIMING_COLUMNS
from lcs_sumo.paths import models_dir, routes_dir

REQUIRED_COLUMNS = (
    "task_id", "route_id", "town", "scenario", "variant", "seed", "status", "rc", "penalty",
    "ds", "success", "efficiency", "comfort", "latency_ms_mean", "latency_ms_p50",
    "latency_ms_p95", "param_gamma", "n_collision_vehicle", "n_red_light", "ev_LEFT_n",
    "ev_LEFT_ok", "sumo_version", "lcs_sumo_version", "wall_time_s",
)

pytestmark = pytest.mark.skipif(not (routes_dir() / "smoke.rou.xml").is_file(),
                                reason="routes/smoke.rou.xml not built")


@pytest.fixture(scope="module")
def checkpoint(tmp_path_factory) -> Path:
    shipped = models_dir() / "default" / "seed0" / "model.pt"
    if shipped.is_file() and shipped.with_name("centroids.pt").is_file():
        return shipped
    import torch

    from lcs_sumo.policy.models.centroid_table import CentroidTable
    from lcs_sumo.policy.models.checkpoint import save_checkpoint
    from lcs_sumo.policy.models.model import DrivingPolicy, PolicyConfig

    d = tmp_path_factory.mktemp("model")
    torch.manual_seed(0)
    model = DrivingPolicy(PolicyConfig())
    sha = save_checkpoint(d / "model.pt", model, "random-init", {"note": "e2e test, random"})
    tokens, hidden = model.latent_shape
    mu = torch.randn(7, tokens, hidden, generator=torch.Generator().manual_seed(1)) * 0.1
    CentroidTable(delta=mu - mu.mean(0), mu=mu, mu_g=mu.mean(0), counts=(1,) * 7,
                  ckpt_sha256=sha).save(d / "centroids.pt")
    return d / "model.pt"


def _run(out: Path, ckpt: Path, *extra: str) -> subprocess.CompletedProcess:
    cmd = [sys.executable, "-m", "lcs_sumo.run", "--routes", "smoke", "--limit", "2",
           "--steering", "none,lcs", "--ckpt", str(ckpt), "--time-cap-s", "15",
           "--out", str(out), "--no-progress", *extra]
    return subprocess.run(cmd, capture_output=True, text=True, timeout=600)


def _results(out: Path) -> pd.DataFrame:
    return pd.read_csv(out / "results.csv").drop(columns=list(TIMING_COLUMNS))


def test_smoke_run_files_columns_statuses_and_repeatability(tmp_path, checkpoint):
    a, b = tmp_path / "a", tmp_path / "b"
    proc = _run(a, checkpoint, "--workers", "2")
    assert proc.returncode == 0, proc.stderr
    df = pd.read_csv(a / "results.csv")
    assert [c for c in REQUIRED_COLUMNS if c not in df.columns] == []
    # the shipped model x {none, lcs} on 2 routes, and the privileged expert once per route
    assert len(df) == 6 and df["task_id"].is_unique and df["task_id"].tolist() == sorted(df["task_id"])
    assert set(df["variant"]) == {"none", "lcs"} and (df["seed"] == 0).all()
    expert = df[df["policy"] == "expert"]
    assert len(expert) == 2 and set(expert["variant"]) == {"none"}
    assert set(df["policy"]) == {"default", "expert"}
    assert df["status"].str.match(r"^(Completed|Failed: \w+)$").all(), df["status"].tolist()
    assert (df.loc[df["policy"] == "default", "latency_ms_mean"] > 0).all() and df["sumo_version"].eq("1.28.0").all()
    pd.testing.assert_frame_equal(pd.read_parquet(a / "results.parquet"), df, check_dtype=False)
    summary = json.loads((a / "summary.json").read_text())
    assert summary["complete"] and summary["tasks"] == 6
    assert set(summary["variants"]) == {"none", "lcs", "Expert (privileged)"}
    assert "Expert (privileged)" in (a / "tables" / "main.md").read_text()
    assert any((a / "tables").iterdir()) and (a / "plots").is_dir()
    for tid in df.loc[df["success"] == 0, "task_id"]:
        assert (a / "plots" / "trajectories" / f"{tid}.png").is_file()
        assert list((a / "videos").glob(f"{tid}.*")), f"no failure video for {tid}"
        assert (a / "traces" / f"{tid}.npz").is_file()
    record = json.loads(next((a / "records").glob("*lcs*.json")).read_text())
    assert record["task"]["params"] == {"gamma": 0.1}
    assert record["result"]["meta"]["driver"]["steering"]["gamma"] == 0.1
    assert "trace" not in record["result"] and "frames" not in record["result"]["meta"]
    # one executed-maneuver rule: executed == commanded exactly when the event succeeded, so
    # the confusion matrix's diagonal is the adherence numerator
    for path in (a / "records").glob("*.json"):
        for ev in json.loads(path.read_text())["result"]["events"]:
            if ev["success"] is not None:
                assert (ev["executed"] == ev["command"]) == ev["success"], (path.name, ev)
    for _, row in df.iterrows():
        m = json.loads(row["confusion"])
        ok = sum(int(row[f"ev_{name}_ok"]) for name in
                 ("LEFT", "RIGHT", "STRAIGHT", "LANEFOLLOW", "CHANGELANELEFT", "CHANGELANERIGHT"))
        assert sum(m[i][i] for i in range(6)) == ok, row["task_id"]

    proc = _run(b, checkpoint, "--executor", "sequential", "--no-media", "--no-report")
    assert proc.returncode == 0, proc.stderr
    pd.testing.assert_frame_equal(_results(b), _results(a))  # same seeds, same rows

    again = _run(a, checkpoint)
    assert again.returncode == 2 and "--resume" in again.stderr
    resumed = _run(a, checkpoint, "--resume")
    assert resumed.returncode == 0 and "0 episodes" in resumed.stderr
    pd.testing.assert_frame_equal(_results(a), _results(b))


def test_sweep_cli_shares_one_store(tmp_path, checkpoint):
    out = tmp_path / "sweep"
    base = [sys.executable, "-m", "lcs_sumo.sweep", "--param", "gamma", "--routes", "smoke",
            "--limit", "1", "--ckpt", str(checkpoint), "--time-cap-s", "5", "--out", str(out),
            "--no-progress", "--no-media", "--workers", "2"]
    proc = subprocess.run(base + ["--values", "0,0.3"], capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr
    proc = subprocess.run(base + ["--values", "0,0.3,0.5", "--resume"], capture_output=True,
                          text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr
    assert "1 episodes" in proc.stderr  # only the new value ran
    table = pd.read_csv(out / "sweep.csv")
    assert table["gamma"].tolist() == [0.0, 0.3, 0.5] and (table["variant"] == "lcs").all()
    assert table["complete"].all() and (table["tasks"] == 1).all()
    assert (out / "plots" / "sweep_gamma.png").is_file()
    assert len(list((out / "records").glob("*.json"))) == 3


def test_ray_executor_gives_the_process_pool_results(tmp_path, checkpoint):
    """The optional Ray executor (pip install ".[ray]") runs the same episodes: same rows."""
    pytest.importorskip("ray")
    ray_out, proc_out = tmp_path / "ray", tmp_path / "process"
    proc = _run(ray_out, checkpoint, "--executor", "ray", "--workers", "2", "--no-media")
    assert proc.returncode == 0, proc.stderr
    proc = _run(proc_out, checkpoint, "--workers", "2", "--no-media")
    assert proc.returncode == 0, proc.stderr
    pd.testing.assert_frame_equal(_results(ray_out), _results(proc_out))
