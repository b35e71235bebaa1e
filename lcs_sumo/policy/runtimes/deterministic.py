"""The deterministic backend (``--backend deterministic``, alias ``--deterministic``): the same
closed-loop results whatever vector instructions the CPU has.

Every float32 runtime (ONNX Runtime, TorchScript, the eager module) picks its kernels by the
CPU's vector instructions, and kernels of other widths sum in other orders: the waypoints
move by about 1e-6 m, and the closed loop grows that into other episodes. Here the model
runs eagerly in float64 on one thread, a steering variant's arithmetic follows it in float64
(the latent it is handed is float64), and the decision's waypoints are rounded once, at the
end, to a grid of :data:`GRID_M` and stored as float32. Another kernel's rounding moves a
float64 result by about 1e-15 m, so it changes a rounded waypoint only when the value lies
that close to the middle between two grid points: rare (docs/DESIGN.md "What holds across
machines" has the measurement). The kernels
themselves are not fixed-order (MKL and ATen still dispatch by CPU): this is rounding away
the difference, not removing it. It costs more per decision than the default backend
(float64, no fused graph; ``python -m lcs_sumo.bench`` prints the ratio).
"""

from __future__ import annotations

import copy
from typing import Any

import torch

#: The waypoint grid [m]: 0.1 mm, far below what the controller or a metric resolves.
GRID_M = 1e-4


class DeterministicPolicy:
    """Duck-types DrivingPolicy's ``encode``/``decode`` on a float64 copy of the model;
    :meth:`finish` rounds a decision's outputs (the driver calls it after the variant)."""

    backend = "deterministic"

    def __init__(self, model: torch.nn.Module):
        self.model = copy.deepcopy(model).double().eval()
        for p in self.model.parameters():
            p.requires_grad_(False)

    def eval(self) -> "DeterministicPolicy":
        return self

    def encode(self, bev: torch.Tensor, speed: torch.Tensor, command: torch.Tensor,
               distance: torch.Tensor | None = None) -> torch.Tensor:
        """z [B, 30, H] float64; ``distance`` [m] as for the navigation model (None: absent)."""
        args = (bev, speed.double(), command) + (() if distance is None else (distance.double(),))
        with _one_thread():
            return self.model.encode(*args)

    def decode(self, z: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        with _one_thread():
            return self.model.decode(z.double())

    @staticmethod
    def finish(path: torch.Tensor, speed: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """A decision's waypoints on the :data:`GRID_M` grid, as float32."""
        return _on_grid(path), _on_grid(speed)

    def __getattr__(self, item: str) -> Any:  # latent_shape, config, navigation, ...
        return getattr(self.model, item)


_PER_M = round(1.0 / GRID_M)  # grid points per metre, an exact float64


def _on_grid(t: torch.Tensor) -> torch.Tensor:
    return (torch.round(t.double() * _PER_M) / _PER_M).float()


class _one_thread:
    """torch's intra-op threads at 1 for the call (a reduction split over threads sums in
    another order), restored after."""

    def __enter__(self) -> None:
        self.old = torch.get_num_threads()
        if self.old != 1:
            torch.set_num_threads(1)

    def __exit__(self, *exc: Any) -> None:
        if self.old != 1:
            torch.set_num_threads(self.old)
