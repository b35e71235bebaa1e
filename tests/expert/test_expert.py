"""Expert driver: label geometry on synthetic plans, and closed-loop smoke routes in SUMO."""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import pytest

from lcs_sumo.core.driving import Observation
from lcs_sumo.core.commands import Command
from lcs_sumo.expert import ExpertDriver
from lcs_sumo.core.snapshot import Actors, EgoState, Snapshot, StopLine


def straight_plan(length_m: float = 200.0, junction_at_m: float | None = None):
    """A plan along +x; optionally edge 'a' ends at junction_at_m, 'b' starts 10 m later."""
    s = np.arange(0.0, length_m + 0.5, 1.0)
    poly = np.stack([s - 50.0, np.zeros_like(s)], axis=1)
    if junction_at_m is None:
        lanes = [SimpleNamespace(edge_id="a", lane_index=0, s_start_m=0.0, s_end_m=length_m)]
    else:
        lanes = [SimpleNamespace(edge_id="a", lane_index=0, s_start_m=0.0, s_end_m=junction_at_m),
                 SimpleNamespace(edge_id="b", lane_index=0, s_start_m=junction_at_m + 10.0,
                                 s_end_m=length_m)]
    return SimpleNamespace(polyline_m=poly, s_m=s, length_m=float(s[-1]), lanes=lanes, events=[],
                           command_at=lambda s_m: Command.LANEFOLLOW)


def actors(rows):
    if not rows:
        return Actors.empty()
    a = np.asarray(rows, dtype=np.float64)
    return Actors(tuple(f"v{i}" for i in range(len(a))), a[:, :2], a[:, 2], a[:, 3], a[:, 4],
                  a[:, 5])


def snapshot(ego: EgoState, vehicles=(), persons=(), stop_lines=(), t: float = 0.0) -> Snapshot:
    return Snapshot(time_s=t, step=int(round(t / 0.05)), ego=ego, ego_length_m=4.5,
                    ego_width_m=1.8, ego_lane_id="a_0", ego_lane_pos_m=0.0,
                    vehicles=actors(list(vehicles)), persons=actors(list(persons)),
                    stop_lines=tuple(stop_lines))


def act(driver, plan, snap):
    obs = Observation(bev=np.zeros((8, 96, 96), np.uint8), speed_mps=snap.ego.speed_mps,
                      command=Command.LANEFOLLOW, privileged={"snapshot": snap, "plan": plan,
                                                              "route_s": 0.0})
    return driver.act(obs)


def test_straight_path_is_on_x_axis_1m_apart():
    plan, drv = straight_plan(), ExpertDriver()
    wp = act(drv, plan, snapshot(EgoState(0.0, 0.0, 0.0, 8.0)))
    np.testing.assert_allclose(wp.path_m[:, 0], np.arange(1, 21), atol=1e-6)
    np.testing.assert_allclose(wp.path_m[:, 1], 0.0, atol=1e-6)
    # free road at 8 m/s: the speed waypoints advance at least at the current speed
    assert wp.speed_m[-1, 0] > 8.0 * 2.5 * 0.95
    assert np.all(np.diff(wp.speed_m[:, 0]) > 0)


def test_offset_ego_path_leads_back_to_the_line():
    plan, drv = straight_plan(), ExpertDriver()
    wp = act(drv, plan, snapshot(EgoState(0.0, 1.5, 0.2, 6.0)))
    world = np.stack([np.cos(0.2) * wp.path_m[:, 0] - np.sin(0.2) * wp.path_m[:, 1] + 0.0,
                      np.sin(0.2) * wp.path_m[:, 0] + np.cos(0.2) * wp.path_m[:, 1] + 1.5], 1)
    assert 0.3 < world[0, 1] < 1.5  # starts moving toward the line
    assert np.all(np.diff(world[:8, 1]) < 0)  # monotone return
    np.testing.assert_allclose(world[8:, 1], 0.0, atol=1e-6)  # on the line after the blend
    np.testing.assert_allclose(np.hypot(*np.diff(wp.path_m, axis=0).T), 1.0, atol=0.02)


def test_stopped_leader_collapses_speed_waypoints():
    plan = straight_plan()
    free = act(ExpertDriver(), plan, snapshot(EgoState(0.0, 0.0, 0.0, 10.0)))
    # stopped car (4.5 m long) whose rear is 12 m ahead of the ego's front bumper (front 3.6 m)
    lead = (3.6 + 12.0 + 2.25, 0.0, 0.0, 4.5, 1.8, 0.0)
    wp = act(ExpertDriver(), plan, snapshot(EgoState(0.0, 0.0, 0.0, 10.0), vehicles=[lead]))
    assert wp.speed_m[-1, 0] < 12.0 < free.speed_m[-1, 0]
    assert np.linalg.norm(wp.speed_m[2] - wp.speed_m[0]) / 0.5 < 9.0  # target slows
    # an ego already stopped close behind it stays stopped
    wp0 = act(ExpertDriver(), plan, snapshot(EgoState(8.0, 0.0, 0.0, 0.0), vehicles=[lead]))
    assert np.linalg.norm(wp0.speed_m[2] - wp0.speed_m[0]) / 0.5 < 0.4
    # a car in the next lane (3.2 m left) is not a leader
    side = (3.6 + 12.0 + 2.25, 3.2, 0.0, 4.5, 1.8, 0.0)
    wps = act(ExpertDriver(), plan, snapshot(EgoState(0.0, 0.0, 0.0, 10.0), vehicles=[side]))
    np.testing.assert_allclose(wps.speed_m, free.speed_m, atol=1e-5)


def _closed_loop(plan, stop_lines, steps=300, v0=8.0, persons=()):
    from lcs_sumo.control import TwoStageController

    drv, ctl = ExpertDriver(), TwoStageController()
    state = EgoState(0.0, 0.0, 0.0, v0)
    for k in range(steps):
        wp = act(drv, plan, snapshot(state, persons=persons, stop_lines=stop_lines, t=k * 0.05))
        state, _ = ctl.step(state, wp, 0.05)
    return state


def test_red_stop_line_stops_before_it():
    plan = straight_plan(junction_at_m=80.0)  # line at x = 30 m
    line = StopLine("a_0", ":n_0_0", "b_0", "r", np.array([[30.0, -1.6], [30.0, 1.6]]))
    end = _closed_loop(plan, [line])
    front = end.x_m + 3.6
    assert 26.0 < front < 30.0 and end.speed_mps < 0.1
    green = StopLine("a_0", ":n_0_0", "b_0", "G", line.xy_m)
    assert _closed_loop(plan, [green]).x_m > 60.0


def test_pedestrian_on_the_path_stops_the_ego():
    plan = straight_plan()
    ped = (40.0, 0.0, 1.57, 0.5, 0.5, 0.0)
    end = _closed_loop(plan, [], persons=[ped])
    assert end.x_m + 3.6 < 40.0 - 0.25 and end.speed_mps < 0.1


# -- closed loop in SUMO: the expert must drive the smoke suite cleanly --------------------

def _smoke_routes():
    from lcs_sumo.routes.suite import load_suite

    return load_suite("smoke")


@pytest.mark.parametrize("route", _smoke_routes(), ids=lambda r: r.route_id)
def test_expert_completes_smoke_route_without_infraction(route):
    from lcs_sumo.evaluate.episode import EpisodeConfig, run_episode

    drv = ExpertDriver()
    res = run_episode(route, drv, EpisodeConfig())
    assert res.status == "Completed", (res.status, [(i.kind, i.time_s, i.other)
                                                    for i in res.infractions])
    assert res.rc == 100.0
    assert res.infractions == []


def test_collector_believes_a_sumo_collision_report_only_where_the_boxes_touch():
    """The collector drops an expert route at its first contact; it judges SUMO's reports
    as the monitor does: a report of any type (SUMO mirrors the moved ego's box on a lane
    facing the other way) counts only where the boxes, grown by the report margin, touch."""
    from dataclasses import replace

    from lcs_sumo.expert.collector import ego_collision
    from lcs_sumo.world.monitors import REPORT_MARGIN_M

    ego = EgoState(x_m=0.0, y_m=0.0, yaw_rad=0.0, speed_mps=5.0)
    rtc = 1.4  # rear axle to box centre [m]
    beside = [(rtc, 4.0, 0.0, 4.5, 1.8, 5.0)]  # 4 m to the left: 2.2 m of gap
    grazing = [(rtc, 1.8 + REPORT_MARGIN_M, 0.0, 4.5, 1.8, 5.0)]  # inside the grown boxes
    overlap = [(rtc + 3.0, 0.0, 0.0, 4.5, 1.8, 5.0)]
    for kind in ("lane", "junction"):
        far = replace(snapshot(ego, beside), sumo_collisions=(("ego", "v0", kind),))
        assert ego_collision(far, rtc) == ""  # a report across a 2.2 m gap is not believed
        close = replace(snapshot(ego, grazing), sumo_collisions=(("v0", "ego", kind),))
        assert ego_collision(close, rtc) == "v0"
    assert ego_collision(snapshot(ego, overlap), rtc) == "v0"  # no report: the box test
    assert ego_collision(snapshot(ego, beside), rtc) == ""
    standing = replace(ego, speed_mps=0.0)
    assert ego_collision(replace(snapshot(standing, overlap),
                                 sumo_collisions=(("v0", "ego", "lane"),)), rtc) == ""


class _ExpertThatAsksForTheBev(ExpertDriver):
    reads_bev = True


def test_the_expert_drives_the_same_without_a_rendered_bev_and_frames_keep_the_real_one():
    """It plans from the snapshot alone, so the episode skips its BEV: the same episode,
    step for step, with no BEV time unless frames are kept, and frames still show the world."""
    from lcs_sumo.core.records import TRACE_COLUMNS
    from lcs_sumo.evaluate.episode import EpisodeConfig, run_episode

    route = _smoke_routes()[0]
    cfg = EpisodeConfig(decision_every=2, time_cap_s=20.0)
    skipped = run_episode(route, ExpertDriver(), cfg)
    rendered = run_episode(route, _ExpertThatAsksForTheBev(), cfg)
    assert skipped.steps == rendered.steps > 100
    for k in TRACE_COLUMNS:
        np.testing.assert_array_equal(skipped.trace[k], rendered.trace[k], err_msg=k)
    assert skipped.meta["phase_ms_per_step"]["bev"] == 0.0
    assert rendered.meta["phase_ms_per_step"]["bev"] > 0.0
    framed = run_episode(route, ExpertDriver(), EpisodeConfig(
        decision_every=2, time_cap_s=5.0, capture_frames=True, frame_every=1))
    assert len(framed.meta["frames"]) == framed.steps
    assert all(f["bev"].any() for f in framed.meta["frames"])
    ms = framed.meta["phase_ms_per_step"]  # the frames' BEVs are charged once, to "bev"
    assert 0.0 < ms["callbacks"] < ms["bev"]
