"""Data collection CLI: manifest and shard shapes, resume, determinism, bad input."""

from __future__ import annotations

import json

import numpy as np
import pytest

from lcs_sumo.cli import main_guard
from lcs_sumo.expert.dataset import MANIFEST
from lcs_sumo.tools.collect import main


def _load(out):
    m = json.loads((out / MANIFEST).read_text())
    arrays = {}
    for sh in m["shards"]:
        with np.load(out / sh["file"], allow_pickle=False) as z:
            arrays[sh["file"]] = {k: z[k] for k in z.files}
    return m, arrays


@pytest.fixture(scope="module")
def collected(tmp_path_factory):
    out = tmp_path_factory.mktemp("ds")
    assert main_guard(main, ["--routes", "smoke", "--out", str(out), "--limit", "2",
                             "--no-progress"]) == 0
    return out


def test_manifest_and_shard_shapes(collected):
    import hashlib

    m, arrays = _load(collected)
    assert m["version"] == 1 and m["suite"] == "smoke"
    from lcs_sumo.observe.bev import DEFAULT_CHANNELS

    assert m["bev_channels"] == list(DEFAULT_CHANNELS)  # the nav raster
    assert m["bev_shape"] == [len(DEFAULT_CHANNELS), 96, 96]
    assert m["navigation"] == "command+distance/v2"  # the expert drives: the default input
    assert len(m["done_routes"]) == 2 and len(m["shards"]) == 2
    assert m["config"]["every"] == 5
    for sh in m["shards"]:
        a = arrays[sh["file"]]
        n = sh["n"]
        assert n > 10
        assert hashlib.sha256((collected / sh["file"]).read_bytes()).hexdigest() == sh["sha256"]
        assert a["bev"].shape == (n, len(DEFAULT_CHANNELS), 96, 96) and a["bev"].dtype == np.uint8
        assert a["speed"].shape == (n,) and a["speed"].dtype == np.float32
        assert a["command"].shape == (n,) and a["command"].dtype == np.int64
        assert a["distance"].shape == (n,) and a["distance"].dtype == np.float32
        assert set(a["source"]) == {"expert"}
        # the distance counts down to each decision point and is 60 m with no event
        real = a["distance"] < 60.0
        assert real.any() and (a["distance"] >= 0).all()
        assert np.all(np.diff(a["distance"][real][:5]) <= 0.0)
        assert a["path"].shape == (n, 20, 2) and a["path"].dtype == np.float32
        assert a["speed_wps"].shape == (n, 10, 2) and a["speed_wps"].dtype == np.float32
        assert set(a["route_id"]) == set(sh["routes"]) and a["town"].shape == (n,)
        assert set(np.unique(a["command"])) <= set(range(1, 7))
        # labels are plausible: path ahead of the ego, 1 m apart, BEV has the ego drawn
        assert np.all(np.abs(np.linalg.norm(np.diff(a["path"], axis=1), axis=2) - 1.0) < 0.05)
        assert np.median(a["path"][:, -1, 0]) > 15.0
        assert a["bev"][:, DEFAULT_CHANNELS.index("ego")].any(axis=(1, 2)).all()
        # sample every 5 steps at 0.05 s: the ego moved, so speeds vary
        assert a["speed"].max() > 3.0


def test_resume_recollects_only_the_missing_route(collected, tmp_path):
    import shutil

    out = tmp_path / "ds"
    shutil.copytree(collected, out)
    m, before = _load(out)
    gone = m["done_routes"][1]
    keep_file = [s for s in m["shards"] if gone not in s["routes"]][0]["file"]
    mtime = (out / keep_file).stat().st_mtime_ns
    m["done_routes"].remove(gone)
    (out / MANIFEST).write_text(json.dumps(m))
    assert main_guard(main, ["--routes", "smoke", "--out", str(out), "--limit", "2",
                             "--no-progress"]) == 0
    m2, after = _load(out)
    assert sorted(m2["done_routes"]) == sorted(m["done_routes"] + [gone])
    assert (out / keep_file).stat().st_mtime_ns == mtime  # untouched
    assert len(m2["shards"]) == 2
    for f in before:  # the re-collected route gives the same arrays (deterministic)
        for k in before[f]:
            np.testing.assert_array_equal(before[f][k], after[f][k])


def test_changed_config_resumes_only_a_finished_collection(collected, tmp_path, capsys):
    """A manifest from before an option existed (key missing) is refused while routes are
    left to collect (they would mix two configs) and accepted, with the difference said,
    once nothing is left: a rebuild script can rerun its finished collection steps."""
    import shutil

    out = tmp_path / "old"
    shutil.copytree(collected, out)
    m = json.loads((out / MANIFEST).read_text())
    del m["config"]["lane_change_every"]
    (out / MANIFEST).write_text(json.dumps(m))
    args = ["--routes", "smoke", "--out", str(out), "--no-progress"]
    assert main_guard(main, args + ["--limit", "2"]) == 0
    err = capsys.readouterr().err
    assert "is complete" in err and "lane_change_every: 'unrecorded' -> 1" in err
    assert json.loads((out / MANIFEST).read_text()) == m  # nothing rewritten
    rc = main_guard(main, args + ["--limit", "3"])
    err = capsys.readouterr().err
    assert rc == 2 and err.count("\n") == 1
    assert "same collection config" in err and "lane_change_every" in err
    assert len(json.loads((out / MANIFEST).read_text())["done_routes"]) == 2


def test_a_collection_of_another_navigation_input_is_not_resumed(collected, tmp_path, capsys):
    """A manifest without ``navigation`` was recorded with the first input (roundabout
    distances held at 0 m on the ring): adding routes to it under the new one would mix two
    meanings of the distance, so it is refused while routes are left, and left as it is
    once nothing is."""
    import shutil

    out = tmp_path / "v1"
    shutil.copytree(collected, out)
    m = json.loads((out / MANIFEST).read_text())
    del m["navigation"]
    (out / MANIFEST).write_text(json.dumps(m))
    args = ["--routes", "smoke", "--out", str(out), "--no-progress"]
    assert main_guard(main, args + ["--limit", "2"]) == 0
    capsys.readouterr()
    rc = main_guard(main, args + ["--limit", "3"])
    err = capsys.readouterr().err
    assert rc == 2 and err.count("\n") == 1
    assert "navigation input 'command+distance' to resume" in err and "v2" in err
    assert json.loads((out / MANIFEST).read_text()) == m  # nothing rewritten


def test_two_collections_are_identical(collected, tmp_path):
    out = tmp_path / "again"
    assert main_guard(main, ["--routes", "smoke", "--out", str(out), "--limit", "2",
                             "--no-progress"]) == 0
    m1, a1 = _load(collected)
    m2, a2 = _load(out)
    assert [s["sha256"] for s in m1["shards"]] == [s["sha256"] for s in m2["shards"]]
    for f in a1:
        for k in a1[f]:
            np.testing.assert_array_equal(a1[f][k], a2[f][k])


def test_perturbations_change_the_labels(tmp_path):
    """Seeded perturbations are applied and their labels lead back to the lane."""
    from lcs_sumo.expert.dataset import collect
    from lcs_sumo.expert.collector import CollectConfig
    from lcs_sumo.expert.perturb import PerturbConfig

    def run(name, prob):
        cfg = CollectConfig(perturb=prob > 0,
                            perturbation=PerturbConfig(prob=prob, segment_s=1.0))
        m = collect("smoke", tmp_path / name, cfg, limit=1, progress=False, log=lambda s: None)
        _, arrays = _load(tmp_path / name)
        return m["route_status"][m["done_routes"][0]], next(iter(arrays.values()))["path"]

    rs, path = run("p", 1.0)
    rs0, path0 = run("p0", 0.0)
    assert rs["perturbations"] >= 3 and rs["status"] == "Completed"
    assert rs0["perturbations"] == 0 and rs0["status"] == "Completed"
    # first waypoint off the ego's x axis: it steers back after a lateral/heading error
    assert np.abs(path[:, 0, 1]).max() > 0.1 > np.abs(path0[:, 0, 1]).max()


def test_bad_suite_is_a_one_line_error(tmp_path, capsys):
    rc = main_guard(main, ["--routes", "no_such_suite", "--out", str(tmp_path / "x")])
    err = capsys.readouterr().err
    assert rc == 2 and err.count("\n") == 1 and "no_such_suite" in err


def test_a_route_offset_takes_the_other_routes_of_a_stride(tmp_path, capsys):
    from lcs_sumo.routes.suite import load_suite

    ids = [r.route_id for r in load_suite("smoke")]
    out = tmp_path / "odd"
    assert main_guard(main, ["--routes", "smoke", "--out", str(out), "--route-stride", "2",
                             "--route-offset", "1", "--limit", "1", "--no-progress"]) == 0
    m = json.loads((out / MANIFEST).read_text())
    assert m["done_routes"] == [ids[1]] and m["route_subset"] == {"stride": 2, "offset": 1}
    capsys.readouterr()
    # resuming it with the other offset would mix two subsets in one data set: refused
    rc = main_guard(main, ["--routes", "smoke", "--out", str(out), "--route-stride", "2",
                           "--route-offset", "0", "--no-progress"])
    err = capsys.readouterr().err
    assert rc == 2 and err.count("\n") == 1 and "--route-offset 1 to resume" in err
    assert json.loads((out / MANIFEST).read_text())["done_routes"] == [ids[1]]
    rc = main_guard(main, ["--routes", "smoke", "--out", str(tmp_path / "x"),
                           "--route-stride", "2", "--route-offset", "2"])
    err = capsys.readouterr().err
    assert rc == 2 and err.count("\n") == 1 and "--route-offset" in err


def test_route_observation_draws_the_plan_and_resume_keeps_the_raster(tmp_path, capsys):
    """--observation route (the ablation raster) records the planned route as an extra
    channel, the same samples otherwise; resuming with another raster is refused."""
    from lcs_sumo.observe.bev import OBSERVATION_PRESETS

    nav, route = tmp_path / "nav", tmp_path / "route"
    args = ["--routes", "smoke", "--limit", "1", "--every", "20", "--no-progress"]
    assert main_guard(main, args + ["--out", str(nav)]) == 0
    assert main_guard(main, args + ["--out", str(route), "--observation", "route"]) == 0
    (mn, an), (mr, ar) = _load(nav), _load(route)
    assert mr["bev_channels"] == list(OBSERVATION_PRESETS["route"]) != mn["bev_channels"]
    a, b = next(iter(an.values())), next(iter(ar.values()))
    k = mr["bev_channels"].index("route")
    assert b["bev"].shape[1] == a["bev"].shape[1] + 1
    # the plan is drawn under the ego in every frame; every other channel is the nav one
    assert b["bev"][:, k].any(axis=(1, 2)).all()
    for i, name in enumerate(mn["bev_channels"]):
        np.testing.assert_array_equal(b["bev"][:, mr["bev_channels"].index(name)],
                                      a["bev"][:, i])
    np.testing.assert_array_equal(a["path"], b["path"])
    capsys.readouterr()
    rc = main_guard(main, args + ["--out", str(route)])
    err = capsys.readouterr().err
    assert rc == 2 and err.count("\n") == 1 and "--observation nav" in err
    rc = main_guard(main, args + ["--out", str(tmp_path / "x"), "--observation", "colour"])
    err = capsys.readouterr().err
    assert rc == 2 and err.count("\n") == 1 and "colour" in err


def test_dagger_labels_come_from_the_expert_while_the_policy_steers(tmp_path):
    """DAgger with the episode hooks: a scripted driver steers a real-SUMO route, the
    expert labels every decision's observation and does not change the drive."""
    from lcs_sumo.core.records import TRACE_COLUMNS
    from lcs_sumo.evaluate.callbacks import EpisodeCallback
    from lcs_sumo.evaluate.episode import EpisodeConfig, run_episode
    from lcs_sumo.expert import ExpertDriver
    from lcs_sumo.expert.collector import CollectConfig, SampleRecorder
    from lcs_sumo.testing.fixtures import RouteFollowDriver, build_grid_net, fixture_route

    class Driven(EpisodeCallback):
        def __init__(self):
            self.path, self.speed = [], []

        def on_decision(self, ep, obs, waypoints):
            self.path.append(waypoints.path_m)
            self.speed.append(waypoints.speed_m)

    route = fixture_route(build_grid_net(tmp_path), ("A0A1", "A1B1"), density="light", seed=2)
    cfg = EpisodeConfig(decision_every=2, time_cap_s=12.0)
    plain = run_episode(route, RouteFollowDriver(8.0), cfg)
    policy, driven = RouteFollowDriver(8.0), Driven()
    labels = SampleRecorder(CollectConfig(every=2, still_thin=1), labeller=ExpertDriver())
    res = run_episode(route, policy, cfg, callbacks=[labels, driven])
    for k in TRACE_COLUMNS:  # the expert only labels: the drive is the policy's alone
        np.testing.assert_array_equal(res.trace[k], plain.trace[k])
    from lcs_sumo.observe.bev import DEFAULT_CHANNELS

    shape = (len(DEFAULT_CHANNELS), 96, 96)
    a = labels.arrays(route, shape)
    n = policy.calls
    assert n == (res.steps + 1) // 2 == len(driven.path) == len(a["path"]) == len(a["speed_wps"])
    ego = DEFAULT_CHANNELS.index("ego")
    assert a["bev"].shape == (n, *shape) and a["bev"][:, ego].any(axis=(1, 2)).all()
    assert np.isfinite(a["path"]).all() and np.isfinite(a["speed_wps"]).all()
    # each sample is the state the decision saw: the speed after the step before it
    before = res.trace["speed"][1:2 * n - 2:2].astype(np.float32)
    np.testing.assert_array_equal(a["speed"][1:], before)
    gap_path = np.abs(a["path"] - np.asarray(driven.path, dtype=np.float32)).max(axis=(1, 2))
    gap_speed = np.abs(a["speed_wps"] - np.asarray(driven.speed, dtype=np.float32)).max(axis=(1, 2))
    # the expert starts from rest (IDM) where the scripted driver asks for 8 m/s at once,
    # and its path starts at the rear axle, the scripted one at the box centre's progress
    assert gap_speed.max() > 2.0 and ((gap_path > 0.1) | (gap_speed > 0.1)).all()


def test_dagger_cli_with_workers_labels_with_the_expert(tmp_path):
    """``collect --dagger CKPT --workers 2``: forked workers load the policy and drive with
    it (here beta 1: the expert always steers, the policy is still asked every decision);
    samples are marked dagger, keep the nav raster and the manifest names the checkpoint."""
    import subprocess
    import sys

    import torch

    from lcs_sumo.observe.bev import DEFAULT_CHANNELS
    from lcs_sumo.policy.models.checkpoint import checkpoint_hash, save_checkpoint
    from lcs_sumo.policy.models.nav_model import NavPolicy, NavPolicyConfig

    torch.manual_seed(0)
    ck = tmp_path / "nav.pt"
    # a policy of the first navigation input: the episode gives it that input, and the
    # data set says so (a later round of another input would be refused beside it)
    save_checkpoint(ck, NavPolicy(NavPolicyConfig(bev_channels=DEFAULT_CHANNELS, hidden=16,
                                                  conv_channels=(8, 8, 8), layers=1,
                                                  navigation="command+distance")),
                    "d" * 64, {})
    out = tmp_path / "dagger"
    proc = subprocess.run([sys.executable, "-m", "lcs_sumo.collect", "--routes", "smoke",
                           "--out", str(out), "--limit", "2", "--workers", "2", "--dagger",
                           str(ck), "--beta", "1.0", "--no-progress"],
                          capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr
    m, arrays = _load(out)
    assert m["config"]["dagger_checkpoint_sha256"] == checkpoint_hash(ck)
    assert m["config"]["dagger_beta"] == 1.0 and len(m["done_routes"]) == 2
    assert m["navigation"] == "command+distance"
    for a in arrays.values():
        assert set(a["source"]) == {"dagger"}
        assert a["bev"].shape[1:] == (len(DEFAULT_CHANNELS), 96, 96)


def test_dagger_labels_reuse_the_mixed_drivers_expert(tmp_path, monkeypatch):
    """DAgger asks one expert per decision: the labels taken from the mixed driver's own
    expert equal those of a second, separately run expert, sample for sample (real SUMO,
    a real policy steering 30% of the decisions)."""
    import torch

    from lcs_sumo.core.commands import Command
    from lcs_sumo.core.driving import Observation
    from lcs_sumo.expert import ExpertDriver
    from lcs_sumo.expert.collector import CollectConfig, MixedDriver, drive_route
    from lcs_sumo.observe.bev import DEFAULT_CHANNELS
    from lcs_sumo.policy.models.checkpoint import save_checkpoint
    from lcs_sumo.policy.models.nav_model import NavPolicy, NavPolicyConfig
    from lcs_sumo.routes.suite import load_suite
    from lcs_sumo.steering.registry import SteeringRegistry
    from lcs_sumo.steering.steered_driver import load_policy

    torch.manual_seed(0)
    ck = tmp_path / "nav.pt"
    # a policy of the first navigation input: the episode gives it that input, and the
    # data set says so (a later round of another input would be refused beside it)
    save_checkpoint(ck, NavPolicy(NavPolicyConfig(bev_channels=DEFAULT_CHANNELS, hidden=16,
                                                  conv_channels=(8, 8, 8), layers=1,
                                                  navigation="command+distance")),
                    "d" * 64, {})
    mixed = MixedDriver(ExpertDriver(), ExpertDriver(), 0.5, np.random.default_rng(0))
    stale = Observation(np.zeros((1, 96, 96), np.uint8), 0.0, Command.LANEFOLLOW)
    with pytest.raises(ValueError, match="just made"):  # no decision made yet
        mixed.labels().act(stale)
    route, cfg = load_suite("smoke")[0], CollectConfig(every=10, dagger_beta=0.7)
    shared = drive_route(route, cfg, policy=load_policy(ck, None, "none", SteeringRegistry()))
    monkeypatch.setattr(MixedDriver, "labels", lambda self: ExpertDriver())
    separate = drive_route(route, cfg, policy=load_policy(ck, None, "none", SteeringRegistry()))
    assert shared.n > 10 and shared.status == separate.status
    for key in ("bev", "speed", "command", "distance", "path", "speed_wps"):
        np.testing.assert_array_equal(shared.arrays[key], separate.arrays[key], err_msg=key)


def _train_routes(town):
    from lcs_sumo.routes.suite import load_suite

    return [r for r in load_suite("train") if r.town == town]


def test_mixed_starts_offer_stop_lines_and_rings_deterministically():
    from lcs_sumo.expert.starts import choose_start, start_options
    from lcs_sumo.routes.netinfo import load_net, roundabout_of
    from lcs_sumo.routes.plan import RoutePlan

    routes = _train_routes("roundabout_town")[:40]
    net = load_net(routes[0].net_path)
    ring = frozenset(roundabout_of(net))
    kinds = set()
    for r in routes:
        plan = RoutePlan.build(net, r.edges)
        opts = start_options(plan, ring)
        assert opts["base"] == 3.0
        for kind, s in opts.items():
            assert 3.0 <= s <= plan.length_m - 30.0
        if "stop_line" in opts:
            first = next(e for e in plan.events if e.kind != "lane_change")
            assert opts["stop_line"] == pytest.approx(first.decision_s_m - 5.0)
        if "ring" in opts:
            step = next(st for st in plan.lanes if st.edge_id in ring)
            assert step.s_start_m <= opts["ring"] < step.s_end_m  # on the ring's first edge
        got = choose_start(r, plan, ring, 0, "mixed")
        assert got == choose_start(r, plan, ring, 0, "mixed")  # deterministic per route
        assert got[0] in opts and got[1] == opts[got[0]]
        assert choose_start(r, plan, ring, 0, "base") == ("base", 3.0)
        kinds.add(got[0])
    assert kinds == {"base", "stop_line", "ring"}


def test_a_ring_start_stands_on_the_ring_and_the_expert_drives_off(tmp_path):
    """Real SUMO: the ego starts at standstill on the roundabout's ring edge and the expert
    leaves it (no standstill trap); the manifest records the start."""
    from lcs_sumo.expert.dataset import collect
    from lcs_sumo.expert.collector import CollectConfig, drive_route
    from lcs_sumo.expert.starts import choose_start
    from lcs_sumo.routes.netinfo import load_net, roundabout_of
    from lcs_sumo.routes.plan import RoutePlan

    routes = _train_routes("roundabout_town")
    net = load_net(routes[0].net_path)
    ring = frozenset(roundabout_of(net))
    cfg = CollectConfig(every=10, perturb=False, starts="mixed")
    route = next(r for r in routes
                 if choose_start(r, RoutePlan.build(net, r.edges), ring, 0, "mixed")[0] == "ring")
    data = drive_route(route, cfg)
    assert data.start == "ring" and data.n > 10
    assert data.arrays["speed"][0] == pytest.approx(0.0, abs=0.05)
    assert data.arrays["speed"].max() > 3.0 and data.status == "Completed"
    with pytest.raises(ValueError, match="starts"):
        CollectConfig(starts="anywhere")
    assert "starts" not in CollectConfig().to_dict()  # old manifests resume unchanged


def test_a_stop_line_start_is_judged_from_where_it_starts(tmp_path):
    """Real SUMO: a route started standing at its first stop line, part-way along it,
    completes under the expert. The monitor counts progress (and follows the route's edges)
    from the start; from 0 the progress never passed its jump limit, so the expert drove
    past the route's end into a 'wrong exit'."""
    from lcs_sumo.expert.collector import CollectConfig, drive_route
    from lcs_sumo.expert.starts import choose_start
    from lcs_sumo.routes.netinfo import load_net, roundabout_of
    from lcs_sumo.routes.plan import RoutePlan

    routes = _train_routes("grid_priority")
    net = load_net(routes[0].net_path)
    ring = frozenset(roundabout_of(net))
    cfg = CollectConfig(every=10, perturb=False, starts="mixed")
    route, s0 = next((r, s) for r in routes
                     for k, s in [choose_start(r, RoutePlan.build(net, r.edges), ring, 0,
                                               "mixed")] if k == "stop_line" and s > 40.0)
    data = drive_route(route, cfg)
    assert data.start == "stop_line"
    assert data.arrays["speed"][0] == pytest.approx(0.0, abs=0.05)
    assert data.status == "Completed", data.infractions
    assert not any(kind == "route_deviation" for kind, _, _ in data.infractions)
