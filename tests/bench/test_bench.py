"""The benchmark's main-job estimate: the stratified sample and its scaling arithmetic."""

from __future__ import annotations

import math
from types import SimpleNamespace

import pytest

from lcs_sumo.bench.closed_loop import scale_sample_wall, stratified_routes


def test_stratified_sample_covers_every_scenario_and_town_of_the_suite():
    sample, routes = stratified_routes("town_all")
    assert len(routes) == 230
    assert {r.scenario for r in sample} == {r.scenario for r in routes}
    assert {r.town for r in sample} == {r.town for r in routes}
    assert {r.density for r in sample} == {r.density for r in routes}
    n_scen, n_town = len({r.scenario for r in routes}), len({r.town for r in routes})
    assert max(2 * n_scen, n_town) <= len(sample) <= 2 * n_scen + n_town
    for scenario in {r.scenario for r in routes}:  # two distinct routes of every scenario
        assert sum(r.scenario == scenario for r in sample) >= 2
    assert len({r.route_id for r in sample}) == len(sample)
    assert [r.route_id for r in stratified_routes("town_all")[0]] == [r.route_id for r in sample]
    assert [r.route_id for r in stratified_routes("town_all", seed=1)[0]] != [
        r.route_id for r in sample]


def _row(variant, scenario, wall, policy="default"):
    return {"variant": variant, "scenario": scenario, "wall_time_s": wall, "policy": policy}


def test_estimate_predicts_each_route_by_its_scenario_and_scales_the_sample_wall():
    # suite: 3 routes of scenario a, 1 of b; sample: one route each, two variants + expert
    routes = [SimpleNamespace(scenario=s) for s in ("a", "a", "a", "b")]
    rows = [_row("none", "a", 2.0), _row("lcs", "a", 2.0), _row("none", "b", 6.0),
            _row("lcs", "b", 6.0), _row("none", "a", 1.0, "expert"),
            _row("none", "b", 3.0, "expert")]
    rows_for = [("none", 3), ("lcs", 3), ("expert", 1)]
    # predicted: per a-route 2*3 + 2*3 + 1 = 13, per b-route 6*3 + 6*3 + 3 = 39 -> 3*13 + 39
    predicted, sampled = 3 * 13 + 39, 2 + 2 + 6 + 6 + 1 + 3
    assert scale_sample_wall(rows, routes, rows_for, 10.0) == pytest.approx(
        10.0 * predicted / sampled)
    # the variants' and the expert's times are kept apart: a slower expert costs more
    slow = rows[:4] + [_row("none", "a", 5.0, "expert"), _row("none", "b", 3.0, "expert")]
    # expert a-routes 5 s instead of 1 s: predicted + 3 * 4, sampled + 4
    assert scale_sample_wall(slow, routes, rows_for, 10.0) == pytest.approx(
        10.0 * (predicted + 12) / (sampled + 4))


def test_estimate_falls_back_to_what_the_sample_has_and_says_so():
    # the sample lost every lcs episode of scenario b and every expert episode
    routes = [SimpleNamespace(scenario=s) for s in ("a", "b", "c")]
    rows = [_row("none", "a", 2.0), _row("lcs", "a", 4.0), _row("none", "b", 6.0)]
    rows_for = [("none", 2), ("lcs", 2), ("expert", 1)]
    notes: list[str] = []
    got = scale_sample_wall(rows, routes, rows_for, 10.0, notes=notes)
    # none/c: none's mean 4; lcs/b, lcs/c: lcs's 4; expert a/b/c: every episode's mean 4
    predicted = 2 * (2 + 6 + 4) + 2 * (4 + 4 + 4) + 1 * (3 * 4.0)
    assert got == pytest.approx(10.0 * predicted / 12.0)
    assert len(notes) == 1 and "no sample episode for 6 (row, scenario) pairs" in notes[0]
    assert "row's sample mean (3)" in notes[0] and "every sample episode's mean (3)" in notes[0]
    # a complete sample needs no fallback and says nothing
    full = [_row(v, sc, 1.0, p) for sc in "abc" for v, p in
            (("none", "default"), ("lcs", "default"), ("none", "expert"))]
    quiet: list[str] = []
    assert scale_sample_wall(full, routes, rows_for, 10.0, notes=quiet) == pytest.approx(
        10.0 * 15 / 9) and quiet == []
    nothing: list[str] = []
    assert math.isnan(scale_sample_wall([], routes, rows_for, 10.0, notes=nothing))
    assert nothing == ["main-job estimate: no sample episode finished, no estimate"]


def test_committed_steps_cost_the_samples_time_per_step_at_their_density():
    # two routes of scenario a, light and dense traffic
    routes = [SimpleNamespace(scenario="a", density="light", route_id="r1"),
              SimpleNamespace(scenario="a", density="dense", route_id="r2")]
    rows = [{**_row("none", "a", 2.0), "density": "light", "steps": 1000},
            {**_row("none", "a", 3.0), "density": "dense", "steps": 1000}]
    # r1's two seeds take 500 + 700 steps at 2 ms; r2 is unknown: 2 seeds x the a mean 2.5 s
    steps = {("none", "r1"): 1200}
    expected = 1200 * 0.002 + 2 * 2.5
    assert scale_sample_wall(rows, routes, [("none", 2)], 10.0, steps) == pytest.approx(
        10.0 * expected / 5.0)
    # without committed steps both routes are their scenario's mean
    assert scale_sample_wall(rows, routes, [("none", 2)], 10.0) == pytest.approx(
        10.0 * 4 * 2.5 / 5.0)


def test_committed_steps_come_from_the_study_ledger_on_the_same_checkpoint(tmp_path):
    import json

    from lcs_sumo.bench.closed_loop import committed_steps
    from lcs_sumo.core.hashing import sha256_file

    ckpt = tmp_path / "model.pt"
    ckpt.write_bytes(b"weights")
    route = SimpleNamespace(route_id="r1")
    policy = SimpleNamespace(name="default", ckpt=str(ckpt), seed=0)
    expert = SimpleNamespace(name="expert", ckpt="", seed=0)
    tasks = [SimpleNamespace(task_id="r1__none__s0", variant="none", route=route, seed=0,
                             policy=policy),
             SimpleNamespace(task_id="r1__expert__none__s0", variant="none", route=route,
                             seed=0, policy=expert)]
    (tmp_path / "results.csv").write_text(
        "task_id,steps\nr1__none__s0,900\nr1__expert__none__s0,800\n")
    (tmp_path / "study.json").write_text(json.dumps({"checkpoints": {"0": sha256_file(ckpt)}}))
    assert committed_steps(tasks, tmp_path) == {("none", "r1"): 900, ("expert", "r1"): 800}
    # another checkpoint: its episodes' length is unknown, the expert's is not
    (tmp_path / "study.json").write_text(json.dumps({"checkpoints": {"0": "0" * 64}}))
    assert committed_steps(tasks, tmp_path) == {("expert", "r1"): 800}
    assert committed_steps(tasks, tmp_path / "none") == {}


def _record(policy, variant, steps, wall, **ms):
    phases = dict.fromkeys(("bev", "driver", "control", "sumo_step", "world", "monitors",
                            "records", "callbacks"), 0.0)
    phases.update(ms)
    return {"row": {"policy": policy, "variant": variant},
            "result": {"steps": steps, "wall_time_s": wall,
                       "meta": {"phase_ms_per_step": phases}}}


def test_phase_breakdown_weighs_episodes_by_steps_and_floors_the_job_on_sumo_and_driver():
    from lcs_sumo.bench.breakdown import breakdown_markdown, phase_breakdown
    from lcs_sumo.core.errors import LcsError

    recs = [_record("default", "none", 1000, 2.0, sumo_step=0.4, driver=0.6, bev=0.3, world=0.2),
            _record("default", "none", 3000, 6.0, sumo_step=0.8, driver=0.6, bev=0.1, world=0.2),
            _record("expert", "none", 2000, 3.0, sumo_step=0.5, driver=0.5, world=0.5),
            {"row": {"policy": "default", "variant": "lcs"},
             "result": {"steps": 0, "wall_time_s": 0.1, "meta": {}}}]  # crashed: no phases
    b = phase_breakdown(recs, workers=2)
    assert sorted(b["by_row"]) == ["expert", "none"] and b["skipped_records"] == 1
    none = b["by_row"]["none"]
    assert none["steps"] == 4000 and none["ms_per_step"]["sumo_step"] == pytest.approx(0.7)
    assert none["ms_per_step"]["bev"] == pytest.approx(0.15)
    assert none["harness_ms"] == pytest.approx(0.15 + 0.2)  # all but SUMO and the driver
    assert b["steps"] == 6000 and b["ms_per_step"]["world"] == pytest.approx(0.3)
    busy = (1000 * 1.0 + 3000 * 1.4 + 2000 * 1.0) / 1e3
    assert b["floor_s"] == pytest.approx(busy / 2)
    assert b["episodes_over_workers_s"] == pytest.approx(11.0 / 2)
    md = breakdown_markdown(b, "t")
    assert "| expert |" in md and "| all |" in md and "1 records without phase times" in md
    assert "floor_s" not in phase_breakdown(recs[:1])
    with pytest.raises(LcsError, match="per-phase"):
        phase_breakdown(recs[3:])


def test_breakdown_gives_the_closed_loop_decision_latency_and_ratios_without_the_expert():
    from lcs_sumo.bench.breakdown import breakdown_markdown, phase_breakdown

    def rec(policy, variant, latency):
        r = _record(policy, variant, 100, 1.0, sumo_step=0.2, driver=0.3)
        r["result"]["latency_ms"] = latency
        return r

    recs = [rec("default", "none", [1.0, 1.2, 5.0]), rec("default", "none", [0.8, 1.1]),
            rec("default", "lcs", [1.0, 1.05, 1.1]), rec("default", "cfg_action", [2.0, 2.2]),
            rec("expert", "none", [50.0] * 9)]  # the expert plans, it decides nothing here
    lat = phase_breakdown(recs)["decision_latency"]
    # pooled over every decision of the row's episodes: none = median(0.8, 1, 1.1, 1.2, 5)
    assert lat["latency_ms"] == {"cfg_action": 2.1, "lcs": 1.05, "none": 1.1}
    assert lat["decisions"] == {"cfg_action": 2, "lcs": 3, "none": 5}
    assert lat["ratios"]["lcs/none"] == pytest.approx(1.05 / 1.1)
    assert lat["ratios"]["lcs/cfg_action"] == pytest.approx(0.5)
    assert "cfg_latent/none" not in lat["ratios"]
    assert "lcs/cfg_action 0.500" in breakdown_markdown(phase_breakdown(recs), "t")
    assert "decision_latency" not in phase_breakdown([rec("expert", "none", [1.0])])


def test_scaling_separates_the_episodes_own_slowdown_from_start_up_and_tail():
    from lcs_sumo.bench.closed_loop import scaling_figures

    runs = [{"workers": 1, "steps": 1000, "wall_s": 20.0, "phases": {"episode_wall_s": 18.0}},
            {"workers": 2, "steps": 1000, "wall_s": 12.0, "phases": {"episode_wall_s": 19.8}}]
    fig = scaling_figures(runs)
    assert fig["scaling_2_over_1"] == pytest.approx(20.0 / 12.0)
    assert fig["episode_time_2_over_1"] == pytest.approx(1.1)
    assert scaling_figures(runs[:1]) == {}
