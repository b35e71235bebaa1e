"""Regression suite: the shipped model on the pinned suite matches the committed goldens, and
two runs give identical figures. Also the comparison itself: a figure outside its tolerance
or a changed status/count is reported."""

from __future__ import annotations

import copy

import pytest

from lcs_sumo import regression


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


def test_goldens_pass_on_any_recorded_machine_kind_and_update_replaces_only_its_own():
    """Per-route figures of a learned policy depend on the CPU kind, so the goldens hold one
    set per kind: a run must match one of them, and --update touches only this kind's set."""
    from lcs_sumo.evaluate.machine import machine_info

    a = {"t1": {"status": "Completed", "rc": 100.0, "ds": 100.0, "n_red_light": 0}}
    b = {"t1": {"status": "Failed: collision", "rc": 80.0, "ds": 48.0, "n_red_light": 0}}
    here, other = machine_info(), {"cpu": "Other CPU", "isa": "avx2"}
    golden = {"routes": ["r"], "sets": [{"machine": other, "figures": a}]}
    assert regression.match_golden(golden, a) == []
    diffs = regression.match_golden(golden, b)
    assert diffs[0].startswith("matches none of the 1 golden set(s) (Other CPU (avx2))")
    assert "t1: status Completed -> Failed: collision" in diffs
    golden = regression.with_set(golden, b, here)
    assert [s["machine"] for s in golden["sets"]] == [other, here]
    assert regression.match_golden(golden, a) == [] and regression.match_golden(golden, b) == []
    worse = copy.deepcopy(b)
    worse["t1"]["n_red_light"] = 1  # a change of code: matches neither kind
    assert "t1: n_red_light 0 -> 1" in regression.match_golden(golden, worse)
    golden = regression.with_set(golden, a, here)  # this kind again: replaced, not appended
    assert golden["sets"] == [{"machine": other, "figures": a}, {"machine": here, "figures": a}]
    fresh = {"routes": ["r"], "sets": []}  # --update on a new file: no placeholder set kept
    assert regression.match_golden(fresh, a) == ["no golden sets yet: 1 new task(s)"]
    assert regression.with_set(fresh, a, here)["sets"] == [{"machine": here, "figures": a}]


@pytest.mark.slow
def test_shipped_model_matches_goldens_and_is_deterministic(tmp_path):
    golden = regression.load_golden()
    first = regression.run_suite(golden["routes"], tmp_path / "a", workers=2)
    second = regression.run_suite(golden["routes"], tmp_path / "b", workers=2)
    assert first == second, regression.compare(first, second)
    diffs = regression.match_golden(golden, first)
    assert diffs == [], "\n".join(diffs)
