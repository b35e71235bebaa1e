"""Every option of every ``python -m lcs_sumo.X`` tool says what it does, and the help text
names what the tools really do (defaults, parameter syntax, the paper's figure)."""

from __future__ import annotations

import argparse
import importlib
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
#: Each tool's module and the function building its parser.
TOOLS = [("lcs_sumo.routes.__main__", "build_parser"), ("lcs_sumo.gap.__main__", "build_parser"),
         ("lcs_sumo.run", "build_parser"), ("lcs_sumo.sweep", "build_parser"),
         ("lcs_sumo.study.__main__", "build_parser"), ("lcs_sumo.openloop", "build_parser"),
         ("lcs_sumo.train", "build_parser"), ("lcs_sumo.centroids", "build_parser"),
         ("lcs_sumo.latents", "build_parser"), ("lcs_sumo.collect", "build_parser"),
         ("lcs_sumo.report.__main__", "build_parser"), ("lcs_sumo.bench.__main__", "build_parser"),
         ("lcs_sumo.regression", "build_parser"), ("lcs_sumo.towns", "build_parser"),
         ("lcs_sumo.observe.benchmark", "build_parser")]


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
    """A new tool (a module with ``if __name__ == "__main__"``) joins TOOLS."""
    mains = {str(p.relative_to(ROOT).with_suffix("")).replace("/", ".")
             for p in (ROOT / "lcs_sumo").rglob("*.py") if '__name__ == "__main__"' in p.read_text()}
    covered = {m for m, _ in TOOLS}
    assert mains <= covered, sorted(mains - covered)


def test_help_names_the_real_defaults_and_figures():
    sweep = _parser("lcs_sumo.sweep", "build_parser").format_help()
    assert "reports/sweeps/<suite>_<param>" in sweep and "reports/runs/<suite>" not in sweep
    run = _parser("lcs_sumo.run", "build_parser").format_help()
    assert "--dry-run" in run and "NAME:KEY=VALUE" in run
    latents = _parser("lcs_sumo.latents", "build_parser").description
    study_doc = (ROOT / "docs" / "STUDY.md").read_text()
    fig = re.search(r"Fig\. (\d)", latents).group(0)
    assert re.search(rf"\| {re.escape(fig)} \| PCA", study_doc), (latents, fig)


@pytest.mark.parametrize("module", ["lcs_sumo.run", "lcs_sumo.sweep", "lcs_sumo.openloop"])
def test_parameter_syntax_is_name_key_value(module):
    text = _parser(module, "build_parser").format_help()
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
