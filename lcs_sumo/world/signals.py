"""Red-light judging helpers: the movement the ego made through a junction and its signal.

A red light is judged only at the junction that ends the ego's entry lane, with the signal
state of its own lane's link that it crossed the stop line on, else of the movement from the
entry lane to the exit edge actually taken (module
:mod:`lcs_sumo.world.monitors` decides when; these functions answer what).
"""

from __future__ import annotations

from typing import Any

from lcs_sumo.world.static import StaticNet

#: SUMO link states that forbid entering: red, red-yellow.
RED = frozenset("rRu")

#: {lane of the entry edge: ((to lane, signal state, via internal lane), ...)}
Links = dict[str, tuple[tuple[str, str, str], ...]]


def entry_links(static: StaticNet, libsumo: Any, entry_lane: str) -> Links | None:
    """The links (and their signal states now) of every lane of the entry lane's edge; None
    when the entry lane has no signal (unsignalised junction, mid-block split node)."""
    if entry_lane not in static.tls_lanes:
        return None
    lanes = static.edge_lanes.get(static.lane_edge.get(entry_lane, ""), (entry_lane,))
    return {frm: tuple((link[0], link[5], link[4]) for link in libsumo.lane.getLinks(frm))
            for frm in lanes}


def movement_exit(static: StaticNet, junction: str, edge: str) -> str | None:
    """The edge leaving ``junction`` that the ego took when it is now on ``edge``: edge
    itself, or, when edge runs into the junction (the ego is in the oncoming lanes of a road
    leaving it), that road's edge leaving the junction. None: no such edge."""
    if static.edge_from.get(edge) == junction:
        return edge
    if static.edge_to.get(edge) == junction:
        twins = sorted(t for t in static.edge_twins.get(edge, ())
                       if static.edge_from.get(t) == junction)
        return twins[0] if twins else None
    return None


def movement_state(entry_lane: str, exit_lane: str, exit_lanes: frozenset[str],
                   links: Links, via_lane: str = "") -> tuple[str | None, bool]:
    """(signal state, connected) of the movement from entry_lane into the exit edge whose
    lanes are exit_lanes: the link of entry_lane whose internal lane is ``via_lane`` (the
    one the ego crossed its stop line into: its signal is the one it passed, wherever it
    went in the junction after), else the exact lane pair's link, else entry_lane's links
    into the exit edge, else those of any lane of the entry edge (the fallback, only when
    the ego's lane has no link for the movement made). ``connected`` is False when the entry
    lane has no link into the exit edge. Among several links of one tier a non-red one
    wins: the movement had a green. State None: the entry edge has no link there at all."""
    own = links.get(entry_lane, ())
    connected = any(to in exit_lanes for to, _, _ in own)
    for to, state, via in own:
        if via_lane and via == via_lane:
            return state, connected
    for to, state, _ in own:
        if to == exit_lane:
            return state, True
    tiers = ([s for to, s, _ in own if to in exit_lanes],
             [s for frm, ls in links.items() for to, s, _ in ls if to in exit_lanes])
    for k, cands in enumerate(tiers):
        if cands:
            green = [s for s in cands if s not in RED]
            return (green[0] if green else cands[0]), k == 0
    return None, False
