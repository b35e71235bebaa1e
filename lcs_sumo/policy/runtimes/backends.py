"""Model runtimes: how a trained DrivingPolicy executes (``--backend``).

Every backend keeps DrivingPolicy's ``encode``/``decode``; "auto" is ONNX Runtime when
installed, else TorchScript; "deterministic" (float64, waypoints on a 0.1 mm grid) gives the
same closed loops on any CPU kind, at a cost per decision (lcs_sumo.policy.runtimes.deterministic).
"""

from __future__ import annotations

from typing import Any

import torch

from lcs_sumo.core.errors import LcsError
from lcs_sumo.core.registry import Registry

#: How the network runs: name -> wrapper factory ``f(model) -> encode/decode module``;
#: "auto" is ONNX Runtime when installed, else TorchScript.
BACKENDS = Registry("model backend", {
    "auto": f"{__name__}:auto_backend",
    "onnxruntime": f"{__name__}:onnxruntime_backend",
    "torchscript": "lcs_sumo.policy.runtimes.traced:TracedPolicy",
    "eager": f"{__name__}:eager_backend",
    "deterministic": "lcs_sumo.policy.runtimes.deterministic:DeterministicPolicy",
})


def onnxruntime_backend(model: torch.nn.Module) -> Any:
    """ONNX Runtime (lcs_sumo.policy.runtimes.onnx_backend); a one-line LcsError when not
    installed."""
    from lcs_sumo.policy.runtimes import onnx_backend

    if not onnx_backend.available():
        raise LcsError("expected onnxruntime and onnx for --backend onnxruntime, got them "
                       "missing (pip install -e .)")
    return onnx_backend.OrtPolicy(model)


def auto_backend(model: torch.nn.Module) -> Any:
    """ONNX Runtime when installed, else TorchScript."""
    from lcs_sumo.policy.runtimes import onnx_backend

    name = "onnxruntime" if onnx_backend.available() else "torchscript"
    return BACKENDS.get(name)(model)


def eager_backend(model: torch.nn.Module) -> torch.nn.Module:
    """The module itself, in eval mode."""
    return model.eval()


def wrap_model(model: torch.nn.Module, backend: str = "auto") -> Any:
    """The module behind ``backend`` (a BACKENDS name); all keep DrivingPolicy's
    encode/decode."""
    return BACKENDS.get(backend)(model)


def backend_name(model: Any) -> str:
    """Which runtime a wrapped model uses ("onnxruntime", "torchscript", "eager" or
    "deterministic")."""
    from lcs_sumo.policy.runtimes.deterministic import DeterministicPolicy
    from lcs_sumo.policy.runtimes.onnx_backend import OrtPolicy
    from lcs_sumo.policy.runtimes.traced import TracedPolicy

    for runtime in (OrtPolicy, DeterministicPolicy):
        if isinstance(model, runtime):
            return runtime.backend
    return "torchscript" if isinstance(model, TracedPolicy) else "eager"
