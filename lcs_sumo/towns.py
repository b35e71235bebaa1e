"""The towns: small SUMO networks built reproducibly from sources in ``networks/``.

``networks/towns.json`` lists each town with its features and a build recipe (the SUMO tool and
its arguments, relative paths resolved against ``networks/``); the built
``networks/<town>.net.xml`` is committed so that routes and BEV rasters never depend on a
rebuild. ``python -m lcs_sumo.towns build --check`` rebuilds every town into a temporary
folder and compares it with the committed file (the header comment, which records options,
paths and the date, is ignored).
"""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

from lcs_sumo.core.errors import InputFileError, NetworkError, UnknownNameError
from lcs_sumo.paths import networks_dir

TOOLS = ("netconvert", "netgenerate")
FEATURES = (
    "tls_protected_left",
    "priority",
    "t_junction",
    "roundabout",
    "multilane_turn_lanes",
    "highway_ramps",
    "sidewalks",
    "crossings",
    "irregular",
)
_HEADER_COMMENT = re.compile(r"<!--.*?-->\s*", re.DOTALL)


def _catalogue() -> dict[str, dict]:
    """Read ``networks/towns.json`` (re-read on every call: no module state)."""
    path = networks_dir() / "towns.json"
    try:
        data = json.loads(path.read_text())
    except FileNotFoundError as exc:
        raise InputFileError(f"expected a town catalogue at {path}, got no file") from exc
    except json.JSONDecodeError as exc:
        raise InputFileError(f"expected valid JSON in {path}, got {exc}") from exc
    if not isinstance(data, dict):
        raise InputFileError(f"expected a JSON object in {path}, got {type(data).__name__}")
    return data


def list_towns() -> list[str]:
    """All town names, sorted."""
    return sorted(_catalogue())


def town_info(town: str) -> dict:
    """The catalogue entry of ``town`` (held_out, features, description, build)."""
    catalogue = _catalogue()
    if town not in catalogue:
        raise UnknownNameError("town", town, catalogue)
    return dict(catalogue[town])


def town_net_path(town: str) -> Path:
    """Path of the committed ``networks/<town>.net.xml``."""
    town_info(town)
    return networks_dir() / f"{town}.net.xml"


def is_held_out(town: str) -> bool:
    """True for towns kept out of training data (evaluation-only generalisation)."""
    return bool(town_info(town).get("held_out", False))


def _tool_binary(tool: str) -> str:
    """Locate a SUMO tool: next to the interpreter (venv), on PATH, then via sumolib."""
    if tool not in TOOLS:
        raise InputFileError(f"expected build tool in {TOOLS}, got {tool!r}")
    beside = Path(sys.executable).parent / tool
    if beside.exists():
        return str(beside)
    found = shutil.which(tool)
    if found:
        return found
    import sumolib  # lazily: only needed when no binary is beside the interpreter

    return sumolib.checkBinary(tool)


def build_command(town: str, out_path: Path) -> list[str]:
    """The full command line that builds ``town`` into ``out_path`` (run in ``networks/``)."""
    build = town_info(town).get("build")
    if not isinstance(build, dict) or not isinstance(build.get("args"), list):
        raise InputFileError(f"expected town '{town}' to have build.tool and build.args, got {build!r}")
    args = [str(a) for a in build["args"]]
    return [_tool_binary(str(build.get("tool"))), *args, "--output-file", str(out_path)]


def build_town(town: str, out_dir: Path | str) -> Path:
    """Build one town into ``out_dir/<town>.net.xml`` and return that path."""
    out_dir = Path(out_dir).resolve()
    out_dir.mkdir(parents=True, exist_ok=True)
    out_path = out_dir / f"{town}.net.xml"
    # the tool records --output-file in the net's header: name it relative to networks/ (the
    # tool's working directory) when it lies there, so a committed net names no machine path
    try:
        cmd = build_command(town, out_path.relative_to(networks_dir().resolve()))
    except ValueError:
        cmd = build_command(town, out_path)
    env = dict(os.environ, LC_ALL="C")
    proc = subprocess.run(cmd, cwd=networks_dir(), capture_output=True, text=True, env=env)
    if proc.returncode != 0 or not out_path.exists():
        tail = (proc.stderr or proc.stdout).strip().splitlines()[-3:]
        raise NetworkError(f"expected {cmd[0]} to build town '{town}', got exit {proc.returncode}: {' | '.join(tail)}")
    return out_path


def build_all(out_dir: Path | str) -> list[Path]:
    """Build every town into ``out_dir``."""
    return [build_town(town, out_dir) for town in list_towns()]


def canonical_net_text(path: Path | str) -> str:
    """Net XML without the leading header comment (options, paths, date), for comparison."""
    text = Path(path).read_text()
    head, sep, body = text.partition("<net ")
    if not sep:
        raise NetworkError(f"expected a SUMO network (<net> element) in {path}, got none")
    return _HEADER_COMMENT.sub("", head).strip() + "\n" + sep + body


def nets_equal(a: Path | str, b: Path | str) -> bool:
    """True when two net files agree apart from the header comment."""
    return canonical_net_text(a) == canonical_net_text(b)


def check_all(towns: list[str] | None = None) -> dict[str, bool]:
    """Rebuild ``towns`` (default all) in a temporary folder; town -> equals committed."""
    result: dict[str, bool] = {}
    with tempfile.TemporaryDirectory(prefix="lcs_towns_") as tmp:
        for town in towns or list_towns():
            built = build_town(town, tmp)
            committed = town_net_path(town)
            result[town] = committed.exists() and nets_equal(built, committed)
    return result


if __name__ == "__main__":
    from lcs_sumo.cli import run_tool

    sys.exit(run_tool("lcs_sumo.towns"))
