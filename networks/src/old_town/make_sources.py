"""Writes old_town's plain-XML sources (run once by hand; the XML is what builds).

Held-out town with irregular geometry: a curved three-lane avenue at a slant crossing two
signalised junctions (dedicated left-only lanes, protected-left phases), single-lane side
streets at non-grid angles with curved shapes, priority T-junctions and a 4-way priority
crossroads. Every edge has a 2.5 m sidewalk (lane 0); crossings are guessed by netconvert.
"""

from pathlib import Path

HERE = Path(__file__).parent
NODES = {
    "A0": (0, 60), "A1": (220, 150), "P": (330, 205), "A2": (440, 260), "A3": (630, 300),
    "B0": (170, 420), "Bm": (250, 60), "B1": (280, -40), "C0": (400, 500), "Cm": (480, 150),
    "C1": (520, 40), "W": (0, 430), "Em": (400, -20), "M": (360, 100), "N3": (630, 480),
}
TLS = {"A1", "A2"}
AVENUE, STREET, LANE = 13.89, 11.11, None
# two-way edges: (a, b, road lanes, speed [m/s], priority, shape a->b or None)
EDGES = [
    ("A0", "A1", 3, AVENUE, 5, [(0, 60), (110, 95), (220, 150)]),
    ("A1", "P", 3, AVENUE, 5, None),
    ("P", "A2", 3, AVENUE, 5, None),
    ("A2", "A3", 3, AVENUE, 5, [(440, 260), (500, 285), (560, 300), (630, 300)]),
    ("B0", "A1", 1, STREET, 2, [(170, 420), (172, 330), (190, 240), (220, 150)]),
    ("A1", "Bm", 1, STREET, 2, None), ("Bm", "B1", 1, STREET, 2, None),
    ("C0", "A2", 1, STREET, 2, [(400, 500), (405, 400), (440, 260)]),
    ("A2", "Cm", 1, STREET, 2, None), ("Cm", "C1", 1, STREET, 2, [(480, 150), (505, 95), (520, 40)]),
    ("B0", "C0", 1, STREET, 2, [(170, 420), (260, 480), (400, 500)]),
    ("W", "B0", 1, STREET, 2, None),
    ("A0", "W", 1, STREET, 2, [(0, 60), (-20, 250), (0, 430)]),
    ("A0", "B1", 1, STREET, 2, [(0, 60), (100, -20), (280, -40)]),
    ("B1", "Em", 1, STREET, 2, None), ("Em", "C1", 1, STREET, 2, [(400, -20), (470, 0), (520, 40)]),
    ("C1", "A3", 1, STREET, 2, [(520, 40), (610, 120), (650, 210), (630, 300)]),
    ("A3", "N3", 1, STREET, 2, None), ("N3", "C0", 1, STREET, 2, [(630, 480), (520, 520), (400, 500)]),
    ("P", "M", 1, STREET, 1, None), ("M", "Em", 1, STREET, 1, None),
    ("M", "Bm", 1, STREET, 1, None), ("M", "Cm", 1, STREET, 1, None),
]
# avenue approaches to the signals: (approach, right exit, straight exit, left exit);
# lane 1 right + straight, lane 2 straight, lane 3 left only (lane 0 is the sidewalk)
SIGNAL_APPROACHES = [
    ("A0_A1", "A1_Bm", "A1_P", "A1_B0"), ("P_A1", "A1_B0", "A1_A0", "A1_Bm"),
    ("P_A2", "A2_Cm", "A2_A3", "A2_C0"), ("A3_A2", "A2_C0", "A2_P", "A2_Cm"),
]


def fmt(shape):
    return " ".join(f"{x:g},{y:g}" for x, y in shape)


def edge_xml(u, v, lanes, speed, prio, shape):
    extra = f' shape="{fmt(shape)}"' if shape else ""
    rows = [f'    <edge id="{u}_{v}" from="{u}" to="{v}" numLanes="{lanes + 1}" speed="{speed}" priority="{prio}"{extra}>',
            '        <lane index="0" allow="pedestrian" width="2.5"/>']
    rows += [f'        <lane index="{i}" disallow="pedestrian"/>' for i in range(1, lanes + 1)]
    rows.append("    </edge>")
    return rows


def main() -> None:
    nodes = ["<nodes>"]
    for n, (x, y) in NODES.items():
        kind = ' type="traffic_light"' if n in TLS else ""
        nodes.append(f'    <node id="{n}" x="{x:g}" y="{y:g}"{kind}/>')
    (HERE / "town.nod.xml").write_text("\n".join(nodes + ["</nodes>"]) + "\n")

    edges = ["<edges>"]
    for a, b, lanes, speed, prio, shape in EDGES:
        edges += edge_xml(a, b, lanes, speed, prio, shape)
        edges += edge_xml(b, a, lanes, speed, prio, shape[::-1] if shape else None)
    (HERE / "town.edg.xml").write_text("\n".join(edges + ["</edges>"]) + "\n")

    cons = ["<connections>"]
    for frm, right, straight, left in SIGNAL_APPROACHES:
        for lane, to, to_lane in ((1, right, 1), (1, straight, 1), (2, straight, 2), (2, straight, 3), (3, left, 1)):
            cons.append(f'    <connection from="{frm}" to="{to}" fromLane="{lane}" toLane="{to_lane}"/>')
    (HERE / "town.con.xml").write_text("\n".join(cons + ["</connections>"]) + "\n")


if __name__ == "__main__":
    main()
