"""Expert data sets on disk: :func:`collect` drives every route of a suite with the expert (or
a DAgger mix) and writes compressed shards plus a manifest, resumable route by route; the
tool is lcs_sumo.tools.collect (``python -m lcs_sumo.collect``). The data format is read by
lcs_sumo.policy.training.data.
"""

from __future__ import annotations

import functools
import hashlib
import io
import json
import os
import sys
import traceback
from pathlib import Path
from typing import Any

import numpy as np

from lcs_sumo.core.errors import InputFileError


MANIFEST = "manifest.json"
VERSION = 1


def _atomic_write_bytes(path: Path, data: bytes) -> None:
    tmp = path.with_name(f".{path.name}.tmp{os.getpid()}")
    with open(tmp, "wb") as f:
        f.write(data)
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)


def write_shard(path: Path, arrays: dict[str, np.ndarray]) -> str:
    """Write a compressed npz atomically; returns its sha256."""
    buf = io.BytesIO()
    np.savez_compressed(buf, **arrays)
    data = buf.getvalue()
    _atomic_write_bytes(path, data)
    return hashlib.sha256(data).hexdigest()


def write_manifest(out: Path, manifest: dict[str, Any]) -> None:
    manifest = dict(manifest)
    manifest["shards"] = sorted(manifest["shards"], key=lambda s: s["file"])
    _atomic_write_bytes(out / MANIFEST, (json.dumps(manifest, indent=1) + "\n").encode())


def load_manifest(out: Path) -> dict[str, Any] | None:
    p = out / MANIFEST
    if not p.exists():
        return None
    try:
        m = json.loads(p.read_text())
    except json.JSONDecodeError as exc:
        raise InputFileError(f"{p}: expected a JSON manifest, got invalid JSON ({exc.msg})") from None
    if not isinstance(m, dict):
        raise InputFileError(f"{p}: expected a JSON object manifest, got {type(m).__name__}")
    if m.get("version") != VERSION:
        raise InputFileError(f"{p}: expected manifest version {VERSION}, got {m.get('version')!r}")
    return m


@functools.lru_cache(maxsize=2)
def _dagger_policy(checkpoint: str) -> Any:
    """The DAgger policy of this process (loaded once, reused for every route); it drives
    unsteered (the built-in ``none``), so no registry is involved."""
    from lcs_sumo.steering.none import NoSteering
    from lcs_sumo.steering.steered_driver import drive_checkpoint

    return drive_checkpoint(checkpoint, None, NoSteering())


def _collect_one(job: tuple) -> dict[str, Any]:
    """Worker: one route -> plain dict (picklable), never raises."""
    idx, route, config, dagger, spec = job
    from lcs_sumo.expert.collector import drive_route
    from lcs_sumo.observe.bev import BevRenderer

    try:
        policy = _dagger_policy(dagger) if dagger else None
        renderer = BevRenderer(route.net_path, spec)
        data = drive_route(route, config, policy=policy, renderer=renderer)
        return {"idx": idx, "route_id": route.route_id, "status": data.status,
                "dagger": bool(dagger),
                "arrays": data.arrays, "steps": data.steps, "sim_time_s": data.sim_time_s,
                "wall_time_s": data.wall_time_s, "perturbations": data.perturbations,
                "collision": data.collision, "infractions": data.infractions,
                "start": data.start, "error": ""}
    except Exception as exc:  # a crashed route becomes a recorded status, not a dead run
        return {"idx": idx, "route_id": route.route_id, "status": f"Crashed: {exc}",
                "arrays": None, "steps": 0, "sim_time_s": 0.0, "wall_time_s": 0.0,
                "perturbations": 0, "collision": "", "infractions": [],
                "error": traceback.format_exc()}


def _config_changes(recorded: dict, now: dict) -> str:
    """The keys whose value differs between a manifest's config and this run's, as one line
    ('' when equal). A key missing from an old manifest (an option added since) shows as
    'unrecorded'."""
    keys = sorted(set(recorded) | set(now))
    diff = [f"{k}: {recorded.get(k, 'unrecorded')!r} -> {now.get(k, 'unrecorded')!r}"
            for k in keys if recorded.get(k, "unrecorded") != now.get(k, "unrecorded")]
    return "; ".join(diff)


def collect(suite: str, out: str | Path, config: Any = None, limit: int | None = None,
            workers: int = 1, progress: bool = True, log=None, dagger: str | None = None,
            stride: int = 1, observation: str = "nav", offset: int = 0,
            retry_crashed: bool = False) -> dict[str, Any]:
    """Collect (or resume) a data set; returns the final manifest. ``dagger``: a checkpoint
    whose policy drives (mixed with the expert) while the expert labels (DAgger); ``stride``
    keeps every stride-th route of the suite from the ``offset``-th (a DAgger round over a
    spread-out subset; offsets 0..stride-1 give disjoint subsets, e.g. one per driving seed);
    ``observation``: the raster preset recorded (``route`` for the planned-route ablation,
    ``v1`` for the FiLM model's 8 channels); the manifest names its channels."""
    from lcs_sumo.expert.collector import CollectConfig
    from lcs_sumo.observe.bev import BevSpec
    from lcs_sumo.routes.suite import check_routes, load_suite

    config = config or CollectConfig()
    spec = BevSpec.preset(observation)
    routes = load_suite(suite)
    if stride < 1:
        raise InputFileError(f"expected --route-stride >= 1, got {stride}")
    if not 0 <= offset < stride:
        raise InputFileError(f"expected 0 <= --route-offset < --route-stride {stride}, got {offset}")
    routes = routes[offset::stride]
    if limit is not None:
        if limit < 1:
            raise InputFileError(f"expected --limit >= 1, got {limit}")
        routes = routes[:limit]
    check_routes(routes, suite)  # bad edges/town fail now instead of as Crashed routes
    out = Path(out)
    if out.exists() and not out.is_dir():
        raise InputFileError(f"expected --out to be a directory, got the existing file '{out}'")
    out.mkdir(parents=True, exist_ok=True)
    cfg = config.to_dict()
    from lcs_sumo.core.commands import NAV_DISTANCE
    from lcs_sumo.policy.training.data import manifest_navigation

    navigation = NAV_DISTANCE  # the expert drives: the default input; DAgger: the policy's
    if dagger:
        import cv2
        import torch

        # worker processes fork from here: no intra-op thread pools in the parent (a forked
        # child inherits a pool's locks and hangs); each worker then runs one thread
        torch.set_num_threads(1)
        cv2.setNumThreads(1)
        from lcs_sumo.policy.models.checkpoint import checkpoint_hash, load_checkpoint
        from lcs_sumo.policy.models.shipped import model_observation

        cfg["dagger_checkpoint_sha256"] = checkpoint_hash(dagger)
        # checked without building a runtime here: worker processes load their own
        declared = model_observation(load_checkpoint(dagger).model)
        read, navigation = tuple(declared.bev_channels), declared.navigation
        if read != tuple(spec.channels):
            raise InputFileError(f"expected a --dagger policy that reads {list(spec.channels)} "
                                 f"(--observation {observation}), got {list(read)}")
    manifest = load_manifest(out)
    if manifest is None:
        manifest = {"version": VERSION, "suite": str(suite),
                    "bev_channels": list(spec.channels), "navigation": navigation,
                    "bev_shape": list(spec.shape), "config": cfg, "shards": [],
                    "route_subset": {"stride": stride, "offset": offset},
                    "done_routes": [], "route_status": {}}
    elif manifest.get("suite") != str(suite):
        raise InputFileError(f"{out / MANIFEST}: expected suite '{manifest.get('suite')}' to "
                             f"resume, got '{suite}' (use another --out)")
    elif manifest.get("bev_channels") != list(spec.channels):
        raise InputFileError(f"{out / MANIFEST}: expected the raster {manifest.get('bev_channels')}"
                             f" to resume, got --observation {observation} {list(spec.channels)}")
    elif manifest.get("route_subset", {"stride": stride, "offset": offset}) != {
            "stride": stride, "offset": offset}:  # a manifest from before the field: any subset
        sub = manifest["route_subset"]
        raise InputFileError(f"{out / MANIFEST}: expected --route-stride {sub.get('stride')} "
                             f"--route-offset {sub.get('offset')} to resume, got --route-stride "
                             f"{stride} --route-offset {offset} (use another --out)")
    if retry_crashed:  # a crash is the harness's failure, not a verdict on the route
        crashed = {rid for rid, st in manifest["route_status"].items()
                   if str(st.get("status", "")).startswith("Crashed")}
        manifest["done_routes"] = [r for r in manifest["done_routes"] if r not in crashed]
    done = set(manifest["done_routes"])
    recorded_nav = manifest_navigation(manifest)
    if recorded_nav != navigation and any(r.route_id not in done for r in routes):
        raise InputFileError(f"{out / MANIFEST}: expected the navigation input '{recorded_nav}' "
                             f"to resume, got '{navigation}' (use another --out)")
    todo = [(i, r, config, str(dagger) if dagger else None, spec)
            for i, r in enumerate(routes) if r.route_id not in done]
    log = log or (lambda msg: print(msg, file=sys.stderr))
    changed = _config_changes(json.loads(json.dumps(manifest.get("config") or {})),
                              json.loads(json.dumps(cfg)))
    if changed and todo:
        raise InputFileError(f"{out / MANIFEST}: expected the same collection config to resume, "
                             f"got {changed} (use another --out)")
    if changed:  # nothing left to collect, so no sample mixes two configs: say so, go on
        log(f"collect: {out} is complete; it was collected with another config ({changed})")
    log(f"collect: {len(routes)} routes, {len(routes) - len(todo)} done, {len(todo)} to go")

    def results():
        if workers > 1 and len(todo) > 1:
            import multiprocessing as mp

            ctx = mp.get_context("fork" if sys.platform.startswith("linux") else "spawn")
            with ctx.Pool(min(workers, len(todo)), maxtasksperchild=4) as pool:
                yield from pool.imap_unordered(_collect_one, todo)
        else:
            for job in todo:
                yield _collect_one(job)

    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=len(todo), unit="route", desc="collect", file=sys.stderr)
    try:
        for res in results():
            _store(out, manifest, res, log)
            if bar is not None:
                bar.update(1)
                bar.set_postfix(samples=sum(s["n"] for s in manifest["shards"]))
    finally:
        if bar is not None:
            bar.close()
    return manifest


def _store(out: Path, manifest: dict[str, Any], res: dict[str, Any], log) -> None:
    rid, status = res["route_id"], res["status"]
    name = f"shard_{res['idx']:05d}.npz"
    manifest["shards"] = [s for s in manifest["shards"] if s["file"] != name
                          and rid not in s["routes"]]
    arrays = res["arrays"]
    keep = (arrays is not None and len(arrays["speed"]) > 0
            and (status != "Failed: collision" or res.get("dagger", False)))
    if keep:
        sha = write_shard(out / name, arrays)
        manifest["shards"].append({"file": name, "n": int(len(arrays["speed"])), "sha256": sha,
                                   "routes": [rid]})
    elif (out / name).exists():
        (out / name).unlink()
    if status != "Completed":
        log(f"collect: route {rid}: {status}" + (f" ({res['collision']})" if res["collision"]
                                                   else "") + ("" if keep else "; samples dropped"))
        if res["error"]:
            log(res["error"].rstrip().splitlines()[-1])
    manifest["route_status"][rid] = {
        "status": status, "n": int(len(arrays["speed"])) if keep else 0, "kept": keep,
        "steps": res["steps"], "sim_time_s": res["sim_time_s"],
        "wall_time_s": round(res["wall_time_s"], 3), "perturbations": res["perturbations"],
        "collision": res["collision"], "infractions": res.get("infractions", []),
        **({"start": res["start"]} if res.get("start", "base") != "base" else {})}
    if rid not in manifest["done_routes"]:
        manifest["done_routes"].append(rid)
    write_manifest(out, manifest)
