"""The deterministic backend (``--deterministic``): bit-identical decisions under the ATen
kernel levels one machine can emulate, where the float32 backends' decisions differ; it is
registered, selectable from the run CLI, and recorded in run.json."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import torch

from lcs_sumo.evaluate.machine import machine_info
from lcs_sumo.policy.models.shipped import default_checkpoints

ROOT = Path(__file__).resolve().parents[2]
needs_model = pytest.mark.skipif(not default_checkpoints(existing_only=True),
                                 reason="no shipped checkpoints")

#: Decisions one at a time, as the closed loop makes them, on the first pinned observations;
#: prints {backend/variant: the waypoints' bytes as hex}.
_DECIDE = """
import json, sys, numpy as np, torch
from lcs_sumo.core.driving import Observation
from lcs_sumo.policy.runtimes.backends import wrap_model
from lcs_sumo.policy.models.centroid_table import CentroidTable
from lcs_sumo.policy.models.checkpoint import load_checkpoint
from lcs_sumo.policy.models.shipped import default_checkpoints
from lcs_sumo.regression_parts import load_pinned
from lcs_sumo.steering.registry import SteeringRegistry
from lcs_sumo.steering.steered_driver import PolicyDriver

torch.set_num_threads(1)
obs = load_pinned()
_, ck, tb = default_checkpoints(existing_only=True)[0]
c = load_checkpoint(ck)
table = CentroidTable.load(tb, c.sha256)
out = {}
for backend in ("deterministic", "eager"):
    model = wrap_model(c.model, backend)
    for name in ("none", "lcs", "cfg_action"):
        d = PolicyDriver(model, SteeringRegistry().create(name), table)
        wps = [d.act(Observation(bev=obs["bev"][i], speed_mps=float(obs["speed"][i]),
                                 command=int(obs["command"][i]),
                                 distance_m=float(obs["distance"][i]))) for i in range(12)]
        arr = np.stack([np.concatenate([w.path_m, w.speed_m]) for w in wps])
        assert arr.dtype == np.float32
        out[f"{backend}/{name}"] = arr.tobytes().hex()
print(json.dumps(out))
"""


def _decide(*levels: str) -> list[dict[str, np.ndarray]]:
    """The decisions under each ATEN_CPU_CAPABILITY level, one subprocess each, side by side."""
    procs = [subprocess.Popen([sys.executable, "-c", _DECIDE], stdout=subprocess.PIPE,
                              stderr=subprocess.PIPE, text=True, cwd=ROOT,
                              env={**os.environ, "ATEN_CPU_CAPABILITY": level})
             for level in levels]
    outs = []
    for proc in procs:
        stdout, stderr = proc.communicate(timeout=120)
        assert proc.returncode == 0, stderr[-2000:]
        outs.append({k: np.frombuffer(bytes.fromhex(v), np.float32).reshape(12, 30, 2)
                     for k, v in json.loads(stdout.strip().splitlines()[-1]).items()})
    return outs


@needs_model
@pytest.mark.skipif(machine_info()["isa"] not in ("avx2", "avx_vnni", "avx512f", "avx512_vnni",
                                                  "avx512_bf16", "amx_tile"),
                    reason="ATEN_CPU_CAPABILITY=avx2 needs an AVX2 CPU")
def test_deterministic_decisions_are_identical_under_two_aten_levels():
    generic, avx2 = _decide("default", "avx2")
    for name in ("none", "lcs", "cfg_action"):
        det, eager = f"deterministic/{name}", f"eager/{name}"
        assert np.array_equal(generic[det], avx2[det]), name  # bit for bit
        # the levels do change the float32 kernels: the eager module's waypoints move
        assert not np.array_equal(generic[eager], avx2[eager]), name
        assert np.abs(generic[eager] - avx2[eager]).max() < 1e-4
        # on the 0.1 mm grid, within a millimetre of the float32 model
        k = avx2[det].astype(np.float64) * 1e4
        assert np.abs(k - np.round(k)).max() < 1e-2
        assert np.abs(avx2[det] - avx2[eager]).max() < 1e-3


def test_deterministic_backend_is_registered_and_selectable():
    from lcs_sumo.core.errors import UsageError
    from lcs_sumo.policy.runtimes.backends import BACKENDS, backend_name, wrap_model
    from lcs_sumo.policy.models.model import DrivingPolicy
    from lcs_sumo.tools.run import build_parser, run_backend

    assert "deterministic" in BACKENDS.names()
    wrapped = wrap_model(DrivingPolicy(), "deterministic")
    assert backend_name(wrapped) == "deterministic" and wrapped.latent_shape == (30, 48)
    assert {p.dtype for p in wrapped.model.parameters()} == {torch.float64}
    parse = build_parser().parse_args
    assert run_backend(parse(["--deterministic"])) == "deterministic"
    assert run_backend(parse(["--backend", "deterministic"])) == "deterministic"
    assert run_backend(parse(["--deterministic", "--backend", "deterministic"])) == "deterministic"
    assert run_backend(parse([])) == "auto"
    with pytest.raises(UsageError, match="--deterministic alone"):
        run_backend(parse(["--deterministic", "--backend", "eager"]))
    assert "--deterministic" in build_parser().format_help()


@needs_model
def test_a_deterministic_run_records_it(tmp_path):
    out = tmp_path / "run"
    proc = subprocess.run(
        [sys.executable, "-m", "lcs_sumo.run", "--routes", "smoke", "--limit", "1", "--policy",
         "default", "--seeds", "0", "--steering", "lcs", "--deterministic", "--time-cap-s", "6",
         "--no-media", "--no-report", "--no-progress", "--workers", "1", "--out", str(out)],
        capture_output=True, text=True, timeout=120, cwd=ROOT)
    assert proc.returncode == 0, proc.stderr[-2000:]
    run = json.loads((out / "run.json").read_text())
    assert run["deterministic"] is True
    assert {c["backend"] for c in run["checkpoints"]} == {"deterministic"}
    (rec,) = [json.loads(f.read_text()) for f in (out / "records").glob("*.json")]
    assert not rec["status"].startswith("Crashed"), rec["status"]
    assert rec["result"]["meta"]["driver"]["backend"] == "deterministic"


def test_backend_cost_is_measured_interleaved_per_runtime_and_variant():
    from lcs_sumo.policy.runtimes.backends import wrap_model
    from lcs_sumo.policy.models.model import DrivingPolicy, PolicyConfig
    from lcs_sumo.steering.latency import measure_backend_cost
    from lcs_sumo.steering.registry import SteeringRegistry

    m = DrivingPolicy(PolicyConfig(hidden=16, n_heads=2)).eval()
    reg = SteeringRegistry()
    before = torch.get_num_threads()
    ms = measure_backend_cost({b: wrap_model(m, b) for b in ("eager", "deterministic")},
                              {v: reg.create(v) for v in ("none", "lcs")}, n=5, warmup=2)
    assert torch.get_num_threads() == before
    for clock in ("wall_ms", "cpu_ms"):
        assert {b: sorted(v) for b, v in ms[clock].items()} == {
            "eager": ["lcs", "none"], "deterministic": ["lcs", "none"]}
        assert all(x > 0 for v in ms[clock].values() for x in v.values())
