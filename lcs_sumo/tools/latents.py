"""Latent geometry plot (paper Fig. 3): ``python -m lcs_sumo.latents --ckpt C --data D --out PNG``.

Left: 2-D PCA (numpy SVD of the centred, flattened latents z = f(I, c) [30*H]) of held-out
samples, coloured by their command; the command centroids are marked. Right: the command
distribution of those samples. Also prints the explained variance of the two components and
the ratio of between-centroid to within-command spread (a clustering score, higher = more
separated). t-SNE is not included (no scikit-learn dependency).
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from lcs_sumo.core.errors import InputFileError
from lcs_sumo.study.offline import pca_2d, separation_score


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m lcs_sumo.latents", description=__doc__.split("\n")[0])
    p.add_argument("--ckpt", required=True, help="checkpoint whose latents are plotted "
                   "(e.g. models/default/seed0/model.pt)")
    p.add_argument("--data", required=True, help="expert data set holding its validation "
                   "routes (e.g. data/nav2_mixed)")
    p.add_argument("--out", required=True, help="PNG path")
    p.add_argument("--split", choices=("val", "train"), default="val",
                   help="which routes of the checkpoint's split: val (held out, default) or train")
    p.add_argument("--max-samples", type=int, default=4000, help="samples plotted, evenly "
                   "spaced over the split (0 = all; default 4000)")
    p.add_argument("--threads", type=int, default=2, help="torch CPU threads (default 2)")
    return p


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    for flag, value, low in (("--max-samples", args.max_samples, 0), ("--threads", args.threads, 1)):
        if value < low:
            raise InputFileError(f"expected {flag} >= {low}, got {value}")
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
    import torch

    from lcs_sumo.core.commands import Command
    from lcs_sumo.policy.models.checkpoint import load_checkpoint
    from lcs_sumo.policy.training.data import load_expert_data, split_indices
    from lcs_sumo.policy.navigation import Navigation
    from lcs_sumo.policy.models.shipped import ModelPolicy

    torch.set_num_threads(max(1, args.threads))
    ck = load_checkpoint(args.ckpt)
    data = load_expert_data(args.data)
    tr, va = split_indices(data, list(ck.summary.get("val_routes", [])))
    idx = va if args.split == "val" else tr
    if len(idx) < 3:
        raise InputFileError(f"expected at least 3 {args.split} samples, got {len(idx)}")
    if args.max_samples and len(idx) > args.max_samples:
        idx = idx[np.linspace(0, len(idx) - 1, args.max_samples).astype(int)]
    zs = []
    policy = ModelPolicy(ck.model)
    with torch.inference_mode():
        for s in range(0, len(idx), 256):
            b = data.batch(idx[s:s + 256])
            nav = Navigation(b["command"], b["distance"])
            zs.append(policy.encode(b["bev"], b["speed"], nav).flatten(1).numpy())
    z = np.concatenate(zs).astype(np.float64)
    labels = data.command[idx]
    xy, evr = pca_2d(z)
    score = separation_score(z, labels)
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(11, 4.6), gridspec_kw={"width_ratios": [1.4, 1]})
    cmap = plt.get_cmap("tab10")
    present = [c for c in Command if c is not Command.NULL and np.any(labels == int(c))]
    for c in present:
        m = labels == int(c)
        ax.scatter(xy[m, 0], xy[m, 1], s=5, alpha=0.5, color=cmap(int(c)), label=c.name.lower())
        ax.scatter(*xy[m].mean(0), s=120, marker="X", color=cmap(int(c)), edgecolor="k")
    ax.set_xlabel(f"PC1 ({100 * evr[0]:.1f}%)")
    ax.set_ylabel(f"PC2 ({100 * evr[1]:.1f}%)")
    ax.set_title(f"f(I, c) of {len(idx)} {args.split} samples (separation {score:.2f})")
    ax.legend(fontsize=8, markerscale=3)
    counts = [int(np.sum(data.command[idx] == int(c))) for c in Command if c is not Command.NULL]
    names = [c.name.lower() for c in Command if c is not Command.NULL]
    bx.bar(range(len(names)), counts, color=[cmap(i) for i in range(1, len(names) + 1)])
    bx.set_xticks(range(len(names)), names, rotation=30, ha="right", fontsize=8)
    bx.set_title("command distribution")
    fig.tight_layout()
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=120)
    plt.close(fig)
    info = {"n": int(len(idx)), "split": args.split, "explained_variance": evr.tolist(),
            "separation": score, "counts": dict(zip(names, counts)), "checkpoint": ck.sha256}
    out.with_suffix(".json").write_text(json.dumps(info, indent=1))
    print(f"wrote {out}: PC1+PC2 explain {100 * evr.sum():.1f}%, separation {score:.2f}")
    return 0
