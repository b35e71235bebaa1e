"""Which lane holds the ego's box centre: the judges' second opinion on SUMO's lane match.

SUMO matches the ego to a lane by its front bumper (what ``moveToXY`` places). While the car
turns into a turn lane or across a junction's edge, the bumper can sit over the oncoming lane
for a frame or two with the body still in its own lane; verdicts taken from that match
(outside route lanes, wrong way) are then wrong. The judges ask this module only on the frames
where SUMO's match would give such a verdict (a lookup costs about 0.14 ms, so asking every
frame would slow every episode), and take the lane under the box centre instead
(docs/METRICS.md, "Lane membership").
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

#: A box centre this far beyond a lane's half width [m] still lies in it (lane shapes are
#: polylines: the centre of a lane's outer edge wanders by a few centimetres on a bend).
INSIDE_TOLERANCE_M = 0.1


@dataclass(frozen=True)
class CentreLane:
    """The lane nearest the box centre (``lane_id``, '' when none is near) and whether the
    centre lies inside its width (``inside``; False in the gap between a road's two
    directions or off the road). ``lane_deg``: the lane's direction there, navigational
    degrees (0 north, clockwise)."""

    lane_id: str
    inside: bool
    lane_deg: float
    offset_m: float = math.inf  # distance of the centre from the lane's centreline [m]
    half_width_m: float = 0.0


def centre_lane(libsumo: Any, x_m: float, y_m: float) -> CentreLane:
    """The lane under the box centre (x_m, y_m) [m], junction internal lanes included."""
    try:
        edge, pos, index = libsumo.simulation.convertRoad(x_m, y_m, False, "passenger")
    except Exception:  # libsumo raises its TraCIException when no lane is near
        return CentreLane("", False, 0.0)
    if not edge:
        return CentreLane("", False, 0.0)
    lane = f"{edge}_{index}"
    px, py = libsumo.simulation.convert2D(edge, pos, index)
    half = 0.5 * float(libsumo.lane.getWidth(lane))
    offset = math.hypot(x_m - px, y_m - py)
    length = float(libsumo.lane.getLength(lane))
    lane_deg = float(libsumo.lane.getAngle(lane, min(max(float(pos), 0.0), length)))
    return CentreLane(lane, offset <= half + INSIDE_TOLERANCE_M, lane_deg, offset, half)


def heading_diff_deg(ego_yaw_rad: float, lane_nav_deg: float) -> float:
    """Absolute angle [deg, 0..180] between the ego's ENU heading and a lane's navigational
    direction."""
    ego_nav = 90.0 - math.degrees(ego_yaw_rad)
    return abs((ego_nav - lane_nav_deg + 180.0) % 360.0 - 180.0)
