"""Every option of every ``python -m lcs_sumo.X`` tool says what it does, and the help text
names what the tools really do (defaults, parameter syntax, the paper's figure)."""

from __future__ import annotations

import argparse
import importlib
import re
from pathlib import Path

import pytest

from lcs_sumo.cli import ENTRY_MODULES

ROOT = Path(__file__).resolve().parents[2]
#: Each tool's module and the function building its parser (lcs_sumo.tools, one per tool).
TOOLS = [(tool, "build_parser") for tool in ENTRY_MODULES.values()]


def _parser(module: str, func: str) -> argparse.ArgumentParser:
    return getattr(importlib.import_module(module), func)()


def options_without_help(p: argparse.ArgumentParser) -> list[str]:
    """Options of ``p`` and of its subcommands that carry no help text."""
    missing: list[str] = []
    for action in p._actions:
        if isinstance(action, argparse._SubParsersAction):
            for name, sub in action.choices.items():
                missing += [f"{name} {m}" for m in options_without_help(sub)]
        elif not isinstance(action, argparse._HelpAction) and not (action.help or "").strip():
            missing.append("/".join(action.option_strings) or action.dest)
    return missing


@pytest.mark.parametrize("module,func", TOOLS, ids=[m for m, _ in TOOLS])
def test_every_option_has_help(module, func):
    assert options_without_help(_parser(module, func)) == []


def test_every_tool_with_a_main_is_covered():
    """A new tool (a module with ``if __name__ == "__main__"``) joins ENTRY_MODULES, and
    each entry module runs its tool's main."""
    mains = {str(p.relative_to(ROOT).with_suffix("")).replace("/", ".").removesuffix(".__main__")
             for p in (ROOT / "lcs_sumo").rglob("*.py") if '__name__ == "__main__"' in p.read_text()}
    assert mains == set(ENTRY_MODULES), sorted(mains ^ set(ENTRY_MODULES))
    for entry, tool in ENTRY_MODULES.items():
        path = ROOT / (entry.replace(".", "/") + ".py")
        path = path if path.is_file() else path.with_suffix("") / "__main__.py"
        assert f'run_tool("{entry}")' in path.read_text(), entry
    tools = {f"lcs_sumo.tools.{p.stem}" for p in (ROOT / "lcs_sumo" / "tools").glob("*.py")
             if p.stem != "__init__"}
    assert tools == set(ENTRY_MODULES.values()), sorted(tools ^ set(ENTRY_MODULES.values()))


def documented_entry_modules() -> set[str]:
    """Every ``python -m lcs_sumo.X`` that README.md and docs/ name."""
    found: set[str] = set()
    for path in [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]:
        found |= set(re.findall(r"python3? -m (lcs_sumo(?:\.[A-Za-z_]+)*)", path.read_text()))
    return found


def test_every_documented_entry_module_resolves_and_its_help_exits_0():
    import subprocess
    import sys

    documented = documented_entry_modules()
    assert {"lcs_sumo.run", "lcs_sumo.study", "lcs_sumo.regression"} <= documented
    assert documented <= set(ENTRY_MODULES), sorted(documented - set(ENTRY_MODULES))
    for module in sorted(documented):
        proc = subprocess.run([sys.executable, "-m", module, "--help"], capture_output=True,
                              text=True, cwd=ROOT, timeout=300)
        assert proc.returncode == 0, (module, proc.stderr[-2000:])
        assert "usage:" in proc.stdout and f"python -m {module}" in proc.stdout, module


def test_help_names_the_real_defaults_and_figures():
    sweep = _parser(ENTRY_MODULES["lcs_sumo.sweep"], "build_parser").format_help()
    assert "reports/sweeps/<suite>_<param>" in sweep and "reports/runs/<suite>" not in sweep
    run = _parser(ENTRY_MODULES["lcs_sumo.run"], "build_parser").format_help()
    assert "--dry-run" in run and "NAME:KEY=VALUE" in run
    latents = _parser(ENTRY_MODULES["lcs_sumo.latents"], "build_parser").description
    study_doc = (ROOT / "docs" / "STUDY.md").read_text()
    fig = re.search(r"Fig\. (\d)", latents).group(0)
    assert re.search(rf"\| {re.escape(fig)} \| PCA", study_doc), (latents, fig)


@pytest.mark.parametrize("module", ["lcs_sumo.run", "lcs_sumo.sweep", "lcs_sumo.openloop"])
def test_parameter_syntax_is_name_key_value(module):
    text = _parser(ENTRY_MODULES[module], "build_parser").format_help()
    assert "NAME:KEY=VALUE" in " ".join(text.split())


def test_docs_name_the_bev_channels_and_observation_keys():
    """The env's docstring, docs/DESIGN.md and the README give the raster's real channel count and
    every observation key (the env's space is the truth)."""
    from lcs_sumo.gym.env import CommandDriveEnv, observation_space
    from lcs_sumo.observe.bev_spec import DEFAULT_CHANNELS

    n = len(DEFAULT_CHANNELS)
    keys = list(observation_space().spaces)
    assert observation_space()["bev"].shape == (n, 96, 96) and "distance" in keys
    doc = " ".join(CommandDriveEnv.__doc__.split())
    assert f"``bev`` ({n}, 96, 96) uint8" in doc
    assert all(f"``{k}``" in doc for k in keys), keys
    design = ROOT.joinpath("docs/DESIGN.md").read_text()
    assert f"BEV raster ({n} x 96 x 96)" in design and "8 x 96 x 96" not in design
    assert all(f"`{c}`" in design for c in DEFAULT_CHANNELS)
    readme = " ".join((ROOT / "README.md").read_text().split())
    assert f"`bev` ({n}, 96, 96)" in readme and all(f"`{k}`" in readme for k in keys)
