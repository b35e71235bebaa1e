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


@pytest.mark.slow
def test_shipped_model_matches_goldens_and_is_deterministic(tmp_path):
    golden = regression.load_golden()
    first = regression.run_suite(golden["routes"], tmp_path / "a", workers=2)
    second = regression.run_suite(golden["routes"], tmp_path / "b", workers=2)
    assert first == second, regression.compare(first, second)
    diffs = regression.compare(golden["figures"], first)
    assert diffs == [], "\n".join(diffs)
