"""Training data with navigation errors, as real driving logs carry them (issue: the gap).

In logs the command attached to a passage comes from a navigation system, and sometimes
it disagrees with what the driver did: a stale route, a map-matching slip, a driver who
left the plan. Our collections label every decision with the manoeuvre the expert made.
``relabel`` makes the noisy copy: each decision event of the data set is, with chance
``rate`` (seeded per event), given another command that is legal from its approach road,
drawn uniformly; all of the event's samples carry it, as a wrong instruction lasts the
whole approach. Paths, speeds and everything else stay the expert's.

Why this is the paper's mechanism and not damage: the regression target of F(I, c) becomes
the mean over the passages labelled c. Where one manoeuvre dominates an approach (the
log-like data of lcs_sumo.gap.imbalance), its mislabelled passages outnumber the true
minority ones, so F(I, c_minority) drifts to the visual prior while the dominant command is
almost untouched: collapse on conflict events, control events intact.
"""

from __future__ import annotations

import random
from pathlib import Path
from typing import Any

from lcs_sumo.core.commands import Command
from lcs_sumo.core.errors import InputFileError
from lcs_sumo.gap.imbalance import EventRef, load_events, source_fields, write_derived

VERSION = 1


def wrong_commands(events: list[EventRef], legal: dict[tuple[str, str], tuple[str, ...]],
                   towns: dict[str, str], rate: float, seed: int) -> dict[EventRef, str]:
    """The events given a wrong command, and that command: chance ``rate`` per event, the
    command drawn uniformly from the other legal ones of its (town, approach); an approach
    with a single exit keeps its command (there is no wrong one to give)."""
    out: dict[EventRef, str] = {}
    for ev in sorted(events, key=lambda e: (e.route_id, e.index)):
        rng = random.Random(f"{seed}:{ev.route_id}:{ev.index}")
        if rng.random() >= rate:
            continue
        others = [c for c in legal.get((towns[ev.route_id], ev.approach), ()) if c != ev.command]
        if others:
            out[ev] = rng.choice(sorted(others))
    return out


def _legal_by_approach(events: list[EventRef], towns: dict[str, str]
                       ) -> dict[tuple[str, str], tuple[str, ...]]:
    from lcs_sumo.gap.flip import legal_commands
    from lcs_sumo.routes.plan import load_net
    from lcs_sumo.towns import town_net_path

    nets: dict[str, Any] = {}
    legal: dict[tuple[str, str], tuple[str, ...]] = {}
    for ev in events:
        town = towns[ev.route_id]
        key = (town, ev.approach)
        if key in legal:
            continue
        if town not in nets:
            nets[town] = load_net(town_net_path(town))
        legal[key] = legal_commands(nets[town], ev.approach.split("|", 1)[1])
    return legal


def relabel(data_dir: str | Path, out_dir: str | Path, rate: float, seed: int = 0,
            suite: str = "train") -> dict[str, Any]:
    """Write the noisy-command copy of ``data_dir`` to ``out_dir`` (shards + manifest);
    returns the manifest. Deterministic by seed."""
    from lcs_sumo.policy.training.data import read_manifest

    if not 0.0 < rate < 1.0:
        raise InputFileError(f"expected a command error rate in (0, 1), got {rate}")
    manifest = read_manifest(data_dir)
    shards, towns, events = load_events(data_dir, suite)
    wrong = wrong_commands(events, _legal_by_approach(events, towns), towns, rate, seed)
    out, relabelled = [], 0
    for entry, arrays, evs in shards:
        command = arrays["command"].copy()
        for k, ev in enumerate(evs):
            if ev is not None and ev in wrong:
                command[k] = int(Command[wrong[ev]])
                relabelled += 1
        out.append((entry, {**arrays, "command": command}))
    info = {"version": VERSION, "rate": rate, "seed": seed, **source_fields(data_dir),
            "decision_events": len(events), "relabelled_events": len(wrong),
            "relabelled_samples": relabelled,
            "samples": int(sum(len(a["command"]) for _, a, _ in shards))}
    return write_derived(out_dir, manifest, out, {"command_noise": info})


def noise_summary(manifest: dict[str, Any]) -> str:
    info = manifest["command_noise"]
    return (f"command error rate {info['rate']}: {info['relabelled_events']} of "
            f"{info['decision_events']} decision events ({info['relabelled_samples']} of "
            f"{info['samples']} samples) given another legal command")

