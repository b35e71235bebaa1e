"""The README is a user guide that stays true: its sections in order, its test command the
one CI runs, and its plugin examples passing the harness's own contract checkers."""

from __future__ import annotations

import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
README = (ROOT / "README.md").read_text()
SECTIONS = ["Quickstart", "Set-up", "What a run writes", "Commands", "Bring your own policy",
            "Write your own steering variant", "Gymnasium environment", "Where the docs are"]


def _python_block(section: str) -> str:
    body = README.split(f"## {section}", 1)[1].split("\n## ", 1)[0]
    (code,) = re.findall(r"```python\n(.*?)```", body, re.S)
    return code


def test_readme_is_short_with_its_sections_in_order():
    assert len(README.splitlines()) <= 250
    heads = re.findall(r"^## (.+)$", README, re.M)
    where = [next(i for i, h in enumerate(heads) if h.startswith(s)) for s in SECTIONS]
    assert where == sorted(where), heads
    assert README.index("| none (no steering) |") < README.index("## Quickstart")
    assert not re.search(r"(?<!Stage)(?:^|\s)(?:I|my|My|me)[\s,.;:]", README)  # no first person
    assert not re.search(r"\b(?=[0-9a-f]*[a-f])(?=[0-9a-f]*[0-9])[0-9a-f]{7,40}\b", README)
    assert not re.search(r"20\d\d-\d\d-\d\d", README)  # dated stories: reports/bench/


def test_readme_test_command_is_the_one_ci_runs():
    ci = (ROOT / ".ci" / "run").read_text().splitlines()
    (command,) = [line for line in ci if line.startswith("python3 -m venv") and "pytest" in line]
    assert f"\n{command}\n" in README


def test_readme_headline_table_is_the_reference_summary():
    import json

    summary = json.loads((ROOT / "reports" / "reference" / "summary.json").read_text())
    for label, key in (("none (no steering)", "none"), ("cfg_action (w = 3)", "cfg_action"),
                       ("cfg_latent (w = 3)", "cfg_latent"), ("lcs (gamma = 0.1)", "lcs"),
                       ("expert (privileged)", "Expert (privileged)")):
        v = summary["variants"][key]
        row = next(line for line in README.splitlines() if line.startswith(f"| {label} |"))
        assert f"{v['ds']:.2f}" in row and f"[{v['ds_ci'][0]:.2f}, {v['ds_ci'][1]:.2f}]" in row
        assert f"{v['sr']:.2f}" in row and f"[{v['sr_ci'][0]:.2f}, {v['sr_ci'][1]:.2f}]" in row


def test_readme_commands_table_names_every_tool():
    table = README.split("## Commands", 1)[1].split("\n## ", 1)[0]
    for tool in ("run", "sweep", "study", "report", "openloop", "collect", "train", "centroids",
                 "latents", "routes summary", "routes generate", "routes build-suites",
                 "towns list", "towns build", "bench", "regression"):
        assert f"`python -m lcs_sumo.{tool}" in table, tool
    assert "--dry-run" in table and "report --compare RUN_A RUN_B" in table


def test_readme_steering_variant_passes_check_variant():
    from lcs_sumo.steering.checker import check_variant

    ns: dict = {}
    exec(compile(_python_block("Write your own steering variant"), "README", "exec"), ns)
    variant = check_variant(ns["AmplifiedLatent"], {"alpha": 0.3})
    assert variant.config == {"name": "amplified", "alpha": 0.3} and variant.num_passes == 2


def test_readme_policy_passes_check_policy():
    from lcs_sumo.policy.checker import check_policy

    ns: dict = {}
    exec(compile(_python_block("Bring your own policy"), "README", "exec"), ns)
    check_policy(ns["MyPolicy"])


def test_readme_gymnasium_examples_run_as_scripts(tmp_path):
    """The single-env and the vectorised example, each as a script of its own (the vector
    one's forkserver workers import it again, which is what its ``__main__`` guard is for);
    each prints what it ended with, so a script that silently does nothing fails."""
    import subprocess
    import sys

    body = README.split("## Gymnasium environment", 1)[1].split("\n## ", 1)[0]
    single, vector = re.findall(r"```python\n(.*?)```", body, re.S)
    checks = {"single": (single + 'print(info["status"], round(info["ds"], 3))\n',
                         r"^Completed \d+\.\d+$"),
              "vector": (vector + '    print(obs["bev"].shape, reward.shape)\n',
                         r"^\(2, 10, 96, 96\) \(2,\)$")}
    for name, (code, expected) in checks.items():
        script = tmp_path / f"{name}.py"
        script.write_text(code)
        done = subprocess.run([sys.executable, str(script)], capture_output=True, text=True,
                              timeout=300, cwd=tmp_path)
        assert done.returncode == 0, (name, done.stderr[-2000:])
        assert re.match(expected, done.stdout.strip().splitlines()[-1]), (name, done.stdout)


def test_readme_regimes_table_is_the_gap_study():
    """The two-regimes rows are reports/gap/gap.json's conflict adherence and DS."""
    import json

    gap = json.loads((ROOT / "reports" / "gap" / "gap.json").read_text())["suites"]
    for policy in ("default", "imbalanced"):
        d = gap["town_conflict"][policy]
        conflict = {r["variant"]: r["conflict"] for r in d["gap"]}
        row = next(line for line in README.splitlines()
                   if line.startswith(f"| town_conflict, {policy} |"))
        want = " / ".join(f"{conflict[v]:.1f}" for v in ("none", "lcs", "cfg_action"))
        ds = " / ".join(f"{d['variants'][v]['ds']:.2f}" for v in ("none", "lcs", "cfg_action"))
        assert want in row and ds in row, (row, want, ds)
