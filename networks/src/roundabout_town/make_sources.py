"""Writes roundabout_town's plain-XML sources (run once by hand; the XML is what builds).

Five-arm roundabout (radius 32 m) in the middle of a 450 m square of priority streets, one
4-way priority crossroads in the south-west quarter and T-junctions where arms meet streets.
"""

import math
from pathlib import Path

HERE = Path(__file__).parent
C, R = (250.0, 250.0), 32.0
RING = {"rE": 0, "rNE": 45, "rN": 90, "rW": 180, "rS": 270}  # ring node -> angle [deg]
NODES = {
    "N": (250, 450), "NE": (420, 420), "E": (450, 250), "S": (250, 60), "W": (60, 250),
    "NW": (60, 450), "SE": (450, 60), "SW": (60, 60), "NWx": (60, 540), "SEx": (540, 60),
    "Wm": (60, 150), "Sm": (150, 60), "Q": (150, 150), "aW": (150, 250), "aS": (250, 150),
}
# two-way streets: (a, b, priority, speed [m/s])
STREETS = [
    ("W", "NW", 3, 13.89), ("NW", "N", 3, 13.89), ("N", "NE", 3, 13.89), ("NE", "E", 3, 13.89),
    ("E", "SE", 3, 13.89), ("SE", "Sm", 3, 13.89), ("Sm", "S", 3, 13.89), ("S", "SW", 3, 13.89),
    ("SW", "Wm", 3, 13.89), ("Wm", "W", 3, 13.89), ("NW", "NWx", 2, 13.89), ("SE", "SEx", 2, 13.89),
    ("rN", "N", 2, 11.11), ("rNE", "NE", 2, 11.11), ("rE", "E", 2, 11.11),
    ("rS", "aS", 2, 11.11), ("aS", "S", 2, 11.11), ("rW", "aW", 2, 11.11), ("aW", "W", 2, 11.11),
    ("Q", "Wm", 1, 11.11), ("Q", "Sm", 1, 11.11), ("Q", "aW", 1, 11.11), ("Q", "aS", 1, 11.11),
]


def ring_xy(angle_deg: float) -> tuple[float, float]:
    a = math.radians(angle_deg)
    return C[0] + R * math.cos(a), C[1] + R * math.sin(a)


def main() -> None:
    nodes = dict(NODES)
    for name, ang in RING.items():
        nodes[name] = ring_xy(ang)
    lines = ['<nodes>']
    lines += [f'    <node id="{n}" x="{x:.2f}" y="{y:.2f}"/>' for n, (x, y) in nodes.items()]
    lines.append('</nodes>')
    (HERE / "town.nod.xml").write_text("\n".join(lines) + "\n")

    edges = ['<edges>']
    for a, b, prio, speed in STREETS:
        for u, v in ((a, b), (b, a)):
            edges.append(f'    <edge id="{u}_{v}" from="{u}" to="{v}" numLanes="1" priority="{prio}" speed="{speed}"/>')
    order = sorted(RING, key=RING.get)
    ring_edges = []
    for i, u in enumerate(order):
        v = order[(i + 1) % len(order)]
        a0, a1 = RING[u], RING[v] if RING[v] > RING[u] else RING[v] + 360
        pts = [ring_xy(a0 + (a1 - a0) * k / 8) for k in range(9)]
        shape = " ".join(f"{x:.2f},{y:.2f}" for x, y in pts)
        eid = f"{u}_{v}"
        ring_edges.append(eid)
        edges.append(f'    <edge id="{eid}" from="{u}" to="{v}" numLanes="1" priority="4" speed="8.33" shape="{shape}"/>')
    edges.append(f'    <roundabout nodes="{" ".join(order)}" edges="{" ".join(ring_edges)}"/>')
    edges.append('</edges>')
    (HERE / "town.edg.xml").write_text("\n".join(edges) + "\n")


if __name__ == "__main__":
    main()
