"""The towns: small SUMO networks built reproducibly from sources in ``networks/``.

``python -m lcs_sumo.towns build [--check] [TOWN ...]`` and ``list``; the catalogue and the
builds are lcs_sumo.towns.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

from lcs_sumo.core.errors import LcsError
from lcs_sumo.paths import networks_dir
from lcs_sumo.towns import build_town, check_all, list_towns, town_info


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="python -m lcs_sumo.towns", description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="cmd", required=True)
    p_build = sub.add_parser("build", help="(re)build towns into networks/ or --out")
    p_build.add_argument("towns", nargs="*", help="town names (default: all)")
    p_build.add_argument("--check", action="store_true", help="rebuild in a temp dir, compare with committed")
    p_build.add_argument("--out", type=Path, default=None, help="output folder (default: networks/)")
    sub.add_parser("list", help="list towns with features")
    return parser


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    if args.cmd == "list":
        for town in list_towns():
            info = town_info(town)
            mark = " (held out)" if info.get("held_out") else ""
            print(f"{town}{mark}: {', '.join(info.get('features', []))}")
        return 0
    towns = args.towns or list_towns()
    for town in towns:
        town_info(town)  # unknown names fail before any build
    if args.check:
        status = check_all(towns)
        for town, same in status.items():
            print(f"{town}: {'ok' if same else 'DIFFERS from committed'}")
        if not all(status.values()):
            raise LcsError(f"expected rebuilt towns to equal committed, got differences in "
                           f"{[t for t, s in status.items() if not s]}")
        return 0
    out_dir = args.out or networks_dir()
    for town in towns:
        t0 = time.perf_counter()
        path = build_town(town, out_dir)
        print(f"{town}: {path} ({time.perf_counter() - t0:.2f} s)")
    return 0
