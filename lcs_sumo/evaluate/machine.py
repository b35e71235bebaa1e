"""Which machine made a run's records, written into run.json.

Per-route results of a learned policy are reproducible on one kind of CPU, not across kinds:
ONNX Runtime (like any BLAS) picks its kernels by the CPU's vector instructions, so an
AVX-512 machine rounds a few model outputs differently from an AVX2 one, and the closed loop
grows those 1e-6 differences into other episodes. The expert, which runs no model, is
unaffected. Recording the CPU lets a user tell such a difference from a change of code.
"""

from __future__ import annotations

import functools
import os
import platform
from importlib import metadata
from pathlib import Path
from typing import Any

from lcs_sumo.core.machine_kind import machine_label, same_kind  # noqa: F401 - re-exported

#: Vector-instruction levels that change which kernels ONNX Runtime and torch run, best first.
_ISA_LEVELS = ("amx_tile", "avx512_bf16", "avx512_vnni", "avx512f", "avx_vnni", "avx2", "avx",
               "sse4_2", "sve", "asimd")
_PACKAGES = ("onnxruntime", "torch", "numpy", "eclipse-sumo")


def _cpuinfo() -> tuple[str, set[str]]:
    try:
        text = Path("/proc/cpuinfo").read_text()
    except OSError:
        return platform.processor() or platform.machine(), set()
    model, flags = "", set()
    for line in text.splitlines():
        key, _, value = line.partition(":")
        key = key.strip()
        if key in ("model name", "Model") and not model:
            model = value.strip()
        elif key in ("flags", "Features") and not flags:
            flags = set(value.split())
    return model or platform.processor() or platform.machine(), flags


def _version(package: str) -> str:
    try:
        return metadata.version(package)
    except metadata.PackageNotFoundError:
        return ""


def machine_info() -> dict[str, Any]:
    """The CPU, its best vector instructions and the numeric packages' versions."""
    model, flags = _cpuinfo()
    return {
        "cpu": model, "arch": platform.machine(), "cpus": os.cpu_count() or 1,
        "isa": next((f for f in _ISA_LEVELS if f in flags), ""),
        "os": platform.system(), "python": platform.python_version(),
        "packages": {p: _version(p) for p in _PACKAGES},
    }


@functools.lru_cache(maxsize=1)
def this_machine_label() -> str:
    """:func:`machine_label` of this machine, read once per process (every record carries it)."""
    return machine_label(machine_info())


def machines_of(old_meta: dict[str, Any], current: dict[str, Any]) -> list[dict[str, Any]]:
    """Every machine kind that made records in a folder: those its run.json lists, then this one."""
    seen = [m for m in old_meta.get("machines") or [] if isinstance(m, dict)]
    if not any(same_kind(m, current) for m in seen):
        seen.append(current)
    return seen


def machine_change_note(old_meta: dict[str, Any], current: dict[str, Any]) -> str | None:
    """One line for a resume on another kind of machine (results of learned policies per
    route can differ between the two), None when every earlier record came from this kind."""
    others = [m for m in old_meta.get("machines") or []
              if isinstance(m, dict) and not same_kind(m, current)]
    if not others:
        return None
    return (f"note: records in this folder were made on {machine_label(others[-1])}, this "
            f"machine is {machine_label(current)}; per-route results of learned policies can "
            f"differ between CPU kinds (run.json 'machines' lists both)")
