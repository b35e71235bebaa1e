"""Oriented-box overlap (separating axis test) of the ego against many boxes at once.

SUMO misses side-swipes while the ego's centre is in its own lane and never sees hits on
sidewalks (docs/DESIGN.md, SUMO facts); this check sees both.
"""

from __future__ import annotations

import math

import numpy as np


def corner_points(cx: float, cy: float, yaw: float, length: float,
                  width: float) -> list[tuple[float, float]]:
    """The 4 corners [m] of ``box_corners`` as float pairs (same order, same arithmetic),
    for per-step code that looks them up one by one."""
    c, s = math.cos(yaw), math.sin(yaw)
    hl, hw = length / 2.0, width / 2.0
    ux, uy, vx, vy = c * hl, s * hl, -s * hw, c * hw
    return [(cx + ux + vx, cy + uy + vy), (cx + ux - vx, cy + uy - vy),
            (cx - ux - vx, cy - uy - vy), (cx - ux + vx, cy - uy + vy)]


def box_corners(cx: float, cy: float, yaw: float, length: float, width: float) -> np.ndarray:
    """(4, 2) corners [m] of a box centred at (cx, cy) with heading yaw [rad]."""
    return np.array(corner_points(cx, cy, yaw, length, width), dtype=np.float64)


def overlaps(cx: float, cy: float, yaw: float, length: float, width: float,
             xy: np.ndarray, yaws: np.ndarray, lengths: np.ndarray, widths: np.ndarray,
             margin_m: float = 0.0) -> np.ndarray:
    """Bool (N,): box i overlaps the ego box (grown by margin_m on each side)."""
    n = len(xy)
    if n == 0:
        return np.zeros(0, dtype=bool)
    hl, hw = length / 2.0 + margin_m, width / 2.0 + margin_m
    bl, bw = lengths / 2.0, widths / 2.0
    d = xy - (cx, cy)
    reach = math.hypot(hl, hw) + np.hypot(bl, bw)
    near = (d ** 2).sum(axis=1) <= reach ** 2
    out = np.zeros(n, dtype=bool)
    if not near.any():
        return out
    d, bl, bw, by = d[near], bl[near], bw[near], yaws[near]
    ca, sa = math.cos(yaw), math.sin(yaw)
    cb, sb = np.cos(by), np.sin(by)
    hit = np.ones(len(d), dtype=bool)
    # axes of the ego box
    for ax, ay in ((ca, sa), (-sa, ca)):
        rb = np.abs(bl * (cb * ax + sb * ay)) + np.abs(bw * (-sb * ax + cb * ay))
        ra = abs(hl * (ca * ax + sa * ay)) + abs(hw * (-sa * ax + ca * ay))
        hit &= np.abs(d[:, 0] * ax + d[:, 1] * ay) <= ra + rb
    # axes of the other boxes
    for ax, ay in ((cb, sb), (-sb, cb)):
        ra = np.abs(hl * (ca * ax + sa * ay)) + np.abs(hw * (-sa * ax + ca * ay))
        rb = np.abs(bl * (cb * ax + sb * ay)) + np.abs(bw * (-sb * ax + cb * ay))
        hit &= np.abs(d[:, 0] * ax + d[:, 1] * ay) <= ra + rb
    out[np.nonzero(near)[0]] = hit
    return out
