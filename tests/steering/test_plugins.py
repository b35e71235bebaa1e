"""A third-party steering variant installed as its own distribution is found and drives, and
its own declared parameters are set from the command line like the built-ins'."""

from __future__ import annotations

import json
import textwrap

import numpy as np
import pytest
import torch

from lcs_sumo.core.commands import Command
from lcs_sumo.core.driving import Observation
from lcs_sumo.policy.models.centroid_table import CentroidTable
from lcs_sumo.steering.steered_driver import PolicyDriver
from lcs_sumo.policy.models.model import DrivingPolicy, PolicyConfig
from lcs_sumo.steering.checker import check_variant
from lcs_sumo.steering.registry import SteeringRegistry, format_steering_list

PLUGIN = '''
"""Demo plugin: conditional latent scaled toward zero (a throw-away variant)."""
from lcs_sumo.steering.base import Param, SteeringVariant


class ShrinkSteering(SteeringVariant):
    """Declares its parameter the short way: a defaults dict (typed by the default)."""

    name = "demo_shrink"
    defaults = {"alpha": 0.5}

    def predict(self, model, bev, speed, navigation, table=None):
        return model.decode(self._params["alpha"] * model.encode(bev, speed, navigation))


class BlendSteering(SteeringVariant):
    """Declares typed, checked parameters: z = beta z_c + (1 - beta) z_0."""

    name = "demo_blend"
    parameters = {
        "beta": Param(float, 0.5, "weight of the conditional latent",
                      check=lambda b: 0.0 <= b <= 1.0, expect="in [0, 1]"),
        "gamma": Param(float, 0.0, "unused here; shows that --gamma reaches plugins"),
    }

    @property
    def num_passes(self):
        return 2

    def predict(self, model, bev, speed, navigation, table=None):
        b = self._params["beta"]
        zc = model.encode(bev, speed, navigation)
        z0 = model.encode(bev, speed, navigation.null())
        return model.decode(b * zc + (1.0 - b) * z0)
'''


def _install_plugin(root, monkeypatch):
    pkg = root / "lcs_demo_plugin"
    pkg.mkdir()
    (pkg / "__init__.py").write_text("")
    (pkg / "variant.py").write_text(textwrap.dedent(PLUGIN))
    info = root / "lcs_demo_plugin-0.3.1.dist-info"
    info.mkdir()
    (info / "METADATA").write_text("Metadata-Version: 2.1\nName: lcs-demo-plugin\nVersion: 0.3.1\n")
    (info / "entry_points.txt").write_text(
        "[lcs_sumo.steering]\ndemo_shrink = lcs_demo_plugin.variant:ShrinkSteering\n"
        "demo_blend = lcs_demo_plugin.variant:BlendSteering\n")
    (info / "RECORD").write_text("")
    monkeypatch.syspath_prepend(str(root))


def test_registry_finds_plugin_and_driver_uses_it(tmp_path, monkeypatch):
    _install_plugin(tmp_path, monkeypatch)
    reg = SteeringRegistry()
    assert "demo_shrink" in reg.names() and "lcs" in reg.names()
    assert ("demo_shrink", "lcs-demo-plugin", "0.3.1") in reg.describe()
    lines = format_steering_list(reg).splitlines()
    assert ["demo_shrink", "lcs-demo-plugin", "0.3.1", "alpha:", "float", "=", "0.5"] in [
        line.split() for line in lines]
    assert any(line.split()[:5] == ["demo_blend", "lcs-demo-plugin", "0.3.1", "beta:", "float"]
               for line in lines)
    variant = reg.create("demo_shrink", alpha=0.25)
    assert json.loads(json.dumps(variant.config)) == {"name": "demo_shrink", "alpha": 0.25}
    check_variant(reg.get("demo_shrink"))

    torch.manual_seed(0)
    model = DrivingPolicy(PolicyConfig(hidden=16, n_heads=2)).eval()
    table = CentroidTable(delta=torch.zeros(7, 30, 16), mu=torch.zeros(7, 30, 16),
                          mu_g=torch.zeros(30, 16), counts=(0,) * 7, ckpt_sha256="x")
    driver = PolicyDriver(model, variant, table)
    bev = np.zeros((8, 96, 96), np.uint8)
    bev[0, :, 30:66] = 255
    obs = Observation(bev=bev, speed_mps=5.0, command=Command.RIGHT)
    wp = driver.act(obs)
    with torch.inference_mode():
        z = model.encode(torch.from_numpy(bev)[None], torch.tensor([5.0]), torch.tensor([2]))
        want = model.decode(0.25 * z)[0][0].numpy()
    np.testing.assert_allclose(wp.path_m, want, rtol=1e-5, atol=1e-5)
    assert driver.encoder_calls == 1 and len(driver.latency_ms) == 1


def test_module_attr_string_needs_no_registration(tmp_path, monkeypatch):
    _install_plugin(tmp_path, monkeypatch)
    reg = SteeringRegistry(entry_points=False)
    assert reg.names() == []
    cls = reg.get("lcs_demo_plugin.variant:ShrinkSteering")
    assert cls.name == "demo_shrink" and reg.create(
        "lcs_demo_plugin.variant:ShrinkSteering").config["alpha"] == 0.5


def test_plugin_parameters_come_from_the_spec(tmp_path, monkeypatch):
    from lcs_sumo.core.errors import SteeringError
    from lcs_sumo.steering.spec import SteeringSpec, resolve_steering

    _install_plugin(tmp_path, monkeypatch)
    reg = SteeringRegistry()
    check_variant(reg.get("demo_blend"))
    got = resolve_steering("demo_blend:beta=0.25,demo_shrink:alpha=0.1,lcs", reg,
                           {"gamma": 0.3, "w": None})
    assert got == [SteeringSpec("demo_blend", (("beta", 0.25), ("gamma", 0.3))),
                   SteeringSpec("demo_shrink", (("alpha", 0.1),)),
                   SteeringSpec("lcs", (("gamma", 0.3),))]
    with pytest.raises(SteeringError, match=r"demo_blend: expected beta to be in \[0, 1\], got 2"):
        resolve_steering("demo_blend:beta=2", reg)
    with pytest.raises(SteeringError, match="valid parameters: beta, gamma; did you mean 'beta'"):
        resolve_steering("demo_blend:betta=0.3", reg)


def test_plugin_spec_carried_through_a_real_run(tmp_path, monkeypatch):
    """``--steering demo_blend:beta=0.25`` on a real smoke route: the worker rebuilds the
    plugin variant from the task's spec; the record and results carry beta."""
    import pandas as pd

    from lcs_sumo.policy.models.shipped import default_checkpoints
    from lcs_sumo.tools.run import main

    if not default_checkpoints(existing_only=True):
        pytest.skip("no shipped checkpoints")
    (tmp_path / "plugin").mkdir()
    _install_plugin(tmp_path / "plugin", monkeypatch)
    out = tmp_path / "run"
    assert main(["--routes", "smoke", "--steering", "demo_blend:beta=0.25", "--seeds", "0", "--policy", "default",
                 "--limit", "1", "--no-media", "--executor", "sequential", "--no-progress",
                 "--no-report", "--out", str(out)]) == 0
    df = pd.read_csv(out / "results.csv")
    assert df["task_id"].tolist() == ["smoke_00_grid_tls__demo_blend__beta0.25_gamma0__s0"]
    assert df["param_beta"].tolist() == [0.25] and df["param_gamma"].tolist() == [0.0]
    record = json.loads((out / "records" / f"{df['task_id'][0]}.json").read_text())
    assert record["task"]["steering"] == "demo_blend:beta=0.25,gamma=0"
    assert record["result"]["meta"]["driver"]["steering"] == {"name": "demo_blend",
                                                              "beta": 0.25, "gamma": 0.0}
    assert not record["status"].startswith("Crashed")
