"""Training data like driving logs: one manoeuvre per approach dominates (issue: the gap).

In real driving logs most passages of an approach road take its dominant manoeuvre (the
one the manoeuvre prior of lcs_sumo.routes.priors names); our balanced collections do not.
``subsample`` makes a data set in which, at every approach, the dominant manoeuvre's events
have the share ``rho`` of that approach's decision events, by dropping the samples of
randomly chosen minority events (seeded); everything else (lane following, lane changes,
roundabouts, the dominant events) is kept. Same towns, routes and recipe otherwise, so a
model trained on it differs from the shipped one only in how often it saw each manoeuvre.

Each sample is mapped to its event through its route progress (``route_s``, recorded by the
collector): the event in force there, when its command is the sample's.
"""

from __future__ import annotations

import math
import random
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable, Iterable, Iterator

import numpy as np

from lcs_sumo.core.commands import Command
from lcs_sumo.core.errors import InputFileError
from lcs_sumo.routes.priors import (DECISIONS, approach_key, approach_share, dominant,
                                    is_decision, load_priors)

VERSION = 1


@dataclass(frozen=True)
class EventRef:
    """One decision event of one collected route."""

    route_id: str
    index: int
    approach: str
    command: str


def _events_of(route: Any) -> tuple[Any, dict[int, EventRef]]:
    plan = route.plan()
    refs = {ev.index: EventRef(route.route_id, ev.index,
                               approach_key(ev.junction_id, ev.from_edge),
                               Command(int(ev.command)).name)
            for ev in plan.events if is_decision(ev)}
    return plan, refs


def sample_events(plan: Any, refs: dict[int, EventRef], route_s: np.ndarray,
                  command: np.ndarray) -> list[EventRef | None]:
    """The decision event of each sample (None: not in a decision event's window)."""
    out: list[EventRef | None] = []
    for s, c in zip(route_s.tolist(), command.tolist()):
        ev = plan.event_at(float(s))
        ref = refs.get(ev.index) if ev is not None else None
        out.append(ref if ref is not None and Command[ref.command] == Command(int(c)) else None)
    return out


def route_shards(data_dir: str | Path, suite: str = "train") -> Iterator[
        tuple[dict[str, Any], dict[str, np.ndarray], Any]]:
    """(manifest entry, arrays, route) of every shard of a collected data set, in manifest
    order, one shard in memory at a time; each shard must record its samples' route
    progress and be of a route of the suite."""
    from lcs_sumo.policy.training.data import read_manifest
    from lcs_sumo.routes.suite import load_suite

    data_dir = Path(data_dir)
    manifest = read_manifest(data_dir)
    routes = {r.route_id: r for r in load_suite(manifest.get("suite", suite))}
    for entry in manifest["shards"]:
        path = data_dir / entry["file"]
        with np.load(path, allow_pickle=False) as npz:
            arrays = {k: npz[k] for k in npz.files}
        if "route_s" not in arrays:
            raise InputFileError(f"{path}: expected the route_s array "
                                 "(collected before samples recorded their route progress)")
        rid = str(arrays["route_id"][0]) if len(arrays["route_id"]) else ""
        if rid not in routes:
            raise InputFileError(f"{path}: route {rid!r} is not in the suite")
        yield entry, arrays, routes[rid]


def shard_events(data_dir: str | Path, suite: str = "train") -> Iterator[
        tuple[dict[str, Any], dict[str, np.ndarray], Any, list[EventRef | None]]]:
    """(manifest entry, arrays, route, decision event of each sample) of every shard of a data
    set, in manifest order; one shard in memory at a time."""
    for entry, arrays, route in route_shards(data_dir, suite):
        plan, refs = _events_of(route)
        yield entry, arrays, route, sample_events(plan, refs, arrays["route_s"],
                                                  arrays["command"])


def load_events(data_dir: str | Path, suite: str = "train") -> tuple[
        list[tuple[dict[str, Any], dict[str, np.ndarray], list[EventRef | None]]],
        dict[str, str], list[EventRef]]:
    """Every shard in memory with its samples' decision events, the town of each route, and
    the data set's decision events in route order."""
    shards, towns = [], {}
    for entry, arrays, route, evs in shard_events(data_dir, suite):
        shards.append((entry, arrays, evs))
        towns[route.route_id] = route.town
    events = sorted({e for _, _, evs in shards for e in evs if e is not None},
                    key=lambda e: (e.route_id, e.index))
    return shards, towns, events


def source_fields(data_dir: str | Path) -> dict[str, str]:
    """What a derived data set records of the set it was made from."""
    from lcs_sumo.core.hashing import sha256_file

    data_dir = Path(data_dir)
    return {"source": str(data_dir.name),
            "source_manifest_sha256": sha256_file(data_dir / "manifest.json")}


def write_derived(out_dir: str | Path, manifest: dict[str, Any],
                  shards: Iterable[tuple[dict[str, Any], dict[str, np.ndarray]]],
                  fields: dict[str, Any] | Callable[[], dict[str, Any]]) -> dict[str, Any]:
    """Write a data set derived from one with ``manifest``: its shards ((manifest entry,
    arrays) each, one at a time; the entry's sample count and hash renewed) and its
    manifest, ``fields`` set on it after the shards (a callable is called then: for counts
    made while the shards are written); returns the manifest."""
    from lcs_sumo.expert.dataset import write_manifest, write_shard

    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    new = {k: v for k, v in manifest.items() if k != "shards"}
    new["shards"] = []
    for entry, arrays in shards:
        sha = write_shard(out_dir / entry["file"], arrays)
        new["shards"].append({**entry, "n": int(len(arrays["command"])), "sha256": sha})
    new.update(fields() if callable(fields) else fields)
    write_manifest(out_dir, new)
    return new


def choose_dropped(events: list[EventRef], towns: dict[str, str], table: dict[str, Any],
                   rho: float, seed: int) -> set[EventRef]:
    """Minority events to drop so that each approach's dominant manoeuvre has share rho:
    keep x = D (1 - rho) / rho of its M minority events (D dominant ones), x rounded up with
    chance frac(x) (most approaches see only a few events: a plain floor would drop every
    minority event there), drawn with a seeded shuffle per approach."""
    by_approach: dict[tuple[str, str], list[EventRef]] = {}
    for ev in events:
        by_approach.setdefault((towns[ev.route_id], ev.approach), []).append(ev)
    dropped: set[EventRef] = set()
    for (town, approach), evs in sorted(by_approach.items()):
        dom = dominant(table, town, approach)
        if dom is None:
            continue
        minority = sorted((e for e in evs if e.command != dom),
                          key=lambda e: (e.route_id, e.index))
        n_dom = len(evs) - len(minority)
        rng = random.Random(f"{seed}:{town}:{approach}")
        x = n_dom * (1.0 - rho) / rho
        keep = math.floor(x) + int(rng.random() < x - math.floor(x))
        if len(minority) <= keep:
            continue
        rng.shuffle(minority)
        dropped.update(minority[keep:])
    return dropped


def subsample(data_dir: str | Path, out_dir: str | Path, rho: float, seed: int = 0,
              suite: str = "train") -> dict[str, Any]:
    """Write the rho data set of ``data_dir`` to ``out_dir`` (shards + manifest); returns the
    manifest. Deterministic by seed."""
    from lcs_sumo.policy.training.data import read_manifest

    if not 0.5 <= rho < 1.0:
        raise InputFileError(f"expected rho in [0.5, 1), got {rho}")
    manifest = read_manifest(data_dir)
    table = load_priors()
    shards, towns, events = load_events(data_dir, suite)
    dropped = choose_dropped(events, towns, table, rho, seed)
    kept = []
    for entry, arrays, evs in shards:
        keep = np.array([e not in dropped for e in evs], dtype=bool)
        if keep.any():
            kept.append((entry, {k: v[keep] for k, v in arrays.items()}))
    info = {"version": VERSION, "rho": rho, "seed": seed, **source_fields(data_dir),
            "decision_events": len(events), "dropped_events": len(dropped),
            "samples": sum(len(a["command"]) for _, a in kept),
            "natural_dominant_share": dominant_share(events, set(), towns, table),
            "dominant_share": dominant_share(events, dropped, towns, table)}
    return write_derived(out_dir, manifest, kept, {"imbalance": info})


def dominant_share(events: list[EventRef], dropped: set[EventRef], towns: dict[str, str],
                   table: dict[str, Any]) -> float:
    """Share of the kept decision events that take their approach's dominant manoeuvre."""
    kept = [e for e in events if e not in dropped]
    dom = [dominant(table, towns[e.route_id], e.approach) == e.command for e in kept]
    return round(float(np.mean(dom)), 4) if dom else float("nan")
