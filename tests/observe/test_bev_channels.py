"""BEV channel vocabulary and presets: lanes_ego_dir, motion, route, spec errors, benchmark.

Geometry on the fixture grid (lcs_sumo.testing.fixtures.build_grid_net: 2 lanes of 3.2 m each
way, no sidewalks): the northbound edge A0A1 has lanes at x = 1.6 and 4.8 m, the southbound
A1A0 at x = -1.6 and -4.8 m, both for y in 6.4 .. 89.6 m; junction A1 is at (0, 100); the
eastbound A1B1 leaves it along y = 98.4 and 95.2 m. An ego heading north at (1.6, 50) sees
world (x, y) at column 48 + 2 (x - 1.6), row 84 - 2 (y - 50).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from lcs_sumo.cli import main_guard
from lcs_sumo.core.driving import ObservationSpec
from lcs_sumo.core.errors import BevSpecError, UnknownNameError
from lcs_sumo.core.snapshot import Actors, EgoState, Snapshot
from lcs_sumo.observe import benchmark
from lcs_sumo.observe.bev import (BEV_CHANNELS, CHANNELS, DEFAULT_CHANNELS, OBSERVATION_PRESETS,
                                  BevRenderer, BevSpec)
from lcs_sumo.observe.static_map import HEADING_ZERO, encode_heading, load_static_map
from lcs_sumo.testing.fixtures import build_grid_net
from lcs_sumo.tools import observe_benchmark as benchmark_tool

NORTH, SOUTH, EAST, WEST = math.pi / 2, -math.pi / 2, 0.0, math.pi
EGO = (1.6, 50.0)


@pytest.fixture(scope="module")
def net(tmp_path_factory) -> str:
    return str(build_grid_net(tmp_path_factory.mktemp("bevch")))


def actors(*rows) -> Actors:
    """rows: (x, y, yaw, length, width, speed)."""
    if not rows:
        return Actors.empty()
    b = np.asarray(rows, dtype=np.float64)
    return Actors(tuple(f"a{i}" for i in range(len(b))), b[:, :2], b[:, 2], b[:, 3], b[:, 4],
                  b[:, 5])


def snap(x: float, y: float, yaw: float, vehicles=(), persons=()) -> Snapshot:
    return Snapshot(0.0, 0, EgoState(x, y, yaw, 5.0), 4.6, 1.8, "", 0.0, actors(*vehicles),
                    actors(*persons), ())


def pixel(spec: BevSpec, ego: tuple[float, float, float], xy: tuple[float, float]
          ) -> tuple[int, int]:
    """(row, col) of world point xy [m] for an ego pose (x, y, yaw)."""
    x, y, yaw = ego
    dx, dy = xy[0] - x, xy[1] - y
    fwd = math.cos(yaw) * dx + math.sin(yaw) * dy
    left = -math.sin(yaw) * dx + math.cos(yaw) * dy
    return (int(round(spec.ego_row - fwd / spec.m_per_px)),
            int(round(spec.ego_col - left / spec.m_per_px)))


# -- spec and presets -------------------------------------------------------------------------

def test_presets_and_default():
    assert OBSERVATION_PRESETS["v1"] == BEV_CHANNELS
    assert OBSERVATION_PRESETS["nav"] == DEFAULT_CHANNELS == (
        "drivable", "lane_lines", "lanes_ego_dir", "vehicles", "motion", "pedestrians",
        "tl_red", "tl_yellow", "tl_green", "ego")
    assert OBSERVATION_PRESETS["route"] == DEFAULT_CHANNELS + ("route",)
    assert BevSpec() == BevSpec.preset("nav") and BevSpec().shape == (10, 96, 96)
    assert BevSpec.preset("v1").shape == (8, 96, 96)
    assert BevSpec.preset("route", height_px=64, ego_row=50).shape == (11, 64, 96)
    assert {BevSpec.preset(n).preset_name for n in OBSERVATION_PRESETS} == set(OBSERVATION_PRESETS)
    assert BevSpec(channels=("ego", "drivable")).preset_name is None
    assert set(CHANNELS) == set(OBSERVATION_PRESETS["route"])
    with pytest.raises(TypeError):
        OBSERVATION_PRESETS["mine"] = ("ego",)  # type: ignore[index]


def test_from_observation_inverts_observation():
    for spec in [BevSpec.preset(n) for n in OBSERVATION_PRESETS] + [
            BevSpec(height_px=128, width_px=64, m_per_px=0.25, ego_row=100, ego_col=32,
                    channels=("motion", "ego", "lanes_ego_dir"))]:
        obs = spec.observation()
        back = BevSpec.from_observation(obs, ego_row=spec.ego_row, ego_col=spec.ego_col)
        assert back == spec and back.observation() == obs
    obs = ObservationSpec(BEV_CHANNELS, (96, 96), 0.5)
    assert BevSpec.from_observation(obs) == BevSpec.preset("v1")


def test_spec_errors_are_one_line():
    cases = [(dict(channels=("drivable", "lane_line")), BevSpecError,
              r"unknown BEV channel 'lane_line' \(did you mean 'lane_lines'\?\); expected one "
              r"of drivable, lane_lines, lanes_ego_dir"),
             (dict(channels=("ego", "vehicles", "ego")), BevSpecError,
              "expected each channel once, got ego repeated"),
             (dict(channels=()), BevSpecError, "expected at least one channel"),
             (dict(channels="ego"), BevSpecError, "expected channels as a tuple of names"),
             (dict(motion_horizon_s=0.0), BevSpecError, "expected a positive motion horizon")]
    for kwargs, cls, pattern in cases:
        with pytest.raises(cls, match=pattern) as err:
            BevSpec(**kwargs)
        assert "\n" not in str(err.value)
    with pytest.raises(UnknownNameError, match="unknown BEV preset 'navv'; did you mean 'nav'"):
        BevSpec.preset("navv")
    with pytest.raises(UnknownNameError, match="known: nav, route, v1"):
        BevSpec.preset("zzz")
    assert BevSpec(channels=["ego", "motion"]).channels == ("ego", "motion")


def test_renderer_draws_only_the_spec_channels(net):
    few = BevRenderer(net, BevSpec(channels=("motion", "ego")))
    full = BevRenderer(net, BevSpec.preset("route"))
    full.set_route(np.array([[1.6, 0.0], [1.6, 100.0]]))
    s = snap(*EGO, NORTH, vehicles=[(1.6, 60.0, EAST, 4.6, 1.8, 6.0)])
    a, b = few.render(s), full.render(s)
    assert a.shape == (2, 96, 96) and b.shape == (11, 96, 96)
    assert np.array_equal(a[0], b[full.spec.index("motion")]) and a[0].any()
    assert np.array_equal(a[1], b[full.spec.index("ego")]) and a[1].any()


# -- static heading layers --------------------------------------------------------------------

def test_static_heading_layers(net):
    smap = load_static_map(net, 0.5)
    assert smap.image.shape[2] == 4 and not smap.image.flags.writeable
    assert encode_heading(np.array([0.0, NORTH, WEST, SOUTH])).tolist() == [
        [255, HEADING_ZERO], [HEADING_ZERO, 255], [1, HEADING_ZERO], [HEADING_ZERO, 1]]

    def codes(x: float, y: float) -> list[int]:
        col, row = np.round(smap.world_to_px(np.array([x, y]))).astype(int)
        return smap.image[row, col, 2:].tolist()

    assert codes(1.6, 50.0) == codes(4.8, 30.0) == [HEADING_ZERO, 255]  # northbound
    assert codes(-1.6, 50.0) == codes(-4.8, 70.0) == [HEADING_ZERO, 1]  # southbound
    assert codes(50.0, -1.6) == [255, HEADING_ZERO]  # eastbound A0B0
    assert codes(50.0, 50.0) == [0, 0]  # off road
    assert codes(0.0, 100.0) == [0, 0]  # inside junction A1: internal lanes are not drawn


# -- lanes_ego_dir ----------------------------------------------------------------------------

def test_lanes_ego_dir_marks_own_side_only_and_flips_with_yaw(net):
    r = BevRenderer(net)
    k, d = r.spec.index("lanes_ego_dir"), r.spec.index("drivable")
    north = r.render(snap(*EGO, NORTH))
    south = r.render(snap(*EGO, SOUTH))
    for bev in (north, south):
        assert set(np.unique(bev[k])) == {0, 255}
        assert not (bev[k] & ~bev[d]).any()  # only on the drivable area
    rows = slice(30, 96)  # y from 77 to 44.5 m (north view) / 23 to 55.5 m (south view)
    # north: own lanes x = 0 .. 6.4 -> cols 44.8 .. 57.6; oncoming -> cols 32 .. 44.8
    assert north[k][rows, 46:57].all() and not north[k][rows, 30:44].any()
    assert north[d][rows, 33:44].all()  # the oncoming side is road, only not "own"
    assert not north[k][rows, 59:].any()
    # turned by 180 deg at the same point: the southbound lanes (cols 51.2 .. 64) are own
    assert south[k][rows, 53:63].all() and not south[k][rows, 38:50].any()


def test_lanes_ego_dir_90_degree_rule(net):
    r = BevRenderer(net)
    k = r.spec.index("lanes_ego_dir")
    own, oncoming = (4.8, 52.0), (-1.6, 52.0)  # centres of A0A1_0 and A1A0_1
    for yaw, own_set in ((NORTH + math.radians(80), True), (NORTH - math.radians(80), True),
                         (NORTH + math.radians(100), False), (NORTH - math.radians(100), False)):
        bev = r.render(snap(*EGO, yaw))[k]
        for xy, want in ((own, own_set), (oncoming, not own_set)):
            row, col = pixel(r.spec, (*EGO, yaw), xy)
            patch = bev[row - 1:row + 2, col - 1:col + 2]
            assert (patch.all() if want else not patch.any()), (math.degrees(yaw), xy)


def test_lanes_ego_dir_perpendicular_lanes_and_junction_stay_zero(net):
    r = BevRenderer(net)
    k, d = r.spec.index("lanes_ego_dir"), r.spec.index("drivable")
    pose = (1.6, 80.0, NORTH)
    bev = r.render(snap(*pose))
    for xy in ((20.0, 98.4), (15.0, 95.2), (0.0, 100.0)):  # eastbound A1B1; junction A1
        row, col = pixel(r.spec, pose, xy)
        assert bev[d][row, col] == 255 and not bev[k][row - 1:row + 2, col - 1:col + 2].any()
    row, col = pixel(r.spec, pose, (4.8, 85.0))  # own lane before the junction
    assert bev[k][row, col] == 255


# -- motion -----------------------------------------------------------------------------------

def _motion(r: BevRenderer, vehicles=(), persons=()) -> np.ndarray:
    return r.render(snap(*EGO, NORTH, vehicles=vehicles, persons=persons))[r.spec.index("motion")]


def test_motion_line_grows_with_speed(net):
    r = BevRenderer(net)
    lengths = []
    for speed in (2.0, 5.0, 10.0):
        m = _motion(r, vehicles=[(1.6, 60.0, EAST, 4.6, 1.8, speed)])  # centre at row 64 col 48
        rows, cols = np.nonzero(m)
        assert rows.min() >= 62 and rows.max() <= 66 and len(set(rows)) >= 2  # 2 px thick
        assert cols.min() == pytest.approx(48, abs=1)
        # speed x 1 s ahead of the box centre along its heading (east = right), 2 px per m
        assert cols.max() == pytest.approx(48 + 2 * speed, abs=1.5)
        lengths.append(np.ptp(cols))
    assert lengths[0] < lengths[1] < lengths[2]
    rows, cols = np.nonzero(_motion(r, vehicles=[(1.6, 60.0, NORTH, 4.6, 1.8, 8.0)]))
    assert rows.max() == pytest.approx(64, abs=1) and rows.min() == pytest.approx(48, abs=1)
    assert np.ptp(cols) <= 2  # heading up: a vertical line


def test_motion_absent_when_slow_and_drawn_for_persons(net):
    r = BevRenderer(net)
    for speed in (0.0, 0.4, 0.5):
        assert not _motion(r, vehicles=[(1.6, 60.0, EAST, 4.6, 1.8, speed)],
                           persons=[(-3.0, 55.0, WEST, 0.5, 0.5, speed)]).any()
    m = _motion(r, persons=[(-3.0, 55.0, WEST, 0.5, 0.5, 1.5)])  # centre at row 74, col 38.8
    rows, cols = np.nonzero(m)
    assert rows.min() >= 72 and rows.max() <= 76
    assert cols.max() == pytest.approx(39, abs=1) and cols.min() == pytest.approx(36, abs=1)
    both = _motion(r, vehicles=[(1.6, 60.0, EAST, 4.6, 1.8, 5.0),
                                (1.6, 70.0, EAST, 4.6, 1.8, 0.3)])
    assert both[62:67].any() and not both[40:60].any()  # only the moving one


# -- route ------------------------------------------------------------------------------------

def test_route_channel_draws_the_polyline(net):
    r = BevRenderer(net, BevSpec.preset("route"))
    k = r.spec.index("route")
    assert k == 10
    # two far points whose segment crosses the whole view
    r.set_route(np.array([[1.6, -500.0], [1.6, 500.0]]))
    line = r.render(snap(*EGO, NORTH))[k]
    assert line[:, 48].all()
    for row in (5, 50, 90):
        cols = np.nonzero(line[row])[0]
        assert len(cols) in (6, 7) and abs(cols.mean() - 48) <= 1.0  # 3.2 m wide
    # an L: north to y = 70 m (row 44), then east
    r.set_route([(1.6, 0.0), (1.6, 70.0), (20.0, 70.0)])
    line = r.render(snap(*EGO, NORTH))[k]
    assert line[50:96, 48].all() and line[44, 60:84].all()
    assert not line[:38].any() and not line[60:, 60:].any()
    r.set_route(np.array([[500.0, 500.0], [600.0, 500.0]]))
    assert not r.render(snap(*EGO, NORTH))[k].any()


def test_route_channel_needs_a_route(net):
    r = BevRenderer(net, BevSpec.preset("route"))
    with pytest.raises(BevSpecError, match=r"draws 'route' but no route is set; call "
                                           r"BevRenderer.set_route") as err:
        r.render(snap(*EGO, NORTH))
    assert "\n" not in str(err.value)
    r.set_route(np.array([[0.0, 0.0], [0.0, 10.0]]))
    r.render(snap(*EGO, NORTH))
    r.set_route(None)
    with pytest.raises(BevSpecError, match="no route is set"):
        r.render(snap(*EGO, NORTH))
    for bad in (np.zeros((1, 2)), np.zeros((5, 3)), np.array([[0.0, 0.0], [np.nan, 1.0]])):
        with pytest.raises(BevSpecError, match=r"expected a finite \(N >= 2, 2\) route"):
            r.set_route(bad)
    BevRenderer(net).render(snap(*EGO, NORTH))  # a spec without "route" needs none


# -- benchmark --------------------------------------------------------------------------------

def test_benchmark_times_each_preset(net, capsys):
    res = benchmark.bench_presets(net, ("v1", "nav", "route"), n_vehicles=20, frames=3)
    assert {k: len(v["channels"]) for k, v in res.items()} == {"v1": 8, "nav": 10, "route": 11}
    assert all(v["ms_per_frame_mean"] > 0 and v["vehicle_px_last_frame"] > 0
               for v in res.values())
    assert benchmark.bench_bev(net, n_vehicles=5, frames=2)["preset"] == "nav"
    assert main_guard(benchmark_tool.main, ["--net", net, "--frames", "2", "--vehicles", "5"]) == 0
    out = capsys.readouterr().out
    assert "v1 (8 ch)" in out and "nav (10 ch)" in out and "x v1)" in out
    assert main_guard(benchmark_tool.main, ["--net", net, "--preset", "nvv"]) == 2
    err = capsys.readouterr().err.strip()
    assert err == "error: unknown BEV preset 'nvv'; did you mean 'nav'?"
