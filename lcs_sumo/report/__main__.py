"""``python -m lcs_sumo.report``: runs lcs_sumo.tools.report (the tool's parser and main)."""

import sys

from lcs_sumo.cli import main_guard
from lcs_sumo.tools.report import main

if __name__ == "__main__":
    sys.exit(main_guard(main, prog="lcs_sumo.report"))
