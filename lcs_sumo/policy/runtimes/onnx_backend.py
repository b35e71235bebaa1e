"""ONNX Runtime view of a DrivingPolicy: the same encode/decode, about 2.3x cheaper per call.

At batch 1 the policy's FLOPs are small and most of a TorchScript call is per-operator
dispatch; ONNX Runtime's CPU executor runs the same graph with far less of it (measured with
1 thread on the 2-core dev machine: encode 0.63 -> 0.27 ms, decode 0.044 -> 0.014 ms).

The graph is exported in memory from the already loaded (``weights_only``) checkpoint, so
nothing but our own tensors is ever deserialised, and there is one source of truth for the
weights. One session per batch size, built on first use (as TracedPolicy does); each is
checked against the eager module on its first inputs, and a batch size whose export or
check fails keeps the TorchScript path. Inputs and outputs stay torch tensors, so steering
variants (and plugins) see no difference.
"""

from __future__ import annotations

import io
import warnings
from typing import Any

import numpy as np
import torch

from lcs_sumo.policy.runtimes.traced import TracedPolicy

#: Largest |ORT - eager| accepted on the check inputs (float32 graphs, different kernels).
_ATOL = 1e-4
_OPSET = 17


def available() -> bool:
    """True when onnxruntime and onnx (needed by torch's exporter) import."""
    try:
        import onnx  # noqa: F401
        import onnxruntime  # noqa: F401
    except ImportError:
        return False
    return True


def _session(module: torch.nn.Module, args: tuple, names: list[str], threads: int) -> Any:
    import onnxruntime as ort

    buf = io.BytesIO()
    # the first call may come from inside the driver's inference_mode: export outside it
    args = tuple(a.clone() for a in args)
    with torch.inference_mode(False), torch.no_grad(), warnings.catch_warnings():
        warnings.simplefilter("ignore")  # exporter deprecation / tracer notes: expected
        torch.onnx.export(module, args, buf, dynamo=False, opset_version=_OPSET,
                          input_names=names)
    opts = ort.SessionOptions()
    opts.intra_op_num_threads = max(1, threads)
    opts.inter_op_num_threads = 1
    opts.execution_mode = ort.ExecutionMode.ORT_SEQUENTIAL
    opts.log_severity_level = 3
    return ort.InferenceSession(buf.getvalue(), opts, providers=["CPUExecutionProvider"])


class _Runner:
    """One ORT session: torch tensors in, torch tensors out (names fixed at export)."""

    def __init__(self, session: Any):
        self.session = session
        self.names = [i.name for i in session.get_inputs()]  # unused inputs are pruned

    def __call__(self, feeds: dict[str, torch.Tensor]) -> list[torch.Tensor]:
        return [torch.from_numpy(a) for a in self.arrays({k: feeds[k].numpy() for k in self.names})]

    def arrays(self, feeds: dict[str, np.ndarray]) -> list[np.ndarray]:
        """The same call, numpy in and out (inputs the graph pruned are left out)."""
        return self.session.run(None, {k: feeds[k] for k in self.names})


class OrtPolicy(TracedPolicy):
    """Duck-types DrivingPolicy's ``encode``/``decode`` on ONNX Runtime (TorchScript fallback)."""

    backend = "onnxruntime"

    def __init__(self, model: torch.nn.Module, threads: int | None = None):
        super().__init__(model)
        #: ONNX Runtime intra-op threads; None: torch's thread count when a session is built
        #: (built lazily, at the first call): a caller that sets torch's threads before it
        #: runs the model (a worker, the latency benchmark) gets sessions of that many threads,
        #: not the count of when the model was wrapped. A session of more threads than the
        #: caller meant keeps spinning threads that steal the other sessions' cores.
        self.threads = None if threads is None else int(threads)
        self._ort_enc: dict[Any, Any] = {}
        self._ort_dec: dict[Any, Any] = {}
        self.fallback_reason: str | None = None

    def _build(self, module: torch.nn.Module, feeds: dict[str, torch.Tensor]) -> Any:
        """A checked runner for these inputs' batch size, or False (keep TorchScript)."""
        args = tuple(feeds.values())
        try:
            threads = self.threads or torch.get_num_threads()
            runner = _Runner(_session(module, args, list(feeds), threads))
            got = runner(feeds)
        except Exception as exc:  # noqa: BLE001 - an unexportable graph falls back, never crashes
            self.fallback_reason = f"{type(exc).__name__}: {exc}"
            return False
        with torch.no_grad():
            ref = module(*args)
        ref = ref if isinstance(ref, tuple) else (ref,)
        same = len(ref) == len(got) and all(
            a.shape == b.shape and torch.allclose(a, b, atol=_ATOL) for a, b in zip(ref, got))
        if not same:
            self.fallback_reason = "onnxruntime output differs from the eager module"
        return runner if same else False

    def encode(self, bev: torch.Tensor, speed: torch.Tensor, command: torch.Tensor,
               distance: torch.Tensor | None = None) -> torch.Tensor:
        feeds = _encode_feeds(bev, speed, command, distance)
        run = self._runner(self._ort_enc, self._enc_module, feeds)
        return super().encode(bev, speed, command, distance) if run is False else run(feeds)[0]

    def decode(self, z: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        feeds = {"z": _c(z, torch.float32)}
        run = self._runner(self._ort_dec, self._dec_module, feeds)
        if run is False:
            return super().decode(z)
        path, speed = run(feeds)
        return path, speed

    def _runner(self, cache: dict[Any, Any], module: torch.nn.Module,
                feeds: dict[str, torch.Tensor]) -> Any:
        """The runner for this batch size and input set (built and checked on first use),
        or False."""
        key = (int(next(iter(feeds.values())).shape[0]), len(feeds))
        run = cache.get(key)
        if run is None:
            run = cache[key] = self._build(module, feeds)
        return run

    @property
    def backends(self) -> dict[str, str]:
        """Which runtime serves each (kind, batch size) built so far."""
        out = {f"encode@{k[0]}": ("onnxruntime" if v else "torchscript")
               for k, v in self._ort_enc.items()}
        out.update({f"decode@{k[0]}": ("onnxruntime" if v else "torchscript")
                    for k, v in self._ort_dec.items()})
        return out


def _c(t: torch.Tensor, dtype: torch.dtype) -> torch.Tensor:
    """Contiguous CPU tensor of ``dtype`` (what .numpy() hands to ORT without a copy); one
    that already is one passes through untouched (three tensor ops fewer per input)."""
    if t.dtype == dtype and not t.requires_grad and t.device.type == "cpu" and t.is_contiguous():
        return t
    return t.detach().to(dtype=dtype, device="cpu").contiguous()


def _encode_feeds(bev: torch.Tensor, speed: torch.Tensor, command: torch.Tensor,
                  distance: torch.Tensor | None) -> dict[str, torch.Tensor]:
    """The inputs of an encode (or whole-decision) graph, in the graph's input types."""
    feeds = {"bev": _c(bev, torch.uint8), "speed": _c(speed, torch.float32),
             "command": _c(command, torch.int64)}
    if distance is not None:
        feeds["distance"] = _c(distance, torch.float32)
    return feeds


class _DecisionGraph(torch.nn.Module):
    """encode -> steering variant -> decode as one module, for a one-call export."""

    def __init__(self, model: torch.nn.Module, variant: Any, table: Any):
        from lcs_sumo.policy.models.shipped import ModelPolicy

        super().__init__()
        self.model, self.variant, self.table = model, variant, table
        self.policy = ModelPolicy(model)  # the eager module behind the Policy interface

    def forward(self, bev: torch.Tensor, speed: torch.Tensor, command: torch.Tensor,
                *distance: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        from lcs_sumo.policy.navigation import Navigation

        navigation = Navigation(command, distance[0] if distance else None)
        return self.variant.predict(self.policy, bev, speed, navigation, self.table)


class FusedDecision:
    """A whole decision (encode, the steering variant with its table, decode) in ONE ONNX
    Runtime call: split into an encode and a decode call with Python between them, a
    single-pass variant costs visibly more than the plain policy, while the shift itself is
    three tensor operations. Built per input set on first use and checked against the eager
    module like every session here; ``None`` from a call means "use the unfused path"
    (export failed or differed; ``fallback_reason`` says why)."""

    def __init__(self, policy: "OrtPolicy", variant: Any, table: Any):
        self.policy = policy
        self.module = _DecisionGraph(policy.model, variant, table).eval()
        self.runners: dict[Any, Any] = {}

    def __call__(self, bev: torch.Tensor, speed: torch.Tensor, command: torch.Tensor,
                 distance: torch.Tensor | None = None
                 ) -> tuple[torch.Tensor, torch.Tensor] | None:
        feeds = _encode_feeds(bev, speed, command, distance)
        run = self.policy._runner(self.runners, self.module, feeds)
        if run is False:
            return None
        path, spd = run(feeds)
        return path, spd

    def run_arrays(self, bev: np.ndarray, speed: float, command: int,
                   distance: float | None = None) -> tuple[np.ndarray, np.ndarray] | None:
        """The same decision for one (C, H, W) observation, numpy in and out: once the
        session is built, straight into it, with no torch tensors, no inference-mode switch
        and no input conversions (at batch 1 they cost about a quarter of the runtime call
        itself). The first call builds and checks the session through :meth:`__call__`;
        None means "use the unfused path", as there."""
        feeds = {"bev": bev[None], "speed": np.array([speed], np.float32),
                 "command": np.array([command], np.int64)}
        if distance is not None:
            feeds["distance"] = np.array([distance], np.float32)
        run = self.runners.get((1, len(feeds)))  # the key _runner gives these feeds
        if run is None:
            out = self(*(torch.from_numpy(a) for a in feeds.values()))
            return None if out is None else (out[0].numpy(), out[1].numpy())
        if run is False:
            return None
        path, spd = run.arrays(feeds)
        return path, spd


def fuse(model: Any, variant: Any, table: Any) -> FusedDecision | None:
    """The one-call decision for ``variant`` on an ONNX Runtime model, or None (another
    runtime, or a variant that does not declare itself ``traceable``)."""
    if not isinstance(model, OrtPolicy) or not variant.traceable:
        return None
    return FusedDecision(model, variant, table)
