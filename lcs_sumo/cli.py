"""Shared CLI plumbing: one-line errors and non-zero exits instead of tracebacks."""

from __future__ import annotations

import sys
from collections.abc import Callable

from lcs_sumo.core.errors import LcsError


def main_guard(main: Callable[[list[str] | None], int], argv: list[str] | None = None) -> int:
    """Run ``main``; turn package errors and Ctrl-C into one-line messages and exit codes."""
    prog = getattr(main, "__module__", "lcs_sumo")
    try:
        return int(main(argv) or 0)
    except LcsError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return exc.exit_code
    except KeyboardInterrupt:
        print(f"{prog}: interrupted; finished results are kept", file=sys.stderr)
        return 130
    except (FileNotFoundError, PermissionError, IsADirectoryError, FileExistsError,
            NotADirectoryError) as exc:  # e.g. --out naming an existing file
        print(f"error: {exc}", file=sys.stderr)
        return 2
