"""Regression suite: the shipped model on the pinned suite matches the committed goldens, and
two runs give identical figures. Also the comparison itself: a figure outside its tolerance
or a changed status/count is reported."""

from __future__ import annotations

import copy

import pytest

from lcs_sumo import regression
from lcs_sumo.policy.registry import PolicyRegistry
from lcs_sumo.steering.registry import SteeringRegistry


def test_compare_flags_figures_outside_tolerance():
    golden = {"t1": {"status": "Completed", "rc": 100.0, "ds": 100.0, "n_red_light": 0}}
    same = copy.deepcopy(golden)
    same["t1"]["rc"] = 99.5  # inside the 1.0 tolerance
    assert regression.compare(golden, same) == []
    worse = copy.deepcopy(golden)
    worse["t1"].update(ds=70.0, n_red_light=1)
    diffs = regression.compare(golden, worse)
    assert any("ds 100.0 -> 70.0" in d for d in diffs)
    assert any("n_red_light 0 -> 1" in d for d in diffs)
    failed = copy.deepcopy(golden)
    failed["t1"]["status"] = "Failed: route_deviation"
    assert regression.compare(golden, failed) == ["t1: status Completed -> Failed: route_deviation"]
    assert regression.compare(golden, {}) == ["t1: task missing"]


def _task(variant: str, status: str = "Completed", ds: float = 100.0, red: int = 0) -> dict:
    """Three routes of one variant with these figures."""
    return {f"r{k}__{variant}__s0": {"status": status, "rc": 100.0, "ds": ds, "n_red_light": red,
                                     "ev_LEFT_n": 1, "ev_LEFT_ok": 1} for k in (1, 2, 3)}


def test_own_kind_is_compared_task_by_task_another_kind_at_the_suite_level(monkeypatch):
    """The learned rows depend on the CPU kind: on a recorded kind the run must match its own
    set; on another kind only the suite-level figures are bounded; --update touches only
    this kind's set; the expert's tasks are exact everywhere."""
    from lcs_sumo.evaluate.machine import machine_info

    learned = {**_task("none"), **_task("lcs")}
    expert = {"r1__expert__none__s0": {"status": "Completed", "rc": 100.0, "ds": 100.0,
                                       "steps": 900, "n_red_light": 0}}
    here, other = machine_info(), {"cpu": "Other CPU", "isa": "avx2"}
    golden = {"routes": ["r1"], "expert": expert, "sets": [{"machine": other, "figures": learned}]}
    # this kind has no set: suite level, which a small per-route change passes
    moved = {**_task("none", ds=97.0), **_task("lcs", ds=98.0)}
    how, diffs = regression.check(golden, {**moved, **expert}, here)
    assert "suite level" in how and diffs == []
    # ... and a real change breaks: a red light, a failed route, DS 40 points lower
    broken = {**_task("none", status="Failed: collision", ds=40.0, red=1), **_task("lcs")}
    _, diffs = regression.check(golden, {**broken, **expert}, here)
    assert any(d.startswith("suite none: ds_mean 40.00 outside") for d in diffs)
    assert any(d.startswith("suite none: completed 0.00 outside") for d in diffs)
    assert any(d.startswith("suite none: infractions 3.00 outside") for d in diffs)
    assert not any(d.startswith("suite lcs") for d in diffs)
    # the expert is compared exactly on any kind
    slower = {"r1__expert__none__s0": dict(expert["r1__expert__none__s0"], steps=901)}
    _, diffs = regression.check(golden, {**learned, **slower}, here)
    assert diffs == ["r1__expert__none__s0: steps 900 -> 901"]
    # with this kind's own set recorded the same small change is a difference
    golden = regression.with_set(golden, {**learned, **expert}, here)
    assert [s["machine"] for s in golden["sets"]] == [other, here]
    how, diffs = regression.check(golden, {**moved, **expert}, here)
    assert "task by task" in how and "r2__none__s0: ds 100.0 -> 97.0 (tolerance 1.0)" in diffs
    monkeypatch.setenv(regression.KIND_ENV, "unknown")  # treat this machine as unrecorded
    how, diffs = regression.check(golden, {**moved, **expert}, here)
    assert "suite level" in how and "unknown" in how and diffs == []
    monkeypatch.delenv(regression.KIND_ENV)
    golden = regression.with_set(golden, {**moved, **expert}, here)  # replaced, not appended
    assert [s["figures"] for s in golden["sets"]] == [learned, moved]
    fresh = {"routes": ["r1"], "sets": []}  # --update on a new file: no placeholder set kept
    assert regression.match_golden(fresh, learned) == ["no golden sets yet: 6 new task(s)"]


@pytest.mark.slow
def test_shipped_model_matches_goldens_and_is_deterministic(tmp_path):
    golden = regression.load_golden()
    first = regression.run_suite(golden["routes"], tmp_path / "a", SteeringRegistry(),
                                 PolicyRegistry(), workers=2)
    second = regression.run_suite(golden["routes"], tmp_path / "b", SteeringRegistry(),
                                  PolicyRegistry(), workers=2)
    assert first == second, regression.compare(first, second)
    diffs = regression.match_golden(golden, first)
    assert diffs == [], "\n".join(diffs)
    # the same figures on a CPU kind with no recorded set: compared at the suite level
    from lcs_sumo.evaluate.machine import machine_info

    with pytest.MonkeyPatch.context() as mp:
        mp.setenv(regression.KIND_ENV, "unknown")
        how, diffs = regression.check(golden, first, machine_info())
    assert "suite level" in how and diffs == [], "\n".join(diffs)


@pytest.fixture
def unknown_kind(monkeypatch):
    monkeypatch.setenv(regression.KIND_ENV, "unknown")


def test_on_an_unknown_kind_a_20_percent_higher_lateral_gain_fails(tmp_path, unknown_kind):
    import dataclasses

    from lcs_sumo.control import tracker

    golden = regression.load_golden()
    shipped = tracker.TrackerConfig()
    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(tracker, "TrackerConfig", lambda: dataclasses.replace(
            shipped, lat_kp=shipped.lat_kp * 1.2))
        expert = regression.run_suite(golden["routes"], tmp_path / "gain", SteeringRegistry(),
                                      PolicyRegistry(), expert_only=True)
    diffs = regression.compare(golden["expert"], expert)
    assert diffs and any("steps" in d for d in diffs), diffs


def test_on_an_unknown_kind_a_changed_red_light_rule_fails(unknown_kind):
    from lcs_sumo.regression_parts import compare_scenes, judge_scenes
    from lcs_sumo.world import monitors

    golden = regression.load_golden()
    with pytest.MonkeyPatch.context() as mp:  # plain red 'r' no longer forbids entering
        mp.setattr(monitors, "RED", frozenset("Ru"))
        diffs = compare_scenes(golden["judge_scenes"], judge_scenes())
    assert diffs == ["judge scene red_light_run: ['Completed', 'red_light'] -> ['Completed']"]


def test_on_an_unknown_kind_lcs_applied_twice_fails(unknown_kind):
    from lcs_sumo.regression_parts import compare_outputs, load_pinned, pinned_outputs
    from lcs_sumo.steering.lcs import LatentCentroidSteering

    pinned = load_pinned()
    assert compare_outputs(pinned, pinned_outputs(SteeringRegistry())) == []
    original = LatentCentroidSteering.predict

    def twice(self, model, bev, speed, navigation, table=None):
        delta = self._require_table(table).delta_for(navigation.command, self._params["centroids"])
        z = model.encode(bev, speed, navigation) + 2.0 * self._params["gamma"] * delta
        return model.decode(z)

    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(LatentCentroidSteering, "predict", twice)
        diffs = compare_outputs(pinned, pinned_outputs(SteeringRegistry()))
    assert LatentCentroidSteering.predict is original
    assert [d.split(" moved")[0] for d in diffs] == ["pinned outputs: lcs"], diffs
