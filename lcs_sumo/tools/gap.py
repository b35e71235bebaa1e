"""``python -m lcs_sumo.gap imbalance|flip``: make log-like data, measure a policy's collapse.

- ``imbalance --data DIR --rho R --out DIR``: the data set in which each approach's dominant
  manoeuvre has share rho (lcs_sumo.gap.imbalance).
- ``noise --data DIR --rate Q --out DIR``: the data set in which a share Q of the decision
  events carry another legal command, as navigation errors in logs do (lcs_sumo.gap.noise).
- ``late --data DIR --announce L --out DIR``: the data set whose junction commands are
  given only L m before the junction, as a late navigation system gives them; a model trained
  on it reads the same late input when it drives (lcs_sumo.gap.late).
- ``flip --policy NAME[:CKPT] --data DIR``: the open-loop collapse meters of a policy on a
  data set's decision samples (lcs_sumo.gap.flip): flip rate per command on conflict and
  control samples, and the command sensitivity against the expert's separation.
- ``study --suite NAME=CSV[,CSV] ... --out DIR``: the gap study's tables and claims per
  (policy, suite) from run results (lcs_sumo.gap.study).
"""

from __future__ import annotations

import argparse
import json

from lcs_sumo.cli import OneLineParser


def build_parser() -> argparse.ArgumentParser:
    ap = OneLineParser(prog="python -m lcs_sumo.gap", description=__doc__,
                 formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="cmd", required=True)
    for name, what, flag, value_help, seed_help in (
            ("imbalance", "subsample minority manoeuvres to a dominant share rho", "--rho",
             "dominant share per approach", "seed of the events dropped"),
            ("noise", "give a share of decision events another legal command", "--rate",
             "chance that a decision event carries a wrong command",
             "seed of the events relabelled"),
            ("late", "announce junction commands only L m before the junction", "--announce",
             "metres before the decision point from which a junction's command is given",
             None)):
        d = sub.add_parser(name, help=what)
        d.add_argument("--data", required=True, help="collected data set (with route_s)")
        d.add_argument(flag, type=float, required=True, help=value_help)
        d.add_argument("--out", required=True, help="output data set folder")
        if seed_help:
            d.add_argument("--seed", type=int, default=0, help=seed_help)
    f = sub.add_parser("flip", help="open-loop flip test and command sensitivity")
    f.add_argument("--policy", default="default",
                   help="NAME or NAME:CHECKPOINT of a learned policy (default: the shipped "
                        "model, seed 0)")
    f.add_argument("--data", required=True, help="data set whose decision samples are probed")
    f.add_argument("--max-samples", type=int, default=3000,
                   help="decision samples probed at most (evenly spread)")
    f.add_argument("--json", action="store_true", help="print JSON")
    s = sub.add_parser("study", help="tables and claims per (policy, suite) from run results")
    s.add_argument("--suite", action="append", required=True, metavar="NAME=CSV[,CSV]",
                   help="a suite and its results.csv files (later files win for a task); "
                        "repeat per suite")
    s.add_argument("--dropout", action="append", default=[], metavar="P=CSV[,CSV]",
                   help="the dropout figure: a training p_drop and the results.csv files of "
                        "the policy trained with it; repeat per p_drop")
    s.add_argument("--tune", default="", metavar="CSV[,CSV]",
                   help="results.csv files of one policy at several strengths on the held-apart "
                        "tuning suite (town_conflict_tune): the tuning table and picked strengths")
    s.add_argument("--tuned", default=None, metavar="SUITE=CSV[,CSV]",
                   help="with --tune: results.csv files of the picked strengths on one of the "
                        "--suite suites, reported beside the paper's defaults there")
    s.add_argument("--flip", default="", help="comma-separated flip reports (gap flip --json)")
    s.add_argument("--policies", default="default,imbalanced",
                   help="policies reported (default: default,imbalanced)")
    s.add_argument("--out", required=True, help="study folder (GAP.md, claims.json, gap.json)")
    return ap


def _named_files(item: str, form: str) -> tuple[str, list[str]]:
    """``NAME=A,B`` -> (NAME, [A, B]); a one-line UsageError naming ``form`` otherwise."""
    from lcs_sumo.core.errors import UsageError

    name, sep, files = item.partition("=")
    if not sep or not name or not files:
        raise UsageError(f"expected {form}, got '{item}'")
    return name, [f for f in files.split(",") if f]


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    if args.cmd == "imbalance":
        from lcs_sumo.gap.imbalance import subsample

        m = subsample(args.data, args.out, args.rho, args.seed)
        info = m["imbalance"]
        print(f"{args.out}: rho {info['rho']}: {info['samples']} samples, dropped "
              f"{info['dropped_events']} of {info['decision_events']} decision events; "
              f"dominant share {info['dominant_share']}")
    elif args.cmd == "noise":
        from lcs_sumo.gap.noise import noise_summary, relabel

        print(f"{args.out}: {noise_summary(relabel(args.data, args.out, args.rate, args.seed))}")
    elif args.cmd == "late":
        from lcs_sumo.gap.late import late_summary, relabel_late

        print(f"{args.out}: {late_summary(relabel_late(args.data, args.out, args.announce))}")
    elif args.cmd == "study":
        from lcs_sumo.core.errors import UsageError
        from lcs_sumo.gap.study import build_study

        suites = dict(_named_files(item, "--suite NAME=CSV[,CSV]") for item in args.suite)
        dropout = {}
        for item in args.dropout:
            value, files = _named_files(item, "--dropout P=CSV[,CSV]")
            try:
                dropout[float(value)] = files
            except ValueError:
                raise UsageError(f"expected --dropout P=CSV[,CSV] with a number P, got "
                                 f"'{item}'") from None
        build_study(suites, args.out, [f for f in args.flip.split(",") if f],
                    tuple(p for p in args.policies.split(",") if p), dropout or None,
                    [f for f in args.tune.split(",") if f] or None,
                    _named_files(args.tuned, "--tuned SUITE=CSV[,CSV]") if args.tuned else None)
        print(f"wrote {args.out}/GAP.md, claims.json and gap.json")
    else:
        from lcs_sumo.gap.flip import flip_report, format_flip

        rep = flip_report(args.policy, args.data, args.max_samples)
        print(json.dumps(rep, indent=1) if args.json else format_flip(rep))
    return 0
