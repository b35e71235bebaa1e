"""Where the repository's data lives (networks/, routes/, reports/, models/).

The package is installed editable (``pip install -e .``); data sits beside it in the
repository. ``LCS_SUMO_ROOT`` overrides the root, e.g. for a relocated checkout.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any


def repo_root() -> Path:
    env = os.environ.get("LCS_SUMO_ROOT")
    return Path(env) if env else Path(__file__).resolve().parents[1]


def networks_dir() -> Path:
    return repo_root() / "networks"


def routes_dir() -> Path:
    return repo_root() / "routes"


def reports_dir() -> Path:
    return repo_root() / "reports"


def models_dir() -> Path:
    return repo_root() / "models"


def repo_relative(path: str | os.PathLike) -> str:
    """``path`` as a committed output stores it: relative to the repository root (``/``
    separators) when it lies inside the root, otherwise exactly as given. Never resolved to an
    absolute path, so outputs do not name the machine they were made on."""
    text = os.fspath(path)
    p = Path(text)
    if not p.is_absolute():
        return text
    for root, candidate in ((repo_root(), p), (repo_root().resolve(), p.resolve())):
        try:
            return candidate.relative_to(root).as_posix()
        except ValueError:
            continue
    return text


def repo_relative_paths(obj: Any) -> Any:
    """A JSON-like value (dicts, lists, tuples, strings) with every absolute path string that
    lies inside the repository made relative by :func:`repo_relative`; keys too."""
    if isinstance(obj, dict):
        return {repo_relative_paths(k): repo_relative_paths(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return type(obj)(repo_relative_paths(v) for v in obj)
    if isinstance(obj, (str, Path)) and os.path.isabs(obj):
        return repo_relative(obj)
    return obj
