"""BEV cost per frame with N vehicles in view: ``python -m lcs_sumo.observe.benchmark``.

The frames and what they time: lcs_sumo.observe.benchmark.
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
from pathlib import Path

from lcs_sumo.observe.benchmark import bench_presets
from lcs_sumo.observe.bev import DEFAULT_PRESET, OBSERVATION_PRESETS


def _default_net(tmp: str) -> str:
    root = Path(__file__).resolve().parents[2] / "networks"
    nets = sorted(root.glob("*.net.xml"))
    if nets:
        return str(nets[0])
    out = os.path.join(tmp, "grid.net.xml")
    exe = os.path.join(os.path.dirname(sys.executable), "netgenerate")
    subprocess.run([exe, "--grid", "--grid.number", "5", "--grid.length", "150",
                    "--default.lanenumber", "2", "--sidewalks.guess", "--tls.guess", "-o", out],
                   check=True, capture_output=True)
    return out


def build_parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="python -m lcs_sumo.observe.benchmark",
                                 description=__doc__.splitlines()[0])
    ap.add_argument("--net", help="a .net.xml (default: first networks/*.net.xml, else a grid)")
    ap.add_argument("--vehicles", type=int, default=100, help="vehicles in view (default 100)")
    ap.add_argument("--frames", type=int, default=500, help="frames rendered per preset "
                    "(default 500)")
    ap.add_argument("--preset", action="append", metavar="NAME",
                    help=f"a BEV preset to time, repeatable (default: v1 and {DEFAULT_PRESET}; "
                         f"known: {', '.join(OBSERVATION_PRESETS)})")
    return ap


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    presets = tuple(dict.fromkeys(args.preset or ("v1", DEFAULT_PRESET)))
    with tempfile.TemporaryDirectory() as tmp:
        net = args.net or _default_net(tmp)
        res = bench_presets(net, presets, args.vehicles, args.frames)
    first = res[presets[0]]
    print(f"BEV of {first['net']} ({first['map_px'][0]}x{first['map_px'][1]} px map, static "
          f"map {first['static_map_s']:.2f} s), {first['n_vehicles']} vehicles, "
          f"{first['frames']} frames:")
    for name, r in res.items():
        ratio = r["ms_per_frame_mean"] / first["ms_per_frame_mean"]
        print(f"  {name:>6} ({len(r['channels'])} ch): {r['ms_per_frame_mean']:.3f} ms/frame "
              f"mean, {r['ms_per_frame_p50']:.3f} p50, {r['ms_per_frame_p95']:.3f} p95 "
              f"({ratio:.2f}x {presets[0]})")
    return 0
