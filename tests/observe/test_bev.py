"""BEV raster tests on a small netgenerate grid (built here, independent of the towns)."""

from __future__ import annotations

import math
import os
import subprocess
import sys

import numpy as np
import pytest

from lcs_sumo.core.errors import BevSpecError, NetworkError
from lcs_sumo.observe import (BEV_CHANNELS, DEFAULT_CHANNELS, BevRenderer, BevSpec,
                              load_static_map)
from lcs_sumo.core.snapshot import Actors, EgoState, Snapshot, StopLine

NORTH, EAST = math.pi / 2, 0.0
# netgenerate grid, 2 car lanes + sidewalk per direction: the northbound edge A0A1 has its
# left car lane at x = 1.6 m and its right one at 4.8 m, for y in 8.4 .. 89.6 m.
ON_ROAD = (1.6, 50.0)


@pytest.fixture(scope="module")
def net_path(tmp_path_factory) -> str:
    out = tmp_path_factory.mktemp("bevnet") / "grid.net.xml"
    exe = os.path.join(os.path.dirname(sys.executable), "netgenerate")
    subprocess.run([exe, "--grid", "--grid.number", "3", "--grid.length", "100",
                    "--default.lanenumber", "2", "--sidewalks.guess", "--tls.guess",
                    "-o", str(out)], check=True, capture_output=True)
    return str(out)


def actors(*boxes) -> Actors:
    """boxes: (x, y, yaw, length, width)."""
    if not boxes:
        return Actors.empty()
    b = np.asarray(boxes, dtype=np.float64)
    return Actors(tuple(f"a{i}" for i in range(len(b))), b[:, :2], b[:, 2], b[:, 3], b[:, 4],
                  np.zeros(len(b)))


def snap(x, y, yaw, vehicles=(), persons=(), stop_lines=()) -> Snapshot:
    return Snapshot(0.0, 0, EgoState(x, y, yaw, 5.0), 4.6, 1.8, "", 0.0, actors(*vehicles),
                    actors(*persons), tuple(stop_lines))


def rows_cols(layer: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    return np.nonzero(layer)


def test_spec_shape_dtype_channels(net_path):
    r = BevRenderer(net_path)
    assert r.spec.shape == (10, 96, 96) and r.spec.dtype == np.uint8
    assert r.spec.channels == DEFAULT_CHANNELS == BevSpec.preset("nav").channels
    v1 = BevRenderer(net_path, BevSpec.preset("v1"))
    assert v1.spec.shape == (8, 96, 96)
    assert v1.spec.channels == BEV_CHANNELS == ("drivable", "lane_lines", "vehicles",
                                                "pedestrians", "tl_red", "tl_yellow",
                                                "tl_green", "ego")
    for renderer in (r, v1):
        bev = renderer.render(snap(*ON_ROAD, NORTH))
        assert bev.shape == renderer.spec.shape and bev.dtype == np.uint8
        assert set(np.unique(bev)) == {0, 255}


def test_vehicle_ahead_and_left(net_path):
    r = BevRenderer(net_path)
    x, y = ON_ROAD
    veh = r.spec.index("vehicles")
    bev = r.render(snap(x, y, NORTH, vehicles=[(x, y + 10.0, NORTH, 4.0, 2.0)]))
    rows, cols = rows_cols(bev[veh])
    # 10 m ahead = 20 px above the ego row 84; the 4 m box spans rows 60..68
    assert rows.min() >= 59 and rows.max() <= 69 and abs(rows.mean() - 64) < 1.0
    assert abs(cols.mean() - 48) < 1.0
    # 5 m to the left of a north-heading ego is 5 m west
    bev = r.render(snap(x, y, NORTH, vehicles=[(x - 5.0, y, NORTH, 4.0, 2.0)]))
    rows, cols = rows_cols(bev[veh])
    assert abs(cols.mean() - 38) < 1.0 and abs(rows.mean() - 84) < 1.0
    # a box crossing in front (heading east) is wide, not tall, in a north-up view
    bev = r.render(snap(x, y, NORTH, vehicles=[(x, y + 10.0, EAST, 4.0, 2.0)]))
    rows, cols = rows_cols(bev[veh])
    assert np.ptp(cols) == pytest.approx(7, abs=1) and np.ptp(rows) == pytest.approx(3, abs=1)
    # the same world box, 5 m west, is 5 m behind an east-heading ego (row 94)
    bev = r.render(snap(x, y, EAST, vehicles=[(x - 5.0, y, NORTH, 4.0, 2.0)]))
    rows, cols = rows_cols(bev[veh])
    assert abs(rows.mean() - 94) < 1.0 and abs(cols.mean() - 48) < 1.0


def test_ego_box_at_rear_axle_pixel(net_path):
    r = BevRenderer(net_path)
    ego = r.render(snap(*ON_ROAD, 0.3))[r.spec.index("ego")]
    assert ego[84, 48] == 255
    bev = r.render(snap(*ON_ROAD, NORTH))[r.spec.index("ego")]
    rows, cols = rows_cols(bev)
    assert abs(cols.mean() - 48) < 0.6  # symmetric about the centre column
    # 4.6 m long, rear edge 0.95 m behind the rear axle: rows 84 - 7.3 .. 84 + 1.9
    assert rows.min() == pytest.approx(84 - 7, abs=1) and rows.max() == pytest.approx(86, abs=1)


def test_drivable_on_and_off_road(net_path):
    r = BevRenderer(net_path)
    d = r.spec.index("drivable")
    assert r.render(snap(*ON_ROAD, NORTH))[d][84, 48] == 255
    far = r.render(snap(1000.0, 1000.0, NORTH))
    assert not far[d].any() and not far[r.spec.index("lane_lines")].any()
    # between the grid roads (x = 50, y = 50) there is no drivable area under the ego
    assert r.render(snap(50.0, 50.0, NORTH))[d][84, 48] == 0


def test_rotation_north_vs_east(net_path):
    r = BevRenderer(net_path)
    d = r.spec.index("drivable")
    north = r.render(snap(*ON_ROAD, NORTH))[d]
    east = r.render(snap(*ON_ROAD, EAST))[d]
    # heading along the road: the column ahead of the ego is road up to the top edge
    assert north[0:85, 48].all()
    # heading east across it: the road is a horizontal band through the ego row and ahead
    # (12 .. 37 m east of the lane) is off-road
    assert east[84, :].all()
    assert not east[10:60, 48].any()
    band_n = np.nonzero(north[84, :])[0]  # cols covered by the road, north view
    band_e = np.nonzero(east[:, 48])[0]  # rows covered by the road, east view
    assert len(band_n) == pytest.approx(26, abs=2)  # 4 car lanes x 3.2 m = 25.6 px
    # the road spans x = -6.4 .. 6.4 m, the ego is at x = 1.6 m: north view -> cols 32 .. 57
    # (west = left); east view -> from 4.8 m ahead (row 74.4) to past the bottom edge
    assert band_n.min() == pytest.approx(32, abs=1) and band_n.max() == pytest.approx(57, abs=1)
    assert band_e.min() == pytest.approx(75, abs=1) and band_e.max() == 95


def test_road_ahead_on_east_road(net_path):
    r = BevRenderer(net_path)
    d = r.spec.index("drivable")
    # eastbound edge A0B0 runs along y < 0 from x = 8.4 to 91.6
    bev = r.render(snap(30.0, -1.6, EAST))[d]
    assert bev[0:85, 48].all()
    assert not bev[0:85, 5].any() and not bev[0:85, 90].any()  # 22 m to each side: off road


def test_stop_line_colours(net_path):
    r = BevRenderer(net_path)
    x, y = ON_ROAD
    seg = lambda dy: np.array([[x - 1.6, y + dy], [x + 1.6, y + dy]])  # noqa: E731
    lines = [StopLine("l", "v", "t", st, seg(dy)) for st, dy in
             (("r", 5.0), ("y", 10.0), ("G", 15.0), ("u", 20.0), ("O", 25.0))]
    bev = r.render(snap(x, y, NORTH, stop_lines=lines))
    red, yellow, green = (bev[r.spec.index(c)] for c in ("tl_red", "tl_yellow", "tl_green"))
    # dy ahead -> row 84 - 2 dy; 2 px thick lines
    assert set(np.nonzero(red)[0]) <= {73, 74, 75, 43, 44, 45}  # 'r' at 5 m, 'u' at 20 m
    assert red[73:76].any() and red[43:46].any()
    assert set(np.nonzero(yellow)[0]) <= {63, 64, 65} and yellow.any()
    assert set(np.nonzero(green)[0]) <= {53, 54, 55} and green.any()
    off_rows = slice(33, 36)  # 'O' (off) at 25 m is drawn nowhere
    assert not (red[off_rows].any() or yellow[off_rows].any() or green[off_rows].any())
    cols = np.nonzero(red[74])[0]
    assert cols.min() == pytest.approx(48 - 3, abs=1) and cols.max() == pytest.approx(51, abs=1)


def test_pedestrian_minimum_size(net_path):
    r = BevRenderer(net_path)
    x, y = ON_ROAD
    bev = r.render(snap(x, y, NORTH, persons=[(x + 3.0, y + 4.0, 0.0, 0.2, 0.2)]))
    ped = bev[r.spec.index("pedestrians")]
    rows, cols = rows_cols(ped)
    assert len(rows) >= 2
    assert abs(rows.mean() - 76) < 1.5 and abs(cols.mean() - 54) < 1.5


def test_static_map_built_once(net_path):
    a, b = BevRenderer(net_path), BevRenderer(net_path)
    assert a.static is b.static
    assert load_static_map(net_path, 0.5) is a.static
    assert not a.static.image.flags.writeable


def test_missing_net_raises(tmp_path):
    with pytest.raises(NetworkError, match="expected a SUMO .net.xml"):
        BevRenderer(tmp_path / "nope.net.xml")


def test_spec_validation():
    with pytest.raises(BevSpecError, match="expected the ego pixel inside"):
        BevSpec(ego_row=200)


def test_lane_lines_unbroken_under_rotation(net_path):
    r = BevRenderer(net_path)
    lines = r.render(snap(*ON_ROAD, NORTH + 0.05))[r.spec.index("lane_lines")]
    # the boundary between the two northbound lanes (x = 3.2 m, 1.6 m right of the ego, drifting
    # right by 0.05 rad x 37 m = 1.9 m up to row 10, short of the next junction) is
    # hit on every row ahead despite the nearest-neighbour rotation
    assert lines[10:85, 49:57].any(axis=1).all()
