"""Steering variants: formulas on a hand-set linear model and on the real policy, pass counts,
batched == sequential, registry look-ups, checker, centroid tables, PolicyDriver."""

from __future__ import annotations

import math
import subprocess
import sys
import warnings

import numpy as np
import pytest
import torch

from lcs_sumo.core.commands import Command
from lcs_sumo.core.errors import CheckpointError, SteeringError, UnknownNameError
from lcs_sumo.core.driving import Observation, Waypoints
from lcs_sumo.policy.models.centroid_table import CentroidTable, compute_centroids
from lcs_sumo.core.errors import ObservationError
from lcs_sumo.steering.steered_driver import PolicyDriver, load_policy
from lcs_sumo.policy.models.model import DrivingPolicy, PolicyConfig
from lcs_sumo.policy.base import Policy
from lcs_sumo.policy.navigation import Navigation
from lcs_sumo.policy.models.shipped import ModelPolicy
from lcs_sumo.steering.base import Param
from lcs_sumo.steering.checker import VariantCheckError, check_variant
from lcs_sumo.steering.registry import SteeringRegistry, format_steering_list
from lcs_sumo.steering.params import parse_steering
from lcs_sumo.steering.spec import SteeringSpec, resolve_steering

H = 4
BUILTIN = ["cfg_action", "cfg_latent", "lcs", "lcs_uncond", "none"]


class LinearModel(Policy):
    """z = E[c] + speed * S + mean(bev/255) * V; g(z) = 2 z[..., :2] + 1 (affine, hand-set).
    Written with the first encode signature (bev, speed, command): the Policy adapter hands
    it navigation.command."""

    latent_shape = (30, H)

    def __init__(self):
        g = torch.Generator().manual_seed(0)
        self.E = torch.randn(7, 30, H, generator=g)
        self.S = torch.randn(30, H, generator=g)
        self.V = torch.randn(30, H, generator=g)

    def encode(self, bev, speed, command):
        m = bev.float().mean((1, 2, 3)) / 255.0
        return self.E[command] + speed[:, None, None] * self.S + m[:, None, None] * self.V

    def decode(self, z):
        y = 2.0 * z[..., :2] + 1.0
        return y[:, :20], y[:, 20:]


def _table(delta: torch.Tensor) -> CentroidTable:
    return CentroidTable(delta=delta, mu=delta.clone(), mu_g=torch.zeros(delta.shape[1:]),
                         counts=(0, 1, 1, 1, 1, 1, 1), ckpt_sha256="x")


@pytest.fixture()
def inputs():
    g = torch.Generator().manual_seed(1)
    bev = (torch.rand(3, 8, 96, 96, generator=g) > 0.5).to(torch.uint8) * 255
    return bev, torch.tensor([0.0, 4.0, 9.0]), torch.tensor([1, 2, 5])


@pytest.fixture(scope="module")
def reg():
    return SteeringRegistry()


def test_formulas_on_linear_model(reg, inputs):
    m, (bev, spd, cmd) = LinearModel(), inputs
    g = torch.Generator().manual_seed(2)
    delta = torch.randn(7, 30, H, generator=g)
    delta[0] = 0
    table = _table(delta)
    m_ = bev.float().mean((1, 2, 3))[:, None, None] / 255.0
    zc = m.E[cmd] + spd[:, None, None] * m.S + m_ * m.V
    z0 = m.E[0][None] + spd[:, None, None] * m.S + m_ * m.V
    g_ = lambda z: 2.0 * z[..., :2] + 1.0  # noqa: E731
    expect = {
        "none": g_(zc),
        "cfg_action": g_(z0) + 2.5 * (g_(zc) - g_(z0)),
        "cfg_latent": g_(z0 + 2.5 * (zc - z0)),
        "lcs": g_(zc + 0.3 * delta[cmd]),
        "lcs_uncond": g_(z0 + 0.3 * delta[cmd]),
    }
    params = {"cfg_action": {"w": 2.5}, "cfg_latent": {"w": 2.5}, "lcs": {"gamma": 0.3},
              "lcs_uncond": {"gamma": 0.3}, "none": {}}
    for name, want in expect.items():
        path, swp = reg.create(name, **params[name]).predict(m, bev, spd, Navigation(cmd), table)
        torch.testing.assert_close(torch.cat([path, swp], 1), want, msg=name)


def test_formulas_on_real_policy_and_cfg_spaces_differ(reg, inputs):
    torch.manual_seed(0)
    m = ModelPolicy(DrivingPolicy(PolicyConfig(hidden=16, n_heads=2)).eval())
    bev, spd, cmd = inputs
    delta = torch.randn(7, 30, 16)
    delta[0] = 0
    with torch.inference_mode():
        zc, z0 = m.encode(bev, spd, Navigation(cmd)), m.encode(bev, spd, Navigation(torch.zeros_like(cmd)))
        (pc, sc), (p0, s0) = m.decode(zc), m.decode(z0)
        pa, sa = reg.create("cfg_action").predict(m, bev, spd, Navigation(cmd), None)
        pl, sl = reg.create("cfg_latent").predict(m, bev, spd, Navigation(cmd), None)
        plcs, slcs = reg.create("lcs").predict(m, bev, spd, Navigation(cmd), _table(delta))
        want_lcs = m.decode(zc + 0.1 * delta[cmd])
    torch.testing.assert_close(pa, p0 + 3.0 * (pc - p0))
    torch.testing.assert_close(sa, s0 + 3.0 * (sc - s0))
    torch.testing.assert_close(pl, m.decode(z0 + 3.0 * (zc - z0))[0])
    torch.testing.assert_close(plcs, want_lcs[0])
    torch.testing.assert_close(slcs, want_lcs[1])
    assert (pa - pl).abs().max() > 1e-3  # nonlinear g: action- and latent-space CFG differ


def test_identities_w1_gamma0(reg, inputs):
    torch.manual_seed(0)
    m = ModelPolicy(DrivingPolicy(PolicyConfig(hidden=16, n_heads=2)).eval())
    bev, spd, cmd = inputs
    table = _table(torch.randn(7, 30, 16))
    with torch.inference_mode():
        base = reg.create("none").predict(m, bev, spd, Navigation(cmd), table)
        null = reg.create("none").predict(m, bev, spd, Navigation(torch.zeros_like(cmd)), table)
        for name, params, want in [("cfg_action", {"w": 1}, base), ("cfg_latent", {"w": 1}, base),
                                   ("lcs", {"gamma": 0}, base),
                                   ("lcs_uncond", {"gamma": 0.0}, null)]:
            v = reg.create(name, **params)
            out = v.predict(m, bev, spd, Navigation(cmd), table)
            torch.testing.assert_close(out[0], want[0], msg=name)
            torch.testing.assert_close(out[1], want[1], msg=name)
    assert reg.create("cfg_action", w=1).num_passes == 1
    assert reg.create("cfg_action").num_passes == 2 and reg.create("cfg_latent").num_passes == 2


@pytest.mark.parametrize("name", ["cfg_action", "cfg_latent"])
def test_batched_equals_sequential(reg, inputs, name):
    torch.manual_seed(0)
    m = ModelPolicy(DrivingPolicy(PolicyConfig(hidden=16, n_heads=2)).eval())
    bev, spd, cmd = inputs
    with torch.inference_mode():
        a = reg.create(name, batched=False).predict(m, bev, spd, Navigation(cmd), None)
        b = reg.create(name, batched=True).predict(m, bev, spd, Navigation(cmd), None)
    torch.testing.assert_close(a[0], b[0], atol=1e-5, rtol=1e-5)
    torch.testing.assert_close(a[1], b[1], atol=1e-5, rtol=1e-5)


def _obs(cmd=Command.LEFT):
    bev = np.zeros((8, 96, 96), np.uint8)
    bev[0, :, 30:60] = 255
    return Observation(bev=bev, speed_mps=4.0, command=cmd)


@pytest.mark.parametrize("name,params,passes", [
    ("none", {}, 1), ("lcs", {}, 1), ("lcs_uncond", {}, 1), ("cfg_action", {}, 2),
    ("cfg_latent", {}, 2), ("cfg_action", {"batched": True}, 2), ("cfg_action", {"w": 1.0}, 1)])
def test_driver_counts_encoder_passes(reg, name, params, passes):
    m = DrivingPolicy(PolicyConfig(hidden=16, n_heads=2)).eval()
    drv = PolicyDriver(m, reg.create(name, **params), _table(torch.zeros(7, 30, 16)))
    wp = drv.act(_obs())
    assert isinstance(wp, Waypoints) and wp.path_m.dtype == np.float32
    assert drv.encoder_calls == passes and len(drv.latency_ms) == 1 and drv.latency_ms[0] > 0
    drv.act(_obs(Command.RIGHT))
    assert drv.encoder_calls == 2 * passes and len(drv.latency_ms) == 2
    drv.reset(None)
    assert drv.encoder_calls == 0 and drv.latency_ms == []


def test_driver_refuses_bad_inputs(reg):
    m = DrivingPolicy(PolicyConfig(hidden=16, n_heads=2)).eval()
    with pytest.raises(CheckpointError, match="needs a centroid table"):
        PolicyDriver(m, reg.create("lcs"), None)
    with pytest.raises(CheckpointError, match="latent shape"):
        PolicyDriver(m, reg.create("lcs"), _table(torch.zeros(7, 30, 8)))
    drv = PolicyDriver(m, reg.create("none"))
    with pytest.raises(ObservationError, match="expected bev uint8"):
        drv.act(Observation(bev=np.zeros((8, 96, 96), np.float32), speed_mps=1.0,
                            command=Command.LEFT))


def test_registry_names_lookup_and_errors(reg):
    """The built-ins are there (a third-party plugin installed beside them may add more)."""
    names = reg.names()
    assert set(BUILTIN) <= set(names) and names == sorted(names)
    assert reg.get("lcs").__name__ == "LatentCentroidSteering"
    assert reg.get("lcs_sumo.steering.cfg_latent:CfgLatent") is reg.get("cfg_latent")
    with pytest.raises(UnknownNameError, match="did you mean 'lcs'"):
        reg.get("lsc")
    with pytest.raises(SteeringError, match="valid parameters: batched, w; did you mean 'w'"):
        reg.create("cfg_action", ww=2)
    with pytest.raises(SteeringError, match="expected w to be a number"):
        reg.create("cfg_action", w="3")
    with pytest.raises(SteeringError, match="finite"):
        reg.create("lcs", gamma=float("nan"))
    with pytest.raises(SteeringError, match="SteeringVariant subclass"):
        reg.get("lcs_sumo.core.commands:Command")
    with pytest.raises(SteeringError, match="cannot import"):
        reg.get("no_such_pkg_xyz.mod:Thing")
    rows = {r[0]: r for r in reg.describe()}
    assert list(rows) == names and all(rows[n][1] == "lcs_sumo" for n in BUILTIN)
    lines = {line.split()[0]: line.split() for line in format_steering_list(reg).splitlines()}
    assert list(lines) == names
    assert lines["lcs"] == ["lcs", "lcs_sumo", rows["lcs"][2], "gamma:", "float", "=", "0.1,",
                            "centroids:", "str", "=", "all"]
    assert lines["cfg_action"][3:] == ["w:", "float", "=", "3,", "batched:", "bool", "=", "false"]
    assert lines["none"][3:] == ["-"]


def test_registry_imports_variant_modules_lazily():
    code = ("import sys; from lcs_sumo.steering.registry import SteeringRegistry; "
            "r = SteeringRegistry(); r.names(); r.describe(); "
            "assert 'lcs_sumo.steering.cfg_latent' not in sys.modules; r.get('cfg_latent'); "
            "assert 'lcs_sumo.steering.cfg_latent' in sys.modules; print('ok')")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert out.stdout.strip() == "ok", out.stderr


def test_checker_passes_builtins_and_catches_broken(reg):
    for name in BUILTIN:
        check_variant(reg.get(name))
    check_variant(reg.get("cfg_action"), {"batched": True})
    check_variant(reg.get("cfg_latent"), {"w": 1.0})

    class Liar(reg.get("cfg_action")):
        name = "liar"

        @property
        def num_passes(self) -> int:
            return 1

    with pytest.raises(VariantCheckError, match="num_passes says 1"):
        check_variant(Liar)

    class Noisy(reg.get("none")):
        name = "noisy"

        def predict(self, model, bev, speed, navigation, table=None):
            p, s = super().predict(model, bev, speed, navigation, table)
            return p + torch.rand(()), s

    with pytest.raises(VariantCheckError, match="not deterministic"):
        check_variant(Noisy)


def test_centroids_numeric_and_missing_command_warning():
    from lcs_sumo.policy.training.data import ExpertData

    m = LinearModel()
    n = 12
    cmd = np.array([1, 1, 2, 2, 2, 3, 3, 4, 5, 5, 1, 4], np.int64)  # no CHANGELANERIGHT (6)
    rng = np.random.default_rng(0)
    data = ExpertData(bev_store=(rng.random((n, 8, 96, 96)) > 0.5).astype(np.uint8) * 255,
                      packed=False, speed=rng.uniform(0, 9, n).astype(np.float32), command=cmd,
                      path=np.zeros((n, 20, 2), np.float32),
                      speed_wps=np.zeros((n, 10, 2), np.float32),
                      route_id=np.array(["r"] * n), town=np.array(["t"] * n), sha256="d")
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        table = compute_centroids(m, data, np.arange(n), "ck", batch_size=5)
    assert any("CHANGELANERIGHT" in str(w.message) for w in caught)
    b = data.batch(np.arange(n))
    z = m.encode(b["bev"], b["speed"], Navigation(b["command"]))
    mu_g = z.mean(0)
    for c in range(1, 6):
        torch.testing.assert_close(table.delta[c], z[b["command"] == c].mean(0) - mu_g)
    assert float(table.delta[0].abs().max()) == 0.0 and float(table.delta[6].abs().max()) == 0.0
    assert table.counts == (0, 3, 3, 2, 2, 2, 0)


def test_table_roundtrip_and_mismatch(tmp_path):
    table = _table(torch.randn(7, 30, H))
    path = tmp_path / "centroids.pt"
    table.save(path)
    back = CentroidTable.load(path, expected_ckpt_hash="x")
    torch.testing.assert_close(back.delta, table.delta)
    with pytest.raises(CheckpointError, match=r"was computed for checkpoint x, not y"):
        CentroidTable.load(path, expected_ckpt_hash="y")
    (tmp_path / "bad.pt").write_bytes(b"\x00" * 64)
    with pytest.raises(CheckpointError, match="not a readable centroid table"):
        CentroidTable.load(tmp_path / "bad.pt")


def test_train_centroids_load_policy_pipeline(tmp_path, reg):
    from lcs_sumo.tools.centroids import main as centroids_main
    from lcs_sumo.policy.models.synthetic import write_synthetic_dataset
    from lcs_sumo.tools.train import main as train_main

    data = write_synthetic_dataset(tmp_path / "d", n_routes=4, samples_per_route=10)
    ck, tb = tmp_path / "m" / "model.pt", tmp_path / "m" / "centroids.pt"
    assert train_main(["--data", str(data), "--out", str(ck), "--epochs", "1", "--quiet",
                       "--hidden", "16", "--val-frac", "0.25", "--threads", "1"]) == 0
    assert centroids_main(["--ckpt", str(ck), "--data", str(data), "--out", str(tb)]) == 0
    table = CentroidTable.load(tb)
    assert sum(table.counts) == 30  # training split only: 3 of 4 routes
    drv = load_policy(ck, tb, "lcs", reg, gamma=0.2)
    assert drv.describe()["steering"] == {"name": "lcs", "gamma": 0.2, "centroids": "all"}
    assert drv.act(_obs()).speed_m.shape == (10, 2) and drv.encoder_calls == 1
    other = tmp_path / "m2.pt"
    assert train_main(["--data", str(data), "--out", str(other), "--epochs", "1", "--quiet",
                       "--hidden", "16", "--seed", "1", "--threads", "1"]) == 0
    with pytest.raises(CheckpointError, match="was computed for checkpoint"):
        load_policy(other, tb, "lcs", reg)


def test_openloop_collision_geometry_and_zero_error():
    from lcs_sumo.policy.training.data import load_expert_data  # noqa: F401 (import check)
    from lcs_sumo.policy.training.openloop_metrics import boxes_hit_pixels

    mask = np.zeros((96, 96), np.uint8)
    assert not boxes_hit_pixels(np.array([[2.0, 0.0], [4.0, 0.0]]), mask)
    mask[84 - 16, 48] = 255  # a vehicle pixel 8 m straight ahead
    straight = np.stack([np.arange(1, 11) * 1.0, np.zeros(10)], axis=1)
    assert boxes_hit_pixels(straight, mask)
    assert not boxes_hit_pixels(straight[:3], mask)  # stops 3 m ahead: front at 6.65 m
    left = np.stack([np.arange(1, 11) * 1.0, np.full(10, 4.0)], axis=1)
    assert not boxes_hit_pixels(left, mask)  # passes 4 m to the left


def test_openloop_collisions_read_the_vehicles_channel_by_name():
    """The nav raster has lanes_ego_dir where v1 has vehicles: a straight path over lane
    pixels only is no collision; over a vehicle pixel it is one, in either order."""
    from types import SimpleNamespace

    from lcs_sumo.observe.bev import OBSERVATION_PRESETS
    from lcs_sumo.policy.training.openloop_metrics import openloop_metrics, vehicle_channel

    nav = OBSERVATION_PRESETS["nav"]
    bev = np.zeros((2, len(nav), 96, 96), np.uint8)
    bev[:, nav.index("lanes_ego_dir"), 60:84, 44:52] = 255  # the ego's lane ahead
    bev[1, nav.index("vehicles"), 70:74, 46:50] = 255  # sample 1: a car 5-7 m ahead
    straight = np.stack([np.linspace(1.0, 10.0, 10), np.zeros(10)], axis=1)[None].repeat(2, 0)
    data = SimpleNamespace(bev_channels=nav, path=np.zeros((2, 20, 2)), speed_wps=straight,
                           bev=lambda idx: bev[idx])
    assert vehicle_channel(data) == nav.index("vehicles") != 2
    out = openloop_metrics(np.zeros((2, 20, 2)), straight, data, np.arange(2))
    assert out["collision_rate"] == 0.5 == out["expert_collision_rate"]
    assert vehicle_channel(SimpleNamespace(bev_channels=())) == 2  # unnamed: the v1 raster
    with pytest.raises(ValueError, match="vehicles"):
        vehicle_channel(SimpleNamespace(bev_channels=("drivable", "ego")))


def test_openloop_and_latents_cli(tmp_path, capsys):
    from lcs_sumo.tools.centroids import main as centroids_main
    from lcs_sumo.tools.latents import main as latents_main
    from lcs_sumo.tools.openloop import main as openloop_main
    from lcs_sumo.policy.training.data import load_expert_data
    from lcs_sumo.policy.training.openloop_metrics import openloop_metrics
    from lcs_sumo.policy.models.synthetic import write_synthetic_dataset
    from lcs_sumo.tools.train import main as train_main
    import json

    data_dir = write_synthetic_dataset(tmp_path / "d", n_routes=4, samples_per_route=10)
    data = load_expert_data(data_dir)
    idx = np.arange(len(data))
    perfect = openloop_metrics(data.path[idx], data.speed_wps[idx], data, idx)
    assert perfect["l2_avg"] == 0.0 and perfect["path_ade"] == 0.0
    assert perfect["collision_rate"] == perfect["expert_collision_rate"]

    ck = tmp_path / "m" / "model.pt"
    assert train_main(["--data", str(data_dir), "--out", str(ck), "--epochs", "1", "--quiet",
                       "--hidden", "16", "--val-frac", "0.25", "--threads", "1"]) == 0
    assert centroids_main(["--ckpt", str(ck), "--data", str(data_dir),
                           "--out", str(ck.with_name("centroids.pt"))]) == 0
    out = tmp_path / "ol"
    assert openloop_main(["--data", str(data_dir), "--ckpt", str(ck), "--out", str(out),
                          "--steering", "none,cfg_action:w=1,lcs"]) == 0
    res = json.loads((out / "openloop.json").read_text())
    old = tmp_path / "ol_set"  # the deprecated --set VARIANT.KEY=VALUE still gives the same
    capsys.readouterr()
    assert openloop_main(["--data", str(data_dir), "--ckpt", str(ck), "--out", str(old),
                          "--steering", "none,cfg_action,lcs", "--set", "cfg_action.w=1"]) == 0
    assert "warning: --set VARIANT.KEY=VALUE is deprecated; use --steering cfg_action:w=1" \
        in capsys.readouterr().err
    assert json.loads((old / "openloop.json").read_text())["summary"] == res["summary"]
    rows = res["checkpoints"][str(ck)]
    assert set(rows) == {"none", "cfg_action", "lcs"} and rows["none"]["n_samples"] == 10
    assert rows["cfg_action"]["steering"] == {"name": "cfg_action", "w": 1.0, "batched": False}
    assert rows["cfg_action"]["l2_avg"] == pytest.approx(rows["none"]["l2_avg"], abs=1e-6)
    assert "| lcs |" in (out / "openloop.md").read_text()
    png = tmp_path / "lat.png"
    assert latents_main(["--ckpt", str(ck), "--data", str(data_dir), "--out", str(png)]) == 0
    assert png.read_bytes()[:4] == b"\x89PNG"
    assert json.loads(png.with_suffix(".json").read_text())["n"] == 10


def test_measure_latency_interleaved_and_restores_threads(reg):
    from lcs_sumo.core.driving import Driver
    from lcs_sumo.steering.latency import latency_ratios, measure_latency

    m = DrivingPolicy(PolicyConfig(hidden=16, n_heads=2)).eval()
    assert isinstance(PolicyDriver(m, reg.create("none")), Driver)
    before = torch.get_num_threads()
    ms = measure_latency(m, {n: reg.create(n) for n in ["none", "cfg_action", "lcs"]}, n=20,
                         threads=1, batched_cfg=True, warmup=3)
    assert torch.get_num_threads() == before
    assert set(ms) == {"none", "cfg_action", "lcs"} and all(v > 0 for v in ms.values())
    ratios = latency_ratios(ms)
    assert set(ratios) == {"lcs/none", "cfg_action/none", "lcs/cfg_action"}


# -- declared parameters and --steering specs ------------------------------------------------
def test_declared_parameters_are_the_one_table(reg):
    assert dict(reg.get("lcs").defaults) == {"gamma": 0.1, "centroids": "all"}
    assert dict(reg.get("cfg_latent").defaults) == {"w": 3.0, "batched": False}
    assert dict(reg.get("none").parameters) == {}
    p = reg.get("cfg_action").parameters
    assert p["w"].type is float and p["w"].recorded and not p["batched"].recorded
    with pytest.raises(TypeError, match="gamma to be finite, got inf"):  # default checked
        type("BadDefault", (reg.get("lcs"),),
             {"parameters": {"gamma": Param(float, float("inf"), check=math.isfinite,
                                            expect="finite")}})
    with pytest.raises(TypeError, match="bool, int, float or str"):
        Param(list, [])

    class Legacy(reg.get("none")):  # a plugin written against a defaults dict
        name = "legacy"
        defaults = {"k": 2, "mode": "a", "on": True}

    assert {k: p.type for k, p in Legacy.parameters.items()} == {"k": int, "mode": str, "on": bool}
    assert Legacy(k=3.0).config == {"name": "legacy", "k": 3, "mode": "a", "on": True}
    with pytest.raises(SteeringError, match="expected k to be an integer"):
        Legacy(k=2.5)


def test_spec_text_parses_into_checked_specs(reg):
    assert parse_steering("lcs:gamma=0.1,cfg_action:w=3,batched=true,none") == [
        ("lcs", {"gamma": "0.1"}), ("cfg_action", {"w": "3", "batched": "true"}), ("none", {})]
    specs = resolve_steering("lcs:gamma=0.2,cfg_action:w=2,batched=yes,none", reg)
    assert specs == [SteeringSpec("lcs", (("gamma", 0.2),)),
                     SteeringSpec("cfg_action", (("batched", True), ("w", 2.0))),
                     SteeringSpec("none")]
    assert [str(s) for s in specs] == ["lcs:gamma=0.2", "cfg_action:batched=true,w=2", "none"]
    # defaults: the recorded knobs only (what task ids and results carried before specs)
    assert resolve_steering("none,cfg_action,cfg_latent,lcs", reg) == [
        SteeringSpec("none"), SteeringSpec("cfg_action", (("w", 3.0),)),
        SteeringSpec("cfg_latent", (("w", 3.0),)), SteeringSpec("lcs", (("gamma", 0.1),))]
    # one config, one spec: a switch at its default is left out
    assert resolve_steering("cfg_action:batched=false", reg) == resolve_steering("cfg_action", reg)
    # shorthands reach every variant that declares the key; a key in the spec wins
    got = resolve_steering("lcs,lcs_uncond:gamma=0.3,cfg_latent,none", reg,
                           {"gamma": 0.5, "w": 4.0})
    assert [s.params_dict for s in got] == [{"gamma": 0.5}, {"gamma": 0.3}, {"w": 4.0}, {}]
    by_path = resolve_steering("lcs_sumo.steering.lcs:LatentCentroidSteering:gamma=0.4", reg)
    assert by_path == [SteeringSpec("lcs_sumo.steering.lcs:LatentCentroidSteering",
                                    (("gamma", 0.4),))]
    # the spec rebuilds the variant it describes
    assert reg.create(specs[1].name, **specs[1].params_dict).config == {
        "name": "cfg_action", "w": 2.0, "batched": True}


@pytest.mark.parametrize("text,error,needle", [
    ("lcs:gama=0.2", SteeringError, "unknown parameter 'gama' for steering variant 'lcs'; "
                                    "valid parameters: centroids, gamma; did you mean 'gamma'?"),
    ("cfg_action:ww=2", SteeringError, "valid parameters: batched, w; did you mean 'w'?"),
    ("none:gamma=1", SteeringError, "valid parameters: (none)"),
    ("lcs:gamma=abc", SteeringError, "lcs: expected gamma to be a number, got 'abc'"),
    ("lcs:gamma=nan", SteeringError, "lcs: expected gamma to be finite, got nan"),
    ("cfg_latent:w=inf", SteeringError, "expected w to be finite, got inf"),
    ("cfg_action:batched=maybe", SteeringError, "expected batched to be true/false"),
    ("lcs:gamma", SteeringError, "expected KEY=VALUE after 'lcs:', got 'gamma'"),
    ("w=2,cfg_action", SteeringError, "expected a variant name before 'w=2'"),
    ("cfg_action:w=2,w=3", SteeringError, "expected w once for 'cfg_action'"),
    ("lcs:=2", SteeringError, "expected KEY=VALUE"),
    (" , ", SteeringError, "at least one steering variant"),
    ("lsc:gamma=0.2", UnknownNameError, "unknown steering variant 'lsc'; did you mean 'lcs'?"),
])
def test_bad_specs_are_one_line_errors(reg, text, error, needle):
    with pytest.raises(error) as exc:
        resolve_steering(text, reg)
    assert needle in str(exc.value) and "\n" not in str(exc.value)


def test_default_specs_keep_task_ids_and_result_columns(reg):
    from lcs_sumo.evaluate.tasks import EpisodeWorker, PolicySpec, build_record, make_tasks
    from lcs_sumo.routes.suite import RouteSpec
    from lcs_sumo.evaluate.plan import DEFAULT_STEERING

    route = RouteSpec("r7", "grid_tls", ("a", "b"), "none", "light", 0, "eval")
    tasks = make_tasks([route], resolve_steering(DEFAULT_STEERING, reg), [PolicySpec(0, "m", "c")])
    assert [t.task_id for t in tasks] == ["r7__cfg_action__w3__s0", "r7__cfg_latent__w3__s0",
                                          "r7__lcs__gamma0.1__s0", "r7__none__s0"]
    assert make_tasks([route], [("lcs", {"gamma": 0.1})], [PolicySpec(0, "m", "c")]) == tasks[2:3]
    switched = make_tasks([route], resolve_steering("cfg_action:batched=true", reg),
                          [PolicySpec(0, "m", "c")])
    assert switched[0].task_id == "r7__cfg_action__batchedtrue_w3__s0"
    from lcs_sumo.evaluate.tasks import crashed_result

    row = build_record(tasks[2], crashed_result(tasks[2], "Crashed: x"))["row"]
    assert row["param_gamma"] == 0.1 and not any(k.startswith("param_") and k != "param_gamma"
                                                  for k in row)
    assert build_record(tasks[3], crashed_result(tasks[3], "Crashed: x"))["task"]["params"] == {}
    rec = build_record(switched[0], crashed_result(switched[0], "Crashed: x"))
    assert rec["row"]["param_batched"] is True and rec["task"]["steering"] == \
        "cfg_action:batched=true,w=3"
    assert EpisodeWorker("x").__getstate__()["_drivers"] == {}
