"""The core layer: one error hierarchy, the import layering, shared geometry and registries."""

from __future__ import annotations

import ast
import math
from pathlib import Path

import numpy as np
import pytest

import lcs_sumo
from lcs_sumo.core import errors
from lcs_sumo.core.driving import ObservationSpec
from lcs_sumo.core.geometry import box_centre_xy, ego_to_world, front_bumper_xy, world_to_ego
from lcs_sumo.core.projection import RouteProjector
from lcs_sumo.core.registry import Registry
from lcs_sumo.core.snapshot import EgoState
from lcs_sumo.core.vehicle import EGO_VEHICLE, VehicleSpec

PACKAGE = Path(lcs_sumo.__file__).resolve().parent


def _modules() -> dict[str, ast.Module]:
    out = {}
    for path in PACKAGE.rglob("*.py"):
        rel = path.relative_to(PACKAGE.parent).with_suffix("")
        name = ".".join(rel.parts[:-1] if rel.name == "__init__" else rel.parts)
        out[name] = ast.parse(path.read_text(encoding="utf-8"))
    return out


def _imports(modules: dict[str, ast.Module]) -> dict[str, set[str]]:
    """Module -> the package modules it imports (anywhere in it), ``from pkg import sub``
    resolved to the submodule."""
    graph: dict[str, set[str]] = {m: set() for m in modules}
    for name, tree in modules.items():
        for node in ast.walk(tree):
            if isinstance(node, ast.ImportFrom) and node.module and node.level == 0 \
                    and node.module.split(".")[0] == "lcs_sumo":
                for alias in node.names:
                    sub = f"{node.module}.{alias.name}"
                    target = sub if sub in modules else node.module
                    if target != "lcs_sumo" and target != name:
                        graph[name].add(target)
            elif isinstance(node, ast.Import):
                for alias in node.names:
                    if alias.name.startswith("lcs_sumo.") and alias.name in modules:
                        graph[name].add(alias.name)
    return graph


def test_every_error_class_is_defined_in_core_errors():
    defined_elsewhere = []
    for name, tree in _modules().items():
        if name == "lcs_sumo.core.errors":
            continue
        for node in ast.walk(tree):
            if isinstance(node, ast.ClassDef) and node.name.endswith("Error"):
                defined_elsewhere.append(f"{name}.{node.name}")
    assert defined_elsewhere == []
    classes = [v for v in vars(errors).values() if isinstance(v, type) and issubclass(v, Exception)]
    assert all(issubclass(c, errors.LcsError) for c in classes if c.__module__ == errors.__name__)


def test_core_imports_nothing_above_it():
    graph = _imports(_modules())
    upward = {m: sorted(d for d in deps if not d.startswith("lcs_sumo.core"))
              for m, deps in graph.items() if m.startswith("lcs_sumo.core")}
    assert {m: d for m, d in upward.items() if d} == {}


def test_package_import_graph_has_no_circle():
    graph = _imports(_modules())
    package = {m: {d.split(".")[1] for d in deps} - {m.split(".")[1] if "." in m else ""}
               for m, deps in graph.items() if m.count(".") >= 1}
    edges: dict[str, set[str]] = {}
    for m, deps in package.items():
        edges.setdefault(m.split(".")[1], set()).update(deps)
    # a package-level cycle (a -> b -> ... -> a) means two layers depend on each other
    state: dict[str, int] = {}

    def visit(node: str, path: list[str]) -> None:
        state[node] = 1
        for nxt in sorted(edges.get(node, ())):
            if state.get(nxt) == 1:
                raise AssertionError(f"import circle: {' -> '.join(path + [nxt])}")
            if nxt not in state:
                visit(nxt, path + [nxt])
        state[node] = 2

    for start in sorted(edges):
        if start not in state:
            visit(start, [start])


def test_vehicle_spec_and_bumper_geometry():
    car = VehicleSpec(length_m=4.0, width_m=1.8, wheelbase_m=2.5, front_overhang_m=0.8)
    assert car.rear_to_front_m == pytest.approx(3.3) and car.rear_overhang_m == pytest.approx(0.7)
    assert car.rear_to_centre_m == pytest.approx(1.3)
    state = EgoState(10.0, 5.0, math.pi / 2, 0.0)  # heading north
    assert front_bumper_xy(state, car) == pytest.approx((10.0, 8.3))
    assert box_centre_xy(state, car) == pytest.approx((10.0, 6.3))
    assert EGO_VEHICLE == VehicleSpec()
    with pytest.raises(errors.ConfigValueError, match="expected width_m > 0"):
        VehicleSpec(width_m=-1.0)


def test_frames_round_trip():
    pts = np.array([[3.0, 4.0], [-2.0, 7.5]])
    ego = world_to_ego(pts, 1.0, -2.0, 0.9)
    assert ego_to_world(ego, 1.0, -2.0, 0.9) == pytest.approx(pts)


def test_route_projector_window_and_global_search():
    s = np.arange(0.0, 201.0)
    poly = np.stack([s, np.zeros_like(s)], axis=1)  # along +x, 1 m apart
    proj = RouteProjector(poly, s)
    s_m, d_m, i = proj.project((150.3, 2.0), index_hint=148)
    assert (s_m, d_m, i) == (pytest.approx(150.3), pytest.approx(2.0), 150)
    # far from the hint: the windowed match is 8+ m off, so the global search wins
    s_far, d_far, _ = proj.project((20.0, 0.5), index_hint=148)
    assert s_far == pytest.approx(20.0) and d_far == pytest.approx(0.5)
    assert proj.project_global((20.0, 0.5))[:2] == (pytest.approx(20.0), pytest.approx(0.5))
    with pytest.raises(ValueError, match="expected polyline"):
        RouteProjector(poly[:1], s[:1])


def test_registry_suggests_the_nearest_name_and_imports_lazily():
    reg = Registry("thing", {"alpha": "math:sqrt", "beta": None})
    assert reg.names() == ["alpha", "beta"] and "alpha" in reg
    assert reg.get("alpha") is math.sqrt and reg.get("beta") is None
    with pytest.raises(errors.UnknownNameError, match="did you mean 'alpha'"):
        reg.get("alpah")
    broken = Registry("thing", {"x": "no_such_module_here:attr"})
    assert broken.check("x") == "x"  # nothing imported by a check
    with pytest.raises(errors.LcsError, match="cannot import"):
        broken.get("x")


def test_observation_spec_describes_itself():
    spec = ObservationSpec(("a", "b"), (32, 16), 0.25)
    assert spec.bev_shape == (2, 32, 16)
    assert spec.describe() == "bev 2x32x16 @ 0.25 m/px + speed + command"
