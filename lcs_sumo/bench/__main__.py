"""``python -m lcs_sumo.bench``: runs lcs_sumo.tools.bench (the tool's parser and main)."""

import sys

from lcs_sumo.cli import run_tool

if __name__ == "__main__":
    sys.exit(run_tool("lcs_sumo.bench"))
