"""Metrics against hand-computed cases (definitions in docs/METRICS.md)."""

from __future__ import annotations

import json
import math

import numpy as np
import pandas as pd
import pytest

from lcs_sumo.metrics import aggregate, comfort, efficiency, route, stats
from lcs_sumo.metrics.adherence import adherence_counts, confusion_matrix
from lcs_sumo.core.records import CommandOutcome, EpisodeResult, Infraction
from lcs_sumo.report.tables import gap_table, to_markdown


def make_result(rc=100.0, infractions=(), driven=100.0, outside=0.0, status="Completed",
                trace=None, events=(), route_id="r0", scenario="turn_left", latency=(1.0, 2.0, 3.0)):
    return EpisodeResult(
        route_id=route_id, town="t0", scenario=scenario, status=status, rc=rc,
        route_length_m=100.0, distance_driven_m=driven, distance_outside_lanes_m=outside,
        infractions=[Infraction(k, 1.0, 0.0, 0.0) for k in infractions], events=list(events),
        latency_ms=list(latency), meta={"held_out": route_id.endswith("h")}, trace=trace or {},
    )


def test_penalty_product_two_vehicle_collisions_and_red_light():
    r = make_result(rc=80.0, infractions=["collision_vehicle", "collision_vehicle", "red_light"])
    assert route.penalty(r) == pytest.approx(0.6 * 0.6 * 0.7)
    assert route.driving_score(r) == pytest.approx(80.0 * 0.6 * 0.6 * 0.7)
    assert not route.is_success(r)


def test_terminal_infractions_do_not_penalise_but_fail_success():
    r = make_result(rc=100.0, infractions=["agent_blocked"])
    assert route.penalty(r) == 1.0
    assert not route.is_success(r)


def test_outside_lanes_scales_penalty():
    r = make_result(rc=60.0, infractions=["stop_sign"], driven=200.0, outside=30.0)  # 15 %
    assert route.outside_lanes_pct(30.0, 200.0) == pytest.approx(15.0)
    assert route.driving_score(r) == pytest.approx(60.0 * 0.8 * (1 - 0.15))
    assert route.outside_lanes_pct(5.0, 0.0) == 0.0


def test_success_rule():
    assert route.is_success(make_result())
    assert not route.is_success(make_result(rc=99.5))
    assert not route.is_success(make_result(outside=0.5))  # outside lanes > 0 is an infraction
    assert not route.is_success(make_result(status="Failed: route_deviation"))
    assert not route.is_success(make_result(status="Crashed: boom"))
    assert route.driving_score(make_result(status="Crashed: boom")) == 0.0


def test_unknown_infraction_kind_is_an_error():
    with pytest.raises(route.MetricInputError, match="expected an infraction kind"):
        route.penalty(make_result(infractions=["speeding"]))


def test_savgol_exact_for_quadratics_and_derivative():
    t = np.arange(40) * 0.05
    y = 3.0 * t**2 - 2.0 * t + 1.0
    np.testing.assert_allclose(comfort.savgol(y), y, atol=1e-9)
    np.testing.assert_allclose(comfort.savgol(y, deriv=1, delta=0.05), 6.0 * t - 2.0, atol=1e-8)
    np.testing.assert_allclose(comfort.savgol(y[:5]), y[:5], atol=1e-9)  # shorter than window
    # smoothing really smooths: a spike is spread out
    spike = np.zeros(21)
    spike[10] = 1.0
    out = comfort.savgol(spike)
    assert out[10] < 1.0 and out[9] > 0.0
    np.testing.assert_allclose(comfort.savgol_coeffs(7, 2).sum(), 1.0)


def comfort_trace(n, bad_frames=()):
    t = np.arange(n) * 0.05
    yaw_rate = np.zeros(n)
    for i in bad_frames:
        yaw_rate[i] = 5.0  # |yaw rate| far above 0.95 rad/s even after smoothing
    return {"t": t, "accel_lon": np.zeros(n), "accel_lat": np.zeros(n), "yaw_rate": yaw_rate}


def test_comfort_chunks_one_violating_chunk_and_partial_dropped():
    tr = comfort_trace(65, bad_frames=[30])  # chunks 0-19, 20-39, 40-59; 60-64 dropped
    assert comfort.route_comfort(tr, "physical") == pytest.approx(2 / 3)
    tr_tail = comfort_trace(65, bad_frames=[63])  # violation only in the dropped partial chunk
    assert comfort.route_comfort(tr_tail, "physical") == pytest.approx(1.0)
    assert math.isnan(comfort.route_comfort(comfort_trace(19)))


def test_comfort_modes_differ_on_yaw_rate_units():
    tr = comfort_trace(40)
    tr["yaw_rate"] = np.full(40, 0.1)  # 0.1 rad/s is fine; 5.7 deg/s is not in b2d's quirk
    assert comfort.route_comfort(tr, "physical") == 1.0
    assert comfort.route_comfort(tr, "b2d") == 0.0
    with pytest.raises(route.MetricInputError, match="comfort mode"):
        comfort.route_comfort(tr, "nuplan")


def test_comfort_physical_jerk_uses_true_dt():
    n = 60
    t = np.arange(n) * 0.05
    tr = {"t": t, "accel_lon": 1.0 * t, "accel_lat": np.zeros(n), "yaw_rate": np.zeros(n)}
    sig = comfort.comfort_signals(tr, "physical")
    np.testing.assert_allclose(sig["lon_jerk"], 1.0, atol=1e-8)
    sig_b2d = comfort.comfort_signals(tr, "b2d")
    np.testing.assert_allclose(sig_b2d["lon_jerk"][5:-5], 0.5, atol=1e-8)  # 0.05 / 0.1


def eff_trace(ego, bg, n=201, length=100.0):
    s = np.linspace(0.0, length, n)
    return {"speed": np.full(n, ego, dtype=float), "route_s": s, "bg_mean_speed": np.full(n, bg, dtype=float)}


def test_efficiency_checkpoints():
    assert efficiency.route_efficiency(eff_trace(5.0, 10.0), 100.0) == pytest.approx(50.0)
    assert len(efficiency.checkpoint_values(eff_trace(5.0, 10.0), 100.0)) == 20
    assert efficiency.route_efficiency(eff_trace(5.0, np.nan), 100.0) == pytest.approx(100.0)
    assert math.isnan(efficiency.route_efficiency(eff_trace(5.0, 0.001), 100.0))  # 500000 dropped
    tr = eff_trace(5.0, 10.0)
    tr["bg_mean_speed"][:11] = 0.001  # first checkpoint window (s <= 5 m): value > 1000, dropped
    vals = efficiency.checkpoint_values(tr, 100.0)
    assert len(vals) == 19 and vals[0] == pytest.approx(50.0)
    half = eff_trace(5.0, 10.0, length=50.0)  # reached half the route
    assert len(efficiency.checkpoint_values(half, 100.0)) == 10
    assert math.isnan(efficiency.route_efficiency(eff_trace(5.0, 10.0, length=4.0), 100.0))


def test_adherence_and_confusion():
    evs = [CommandOutcome(0, 1, 1, True, 10.0), CommandOutcome(1, 1, 3, False, 20.0),
           CommandOutcome(2, 5, 5, True, 30.0), CommandOutcome(3, 2, -1, None, 40.0)]
    counts = adherence_counts(evs)
    assert counts["LEFT"] == (2, 1) and counts["CHANGELANELEFT"] == (1, 1) and counts["RIGHT"] == (0, 0)
    m = confusion_matrix(evs)
    assert m.shape == (6, 8)
    assert m[0, 0] == 1 and m[0, 2] == 1 and m[4, 4] == 1 and m[1, 7] == 1 and m.sum() == 4


def test_bootstrap_ci_contains_mean_and_is_deterministic():
    v = np.random.default_rng(3).uniform(0, 100, size=50)
    lo, hi = stats.bootstrap_ci(v)
    assert lo < v.mean() < hi
    assert (lo, hi) == stats.bootstrap_ci(v)
    assert stats.bootstrap_ci(np.full(5, 7.0)) == (7.0, 7.0)
    d = stats.paired_difference(v + 5.0, v)
    assert d["diff"] == pytest.approx(5.0) and d["ci_lo"] == pytest.approx(5.0)


def suite_rows():
    rows = []
    for seed in (0, 1):
        for i, rid in enumerate(["a", "b", "c", "dh"]):
            r = make_result(rc=100.0, route_id=rid, scenario=["turn_left", "cut_in", "roundabout", "turn_left"][i],
                            infractions=["red_light"] if rid == "b" else ())
            rows.append(aggregate.row_from_result(r, "lcs", seed, {"gamma": 0.1}))
            r2 = make_result(rc=50.0, route_id=rid, status="Failed: agent_blocked", infractions=["agent_blocked"])
            rows.append(aggregate.row_from_result(r2, "none", seed, {}))
    return rows


def test_row_from_result_columns_and_crash():
    row = aggregate.row_from_result(make_result(status="Crashed: SimulationError x"), "lcs", 0, {"gamma": 0.3})
    assert set(aggregate.RESULT_COLUMNS) <= set(row)
    assert row["ds"] == 0 and row["success"] == 0 and row["status"].startswith("Crashed")
    assert row["param_gamma"] == 0.3 and row["latency_ms_p50"] == 2.0
    json.dumps(row)


def test_suite_missing_and_crashed_count_zero_and_incomplete_flag():
    df = pd.DataFrame(suite_rows())
    full = aggregate.summarize(df)
    assert full["complete"] and full["tasks"] == 16 and full["missing"] == 0
    lcs = full["variants"]["lcs"]
    assert lcs["ds"] == pytest.approx((100 + 70 + 100 + 100) / 4)
    assert lcs["sr"] == pytest.approx(75.0) and lcs["sr_std"] == 0.0 and lcs["n_seeds"] == 2
    assert full["variants"]["none"]["ds"] == pytest.approx(50.0)
    assert lcs["ds_ci"][0] <= lcs["ds"] <= lcs["ds_ci"][1]
    # drop one lcs task (route a, seed 1) and crash another (route c, seed 0)
    drop = ~((df.variant == "lcs") & (df.route_id == "a") & (df.seed == 1))
    part = df[drop].copy()
    crash = (part.variant == "lcs") & (part.route_id == "c") & (part.seed == 0)
    part.loc[crash, "status"] = "Crashed: boom"
    s = aggregate.summarize(part, expected=df[["route_id", "variant", "seed"]])
    assert not s["complete"] and s["missing"] == 1 and s["crashed"] == 1 and s["tasks_expected"] == 16
    # seed 0: a 100 + b 70 + c 0 + d 100; seed 1: a 0 + 70 + 100 + 100 -> both 67.5
    assert s["variants"]["lcs"]["ds"] == pytest.approx(67.5)
    assert s["missing_tasks"] == [{"route_id": "a", "variant": "lcs", "seed": 1, "param_gamma": 0.1}]
    # default expectation (routes x (variant, seed) present) also finds the hole
    assert aggregate.summarize(df[drop])["missing"] == 1


def test_paired_and_breakdowns():
    df = pd.DataFrame(suite_rows())
    frame = aggregate.complete_frame(df)
    pairs = aggregate.paired_differences(frame)
    assert pairs[0]["variant"] == "lcs" and pairs[0]["reference"] == "none"
    assert pairs[0]["ds_diff"] == pytest.approx(92.5 - 50.0)
    ab = aggregate.ability_breakdown(frame).set_index(["label", "ability"])
    assert ab.loc[("lcs", "Traffic_Signs"), "sr"] == 100.0
    assert ab.loc[("lcs", "Overtaking"), "sr"] == 0.0
    split = aggregate.town_split_breakdown(frame).set_index(["label", "split"])
    assert split.loc[("lcs", "held_out"), "n_routes"] == 1
    adh = aggregate.command_adherence_table(frame)
    assert list(adh["label"]) == ["none", "lcs"]


def test_conflict_breakdown_pools_events_and_splits_routes_by_kind():
    df = pd.DataFrame(suite_rows())
    for c in [c for c in df.columns if c.startswith(("conflict", "control"))]:
        df[c] = 0
    # route a: one LEFT conflict event, missed without steering and made with lcs; routes b, c:
    # one control event each, always made; route dh has no tagged event
    on_a, lcs = df.route_id == "a", df.variant == "lcs"
    df.loc[on_a, ["conflict_n", "conflict_LEFT_n"]] = 1
    df.loc[on_a & lcs, ["conflict_ok", "conflict_LEFT_ok"]] = 1
    df.loc[df.route_id.isin(["b", "c"]), ["control_n", "control_ok"]] = 1
    frame = aggregate.complete_frame(df)
    gap = aggregate.conflict_breakdown(frame).set_index("label")
    assert gap.loc["none", "conflict"] == 0.0 and gap.loc["lcs", "conflict"] == 100.0
    assert gap.loc["none", "conflict_n"] == 2  # one event x two seeds
    assert gap.loc["none", "control"] == 100.0 and gap.loc["none", "control_n"] == 4
    assert gap.loc["lcs", "conflict_LEFT"] == 100.0 and np.isnan(gap.loc["lcs", "conflict_RIGHT"])
    # route a alone holds a conflict event, for both labels alike
    assert gap.loc["lcs", "n_conflict_routes"] == 1 and gap.loc["none", "n_other_routes"] == 3
    assert gap.loc["lcs", "ds_conflict_routes"] == pytest.approx(100.0)
    assert gap.loc["lcs", "ds_other_routes"] == pytest.approx((70 + 100 + 100) / 3)
    md = to_markdown(gap_table(frame))
    assert "0.0 [0.0, 0.0] (2)" in md and "100.0 [100.0, 100.0] (4)" in md
    # results written before the tags existed: no table
    assert gap_table(aggregate.complete_frame(pd.DataFrame(suite_rows()).drop(
        columns=[c for c in df.columns if c.startswith(("conflict", "control"))]))) is None


def test_variant_labels_split_by_varying_params():
    rows = [aggregate.row_from_result(make_result(route_id="a"), "lcs", 0, {"gamma": g}) for g in (0.1, 0.3)]
    s = aggregate.summarize(pd.DataFrame(rows))
    assert set(s["variants"]) == {"lcs[gamma=0.1]", "lcs[gamma=0.3]"}


def test_a_parameter_set_on_some_rows_only_splits_the_label():
    # lcs at its default centroid set (not recorded) beside lcs:centroids=speed
    rows = [aggregate.row_from_result(make_result(route_id="a", rc=rc), "lcs", 0, params)
            for rc, params in ((100.0, {"gamma": 0.1}), (40.0, {"gamma": 0.1, "centroids": "speed"}))]
    s = aggregate.summarize(pd.DataFrame(rows))
    assert set(s["variants"]) == {"lcs", "lcs[centroids=speed]"}
    assert s["variants"]["lcs"]["ds"] != s["variants"]["lcs[centroids=speed]"]["ds"]
