"""One small error hierarchy for the package (as gymnasium/error.py).

CLIs catch :class:`LcsError` and print a one-line message with a non-zero exit code.
"""

from __future__ import annotations

import difflib
import math
from collections.abc import Iterable


class LcsError(Exception):
    """Base class of every error the package raises on purpose."""

    exit_code = 2


class UnknownNameError(LcsError, KeyError):
    """A name (suite, town, steering variant, executor...) that is not known."""

    def __init__(self, kind: str, name: str, known: Iterable[str]):
        known = sorted(known)
        close = difflib.get_close_matches(name, known, n=1)
        hint = f"; did you mean '{close[0]}'?" if close else f"; known: {', '.join(known)}"
        super().__init__(f"unknown {kind} '{name}'{hint}")
        self.kind, self.name, self.known = kind, name, known

    def __str__(self) -> str:  # KeyError would quote the message
        return self.args[0]


class InputFileError(LcsError):
    """A file the user handed in is missing, malformed or inconsistent."""


class RouteFileError(InputFileError):
    """A route file that cannot be read as a suite."""


class NetworkError(InputFileError):
    """A network that is missing or lacks what a route or command needs."""


class CheckpointError(InputFileError):
    """A checkpoint or centroid table that is missing, corrupt or mismatched."""


class SimulationError(LcsError):
    """SUMO failed while an episode ran."""


class ConfigValueError(LcsError, ValueError):
    """A configuration field out of its range (checked when the config is built)."""


def require_positive(config: object, names: Iterable[str]) -> None:
    """The one positive-and-finite check of config fields: raises ConfigValueError naming the
    first of ``names`` that is not a finite number > 0."""
    for name in names:
        value = getattr(config, name)
        if not (isinstance(value, (int, float)) and math.isfinite(value) and value > 0):
            raise ConfigValueError(f"expected {name} > 0, got {value!r}")


class ControlInputError(LcsError, ValueError):
    """A controller or motion-model input (config value, waypoint array, dt) is invalid."""


class MetricInputError(LcsError, ValueError):
    """A result or table handed to the metrics that they cannot score."""


class ObservationError(LcsError, ValueError):
    """An observation the policy cannot read (wrong raster shape or dtype)."""


class BevSpecError(LcsError, ValueError):
    """A BEV spec that cannot describe a raster."""


class SteeringError(LcsError, ValueError):
    """A variant was configured or called wrongly (unknown parameter, missing table...)."""


class VariantCheckError(LcsError):
    """A steering variant breaks the SteeringVariant contract."""


class PolicyError(LcsError, ValueError):
    """A policy that cannot run as asked (a latent variant on a policy without a latent, an
    observation the harness does not render, a bad checkpoint argument...)."""


class PolicyCheckError(LcsError):
    """A policy breaks the Policy contract (see lcs_sumo.policy.checker.check_policy)."""


class UsageError(LcsError):
    """Bad command-line arguments (a CLI's argparse error, as one line)."""
