"""The steering parameter machinery: declarations, values and their text.

Every variant declares its parameters once (``parameters``: name -> :class:`Param`); this
module holds what reads that declaration: :func:`declare_parameters` (checks a class's table,
or derives it from plain ``defaults``), :func:`coerce` (a typed value, checked),
:func:`parse_value` / :func:`parse_params` (command-line text -> typed values),
:func:`unknown_parameter` (the one-line error naming the valid keys), :func:`format_value`
(the stable text of a value in task ids and spec text) and :func:`parse_steering` (the
``NAME:KEY=VALUE`` grammar of ``--steering``, syntax only). No torch: tasks and the
command-line tools read specs without it. The variant base class is
lcs_sumo.steering.base.SteeringVariant, checked specs are lcs_sumo.steering.spec.
"""

from __future__ import annotations

import difflib
import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from types import MappingProxyType
from typing import Any

from lcs_sumo.core.errors import SteeringError


def format_value(value: Any) -> str:
    """Short, stable text for a parameter value: 0.1 -> '0.1', 3.0 -> '3', True -> 'true'."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (int, float)):
        return f"{float(value):g}"
    return str(value)


_TRUE = ("true", "1", "yes", "on")
_FALSE = ("false", "0", "no", "off")


@dataclass(frozen=True)
class Param:
    """One declared variant parameter.

    type: bool, int, float or str. check: optional test of a typed value; ``expect`` says
    what it wants ("finite"), for the error. recorded: part of the task id and the results
    row even at its default (the tuning knobs, gamma and w); a switch that leaves the
    waypoints alone (``batched``), or an option added later whose default is what earlier
    results ran (``centroids``), appears there only when set to something else.
    """

    type: type
    default: Any
    help: str = ""
    check: Callable[[Any], bool] | None = None
    expect: str = ""
    recorded: bool = True

    def __post_init__(self) -> None:
        if self.type not in (bool, int, float, str):
            raise TypeError(f"expected Param type bool, int, float or str, got {self.type!r}")

    @property
    def type_name(self) -> str:
        return self.type.__name__


def finite(default: float, help: str = "") -> Param:
    """A float parameter that must be finite (gamma, w)."""
    return Param(float, default, help, check=math.isfinite, expect="finite")


def coerce(variant: str, key: str, param: Param, value: Any) -> Any:
    """``value`` as ``param.type`` (no text parsing: that is :func:`parse_value`), checked."""
    kind = param.type
    if kind is bool:
        if not isinstance(value, bool):
            raise SteeringError(f"{variant}: expected {key} to be true/false, got {value!r}")
    elif kind in (int, float):
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise SteeringError(f"{variant}: expected {key} to be a number, got {value!r}")
        if kind is int:
            if not (math.isfinite(value) and float(value).is_integer()):
                raise SteeringError(f"{variant}: expected {key} to be an integer, got {value!r}")
            value = int(value)
        else:
            value = float(value)
    elif not isinstance(value, str):
        raise SteeringError(f"{variant}: expected {key} to be a string, got {value!r}")
    if param.check is not None and not param.check(value):
        raise SteeringError(f"{variant}: expected {key} to be {param.expect or 'valid'}, "
                            f"got {format_value(value)}")
    return value


def parse_value(variant: str, key: str, param: Param, text: str) -> Any:
    """Command-line text for ``param`` -> a typed, checked value."""
    kind, raw = param.type, text.strip()
    value: Any = raw
    if kind is bool:
        low = raw.lower()
        if low not in _TRUE + _FALSE:
            raise SteeringError(f"{variant}: expected {key} to be true/false, got '{text}'")
        value = low in _TRUE
    elif kind in (int, float):
        try:
            value = float(raw)
        except ValueError:
            raise SteeringError(f"{variant}: expected {key} to be a number, got '{text}'") from None
    return coerce(variant, key, param, value)


def unknown_parameter(variant: str, key: str, known: Mapping[str, Any]) -> SteeringError:
    """The one-line error for a key the variant does not declare."""
    valid = ", ".join(sorted(known)) or "(none)"
    close = difflib.get_close_matches(key, list(known), n=1)
    hint = f"; did you mean '{close[0]}'?" if close else ""
    return SteeringError(f"unknown parameter '{key}' for steering variant '{variant}'; "
                         f"valid parameters: {valid}{hint}")


def parse_params(variant: str, parameters: Mapping[str, Param], texts: Mapping[str, str]
                 ) -> dict[str, Any]:
    """{key: command-line text} -> typed, checked values (unknown keys are errors)."""
    out = {}
    for key, text in texts.items():
        if key not in parameters:
            raise unknown_parameter(variant, key, parameters)
        out[key] = parse_value(variant, key, parameters[key], text)
    return out


def declare_parameters(label: str, parameters: Mapping[str, Any],
                       defaults: Mapping[str, Any] | None = None) -> Mapping[str, Param]:
    """A variant class's checked, read-only parameter table: ``parameters`` (name -> Param;
    every default must pass its own check), or, for a class that sets only ``defaults`` (a
    dict of bool/int/float/str), one Param per default, typed by it."""
    if defaults is not None:
        legacy = dict(defaults)
        bad = {k: v for k, v in legacy.items() if type(v) not in (bool, int, float, str)}
        if bad:
            raise TypeError(f"{label}: expected bool/int/float/str defaults, got {bad}")
        parameters = {k: Param(type(v), v) for k, v in legacy.items()}
    params = {}
    for key, p in dict(parameters).items():
        if not isinstance(p, Param):
            raise TypeError(f"{label}: expected parameters[{key!r}] to be a Param, got {p!r}")
        try:
            coerce(label, key, p, p.default)  # a default must pass its own check
        except SteeringError as exc:
            raise TypeError(f"bad default: {exc}") from None
        params[key] = p
    return MappingProxyType(params)


def parse_steering(text: str) -> list[tuple[str, dict[str, str]]]:
    """Spec text -> [(name, {key: value text})], syntax only (no registry look-up)."""
    out: list[tuple[str, dict[str, str]]] = []
    for item in (p.strip() for p in text.split(",")):
        if not item:
            continue
        head, eq, value = item.partition("=")
        if not eq:  # a bare name (or module:attr)
            out.append((item, {}))
            continue
        name, colon, key = head.rpartition(":")
        key = key.strip()
        if not key:
            raise SteeringError(f"expected KEY=VALUE in --steering, got '{item}'")
        if colon:
            if not name.strip():
                raise SteeringError(f"expected a variant name before ':' in --steering, "
                                    f"got '{item}'")
            out.append((name.strip(), {}))
        elif not out:
            raise SteeringError(f"expected a variant name before '{item}' in --steering "
                                f"(NAME:{item})")
        params = out[-1][1]
        if key in params:
            raise SteeringError(f"expected {key} once for '{out[-1][0]}', got it twice")
        params[key] = value
    if not out:
        raise SteeringError("expected at least one steering variant, got none")
    return out
