"""``python -m lcs_sumo.collect``: runs lcs_sumo.tools.collect (the tool's parser and main)."""

import sys

from lcs_sumo.cli import run_tool

if __name__ == "__main__":
    sys.exit(run_tool("lcs_sumo.collect"))
