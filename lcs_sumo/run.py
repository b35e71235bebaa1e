"""``python -m lcs_sumo.run``: runs lcs_sumo.tools.run (the tool's parser and main)."""

import sys

from lcs_sumo.cli import main_guard
from lcs_sumo.tools.run import main

if __name__ == "__main__":
    sys.exit(main_guard(main, prog="lcs_sumo.run"))
