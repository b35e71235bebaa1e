"""Inference-only TorchScript view of a DrivingPolicy: same numbers, less Python per call.

The episode loop makes one decision per step at batch 1 (batch 2 for batched CFG), so the
eager module's Python overhead is a large share of its ~1.3 ms. ``torch.jit.trace`` of
``encode`` and ``decode``, one trace per batch size on first use, cuts that by about a third
(measured with 1 torch thread on the 2-core dev machine: 1.30 -> 0.90 ms). Each trace is
checked against the eager module on its tracing inputs; if they differ, the eager path
is kept for that batch size.
"""

from __future__ import annotations

import warnings
from typing import Any

import torch

_ATOL = 1e-5


class _Encode(torch.nn.Module):
    def __init__(self, model: torch.nn.Module):
        super().__init__()
        self.model = model

    def forward(self, bev: torch.Tensor, speed: torch.Tensor, command: torch.Tensor,
                *navigation: torch.Tensor) -> torch.Tensor:
        return self.model.encode(bev, speed, command, *navigation)


class _Decode(torch.nn.Module):
    def __init__(self, model: torch.nn.Module):
        super().__init__()
        self.model = model

    def forward(self, z: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        return self.model.decode(z)


class TracedPolicy:
    """Duck-types DrivingPolicy's ``encode``/``decode`` (and delegates everything else)."""

    def __init__(self, model: torch.nn.Module):
        self.model = model.eval()
        for p in self.model.parameters():
            p.requires_grad_(False)
        self._enc_module, self._dec_module = _Encode(self.model), _Decode(self.model)
        self._enc: dict[int, Any] = {}
        self._dec: dict[int, Any] = {}

    def eval(self) -> "TracedPolicy":
        return self

    def _traced(self, cache: dict[Any, Any], module: torch.nn.Module, args: tuple) -> Any:
        key = (int(args[0].shape[0]), len(args))
        fn = cache.get(key)
        if fn is None:  # first call at this batch size: trace and verify
            with torch.no_grad(), warnings.catch_warnings():
                # the trace fixes the batch size (hence one trace per size): expected, quiet
                warnings.simplefilter("ignore", torch.jit.TracerWarning)
                traced = torch.jit.trace(module, args, check_trace=False)
                ref, got = module(*args), traced(*args)
            ref = ref if isinstance(ref, tuple) else (ref,)
            got = got if isinstance(got, tuple) else (got,)
            same = all(torch.allclose(a, b, atol=_ATOL) for a, b in zip(ref, got))
            fn = cache[key] = traced if same else module
        return fn

    def encode(self, bev: torch.Tensor, speed: torch.Tensor, command: torch.Tensor,
               distance: torch.Tensor | None = None) -> torch.Tensor:
        """``distance`` [m]: the navigation model's second navigation input (None: absent)."""
        args = (bev, speed, command) if distance is None else (bev, speed, command, distance)
        fn = self._enc.get((int(bev.shape[0]), len(args))) or self._traced(
            self._enc, self._enc_module, args)
        return fn(*args)

    def decode(self, z: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        fn = self._dec.get((int(z.shape[0]), 1)) or self._traced(self._dec, self._dec_module, (z,))
        return fn(z)

    def __getattr__(self, item: str) -> Any:  # latent_shape, config, parameters, ...
        return getattr(self.model, item)
