"""Route suites: loading errors, committed suites, generation on a built network."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from lcs_sumo.core.commands import COMMANDS, Command
from lcs_sumo.core.errors import RouteFileError
from lcs_sumo.paths import routes_dir
from lcs_sumo.routes import netinfo
from lcs_sumo.routes.generate import generate_routes
from lcs_sumo.routes.plan import load_net
from lcs_sumo.routes.suite import RouteSpec, load_suite, write_suite
from lcs_sumo.routes.summary import summarize

BIN = os.path.dirname(sys.executable)
SUITES = sorted(p.name[: -len(".rou.xml")] for p in routes_dir().glob("*.rou.xml"))


def _cli(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "lcs_sumo.routes", *args], capture_output=True,
                          text=True, timeout=120)


def test_unknown_suite_suggests():
    with pytest.raises(RouteFileError, match="did you mean 'smoke'"):
        load_suite("smok")


def test_malformed_and_incomplete_files(tmp_path):
    bad = tmp_path / "bad.rou.xml"
    bad.write_text("<routes><vehicle id='a'>")
    with pytest.raises(RouteFileError, match="malformed XML"):
        load_suite(bad)
    r = subprocess.run([sys.executable, "-m", "lcs_sumo.routes", "summary", "--routes", str(bad)],
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1
    assert "Traceback" not in r.stderr and "malformed" in r.stderr
    missing = tmp_path / "missing.rou.xml"
    missing.write_text('<routes><vehicle id="a" depart="0"><route edges="x y"/>'
                       '<param key="town" value="t"/></vehicle></routes>')
    with pytest.raises(RouteFileError, match="missing param.*scenario"):
        load_suite(missing)
    spec = RouteSpec("a", "t", ("x",), "lead_brake", "light", 1, "eval", {"trigger_s": 1.0})
    write_suite([spec], tmp_path / "lb.rou.xml")
    with pytest.raises(RouteFileError, match="needs scenario_params gap_m"):
        load_suite(tmp_path / "lb.rou.xml")
    spec = RouteSpec("a", "t", ("x",), "none", "heavy", 1, "eval")
    write_suite([spec], tmp_path / "d.rou.xml")
    with pytest.raises(RouteFileError, match="expected density"):
        load_suite(tmp_path / "d.rou.xml")
    assert _cli("summary", "--routes", "nosuch").returncode == 2


def test_suites_exist():
    assert {"smoke", "town_all", "train"} <= set(SUITES)


@pytest.mark.parametrize("name", SUITES)
def test_every_route_drivable(name):
    routes = load_suite(name)
    for r in routes:
        net = load_net(r.net_path)
        for eid in r.edges:
            assert net.hasEdge(eid), (r.route_id, eid)
            assert netinfo.passenger_lanes(net.getEdge(eid)), (r.route_id, eid)
        for a, b in zip(r.edges, r.edges[1:]):
            assert netinfo.connections_to(net.getEdge(a), net.getEdge(b)), (r.route_id, a, b)
        plan = r.plan()
        assert 100.0 <= plan.length_m <= 600.0, r.route_id
        assert any(e.command is not Command.LANEFOLLOW for e in plan.events), r.route_id
        assert r.split == ("train" if name.startswith("train") else "eval")


def test_town_all_thresholds():
    s = summarize(load_suite("town_all"))
    assert s["routes"] >= 220 and len(s["towns"]) >= 6
    assert all(s["commands"][c.name] >= 40 for c in COMMANDS), s["commands"]
    assert 180.0 <= s["length_m"]["median"] <= 260.0
    assert s["length_m"]["min"] >= 100.0 and s["length_m"]["max"] <= 600.0


def test_smoke_is_small():
    routes = load_suite("smoke")
    assert 1 <= len(routes) <= 6 and 2 <= len({r.town for r in routes}) <= 3
    assert all(r.density == "light" and 100.0 <= r.plan().length_m <= 180.0 for r in routes)


def test_train_disjoint_from_eval():
    from lcs_sumo.towns import is_held_out

    train = [r for n in SUITES if n.startswith("train") for r in load_suite(n)]
    evals = [r for n in SUITES if not n.startswith("train") for r in load_suite(n)]
    assert len(train) >= 250
    assert not {r.route_id for r in train} & {r.route_id for r in evals}
    assert not {r.edges for r in train} & {r.edges for r in evals}
    assert not any(is_held_out(r.town) for r in train)


@pytest.fixture(scope="module")
def grid_net(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("gen") / "g.net.xml"
    subprocess.run([os.path.join(BIN, "netgenerate"), "--grid", "--grid.number", "4",
                    "--grid.length", "120", "--default.lanenumber", "2", "--turn-lanes", "1",
                    "--turn-lanes.length", "30", "--tls.guess", "--no-turnarounds",
                    "--sidewalks.guess", "--crossings.guess", "-o", str(out)],
                   check=True, capture_output=True)
    return out


def test_generate_deterministic_and_valid(grid_net, tmp_path):
    a = generate_routes(grid_net, 12, seed=3, keep_net=True)
    b = generate_routes(grid_net, 12, seed=3, keep_net=True)
    c = generate_routes(grid_net, 12, seed=4, keep_net=True)
    assert a == b and a != c
    net = load_net(grid_net)
    for r in a:
        plan = r.plan()
        assert 100.0 <= plan.length_m <= 600.0
        assert any(e.command is not Command.LANEFOLLOW for e in plan.events)
        assert all(net.getEdge(e).getLane(0).allows("pedestrian") is False
                   or len(net.getEdge(e).getLanes()) > 1 for e in r.edges)
        assert "trigger_s" in r.params
    path = write_suite(a, tmp_path / "gen.rou.xml")
    assert load_suite(path) == a
    out = subprocess.run([os.path.join(BIN, "duarouter"), "-n", str(grid_net), "--route-files",
                          str(path), "-o", str(tmp_path / "dua.rou.xml")],
                         capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr


def test_cli_generate_and_summary(grid_net, tmp_path):
    out = tmp_path / "cli.rou.xml"
    r = _cli("generate", "--net", str(grid_net), "--n", "5", "--seed", "1", "--out", str(out))
    assert r.returncode == 0, r.stderr
    assert "seed=1" in out.read_text().splitlines()[1]  # the options are recorded
    r = _cli("summary", "--routes", str(out), "--json")
    import json

    s = json.loads(r.stdout)
    assert set(s) == {"routes", "towns", "commands", "length_m", "scenarios", "splits",
                      "routes_with_conflict", "conflict_events", "control_events"}
    assert s["routes"] == 5 and set(s["commands"]) == {c.name for c in COMMANDS}
    # a network with no manoeuvre prior: every decision event is a control event
    assert s["routes_with_conflict"] == 0 and sum(s["conflict_events"].values()) == 0
    # (the grid has no roundabout, whose exits would be neither)
    assert s["control_events"] == {k: s["commands"][k] for k in ("LEFT", "RIGHT", "STRAIGHT")}
    assert _cli("generate", "--net", str(tmp_path / "none.net.xml"), "--n", "2", "--out",
                str(out)).returncode == 2
