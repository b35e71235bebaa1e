"""``python -m lcs_sumo.routes``: runs lcs_sumo.tools.routes (the tool's parser and main)."""

import sys

from lcs_sumo.cli import run_tool

if __name__ == "__main__":
    sys.exit(run_tool("lcs_sumo.routes"))
