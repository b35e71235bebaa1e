"""Data collection CLI: manifest and shard shapes, resume, determinism, bad input."""

from __future__ import annotations

import json

import numpy as np
import pytest

from lcs_sumo.cli import main_guard
from lcs_sumo.collect import MANIFEST, main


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
    assert m["bev_shape"] == [8, 96, 96] and len(m["bev_channels"]) == 8
    assert len(m["done_routes"]) == 2 and len(m["shards"]) == 2
    assert m["config"]["every"] == 5
    for sh in m["shards"]:
        a = arrays[sh["file"]]
        n = sh["n"]
        assert n > 10
        assert hashlib.sha256((collected / sh["file"]).read_bytes()).hexdigest() == sh["sha256"]
        assert a["bev"].shape == (n, 8, 96, 96) and a["bev"].dtype == np.uint8
        assert a["speed"].shape == (n,) and a["speed"].dtype == np.float32
        assert a["command"].shape == (n,) and a["command"].dtype == np.int64
        assert a["path"].shape == (n, 20, 2) and a["path"].dtype == np.float32
        assert a["speed_wps"].shape == (n, 10, 2) and a["speed_wps"].dtype == np.float32
        assert set(a["route_id"]) == set(sh["routes"]) and a["town"].shape == (n,)
        assert set(np.unique(a["command"])) <= set(range(1, 7))
        # labels are plausible: path ahead of the ego, 1 m apart, BEV has the ego drawn
        assert np.all(np.abs(np.linalg.norm(np.diff(a["path"], axis=1), axis=2) - 1.0) < 0.05)
        assert np.median(a["path"][:, -1, 0]) > 15.0
        assert a["bev"][:, 7].any(axis=(1, 2)).all()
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
    from lcs_sumo.collect import collect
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
