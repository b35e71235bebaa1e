"""Expert data collection: ``python -m lcs_sumo.collect --routes SUITE --out DIR``.

Runs the privileged expert over every route of a suite, keeps a sample every K steps
(default 5 = 4 Hz) and writes one shard per route (docs/ARCHITECTURE.md, Dataset):
``DIR/shard_<route index>.npz`` + ``DIR/manifest.json``. With ``--dagger CKPT`` that policy
drives instead, mixed with the expert (``--beta``), and the expert labels every sample
(DAgger; lcs_sumo.expert.collector). Shards and the manifest are written
atomically (tmp file + os.replace), the manifest after every shard, so an interrupted
collection resumes: routes in ``done_routes`` are skipped. A route ends at its first
collision (box contact with a vehicle or person, or a non-junction SUMO report) and is then
marked done with its status but contributes no samples; other failures (blocked, timeout,
off-road, a SUMO crash) keep the samples gathered up to that point. ``route_status`` in the
manifest records each route's status, sample count, perturbations and monitor infractions.
Deterministic by seed.
"""

from __future__ import annotations

import argparse

from lcs_sumo.core.errors import InputFileError
from lcs_sumo.expert.dataset import collect


def build_parser() -> argparse.ArgumentParser:
    from lcs_sumo.expert.perturb import PerturbConfig

    ap = argparse.ArgumentParser(prog="python -m lcs_sumo.collect", description=__doc__.split("\n")[0])
    ap.add_argument("--routes", required=True, help="suite name (routes/<name>.rou.xml) or file")
    ap.add_argument("--out", required=True, help="output directory (resumed if it has a manifest)")
    ap.add_argument("--every", type=int, default=5, help="sample every K steps (5 = 4 Hz)")
    ap.add_argument("--limit", type=int, default=None, help="only the first N routes")
    ap.add_argument("--workers", type=int, default=1, help="processes (one SUMO each)")
    ap.add_argument("--route-stride", type=int, default=1,
                    help="only every K-th route of the suite (e.g. a DAgger round's subset)")
    ap.add_argument("--route-offset", type=int, default=0,
                    help="with --route-stride K: start at the suite's route I (0 <= I < K), so "
                         "that K collections take disjoint subsets")
    ap.add_argument("--seed", type=int, default=0, help="perturbation seed")
    ap.add_argument("--perturb-prob", type=float, default=PerturbConfig().prob,
                    help="perturbation chance per segment (0 disables)")
    ap.add_argument("--dagger", default=None, metavar="CKPT",
                    help="DAgger: this checkpoint's policy drives (mixed with the expert, "
                         "--beta) and the expert labels every sample")
    ap.add_argument("--beta", type=float, default=0.5,
                    help="DAgger: chance per decision that the expert steers")
    ap.add_argument("--observation", default="nav", metavar="PRESET",
                    help="BEV channel preset recorded: nav (default), route (the planned "
                         "route drawn, for the ablation only) or v1 (the FiLM model's)")
    ap.add_argument("--starts", default="base", choices=("base", "mixed"),
                    help="base: every route starts at its base (as evaluation); mixed: each "
                         "route at its base, standing at its first stop line or on its first "
                         "roundabout ring (drawn per route)")
    ap.add_argument("--retry-crashed", action="store_true",
                    help="on resume, collect again the routes recorded as Crashed")
    ap.add_argument("--no-progress", action="store_true", help="no progress bar")
    return ap


def main(argv: list[str] | None = None) -> int:
    from lcs_sumo.expert.collector import CollectConfig
    from lcs_sumo.expert.perturb import PerturbConfig

    a = build_parser().parse_args(argv)
    if a.every < 1:
        raise InputFileError(f"expected --every >= 1, got {a.every}")
    if a.workers < 1:
        raise InputFileError(f"expected --workers >= 1, got {a.workers}")
    try:
        pc = PerturbConfig(prob=a.perturb_prob)
    except ValueError as exc:
        raise InputFileError(str(exc)) from None
    try:
        cfg = CollectConfig(every=a.every, seed=a.seed, perturb=a.perturb_prob > 0,
                            perturbation=pc, dagger_beta=a.beta, starts=a.starts)
    except ValueError as exc:
        raise InputFileError(str(exc)) from None
    m = collect(a.routes, a.out, cfg, limit=a.limit, workers=a.workers,
                progress=not a.no_progress, dagger=a.dagger, stride=a.route_stride,
                observation=a.observation, offset=a.route_offset,
                retry_crashed=a.retry_crashed)
    n = sum(s["n"] for s in m["shards"])
    wall = sum(r["wall_time_s"] for r in m["route_status"].values())
    print(f"{a.out}: {len(m['done_routes'])} routes done, {len(m['shards'])} shards, {n} samples"
          + (f", {n / wall:.1f} samples/s of route wall time" if wall > 0 else ""))
    return 0
