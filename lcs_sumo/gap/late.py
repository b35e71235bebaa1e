"""Training data with late navigation commands (issue: the gap).

A navigation system that speaks at the last moment gives a junction's command only a few
metres before the junction. A policy trained on such logs must drive the approach on what it
sees (the lane layout, the traffic's flow) and can only follow a command that disagrees with
that at the last moment: the visual prior gets the approach, the command the last L metres.
``relabel_late`` makes that copy of a data set: every sample of a junction or roundabout
event that lies more than ``announce_m`` before the event's decision point reads
(LANEFOLLOW, NAV_FAR_M), as between events; the data set's navigation input becomes the late
one (``command+distance/v2@Lm``, lcs_sumo.core.commands), so a model trained on it gets the
same late commands when it drives (RoutePlan.navigation_at). Lane changes and everything else
stay as collected.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, Iterator

import numpy as np

from lcs_sumo.core.commands import NAV_DISTANCE, NAV_FAR_M, Command, late_navigation
from lcs_sumo.core.errors import InputFileError

VERSION = 1


def unannounced(plan: Any, route_s: np.ndarray, command: np.ndarray, announce_m: float
                ) -> np.ndarray:
    """Mask of the samples whose junction or roundabout command a navigation announcing
    ``announce_m`` before the decision point has not given yet."""
    out = np.zeros(len(route_s), dtype=bool)
    for k, (s, c) in enumerate(zip(route_s.tolist(), command.tolist())):
        ev = plan.event_at(float(s))
        out[k] = (ev is not None and ev.kind != "lane_change" and int(c) == int(ev.command)
                  and float(s) < ev.decision_s_m - announce_m)
    return out


def relabel_late(data_dir: str | Path, out_dir: str | Path, announce_m: float,
                 suite: str = "train") -> dict[str, Any]:
    """Write the late-command copy of ``data_dir`` to ``out_dir`` (shards + manifest);
    returns the manifest."""
    from lcs_sumo.gap.imbalance import route_shards, source_fields, write_derived
    from lcs_sumo.policy.training.data import read_manifest

    try:
        navigation = late_navigation(float(announce_m))
    except (TypeError, ValueError) as exc:
        raise InputFileError(str(exc)) from None
    manifest = read_manifest(data_dir)
    if manifest.get("navigation", NAV_DISTANCE) != NAV_DISTANCE:
        raise InputFileError(f"{data_dir}: expected a data set with the {NAV_DISTANCE} "
                             f"navigation input, got {manifest.get('navigation')!r}")
    plans: dict[str, Any] = {}
    counts = {"unannounced_samples": 0, "samples": 0}

    def late_shards() -> Iterator[tuple[dict[str, Any], dict[str, np.ndarray]]]:
        for entry, arrays, route in route_shards(data_dir, suite):
            if route.route_id not in plans:
                plans[route.route_id] = route.plan()
            mask = unannounced(plans[route.route_id], arrays["route_s"], arrays["command"],
                               announce_m)
            counts["unannounced_samples"] += int(mask.sum())
            counts["samples"] += len(mask)
            yield entry, {**arrays,
                          "command": np.where(mask, int(Command.LANEFOLLOW),
                                              arrays["command"]).astype(arrays["command"].dtype),
                          "distance": np.where(mask, NAV_FAR_M,
                                               arrays["distance"]).astype(arrays["distance"].dtype)}

    return write_derived(out_dir, manifest, late_shards(), lambda: {
        "navigation": navigation,
        "late_commands": {"version": VERSION, "announce_m": float(announce_m),
                          **source_fields(data_dir), **counts}})


def late_summary(manifest: dict[str, Any]) -> str:
    info = manifest["late_commands"]
    return (f"navigation {manifest['navigation']}: {info['unannounced_samples']} of "
            f"{info['samples']} samples read LANEFOLLOW until {info['announce_m']:g} m before "
            f"their junction")
