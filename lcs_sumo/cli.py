"""Shared CLI plumbing: one-line errors and non-zero exits instead of tracebacks."""

from __future__ import annotations

import argparse
import sys
from collections.abc import Callable
from pathlib import Path

from lcs_sumo.core.errors import LcsError, UsageError

#: Every ``python -m`` entry module -> the tool module it runs (its ``build_parser``, ``main``).
ENTRY_MODULES: dict[str, str] = {
    "lcs_sumo.run": "lcs_sumo.tools.run",
    "lcs_sumo.sweep": "lcs_sumo.tools.sweep",
    "lcs_sumo.study": "lcs_sumo.tools.study",
    "lcs_sumo.bench": "lcs_sumo.tools.bench",
    "lcs_sumo.regression": "lcs_sumo.tools.regression",
    "lcs_sumo.gap": "lcs_sumo.tools.gap",
    "lcs_sumo.report": "lcs_sumo.tools.report",
    "lcs_sumo.routes": "lcs_sumo.tools.routes",
    "lcs_sumo.towns": "lcs_sumo.tools.towns",
    "lcs_sumo.collect": "lcs_sumo.tools.collect",
    "lcs_sumo.train": "lcs_sumo.tools.train",
    "lcs_sumo.centroids": "lcs_sumo.tools.centroids",
    "lcs_sumo.openloop": "lcs_sumo.tools.openloop",
    "lcs_sumo.latents": "lcs_sumo.tools.latents",
    "lcs_sumo.observe.benchmark": "lcs_sumo.tools.observe_benchmark",
}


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
    except BrokenPipeError:  # stdout closed by the reader (`| head`): stop quietly
        import os

        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 141
    except (FileNotFoundError, PermissionError, IsADirectoryError, FileExistsError,
            NotADirectoryError) as exc:  # e.g. a folder path running through a file
        print(f"error: {os_error_text(exc)}", file=sys.stderr)
        return 2


def run_tool(entry: str, argv: list[str] | None = None) -> int:
    """The body of every ``python -m`` entry module: the ``main`` of ``entry``'s tool
    (:data:`ENTRY_MODULES`, imported by name, so an entry module depends on no tool), under
    :func:`main_guard` with the entry's name."""
    import importlib

    return main_guard(importlib.import_module(ENTRY_MODULES[entry]).main, argv, prog=entry)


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
