"""Open-loop collapse meters of a learned policy (docs/METRICS.md, "Collapse meters").

On the decision samples of a data set (a LEFT/RIGHT/STRAIGHT command within PROBE_M of its
decision point, mapped to its event through ``route_s``) where the expert's own path is
recognised by the command rule (heading change of the 20 m path: within 45 deg STRAIGHT,
else LEFT or RIGHT; lcs_sumo.core.commands.heading_command):

- **flip test**: for every command c' legal at that approach (the commands of the approach
  road's exits), does the path of F(I, c') execute c' by the same rule? Flip rate = share
  executed, per command, split into conflict commands (prior under the conflict share from
  the approach) and control commands;
- **command sensitivity**: mean distance [m] between the path of F(I, c) and F(I, null),
  beside the expert's separation (the mean distance between the expert's mean paths of two
  commands at the same approach): a collapsed policy barely moves when the command changes.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np

from lcs_sumo.core.commands import Command, heading_command
from lcs_sumo.core.errors import InputFileError
from lcs_sumo.routes.priors import CONFLICT_PRIOR, DECISIONS

#: Decision samples at most this far before their decision point [m] are probed.
PROBE_M = 6.0


def path_command(path_m: np.ndarray) -> Command:
    """The command a 20-point ego-frame path executes: its end heading against the start."""
    d = path_m[-1] - path_m[-4]
    return heading_command(math.atan2(float(d[1]), float(d[0])))


def legal_commands(net: Any, from_edge: str) -> tuple[str, ...]:
    """Names of the decision commands of the approach road's exits."""
    from lcs_sumo.routes.plan import _junction_command

    edge = net.getEdge(from_edge)
    names = set()
    for to, conns in edge.getOutgoing().items():
        res = _junction_command(net, edge, conns[0])
        if res is not None and res[0] in DECISIONS:
            names.add(res[0].name)
    return tuple(sorted(names))


def resolve_checkpoint(policy: str) -> Path:
    """NAME[:CKPT] -> the checkpoint: CKPT, else the shipped policy NAME's seed 0."""
    from lcs_sumo.policy.models.shipped import family_checkpoints

    name, _, ckpt = policy.partition(":")
    path = Path(ckpt) if ckpt else family_checkpoints(name)[0][1]
    if not path.is_file():
        raise InputFileError(f"expected a checkpoint for policy '{policy}', got missing {path}")
    return path


def probe_samples(data_dir: str | Path, max_samples: int) -> list[dict[str, Any]]:
    """The probed decision samples: arrays and their event's town/approach/prior."""
    from lcs_sumo.gap.imbalance import shard_events
    from lcs_sumo.routes.priors import approach_share, load_priors

    table = load_priors()
    out: list[dict[str, Any]] = []
    for _, a, route, events in shard_events(data_dir):
        for k, ref in enumerate(events):
            if ref is None or a["distance"][k] > PROBE_M:
                continue
            if path_command(a["path"][k]).name != ref.command:
                continue  # the rule does not recognise the expert's own manoeuvre here
            share = approach_share(table, route.town, ref.approach)
            out.append({"bev": a["bev"][k], "speed": float(a["speed"][k]),
                        "distance": float(a["distance"][k]), "command": ref.command,
                        "path": a["path"][k], "town": route.town, "approach": ref.approach,
                        "share": share})
    if not out:
        raise InputFileError(f"{data_dir}: no decision samples within {PROBE_M} m to probe")
    if len(out) > max_samples:
        keep = np.linspace(0, len(out) - 1, max_samples).astype(int)
        out = [out[i] for i in keep]
    return out


def _paths(model: Any, samples: list[dict], commands: list[int]) -> np.ndarray:
    import torch

    from lcs_sumo.policy.navigation import Navigation
    from lcs_sumo.policy.models.shipped import as_policy

    policy = as_policy(model)
    with torch.inference_mode():
        bev = torch.from_numpy(np.stack([s["bev"] for s in samples]))
        speed = torch.tensor([s["speed"] for s in samples], dtype=torch.float32)
        dist = torch.tensor([s["distance"] for s in samples], dtype=torch.float32)
        cmd = torch.tensor(commands, dtype=torch.long)
        z = policy.encode(bev, speed, Navigation(cmd, dist))
        path, _ = policy.decode(z)
    return path.numpy()


def flip_report(policy: str, data_dir: str | Path, max_samples: int = 3000,
                batch: int = 256) -> dict[str, Any]:
    """The two open-loop meters of ``policy`` on ``data_dir`` (see the module doc)."""
    import torch

    from lcs_sumo.policy.models.checkpoint import load_checkpoint
    from lcs_sumo.routes.plan import load_net
    from lcs_sumo.towns import town_net_path

    torch.set_num_threads(1)
    ckpt = resolve_checkpoint(policy)
    model = load_checkpoint(ckpt).model.eval()
    samples = probe_samples(data_dir, max_samples)
    nets: dict[str, Any] = {}
    legal: dict[tuple[str, str], tuple[str, ...]] = {}
    for s in samples:
        key = (s["town"], s["approach"])
        if key not in legal:
            net = nets.setdefault(s["town"], load_net(town_net_path(s["town"])))
            legal[key] = legal_commands(net, s["approach"].split("|", 1)[1])
    flips: dict[str, dict[str, list[int]]] = {k: {d.name: [0, 0] for d in DECISIONS}
                                              for k in ("conflict", "control")}
    sens, null_cmd = [], int(Command.NULL)
    for start in range(0, len(samples), batch):
        part = samples[start:start + batch]
        own = _paths(model, part, [int(Command[s["command"]]) for s in part])
        null = _paths(model, part, [null_cmd] * len(part))
        sens.extend(np.linalg.norm(own - null, axis=-1).mean(axis=1).tolist())
        for name in (d.name for d in DECISIONS):
            rows = [i for i, s in enumerate(part) if name in legal[(s["town"], s["approach"])]]
            if not rows:
                continue
            paths = _paths(model, [part[i] for i in rows], [int(Command[name])] * len(rows))
            for i, p in zip(rows, paths):
                share = part[i]["share"]
                kind = "conflict" if share is not None and share[name] < CONFLICT_PRIOR \
                    else "control"
                flips[kind][name][0] += 1
                flips[kind][name][1] += int(path_command(p).name == name)
    rates = {kind: {name: {"n": n, "rate": (ok / n if n else None)}
                    for name, (n, ok) in per.items()} for kind, per in flips.items()}
    return {"policy": policy, "checkpoint": ckpt.name, "samples": len(samples),
            "probe_m": PROBE_M, "flip": rates,
            "sensitivity_m": float(np.mean(sens)),
            "expert_separation_m": expert_separation(samples)}


def expert_separation(samples: list[dict]) -> float:
    """Mean distance [m] between the expert's mean paths of two commands at one approach,
    over the approaches where the probe saw two or more commands."""
    by: dict[str, dict[str, list[np.ndarray]]] = {}
    for s in samples:
        by.setdefault(f"{s['town']}|{s['approach']}", {}).setdefault(s["command"], []).append(
            s["path"])
    seps = []
    for cmds in by.values():
        means = [np.mean(p, axis=0) for p in cmds.values()]
        for i in range(len(means)):
            for j in range(i + 1, len(means)):
                seps.append(float(np.linalg.norm(means[i] - means[j], axis=-1).mean()))
    return float(np.mean(seps)) if seps else float("nan")


def format_flip(rep: dict[str, Any]) -> str:
    lines = [f"policy {rep['policy']} ({rep['checkpoint']}): {rep['samples']} decision samples "
             f"within {rep['probe_m']:.0f} m",
             "| kind | " + " | ".join(d.name for d in DECISIONS) + " |",
             "|---" * (len(DECISIONS) + 1) + "|"]
    for kind, per in rep["flip"].items():
        cells = [f"{v['rate'] * 100:.1f}% (n {v['n']})" if v["rate"] is not None else "-"
                 for v in per.values()]
        lines.append(f"| {kind} | " + " | ".join(cells) + " |")
    lines.append(f"command sensitivity |F(I,c) - F(I,null)|: {rep['sensitivity_m']:.2f} m; "
                 f"expert separation between commands: {rep['expert_separation_m']:.2f} m")
    return "\n".join(lines)
