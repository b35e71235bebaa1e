"""``python -m lcs_sumo.centroids``: runs lcs_sumo.tools.centroids (the tool's parser and main)."""

import sys

from lcs_sumo.cli import run_tool

if __name__ == "__main__":
    sys.exit(run_tool("lcs_sumo.centroids"))
