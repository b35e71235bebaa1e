"""Writes highway_town's plain-XML sources (run once by hand; the XML is what builds).

A dual three-lane motorway (800 m) between two local loop roads. Each carriageway has an
off-ramp with a 70 m deceleration lane (its lane 0 leads only to the ramp) and, after it, an
on-ramp merging into a 140 m acceleration lane that ends (ramp traffic must change left).
The westbound half is the eastbound half rotated 180 degrees about (400, 0).
"""

from pathlib import Path

HERE = Path(__file__).parent
HWY, RAMP, LOCAL = 27.78, 16.67, 13.89  # speeds [m/s]

# south half: nodes (x, y) [m]; the north half is the point reflection through (400, 0)
NODES = {
    "SWc": (0, -120), "S1": (200, -120), "Soff": (400, -120), "Son": (470, -120),
    "S2": (620, -120), "SEc": (800, -120), "S1x": (200, -220), "S2x": (620, -220),
    "WS": (0, -40), "WN": (0, 40),
    "E0": (100, -3), "E1": (260, -3), "Ed": (330, -3), "E2": (560, -3), "E3": (700, -3),
}
# (from, to, lanes, speed, priority, shape or None, two_way)
EDGES = [
    ("SWc", "S1", 1, LOCAL, 3, None, True), ("S1", "Soff", 1, LOCAL, 3, None, True),
    ("Soff", "Son", 1, LOCAL, 3, None, True), ("Son", "S2", 1, LOCAL, 3, None, True),
    ("S2", "SEc", 1, LOCAL, 3, None, True), ("S1", "S1x", 1, LOCAL, 2, None, True),
    ("S2", "S2x", 1, LOCAL, 2, None, True), ("SWc", "WS", 1, LOCAL, 3, None, True),
    ("WS", "WN", 1, LOCAL, 3, None, True), ("WN", "NWc", 1, LOCAL, 3, None, True),
    ("WS", "E0", 3, LOCAL + 2.78, 6, [(0, -40), (20, -25), (45, -10), (75, -4), (100, -3)], False),
    ("E0", "E1", 3, HWY, 10, None, False),
    ("E1", "Ed", 4, HWY, 10, None, False),
    ("Ed", "E2", 3, HWY, 10, None, False),
    ("E2", "E3", 4, HWY, 10, None, False),
    ("E3", "ES", 3, LOCAL + 2.78, 6, [(700, -3), (740, -4), (770, -12), (790, -25), (800, -40)], False),
    ("Ed", "Soff", 1, RAMP, 5, [(332, -15), (355, -20), (375, -32), (390, -55), (398, -85), (400, -120)], False),
    ("Son", "E2", 1, RAMP, 5, [(470, -120), (473, -85), (483, -55), (500, -32), (525, -18), (558, -13.5)], False),
]
# explicit lane mappings (from, to, [(fromLane, toLane), ...]); lane 0 is the rightmost
CONNECTIONS = [
    ("E0_E1", "E1_Ed", [(0, 0), (0, 1), (1, 2), (2, 3)]),  # deceleration lane opens
    ("E1_Ed", "Ed_Soff", [(0, 0)]),  # deceleration lane leads only to the off-ramp
    ("E1_Ed", "Ed_E2", [(1, 0), (2, 1), (3, 2)]),
    ("Ed_E2", "E2_E3", [(0, 1), (1, 2), (2, 3)]),
    ("Son_E2", "E2_E3", [(0, 0)]),  # on-ramp merges into the acceleration lane
    ("E2_E3", "E3_ES", [(1, 0), (2, 1), (3, 2)]),  # acceleration lane 0 ends: change left
]


def rot(name: str) -> str:
    """Name of the point-reflected counterpart (south <-> north, east <-> west)."""
    table = {"SWc": "NEc", "SEc": "NWc", "WS": "EN", "WN": "ES"}
    inverse = {v: k for k, v in table.items()}
    if name in table:
        return table[name]
    if name in inverse:
        return inverse[name]
    if name.startswith("S"):
        return "N" + name[1:]
    if name.startswith("E"):
        return "W" + name[1:]
    raise ValueError(name)


def reflect(p: tuple[float, float]) -> tuple[float, float]:
    return 800 - p[0], -p[1]


def fmt(shape: list[tuple[float, float]]) -> str:
    return " ".join(f"{x:g},{y:g}" for x, y in shape)


def main() -> None:
    nodes = dict(NODES)
    nodes.update({rot(n): reflect(p) for n, p in NODES.items()})
    lines = ["<nodes>"] + [f'    <node id="{n}" x="{x:g}" y="{y:g}"/>' for n, (x, y) in nodes.items()] + ["</nodes>"]
    (HERE / "town.nod.xml").write_text("\n".join(lines) + "\n")

    edges = ["<edges>"]
    for half in (False, True):
        for a, b, lanes, speed, prio, shape, two_way in EDGES:
            if half:
                a, b, shape = rot(a), rot(b), [reflect(p) for p in shape] if shape else None
            pairs = [(a, b, shape)] + ([(b, a, shape[::-1] if shape else None)] if two_way else [])
            for u, v, shp in pairs:
                extra = f' shape="{fmt(shp)}"' if shp else ""
                edges.append(f'    <edge id="{u}_{v}" from="{u}" to="{v}" numLanes="{lanes}" speed="{speed:.2f}" priority="{prio}"{extra}/>')
    edges.append("</edges>")
    (HERE / "town.edg.xml").write_text("\n".join(edges) + "\n")

    cons = ["<connections>"]
    for half in (False, True):
        for frm, to, lanes in CONNECTIONS:
            if half:
                frm = "_".join(rot(p) for p in frm.split("_"))
                to = "_".join(rot(p) for p in to.split("_"))
            cons += [f'    <connection from="{frm}" to="{to}" fromLane="{i}" toLane="{j}"/>' for i, j in lanes]
    cons.append("</connections>")
    (HERE / "town.con.xml").write_text("\n".join(cons) + "\n")


if __name__ == "__main__":
    main()
