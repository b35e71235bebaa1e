"""``python -m lcs_sumo.collect``: runs lcs_sumo.tools.collect (the tool's parser and main)."""

import sys

from lcs_sumo.cli import main_guard
from lcs_sumo.tools.collect import main

if __name__ == "__main__":
    sys.exit(main_guard(main, prog="lcs_sumo.collect"))
