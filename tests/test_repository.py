"""The repository stands alone: no machine paths, no references to files outside it.

Two checks: the tracked files (``git ls-files``; skipped outside a git checkout) name no
absolute machine path and point at nothing outside the repository; and a real run folder's
``run.json`` stores its paths relative to the repository root.
"""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from lcs_sumo.paths import models_dir, repo_relative, repo_relative_paths, repo_root, routes_dir

#: An absolute path on a development machine (not a URL's path, which follows a host name).
MACHINE_PATH = re.compile(r"(?<![\w.:/-])/(?:work|tmp|root|home|Users|mnt|scratch)/")
#: References to files that users of the repository do not have.
OUTSIDE_REFERENCES = (
    # (character classes keep this file's own text free of the words it looks for)
    re.compile(r"(?<![\w.-])shared[/]"),  # the development workspace's shared folder
    re.compile(r"lcs_pa[p]er"),  # the paper's source file
    re.compile(r"(?<![.\w])\.\./"),  # a parent folder ("../"), not an ellipsis ("...")
    re.compile(r"(?<!docs/)\bDESIGN\.md"),  # a design note other than docs/DESIGN.md
    re.compile(r"\bDESIGN (?:§|section)"),  # section numbers of that note
)
THIS_FILE = Path(__file__).resolve()


def _tracked_files() -> list[Path]:
    root = repo_root()
    git = shutil.which("git")
    if git is None:
        pytest.skip("git is not installed")
    probe = subprocess.run([git, "-C", str(root), "rev-parse", "--is-inside-work-tree"],
                           capture_output=True, text=True)
    if probe.returncode != 0 or probe.stdout.strip() != "true":
        pytest.skip(f"{root} is not a git checkout")
    out = subprocess.run([git, "-C", str(root), "ls-files", "-z"], capture_output=True,
                         check=True).stdout
    return [root / name for name in out.decode().split("\0") if name]


def _text(path: Path) -> str | None:
    """The file's text, None for a binary file (NUL bytes or not UTF-8) or a missing one."""
    try:
        data = path.read_bytes()
    except OSError:
        return None
    if b"\0" in data:
        return None
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError:
        return None


def _display(path: Path) -> str:
    try:
        return path.resolve().relative_to(repo_root().resolve()).as_posix()
    except ValueError:
        return path.name


def _offences(files: list[Path]) -> list[str]:
    found = []
    for path in files:
        if path.resolve() == THIS_FILE:
            continue
        text = _text(path)
        if text is None:
            continue
        for lineno, line in enumerate(text.splitlines(), 1):
            for pattern in (MACHINE_PATH, *OUTSIDE_REFERENCES):
                if pattern.search(line):
                    found.append(f"{_display(path)}:{lineno}: {line.strip()[:120]}")
                    break
    return found


def test_tracked_files_name_no_machine_path_and_nothing_outside_the_repository():
    files = _tracked_files()
    assert len(files) > 50  # a real checkout, not an empty listing
    offences = _offences(files)
    assert offences == [], "\n".join(offences)


def test_scan_catches_each_kind_of_reference(tmp_path):
    """The scan itself: every pattern fires on its own kind of line, and not on look-alikes.

    The offending lines are assembled at run time, so this file holds none of them itself."""
    def path(*parts: str) -> str:
        return "/".join(parts)

    bad = {
        "abs.json": '{"ckpt": "%s"}' % path("", "work", "main", "models", "default", "seed0",
                                           "model.pt"),
        "tmp.md": "written to " + path("", "tmp", "run", "summary.json"),
        "shared.py": "# see " + path("..", "shared", "paper", "lcs_" + "paper.tex"),
        "design.py": '"""Metrics (DESIGN.md %s6)."""' % "\u00a7",
        "section.py": "# gains from DESIGN %s3" % "\u00a7",
        "parent.md": "[notes](%s)" % path("..", "notes.md"),
    }
    good = {
        "url.xml": '<a xsi:noNamespaceSchemaLocation="http:%s"/>' % path(
            "", "", "sumo.dlr.de", "xsd", "home", "net.xsd"),
        "docs.md": "See docs/DESIGN.md and docs/METRICS.md.",
        "ellipsis.py": 'help="table path (e.g. .../centroids.pt)"',
        "relative.json": '{"ckpt": "models/default/seed0/model.pt"}',
    }
    for name, text in {**bad, **good}.items():
        (tmp_path / name).write_text(text + "\n")
    offences = _offences([tmp_path / n for n in {**bad, **good}])
    flagged = {line.split(":")[0] for line in offences}
    assert flagged == set(bad)


def test_repo_relative_keeps_outside_paths_as_given_and_never_makes_paths_absolute():
    root = repo_root()
    assert repo_relative(root / "models" / "default" / "seed0" / "model.pt") == \
        "models/default/seed0/model.pt"
    assert repo_relative("models/x.pt") == "models/x.pt"  # relative: as given
    outside = "/".join(("", "nonexistent-elsewhere", "model.pt"))
    assert repo_relative(outside) == outside  # outside the repository: as given
    nested = repo_relative_paths({str(root / "a.pt"): [str(root / "b"), 3, None],
                                  "k": (str(root / "c"), "d")})
    assert nested == {"a.pt": ["b", 3, None], "k": ("c", "d")}


def _strings(obj) -> list[str]:
    if isinstance(obj, dict):
        return [s for k, v in obj.items() for s in (*_strings(k), *_strings(v))]
    if isinstance(obj, list):
        return [s for v in obj for s in _strings(v)]
    return [obj] if isinstance(obj, str) else []


@pytest.mark.skipif(not (routes_dir() / "smoke.rou.xml").is_file(),
                    reason="routes/smoke.rou.xml not built")
@pytest.mark.skipif(not (models_dir() / "default" / "seed0" / "model.pt").is_file(),
                    reason="models/default/seed0 not shipped")
def test_run_json_of_a_real_run_stores_repository_relative_paths(tmp_path):
    """One short real episode (SUMO + the shipped seed-0 policy). The suite is given as an
    absolute path inside the repository and the shipped checkpoints are found by the runner
    (both must come out relative); the run folder is given relative to the working directory
    (kept as given)."""
    import lcs_sumo

    out = tmp_path / "run"
    suite = routes_dir() / "smoke.rou.xml"
    cmd = [sys.executable, "-m", "lcs_sumo.run", "--routes", str(suite), "--limit", "1",
           "--seeds", "0", "--policy", "default", "--steering", "none", "--no-media", "--no-report", "--no-progress",
           "--executor", "sequential", "--workers", "1", "--time-cap-s", "5", "--out", "run"]
    package_root = str(Path(lcs_sumo.__file__).resolve().parents[1])
    env = dict(os.environ, LCS_SUMO_ROOT=str(repo_root()), PYTHONPATH=os.pathsep.join(
        p for p in (package_root, os.environ.get("PYTHONPATH", "")) if p))
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=600, env=env,
                          cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    run = json.loads((out / "run.json").read_text())
    assert run["suite"] == "routes/smoke.rou.xml"
    assert [(c["ckpt"], c["table"]) for c in run["checkpoints"]] == [
        ("models/default/seed0/model.pt", "models/default/seed0/centroids.pt")]
    assert run["command"][run["command"].index("--out") + 1] == "run"
    strings = _strings(run)
    assert [s for s in strings if os.path.isabs(s) or str(repo_root()) in s] == []
    assert len(list((out / "records").glob("*.json"))) == 1  # the episode did run


#: The hasattr / getattr(..., default) calls lcs_sumo keeps, each with its reason; any other
#: one is a probe on a contract that should be declared instead (core.driving.Driver,
#: policy.base.Policy, ...). Keys: "path: call" as ast.unparse writes the call.
KEPT_PROBES = {
    # foreign objects: functions, entry points and distributions, numpy/torch values
    "lcs_sumo/cli.py: getattr(main, '__module__', 'lcs_sumo')": "any callable",
    "lcs_sumo/core/registry.py: hasattr(obj, part)": "resolving module:attr of any module",
    "lcs_sumo/core/registry.py: getattr(dist, 'name', '?')": "importlib.metadata distribution",
    "lcs_sumo/core/registry.py: getattr(dist, 'version', '?')": "importlib.metadata distribution",
    "lcs_sumo/core/registry.py: getattr(e.dist, 'name', '')": "importlib.metadata entry point",
    "lcs_sumo/policy/models/checkpoint.py: hasattr(o, 'tolist')": "numpy/torch scalars in JSON",
    "lcs_sumo/policy/checker.py: getattr(t, 'shape', type(t).__name__)": "a plugin's output",
    "lcs_sumo/policy/checker.py: getattr(z, 'shape', type(z).__name__)": "a plugin's output",
    "lcs_sumo/steering/checker.py: getattr(t, 'shape', type(t).__name__)": "a plugin's output",
    "lcs_sumo/steering/steered_driver.py: getattr(bev, 'dtype', type(bev).__name__)":
        "the error message for a BEV that is not an array",
    "lcs_sumo/steering/steered_driver.py: getattr(bev, 'shape', '')":
        "the error message for a BEV that is not an array",
    "lcs_sumo/world/sumo_api.py: getattr(api, '_process', None)": "a libsumo/traci module",
    # the expert reads obs.privileged as an object or a dict (callers outside the episode)
    "lcs_sumo/expert/expert_driver.py: getattr(priv, key, default)": "object or dict",
    # records read back from JSON carry fewer fields than in memory
    "lcs_sumo/report/trajectory.py: getattr(ev, 'x_m', None)": "events from JSON",
    "lcs_sumo/report/trajectory.py: getattr(ev, 'success', None)": "events from JSON",
}


def test_no_new_attribute_probes_in_the_package():
    """A new hasattr(x, name) or getattr(x, name, default) in lcs_sumo/ fails here: declare
    the attribute on the contract (Driver, Policy, SteeringVariant...) instead, or add the
    call to KEPT_PROBES with the reason it must probe."""
    import ast

    root = repo_root()
    found = set()
    for path in sorted((root / "lcs_sumo").rglob("*.py")):
        rel = path.relative_to(root).as_posix()
        for node in ast.walk(ast.parse(path.read_text())):
            if (isinstance(node, ast.Call) and isinstance(node.func, ast.Name)
                    and (node.func.id == "hasattr"
                         or (node.func.id == "getattr" and len(node.args) == 3))):
                found.add(f"{rel}: {ast.unparse(node)}")
    assert sorted(found - set(KEPT_PROBES)) == []
    assert sorted(set(KEPT_PROBES) - found) == []  # a removed probe leaves the list too
