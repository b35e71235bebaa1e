"""The study's measurements without a simulator: open loop, command gap, steering scale,
latency and latent geometry, per shipped seed, on the held-out (validation-route) samples of
an expert data set.

Definitions (paths in the ego frame [m]; a path distance is the mean L2 over its 20 points):
- **command gap.** At decision events (:func:`decision_events`: a turn or straight command
  within 20 m of its decision point, or a lane-change command, given in its execution
  window), the policy's *command sensitivity* is the path distance between F(I, c) and
  F(I, null). The expert's *command separation* for c is the path distance between the
  expert's mean path over c's decision events and its mean path over every decision event:
  how far the command moves the right answer, on average. Their ratio is near 0 under
  conditional collapse. A low ratio alone is no failure: where the scene already shows the
  way (a turn lane, a junction half crossed), F(I, null) is right too. So an event *needs
  the command* when F(I, null) misses the expert's path by more than half of c's
  separation, and such an event *ignores the command* when F(I, c) removes less than half
  of that miss. ``mean_bias_m`` is the path distance between the policy's and the expert's
  mean paths for c: what is left for class-level steering (LCS) to fix on average.
- **steering scale.** LCS moves z_c by gamma * |delta_c|; CFG in latent space by
  (w - 1) * |z_c - z_0|; both are reported relative to |z_c| (medians over the samples), and
  action-space CFG's shift (w - 1) * |F(I, c) - F(I, null)| in metres.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import torch

from lcs_sumo.core.commands import Command
from lcs_sumo.metrics import stats

#: An event needs the command when F(I, null) misses the expert by more than this share of
#: the command's separation; it ignores the command when F(I, c) removes less than
#: FIXED_SHARE of that miss.
NEEDS_SHARE = 0.5
FIXED_SHARE = 0.5
GAP_COMMANDS = (Command.LEFT, Command.RIGHT, Command.STRAIGHT, Command.CHANGELANELEFT,
                Command.CHANGELANERIGHT)
#: Table II's settings (the study's Table I rows without the expert).
OPENLOOP_SETTINGS = (("none", {}), ("cfg_action", {"w": 3.0}), ("cfg_latent", {"w": 3.0}),
                     ("lcs", {"gamma": 0.1}), ("lcs", {"gamma": 0.1, "centroids": "decision"}))


def decision_events(command: np.ndarray, distance: np.ndarray) -> np.ndarray:
    """bool [N]: decision events (module docstring); lane following is never one."""
    from lcs_sumo.policy.models.centroid_table import decision_mask

    return decision_mask(command, distance) & (np.asarray(command) != int(Command.LANEFOLLOW))


def held_out(data: Any, ckpt: Any, max_samples: int) -> np.ndarray:
    """The checkpoint's validation-route rows of ``data``, evenly thinned to max_samples."""
    from lcs_sumo.policy.training.data import split_indices

    _, val = split_indices(data, list(ckpt.summary.get("val_routes", [])))
    if max_samples and len(val) > max_samples:
        val = val[np.linspace(0, len(val) - 1, max_samples).astype(int)]
    return val


def _path_dist(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return np.linalg.norm(a - b, axis=-1).mean(-1)


@torch.inference_mode()
def paired_passes(model: Any, data: Any, idx: np.ndarray, batch_size: int = 256
                  ) -> dict[str, np.ndarray]:
    """For rows ``idx``: z_c and z_0 norms, |z_c - z_0|, the paths of F(I, c) and F(I, null)."""
    from lcs_sumo.policy.navigation import Navigation
    from lcs_sumo.policy.models.shipped import as_policy

    out: dict[str, list] = {k: [] for k in ("zc_norm", "zdiff_norm", "path_c", "path_0", "zc")}
    m = as_policy(model)
    for start in range(0, len(idx), batch_size):
        b = data.batch(idx[start:start + batch_size])
        nav = Navigation(b["command"], b["distance"])
        zc = m.encode(b["bev"], b["speed"], nav)
        z0 = m.encode(b["bev"], b["speed"], nav.null())
        out["zc_norm"].append(zc.flatten(1).norm(dim=1).numpy())
        out["zdiff_norm"].append((zc - z0).flatten(1).norm(dim=1).numpy())
        out["path_c"].append(m.decode(zc)[0].numpy())
        out["path_0"].append(m.decode(z0)[0].numpy())
        out["zc"].append(zc.flatten(1).numpy())
    return {k: np.concatenate(v) for k, v in out.items()}


def command_gap(passes: dict[str, np.ndarray], data: Any, idx: np.ndarray) -> dict[str, Any]:
    """Per command: sensitivity, expert separation, their ratio, the share of events that
    need the command and the share of those that ignore it, the mean bias (docstring)."""
    cmd, dist = data.command[idx], data.distances[idx]
    events = decision_events(cmd, dist)
    expert = data.path[idx]
    sens = _path_dist(passes["path_c"], passes["path_0"])
    err_0 = _path_dist(passes["path_0"], expert)
    err_c = _path_dist(passes["path_c"], expert)
    if not events.any():
        return {"events": 0, "by_command": {}}
    marginal = expert[events].mean(0)
    by: dict[str, Any] = {}
    for c in GAP_COMMANDS:
        rows = events & (cmd == int(c))
        if not rows.any():
            continue
        sep = float(_path_dist(expert[rows].mean(0), marginal))
        needs = err_0[rows] > NEEDS_SHARE * sep
        ignored = needs & (err_c[rows] > (1 - FIXED_SHARE) * err_0[rows])
        by[c.name] = {"events": int(rows.sum()), "sensitivity_m": float(sens[rows].mean()),
                      "expert_separation_m": sep,
                      "ratio": float(sens[rows].mean() / sep) if sep > 0 else None,
                      "null_error_m": float(err_0[rows].mean()),
                      "cond_error_m": float(err_c[rows].mean()),
                      "needs_command": int(needs.sum()),
                      "ignored_share": float(ignored.sum() / needs.sum()) if needs.any() else 0.0,
                      "mean_bias_m": float(_path_dist(passes["path_c"][rows].mean(0),
                                                      expert[rows].mean(0)))}
    needed = sum(v["needs_command"] for v in by.values())
    ignored_n = sum(v["ignored_share"] * v["needs_command"] for v in by.values())
    return {"events": int(events.sum()), "by_command": by, "needs_command": needed,
            "ignored_share": ignored_n / needed if needed else 0.0}


def steering_scale(passes: dict[str, np.ndarray], table: Any, data: Any, idx: np.ndarray,
                   gammas: tuple[float, ...], ws: tuple[float, ...]) -> dict[str, Any]:
    """LCS and CFG shifts relative to |z_c| (module docstring)."""
    cmd = data.command[idx]
    zc = np.maximum(passes["zc_norm"], 1e-12)
    out: dict[str, Any] = {"z_norm_median": float(np.median(passes["zc_norm"]))}
    for centroids in ("all", "decision"):
        try:
            shifts = table.shifts(centroids).flatten(1).norm(dim=1).numpy()
        except Exception:  # noqa: BLE001 - a table without decision centroids
            continue
        rel = shifts[cmd] / zc
        out[f"delta_over_z_{centroids}"] = {
            Command(c).name: float(np.median(rel[cmd == c])) for c in np.unique(cmd) if c}
        out[f"lcs_shift_over_z_{centroids}"] = {f"{g:g}": float(g * np.median(rel))
                                               for g in gammas}
    dz = passes["zdiff_norm"] / zc
    act = _path_dist(passes["path_c"], passes["path_0"])
    out["cfg_latent_shift_over_z"] = {f"{w:g}": float((w - 1) * np.median(dz)) for w in ws}
    out["cfg_action_shift_m"] = {f"{w:g}": float((w - 1) * np.mean(act)) for w in ws}
    return out


def openloop_rows(model: Any, table: Any, data: Any, idx: np.ndarray, registry: Any
                  ) -> dict[str, dict[str, Any]]:
    """Table II metrics per setting (variants from the steering ``registry``) and the
    per-sample average L2 (for paired CIs)."""
    from lcs_sumo.policy.training.openloop_metrics import T_INDEX, openloop_metrics, predict_all
    from lcs_sumo.study.closed_loop import spec_text

    out = {}
    for name, params in OPENLOOP_SETTINGS:
        variant = registry.create(name, **params)
        path, speed = predict_all(model, variant, table, data, idx)
        m = openloop_metrics(path, speed, data, idx)
        err = np.linalg.norm(speed - data.speed_wps[idx], axis=-1)
        m["per_sample_l2_avg"] = err[:, list(T_INDEX.values())].mean(1)
        out[spec_text(registry, name, **params)] = m
    return out


def latency(ckpt: Any, table: Any, reg: Any, n: int = 300) -> dict[str, Any]:
    """Per-decision model latency [ms] of the Table I settings (from the steering registry
    ``reg``) on the default runtime."""
    from lcs_sumo.policy.runtimes.backends import backend_name, wrap_model
    from lcs_sumo.steering.latency import latency_ratios, measure_latency

    variants = {"none": reg.create("none"), "cfg_action": reg.create("cfg_action", w=3.0),
                "cfg_latent": reg.create("cfg_latent", w=3.0),
                "lcs": reg.create("lcs", gamma=0.1)}
    model = wrap_model(ckpt.model, "auto")
    ms = measure_latency(model, variants, n=n, threads=1, table=table)
    return {"backend": backend_name(model), "latency_ms": ms, "ratios": latency_ratios(ms)}


def pca_2d(z):
    """(coords [N, 2], explained variance ratio [2]) by SVD of the centred matrix."""
    import numpy as np

    x = z - z.mean(0, keepdims=True)
    _, s, vt = np.linalg.svd(x, full_matrices=False)
    var = s ** 2
    return x @ vt[:2].T, var[:2] / max(var.sum(), 1e-12)


def separation_score(z, labels) -> float:
    """Mean squared distance of command centroids to the global mean / mean within-command variance."""
    import numpy as np

    mu_g = z.mean(0)
    cls = [c for c in np.unique(labels)]
    between = np.mean([np.sum((z[labels == c].mean(0) - mu_g) ** 2) for c in cls])
    within = np.mean([np.mean(np.sum((z[labels == c] - z[labels == c].mean(0)) ** 2, axis=1))
                      for c in cls])
    return float(between / max(within, 1e-12))


def latent_figure(zc: np.ndarray, cmd: np.ndarray, path: Path, seed: int = 0) -> dict[str, Any]:
    """Fig. 3: PCA and t-SNE of z = f(I, c) coloured by command; the separation score."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from sklearn.manifold import TSNE

    pca, var = pca_2d(zc)
    perplexity = float(min(30.0, max(2.0, (len(zc) - 1) / 3.0)))
    tsne = TSNE(n_components=2, perplexity=perplexity, random_state=seed,
                init="pca").fit_transform(zc)
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.6))
    for ax, xy, title in ((axes[0], pca, f"PCA ({var.sum() * 100:.0f}% variance)"),
                          (axes[1], tsne, "t-SNE")):
        for c in np.unique(cmd):
            sel = cmd == c
            ax.scatter(xy[sel, 0], xy[sel, 1], s=4, alpha=0.5, label=Command(int(c)).name)
        ax.set_title(title)
        ax.set_xticks([])
        ax.set_yticks([])
    axes[1].legend(markerscale=4, fontsize=8, loc="best")
    fig.suptitle("Latent z = f(I, c) of held-out samples by command")
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return {"pca_explained": [float(v) for v in var], "separation": separation_score(zc, cmd),
            "samples": int(len(zc))}


def summarize_openloop(per_seed: list[dict[str, dict[str, Any]]], registry: Any
                       ) -> dict[str, Any]:
    """Mean +- std over seeds per setting, and lcs - none average L2 with a paired bootstrap
    CI over the pooled held-out samples (setting texts from the steering ``registry``)."""
    from lcs_sumo.study.closed_loop import spec_text

    cols = ("l2_1s", "l2_2s", "l2_2.5s", "l2_avg", "collision_rate", "expert_collision_rate")
    rows = {}
    for s in per_seed[0]:
        rows[s] = {c: list(stats.mean_std([p[s][c] for p in per_seed])) for c in cols}
    none, lcs = spec_text(registry, "none"), spec_text(registry, "lcs", gamma=0.1)
    a = np.concatenate([p[lcs]["per_sample_l2_avg"] for p in per_seed])
    b = np.concatenate([p[none]["per_sample_l2_avg"] for p in per_seed])
    d = stats.paired_difference(a, b)
    return {"rows": rows, "lcs_vs_none_l2_avg": {"diff": d["diff"], "ci95": [d["ci_lo"],
                                                                            d["ci_hi"]],
                                                 "n_samples": d["n_routes"]}}
