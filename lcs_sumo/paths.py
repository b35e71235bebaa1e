"""Where the repository's data lives (networks/, routes/, reports/, models/).

The package is installed editable (``pip install -e .``); data sits beside it in the
repository. ``LCS_SUMO_ROOT`` overrides the root, e.g. for a relocated checkout.
"""

from __future__ import annotations

import os
from pathlib import Path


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
