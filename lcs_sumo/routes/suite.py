"""Route suites: SUMO route XML files with one ego vehicle (= one evaluation route) each.

Format (readable by sumolib and duarouter)::

    <routes>
      <vType id="ego" vClass="passenger" speedFactor="2"/>
      <vehicle id="<route_id>" type="ego" depart="0" [departLane="<int>"]>
        <route edges="e1 e2 ..."/>
        <param key="town" value="..."/>      <param key="scenario" value="..."/>
        <param key="density" value="light|medium|dense"/>  <param key="seed" value="<int>"/>
        <param key="split" value="train|eval"/>
        <param key="scenario_params" value='{"trigger_s": ...}'/>   (JSON, optional)
        <param key="net" value="path.net.xml"/>  (optional; relative to the suite file)
      </vehicle>
    </routes>

``departLane`` is the ego's start lane (0 = rightmost); without it the plan starts on the
rightmost passenger lane. Use :meth:`RouteSpec.plan` so the world and the suite statistics
plan the same lanes.
"""

from __future__ import annotations

import difflib
import json
import os
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from lcs_sumo.core.errors import RouteFileError

DENSITIES = ("light", "medium", "dense")
SPLITS = ("train", "eval")
SCENARIOS = ("none", "turn_left", "turn_right", "straight", "unprotected_left", "red_light",
             "lead_brake", "cut_in", "pedestrian_crossing", "highway_merge",
             "lane_change_turn_lane", "roundabout", "dense_traffic")
#: scenario_params keys each scenario needs (every scenario except "none" needs trigger_s)
SCENARIO_KEYS: dict[str, tuple[str, ...]] = {
    "lead_brake": ("trigger_s", "gap_m", "decel_mps2"),
    "cut_in": ("trigger_s", "side", "edge"),
    "pedestrian_crossing": ("trigger_s", "edge", "pos_m"),
    "red_light": ("trigger_s", "tls_id"),
}
_REQUIRED = ("town", "scenario", "density", "seed", "split")


@dataclass(frozen=True)
class RouteSpec:
    """One ego route of a suite. ``params`` = the decoded ``scenario_params`` JSON."""

    route_id: str
    town: str
    edges: tuple[str, ...]
    scenario: str
    density: str
    seed: int
    split: str
    params: dict = field(default_factory=dict, hash=False, compare=True)
    depart_lane: int | None = None
    net: str | None = None  # explicit network path (absolute once loaded)

    @property
    def net_path(self) -> Path:
        """The network file: explicit ``net`` param, else the town's committed network."""
        if self.net:
            return Path(self.net)
        from lcs_sumo.towns import town_net_path

        return Path(town_net_path(self.town))

    def plan(self, announce_m: float | None = None) -> Any:
        """The route's :class:`~lcs_sumo.routes.plan.RoutePlan` (start lane = ``depart_lane``)."""
        from lcs_sumo.routes.plan import ANNOUNCE_M, RoutePlan, load_net

        return RoutePlan.build(load_net(self.net_path), self.edges, start_lane=self.depart_lane,
                               announce_m=announce_m or ANNOUNCE_M)


def _bad(path: Path, vid: str, msg: str) -> RouteFileError:
    return RouteFileError(f"{path}: route '{vid}': {msg}")


def _resolve(name_or_path: str | os.PathLike) -> Path:
    from lcs_sumo.paths import routes_dir

    s = str(name_or_path)
    looks_like_path = s.endswith(".xml") or os.sep in s or "/" in s
    if looks_like_path:
        p = Path(s)
        if not p.is_file():
            raise RouteFileError(f"expected a route suite file, got missing path '{s}'")
        return p
    p = routes_dir() / f"{s}.rou.xml"
    if p.is_file():
        return p
    known = sorted(q.name[: -len(".rou.xml")] for q in routes_dir().glob("*.rou.xml"))
    close = difflib.get_close_matches(s, known, n=2)
    hint = f"; did you mean {' or '.join(repr(c) for c in close)}?" if close else \
        f"; known suites: {', '.join(known) or '(none)'}"
    raise RouteFileError(f"unknown route suite '{s}'{hint}")


def _parse_vehicle(path: Path, veh: ET.Element) -> RouteSpec:
    vid = veh.get("id") or ""
    if not vid:
        raise RouteFileError(f"{path}: expected an id on every <vehicle>, got none")
    routes = veh.findall("route")
    if len(routes) != 1 or not (routes[0].get("edges") or "").split():
        raise _bad(path, vid, "expected one embedded <route edges=...>, got "
                   f"{len(routes)} route elements")
    edges = tuple(routes[0].get("edges", "").split())
    params = {p.get("key"): p.get("value", "") for p in veh.findall("param")}
    missing = [k for k in _REQUIRED if k not in params]
    if missing:
        raise _bad(path, vid, f"missing param(s) {', '.join(missing)}")
    if params["density"] not in DENSITIES:
        raise _bad(path, vid, f"expected density in {DENSITIES}, got '{params['density']}'")
    if params["split"] not in SPLITS:
        raise _bad(path, vid, f"expected split in {SPLITS}, got '{params['split']}'")
    if params["scenario"] not in SCENARIOS:
        close = difflib.get_close_matches(params["scenario"], SCENARIOS, n=1)
        hint = f" (did you mean '{close[0]}'?)" if close else ""
        raise _bad(path, vid, f"unknown scenario '{params['scenario']}'{hint}")
    try:
        seed = int(params["seed"])
    except ValueError:
        raise _bad(path, vid, f"expected an integer seed, got '{params['seed']}'") from None
    try:
        sp = json.loads(params.get("scenario_params") or "{}")
    except json.JSONDecodeError as exc:
        raise _bad(path, vid, f"scenario_params is not JSON ({exc.msg})") from None
    if not isinstance(sp, dict):
        raise _bad(path, vid, f"expected scenario_params as a JSON object, got {type(sp).__name__}")
    need = SCENARIO_KEYS.get(params["scenario"], ("trigger_s",) if params["scenario"] != "none"
                             else ())
    lack = [k for k in need if k not in sp]
    if lack:
        raise _bad(path, vid, f"scenario '{params['scenario']}' needs scenario_params "
                   f"{', '.join(lack)}")
    lane = veh.get("departLane")
    if lane is not None and not lane.isdigit():
        raise _bad(path, vid, f"expected an integer departLane, got '{lane}'")
    net = params.get("net") or None
    if net and not os.path.isabs(net):
        net = str((path.parent / net).resolve())
    return RouteSpec(vid, params["town"], edges, params["scenario"], params["density"], seed,
                     params["split"], sp, int(lane) if lane is not None else None, net)


def load_suite(name_or_path: str | os.PathLike) -> list[RouteSpec]:
    """Routes of a suite given by name (``routes/<name>.rou.xml``) or by file path."""
    path = _resolve(name_or_path)
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError as exc:
        raise RouteFileError(f"{path}: malformed XML ({exc})") from None
    except OSError as exc:
        raise RouteFileError(f"{path}: cannot read ({exc.strerror})") from None
    if root.tag != "routes":
        raise RouteFileError(f"{path}: expected a <routes> root element, got <{root.tag}>")
    vehicles = root.findall("vehicle")
    if not vehicles:
        raise RouteFileError(f"{path}: expected at least one <vehicle>, got none")
    specs = [_parse_vehicle(path, v) for v in vehicles]
    seen: set[str] = set()
    for s in specs:
        if s.route_id in seen:
            raise RouteFileError(f"{path}: duplicate route id '{s.route_id}'")
        seen.add(s.route_id)
    return specs


def check_routes(routes: list[RouteSpec], source: str | os.PathLike = "") -> None:
    """Plan every route on its network (cheap: ~1 ms a route), so a route whose town, network
    or edges are wrong fails with one line before any simulation starts."""
    from lcs_sumo.core.errors import LcsError

    where = f"{source}: " if str(source) else ""
    for r in routes:
        try:
            r.plan()
        except LcsError as exc:
            net = r.net or f"town '{r.town}'"
            raise RouteFileError(f"{where}route '{r.route_id}' cannot be planned on {net}: "
                                 f"{exc}") from None


def write_suite(routes: list[RouteSpec], path: str | os.PathLike, header: str = "") -> Path:
    """Write routes as a suite file; ``header`` becomes an XML comment at the top."""
    path = Path(path)
    root = ET.Element("routes")
    ET.SubElement(root, "vType", id="ego", vClass="passenger", speedFactor="2")
    for r in routes:
        attrs = {"id": r.route_id, "type": "ego", "depart": "0"}
        if r.depart_lane is not None:
            attrs["departLane"] = str(r.depart_lane)
        veh = ET.SubElement(root, "vehicle", attrs)
        ET.SubElement(veh, "route", edges=" ".join(r.edges))
        vals = [("town", r.town), ("scenario", r.scenario), ("density", r.density),
                ("seed", str(r.seed)), ("split", r.split)]
        if r.params:
            vals.append(("scenario_params", json.dumps(r.params, sort_keys=True)))
        if r.net:
            net = r.net
            if os.path.isabs(net):  # relative when beside/below the suite file
                rel = os.path.relpath(net, path.resolve().parent)
                net = net if rel.startswith("..") else rel
            vals.append(("net", net))
        for k, v in vals:
            ET.SubElement(veh, "param", key=k, value=v)
    ET.indent(root)
    text = ET.tostring(root, encoding="unicode")
    head = "".join(f"<!-- {line.replace('--', '- -')} -->\n"  # "--" is illegal in comments
                   for line in header.splitlines() if line.strip())
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(path.suffix + ".tmp")
    tmp.write_text('<?xml version="1.0" encoding="UTF-8"?>\n' + head + text + "\n")
    os.replace(tmp, path)
    return path
