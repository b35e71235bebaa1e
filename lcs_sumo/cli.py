"""Shared CLI plumbing: one-line errors and non-zero exits instead of tracebacks."""

from __future__ import annotations

import argparse
import sys
from collections.abc import Callable
from pathlib import Path

from lcs_sumo.core.errors import LcsError, UsageError


class OneLineParser(argparse.ArgumentParser):
    """An ArgumentParser whose usage errors are one line and exit 2, through main_guard
    (argparse's own prints the whole usage first)."""

    def error(self, message: str):
        raise UsageError(f"{self.prog}: {message}")


def main_guard(main: Callable[[list[str] | None], int], argv: list[str] | None = None,
               prog: str | None = None) -> int:
    """Run ``main``; turn package errors and Ctrl-C into one-line messages and exit codes.
    ``prog``: the tool's name in them (default: ``main``'s module)."""
    prog = prog or getattr(main, "__module__", "lcs_sumo")
    try:
        return int(main(argv) or 0)
    except LcsError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return exc.exit_code
    except KeyboardInterrupt:
        print(f"{prog}: interrupted; finished results are kept", file=sys.stderr)
        return 130
    except (FileNotFoundError, PermissionError, IsADirectoryError, FileExistsError,
            NotADirectoryError) as exc:  # e.g. a folder path running through a file
        print(f"error: {os_error_text(exc)}", file=sys.stderr)
        return 2


def os_error_text(exc: OSError) -> str:
    """``'PATH': reason`` without the ``[Errno N]`` prefix a user cannot act on."""
    reason = (exc.strerror or str(exc)).lower()
    return f"'{exc.filename}': {reason}" if exc.filename else reason


def check_out_folder(path: str | Path, flag: str = "--out") -> Path:
    """Refuse, before any work, an output folder that is an existing file or lies under one
    (which would otherwise surface as a raw ``[Errno 17]`` once the run tries to write)."""
    out = Path(path)
    for p in (out, *out.parents):
        if p.exists():
            if p.is_dir():
                break
            if p == out:
                raise UsageError(f"expected {flag} to be a folder, got the existing file '{out}'")
            raise UsageError(f"expected {flag} to be a folder, got '{out}' under the existing "
                             f"file '{p}'")
    return out
