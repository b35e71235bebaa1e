"""A third-party steering variant installed as its own distribution is found and drives."""

from __future__ import annotations

import json
import textwrap

import numpy as np
import torch

from lcs_sumo.core.commands import Command
from lcs_sumo.core.driving import Observation
from lcs_sumo.policy.centroid_table import CentroidTable
from lcs_sumo.policy.policy_driver import PolicyDriver
from lcs_sumo.policy.model import DrivingPolicy, PolicyConfig
from lcs_sumo.steering.checker import check_variant
from lcs_sumo.steering.registry import SteeringRegistry, format_steering_list

PLUGIN = '''
"""Demo plugin: conditional latent scaled toward zero (a throw-away variant)."""
from lcs_sumo.steering.base import SteeringVariant


class ShrinkSteering(SteeringVariant):
    name = "demo_shrink"
    defaults = {"alpha": 0.5}

    def predict(self, model, bev, speed, command, table=None):
        return model.decode(self._params["alpha"] * model.encode(bev, speed, command))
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
        "[lcs_sumo.steering]\ndemo_shrink = lcs_demo_plugin.variant:ShrinkSteering\n")
    (info / "RECORD").write_text("")
    monkeypatch.syspath_prepend(str(root))


def test_registry_finds_plugin_and_driver_uses_it(tmp_path, monkeypatch):
    _install_plugin(tmp_path, monkeypatch)
    reg = SteeringRegistry()
    assert "demo_shrink" in reg.names() and "lcs" in reg.names()
    assert ("demo_shrink", "lcs-demo-plugin", "0.3.1") in reg.describe()
    assert any(line.split() == ["demo_shrink", "lcs-demo-plugin", "0.3.1"]
               for line in format_steering_list(reg).splitlines())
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
