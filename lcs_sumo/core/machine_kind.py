"""Reading a machine record (``run.json``'s ``machines``): its label and whether two records
are one kind. Pure functions on the records, kept in core so every layer (the runner, the
report's comparison of two runs) reads them alike; lcs_sumo.evaluate.machine makes them."""

from __future__ import annotations

from typing import Any


def machine_label(m: dict[str, Any]) -> str:
    """``CPU (best vector instructions)`` of a machine record, for one-line messages."""
    return f"{m.get('cpu') or 'unrecorded CPU'} ({m.get('isa') or '?'})"


def _kind(m: dict[str, Any]) -> tuple:
    """What decides the float results: the CPU kind and the numeric packages."""
    packages = tuple(sorted((m.get("packages") or {}).items()))
    return m.get("cpu"), m.get("arch"), m.get("isa"), packages


def same_kind(a: dict[str, Any], b: dict[str, Any]) -> bool:
    """Whether two machine records would give the same float results (CPU, instructions and
    numeric packages alike)."""
    return _kind(a) == _kind(b)
