"""The benchmark's main-job estimate: the stratified sample and its scaling arithmetic."""

from __future__ import annotations

from types import SimpleNamespace

import pytest

from lcs_sumo.bench.closed_loop import scale_sample_wall, stratified_routes


def test_stratified_sample_covers_every_scenario_and_town_of_the_suite():
    sample, routes = stratified_routes("town_all")
    assert len(routes) == 230
    assert {r.scenario for r in sample} == {r.scenario for r in routes}
    assert {r.town for r in sample} == {r.town for r in routes}
    n_scen, n_town = len({r.scenario for r in routes}), len({r.town for r in routes})
    assert max(n_scen, n_town) <= len(sample) <= n_scen + n_town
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


def test_estimate_refuses_a_sample_without_a_scenario_of_the_suite():
    routes = [SimpleNamespace(scenario="a"), SimpleNamespace(scenario="c")]
    with pytest.raises(ValueError, match="'c'"):
        scale_sample_wall([_row("none", "a", 1.0)], routes, [("none", 1)], 5.0)
