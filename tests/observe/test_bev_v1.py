"""The "v1" BEV preset renders byte-identical frames to the 8-channel renderer that produced
the old checkpoints' training data.

tests/golden/bev_v1_snapshots.json holds 12 snapshots recorded on real SUMO (the expert on
smoke and town_all routes, dense traffic, seven towns: vehicles, a person, every signal
colour, rotated poses) and the sha256 of the 8-channel frame that renderer drew from each.

    PYTHONPATH=. python tests/observe/test_bev_v1.py --update   # rewrite the hashes (rebuilt towns)
"""

from __future__ import annotations

import hashlib
import json
import sys
from pathlib import Path

import numpy as np
import pytest

from lcs_sumo.core.snapshot import Actors, EgoState, Snapshot, StopLine
from lcs_sumo.observe.bev import BEV_CHANNELS, BevRenderer, BevSpec
from lcs_sumo.towns import town_net_path

GOLDEN = Path(__file__).resolve().parents[1] / "golden" / "bev_v1_snapshots.json"


def _actors(a: dict) -> Actors:
    if not a["ids"]:
        return Actors.empty()
    return Actors(tuple(a["ids"]), np.asarray(a["xy_m"], dtype=np.float64).reshape(-1, 2),
                  *(np.asarray(a[k], dtype=np.float64)
                    for k in ("yaw_rad", "length_m", "width_m", "speed_mps")))


def _snapshot(f: dict) -> Snapshot:
    lines = tuple(StopLine(s["lane_id"], s["via_lane_id"], s["to_lane_id"], s["state"],
                           np.asarray(s["xy_m"], dtype=np.float64)) for s in f["stop_lines"])
    return Snapshot(0.05 * f["step"], f["step"], EgoState(*f["ego"]), f["ego_length_m"],
                    f["ego_width_m"], "", 0.0, _actors(f["vehicles"]), _actors(f["persons"]),
                    lines)


def _sha(bev: np.ndarray) -> str:
    return hashlib.sha256(np.ascontiguousarray(bev).tobytes()).hexdigest()


@pytest.fixture(scope="module")
def golden() -> dict:
    data = json.loads(GOLDEN.read_text())
    for town, sha in data["net_sha256"].items():
        have = hashlib.sha256(town_net_path(town).read_bytes()).hexdigest()
        assert have == sha, (f"networks/{town}.net.xml differs from the one the goldens were "
                             f"drawn on; check the v1 frames and run this file with --update")
    return data


def test_golden_covers_every_channel(golden):
    frames = golden["frames"]
    assert len(frames) >= 10 and len({f["town"] for f in frames}) >= 6
    lit = np.array([f["v1_nonzero"] for f in frames]) > 0
    assert lit.any(axis=0).all(), "every v1 channel is drawn in some golden frame"


def test_v1_preset_is_byte_identical_to_the_recorded_frames(golden):
    renderers: dict[str, BevRenderer] = {}
    for f in golden["frames"]:
        r = renderers.setdefault(f["town"], BevRenderer(town_net_path(f["town"]),
                                                         BevSpec.preset("v1")))
        bev = r.render(_snapshot(f))
        assert bev.shape == (8, 96, 96) and bev.dtype == np.uint8
        counts = [int(np.count_nonzero(c)) for c in bev]
        assert (_sha(bev), counts) == (f["v1_sha256"], f["v1_nonzero"]), (
            f"{f['route']} step {f['step']}: the v1 frame differs from the recorded one "
            f"(pixels per channel {counts}, recorded {f['v1_nonzero']})")


def test_shared_channels_equal_across_presets(golden):
    """A channel's pixels do not depend on which other channels the spec asks for."""
    by_town: dict[str, tuple[BevRenderer, ...]] = {}
    subset = ("ego", "tl_green", "vehicles", "drivable")
    for f in golden["frames"]:
        net = town_net_path(f["town"])
        v1, nav, few = by_town.setdefault(f["town"], (
            BevRenderer(net, BevSpec.preset("v1")), BevRenderer(net, BevSpec.preset("nav")),
            BevRenderer(net, BevSpec(channels=subset))))
        snap = _snapshot(f)
        a, b, c = v1.render(snap), nav.render(snap), few.render(snap)
        for name in BEV_CHANNELS:
            assert np.array_equal(a[v1.spec.index(name)], b[nav.spec.index(name)]), name
        assert c.shape == (4, 96, 96)
        for k, name in enumerate(subset):
            assert np.array_equal(c[k], a[v1.spec.index(name)]), name


def _update() -> None:
    data = json.loads(GOLDEN.read_text())
    data["net_sha256"] = {t: hashlib.sha256(town_net_path(t).read_bytes()).hexdigest()
                          for t in data["net_sha256"]}
    for f in data["frames"]:
        bev = BevRenderer(town_net_path(f["town"]), BevSpec.preset("v1")).render(_snapshot(f))
        f["v1_sha256"], f["v1_nonzero"] = _sha(bev), [int(np.count_nonzero(c)) for c in bev]
    GOLDEN.write_text(json.dumps(data, indent=1) + "\n")


if __name__ == "__main__":
    if sys.argv[1:] != ["--update"]:
        sys.exit("usage: python tests/observe/test_bev_v1.py --update")
    _update()
