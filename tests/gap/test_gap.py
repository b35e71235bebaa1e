"""The command-following gap: manoeuvre priors and the conflict rule on real networks, the
tag every record event carries, the conflict suite, log-like subsampling and the open-loop
collapse meters on a real collection with the shipped model."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from lcs_sumo.core.commands import Command
from lcs_sumo.core.records import CommandOutcome
from lcs_sumo.gap.flip import flip_report, legal_commands, path_command
from lcs_sumo.gap.imbalance import EventRef, choose_dropped, dominant, subsample
from lcs_sumo.gap.noise import wrong_commands
from lcs_sumo.metrics.adherence import conflict_counts
from lcs_sumo.routes.plan import RoutePlan, load_net
from lcs_sumo.routes.priors import (approach_key, background_passages, combine, event_kind,
                                    load_priors, shares, tag_events)
from lcs_sumo.testing.fixtures import build_grid_net


@pytest.fixture(scope="module")
def grid(tmp_path_factory):
    return load_net(build_grid_net(tmp_path_factory.mktemp("net")))


def test_shares_and_their_mean_over_the_two_drivers():
    exp = shares([("J|a", "LEFT"), ("J|a", "LEFT"), ("J|a", "RIGHT"), ("J|a", "STRAIGHT")])
    assert exp == {"J|a": {"LEFT": 0.5, "RIGHT": 0.25, "STRAIGHT": 0.25}}
    bg = shares([("J|a", "STRAIGHT")] * 3 + [("K|b", "RIGHT")])
    both = combine(exp, bg)
    assert both["J|a"] == {"LEFT": 0.25, "RIGHT": 0.125, "STRAIGHT": 0.625}
    assert both["K|b"] == {"LEFT": 0.0, "RIGHT": 1.0, "STRAIGHT": 0.0}  # only one driver passes


def test_background_passages_follow_the_network(grid):
    passages = background_passages(grid, 300, seed=0)
    assert passages == background_passages(grid, 300, seed=0)  # deterministic by seed
    assert len(passages) > 300
    # at A1 on the grid's west side a car from A0 (heading north) goes straight or right
    side = {cmd for key, cmd in passages if key == approach_key("A1", "A0A1")}
    assert side == {"RIGHT", "STRAIGHT"}
    assert not any(key.startswith("A0|") for key, _ in passages)  # corners: no decision
    assert legal_commands(grid, "A0A1") == ("RIGHT", "STRAIGHT")


def test_the_conflict_rule_on_a_real_plan(grid):
    plan = RoutePlan.build(grid, ["A0A1", "A1B1", "B1C1"])  # right at A1, straight at B1
    turns = [ev for ev in plan.events if ev.kind == "turn"]
    assert [ev.command for ev in turns] == [Command.RIGHT, Command.STRAIGHT]
    a1, b1 = (approach_key(ev.junction_id, ev.from_edge) for ev in turns)
    table = {"towns": {"grid": {"approaches": {
        a1: {"LEFT": 0.0, "RIGHT": 0.19, "STRAIGHT": 0.81},  # RIGHT against the prior
        b1: {"LEFT": 0.3, "RIGHT": 0.2, "STRAIGHT": 0.5}}}}}
    assert [event_kind(table, "grid", ev) for ev in turns] == ["conflict", "control"]
    assert event_kind(table, "other_town", turns[0]) == "control"  # no prior: control
    others = [ev for ev in plan.events if ev.kind != "turn"]
    assert all(event_kind(table, "grid", ev) is None for ev in others)
    outcomes = [CommandOutcome(ev.index, int(ev.command), int(ev.command), True,
                               ev.decision_s_m) for ev in plan.events]
    outcomes[0] = CommandOutcome(turns[0].index, int(Command.RIGHT), int(Command.STRAIGHT),
                                 False, turns[0].decision_s_m)
    tagged = tag_events(outcomes, plan, "grid", table)
    by_index = {o.index: o for o in tagged}
    assert by_index[turns[0].index].conflict is True
    assert by_index[turns[1].index].conflict is False
    counts = conflict_counts(tagged)
    assert counts["conflict"] == (1, 0) and counts["conflict_RIGHT"] == (1, 0)
    assert counts["control"] == (1, 1) and counts["control_STRAIGHT"] == (1, 1)


def test_the_shipped_priors_and_the_conflict_suite():
    from lcs_sumo.routes.suite import load_suite
    from lcs_sumo.routes.summary import summarize

    table = load_priors()
    assert table["conflict_prior"] == 0.2
    assert set(table["towns"]) >= {"grid_tls", "old_town", "highway_town"}
    assert table["towns"]["old_town"]["expert_passages"] == 0  # held out: background only
    for town in table["towns"].values():
        for share in town["approaches"].values():
            assert sum(share.values()) == pytest.approx(1.0, abs=1e-3)
    routes = load_suite("town_conflict")
    s = summarize(routes)
    assert s["routes"] >= 100 and s["routes_with_conflict"] == s["routes"]
    assert sum(s["conflict_events"].values()) >= s["routes"]
    train = {tuple(r.edges) for r in load_suite("train")}
    town_all = {tuple(r.edges) for r in load_suite("town_all")}
    assert not any(tuple(r.edges) in train | town_all for r in routes)
    assert "old_town" in s["towns"]


def test_the_control_suite_takes_the_dominant_manoeuvre_where_conflicts_are():
    from lcs_sumo.routes.priors import approach_key, event_kind
    from lcs_sumo.routes.suite import load_suite
    from lcs_sumo.routes.summary import summarize

    table = load_priors()
    conflict = load_suite("town_conflict")
    where = {(r.town, approach_key(ev.junction_id, ev.from_edge)) for r in conflict
             for ev in r.plan().events if event_kind(table, r.town, ev) == "conflict"}
    control = load_suite("town_control")
    s = summarize(control)
    assert s["routes"] >= 100 and s["routes_with_conflict"] == 0
    seen = set()
    for r in control:
        hits = {approach_key(ev.junction_id, ev.from_edge) for ev in r.plan().events
                if event_kind(table, r.town, ev) == "control"
                and (r.town, approach_key(ev.junction_id, ev.from_edge)) in where
                and Command(int(ev.command)).name
                == dominant(table, r.town, approach_key(ev.junction_id, ev.from_edge))}
        assert hits, f"{r.route_id} passes no conflict approach with its dominant manoeuvre"
        seen |= {(r.town, k) for k in hits}
    assert len(seen) >= 0.9 * len(where)  # nearly every conflict approach has its control
    others = {tuple(r.edges) for name in ("train", "town_all", "town_conflict")
              for r in load_suite(name)}
    assert not any(tuple(r.edges) in others for r in control)


def test_the_tuning_suite_is_held_apart_from_training_and_every_evaluation_suite():
    """town_conflict_tune: conflict routes on the training towns only, no edge list shared
    with train or any evaluation suite, so a strength tuned there is reported elsewhere."""
    from lcs_sumo.routes.suite import load_suite
    from lcs_sumo.routes.summary import summarize
    from lcs_sumo.towns import is_held_out

    tune = load_suite("town_conflict_tune")
    s = summarize(tune)
    assert s["routes"] >= 40 and s["routes_with_conflict"] == s["routes"]
    assert not any(is_held_out(t) for t in s["towns"])
    others = {tuple(r.edges) for name in ("train", "smoke", "town_all", "town_conflict",
                                          "town_control") for r in load_suite(name)}
    assert not any(tuple(r.edges) in others for r in tune)
    assert not {r.route_id for r in tune} & {r.route_id for name in ("town_conflict",
                                             "town_all") for r in load_suite(name)}


def _refs(town_events: list[tuple[str, str]]) -> list[EventRef]:
    return [EventRef(f"r{k}", 0, approach, cmd) for k, (approach, cmd) in enumerate(town_events)]


def test_subsampling_keeps_the_dominant_events_and_reaches_rho_on_average():
    table = {"towns": {"t": {"approaches": {
        f"J{k}|e": {"LEFT": 0.1, "RIGHT": 0.2, "STRAIGHT": 0.7} for k in range(40)}}}}
    events = _refs([(f"J{k}|e", cmd) for k in range(40)
                    for cmd in ["STRAIGHT"] * 9 + ["LEFT"] * 3 + ["RIGHT"] * 3])
    towns = {e.route_id: "t" for e in events}
    assert dominant(table, "t", "J0|e") == "STRAIGHT"
    dropped = choose_dropped(events, towns, table, rho=0.9, seed=0)
    assert dropped == choose_dropped(events, towns, table, rho=0.9, seed=0)
    assert all(e.command != "STRAIGHT" for e in dropped)
    kept = [e for e in events if e not in dropped]
    share = np.mean([e.command == "STRAIGHT" for e in kept])
    assert share == pytest.approx(0.9, abs=0.03)  # 9 dominant: one minority kept per approach
    assert choose_dropped(events, towns, table, rho=0.6, seed=0) == set()  # 0.6 already


@pytest.fixture(scope="module")
def collected(tmp_path_factory):
    from lcs_sumo.expert.dataset import collect

    out = tmp_path_factory.mktemp("ds")
    collect("town_conflict", out, limit=4, progress=False, log=lambda s: None)
    return out


def test_subsample_writes_a_trainable_data_set(collected, tmp_path):
    from lcs_sumo.policy.training.data import load_expert_data

    m = subsample(collected, tmp_path / "rho", rho=0.95, seed=0, suite="town_conflict")
    info = m["imbalance"]
    assert info["rho"] == 0.95 and info["decision_events"] > 0
    src = load_expert_data(collected)
    out = load_expert_data(tmp_path / "rho")
    assert len(out) == info["samples"] <= len(src)
    assert info["dominant_share"] >= info["natural_dominant_share"]
    again = subsample(collected, tmp_path / "rho2", rho=0.95, seed=0, suite="town_conflict")
    assert [s["sha256"] for s in again["shards"]] == [s["sha256"] for s in m["shards"]]


def test_wrong_commands_pick_another_legal_command_at_the_stated_rate():
    events = _refs([(f"J{k % 10}|e", "STRAIGHT") for k in range(2000)])
    towns = {e.route_id: "t" for e in events}
    legal = {("t", f"J{k}|e"): ("LEFT", "RIGHT", "STRAIGHT") for k in range(9)}
    legal[("t", "J9|e")] = ("STRAIGHT",)  # one exit: no wrong command to give
    wrong = wrong_commands(events, legal, towns, rate=0.2, seed=0)
    assert wrong == wrong_commands(events, legal, towns, rate=0.2, seed=0)
    assert wrong != wrong_commands(events, legal, towns, rate=0.2, seed=1)
    assert all(cmd in ("LEFT", "RIGHT") for cmd in wrong.values())
    assert not any(ev.approach == "J9|e" for ev in wrong)
    assert len(wrong) / 1800 == pytest.approx(0.2, abs=0.03)
    assert {"LEFT", "RIGHT"} == set(wrong.values())


def test_relabel_changes_only_the_commands_of_whole_decision_events(collected, tmp_path):
    from lcs_sumo.gap.imbalance import shard_events
    from lcs_sumo.gap.noise import relabel

    m = relabel(collected, tmp_path / "noisy", rate=0.5, seed=0, suite="town_conflict")
    info = m["command_noise"]
    assert info["decision_events"] > 0 and 0 < info["relabelled_events"] <= info["decision_events"]
    src = list(shard_events(collected, "town_conflict"))
    out = list(shard_events(tmp_path / "noisy", "town_conflict"))
    changed, events = 0, {}
    for (_, a, _, evs), (_, b, _, _) in zip(src, out):
        assert set(a) == set(b)
        for key in a:
            if key != "command":
                np.testing.assert_array_equal(a[key], b[key])
        for k, ev in enumerate(evs):
            if a["command"][k] != b["command"][k]:
                assert ev is not None  # only decision samples are relabelled
                assert Command(int(b["command"][k])).name != ev.command
                events.setdefault(ev, set()).add(int(b["command"][k]))
                changed += 1
            elif ev is not None:
                assert ev not in events  # an event is relabelled whole or not at all
    assert changed == info["relabelled_samples"] > 0
    assert len(events) == info["relabelled_events"]
    assert all(len(v) == 1 for v in events.values())  # one wrong command per event
    again = relabel(collected, tmp_path / "noisy2", rate=0.5, seed=0, suite="town_conflict")
    assert [s["sha256"] for s in again["shards"]] == [s["sha256"] for s in m["shards"]]


def test_late_relabel_hides_junction_commands_until_their_distance(collected, tmp_path):
    from lcs_sumo.core.commands import NAV_FAR_M, late_navigation
    from lcs_sumo.gap.late import relabel_late
    from lcs_sumo.policy.training.data import load_expert_data, read_manifest
    from lcs_sumo.routes.suite import load_suite

    m = relabel_late(collected, tmp_path / "late", 10.0, suite="town_conflict")
    assert m["navigation"] == late_navigation(10.0)
    assert load_expert_data(tmp_path / "late").navigation == late_navigation(10.0)
    info = m["late_commands"]
    assert 0 < info["unannounced_samples"] < info["samples"]
    routes = {r.route_id: r for r in load_suite("town_conflict")}
    src, out = read_manifest(collected), read_manifest(tmp_path / "late")
    moved = 0
    for a_entry, b_entry in zip(src["shards"], out["shards"]):
        with np.load(collected / a_entry["file"]) as a, \
                np.load(tmp_path / "late" / b_entry["file"]) as b:
            plan = routes[str(a["route_id"][0])].plan()
            for key in a.files:
                if key not in ("command", "distance"):
                    np.testing.assert_array_equal(a[key], b[key])
            for k in range(len(a["command"])):
                s = float(a["route_s"][k])
                # what the late input says there is what the sample now reads (the lane
                # id only matters for lane changes, which keep their collected input)
                if a["command"][k] != b["command"][k]:
                    moved += 1
                    ev = plan.event_at(s)
                    assert ev.kind != "lane_change" and s < ev.decision_s_m - 10.0
                    assert b["command"][k] == int(Command.LANEFOLLOW)
                    assert b["distance"][k] == NAV_FAR_M
                elif a["command"][k] in (int(Command.LEFT), int(Command.RIGHT),
                                         int(Command.STRAIGHT)):
                    assert a["distance"][k] == b["distance"][k]
                    assert plan.navigation_at(s, "", m["navigation"])[0] == a["command"][k]
    assert moved == info["unannounced_samples"]


def test_path_command_reads_the_heading_change():
    straight = np.stack([np.arange(1, 21), np.zeros(20)], axis=1).astype(float)
    a = np.linspace(0, math.pi / 2, 20)
    left = np.stack([10 * np.sin(a), 10 - 10 * np.cos(a)], axis=1)
    right = left * np.array([1.0, -1.0])
    assert [path_command(p) for p in (straight, left, right)] == [
        Command.STRAIGHT, Command.LEFT, Command.RIGHT]


def test_flip_report_of_the_shipped_model_on_a_real_collection(collected):
    rep = flip_report("default", collected, max_samples=200)
    assert rep["samples"] > 0
    n = 0
    for per in rep["flip"].values():
        for v in per.values():
            n += v["n"]
            assert v["rate"] is None or 0.0 <= v["rate"] <= 1.0
    assert n >= rep["samples"]  # every probe asks at least its own command
    # the shipped model follows its commands: its own command's flips mostly succeed
    total = sum(v["n"] * v["rate"] for per in rep["flip"].values() for v in per.values()
                if v["rate"] is not None)
    assert total / n > 0.5
    assert rep["sensitivity_m"] > 0.0 and math.isfinite(rep["sensitivity_m"])
    json.dumps(rep)  # JSON-able


def test_speed_matched_shifts_remove_the_speed_signal():
    import torch

    from lcs_sumo.policy.models.centroid_table import _shift_table, speed_matched_shifts

    n_cmd, n_bins = 7, 3
    speed_part = torch.tensor([-3.0, 0.0, 4.0])  # the latent's speed signal per bin
    cmd_part = torch.zeros(n_cmd)
    cmd_part[Command.LEFT], cmd_part[Command.STRAIGHT] = 1.0, -1.0
    counts = torch.zeros(n_cmd, n_bins, dtype=torch.float64)
    counts[Command.LEFT] = torch.tensor([80.0, 15.0, 5.0])  # turns happen slowly
    counts[Command.STRAIGHT] = torch.tensor([10.0, 40.0, 50.0])
    z = (speed_part[None, :] + cmd_part[:, None]).double()  # [7, B]
    bin_sums = (z * counts)[:, :, None, None]  # latent shape [1, 1]
    sums = bin_sums.sum(1)
    _, mu_g, delta, _ = _shift_table(sums, counts.sum(1))
    matched = speed_matched_shifts(bin_sums, counts, mu_g)
    # the paper's shift of LEFT carries "slow down"; the matched one is the command's own
    assert float(delta[Command.LEFT]) < float(matched[Command.LEFT])
    assert float(matched[Command.LEFT] - matched[Command.STRAIGHT]) == pytest.approx(2.0)
    assert float(matched[Command.NULL]) == 0.0 and float(matched[Command.RIGHT]) == 0.0


def test_path_only_lcs_passes_the_variant_checks_and_moves_only_the_path():
    import torch

    from lcs_sumo.steering.checker import check_variant
    from lcs_sumo.steering.registry import SteeringRegistry

    reg = SteeringRegistry()
    check_variant(reg.get("lcs_path"))
    from lcs_sumo.policy.models.centroid_table import CentroidTable
    from lcs_sumo.policy.models.checkpoint import load_checkpoint
    from lcs_sumo.policy.models.shipped import default_checkpoints

    _, ck_path, tb_path = default_checkpoints(existing_only=True)[0]
    ck = load_checkpoint(ck_path)
    table = CentroidTable.load(tb_path, expected_ckpt_hash=ck.sha256)
    from lcs_sumo.policy.navigation import Navigation
    from lcs_sumo.policy.models.shipped import ModelPolicy

    config = ck.model.config
    model = ModelPolicy(ck.model.eval())
    g = torch.Generator().manual_seed(0)
    shape = (2, len(config.bev_channels), config.image_size, config.image_size)
    bev = (torch.rand(shape, generator=g) > 0.9).to(torch.uint8) * 255
    speed = torch.tensor([3.0, 6.0])
    cmd = Navigation(torch.tensor([int(Command.LEFT), int(Command.RIGHT)]))
    with torch.inference_mode():
        z = model.encode(bev, speed, cmd)
        _, speed_plain = model.decode(z)
        path_lcs, speed_lcs = reg.create("lcs", gamma=0.5).predict(model, bev, speed, cmd, table)
        path_only, speed_only = reg.create("lcs_path", gamma=0.5).predict(model, bev, speed, cmd,
                                                                          table)
    assert torch.allclose(speed_only, speed_plain)  # the speed queries were not shifted
    assert not torch.allclose(speed_lcs, speed_plain)
    assert not torch.allclose(path_only, model.decode(z)[0])
