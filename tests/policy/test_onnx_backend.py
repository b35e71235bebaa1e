"""The ONNX Runtime backend: same numbers as the eager policy, a safe fallback, and the
backend the runner uses by default (and records)."""

from __future__ import annotations

import pytest
import torch

from lcs_sumo.core.errors import UnknownNameError
from lcs_sumo.policy.runtimes import onnx_backend
from lcs_sumo.policy.runtimes.backends import backend_name, wrap_model
from lcs_sumo.steering.registry import SteeringRegistry
from lcs_sumo.steering.steered_driver import load_policy
from lcs_sumo.policy.models.model import DrivingPolicy, PolicyConfig
from lcs_sumo.policy.runtimes.traced import TracedPolicy

pytestmark = pytest.mark.skipif(not onnx_backend.available(), reason="onnxruntime not installed")


def _inputs(b: int, seed: int) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
    g = torch.Generator().manual_seed(seed)
    bev = torch.randint(0, 2, (b, 8, 96, 96), generator=g, dtype=torch.uint8) * 255
    return bev, torch.rand(b, generator=g) * 10, torch.randint(0, 7, (b,), generator=g)


def _trained_like_model() -> DrivingPolicy:
    """A model whose FiLM tables are not zero (fresh ones start as identity)."""
    torch.manual_seed(0)
    model = DrivingPolicy(PolicyConfig()).eval()
    with torch.no_grad():
        for stage in model.stages:
            stage.film.weight.normal_(0.0, 0.3)
    return model


def test_ort_policy_matches_eager_at_batch_1_and_2():
    model = _trained_like_model()
    fast = onnx_backend.OrtPolicy(model, threads=1)
    for b, seed in ((1, 0), (2, 1), (1, 2)):
        bev, speed, cmd = _inputs(b, seed)
        with torch.inference_mode():  # as the driver calls it
            z_ref, z = model.encode(bev, speed, cmd), fast.encode(bev, speed, cmd)
            assert z.dtype == torch.float32 and z.shape == z_ref.shape
            assert torch.allclose(z_ref, z, atol=1e-4)
            for a, c in zip(model.decode(z_ref), fast.decode(z)):
                assert torch.allclose(a, c, atol=1e-4)
    assert fast.backends == {"encode@1": "onnxruntime", "encode@2": "onnxruntime",
                             "decode@1": "onnxruntime", "decode@2": "onnxruntime"}
    assert fast.fallback_reason is None
    # the command matters through the ORT graph too (FiLM and query embeddings)
    bev, speed, _ = _inputs(1, 3)
    with torch.inference_mode():
        z_left = fast.encode(bev, speed, torch.tensor([1]))
        z_right = fast.encode(bev, speed, torch.tensor([2]))
    assert not torch.allclose(z_left, z_right, atol=1e-3)
    # a float 0/255 raster goes through the same uint8 graph
    with torch.inference_mode():
        assert torch.equal(fast.encode(bev.float(), speed, torch.tensor([1])), z_left)


def test_export_failure_falls_back_to_torchscript(monkeypatch):
    model = _trained_like_model()

    def broken(*args, **kwargs):
        raise RuntimeError("exporter exploded")

    monkeypatch.setattr(onnx_backend, "_session", broken)
    fast = onnx_backend.OrtPolicy(model, threads=1)
    bev, speed, cmd = _inputs(1, 4)
    with torch.inference_mode():
        z = fast.encode(bev, speed, cmd)
        assert torch.allclose(z, model.encode(bev, speed, cmd), atol=1e-5)
    assert fast.backends["encode@1"] == "torchscript"
    assert "exporter exploded" in fast.fallback_reason


def test_wrap_model_backends_and_unknown_name():
    model = _trained_like_model()
    assert backend_name(wrap_model(model, "auto")) == "onnxruntime"
    assert isinstance(wrap_model(model, "torchscript"), TracedPolicy)
    assert backend_name(wrap_model(model, "eager")) == "eager"
    with pytest.raises(UnknownNameError, match="unknown model backend 'onnx'"):
        wrap_model(model, "onnx")


def test_shipped_policy_loads_on_onnxruntime_and_counts_passes():
    from lcs_sumo.core.commands import Command
    from lcs_sumo.core.driving import Observation
    from lcs_sumo.policy.models.shipped import default_checkpoints

    found = default_checkpoints(existing_only=True)
    if not found:
        pytest.skip("no shipped checkpoint")
    from lcs_sumo.policy.models.checkpoint import load_checkpoint
    from lcs_sumo.policy.models.shipped import model_observation

    _, ck, tb = found[0]
    shape = model_observation(load_checkpoint(ck).model).bev_shape  # the checkpoint's raster
    g = torch.Generator().manual_seed(5)
    bev = (torch.randint(0, 2, shape, generator=g, dtype=torch.uint8) * 255).numpy()
    obs = Observation(bev=bev, speed_mps=4.0, command=Command.LEFT)
    out = {}
    for backend in ("onnxruntime", "torchscript"):
        for name, passes in (("lcs", 1), ("cfg_action", 2)):
            driver = load_policy(ck, tb, name, SteeringRegistry(), backend=backend)
            assert driver.describe()["backend"] == backend
            wp = driver.act(obs)
            assert driver.encoder_calls == passes  # the ORT graph is still counted per pass
            out[backend, name] = wp
    for name in ("lcs", "cfg_action"):
        a, b = out["onnxruntime", name], out["torchscript", name]
        assert abs(a.path_m - b.path_m).max() < 1e-3
        assert abs(a.speed_m - b.speed_m).max() < 1e-3


@pytest.mark.parametrize("spec", ["none", "cfg_action", "cfg_action:batched=true",
                                  "cfg_latent", "cfg_latent:batched=true", "lcs", "lcs_uncond"])
def test_fused_decision_is_one_call_with_the_unfused_numbers(spec):
    """On ONNX Runtime a traceable variant's whole decision (encode, steering with its
    table, decode) is one graph (sequential CFG stays two calls): same waypoints as the
    eager path, encoder passes still counted; the navigation distance reaches it."""
    import numpy as np

    from lcs_sumo.core.commands import Command
    from lcs_sumo.core.driving import Observation
    from lcs_sumo.policy.models.centroid_table import CentroidTable
    from lcs_sumo.policy.models.nav_model import NavPolicy, NavPolicyConfig
    from lcs_sumo.steering.registry import SteeringRegistry
    from lcs_sumo.steering.params import parse_steering
    from lcs_sumo.steering.steered_driver import PolicyDriver

    torch.manual_seed(0)
    channels = ("drivable", "lane_lines", "lanes_ego_dir", "vehicles", "motion",
                "pedestrians", "tl_red", "tl_yellow", "tl_green", "ego")
    model = NavPolicy(NavPolicyConfig(bev_channels=channels, conv_channels=(8, 16, 16),
                                      hidden=32, layers=1)).eval()
    with torch.no_grad():
        model.dist_proj.weight.mul_(20.0)
    g = torch.Generator().manual_seed(1)
    table = CentroidTable(delta=torch.randn(7, 30, 32, generator=g),
                          mu=torch.randn(7, 30, 32, generator=g),
                          mu_g=torch.randn(30, 32, generator=g), counts=(1,) * 7,
                          ckpt_sha256="x")
    reg = SteeringRegistry()
    name, texts = parse_steering(spec)[0]

    def variant():
        return reg.create(name, **reg.get(name).parse_params(texts))

    ort = onnx_backend.OrtPolicy(model, threads=1)
    fused = PolicyDriver(ort, variant(), table)
    plain = PolicyDriver(model, variant(), table)
    assert plain._fused is None
    if spec in ("cfg_action", "cfg_latent"):  # sequential CFG: two passes, two calls
        assert fused._fused is None
    else:
        assert fused._fused is not None
    bev = (torch.rand((10, 96, 96), generator=g) > 0.8).to(torch.uint8).numpy() * 255
    calls = []
    for d in (35.0, 4.0):
        obs = Observation(bev, 6.0, Command.LEFT, distance_m=d)
        a, b = fused.act(obs), plain.act(obs)
        np.testing.assert_allclose(a.path_m, b.path_m, atol=2e-4)
        np.testing.assert_allclose(a.speed_m, b.speed_m, atol=2e-4)
        calls.append(a.path_m)
    moved = np.abs(calls[0] - calls[1]).max()
    if name == "lcs_uncond":  # only the null pass, which drops the whole navigation input
        assert moved == 0.0
    else:  # the distance is an input of the graph, not a constant
        assert moved > 1e-3
    assert fused.encoder_calls == plain.encoder_calls == 2 * fused.variant.num_passes
    if fused._fused is not None:
        assert len(fused._fused.runners) == 1 and all(fused._fused.runners.values())
        # the first decision built the session through torch; later ones go numpy-direct
        # into it (run_arrays) with the same numbers, bit for bit, as the torch path
        served = []
        direct = fused._fused.run_arrays
        fused._fused.run_arrays = lambda *a: served.append(a) or direct(*a)
        again = fused.act(Observation(bev, 6.0, Command.LEFT, distance_m=35.0))
        assert len(served) == 1 and served[0][1:] == (6.0, int(Command.LEFT), 35.0)
        assert again.path_m.dtype == again.speed_m.dtype == np.float32
        np.testing.assert_array_equal(again.path_m, calls[0])
        with torch.inference_mode():
            path_t, _ = fused._fused(torch.from_numpy(bev)[None], torch.tensor([6.0]),
                                     torch.tensor([int(Command.LEFT)]), torch.tensor([35.0]))
        np.testing.assert_array_equal(path_t[0].numpy(), again.path_m)


def test_one_model_load_per_checkpoint_shared_by_every_variant():
    """A worker's cache loads the checkpoint and builds its runtime once for all variants;
    a parent's check loads it on the eager module without building any session."""
    from lcs_sumo.policy.registry import PolicyRegistry
    from lcs_sumo.policy.models.shipped import default_checkpoints
    from lcs_sumo.steering.registry import SteeringRegistry
    from lcs_sumo.steering.spec import SteeringSpec
    from lcs_sumo.steering.steered_driver import build_driver

    found = default_checkpoints(existing_only=True)
    if not found:
        pytest.skip("no shipped checkpoint")
    _, ck, tb = found[0]
    reg, cache = SteeringRegistry(), {}
    drivers = [build_driver("default", str(ck), str(tb), "onnxruntime",
                            SteeringSpec(spec), reg, PolicyRegistry(), cache=cache)
               for spec in ("none", "lcs", "cfg_action")]
    assert len(cache) == 1
    assert drivers[0].policy.model is drivers[1].policy.model is drivers[2].policy.model
    assert len(drivers[0].policy.model._ort_enc) <= 1  # one encode session at most, shared
    checked = build_driver("default", str(ck), str(tb), "onnxruntime",
                           SteeringSpec("lcs"), reg, PolicyRegistry(), cache={},
                           check_only=True)
    assert backend_name(checked.policy.model) == "eager" and checked._fused is None


def test_sessions_take_the_thread_count_of_when_they_are_built(monkeypatch):
    """Wrapped while torch had 2 threads, run after the caller set 1 (a worker, the latency
    benchmark): the session must have 1 intra-op thread, not 2 spinning ones."""
    model = _trained_like_model()
    built = []
    real = onnx_backend._session

    def spy(module, args, names, threads):
        built.append(threads)
        return real(module, args, names, threads)

    monkeypatch.setattr(onnx_backend, "_session", spy)
    old = torch.get_num_threads()
    try:
        torch.set_num_threads(2)
        fast = onnx_backend.OrtPolicy(model)
        torch.set_num_threads(1)
        bev, speed, cmd = _inputs(1, 5)
        with torch.inference_mode():
            fast.encode(bev, speed, cmd)
        assert built == [1]
        assert onnx_backend.OrtPolicy(model, threads=3).threads == 3
    finally:
        torch.set_num_threads(old)
