"""The study command: its design, statistics, verdict rules, offline measures on a real
(small) trained model, decision-window centroids, and a real closed-loop study on one smoke
route that a resume rebuilds without running anything."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import torch

from lcs_sumo.core.commands import Command
from lcs_sumo.core.errors import CheckpointError, SteeringError
from lcs_sumo.steering.registry import SteeringRegistry
from lcs_sumo.study import claims as C
from lcs_sumo.study.closed_loop import (paired, run_order, setting_stats, shared_routes,
                                        stratified_order)
from lcs_sumo.study.design import StudyDesign, study_specs

REPO = Path(__file__).resolve().parents[2]


def test_design_has_every_setting_once_with_the_off_points():
    specs = [str(s) for s in study_specs(StudyDesign(), SteeringRegistry())]
    assert len(specs) == len(set(specs)) == 20
    for must in ("none", "cfg_action:w=1", "cfg_latent:w=5", "lcs:gamma=0", "lcs:gamma=0.3",
                 "lcs_uncond:gamma=0.1", "lcs_uncond:gamma=0.3",
                 "lcs:centroids=decision,gamma=0.1"):
        assert must in specs
    # cfg_action at w = 3 is in Table I and the w sweep, and runs once
    assert specs.count("cfg_action:w=3") == 1


def _frame(setting: str, ds: list[list[float]], ok: list[list[int]] | None = None):
    rows = []
    for seed, per_route in enumerate(ds):
        for r, v in enumerate(per_route):
            row = {"task_id": f"{setting}_{r}_{seed}", "setting": setting, "route_id": f"r{r}",
                   "seed": seed, "ds": v, "success": v == 100, "efficiency": 100.0,
                   "comfort": 0.5}
            if ok is not None:
                row.update({"ev_LEFT_n": 1, "ev_LEFT_ok": ok[seed][r]})
            rows.append(row)
    return pd.DataFrame(rows)


def test_stratified_order_keeps_routes_together_and_draws_towns_evenly():
    from types import SimpleNamespace as NS

    towns = {"a": 2, "b": 6}  # a small town and a big one
    tasks = [NS(route=NS(town=town, route_id=f"{town}_{k}"), task_id=f"{town}_{k}__{v}")
             for town, n in towns.items() for k in range(n) for v in ("lcs", "none")]
    order = stratified_order(tasks[::-1])
    assert sorted(t.task_id for t in order) == sorted(t.task_id for t in tasks)
    routes = [t.route.route_id for t in order]
    runs = [r for i, r in enumerate(routes) if i == 0 or r != routes[i - 1]]
    assert len(runs) == 8  # each route's tasks are next to each other
    first_half = {r.split("_")[0] for r in runs[:4]}
    assert first_half == {"a", "b"}  # not the first town's routes first
    assert sum(r.startswith("a") for r in runs[:4]) == 1  # in proportion: 1 of 2, 3 of 6
    assert [t.task_id for t in order[:2]] == sorted(t.task_id for t in order[:2])


def test_run_order_puts_table1_on_every_route_before_any_sweep():
    from lcs_sumo.evaluate.tasks import PolicySpec, make_tasks
    from lcs_sumo.routes.suite import load_suite
    from lcs_sumo.steering.spec import SteeringSpec
    from lcs_sumo.study.closed_loop import setting_of

    routes = load_suite("smoke")[:3]
    specs = study_specs(StudyDesign(suite="smoke", seeds=(0,)), SteeringRegistry())
    tasks = make_tasks(routes, specs, [PolicySpec(0, "m.pt", "c.pt")])
    tasks += make_tasks(routes, [SteeringSpec("none")], [PolicySpec(0, "", "", name="expert")])
    order = run_order(tasks, SteeringRegistry())
    assert sorted(t.task_id for t in order) == sorted(t.task_id for t in tasks)
    first = {"none", "cfg_action:w=3", "cfg_latent:w=3", "lcs:gamma=0.1", "expert"}
    head = [setting_of(t) in first for t in order]
    n = sum(head)
    assert n == 3 * len(first) and all(head[:n]) and not any(head[n:])


def test_a_sweep_compares_its_points_on_the_routes_all_of_them_have():
    frame = pd.DataFrame({"setting": ["a", "a", "a", "b", "b", "c"],
                          "route_id": ["r1", "r2", "r3", "r1", "r2", "r1"]})
    two = shared_routes(frame, ["a", "b"])
    assert sorted(two["route_id"]) == ["r1", "r1", "r2", "r2"]
    three = shared_routes(frame, ["a", "b", "c"])
    assert sorted(three["route_id"]) == ["r1", "r1", "r1"]
    assert set(three["setting"]) == {"a", "b", "c"}


def test_setting_stats_and_paired_differences():
    a = _frame("a", [[100, 80, 60, 100], [100, 70, 60, 90]], ok=[[1, 1, 0, 1], [1, 0, 0, 1]])
    b = _frame("b", [[50, 40, 30, 60], [60, 50, 20, 40]], ok=[[0, 0, 0, 1], [0, 0, 0, 0]])
    f = pd.concat([a, b], ignore_index=True)
    s = setting_stats(f, "a")
    assert s["episodes"] == 8 and s["n_routes"] == 4 and s["n_seeds"] == 2
    assert s["ds"] == pytest.approx(np.mean([85.0, 80.0]))
    assert s["ds_std"] == pytest.approx(np.std([85.0, 80.0], ddof=1))
    assert s["sr"] == pytest.approx(np.mean([50.0, 25.0]))
    assert s["adherence"] == pytest.approx(np.mean([75.0, 50.0]))
    assert s["adherence_by_command"]["LEFT"] == pytest.approx(62.5)
    lo, hi = s["ds_ci_routes"]
    assert lo <= s["ds"] <= hi
    d = paired(f, "a", "b", "ds")
    assert d["diff"] == pytest.approx(np.mean([85 - 50, 80 - 40, 60 - 25, 95 - 50]))
    assert d["ci95"][0] > 0 and d["n_routes"] == 4 and d["n_episodes"] == 8
    assert C.diff_verdict(d["ci95"]) == "reproduced"
    assert C.diff_verdict(paired(f, "b", "a", "ds")["ci95"]) == "opposite"
    adh = paired(f, "a", "b", "adherence")
    assert adh["diff"] > 0 and adh["n_routes"] == 4


def test_verdict_rules():
    assert C.diff_verdict([-1.0, 2.0]) == "not reproduced"
    assert C.diff_verdict([0.5, 2.0]) == "reproduced"
    assert C.diff_verdict([-0.2, -0.1], higher_is_better=False) == "reproduced"
    assert C.diff_verdict([0.1, 0.2], higher_is_better=False) == "opposite"
    assert C.diff_verdict(None) == "not measured"
    row = lambda v, ds: {"value": v, "ds": ds, "ds_ci_routes": [ds - 1, ds + 1]}  # noqa: E731
    peak = [row(1, 70), row(2, 75), row(3, 80), row(5, 72)]
    assert C._sweep_claim("c", "p", peak, 3.0, 1.0, "")["verdict"] == "reproduced"
    falling = [row(1, 80), row(2, 75), row(3, 70), row(5, 60)]
    got = C._sweep_claim("c", "p", falling, 3.0, 1.0, "ctx")
    assert got["verdict"] == "opposite" and "ctx" in got["reason"]
    other = [row(1, 70), row(2, 80), row(3, 75), row(5, 60)]
    assert C._sweep_claim("c", "p", other, 3.0, 1.0, "")["verdict"] == "not reproduced"


def test_claims_without_inputs_are_not_measured_with_every_field():
    claims = C.build_claims(None, None, None)
    assert len(claims) >= 10
    for c in claims:
        assert set(c) == {"claim", "paper", "ours", "ci95", "verdict", "reason"}
        assert c["verdict"] in C.VERDICTS
    assert {c["verdict"] for c in claims} == {"not measured"}


@pytest.fixture(scope="module")
def small_model(tmp_path_factory):
    """A real (tiny) navigation model trained on the synthetic data set, with its table."""
    from lcs_sumo.tools.centroids import main as centroids_main
    from lcs_sumo.policy.models.synthetic import write_synthetic_dataset
    from lcs_sumo.tools.train import main as train_main

    tmp = tmp_path_factory.mktemp("study_model")
    data = write_synthetic_dataset(tmp / "d", n_routes=4, samples_per_route=30)
    ck, tb = tmp / "m" / "model.pt", tmp / "m" / "centroids.pt"
    assert train_main(["--data", str(data), "--out", str(ck), "--epochs", "2", "--quiet",
                       "--hidden", "16", "--val-frac", "0.25", "--threads", "1"]) == 0
    assert centroids_main(["--ckpt", str(ck), "--data", str(data), "--out", str(tb)]) == 0
    return data, ck, tb


def test_decision_centroids_are_their_own_table(small_model, tmp_path):
    from lcs_sumo.policy.models.centroid_table import CentroidTable, decision_mask

    _, _, tb = small_model
    table = CentroidTable.load(tb)
    assert table.delta_decision is not None
    # the synthetic data has no distances (60 m): junction commands are never in a window
    assert table.meta["decision_counts"][int(Command.LEFT)] == 0
    assert table.meta["decision_counts"][int(Command.CHANGELANELEFT)] > 0
    assert not torch.allclose(table.shifts("all"), table.shifts("decision"))
    cmd = torch.tensor([int(Command.LEFT), int(Command.CHANGELANELEFT)])
    assert torch.equal(table.delta_for(cmd, "decision")[1], table.delta_decision[5])
    assert decision_mask(np.array([1, 1, 4, 5]), np.array([10.0, 30.0, 60.0, 60.0])).tolist() \
        == [True, False, True, True]
    old = CentroidTable(delta=table.delta, mu=table.mu, mu_g=table.mu_g, counts=table.counts,
                        ckpt_sha256=table.ckpt_sha256)
    old.save(tmp_path / "old.pt")
    with pytest.raises(CheckpointError, match="decision-window centroids"):
        CentroidTable.load(tmp_path / "old.pt").delta_for(cmd, "decision")
    with pytest.raises(SteeringError, match="expected centroids to be all or decision"):
        SteeringRegistry().create("lcs", centroids="window")


def test_offline_measures_on_a_trained_model(small_model, tmp_path):
    from lcs_sumo.policy.models.centroid_table import CentroidTable
    from lcs_sumo.policy.models.checkpoint import load_checkpoint
    from lcs_sumo.policy.training.data import load_expert_data
    from lcs_sumo.study import offline

    data_dir, ck_path, tb = small_model
    data = load_expert_data(data_dir)
    data.distance = np.where(np.isin(data.command, [1, 2, 3]), 10.0, 60.0).astype(np.float32)
    ck = load_checkpoint(ck_path)
    table = CentroidTable.load(tb, expected_ckpt_hash=ck.sha256)
    idx = offline.held_out(data, ck, 0)
    assert len(idx) == 30  # one validation route of 30 samples
    passes = offline.paired_passes(ck.model, data, idx)
    gap = offline.command_gap(passes, data, idx)
    assert gap["events"] == int((data.command[idx] != int(Command.LANEFOLLOW)).sum())
    for v in gap["by_command"].values():
        assert v["expert_separation_m"] > 0 and 0 <= v["ignored_share"] <= 1
        assert v["ratio"] == pytest.approx(v["sensitivity_m"] / v["expert_separation_m"])
        assert 0 <= v["needs_command"] <= v["events"]
    assert gap["needs_command"] == sum(v["needs_command"] for v in gap["by_command"].values())
    scale = offline.steering_scale(passes, table, data, idx, (0.0, 0.1, 0.2), (1.0, 3.0))
    assert scale["lcs_shift_over_z_all"]["0"] == 0.0
    assert scale["lcs_shift_over_z_all"]["0.2"] == pytest.approx(
        2 * scale["lcs_shift_over_z_all"]["0.1"])
    assert scale["cfg_latent_shift_over_z"]["1"] == 0.0
    ol = offline.openloop_rows(ck.model, table, data, idx, SteeringRegistry())
    assert set(ol) == {"none", "cfg_action:w=3", "cfg_latent:w=3", "lcs:gamma=0.1",
                       "lcs:centroids=decision,gamma=0.1"}
    assert ol["none"]["per_sample_l2_avg"].shape == (30,)
    assert ol["none"]["l2_avg"] == pytest.approx(ol["none"]["per_sample_l2_avg"].mean(), rel=1e-5)
    summary = offline.summarize_openloop([ol], SteeringRegistry())
    assert summary["lcs_vs_none_l2_avg"]["n_samples"] == 30
    fig = offline.latent_figure(passes["zc"], data.command[idx], tmp_path / "lat.png")
    assert (tmp_path / "lat.png").stat().st_size > 10_000 and fig["samples"] == 30
    lat = offline.latency(ck, table, SteeringRegistry(), n=20)
    assert set(lat["ratios"]) == {"lcs/none", "cfg_action/none", "cfg_latent/none",
                                  "lcs/cfg_action"}


def _study(out: Path, *extra: str) -> subprocess.CompletedProcess:
    cmd = [sys.executable, "-m", "lcs_sumo.study", "--routes", "smoke", "--seeds", "0",
           "--limit", "1", "--w-values", "1,3", "--gamma-values", "0,0.1", "--workers", "2",
           "--no-progress", "--out", str(out), *extra]
    return subprocess.run(cmd, cwd=REPO, capture_output=True, text=True, timeout=900)


def test_study_end_to_end_on_one_smoke_route_and_resume_rebuilds_it(tmp_path):
    out = tmp_path / "study"
    first = _study(out)
    assert first.returncode == 0, first.stderr[-2000:]
    ledger = pd.read_csv(out / "results.csv")
    # 11 settings of the shipped seed 0 + the expert, on one route, all through real SUMO
    assert len(ledger) == 12 and ledger["status"].notna().all()
    assert not ledger["status"].astype(str).str.startswith("Crashed").any()
    # every row says which checkpoint and which kind of machine made it
    from lcs_sumo.evaluate.machine import this_machine_label
    from lcs_sumo.core.hashing import sha256_file

    assert ledger["machine"].eq(this_machine_label()).all()
    learned = ledger["policy"].ne("expert")
    shipped = sha256_file(REPO / "models" / "default" / "seed0" / "model.pt")
    assert ledger.loc[learned, "ckpt_sha256"].eq(shipped).all() and learned.sum() == 11
    assert ledger.loc[~learned, "ckpt_sha256"].isna().all()  # the expert reads no checkpoint
    claims = json.loads((out / "claims.json").read_text())
    assert all(set(c) == {"claim", "paper", "ours", "ci95", "verdict", "reason", "policy",
                          "suite"} for c in claims)
    assert {(c["policy"], c["suite"]) for c in claims} == {("default", "smoke")}
    by_claim = {c["claim"]: c for c in claims}
    lat = by_claim["LCS costs about half of two-pass CFG"]
    assert lat["verdict"] in ("reproduced", "not reproduced") and lat["ours"] != "n/a"
    assert (out / "figures" / "sweeps.png").is_file()
    tables = (out / "tables.md").read_text()
    assert "Table I" in tables and "Table III" in tables and "Expert (privileged)" in tables
    before = {p.name: p.read_bytes() for p in (out / "results.csv", out / "claims.json",
                                               out / "tables.md", out / "CLAIMS.md")}
    # the ledger alone (records removed, as on a clean clone) rebuilds every file
    import shutil

    shutil.rmtree(out / "runs")
    again = _study(out, "--resume")
    assert again.returncode == 0, again.stderr[-2000:]
    assert "to run" not in again.stderr
    for name, content in before.items():
        assert (out / name).read_bytes() == content, name
    # a partial study: --no-run runs nothing and says the verdicts are preliminary
    kept = pd.read_csv(out / "results.csv")
    dropped = int(kept["variant"].eq("lcs").sum())  # gamma 0, 0.1, 0.3, decision centroids
    assert dropped == 4
    kept[~kept["variant"].eq("lcs")].to_csv(out / "results.csv", index=False)
    partial = _study(out, "--resume", "--no-run")
    assert partial.returncode == 0, partial.stderr[-2000:]
    assert "left out (--no-run)" in partial.stderr
    assert not (out / "runs" / "records").exists() or not any((out / "runs" / "records").iterdir())
    text = (out / "CLAIMS.md").read_text()
    assert f"Partial study: {dropped} tasks have not run; 0 routes have every setting" in text
    meta = json.loads((out / "study.json").read_text())
    assert meta["complete"] is False and meta["tasks_done"] == 12 - dropped
    refused = _study(out)
    assert refused.returncode == 2 and "pass --resume" in refused.stderr
    assert "Traceback" not in refused.stderr


def test_the_study_drives_another_shipped_policy_and_refuses_an_unknown_one(tmp_path):
    from lcs_sumo.core.hashing import sha256_file
    from lcs_sumo.study.design import StudyDesign

    # the default policy's design reads as it did before --policy (committed studies resume)
    assert "policy" not in StudyDesign().describe()
    assert StudyDesign(policy="imbalanced").describe()["policy"] == "imbalanced"
    out = tmp_path / "study"
    run = _study(out, "--policy", "imbalanced", "--w-values", "3", "--gamma-values", "0.1")
    assert run.returncode == 0, run.stderr[-2000:]
    ledger = pd.read_csv(out / "results.csv")
    learned = ledger["policy"].ne("expert")
    assert set(ledger.loc[learned, "policy"]) == {"imbalanced"} and (~learned).sum() == 1
    shipped = sha256_file(REPO / "models" / "imbalanced" / "seed0" / "model.pt")
    assert ledger.loc[learned, "ckpt_sha256"].eq(shipped).all()
    claims = json.loads((out / "claims.json").read_text())
    assert {(c["policy"], c["suite"]) for c in claims} == {("imbalanced", "smoke")}
    assert "policy `imbalanced`" in (out / "CLAIMS.md").read_text()
    assert "--policy imbalanced" in (out / "CLAIMS.md").read_text()
    tables = (out / "tables.md").read_text()
    assert "Table I" in tables
    # rows made since events are tagged carry adherence on conflict and control events
    assert "| conflict adherence [%] | control adherence [%] |" in tables
    none = next(r for r in json.loads((out / "study.json").read_text())["tables"]["table1"]
                if r["row"] == "none")
    row = ledger[learned & ledger["variant"].eq("none")].iloc[0]
    assert none["control_adherence"] == pytest.approx(
        100.0 * row["control_ok"] / row["control_n"])
    # the same folder with the default policy is another design: refused, not mixed
    other = _study(out, "--resume", "--w-values", "3", "--gamma-values", "0.1")
    assert other.returncode != 0 and "another design" in other.stderr
    bad = _study(tmp_path / "bad", "--policy", "expert")
    assert bad.returncode != 0 and "Traceback" not in bad.stderr
    assert "expected --policy among the shipped learned policies" in bad.stderr
    assert not (tmp_path / "bad").exists()


@pytest.mark.parametrize("folder, design", [
    ("study", ()),
    ("gap/study", ("--policy", "imbalanced", "--routes", "town_conflict"))])
def test_the_committed_study_rebuilds_from_its_ledger(tmp_path, folder, design):
    """reports/study/ (the paper's study) and reports/gap/study/ (the same study on the
    imbalanced policy and town_conflict) as committed: each ledger and its offline results
    rebuild the same tables and claims without a simulator (apart from the timestamp in
    study.json)."""
    import shutil

    src = REPO / "reports" / folder
    if not (src / "results.csv").is_file():
        pytest.skip("no committed study")
    out = tmp_path / "study"
    out.mkdir()
    for name in ("results.csv", "study.json", "offline.json", "latency.json"):
        if (src / name).is_file():
            shutil.copy(src / name, out / name)
    cmd = [sys.executable, "-m", "lcs_sumo.study", "--resume", "--no-run", "--no-progress",
           "--out", str(out), *design]
    res = subprocess.run(cmd, cwd=REPO, capture_output=True, text=True, timeout=900)
    assert res.returncode == 0, res.stderr[-2000:]
    for name in ("claims.json", "CLAIMS.md", "tables.md", "results.csv"):
        assert (out / name).read_text() == (src / name).read_text(), name
    old, new = (json.loads((d / "study.json").read_text()) for d in (src, out))
    old.pop("written"), new.pop("written")
    assert new == old


def test_a_seed_with_a_new_checkpoint_is_moved_aside_and_the_rest_kept(tmp_path):
    """--rerun-changed-seeds: the changed seed's ledger rows and run files (not the expert's,
    not other seeds') move to the stale folder; without the flag the study is refused."""
    from lcs_sumo.core.errors import LcsError
    from lcs_sumo.study.pipeline import check_study_dir
    from lcs_sumo.study.closed_loop import retire_seed

    out = tmp_path / "study"
    rows = [("r1__none__s0", "default", 0), ("r1__none__s1", "default", 1),
            ("r1__expert__none__s0", "expert", 0), ("r2__lcs__gamma0.1__s0", "default", 0)]
    pd.DataFrame(rows, columns=["task_id", "policy", "seed"]).to_csv(
        (out.mkdir() or out) / "results.csv", index=False)
    for sub in ("records", "traces"):
        (out / "runs" / sub).mkdir(parents=True)
    # r3 has a record only (not yet in the ledger)
    from lcs_sumo.evaluate.store import RECORD_VERSION

    for tid, policy, seed in rows + [("r3__none__s0", "default", 0)]:
        (out / "runs" / "records" / f"{tid}.json").write_text(json.dumps(
            {"version": RECORD_VERSION, "task_id": tid, "task": {"policy": policy, "seed": seed},
             "status": "Completed", "row": {}, "result": {}}))
        (out / "runs" / "traces" / f"{tid}.npz").write_bytes(b"x")
    identity = {"design": {"d": 1}, "checkpoints": {"0": "new0", "1": "same1"}}
    (out / "study.json").write_text(json.dumps({"design": {"d": 1},
                                                "checkpoints": {"0": "old0", "1": "same1"}}))
    with pytest.raises(LcsError, match="--rerun-changed-seeds"):
        check_study_dir(out, True, identity)
    assert check_study_dir(out, True, identity, rerun_changed=True) == {0: "old0"}
    with pytest.raises(LcsError, match="another design"):
        check_study_dir(out, True, {**identity, "design": {"d": 2}}, rerun_changed=True)
    (out / "runs" / "run.json").write_text(json.dumps(
        {"weights": {"models/default/seed0/model.pt": "old0", "models/default/seed1/model.pt": "s1"}}))
    stale = out / "runs" / "stale" / "seed0_old0"
    assert retire_seed(out, 0, stale, ("models/default/seed0/model.pt",)) == (2, 6)
    # the run folder no longer claims results of the old checkpoint (a resume would refuse)
    assert json.loads((out / "runs" / "run.json").read_text())["weights"] == {
        "models/default/seed1/model.pt": "s1"}
    left = pd.read_csv(out / "results.csv")
    assert list(left["task_id"]) == ["r1__none__s1", "r1__expert__none__s0"]
    assert sorted(pd.read_csv(stale / "results.csv")["task_id"]) == [
        "r1__none__s0", "r2__lcs__gamma0.1__s0"]
    assert sorted(p.stem for p in (out / "runs" / "records").glob("*.json")) == [
        "r1__expert__none__s0", "r1__none__s1"]
    assert sorted(p.name for p in (stale / "traces").iterdir()) == [
        "r1__none__s0.npz", "r2__lcs__gamma0.1__s0.npz", "r3__none__s0.npz"]


def test_rejudge_moves_rows_with_a_verdict_aside_and_keeps_the_clean_ones(tmp_path):
    """--rejudge: a row with an infraction count, an outside-lane share or a failed status
    (and its run files) moves to the stale folder; a clean row, also one with empty counts
    of a column it predates, stays; a run record with a verdict moves too."""
    from lcs_sumo.evaluate.store import RECORD_VERSION
    from lcs_sumo.study.closed_loop import judged_rows, retire_judged

    out = tmp_path / "study"
    rows = pd.DataFrame({
        "task_id": ["clean", "wrong_way", "outside", "blocked", "old_clean"],
        "status": ["Completed", "Completed", "Completed", "Failed: agent_blocked", "Completed"],
        "n_wrong_way": [0, 1, 0, 0, 0], "n_agent_blocked": [0, 0, 0, 1, 0],
        "n_red_light": [0, 0, 0, 0, np.nan], "outside_lanes_pct": [0.0, 0.0, 0.4, 0.0, 0.0]})
    assert list(judged_rows(rows)) == [False, True, True, True, False]
    rows.to_csv((out.mkdir() or out) / "results.csv", index=False)
    (out / "runs" / "records").mkdir(parents=True)
    for tid, row in (("wrong_way", {"n_wrong_way": 1, "status": "Completed"}),
                     ("rec_clean", {"n_wrong_way": 0, "status": "Completed"}),
                     ("rec_red", {"n_red_light": 2, "status": "Completed"})):
        (out / "runs" / "records" / f"{tid}.json").write_text(json.dumps(
            {"version": RECORD_VERSION, "task_id": tid, "task": {}, "status": row["status"],
             "row": row, "result": {}}))
    stale = out / "runs" / "stale" / "rejudged"
    assert retire_judged(out, stale) == (3, 2)
    assert list(pd.read_csv(out / "results.csv")["task_id"]) == ["clean", "old_clean"]
    assert sorted(pd.read_csv(stale / "results.csv")["task_id"]) == [
        "blocked", "outside", "wrong_way"]
    assert sorted(p.stem for p in (out / "runs" / "records").glob("*.json")) == ["rec_clean"]
    assert sorted(p.stem for p in (stale / "records").glob("*.json")) == ["rec_red", "wrong_way"]


def test_a_source_row_is_compared_on_the_cells_the_known_row_has():
    """A ledger row written before a column existed (empty there) agrees with a newer record
    of the same episode; a changed value in a column both have is a disagreement."""
    from lcs_sumo.study.reuse import disagreeing

    known = pd.DataFrame({"task_id": ["a", "b"], "ds": [90.0, 80.0],
                          "conflict_n": [np.nan, 2.0], "wall_time_s": [1.0, 1.0]})
    same = [{"task_id": "a", "ds": 90.0, "conflict_n": 3, "wall_time_s": 9.0},
            {"task_id": "b", "ds": 80.0, "conflict_n": 2, "wall_time_s": 9.0}]
    assert disagreeing(same, known, ("wall_time_s",)) == []
    changed = [{**same[0], "ds": 89.0}, {**same[1], "conflict_n": 1}]
    assert disagreeing(changed, known, ("wall_time_s",)) == ["a", "b"]


def test_a_runs_records_are_taken_into_the_study_when_made_on_the_same_files(tmp_path):
    """--reuse-runs: the records of an ordinary run (failure media on, as in the main job) of
    study tasks on the shipped checkpoint are taken instead of rerunning them; a run that
    recorded another checkpoint hash is not; a record of a task the study has is compared."""
    import shutil

    run_dir = tmp_path / "run"
    cmd = [sys.executable, "-m", "lcs_sumo.run", "--routes", "smoke", "--limit", "1",
           "--seeds", "0", "--steering", "none", "--policy", "default,expert", "--workers", "2",
           "--no-progress", "--no-report", "--out", str(run_dir)]
    ran = subprocess.run(cmd, cwd=REPO, capture_output=True, text=True, timeout=900)
    assert ran.returncode == 0, ran.stderr[-2000:]
    meta = json.loads((run_dir / "run.json").read_text())
    assert meta["episode"].get("capture_frames") is True  # media on: still the study's tasks
    ids = sorted(p.stem for p in (run_dir / "records").glob("*.json"))
    assert len(ids) == 2
    policy_tid = next(t for t in ids if "__expert__" not in t)
    # the same run folder claiming another checkpoint: only the expert's record is taken
    other = tmp_path / "other"
    shutil.copytree(run_dir, other)
    ckpt = next(c["ckpt"] for c in meta["checkpoints"] if c["name"] == "default")
    meta_other = {**meta, "weights": {**meta["weights"], ckpt: "0" * 64}}
    (other / "run.json").write_text(json.dumps(meta_other))
    out = tmp_path / "study"
    first = _study(out, "--no-run", "--reuse-runs", str(other))
    assert first.returncode == 0, first.stderr[-2000:]
    assert "1 records taken" in first.stderr and "1 other checkpoints" in first.stderr
    assert list(pd.read_csv(out / "results.csv")["task_id"]) == [
        t for t in ids if t != policy_tid]
    # the true run: its policy record is taken, the expert's is compared with the study's
    taken = _study(out, "--resume", "--no-run", "--reuse-runs", str(run_dir))
    assert taken.returncode == 0, taken.stderr[-2000:]
    assert "1 records taken" in taken.stderr and "1 already in the study" in taken.stderr
    assert "1 records of tasks the study already has give the same results" in taken.stderr
    ledger = pd.read_csv(out / "results.csv").set_index("task_id")
    assert sorted(ledger.index) == ids
    for tid in ids:
        row = json.loads((run_dir / "records" / f"{tid}.json").read_text())["row"]
        assert ledger.at[tid, "ds"] == pytest.approx(row["ds"])
        assert ledger.at[tid, "steps"] == row["steps"]
        assert (out / "runs" / "traces" / f"{tid}.npz").read_bytes() == (
            run_dir / "traces" / f"{tid}.npz").read_bytes()
    # taken again: compared with what the study has; a changed result is reported
    again = _study(out, "--resume", "--no-run", "--reuse-runs", str(run_dir))
    assert "2 records of tasks the study already has give the same results" in again.stderr
    rec_path = other / "records" / f"{policy_tid}.json"
    rec = json.loads(rec_path.read_text())
    rec["row"]["ds"] = float(rec["row"]["ds"]) - 1.0
    rec_path.write_text(json.dumps(rec))
    (other / "run.json").write_text(json.dumps(meta))
    warned = _study(out, "--resume", "--no-run", "--reuse-runs", str(other))
    assert warned.returncode == 0, warned.stderr[-2000:]
    assert "warning: 1 of 2 records" in warned.stderr and policy_tid in warned.stderr
    assert pd.read_csv(out / "results.csv").set_index("task_id").at[policy_tid, "ds"] == \
        ledger.at[policy_tid, "ds"]  # the study keeps its own
    missing = _study(out, "--resume", "--no-run", "--reuse-runs", str(tmp_path / "nope"))
    assert missing.returncode != 0 and "--reuse-runs" in missing.stderr
    assert "Traceback" not in missing.stderr
