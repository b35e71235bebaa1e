"""Each claim of the paper beside our number and a verdict: reproduced, not reproduced,
opposite (or not measured, where the study lacks the input, e.g. no data set for the
open-loop part).

Verdict rules. A difference claim (LCS above the baseline, ...) is *reproduced* when the
95% CI of our paired difference lies above zero in the claimed direction, *opposite* when
it lies entirely on the other side, otherwise *not reproduced* (no effect resolved). A
latency claim compares the measured ratio with the paper's: reproduced within
LATENCY_TOLERANCE of it or better. A best-setting claim (w = 3, gamma = 0.1) is reproduced
when that setting has the highest mean DS of its sweep and beats both ends; opposite when
the sweep's best is the setting that turns steering off (w = 1, gamma = 0), i.e. any
steering hurts.
"""

from __future__ import annotations

from typing import Any

import numpy as np

LATENCY_TOLERANCE = 0.1
VERDICTS = ("reproduced", "not reproduced", "opposite", "not measured")


def diff_verdict(ci: list[float] | None, higher_is_better: bool = True) -> str:
    if not ci or any(v is None or not np.isfinite(v) for v in ci):
        return "not measured"
    lo, hi = (ci[0], ci[1]) if higher_is_better else (-ci[1], -ci[0])
    if lo > 0:
        return "reproduced"
    if hi < 0:
        return "opposite"
    return "not reproduced"


def _f(v: Any, digits: int = 2) -> str:
    return "n/a" if v is None or (isinstance(v, float) and not np.isfinite(v)) else f"{v:.{digits}f}"


def _claim(claim: str, paper: str, ours: str, ci95: Any, verdict: str, reason: str
           ) -> dict[str, Any]:
    return {"claim": claim, "paper": paper, "ours": ours, "ci95": ci95, "verdict": verdict,
            "reason": reason}


def _context(offline: dict[str, Any] | None) -> str:
    """Measured facts that explain a steering effect: the gap and the shift sizes (seed 0)."""
    if not offline or not offline.get("seeds"):
        return "no open-loop measurements in this study (run it with --data)"
    s0 = offline["seeds"][0]
    gap, scale = s0.get("gap", {}), s0.get("scale", {})
    by = gap.get("by_command", {})
    ratios = ", ".join(f"{c} {_f(v.get('ratio'))}" for c, v in by.items())
    shift = (scale.get("lcs_shift_over_z_all") or {}).get("0.1")
    cfg = (scale.get("cfg_latent_shift_over_z") or {}).get("3")
    return (f"seed {s0['seed']}: command sensitivity / expert separation at decision events: "
            f"{ratios}; {gap.get('needs_command', 0)} of {gap.get('events', 0)} need the "
            f"command (F(I, null) misses the expert) and "
            f"{_f(100 * (gap.get('ignored_share') or 0), 1)}% of those ignore it; LCS at gamma "
            f"0.1 moves z by {_f(100 * shift if shift else None, 1)}% of |z|, latent CFG at w 3 "
            f"by {_f(100 * cfg if cfg else None, 1)}%")


def _difference_claim(claim: str, paper: str, cmp: dict[str, Any] | None, unit: str,
                      context: str, higher_is_better: bool = True) -> dict[str, Any]:
    if not cmp or cmp.get("diff") is None or not np.isfinite(cmp.get("diff", np.nan)):
        return _claim(claim, paper, "n/a", None, "not measured", "no paired results")
    verdict = diff_verdict(cmp.get("ci95"), higher_is_better)
    ours = f"{cmp['diff']:+.2f} {unit} over {cmp.get('n_routes', cmp.get('n_samples'))} " \
           f"{'samples' if 'n_samples' in cmp else 'routes'}"
    reason = "as claimed" if verdict == "reproduced" else context
    return _claim(claim, paper, ours, cmp.get("ci95"), verdict, reason)


def _sweep_claim(claim: str, paper: str, rows: list[dict[str, Any]], best: float, off: float,
                 context: str) -> dict[str, Any]:
    pts = sorted((r["value"], r.get("ds")) for r in rows if r.get("ds") is not None)
    if len(pts) < 3:
        return _claim(claim, paper, "n/a", None, "not measured", "sweep incomplete")
    values, ds = zip(*pts)
    top = values[int(np.argmax(ds))]
    by = dict(pts)
    row = next(r for r in rows if r["value"] == top)
    ours = f"best {top:g} (DS {by[top]:.2f}); " + ", ".join(f"{v:g}: {d:.1f}" for v, d in pts)
    if top == best and best in by and by[best] > by[values[0]] and by[best] > by[values[-1]]:
        verdict, reason = "reproduced", "as claimed"
    elif top == off:
        verdict = "opposite"
        reason = f"steering off ({off:g}) drives best: {context}"
    else:
        verdict = "not reproduced"
        reason = f"the best setting is {top:g}, not {best:g}; {context}"
    return _claim(claim, paper, ours, row.get("ds_ci_routes"), verdict, reason)


def build_claims(tables: dict[str, Any] | None, offline: dict[str, Any] | None,
                 latency: dict[str, Any] | None) -> list[dict[str, Any]]:
    """The claims list (fields claim, paper, ours, ci95, verdict, reason)."""
    ctx = _context(offline)
    cmp = (tables or {}).get("comparisons", {})
    out = [
        _difference_claim("LCS raises the Driving Score over the unsteered baseline (Table I)",
                          "86.08 -> 87.18 (+1.10)", cmp.get("lcs_vs_none_ds"), "DS", ctx),
        _difference_claim("LCS raises the Success Rate over the unsteered baseline (Table I)",
                          "65.78 -> 71.16 (+5.38)", cmp.get("lcs_vs_none_sr"), "SR points", ctx),
        _difference_claim("Action-space CFG raises the Driving Score (Table I)",
                          "86.08 -> 86.87 (+0.79)", cmp.get("cfg_action_vs_none_ds"), "DS", ctx),
        _difference_claim("Latent-space CFG raises the Driving Score (Table I)",
                          "86.08 -> 87.07 (+0.99)", cmp.get("cfg_latent_vs_none_ds"), "DS", ctx),
        _difference_claim("LCS follows commands better than two-pass CFG",
                          "stronger command adherence (SR 71.16 vs 70.57)",
                          cmp.get("lcs_vs_cfg_action_adherence"), "adherence points", ctx),
    ]
    for ratio, paper_value, claim in (
            ("lcs/cfg_action", 285.75 / 522.44, "LCS costs about half of two-pass CFG"),
            ("lcs/none", 285.75 / 294.84, "LCS costs what the unsteered policy costs")):
        got = [s["ratios"].get(ratio) for s in (latency or {}).get("seeds", [])
               if s.get("ratios", {}).get(ratio) is not None]
        if not got:
            out.append(_claim(claim, f"{paper_value:.3f}", "n/a", None, "not measured",
                              "no latency measurement"))
            continue
        mean = float(np.mean(got))
        ok = mean <= paper_value * (1 + LATENCY_TOLERANCE)
        out.append(_claim(
            claim, f"{paper_value:.3f} (H100)", f"{mean:.3f} ({latency.get('backend')}, CPU, "
            f"1 thread, mean of {len(got)} seeds)", [float(min(got)), float(max(got))],
            "reproduced" if ok else "not reproduced",
            "as claimed (ci95 holds the range over seeds)" if ok else
            f"measured {mean:.3f} > {paper_value:.3f} x {1 + LATENCY_TOLERANCE:g}"))
    for row in (tables or {}).get("table3", []):
        g = row["gamma"]
        paper = {0.1: "87.18 vs 84.25", 0.3: "86.42 vs 82.89"}.get(g, "conditional better")
        out.append(_difference_claim(
            f"Steering from the conditional base beats the unconditional base at gamma {g:g} "
            f"(Table III)", paper, row.get("ds_diff"), "DS", ctx))
    sweeps = (tables or {}).get("sweeps", [])
    for variant, param, best, off, paper in (
            ("cfg_action", "w", 3.0, 1.0, "inverted U, w = 3 best (Fig. 2)"),
            ("cfg_latent", "w", 3.0, 1.0, "inverted U, w = 3 best (Fig. 2)"),
            ("lcs", "gamma", 0.1, 0.0, "inverted U, gamma = 0.1 best (Fig. 4)")):
        rows = [r for r in sweeps if r["variant"] == variant and r["param"] == param]
        out.append(_sweep_claim(f"{variant}: DS peaks at {param} = {best:g}", paper, rows, best,
                                off, ctx))
    ol = (offline or {}).get("openloop", {}).get("lcs_vs_none_l2_avg")
    out.append(_difference_claim("LCS lowers the open-loop average L2 error (nuScenes table)",
                                 "0.90 -> 0.85 m (-0.05)", ol, "m", ctx,
                                 higher_is_better=False))
    return out


def claims_markdown(claims: list[dict[str, Any]], header: str) -> str:
    lines = [header, "", "| claim | paper | ours | 95% CI | verdict | reason |",
             "|---|---|---|---|---|---|"]
    for c in claims:
        ci = c["ci95"]
        ci_text = "-" if not ci else f"[{_f(ci[0], 3)}, {_f(ci[1], 3)}]"
        lines.append(f"| {c['claim']} | {c['paper']} | {c['ours']} | {ci_text} | "
                     f"**{c['verdict']}** | {c['reason']} |")
    return "\n".join(lines) + "\n"
