"""The run CLI refuses bad input before any simulation: one line on stderr, exit 2."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from lcs_sumo.routes.suite import RouteSpec, write_suite

BUILTIN = ("none", "cfg_action", "cfg_latent", "lcs", "lcs_uncond")


def _run(*args: str, cwd: Path | None = None) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "lcs_sumo.run", *args], capture_output=True,
                          text=True, timeout=120, cwd=cwd)


@pytest.fixture(scope="module")
def suite(tmp_path_factory) -> Path:
    path = tmp_path_factory.mktemp("suite") / "tiny.rou.xml"
    write_suite([RouteSpec("t0", "grid_tls", ("a", "b"), "none", "light", 0, "eval")], path)
    return path


def _one_line_error(proc: subprocess.CompletedProcess, *needles: str) -> str:
    assert proc.returncode == 2, proc.stderr
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: "), proc.stderr
    assert "Traceback" not in proc.stderr
    for needle in needles:
        assert needle in lines[0]
    return lines[0]


def test_unknown_variant(suite, tmp_path):
    proc = _run("--routes", str(suite), "--steering", "none,lsc", "--out", str(tmp_path / "o"))
    _one_line_error(proc, "unknown steering variant 'lsc'", "did you mean 'lcs'")
    assert not (tmp_path / "o").exists()


def test_unknown_suite(tmp_path):
    proc = _run("--routes", "no_such_suite", "--out", str(tmp_path / "o"))
    _one_line_error(proc, "no_such_suite")


def test_missing_checkpoint(suite, tmp_path):
    ckpt = tmp_path / "missing" / "model.pt"
    proc = _run("--routes", str(suite), "--steering", "none", "--ckpt", str(ckpt),
                "--out", str(tmp_path / "o"))
    _one_line_error(proc, "checkpoint", str(ckpt))
    assert not (tmp_path / "o").exists()


def test_bad_options_are_one_line_errors(suite, tmp_path):
    _one_line_error(_run("--routes", str(suite), "--executor", "threads"), "unknown executor")
    _one_line_error(_run("--routes", str(suite), "--seeds", "0,x"), "integers")
    _one_line_error(_run("--routes", str(suite), "--limit", "0"), "--limit")
    try:
        import ray  # noqa: F401
    except ImportError:
        _one_line_error(_run("--routes", str(suite), "--executor", "ray"), "pip install .[ray]")


def test_list_steering_lists_the_builtin_variants():
    proc = _run("--list-steering")
    assert proc.returncode == 0, proc.stderr
    lines = [line for line in proc.stdout.splitlines() if line.strip()]
    names = {line.split()[0] for line in lines}
    assert set(BUILTIN) <= names
    assert all("lcs_sumo" in line for line in lines if line.split()[0] in BUILTIN)
